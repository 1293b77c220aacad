// Time dubinsPath and dubinsAirplane per regime in headless Chromium (the wasm release build in
// pkg/; run scripts/build.sh first): node scripts/bench-browser-dubins.mjs
// Each case is called in a loop for ≥ 300 ms after a warm-up; the figure is µs per call,
// median of 5 runs. `samples: 2` isolates the planner from the sampling of the result.
import { launch, openPage } from '../tests/e2e/harness.mjs';

const P = Math.PI;
const air = (goal, extra = {}) => ({ start: { x: 0, y: 0, z: 0, theta: 0 }, goal, radius: 1, speed: 1, climbRate: 1, ...extra });
// spec §4.2 cases 1 (low), 2 (medium), 13 (medium-gap), 7 (high), as in benches/dubins.rs
const cases = [
  ['dubinsPath (samples 2)', 'dubinsPath', { start: { x: 0, y: 0, theta: 0.3 }, goal: { x: 4, y: -2.5, theta: 2 }, radius: 1, samples: 2 }],
  ['dubinsPath (samples 200)', 'dubinsPath', { start: { x: 0, y: 0, theta: 0.3 }, goal: { x: 4, y: -2.5, theta: 2 }, radius: 1 }],
  ['airplane low', 'dubinsAirplane', air({ x: 4, y: 4, z: 3, theta: P / 2 }, { samples: 2 })],
  ['airplane medium (smoothest)', 'dubinsAirplane', air({ x: 4, y: 4, z: 7, theta: P / 2 }, { samples: 2 })],
  ['airplane medium (first)', 'dubinsAirplane', air({ x: 4, y: 4, z: 7, theta: P / 2 }, { samples: 2, medium: 'first' })],
  ['airplane medium (prefer F1-L)', 'dubinsAirplane', air({ x: 4, y: 4, z: 7, theta: P / 2 }, { samples: 2, prefer: 'F1-L' })],
  // a drag step: the previous result (z = 7, smoothest: an F4 path) warm-starts z = 7.01
  ['airplane medium (warm start, drag)', 'dubinsAirplane', null],
  ['airplane medium-gap', 'dubinsAirplane', air({ x: 2, y: 0, z: 3, theta: 0 }, { samples: 2 })],
  ['airplane high (single)', 'dubinsAirplane', air({ x: 0, y: 3, z: 30, theta: P }, { samples: 2 })],
  ['airplane high (owen)', 'dubinsAirplane', air({ x: 0, y: 3, z: 30, theta: P }, { samples: 2, helix: 'owen' })],
  ['airplane low (samples 400)', 'dubinsAirplane', air({ x: 4, y: 4, z: 3, theta: P / 2 })],
  ['airplane high owen (samples 400)', 'dubinsAirplane', air({ x: 0, y: 3, z: 30, theta: P }, { helix: 'owen' })],
];

const { base, context, close } = await launch();
try {
  const { page, problems } = await openPage(context, `${base}/demos/airplane/`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 15000 });
  const rows = await page.evaluate(async (cases) => {
    const m = await import('/pkg/kinolab.js');
    await m.default();
    const out = [];
    for (let [name, fn, opts] of cases) {
      const f = m[fn];
      if (!opts) {
        const base = { start: { x: 0, y: 0, z: 0, theta: 0 }, goal: { x: 4, y: 4, z: 7, theta: Math.PI / 2 }, radius: 1, speed: 1, climbRate: 1, samples: 2 };
        const prev = f(base);
        opts = { ...base, goal: { ...base.goal, z: 7.01 }, prefer: prev.family, warmStart: prev.familyParameter };
      }
      for (let i = 0; i < 200; i++) f(opts); // warm-up
      const runs = [];
      for (let r = 0; r < 5; r++) {
        let n = 0;
        const t0 = performance.now();
        let t1 = t0;
        while (t1 - t0 < 300) {
          for (let i = 0; i < 50; i++) f(opts);
          n += 50;
          t1 = performance.now();
        }
        runs.push(((t1 - t0) * 1000) / n);
      }
      runs.sort((a, b) => a - b);
      out.push([name, runs[2], f(opts).regime ?? f(opts).word]);
    }
    return out;
  }, cases);
  const ua = await page.evaluate(() => navigator.userAgent.match(/Chrom\S+/)?.[0] ?? navigator.userAgent);
  console.log(`Chromium: ${ua}`);
  for (const [name, us, what] of rows) console.log(`${name.padEnd(36)} ${us.toFixed(2).padStart(9)} µs/call   (${what})`);
  if (problems.length) console.error(problems.join('\n'));
} finally {
  await close();
}
