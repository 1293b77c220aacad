// Time the truck-and-trailer calls in headless Chromium (after scripts/build.sh):
//   node scripts/bench-browser-trailer.mjs
// Reports µs (or ms) per call: eta4Spline with 1000 samples, planTrailer evaluations, and each
// thesis optimisation from the naive start, and the obstacle scene.
import { launch, openPage } from '../tests/e2e/harness.mjs';

const { base, context, close } = await launch();
try {
  const { page, problems } = await openPage(context, `${base}/demos/trailer/`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 20000 });
  const rows = await page.evaluate(async () => {
    const wasm = await import('/pkg/kinolab.js');
    const PI = Math.PI;
    const base = {
      truck: { d0: 3, d1: 4 },
      start: { x: 18, y: 3, theta0: PI / 2, theta1: 3 * PI / 4, delta: PI / 12 },
      goal: { x: 0, y: 0, theta0: PI, theta1: PI, delta: 0 },
    };
    const time = (label, n, fn) => {
      fn();
      const t0 = performance.now();
      for (let i = 0; i < n; i++) fn();
      const us = ((performance.now() - t0) / n) * 1000;
      return { label, n, us };
    };
    const dk = (Math.tan(PI / 12) / 3 + Math.sin(PI / 4) / 4) / (4 * Math.cos(PI / 4) ** 3);
    const eta4 = {
      start: { x: 18, y: 3, theta: 3 * PI / 4, kappa: -0.25, dkappa: dk, ddkappa: -0.0783 },
      end: { x: 0, y: 0, theta: PI, ddkappa: -0.124 },
      eta: [35.14, 22.73, 70.40, -0.5326, -1367, -17.42, 7013, 214.6],
      samples: 1000,
    };
    const params = { ddkappaA: -0.0353, ddkappaB: -0.0825, eta: [30.33, 17.31] };
    const out = [
      time('eta4Spline, 1000 samples', 500, () => wasm.eta4Spline(eta4)),
      time('planTrailer evaluate, 300 samples', 500, () => wasm.planTrailer({ ...base, params })),
      time('planTrailer evaluate + open-loop check', 100, () => wasm.planTrailer({ ...base, params, simulate: true })),
    ];
    const problems = {
      '(2.84)': { objective: { steer: 1, length: 0 }, parameters: 'full' },
      '(2.86)': { objective: { steer: 1, length: 0 }, parameters: 'simple' },
      '(2.87)': { objective: { steer: 0.95, length: 0.05 }, parameters: 'full' },
      '(2.88)': { objective: { steer: 0.95, length: 0.05 }, parameters: 'simple' },
    };
    for (const [name, p] of Object.entries(problems)) {
      let r;
      const row = time(`planTrailer optimise ${name}`, 3, () => { r = wasm.planTrailer({ ...base, ...p, optimize: true }); });
      row.extra = `δ_max ${r.deltaMax.toFixed(5)}, J ${r.cost.toFixed(5)}, ${r.optimizer.evaluations} evaluations`;
      out.push(row);
    }
    const obstacles = [[[7.97, 5.87], [9.97, 5.87], [9.97, 7.87], [7.97, 7.87]]];
    out.push(time('planTrailer evaluate + collision check', 200, () => wasm.planTrailer({ ...base, params, obstacles })));
    let r;
    const row = time('planTrailer optimise (2.86) among a box', 3, () => { r = wasm.planTrailer({ ...base, ...problems['(2.86)'], obstacles, optimize: true }); });
    row.extra = `δ_max ${r.deltaMax.toFixed(5)}, clearance ${r.clearance.toFixed(3)} m, ${r.optimizer.evaluations} evaluations`;
    out.push(row);
    return out;
  });
  for (const r of rows) {
    const t = r.us >= 1000 ? `${(r.us / 1000).toFixed(1)} ms` : `${r.us.toFixed(1)} µs`;
    console.log(`${r.label.padEnd(42)} ${t.padStart(10)}  (${r.n} calls)${r.extra ? '  ' + r.extra : ''}`);
  }
  if (problems.length) console.error(problems.join('\n'));
} finally {
  await close();
}
