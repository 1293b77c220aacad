// Race-line lab (spec seed001 §7): the thesis' tracks or your own closed centre line, three
// methods compared (centre line + forward–backward profile, minimum-curvature line + FB, and
// the full minimum-time OCP by SCP, solved in a Web Worker through the shared protocol of
// www/lib/worker.js, with every SCP iteration shown as it happens and a cancel button), the car
// driving the optimal line in real time with ghosts of the other two, and v / g-g / δ / n plots.
// The shell's result (exports, permalink check, copy as code) is the last line planned: the
// minimum-curvature line while the OCP is being solved, then the OCP's.
import { ready, call } from '../../lib/kinolab.js';
import { WorldView } from '../../lib/view.js';
import { slider, buttons, format } from '../../lib/controls.js';
import { defineDemo } from '../../lib/shell.js';
import { SignalPlot } from '../../lib/plot.js';
import { Animator, sampleAt } from '../../lib/anim.js';
import { clientPoint, localPoint, trackSize, beginFrame } from '../../lib/canvas.js';

const TAU = 2 * Math.PI;
/** Control points shown for the analytic presets (dragging one turns the track into a spline). */
const PRESET_POINTS = {
  ellipse: () => Array.from({ length: 16 }, (_, k) => { const t = (k * TAU) / 16; return [45 * Math.cos(t), 95 * Math.sin(t)]; }),
  flower: () => Array.from({ length: 32 }, (_, k) => { const t = (k * TAU) / 32; const r = 200 - 40 * Math.cos(4 * t); return [r * Math.cos(t), r * Math.sin(t)]; }),
};
const METHODS = { centerline: 'centre line + FB', minCurvature: 'min. curvature + FB', ocp: 'optimal (OCP)' };
const COLORS = { centerline: '#9ca3af', minCurvature: '#2563eb', ocp: '#db2777' };

export default defineDemo({
  id: 'raceline',
  url: import.meta.url,
  title: 'Minimum-lap-time race line',
  subtitle: 'bicycle with linear or Magic Formula tyres, spatial OCP by sequential convex programming (seed 001)',
  css: ['raceline.css'],
  html: `<div class="banner" id="error" hidden></div>
  <main class="demo">
    <section class="stage">
      <canvas id="canvas" aria-label="track: drag the centre-line points to make your own track"></canvas>
      <div class="legend"><span><i style="background:#9ca3af"></i>centre line</span><span><i style="background:#2563eb"></i>minimum curvature</span><span><i style="background:linear-gradient(90deg,#3b0f70,#de4968,#fcfdbf)"></i>optimal (OCP), coloured by speed</span></div>
      <div class="solvebar"><progress id="progress" max="60" value="0" aria-label="SCP iterations"></progress><span class="status" id="solveStatus" aria-live="polite">idle</span>
        <button type="button" id="solveBtn">Solve OCP</button><button type="button" id="cancelBtn" disabled>Cancel</button></div>
      <div id="anim"></div>
      <p class="hint">The discs are centre-line points: drag one to make your own track (the centre line becomes a
        closed spline through the points). The minimum-curvature line follows live; the optimal line is re-solved
        in a worker when you let go. Drag the background to pan, scroll to zoom.</p>
    </section>
    <aside class="panel" id="panel"></aside>
  </main>
  <section class="plots" id="plots"></section>`,
  keys: ['time', 'trackLength', 'lapTimes.0'],
  samples: (r) => ({ s: r.s, t: r.t, x: r.x, y: r.y, psi: r.psi, n: r.n, v: r.v, ax: r.ax, ay: r.ay, delta: r.delta }),
  state: () => ({
    preset: 'ellipse',
    /** Control points of the custom centre line, or null for the analytic preset. */
    custom: null,
    laps: 1,
    model: 'bicycle',
    tyres: 'linear',
    width: 10,
    aMax: 10,
    ds: 2,
  }),
  async setup(shell) {
    const { state, banner, panel } = shell;
    const results = { centerline: null, minCurvature: null, ocp: null };
    const progressLog = [];
    let busy = false;
    let solveCount = 0;
    let ocpError = null;

    const view = shell.view(new WorldView(shell.$('canvas'), { center: [0, 0], scale: 2.5, onDraw: drawScene }));
    const progressEl = shell.$('progress');
    const statusEl = shell.$('solveStatus');
    const solveBtn = shell.$('solveBtn');
    const cancelBtn = shell.$('cancelBtn');

    const points = () => state.custom ?? PRESET_POINTS[state.preset]();

    // ---- options ---------------------------------------------------------------------------------
    function trackOptions() {
      if (state.custom) return { kind: 'centerline', x: state.custom.map((p) => p[0]), y: state.custom.map((p) => p[1]), width: state.width };
      return { kind: state.preset, width: state.width };
    }
    function options(method) {
      return {
        track: trackOptions(), laps: state.laps, model: state.model,
        ...(state.model === 'bicycle' ? { tyres: state.tyres } : {}),
        ds: state.ds, aMax: state.aMax, method,
      };
    }
    const budget = () => (state.model === 'bicycle' && state.tyres === 'magic-formula' ? 160 : 60);

    // ---- the fast methods (main thread, follow a drag live) -------------------------------------
    function quick() {
      const oc = options('centerline'), om = options('min-curvature');
      const c = call('raceLine', oc);
      const m = c.ok ? call('raceLine', om) : c;
      if (!c.ok || !m.ok) {
        banner.show((c.ok ? m : c).error.message);
        results.centerline = results.minCurvature = null;
      } else {
        banner.clear();
        results.centerline = c.value;
        results.minCurvature = m.value;
        readout.set({ 'FB lines': `${(c.ms + m.ms).toFixed(1)} ms` });
      }
      results.ocp = null; // stale
      update();
      shell.planned(results.minCurvature, { fn: 'raceLine', options: om });
    }

    // ---- the OCP in a worker (www/lib/worker.js: progress per SCP iteration, cancel) --------------
    const worker = shell.worker();
    let jobId = 0;
    function solveOcp() {
      cancel(false);
      clearTimeout(debounce);
      debounce = null;
      if (!results.centerline) return;
      const id = ++jobId;
      const o = options('ocp');
      busy = true;
      ocpError = null;
      progressLog.length = 0;
      progressEl.max = budget();
      progressEl.value = 0;
      statusEl.textContent = 'starting…';
      solveBtn.disabled = true;
      cancelBtn.disabled = false;
      worker.start('raceLine', o, {
        onProgress: (m) => {
          if (id !== jobId || !m.progress) return;
          progressLog.push(m.progress);
          progressEl.value = m.progress.iteration;
          statusEl.textContent = `SCP iteration ${m.progress.iteration}: T = ${m.progress.time.toFixed(3)} s, defect ${m.progress.defect.toExponential(1)}`;
        },
      }).then((r) => {
        if (r.cancelled || id !== jobId) return;
        busy = false;
        solveBtn.disabled = false;
        cancelBtn.disabled = true;
        solveCount++;
        if (!r.ok) {
          ocpError = r.error;
          banner.show(r.error.message);
          statusEl.textContent = 'failed';
          return;
        }
        results.ocp = r.value;
        progressEl.value = progressEl.max;
        statusEl.textContent = `${r.value.status} after ${r.value.iterations} iterations (${(r.ms / 1000).toFixed(1)} s)`;
        readout.set({ 'OCP solve': `${(r.ms / 1000).toFixed(2)} s` });
        update();
        animator.seek(0);
        if (!shell.embedded && !matchMedia('(prefers-reduced-motion: reduce)').matches) animator.play();
        shell.planned(r.value, { fn: 'raceLine', options: o });
      });
    }
    function cancel(show = true) {
      if (busy) { worker.cancel(); jobId++; }
      if (busy && show) statusEl.textContent = 'cancelled';
      busy = false;
      solveBtn.disabled = false;
      cancelBtn.disabled = true;
    }
    let debounce = null;
    function resolveSoon() {
      clearTimeout(debounce);
      debounce = setTimeout(solveOcp, 350);
    }
    shell.onDestroy(() => clearTimeout(debounce));
    solveBtn.addEventListener('click', solveOcp);
    cancelBtn.addEventListener('click', () => cancel());

    // ---- controls ---------------------------------------------------------------------------------
    const h = shell.section;
    const changed = () => { quick(); resolveSoon(); };
    h('Track');
    buttons(panel, {
      'Thesis ellipse': () => { state.preset = 'ellipse'; state.custom = null; setDs(2); fitView(); changed(); },
      // The 1440 m flower at ds 4 (RK4 substeps keep it within 0.01 % of ds 1) solves in seconds.
      'Thesis flower': () => { state.preset = 'flower'; state.custom = null; setDs(4); fitView(); changed(); },
    });
    slider(panel, { label: 'width', min: 4, max: 20, step: 0.5, value: state.width, unit: 'm', title: 'track width (the half-width bounds |n|)', onInput: (v) => { state.width = v; changed(); } });
    h('Car and solver');
    buttons(panel, {
      '1 lap': () => { state.laps = 1; changed(); },
      '2 laps': () => { state.laps = 2; changed(); },
      '3 laps': () => { state.laps = 3; changed(); },
    });
    const modelRow = document.createElement('div');
    modelRow.className = 'toggles';
    const model = state.model === 'point-mass' ? 'point-mass' : state.tyres;
    // Radio names are per mount (several embedded race-line demos on one page are independent).
    const radio = `model-${Math.random().toString(36).slice(2)}`;
    modelRow.innerHTML = [['linear', 'bicycle, linear tyres (g-g circle)'], ['magic-formula', 'bicycle, Magic Formula tyres (experimental, v0 15)'], ['point-mass', 'point mass (friction circle)']]
      .map(([v, label]) => `<label><input type="radio" name="${radio}" value="${v}"${v === model ? ' checked' : ''}> ${label}</label>`).join('\n');
    modelRow.addEventListener('change', (e) => {
      if (e.target.value === 'point-mass') state.model = 'point-mass';
      else { state.model = 'bicycle'; state.tyres = e.target.value; }
      changed();
    });
    panel.append(modelRow);
    slider(panel, { label: 'aMax', min: 4, max: 15, step: 0.5, value: state.aMax, unit: 'm/s²', title: 'friction-circle radius', onInput: (v) => { state.aMax = v; changed(); } });
    const dsSlider = slider(panel, { label: 'ds', min: 1, max: 4, step: 0.5, value: state.ds, unit: 'm', title: 'grid spacing (the bicycle gets RK4 substeps where it is stiff)', onInput: (v) => { state.ds = v; changed(); } });
    function setDs(v) { state.ds = v; dsSlider.set(v); }
    h('Lap times');
    const table = document.createElement('table');
    table.className = 'compare';
    panel.append(table);
    h('Result');
    const readout = shell.readout();

    // ---- centre-line point handles -------------------------------------------------------------------
    const R_PT = 6;
    let dragIndex = -1;
    view.add({
      hit: (sx, sy) => pointAt(sx, sy) >= 0,
      grab: (wx, wy) => {
        const [sx, sy] = view.toScreen(wx, wy);
        dragIndex = pointAt(sx, sy);
        if (dragIndex >= 0 && !state.custom) state.custom = points();
      },
      drag: (wx, wy) => {
        if (dragIndex < 0) return;
        state.custom[dragIndex] = [wx, wy];
        cancel(false);
        quick();
      },
      end: () => { if (dragIndex >= 0) resolveSoon(); dragIndex = -1; },
      draw: (ctx) => {
        ctx.save();
        for (const [i, p] of points().entries()) {
          const [sx, sy] = view.toScreen(p[0], p[1]);
          ctx.fillStyle = i === 0 ? '#16a34a' : '#fff';
          ctx.strokeStyle = '#374151';
          ctx.lineWidth = 1.5;
          ctx.beginPath(); ctx.arc(sx, sy, R_PT, 0, TAU); ctx.fill(); ctx.stroke();
        }
        ctx.restore();
      },
    });
    function pointAt(sx, sy) {
      const pts = points();
      for (let i = pts.length - 1; i >= 0; i--) {
        const [px, py] = view.toScreen(pts[i][0], pts[i][1]);
        if (Math.hypot(px - sx, py - sy) <= R_PT + 3) return i;
      }
      return -1;
    }

    // ---- plots, g-g diagram, animation ------------------------------------------------------------
    const plotsEl = shell.$('plots');
    const series3 = [{ label: METHODS.centerline, color: COLORS.centerline }, { label: METHODS.minCurvature, color: COLORS.minCurvature }, { label: METHODS.ocp, color: COLORS.ocp }];
    const plots = {
      v: new SignalPlot(plotsEl, { title: 'speed v(s)', xLabel: 's [m]', series: series3.map((s) => ({ ...s, label: `${s.label} [m/s]` })) }),
      delta: new SignalPlot(plotsEl, { title: 'steering δ(s)', xLabel: 's [m]', series: series3.slice(1).map((s) => ({ ...s, label: `${s.label} [rad]` })) }),
      n: new SignalPlot(plotsEl, { title: 'lateral offset n(s)', xLabel: 's [m]', series: series3.slice(1).map((s) => ({ ...s, label: `${s.label} [m]` })) }),
    };
    const ggBox = document.createElement('div');
    ggBox.className = 'plot';
    ggBox.innerHTML = '<div style="font-weight:600;text-align:center;font-size:.9rem">g-g diagram: ay against ax, circle aMax</div><canvas class="gg" aria-label="g-g diagram"></canvas>';
    plotsEl.append(ggBox);
    const gg = { canvas: ggBox.querySelector('canvas'), w: 0, h: 0 };
    trackSize(gg.canvas, (w, hh) => { gg.w = w; gg.h = hh; drawGG(); });

    let carT = 0;
    const animator = new Animator(shell.$('anim'), {
      onFrame: (t) => {
        carT = t;
        const r = results.ocp ?? results.minCurvature;
        if (r) {
          const s = sampleAt(r, 't', Math.min(t, r.time), ['s']).s;
          for (const p of Object.values(plots)) p.setCursor(s);
        }
        view.requestDraw();
        drawGG();
      },
    });

    function update() {
      const c = results.centerline, m = results.minCurvature, o = results.ocp;
      const s = c ? c.s : new Float64Array(0);
      // All methods share the grid s_i = i·h; a result from another grid is not plotted.
      const col = (r, key) => (r && r.s.length === s.length ? r[key] : new Array(s.length).fill(null));
      plots.v.setData(s, col(c, 'v'), col(m, 'v'), col(o, 'v'));
      plots.delta.setData(s, col(m, 'delta'), col(o, 'delta'));
      plots.n.setData(s, col(m, 'n'), col(o, 'n'));
      plots.n.setBounds([-state.width / 2, state.width / 2]);
      // Lap-time table.
      const rows = Object.entries(METHODS).map(([k, label]) => {
        const r = results[k];
        if (!r) return `<tr><td>${label}</td><td>—</td><td></td><td></td></tr>`;
        const laps = Array.from(r.lapTimes).map((x) => x.toFixed(3)).join(' / ');
        return `<tr><td style="color:${COLORS[k]}">${label}</td><td>${r.time.toFixed(3)} s</td><td>${laps}</td><td>${Math.max(...r.v).toFixed(1)}</td></tr>`;
      });
      table.innerHTML = `<tr><th>method</th><th>T</th><th>laps [s]</th><th>vmax</th></tr>${rows.join('')}`;
      if (c) readout.set({ 'track length': `${c.trackLength.toFixed(2)} m`, nodes: String(c.s.length) });
      if (o) readout.set({ 'OCP status': `${o.status}, ${o.iterations} it., defect ${o.defect.toExponential(1)}` });
      animator.setDuration(Math.max(...['centerline', 'minCurvature', 'ocp'].map((k) => results[k]?.time ?? 0)));
      view.requestDraw();
      drawGG();
    }

    // ---- drawing ---------------------------------------------------------------------------------
    function speedColor(f) {
      // magma-like ramp: slow = dark purple, fast = light yellow.
      const stops = [[59, 15, 112], [140, 41, 129], [222, 73, 104], [254, 159, 109], [252, 253, 191]];
      const x = Math.min(0.9999, Math.max(0, f)) * (stops.length - 1);
      const i = Math.floor(x), w = x - i;
      const c = stops[i].map((a, k) => Math.round(a + w * (stops[i + 1][k] - a)));
      return `rgb(${c[0]},${c[1]},${c[2]})`;
    }

    function polyline(ctx, xs, ys, n = xs.length) {
      ctx.beginPath();
      for (let i = 0; i < n; i++) {
        const [sx, sy] = view.toScreen(xs[i], ys[i]);
        if (i === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
      }
    }

    function drawScene(ctx) {
      const c = results.centerline;
      if (c) {
        // One lap of the track: the exact normal offsets ±w/2 of the centre line.
        const lap = c.s.findIndex((s) => s >= c.trackLength - 1e-9);
        const nLap = lap > 0 ? lap + 1 : c.s.length;
        const hw = state.width / 2;
        const edge = (sgn) => {
          const xs = [], ys = [];
          for (let i = 0; i < nLap; i++) { xs.push(c.x[i] - sgn * hw * Math.sin(c.psi[i])); ys.push(c.y[i] + sgn * hw * Math.cos(c.psi[i])); }
          return [xs, ys];
        };
        const [lx, ly] = edge(1), [rx, ry] = edge(-1);
        ctx.save();
        ctx.fillStyle = '#e5e7eb';
        ctx.beginPath();
        for (let i = 0; i < nLap; i++) { const [sx, sy] = view.toScreen(lx[i], ly[i]); if (i === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy); }
        ctx.closePath();
        for (let i = nLap - 1; i >= 0; i--) { const [sx, sy] = view.toScreen(rx[i], ry[i]); if (i === nLap - 1) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy); }
        ctx.closePath();
        ctx.fill('evenodd');
        ctx.strokeStyle = '#6b7280';
        ctx.lineWidth = 1.2;
        polyline(ctx, lx, ly); ctx.stroke();
        polyline(ctx, rx, ry); ctx.stroke();
        // Start/finish line.
        const [ax, ay] = view.toScreen(lx[0], ly[0]), [bx, by] = view.toScreen(rx[0], ry[0]);
        ctx.strokeStyle = '#111827'; ctx.lineWidth = 3;
        ctx.beginPath(); ctx.moveTo(ax, ay); ctx.lineTo(bx, by); ctx.stroke();
        ctx.setLineDash([4, 4]);
        ctx.strokeStyle = COLORS.centerline; ctx.lineWidth = 1.2;
        polyline(ctx, c.x, c.y, nLap); ctx.stroke();
        ctx.setLineDash([]);
        ctx.restore();
      }
      const m = results.minCurvature;
      if (m) {
        ctx.save();
        ctx.strokeStyle = COLORS.minCurvature; ctx.lineWidth = 1.5;
        polyline(ctx, m.x, m.y); ctx.stroke();
        ctx.restore();
      }
      const o = results.ocp;
      if (o) {
        const vmin = Math.min(...o.v), vmax = Math.max(...o.v);
        ctx.save();
        ctx.lineWidth = 3.5;
        ctx.lineCap = 'round';
        for (let i = 0; i + 1 < o.x.length; i++) {
          ctx.strokeStyle = speedColor((o.v[i] - vmin) / Math.max(vmax - vmin, 1e-9));
          const [ax, ay] = view.toScreen(o.x[i], o.y[i]), [bx, by] = view.toScreen(o.x[i + 1], o.y[i + 1]);
          ctx.beginPath(); ctx.moveTo(ax, ay); ctx.lineTo(bx, by); ctx.stroke();
        }
        ctx.restore();
      }
      // Ghosts of the FB lines, then the car on the best line available.
      for (const k of ['centerline', 'minCurvature']) {
        const r = results[k];
        if (!r || (k === 'minCurvature' && !o)) continue;
        const p = sampleAt(r, 't', Math.min(carT, r.time), ['x', 'y']);
        const [sx, sy] = view.toScreen(p.x, p.y);
        ctx.save(); ctx.globalAlpha = 0.6; ctx.fillStyle = COLORS[k];
        ctx.beginPath(); ctx.arc(sx, sy, 5, 0, TAU); ctx.fill(); ctx.restore();
      }
      const car = o ?? m;
      if (car) drawCar(ctx, sampleAt(car, 't', Math.min(carT, car.time), ['x', 'y', 'psi', 'delta', 'v']));
    }

    function drawCar(ctx, p) {
      // A 4.6 × 1.8 m car drawn twice its size so it stays visible at track scale.
      const k = 2 * view.scale;
      const [sx, sy] = view.toScreen(p.x, p.y);
      ctx.save();
      ctx.translate(sx, sy);
      ctx.rotate(-p.psi);
      ctx.fillStyle = '#111827';
      ctx.fillRect(-1.6 * k, -0.9 * k, 4.6 * k, 1.8 * k);
      ctx.fillStyle = '#f59e0b';
      ctx.save();
      ctx.translate(1.33 * k + 0.6 * k, 0);
      ctx.rotate(-p.delta);
      ctx.fillRect(-0.35 * k, -0.12 * k, 0.7 * k, 0.24 * k);
      ctx.restore();
      ctx.restore();
    }

    function drawGG() {
      const { canvas, w, h: hh } = gg;
      if (!w) return;
      const ctx = canvas.getContext('2d');
      beginFrame(ctx, w, hh);
      const R = Math.min(w, hh) / 2 - 12;
      const cx = w / 2, cy = hh / 2;
      const sc = R / (1.15 * state.aMax);
      ctx.strokeStyle = '#9ca3af'; ctx.setLineDash([5, 4]);
      ctx.beginPath(); ctx.arc(cx, cy, state.aMax * sc, 0, TAU); ctx.stroke();
      ctx.setLineDash([]);
      ctx.strokeStyle = '#e5e7eb';
      ctx.beginPath(); ctx.moveTo(cx - R, cy); ctx.lineTo(cx + R, cy); ctx.moveTo(cx, cy - R); ctx.lineTo(cx, cy + R); ctx.stroke();
      ctx.fillStyle = '#6b7280'; ctx.font = '11px system-ui, sans-serif';
      ctx.fillText('ax →', cx + R - 26, cy - 4); ctx.fillText('ay ↑', cx + 4, cy - R + 10);
      for (const k of ['minCurvature', 'ocp']) {
        const r = results[k];
        if (!r) continue;
        ctx.fillStyle = COLORS[k];
        for (let i = 0; i < r.ax.length; i++) ctx.fillRect(cx + r.ax[i] * sc - 1, cy - r.ay[i] * sc - 1, 2, 2);
      }
      const r = results.ocp ?? results.minCurvature;
      if (r) {
        const p = sampleAt(r, 't', Math.min(carT, r.time), ['ax', 'ay']);
        ctx.strokeStyle = '#f59e0b'; ctx.lineWidth = 2;
        ctx.beginPath(); ctx.arc(cx + p.ax * sc, cy - p.ay * sc, 5, 0, TAU); ctx.stroke();
      }
    }

    function fitView() {
      const pts = points();
      const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
      const pad = state.width;
      view.fit([Math.min(...xs) - pad, Math.min(...ys) - pad, Math.max(...xs) + pad, Math.max(...ys) + pad], 0.05);
    }

    // ---- start and test hooks ------------------------------------------------------------------
    await ready;
    fitView();
    quick();
    solveOcp();

    return {
      results, progressLog, view, plots, animator, solveOcp, cancel,
      get busy() { return busy; },
      get solveCount() { return solveCount; },
      /** True when nothing is pending and the OCP of the current track is solved (or failed). */
      get settled() { return !busy && debounce === null && (results.ocp !== null || ocpError !== null); },
      get progress() { return { value: progressEl.value, max: progressEl.max }; },
      /** Client (page) coordinates of centre-line point i. */
      pointClient(i) { const p = points()[i]; return clientPoint(view.canvas, view.toScreen(p[0], p[1])); },
      /** The world point under client (page) coordinates. */
      toWorld(clientX, clientY) { return view.toWorld(...localPoint(view.canvas, { clientX, clientY })); },
      format,
    };
  },
});
