// Time simulateTracking in headless Chromium: node scripts/bench-browser-tracking.mjs (after
// scripts/build.sh). A 40 s unicycle run (8000 RK4 steps, dt = 5 ms, 2001 samples as the page
// asks) on the §6.4 spline at the thesis's noise level, per method, and the trailer pushing;
// median ms per call (all cases warmed up first, then timed interleaved).
import { launch, openPage } from '../tests/e2e/harness.mjs';

const POINTS = [[-4, -2], [-3, -5], [0, -5.5], [3, -5], [4.2, -2], [2, 0.5], [2.5, 3.5], [4, 6.5], [1, 8], [-1.5, 6], [-4, 7], [-4.5, 3.5], [-2, 1]];
const base = {
  model: 'unicycle', reference: { kind: 'bspline', points: POINTS, speed: 1 }, period: 1, duration: 40, samples: 2001,
  noise: { kind: 'uniform', amplitude: [0.5, 0.5, 0.5], hold: 0.1, seed: 1 },
};
const CASES = Object.fromEntries(['convex', 'iterative', 'samson', 'feedforward'].map((m) => [`unicycle 40 s, ${m}`, { ...base, method: m }]));
CASES['trailer pushing 40 s, iterative'] = {
  ...base, model: 'trailer', direction: -1, method: 'iterative', noise: { kind: 'uniform', amplitude: [0.2, 0.2, 0.2, 0.2], hold: 0.1, seed: 1 },
};

const { base: url, context, close } = await launch();
try {
  const { page, problems } = await openPage(context, `${url}/`);
  const results = await page.evaluate(async (cases) => {
    const k = await import('/pkg/kinolab.js');
    await k.default();
    // V8 runs wasm on its baseline tier first and swaps in optimised code when the background
    // compilation is done (seconds on a loaded machine): warm every case up before timing any,
    // then time the cases interleaved, so that no case pays for the tier-up by its position.
    const entries = Object.entries(cases);
    for (let i = 0; i < 5; i++) for (const [, opts] of entries) k.simulateTracking(opts);
    const times = Object.fromEntries(entries.map(([label]) => [label, []]));
    for (let b = 0; b < 15; b++) {
      for (const [label, opts] of entries) {
        const t0 = performance.now();
        k.simulateTracking(opts);
        times[label].push(performance.now() - t0);
      }
    }
    const out = {};
    for (const [label, ts] of Object.entries(times)) {
      ts.sort((a, b) => a - b);
      out[label] = ts[Math.floor(ts.length / 2)];
    }
    return out;
  }, CASES);
  for (const [label, ms] of Object.entries(results)) console.log(`${label.padEnd(36)} ${ms.toFixed(2)} ms`);
  if (problems.length) console.error(problems.join('\n'));
} finally {
  await close();
}
