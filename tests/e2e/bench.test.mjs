// The benchmark page: every exported planner is timed in the browser and the table shows it.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage } from './harness.mjs';

test('the benchmark page times every planner, with and without the JS layer', async () => {
  const { base, context, close } = await launch();
  try {
    const { page, problems } = await openPage(context, `${base}/bench/?quick`);
    await page.click('#run');
    await page.waitForFunction(() => window.kinolab && window.kinolab.done, null, { timeout: 60_000 });
    const rows = await page.$$eval('#results tbody tr', (trs) => trs.map((tr) => [...tr.children].map((td) => td.textContent)));
    const results = await page.evaluate(() => window.kinolab.results);
    assert.ok(rows.length >= 10, `${rows.length} rows`);
    for (const [label, r] of Object.entries(results)) {
      assert.ok(Number.isFinite(r.full) && r.full > 0, `${label}: raw ${r.full}`);
      assert.ok(Number.isFinite(r.layer) && r.layer > 0, `${label}: layer ${r.layer}`);
      if (r.core !== null) {
        // ≥ 0: a browser's coarse clock can round a short quick-mode batch down to 0.
        assert.ok(Number.isFinite(r.core) && r.core >= 0, `${label}: core ${r.core}`);
      }
    }
    for (const name of ['planVelocity', 'dubinsPath', 'dubinsAirplane', 'eta3Spline', 'eta4Spline', 'agvInversion', 'planTrailer', 'planParking']) {
      assert.ok(rows.some(([label]) => label.startsWith(name)), `a row for ${name}`);
    }
    assert.deepEqual(problems, []);
  } finally {
    await close();
  }
});
