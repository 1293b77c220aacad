// Race-line lab (spec seed001 §7): the thesis' tracks or your own closed centre line, three
// methods compared (centre line + forward–backward profile, minimum-curvature line + FB, and
// the full minimum-time OCP by SCP, solved in a Web Worker with live progress), the car driving
// the optimal line in real time with ghosts of the other two, and v / g-g / δ / n plots.
import { ready, call } from '../../lib/kinolab.js';
import { WorldView } from '../../lib/view.js';
import { slider, ErrorBanner, Readout, buttons, format } from '../../lib/controls.js';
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

const state = {
  preset: 'ellipse',
  /** Control points of the custom centre line, or null for the analytic preset. */
  custom: null,
  laps: 1,
  model: 'bicycle',
  tyres: 'linear',
  width: 10,
  aMax: 10,
  ds: 2,
};
const results = { centerline: null, minCurvature: null, ocp: null };
const progressLog = [];
let busy = false;
let solveCount = 0;

const banner = new ErrorBanner(document.getElementById('error'));
const panel = document.getElementById('panel');
const view = new WorldView(document.getElementById('canvas'), { center: [0, 0], scale: 2.5, onDraw: drawScene });
const progressEl = document.getElementById('progress');
const statusEl = document.getElementById('solveStatus');
const solveBtn = document.getElementById('solveBtn');
const cancelBtn = document.getElementById('cancelBtn');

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
  const c = call('raceLine', options('centerline'));
  const m = c.ok ? call('raceLine', options('min-curvature')) : c;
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
}

// ---- the OCP in a worker ------------------------------------------------------------------------
let worker = null;
let jobId = 0;
function solveOcp() {
  cancel(false);
  if (!results.centerline) return;
  worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  const id = ++jobId;
  busy = true;
  progressLog.length = 0;
  progressEl.max = budget();
  progressEl.value = 0;
  statusEl.textContent = 'starting…';
  solveBtn.disabled = true;
  cancelBtn.disabled = false;
  worker.onmessage = (e) => {
    const msg = e.data;
    if (msg.id !== id) return;
    if (msg.progress) {
      progressLog.push(msg.progress);
      progressEl.value = msg.progress.iteration;
      statusEl.textContent = `SCP iteration ${msg.progress.iteration}: T = ${msg.progress.time.toFixed(3)} s, defect ${msg.progress.defect.toExponential(1)}`;
      return;
    }
    busy = false;
    solveBtn.disabled = false;
    cancelBtn.disabled = true;
    worker.terminate();
    worker = null;
    solveCount++;
    if (!msg.ok) {
      banner.show(msg.error.message);
      statusEl.textContent = 'failed';
      return;
    }
    results.ocp = msg.value;
    progressEl.value = progressEl.max;
    statusEl.textContent = `${msg.value.status} after ${msg.value.iterations} iterations (${(msg.ms / 1000).toFixed(1)} s)`;
    readout.set({ 'OCP solve': `${(msg.ms / 1000).toFixed(2)} s` });
    update();
    animator.seek(0);
    animator.play();
  };
  worker.onerror = (e) => { e.preventDefault(); banner.show(`worker: ${e.message}`); cancel(); };
  worker.postMessage({ id, options: options('ocp') });
}
function cancel(show = true) {
  if (worker) { worker.terminate(); worker = null; jobId++; }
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
solveBtn.addEventListener('click', solveOcp);
cancelBtn.addEventListener('click', () => cancel());

// ---- controls ---------------------------------------------------------------------------------
const h = (text) => { const e = document.createElement('h2'); e.textContent = text; panel.append(e); return e; };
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
modelRow.innerHTML = `<label><input type="radio" name="model" value="linear" checked> bicycle, linear tyres (g-g circle)</label>
  <label><input type="radio" name="model" value="magic-formula"> bicycle, Magic Formula tyres (experimental, v0 15)</label>
  <label><input type="radio" name="model" value="point-mass"> point mass (friction circle)</label>`;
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
const readoutEl = document.createElement('dl');
readoutEl.className = 'readout';
panel.append(readoutEl);
const readout = new Readout(readoutEl);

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
const plotsEl = document.getElementById('plots');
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
const animator = new Animator(document.getElementById('anim'), {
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

// ---- test hooks -------------------------------------------------------------------------------
window.kinolab = {
  state, results, progressLog, view, plots, animator, solveOcp, cancel,
  get busy() { return busy; },
  get solveCount() { return solveCount; },
  get progress() { return { value: progressEl.value, max: progressEl.max }; },
  /** Client (page) coordinates of centre-line point i. */
  pointClient(i) { const p = points()[i]; return clientPoint(view.canvas, view.toScreen(p[0], p[1])); },
  /** The world point under client (page) coordinates. */
  toWorld(clientX, clientY) { return view.toWorld(...localPoint(view.canvas, { clientX, clientY })); },
  format,
};

await ready;
fitView();
quick();
document.body.dataset.ready = 'true';
solveOcp();
