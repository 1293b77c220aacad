// The cost of the JS boundary: a full exported call minus the core work (`benchCore`, timed
// inside wasm), for results of up to 200 samples: through the raw export, through the JS layer
// (pkg/index.js, whose fast path passes numbers), and through a planner kept with
// `{ reuse: true }` (each result written into the last). Runs in Node, and with `--browser` also in
// headless Chromium. Needs pkg/ (bash scripts/build.sh).
//   node scripts/bench-overhead.mjs [--browser]
import { readFileSync } from 'node:fs';

import { CASES, measure } from '../www/bench/cases.js';

function print(where, results) {
  console.log(`\n${where}: µs per call (median of 15 batches); boundary = the call minus the core`);
  const cols = ['raw', 'layer', 'reuse', 'core', 'bnd raw', 'bnd layer', 'bnd reuse'];
  console.log(`${'call'.padEnd(30)} ${cols.map((c) => c.padStart(9)).join(' ')}`);
  for (const [label, r] of Object.entries(results)) {
    const f = (v) => (v === null ? '–' : v.toFixed(2)).padStart(9);
    console.log(`${label.padEnd(30)} ${[r.full, r.layer, r.reuse, r.core, r.overhead, r.layerOverhead, r.reuseOverhead].map(f).join(' ')}`);
  }
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const layer = await import('../pkg/index.js');
  await layer.load(readFileSync(new URL('../pkg/kinolab_bg.wasm', import.meta.url)));
  const k = layer.raw;
  const opts = { layer: (name, o) => layer[name](o), planner: layer.planner };
  print(`Node ${process.version}`, measure(k, CASES, opts));
  if (process.argv.includes('--browser')) {
    const { launch, openPage } = await import('../tests/e2e/harness.mjs');
    const { base, context, close } = await launch();
    try {
      const { page } = await openPage(context, `${base}/`);
      const results = await page.evaluate(async () => {
        const layer = await import('/pkg/index.js');
        await layer.load();
        const { CASES, measure } = await import('/bench/cases.js');
        return measure(layer.raw, CASES, { layer: (name, o) => layer[name](o), planner: layer.planner });
      });
      print('Chromium', results);
    } finally {
      await close();
    }
  }
}
