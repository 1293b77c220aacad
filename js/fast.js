// The typed fast path of kinolab's JS layer, for the calls a page makes on every drag
// (`dubinsPath`, `dubinsAirplane`, `eta3Spline`, `planVelocity`). Each function takes the same
// options object as the raw export, reads the fields it knows directly, writes their numbers
// into wasm memory, calls the numbers-only `…Fast` export (src/wasm/fast.rs) and builds the
// same plain result from the numbers that export wrote back. Given `into` (a previous result of the same
// function), it writes into that object and its `Float64Array`s instead of allocating new ones.
//
// Anything the fast path does not take as it is (an unknown key, a value of another type, a
// Proxy, a getter that throws, an error of the core) goes to the raw export with the caller's
// own options: the raw export reads them strictly and throws the ordinary error, so both paths
// accept, reject and answer exactly alike (tests/e2e/fast-layer.test.mjs compares them).
import * as raw from './kinolab.js';

let memory = null;
let buffer = null;
let mem = null;
/** The input area's index in `mem` (see `fastInput`). */
let input = -1;
/** How many calls took the fast path, and how many went to the raw export (for tests). */
export const counts = { fast: 0, raw: 0 };
/** Label texts by id (see `fastLabel`), and ids by text (for `prefer`). */
const labels = [];
const labelIds = new Map();

/** The wasm memory as `Float64Array`, renewed when the memory has grown: the buffer it
 *  replaced is detached, and a view of it reads as empty (a length is cheaper to read than the
 *  memory's `buffer`). */
function heap() {
  if (mem === null || mem.length === 0) {
    memory ??= raw.fastMemory();
    buffer = memory.buffer;
    mem = new Float64Array(buffer);
  }
  return mem;
}

function label(id) {
  let s = labels[id];
  if (s === undefined) {
    s = raw.fastLabel(id);
    if (typeof s !== 'string') throw new Error(`kinolab: unknown label ${id}`);
    labels[id] = s;
    labelIds.set(s, id);
    // That call may have grown the memory (detaching the view a reader is using).
    h = heap();
  }
  return s;
}

// ---- reading the options ------------------------------------------------------------------
// Each test answers "the fast path takes this as it is"; `false` (or `undefined` for a number)
// sends the call to the raw export. -0 is passed as 0, as the raw export's JSON copy does.

const OBJECT = Object.prototype;
const isNumber = (v) => typeof v === 'number' && v - v === 0;
/** A plain object (its own prototype `Object.prototype`). Each `is…` test below is one and
 *  has only the keys it names among its enumerable keys (an enumerable key someone put on
 *  `Object.prototype` counts too, and sends the call to the raw export); each compares the keys
 *  itself, with no shared callback (cheaper than a `Set` lookup or a call per key). */
const plain = (o) => o !== null && typeof o === 'object' && Object.getPrototypeOf(o) === OBJECT;
/** A required number (or `undefined` for a bad one). */
const need = (v) => (isNumber(v) ? v + 0 : undefined);
/** An optional number: NaN when not given, `undefined` for a bad one. */
const maybe = (v) => (v === undefined ? NaN : isNumber(v) ? v + 0 : undefined);

/** Writing the input area: `begin()`, then `put` each number; `good` stays true while all were. */
let w = 0;
let good = true;
function begin() {
  const m = heap();
  if (input < 0) input = raw.fastInput() / 8;
  w = input;
  good = true;
  return m;
}
function put(v) {
  if (v === undefined) good = false;
  else mem[w++] = v;
}
/** `put(need(v))` in one step (fewer calls for the optimiser to inline). */
function putNeed(v) {
  if (typeof v === 'number' && v - v === 0) mem[w++] = v + 0;
  else good = false;
}
/** `put(maybe(v))` in one step. */
function putMaybe(v) {
  if (v === undefined) mem[w++] = NaN;
  else putNeed(v);
}

// ---- writing the result -------------------------------------------------------------------
// A cursor over the numbers the export wrote.

let at = 0;
let h = null;
const num = () => {
  const v = h[at++];
  return v - v === 0 ? v : null; // as the raw export, which writes non-finite numbers as null
};
const bool = () => h[at++] === 1;
const text = () => label(h[at++]);
const optional = (read) => (h[at++] === 1 ? read() : null);
/** Copies the `n` numbers at the cursor into `dst` from index `off`, and moves the cursor past
 *  them: a few one by one, more through one view of the memory (`subarray` costs more than a
 *  new view, and more than a short loop). */
function copy(dst, off, n) {
  if (n <= 16) for (let i = 0; i < n; i++) dst[off + i] = h[at + i];
  else dst.set(new Float64Array(buffer, at * 8, n), off);
  at += n;
}
/** `n` numbers as a `Float64Array`: `old`, refilled, when it has that length. */
function floats(n, old) {
  const out = old instanceof Float64Array && old.length === n ? old : new Float64Array(n);
  copy(out, 0, n);
  return out;
}
/** The sample blocks of the results written into (see `arrays`), by result: `{ n, block,
 *  views }`, the `views` of `block` being the result's arrays as this module made them. */
const blocks = new WeakMap();
/** True while the result being read is one to write into (a planner's `{ reuse: true }`). */
let keeping = false;
/** True when `r`'s `keys` are all `Float64Array`s of `n` numbers. */
function sized(r, n, keys) {
  for (let j = 0; j < keys.length; j++) {
    const a = r[keys[j]];
    if (!(a instanceof Float64Array) || a.length !== n) return false;
  }
  return true;
}
/** The block of `r`'s `keys` arrays of `n` numbers each when they are still views, in order,
 *  of one buffer that holds nothing else (as `arrays` makes them; kept in `blocks` after the
 *  first look); else null (someone else's arrays, another sample count, a detached buffer). */
function blockOf(r, n, keys) {
  const kept = blocks.get(r);
  if (kept !== undefined && kept.n === n) {
    let j = 0;
    while (j < keys.length && r[keys[j]] === kept.views[j]) j++;
    if (j === keys.length) return kept.block;
  }
  if (!sized(r, n, keys)) return null;
  const b = r[keys[0]].buffer;
  if (b.byteLength !== 8 * n * keys.length) return null;
  const views = new Array(keys.length);
  for (let j = 0; j < keys.length; j++) {
    const a = (views[j] = r[keys[j]]);
    if (a.buffer !== b || a.byteOffset !== 8 * n * j) return null;
  }
  const block = new Float64Array(b);
  blocks.set(r, { n, block, views });
  return block;
}
/** The consecutive arrays `keys` of `n` numbers each, for `r`. Into a result being written
 *  into: its block refilled in one copy (see `blockOf`), or its arrays one by one when they all
 *  have that length; then null. Else (and for a new result) views of one new buffer (one
 *  allocation and one copy for all of them), in `keys`' order, which the caller stores by name
 *  (a store by a computed key that adds a property can turn an object with many of them into a
 *  slow dictionary). */
function arrays(r, n, keys) {
  const m = keys.length;
  if (keeping) {
    const block = blockOf(r, n, keys);
    if (block !== null) {
      copy(block, 0, n * m);
      return null;
    }
    if (sized(r, n, keys)) {
      for (let j = 0; j < m; j++) copy(r[keys[j]], 0, n);
      return null;
    }
  }
  const fresh = new Float64Array(n * m);
  copy(fresh, 0, n * m);
  const b = fresh.buffer;
  const views = new Array(m);
  for (let j = 0; j < m; j++) views[j] = new Float64Array(b, 8 * n * j, n);
  return views;
}
/** `n` objects, each read by `read(prev)`: `prev` is `old`'s object at that index to write
 *  into (when `old` is a list of that length), else null. */
function list(old, n, read) {
  const keep = Array.isArray(old) && old.length === n;
  const out = keep ? old : new Array(n);
  for (let j = 0; j < n; j++) {
    const prev = keep ? out[j] : null;
    out[j] = read(prev !== null && typeof prev === 'object' ? prev : null);
  }
  return out;
}
/** The segments (count, then kind, length, radius each), reusing `old`'s objects. */
const segments = (old) => list(old, h[at++], segment);
/** One Dubins segment (kind, length, radius), into `s` when given. */
function segment(s) {
  const kind = text(), length = num(), radius = num();
  if (s === null) return { kind, length, radius };
  s.kind = kind;
  s.length = length;
  s.radius = radius;
  return s;
}
/** `into` when it is a result object to write into, else a new object. */
const target = (into) => (into !== null && typeof into === 'object' ? into : null);

/** Start reading at the address `ptr` returned by a `…Fast` export. */
function open(ptr) {
  h = heap();
  at = ptr / 8;
}

/** One call: `write(options)` `put`s the options' numbers into the input area and returns what
 *  `read` needs (e.g. the sample count), or `false` when the fast path does not take them as
 *  they are; then the numbers-only export `fast` runs, and `read(r, written)` fills the result
 *  `r` (`into`, or a new object). A shape `write` refuses, a number it could not `put`, a throw
 *  and an error of the core (`fast` returns 0) all go to the raw export `slow` with the caller's
 *  own options. */
function call(options, into, write, fast, slow, read) {
  let ptr = 0, written = false;
  try {
    begin();
    written = write(options);
    if (written !== false && good) ptr = fast();
  } catch {
    ptr = 0;
  }
  if (ptr === 0) {
    counts.raw++;
    return slow(options);
  }
  counts.fast++;
  open(ptr);
  const r = target(into);
  keeping = r !== null;
  return read(r ?? {}, written);
}

// ---- dubinsPath ---------------------------------------------------------------------------

/** A pose: x, y, theta. */
function isPose(o) {
  if (!plain(o)) return false;
  for (const k in o) if (k !== 'x' && k !== 'y' && k !== 'theta') return false;
  return true;
}
/** `dubinsPath`'s options. */
function isDubinsPath(o) {
  if (!plain(o)) return false;
  for (const k in o) if (k !== 'start' && k !== 'goal' && k !== 'radius' && k !== 'samples') return false;
  return true;
}
const PATH_ARRAYS = ['s', 'x', 'y', 'theta', 'kappa'];

/** `dubinsPath(options)`, as the raw export (see its documentation). */
export const dubinsPath = (options, into) => call(options, into, writeDubinsPath, raw.dubinsPathFast, raw.dubinsPath, readDubinsPath);

function writeDubinsPath(o) {
  if (!(isDubinsPath(o) && isPose(o.start) && isPose(o.goal))) return false;
  const s = o.start, g = o.goal;
  putNeed(s.x); putNeed(s.y); putNeed(s.theta);
  putNeed(g.x); putNeed(g.y); putNeed(g.theta);
  putNeed(o.radius);
  const samples = maybe(o.samples);
  put(samples);
  return Number.isNaN(samples) ? 200 : samples;
}

function readDubinsPath(r, n) {
  r.length = num();
  r.word = text();
  r.segments = segments(r.segments);
  const params = Array.isArray(r.params) && r.params.length === 3 ? r.params : [0, 0, 0];
  for (let j = 0; j < 3; j++) params[j] = num();
  r.params = params;
  const words = {};
  for (let j = 0, m = h[at++]; j < m; j++) {
    const w = text();
    words[w] = num();
  }
  r.words = words;
  const a = arrays(r, n, PATH_ARRAYS);
  if (a !== null) { r.s = a[0]; r.x = a[1]; r.y = a[2]; r.theta = a[3]; r.kappa = a[4]; }
  return r;
}

// ---- dubinsAirplane -----------------------------------------------------------------------

/** A 3-D pose: x, y, z, theta. */
function isPose3(o) {
  if (!plain(o)) return false;
  for (const k in o) if (k !== 'x' && k !== 'y' && k !== 'z' && k !== 'theta') return false;
  return true;
}
/** `dubinsAirplane`'s options. */
function isDubinsAirplane(o) {
  if (!plain(o)) return false;
  for (const k in o) {
    switch (k) {
      case 'start': case 'goal': case 'radius': case 'speed': case 'climbRate': case 'sinkRate': case 'helix': case 'medium': case 'prefer': case 'warmStart': case 'airspeed': case 'samples':
        break;
      default:
        return false;
    }
  }
  return true;
}
const HELIX = { single: 0, owen: 1 };
const AIRPLANE_ARRAYS = ['t', 'x', 'y', 'z', 'theta'];
const MEDIUM = { smoothest: 0, first: 1 };

/** `dubinsAirplane(options)`, as the raw export (see its documentation). */
export const dubinsAirplane = (options, into) => call(options, into, writeDubinsAirplane, raw.dubinsAirplaneFast, raw.dubinsAirplane, readDubinsAirplane);

function writeDubinsAirplane(o) {
  if (!(isDubinsAirplane(o) && isPose3(o.start) && isPose3(o.goal))) return false;
  const s = o.start, g = o.goal;
  const helix = o.helix === undefined ? 0 : typeof o.helix === 'string' && Object.hasOwn(HELIX, o.helix) ? HELIX[o.helix] : undefined;
  const medium = o.medium === undefined ? 0 : typeof o.medium === 'string' && Object.hasOwn(MEDIUM, o.medium) ? MEDIUM[o.medium] : undefined;
  const p = o.prefer;
  // A family the fast path has written before (the page passes back `family`).
  const prefer = p === undefined || p === null || p === '' ? NaN : typeof p === 'string' && labelIds.has(p) ? labelIds.get(p) : undefined;
  const warm = o.warmStart === null ? NaN : maybe(o.warmStart);
  putNeed(s.x); putNeed(s.y); putNeed(s.z); putNeed(s.theta);
  putNeed(g.x); putNeed(g.y); putNeed(g.z); putNeed(g.theta);
  putNeed(o.radius); putNeed(o.speed); putNeed(o.climbRate); putMaybe(o.sinkRate);
  put(helix); put(medium); put(prefer); put(warm); putMaybe(o.airspeed);
  const samples = maybe(o.samples);
  put(samples);
  return Number.isNaN(samples) ? 400 : samples;
}

function readDubinsAirplane(r, n) {
  r.duration = num();
  r.groundLength = num();
  r.regime = text();
  r.climb = num();
  r.saturated = bool();
  r.rateLimit = num();
  r.flightPathAngle = num();
  r.segments = segments(r.segments);
  r.helixTurns = num();
  r.helixRadius = optional(num);
  if (h[at++] === 1) {
    const lMax = num(), l2 = num();
    // `gap` comes here in the raw result's key order only on a new object (a kept one keeps
    // its own order).
    r.gap = { lMax, l2 };
  } else delete r.gap;
  r.method = text();
  r.family = optional(text);
  r.familyParameter = optional(num);
  r.shortestLength = num();
  r.shortestWord = text();
  r.requiredLength = num();
  r.lowerBound = num();
  r.bending = num();
  const th = r.thresholds ?? {};
  th.climbLow = num();
  th.climbHigh = num();
  th.sinkLow = num();
  th.sinkHigh = num();
  r.thresholds = th;
  const fw = r.fixedWing ?? {};
  fw.airspeed = num();
  fw.length3d = num();
  fw.duration = num();
  fw.flightPathAngle = num();
  r.fixedWing = fw;
  const a = arrays(r, n, AIRPLANE_ARRAYS);
  if (a !== null) { r.t = a[0]; r.x = a[1]; r.y = a[2]; r.z = a[3]; r.theta = a[4]; }
  return r;
}

// ---- eta3Spline ---------------------------------------------------------------------------

/** An η-spline end: x, y, theta, kappa, dkappa, ddkappa. */
function isEtaEnd(o) {
  if (!plain(o)) return false;
  for (const k in o) {
    switch (k) {
      case 'x': case 'y': case 'theta': case 'kappa': case 'dkappa': case 'ddkappa':
        break;
      default:
        return false;
    }
  }
  return true;
}
/** `eta3Spline`'s options. */
function isEta3(o) {
  if (!plain(o)) return false;
  for (const k in o) if (k !== 'start' && k !== 'end' && k !== 'eta' && k !== 'samples') return false;
  return true;
}
const ETA_ARRAYS = ['s', 'x', 'y', 'theta', 'kappa', 'dkappa', 'u'];
/** An optional end value: 0 when not given. */
const putZero = (v) => putNeed(v === undefined ? 0 : v);
function putEnd(e) {
  putNeed(e.x); putNeed(e.y); putNeed(e.theta); putZero(e.kappa); putZero(e.dkappa); putZero(e.ddkappa);
}

/** `eta3Spline(options)`, as the raw export (see its documentation). */
export const eta3Spline = (options, into) => call(options, into, writeEta3, raw.eta3SplineFast, raw.eta3Spline, readEta3);

function writeEta3(o) {
  const eta = o?.eta;
  if (!(isEta3(o) && isEtaEnd(o.start) && isEtaEnd(o.end) && Array.isArray(eta) && eta.length <= 6)) return false;
  putEnd(o.start);
  putEnd(o.end);
  put(eta.length);
  for (let j = 0; j < 6; j++) putNeed(j < eta.length ? eta[j] : 0);
  const samples = maybe(o.samples);
  put(samples);
  return Number.isNaN(samples) ? 200 : samples;
}

function readEta3(r, n) {
  r.length = num();
  const a = arrays(r, n, ETA_ARRAYS);
  if (a !== null) { r.s = a[0]; r.x = a[1]; r.y = a[2]; r.theta = a[3]; r.kappa = a[4]; r.dkappa = a[5]; r.u = a[6]; }
  const m = h[at++];
  const control = r.control ?? {};
  control.x = floats(m, control.x);
  control.y = floats(m, control.y);
  r.control = control;
  r.kappaMax = num();
  r.dkappaMax = num();
  r.minSpeed = num();
  r.regular = bool();
  r.warnings = list(r.warnings, h[at++], text);
  return r;
}

// ---- planVelocity -------------------------------------------------------------------------

const VELOCITY_ARRAYS = ['t', 's', 'v', 'a', 'j'];
/** `planVelocity`'s options. */
function isVelocity(o) {
  if (!plain(o)) return false;
  for (const k in o) {
    switch (k) {
      case 'distance': case 'v0': case 'a0': case 'vf': case 'af': case 'jMax': case 'aMax': case 'vMax': case 'vMin': case 'method': case 'ts': case 'steps': case 'samples': case 'teaching':
        break;
      default:
        return false;
    }
  }
  return true;
}

/** `planVelocity(options)`, as the raw export (see its documentation); the fast path takes
 *  the exact method without the teaching table. */
export const planVelocity = (options, into) => call(options, into, writeVelocity, raw.planVelocityFast, raw.planVelocity, readVelocity);

function writeVelocity(o) {
  if (!(isVelocity(o) && (o.method === undefined || o.method === 'exact') && (o.teaching === undefined || o.teaching === false)
    && o.ts === undefined && o.steps === undefined)) return false;
  putNeed(o.distance); putNeed(o.v0); putNeed(o.a0); putNeed(o.vf); putNeed(o.af); putNeed(o.jMax);
  putMaybe(o.aMax); putMaybe(o.vMax); putMaybe(o.vMin); putMaybe(o.samples);
  return true;
}

/** One velocity segment (duration, jerk), into `g` when given. */
function jerkSegment(g) {
  const duration = num(), jerk = num();
  if (g === null) return { duration, jerk };
  g.duration = duration;
  g.jerk = jerk;
  return g;
}

function readVelocity(r) {
  r.tf = num();
  r.method = text();
  r.family = text();
  r.segments = list(r.segments, h[at++], jerkSegment);
  const n = h[at++];
  const a = arrays(r, n, VELOCITY_ARRAYS);
  if (a !== null) { r.t = a[0]; r.s = a[1]; r.v = a[2]; r.a = a[3]; r.j = a[4]; }
  r.switches = floats(h[at++], r.switches);
  r.t1 = optional(num);
  r.t2 = optional(num);
  r.jerkOnly = null;
  r.lp = null;
  r.warnings = r.warnings?.length === 0 ? r.warnings : [];
  return r;
}
