// Permalinks and exports on every demo (issue #15): drag, reload from the URL, same state and
// result; then PNG / SVG / CSV / JSON exports valid (at device pixel ratio 2) and "copy as code"
// run in Node reproduces the key numbers. Needs pkg/ (scripts/build.sh).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, symlinkSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { inflateSync } from 'node:zlib';
import { launch, openPage } from './harness.mjs';

const REPO = resolve(fileURLToPath(new URL('../..', import.meta.url)));
let env, work;
before(async () => {
  env = await launch({ width: 1300, height: 950 });
  // A Node project that has the kinolab package installed (pkg/, as `npm install <dist>/pkg` would).
  work = mkdtempSync(join(tmpdir(), 'kinolab-code-'));
  mkdirSync(join(work, 'node_modules'));
  symlinkSync(join(REPO, 'pkg'), join(work, 'node_modules', 'kinolab'), 'dir');
  writeFileSync(join(work, 'package.json'), '{ "type": "module" }\n');
});
after(async () => {
  await env?.close();
  if (work) rmSync(work, { recursive: true, force: true });
});

/** How to change each demo's state with the mouse: the handle to drag and by how much. */
const DEMOS = {
  eta3: { handle: ['end', 'pos'], by: [-70, 50] },
  agv: { handle: ['end', 'pos'], by: [-60, 40] },
  trailer: { handle: ['goal', 'pos'], by: [30, -25] },
  parking: { handle: ['start', 'pos'], by: [25, 15], settle: true },
  airplane: { handle: ['goal', 'pos'], by: [-50, 30] },
  // velocity: the LP search (in a worker) must finish before a reload, or its wasm request is cut off
  velocity: { handle: ['v', 'v0'], by: [0, -30], idle: () => window.kinolab.lp !== null || window.kinolab.lpError !== null },
  // The newer demos drag their own things: a control point of the reference, a centre-line point
  // (the OCP re-solves in the worker), a stroke of obstacle paint across the map (the plan follows).
  tracking: { from: () => window.kinolab.pointClient(3), by: [40, -25], settle: true },
  // (opened from a permalink with a partial state: the coarser grid ds = 4 m solves in a third of the time)
  raceline: { from: () => window.kinolab.pointClient(4), by: [0, -20], settle: true, start: { ds: 4 } },
  tiles: { from: () => window.kinolab.cellClient(20, 2), by: [-60, 0], settle: true },
};

async function ready(page, d) {
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 20000 });
  if (d.settle) await page.waitForFunction(() => window.kinolab.settled, null, { timeout: 60000 });
}

/** Client coordinates of what the test drags: a pose handle, or the demo's own point. */
const grabPoint = (page, d) => (d.from ? page.evaluate(d.from) : page.evaluate((h) => window.kinolab.handleClient(...h), d.handle));

async function drag(page, d) {
  // Bring the handle into the viewport first.
  const [, y0] = await grabPoint(page, d);
  await page.evaluate((y) => { if (y > innerHeight - 80 || y < 40) scrollBy(0, y - innerHeight / 2); }, y0);
  const [hx, hy] = await grabPoint(page, d);
  await page.mouse.move(hx, hy);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(hx + (d.by[0] * k) / 6, hy + (d.by[1] * k) / 6);
  await page.mouse.up();
  if (d.settle) await page.waitForFunction(() => window.kinolab.settled, null, { timeout: 60000 });
}

/** The hash holds exactly the current state (after the debounce). */
async function hashIsState(page) {
  await page.evaluate(async () => { window.shellModule = await import(new URL('../../lib/shell.js', location.href).href); });
  await page.waitForFunction(() => JSON.stringify(window.shellModule.stateFromHash()) === JSON.stringify(window.kinolab.state()), null, { timeout: 10000 });
}

const snapshot = (page) => page.evaluate(async () => {
  const ex = await import(new URL('../../lib/export.js', location.href).href);
  return { state: window.kinolab.state(), result: JSON.stringify(ex.plain(window.kinolab.result())) };
});

for (const [name, d] of Object.entries(DEMOS)) {
  test(`${name}: the state survives a reload from the URL; PNG, SVG, CSV, JSON exports valid; copy-as-code reproduces it in Node`, async () => {
    const context = await env.browser.newContext({ viewport: { width: 1300, height: 950 }, deviceScaleFactor: 2 });
    await context.route('**/*', (route) => (route.request().url().startsWith(env.base) ? route.continue() : route.abort()));
    const { page, problems } = await openPage(context, `${env.base}/demos/${name}/${d.start ? `#state=${encodeURIComponent(JSON.stringify(d.start))}` : ''}`);
    await ready(page, d);
    const s0 = await page.evaluate(() => window.kinolab.state());
    for (const [k, v] of Object.entries(d.start ?? {})) assert.deepEqual(s0[k], v, `the permalink's ${k}`);
    await drag(page, d);
    await hashIsState(page);
    const before = await snapshot(page);
    assert.notDeepEqual(before.state, s0, 'dragging changed the state');
    assert.match(page.url(), /#state=/);
    if (d.idle) await page.waitForFunction(d.idle, null, { timeout: 30000 });
    await page.reload();
    await ready(page, d);
    const after = await snapshot(page);
    assert.deepEqual(after.state, before.state);
    const [r0, r1] = [JSON.parse(before.result), JSON.parse(after.result)];
    const differ = Object.keys(r0).filter((k) => JSON.stringify(r0[k]) !== JSON.stringify(r1[k]));
    assert.deepEqual(differ, [], 'the same result, number for number');
    assert.equal(after.result, before.result);
    await checkExports(page, name);
    assert.deepEqual(problems, []);
    await context.close();
  });
}

test('parking: the cold search shows its progress through the worker protocol; cancel stops it and planning goes on', async () => {
  const { page, problems } = await openPage(env.context, `${env.base}/demos/parking/`);
  await ready(page, DEMOS.parking);
  const search = async () => {
    await page.getByRole('button', { name: 'search all sequences' }).click();
    await page.waitForFunction(() => window.kinolab.planner.progressLog.length >= 2, null, { timeout: 30000 });
  };
  await search();
  const shown = await page.locator('.progress-row .progress-text').textContent();
  assert.match(shown, /^\d+ %/, `the progress row shows a percentage (${shown})`);
  await page.waitForFunction(() => window.kinolab.settled, null, { timeout: 60000 });
  const log = await page.evaluate(() => window.kinolab.planner.progressLog);
  assert.ok(log.every((f) => f >= 0 && f <= 1), JSON.stringify(log));
  assert.ok(log.every((f, i) => i === 0 || f >= log[i - 1]), `the fraction never goes back: ${JSON.stringify(log)}`);
  assert.ok(await page.locator('.progress-row').isHidden(), 'the row goes when the search ends');
  // cancel a second search midway; the next plan runs in a respawned worker
  await search();
  const before = await page.evaluate(() => ({ cancelled: window.kinolab.planner.cancelled, plans: window.kinolab.planner.plans }));
  await page.locator('.progress-row button').click();
  const after = await page.evaluate(() => ({ cancelled: window.kinolab.planner.cancelled, plans: window.kinolab.planner.plans, busy: window.kinolab.planner.busy }));
  assert.deepEqual(after, { cancelled: before.cancelled + 1, plans: before.plans, busy: false });
  assert.ok(await page.locator('.progress-row').isHidden());
  await drag(page, DEMOS.parking);
  const r = await page.evaluate(() => ({ plans: window.kinolab.planner.plans, length: window.kinolab.result()?.totalLength }));
  assert.ok(r.plans > before.plans && r.length > 0, JSON.stringify(r));
  assert.deepEqual(problems, []);
});

/** Width, height of a PNG, after checking its chunks' CRCs and inflating its image data. */
function decodePng(buf) {
  assert.deepEqual([...buf.subarray(0, 8)], [137, 80, 78, 71, 13, 10, 26, 10], 'PNG signature');
  const crcTable = Array.from({ length: 256 }, (_, n) => { let c = n; for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1; return c >>> 0; });
  const crc = (b) => { let c = 0xffffffff; for (const x of b) c = crcTable[(c ^ x) & 0xff] ^ (c >>> 8); return (c ^ 0xffffffff) >>> 0; };
  let off = 8, w = 0, h = 0, colorType = 0, depth = 0;
  const idat = [];
  while (off < buf.length) {
    const len = buf.readUInt32BE(off), type = buf.subarray(off + 4, off + 8).toString('ascii');
    const body = buf.subarray(off + 8, off + 8 + len);
    assert.equal(buf.readUInt32BE(off + 8 + len), crc(buf.subarray(off + 4, off + 8 + len)), `CRC of ${type}`);
    if (type === 'IHDR') { w = body.readUInt32BE(0); h = body.readUInt32BE(4); depth = body[8]; colorType = body[9]; }
    if (type === 'IDAT') idat.push(body);
    off += 12 + len;
    if (type === 'IEND') break;
  }
  const channels = { 2: 3, 6: 4 }[colorType];
  assert.ok(channels && depth === 8, `8-bit RGB(A) (colour type ${colorType}, depth ${depth})`);
  assert.equal(inflateSync(Buffer.concat(idat)).length, h * (1 + w * channels), 'image data inflates to the image size');
  return { w, h };
}

/** Every export of the page's current result is a valid file; copy-as-code reproduces it in Node. */
async function checkExports(page, name) {
  const out = await page.evaluate(async () => {
    const k = window.kinolab, ex = await import(new URL('../../lib/export.js', location.href).href);
    const svg = k.exports.svg();
    const doc = new DOMParser().parseFromString(svg, 'image/svg+xml');
    const canvas = k.exports.canvas();
    const samples = k.exports.samples();
    return {
      png: await k.exports.png(),
      canvas: { w: canvas.width, h: canvas.height, cssW: canvas.getBoundingClientRect().width, dpr: devicePixelRatio },
      svgOk: !doc.querySelector('parsererror') && doc.documentElement.nodeName === 'svg',
      svgPaths: doc.querySelectorAll('path').length,
      csv: k.exports.csv(),
      columns: Object.fromEntries(Object.entries(samples).map(([c, v]) => [c, Array.from(v)])),
      jsonEqual: JSON.stringify(JSON.parse(k.exports.json())) === JSON.stringify(ex.plain(k.result())),
      code: k.exports.code(),
      keys: ex.keyNumbers(k.result(), k.exports.keys()),
    };
  });
  // PNG: decodes, at device pixel ratio
  const png = decodePng(Buffer.from(out.png.split(',')[1], 'base64'));
  assert.deepEqual([png.w, png.h], [out.canvas.w, out.canvas.h]);
  if (name !== 'airplane' && name !== 'velocity') assert.equal(png.w, Math.round(out.canvas.cssW * 2), 'the canvas at devicePixelRatio 2');
  // SVG: parses, has the drawing
  assert.ok(out.svgOk, 'the SVG parses');
  assert.ok(out.svgPaths > 3, `the SVG has paths (${out.svgPaths})`);
  // CSV: the header and one row per sample, the numbers of the result
  const lines = out.csv.trim().split('\n');
  const cols = Object.keys(out.columns);
  assert.ok(cols.length >= 2);
  assert.equal(lines[0], cols.join(','));
  const n = out.columns[cols[0]].length;
  assert.ok(n > 10, `${n} samples`);
  assert.equal(lines.length, 1 + n);
  const row = lines[Math.floor(n / 2) + 1].split(',').map(Number);
  assert.deepEqual(row, cols.map((c) => out.columns[c][Math.floor(n / 2)]));
  // JSON equals result()
  assert.ok(out.jsonEqual, 'JSON export = result()');
  // copy as code, run in Node
  const file = join(work, `${name}.mjs`);
  writeFileSync(file, out.code);
  const printed = JSON.parse(execFileSync(process.execPath, [file], { cwd: work, encoding: 'utf8' }));
  assert.ok(Object.keys(out.keys).length >= 2, `key numbers ${JSON.stringify(out.keys)}`);
  for (const [k, v] of Object.entries(out.keys)) {
    if (typeof v === 'number') assert.ok(Math.abs(printed[k] - v) <= 1e-9 * Math.max(1, Math.abs(v)), `${k}: Node ${printed[k]} vs page ${v}`);
    else assert.equal(printed[k], v, k);
  }
}
