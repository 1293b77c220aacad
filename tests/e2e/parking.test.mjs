// End-to-end: the parking page plans the default scene; dragging an obstacle into the path
// re-plans (warm-started, in the worker) into a different maneuver that stays collision-free.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage } from './harness.mjs';

/** Does the car body at (x, y, heading) overlap the polygon? Independent of the core's SAT:
 *  edge crossings or containment. */
function bodyHits(car, x, y, th, poly) {
  const c = Math.cos(th), s = Math.sin(th);
  const pt = (a, b) => [x + a * c - b * s, y + a * s + b * c];
  const w = car.width / 2, r = car.rearOverhang, f = car.wheelbase + car.frontOverhang;
  const body = [pt(-r, -w), pt(f, -w), pt(f, w), pt(-r, w)];
  const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const seg = (p1, p2, q1, q2) => (cross(q1, q2, p1) > 0) !== (cross(q1, q2, p2) > 0) && (cross(p1, p2, q1) > 0) !== (cross(p1, p2, q2) > 0);
  const inside = ([px, py], P) => {
    let inn = false;
    for (let i = 0, j = P.length - 1; i < P.length; j = i++) {
      if ((P[i][1] > py) !== (P[j][1] > py) && px < P[i][0] + ((py - P[i][1]) / (P[j][1] - P[i][1])) * (P[j][0] - P[i][0])) inn = !inn;
    }
    return inn;
  };
  for (let i = 0; i < 4; i++) for (let j = 0; j < poly.length; j++) if (seg(body[i], body[(i + 1) % 4], poly[j], poly[(j + 1) % poly.length])) return true;
  return inside(body[0], poly) || inside(poly[0], body);
}

async function settle(page) {
  await page.waitForFunction(() => window.kinolab.settled, null, { timeout: 60_000 });
}

test('parking page: dragging an obstacle into the path re-plans collision-free', async () => {
  const { base, context, close } = await launch();
  try {
    const { page, problems } = await openPage(context, `${base}/demos/parking/`);
    await page.waitForSelector('body[data-ready="true"]');
    await settle(page);
    const before = await page.evaluate(() => {
      const r = window.kinolab.result;
      const p = r.paths[0];
      return { sequence: r.sequence, x: Array.from(p.x), y: Array.from(p.y), theta: Array.from(p.theta), clearance: r.clearance };
    });
    assert.equal(before.sequence, '− +', 'thesis example 1 is solved with {p⁻₁, p⁺₂}');
    assert.ok(before.clearance > 0);
    assert.equal(await page.locator('#error').isHidden(), true);

    // A small obstacle beside the first (reverse) path, then dragged onto it.
    const k = Math.floor(before.x.length * 0.45);
    const [px, py] = [before.x[k], before.y[k]];
    const [nx, ny] = [-(before.y[k + 1] - before.y[k - 1]), before.x[k + 1] - before.x[k - 1]];
    const nl = Math.hypot(nx, ny);
    const far = [px + (4 * nx) / nl, py + (4 * ny) / nl];
    const near = [px + (1.0 * nx) / nl, py + (1.0 * ny) / nl];
    await page.evaluate(([x, y]) => window.kinolab.addObstacle(x, y, 0.8, 0.8), far);
    await settle(page);
    const from = await page.evaluate(([x, y]) => window.kinolab.toClient(x, y), far);
    const to = await page.evaluate(([x, y]) => window.kinolab.toClient(x, y), near);
    await page.mouse.move(from[0], from[1]);
    await page.mouse.down();
    for (let i = 1; i <= 12; i++) {
      await page.mouse.move(from[0] + ((to[0] - from[0]) * i) / 12, from[1] + ((to[1] - from[1]) * i) / 12);
      await page.waitForTimeout(30);
    }
    await page.mouse.up();
    await settle(page);

    const after = await page.evaluate(() => {
      const k = window.kinolab;
      const r = k.result;
      return {
        ok: r !== null,
        error: document.getElementById('error').textContent,
        paths: r && r.paths.map((p) => ({ x: Array.from(p.x), y: Array.from(p.y), theta: Array.from(p.theta) })),
        polygons: k.polygons(),
        car: k.state.car,
        clearance: r && r.clearance,
        plans: k.planner.plans,
        warm: k.planner.warmMs.length,
      };
    });
    assert.ok(after.ok, `a maneuver after the drag (banner: ${after.error})`);
    const moved = after.polygons[after.polygons.length - 1];
    const cx = moved.reduce((a, p) => a + p[0], 0) / 4, cy = moved.reduce((a, p) => a + p[1], 0) / 4;
    assert.ok(Math.hypot(cx - near[0], cy - near[1]) < 0.3, 'the obstacle was dragged where intended');
    // The old path would now hit the obstacle; the new one does not.
    assert.ok(before.x.some((x, i) => bodyHits(after.car, x, before.y[i], before.theta[i], moved)), 'the old maneuver hits the moved obstacle');
    for (const p of after.paths) {
      for (let i = 0; i < p.x.length; i++) {
        for (const poly of after.polygons) assert.ok(!bodyHits(after.car, p.x[i], p.y[i], p.theta[i], poly), 'collision-free');
      }
    }
    const p0 = after.paths[0];
    const changed = p0.x.length !== before.x.length || p0.x.some((x, i) => Math.abs(x - before.x[i]) > 1e-3 || Math.abs(p0.y[i] - before.y[i]) > 1e-3);
    assert.ok(changed, 'the maneuver changed');
    assert.ok(after.clearance > 0);
    assert.ok(after.plans >= 3 && after.warm >= 1, `re-planned while dragging (plans ${after.plans}, warm ${after.warm})`);
    assert.deepEqual(problems, []);
  } finally {
    await close();
  }
});

test('parking page: an infeasible goal shows the core message in the banner and the page recovers', async () => {
  const { base, context, close } = await launch();
  try {
    const { page, problems } = await openPage(context, `${base}/demos/parking/`);
    await page.waitForSelector('body[data-ready="true"]');
    await settle(page);
    const drag = async (from, to) => {
      const a = await page.evaluate(([x, y]) => window.kinolab.toClient(x, y), from);
      const b = await page.evaluate(([x, y]) => window.kinolab.toClient(x, y), to);
      await page.mouse.move(a[0], a[1]);
      await page.mouse.down();
      for (let i = 1; i <= 6; i++) await page.mouse.move(a[0] + ((b[0] - a[0]) * i) / 6, a[1] + ((b[1] - a[1]) * i) / 6);
      await page.mouse.up();
      await settle(page);
    };
    // The goal slot dragged 1.5 m up into the garage's side wall.
    await drag([0.7, 0], [0.7, 1.5]);
    const banner = page.locator('#error');
    assert.equal(await banner.isVisible(), true);
    assert.equal(await banner.textContent(), 'no collision-free maneuver with 3 paths or fewer: the goal pose overlaps obstacle 2');
    assert.equal(await page.evaluate(() => window.kinolab.result), null);
    // Back into the garage: planned again, banner gone.
    await drag([0.7, 1.5], [0.7, 0]);
    assert.equal(await banner.isHidden(), true);
    const r = await page.evaluate(() => ({ seq: window.kinolab.result.sequence, clearance: window.kinolab.result.clearance }));
    assert.equal(r.seq, '− +');
    assert.ok(r.clearance > 0);
    assert.deepEqual(problems, []);
  } finally {
    await close();
  }
});

test('parking page: an obstacle can be selected, rotated with its knob and deleted', async () => {
  const { base, context, close } = await launch();
  try {
    const { page, problems } = await openPage(context, `${base}/demos/parking/`);
    await page.waitForSelector('body[data-ready="true"]');
    await settle(page);
    const n0 = await page.evaluate(() => window.kinolab.polygons().length);
    await page.evaluate(() => window.kinolab.addObstacle(12, 2, 0.8, 0.8));
    await settle(page);
    assert.equal(await page.evaluate(() => window.kinolab.polygons().length), n0 + 1);
    // Its knob sits 0.5 m beyond its circumradius along its x axis; turn it by 90°.
    const r = 0.4 * Math.SQRT2 + 0.5;
    const from = await page.evaluate(([x, y]) => window.kinolab.toClient(x, y), [12 + r, 2]);
    const to = await page.evaluate(([x, y]) => window.kinolab.toClient(x, y), [12, 2 + r]);
    await page.mouse.move(from[0], from[1]);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) {
      const a = (i / 8) * (Math.PI / 2);
      const p = await page.evaluate(([x, y]) => window.kinolab.toClient(x, y), [12 + r * Math.cos(a), 2 + r * Math.sin(a)]);
      await page.mouse.move(p[0], p[1]);
    }
    await page.mouse.move(to[0], to[1]);
    await page.mouse.up();
    await settle(page);
    const angle = await page.evaluate(() => window.kinolab.state.obstacles.at(-1).angle);
    assert.ok(Math.abs(angle - Math.PI / 2) < 0.05, `rotated to ${angle}`);
    await page.keyboard.press('Delete');
    await settle(page);
    assert.equal(await page.evaluate(() => window.kinolab.polygons().length), n0);
    assert.ok(await page.evaluate(() => window.kinolab.result.clearance > 0));
    assert.deepEqual(problems, []);
  } finally {
    await close();
  }
});

/** The parking page, loaded and settled, for `body(page, problems)`; closed afterwards. */
async function onParkingPage(body) {
  const { base, context, close } = await launch();
  try {
    const { page, problems } = await openPage(context, `${base}/demos/parking/`);
    await page.waitForSelector('body[data-ready="true"]');
    await settle(page);
    await body(page, problems);
  } finally {
    await close();
  }
}

test('parking page: "prefer lowest J" trades the thesis rule\'s 2-path garage entry for a cheaper 3-path one', () => onParkingPage(async (page, problems) => {
  // A garage 1.1 m wider than a mid-size car, from a 7.8 m street (the campaign's variation 38).
  await page.evaluate(() => {
    const k = window.kinolab;
    Object.assign(k.state.car, { wheelbase: 2.6, width: 1.8, rearOverhang: 0.9, frontOverhang: 0.9, maxSteer: 0.55, maxCurvatureRate: 2.5 });
    Object.assign(k.state.family, { family: 'garage', width: 2.9219072184660213, street: 7.783337548938571, startOffset: -7.156213481562979 });
    k.buildFamilyScene();
  });
  await settle(page);
  const read = () => page.evaluate(() => { const r = window.kinolab.result; return r && { sequence: r.sequence, cost: r.cost, clearance: r.clearance }; });
  const fewest = await read();
  assert.equal(fewest.sequence, '− +');
  await page.selectOption('select[aria-label="prefer"]', 'lowestCost');
  await settle(page);
  const lowest = await read();
  assert.equal(lowest.sequence.split(' ').length, 3, JSON.stringify(lowest));
  assert.ok(lowest.cost < 0.75 * fewest.cost && lowest.clearance > 0, JSON.stringify({ fewest, lowest }));
  assert.deepEqual(problems, []);
}));

test('parking page: the scene builder follows a family preset and a scene built from code', () => onParkingPage(async (page, problems) => {
  const builder = () => page.evaluate(() => ({ family: document.querySelector('select[aria-label="scene family"]').value, state: window.kinolab.state.family.family }));
  await page.selectOption('select[aria-label="preset scene"]', 'garage');
  await settle(page);
  assert.deepEqual(await builder(), { family: 'garage', state: 'garage' });
  await page.evaluate(() => { const k = window.kinolab; k.state.family.family = 'perpendicular'; k.buildFamilyScene(); });
  await settle(page);
  assert.deepEqual(await builder(), { family: 'perpendicular', state: 'perpendicular' });
  // A hand-drawn preset leaves the builder as it was.
  await page.selectOption('select[aria-label="preset scene"]', 'tight-garage');
  await settle(page);
  assert.deepEqual(await builder(), { family: 'perpendicular', state: 'perpendicular' });
  assert.deepEqual(problems, []);
}));

test('parking page: a scene family built for a custom car plans, and a cold search can be cancelled', async () => {
  const { base, context, close } = await launch();
  try {
    const { page, problems } = await openPage(context, `${base}/demos/parking/`);
    await page.waitForSelector('body[data-ready="true"]');
    await settle(page);
    // A garage 0.9 m wider than a 1.7 m wide car, from a 6.5 m street.
    const built = await page.evaluate(() => {
      const k = window.kinolab;
      k.state.car.width = 1.7;
      Object.assign(k.state.family, { family: 'garage', width: 2.6, street: 6.5, startOffset: -6 });
      const s = k.buildFamilyScene();
      return { id: s.id, obstacles: s.options.obstacles.length, width: s.options.car.width };
    });
    assert.deepEqual(built, { id: 'garage', obstacles: 6, width: 1.7 });
    await settle(page);
    const r = await page.evaluate(() => {
      const k = window.kinolab;
      const r = k.result;
      return r && { sequence: r.sequence, last: r.directions[r.directions.length - 1], clearance: r.clearance, width: k.state.car.width, polys: k.polygons().length };
    });
    assert.ok(r, `the garage scene is planned (banner: ${await page.locator('#error').textContent()})`);
    assert.equal(r.last, 1, 'nose-in: the last move is forward');
    assert.ok(r.clearance > 0);
    assert.equal(r.width, 1.7);
    assert.equal(r.polys, 6);

    // A cold search cancelled right away: the worker is replaced and the page keeps working.
    await page.evaluate(() => { window.kinolab.loadPreset('three-point-turn'); window.kinolab.cancelSearch(); });
    await settle(page);
    const c = await page.evaluate(() => ({ cancelled: window.kinolab.planner.cancelled, text: document.querySelector('#panel [aria-live]').textContent }));
    assert.equal(c.cancelled, 1);
    assert.equal(c.text, 'search cancelled');
    await page.getByRole('button', { name: 'search all sequences' }).click();
    await settle(page);
    const again = await page.evaluate(() => window.kinolab.result && window.kinolab.result.sequence);
    assert.ok(again, 'the cancelled scene is planned after all');
    assert.deepEqual(problems, []);
  } finally {
    await close();
  }
});
