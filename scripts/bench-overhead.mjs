// The cost of the JS boundary: a full exported call minus the core work (`benchCore`, timed
// inside wasm), for results of up to 200 samples. Runs in Node, and with `--browser` also in
// headless Chromium. Needs pkg/ (bash scripts/build.sh).
//   node scripts/bench-overhead.mjs [--browser]
import { readFileSync } from 'node:fs';

import { CASES, measure } from '../www/bench/cases.js';

function print(where, results) {
  console.log(`\n${where}: µs per call (median of 15 batches)`);
  console.log(`${'call'.padEnd(30)} ${'full'.padStart(9)} ${'core'.padStart(9)} ${'boundary'.padStart(9)}`);
  for (const [label, r] of Object.entries(results)) {
    const f = (v) => (v === null ? '–' : v.toFixed(2)).padStart(9);
    console.log(`${label.padEnd(30)} ${f(r.full)} ${f(r.core)} ${f(r.overhead)}`);
  }
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const k = await import('../pkg/kinolab.js');
  k.initSync({ module: readFileSync(new URL('../pkg/kinolab_bg.wasm', import.meta.url)) });
  print(`Node ${process.version}`, measure(k, CASES));
  if (process.argv.includes('--browser')) {
    const { launch, openPage } = await import('../tests/e2e/harness.mjs');
    const { base, context, close } = await launch();
    try {
      const { page } = await openPage(context, `${base}/`);
      const results = await page.evaluate(async () => {
        const k = await import('/pkg/kinolab.js');
        await k.default();
        const { CASES, measure } = await import('/bench/cases.js');
        return measure(k, CASES);
      });
      print('Chromium', results);
    } finally {
      await close();
    }
  }
}
