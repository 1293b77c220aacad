// The fuzz harness of the JS boundary (issue #10): a seeded, deterministic campaign over every
// export of pkg/, mutating valid inputs (README examples, presets) with hostile values, and
// checking that nothing traps, the module keeps working, every throw is a clear kinolab Error,
// no call hangs, and every result is finite and meets its contract.
//
// Input i of export E is generated from its own seed (hash(E) + i), so any finding can be
// replayed alone: KINOLAB_FUZZ_ONLY=E:i node --test tests/fuzz/
import { readFileSync } from 'node:fs';
import { performance } from 'node:perf_hooks';

/** Multiplier of the input counts (`KINOLAB_FUZZ=N`); the long run also asserts the budget. */
export const MULT = Number(process.env.KINOLAB_FUZZ) > 0 ? Number(process.env.KINOLAB_FUZZ) : 1;
export const LONG = process.env.KINOLAB_FUZZ !== undefined && MULT >= 1;
/** Normal run: a call over 10 s is a hang. Long run: the budget (2 s in Chromium, with slack
 *  for a shared 2-core machine). */
export const HANG_MS = 10_000;
export const BUDGET_MS = LONG ? 5_000 : HANG_MS;
/** wasm memory is never returned: the instance must stay under this after any call. */
export const MEMORY_LIMIT = 512 * 2 ** 20;
export const KINDS = new Set(['invalid-input', 'infeasible', 'numerical']);
export const MAX_MESSAGE = 300;

// ---------------------------------------------------------------------------------------------
// Loading: a fresh instance per import URL (the query string defeats the module cache).

const WASM = new WebAssembly.Module(readFileSync(new URL('../../pkg/kinolab_bg.wasm', import.meta.url)));
let instances = 0;

/** A fresh, initialised instance of pkg/kinolab.js: `{ api, memory }`. */
export async function instantiate() {
  instances += 1;
  const api = await import(`../../pkg/kinolab.js?instance=${instances}`);
  const exports = api.initSync({ module: WASM });
  return { api, memory: exports.memory };
}

// ---------------------------------------------------------------------------------------------
// Seeded randomness (mulberry32) and helpers.

export function hash(str) {
  let h = 2166136261;
  for (let i = 0; i < str.length; i++) h = Math.imul(h ^ str.charCodeAt(i), 16777619);
  return h >>> 0;
}

export function rng(seed) {
  let a = seed >>> 0;
  const next = () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  next.int = (n) => Math.floor(next() * n);
  next.pick = (arr) => arr[next.int(arr.length)];
  next.chance = (p) => next() < p;
  return next;
}

// ---------------------------------------------------------------------------------------------
// Hostile values. Each entry: [label, make(r, old)] — `label` goes into the finding's description.

const SPECIAL_NUMBERS = [
  NaN, Infinity, -Infinity, 0, -0, 1e300, -1e300, 1e-300, -1e-300, 5e-324, -5e-324,
  Number.MAX_VALUE, -Number.MAX_VALUE, Number.MIN_VALUE, 2 ** 53, 2 ** 53 + 2, 2 ** 32, 2 ** 31, -(2 ** 31),
  -1, 1, 0.5, 1.5, 1e-9, 1e6, 1e7, 1e9, 1e15, 1e154, -4e153, 3.8e39, 1e-154,
];

/** Numeric mutations of a number `old`. */
const NUMBER_MUTATIONS = [
  ['special', (r) => r.pick(SPECIAL_NUMBERS)],
  ['scale', (r, old) => (old === 0 ? 1 : old) * 10 ** (r.int(601) - 300)],
  ['scale-small', (r, old) => (old === 0 ? 1 : old) * 10 ** (r.int(25) - 12)],
  ['negate', (r, old) => -old],
  ['nudge', (r, old) => old * (1 + (r() - 0.5) * 1e-9) + (r() - 0.5) * 1e-12],
  ['uniform', (r) => (r() - 0.5) * 2 * 10 ** r.int(4)],
  ['integer', (r) => r.int(2_000_001) - 1_000_000],
];

function deep(depth, leaf, wrapArray) {
  let v = leaf;
  for (let i = 0; i < depth; i++) v = wrapArray ? [v] : { a: v };
  return v;
}

/** An array of `length` holes but two. */
export function sparse(length) {
  const a = [1, 2];
  a.length = length;
  return a;
}

function throwingProxy(r, target) {
  const boom = (trap) => () => { throw new Error(`fuzz: ${trap} trap`); };
  const traps = ['get', 'has', 'ownKeys', 'getOwnPropertyDescriptor', 'getPrototypeOf'];
  const handler = {};
  // At least one trap throws; the others forward.
  const n = 1 + r.int(traps.length);
  for (let i = 0; i < n; i++) handler[r.pick(traps)] = boom(r.pick(traps));
  return new Proxy(target, handler);
}

function revokedProxy(target) {
  const { proxy, revoke } = Proxy.revocable(target, {});
  revoke();
  return proxy;
}

/** Wrong types and hostile structures for any node (leaf or object). */
const VALUE_MUTATIONS = [
  ['string', (r) => r.pick(['abc', '', '1', '1e3', 'NaN', ' ', 'forward', 'exact'])],
  ['boolean', (r) => r.chance(0.5)],
  ['null', () => null],
  ['undefined', () => undefined],
  ['array', (r) => r.pick([[], [1], [1, 2], [1, 2, 3], [[1, 2], [3, 4]], ['a', 'b'], [null]])],
  ['typed-array', (r) => r.pick([new Float64Array(3), new Int32Array([1, 2]), new Uint8Array(0), new Float32Array([1, 2, 3, 4, 5, 6])])],
  ['object', (r) => r.pick([{}, { x: 1 }, { x: 1, y: 2, theta: 3 }, Object.create(null), new Date(0), new Map(), /re/])],
  ['function', (r) => r.pick([function f() {}, () => 1, class C {}])],
  ['boxed', (r) => r.pick([new Number(1), new String('a'), new Boolean(false)])],
  ['symbol', () => Symbol('fuzz')],
  ['bigint', (r) => r.pick([1n, -(2n ** 70n)])],
  ['deep-array', (r) => deep(r.pick([100, 1000, 4000]), 1, true)],
  ['deep-object', (r) => deep(r.pick([100, 1000, 4000]), 1, false)],
  ['long-string', (r) => 'x'.repeat(r.pick([1_000, 100_000, 1_000_000]))],
  // Lengths 10⁶ and 2³² − 1 cost seconds per call in the reader (each hole is a `null` the slow
  // path visits): they have one deterministic test per export (boundary.test.mjs) instead of
  // ~70 random ones per 10⁴ inputs.
  ['sparse-array', () => sparse(1e5)],
  ['cyclic', () => { const o = { x: 1, y: 2, theta: 0 }; o.self = o; return o; }],
  ['cyclic-array', () => { const a = [1, 2]; a.push(a); return a; }],
  ['throwing-valueOf', () => ({ valueOf() { throw new Error('fuzz: valueOf'); }, toString() { throw new Error('fuzz: toString'); } })],
  ['throwing-proxy', (r, old) => throwingProxy(r, old !== null && typeof old === 'object' ? old : {})],
  ['revoked-proxy', (r, old) => revokedProxy(old !== null && typeof old === 'object' ? old : {})],
  ['forwarding-proxy', (r, old) => new Proxy(old !== null && typeof old === 'object' ? old : {}, {})],
];

// ---------------------------------------------------------------------------------------------
// Mutating an options tree.

function clone(v) {
  if (Array.isArray(v)) return v.map(clone);
  if (ArrayBuffer.isView(v)) return v.slice();
  if (v !== null && typeof v === 'object') return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, clone(x)]));
  return v;
}

/** Every node of a plain tree: `{ parent, key, path, value }` (the root has parent null). */
function nodes(root) {
  const out = [{ parent: null, key: null, path: [], value: root }];
  const walk = (v, path) => {
    if (v === null || typeof v !== 'object' || ArrayBuffer.isView(v)) return;
    for (const k of Object.keys(v)) {
      const key = Array.isArray(v) ? Number(k) : k;
      out.push({ parent: v, key, path: [...path, key], value: v[k] });
      walk(v[k], [...path, key]);
    }
  };
  walk(root, []);
  return out;
}

function describe(v) {
  if (v === null) return 'null';
  if (typeof v === 'number') return Object.is(v, -0) ? '-0' : String(v);
  if (typeof v === 'string') return v.length > 20 ? `string(${v.length})` : JSON.stringify(v);
  if (typeof v === 'bigint') return `${v}n`;
  if (typeof v === 'symbol' || typeof v === 'function') return typeof v;
  if (ArrayBuffer.isView(v)) return `${v.constructor.name}(${v.length})`;
  if (Array.isArray(v)) return `array(${v.length})`;
  return typeof v;
}

/** Mutation labels to leave out while developing (`KINOLAB_FUZZ_SKIP=sparse-array,...`). */
const SKIP = new Set((process.env.KINOLAB_FUZZ_SKIP || '').split(',').filter(Boolean));

const EXTRA_KEYS = ['kapa', 'extra', 'Start', 'constructor', 'toString', '__fuzz', '', 'x'.repeat(500)];

/**
 * Apply one random mutation to `root` (in place where possible) and return
 * `{ root, mutation: { op, path, label, fieldSpecific } }`. `fieldSpecific` marks mutations whose
 * error must name the field (wrong type, non-finite number, missing or extra key, throwing reads).
 */
function mutateOnce(r, root, family) {
  const all = nodes(root);
  // Huge sample counts are rare: each such call does real work (10⁵ samples), the rest is cheap.
  const op = r.chance(0.03) ? 'samples' : r.pick(['number', 'number', 'number', 'value', 'value', 'value', 'delete', 'extra', 'getter', 'geometry']);
  if (op === 'geometry' && family.degenerate) {
    const label = family.degenerate(r, root);
    return { root, mutation: { op, path: [], label, fieldSpecific: false } };
  }
  if (op === 'samples') {
    const n = all.find((x) => x.key === 'samples' && x.parent === root);
    const value = r.pick([2, 3, 1e5, 1e6, 1e6 + 1, 1e7, 2 ** 32, 2 ** 53, 0, 1, -1, 2.5]);
    root.samples = value;
    return { root, mutation: { op, path: ['samples'], label: `samples=${value}${n ? '' : ' (added)'}`, fieldSpecific: !Number.isInteger(value) || value < 2 } };
  }
  if (op === 'number') {
    const nums = all.filter((x) => typeof x.value === 'number' && x.parent);
    if (nums.length) {
      const n = r.pick(nums);
      const [label, make] = r.pick(NUMBER_MUTATIONS);
      const v = make(r, n.value);
      n.parent[n.key] = v;
      return { root, mutation: { op, path: n.path, label: `${label} ${describe(v)}`, fieldSpecific: !Number.isFinite(v) } };
    }
  }
  if (op === 'delete') {
    const keyed = all.filter((x) => x.parent && !Array.isArray(x.parent));
    if (keyed.length) {
      const n = r.pick(keyed);
      delete n.parent[n.key];
      return { root, mutation: { op, path: n.path, label: 'missing', fieldSpecific: true } };
    }
  }
  if (op === 'extra') {
    const objs = all.filter((x) => x.value !== null && typeof x.value === 'object' && !Array.isArray(x.value) && !ArrayBuffer.isView(x.value));
    if (objs.length) {
      const n = r.pick(objs);
      const key = r.pick(EXTRA_KEYS);
      n.value[key] = r.pick([1, 'a', null, {}, [1]]);
      return { root, mutation: { op, path: [...n.path, key], label: `extra key ${describe(key)}`, fieldSpecific: true } };
    }
  }
  if (op === 'getter') {
    const keyed = all.filter((x) => x.parent);
    if (keyed.length) {
      const n = r.pick(keyed);
      const kind = r.pick(['throws', 'throws', 'hostile', 'changes']);
      let calls = 0;
      const old = n.value;
      const get = kind === 'throws'
        ? () => { throw new Error('fuzz: getter'); }
        : kind === 'hostile' ? () => Symbol('fuzz') : () => (calls++ % 2 ? old : 'changed');
      Object.defineProperty(n.parent, n.key, { get, enumerable: true, configurable: true });
      return { root, mutation: { op, path: n.path, label: `getter ${kind}`, fieldSpecific: kind !== 'changes' } };
    }
  }
  // 'value' (and the fallback of the ops above): a wrong type or hostile structure at any node.
  const n = r.pick(all);
  let [label, make] = r.pick(VALUE_MUTATIONS);
  while (SKIP.has(label)) [label, make] = r.pick(VALUE_MUTATIONS);
  const v = make(r, n.value);
  const benign = label === 'forwarding-proxy';
  if (!n.parent) return { root: v, mutation: { op: 'value', path: [], label, fieldSpecific: !benign } };
  n.parent[n.key] = v;
  return { root, mutation: { op: 'value', path: n.path, label, fieldSpecific: !benign } };
}

/** A mutated input: 1–3 mutations of a seed (or a hostile whole value). */
export function makeInput(family, index) {
  const r = rng(hash(family.name) + index * 0x9e3779b1);
  const seedIndex = r.int(family.seeds.length);
  let root = clone(family.seeds[seedIndex]);
  const mutations = [];
  // One input in 20 stays valid: the contract checks then run on the seeds themselves.
  const count = r.chance(0.05) ? 0 : 1 + (r.chance(0.3) ? 1 + r.int(2) : 0);
  // Mutations that make reads throw are applied last, so that later mutations do not trip them.
  for (let k = 0; k < count; k++) {
    let m;
    try {
      m = mutateOnce(r, root, family);
    } catch {
      break; // an earlier mutation replaced the node this one would edit (e.g. by a string)
    }
    root = m.root;
    mutations.push(m.mutation);
    if (m.mutation.op === 'getter' || /proxy|cyclic|valueOf/.test(m.mutation.label)) break;
    if (root === null || typeof root !== 'object' || Array.isArray(root)) break;
  }
  return { root, seedIndex, mutations };
}

export function describeInput(family, index, input) {
  const ms = input.mutations.map((m) => `${m.path.length ? m.path.join('.') : '(options)'}: ${m.label}`).join('; ');
  return `${family.name}#${index} (seed ${input.seedIndex}) ${ms || 'unmutated'}`;
}

// ---------------------------------------------------------------------------------------------
// Checks.

/** The first non-finite number in a result (path and value), or null. Typed arrays included. */
export function nonFinite(v, path = 'result', seen = new Set()) {
  if (typeof v === 'number') return Number.isFinite(v) ? null : `${path} = ${v}`;
  if (v === null || typeof v !== 'object') return null;
  if (seen.has(v)) return null;
  seen.add(v);
  if (ArrayBuffer.isView(v)) {
    for (let i = 0; i < v.length; i++) if (typeof v[i] === 'number' && !Number.isFinite(v[i])) return `${path}[${i}] = ${v[i]}`;
    return null;
  }
  for (const [k, x] of Object.entries(v)) {
    const bad = nonFinite(x, Array.isArray(v) ? `${path}[${k}]` : `${path}.${k}`, seen);
    if (bad) return bad;
  }
  return null;
}

/** Does `message` name one of the mutated fields? */
export function namesField(message, mutations, rootNames = []) {
  const words = new Set();
  // With a mutation that is valid in type (a finite number, a degenerate geometry) the error may
  // be about that one, whose field the message need not name ("the spline is too large").
  if (mutations.some((x) => !x.fieldSpecific)) return true;
  for (const m of mutations) {
    // A hostile whole argument: the message may name the options or (for a function of
    // positional arguments) the argument it could not use.
    if (m.path.length === 0) for (const w of ['options', ...rootNames]) words.add(w);
    for (const p of m.path) {
      if (typeof p === 'number') words.add(`[${p}]`).add(`η${p + 1}`);
      else if (p.length > 0 && p.length <= 40) words.add(p);
      else words.add('options'); // an empty or very long key cannot be quoted usefully
    }
  }
  if (words.size === 0) return true;
  for (const w of words) {
    if (w.startsWith('[') || w.startsWith('η')) { if (message.includes(w)) return true; continue; }
    const re = new RegExp(`(^|[^A-Za-z0-9])${w.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}($|[^A-Za-z0-9])`);
    if (re.test(message)) return true;
  }
  return false;
}

/** Read a property of our own (possibly hostile) input without throwing. */
export function safeGet(obj, ...keys) {
  try {
    let v = obj;
    for (const k of keys) v = v?.[k];
    return v;
  } catch {
    return undefined;
  }
}

export const num = (v) => {
  const x = v instanceof Number ? v.valueOf() : v; // a boxed number is read as its value
  return typeof x === 'number' && Number.isFinite(x) ? x : undefined;
};
export const last = (a) => a[a.length - 1];
export function angleDiff(a, b) {
  const d = (a - b) % (2 * Math.PI);
  return Math.abs(Math.abs(d) > Math.PI ? Math.abs(d) - 2 * Math.PI : d);
}

// ---------------------------------------------------------------------------------------------
// The campaign.

/**
 * Run `count` mutated inputs of `family` through `state.api[family.name]`.
 * family: { name, seeds, cost, degenerate?, contract?(result, input, helpers) -> string|null, call? }
 * state: { api, memory, canary(api) -> string|null, reinstantiate() }
 * Returns the figures: counts, errors by kind, max duration, findings.
 */
export async function campaign(family, count, state) {
  const only = process.env.KINOLAB_FUZZ_ONLY;
  const fig = {
    export: family.name, inputs: 0, ok: 0, errors: { 'invalid-input': 0, infeasible: 0, numerical: 0 },
    maxMs: 0, maxInput: '', totalMs: 0, memoryMB: 0, reinstantiations: 0, findings: [],
  };
  const seen = new Map();
  const finding = (check, index, input, detail) => {
    // One finding per check and message shape: quoted values, numbers and paths collapsed.
    const shape = String(detail).replace(/"[^"]*"?|`[^`]*`?/g, 'S').replace(/JsValue\(.*/g, 'J')
      .replace(/-?[0-9][0-9.e+-]*/g, 'N').replace(/^[A-Za-z0-9_.[\]]+:/, 'P:').slice(0, 60);
    const sig = `${check}: ${shape}`;
    const f = seen.get(sig);
    if (f) { f.count += 1; return; }
    const entry = { check, detail: String(detail).slice(0, 400), input: describeInput(family, index, input), count: 1 };
    seen.set(sig, entry);
    fig.findings.push(entry);
  };
  for (let i = 0; i < count; i++) {
    if (only && only !== `${family.name}:${i}`) continue;
    const input = makeInput(family, i);
    const fn = state.api[family.export || family.name];
    if (process.env.KINOLAB_FUZZ_TRACE) process.stderr.write(`${describeInput(family, i, input)}\n`);
    let result, error, threw = false;
    const t0 = performance.now();
    try {
      result = family.call ? family.call(fn, input.root) : fn(input.root);
    } catch (e) {
      threw = true;
      error = e;
    }
    const ms = performance.now() - t0;
    fig.inputs += 1;
    fig.totalMs += ms;
    if (ms > fig.maxMs) { fig.maxMs = ms; fig.maxInput = describeInput(family, i, input); }
    if (ms > BUDGET_MS) finding('budget', i, input, `${ms.toFixed(0)} ms`);
    const memory = state.memory.buffer.byteLength;
    fig.memoryMB = Math.max(fig.memoryMB, memory / 2 ** 20);
    let broken = false;
    if (memory > MEMORY_LIMIT) { finding('memory', i, input, `wasm memory ${(memory / 2 ** 20).toFixed(0)} MB`); broken = true; }
    if (threw) {
      const e = error;
      if (e instanceof WebAssembly.RuntimeError || e?.name === 'RuntimeError') {
        finding('trap', i, input, `${e.name}: ${e.message}`);
        broken = true;
      } else if (!(e instanceof Error)) {
        finding('not-an-error', i, input, `threw ${describe(e)}`);
      } else if (!KINDS.has(e.kind)) {
        finding('no-kind', i, input, `${e.name}: ${String(e.message).slice(0, 200)}`);
      } else {
        fig.errors[e.kind] += 1;
        if (e.message.length >= MAX_MESSAGE) finding('long-message', i, input, `${e.message.length} chars: ${e.message.slice(0, 120)}…`);
        if (e.kind === 'invalid-input' && !namesField(e.message, input.mutations, family.rootNames)) finding('unnamed-field', i, input, e.message);
        if (/JsValue\(|expected (f64|usize|u32|struct|a sequence|tuple)|invalid type: /.test(e.message)) finding('rust-message', i, input, e.message);
      }
    } else {
      fig.ok += 1;
      const bad = result === undefined ? 'undefined result' : nonFinite(result);
      if (bad) finding('non-finite', i, input, bad);
      // A getter's value cannot be read back reliably (it may change, or throw): no contract then.
      if (family.contract && !input.mutations.some((m) => m.op === 'getter')) {
        let broke;
        try { broke = family.contract(result, input.root); } catch (e) { broke = `contract check threw: ${e.message}`; }
        if (broke) finding('contract', i, input, broke);
      }
    }
    // The module keeps working: the README examples after every 1000 calls and after a trap.
    if (broken || (i + 1) % 1000 === 0 || i + 1 === count) {
      const bad = state.canary(state.api);
      if (bad) {
        finding('module-broken', i, input, `after call ${i + 1}: ${bad}`);
        broken = true;
      }
    }
    if (broken) {
      await state.reinstantiate();
      fig.reinstantiations += 1;
    }
  }
  for (const f of fig.findings) if (f.count > 1) f.detail += ` (×${f.count})`;
  return fig;
}
