// AGV dynamic path inversion: drag the end poses and set the end states (speed, acceleration,
// steering angle and rate); the core builds the rear path Γ, the front-wheel path Γf, the
// minimum-time speed plan along Γf and the steering δ(t), and the AGV drives it in real time.
import { ready } from '../../lib/kinolab.js';
import { WorldView } from '../../lib/view.js';
import { PoseHandle, handleHooks } from '../../lib/handles.js';
import { slider, buttons, format } from '../../lib/controls.js';
import { defineDemo, layout } from '../../lib/shell.js';
import { SignalPlot } from '../../lib/plot.js';
import { Animator, sampleAt, bracket } from '../../lib/anim.js';
import * as draw from '../../lib/draw.js';

/** The thesis example (§3.2.3; spec ch1_ch3 §4.5). */
const THESIS = {
  start: { x: 0, y: 0, theta: 0, v: 1, a: -1, delta: 0, deltaRate: 0 },
  end: { x: 16, y: 8, theta: 0, v: 3, a: 0, delta: 0, deltaRate: 0 },
  wheelbase: 1.1, vMax: 3, aMax: 1, jMax: 0.5,
};
const copy = (o) => JSON.parse(JSON.stringify(o));

export default defineDemo({
  id: 'agv',
  url: import.meta.url,
  title: 'AGV: time-optimal dynamic path inversion',
  subtitle: 'steering δ(t) and speed v(t) from a G³ path and jerk, acceleration and speed bounds (Lini 2012, ch. 3)',
  html: layout({
    label: 'path view: drag the start and end poses',
    hint: `Blue: the rear-axle path Γ (an η³-spline). Orange, dashed: the forward path Γf traced by the
        steered, driven front wheel, whose length sf is the distance of the speed plan. Drag a white disc to move a
        pose, the small disc to turn it; drag the background to pan, scroll to zoom. A selected pose moves with the
        arrow keys (Shift ×10, Alt ×0.1); [ and ] turn it.`,
  }),
  keys: ['tf', 'forwardLength', 'rearLength', 'kappaMax'],
  state: () => ({
    ...copy(THESIS),
    eta: [Math.hypot(16, 8), Math.hypot(16, 8)],
    restDkappa: [0, 0], // dκ/ds at an end at rest (free there)
    etaChord: true, // η = (d, d) with d the distance between the positions (the thesis' choice)
    simulate: false,
    samples: 400,
  }),
  async setup(ctx) {
    let result = null;
    let lastCall = null;

    const { state, panel } = ctx;
    const warnEl = ctx.$('warnings');
    const view = ctx.view(new WorldView(ctx.$('canvas'), { center: [8, 4], scale: 40, onDraw: drawScene }));

    const chord = () => Math.max(Math.hypot(state.end.x - state.start.x, state.end.y - state.start.y), 1e-3);

    function onPose(which) {
      return (pose) => {
        Object.assign(state[which], pose);
        if (state.etaChord) setChordEta(false);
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
      'thesis example': () => loadPreset(THESIS),
      'start at rest, curved end': () => loadPreset({
        start: { x: 0, y: 0, theta: 0, v: 0, a: 0, delta: 0, deltaRate: 0 },
        end: { x: 10, y: 6, theta: 1.2, v: 1, a: 0, delta: 0.3, deltaRate: -0.1 },
        wheelbase: 1.1, vMax: 2, aMax: 0.8, jMax: 0.6,
      }),
      'S-bend': () => loadPreset({
        start: { x: 0, y: 0, theta: 0, v: 1.5, a: 0, delta: 0, deltaRate: 0 },
        end: { x: 14, y: 4, theta: 0, v: 1.5, a: 0, delta: 0, deltaRate: 0 },
        wheelbase: 1.5, vMax: 2.5, aMax: 1, jMax: 1,
      }),
      'η = (d, d)': () => { state.etaChord = true; etaToggle.checked = true; setChordEta(); },
    });

    h('Vehicle and bounds');
    const sliders = {
      wheelbase: slider(panel, { label: 'l', min: 0.2, max: 5, step: 0.01, value: state.wheelbase, unit: 'm', title: 'rear axle to front wheel', onInput: (v) => { state.wheelbase = v; solve(); } }),
      vMax: slider(panel, { label: 'v<sub>max</sub>', min: 0.1, max: 10, log: true, value: state.vMax, unit: 'm/s', onInput: (v) => { state.vMax = v; solve(); } }),
      aMax: slider(panel, { label: 'a<sub>max</sub>', min: 0.05, max: 10, log: true, value: state.aMax, unit: 'm/s²', onInput: (v) => { state.aMax = v; solve(); } }),
      jMax: slider(panel, { label: 'j<sub>max</sub>', min: 0.05, max: 10, log: true, value: state.jMax, unit: 'm/s³', onInput: (v) => { state.jMax = v; solve(); } }),
    };

    const endSliders = {};
    for (const [which, name] of [['start', 'A (start)'], ['end', 'B (end)']]) {
      h(`End state ${name}`);
      const on = (key) => (v) => { state[which][key] = v; solve(); };
      endSliders[which] = {
        v: slider(panel, { label: 'v', min: 0, max: 5, step: 0.01, value: state[which].v, unit: 'm/s', title: 'front-wheel speed', onInput: on('v') }),
        a: slider(panel, { label: 'a', min: -3, max: 3, step: 0.01, value: state[which].a, unit: 'm/s²', title: 'front-wheel acceleration', onInput: on('a') }),
        delta: slider(panel, { label: 'δ', min: -1.2, max: 1.2, step: 0.001, value: state[which].delta, unit: 'rad', title: 'steering angle', onInput: on('delta') }),
        deltaRate: slider(panel, { label: 'δ̇', min: -1, max: 1, step: 0.001, value: state[which].deltaRate, unit: 'rad/s', title: 'steering rate (must be 0 when v = 0)', onInput: on('deltaRate') }),
        restDkappa: slider(panel, { label: 'κ′<sub>rest</sub>', min: -0.5, max: 0.5, step: 0.001, value: state.restDkappa[which === 'start' ? 0 : 1], unit: '1/m²',
          title: 'dκ/ds of the path at this end, used only when v = 0 (then it is free: δ̇/(l v cos³δ) is 0/0)',
          onInput: (v) => { state.restDkappa[which === 'start' ? 0 : 1] = v; solve(); } }),
      };
    }

    h('Rear path shape η');
    const etaSliders = [0, 1].map((i) => slider(panel, {
      label: `η${i + 1}`, min: 0.05, max: 300, log: true, value: state.eta[i], unit: 'm',
      title: ['curve speed at A', 'curve speed at B'][i],
      onInput: (v) => { state.eta[i] = v; state.etaChord = false; etaToggle.checked = false; solve(); },
    }));
    const togglesEl = document.createElement('div');
    togglesEl.className = 'toggles';
    togglesEl.innerHTML = `<label><input type="checkbox" id="eta-chord" ${state.etaChord ? 'checked' : ''}> η = (d, d) follows the distance d while dragging</label>
  <label><input type="checkbox" id="simulate" ${state.simulate ? 'checked' : ''}> open-loop simulation of the model with v(t), δ(t)</label>`;
    panel.append(togglesEl);
    const etaToggle = togglesEl.querySelector('#eta-chord');
    etaToggle.addEventListener('change', (e) => { state.etaChord = e.target.checked; if (state.etaChord) setChordEta(); });
    togglesEl.querySelector('#simulate').addEventListener('change', (e) => { state.simulate = e.target.checked; solve(); });

    h('Result');
    const readout = ctx.readout();

    // ---- plots & animation ----------------------------------------------------------------------
    const plotsEl = ctx.$('plots');
    const plots = {
      v: new SignalPlot(plotsEl, { title: 'speed v(t)', xLabel: 't [s]', series: [{ label: 'front v [m/s]' }, { label: 'rear v cos δ [m/s]', color: '#9ca3af' }] }),
      delta: new SignalPlot(plotsEl, { title: 'steering angle δ(t)', xLabel: 't [s]', series: [{ label: 'δ [rad]', color: '#dc2626' }] }),
      deltaRate: new SignalPlot(plotsEl, { title: 'steering rate δ̇(t)', xLabel: 't [s]', series: [{ label: 'δ̇ [rad/s]', color: '#059669' }] }),
      kappa: new SignalPlot(plotsEl, { title: 'curvature κ(s) of Γ', xLabel: 's (rear) [m]', series: [{ label: 'κ [1/m]', color: '#7c3aed' }] }),
    };

    let now = null; // the AGV at the animation time
    const animator = new Animator(ctx.$('anim'), {
      onFrame: (t) => {
        if (!result) return;
        now = sampleAt(result, 't', t, ['x', 'y', 'theta', 'delta', 'v', 'u']);
        plots.v.setCursor(t); plots.delta.setCursor(t); plots.deltaRate.setCursor(t);
        plots.kappa.setCursor(sampleAt(result.rear, 'u', now.u, ['s']).s);
        view.requestDraw();
      },
    });

    // ---- solving --------------------------------------------------------------------------------
    function options() {
      const end = (e) => ({ x: e.x, y: e.y, theta: e.theta, v: e.v, a: e.a, delta: e.delta, deltaRate: e.deltaRate });
      return {
        start: end(state.start), end: end(state.end), wheelbase: state.wheelbase,
        vMax: state.vMax, aMax: state.aMax, jMax: state.jMax, eta: state.eta.slice(), restDkappa: state.restDkappa.slice(),
        samples: state.samples, simulate: state.simulate,
      };
    }

    function solve() {
      const o = options();
      const r = ctx.solve('agvInversion', o, { readout });
      lastCall = r;
      if (!r.ok) {
        view.requestDraw();
        ctx.planned(result);
        return;
      }
      result = r.value;
      warnEl.hidden = result.warnings.length === 0;
      warnEl.textContent = result.warnings.join(' ');
      const ol = result.openLoop;
      readout.set({
        't<sub>f</sub> (minimum time)': `${result.tf.toFixed(6)} s`,
        's<sub>f</sub> (length of Γf)': `${result.forwardLength.toFixed(4)} m`,
        'length of Γ': `${result.rearLength.toFixed(4)} m`,
        'δ range': `${result.deltaMin.delta.toFixed(4)} … ${result.deltaMax.delta.toFixed(4)} rad`,
        'max |κ|': `${format(result.kappaMax)} 1/m`,
        stops: result.stops.length ? Array.from(result.stops, (t) => `t = ${t.toFixed(3)} s`).join(', ') : 'none',
        'open-loop error': ol ? `end ${format(ol.finalPositionError)} m, max ${format(ol.maxDeviation)} m` : 'off',
      });
      refreshPlots();
      animator.setDuration(result.tf);
      view.requestDraw();
      ctx.planned(result, { fn: 'agvInversion', options: o });
    }

    function refreshPlots() {
      const r = result;
      plots.v.setData(r.t, r.v, r.vRear);
      plots.v.setBounds([0, state.vMax]);
      plots.v.setTargets([{ x: 0, y: state.start.v }, { x: r.tf, y: state.end.v }]);
      plots.delta.setData(r.t, r.delta);
      plots.delta.setTargets([{ x: 0, y: state.start.delta }, { x: r.tf, y: state.end.delta }]);
      plots.deltaRate.setData(r.t, r.deltaRate);
      plots.deltaRate.setTargets([{ x: 0, y: state.start.deltaRate }, { x: r.tf, y: state.end.deltaRate }]);
      plots.kappa.setData(r.rear.s, r.rear.kappa);
      plots.kappa.setTargets([
        { x: 0, y: Math.tan(state.start.delta) / state.wheelbase },
        { x: r.rearLength, y: Math.tan(state.end.delta) / state.wheelbase },
      ]);
    }

    // ---- presets --------------------------------------------------------------------------------
    function setChordEta(resolve = true) {
      const d = chord();
      state.eta = [d, d];
      etaSliders.forEach((s, i) => s.set(state.eta[i]));
      if (resolve) solve();
    }

    function loadPreset(p) {
      const q = copy(p);
      Object.assign(state.start, q.start);
      Object.assign(state.end, q.end);
      for (const k of ['wheelbase', 'vMax', 'aMax', 'jMax']) { state[k] = q[k]; sliders[k].set(q[k]); }
      handles.start.set(state.start, { silent: true });
      handles.end.set(state.end, { silent: true });
      for (const which of ['start', 'end']) {
        for (const k of ['v', 'a', 'delta', 'deltaRate']) endSliders[which][k].set(state[which][k]);
        endSliders[which].restDkappa.set(0);
      }
      state.restDkappa = [0, 0];
      state.etaChord = true;
      etaToggle.checked = true;
      setChordEta(false);
      fitView();
      solve();
      animator.seek(0);
    }

    function fitView() {
      const xs = [state.start.x, state.end.x], ys = [state.start.y, state.end.y];
      const pad = 0.12 * chord() + 1.5;
      view.fit([Math.min(...xs) - pad, Math.min(...ys) - pad, Math.max(...xs) + pad, Math.max(...ys) + pad], 0.05);
    }

    // ---- drawing --------------------------------------------------------------------------------
    function drawScene(ctx, v) {
      if (!result) return;
      draw.polyline(ctx, v, result.forward.x, result.forward.y, { color: '#f59e0b', width: 2, dash: [7, 4] });
      draw.polyline(ctx, v, result.rear.x, result.rear.y, { color: '#2563eb', width: 2.5 });
      if (result.openLoop) {
        draw.polyline(ctx, v, result.openLoop.x, result.openLoop.y, { color: '#059669', width: 1.2, dash: [2, 3] });
      }
      // Where the AGV stops (v = 0).
      if (result.stops.length) {
        const xs = [], ys = [];
        for (const t of result.stops) { const p = sampleAt(result, 't', t, ['x', 'y']); xs.push(p.x); ys.push(p.y); }
        draw.dots(ctx, v, xs, ys, { color: '#b91c1c', r: 4 });
      }
      if (now) {
        draw.tricycle(ctx, v, now, { wheelbase: state.wheelbase, width: Math.min(1.2, 0.8 * state.wheelbase + 0.2), steer: now.delta });
        // The front wheel rides on Γf.
        const fx = now.x + state.wheelbase * Math.cos(now.theta), fy = now.y + state.wheelbase * Math.sin(now.theta);
        draw.dots(ctx, v, [fx], [fy], { color: '#f59e0b', r: 3.5 });
      }
    }

    // ---- start ----------------------------------------------------------------------------------
    await ready;
    fitView();
    solve();
    animator.seek(0);

    // Hooks for the end-to-end tests and for the curious (window.kinolab in the console).
    return {
      get lastCall() { return lastCall; },
      view,
      handles,
      plots,
      animator,
      ...handleHooks(view, handles), // handleClient(which, part), toWorld(x, y)
      /** The data currently shown in a plot: [x[], y1[], …]. */
      plotData(name) { return plots[name].data; },
      bracket,
    };

  },
});
