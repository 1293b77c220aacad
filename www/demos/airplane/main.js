// Dubins airplane lab: drag the start and goal poses (top view) and the goal altitude (altitude
// view); the core classifies the query (low / medium / medium-gap / high) and returns the
// time-optimal path, drawn in the top, altitude and 3-D views and flown by an airplane.
import { ready, call } from '../../lib/kinolab.js';
import { WorldView, niceStep } from '../../lib/view.js';
import { View3D } from '../../lib/view3d.js';
import { trackSize, beginFrame, localPoint, clientPoint } from '../../lib/canvas.js';
import { PoseHandle } from '../../lib/handles.js';
import { slider, buttons, format } from '../../lib/controls.js';
import { defineDemo, layout } from '../../lib/shell.js';
import { Animator, sampleAt } from '../../lib/anim.js';
import * as draw from '../../lib/draw.js';

const TAU = 2 * Math.PI;
const COLORS = { L: '#2563eb', R: '#dc2626', S: '#111827', helix: '#7c3aed' };
const BAND = { low: '#dcfce7', medium: '#fef3c7', high: '#fee2e2', gap: '#fed7aa' };

export default defineDemo({
  id: 'airplane',
  url: import.meta.url,
  title: 'Dubins airplane',
  subtitle: 'time-optimal 3-D paths: low, medium, medium-gap and high altitude, helices (Chitsaz &amp; LaValle 2007)',
  css: ['airplane.css'],
  html: `  <div class="banner" id="error" hidden></div>
  <main class="demo">
    <section class="stage">
      <div class="views">
        <figure>
          <canvas id="top" aria-label="top view: drag the start and goal positions and headings"></canvas>
          <figcaption>top view (x east, y north)</figcaption>
        </figure>
        <figure>
          <canvas id="view3d" aria-label="3-D view: drag to rotate, Shift-drag to pan, wheel to zoom"></canvas>
          <figcaption>3-D view</figcaption>
        </figure>
      </div>
      <figure class="side">
        <canvas id="side" aria-label="altitude view: drag vertically to set the goal altitude"></canvas>
        <figcaption>altitude z against ground distance flown s — drag to set the goal altitude</figcaption>
      </figure>
      <div id="anim"></div>
      <div class="legend">
        <span><i style="background:#2563eb"></i>left turn</span><span><i style="background:#dc2626"></i>right turn</span>
        <span><i style="background:#111827"></i>straight</span><span><i style="background:#7c3aed"></i>helix / loop (full turns)</span>
        <span><i style="background:#9ca3af"></i>shortest Dubins path (Δ)</span>
      </div>
      <p class="hint">Top view: drag a white disc to move a pose, the small disc to turn it; drag the background to pan,
        scroll to zoom; a selected pose moves with the arrow keys, [ and ] turn it. Altitude view: drag up or down to set the
        goal altitude; the bands show where the low / medium / high regimes begin (Δ·w/v and (Δ + 2πρ)·w/v).
        3-D view: drag to rotate, Shift-drag to pan, scroll to zoom, double-click to reset.</p>
    </section>
    <aside class="panel" id="panel"></aside>
  </main>
  `,
  keys: ['regime', 'duration', 'groundLength', 'shortestLength', 'climb', 'helixTurns'],
  canvases: (ctx) => ['top', 'view3d', 'side'].map((id) => ctx.$(id)),
  state: () => ({
    start: { x: 0, y: 0, z: 100, theta: 0 },
    goal: { x: 500, y: 250, z: 180, theta: Math.PI / 2 },
    radius: 80,
    speed: 20,
    climbRate: 2,
    sinkRate: 3,
    separateSink: false,
    helix: 'owen',
    medium: 'smoothest',
    keepShape: true,
    airspeed: null, // null: the horizontal speed
    zScale: 2,
    samples: 1500,
    /** The medium-altitude family (and its parameter) the shown path was kept in while dragging, or null. */
    prefer: null,
  }),
  async setup(ctx) {
    let result = null; // the last successful dubinsAirplane result
    let shortest = null; // the last dubinsPath result (the Δ path)
    let plane = null; // the animated airplane state { x, y, z, theta, s }
    // The parameters of `result` (what is drawn; the inputs may be invalid meanwhile): the options of
    // the call that produced it, as the shell recorded them (ctx.api.call), with the sink rate resolved.
    let solvedCall = null, solved = null;
    const P = () => {
      const c = ctx.api.call;
      if (c !== solvedCall) { solvedCall = c; solved = c && { ...c.options, sinkRate: c.options.sinkRate ?? c.options.climbRate }; }
      return solved;
    };

    const { state, banner, panel } = ctx;

    // ---- top view -------------------------------------------------------------------------------
    const top = ctx.view(new WorldView(ctx.$('top'), { center: [250, 125], scale: 0.6, onDraw: drawTop }));
    // The handles move state.start / state.goal in place (x, y, θ; z is set in the altitude view).
    const handles = {
      start: new PoseHandle(top, { pose: state.start, label: 'A', color: '#2563eb', onChange: () => solve() }),
      goal: new PoseHandle(top, { pose: state.goal, label: 'B', color: '#dc2626', onChange: () => solve() }),
    };

    // ---- altitude (side) view: z against ground distance, goal altitude draggable ----------------
    class SideView {
      constructor(canvas) {
        this.canvas = canvas;
        this.ctx = canvas.getContext('2d');
        this.pad = { l: 56, r: 100, t: 22, b: 26 };
        this.range = null; // [zMin, zMax], frozen while dragging
        this.sMax = 1;
        this.dragging = false;
        canvas.style.touchAction = 'none';
        canvas.tabIndex = 0;
        trackSize(canvas, (w, h) => { this.width = w; this.height = h; this.draw(); });
        canvas.addEventListener('pointerdown', (e) => {
          this.dragging = true;
          canvas.setPointerCapture(e.pointerId);
          this._drag(e);
        });
        canvas.addEventListener('pointermove', (e) => { if (this.dragging) this._drag(e); });
        const up = () => {
          if (!this.dragging) return;
          this.dragging = false;
          this.autoRange();
          this.draw();
        };
        canvas.addEventListener('pointerup', up);
        canvas.addEventListener('pointercancel', up);
        canvas.addEventListener('keydown', (e) => {
          const step = (e.shiftKey ? 10 : e.altKey ? 0.1 : 1);
          if (e.key === 'ArrowUp' || e.key === 'ArrowDown') {
            e.preventDefault();
            setGoalZ(state.goal.z + (e.key === 'ArrowUp' ? step : -step));
          }
        });
      }
      /** Choose the altitude range from the thresholds and the goal (not while dragging). */
      autoRange() {
        if (this.dragging || !result) return;
        const z0 = P().start.z, th = result.thresholds;
        const hi = Math.max(z0 + 1.6 * th.climbHigh, P().goal.z + 0.25 * th.climbHigh);
        const lo = Math.min(z0 - 1.6 * th.sinkHigh, P().goal.z - 0.25 * th.sinkHigh);
        this.range = [lo, hi];
        this.sMax = 1.08 * Math.max(result.groundLength, result.shortestLength + TAU * P().radius, 1e-9);
      }
      zToY(z) {
        const [lo, hi] = this.range;
        return this.pad.t + (1 - (z - lo) / (hi - lo)) * (this.height - this.pad.t - this.pad.b);
      }
      yToZ(y) {
        const [lo, hi] = this.range;
        return lo + (1 - (y - this.pad.t) / (this.height - this.pad.t - this.pad.b)) * (hi - lo);
      }
      sToX(s) {
        return this.pad.l + (s / this.sMax) * (this.width - this.pad.l - this.pad.r);
      }
      _drag(e) {
        if (!this.range) return;
        const [lo, hi] = this.range;
        setGoalZ(Math.min(hi, Math.max(lo, this.yToZ(localPoint(this.canvas, e)[1]))));
      }
      /** Screen position (CSS px, canvas-relative) of the goal-altitude handle. */
      handle() {
        return [this.sToX(result ? result.groundLength : 0), this.zToY(P().goal.z)];
      }
      requestDraw() {
        if (this._pending) return;
        this._pending = true;
        requestAnimationFrame(() => { this._pending = false; this.draw(); });
      }
      draw() {
        const { ctx, width: W, height: H, pad } = this;
        beginFrame(ctx, W, H);
        if (!result || !this.range) return;
        const z0 = P().start.z, th = result.thresholds;
        const x0 = pad.l, x1 = W - pad.r;
        const band = (za, zb, color) => {
          const ya = this.zToY(Math.max(za, zb)), yb = this.zToY(Math.min(za, zb));
          const top = Math.max(pad.t, ya), bot = Math.min(H - pad.b, yb);
          if (bot > top) { ctx.fillStyle = color; ctx.fillRect(x0, top, x1 - x0, bot - top); }
        };
        const [lo, hi] = this.range;
        band(z0 + th.climbHigh, hi, BAND.high);
        band(z0 + th.climbLow, z0 + th.climbHigh, BAND.medium);
        band(z0 - th.sinkLow, z0 + th.climbLow, BAND.low);
        band(z0 - th.sinkHigh, z0 - th.sinkLow, BAND.medium);
        band(lo, z0 - th.sinkHigh, BAND.high);
        if (result.gap) {
          // No planar path has a length in (lMax, l2): these altitude changes cost the L₂ plateau.
          const k = result.rateLimit / P().speed, sgn = P().goal.z >= z0 ? 1 : -1;
          ctx.save();
          ctx.globalAlpha = 0.8;
          band(z0 + sgn * result.gap.lMax * k, z0 + sgn * result.gap.l2 * k, BAND.gap);
          ctx.restore();
        }
        // grid / axes
        ctx.font = '11px system-ui, sans-serif';
        ctx.lineWidth = 1;
        const zs = niceStep((hi - lo) / 6);
        ctx.fillStyle = '#6b7280';
        for (let z = Math.ceil(lo / zs) * zs; z <= hi; z += zs) {
          const y = this.zToY(z);
          ctx.strokeStyle = '#00000010';
          ctx.beginPath(); ctx.moveTo(x0, y + 0.5); ctx.lineTo(x1, y + 0.5); ctx.stroke();
          ctx.fillText(`${+z.toPrecision(6)} m`, 4, y + 4);
        }
        const ss = niceStep(this.sMax / 6);
        for (let s = 0; s <= this.sMax; s += ss) {
          const x = this.sToX(s);
          ctx.strokeStyle = '#00000010';
          ctx.beginPath(); ctx.moveTo(x + 0.5, pad.t); ctx.lineTo(x + 0.5, H - pad.b); ctx.stroke();
          ctx.fillText(`${+s.toPrecision(6)}`, x + 2, H - 8);
        }
        ctx.fillText('s [m]', x1 + 6, H - 8);
        // threshold lines and labels
        const thr = (z, text, color) => {
          const y = this.zToY(z);
          if (y < pad.t || y > H - pad.b) return;
          ctx.strokeStyle = color; ctx.setLineDash([5, 4]);
          ctx.beginPath(); ctx.moveTo(x0, y); ctx.lineTo(x1, y); ctx.stroke(); ctx.setLineDash([]);
          ctx.fillStyle = color; ctx.fillText(text, x1 + 4, y + 4);
        };
        thr(z0 + th.climbLow, 'Δ·w/v', '#15803d');
        thr(z0 + th.climbHigh, '(Δ+2πρ)·w/v', '#b91c1c');
        thr(z0 - th.sinkLow, '−Δ·w⁻/v', '#15803d');
        thr(z0 - th.sinkHigh, '−(Δ+2πρ)·w⁻/v', '#b91c1c');
        ctx.fillStyle = '#374151';
        const mid = (a, b) => (this.zToY(a) + this.zToY(b)) / 2;
        const lab = (text, y) => { if (y > pad.t + 8 && y < H - pad.b - 2) ctx.fillText(text, x0 + 14, y + 4); };
        lab('low', mid(z0 - th.sinkLow, z0 + th.climbLow));
        lab('medium', mid(z0 + th.climbLow, z0 + th.climbHigh));
        lab('high', mid(z0 + th.climbHigh, Math.min(hi, z0 + th.climbHigh * 2)));
        // the slope cone from the start: the reachable altitudes after flying s
        ctx.save();
        ctx.beginPath(); ctx.rect(x0, pad.t, x1 - x0, H - pad.t - pad.b); ctx.clip();
        const sEnd = this.sMax;
        ctx.strokeStyle = '#9ca3af'; ctx.setLineDash([3, 3]);
        ctx.beginPath();
        ctx.moveTo(this.sToX(0), this.zToY(z0)); ctx.lineTo(this.sToX(sEnd), this.zToY(z0 + (sEnd * P().climbRate) / P().speed));
        ctx.moveTo(this.sToX(0), this.zToY(z0)); ctx.lineTo(this.sToX(sEnd), this.zToY(z0 - (sEnd * P().sinkRate) / P().speed));
        ctx.stroke(); ctx.setLineDash([]);
        ctx.restore();
        // Δ and Δ + 2πρ on the s axis
        for (const [s, t] of [[result.shortestLength, 'Δ'], [result.shortestLength + TAU * P().radius, 'Δ+2πρ']]) {
          const x = this.sToX(s);
          ctx.strokeStyle = '#9ca3af';
          ctx.beginPath(); ctx.moveTo(x, H - pad.b); ctx.lineTo(x, H - pad.b - 6); ctx.stroke();
          ctx.fillStyle = '#6b7280'; ctx.fillText(t, x - 4, H - pad.b - 9);
        }
        // the altitude profile (constant slope)
        ctx.strokeStyle = '#111827'; ctx.lineWidth = 2.5;
        ctx.beginPath(); ctx.moveTo(this.sToX(0), this.zToY(z0)); ctx.lineTo(this.sToX(result.groundLength), this.zToY(P().goal.z)); ctx.stroke();
        // the airplane
        if (plane) {
          ctx.fillStyle = '#f59e0b';
          ctx.beginPath(); ctx.arc(this.sToX(plane.s), this.zToY(plane.z), 5, 0, TAU); ctx.fill();
        }
        // the goal handle
        const [hx, hy] = this.handle();
        ctx.fillStyle = '#fff'; ctx.strokeStyle = '#dc2626'; ctx.lineWidth = 2;
        ctx.beginPath(); ctx.arc(hx, hy, 8, 0, TAU); ctx.fill(); ctx.stroke();
        ctx.fillStyle = '#dc2626'; ctx.font = '600 12px system-ui, sans-serif';
        ctx.fillText(`B  z = ${P().goal.z.toFixed(1)} m`, hx + 12, hy - 8);
        ctx.fillStyle = '#2563eb';
        ctx.beginPath(); ctx.arc(this.sToX(0), this.zToY(z0), 5, 0, TAU); ctx.fill();
      }
    }
    const side = new SideView(ctx.$('side'));

    // ---- 3-D view -------------------------------------------------------------------------------
    const view3d = new View3D(ctx.$('view3d'), { onDraw: draw3d, zScale: state.zScale });

    // ---- controls -------------------------------------------------------------------------------
    const h = ctx.section;

    const regimeEl = document.createElement('div');
    regimeEl.id = 'regime';
    regimeEl.className = 'regime';
    regimeEl.setAttribute('aria-live', 'polite');
    panel.append(regimeEl);

    h('Presets');
    buttons(panel, {
      low: () => presetAltitude('low'),
      medium: () => presetAltitude('medium'),
      high: () => presetAltitude('high'),
      'gap (goal 2ρ ahead)': () => gapPreset(),
      'Beard case 6': () => beardCase6(),
      'fit views': () => fitViews(),
    });

    h('Airplane');
    const sliders = {
      radius: slider(panel, { label: 'radius ρ', min: 5, max: 1000, log: true, value: state.radius, unit: 'm', title: 'minimum horizontal turning radius', onInput: (v) => { state.radius = v; solve(); } }),
      speed: slider(panel, { label: 'speed v', min: 1, max: 200, log: true, value: state.speed, unit: 'm/s', title: 'horizontal speed (constant)', onInput: (v) => { state.speed = v; solve(); } }),
      climbRate: slider(panel, { label: 'climb w', min: 0.1, max: 50, log: true, value: state.climbRate, unit: 'm/s', title: 'maximum climb rate', onInput: (v) => { state.climbRate = v; solve(); } }),
      sinkRate: slider(panel, { label: 'sink w⁻', min: 0.1, max: 50, log: true, value: state.sinkRate, unit: 'm/s', title: 'maximum sink rate (when separate)', onInput: (v) => { state.sinkRate = v; solve(); } }),
    };
    const sinkToggle = document.createElement('div');
    sinkToggle.className = 'toggles';
    sinkToggle.innerHTML = `<label><input type="checkbox" ${state.separateSink ? 'checked' : ''}> separate sink rate (otherwise w⁻ = w)</label>`;
    sinkToggle.querySelector('input').addEventListener('change', (e) => { state.separateSink = e.target.checked; syncSink(); solve(); });
    panel.append(sinkToggle);
    function syncSink() { sliders.sinkRate.el.style.opacity = state.separateSink ? '1' : '0.45'; }
    syncSink();

    h('Altitudes');
    const zSliders = {
      start: slider(panel, { label: 'start z', min: -2000, max: 2000, step: 1, value: state.start.z, unit: 'm', onInput: (v) => { state.start.z = v; side.autoRange(); solve(); } }),
      goal: slider(panel, { label: 'goal z', min: -2000, max: 2000, step: 1, value: state.goal.z, unit: 'm', onInput: (v) => { state.goal.z = v; side.autoRange(); solve(); } }),
    };

    h('Path style');
    const radios = (name, options, current, onChange) => {
      const row = document.createElement('div');
      row.className = 'toggles';
      row.innerHTML = options.map(([v, label]) => `<label><input type="radio" name="${name}" value="${v}" ${v === current ? 'checked' : ''}> ${label}</label>`).join('');
      row.addEventListener('change', (e) => onChange(e.target.value));
      panel.append(row);
      return row;
    };
    radios('helix', [['single', 'high: one circle of radius (h − Δ)/2π (paper)'], ['owen', 'high: k turns, adjusted radius (Owen–Beard–McLain)']], state.helix, (v) => { state.helix = v; solve(); });
    radios('medium', [['smoothest', 'medium: smallest ∫κ² among exact paths'], ['first', 'medium: first exact path (faster)']], state.medium, (v) => { state.medium = v; solve(); });
    const keep = document.createElement('div');
    keep.className = 'toggles';
    keep.innerHTML = `<label><input type="checkbox" ${state.keepShape ? 'checked' : ''}> medium: keep the path shape while dragging</label>`;
    keep.querySelector('input').addEventListener('change', (e) => { state.keepShape = e.target.checked; solve(); });
    panel.append(keep);
    slider(panel, { label: '3-D z ×', min: 1, max: 20, step: 0.5, value: state.zScale, title: 'vertical exaggeration of the 3-D view', onInput: (v) => { if (v > 0) { state.zScale = v; view3d.zScale = v; fit3d(); } } });

    h('Result');
    const readout = ctx.readout();

    // ---- animation ------------------------------------------------------------------------------
    const animator = new Animator(ctx.$('anim'), {
      speeds: [1, 2, 5, 10, 20, 50],
      speed: 10,
      onFrame: (t) => {
        if (!result) return;
        const p = sampleAt(result, 't', t, ['x', 'y', 'z', 'theta']);
        plane = { ...p, s: Math.min(t * P().speed, result.groundLength) };
        top.requestDraw();
        side.requestDraw();
        view3d.requestDraw();
      },
    });

    // ---- solving --------------------------------------------------------------------------------
    // While a pointer is down on the top or altitude view, a medium-altitude query prefers the
    // previous result's family, so the dragged path keeps its shape.
    let topPointers = 0;
    top.canvas.addEventListener('pointerdown', () => { topPointers++; });
    for (const ev of ['pointerup', 'pointercancel']) top.canvas.addEventListener(ev, () => { topPointers = Math.max(0, topPointers - 1); });
    let restoredPrefer = ctx.restored ? state.prefer : null;
    const dragging = () => topPointers > 0 || side.dragging;

    function sinkRate() {
      return state.separateSink ? state.sinkRate : state.climbRate;
    }

    function options() {
      const o = {
        start: { ...state.start },
        goal: { ...state.goal },
        radius: state.radius,
        speed: state.speed,
        climbRate: state.climbRate,
        helix: state.helix,
        medium: state.medium,
        samples: state.samples,
      };
      if (state.separateSink) o.sinkRate = state.sinkRate;
      if (state.keepShape && dragging() && result?.family) {
        o.prefer = result.family;
        o.warmStart = result.familyParameter;
      } else if (restoredPrefer) {
        o.prefer = restoredPrefer.family;
        o.warmStart = restoredPrefer.parameter;
      }
      if (state.airspeed !== null) o.airspeed = state.airspeed;
      return o;
    }

    function solve() {
      const o = options();
      // The shape preference a result was planned with is part of the state (a permalink re-plans it exactly).
      state.prefer = o.prefer ? { family: o.prefer, parameter: o.warmStart } : null;
      restoredPrefer = null;
      const r = ctx.solve('dubinsAirplane', o, { readout });
      if (!r.ok) {
        regimeEl.textContent = 'no path';
        regimeEl.className = 'regime';
        redraw();
        ctx.planned(result);
        return;
      }
      const first = result === null;
      result = r.value;
      ctx.planned(result, { fn: 'dubinsAirplane', options: o });
      const s = call('dubinsPath', { start: { x: state.start.x, y: state.start.y, theta: state.start.theta }, goal: { x: state.goal.x, y: state.goal.y, theta: state.goal.theta }, radius: state.radius, samples: 300 });
      shortest = s.ok ? s.value : null;
      if (first) side.autoRange();
      else if (!side.dragging) side.autoRange();
      showResult();
      animator.setDuration(result.duration);
      if (first) fitViews();
      redraw();
    }

    function showResult() {
      const R = result;
      const label = { low: 'low altitude', medium: 'medium altitude', 'medium-gap': 'medium altitude — length gap', high: 'high altitude' }[R.regime];
      regimeEl.textContent = label;
      regimeEl.className = `regime ${R.regime}`;
      regimeEl.dataset.regime = R.regime;
      const dz = P().goal.z - P().start.z;
      const deg = (a) => `${((a * 180) / Math.PI).toFixed(2)}°`;
      readout.set({
        regime: R.regime,
        duration: `${format(R.duration)} s`,
        'lower bound max(Δ/v, |Δz|/w)': `${format(R.lowerBound)} s`,
        'ground length': `${format(R.groundLength)} m`,
        'Δ (shortest word)': `${format(R.shortestLength)} m (${R.shortestWord})`,
        'h = |Δz|·v/w': `${format(R.requiredLength)} m`,
        'Δz': `${format(dz)} m`,
        'climb rate ż': `${format(R.climb)} m/s${R.saturated ? ' (saturated)' : ''}`,
        'flight-path angle': deg(R.flightPathAngle),
        'helix turns': String(R.helixTurns),
        'helix radius': R.helixRadius === null ? '—' : `${format(R.helixRadius)} m`,
        gap: R.gap ? `no path of length ${format(R.gap.lMax)} … ${format(R.gap.l2)} m: flies L₂ = ${format(R.gap.l2)} m at ż = ${format(R.climb)} m/s` : '—',
        method: R.method,
        '∫κ² ds': `${format(R.bending)} 1/m`,
        'thresholds |Δz| (climb)': `${format(R.thresholds.climbLow)} / ${format(R.thresholds.climbHigh)} m`,
        'fixed-wing 3-D length': `${format(R.fixedWing.length3d)} m`,
        'fixed-wing time (V = v)': `${format(R.fixedWing.duration)} s`,
      });
    }

    function redraw() {
      top.requestDraw();
      side.requestDraw();
      view3d.requestDraw();
    }

    function setGoalZ(z) {
      state.goal.z = z;
      zSliders.goal.set(z);
      solve();
    }

    // ---- presets --------------------------------------------------------------------------------
    function presetAltitude(which) {
      if (!result) return;
      const th = result.thresholds;
      const dz = { low: 0.6 * th.climbLow, medium: (th.climbLow + th.climbHigh) / 2, high: 2.5 * th.climbHigh }[which];
      state.goal.z = state.start.z + dz;
      zSliders.goal.set(state.goal.z);
      side.autoRange();
      solve();
      fitViews();
    }

    function setPoses(start, goal) {
      Object.assign(state.start, start);
      Object.assign(state.goal, goal);
      handles.start.set(state.start, { silent: true });
      handles.goal.set(state.goal, { silent: true });
      zSliders.start.set(state.start.z);
      zSliders.goal.set(state.goal.z);
    }

    function gapPreset() {
      // spec §4.2 case 13, dimensional: goal 2ρ straight ahead, h = 3ρ: S = [2ρ, 2πρ/3] ∪ [(2 + 2π)ρ, ∞).
      const r = state.radius, k = state.climbRate / state.speed;
      setPoses({ x: 0, y: 0, z: 100, theta: 0 }, { x: 2 * r, y: 0, z: 100 + 3 * r * k, theta: 0 });
      result = null;
      solve();
      fitViews();
    }

    function beardCase6() {
      // spec §4.4 case 6 (NED → x = n, y = −e, z = −d, θ = −χ): ρ = 40 m, γ̄ = 10°, v = 15 m/s.
      state.radius = 40; state.speed = 15; state.climbRate = 15 * Math.tan((10 * Math.PI) / 180);
      state.separateSink = false;
      sinkToggle.querySelector('input').checked = false;
      syncSink();
      for (const k of ['radius', 'speed', 'climbRate']) sliders[k].set(state[k]);
      const th = (70 * Math.PI) / 180;
      setPoses({ x: 0, y: 0, z: 100, theta: th }, { x: 100, y: -100, z: 350, theta: th });
      result = null;
      solve();
      fitViews();
    }

    // ---- drawing helpers ------------------------------------------------------------------------
    /** Sample index ranges of each segment (samples are uniform in time, s = v·t). */
    function segmentRuns() {
      const R = result, n = R.t.length, runs = [];
      let acc = 0, i = 0;
      for (const seg of R.segments) {
        const a = acc, b = acc + seg.length;
        acc = b;
        if (seg.length <= 0) continue;
        const from = Math.max(0, i - 1);
        while (i < n - 1 && R.t[i] * P().speed < b) i++;
        const full = seg.kind !== 'S' && seg.length >= TAU * seg.radius * (1 - 1e-9);
        runs.push({ from, to: i, color: full ? COLORS.helix : COLORS[seg.kind], seg, a, b });
      }
      return runs;
    }

    /** Curvature of the segment flown at ground distance s. */
    function kappaAt(s) {
      let acc = 0;
      for (const seg of result.segments) {
        acc += seg.length;
        if (s <= acc) return seg.kind === 'S' ? 0 : (seg.kind === 'L' ? 1 : -1) / seg.radius;
      }
      return 0;
    }

    const PLANE = (() => {
      // Body outline, nose along +x, unit length; mirrored about the x axis.
      const half = [[1, 0], [0.55, 0.08], [0.15, 0.1], [-0.05, 0.75], [-0.25, 0.75], [-0.2, 0.1], [-0.6, 0.08], [-0.75, 0.32], [-0.9, 0.32], [-0.85, 0]];
      return [...half, ...half.slice(1, -1).reverse().map(([a, b]) => [a, -b])];
    })();

    function drawTop(ctx, v) {
      if (!P()) return;
      if (shortest) draw.polyline(ctx, v, shortest.x, shortest.y, { color: '#9ca3af', width: 1.5, dash: [6, 5] });
      // the minimum turning circles at the start and goal
      for (const p of [P().start, P().goal]) {
        for (const side of [1, -1]) {
          const cx = p.x - side * P().radius * Math.sin(p.theta), cy = p.y + side * P().radius * Math.cos(p.theta);
          const [sx, sy] = v.toScreen(cx, cy);
          ctx.save(); ctx.strokeStyle = '#cbd5e1'; ctx.setLineDash([2, 4]); ctx.lineWidth = 1;
          ctx.beginPath(); ctx.arc(sx, sy, P().radius * v.scale, 0, TAU); ctx.stroke(); ctx.restore();
        }
      }
      if (!result) return;
      for (const run of segmentRuns()) {
        draw.polyline(ctx, v, result.x.subarray(run.from, run.to + 1), result.y.subarray(run.from, run.to + 1), { color: run.color, width: 2.5 });
      }
      if (plane) {
        const [sx, sy] = v.toScreen(plane.x, plane.y);
        const c = Math.cos(plane.theta), s = Math.sin(plane.theta), L = 22;
        ctx.save();
        ctx.fillStyle = '#f59e0b'; ctx.strokeStyle = '#92400e'; ctx.lineWidth = 1;
        ctx.beginPath();
        PLANE.forEach(([a, b], i) => {
          const px = sx + L * (a * c - b * s), py = sy - L * (a * s + b * c);
          if (i) ctx.lineTo(px, py); else ctx.moveTo(px, py);
        });
        ctx.closePath(); ctx.fill(); ctx.stroke();
        ctx.restore();
      }
    }

    function bounds3d() {
      const xs = [P().start.x, P().goal.x], ys = [P().start.y, P().goal.y], zs = [P().start.z, P().goal.z];
      if (result) {
        for (let i = 0; i < result.x.length; i += 5) { xs.push(result.x[i]); ys.push(result.y[i]); }
      }
      const r = P().radius;
      return [Math.min(...xs) - r, Math.min(...ys) - r, Math.min(...zs, groundZ()), Math.max(...xs) + r, Math.max(...ys) + r, Math.max(...zs)];
    }

    function groundZ() {
      return Math.min(0, P().start.z, P().goal.z);
    }

    function draw3d(ctx, v) {
      if (!P()) return;
      const [x0, y0, , x1, y1] = bounds3d();
      const g = groundZ();
      const step = niceStep(Math.max(x1 - x0, y1 - y0) / 8);
      v.grid(x0, y0, x1, y1, g, step);
      if (shortest) v.polyline(shortest.x, shortest.y, g, { color: '#9ca3af', width: 1, dash: [5, 4] });
      if (!result) return;
      // ground shadow, then the path coloured by segment
      v.polyline(result.x, result.y, g, { color: '#94a3b8', width: 1.5, alpha: 0.6 });
      for (const run of segmentRuns()) {
        const sl = (a) => a.subarray(run.from, run.to + 1);
        v.polyline(sl(result.x), sl(result.y), sl(result.z), { color: run.color, width: 2.5 });
      }
      for (const [p, color, name] of [[P().start, '#2563eb', 'A'], [P().goal, '#dc2626', 'B']]) {
        v.line([p.x, p.y, g], [p.x, p.y, p.z], { color, width: 1, dash: [3, 3] });
        v.dot(p.x, p.y, p.z, { color, r: 4 });
        v.label(p.x, p.y, p.z, name, { color, font: '600 12px system-ui, sans-serif' });
      }
      if (plane) {
        const L = Math.max(0.8 * P().radius, 26 / v.pixelsPerMetre());
        const gamma = Math.atan2(result.climb, P().speed);
        const phi = Math.atan((P().speed ** 2 * kappaAt(plane.s)) / 9.81) * 0.5;
        const f = [Math.cos(gamma) * Math.cos(plane.theta), Math.cos(gamma) * Math.sin(plane.theta), Math.sin(gamma) / state.zScale];
        const l0 = [-Math.sin(plane.theta), Math.cos(plane.theta), 0];
        const u0 = [f[1] * l0[2] - f[2] * l0[1], f[2] * l0[0] - f[0] * l0[2], f[0] * l0[1] - f[1] * l0[0]];
        const l = l0.map((c, i) => c * Math.cos(phi) + u0[i] * Math.sin(phi));
        const pt = ([a, b]) => [plane.x + L * (a * f[0] + b * l[0]), plane.y + L * (a * f[1] + b * l[1]), plane.z + L * (a * f[2] + b * l[2])];
        v.polyline([plane.x, plane.x], [plane.y, plane.y], [g, plane.z], { color: '#f59e0b', width: 1, dash: [2, 3] });
        v.polygon(PLANE.map(pt), { fill: '#f59e0bdd', stroke: '#92400e' });
      }
    }

    function fit3d() {
      view3d.fit(bounds3d());
    }

    function fitViews() {
      const [x0, y0, , x1, y1] = bounds3d();
      top.fit([x0, y0, x1, y1], 0.06);
      fit3d();
      side.autoRange();
      redraw();
    }

    // ---- start ----------------------------------------------------------------------------------
    await ready;
    solve();
    // ?preset=low|medium|high|gap|beard6 (for links from teaching pages); ?t=0.4 seeks the animation.
    const params = new URLSearchParams(location.search);
    const presets = { low: () => presetAltitude('low'), medium: () => presetAltitude('medium'), high: () => presetAltitude('high'), gap: gapPreset, beard6: beardCase6 };
    presets[params.get('preset')]?.();
    animator.seek(Math.min(1, Math.max(0, Number(params.get('t')) || 0)) * animator.duration);

    // Hooks for the end-to-end tests and for the curious (window.kinolab in the console).
    return {
      get shortest() { return shortest; },
      top, side, view3d, handles, animator,
      /** Client coordinates of a pose handle in the top view: which = 'start' | 'goal', part = 'pos' | 'head'. */
      handleClient(which, part = 'pos') { return clientPoint(top.canvas, handles[which].screen()[part]); },
      /** Client coordinates of the goal-altitude handle in the altitude view. */
      altitudeHandleClient() { return clientPoint(side.canvas, side.handle()); },
      /** Client y of altitude z in the altitude view (at the handle's x). */
      altitudeClient(z) { return clientPoint(side.canvas, [side.handle()[0], side.zToY(z)]); },
      setGoalZ,
      solve,
    };

  },
});
