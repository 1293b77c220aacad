// End-to-end tests of the velocity-planning demo in headless Chromium: `node --test tests/e2e/`.
// Needs pkg/ (scripts/build.sh).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

async function openDemo() {
  const { page, problems } = await openPage(env.context, `${env.base}/demos/velocity/`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 20000 });
  return { page, problems };
}

/** What the page shows: the exact result, the plotted series (x and exact/LP columns). */
const snapshot = (page) => page.evaluate(() => {
  const k = window.kinolab;
  const col = (p, i) => Array.from(k.plots[p].data[i]);
  return {
    state: { ...k.state },
    tf: k.exact.tf,
    lpTf: k.lp?.tf ?? null,
    lpTs: k.lp?.lp.ts ?? null,
    lpOvershoot: k.lp?.lp.interSampleOvershoot ?? null,
    lpDone: k.lpDone,
    t: col('v', 0),
    v: col('v', 1), vLp: col('v', 2),
    a: col('a', 1), aLp: col('a', 2),
    j: col('j', 1), s: col('s', 1),
    exactText: document.getElementById('exact-tf').textContent,
  };
});

const defined = (xs) => xs.filter((x) => x !== undefined && x !== null);
const waitLp = (page, after) => page.waitForFunction((n) => window.kinolab.lpDone > n, after, { timeout: 20000 });

async function drag(page, plot, id, dy, steps = 8) {
  const [x, y] = await page.evaluate(([p, i]) => window.kinolab.handleClient(p, i), [plot, id]);
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let k = 1; k <= steps; k++) await page.mouse.move(x, y + (dy * k) / steps);
  const mid = await snapshot(page);
  const under = await page.evaluate(([p, i]) => window.kinolab.handleClient(p, i), [plot, id]);
  await page.mouse.up();
  return { from: [x, y], to: [x, y + dy], under, mid };
}

test('the gallery has a velocity card with a picture', async () => {
  const { page, problems } = await openPage(env.context, `${env.base}/`);
  const card = page.locator('a.card[href="demos/velocity/"]');
  assert.equal(await card.count(), 1);
  assert.ok(await card.locator('img').evaluate((img) => img.complete && img.naturalWidth > 0));
  // (Only what happens from here on is checked: the gallery's other cards are not this test's.)
  const n0 = problems.length;
  await card.click();
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 20000 });
  assert.deepEqual(problems.slice(n0), []);
  await page.close();
});

test('Example 1 on load: tf = 7 with t1, t2, tf marked, and the LP is never faster', async () => {
  const { page, problems } = await openDemo();
  await page.waitForFunction(() => window.kinolab.lp !== null, null, { timeout: 20000 });
  const s = await snapshot(page);
  assert.ok(Math.abs(s.tf - 7) < 1e-9, `tf = ${s.tf}`);
  assert.match(s.exactText, /^7\.000000 s/);
  const marks = await page.evaluate(() => window.kinolab.plots.v.marks.map((m) => [m.label, m.x]));
  const byLabel = Object.fromEntries(marks);
  assert.ok(Math.abs(byLabel.t1 - 1) < 1e-9 && Math.abs(byLabel.t2 - 3) < 1e-9 && Math.abs(byLabel.tf - 7) < 1e-9, JSON.stringify(marks));
  assert.ok(s.lpTf >= s.tf && s.lpTf < s.tf * 1.01, `LP ${s.lpTf}`);
  // The plotted exact series are the result's samples; the jerk plot is a ±jMax staircase.
  assert.deepEqual(defined(s.j).slice(0, 3), [0.5, 0.5, 0.5]);
  assert.ok(defined(s.j).every((j) => Math.abs(Math.abs(j) - 0.5) < 1e-12));
  // The LP log lists every LP, at least one feasible.
  const rows = await page.locator('#lplog tbody tr').count();
  assert.equal(rows, await page.evaluate(() => window.kinolab.lp.lp.calls.length));
  assert.ok(await page.locator('#lplog tbody tr.feasible').count() >= 1);
  assert.deepEqual(problems, []);
  await page.close();
});

test('dragging v0 on the velocity plot changes v0, tf and the plots', async () => {
  const { page, problems } = await openDemo();
  const before = await snapshot(page);
  const { mid, under, to } = await drag(page, 'v', 'v0', -45);
  assert.ok(Math.hypot(under[0] - to[0], under[1] - to[1]) < 1.5, `handle at ${under}, pointer at ${to}`);
  const after = await snapshot(page);
  assert.ok(after.state.v0 > before.state.v0 + 0.2, `v0 ${before.state.v0} → ${after.state.v0}`);
  assert.equal(mid.state.v0 !== before.state.v0, true, 'updated while dragging');
  assert.ok(Math.abs(after.tf - before.tf) > 1e-3, `tf ${before.tf} → ${after.tf}`);
  // The exact series starts at the new v0, and the slider's number shows it.
  assert.ok(Math.abs(defined(after.v)[0] - after.state.v0) < 1e-12);
  const shown = Number(await page.getByLabel('v0', { exact: true }).inputValue());
  assert.ok(Math.abs(shown - after.state.v0) < 1e-3 * Math.max(1, Math.abs(after.state.v0)), `input shows ${shown}`);
  assert.ok(after.v.some((v, i) => v !== undefined && Math.abs(v - before.v[i]) > 1e-6), 'v(t) changed');
  assert.deepEqual(problems, []);
  await page.close();
});

test('with bounds on, the plotted profiles respect them; dragging aMax tightens them', async () => {
  const { page, problems } = await openDemo();
  await page.getByRole('button', { name: 'bounded Ex 1' }).click();
  let s = await snapshot(page);
  assert.ok(Math.abs(s.tf - 5.376923) < 1e-5, `tf = ${s.tf}`);
  const n0 = s.lpDone;
  await waitLp(page, n0);
  s = await snapshot(page);
  const check = (snap, vMax, aMax, jMax) => {
    for (const v of defined(snap.v)) assert.ok(v <= vMax * (1 + 1e-9) && v >= -vMax * (1 + 1e-9), `v = ${v}`);
    for (const a of defined(snap.a)) assert.ok(Math.abs(a) <= aMax * (1 + 1e-9), `a = ${a}`);
    for (const j of defined(snap.j)) assert.ok(Math.abs(j) <= jMax * (1 + 1e-12), `j = ${j}`);
    // The LP bounds v only at its sampling instants: between them v may exceed vMax by at most
    // jMax·Ts²/8 (spec §3.3), and the page reports that overshoot.
    const over = jMax * snap.lpTs ** 2 / 8;
    for (const v of defined(snap.vLp)) assert.ok(v <= vMax + over + 1e-7, `LP v = ${v} (allowed overshoot ${over})`);
    const peak = Math.max(...defined(snap.vLp)) - vMax;
    assert.ok(snap.lpOvershoot >= peak - 1e-9, `reported overshoot ${snap.lpOvershoot} < plotted ${peak}`);
    for (const a of defined(snap.aLp)) assert.ok(Math.abs(a) <= aMax * (1 + 1e-6), `LP a = ${a}`);
  };
  check(s, 0.65, 0.5, 0.5);
  assert.ok(s.lpTf >= s.tf, `LP ${s.lpTf} vs exact ${s.tf}`);
  assert.ok(Math.max(...defined(s.v)) > 0.65 * (1 - 1e-9), 'the cruise touches vMax');
  // Drag the aMax bar down: a smaller bound, a longer time, still respected.
  const { mid, under, to } = await drag(page, 'a', 'aMax', 25);
  assert.ok(Math.hypot(under[0] - to[0], under[1] - to[1]) < 1.5, `bar at ${under}, pointer at ${to}`);
  const after = await snapshot(page);
  assert.ok(after.state.aMax < 0.5 && after.state.aMax > 0.05, `aMax = ${after.state.aMax}`);
  assert.ok(mid.state.aMax < 0.5);
  assert.ok(after.tf > s.tf + 1e-3, `tf ${s.tf} → ${after.tf}`);
  await waitLp(page, after.lpDone);
  check(await snapshot(page), 0.65, after.state.aMax, 0.5);
  assert.deepEqual(problems, []);
  await page.close();
});

test('the candidate table shows the thesis first hit against the global minimum (E5)', async () => {
  const { page, problems } = await openDemo();
  await page.getByRole('button', { name: 'E5 counter-example' }).click();
  const s = await snapshot(page);
  assert.ok(Math.abs(s.tf - 3.873874359) < 1e-8, `tf = ${s.tf}`);
  const best = page.locator('#candidates tr.best');
  const first = page.locator('#candidates tr.first');
  assert.equal(await best.count(), 1);
  assert.equal(await first.count(), 1);
  assert.match(await best.textContent(), /NJS.*3\.873874/);
  assert.match(await first.textContent(), /PJS.*5\.439004/);
  await page.getByLabel('thesis order: first hit').check();
  const card = page.locator('.card2.first');
  await card.waitFor();
  assert.match(await card.textContent(), /5\.439004/);
  // The first-hit profile is drawn as the third series, ending at its own (longer) tf.
  const cand = await page.evaluate(() => {
    const d = window.kinolab.plots.v.data;
    const xs = d[0].filter((_, i) => d[3][i] !== undefined && d[3][i] !== null);
    return xs.at(-1);
  });
  assert.ok(Math.abs(cand - 5.439003655) < 1e-6, `candidate ends at ${cand}`);
  assert.match(await page.locator('#warnings').textContent(), /reverses/);
  // The quartic plot: Q₋ changes sign at the optimum 3.873874 and Q₊ at the first hit 5.439004.
  const q = await page.evaluate(() => { const d = window.kinolab.qplot.data; return { x: d[0], p: d[1], m: d[2], marks: window.kinolab.qplot.marks.map((m) => m.x) }; });
  const signChangeNear = (y, t) => q.x.some((x, i) => i > 0 && Math.abs(x - t) < 0.1 && Math.sign(y[i]) !== Math.sign(y[i - 1]));
  assert.ok(signChangeNear(q.m, 3.873874) && signChangeNear(q.p, 5.439004), 'sign changes at the roots');
  assert.ok(q.marks.some((x) => Math.abs(x - 3.873874359) < 1e-8) && q.marks.some((x) => Math.abs(x - 5.439003655) < 1e-8));
  assert.deepEqual(problems, []);
  await page.close();
});

test('bad input shows the core message in the banner, and the page recovers', async () => {
  const { page, problems } = await openDemo();
  const before = await snapshot(page);
  const jmax = page.getByLabel('jMax', { exact: true });
  await jmax.fill('abc');
  const banner = page.locator('#error');
  await banner.waitFor({ state: 'visible' });
  assert.match(await banner.textContent(), /jMax must be finite/);
  await jmax.fill('-1');
  assert.match(await banner.textContent(), /jMax must be > 0 \(got -1\)/);
  await jmax.fill('1');
  await banner.waitFor({ state: 'hidden' });
  const after = await snapshot(page);
  assert.ok(after.tf < before.tf, `a larger jMax is faster: ${before.tf} → ${after.tf}`);
  // A boundary value outside the bounds: the message names the bound.
  await page.getByRole('button', { name: 'bounded Ex 1' }).click();
  await page.getByLabel('v0', { exact: true }).fill('2');
  await banner.waitFor({ state: 'visible' });
  assert.match(await banner.textContent(), /initial velocity v0 = 2 is above vMax = 0\.65/);
  await page.getByLabel('v0', { exact: true }).fill('0');
  await banner.waitFor({ state: 'hidden' });
  assert.ok(Math.abs((await snapshot(page)).tf - 5.376923) < 1e-5);
  assert.deepEqual(problems, []);
  await page.close();
});

test('every preset solves; the thesis-mode LP explains a window narrower than Ts', async () => {
  const { page, problems } = await openDemo();
  // Spec values (§2.6, §3.7, §4.5, §3.6) for the presets.
  const want = {
    'Ex 1': 7, 'Ex 2 (8.42)': 4.001212071, 'Ex 2 (101/12)': 4, 'E5 counter-example': 3.873874359, PJDS: 1, NJDS: 1,
    'near-degenerate': 1.031748, 'bounded Ex 1': 5.376923, 'bounded Ex 2': 3.498603, 'bounded Ex 3': 4,
    'AGV (ch. 3)': 10.650285, 'window < Ts (§3.6)': 2.203202,
  };
  const names = await page.evaluate(() => Object.keys(window.kinolab.presets));
  assert.deepEqual(names.sort(), Object.keys(want).sort());
  for (const name of names) {
    await page.getByRole('button', { name, exact: true }).click();
    assert.equal(await page.locator('#error').isHidden(), true, `${name}: no error`);
    const tf = await page.evaluate(() => window.kinolab.exact.tf);
    assert.ok(Math.abs(tf - want[name]) < 2e-6 * want[name], `${name}: tf = ${tf}, want ${want[name]}`);
  }
  // §3.6 case 3 at Ts = 0.05: no grid point falls in the feasible window [2.2032, 2.2091].
  await page.getByLabel('fixed Ts, search k (thesis)').check();
  const n0 = await page.evaluate(() => window.kinolab.lpDone);
  await page.getByLabel('Ts', { exact: true }).fill('0.05');
  await waitLp(page, n0);
  await page.waitForFunction(() => window.kinolab.lpError !== null, null, { timeout: 20000 });
  assert.match(await page.locator('.card2.lp').textContent(), /narrower than ts/);
  assert.equal(await page.locator('#error').isHidden(), true, 'the exact optimum is unaffected');
  // Fixed N finds it.
  const n1 = await page.evaluate(() => window.kinolab.lpDone);
  await page.getByLabel('fixed N, bisect tf (recommended)').check();
  await waitLp(page, n1);
  const lp = await page.evaluate(() => window.kinolab.lp?.tf);
  assert.ok(Math.abs(lp - 2.203206) < 1e-5, `LP tf ${lp}`);
  assert.deepEqual(problems, []);
  await page.close();
});
