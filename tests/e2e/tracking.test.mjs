// End-to-end: the tracking page loads the thesis §4.1.4 preset (Method A vs Samson on the same
// noise), dragging a control point re-simulates (reference, error plot and table change),
// switching the primary method and pressing "kick now" update the plots; the trailer-pushing
// preset shows finite numbers and no stale bounds; no console errors.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const snapshot = (page) => page.evaluate(() => {
  const k = window.kinolab;
  const [a, b] = k.results;
  return {
    version: k.version,
    maxA: a.maxError,
    maxB: b ? b.maxError : null,
    jumpA: a.maxInputJump.omega,
    jumpB: b ? b.maxInputJump.omega : null,
    refX: Array.from(a.reference.x.slice(0, 400)),
    err: Array.from(k.plotData('error')[1]),
    omega: Array.from(k.plotData('omega')[1]),
    point: k.state.points[3].slice(),
    table: document.querySelector('#summary').textContent,
    bounds: document.querySelector('dl.readout').textContent,
    kicks: k.state.kicks.length,
  };
});

const settled = (page, after) => page.waitForFunction((v) => window.kinolab.version > v && !window.kinolab.busy, after, { timeout: 20000 });
const differs = (p, q) => p.length !== q.length || p.some((x, i) => Math.abs(x - q[i]) > 1e-9);

test('tracking page: drag a control point, switch method, kick; no console problems', async () => {
  const { page, problems } = await openPage(env.context, `${env.base}/demos/tracking/`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 20000 });
  await settled(page, 0);
  const a = await snapshot(page);
  // Thesis noise level: A's inputs are continuous, Samson's (sampled observer) jump (spec §8 items 12, 23).
  assert.ok(a.jumpA < 1e-9, `A jump ${a.jumpA}`);
  assert.ok(a.jumpB > 1e-3, `Samson jump ${a.jumpB}`);
  assert.ok(a.maxA > 0.1 && a.maxA < 1.5 && a.maxB > 0.1 && a.maxB < 1.5, `${a.maxA} ${a.maxB}`);
  assert.equal(a.err.length, 2001);
  assert.match(a.table, /A: convex replanning/);
  assert.match(a.bounds, /not valid/, 'K Nθ T = 1.61 at the thesis parameters');

  // Drag control point 3 by 60 px right and 40 px down.
  const [x0, y0] = await page.evaluate(() => window.kinolab.pointClient(3));
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(x0 + 7.5 * i, y0 + 5 * i);
  await page.mouse.up();
  await settled(page, a.version);
  const b = await snapshot(page);
  assert.ok(b.point[0] > a.point[0] + 0.5 && b.point[1] < a.point[1] - 0.3, `point moved to ${b.point}`);
  assert.ok(differs(a.refX, b.refX), 'reference changed');
  assert.ok(differs(a.err, b.err), 'error plot changed');

  // Switch the primary method to Method B.
  await page.selectOption('select[name="primary method"]', 'iterative');
  await settled(page, b.version);
  const c = await snapshot(page);
  assert.match(c.table, /B: iterative replanning/);
  assert.ok(differs(b.err, c.err) && differs(b.omega, c.omega), 'plots changed with the method');
  assert.ok(c.jumpA < 1e-9, 'B with l = 1: continuous inputs');

  // Kick at t = 10 s.
  await page.evaluate(() => window.kinolab.animator.seek(10));
  await page.getByRole('button', { name: 'kick now' }).click();
  await settled(page, c.version);
  const d = await snapshot(page);
  assert.equal(d.kicks, 1);
  const i10 = 500; // 2001 samples over 40 s: t = 10 s is sample 500
  assert.ok(Math.abs(d.err[i10 + 1] - c.err[i10 + 1]) > 0.1, `kick visible: ${c.err[i10 + 1]} -> ${d.err[i10 + 1]}`);
  assert.ok(differs(c.err.slice(0, i10 - 1), d.err.slice(0, i10 - 1)) === false, 'nothing changes before the kick');

  // The trailer-pushing preset of spec §9: reverse speed, both headings sampled, finite numbers,
  // the bound panel has no stale unicycle bounds and reports the hitch angle.
  await page.evaluate(() => window.kinolab.loadPreset('Trailer pushing (B, l = 0)'));
  await settled(page, d.version);
  const e = await page.evaluate(() => {
    const [a, b] = window.kinolab.results;
    const all = (r) => ['x', 'y', 'v', 'omega', 'error', 'headingError', 'theta0', 'theta1'].every((k) => Array.from(r[k]).every(Number.isFinite));
    return {
      vmax: a.inputRange.vMax, n0: a.theta0.length, finite: all(a) && all(b), maxA: a.maxError, maxB: b.maxError,
      table: document.querySelector('#summary').textContent, bounds: document.querySelector('dl.readout').textContent,
    };
  });
  assert.ok(e.vmax < 0, `pushing: v < 0 (${e.vmax})`);
  assert.equal(e.n0, 2001);
  assert.ok(e.finite);
  assert.ok(e.maxA < 0.4 && e.maxB > 3 * e.maxA, `B ${e.maxA} vs feedforward ${e.maxB} (spec §7.1: 0.18 vs 3.0)`);
  assert.doesNotMatch(e.table + e.bounds, /NaN|undefined|Infinity/);
  assert.match(e.bounds, /trailer: no a-priori bound/);
  assert.match(e.bounds, /max \|θ0 − θ1\| \(trailer\)1\.\d+ rad ✔ no jack-knife \/ [\d.]+ rad ✘ jack-knife/, 'B keeps the hitch angle < 1.4; feedforward jack-knifes');
  assert.doesNotMatch(e.bounds, /V1, V2, V3\d/, 'no stale unicycle bound values');

  assert.deepEqual(problems, []);
});
