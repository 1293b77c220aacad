// End-to-end: the race-line page loads the thesis ellipse, solves the OCP in its worker with the
// progress bar moving, then a dragged centre-line point changes the track, the fast lines
// follow, and the OCP re-solves; no console errors.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const solved = (page, count) => page.waitForFunction((n) => window.kinolab.solveCount >= n && !window.kinolab.busy, count, { timeout: 60000 });
const snapshot = (page) => page.evaluate(() => {
  const k = window.kinolab;
  const t = (r) => (r ? r.time : null);
  return {
    ocp: t(k.results.ocp), minCurvature: t(k.results.minCurvature), centerline: t(k.results.centerline),
    ocpIterations: k.results.ocp?.iterations, status: k.results.ocp?.status,
    log: k.progressLog.map((p) => p.iteration), progress: k.progress,
    trackLength: k.results.centerline?.trackLength, custom: k.state.custom,
    maxN: k.results.ocp ? Math.max(...Array.from(k.results.ocp.n, Math.abs)) : null,
  };
});

test('race-line page: solve the ellipse, drag a centre-line point, re-solve', async () => {
  const { page, problems } = await openPage(env.context, `${env.base}/demos/raceline/`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 20000 });
  // The first solve starts on load; cancel it once it has reported an SCP iteration (the worker
  // stops, the page says so, nothing is counted), then solve again with the button.
  await page.waitForFunction(() => window.kinolab.progressLog.length >= 1, null, { timeout: 60000 });
  await page.getByRole('button', { name: 'Cancel' }).click();
  assert.equal(await page.evaluate(() => window.kinolab.busy), false);
  assert.equal(await page.locator('#solveStatus').textContent(), 'cancelled');
  assert.equal(await page.evaluate(() => window.kinolab.solveCount), 0, 'a cancelled solve is not counted');
  assert.equal(await page.evaluate(() => window.kinolab.results.ocp), null, 'no optimal line yet');
  await page.getByRole('button', { name: 'Solve OCP' }).click();
  // Progress is shown while the worker iterates.
  await page.waitForFunction(() => window.kinolab.progressLog.length >= 2 || window.kinolab.solveCount >= 1, null, { timeout: 60000 });
  await solved(page, 1);
  const a = await snapshot(page);
  // Spec §4.4: the linear bicycle on the 45 × 95 ellipse, 18.058 s (ds 1); ds 2 within 0.2 %.
  assert.ok(Math.abs(a.ocp - 18.058) / 18.058 < 2e-3, `T_OCP ${a.ocp}`);
  assert.equal(a.status, 'converged');
  assert.ok(Math.abs(a.trackLength - 453.963) < 1e-3);
  // I5: OCP ≤ min-curvature + FB ≤ centre line + FB (spec 18.06 < 18.25 < 18.71).
  assert.ok(a.ocp <= a.minCurvature && a.minCurvature <= a.centerline, JSON.stringify(a));
  assert.ok(a.maxN <= 5 + 1e-6);
  // The progress bar moved through every SCP iteration.
  assert.deepEqual(a.log, Array.from({ length: a.ocpIterations }, (_, i) => i + 1));
  assert.equal(a.progress.value, a.progress.max);
  assert.match(await page.locator('table.compare').textContent(), new RegExp(a.ocp.toFixed(3)));

  // Drag the top point (index 4, at (0, 95)) 10 m further up: the end bend gets tighter.
  const [px, py] = await page.evaluate(() => window.kinolab.pointClient(4));
  const scale = await page.evaluate(() => window.kinolab.view.scale);
  await page.mouse.move(px, py);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(px, py - i * scale);
  await page.mouse.up();
  const b0 = await snapshot(page);
  assert.ok(b0.custom && Math.abs(b0.custom[4][1] - 105) < 0.5 && Math.abs(b0.custom[4][0]) < 0.5, JSON.stringify(b0.custom?.[4]));
  assert.ok(b0.trackLength > a.trackLength + 5, `track length ${b0.trackLength}`);
  assert.notEqual(b0.minCurvature, a.minCurvature, 'the minimum-curvature line followed the drag');
  await solved(page, 2);
  const b = await snapshot(page);
  assert.ok(b.log.length >= 2 && b.log[0] === 1, `progress ${JSON.stringify(b.log)}`);
  assert.ok(Number.isFinite(b.ocp) && b.ocp !== a.ocp, `re-solved: ${b.ocp}`);
  assert.ok(b.ocp <= b.minCurvature && b.minCurvature <= b.centerline, JSON.stringify(b));
  assert.equal(await page.locator('#error').isHidden(), true);

  assert.deepEqual(problems, []);
});
