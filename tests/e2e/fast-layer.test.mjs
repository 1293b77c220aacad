// The JS layer's fast path (js/fast.js over src/wasm/fast.rs) against the raw exports it stands
// in for: on seeded random options, good and bad, both give the same result (deep-equal, the
// same JSON text) or the same error (message and kind); `planner(…, { reuse: true })` writes
// into its previous result and gives the same numbers as a fresh call; and the fast path
// survives the wasm memory growing under it. Needs pkg/ (scripts/build.sh). No browser.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

const PKG = new URL('../../pkg/', import.meta.url);
const k = await import(new URL('index.js', PKG));
await k.load(readFileSync(new URL('kinolab_bg.wasm', PKG)));
const raw = k.raw;
const { counts } = await import(new URL('fast.js', PKG));

/** A seeded generator (mulberry32). */
function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** The outcome of a call: its result, or its error's name, message and kind. */
function outcome(f, o) {
  try {
    return { ok: true, value: f(o) };
  } catch (e) {
    return { ok: false, error: { name: e?.name, message: e?.message, kind: e?.kind } };
  }
}

function same(fn, o, what) {
  const a = outcome(raw[fn], o);
  const before = counts.fast;
  const b = outcome(k[fn], o);
  if (b.ok && counts.fast > before) taken++;
  assert.deepStrictEqual(b, a, `${fn} ${what}`);
  if (a.ok) assert.equal(JSON.stringify(b.value), JSON.stringify(a.value), `${fn} ${what}: key order`);
  return a.ok;
}

/** Calls (since the last `fresh()`) that the fast path answered itself. */
let taken = 0;
const fresh = () => { taken = 0; };

/** Occasionally spoil one value of `o` (a path of keys) the way users do. */
const SPOILERS = [NaN, Infinity, -1, 0, -0, '3', null, undefined, [], {}, 1e300, 0.5, true];

function spoil(r, o, paths) {
  if (r() < 0.5) return o;
  const path = paths[Math.floor(r() * paths.length)];
  const bad = structuredClone(o);
  let at = bad;
  for (const key of path.slice(0, -1)) at = at[key];
  at[path[path.length - 1]] = SPOILERS[Math.floor(r() * SPOILERS.length)];
  return bad;
}

const angle = (r) => (r() - 0.5) * 4 * Math.PI;
const coord = (r, s = 10) => (r() - 0.5) * 2 * s;

test('dubinsPath: the fast path answers as the raw export on 400 seeded options, good and bad', () => {
  fresh();
  const r = rng(1);
  let good = 0;
  for (let i = 0; i < 400; i++) {
    const o = {
      start: { x: coord(r), y: coord(r), theta: angle(r) },
      goal: { x: coord(r), y: coord(r), theta: angle(r) },
      radius: 0.2 + r() * 3,
    };
    if (r() < 0.7) o.samples = 2 + Math.floor(r() * 300);
    if (r() < 0.05) o.extra = 1;
    const paths = [['start', 'x'], ['goal', 'theta'], ['radius'], ['samples'], ['start'], ['goal', 'y']];
    if (same('dubinsPath', spoil(r, o, paths), `#${i}`)) good++;
  }
  assert.ok(good > 200, `${good} of 400 succeed`);
  assert.ok(taken > 0.9 * good, `the fast path answered ${taken} of the ${good} good calls`);
});

test('dubinsAirplane: the fast path answers as the raw export on 300 seeded options, every regime', () => {
  fresh();
  const r = rng(2);
  let good = 0;
  const regimes = new Set();
  let prefer = null;
  for (let i = 0; i < 300; i++) {
    const o = {
      start: { x: coord(r, 300), y: coord(r, 300), z: coord(r, 200), theta: angle(r) },
      goal: { x: coord(r, 300), y: coord(r, 300), z: coord(r, 200), theta: angle(r) },
      radius: 30 + r() * 80, speed: 10 + r() * 20, climbRate: 0.5 + r() * 4,
      samples: 2 + Math.floor(r() * 100),
    };
    if (r() < 0.3) o.sinkRate = 0.5 + r() * 4;
    if (r() < 0.3) o.helix = r() < 0.5 ? 'owen' : 'single';
    if (r() < 0.3) o.medium = r() < 0.5 ? 'first' : 'smoothest';
    if (r() < 0.2) o.airspeed = 30 + r() * 10;
    if (prefer && r() < 0.4) Object.assign(o, prefer);
    const paths = [['start', 'z'], ['radius'], ['climbRate'], ['samples'], ['helix'], ['sinkRate']];
    const given = spoil(r, o, paths);
    if (same('dubinsAirplane', given, `#${i}`)) {
      good++;
      const v = raw.dubinsAirplane(given);
      regimes.add(v.regime);
      if (v.family) prefer = { prefer: v.family, warmStart: v.familyParameter };
    }
  }
  assert.ok(good > 150, `${good} of 300 succeed`);
  assert.ok(taken > 0.9 * good, `the fast path answered ${taken} of the ${good} good calls`);
  assert.deepEqual([...regimes].sort(), ['high', 'low', 'medium', 'medium-gap'].filter((g) => regimes.has(g)));
  assert.ok(regimes.has('low') && regimes.has('medium') && regimes.has('high'), [...regimes].join(' '));
});

test('eta3Spline: the fast path answers as the raw export on 300 seeded options, good and bad', () => {
  fresh();
  const r = rng(3);
  let good = 0;
  for (let i = 0; i < 300; i++) {
    const o = {
      start: { x: 0, y: 0, theta: angle(r) / 4 },
      end: { x: 5 + coord(r, 5), y: coord(r, 5), theta: angle(r) / 4 },
      eta: [5 + r() * 10, 5 + r() * 10, coord(r), coord(r), coord(r, 30), coord(r, 30)],
    };
    if (r() < 0.5) o.start.kappa = coord(r, 0.3);
    if (r() < 0.3) o.end.dkappa = coord(r, 0.1);
    if (r() < 0.7) o.samples = 2 + Math.floor(r() * 200);
    if (r() < 0.05) o.eta = o.eta.slice(0, 2 + Math.floor(r() * 6));
    const paths = [['start', 'x'], ['end', 'kappa'], ['eta', 0], ['eta'], ['samples'], ['end']];
    if (same('eta3Spline', spoil(r, o, paths), `#${i}`)) good++;
  }
  assert.ok(good > 150, `${good} of 300 succeed`);
  assert.ok(taken > 0.9 * good, `the fast path answered ${taken} of the ${good} good calls`);
});

test('planVelocity: the fast path answers as the raw export on 400 seeded options, good and bad', () => {
  fresh();
  const r = rng(5);
  let good = 0;
  const families = new Set();
  for (let i = 0; i < 400; i++) {
    const o = { distance: 0.5 + r() * 20, v0: r() * 2, a0: (r() - 0.5) * 2, vf: r() * 2, af: (r() - 0.5) * 2, jMax: 0.2 + r() * 3 };
    if (r() < 0.5) o.aMax = 1 + r() * 2;
    if (r() < 0.5) o.vMax = 2.5 + r() * 2;
    if (r() < 0.7) o.samples = 2 + Math.floor(r() * 300);
    if (r() < 0.05) o.method = 'exact';
    if (r() < 0.03) o.teaching = true;
    if (r() < 0.03) o.steps = 20;
    const paths = [['distance'], ['jMax'], ['aMax'], ['v0'], ['samples'], ['vMin']];
    const given = spoil(r, o, paths);
    if (same('planVelocity', given, `#${i}`)) {
      good++;
      families.add(raw.planVelocity(given).family);
    }
  }
  assert.ok(good > 100, `${good} of 400 succeed`);
  // (the teaching table, an LP request and results with a warning go to the raw export)
  assert.ok(taken > 0.8 * good, `the fast path answered ${taken} of the ${good} good calls`);
  assert.ok(families.size >= 4, [...families].join(' '));
});

test('the fast path leaves odd values to the raw export: typed arrays, proxies, getters, prototypes', () => {
  const o = { start: { x: 0, y: 0, theta: 0 }, goal: { x: 4, y: 4, theta: 1.57 }, radius: 1, samples: 20 };
  same('dubinsPath', o, 'plain');
  same('dubinsPath', { ...o, start: new Proxy(o.start, {}) }, 'a proxy');
  same('dubinsPath', { ...o, start: Object.create({ x: 0, y: 0, theta: 0 }) }, 'inherited fields');
  same('dubinsPath', { ...o, get radius() { throw new Error('no radius'); } }, 'a throwing getter');
  same('dubinsPath', Object.assign(Object.create(null), o), 'a null prototype');
  same('dubinsPath', null, 'null');
  same('dubinsPath', undefined, 'undefined');
  same('dubinsPath', 'dubins', 'a string');
  same('dubinsPath', { ...o, samples: 200.5 }, 'a fractional count');
  same('dubinsPath', { ...o, samples: 1e21 }, 'a huge count');
  same('dubinsPath', { ...o, radius: 1e-7 }, 'a radius too small');
  const eta = { start: { x: 0, y: 0, theta: 0 }, end: { x: 12, y: 5, theta: 0.6 }, eta: new Float64Array([13, 13, 0, 0, 0, 0]) };
  same('eta3Spline', eta, 'a Float64Array');
  same('eta3Spline', { ...eta, eta: [13, 13, 0, 0, 0, NaN] }, 'NaN in eta');
  same('dubinsAirplane', { start: { x: 0, y: 0, z: 0, theta: 0 }, goal: { x: 400, y: 0, z: 300, theta: 0 }, radius: 100, speed: 20, climbRate: 2, prefer: 'F9-Q' }, 'an unknown family');
  same('dubinsAirplane', { start: { x: 0, y: 0, z: 0, theta: 0 }, goal: { x: 400, y: 0, z: 300, theta: 0 }, radius: 100, speed: 20, climbRate: 2, helix: 'twice' }, 'an unknown helix');
});

test('planner({ reuse: true }) writes into its last result: same object and arrays, same numbers as a fresh call', () => {
  const r = rng(4);
  const p = k.planner('dubinsPath', { radius: 1, samples: 50 }, { reuse: true });
  const first = p.plan({ start: { x: 0, y: 0, theta: 0 }, goal: { x: 4, y: 4, theta: 1.57 } });
  const x = first.x;
  for (let i = 0; i < 50; i++) {
    const pose = { start: { x: coord(r), y: coord(r), theta: angle(r) }, goal: { x: coord(r), y: coord(r), theta: angle(r) } };
    const got = p.plan(pose);
    assert.equal(got, first, 'the same object');
    assert.equal(got.x, x, 'the same Float64Array');
    assert.deepStrictEqual({ ...got, segments: got.segments.map((s) => ({ ...s })) }, raw.dubinsPath({ ...pose, radius: 1, samples: 50 }));
  }
  // After an error the last result stays; a new sample count gives new arrays.
  const before = first.length;
  assert.throws(() => p.plan({ start: { x: 0, y: 0, theta: 0 }, goal: { x: 1, y: 1, theta: 0 }, radius: -1 }), /radius/);
  assert.equal(first.length, before);
  const more = p.plan({ start: { x: 0, y: 0, theta: 0 }, goal: { x: 4, y: 4, theta: 1.57 }, samples: 80 });
  assert.equal(more, first);
  assert.equal(more.x.length, 80);
  assert.notEqual(more.x, x);

  const eta = k.planner('eta3Spline', { start: { x: 0, y: 0, theta: 0 }, eta: [13, 13, 0, 0, 0, 0], samples: 30 }, { reuse: true });
  const e1 = eta.plan({ end: { x: 12, y: 5, theta: 0.6 } });
  const e2 = eta.plan({ end: { x: 10, y: -3, theta: -0.4 } });
  assert.equal(e2, e1);
  assert.deepStrictEqual({ ...e2, control: { ...e2.control }, warnings: [...e2.warnings] },
    raw.eta3Spline({ start: { x: 0, y: 0, theta: 0 }, end: { x: 10, y: -3, theta: -0.4 }, eta: [13, 13, 0, 0, 0, 0], samples: 30 }));

  const vel = k.planner('planVelocity', { v0: 0, a0: 0, vf: 0, af: 0, jMax: 1, aMax: 1, vMax: 2, samples: 100 }, { reuse: true });
  const v1 = vel.plan({ distance: 10 });
  for (const distance of [3, 12, 0.7]) {
    const got = vel.plan({ distance });
    assert.equal(got, v1);
    assert.deepStrictEqual({ ...got, segments: got.segments.map((g) => ({ ...g })) },
      raw.planVelocity({ v0: 0, a0: 0, vf: 0, af: 0, jMax: 1, aMax: 1, vMax: 2, samples: 100, distance }));
  }

  const air = k.planner('dubinsAirplane', { radius: 100, speed: 20, climbRate: 2, samples: 40 }, { reuse: true });
  const start = { x: 0, y: 0, z: 0, theta: 0 };
  let kept = null;
  for (const z of [10, 60, 300, 60]) { // low, medium, high, medium: the gap and family come and go
    const got = air.plan({ start, goal: { x: 400, y: 100, z, theta: 1 } });
    kept ??= got;
    assert.equal(got, kept, 'the same object');
    const want = raw.dubinsAirplane({ start, goal: { x: 400, y: 100, z, theta: 1 }, radius: 100, speed: 20, climbRate: 2, samples: 40 });
    assert.deepStrictEqual(JSON.parse(JSON.stringify(got, (_, v) => (v instanceof Float64Array ? [...v] : v))),
      JSON.parse(JSON.stringify(want, (_, v) => (v instanceof Float64Array ? [...v] : v))), `z = ${z}`);
  }
});

test('planner({ reuse: true }): arrays a user replaced are refilled, others stay; a plain call after a kept one is new', () => {
  const base = { start: { x: 0, y: 0, theta: 0 }, radius: 1, samples: 40 };
  const p = k.planner('dubinsPath', base, { reuse: true });
  const goal = (x) => ({ goal: { x, y: 2, theta: 1 } });
  const first = p.plan(goal(4));
  p.plan(goal(5)); // the kept block, refilled in one copy
  const mine = new Float64Array(40);
  first.x = mine; // a user's own array of the right length: refilled one by one with the rest
  const { s } = first;
  const got = p.plan(goal(6));
  assert.equal(got.x, mine);
  assert.equal(got.s, s);
  const want = raw.dubinsPath({ ...base, ...goal(6) });
  assert.deepStrictEqual({ ...got, segments: got.segments.map((g) => ({ ...g })) }, want);
  first.y = new Float64Array(3); // the wrong length: new arrays
  const again = p.plan(goal(7));
  assert.equal(again.y.length, 40);
  assert.deepStrictEqual({ ...again, segments: again.segments.map((g) => ({ ...g })) }, raw.dubinsPath({ ...base, ...goal(7) }));
  // A call without `into` never writes into a kept result.
  const fresh = k.dubinsPath({ ...base, ...goal(8) });
  assert.notEqual(fresh.x, again.x);
  assert.deepStrictEqual(again.x, raw.dubinsPath({ ...base, ...goal(7) }).x);
});

test('planner merges options as a spread would: nested poses one level deep, own keys only, `__proto__` as data', () => {
  const p = k.planner('dubinsPath', { start: { x: 0, y: 0, theta: 0 }, goal: { x: 4, y: 4, theta: 1.57 }, radius: 1, samples: 10 });
  assert.deepStrictEqual(p.plan({ start: { x: 1 } }), raw.dubinsPath({ start: { x: 1, y: 0, theta: 0 }, goal: { x: 4, y: 4, theta: 1.57 }, radius: 1, samples: 10 }));
  assert.deepStrictEqual(p.options.start, { x: 0, y: 0, theta: 0 }, 'a call\'s changes are not kept');
  p.set({ radius: 2, goal: { y: 3 } });
  assert.deepStrictEqual(p.options, { start: { x: 0, y: 0, theta: 0 }, goal: { x: 4, y: 3, theta: 1.57 }, radius: 2, samples: 10 });
  assert.equal(Object.getPrototypeOf(p.options), Object.prototype);
  // A base with an own `__proto__` key (from JSON.parse) keeps it as a key, as `{ ...base }` does;
  // the raw export then names it.
  const q = k.planner('dubinsPath', JSON.parse('{"__proto__": {"x": 1}, "radius": 1}'));
  assert.equal(Object.getPrototypeOf(q.options), Object.prototype);
  assert.ok(Object.hasOwn(q.options, '__proto__'));
  const spread = { ...JSON.parse('{"__proto__": {"x": 1}, "radius": 1}') };
  assert.deepStrictEqual(outcome(() => q.plan(), null), outcome(() => raw.dubinsPath(spread), null));
});

test('the fast path reads wasm memory again after it has grown', () => {
  const o = { start: { x: 0, y: 0, theta: 0 }, goal: { x: 4, y: 4, theta: 1.57 }, radius: 1, samples: 100 };
  const before = k.dubinsPath(o);
  const pages = k.fastMemory().buffer.byteLength;
  // A large raw result grows the memory (and detaches the old buffer views).
  raw.dubinsPath({ ...o, samples: 100000 });
  raw.dubinsAirplane({ start: { x: 0, y: 0, z: 0, theta: 0 }, goal: { x: 400, y: 0, z: 300, theta: 0 }, radius: 100, speed: 20, climbRate: 2, samples: 100000 });
  assert.ok(k.fastMemory().buffer.byteLength > pages, 'the memory grew');
  assert.deepStrictEqual(k.dubinsPath(o), before);
  assert.deepStrictEqual(k.dubinsPath({ ...o, samples: 100000 }), raw.dubinsPath({ ...o, samples: 100000 }));
});

test('call() goes through the layer: results and errors as the raw export', () => {
  const o = { start: { x: 0, y: 0, theta: 0 }, goal: { x: 4, y: 4, theta: 1.57 }, radius: 1, samples: 10 };
  const ok = k.call('dubinsPath', o);
  assert.ok(ok.ok);
  assert.deepStrictEqual(ok.value, raw.dubinsPath(o));
  const bad = k.call('dubinsPath', { ...o, radius: NaN });
  assert.equal(bad.ok, false);
  assert.equal(bad.error.kind, 'invalid-input');
  assert.match(bad.error.message, /radius/);
});
