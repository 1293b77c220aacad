// kinolab's JS layer: what pages and users import, above the raw wasm-bindgen exports
// (./kinolab.js), as rapier.js keeps its friendly API above its raw bindings. build.sh copies it
// to pkg/index.js (with index.d.ts); the playground imports it through www/lib/kinolab.js.
//
// The raw exports already read their options strictly and safely (a copy through a catching
// JSON.stringify, parsed in Rust), so this layer adds only what JS users want on top:
// one idempotent `load`, a never-throwing `call` for pages, and planner objects that keep
// fixed options for repeated calls.
import init, * as raw from './kinolab.js';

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
  const fn = raw[name];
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
 */
export function planner(name, base = {}) {
  const fn = raw[name];
  if (typeof fn !== 'function') throw new Error(`kinolab has no function ${name}`);
  let options = { ...base };
  return {
    /** The options the next call starts from. */
    get options() { return options; },
    /** Change the kept options. */
    set(changes) { options = merge(options, changes); return this; },
    /** Plan with the kept options and `changes` (not kept); throws the core's `Error`. */
    plan(changes) { return fn(changes ? merge(options, changes) : options); },
  };
}

function merge(a, b) {
  const out = { ...a };
  for (const [k, v] of Object.entries(b)) {
    const plain = (x) => x !== null && typeof x === 'object' && Object.getPrototypeOf(x) === Object.prototype;
    out[k] = plain(v) && plain(a[k]) ? { ...a[k], ...v } : v;
  }
  return out;
}

export * from './kinolab.js';
export { raw };
