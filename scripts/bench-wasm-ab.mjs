// Compare two builds of the wasm module (e.g. before/after a size change) on the heavy planners,
// in one Node process (V8, as Chromium), interleaved, by CPU time, so that a loaded machine
// inflates both alike:
//   node --no-liftoff scripts/bench-wasm-ab.mjs A.wasm B.wasm [rounds] [case filter]   (TurboFan only: no tier-up noise)
// Both modules must come from the same sources' wasm-bindgen glue (pkg/kinolab.js). Prints, per
// case, the best CPU time per call of each and the ratio B/A, then the geometric mean.
import { readFileSync } from 'node:fs';
import { cpuUsage } from 'node:process';

const [fileA, fileB, roundsArg, only] = process.argv.slice(2);
if (!fileB) {
  console.error('usage: node scripts/bench-wasm-ab.mjs A.wasm B.wasm [rounds]');
  process.exit(2);
}
const rounds = Number(roundsArg ?? 5);
const glue = new URL('../pkg/kinolab.js', import.meta.url).href;
const load = async (file, tag) => {
  const k = await import(`${glue}?${tag}`);
  k.initSync({ module: readFileSync(file) });
  return k;
};
const A = await load(fileA, 'a');
const B = await load(fileB, 'b');

const BEX1 = { distance: 2, v0: 0, a0: 0, vf: 0, af: 0, jMax: 0.5, aMax: 0.5, vMax: 0.65 };
const POINTS = [[-4, -2], [-3, -5], [0, -5.5], [3, -5], [4.2, -2], [2, 0.5], [2.5, 3.5], [4, 6.5], [1, 8], [-1.5, 6], [-4, 7], [-4.5, 3.5], [-2, 1]];
const track = { model: 'unicycle', reference: { kind: 'bspline', points: POINTS, speed: 1 }, period: 1, duration: 40, samples: 2001, noise: { kind: 'uniform', amplitude: [0.5, 0.5, 0.5], hold: 0.1, seed: 1 } };
const preset = A.parkingPresets().find((p) => p.id === 'parallel-two-cars') ?? A.parkingPresets()[0];
const CASES = [
  // [label, (k) => call, calls per sample]
  ['velocity exact bounded, 2 samples', (k) => k.planVelocity({ ...BEX1, samples: 2 }), 2000],
  ['velocity exact jerk-only, 500 samples', (k) => k.planVelocity({ distance: 3.25, v0: 0, a0: 0, vf: 2.25, af: 1.5, jMax: 0.5 }), 200],
  ['velocity lp N = 100 search', (k) => k.planVelocity({ ...BEX1, method: 'lp', steps: 100, samples: 2 }), 1],
  ['raceLine min-curvature + FB, ellipse', (k) => k.raceLine({ track: { kind: 'ellipse' }, method: 'min-curvature' }), 3],
  ['raceLine OCP point mass, ellipse, ds 4', (k) => k.raceLine({ track: { kind: 'ellipse' }, model: 'point-mass', ds: 4 }), 1],
  [`planParking ${preset.id} cold`, (k) => k.planParking(preset.options), 1],
  ['planTiles two-tile corridor', (k) => k.planTiles({ grid: { cols: 3, rows: 1, cellSize: 4, cells: [2, 2, 2] }, start: { x: 2, y: 2, theta: 0, v: 1 }, goal: { col: 2, row: 0 }, H: 1 }), 2],
  ['simulateTracking unicycle convex', (k) => k.simulateTracking({ ...track, method: 'convex' }), 2],
  ['simulateTracking unicycle iterative', (k) => k.simulateTracking({ ...track, method: 'iterative' }), 2],
];

const cpu = (f, n) => {
  const t0 = cpuUsage();
  for (let i = 0; i < n; i++) f();
  const d = cpuUsage(t0);
  return (d.user + d.system) / 1000 / n; // ms per call
};
// The minimum: interference from other processes only ever adds time.
const best = (v) => Math.min(...v);
let logSum = 0;
console.log(`${'case'.padEnd(42)} ${'A ms'.padStart(10)} ${'B ms'.padStart(10)}   B/A   (CPU time per call, best of ${rounds} interleaved rounds)`);
const cases = CASES.filter(([label]) => !only || label.includes(only));
for (const [label, call, n] of cases) {
  call(A); call(B); // warm up (and compile)
  const ta = [], tb = [];
  for (let r = 0; r < rounds; r++) {
    if (r % 2) { tb.push(cpu(() => call(B), n)); ta.push(cpu(() => call(A), n)); }
    else { ta.push(cpu(() => call(A), n)); tb.push(cpu(() => call(B), n)); }
  }
  const a = best(ta), b = best(tb);
  logSum += Math.log(b / a);
  console.log(`${label.padEnd(42)} ${a.toFixed(3).padStart(10)} ${b.toFixed(3).padStart(10)}  ${(b / a).toFixed(3)}`);
}
console.log(`geometric mean B/A: ${Math.exp(logSum / cases.length).toFixed(3)}`);
