// End-to-end test of the tile-planner demo in headless Chromium: plan on the maze, paint an
// obstacle on the trajectory, re-plan, and check that the drawn trajectory avoids it.
// Needs pkg/ (scripts/build.sh).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

async function planned(page, n) {
  await page.waitForFunction((n) => window.kinolab.plans >= n && !window.kinolab.planning, n, { timeout: 25000 });
  return page.evaluate(() => {
    const r = window.kinolab.lastResult;
    return { success: r.success, x: Array.from(r.x), y: Array.from(r.y), channel: r.channel, reason: r.reason };
  });
}

test('painting an obstacle on the path re-routes the trajectory around it', async () => {
  const { page, problems } = await openPage(env.context, `${env.base}/demos/tiles/`);
  // The page plans its default world on load (window.kinolab.ready resolves after that plan).
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 25000 });
  const n0 = await page.evaluate(() => window.kinolab.plans);
  await page.evaluate(() => { window.kinolab.setPreset('empty'); window.kinolab.plan(); });
  const first = await planned(page, n0 + 1);
  assert.ok(first.success, first.reason);
  // Paint the channel's middle cell as an obstacle.
  const [col, row] = first.channel[Math.floor(first.channel.length / 2)];
  const n1 = await page.evaluate(() => window.kinolab.plans);
  await page.evaluate(([c, r]) => { window.kinolab.paint(c, r, 0); window.kinolab.plan(); }, [col, row]);
  const second = await planned(page, n1 + 1);
  assert.ok(second.success, second.reason);
  const d = 4;
  for (let i = 0; i < second.x.length; i++) {
    const inside = second.x[i] > col * d + 1e-3 && second.x[i] < (col + 1) * d - 1e-3
      && second.y[i] > row * d + 1e-3 && second.y[i] < (row + 1) * d - 1e-3;
    assert.ok(!inside, `sample ${i} (${second.x[i]}, ${second.y[i]}) lies in the painted obstacle (${col}, ${row})`);
  }
  assert.ok(!second.channel.some(([c, r]) => c === col && r === row));
  assert.deepEqual(problems, []);
});

test('the page plans the maze on load, then RRT on the same map, then the aircraft map; the view fits the map', async () => {
  const { page, problems } = await openPage(env.context, `${env.base}/demos/tiles/`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 25000 });
  const result = () => page.evaluate(() => {
    const r = window.kinolab.result();
    return { success: r.success, cost: r.cost, tree: r.tree ? r.tree.x.length : null, end: [r.x.at(-1), r.y.at(-1)], goal: window.kinolab.state().goal };
  });
  const settle = (n) => page.waitForFunction((m) => window.kinolab.plans > m && window.kinolab.settled, n, { timeout: 25000 });
  // The maze (the world of examples/node/tiles.mjs): TILEPLAN H = 4 through the slow door one row
  // below the start–goal line, the travel time natively (33.757 s at H = 3 … 6, 32.106 at H = 1
  // and 2; tests/tiles.rs T1 checks H = 4, 5, 6 agree).
  const a = await result();
  assert.ok(a.success);
  assert.ok(Math.abs(a.cost - 33.757) < 2e-3, `tiles cost ${a.cost}`);
  assert.equal(a.tree, null);
  const inGoal = (r) => Math.floor(r.end[0] / 4) === r.goal.col && Math.floor(r.end[1] / 4) === r.goal.row;
  assert.ok(inGoal(a), `ends in the goal cell: ${a.end}`);
  // Exact pricing (the closed-loop TILEPLAN on every edge the search pops): a cheaper maze plan
  // (32.026 s natively, tests/tiles_scenes.rs), then back to the estimate.
  let n = await page.evaluate(() => window.kinolab.plans);
  await page.selectOption('select[aria-label="pricing"]', 'exact');
  await settle(n);
  const e = await result();
  assert.ok(e.success && Math.abs(e.cost - 32.026) < 2e-3 && e.cost < a.cost, `exact ${e.cost} vs estimate ${a.cost}`);
  n = await page.evaluate(() => window.kinolab.plans);
  await page.selectOption('select[aria-label="pricing"]', 'estimate');
  await settle(n);
  // The planner choice: a seeded RRT on the same map (slower than the tiles' plan, with its tree).
  n = await page.evaluate(() => window.kinolab.plans);
  await page.selectOption('select[aria-label="planner"]', 'rrt');
  await settle(n);
  const b = await result();
  assert.ok(b.success && b.tree > 10, JSON.stringify(b));
  assert.ok(b.cost > a.cost, `RRT ${b.cost} vs tiles ${a.cost}`);
  assert.ok(inGoal(b));
  // The aircraft map (12 × 13 cells of 2 km, cost rates) with the tile planner; the view zooms out to fit it.
  n = await page.evaluate(() => window.kinolab.plans);
  await page.selectOption('select[aria-label="planner"]', 'tiles');
  await settle(n);
  n = await page.evaluate(() => window.kinolab.plans);
  await page.selectOption('select[aria-label="preset"]', 'aircraft');
  await settle(n);
  const c = await result();
  assert.ok(c.success && c.cost > 100, JSON.stringify(c));
  const fit = await page.evaluate(() => { const v = window.kinolab.view; return [v.toScreen(0, 0), v.toScreen(24000, 26000), v.width, v.height]; });
  assert.ok(fit[0][0] >= 0 && fit[1][0] <= fit[2] && fit[1][1] >= 0 && fit[0][1] <= fit[3], `the map fits the view: ${JSON.stringify(fit)}`);
  assert.deepEqual(problems, []);
});
