// The exports under fuzz: valid seeds (README examples, presets), how much each call costs, the
// degenerate geometries of each family, and the contract a successful result must meet.
import { angleDiff, last, num, safeGet } from './harness.mjs';

const PI = Math.PI;
/** Tolerance of a contract: relative to the problem's size. */
const near = (got, want, scale, tol = 1e-6) => Math.abs(got - want) <= tol * Math.max(1, Math.abs(want), scale);

function ends(label, r, xs, ys, start, goal, scale) {
  const n = xs.length;
  if (n < 2) return `${label}: ${n} samples`;
  for (const [which, i, p] of [['start', 0, start], ['end', n - 1, goal]]) {
    const x = num(safeGet(p, 'x'));
    const y = num(safeGet(p, 'y'));
    if (x === undefined || y === undefined) continue;
    if (!near(xs[i], x, scale) || !near(ys[i], y, scale)) return `${label}: ${which} (${xs[i]}, ${ys[i]}) is not (${x}, ${y})`;
  }
  return null;
}

function heading(label, got, want, tol = 1e-6) {
  if (want === undefined) return null;
  return angleDiff(got, want) <= tol ? null : `${label}: heading ${got} is not ${want} (mod 2π)`;
}

function monotone(label, a) {
  for (let i = 1; i < a.length; i++) if (!(a[i] >= a[i - 1])) return `${label}[${i}] = ${a[i]} < ${a[i - 1]}`;
  return null;
}

function sampleCount(label, a, opts, dflt) {
  const n = safeGet(opts, 'samples');
  const want = typeof n === 'number' ? n : dflt;
  return a.length === want ? null : `${label}: ${a.length} samples, asked for ${want}`;
}

const scaleOf = (...vals) => Math.max(1, ...vals.filter((v) => typeof v === 'number' && Number.isFinite(v)).map(Math.abs));

// ---------------------------------------------------------------------------------------------

const ETA3 = [
  { start: { x: 0, y: 0, theta: 0 }, end: { x: 12, y: 5, theta: 0.6, kappa: -0.1 }, eta: [13, 13, 0, 0, 0, 0], samples: 200 },
  { start: { x: 1, y: 2, theta: 0.3, kappa: 0.1, dkappa: -0.05 }, end: { x: 8, y: 5, theta: 1.2, kappa: -0.2, dkappa: 0.02 }, eta: [6, 7, 1, -2, 3, -4] },
  { start: { x: 0, y: 0, theta: 0 }, end: { x: 10, y: 0, theta: 0 }, eta: [10, 10], samples: 11 },
];
const ETA4 = [
  { start: { x: 18, y: 3, theta: 2.356, kappa: -0.25 }, end: { x: 0, y: 0, theta: PI }, eta: [30.33, 17.31] },
  { start: { x: 1, y: 2, theta: 0.3, kappa: 0.1, dkappa: -0.05, ddkappa: 0.02 }, end: { x: 8, y: 5, theta: 1.2, kappa: -0.2, dkappa: 0.02, ddkappa: -0.01 }, eta: [6, 7, 1, -2, 3, -4, 5, -6], samples: 101 },
];

function etaContract(r, o) {
  const scale = scaleOf(r.length, ...r.control.x, ...r.control.y);
  const bad = sampleCount('x', r.x, o, 200) || ends('path', r, r.x, r.y, safeGet(o, 'start'), safeGet(o, 'end'), scale)
    || monotone('s', r.s);
  if (bad) return bad;
  if (!near(last(r.s), r.length, scale) || r.s[0] !== 0) return `s runs from ${r.s[0]} to ${last(r.s)}, length ${r.length}`;
  const h = heading('start', r.theta[0], num(safeGet(o, 'start', 'theta'))) || heading('end', last(r.theta), num(safeGet(o, 'end', 'theta')));
  if (h) return `${h} (regular: ${r.regular})`;
  for (const [which, i] of [['start', 0], ['end', r.kappa.length - 1]]) {
    const k = num(safeGet(o, which, 'kappa')) ?? 0;
    if (Math.abs(k) < 1e6 && !near(r.kappa[i], k, 1, 1e-5)) return `${which} κ ${r.kappa[i]} is not ${k} (regular: ${r.regular})`;
  }
  return null;
}

function etaDegenerate(r, o) {
  const kind = r.pick(['same-pose', 'same-point', 'tiny-eta', 'huge-eta', 'far-end', 'reverse']);
  if (kind === 'same-pose') o.end = { ...o.start };
  else if (kind === 'same-point') Object.assign(o.end, { x: o.start.x, y: o.start.y });
  else if (kind === 'tiny-eta') o.eta = o.eta.map((v, i) => (i < 2 ? r.pick([5e-324, 1e-300, 1e-12]) : v));
  else if (kind === 'huge-eta') o.eta = o.eta.map((v, i) => (i < 2 ? r.pick([1e39, 3.8e39, 1e100, 1e153]) : v));
  else if (kind === 'far-end') o.end.y = r.pick([-4e153, 1e100, 1e20]);
  else o.end.theta = o.start.theta + PI;
  return `degenerate ${kind}`;
}

// ---------------------------------------------------------------------------------------------

const VELOCITY = [
  { distance: 3.25, v0: 0, a0: 0, vf: 2.25, af: 1.5, jMax: 0.5 },
  { distance: 10, v0: 0, a0: 0, vf: 0, af: 0, jMax: 1, aMax: 1, vMax: 2, vMin: 0 },
  { distance: 1.4165985794282738, v0: 0.3, a0: 1.2, vf: 0.5, af: 0.1, jMax: 0.55 },
  { distance: 10, v0: 0, a0: 0, vf: 0, af: 0, jMax: 1, aMax: 1, vMax: 2, samples: 50 },
];
/** The LP teaching mode costs a conic solve per horizon tried: an expensive family of its own. */
const VELOCITY_LP = [
  { distance: 10, v0: 0, a0: 0, vf: 0, af: 0, jMax: 1, aMax: 1, vMax: 2, method: 'lp', steps: 50 },
  { distance: 3.25, v0: 0, a0: 0, vf: 2.25, af: 1.5, jMax: 0.5, aMax: 1, vMax: 3, method: 'lp', ts: 0.1 },
];

function velocityContract(r, o) {
  const d = num(safeGet(o, 'distance'));
  const scale = scaleOf(d, r.tf, safeGet(o, 'v0'), safeGet(o, 'vf'));
  const lp = r.method === 'lp';
  const tol = lp ? 1e-4 : 1e-6;
  if (!near(last(r.t), r.tf, scale) || r.t[0] !== 0) return `t runs from ${r.t[0]} to ${last(r.t)}, tf ${r.tf}`;
  for (const [key, series, i] of [['distance', r.s, -1], ['vf', r.v, -1], ['af', r.a, -1], ['v0', r.v, 0], ['a0', r.a, 0]]) {
    const want = num(safeGet(o, key));
    const got = i < 0 ? last(series) : series[0];
    if (want !== undefined && !near(got, want, scale, tol)) return `${key}: profile reaches ${got}, not ${want} (warnings: ${r.warnings.join(' | ')})`;
  }
  const j = num(safeGet(o, 'jMax'));
  const a = num(safeGet(o, 'aMax'));
  const v = num(safeGet(o, 'vMax'));
  const slack = (b) => b * (1 + 1e-6) + 1e-9 * scale;
  if (j !== undefined && !lp && r.j.some((x) => Math.abs(x) > slack(j))) return `|j| exceeds jMax ${j}`;
  if (a !== undefined && r.a.some((x) => Math.abs(x) > slack(a))) return `|a| exceeds aMax ${a}`;
  if (v !== undefined && !lp && r.v.some((x) => x > slack(v))) return `v exceeds vMax ${v}`;
  return null;
}

// ---------------------------------------------------------------------------------------------

const AGV = [
  { start: { x: 0, y: 0, theta: 0, v: 1, a: -1 }, end: { x: 16, y: 8, theta: 0, v: 3 }, wheelbase: 1.1, vMax: 3, aMax: 1, jMax: 0.5 },
  { start: { x: 0, y: 0, theta: 0, v: 1, a: -1, delta: 0, deltaRate: 0 }, end: { x: 16, y: 8, theta: 0, v: 3, a: 0, delta: 0, deltaRate: 0 },
    wheelbase: 1.1, vMax: 3, aMax: 1, jMax: 0.5, eta: [17.88854, 17.88854], samples: 50, pathSamples: 50, simulate: true },
];

function agvContract(r, o) {
  const scale = scaleOf(r.rearLength, r.forwardLength);
  const bad = sampleCount('t', r.t, o, 400) || ends('rear', r, r.x, r.y, safeGet(o, 'start'), safeGet(o, 'end'), scale);
  if (bad) return bad;
  if (!near(last(r.t), r.tf, r.tf)) return `t ends at ${last(r.t)}, tf ${r.tf}`;
  if (!near(last(r.s), r.forwardLength, scale)) return `s ends at ${last(r.s)}, forward length ${r.forwardLength}`;
  const h = heading('end', last(r.theta), num(safeGet(o, 'end', 'theta')));
  if (h) return h;
  const vMax = num(safeGet(o, 'vMax'));
  if (vMax !== undefined && r.v.some((v) => v < -1e-9 * vMax || v > vMax * (1 + 1e-6))) return `v leaves [0, vMax = ${vMax}]`;
  for (const [which, i] of [['start', 0], ['end', r.v.length - 1]]) {
    const v = num(safeGet(o, which, 'v')) ?? 0;
    if (!near(r.v[i], v, scaleOf(vMax))) return `${which} v ${r.v[i]} is not ${v}`;
  }
  return null;
}

function agvDegenerate(r, o) {
  const kind = r.pick(['same-point', 'tiny-wheelbase', 'far-end', 'stop-stop', 'tight-bounds']);
  if (kind === 'same-point') Object.assign(o.end, { x: o.start.x, y: o.start.y });
  else if (kind === 'tiny-wheelbase') o.wheelbase = r.pick([1e-6, 1e-12, 5e-324]);
  else if (kind === 'far-end') o.end.x = r.pick([1e6, 1e12, 1e100]);
  else if (kind === 'stop-stop') Object.assign(o, { start: { ...o.start, v: 0, a: 0 }, end: { ...o.end, v: 0, a: 0 } });
  else Object.assign(o, { jMax: r.pick([1e-6, 1e-9]), aMax: r.pick([1e-6, 1]) });
  return `degenerate ${kind}`;
}

// ---------------------------------------------------------------------------------------------

const DUBINS = [
  { start: { x: 0, y: 0, theta: 0 }, goal: { x: 4, y: 4, theta: PI / 2 }, radius: 1 },
  { start: { x: 1, y: -2, theta: 3 }, goal: { x: -5, y: 7, theta: -1 }, radius: 2.5, samples: 50 },
];

function dubinsContract(r, o) {
  const scale = scaleOf(r.length, safeGet(o, 'radius'));
  const bad = sampleCount('x', r.x, o, 200) || ends('path', r, r.x, r.y, safeGet(o, 'start'), safeGet(o, 'goal'), scale)
    || monotone('s', r.s) || heading('end', last(r.theta), num(safeGet(o, 'goal', 'theta')));
  if (bad) return bad;
  const sum = r.segments.reduce((acc, s) => acc + s.length, 0);
  if (!near(sum, r.length, scale)) return `segments sum to ${sum}, length ${r.length}`;
  return null;
}

function dubinsDegenerate(r, o) {
  const kind = r.pick(['same-pose', 'same-point', 'tiny-radius', 'huge-radius', 'far']);
  if (kind === 'same-pose') o.goal = { ...o.start };
  else if (kind === 'same-point') Object.assign(o.goal, { x: o.start.x, y: o.start.y });
  else if (kind === 'tiny-radius') o.radius = r.pick([5e-324, 1e-300, 1e-12]);
  else if (kind === 'huge-radius') o.radius = r.pick([1e12, 1e100, 1e300]);
  else o.goal.x = r.pick([1e12, 1e100, 1e300]);
  return `degenerate ${kind}`;
}

const AIRPLANE = [
  { start: { x: 0, y: 0, z: 0, theta: 0 }, goal: { x: 400, y: 300, z: 250, theta: PI }, radius: 80, speed: 20, climbRate: 2 },
  { start: { x: 0, y: 0, z: 0, theta: 0 }, goal: { x: 400, y: 300, z: 300, theta: PI }, radius: 100, speed: 20, climbRate: 2, helix: 'owen', samples: 100 },
  { start: { x: 0, y: 0, z: 100, theta: 1 }, goal: { x: 200, y: -100, z: 60, theta: 0 }, radius: 50, speed: 15, climbRate: 3, sinkRate: 4, medium: 'first', airspeed: 25 },
];

function airplaneContract(r, o) {
  const scale = scaleOf(r.groundLength, safeGet(o, 'radius'), safeGet(o, 'goal', 'z'));
  const bad = sampleCount('t', r.t, o, 400) || ends('path', r, r.x, r.y, safeGet(o, 'start'), safeGet(o, 'goal'), scale)
    || heading('end', last(r.theta), num(safeGet(o, 'goal', 'theta')));
  if (bad) return bad;
  const z = num(safeGet(o, 'goal', 'z'));
  if (z !== undefined && !near(last(r.z), z, scale)) return `z ends at ${last(r.z)}, not ${z}`;
  if (!near(last(r.t), r.duration, r.duration)) return `t ends at ${last(r.t)}, duration ${r.duration}`;
  return null;
}

function airplaneDegenerate(r, o) {
  const kind = r.pick(['same-pose', 'vertical', 'tiny-speed', 'tiny-airspeed', 'huge-climb']);
  if (kind === 'same-pose') o.goal = { ...o.start };
  else if (kind === 'vertical') Object.assign(o.goal, { x: o.start.x, y: o.start.y, z: o.start.z + 1e4 });
  else if (kind === 'tiny-speed') o.speed = r.pick([5e-324, 1e-300]);
  else if (kind === 'tiny-airspeed') o.airspeed = r.pick([5e-324, 1e-300]);
  else o.climbRate = r.pick([1e300, 1e-300]);
  return `degenerate ${kind}`;
}

// ---------------------------------------------------------------------------------------------

const TRAILER = [
  { truck: { d0: 3, d1: 4 }, start: { x: 16, y: 4, theta0: PI / 2, theta1: 3 * PI / 4, delta: PI / 12 },
    goal: { x: 0, y: 0, theta0: PI, theta1: PI, delta: 0 }, objective: { steer: 1, length: 0 }, parameters: 'simple', optimize: true, maxEvaluations: 300 },
  { truck: { d0: 3, d1: 4, maxSteer: 0.8 }, start: { x: 18, y: 3, theta0: PI / 2, theta1: 3 * PI / 4, delta: PI / 12 },
    goal: { x: 0, y: 0, theta0: PI, theta1: PI }, params: { ddkappaA: 0, ddkappaB: 0, eta: [30, 17] }, samples: 100, simulate: true },
  { truck: { d0: 3, d1: 4 }, start: { x: 18, y: 3, theta0: PI / 2, theta1: 3 * PI / 4 }, goal: { x: 0, y: 0, theta0: PI, theta1: PI },
    obstacles: [[[6, 4], [9, 4], [9, 7], [6, 7]]], margin: 0.2, body: { width: 2 }, direction: 'backward', samples: 60 },
];

function trailerContract(r, o) {
  const scale = scaleOf(r.length);
  const bad = ends('trailer', r, r.x, r.y, safeGet(o, 'start'), safeGet(o, 'goal'), scale)
    || heading('start θ1', r.theta1[0], num(safeGet(o, 'start', 'theta1'))) || heading('goal θ1', last(r.theta1), num(safeGet(o, 'goal', 'theta1')))
    || heading('goal θ0', last(r.theta0), num(safeGet(o, 'goal', 'theta0')), 1e-5);
  if (bad) return bad;
  if (!near(last(r.s), r.length, scale)) return `s ends at ${last(r.s)}, length ${r.length}`;
  const dmax = r.delta.reduce((m, d) => Math.max(m, Math.abs(d)), 0);
  if (dmax > r.deltaMax * (1 + 1e-6) + 1e-9) return `a sample steers ${dmax} > deltaMax ${r.deltaMax}`;
  return null;
}

function trailerDegenerate(r, o) {
  const kind = r.pick(['same-config', 'tiny-truck', 'jackknife', 'far', 'flat-obstacle']);
  if (kind === 'same-config') o.goal = { ...o.start };
  else if (kind === 'tiny-truck') o.truck = { d0: r.pick([1e-6, 5e-324]), d1: r.pick([4, 1e-6]) };
  else if (kind === 'jackknife') o.start.theta0 = o.start.theta1 + PI / 2 - 1e-12;
  else if (kind === 'far') o.goal.x = r.pick([1e6, 1e100]);
  else o.obstacles = [[[1, 1], [2, 2], [3, 3]], [[5, 5], [5, 5], [5, 5]]];
  return `degenerate ${kind}`;
}

// ---------------------------------------------------------------------------------------------

function parkingContract(r, o) {
  if (!r.paths.length) return 'no paths';
  const p0 = r.paths[0];
  const pn = last(r.paths);
  const scale = scaleOf(r.totalLength);
  const bad = ends('first path', r, p0.x, p0.y, safeGet(o, 'start'), undefined, scale)
    || ends('last path', r, pn.x, pn.y, undefined, safeGet(o, 'goal'), scale)
    || heading('goal', last(pn.theta), num(safeGet(o, 'goal', 'theta')), 1e-5);
  if (bad) return bad;
  if (!(r.clearance >= -1e-9)) return `clearance ${r.clearance} < 0 for a verified maneuver`;
  const sum = r.paths.reduce((acc, p) => acc + p.length, 0);
  if (!near(sum, r.totalLength, scale)) return `paths sum to ${sum}, totalLength ${r.totalLength}`;
  return null;
}

function parkingDegenerate(r, o) {
  const kind = r.pick(['same-pose', 'tiny-wheelbase', 'no-obstacles', 'flat-obstacle', 'inside-obstacle', 'one-path']);
  if (kind === 'same-pose') o.goal = { ...o.start };
  else if (kind === 'tiny-wheelbase') o.car = { ...(o.car || {}), wheelbase: r.pick([1e-6, 1e-3]) };
  else if (kind === 'no-obstacles') o.obstacles = [];
  else if (kind === 'flat-obstacle') o.obstacles = [[[1, 1], [2, 2], [3, 3]]];
  else if (kind === 'inside-obstacle') o.obstacles = [[[o.goal.x - 1, o.goal.y - 1], [o.goal.x + 1, o.goal.y - 1], [o.goal.x + 1, o.goal.y + 1], [o.goal.x - 1, o.goal.y + 1]]];
  else o.maxPaths = 1;
  return `degenerate ${kind}`;
}

/** The presets' options, read once from a fresh instance (plain data). */
export function parkingSeeds(api) {
  return api.parkingPresets().map((p) => JSON.parse(JSON.stringify(p.options)));
}

function presetsContract(r) {
  if (!Array.isArray(r) || r.length < 1) return 'no presets';
  for (const p of r) if (typeof p.id !== 'string' || !p.options?.start || !p.options?.goal) return `preset ${p.id} lacks fields`;
  return null;
}

/**
 * Every export with its seeds and cost. `cheap`: ≥ 10⁴ inputs in the normal run; `expensive`:
 * ≥ 10². `export` is the function when `name` is a variant. Exports added later must be listed here (the test fails for an unlisted export).
 */
export function families(api) {
  return [
    { name: 'eta3Spline', cost: 'cheap', seeds: ETA3, contract: etaContract, degenerate: etaDegenerate },
    { name: 'eta4Spline', cost: 'cheap', seeds: ETA4, contract: etaContract, degenerate: etaDegenerate },
    { name: 'planVelocity', cost: 'cheap', seeds: VELOCITY, contract: velocityContract },
    { name: 'planVelocity (lp)', export: 'planVelocity', cost: 'expensive', seeds: VELOCITY_LP, contract: velocityContract },
    { name: 'agvInversion', cost: 'cheap', seeds: AGV, contract: agvContract, degenerate: agvDegenerate },
    { name: 'dubinsPath', cost: 'cheap', seeds: DUBINS, contract: dubinsContract, degenerate: dubinsDegenerate },
    { name: 'dubinsAirplane', cost: 'cheap', seeds: AIRPLANE, contract: airplaneContract, degenerate: airplaneDegenerate },
    { name: 'planParking', cost: 'expensive', seeds: parkingSeeds(api), contract: parkingContract, degenerate: parkingDegenerate },
    { name: 'planTrailer', cost: 'expensive', seeds: TRAILER, contract: trailerContract, degenerate: trailerDegenerate },
    // Functions without options: called with a hostile argument, they must ignore it.
    { name: 'parkingPresets', cost: 'cheap', seeds: [{ x: 1 }], contract: presetsContract, call: (fn, arg) => fn(arg) },
    { name: 'simulateTracking', cost: 'expensive', seeds: TRACKING },
    // benchCore(name, options, iterations): the seed holds its three arguments; a hostile
    // whole seed makes each of them unusable, and the message names the first one it checks
    // ("benchCore(name, options, iterations): name (the first argument) must be a string …").
    { name: 'benchCore', cost: 'expensive', seeds: BENCH, rootNames: ['name', 'iterations'],
      call: (fn, arg) => fn(safeGet(arg, 'name'), safeGet(arg, 'options'), safeGet(arg, 'iterations')),
      contract: (r) => (typeof r === 'number' && r >= 0 ? null : `benchCore gives ${r}`) },
    { name: 'raceLine', cost: 'expensive', seeds: RACELINE },
    { name: 'planTiles', cost: 'expensive', seeds: TILES },
    { name: 'parkingScene', cost: 'cheap', seeds: PARKING_SCENES },
    { name: 'version', cost: 'cheap', seeds: [{ x: 1 }], call: (fn, arg) => fn(arg),
      contract: (r) => (typeof r === 'string' && /^\d+\.\d+\.\d+/.test(r) ? null : `version ${r}`) },
    // The fast path under the JS layer (src/wasm/fast.rs): the `…Fast` exports take no
    // argument and read the input area, which the campaign fills with the mutated numbers
    // first (NaN for anything else); whatever is there, they return an address or 0.
    ...FAST.map(([name, seed]) => ({
      name, cost: 'cheap', seeds: [{ input: seed }],
      call: (fn, arg) => { fillInput(api, safeGet(arg, 'input')); return fn(arg); },
      contract: addressContract,
    })),
    { name: 'fastInput', cost: 'cheap', seeds: [{ x: 1 }], call: (fn, arg) => fn(arg), contract: addressContract },
    { name: 'fastMemory', cost: 'cheap', seeds: [{ x: 1 }], call: (fn, arg) => fn(arg),
      contract: (r) => (r instanceof WebAssembly.Memory ? null : `fastMemory gives ${r}`) },
    // A label id, or anything else: its text, or null.
    { name: 'fastLabel', cost: 'cheap', seeds: [{ id: 0 }, { id: 3 }], call: (fn, arg) => fn(safeGet(arg, 'id')),
      contract: (r) => (r === null || typeof r === 'string' ? null : `fastLabel gives ${r}`) },
  ];
}

/** Seeds of the `…Fast` exports: their input areas (see src/wasm/fast.rs). */
const FAST = [
  ['dubinsPathFast', [0, 0, 0, 4, 4, 1.57, 1, 200]],
  ['dubinsAirplaneFast', [0, 0, 0, 0, 400, 300, 250, 3.14, 80, 20, 2, NaN, 0, 0, NaN, NaN, NaN, 200]],
  ['eta3SplineFast', [0, 0, 0, 0, 0, 0, 12, 5, 0.6, 0, 0, 0, 6, 13, 13, 0, 0, 0, 0, 200]],
  ['planVelocityFast', [10, 0, 0, 0, 0, 1, 1, 2, NaN, 200]],
];

/** The mutated numbers into the input area (NaN for what is not a number). */
function fillInput(api, values) {
  const m = new Float64Array(api.fastMemory().buffer);
  const at = api.fastInput() / 8;
  let n = 0;
  try {
    n = Array.isArray(values) ? Math.min(values.length, 64) : 0; // a revoked Proxy throws here
  } catch {
    n = 0;
  }
  for (let j = 0; j < 64; j++) {
    const v = j < n ? safeGet(values, j) : NaN;
    m[at + j] = typeof v === 'number' ? v : NaN;
  }
}

const addressContract = (r) => (Number.isInteger(r) && r >= 0 && r % 8 === 0 ? null : `gives ${r}, not an address or 0`);

const TRACKING = [
  { model: 'unicycle', reference: { kind: 'circle', radius: 5, speed: 1 }, method: 'convex', period: 0.1, duration: 5 },
  { model: 'trailer', reference: { kind: 'circle', radius: 8, speed: 1 }, method: 'iterative', period: 0.1, duration: 5, hitch: 1 },
  { model: 'unicycle', reference: { kind: 'bspline', points: [[0, 0], [4, 0], [6, 3], [4, 6], [0, 6], [-2, 3]], speed: 1 },
    method: 'samson', period: 0.05, duration: 4, noise: { kind: 'uniform', amplitude: [0.1, 0.1, 0.05], hold: 0.1, seed: 3 },
    initialOffset: { x: 0.2, y: -0.1, theta: 0.05 }, samples: 200 },
];

// The cheap race-line methods (the OCP takes seconds a call; its own tests cover it).
const RACELINE = [
  { track: { kind: 'ellipse' }, method: 'min-curvature', ds: 4 },
  { track: { kind: 'flower', width: 8 }, method: 'centerline', ds: 4, model: 'point-mass' },
];

const TILES = [
  { grid: { cols: 4, rows: 3, cellSize: 4, cells: Array(12).fill(1) }, start: { x: 2, y: 2, theta: 0, v: 1 },
    goal: { col: 3, row: 2 }, planner: 'rrt', maxNodes: 300, seed: 1 },
  { grid: { cols: 4, rows: 3, cellSize: 4, cells: [1, 1, 1, 1, 1, 0, 0, 1, 1, 1, 1, 1] }, start: { x: 2, y: 2, theta: 0, v: 1 },
    goal: { col: 3, row: 2 }, planner: 't-rrt', maxNodes: 300, seed: 2 },
];

const PARKING_SCENES = [
  { family: 'parallel', gap: 7.5 },
  { family: 'garage', width: 2.6, street: 6 },
  { family: 'perpendicular', bay: 2.6, startOffset: -6 },
];

const BENCH = [
  { name: 'dubinsPath', options: DUBINS[0], iterations: 10 },
  { name: 'eta3Spline', options: ETA3[0], iterations: 5 },
  { name: 'planVelocity', options: VELOCITY[1], iterations: 5 },
];

/** The README examples: their numbers must not change during and after the campaign. */
export const CANARY = {
  eta3Spline: ETA3[0],
  dubinsPath: DUBINS[0],
};
