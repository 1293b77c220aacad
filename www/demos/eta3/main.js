// η³ / η⁴-spline lab: drag the end poses, set κ, κ̇ (κ̈) at each end and the η shape
// parameters; the spline is rebuilt by the core on every change and a car drives along it.
import { ready } from '../../lib/kinolab.js';
import { WorldView } from '../../lib/view.js';
import { PoseHandle, handleHooks } from '../../lib/handles.js';
import { slider, buttons, format } from '../../lib/controls.js';
import { defineDemo, layout } from '../../lib/shell.js';
import { SignalPlot } from '../../lib/plot.js';
import { Animator, sampleAt, bracket } from '../../lib/anim.js';
import * as draw from '../../lib/draw.js';

// The compact car of the parking chapter (spec ch2 §5.0): l = 2.3 m, δM = 0.464 rad, κ̇M = 2.5 m⁻².
const CAR = { wheelbase: 2.3, rearOverhang: 0.7, frontOverhang: 0.8, width: 1.7 };
const KAPPA_MAX = Math.tan(0.464) / CAR.wheelbase;
const DKAPPA_MAX = 2.5;
/** Derivative order of each η: η1, η2 scale with length, η3, η4 with length², … */
const ETA_ORDER = [1, 1, 2, 2, 3, 3, 4, 4];

export default defineDemo({
  id: 'eta3',
  url: import.meta.url,
  title: 'η³ / η⁴-splines',
  subtitle: 'G³ / G⁴ interpolation of two poses with curvature data (Lini 2012, ch. 2)',
  html: layout({
    label: 'path view: drag the start and end poses',
    hint: `Drag a white disc to move a pose, the small disc to turn it; drag the background to pan,
        scroll or pinch to zoom. A selected pose moves with the arrow keys (Shift ×10, Alt ×0.1); [ and ] turn it.`,
  }),
  keys: ['length', 'kappaMax', 'dkappaMax', 'minSpeed'],
  samples: (r) => ({ u: r.u, s: r.s, x: r.x, y: r.y, theta: r.theta, kappa: r.kappa, dkappa: r.dkappa, ...(r.ddkappa ? { ddkappa: r.ddkappa } : {}) }),
  state: () => ({
    order: 3,
    start: { x: 0, y: 0, theta: 0, kappa: 0, dkappa: 0, ddkappa: 0 },
    end: { x: 12, y: 5, theta: 0.6, kappa: 0, dkappa: 0, ddkappa: 0 },
    eta: [13, 13, 0, 0, 0, 0, 0, 0],
    samples: 200,
    speed: 2,
    scaleWithChord: true,
    show: { control: true, marks: true, car: true, bounds: true },
  }),
  async setup(ctx) {
    let result = null;
    let plots = null;

    const { state, panel } = ctx;
    const warnEl = ctx.$('warnings');
    const view = ctx.view(new WorldView(ctx.$('canvas'), { center: [6, 2.5], scale: 40, onDraw: drawScene }));

    const chord = () => Math.max(Math.hypot(state.end.x - state.start.x, state.end.y - state.start.y), 0.5);
    let lastChord = null;

    function onPose(which) {
      return (pose) => {
        Object.assign(state[which], pose);
        if (state.scaleWithChord && lastChord) {
          const ratio = chord() / lastChord;
          state.eta = state.eta.map((e, i) => e * ratio ** ETA_ORDER[i]);
          syncEtaSliders();
        }
        lastChord = chord();
        solve();
      };
    }
    const handles = {
      start: new PoseHandle(view, { pose: state.start, label: 'A', color: '#2563eb', onChange: onPose('start') }),
      end: new PoseHandle(view, { pose: state.end, label: 'B', color: '#dc2626', onChange: onPose('end') }),
    };

    // ---- controls -------------------------------------------------------------------------------
    const h = ctx.section;

    h('Presets');
    buttons(panel, {
      'line segment': () => preset({ start: [0, 0, 0.4], end: [10 * Math.cos(0.4), 10 * Math.sin(0.4), 0.4], etaRule: 'chord' }),
      'circle arc': () => circleArc(),
      'lane change': () => preset({ start: [0, 0, 0], end: [14, 3.5, 0], etaRule: 'chord' }),
      'S-curve': () => preset({ start: [0, 0, Math.PI / 3], end: [12, 0, Math.PI / 3], etaRule: 'chord' }),
      'η = (d, d, 0…)': () => { setEta(chordEta()); },
      'arc-length-consistent': () => { setEta(arcLengthEta(1.1 * chord())); },
    });
    const orderRow = document.createElement('div');
    orderRow.className = 'toggles';
    orderRow.innerHTML = `<label><input type="radio" name="order" value="3" ${state.order === 3 ? 'checked' : ''}> η³ (G³, degree 7)</label>
  <label><input type="radio" name="order" value="4" ${state.order === 4 ? 'checked' : ''}> η⁴ (G⁴, degree 9)</label>`;
    panel.append(orderRow);
    orderRow.addEventListener('change', (e) => {
      state.order = Number(e.target.value);
      showOrder();
      solve();
    });
    function showOrder() {
      for (const el of ctx.$$('.eta4-only')) el.hidden = state.order !== 4;
      if (plots) plots.ddkappa.el.hidden = state.order !== 4;
    }

    const endSliders = {};
    for (const [which, name] of [['start', 'A (start)'], ['end', 'B (end)']]) {
      h(`End ${name}`);
      endSliders[which] = {
        kappa: slider(panel, { label: 'κ', min: -1, max: 1, step: 0.001, value: state[which].kappa, unit: '1/m', onInput: (v) => { state[which].kappa = v; solve(); } }),
        dkappa: slider(panel, { label: 'κ̇', min: -2.5, max: 2.5, step: 0.001, value: state[which].dkappa, unit: '1/m²', onInput: (v) => { state[which].dkappa = v; solve(); } }),
        ddkappa: slider(panel, { label: 'κ̈', min: -3, max: 3, step: 0.001, value: state[which].ddkappa, unit: '1/m³', onInput: (v) => { state[which].ddkappa = v; solve(); } }),
      };
      endSliders[which].ddkappa.el.classList.add('eta4-only');
    }

    h('Shape parameters η');
    const etaSliders = [];
    const ETA_RANGE = [null, null, 400, 400, 8000, 8000, 1.6e5, 1.6e5];
    for (let i = 0; i < 8; i++) {
      const log = i < 2;
      const s = slider(panel, {
        label: `η${i + 1}`,
        min: log ? 0.05 : -ETA_RANGE[i],
        max: log ? 300 : ETA_RANGE[i],
        step: log ? undefined : ETA_RANGE[i] / 1000,
        log,
        value: state.eta[i],
        unit: ETA_ORDER[i] === 1 ? 'm' : `m${'⁰¹²³⁴'[ETA_ORDER[i]]}`,
        title: ['curve speed at A', 'curve speed at B', 'tangential acceleration at A', 'tangential acceleration at B',
          'tangential jerk at A', 'tangential jerk at B', 'jerk derivative at A', 'jerk derivative at B'][i],
        onInput: (v) => { state.eta[i] = v; solve(); },
      });
      if (i >= 6) s.el.classList.add('eta4-only');
      etaSliders.push(s);
    }
    const scaleToggle = document.createElement('div');
    scaleToggle.className = 'toggles';
    scaleToggle.innerHTML = `<label><input type="checkbox" ${state.scaleWithChord ? 'checked' : ''}> scale η with the chord while dragging</label>`;
    scaleToggle.querySelector('input').addEventListener('change', (e) => { state.scaleWithChord = e.target.checked; });
    panel.append(scaleToggle);

    h('Display');
    const toggles = document.createElement('div');
    toggles.className = 'toggles';
    for (const [key, label] of [['control', 'Bernstein control polygon'], ['marks', 'markers at uniform u (parametric speed)'], ['car', 'car on the path'], ['bounds', `compact-car bounds (κM = ${KAPPA_MAX.toFixed(3)}, κ̇M = ${DKAPPA_MAX})`]]) {
      const l = document.createElement('label');
      l.innerHTML = `<input type="checkbox" ${state.show[key] ? 'checked' : ''}> ${label}`;
      l.querySelector('input').addEventListener('change', (e) => { state.show[key] = e.target.checked; refreshPlots(); view.requestDraw(); });
      toggles.append(l);
    }
    panel.append(toggles);
    slider(panel, { label: 'samples', min: 2, max: 2000, step: 1, value: state.samples, onInput: (v) => { state.samples = v; solve(); } });
    slider(panel, { label: 'speed', min: 0.2, max: 10, step: 0.1, value: state.speed, unit: 'm/s', onInput: (v) => { state.speed = v; updateAnimation(); } });

    h('Result');
    const readout = ctx.readout();

    // ---- plots & animation ----------------------------------------------------------------------
    const plotsEl = ctx.$('plots');
    plots = {
      kappa: new SignalPlot(plotsEl, { title: 'curvature κ(s)', xLabel: 's [m]', series: [{ label: 'κ [1/m]' }] }),
      dkappa: new SignalPlot(plotsEl, { title: 'curvature derivative κ̇(s)', xLabel: 's [m]', series: [{ label: 'κ̇ [1/m²]', color: '#dc2626' }] }),
      ddkappa: new SignalPlot(plotsEl, { title: 'κ̈(s)', xLabel: 's [m]', series: [{ label: 'κ̈ [1/m³]', color: '#059669' }] }),
    };
    showOrder();

    let carPose = null;
    const animator = new Animator(ctx.$('anim'), {
      onFrame: (t) => {
        if (!result) return;
        const s = Math.min(t * state.speed, result.length);
        carPose = sampleAt(result, 's', s, ['x', 'y', 'theta', 'kappa']);
        for (const p of Object.values(plots)) p.setCursor(s);
        view.requestDraw();
      },
    });

    // ---- solving --------------------------------------------------------------------------------
    function options() {
      const n = state.order === 3 ? 6 : 8;
      const end = (e) => ({ x: e.x, y: e.y, theta: e.theta, kappa: e.kappa, dkappa: e.dkappa, ...(state.order === 4 ? { ddkappa: e.ddkappa } : {}) });
      return { start: end(state.start), end: end(state.end), eta: state.eta.slice(0, n), samples: state.samples };
    }

    function solve() {
      const fn = state.order === 3 ? 'eta3Spline' : 'eta4Spline', o = options();
      const r = ctx.solve(fn, o, { readout });
      if (!r.ok) {
        view.requestDraw();
        ctx.planned(result);
        return;
      }
      result = r.value;
      warnEl.hidden = result.warnings.length === 0;
      warnEl.textContent = result.warnings.join(' ');
      readout.set({
        length: `${result.length.toFixed(4)} m`,
        'max |κ|': `${format(result.kappaMax)} 1/m`,
        'max |κ̇|': `${format(result.dkappaMax)} 1/m²`,
        'min |p′(u)|': format(result.minSpeed),
        chord: `${chord().toFixed(3)} m`,
      });
      refreshPlots();
      updateAnimation();
      view.requestDraw();
      ctx.planned(result, { fn, options: o });
    }

    function refreshPlots() {
      if (!result) return;
      const L = result.length;
      plots.kappa.setData(result.s, result.kappa);
      plots.kappa.setTargets([{ x: 0, y: state.start.kappa }, { x: L, y: state.end.kappa }]);
      plots.kappa.setBounds(state.show.bounds ? [-KAPPA_MAX, KAPPA_MAX] : []);
      plots.dkappa.setData(result.s, result.dkappa);
      plots.dkappa.setTargets([{ x: 0, y: state.start.dkappa }, { x: L, y: state.end.dkappa }]);
      plots.dkappa.setBounds(state.show.bounds ? [-DKAPPA_MAX, DKAPPA_MAX] : []);
      if (state.order === 4 && result.ddkappa) {
        plots.ddkappa.setData(result.s, result.ddkappa);
        plots.ddkappa.setTargets([{ x: 0, y: state.start.ddkappa }, { x: L, y: state.end.ddkappa }]);
      }
    }

    function updateAnimation() {
      if (!result) return;
      animator.setDuration(result.length / state.speed);
    }

    // ---- presets --------------------------------------------------------------------------------
    function chordEta() {
      const d = chord();
      return [d, d, 0, 0, 0, 0, 0, 0];
    }

    /** The arc-length-consistent η for a target length S (spec ch2 §3.5; core: eta::presets). */
    function arcLengthEta(S) {
      const { start: a, end: b } = state;
      return [S, S, 0, 0, -(S ** 3) * a.kappa ** 2, -(S ** 3) * b.kappa ** 2,
        -3 * S ** 4 * a.kappa * a.dkappa, -3 * S ** 4 * b.kappa * b.dkappa];
    }

    function setEta(eta) {
      state.eta = eta.slice();
      syncEtaSliders();
      solve();
    }

    function syncEtaSliders() {
      etaSliders.forEach((s, i) => s.set(state.eta[i]));
    }

    function setEnds(start, end) {
      Object.assign(state.start, start);
      Object.assign(state.end, end);
      handles.start.set(state.start, { silent: true });
      handles.end.set(state.end, { silent: true });
      for (const which of ['start', 'end']) {
        for (const k of ['kappa', 'dkappa', 'ddkappa']) endSliders[which][k].set(state[which][k]);
      }
      lastChord = chord();
    }

    function preset({ start, end, etaRule }) {
      const z = { kappa: 0, dkappa: 0, ddkappa: 0 };
      setEnds({ x: start[0], y: start[1], theta: start[2], ...z }, { x: end[0], y: end[1], theta: end[2], ...z });
      fitView();
      setEta(etaRule === 'chord' ? chordEta() : arcLengthEta(chord()));
    }

    function circleArc() {
      // A quarter circle of radius 5 m, κ = 1/R at both ends, η arc-length-consistent with S = Rφ.
      const R = 5, phi = Math.PI / 2, k = 1 / R;
      setEnds({ x: R, y: 0, theta: Math.PI / 2, kappa: k, dkappa: 0, ddkappa: 0 },
        { x: R * Math.cos(phi), y: R * Math.sin(phi), theta: Math.PI / 2 + phi, kappa: k, dkappa: 0, ddkappa: 0 });
      fitView();
      setEta(arcLengthEta(R * phi));
    }

    function fitView() {
      const xs = [state.start.x, state.end.x], ys = [state.start.y, state.end.y];
      const pad = 0.35 * chord() + 2;
      view.fit([Math.min(...xs) - pad, Math.min(...ys) - pad, Math.max(...xs) + pad, Math.max(...ys) + pad], 0.05);
    }

    // ---- drawing --------------------------------------------------------------------------------
    function drawScene(ctx, v) {
      if (!result) return;
      if (state.show.control) {
        draw.polyline(ctx, v, result.control.x, result.control.y, { color: '#9ca3af', width: 1, dash: [4, 4] });
        draw.dots(ctx, v, result.control.x, result.control.y, { color: '#9ca3af', r: 3 });
      }
      draw.polyline(ctx, v, result.x, result.y, { color: '#111827', width: 2.5 });
      if (state.show.marks) {
        const mx = [], my = [];
        for (let k = 1; k < 10; k++) {
          const p = sampleAt(result, 'u', k / 10, ['x', 'y']);
          mx.push(p.x); my.push(p.y);
        }
        draw.dots(ctx, v, mx, my, { color: '#7c3aed', r: 3.5 });
      }
      for (const [e, color] of [[state.start, '#2563eb'], [state.end, '#dc2626']]) {
        draw.arrow(ctx, v, e.x, e.y, -Math.sin(e.theta) * Math.sign(e.kappa || 0), Math.cos(e.theta) * Math.sign(e.kappa || 0), { color: color + '88', len: 24 + 60 * Math.min(1, Math.abs(e.kappa)) });
      }
      if (state.show.car && carPose) {
        draw.car(ctx, v, carPose, { ...CAR, steer: Math.atan(CAR.wheelbase * carPose.kappa) });
      }
    }

    // ---- start ----------------------------------------------------------------------------------
    await ready;
    lastChord = chord();
    fitView();
    solve();
    animator.seek(0);

    // Hooks for the end-to-end tests and for the curious (window.kinolab in the console).
    return {
      get carPose() { return carPose; },
      animator,
      view,
      handles,
      plots,
      ...handleHooks(view, handles), // handleClient(which, part), toWorld(x, y)
      bracket,
    };

  },
});
