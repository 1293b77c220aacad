// Runs planTrailer off the main thread: the ten-parameter optimisations take up to a second or
// two in the browser, and the page must stay responsive meanwhile. One request at a time; the
// page ignores answers to requests it has since superseded.
import init, { planTrailer } from '../../pkg/kinolab.js';

const ready = init();

self.onmessage = async (e) => {
  const { id, options } = e.data;
  await ready;
  const t0 = performance.now();
  try {
    const value = planTrailer(options);
    self.postMessage({ id, ok: true, value, ms: performance.now() - t0 });
  } catch (err) {
    self.postMessage({ id, ok: false, error: { message: String(err?.message ?? err), kind: err?.kind }, ms: performance.now() - t0 });
  }
};
