// The calls timed by the benchmark page (www/bench/) and scripts/bench-overhead.mjs: a full
// exported call, and the same core work timed inside wasm by `benchCore`, so that their
// difference is the cost of the JS boundary.

export const CASES = {
  'planVelocity, 2 samples': ['planVelocity', { distance: 3.25, v0: 0, a0: 0, vf: 2.25, af: 1.5, jMax: 0.5, samples: 2 }],
  'planVelocity, 200 samples': ['planVelocity', { distance: 3.25, v0: 0, a0: 0, vf: 2.25, af: 1.5, jMax: 0.5, samples: 200 }],
  'planVelocity bounded, 200': ['planVelocity', { distance: 10, v0: 0, a0: 0, vf: 0, af: 0, jMax: 1, aMax: 1, vMax: 2, samples: 200 }],
  'dubinsPath, 2 samples': ['dubinsPath', { start: { x: 0, y: 0, theta: 0 }, goal: { x: 4, y: 4, theta: 1.57 }, radius: 1, samples: 2 }],
  'dubinsPath, 200 samples': ['dubinsPath', { start: { x: 0, y: 0, theta: 0 }, goal: { x: 4, y: 4, theta: 1.57 }, radius: 1, samples: 200 }],
  'dubinsAirplane, 200 samples': ['dubinsAirplane', {
    start: { x: 0, y: 0, z: 0, theta: 0 }, goal: { x: 400, y: 300, z: 250, theta: Math.PI },
    radius: 80, speed: 20, climbRate: 2, samples: 200 }],
  'eta3Spline, 200 samples': ['eta3Spline', {
    start: { x: 0, y: 0, theta: 0 }, end: { x: 12, y: 5, theta: 0.6 }, eta: [13, 13, 0, 0, 0, 0], samples: 200 }],
};

/** The exports that `benchCore` can time without their conversions. */
export const CORE_TIMED = new Set(['eta3Spline', 'eta4Spline', 'planVelocity', 'dubinsPath', 'dubinsAirplane']);

/** Every other export, timed as a whole call (the page's "all planners" table). */
export const MORE_CASES = {
  'eta4Spline, 200 samples': ['eta4Spline', {
    start: { x: 18, y: 3, theta: 2.356, kappa: -0.25 }, end: { x: 0, y: 0, theta: Math.PI }, eta: [30.33, 17.31] }],
  'agvInversion (thesis)': ['agvInversion', {
    start: { x: 0, y: 0, theta: 0, v: 1, a: -1 }, end: { x: 16, y: 8, theta: 0, v: 3 },
    wheelbase: 1.1, vMax: 3, aMax: 1, jMax: 0.5 }],
  'planVelocity LP, N = 100': ['planVelocity', {
    distance: 10, v0: 0, a0: 0, vf: 0, af: 0, jMax: 1, aMax: 1, vMax: 2, method: 'lp', steps: 100 }, 3],
  'planTrailer, evaluate': ['planTrailer', {
    truck: { d0: 3, d1: 4 }, start: { x: 16, y: 4, theta0: Math.PI / 2, theta1: 3 * Math.PI / 4, delta: Math.PI / 12 },
    goal: { x: 0, y: 0, theta0: Math.PI, theta1: Math.PI, delta: 0 }, parameters: 'simple' }],
  'planTrailer, optimise (2.86)': ['planTrailer', {
    truck: { d0: 3, d1: 4 }, start: { x: 16, y: 4, theta0: Math.PI / 2, theta1: 3 * Math.PI / 4, delta: Math.PI / 12 },
    goal: { x: 0, y: 0, theta0: Math.PI, theta1: Math.PI, delta: 0 },
    objective: { steer: 1, length: 0 }, parameters: 'simple', optimize: true }, 3],
  'planParking, first preset (cold)': ['planParking', 'parkingPreset0', 2],
};

/** Median µs per call of every case: the raw export (`full`), the core only (`core`, where
 *  `benchCore` can time it) and their difference (`overhead`); with `layer`, the same call
 *  through the JS layer (`layer`, `layerOverhead`); with `planner` (the layer's), a planner
 *  kept with `{ reuse: true }` that writes each result into the last (`reuse`,
 *  `reuseOverhead`). `k` is the raw module (or any object with the planner functions and
 *  `benchCore`).
 *
 *  Each batch times the core and every variant back to back, and an overhead is the median of
 *  the batches' differences: a machine that is busy with something else slows a whole batch
 *  alike, so that the difference stays the boundary's cost. */
export function measure(k, cases, { batches = 15, n = 300, layer = null, planner = null } = {}) {
  const out = {};
  const med = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
  for (const [label, [fn, given, calls]] of Object.entries(cases)) {
    const opts = given === 'parkingPreset0' ? k.parkingPresets()[0].options : given;
    const count = calls ?? n, rounds = calls ? Math.min(batches, 3) : batches;
    const kept = planner ? planner(fn, opts, { reuse: true }) : null;
    const variants = { full: () => k[fn](opts) };
    if (layer) variants.layer = () => layer(fn, opts);
    if (kept) variants.reuse = () => kept.plan();
    // `count` calls, repeated until the clock has moved (a browser's clock is coarse, and a
    // short batch of fast calls could otherwise read as 0 µs).
    const batch = (f) => {
      const t0 = performance.now();
      let calls = 0, elapsed = 0;
      do {
        for (let i = 0; i < count; i++) f();
        calls += count;
        elapsed = performance.now() - t0;
      } while (elapsed <= 0);
      return (elapsed / calls) * 1000;
    };
    for (const f of Object.values(variants)) for (let i = 0; i < Math.min(count, 300, n); i++) f(); // warm up
    const timed = CORE_TIMED.has(fn);
    const t = { core: [] };
    for (const name of Object.keys(variants)) t[name] = [];
    for (let b = 0; b < rounds; b++) {
      if (timed) t.core.push(k.benchCore(fn, opts, count));
      for (const [name, f] of Object.entries(variants)) t[name].push(batch(f));
    }
    const time = (name) => (t[name]?.length ? med(t[name]) : null);
    const minus = (name) => (timed && t[name]?.length ? med(t[name].map((v, b) => v - t.core[b])) : null);
    out[label] = {
      full: time('full'), core: time('core'), overhead: minus('full'),
      layer: time('layer'), layerOverhead: minus('layer'), reuse: time('reuse'), reuseOverhead: minus('reuse'),
    };
  }
  return out;
}
