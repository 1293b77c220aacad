// Runs simulateTracking off the main thread: a long run (minutes of simulated time, small dt)
// takes a while, and the page must stay responsive. One request carries every run to compare
// (same noise); progress is reported after each run. The page ignores superseded answers and
// cancels a busy worker by terminating it.
import init, { simulateTracking } from '../../pkg/kinolab.js';

const ready = init();

self.onmessage = async (e) => {
  const { id, runs } = e.data;
  await ready;
  const t0 = performance.now();
  const results = [];
  for (let i = 0; i < runs.length; i++) {
    const s = performance.now();
    try {
      results.push({ ok: true, value: simulateTracking(runs[i]), ms: performance.now() - s });
    } catch (err) {
      results.push({ ok: false, error: { message: String(err?.message ?? err), kind: err?.kind }, ms: performance.now() - s });
    }
    self.postMessage({ id, progress: (i + 1) / runs.length });
  }
  self.postMessage({ id, done: true, results, ms: performance.now() - t0 });
};
