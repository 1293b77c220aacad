// The playground's handle on kinolab: the JS layer (pkg/index.js, from js/index.js) loaded once.
// `call(name, options)` times a call and returns an error instead of throwing, so a demo can show
// it in its banner and carry on; the module stays usable after an error.
//
// A demo page names its planner family (`<html data-kinolab="parking">`; a worker gets it as
// `?kinolab=parking` in its URL, see worker.js) and loads that family's own module,
// pkg/family/<family>/ (scripts/build.sh): the same JS layer over a wasm with only that family's
// planners, a fraction of the whole. A page that names none (the gallery, the benchmark page),
// or `?kinolab=all` in the page's address loads the whole module, pkg/ (as does every page of a
// build without the per-family modules, KINOLAB_SPLIT=0, whose family entries forward to it).

const FAMILIES = new Set(['eta', 'velocity', 'agv', 'parking', 'trailer', 'dubins', 'tracking', 'raceline', 'tiles']);

/** The family this page (or worker) asked for, or null for the whole module. */
function wanted() {
  const asked = new URL(globalThis.location?.href ?? 'file:///').searchParams.get('kinolab')
    ?? globalThis.document?.documentElement?.dataset.kinolab ?? null;
  return FAMILIES.has(asked) ? asked : null;
}

/** The family whose module this page (or worker) loads, or null for the whole module; worker.js
 *  passes it on to the page's workers. */
export const requested = wanted();

/** The JS layer of `family`'s module, else of the whole module. */
async function open(family) {
  if (family !== null) {
    try {
      return await import(new URL(`../pkg/family/${family}/index.js`, import.meta.url).href);
    } catch {
      // Missing (a copy without pkg/family/): the whole module below.
    }
  }
  return import(new URL('../pkg/index.js', import.meta.url).href);
}

/** The JS layer's `call`, `planner` and raw exports (set when `ready` resolves; live bindings,
 *  so that a module importing them sees them once the module is loaded). The module is chosen and
 *  loaded without a top-level await, so that a page's own modules run as soon as they are
 *  fetched (a listener they attach is there when the page has loaded). */
export let call = null;
export let planner = null;
export let wasm = null;

/** Resolves when the module is instantiated. */
export const ready = open(requested).then(async (layer) => {
  await layer.load();
  ({ call, planner, raw: wasm } = layer);
});
