// Runs raceLine off the main thread: the SCP solve of the full OCP takes seconds. After every
// SCP iteration it posts a progress message; the page cancels a solve by terminating the worker.
import init, { raceLine } from '../../pkg/kinolab.js';

const ready = init();

self.onmessage = async (e) => {
  const { id, options } = e.data;
  await ready;
  const t0 = performance.now();
  try {
    const value = raceLine({
      ...options,
      onProgress: (p) => self.postMessage({ id, progress: { iteration: p.iteration, time: p.time, defect: p.defect } }),
    });
    self.postMessage({ id, ok: true, value, ms: performance.now() - t0 });
  } catch (err) {
    self.postMessage({ id, ok: false, error: { message: String(err?.message ?? err), kind: err?.kind }, ms: performance.now() - t0 });
  }
};
