// Time agvInversion in headless Chromium: node scripts/bench-browser-agv.mjs (after scripts/build.sh).
// Loops many calls inside page.evaluate and reports µs per call.
import { launch, openPage } from '../tests/e2e/harness.mjs';

const { base, context, close } = await launch();
try {
  const { page, problems } = await openPage(context, `${base}/demos/agv/`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 20000 });
  const results = await page.evaluate(async () => {
    const { wasm } = await import('/lib/kinolab.js');
    const d = Math.hypot(16, 8);
    const thesis = {
      start: { x: 0, y: 0, theta: 0, v: 1, a: -1, delta: 0, deltaRate: 0 },
      end: { x: 16, y: 8, theta: 0, v: 3, a: 0, delta: 0, deltaRate: 0 },
      wheelbase: 1.1, vMax: 3, aMax: 1, jMax: 0.5, eta: [d, d],
    };
    const cases = {
      'agvInversion thesis (400 time + 2×200 path samples, the page call)': thesis,
      'agvInversion thesis, samples 2, pathSamples 2 (solve only)': { ...thesis, samples: 2, pathSamples: 2 },
      'agvInversion thesis + simulate (4000 RK4 steps)': { ...thesis, simulate: true },
    };
    const out = {};
    for (const [name, opts] of Object.entries(cases)) {
      for (let i = 0; i < 20; i++) wasm.agvInversion(opts); // warm up
      let n = 0;
      const t0 = performance.now();
      let t1 = t0;
      while (t1 - t0 < 1500) {
        for (let i = 0; i < 10; i++) wasm.agvInversion(opts);
        n += 10;
        t1 = performance.now();
      }
      out[name] = ((t1 - t0) * 1000) / n;
    }
    return out;
  });
  for (const [name, us] of Object.entries(results)) console.log(`${us.toFixed(1).padStart(10)} µs  ${name}`);
  if (problems.length) console.error(problems.join('\n'));
} finally {
  await close();
}
