// Trajectory tracking by replanning (spec ch4): a unicycle or a truck–trailer follows a closed
// reference under bounded process noise, measured every T seconds. Two controllers run on the
// same noise (in a Web Worker, through the shared protocol of www/lib/worker.js): the plane view
// animates both vehicles with the active replanned curve and the measured ghost poses, the plots
// show ‖e‖, e_θ, v, ω with the kT instants and the a-priori bounds, the table sums the runs up
// and the bound panel says whether the corrected guarantee of spec §2.7(c) applies.
// The shell's result (exports, permalink check, copy as code) is the primary run; the
// comparison run is the demo's own hook `results[1]`.
import { ready } from '../../lib/kinolab.js';
import { WorldView } from '../../lib/view.js';
import { clientPoint, localPoint } from '../../lib/canvas.js';
import { slider, choice, buttons, format } from '../../lib/controls.js';
import { defineDemo } from '../../lib/shell.js';
import { SignalPlot } from '../../lib/plot.js';
import { Animator, sampleAt, bracket } from '../../lib/anim.js';
import * as draw from '../../lib/draw.js';

/** The default reference of spec §6.4 (M = 13). */
const SPLINE = [[-4, -2], [-3, -5], [0, -5.5], [3, -5], [4.2, -2], [2, 0.5], [2.5, 3.5], [4, 6.5], [1, 8], [-1.5, 6], [-4, 7], [-4.5, 3.5], [-2, 1]];
const copy = (o) => JSON.parse(JSON.stringify(o));
const METHODS = { convex: 'A: convex replanning', iterative: 'B: iterative replanning', samson: 'Samson + observer', feedforward: 'feedforward only', none: 'none' };
const COLORS = ['#2563eb', '#dc2626'];

/** The presets of spec §9. */
const PRESETS = {
  'Thesis §4.1.4 (A vs Samson)': { model: 'unicycle', reference: 'bspline', speed: 1, period: 1, noise: { a: 0.5, aTheta: 0.5, hold: 0.1 }, primary: 'convex', compare: 'samson', smoothness: 1, delay: 0, duration: 40 },
  'Thesis §4.2.5 (B vs Samson)': { model: 'unicycle', reference: 'bspline', speed: 1, period: 1, noise: { a: 0.5, aTheta: 0.5, hold: 0.1 }, primary: 'iterative', compare: 'samson', smoothness: 1, delay: 0, duration: 40 },
  'Trailer pulling (B, l = 0)': { model: 'trailer', direction: 1, reference: 'bspline', speed: 1, period: 1, noise: { a: 0.2, aTheta: 0.2, hold: 0.1 }, primary: 'iterative', compare: 'feedforward', smoothness: 0, delay: 0, duration: 40 },
  'Trailer pushing (B, l = 0)': { model: 'trailer', direction: -1, reference: 'bspline', speed: 1, period: 1, noise: { a: 0.2, aTheta: 0.2, hold: 0.1 }, primary: 'iterative', compare: 'feedforward', smoothness: 0, delay: 0, duration: 40 },
  'Lab circle (rod push)': { model: 'unicycle', reference: 'circle', speed: 0.2, radius: 0.3, period: 0.8, noise: { a: 0.02, aTheta: 0.1, hold: 0.1 }, primary: 'convex', compare: 'samson', smoothness: 1, delay: 0.08, duration: 60, kicks: [{ t: 40, dx: 0.15, dy: -0.1, dtheta: 0.6 }] },
  'Bound regime (T = 0.5)': { model: 'unicycle', reference: 'bspline', speed: 1, period: 0.5, noise: { a: 0.1, aTheta: 0.1, hold: 0.1 }, primary: 'convex', compare: 'iterative', smoothness: 1, delay: 0, duration: 40 },
};

export default defineDemo({
  id: 'tracking',
  url: import.meta.url,
  title: 'Trajectory tracking by replanning',
  subtitle: "convex recursive and iterative output replanning against Samson's controller, periodic measurements, bounded noise (Lini 2012, ch. 4)",
  css: ['tracking.css'],
  html: `<div class="banner" id="error" hidden></div>
  <div class="warnings" id="warnings" hidden></div>
  <main class="demo">
    <section class="stage">
      <canvas id="canvas" aria-label="plane view: drag the reference's control points"></canvas>
      <div id="anim"></div>
      <div class="status" id="status" aria-live="polite"></div>
      <p class="hint">Grey: the reference γ0 / y_d, a closed quintic B-spline through the square control points (drag them).
        Blue: the primary method's vehicle and trace, with its measured ghost poses at t = kT and its active replanned
        curve (dashed: the next 2T for convex replanning, T for iterative). Red: the comparison method, on identical noise.
        Drag the background to pan, scroll to zoom.</p>
    </section>
    <aside class="panel" id="panel"></aside>
  </main>
  <section class="plots" id="plots"></section>
  <div class="tables"><table class="summary" id="summary"></table></div>`,
  keys: ['maxError', 'rmsError', 'maxHeadingError', 'inputRange.vMin', 'inputRange.vMax'],
  samples: (r) => ({ t: r.t, x: r.x, y: r.y, theta: r.theta, error: r.error, headingError: r.headingError, v: r.v, omega: r.omega }),
  state: () => ({
    ...copy(PRESETS['Thesis §4.1.4 (A vs Samson)']),
    direction: 1,
    radius: 0.3,
    points: copy(SPLINE),
    kicks: [],
    noiseKind: 'uniform',
    seed: 1,
    gains: [2, 2, 2],
    observer: 'sampled',
    initialOffset: { x: 0, y: 0, theta: 0 },
  }),
  async setup(ctx) {
    const { state, banner, panel } = ctx;
    let results = [null, null]; // primary, comparison
    let version = 0; // bumps on every finished simulation
    let lastMs = 0;

    const warnEl = ctx.$('warnings');
    const statusEl = ctx.$('status');
    const view = ctx.view(new WorldView(ctx.$('canvas'), { center: [0, 1], scale: 40, onDraw: drawScene }));

    // ---- draggable control points ------------------------------------------------------------------
    const R_PT = 7;
    let dragPoint = null;
    view.add({
      hit: (sx, sy, v) => state.reference === 'bspline' && nearestPoint(v, sx, sy) >= 0,
      grab: (wx, wy) => {
        const [sx, sy] = view.toScreen(wx, wy);
        const i = nearestPoint(view, sx, sy);
        dragPoint = i < 0 ? null : { i, off: [state.points[i][0] - wx, state.points[i][1] - wy] };
      },
      drag: (wx, wy) => {
        if (!dragPoint) return;
        state.points[dragPoint.i] = [wx + dragPoint.off[0], wy + dragPoint.off[1]];
        simulate();
      },
      end: () => { dragPoint = null; },
      draw: (ctx, v) => {
        if (state.reference !== 'bspline') return;
        const xs = state.points.map((p) => p[0]), ys = state.points.map((p) => p[1]);
        draw.polyline(ctx, v, [...xs, xs[0]], [...ys, ys[0]], { color: '#cbd5e1', width: 1, dash: [3, 3] });
        ctx.save();
        state.points.forEach(([x, y], i) => {
          const [sx, sy] = v.toScreen(x, y);
          ctx.fillStyle = dragPoint?.i === i ? '#f59e0b' : '#fff';
          ctx.strokeStyle = '#475569';
          ctx.lineWidth = 1.5;
          ctx.fillRect(sx - R_PT / 1.4, sy - R_PT / 1.4, 2 * R_PT / 1.4, 2 * R_PT / 1.4);
          ctx.strokeRect(sx - R_PT / 1.4, sy - R_PT / 1.4, 2 * R_PT / 1.4, 2 * R_PT / 1.4);
        });
        ctx.restore();
      },
    });
    function nearestPoint(v, sx, sy) {
      let best = -1, bd = R_PT + 4;
      state.points.forEach(([x, y], i) => {
        const [px, py] = v.toScreen(x, y);
        const d = Math.hypot(px - sx, py - sy);
        if (d <= bd) { bd = d; best = i; }
      });
      return best;
    }

    // ---- controls -----------------------------------------------------------------------------------
    const h = ctx.section;
    const select = (label, options, value, onChange, name) =>
      choice(panel, { label, ariaLabel: name, options: Object.entries(options), value: String(value), onChange });

    h('Presets (spec §9)');
    buttons(panel, Object.fromEntries(Object.keys(PRESETS).map((k) => [k, () => loadPreset(PRESETS[k])])));

    h('Controllers (same noise)');
    const selects = {};
    selects.primary = select('primary', Object.fromEntries(Object.entries(METHODS).filter(([k]) => k !== 'none')), state.primary, (v) => { state.primary = v; simulate(); }, 'primary method');
    selects.compare = select('compare', METHODS, state.compare, (v) => { state.compare = v; simulate(); }, 'comparison method');
    selects.smoothness = select('B: smoothness l', { 0: 'l = 0 (input jumps)', 1: 'l = 1 (C⁰ input)', 2: 'l = 2 (C¹ input)' }, state.smoothness, (v) => { state.smoothness = Number(v); simulate(); }, 'smoothness');
    selects.observer = select('Samson state', { sampled: 'sampled observer (thesis)', continuous: 'continuous measurement' }, state.observer, (v) => { state.observer = v; simulate(); }, 'observer');

    h('Vehicle and reference');
    selects.model = select('model', { unicycle: 'unicycle', trailer: 'truck + trailer (d = 1 m)' }, state.model, (v) => {
      state.model = v;
      if (v === 'trailer') {
        // Method A and Samson's law are for the unicycle: switch to what the trailer supports
        if (state.primary === 'convex' || state.primary === 'samson') selects.primary.value = state.primary = 'iterative';
        if (state.compare === 'convex' || state.compare === 'samson') selects.compare.value = state.compare = 'feedforward';
      }
      simulate();
    }, 'model');
    selects.direction = select('trailer', { 1: 'pulling', '-1': 'pushing (reverse)' }, state.direction, (v) => { state.direction = Number(v); simulate(); }, 'direction');
    selects.reference = select('reference', { bspline: 'B-spline (drag its points)', circle: 'circle' }, state.reference, (v) => { state.reference = v; fitView(); simulate(); }, 'reference');
    const sliders = {};
    sliders.speed = slider(panel, { label: 'V', min: 0.05, max: 3, log: true, value: state.speed, unit: 'm/s', title: 'reference speed', onInput: (v) => { state.speed = v; simulate(); } });
    sliders.radius = slider(panel, { label: 'R', min: 0.1, max: 10, log: true, value: state.radius, unit: 'm', title: 'circle radius', onInput: (v) => { state.radius = v; fitView(); simulate(); } });

    h('Measurement and noise');
    sliders.period = slider(panel, { label: 'T', min: 0.05, max: 2, step: 0.05, value: state.period, unit: 's', title: 'measurement / replanning period (a multiple of 5 ms)', onInput: (v) => { state.period = Math.round(v / 0.005) * 0.005 || v; simulate(); } });
    selects.noiseKind = select('noise', { uniform: 'uniform, held', const: 'constant bias', sine: 'sinusoid', adversarial: 'adversarial (normal)', none: 'none' }, state.noiseKind, (v) => { state.noiseKind = v; simulate(); }, 'noise kind');
    sliders.a = slider(panel, { label: '|η<sub>x,y</sub>|', min: 0, max: 1, step: 0.01, value: state.noise.a, unit: 'm/s', title: 'position noise amplitude per component', onInput: (v) => { state.noise.a = v; simulate(); } });
    sliders.aTheta = slider(panel, { label: '|η<sub>θ</sub>|', min: 0, max: 1, step: 0.01, value: state.noise.aTheta, unit: 'rad/s', title: 'heading noise amplitude', onInput: (v) => { state.noise.aTheta = v; simulate(); } });
    sliders.hold = slider(panel, { label: 'hold', min: 0.005, max: 2, log: true, value: state.noise.hold, unit: 's', title: 'noise hold time (adversarial: sign-flip period)', onInput: (v) => { state.noise.hold = v; simulate(); } });
    sliders.seed = slider(panel, { label: 'seed', min: 0, max: 100, step: 1, value: state.seed, title: 'random seed (same for both controllers)', onInput: (v) => { state.seed = Math.round(v); simulate(); } });
    sliders.delay = slider(panel, { label: 'delay', min: 0, max: 0.2, step: 0.005, value: state.delay, unit: 's', title: 'input delay', onInput: (v) => { state.delay = v; simulate(); } });

    h('Samson gains');
    sliders.gains = [0, 1, 2].map((i) => slider(panel, { label: `k${i + 1}`, min: 0.1, max: 10, log: true, value: state.gains[i], title: 'Samson gain', onInput: (v) => { state.gains[i] = v; simulate(); } }));

    h('Run');
    sliders.duration = slider(panel, { label: 'duration', min: 2, max: 300, log: true, value: state.duration, unit: 's', onInput: (v) => { state.duration = v; simulate(); } });
    buttons(panel, {
      'kick now': () => kick(),
      'clear kicks': () => { state.kicks = []; simulate(); },
      cancel: () => cancel(),
    });

    h('Bounds (unicycle, spec §2.7(c), §3.5)');
    const boundReadout = ctx.readout();

    // ---- plots & animation --------------------------------------------------------------------------
    const plotsEl = ctx.$('plots');
    const two = (what, unit) => [0, 1].map((i) => ({ label: `${i ? 'compare' : 'primary'} ${what} [${unit}]`, color: COLORS[i] }));
    const plots = {
      error: new SignalPlot(plotsEl, { title: 'tracking error ‖e(t)‖ (dashed: bound)', xLabel: 't [s]', series: two('‖e‖', 'm') }),
      heading: new SignalPlot(plotsEl, { title: 'heading error e_θ(t) (dashed: ± heading bound)', xLabel: 't [s]', series: two('e_θ', 'rad') }),
      v: new SignalPlot(plotsEl, { title: 'speed v(t) (dashed: input bounds)', xLabel: 't [s]', series: two('v', 'm/s') }),
      omega: new SignalPlot(plotsEl, { title: 'angular speed ω(t) (dashed: |ω| bound)', xLabel: 't [s]', series: two('ω', 'rad/s') }),
    };
    const summaryEl = ctx.$('summary');

    let now = [null, null];
    const animator = new Animator(ctx.$('anim'), {
      onFrame: (t) => {
        now = results.map((r) => (r ? sampleAt(r, 't', t, r.theta0 ? ['x', 'y', 'theta', 'theta0', 'hitchX', 'hitchY'] : ['x', 'y', 'theta']) : null));
        for (const p of Object.values(plots)) p.setCursor(t);
        view.requestDraw();
      },
    });

    // ---- simulation (in a worker: www/lib/worker.js) -----------------------------------------------
    // One simulation is the primary run and the comparison run, two calls on the same worker (same
    // noise); a request made while one runs waits, and only the latest state is simulated next.
    const worker = ctx.worker();
    let busy = false; // a simulation is in flight
    let pending = false; // a newer request waits for the worker
    let runsDone = 0;

    function noise() {
      const n = state.model === 'trailer' ? 4 : 3;
      const amp = state.model === 'trailer' ? [state.noise.a, state.noise.a, state.noise.aTheta, state.noise.aTheta] : [state.noise.a, state.noise.a, state.noise.aTheta];
      if (state.noiseKind === 'none') return undefined;
      return { kind: state.noiseKind, amplitude: amp.slice(0, n), hold: state.noise.hold, seed: state.seed };
    }

    function options(method) {
      const reference = state.reference === 'bspline'
        ? { kind: 'bspline', points: state.points.map((p) => [p[0], p[1]]), speed: state.speed }
        : { kind: 'circle', radius: state.radius, speed: state.speed, center: [0, 0] };
      const o = {
        model: state.model, reference, method, period: state.period, duration: state.duration,
        gains: state.gains.slice(), observer: state.observer, kicks: state.kicks.map((k) => ({ ...k })),
        delay: state.delay, samples: 2001, initialOffset: { ...state.initialOffset },
      };
      const nz = noise();
      if (nz) o.noise = nz;
      if (state.model === 'trailer') { o.direction = state.direction; o.hitch = 1; }
      if (method === 'iterative') o.smoothness = state.model === 'trailer' ? 0 : state.smoothness;
      return o;
    }

    function simulate() {
      if (busy) { pending = true; return; }
      const methods = [state.primary, state.compare].filter((m) => m !== 'none');
      const runs = methods.map(options);
      busy = true;
      runsDone = 0;
      statusEl.textContent = 'simulating…';
      const t0 = performance.now();
      Promise.all(runs.map((o) => worker.start('simulateTracking', o).then((r) => {
        if (!r.cancelled) statusEl.textContent = `simulating… ${Math.round((++runsDone / runs.length) * 100)} %`;
        return r;
      }))).then((rs) => onSimulated(runs, rs, performance.now() - t0));
    }

    function cancel() {
      if (!busy) return;
      worker.cancel();
      busy = false;
      pending = false;
      statusEl.textContent = 'cancelled';
    }

    function onSimulated(runs, rs, ms) {
      if (rs.some((r) => r.cancelled)) return; // cancel() has reset the state
      busy = false;
      lastMs = ms;
      const errors = rs.filter((r) => !r.ok);
      if (errors.length) {
        banner.show(errors[0].error.message);
      } else {
        banner.clear();
        results = [rs[0]?.value ?? null, rs[1]?.value ?? null];
        version++;
        refresh();
      }
      statusEl.textContent = `${rs.length} run${rs.length > 1 ? 's' : ''} in ${lastMs.toFixed(1)} ms`;
      if (!ctx.embedded) document.body.dataset.version = String(version);
      ctx.planned(errors.length ? null : results[0], { fn: 'simulateTracking', options: runs[0] });
      if (pending) { pending = false; simulate(); }
    }

    function kick() {
      const t = Math.max(animator.t, state.period * 0.5);
      const s = state.reference === 'circle' ? state.radius : 1;
      state.kicks.push({ t: Math.round(t / 0.005) * 0.005, dx: 0.5 * s, dy: -0.33 * s, dtheta: 0.6 });
      simulate();
    }

    // ---- refresh: plots, table, bounds -------------------------------------------------------------
    function refresh() {
      const [a, b] = results;
      const ys = (key) => [a ? a[key] : [], b ? b[key] : new Array(a.t.length).fill(null)];
      const withT = (key) => { const [p, q] = ys(key); return [a.t, p, b ? resample(b, key, a.t) : q]; };
      plots.error.setData(...withT('error'));
      plots.heading.setData(...withT('headingError'));
      plots.v.setData(...withT('v'));
      plots.omega.setData(...withT('omega'));
      const marks = a.replanTimes.length <= 80 ? Array.from(a.replanTimes, (x) => ({ x })) : [];
      for (const p of Object.values(plots)) p.setMarks(marks);
      // The primary method's a-priori bounds as dashed lines: Method A's hold when K N_θ T < 1
      // (spec §2.7(c)); Method B's sharper bound (§3.5) has its own condition 0.9375 N_θ T < 1
      // (null otherwise), and its a-posteriori form uses the run's observed speed.
      const cb = a.bounds.convex;
      const ib = a.bounds.iterative;
      const primaryA = state.primary === 'convex' && cb?.valid;
      const tb = primaryA ? cb.tracking : state.primary === 'iterative' && ib ? (ib.trackingAPosteriori ?? ib.trackingAPriori) : null;
      plots.error.setBounds(Number.isFinite(tb) ? [tb] : []);
      plots.heading.setBounds(primaryA && cb.heading !== null ? [-cb.heading, cb.heading] : []);
      plots.v.setBounds(primaryA && !cb.speedMayVanish ? [cb.speedMin, cb.speedMax] : []);
      plots.omega.setBounds(primaryA && cb.omega !== null ? [-cb.omega, cb.omega] : []);
      // summary
      const rows = [['', 'max ‖e‖ [m]', 'rms ‖e‖', 'max |e_θ|', 'v range', 'ω range', 'jump v, ω at kT', 'guards']];
      [a, b].forEach((r, i) => {
        if (!r) return;
        const g = r.guards;
        const gtext = [g.lowSpeed && `speed≈0 ×${g.lowSpeed}`, g.headingClamp && `|θ̃| clamp ×${g.headingClamp}`, g.jackknife && `jack-knife ×${g.jackknife}`,
          g.planMismatch && `plan check ×${g.planMismatch}`, g.nonFinite && `stopped at ${format(g.stoppedAt)} s`].filter(Boolean).join(', ') || 'none';
        rows.push([METHODS[i ? state.compare : state.primary], format(r.maxError), format(r.rmsError), format(r.maxHeadingError),
          `${format(r.inputRange.vMin)} … ${format(r.inputRange.vMax)}`, `${format(r.inputRange.omegaMin)} … ${format(r.inputRange.omegaMax)}`,
          `${format(r.maxInputJump.v)}, ${format(r.maxInputJump.omega)}`, gtext]);
      });
      summaryEl.innerHTML = rows.map((row, i) => `<tr>${row.map((c) => (i ? `<td>${c}</td>` : `<th>${c}</th>`)).join('')}</tr>`).join('');
      // bound panel (every row is written on every run, so that no stale value survives a switch
      // of model); a failing condition gets the red badge of spec §9
      const badge = (ok, yes = 'valid', no = 'not valid') => `${ok ? '✔' : '✘'} ${ok ? yes : no}`;
      const dash = '—';
      const rowsB = {
        'N, N<sub>θ</sub>': dash, 'χ (printed Cor. 1)': dash, 'K N<sub>θ</sub> T (corrected)': dash, 'V1, V2, V3': dash,
        'tracking bound (A)': dash, 'heading bound (A)': dash, 'v range bound (A)': dash, '|ω| bound (A)': dash,
        'speed may reach 0': dash, 'B bound a-priori / a-post.': dash, 'max |θ0 − θ1| (trailer)': dash,
      };
      const bad = new Set();
      if (cb) {
        Object.assign(rowsB, {
          'N, N<sub>θ</sub>': `${format(a.bounds.n)} m/s, ${format(a.bounds.nTheta)} rad/s`,
          'χ (printed Cor. 1)': `${format(cb.chi)} ${badge(cb.chi < 1, '< 1', '≥ 1')}`,
          'K N<sub>θ</sub> T (corrected)': `${format(cb.kNT)} ${badge(cb.valid)}`,
          'V1, V2, V3': cb.valid ? `${format(cb.v1)}, ${format(cb.v2)}, ${format(cb.v3)}` : dash,
          'tracking bound (A)': cb.valid ? `${format(cb.tracking)} m` : dash,
          'heading bound (A)': cb.heading !== null ? `${format(cb.heading)} rad` : dash,
          'v range bound (A)': cb.valid && cb.speedMin !== null ? `${format(cb.speedMin)} … ${format(cb.speedMax)}` : dash,
          '|ω| bound (A)': cb.omega !== null ? `${format(cb.omega)} rad/s` : dash,
          'speed may reach 0': cb.speedMayVanish ? '✘ yes (V2 ≥ V_m)' : '✔ no',
          'B bound a-priori / a-post.': ib ? `${ib.trackingAPriori !== null ? format(ib.trackingAPriori) : dash} / ${ib.trackingAPosteriori !== null ? format(ib.trackingAPosteriori) : dash} m` : `${dash} (l = 1 only)`,
        });
        if (cb.chi >= 1) bad.add('χ (printed Cor. 1)');
        if (!cb.valid) bad.add('K N<sub>θ</sub> T (corrected)');
        if (cb.speedMayVanish) bad.add('speed may reach 0');
      } else {
        rowsB['N, N<sub>θ</sub>'] = 'trailer: no a-priori bound';
      }
      if (a.theta0) {
        // the hitch angle of each run (primary / comparison) against the jack-knife guard (1.4 rad)
        const parts = results.filter((r) => r?.theta0).map((r) => {
          let hmax = 0;
          for (let i = 0; i < r.theta0.length; i++) {
            hmax = Math.max(hmax, Math.abs(Math.atan2(Math.sin(r.theta0[i] - r.theta1[i]), Math.cos(r.theta0[i] - r.theta1[i]))));
          }
          const jack = r.guards.jackknife > 0 || hmax > 1.4;
          if (jack) bad.add('max |θ0 − θ1| (trailer)');
          return `${format(hmax)} rad ${badge(!jack, 'no jack-knife', 'jack-knife')}`;
        });
        rowsB['max |θ0 − θ1| (trailer)'] = parts.join(' / ');
      }
      boundReadout.set(rowsB);
      for (const [k, dd] of boundReadout.rows) dd.classList.toggle('bad', bad.has(k));
      const warn = [];
      for (const r of results) {
        if (!r) continue;
        if (r.guards.nonFinite) warn.push(`a run diverged and was stopped at t = ${format(r.guards.stoppedAt)} s`);
        if (r.guards.jackknife) warn.push('the trailer jack-knifes (|θ0 − θ1| > 1.4 rad)');
        if (r.guards.lowSpeed) warn.push('a planned speed came close to 0: ω was clamped (the V2 < V_m condition fails)');
      }
      warnEl.hidden = warn.length === 0;
      warnEl.textContent = [...new Set(warn)].join('; ');
      animator.setDuration(a.t[a.t.length - 1]);
      view.requestDraw();
    }

    /** b[key] at the times ts (the runs share dt and samples, so this is usually the identity). */
    function resample(b, key, ts) {
      if (b.t.length === ts.length) return b[key];
      return Array.from(ts, (t) => sampleAt(b, 't', t, [key])[key]);
    }

    // ---- presets & view -----------------------------------------------------------------------------
    function loadPreset(p) {
      const q = copy(p);
      Object.assign(state, { kicks: [], direction: 1, ...q, noise: { ...q.noise } });
      if (q.reference === 'bspline') state.points = copy(SPLINE);
      for (const k of ['primary', 'compare', 'model', 'reference', 'smoothness', 'direction']) selects[k].value = String(state[k]);
      selects.noiseKind.value = state.noiseKind = 'uniform';
      sliders.speed.set(state.speed); sliders.radius.set(state.radius); sliders.period.set(state.period);
      sliders.a.set(state.noise.a); sliders.aTheta.set(state.noise.aTheta); sliders.hold.set(state.noise.hold);
      sliders.delay.set(state.delay); sliders.duration.set(state.duration);
      fitView();
      simulate();
      animator.seek(0);
    }

    function fitView() {
      if (state.reference === 'circle') {
        const r = state.radius * 1.6;
        view.fit([-r, -r, r, r], 0.05);
      } else {
        const xs = state.points.map((p) => p[0]), ys = state.points.map((p) => p[1]);
        view.fit([Math.min(...xs) - 0.5, Math.min(...ys) - 0.5, Math.max(...xs) + 0.5, Math.max(...ys) + 0.5], 0.04);
      }
    }

    // ---- drawing ------------------------------------------------------------------------------------
    function drawScene(ctx, v) {
      const a = results[0];
      if (!a) return;
      draw.polyline(ctx, v, a.reference.x, a.reference.y, { color: '#94a3b8', width: 3 });
      const size = state.reference === 'circle' ? state.radius * 0.25 : 0.35;
      results.forEach((r, i) => {
        if (!r) return;
        const t = animator.t;
        const k = bracket(r.t, t) + 1;
        draw.polyline(ctx, v, r.x.subarray(0, k), r.y.subarray(0, k), { color: COLORS[i], width: 1.3 });
        // ghosts at the measurements so far, and the active replanned curve
        const done = r.replanTimes.findLastIndex((x) => x <= t + 1e-9);
        for (let j = 0; j <= done; j++) ghost(ctx, v, r.ghosts.x[j], r.ghosts.y[j], r.ghosts.theta[j], size * 0.6, COLORS[i]);
        const n = r.plans.points;
        if (done >= 0 && n > 0) {
          draw.polyline(ctx, v, r.plans.x.subarray(done * n, done * n + n), r.plans.y.subarray(done * n, done * n + n), { color: COLORS[i], width: 2, dash: [6, 4] });
        }
        const p = now[i];
        if (!p) return;
        if (p.theta0 !== undefined) {
          // trailer axle → hitch, truck ahead of the hitch
          draw.polyline(ctx, v, [p.x, p.hitchX], [p.y, p.hitchY], { color: COLORS[i], width: 3 });
          ghost(ctx, v, p.x, p.y, p.theta, size * 1.2, COLORS[i], true);
          ghost(ctx, v, p.hitchX + 0.4 * Math.cos(p.theta0), p.hitchY + 0.4 * Math.sin(p.theta0), p.theta0, size * 1.4, COLORS[i], true);
        } else {
          ghost(ctx, v, p.x, p.y, p.theta, size * 1.3, COLORS[i], true);
        }
      });
      // where the reference is now
      const rp = sampleAt({ t: a.t, x: a.reference.x, y: a.reference.y }, 't', animator.t, ['x', 'y']);
      draw.dots(ctx, v, [rp.x], [rp.y], { color: '#0f172a', r: 3.5 });
    }

    /** A unicycle triangle (or a body) of length `len` metres at (x, y, θ). */
    function ghost(ctx, v, x, y, th, len, color, solid = false) {
      const c = Math.cos(th), s = Math.sin(th);
      const pts = [[len, 0], [-len * 0.6, len * 0.5], [-len * 0.6, -len * 0.5]].map(([a, b]) => v.toScreen(x + a * c - b * s, y + a * s + b * c));
      ctx.save();
      ctx.beginPath();
      pts.forEach(([px, py], i) => (i ? ctx.lineTo(px, py) : ctx.moveTo(px, py)));
      ctx.closePath();
      ctx.strokeStyle = color;
      ctx.fillStyle = color + (solid ? 'aa' : '22');
      ctx.lineWidth = solid ? 2 : 1;
      ctx.fill(); ctx.stroke();
      ctx.restore();
    }

    // ---- start --------------------------------------------------------------------------------------
    await ready;
    fitView();
    simulate();

    // Hooks for the end-to-end tests and for the curious (window.kinolab in the console).
    return {
      get results() { return results; },
      get version() { return version; },
      get busy() { return busy || pending; },
      /** True when the shown simulation is of the current state and nothing is pending. */
      get settled() { return !busy && !pending && version > 0; },
      view,
      plots,
      animator,
      /** Client (page) coordinates of control point i. */
      pointClient(i) { return clientPoint(view.canvas, view.toScreen(...state.points[i])); },
      /** The world point under client coordinates. */
      toWorld(clientX, clientY) { return view.toWorld(...localPoint(view.canvas, { clientX, clientY })); },
      /** The data currently shown in a plot: [t[], primary[], compare[]]. */
      plotData(name) { return plots[name].data; },
      kick,
      simulate,
      cancel,
      loadPreset: (name) => loadPreset(PRESETS[name]),
    };
  },
});
