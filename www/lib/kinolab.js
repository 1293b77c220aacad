// The playground's handle on kinolab: the JS layer (pkg/index.js, from js/index.js) loaded once.
// `call(name, options)` times a call and returns an error instead of throwing, so a demo can show
// it in its banner and carry on; the module stays usable after an error.
//
// A demo page names its planner family (`<html data-kinolab="parking">`; a worker gets it as
// `?kinolab=parking` in its URL, see worker.js) and loads that family's own module,
// pkg/family/<family>/ (scripts/build.sh): the same JS layer over a wasm with only that family's
// planners, a fraction of the whole. A page that names none (the gallery, the benchmark page),
// `?kinolab=all` in the page's address, or a build without the per-family modules
// (KINOLAB_SPLIT=0) loads the whole module, pkg/.

const FAMILIES = new Set(['eta', 'velocity', 'agv', 'parking', 'trailer', 'dubins', 'tracking', 'raceline', 'tiles']);

/** The family this page (or worker) asked for, or null for the whole module. */
function wanted() {
  const asked = new URL(globalThis.location?.href ?? 'file:///').searchParams.get('kinolab')
    ?? globalThis.document?.documentElement?.dataset.kinolab ?? null;
  return FAMILIES.has(asked) ? asked : null;
}

/** The layer of `family`'s module (or of the whole module), and which one it is. */
async function open(family) {
  if (family !== null) {
    try {
      return { layer: await import(new URL(`../pkg/family/${family}/index.js`, import.meta.url).href), family };
    } catch {
      // Not built (KINOLAB_SPLIT=0): the whole module below.
    }
  }
  return { layer: await import(new URL('../pkg/index.js', import.meta.url).href), family: null };
}

const opened = await open(wanted());
const layer = opened.layer;

/** The family whose own module this page loaded, or null when it loaded the whole module. */
export const family = opened.family;

/** Resolves when the module is instantiated. */
export const ready = layer.load();

export const { call, planner } = layer;
export const wasm = layer.raw;
