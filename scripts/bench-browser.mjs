// Time exported kinolab calls in headless Chromium: node scripts/bench-browser.mjs
// (needs pkg/: bash scripts/build.sh). Prints the median µs per call over several batches.
import { launch, openPage } from '../tests/e2e/harness.mjs';

const CASES = {
  'eta3Spline, 1000 samples': ['eta3Spline', {
    start: { x: 1, y: 2, theta: 0.3, kappa: 0.1, dkappa: -0.05 },
    end: { x: 8, y: 5, theta: 1.2, kappa: -0.2, dkappa: 0.02 }, eta: [6, 7, 1, -2, 3, -4], samples: 1000 }],
  'eta3Spline, 200 samples (the demo)': ['eta3Spline', {
    start: { x: 0, y: 0, theta: 0 }, end: { x: 12, y: 5, theta: 0.6 }, eta: [13, 13, 0, 0, 0, 0], samples: 200 }],
  'eta4Spline, 1000 samples': ['eta4Spline', {
    start: { x: 0, y: 0, theta: 2.356, kappa: 0.1, dkappa: -0.02, ddkappa: 0.01 },
    end: { x: -12, y: 14, theta: 1.2, kappa: -0.05, dkappa: 0.01, ddkappa: -0.02 }, eta: [15, 15, 0, 0, 0, 0, 0, 0], samples: 1000 }],
};

const { base, context, close } = await launch();
try {
  const { page, problems } = await openPage(context, `${base}/`);
  const results = await page.evaluate(async (cases) => {
    const k = await import('/pkg/kinolab.js');
    await k.default();
    const out = {};
    for (const [label, [fn, opts]] of Object.entries(cases)) {
      const f = k[fn];
      for (let i = 0; i < 200; i++) f(opts); // warm up
      const batches = [];
      for (let b = 0; b < 15; b++) {
        const n = 200, t0 = performance.now();
        for (let i = 0; i < n; i++) f(opts);
        batches.push(((performance.now() - t0) / n) * 1000);
      }
      batches.sort((a, b) => a - b);
      out[label] = batches[Math.floor(batches.length / 2)];
    }
    return out;
  }, CASES);
  for (const [label, us] of Object.entries(results)) console.log(`${label.padEnd(40)} ${us.toFixed(1)} µs`);
  if (problems.length) console.error(problems.join('\n'));
} finally {
  await close();
}
