// End-to-end test of the AGV path-inversion page: it loads with the thesis example, dragging the
// end pose recomputes the forward path, tf and the plots, bad input shows the core's message in
// the banner and the page recovers, and nothing is logged to the console.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const snapshot = (page) => page.evaluate(() => {
  const r = window.kinolab.result;
  return {
    tf: r.tf,
    sf: r.forwardLength,
    fx: Array.from(r.forward.x),
    fy: Array.from(r.forward.y),
    end: { ...window.kinolab.state.end },
    delta: Array.from(window.kinolab.plotData('delta')[1]),
    v: Array.from(window.kinolab.plotData('v')[1]),
    kappa: Array.from(window.kinolab.plotData('kappa')[1]),
    readout: document.querySelector('dl.readout').textContent,
  };
});

test('agv page: thesis example, drag the end pose, bad input, no console problems', async () => {
  const { page, problems } = await openPage(env.context, `${env.base}/demos/agv/`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 20000 });

  // The thesis example (spec §4.5).
  const a = await snapshot(page);
  assert.ok(Math.abs(a.tf - 10.650285) < 1e-6, `tf = ${a.tf}`);
  assert.ok(Math.abs(a.sf - 19.117523) < 1e-6, `sf = ${a.sf}`);
  assert.ok(a.readout.includes('10.650285 s'), a.readout);
  assert.ok(Math.abs(Math.max(...a.delta) - 0.2053) < 2e-4);
  assert.ok(Math.abs(a.fx.at(-1) - 17.1) < 1e-9 && Math.abs(a.fy.at(-1) - 8) < 1e-9);
  assert.equal(a.delta.length, 400);
  const warn = await page.locator('#warnings').textContent();
  assert.match(warn, /stop at t = 2\.000 s/);

  // Drag the end pose (B) 90 px left and 70 px down.
  const [x0, y0] = await page.evaluate(() => window.kinolab.handleClient('end'));
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(x0 - 9 * i, y0 + 7 * i);
  await page.mouse.up();
  const b = await snapshot(page);
  assert.ok(b.end.x < a.end.x - 1 && b.end.y < a.end.y - 1, `end moved to ${JSON.stringify(b.end)}`);
  assert.ok(Math.abs(b.tf - a.tf) > 1e-3, `tf ${a.tf} -> ${b.tf}`);
  assert.ok(Math.abs(b.sf - a.sf) > 1e-3, `sf ${a.sf} -> ${b.sf}`);
  // Γf now ends one wheelbase ahead of the new end pose.
  assert.ok(Math.abs(b.fx.at(-1) - (b.end.x + 1.1 * Math.cos(b.end.theta))) < 1e-9);
  assert.ok(Math.abs(b.fy.at(-1) - (b.end.y + 1.1 * Math.sin(b.end.theta))) < 1e-9);
  const differs = (p, q) => p.length !== q.length || p.some((x, i) => Math.abs(x - q[i]) > 1e-6);
  assert.ok(differs(a.delta, b.delta), 'δ(t) plot changed');
  assert.ok(differs(a.v, b.v), 'v(t) plot changed');
  assert.ok(differs(a.kappa, b.kappa), 'κ(s) plot changed');
  assert.ok(!b.readout.includes('10.650285 s'));

  // Turn the end heading with the heading handle.
  const [hx, hy] = await page.evaluate(() => window.kinolab.handleClient('end', 'head'));
  await page.mouse.move(hx, hy);
  await page.mouse.down();
  await page.mouse.move(hx - 10, hy - 25, { steps: 5 });
  await page.mouse.up();
  const c = await snapshot(page);
  assert.ok(c.end.theta > 0.2, `heading turned to ${c.end.theta}`);
  assert.ok(Math.abs(c.tf - b.tf) > 1e-4);

  // Bad input: a steering rate at standstill at A (v = 0, δ̇ ≠ 0) → the core's message.
  // (a = 0 first: stopping with a = −1 at v = 0 would undershoot v ≥ 0.)
  await page.getByRole('textbox', { name: 'a', exact: true }).first().fill('0');
  const startV = page.getByRole('textbox', { name: 'v', exact: true }).first();
  await startV.fill('0');
  const startRate = page.getByRole('textbox', { name: 'δ̇', exact: true }).first();
  await startRate.fill('0.2');
  const banner = page.locator('#error');
  await banner.waitFor({ state: 'visible' });
  assert.match(await banner.textContent(), /start: a steering rate \(deltaRate = 0\.2\) at standstill/);
  // Fix it: the banner goes away and the page solves again.
  await startRate.fill('0');
  await banner.waitFor({ state: 'hidden' });
  const d = await snapshot(page);
  assert.ok(d.tf > 0 && Number.isFinite(d.tf));
  assert.equal(await page.evaluate(() => window.kinolab.state.start.v), 0);
  // At rest the path's κ′ at A is free: changing it reshapes Γ (and Γf) there.
  await page.getByRole('textbox', { name: 'κ′rest', exact: true }).first().fill('0.3');
  const e = await snapshot(page);
  assert.ok(Math.abs(e.sf - d.sf) > 1e-6, `sf ${d.sf} -> ${e.sf}`);
  assert.ok(Math.abs(await page.evaluate(() => window.kinolab.result.rear.dkappa[0]) - 0.3) < 1e-9);

  // Not a number: the page passes it on and shows the message.
  await startV.fill('abc');
  await banner.waitFor({ state: 'visible' });
  assert.match(await banner.textContent(), /start\.v must be finite/);
  await startV.fill('1');
  await banner.waitFor({ state: 'hidden' });

  // The animation scrubber moves the vehicle (the plots' cursors follow).
  await page.evaluate(() => window.kinolab.animator.seek(window.kinolab.result.tf / 2));
  const cursor = await page.evaluate(() => window.kinolab.plots.delta.cursorX);
  const tf = await page.evaluate(() => window.kinolab.result.tf);
  assert.ok(Math.abs(cursor - tf / 2) < 1e-9);

  // The open-loop simulation toggle overlays the simulated path with its error.
  await page.getByLabel('open-loop simulation').check();
  const ol = await page.evaluate(() => window.kinolab.result.openLoop);
  assert.ok(ol && ol.finalPositionError < 1e-4, JSON.stringify(ol && ol.finalPositionError));

  // Presets solve without an error; the thesis preset restores the thesis numbers.
  for (const name of ['S-bend', 'start at rest, curved end']) {
    await page.getByRole('button', { name, exact: true }).click();
    assert.equal(await banner.isVisible(), false, `${name}: ${await banner.textContent()}`);
    const r = await page.evaluate(() => ({ tf: window.kinolab.result.tf, end: window.kinolab.state.end }));
    assert.ok(r.tf > 0 && Math.abs(r.tf - 10.650285) > 1e-3, `${name}: tf = ${r.tf}`);
  }
  await page.getByRole('button', { name: 'thesis example', exact: true }).click();
  const back = await snapshot(page);
  assert.ok(Math.abs(back.tf - 10.650285) < 1e-6 && Math.abs(back.sf - 19.117523) < 1e-6, `tf = ${back.tf}`);

  assert.deepEqual(problems, []);
  await page.close();
});
