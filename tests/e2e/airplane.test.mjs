// End-to-end: the Dubins-airplane page. Drag the goal altitude across the medium/high
// threshold in the altitude view and check that the regime label and the helix change; drag a
// pose in the top view; type a bad radius and see the error banner, then recover. No console
// error, exception or failed request may occur.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage } from './harness.mjs';

/** Drag with the mouse from a to b (client coordinates) in `steps` moves. */
async function drag(page, [ax, ay], [bx, by], steps = 12) {
  await page.mouse.move(ax, ay);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) await page.mouse.move(ax + ((bx - ax) * i) / steps, ay + ((by - ay) * i) / steps);
  await page.mouse.up();
}

const snapshot = (page) => page.evaluate(() => {
  const r = window.kinolab.result;
  return {
    label: document.getElementById('regime').textContent,
    dataRegime: document.getElementById('regime').dataset.regime,
    regime: r.regime, turns: r.helixTurns, duration: r.duration, ground: r.groundLength,
    helixRadius: r.helixRadius, method: r.method, thresholds: r.thresholds,
    z0: window.kinolab.state.start.z, z1: window.kinolab.state.goal.z,
    speed: window.kinolab.state.speed, w: window.kinolab.state.climbRate,
    banner: document.getElementById('error').hidden ? null : document.getElementById('error').textContent,
    zEnd: r.z[r.z.length - 1],
  };
});

test('airplane page: altitude drag across the medium/high threshold changes regime and helix', async () => {
  const { base, context, close } = await launch();
  try {
    const { page, problems } = await openPage(context, `${base}/demos/airplane/`);
    await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 15000 });

    const s0 = await snapshot(page);
    assert.equal(s0.regime, 'medium');
    assert.equal(s0.dataRegime, 'medium');
    assert.match(s0.label, /^medium altitude$/);
    assert.equal(s0.turns, 0);
    assert.equal(s0.banner, null);
    // medium: saturated climb, ground length = h = |Δz|·v/w exactly
    assert.ok(Math.abs(s0.ground - ((s0.z1 - s0.z0) * s0.speed) / s0.w) < 1e-6 * s0.ground);
    const high = s0.z0 + s0.thresholds.climbHigh;

    // Drag the goal altitude up, across (Δ + 2πρ)·w/v, into the high band.
    const from = await page.evaluate(() => window.kinolab.altitudeHandleClient());
    const to = await page.evaluate((z) => window.kinolab.altitudeClient(z), s0.z0 + 1.4 * s0.thresholds.climbHigh);
    await drag(page, from, to);
    const s1 = await snapshot(page);
    assert.ok(s1.z1 > high, `goal z ${s1.z1} should be above the high threshold ${high}`);
    assert.equal(s1.regime, 'high');
    assert.equal(s1.dataRegime, 'high');
    assert.match(s1.label, /^high altitude$/);
    assert.ok(s1.turns >= 1, `helix turns ${s1.turns}`);
    assert.equal(s1.method, 'helix-owen');
    assert.ok(Math.abs(s1.duration - (s1.z1 - s1.z0) / s1.w) < 1e-9 * s1.duration, 'high: duration = Δz / w');
    assert.ok(Math.abs(s1.zEnd - s1.z1) < 1e-9 * Math.abs(s1.z1));

    // Further up: more turns (Owen's k grows with the altitude change).
    const from2 = await page.evaluate(() => window.kinolab.altitudeHandleClient());
    const range = await page.evaluate(() => window.kinolab.side.range);
    await drag(page, from2, await page.evaluate((z) => window.kinolab.altitudeClient(z), range[1] - 1));
    const s2 = await snapshot(page);
    assert.equal(s2.regime, 'high');
    assert.ok(s2.z1 > s1.z1 && s2.turns > s1.turns, `turns ${s1.turns} → ${s2.turns} for z ${s1.z1} → ${s2.z1}`);

    // The paper's single circle: one turn, radius (h − Δ)/2π.
    await page.click('input[name=helix][value=single]');
    const s3 = await snapshot(page);
    assert.equal(s3.turns, 1);
    assert.equal(s3.method, 'helix-single');
    assert.ok(s3.helixRadius > s2.helixRadius);

    // And back down below the threshold: medium again, no helix.
    const from3 = await page.evaluate(() => window.kinolab.altitudeHandleClient());
    const back = await page.evaluate(([z0, th]) => window.kinolab.altitudeClient(z0 + 0.5 * (th.climbLow + th.climbHigh)), [s0.z0, s0.thresholds]);
    await drag(page, from3, back);
    const s4 = await snapshot(page);
    assert.equal(s4.regime, 'medium');
    assert.match(s4.label, /^medium altitude$/);
    assert.equal(s4.turns, 0);
    assert.ok(s4.z1 < high);

    // Drag the goal pose in the top view: still a verified path to the new goal.
    const g = await page.evaluate(() => window.kinolab.handleClient('goal'));
    await drag(page, g, [g[0] + 60, g[1] + 40]);
    const moved = await page.evaluate(() => {
      const { result: r, state } = window.kinolab;
      const n = r.x.length - 1;
      return { dx: Math.abs(r.x[n] - state.goal.x), dy: Math.abs(r.y[n] - state.goal.y), gx: state.goal.x };
    });
    assert.ok(moved.gx > 500, `goal moved to x = ${moved.gx}`);
    assert.ok(moved.dx < 1e-6 && moved.dy < 1e-6);

    // A bad radius shows the core's message; a good one clears it and the page keeps working.
    const radius = page.getByRole('textbox', { name: 'radius ρ' });
    await radius.fill('-1');
    assert.equal((await snapshot(page)).banner, 'radius must be > 0 (got -1)');
    assert.equal(await page.textContent('#regime'), 'no path');
    await radius.fill('80');
    const s5 = await snapshot(page);
    assert.equal(s5.banner, null);
    assert.ok(['low', 'medium', 'medium-gap', 'high'].includes(s5.regime));

    // The gap preset (goal 2ρ straight ahead, h = 3ρ): medium-gap with the spec's gap.
    await page.getByRole('button', { name: 'gap (goal 2ρ ahead)' }).click();
    const gap = await page.evaluate(() => ({ regime: window.kinolab.result.regime, gap: window.kinolab.result.gap, label: document.getElementById('regime').textContent }));
    assert.equal(gap.regime, 'medium-gap');
    assert.match(gap.label, /gap/);
    assert.ok(Math.abs(gap.gap.lMax - (2 * Math.PI * 80) / 3) < 1e-6 && Math.abs(gap.gap.l2 - (2 + 2 * Math.PI) * 80) < 1e-6);

    // The 3-D view rotates with a drag.
    const yaw0 = await page.evaluate(() => window.kinolab.view3d.yaw);
    const box = await page.locator('#view3d').boundingBox();
    await drag(page, [box.x + box.width / 2, box.y + box.height / 2], [box.x + box.width / 2 + 120, box.y + box.height / 2 + 30]);
    const yaw1 = await page.evaluate(() => window.kinolab.view3d.yaw);
    assert.ok(Math.abs(yaw1 - yaw0) > 0.5, `yaw ${yaw0} → ${yaw1}`);

    // The animation plays.
    await page.getByRole('button', { name: '▶ play' }).click();
    await page.waitForFunction(() => window.kinolab.animator.t > 0, null, { timeout: 5000 });

    assert.deepEqual(problems, []);
  } finally {
    await close();
  }
});
