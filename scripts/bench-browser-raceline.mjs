// Time raceLine in headless Chromium: node scripts/bench-browser-raceline.mjs (after scripts/build.sh).
// The OCP cases run a few times each; the live pair (minimum-curvature line + FB) loops for a
// second. Targets (issue #12): ≤ 10 s per OCP, ≤ 100 ms for min-curvature + FB.
import { launch, openPage } from '../tests/e2e/harness.mjs';

const { base, context, close } = await launch();
try {
  const { page, problems } = await openPage(context, `${base}/demos/raceline/`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 30000 });
  await page.evaluate(() => window.kinolab.cancel());
  const results = await page.evaluate(async () => {
    const { wasm } = await import('/lib/kinolab.js');
    const out = {};
    const live = {
      'min-curvature + FB, ellipse, ds 2': { track: { kind: 'ellipse' }, method: 'min-curvature' },
      'min-curvature + FB, flower, ds 2': { track: { kind: 'flower' }, method: 'min-curvature' },
      'centre line + FB, flower, ds 2': { track: { kind: 'flower' }, method: 'centerline' },
    };
    for (const [name, opts] of Object.entries(live)) {
      wasm.raceLine(opts);
      let n = 0;
      const t0 = performance.now();
      let t1 = t0;
      while (t1 - t0 < 1000) { wasm.raceLine(opts); n++; t1 = performance.now(); }
      out[name] = { ms: (t1 - t0) / n, runs: n };
    }
    const ocp = {
      'OCP bicycle, ellipse 1 lap, ds 2': { track: { kind: 'ellipse' }, ds: 2 },
      'OCP bicycle, ellipse 1 lap, ds 1': { track: { kind: 'ellipse' }, ds: 1 },
      'OCP point mass, ellipse 1 lap, ds 4': { track: { kind: 'ellipse' }, model: 'point-mass', ds: 4 },
      'OCP bicycle, flower 1 lap, ds 2': { track: { kind: 'flower' }, ds: 2 },
    };
    for (const [name, opts] of Object.entries(ocp)) {
      const runs = 2;
      let r;
      const t0 = performance.now();
      for (let i = 0; i < runs; i++) r = wasm.raceLine(opts);
      out[name] = { ms: (performance.now() - t0) / runs, runs, time: r.time, iterations: r.iterations };
    }
    return out;
  });
  for (const [name, r] of Object.entries(results)) {
    const extra = r.time ? `  T = ${r.time.toFixed(3)} s, ${r.iterations} SCP iterations` : '';
    console.log(`${r.ms.toFixed(1).padStart(10)} ms  ${name} (${r.runs} runs)${extra}`);
  }
  if (problems.length) console.error(problems.join('\n'));
} finally {
  await close();
}
