// Browser timings of the parking planner in Chromium (main thread, release wasm):
// `node scripts/bench-browser-parking.mjs` after `bash scripts/build.sh`.
// Cold search per preset (and the three-point turn between kerbs 8 m apart), and a warm-started re-plan after a 0.2 m drag of the start pose.
import { launch, openPage } from '../tests/e2e/harness.mjs';

const { base, context, close } = await launch();
try {
  const { page } = await openPage(context, `${base}/demos/parking/`);
  await page.waitForSelector('body[data-ready="true"]');
  const rows = await page.evaluate(async () => {
    const { ready, wasm } = await import('/lib/kinolab.js');
    await ready;
    const out = [];
    const cases = [...wasm.parkingPresets(), { ...wasm.parkingScene({ family: 'three-point-turn', street: 8 }), id: 'three-point-turn-8m' }];
    for (const p of cases) {
      let t0 = performance.now();
      const cold = wasm.planParking(p.options);
      const coldMs = performance.now() - t0;
      const opts = { ...p.options, start: { ...p.options.start, x: p.options.start.x + 0.2 }, warmStart: cold.warmStart };
      const n = 20;
      let warmCount = 0;
      t0 = performance.now();
      for (let i = 0; i < n; i++) warmCount += wasm.planParking(opts).warmStarted ? 1 : 0;
      const warmMs = (performance.now() - t0) / n;
      out.push({ id: p.id, sequence: cold.sequence, coldMs, coldEvals: cold.evaluations, warmMs, warmCount, n });
    }
    return out;
  });
  for (const r of rows) {
    console.log(`${r.id.padEnd(20)} ${r.sequence.padEnd(6)} cold ${r.coldMs.toFixed(0).padStart(6)} ms (${r.coldEvals} evals)   warm re-plan ${r.warmMs.toFixed(1).padStart(6)} ms (${r.warmCount}/${r.n} warm)`);
  }
} finally {
  await close();
}
