// kinolab's JS layer: what pages and users import, above the raw wasm-bindgen exports
// (./kinolab.js), as rapier.js keeps its friendly API above its raw bindings. build.sh copies it
// to pkg/index.js (with index.d.ts); the playground imports it through www/lib/kinolab.js.
//
// The raw exports already read their options strictly and safely (a copy through a catching
// JSON.stringify, parsed in Rust), so this layer adds only what JS users want on top:
// one idempotent `load`, a never-throwing `call` for pages, planner objects that keep fixed
// options for repeated calls (and can write each result into the previous one), and a fast
// path (./fast.js) for the calls a page makes on every drag: `dubinsPath`, `dubinsAirplane`,
// `eta3Spline` and `planVelocity` pass their numbers straight to wasm and read the result
// from wasm memory, with the raw exports' results and errors.
import init, * as raw from './kinolab.js';
import * as fast from './fast.js';

export { dubinsPath, dubinsAirplane, eta3Spline, planVelocity } from './fast.js';

/** The planners as this layer offers them: the raw exports, with the fast ones in their place
 *  (those of this module's build: a per-family module has only its family's exports). */
const api = { ...raw, ...Object.fromEntries(Object.entries(fast).filter(([name]) => typeof raw[name] === 'function')) };

let loading = null;

/**
 * Instantiate the module once; later calls return the same promise. In a page the wasm is
 * fetched next to this file; pass its bytes (Node) or a URL to load it from elsewhere.
 * @param {BufferSource | URL | string} [source]
 */
export function load(source) {
  loading ??= init(source === undefined ? undefined : { module_or_path: source }).then(() => raw);
  return loading;
}

/**
 * Call an exported planner by name. Never throws: an error of the core (a JS `Error` with the
 * core's message and a `kind`) is returned, so a page can show it and carry on.
 * @returns {{ ok: true, value: any, ms: number } | { ok: false, error: Error, ms: number }}
 */
export function call(name, options) {
  const fn = api[name];
  if (typeof fn !== 'function') throw new Error(`kinolab has no function ${name}`);
  const t0 = performance.now();
  try {
    const value = fn(options);
    return { ok: true, value, ms: performance.now() - t0 };
  } catch (error) {
    return { ok: false, error: error instanceof Error ? error : new Error(String(error)), ms: performance.now() - t0 };
  }
}

/**
 * A planner kept for repeated calls: `base` options merged (one level deep for plain objects)
 * with each call's changes, e.g. limits fixed once and poses changed per drag.
 * ```js
 * const dubins = planner('dubinsPath', { radius: 1, samples: 200 });
 * dubins.plan({ start, goal }).length;
 * ```
 * With `{ reuse: true }` (for `dubinsPath`, `dubinsAirplane`, `eta3Spline`, `planVelocity`),
 * each call writes its result into the previous one: the same object, its numbers and
 * `Float64Array`s overwritten (new arrays only when the sample count changes), so that a drag
 * allocates almost nothing. Copy what you keep (`r.x.slice()`). After an error the previous
 * result is left as it was; a call the fast path does not take returns a new object.
 */
export function planner(name, base = {}, { reuse = false } = {}) {
  const fn = api[name];
  if (typeof fn !== 'function') throw new Error(`kinolab has no function ${name}`);
  const into = reuse && Object.hasOwn(fast, name);
  let options = assign({}, base ?? {});
  let last = null;
  return {
    /** The options the next call starts from. */
    get options() { return options; },
    /** Change the kept options. */
    set(changes) { options = merge(options, changes); return this; },
    /** Plan with the kept options and `changes` (not kept); throws the core's `Error`. */
    plan(changes) {
      const o = changes ? merge(options, changes) : options;
      if (!into) return fn(o);
      last = fn(o, last);
      return last;
    },
  };
}

const OBJECT = Object.prototype;
const plain = (x) => x !== null && typeof x === 'object' && Object.getPrototypeOf(x) === OBJECT;

/** `out[k] = v` as a spread copies it: an own data property, whatever `Object.prototype` has
 *  under `k` (the `__proto__` accessor). */
function define(out, k, v) {
  if (k in OBJECT) Object.defineProperty(out, k, { value: v, writable: true, enumerable: true, configurable: true });
  else out[k] = v;
}

/** `from`'s own enumerable keys copied into `out`, as `{ ...from }` does. (In V8 a key added
 *  to a spread's copy, or a second spread into it, costs about a microsecond; these stores cost
 *  nanoseconds.) */
function assign(out, from) {
  for (const k of Object.keys(from)) define(out, k, from[k]);
  return out;
}

function merge(a, b) {
  const out = assign({}, a);
  for (const k of Object.keys(b)) {
    const v = b[k];
    out[k] = plain(v) && plain(a[k]) ? assign(assign({}, a[k]), v) : v;
  }
  return out;
}

export * from './kinolab.js';
export { raw };
