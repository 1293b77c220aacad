// Minimum-time velocity planning lab: boundary values and bounds as sliders and as handles on
// the plots; the exact optimum is recomputed on every change, the thesis' LP (teaching mode) a
// moment after the last change; the jerk-only MTVP's candidate table shows the thesis' first
// hit against the global minimum (erratum E5), and the LP log shows every LP the search solved.
import uPlot from '../../vendor/uplot/dist/uPlot.esm.js';
import { ready, call } from '../../lib/kinolab.js';
import { slider, buttons, format } from '../../lib/controls.js';
import { defineDemo } from '../../lib/shell.js';
import { SignalPlot } from '../../lib/plot.js';
import { PlotHandles } from '../../lib/plot-handles.js';

const SAMPLES = 600;
const LP_DELAY = 250; // ms after the last change

export default defineDemo({
  id: 'velocity',
  url: import.meta.url,
  title: 'Minimum-time velocity planning',
  subtitle: 'jerk-bounded, arbitrary boundary values, optional velocity / acceleration bounds (Lini 2012, ch. 1, corrected)',
  css: ['velocity.css'],
  html: `  <div class="banner" id="error" hidden></div>
  <main class="demo">
    <section class="stage">
      <div class="compare" id="compare"></div>
      <div class="vplots" id="plots"></div>
      <div class="warnings" id="warnings" hidden></div>
      <p class="hint">Drag the discs on the plots to change the boundary values (v0, vf on the velocity plot, a0, af on
        the acceleration plot, the distance on the s plot) and the bars to move the bounds (jMax, aMax, vMax, vMin).
        Dashed vertical lines: switch times (t1, t2 of the jerk-only MTVP) and tf. Solid: exact optimum; dashed: LP.</p>
    </section>
    <aside class="panel" id="panel"></aside>
  </main>
  <section class="tables">
    <div class="tablebox">
      <h2>Jerk-only MTVP: every extremal examined <span class="sub" id="cand-sub"></span></h2>
      <div class="toggles inline" id="hit-toggle">
        <label><input type="radio" name="hit" value="min" checked> global minimum (corrected, E5)</label>
        <label><input type="radio" name="hit" value="first"> thesis order: first hit</label>
      </div>
      <div class="scroll"><table id="candidates" class="grid"></table></div>
      <div id="qplot"></div>
    </div>
    <div class="tablebox">
      <h2>LP teaching mode: every LP solved <span class="sub" id="lp-sub"></span></h2>
      <dl class="readout" id="prop2"></dl>
      <div class="scroll"><table id="lplog" class="grid"></table></div>
    </div>
  </section>
  `,
  keys: ['tf', 'family'],
  samples: (r) => ({ t: r.t, s: r.s, v: r.v, a: r.a, j: r.j }),
  state: () => ({
    distance: 3.25, v0: 0, a0: 0, vf: 2.25, af: 1.5, jMax: 0.5,
    useA: false, aMax: 1, useV: false, vMax: 2.5, vMinMode: 'sym', vMin: 0,
    hit: 'min', pick: null,
    lp: { auto: true, mode: 'steps', steps: 100, ts: 0.05 },
  }),
  async setup(ctx) {
    let exact = null, exactMs = 0, lpRes = null, lpErr = null, lpMs = 0, lpTimer = null, lpSeq = 0;

    const { state, banner, panel } = ctx;
    const warnEl = ctx.$('warnings');
    const compareEl = ctx.$('compare');
    ctx.api.lpDone = 0;

    // ---- request --------------------------------------------------------------------------------
    function vMinValue() {
      return state.vMinMode === 'sym' ? -state.vMax : state.vMinMode === 'zero' ? 0 : state.vMin;
    }

    function options() {
      const o = { distance: state.distance, v0: state.v0, a0: state.a0, vf: state.vf, af: state.af, jMax: state.jMax, samples: SAMPLES };
      if (state.useA || state.useV) o.aMax = state.aMax;
      if (state.useV) { o.vMax = state.vMax; o.vMin = vMinValue(); }
      return o;
    }

    function lpOptions() {
      const o = { ...options(), method: 'lp' };
      if (state.lp.mode === 'ts') o.ts = state.lp.ts; else o.steps = state.lp.steps;
      return o;
    }

    // ---- controls -------------------------------------------------------------------------------
    const h = ctx.section;
    const sliders = {};
    const change = (key) => (v) => { state[key] = v; onChange(); };

    h('Presets');
    const PRESETS = {
      'Ex 1': { distance: 3.25, v0: 0, a0: 0, vf: 2.25, af: 1.5, jMax: 0.5 },
      'Ex 2 (8.42)': { distance: 8.42, v0: 1, a0: 0.5, vf: 2.75, af: 0, jMax: 0.25 },
      'Ex 2 (101/12)': { distance: 101 / 12, v0: 1, a0: 0.5, vf: 2.75, af: 0, jMax: 0.25 },
      'E5 counter-example': { distance: 0.1, v0: 3, a0: -1.5, vf: -2.5, af: -1, jMax: 0.25 },
      'PJDS': { distance: 1 / 6, v0: 0, a0: 0, vf: 0.5, af: 1, jMax: 1 },
      'NJDS': { distance: 1 / 3, v0: 0, a0: 1, vf: 0.5, af: 0, jMax: 1 },
      'near-degenerate': { distance: 1 / 6 + 1e-6, v0: 0, a0: 0, vf: 0.5, af: 1, jMax: 1 },
      'bounded Ex 1': { distance: 2, v0: 0, a0: 0, vf: 0, af: 0, jMax: 0.5, aMax: 0.5, vMax: 0.65, vMinMode: 'sym' },
      'bounded Ex 2': { distance: 2, v0: 0, a0: 0, vf: 1, af: 0.25, jMax: 0.5, aMax: 0.6, vMax: 1.5, vMinMode: 'sym' },
      'bounded Ex 3': { distance: 13 / 6, v0: 1, a0: -0.5, vf: 0.5, af: 0.5, jMax: 0.5, aMax: 0.5, vMax: 1, vMinMode: 'sym' },
      'AGV (ch. 3)': { distance: 19.117523, v0: 1, a0: -1, vf: 3, af: 0, jMax: 0.5, aMax: 1, vMax: 3, vMinMode: 'zero' },
      'window < Ts (§3.6)': { distance: 2.87, v0: 1, a0: 0, vf: 2, af: 1, jMax: 0.5, aMax: 1.2, vMax: 2.5, vMinMode: 'zero' },
    };
    buttons(panel, Object.fromEntries(Object.entries(PRESETS).map(([name, p]) => [name, () => applyPreset(p)])));

    h('Boundary values');
    sliders.distance = slider(panel, { label: 's<sub>f</sub>', min: 0.01, max: 100, log: true, value: state.distance, unit: 'm', title: 'distance', onInput: change('distance') });
    sliders.v0 = slider(panel, { label: 'v<sub>0</sub>', min: -5, max: 5, step: 0.01, value: state.v0, unit: 'm/s', onInput: change('v0') });
    sliders.a0 = slider(panel, { label: 'a<sub>0</sub>', min: -3, max: 3, step: 0.01, value: state.a0, unit: 'm/s²', onInput: change('a0') });
    sliders.vf = slider(panel, { label: 'v<sub>f</sub>', min: -5, max: 5, step: 0.01, value: state.vf, unit: 'm/s', onInput: change('vf') });
    sliders.af = slider(panel, { label: 'a<sub>f</sub>', min: -3, max: 3, step: 0.01, value: state.af, unit: 'm/s²', onInput: change('af') });

    h('Bounds');
    sliders.jMax = slider(panel, { label: 'j<sub>Max</sub>', min: 0.01, max: 10, log: true, value: state.jMax, unit: 'm/s³', onInput: change('jMax') });
    const boundToggles = document.createElement('div');
    boundToggles.className = 'toggles';
    boundToggles.innerHTML = `<label><input type="checkbox" id="use-a"> acceleration bound |a| ≤ aMax</label>
  <label><input type="checkbox" id="use-v"> velocity bound vMin ≤ v ≤ vMax</label>`;
    panel.append(boundToggles);
    const useA = boundToggles.querySelector('#use-a'), useV = boundToggles.querySelector('#use-v');
    useA.addEventListener('change', () => { state.useA = useA.checked; if (!useA.checked) { state.useV = false; useV.checked = false; } onChange(); });
    useV.addEventListener('change', () => { state.useV = useV.checked; if (useV.checked) { state.useA = true; useA.checked = true; } onChange(); });
    sliders.aMax = slider(panel, { label: 'a<sub>Max</sub>', min: 0.01, max: 10, log: true, value: state.aMax, unit: 'm/s²', onInput: change('aMax') });
    sliders.vMax = slider(panel, { label: 'v<sub>Max</sub>', min: 0.01, max: 20, log: true, value: state.vMax, unit: 'm/s', onInput: change('vMax') });
    const vminRow = document.createElement('div');
    vminRow.className = 'toggles';
    vminRow.innerHTML = `<label><input type="radio" name="vmin" value="sym" checked> vMin = −vMax (ch. 1)</label>
  <label><input type="radio" name="vmin" value="zero"> vMin = 0, no reversing (ch. 3)</label>
  <label><input type="radio" name="vmin" value="custom"> custom vMin</label>`;
    panel.append(vminRow);
    vminRow.addEventListener('change', (e) => { state.vMinMode = e.target.value; syncControls(); onChange(); });
    sliders.vMin = slider(panel, { label: 'v<sub>Min</sub>', min: -20, max: 20, step: 0.01, value: state.vMin, unit: 'm/s', onInput: (v) => {
      state.vMin = v; state.vMinMode = 'custom';
      for (const r of vminRow.querySelectorAll('input')) r.checked = r.value === 'custom';
      onChange();
    } });

    h('LP teaching mode');
    const lpRow = document.createElement('div');
    lpRow.className = 'toggles';
    lpRow.innerHTML = `<label><input type="radio" name="lpmode" value="steps" ${state.lp.mode === 'steps' ? 'checked' : ''}> fixed N, bisect tf (recommended)</label>
  <label><input type="radio" name="lpmode" value="ts" ${state.lp.mode === 'ts' ? 'checked' : ''}> fixed Ts, search k (thesis)</label>
  <label><input type="checkbox" id="lp-auto" ${state.lp.auto ? 'checked' : ''}> run the LP after every change</label>`;
    panel.append(lpRow);
    lpRow.addEventListener('change', (e) => {
      if (e.target.name === 'lpmode') state.lp.mode = e.target.value;
      if (e.target.id === 'lp-auto') state.lp.auto = e.target.checked;
      lpSeq++; cancelLp(); lpRes = null; lpErr = null;
      refreshPlots(); renderLp(); renderCompare();
      scheduleLp();
    });
    const lpChanged = () => { lpSeq++; cancelLp(); lpRes = null; lpErr = null; refreshPlots(); renderLp(); renderCompare(); scheduleLp(); };
    sliders.steps = slider(panel, { label: 'N', min: 10, max: 400, step: 1, value: state.lp.steps, title: 'number of steps (fixed-N mode)', onInput: (v) => { state.lp.steps = v; lpChanged(); } });
    sliders.ts = slider(panel, { label: 'T<sub>s</sub>', min: 0.002, max: 0.5, log: true, value: state.lp.ts, unit: 's', title: 'sampling time (fixed-Ts mode)', onInput: (v) => { state.lp.ts = v; lpChanged(); } });
    const lpNote = document.createElement('p');
    lpNote.className = 'hint';
    lpNote.textContent = 'The LP search runs in a Web Worker (≈ 30 LPs; about a second at N = 200); a change cancels it.';
    panel.append(lpNote);
    buttons(panel, { 'run LP now': () => runLp(), 'cancel LP': () => { lpSeq++; cancelLp(); renderCompare(); } });

    function syncControls() {
      for (const k of ['distance', 'v0', 'a0', 'vf', 'af', 'jMax', 'aMax', 'vMax']) sliders[k].set(state[k]);
      sliders.vMin.set(vMinValue());
      useA.checked = state.useA || state.useV;
      useV.checked = state.useV;
      for (const r of vminRow.querySelectorAll('input')) r.checked = r.value === state.vMinMode;
      syncOpacity();
    }

    function syncOpacity() {
      sliders.aMax.el.style.opacity = useA.checked ? '' : '0.45';
      for (const k of ['vMax', 'vMin']) sliders[k].el.style.opacity = state.useV ? '' : '0.45';
    }

    function applyPreset(p) {
      Object.assign(state, { useA: p.aMax !== undefined, useV: p.vMax !== undefined }, p);
      state.pick = null;
      syncControls();
      onChange();
    }

    // ---- plots ----------------------------------------------------------------------------------
    const plotsEl = ctx.$('plots');
    const SERIES = (name, unit) => [
      { label: `${name} exact [${unit}]`, color: '#2563eb', width: 2 },
      { label: 'LP', color: '#d97706', dash: [6, 4], spanGaps: true },
      { label: 'MTVP candidate', color: '#7c3aed', dash: [2, 3], spanGaps: true },
    ];
    const plots = {
      j: new SignalPlot(plotsEl, { title: 'jerk j(t)', xLabel: 't [s]', series: SERIES('j', 'm/s³'), height: 185 }),
      a: new SignalPlot(plotsEl, { title: 'acceleration a(t)', xLabel: 't [s]', series: SERIES('a', 'm/s²'), height: 195 }),
      v: new SignalPlot(plotsEl, { title: 'velocity v(t)', xLabel: 't [s]', series: SERIES('v', 'm/s'), height: 215 }),
      s: new SignalPlot(plotsEl, { title: 'distance s(t)', xLabel: 't [s]', series: SERIES('s', 'm'), height: 185 }),
    };

    // The two quartics of spec §2.3 (their positive roots are the PJS / NJS candidates), on an
    // asinh scale so that their sign changes stay visible over many orders of magnitude.
    const qplot = new SignalPlot(ctx.$('qplot'), {
      title: 'quartics 96·Q₊(tf), 96·Q₋(tf) (asinh scale): the PJS / NJS candidates are their positive roots',
      xLabel: 'tf [s]', series: [{ label: 'Q₊ (jerk +jMax first)', color: '#2563eb' }, { label: 'Q₋ (jerk −jMax first)', color: '#dc2626' }], height: 210,
    });

    function renderQuartics() {
      const jo = exact.jerkOnly, q = jo.quartic;
      const roots = jo.candidates.filter((c) => c.case === 'PJS' || c.case === 'NJS');
      const tmax = 1.25 * Math.max(exact.tf, ...jo.candidates.map((c) => c.tf).filter(Number.isFinite));
      const horner = (c, x) => c.reduce((acc, _, i) => acc * x + c[c.length - 1 - i], 0);
      const scale = 1e-3 * Math.max(...Array.from(q.plus, Math.abs), 1e-300);
      const n = 400, x = [], yp = [], ym = [];
      for (let i = 0; i <= n; i++) {
        const t = (tmax * i) / n, tau = t / q.timeScale;
        x.push(t);
        yp.push(Math.asinh(horner(q.plus, tau) / scale));
        ym.push(Math.asinh(horner(q.minus, tau) / scale));
      }
      qplot.setData(x, yp, ym);
      qplot.setBounds([0]);
      qplot.setMarks(roots.map((c) => ({ x: c.tf, label: `#${jo.candidates.indexOf(c) + 1}${c.valid ? '' : ' ✗'}`,
        color: c.case === 'PJS' ? '#1d4ed8' : '#b91c1c' })));
    }

    const tfOf = () => exact?.tf ?? 1;
    const dragTo = (key, transform = (y) => y) => (y) => { state[key] = transform(y); if (sliders[key]) sliders[key].set(state[key]); onChange({ dragging: true }); };
    const positive = (y) => Math.max(Math.abs(y), 1e-3);
    const handles = {
      v: new PlotHandles(plots.v, [
        { id: 'v0', x: () => 0, y: () => state.v0, color: '#2563eb', label: 'v0', onDrag: dragTo('v0'), onEnd: () => onChange() },
        { id: 'vf', x: tfOf, y: () => state.vf, color: '#dc2626', label: 'vf', onDrag: dragTo('vf'), onEnd: () => onChange() },
        { id: 'vMax', kind: 'hline', y: () => state.vMax, color: '#6b7280', label: 'vMax', enabled: () => state.useV, onDrag: dragTo('vMax', positive), onEnd: () => onChange() },
        { id: 'vMin', kind: 'hline', y: () => vMinValue(), color: '#6b7280', label: 'vMin', enabled: () => state.useV,
          onDrag: (y) => { state.vMin = Math.min(y, state.vMax - 1e-3); state.vMinMode = 'custom'; syncControls(); onChange({ dragging: true }); }, onEnd: () => onChange() },
      ]),
      a: new PlotHandles(plots.a, [
        { id: 'a0', x: () => 0, y: () => state.a0, color: '#2563eb', label: 'a0', onDrag: dragTo('a0'), onEnd: () => onChange() },
        { id: 'af', x: tfOf, y: () => state.af, color: '#dc2626', label: 'af', onDrag: dragTo('af'), onEnd: () => onChange() },
        { id: 'aMax', kind: 'hline', y: () => state.aMax, color: '#6b7280', label: 'aMax', enabled: () => state.useA || state.useV, onDrag: dragTo('aMax', positive), onEnd: () => onChange() },
        { id: '-aMax', kind: 'hline', y: () => -state.aMax, color: '#6b7280', label: '−aMax', enabled: () => state.useA || state.useV, onDrag: dragTo('aMax', positive), onEnd: () => onChange() },
      ]),
      j: new PlotHandles(plots.j, [
        { id: 'jMax', kind: 'hline', y: () => state.jMax, color: '#6b7280', label: 'jMax', onDrag: dragTo('jMax', positive), onEnd: () => onChange() },
        { id: '-jMax', kind: 'hline', y: () => -state.jMax, color: '#6b7280', label: '−jMax', onDrag: dragTo('jMax', positive), onEnd: () => onChange() },
      ]),
      s: new PlotHandles(plots.s, [
        { id: 'distance', x: tfOf, y: () => state.distance, color: '#dc2626', label: 'sf', onDrag: dragTo('distance', positive), onEnd: () => onChange() },
      ]),
    };

    /** Samples of a piecewise-constant-jerk profile (for a candidate that is not the optimum). */
    function sampleSegments(segs, v0, a0, n = 300) {
      const tf = segs.reduce((t, g) => t + g.duration, 0);
      const out = { t: [], s: [], v: [], a: [], j: [] };
      let t0 = 0, k = { s: 0, v: v0, a: a0 };
      const push = (t, st, j) => { out.t.push(t); out.s.push(st.s); out.v.push(st.v); out.a.push(st.a); out.j.push(j); };
      const step = (st, d, u) => ({ s: st.s + st.v * d + st.a * d * d / 2 + u * d * d * d / 6, v: st.v + st.a * d + u * d * d / 2, a: st.a + u * d });
      for (const g of segs) {
        const m = Math.max(2, Math.ceil((n * g.duration) / tf));
        for (let i = 0; i <= m; i++) push(t0 + (g.duration * i) / m, step(k, (g.duration * i) / m, g.jerk), g.jerk);
        k = step(k, g.duration, g.jerk);
        t0 += g.duration;
      }
      return out;
    }

    /** Nudge repeated times (the two sides of a jerk step) apart so that uPlot.join keeps both. */
    function distinct(t) {
      const out = Float64Array.from(t);
      const eps = 1e-9 * (out[out.length - 1] || 1);
      for (let i = out.length - 2; i >= 0; i--) if (out[i] >= out[i + 1]) out[i] = out[i + 1] - eps;
      return Array.from(out);
    }

    function candidateShown() {
      if (!exact) return null;
      const jo = exact.jerkOnly;
      const i = state.pick ?? (state.hit === 'first' ? jo.firstHit : jo.best);
      const c = jo.candidates[i];
      if (!c || !c.segments.length) return null;
      // Hide it when it is the plotted optimum itself.
      if (Math.abs(c.tf - exact.tf) <= 1e-9 * exact.tf && exact.family === c.case) return null;
      return { index: i, c, smp: sampleSegments(c.segments, state.v0, state.a0) };
    }

    function refreshPlots() {
      if (!exact) return;
      const tables = [[distinct(exact.t), exact.j, exact.a, exact.v, exact.s]];
      const lp = lpRes && !lpErr ? lpRes : null;
      const cand = candidateShown();
      const empty = [[0], [undefined], [undefined], [undefined], [undefined]];
      tables.push(lp ? [distinct(lp.t), lp.j, lp.a, lp.v, lp.s] : empty);
      tables.push(cand ? [cand.smp.t, cand.smp.j, cand.smp.a, cand.smp.v, cand.smp.s] : empty);
      const pick = (col) => uPlot.join(tables.map((t) => [Array.from(t[0]), Array.from(t[col])]));
      const cols = { j: 1, a: 2, v: 3, s: 4 };
      for (const [k, col] of Object.entries(cols)) {
        const d = pick(col);
        plots[k].setData(d[0], d[1], d[2], d[3]);
      }
      plots.j.setBounds([-state.jMax, state.jMax]);
      plots.a.setBounds(state.useA || state.useV ? [-state.aMax, state.aMax] : []);
      plots.v.setBounds(state.useV ? [vMinValue(), state.vMax] : []);
      plots.s.setBounds([]);
      // Marks: the MTVP switch times t1, t2 (jerk only) or every switch (bounded), tf, tf of the LP.
      const marks = [];
      if (Number.isFinite(exact.t1)) {
        marks.push({ x: exact.t1, label: 't1' }, { x: exact.t2, label: exact.t2 < exact.tf * (1 - 1e-9) ? 't2' : '' });
      } else {
        exact.switches.forEach((t, i) => marks.push({ x: t, label: `t${i + 1}` }));
      }
      marks.push({ x: exact.tf, label: 'tf', color: '#1d4ed8' });
      if (lp) marks.push({ x: lp.tf, label: 'tf LP', color: '#b45309' });
      if (cand) marks.push({ x: cand.c.tf, label: 'tf cand.', color: '#7c3aed' });
      for (const p of Object.values(plots)) p.setMarks(marks);
    }

    // ---- solving --------------------------------------------------------------------------------
    function onChange({ dragging = false } = {}) {
      // The LP answer belongs to the previous inputs: drop it (and stop a running search) until the
      // LP has been run again.
      lpSeq++;
      cancelLp();
      lpRes = null;
      lpErr = null;
      renderLp();
      solve();
      if (!dragging) scheduleLp();
      else { clearTimeout(lpTimer); lpTimer = null; }
    }

    function solve() {
      syncOpacity();
      const o = { ...options(), teaching: true }; // the page shows the candidate table
      const r = call('planVelocity', o);
      exactMs = r.ms;
      if (!r.ok) {
        banner.show(r.error.message);
        renderCompare();
        ctx.planned(exact);
        return;
      }
      banner.clear();
      exact = r.value;
      state.pick = state.pick !== null && state.pick < exact.jerkOnly.candidates.length ? state.pick : null;
      refreshPlots();
      renderCandidates();
      renderCompare();
      renderWarnings();
      ctx.planned(exact, { fn: 'planVelocity', options: o });
    }

    function scheduleLp() {
      clearTimeout(lpTimer);
      lpTimer = null;
      if (!state.lp.auto) return;
      lpTimer = setTimeout(runLp, LP_DELAY);
    }

    // The LP runs in a Web Worker (www/lib/worker.js); a newer request cancels the running one.
    const worker = ctx.worker();
    let lpBusy = false;

    function cancelLp() {
      if (lpBusy) worker.cancel();
      lpBusy = false;
    }

    function runLp() {
      clearTimeout(lpTimer);
      lpTimer = null;
      lpSeq++;
      cancelLp();
      if (banner.el.hidden === false) {
        lpRes = null; lpErr = null; renderLp();
        ctx.api.lpDone = lpSeq;
        return;
      }
      lpBusy = true;
      const seq = lpSeq;
      worker.start('planVelocity', lpOptions()).then((m) => onLpResult(seq, m));
      renderCompare();
    }

    function onLpResult(seq, m) {
      if (m.cancelled || seq !== lpSeq) return; // an answer to inputs that have changed since
      lpBusy = false;
      lpMs = m.ms;
      if (m.ok) { lpRes = m.value; lpErr = null; } else { lpRes = null; lpErr = m.error.message; }
      refreshPlots();
      renderLp();
      renderCompare();
      renderWarnings();
      ctx.api.lpDone = seq;
    }

    // ---- output ---------------------------------------------------------------------------------
    const us = (ms) => (ms < 1 ? `${(ms * 1000).toFixed(0)} µs` : `${ms.toFixed(1)} ms`);
    const f6 = (x) => (Number.isFinite(x) ? x.toFixed(6) : '—');

    function renderCompare() {
      const cand = exact ? candidateShown() : null;
      const lpText = lpErr ? `<span class="badge bad">no horizon</span><div class="sub">${lpErr}</div>`
        : lpRes ? `<b id="lp-tf">${f6(lpRes.tf)} s</b> <span class="sub">${lpRes.lp.steps} steps of ${format(lpRes.lp.ts)} s,
        ${lpRes.lp.calls.length} LPs, ${us(lpMs)}</span>
        <div class="sub">+${((lpRes.tf / exact.tf - 1) * 100).toFixed(4)} % over the exact optimum</div>`
        : `<span class="sub">${lpBusy ? 'solving LPs…' : state.lp.auto ? 'runs after the last change…' : 'inputs changed: press “run LP now”'}</span>`;
      compareEl.innerHTML = `
    <div class="card2 exact"><div>exact optimum</div><b id="exact-tf">${exact ? f6(exact.tf) + ' s' : '—'}</b>
      <span class="sub">${exact ? exact.family : ''}, ${us(exactMs)}</span></div>
    <div class="card2 lp"><div>LP (thesis, discretised)</div>${lpText}</div>
    ${cand ? `<div class="card2 first"><div>${state.pick !== null ? 'selected candidate' : state.hit === 'first' ? 'thesis first hit' : 'jerk-only optimum (lower bound)'}</div>
          <b>${f6(cand.c.tf)} s</b> <span class="sub">${cand.c.case}${cand.c.valid ? '' : ', rejected'}</span>
          <div class="sub">${cand.c.tf > exact.tf ? `${(cand.c.tf - exact.tf).toFixed(6)} s longer than the optimum` : 'ignores aMax / vMax'}</div></div>` : ''}`;
    }

    function renderWarnings() {
      const w = [...(exact?.warnings ?? [])];
      if (lpRes) for (const m of lpRes.warnings) if (!w.includes(m)) w.push(m);
      warnEl.hidden = w.length === 0;
      warnEl.textContent = w.join(' · ');
    }

    function renderCandidates() {
      const jo = exact.jerkOnly;
      const sub = ctx.$('cand-sub');
      const bounded = state.useA || state.useV;
      sub.innerHTML = `${bounded ? 'the problem without aMax / vMax (a lower bound); ' : ''}thesis order: PJDS, NJDS, PJS roots, NJS roots
    ${jo.best !== jo.firstHit ? '<span class="badge warn">first hit ≠ minimum (E5)</span>' : ''}
    ${jo.illConditioned ? '<span class="badge warn">ill-conditioned (near single bang)</span>' : ''}`;
      const rows = jo.candidates.map((c, i) => {
        const cls = [i === jo.best ? 'best' : '', i === jo.firstHit ? 'first' : '', c.valid ? '' : 'rejected'].join(' ');
        const tag = [i === jo.best ? 'min' : '', i === jo.firstHit ? 'first hit' : ''].filter(Boolean).join(', ');
        return `<tr class="${cls}" data-i="${i}"><td>${i + 1}</td><td>${c.case}</td><td>${c.sign > 0 ? '+' : '−'}</td><td>${f6(c.tf)}</td>
      <td>${f6(c.t1)}</td><td>${f6(c.t2)}</td><td>${format(c.d)}</td><td>${Number.isFinite(c.residual) ? c.residual.toExponential(1) : '—'}</td>
      <td>${c.valid ? '✓' : '✗'} ${tag}</td><td class="note">${c.note}</td></tr>`;
      });
      ctx.$('candidates').innerHTML = `<thead><tr><th>#</th><th>case</th><th>u<sub>M</sub></th><th>t<sub>f</sub></th><th>t<sub>1</sub></th>
    <th>t<sub>2</sub></th><th>D</th><th>residual</th><th>accepted</th><th>reason</th></tr></thead><tbody>${rows.join('')}</tbody>`;
      renderQuartics();
    }

    ctx.$('candidates').addEventListener('click', (e) => {
      const tr = e.target.closest('tr[data-i]');
      if (!tr) return;
      const i = Number(tr.dataset.i);
      state.pick = state.pick === i ? null : i;
      refreshPlots();
      renderCompare();
    });
    for (const r of ctx.$('hit-toggle').querySelectorAll('input')) r.checked = r.value === state.hit;
    ctx.$('hit-toggle').addEventListener('change', (e) => {
      state.hit = e.target.value;
      state.pick = null;
      refreshPlots();
      renderCompare();
    });

    function renderLp() {
      const sub = ctx.$('lp-sub');
      const log = ctx.$('lplog');
      const p2 = ctx.$('prop2');
      if (!lpRes) {
        sub.textContent = lpErr ? '— the search found no feasible horizon' : '';
        p2.innerHTML = lpErr ? `<dt>result</dt><dd>${lpErr}</dd>` : '';
        log.innerHTML = '';
        return;
      }
      const r = lpRes.lp;
      sub.textContent = `${r.calls.length} LPs, ${us(lpMs)} in total`;
      const p = r.prop2;
      p2.innerHTML = `<dt>Prop. 2 (existence)</dt><dd>${p.holds ? '✓ holds' : '✗ ' + p.failed.join('; ')}</dd>
    ${Number.isFinite(p.sref) ? `<dt>s<sub>ref</sub></dt><dd>${f6(p.sref)} m</dd>` : ''}
    <dt>jerk-only lower bound</dt><dd>${f6(r.lowerBound)} s</dd>
    <dt>terminal error</dt><dd>${r.terminalError.toExponential(1)}</dd>
    <dt>overshoot between samples</dt><dd>${format(r.interSampleOvershoot)} m/s</dd>`;
      const rows = r.calls.map((c, i) => `<tr class="${c.feasible ? 'feasible' : ''}"><td>${i + 1}</td><td>${f6(c.tf)}</td><td>${c.steps}</td>
    <td>${format(c.ts)}</td><td>${c.status}</td><td>${c.iterations}</td><td>${Number.isFinite(c.epsilon) ? c.epsilon.toExponential(2) : '—'}</td>
    <td>${c.feasible ? 'feasible' : 'infeasible'}</td></tr>`);
      log.innerHTML = `<thead><tr><th>#</th><th>horizon t<sub>f</sub></th><th>N</th><th>T<sub>s</sub></th><th>status</th><th>iter.</th><th>ε*</th>
    <th>verdict</th></tr></thead><tbody>${rows.join('')}</tbody>`;
    }

    // ---- start ----------------------------------------------------------------------------------
    await ready;
    syncControls();
    solve();
    runLp();

    // Hooks for the end-to-end tests and for the curious (window.kinolab in the console).
    return {
      get exact() { return exact; },
      get lp() { return lpRes; },
      get lpError() { return lpErr; },
      plots,
      qplot,
      handles,
      /** Client coordinates of a plot handle: plot = 'j' | 'a' | 'v' | 's', id = 'v0', 'vMax', … */
      handleClient(plot, id) { return handles[plot].client(id); },
      runLp,
      applyPreset,
      presets: PRESETS,
    };

  },
});
