// The parking planner in a module worker, so a long search never freezes the page. One message
// in ({ id, options }), one out ({ id, ok, value | error, ms }).
import init, { planParking } from '../../pkg/kinolab.js';

const ready = init();

self.onmessage = async (e) => {
  await ready;
  const { id, options } = e.data;
  const t0 = performance.now();
  try {
    const value = planParking(options);
    self.postMessage({ id, ok: true, value, ms: performance.now() - t0 });
  } catch (err) {
    const error = { message: err instanceof Error ? err.message : String(err), kind: err?.kind ?? 'unknown' };
    self.postMessage({ id, ok: false, error, ms: performance.now() - t0 });
  }
};
