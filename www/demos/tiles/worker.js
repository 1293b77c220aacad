// Runs planTiles off the page thread. Message { seq, jobs: [options, …] } → one progress
// message { seq, progress: i / n } per job, then { seq, ok, values | message, ms }. The page
// cancels by terminating the worker.
import init, { planTiles } from '../../pkg/kinolab.js';

const ready = init();

self.onmessage = async (e) => {
  const { seq, jobs } = e.data;
  await ready;
  const t0 = performance.now();
  const values = [];
  try {
    for (let i = 0; i < jobs.length; i++) {
      values.push(planTiles(jobs[i]));
      self.postMessage({ seq, progress: (i + 1) / jobs.length });
    }
    self.postMessage({ seq, ok: true, values, ms: performance.now() - t0 });
  } catch (err) {
    self.postMessage({ seq, ok: false, message: err instanceof Error ? err.message : String(err), ms: performance.now() - t0 });
  }
};
