// Time planTiles in headless Chromium: node scripts/bench-browser-tiles.mjs (needs pkg/:
// bash scripts/build.sh). A whole plan on the 24×24 maze (target ≤ 1 s), with the estimate and with
// exact pricing, and a one-tile corridor.
// Prints the median over 5 runs.
import { launch, openPage } from '../tests/e2e/harness.mjs';

const { base, context, close } = await launch();
try {
  const { page, problems } = await openPage(context, `${base}/demos/tiles/`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 30000 });
  const results = await page.evaluate(async () => {
    const k = await import('/pkg/kinolab.js');
    await k.default();
    window.kinolab.setPreset('maze');
    window.kinolab.cancel(); // the page's own plan of the preset (in its worker) is not timed
    const maze = { ...window.kinolab.world(), H: 4 };
    const corridor = { grid: { cols: 3, rows: 1, cellSize: 4, cells: [2, 2, 2] }, start: { x: 2, y: 2, theta: 0, v: 1 }, goal: { col: 2, row: 0 }, H: 1 };
    const out = [];
    for (const [label, opts] of [['whole plan, 24×24 maze, H = 4', maze], ['the same, exact pricing', { ...maze, pricing: 'exact' }], ['two-tile corridor', corridor]]) {
      const times = [];
      let cost = 0;
      for (let i = 0; i < 5; i++) {
        const t0 = performance.now();
        cost = k.planTiles(opts).cost;
        times.push(performance.now() - t0);
      }
      times.sort((a, b) => a - b);
      out.push([label, times[2], cost]);
    }
    return out;
  });
  for (const [label, ms, cost] of results) console.log(`${label.padEnd(36)} ${ms.toFixed(1).padStart(9)} ms   (cost ${cost.toFixed(3)})`);
  if (problems.length) console.log(problems.join('\n'));
} finally {
  await close();
}
