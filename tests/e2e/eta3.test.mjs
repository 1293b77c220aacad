// End-to-end tests of the gallery and the η³ demo in headless Chromium (playwright-core, Debian's
// /usr/bin/chromium): `node --test tests/e2e/`. Needs pkg/ (scripts/build.sh).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

async function openDemo() {
  const { page, problems } = await openPage(env.context, `${env.base}/demos/eta3/`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 20000 });
  return { page, problems };
}

const snapshot = (page) => page.evaluate(() => {
  const r = window.kinolab.result;
  const n = r.x.length;
  return {
    n,
    last: [r.x[n - 1], r.y[n - 1]],
    first: [r.x[0], r.y[0]],
    kappaPlot: Array.from(window.kinolab.plots.kappa.data[1]),
    dkappaPlot: Array.from(window.kinolab.plots.dkappa.data[1]),
    sPlot: Array.from(window.kinolab.plots.kappa.data[0]),
    solve: document.querySelector('#panel')?.textContent.includes('solve'),
  };
});

test('gallery lists the demos and links to the η³ page', async () => {
  const { page, problems } = await openPage(env.context, `${env.base}/`);
  const cards = await page.$$eval('a.card', (as) => as.map((a) => ({ href: a.getAttribute('href'), img: a.querySelector('img')?.naturalWidth ?? 0 })));
  assert.ok(cards.length >= 1);
  for (const c of cards) assert.ok(c.img > 0, `card ${c.href} has a loaded picture`);
  await page.click('a.card[href="demos/eta3/"]');
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 20000 });
  assert.match(page.url(), /\/demos\/eta3\/$/);
  // a demo URL without its trailing slash still works (the server redirects)
  await page.goto(`${env.base}/demos/eta3`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 20000 });
  assert.match(page.url(), /\/demos\/eta3\/$/);
  assert.deepEqual(problems, []);
  await page.close();
});

test('dragging the end handle moves the end of the path and updates the plots', async () => {
  const { page, problems } = await openDemo();
  const before = await snapshot(page);
  assert.equal(before.n, 200);
  const [hx, hy] = await page.evaluate(() => window.kinolab.handleClient('end', 'pos'));
  // The path ends at the handle before the drag.
  const w0 = await page.evaluate(([x, y]) => window.kinolab.toWorld(x, y), [hx, hy]);
  assert.ok(Math.hypot(before.last[0] - w0[0], before.last[1] - w0[1]) < 1e-6);

  const drop = [hx - 90, hy + 120];
  await page.mouse.move(hx, hy);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(hx + (drop[0] - hx) * k / 10, hy + (drop[1] - hy) * k / 10);
  const mid = await snapshot(page); // recomputed during the drag, before the button is released
  await page.mouse.up();
  const after = await snapshot(page);

  const target = await page.evaluate(([x, y]) => window.kinolab.toWorld(x, y), drop);
  const err = Math.hypot(after.last[0] - target[0], after.last[1] - target[1]);
  assert.ok(err < 1e-6, `last path point ${after.last} follows the handle ${target} (error ${err})`);
  assert.ok(Math.hypot(after.last[0] - before.last[0], after.last[1] - before.last[1]) > 1, 'the end moved');
  assert.deepEqual(mid.last, after.last, 'the path was redrawn while dragging');
  assert.deepEqual(after.first, before.first, 'the start stayed');
  // The plots show the new signals: κ(s) changed, and the s axis ends at the new length.
  const changed = after.kappaPlot.some((k, i) => Math.abs(k - before.kappaPlot[i]) > 1e-6);
  assert.ok(changed, 'κ(s) plot changed');
  const L = await page.evaluate(() => window.kinolab.result.length);
  assert.ok(Math.abs(after.sPlot.at(-1) - L) < 1e-9);
  assert.deepEqual(after.kappaPlot, await page.evaluate(() => Array.from(window.kinolab.result.kappa)));
  assert.deepEqual(problems, []);
  await page.close();
});

test('keyboard nudging moves the selected handle', async () => {
  const { page, problems } = await openDemo();
  const before = await snapshot(page);
  const [hx, hy] = await page.evaluate(() => window.kinolab.handleClient('end', 'pos'));
  await page.mouse.click(hx, hy);
  await page.keyboard.press('ArrowRight');
  const after = await snapshot(page);
  assert.ok(after.last[0] > before.last[0], 'x grew');
  assert.ok(Math.abs(after.last[1] - before.last[1]) < 1e-9, 'y unchanged');
  assert.deepEqual(problems, []);
  await page.close();
});

test('a bad value shows the core message in the banner and the page recovers', async () => {
  const { page, problems } = await openDemo();
  const kappa = page.getByLabel('κ', { exact: true }).first();
  await kappa.fill('abc');
  const banner = page.locator('#error');
  await banner.waitFor({ state: 'visible' });
  assert.match(await banner.textContent(), /must be finite/);
  await kappa.fill('0.2');
  await banner.waitFor({ state: 'hidden' });
  const k0 = await page.evaluate(() => window.kinolab.result.kappa[0]);
  assert.ok(Math.abs(k0 - 0.2) < 1e-9, `κ(0) = ${k0}`);
  // η1 ≤ 0 is rejected with the core's message too.
  await page.getByLabel('η1', { exact: true }).fill('0');
  await banner.waitFor({ state: 'visible' });
  assert.match(await banner.textContent(), /η1 must be > 0/);
  await page.getByLabel('η1', { exact: true }).fill('10');
  await banner.waitFor({ state: 'hidden' });
  assert.deepEqual(problems, []);
  await page.close();
});

test('the animation plays, and the scrubber puts the car at the matching arc length', async () => {
  const { page, problems } = await openDemo();
  const { L, speed, duration } = await page.evaluate(() => ({
    L: window.kinolab.result.length, speed: window.kinolab.state.speed, duration: window.kinolab.animator.duration }));
  assert.ok(Math.abs(duration - L / speed) < 1e-9, 'duration = length / speed');
  // scrub half way (a range input: set its value and fire the input event, as a drag does)
  await page.getByLabel('time').evaluate((el) => { el.value = '500'; el.dispatchEvent(new Event('input', { bubbles: true })); });
  const at = await page.evaluate(() => {
    const r = window.kinolab.result, p = window.kinolab.carPose, t = window.kinolab.animator.t;
    const s = t * window.kinolab.state.speed;
    const i = window.kinolab.bracket(r.s, s), f = (s - r.s[i]) / (r.s[i + 1] - r.s[i]);
    return { t, p, x: r.x[i] + f * (r.x[i + 1] - r.x[i]), y: r.y[i] + f * (r.y[i + 1] - r.y[i]) };
  });
  assert.ok(Math.abs(at.t - duration / 2) < 1e-9);
  assert.ok(Math.hypot(at.p.x - at.x, at.p.y - at.y) < 1e-9, 'car on the path at s = v t');
  await page.getByRole('button', { name: /play/ }).click();
  await page.waitForFunction((t0) => window.kinolab.animator.t > t0 + 0.05 || window.kinolab.animator.t < t0 - 0.05, at.t, { timeout: 5000 });
  await page.getByRole('button', { name: /pause/ }).click();
  const t1 = await page.evaluate(() => window.kinolab.animator.t);
  await page.waitForTimeout(150);
  assert.equal(await page.evaluate(() => window.kinolab.animator.t), t1, 'paused');
  assert.deepEqual(problems, []);
  await page.close();
});
