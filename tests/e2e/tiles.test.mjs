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
  await page.waitForFunction(() => window.kinolab?.ready === true);
  await page.evaluate(() => { window.kinolab.setPreset('empty'); window.kinolab.plan(); });
  const first = await planned(page, 1);
  assert.ok(first.success, first.reason);
  // Paint the channel's middle cell as an obstacle.
  const [col, row] = first.channel[Math.floor(first.channel.length / 2)];
  await page.evaluate(([c, r]) => { window.kinolab.paint(c, r, 0); window.kinolab.plan(); }, [col, row]);
  const second = await planned(page, 2);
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
