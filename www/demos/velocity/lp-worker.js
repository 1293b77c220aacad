// Runs the LP teaching mode off the page thread: one message { seq, options } → one reply
// { seq, ok, value | message, ms }. The page cancels a running search by terminating the worker.
import init, { planVelocity } from '../../pkg/kinolab.js';

const ready = init();

self.onmessage = async (e) => {
  const { seq, options } = e.data;
  await ready;
  const t0 = performance.now();
  try {
    const value = planVelocity(options);
    self.postMessage({ seq, ok: true, value, ms: performance.now() - t0 });
  } catch (err) {
    self.postMessage({ seq, ok: false, message: err instanceof Error ? err.message : String(err), ms: performance.now() - t0 });
  }
};
