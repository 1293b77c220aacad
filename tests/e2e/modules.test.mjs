// One wasm module per demo family (issue #9's size target): every demo page loads its own
// family's module (pkg/family/<family>/, built by scripts/build.sh) and no other wasm, each of
// those modules is at most 250 KiB gzipped and exports only its family's planners, and a page
// asked for the whole module (?kinolab=all) still works. Needs pkg/ (scripts/build.sh).
import test from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { launch, openPage } from './harness.mjs';

const PKG = fileURLToPath(new URL('../../pkg/', import.meta.url));
/** Demo folder → its family (the `data-kinolab` of its page) and the exports its page calls. */
const DEMOS = {
  eta3: ['eta', ['eta3Spline', 'eta4Spline']],
  velocity: ['velocity', ['planVelocity']],
  agv: ['agv', ['agvInversion']],
  parking: ['parking', ['planParking', 'parkingPresets', 'parkingScene']],
  trailer: ['trailer', ['planTrailer']],
  airplane: ['dubins', ['dubinsPath', 'dubinsAirplane']],
  tracking: ['tracking', ['simulateTracking']],
  raceline: ['raceline', ['raceLine']],
  tiles: ['tiles', ['planTiles']],
};
const PLANNERS = Object.values(DEMOS).flatMap(([, fns]) => fns);
const LIMIT = 250 * 1024; // 250 KiB

test('each family module is at most 250 KiB gzipped and exports only its family', async () => {
  const { load } = await import('../../pkg/index.js');
  for (const [demo, [family, fns]] of Object.entries(DEMOS)) {
    const dir = `${PKG}family/${family}/`;
    assert.ok(existsSync(`${dir}kinolab_bg.wasm`), `${dir} is missing: run bash scripts/build.sh (without KINOLAB_SPLIT=0)`);
    const gz = gzipSync(readFileSync(`${dir}kinolab_bg.wasm`), { level: 9 }).length;
    assert.ok(gz <= LIMIT, `${family} (the ${demo} page): ${gz} bytes gzipped > ${LIMIT}`);
    const layer = await import(`${dir}index.js`);
    await layer.load(readFileSync(`${dir}kinolab_bg.wasm`));
    const present = PLANNERS.filter((f) => typeof layer.raw[f] === 'function');
    assert.deepEqual(present.sort(), [...fns].sort(), `${family} exports`);
    // Another family's planner (a fast-path one too) is missing, not a broken call.
    for (const other of PLANNERS.filter((f) => !fns.includes(f))) {
      assert.throws(() => layer.call(other, {}), new RegExp(`kinolab has no function ${other}`), `${family}: ${other}`);
    }
    assert.equal(typeof layer.raw.version(), 'string');
  }
  // The whole module has every planner.
  const whole = await import('../../pkg/index.js');
  await load(readFileSync(`${PKG}kinolab_bg.wasm`));
  assert.deepEqual(PLANNERS.filter((f) => typeof whole.raw[f] !== 'function'), []);
});

test('every demo page (and its worker) loads its own family module and no other wasm', async () => {
  const { base, context, close } = await launch();
  try {
    for (const [demo, [family]] of Object.entries(DEMOS)) {
      const wasm = [];
      const seen = (r) => { if (r.url().endsWith('.wasm')) wasm.push(new URL(r.url()).pathname); };
      context.on('request', seen);
      const { page, problems } = await openPage(context, `${base}/demos/${demo}/`);
      // After the first plan (a worker, where the page has one, has loaded its module by then).
      await page.waitForFunction(() => window.kinolab?.ready !== undefined, null, { timeout: 20000 });
      await page.evaluate(() => window.kinolab.ready);
      context.off('request', seen);
      assert.ok(wasm.length >= 1, `${demo}: no wasm loaded`);
      assert.deepEqual([...new Set(wasm)], [`/pkg/family/${family}/kinolab_bg.wasm`], `${demo} loaded ${wasm}`);
      assert.deepEqual(problems, [], `${demo}: ${problems.join('; ')}`);
      await page.close();
    }
  } finally {
    await close();
  }
});

test('a page asked for the whole module (?kinolab=all) loads pkg/ and works', async () => {
  const { base, context, close } = await launch();
  try {
    const wasm = [];
    context.on('request', (r) => { if (r.url().endsWith('.wasm')) wasm.push(new URL(r.url()).pathname); });
    const { page, problems } = await openPage(context, `${base}/demos/velocity/?kinolab=all`);
    await page.waitForFunction(() => window.kinolab?.ready !== undefined, null, { timeout: 20000 });
    await page.evaluate(() => window.kinolab.ready);
    assert.ok(await page.evaluate(() => window.kinolab.result().tf > 0));
    assert.deepEqual([...new Set(wasm)], ['/pkg/kinolab_bg.wasm']);
    assert.deepEqual(problems, []);
  } finally {
    await close();
  }
});
