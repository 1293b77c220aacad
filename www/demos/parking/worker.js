// The parking planner in a module worker, so a long search never freezes the page.
// In: { id, options }. Out: { id, progress: { fraction, evaluations, stage } } during a cold
// search (at most every 50 ms), then one { id, ok, value | error, ms }. The page cancels a
// search by terminating the worker and starting a new one.
import init, { planParking } from '../../pkg/kinolab.js';

const ready = init();

self.onmessage = async (e) => {
  await ready;
  const { id, options } = e.data;
  const t0 = performance.now();
  let last = 0;
  const onProgress = (p) => {
    const now = performance.now();
    if (now - last > 50) {
      last = now;
      self.postMessage({ id, progress: { fraction: p.fraction, evaluations: p.evaluations, stage: p.stage } });
    }
    return true;
  };
  try {
    const value = planParking(options, options.warmStart ? undefined : onProgress);
    self.postMessage({ id, ok: true, value, ms: performance.now() - t0 });
  } catch (err) {
    const error = { message: err instanceof Error ? err.message : String(err), kind: err?.kind ?? 'unknown' };
    self.postMessage({ id, ok: false, error, ms: performance.now() - t0 });
  }
};
