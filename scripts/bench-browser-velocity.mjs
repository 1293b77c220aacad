// Time planVelocity in headless Chromium: node scripts/bench-browser-velocity.mjs
// (needs pkg/: bash scripts/build.sh). Prints the median time per call over several batches.
import { launch, openPage } from '../tests/e2e/harness.mjs';

const EX1 = { distance: 3.25, v0: 0, a0: 0, vf: 2.25, af: 1.5, jMax: 0.5 };
const BEX1 = { distance: 2, v0: 0, a0: 0, vf: 0, af: 0, jMax: 0.5, aMax: 0.5, vMax: 0.65 };
const AGV = { distance: 19.117523, v0: 1, a0: -1, vf: 3, af: 0, jMax: 0.5, aMax: 1, vMax: 3, vMin: 0 };
// [label, options, calls per batch]
const CASES = [
  ['exact, jerk only (Ex 1), 2 samples', { ...EX1, samples: 2 }, 2000],
  ['exact, jerk only (Ex 1), 500 samples', EX1, 500],
  ['exact, E5 counter-example, 2 samples', { distance: 0.1, v0: 3, a0: -1.5, vf: -2.5, af: -1, jMax: 0.25, samples: 2 }, 2000],
  ['exact, bounded (Ex 1), 2 samples', { ...BEX1, samples: 2 }, 2000],
  ['exact, bounded (Ex 1), 500 samples', BEX1, 500],
  ['exact, bounded (AGV), 2 samples', { ...AGV, samples: 2 }, 2000],
  ['lp, N = 100 search (Ex 1)', { ...BEX1, method: 'lp', steps: 100, samples: 2 }, 2],
  ['lp, N = 200 search (Ex 1)', { ...BEX1, method: 'lp', steps: 200, samples: 2 }, 1],
  ['lp, Ts = 0.05 search (Ex 1)', { ...BEX1, method: 'lp', ts: 0.05, samples: 2 }, 2],
];

const { base, context, close } = await launch();
try {
  const { page, problems } = await openPage(context, `${base}/`);
  const results = await page.evaluate(async (cases) => {
    const k = await import('/pkg/kinolab.js');
    await k.default();
    const out = [];
    for (const [label, opts, n] of cases) {
      let lps = 0;
      for (let i = 0; i < Math.min(n, 100); i++) lps = k.planVelocity(opts).lp?.calls.length ?? 0; // warm up
      const batches = [];
      for (let b = 0; b < 7; b++) {
        const t0 = performance.now();
        for (let i = 0; i < n; i++) k.planVelocity(opts);
        batches.push(((performance.now() - t0) / n) * 1000);
      }
      batches.sort((a, b) => a - b);
      out.push([label, batches[3], lps]);
    }
    return out;
  }, CASES);
  for (const [label, us, lps] of results) {
    const t = us >= 1000 ? `${(us / 1000).toFixed(2)} ms` : `${us.toFixed(2)} µs`;
    console.log(`${label.padEnd(42)} ${t.padStart(12)}${lps ? `  (${lps} LPs, ${(us / 1000 / lps).toFixed(2)} ms per LP)` : ''}`);
  }
  if (problems.length) console.error(problems.join('\n'));
} finally {
  await close();
}
