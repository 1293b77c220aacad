// End-to-end: the truck-and-trailer page loads the thesis example, dragging the goal replans
// (δ(s) plot data and the animated truck path change), an optimisation runs in the worker,
// bad input shows in the banner and the page recovers; no console errors.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const snapshot = (page) => page.evaluate(() => {
  const k = window.kinolab;
  return {
    deltaMax: k.result.deltaMax,
    length: k.result.length,
    plotY: Array.from(k.plots.delta.data[1]),
    plotX: Array.from(k.plots.delta.data[0]),
    path: k.animationPath(11),
    goal: { ...k.state.goal },
  };
});

test('trailer page: drag the goal, optimise, errors', async () => {
  const { page, problems } = await openPage(env.context, `${env.base}/demos/trailer/`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 20000 });

  // The thesis example with the (2.86) optimum: δ_max = 0.7314, s_f = 24.200 (spec §6.3).
  const a = await snapshot(page);
  assert.ok(Math.abs(a.deltaMax - 0.7314) < 1e-4, `δ_max ${a.deltaMax}`);
  assert.ok(Math.abs(a.length - 24.1998) < 1e-3, `s_f ${a.length}`);
  assert.equal(a.plotY.length, 300);
  assert.ok(Math.abs(a.plotY[0] - Math.PI / 12) < 1e-9, 'δ(0) = π/12');
  assert.ok(Math.abs(a.plotX.at(-1) - a.length) < 1e-9);
  // The animated truck starts at its rear-axle position (18 − 2√2, 3 + 2√2) and ends at (−4, 0).
  assert.ok(Math.abs(a.path[0][0] - (18 - 2 * Math.SQRT2)) < 1e-6 && Math.abs(a.path[0][1] - (3 + 2 * Math.SQRT2)) < 1e-6);
  assert.ok(Math.abs(a.path[10][0] + 4) < 1e-6 && Math.abs(a.path[10][1]) < 1e-6);

  // Drag the goal B 3 m up (the view's scale gives the pixel distance).
  const [gx, gy] = await page.evaluate(() => window.kinolab.handleClient('goal', 'pos'));
  const scale = await page.evaluate(() => window.kinolab.view.scale);
  await page.mouse.move(gx, gy);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(gx + i * 0.1 * scale, gy - i * 0.3 * scale);
  await page.mouse.up();
  await page.waitForTimeout(100);
  const b = await snapshot(page);
  assert.ok(Math.abs(b.goal.x - 1) < 0.05 && Math.abs(b.goal.y - 3) < 0.05, `goal moved to ${JSON.stringify(b.goal)}`);
  assert.notDeepEqual(b.plotY, a.plotY, 'δ(s) plot data changed');
  assert.ok(Math.abs(b.deltaMax - a.deltaMax) > 1e-3, `δ_max changed: ${a.deltaMax} → ${b.deltaMax}`);
  // The truck's animated path ends d1 = 4 m ahead of the new goal along its heading π.
  assert.ok(Math.abs(b.path[10][0] - (b.goal.x - 4)) < 1e-3 && Math.abs(b.path[10][1] - b.goal.y) < 1e-3, JSON.stringify(b.path[10]));
  const moved = b.path.slice(1).some((p, i) => Math.hypot(p[0] - a.path[i + 1][0], p[1] - a.path[i + 1][1]) > 0.1);
  assert.ok(moved, 'the animation path changed');
  // The animation follows the new path: scrub to the end, the truck stands at the new end.
  const end = await page.evaluate(() => { const k = window.kinolab; k.animator.seek(k.animator.duration); return k.animationPath(2)[1]; });
  assert.ok(Math.abs(end[0] - (b.goal.x - 4)) < 1e-3);

  // Back to the thesis example and solve (2.86) in the worker: δ_max ≈ 0.7294 (spec §6.3).
  await page.getByRole('button', { name: 'Thesis §2.2.3' }).click();
  await page.getByRole('button', { name: 'Solve (2.86)' }).click();
  await page.waitForFunction(() => !window.kinolab.busy && window.kinolab.result.deltaMax < 0.7305, null, { timeout: 20000 });
  const c = await snapshot(page);
  assert.ok(Math.abs(c.deltaMax - 0.7294) < 3e-4, `optimised δ_max ${c.deltaMax}`);
  const readout = await page.locator('dl.readout').textContent();
  assert.match(readout, /\(2\.86\): \d+ evaluations/);

  // Bad input: η1 = −1 typed in its field shows the core's message; a valid value recovers.
  const eta1 = page.getByRole('textbox', { name: 'η1', exact: true });
  await eta1.fill('-1');
  await page.waitForFunction(() => !document.getElementById('error').hidden);
  assert.equal(await page.locator('#error').textContent(), 'η1 must be > 0 (got -1)');
  await eta1.fill('30');
  await page.waitForFunction(() => document.getElementById('error').hidden);
  // A jack-knifed start (hitch angle 95°) is rejected with the reason; a valid angle recovers.
  const phi = page.getByRole('textbox', { name: 'φ' }).first();
  await phi.fill('95');
  await page.waitForFunction(() => !document.getElementById('error').hidden);
  assert.match(await page.locator('#error').textContent(), /hitch angle .* jack-knifed/);
  await phi.fill('-45');
  await page.waitForFunction(() => document.getElementById('error').hidden);

  // Backward: push the trailer from the thesis goal back to its start along the same path.
  await page.getByRole('button', { name: 'push it back (backward)' }).click();
  const d = await page.evaluate(() => {
    const r = window.kinolab.result;
    return { deltaMax: r.deltaMax, pushing: Array.from(r.speedRatio).every((v) => v < 0), path: window.kinolab.animationPath(2), warnings: document.getElementById('warnings').textContent };
  });
  assert.ok(Math.abs(d.deltaMax - 0.7314) < 1e-4, `backward δ_max ${d.deltaMax}`);
  assert.ok(d.pushing, 'the truck speed is negative along the whole path');
  assert.ok(Math.abs(d.path[0][0] + 4) < 1e-6 && Math.abs(d.path[1][0] - (18 - 2 * Math.SQRT2)) < 1e-6, JSON.stringify(d.path));
  assert.match(d.warnings, /open-loop unstable/);

  assert.deepEqual(problems, []);
});

test('trailer page: obstacle preset, drag an obstacle, optimise around it', async () => {
  const { page, problems } = await openPage(env.context, `${env.base}/demos/trailer/`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 20000 });

  // The preset puts a box on the thesis optimum's path: the core reports the collision by name.
  await page.getByRole('button', { name: 'obstacle in the way' }).click();
  const a = await page.evaluate(() => {
    const r = window.kinolab.result;
    return { n: window.kinolab.state.obstacles.length, collides: r.collides, clearance: r.clearance, obstacle: r.collision?.obstacle, hits: Array.from(r.hits.trailer).filter((h) => h).length, warnings: document.getElementById('warnings').textContent };
  });
  assert.equal(a.n, 2);
  assert.ok(a.collides && a.clearance < 0 && a.obstacle === 1, JSON.stringify(a));
  assert.ok(a.hits > 0);
  assert.match(a.warnings, /hits obstacle 1 at s = \d+\.\d\d m/);

  // Drag obstacle 2 (the wall) 1 m down: it moves and the path is re-checked.
  const before = await page.evaluate(() => window.kinolab.state.obstacles[1][0].slice());
  const [ox, oy] = await page.evaluate(() => window.kinolab.obstacleClient(1));
  const scale = await page.evaluate(() => window.kinolab.view.scale);
  await page.mouse.move(ox, oy);
  await page.mouse.down();
  for (let i = 1; i <= 5; i++) await page.mouse.move(ox, oy + i * 0.2 * scale);
  await page.mouse.up();
  const after = await page.evaluate(() => window.kinolab.state.obstacles[1][0].slice());
  assert.ok(Math.abs(after[0] - before[0]) < 1e-9 && Math.abs(after[1] - (before[1] - 1)) < 0.02, `${before} → ${after}`);

  // Optimise (2.86) among the obstacles (in the worker): the path is clear.
  await page.getByRole('button', { name: 'Solve (2.86)' }).click();
  await page.waitForFunction(() => !window.kinolab.busy && window.kinolab.result.clearance > 0, null, { timeout: 60000 });
  const b = await page.evaluate(() => ({ collides: window.kinolab.result.collides, clearance: window.kinolab.result.clearance, deltaMax: window.kinolab.result.deltaMax, warnings: document.getElementById('warnings').textContent }));
  assert.ok(!b.collides && b.clearance > 0.05, JSON.stringify(b));
  assert.doesNotMatch(b.warnings, /hits obstacle/);
  assert.equal(await page.locator('#error').isHidden(), true);
  assert.deepEqual(problems, []);
});
