// One worker protocol for every demo: a planner call runs off the page thread, with progress and
// cancel. The same file is both ends: loaded as a module worker it serves calls; imported by a page
// it exports `PlanWorker`, the client.
//
// Messages, page → worker:
//   { type: 'start', id, fn, options }   run kinolab's exported function `fn` on `options`
//   { type: 'cancel', id }               skip a call that has not started (a running call is stopped
//                                        by terminating the worker: wasm calls are synchronous)
// worker → page:
//   { type: 'progress', id, stage: 'started' }   when the call begins
//   { type: 'progress', id, stage: 'running', progress }   the planner's own progress report, for
//                                        the planners that take a callback (PROGRESS below:
//                                        planParking's { fraction, evaluations, stage },
//                                        raceLine's { iteration, time, defect }), at most every 40 ms
//                                        and always the last one before the result
//   { type: 'result', id, ok, value | error: { message, kind }, ms }
//
// Page side:
//   const w = new PlanWorker();
//   const r = await w.start('planParking', options, { onProgress });  // { ok, value | error, ms, cancelled? }
//   // onProgress(m): m.stage 'started', then 'running' with m.progress (the planner's report)
//   w.cancel();   // a pending start() resolves with { ok: false, cancelled: true }
//   w.busy;       // true while a call runs
//   w.terminate();

import * as kinolab from './kinolab.js';

const IN_WORKER = typeof window === 'undefined' && typeof self !== 'undefined' && typeof self.postMessage === 'function';

/**
 * How each planner that reports progress takes its callback: as a second argument
 * (planParking(options, onProgress)) or as the option `onProgress` (raceLine), and the least time
 * between two forwarded reports (planParking reports every 256 evaluations: at most 25 messages a
 * second; raceLine once per SCP iteration: every one).
 */
export const PROGRESS = { planParking: { how: 'argument', everyMs: 40 }, raceLine: { how: 'option', everyMs: 0 } };

if (IN_WORKER) {
  const cancelled = new Set();
  /** Call `fn(options)` as kinolab.js `call` does, forwarding the planner's progress reports. */
  const run = ({ call, wasm }, m) => {
    const p = PROGRESS[m.fn];
    if (!p) return call(m.fn, m.options);
    let last = -Infinity, held = null;
    const send = (q) => self.postMessage({ type: 'progress', id: m.id, stage: 'running', progress: q });
    const report = (r) => {
      const copy = { ...r };
      const now = performance.now();
      if (now - last >= p.everyMs) { last = now; held = null; send(copy); } else held = copy;
    };
    const t0 = performance.now();
    try {
      const value = p.how === 'argument' ? wasm[m.fn](m.options, report) : wasm[m.fn]({ ...m.options, onProgress: report });
      if (held) send(held);
      return { ok: true, value, ms: performance.now() - t0 };
    } catch (error) {
      return { ok: false, error: error instanceof Error ? error : new Error(String(error)), ms: performance.now() - t0 };
    }
  };
  self.onmessage = async (e) => {
    const m = e.data;
    if (m.type === 'cancel') { cancelled.add(m.id); return; }
    if (m.type !== 'start') return;
    const k = kinolab;
    await k.ready;
    if (cancelled.delete(m.id)) {
      self.postMessage({ type: 'result', id: m.id, ok: false, cancelled: true, error: { message: 'cancelled', kind: 'cancelled' }, ms: 0 });
      return;
    }
    self.postMessage({ type: 'progress', id: m.id, stage: 'started' });
    const r = run(k, m);
    const msg = r.ok
      ? { type: 'result', id: m.id, ok: true, value: r.value, ms: r.ms }
      : { type: 'result', id: m.id, ok: false, error: { message: r.error.message, kind: r.error.kind ?? 'unknown' }, ms: r.ms };
    self.postMessage(msg);
  };
}

/** worker.js as a worker of this page: with the page's planner family (see kinolab.js), so that
 *  the worker loads the same module. */
function workerUrl() {
  const url = new URL('./worker.js', import.meta.url);
  if (kinolab.requested !== null) url.searchParams.set('kinolab', kinolab.requested);
  return url;
}

/** The page's client of one planner worker (spawned on first use, respawned after a cancel). */
export class PlanWorker {
  constructor(url = workerUrl()) {
    this.url = url;
    this.w = null;
    this.nextId = 1;
    this.pending = new Map(); // id → { resolve, onProgress }
  }

  get busy() {
    return this.pending.size > 0;
  }

  _worker() {
    if (!this.w) {
      this.w = new Worker(this.url, { type: 'module' });
      this.w.onmessage = (e) => {
        const m = e.data;
        const p = this.pending.get(m.id);
        if (!p) return;
        if (m.type === 'progress') { p.started = true; p.onProgress?.(m); return; }
        this.pending.delete(m.id);
        p.resolve(m);
      };
      this.w.onerror = (e) => {
        const error = { message: `planner worker failed: ${e.message ?? 'unknown error'}`, kind: 'worker' };
        for (const [id, p] of this.pending) p.resolve({ type: 'result', id, ok: false, error, ms: 0 });
        this.pending.clear();
      };
    }
    return this.w;
  }

  /** Run `fn(options)` in the worker. Resolves with { ok, value | error, ms, cancelled? }. */
  start(fn, options, { onProgress } = {}) {
    const id = this.nextId++;
    return new Promise((resolve) => {
      this.pending.set(id, { resolve, onProgress, started: false });
      this._worker().postMessage({ type: 'start', id, fn, options });
    });
  }

  /**
   * Stop every pending call: they resolve with { ok: false, cancelled: true }. A call that has
   * started is stopped by terminating the worker; one still waiting (e.g. while the worker loads
   * the wasm module) is told to skip, so the worker and its module load survive.
   */
  cancel() {
    if (!this.busy) return;
    const running = [...this.pending.values()].some((p) => p.started);
    if (running) {
      this.w?.terminate();
      this.w = null;
    }
    for (const [id, p] of this.pending) {
      if (!running) this.w?.postMessage({ type: 'cancel', id });
      p.resolve({ type: 'result', id, ok: false, cancelled: true, error: { message: 'cancelled', kind: 'cancelled' }, ms: 0 });
    }
    this.pending.clear();
  }

  terminate() {
    this.cancel();
    this.w?.terminate();
    this.w = null;
  }
}
