// The playground's handle on kinolab: the JS layer (pkg/index.js, from js/index.js) loaded once.
// `call(name, options)` times a call and returns an error instead of throwing, so a demo can show
// it in its banner and carry on; the module stays usable after an error.
import { load, call, planner, raw as wasm } from '../pkg/index.js';

/** Resolves when the module is instantiated. */
export const ready = load();

export { call, planner, wasm };
