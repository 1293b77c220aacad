// pkg/ as an npm package from Node, no bundler (issue #15): the package entry instantiates the
// wasm itself; every examples/node script runs and prints the numbers the planners give (the
// thesis' worked examples where there is one). Needs pkg/ (scripts/build.sh). No browser.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { readFileSync, readdirSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const REPO = resolve(fileURLToPath(new URL('../..', import.meta.url)));
const run = (file) => execFileSync(process.execPath, [join(REPO, 'examples', 'node', file)], { cwd: REPO, encoding: 'utf8' });

test('pkg/package.json: exports (a Node entry that instantiates the wasm), types', () => {
  const pkg = JSON.parse(readFileSync(join(REPO, 'pkg', 'package.json'), 'utf8'));
  assert.equal(pkg.name, 'kinolab');
  assert.equal(pkg.type, 'module');
  assert.equal(pkg.types, './index.d.ts');
  assert.equal(pkg.exports['.'].node, './node.js');
  assert.equal(pkg.exports['.'].default, './index.js');
  assert.equal(pkg.exports['.'].types, './index.d.ts');
  for (const f of pkg.files.filter((f) => f !== 'README.md' && f !== 'kinolab_bg.wasm.d.ts')) {
    assert.ok(readdirSync(join(REPO, 'pkg')).includes(f), `pkg/${f} exists`);
  }
});

test('the Node entry instantiates the wasm itself: the planners run at once, and after an error', async () => {
  // (share.test.mjs imports it by name, `kinolab`, from a project that has it installed)
  const k = await import(join(REPO, 'pkg', 'node.js'));
  const r = k.planVelocity({ distance: 3.25, v0: 0, a0: 0, vf: 2.25, af: 1.5, jMax: 0.5 });
  assert.ok(Math.abs(r.tf - 7) < 1e-9, `Example 1: tf = ${r.tf}`);
  assert.throws(() => k.planVelocity({ distance: 1, v0: 0, a0: 0, vf: 0, af: 0, jMax: -1 }), /jMax/);
  assert.ok(Math.abs(k.planVelocity({ distance: 3.25, v0: 0, a0: 0, vf: 2.25, af: 1.5, jMax: 0.5 }).tf - 7) < 1e-9, 'still works after an error');
});

test('one example script per family, each prints its summary', () => {
  const files = readdirSync(join(REPO, 'examples', 'node')).filter((f) => f.endsWith('.mjs')).sort();
  assert.deepEqual(files, ['agv.mjs', 'dubins.mjs', 'eta.mjs', 'parking.mjs', 'raceline.mjs', 'tiles.mjs', 'tracking.mjs', 'trailer.mjs', 'velocity.mjs']);
  assert.match(run('velocity.mjs'), /^planVelocity: tf = 7\.000000 s, family \w+, \d+ samples, v\(tf\) = 2\.250000 m\/s$/m);
  assert.match(run('agv.mjs'), /^agvInversion: tf = 10\.650285 s, front path 19\.1175 m/m); // spec ch3 §4.5 (README)
  const eta = run('eta.mjs');
  assert.match(eta, /^eta3Spline: length \d+\.\d{4} m, max \|κ\| \d+\.\d{4} 1\/m; end \(12\.000000, 5\.000000\)$/m);
  assert.match(eta, /^eta4Spline: length \d+\.\d{4} m/m);
  assert.match(run('parking.mjs'), /^planParking \(.+\): .+, J = \d+\.\d{4}, length \d+\.\d{3} m, clearance \d+\.\d{3} m, [1-3] paths$/m);
  assert.match(run('trailer.mjs'), /^planTrailer: δ_max = 0\.\d{4} rad, s_f = \d+\.\d{3} m, 200 samples$/m);
  const dubins = run('dubins.mjs');
  assert.match(dubins, /^dubinsPath: [LRS]{3}, length \d+\.\d{4} m$/m);
  assert.match(dubins, /^dubinsAirplane: (low|medium|medium-gap|high) altitude, duration \d+\.\d{4} s/m);
  // Tracking at the thesis parameters (spec ch4 §6.4): Method A's inputs are continuous at kT, Samson's jump.
  const tracking = run('tracking.mjs');
  const jumps = [...tracking.matchAll(/^simulateTracking \((convex|samson)\): max ‖e‖ = (\d+\.\d{4}) m, .*jump of ω at kT (\d+\.\d{4}) rad\/s$/gm)];
  assert.deepEqual(jumps.map((m) => m[1]), ['convex', 'samson'], tracking);
  assert.equal(Number(jumps[0][3]), 0);
  assert.ok(Number(jumps[1][3]) > 1e-3);
  // The race line on the thesis ellipse (seed001 §4.4: 453.963 m; 18.058 s at ds 1, ds 2 within 0.2 %).
  const race = /^raceLine: track 453\.963 m; minimum curvature (\d+\.\d{3}) s, optimal (\d+\.\d{3}) s \(converged after (\d+) SCP iterations\)/m.exec(run('raceline.mjs'));
  assert.ok(race, 'raceline summary');
  assert.ok(Math.abs(Number(race[2]) - 18.058) / 18.058 < 2e-3 && Number(race[2]) < Number(race[1]), race[0]);
  const tiles = run('tiles.mjs');
  assert.match(tiles, /^planTiles \(tiles\): travel time \d+\.\d{3} s through \d+ cells, \d+ samples$/m);
  assert.match(tiles, /^planTiles \(rrt\): travel time \d+\.\d{3} s through \d+ cells, \d+ samples$/m);
});
