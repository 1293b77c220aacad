// <kinolab-demo> in a plain HTML page outside the playground (issue #15): a copy of dist/ and the
// page are served by a temporary static server under a sub-path; two demos of different kinds
// render, are independent, keep keyboard and pointer input, round-trip `element.state`; nothing
// is requested from another origin and no console error appears. Needs dist/ (scripts/build.sh).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { cpSync, existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { CHROMIUM } from './harness.mjs';
import { startStatic } from '../../scripts/serve.mjs';

const REPO = resolve(fileURLToPath(new URL('../..', import.meta.url)));
const LESSON = `<!doctype html>
<html lang="en">
<head>
  <meta charset="utf-8">
  <title>A lesson on splines and AGVs</title>
  <style>body { font: 16px Georgia, serif; max-width: 1000px; margin: 1rem auto; } .narrow { width: 720px; }</style>
  <script type="module" src="kinolab/embed.js"></script>
</head>
<body>
  <h1>Splines</h1>
  <p>Drag the end pose and watch the curvature.</p>
  <kinolab-demo id="a" demo="eta3" height="360"></kinolab-demo>
  <h1>An AGV</h1>
  <div class="narrow"><kinolab-demo id="b" demo="agv" controls="minimal" height="300" autoplay></kinolab-demo></div>
</body>
</html>
`;

const ALL = `<!doctype html>
<meta charset="utf-8">
<title>Every demo</title>
<script type="module" src="kinolab/embed.js"></script>
${['eta3', 'velocity', 'agv', 'parking', 'trailer', 'airplane', 'tracking', 'raceline', 'tiles'].map((d) => `<kinolab-demo demo="${d}" controls="none" height="260"></kinolab-demo>`).join('\n')}
`;

// The three newer demos side by side (their planners run in workers).
const NEWER = `<!doctype html>
<meta charset="utf-8">
<title>Tracking, race lines and tiles</title>
<script type="module" src="kinolab/embed.js"></script>
<h1>Tracking by replanning</h1>
<kinolab-demo id="t" demo="tracking" height="320"></kinolab-demo>
<h1>A race line</h1>
<kinolab-demo id="r" demo="raceline" controls="minimal" height="320"></kinolab-demo>
<h1>Tiles</h1>
<kinolab-demo id="m" demo="tiles" height="320"></kinolab-demo>
`;

let site, server, base, browser;
before(async () => {
  assert.ok(existsSync(join(REPO, 'dist', 'embed.js')), 'dist/ is missing: run bash scripts/build.sh');
  site = mkdtempSync(join(tmpdir(), 'kinolab-site-'));
  mkdirSync(join(site, 'course'));
  cpSync(join(REPO, 'dist'), join(site, 'course', 'kinolab'), { recursive: true });
  writeFileSync(join(site, 'course', 'lesson.html'), LESSON);
  writeFileSync(join(site, 'course', 'all.html'), ALL);
  writeFileSync(join(site, 'course', 'newer.html'), NEWER);
  // The README's lesson page, as its "Embedding in a page" section writes it.
  const readme = readFileSync(join(REPO, 'README.md'), 'utf8').split('## Embedding in a page')[1].split('\n## ')[0];
  writeFileSync(join(site, 'course', 'readme.html'), /<<'EOF'\n([\s\S]*?)\nEOF\n/.exec(readme)[1]);
  server = await startStatic(site);
  base = `http://127.0.0.1:${server.address().port}`;
  browser = await chromium.launch({ executablePath: CHROMIUM, headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--no-first-run', '--disable-background-networking', '--disable-component-update'] });
});
after(async () => {
  await browser?.close();
  if (server) await new Promise((ok) => server.close(ok));
  if (site) rmSync(site, { recursive: true, force: true });
});

async function openLesson({ reducedMotion = 'no-preference', file = 'lesson.html', hasTouch = false } = {}) {
  const context = await browser.newContext({ viewport: { width: 1200, height: 900 }, deviceScaleFactor: 1, reducedMotion, hasTouch });
  const requests = [];
  const problems = [];
  context.on('request', (r) => requests.push(r.url()));
  await context.route('**/*', (route) => (route.request().url().startsWith(base) ? route.continue() : route.abort()));
  const page = await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`exception: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()}`));
  page.on('response', (r) => { if (r.status() >= 400 && !r.url().endsWith('/favicon.ico')) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
  await page.goto(`${base}/course/${file}`);
  await page.waitForFunction(() => customElements.get('kinolab-demo'));
  await page.evaluate(() => Promise.all([...document.querySelectorAll('kinolab-demo')].map((e) => e.ready)));
  await page.waitForFunction(() => [...document.querySelectorAll('kinolab-demo')].every((e) => e.result));
  return { context, page, requests, problems };
}

/** Non-background pixels of an element's first canvas (it has drawn something). */
const inked = (page, id) => page.evaluate((i) => {
  const c = document.getElementById(i).shadowRoot.querySelector('canvas');
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let k = 0; k < d.length; k += 4) if (d[k + 3] > 0 && (d[k] < 200 || d[k + 1] < 200 || d[k + 2] < 200)) n++;
  return { n, w: c.width, h: c.height };
}, id);

test('two embedded demos render, stay independent, round-trip their state, and stay on the origin', async () => {
  const { context, page, requests, problems } = await openLesson();
  // both render: a sized, non-blank canvas
  for (const id of ['a', 'b']) {
    const ink = await inked(page, id);
    assert.ok(ink.w > 300 && ink.h > 200, `${id}: canvas ${ink.w}×${ink.h}`);
    assert.ok(ink.n > 500, `${id}: ${ink.n} drawn pixels`);
  }
  // heights follow the attribute, widths the container
  const size = await page.evaluate(() => ['a', 'b'].map((i) => {
    const e = document.getElementById(i), c = e.shadowRoot.querySelector('canvas');
    return { h: c.getBoundingClientRect().height, w: e.getBoundingClientRect().width, parent: e.parentElement.getBoundingClientRect().width };
  }));
  assert.equal(size[0].h, 360);
  assert.equal(size[1].h, 300);
  for (const s of size) assert.equal(s.w, s.parent);
  // minimal controls: no panel on b, a panel on a
  assert.deepEqual(await page.evaluate(() => ['a', 'b'].map((i) => getComputedStyle(document.getElementById(i).shadowRoot.querySelector('.panel')).display)), ['block', 'none']);

  // drag a's end pose: a changes (and says so), b does not
  const b0 = await page.evaluate(() => ({ state: document.getElementById('b').state, tf: document.getElementById('b').result.tf }));
  const a0 = await page.evaluate(() => document.getElementById('a').state);
  await page.evaluate(() => {
    window.events = { change: 0, planned: 0 };
    const a = document.getElementById('a');
    a.addEventListener('change', () => window.events.change++);
    a.addEventListener('planned', () => window.events.planned++);
  });
  await page.evaluate(() => document.getElementById('a').scrollIntoView({ block: 'center' }));
  const [hx, hy] = await page.evaluate(() => document.getElementById('a').kinolab.handleClient('end', 'pos'));
  await page.mouse.move(hx, hy);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) await page.mouse.move(hx - 8 * k, hy + 6 * k);
  await page.mouse.up();
  await page.waitForFunction(() => window.events.change > 0, null, { timeout: 5000 });
  const a1 = await page.evaluate(() => document.getElementById('a').state);
  assert.ok(Math.hypot(a1.end.x - a0.end.x, a1.end.y - a0.end.y) > 0.5, 'a moved');
  assert.ok(await page.evaluate(() => window.events.planned) > 0, 'planned events');
  const r = await page.evaluate(() => { const res = document.getElementById('a').result; return [res.x.at(-1), res.y.at(-1)]; });
  assert.ok(Math.hypot(r[0] - a1.end.x, r[1] - a1.end.y) < 1e-9, 'the path ends at the dragged pose');
  const b1 = await page.evaluate(() => ({ state: document.getElementById('b').state, tf: document.getElementById('b').result.tf }));
  assert.deepEqual(b1, b0, 'b did not change');

  // keyboard inside the shadow root: the selected handle nudges right
  await page.keyboard.press('ArrowRight');
  const a2 = await page.evaluate(() => document.getElementById('a').state);
  assert.ok(a2.end.x > a1.end.x, 'arrow key moved the pose');

  // element.state round-trips (also into another element of the same demo kind)
  const wanted = { ...a2, end: { ...a2.end, x: a2.end.x + 1.5, y: a2.end.y - 0.5 }, eta: [9, 11, 0, 0, 0, 0, 0, 0] };
  await page.evaluate((s) => { document.getElementById('a').state = s; }, wanted);
  assert.deepEqual(await page.evaluate(() => document.getElementById('a').state), wanted, 'the set state reads back at once');
  await page.evaluate(() => document.getElementById('a').ready);
  assert.deepEqual(await page.evaluate(() => document.getElementById('a').state), wanted, 'and after the re-plan');
  const end = await page.evaluate(() => { const res = document.getElementById('a').result; return [res.x.at(-1), res.y.at(-1)]; });
  assert.ok(Math.hypot(end[0] - wanted.end.x, end[1] - wanted.end.y) < 1e-9, 'the result follows the set state');
  assert.deepEqual(await page.evaluate(() => document.getElementById('b').state), b0.state, 'b still unchanged');
  // a state attribute (as the embed code writes it) mounts a third element in that state
  const third = await page.evaluate(async (s) => {
    const el = document.createElement('kinolab-demo');
    el.setAttribute('demo', 'eta3');
    el.setAttribute('state', JSON.stringify(s));
    document.body.append(el);
    await new Promise((ok) => requestAnimationFrame(ok));
    await el.ready;
    return el.state;
  }, wanted);
  assert.deepEqual(third.end, wanted.end);
  assert.deepEqual(third.eta, wanted.eta);

  // autoplay: b plays (motion allowed)
  assert.equal(await page.evaluate(() => document.getElementById('b').kinolab.animator.playing), true);

  // nothing left the origin, nothing went wrong
  const origin = new URL(base).origin;
  assert.deepEqual(requests.filter((u) => new URL(u).origin !== origin), []);
  assert.ok(requests.some((u) => u.endsWith('/course/kinolab/pkg/kinolab_bg.wasm')), 'the wasm came from the sub-path');
  assert.deepEqual(problems, []);
  await context.close();
});

test('autoplay respects prefers-reduced-motion', async () => {
  const { context, page, problems } = await openLesson({ reducedMotion: 'reduce' });
  assert.equal(await page.evaluate(() => document.getElementById('b').kinolab.animator.playing), false);
  assert.deepEqual(problems, []);
  await context.close();
});

test('every demo embeds; touch drags; the embed code of a demo reproduces its state', async () => {
  const { context, page, problems } = await openLesson({ file: 'all.html', hasTouch: true });
  const els = await page.evaluate(() => [...document.querySelectorAll('kinolab-demo')].map((e) => {
    const c = e.shadowRoot.querySelector('canvas');
    const px = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let j = 0; j < px.length; j += 4) if (px[j + 3] > 0 && (px[j] < 200 || px[j + 1] < 200 || px[j + 2] < 200)) n++;
    return { demo: e.getAttribute('demo'), n, planned: e.result !== null, panel: e.shadowRoot.querySelector('.panel') && getComputedStyle(e.shadowRoot.querySelector('.panel')).display };
  }));
  for (const e of els) {
    assert.ok(e.planned, `${e.demo} planned`);
    assert.ok(e.n > 200, `${e.demo} drew ${e.n} pixels`);
    assert.equal(e.panel, 'none', `${e.demo}: controls="none" hides the panel`);
  }
  // a touch drag of the η³ end pose (pointer events from a touchscreen)
  const cdp = await context.newCDPSession(page);
  const first = page.locator('kinolab-demo').first();
  const s0 = await first.evaluate((e) => e.state);
  const [x, y] = await first.evaluate((e) => e.kinolab.handleClient('end', 'pos'));
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] });
  for (let k = 1; k <= 6; k++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x + 8 * k, y: y - 5 * k }] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  const s1 = await first.evaluate((e) => e.state);
  assert.ok(s1.end.x > s0.end.x + 0.3 && s1.end.y > s0.end.y + 0.2, `touch moved the pose (${s0.end.x}, ${s0.end.y}) → (${s1.end.x}, ${s1.end.y})`);
  // "copy embed code": a script tag for this embed.js and a tag whose state is this state
  const code = await first.evaluate((e) => e.kinolab.exports.embed());
  assert.match(code, new RegExp(`<script type="module" src="${base}/course/kinolab/embed.js"></script>`));
  const attr = /<kinolab-demo demo="eta3"[^>]* state='([^']*)'><\/kinolab-demo>/.exec(code);
  assert.ok(attr, code);
  const decoded = JSON.parse(attr[1].replace(/&#39;/g, "'").replace(/&amp;/g, '&'));
  assert.deepEqual(decoded, s1);
  assert.deepEqual(problems, []);
  await context.close();
});

test("the README's lesson page works as written", async () => {
  const { context, page, problems } = await openLesson({ file: 'readme.html' });
  const demos = await page.evaluate(() => [...document.querySelectorAll('kinolab-demo')].map((e) => ({
    demo: e.getAttribute('demo'), weights: e.state.weights, length: e.result.totalLength ?? e.result.length })));
  assert.deepEqual(demos.map((d) => d.demo), ['parking', 'eta3']);
  assert.deepEqual(demos[0].weights, [0.2, 0.2, 0.6], 'the state attribute applies on top of the preset');
  for (const d of demos) assert.ok(d.length > 1, `${d.demo} planned`);
  for (const id of [0, 1]) {
    const n = await page.evaluate((i) => {
      const c = document.querySelectorAll('kinolab-demo')[i].shadowRoot.querySelector('canvas');
      const px = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let k = 0;
      for (let j = 0; j < px.length; j += 4) if (px[j + 3] > 0 && px[j] < 200) k++;
      return k;
    }, id);
    assert.ok(n > 500, `canvas ${id} drawn (${n} pixels)`);
  }
  // (the page has no favicon: the browser's 404 for /favicon.ico is logged, and is not ours;
  // any other failed response is listed by openLesson with its URL)
  assert.deepEqual(problems.filter((p) => p !== 'console: Failed to load resource: the server responded with a status of 404 (Not Found)'), []);
  await context.close();
});

test('the copied dist/ gallery and a demo page work under the sub-path', async () => {
  const context = await browser.newContext({ viewport: { width: 1200, height: 900 } });
  await context.route('**/*', (route) => (route.request().url().startsWith(base) ? route.continue() : route.abort()));
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`exception: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()}`));
  await page.goto(`${base}/course/kinolab/`);
  const cards = await page.$$eval('a.card', (as) => as.map((a) => a.getAttribute('href')));
  assert.ok(cards.length >= 6);
  await page.click('a.card[href="demos/parking/"]');
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 30000 });
  assert.match(page.url(), /\/course\/kinolab\/demos\/parking\//);
  assert.ok(await page.evaluate(() => window.kinolab.result().totalLength > 0));
  assert.deepEqual(problems, []);
  await context.close();
});

/** What must stay put in an element that was not touched: its state and its result's key numbers. */
const fingerprint = (page, id) => page.evaluate((i) => {
  const e = document.getElementById(i), k = e.kinolab;
  return { state: e.state, keys: k.exports.keys().map((key) => key.split('.').reduce((o, p) => o?.[p], e.result)) };
}, id);

test('tracking, race line and tiles embed: independent, round-trip element.state, exports work inside the element', async () => {
  const { context, page, requests, problems } = await openLesson({ file: 'newer.html' });
  for (const id of ['t', 'r', 'm']) {
    const ink = await inked(page, id);
    assert.ok(ink.w > 300 && ink.h > 200, `${id}: canvas ${ink.w}×${ink.h}`);
    assert.ok(ink.n > 500, `${id}: ${ink.n} drawn pixels`);
  }
  const settled = (id) => page.waitForFunction((i) => document.getElementById(i).kinolab?.settled, id, { timeout: 60000 });
  for (const id of ['t', 'r', 'm']) await settled(id);
  const before = { t: await fingerprint(page, 't'), r: await fingerprint(page, 'r'), m: await fingerprint(page, 'm') };

  // drag a control point of t's reference: t re-simulates, r and m do not change
  await page.evaluate(() => document.getElementById('t').scrollIntoView({ block: 'center' }));
  const v0 = await page.evaluate(() => document.getElementById('t').kinolab.version);
  const [px, py] = await page.evaluate(() => document.getElementById('t').kinolab.pointClient(3));
  await page.mouse.move(px, py);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(px + 6 * k, py - 4 * k);
  await page.mouse.up();
  await page.waitForFunction((v) => { const k = document.getElementById('t').kinolab; return k.version > v && k.settled; }, v0, { timeout: 30000 });
  const t1 = await fingerprint(page, 't');
  assert.ok(t1.state.points[3][0] > before.t.state.points[3][0] + 0.3, `t's point moved: ${JSON.stringify(t1.state.points[3])}`);
  assert.notDeepEqual(t1.keys, before.t.keys, "t's result changed");
  assert.deepEqual(await fingerprint(page, 'r'), before.r, 'r did not change');
  assert.deepEqual(await fingerprint(page, 'm'), before.m, 'm did not change');

  // paint an obstacle stroke on m's map: m re-plans, t and r do not change
  await page.evaluate(() => document.getElementById('m').scrollIntoView({ block: 'center' }));
  const n0 = await page.evaluate(() => document.getElementById('m').kinolab.plans);
  const cells0 = before.m.state.grid.cells;
  const [cx, cy] = await page.evaluate(() => document.getElementById('m').kinolab.cellClient(20, 2));
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(cx - 8 * k, cy);
  await page.mouse.up();
  await page.waitForFunction((n) => { const k = document.getElementById('m').kinolab; return k.plans > n && k.settled; }, n0, { timeout: 30000 });
  const m1 = await fingerprint(page, 'm');
  const painted = m1.state.grid.cells.filter((c, i) => c !== cells0[i]).length;
  assert.ok(painted >= 2, `${painted} cells painted`);
  assert.deepEqual(await fingerprint(page, 't'), t1, 't did not change');
  assert.deepEqual(await fingerprint(page, 'r'), before.r, 'r did not change');

  // element.state round-trips: set a changed state, read it back at once and after the re-plan
  const wanted = {
    t: { ...t1.state, seed: 7, period: 0.5 },
    r: { ...before.r.state, width: 12 },
    m: { ...m1.state, planner: 'rrt', seed: 3 },
  };
  for (const [id, s] of Object.entries(wanted)) {
    await page.evaluate(([i, st]) => { document.getElementById(i).state = st; }, [id, s]);
    assert.deepEqual(await page.evaluate((i) => document.getElementById(i).state, id), s, `${id}: the set state reads back at once`);
  }
  for (const id of Object.keys(wanted)) await page.evaluate((i) => document.getElementById(i).ready, id);
  for (const id of Object.keys(wanted)) await settled(id);
  for (const [id, s] of Object.entries(wanted)) {
    assert.deepEqual(await page.evaluate((i) => document.getElementById(i).state, id), s, `${id}: and after the re-plan`);
  }
  // the results follow the set states
  const follow = await page.evaluate(() => {
    const [t, r, m] = ['t', 'r', 'm'].map((i) => document.getElementById(i));
    return {
      tPeriod: t.kinolab.call.options.period, tSeed: t.kinolab.call.options.noise.seed, tReplans: t.result.replanTimes.length,
      rWidth: r.kinolab.call.options.track.width, rMaxN: Math.max(...Array.from(r.result.n, Math.abs)),
      mPlanner: m.kinolab.call.options.planner, mTree: m.result.tree !== null, mNodes: m.result.stats.nodes,
    };
  });
  assert.equal(follow.tPeriod, 0.5);
  assert.equal(follow.tSeed, 7);
  assert.ok(follow.tReplans >= 79, `T = 0.5 s over 40 s: ${follow.tReplans} measurements`);
  assert.equal(follow.rWidth, 12);
  assert.ok(follow.rMaxN <= 6 + 1e-6, `|n| ≤ w/2 = 6 (${follow.rMaxN})`);
  assert.equal(follow.mPlanner, 'rrt');
  assert.ok(follow.mTree && follow.mNodes > 1, 'an RRT tree');

  // the exports work inside the shadow root too
  const ex = await page.evaluate(async () => Promise.all(['t', 'r', 'm'].map(async (i) => {
    const k = document.getElementById(i).kinolab;
    const svg = new DOMParser().parseFromString(k.exports.svg(), 'image/svg+xml');
    return { png: (await k.exports.png()).length, svg: !svg.querySelector('parsererror') && svg.querySelectorAll('path').length,
      csv: k.exports.csv().trim().split('\n').length, json: JSON.parse(k.exports.json()) !== null, code: k.exports.code() };
  })));
  for (const [i, e] of ex.entries()) {
    assert.ok(e.png > 1000, `PNG ${i}: ${e.png} chars`);
    assert.ok(e.svg > 3, `SVG ${i}: ${e.svg} paths`);
    assert.ok(e.csv > 10, `CSV ${i}: ${e.csv} lines`);
    assert.ok(e.json);
    assert.match(e.code, /import \{ (simulateTracking|raceLine|planTiles) \} from 'kinolab';/);
  }

  const origin = new URL(base).origin;
  assert.deepEqual(requests.filter((u) => new URL(u).origin !== origin), []);
  assert.deepEqual(problems, []);
  await context.close();
});
