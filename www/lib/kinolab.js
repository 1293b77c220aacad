// Loads the kinolab wasm module once and wraps its calls: every call is timed, and an error
// thrown by the core (a JS Error carrying the core's message) is returned, not thrown, so a
// demo can show it in its banner and carry on. The module stays usable after an error.
import init, * as wasm from '../pkg/kinolab.js';

/** Resolves when the module is instantiated. */
export const ready = init();

/**
 * Call an exported planner by name with one options object.
 * @returns {{ ok: true, value: any, ms: number } | { ok: false, error: Error, ms: number }}
 */
export function call(name, options) {
  const fn = wasm[name];
  if (typeof fn !== 'function') throw new Error(`kinolab has no function ${name}`);
  const t0 = performance.now();
  try {
    const value = fn(options);
    return { ok: true, value, ms: performance.now() - t0 };
  } catch (error) {
    return { ok: false, error: error instanceof Error ? error : new Error(String(error)), ms: performance.now() - t0 };
  }
}

export { wasm };
