// Parking lab: edit the scene (obstacles, start pose, goal slot), tune the weights and bounds,
// and watch the multi-optimised η³ maneuver re-plan while you drag. The planner runs in a Web
// Worker (www/lib/worker.js); every re-plan during a drag is warm-started from the last maneuver.
// The warm start a maneuver was planned from is part of the state, so that a permalink re-plans it
// exactly (a full search from the same scene may end in a nearby optimum).
import { ready, call } from '../../lib/kinolab.js';
import { WorldView } from '../../lib/view.js';
import { PoseHandle, handleHooks } from '../../lib/handles.js';
import { slider, choice, buttons, format } from '../../lib/controls.js';
import { defineDemo, layout, mergeState } from '../../lib/shell.js';
import { SignalPlot } from '../../lib/plot.js';
import { Animator, sampleAt } from '../../lib/anim.js';
import * as draw from '../../lib/draw.js';

export default defineDemo({
  id: 'parking',
  url: import.meta.url,
  title: 'Autonomous parking',
  subtitle: 'multi-optimised η³ maneuvers of 1–3 paths with cusps among obstacles (Lini 2012, §2.1)',
  html: layout({
    label: 'parking scene: drag the start pose, the goal slot and the obstacles',
    notes: '<div class="warnings" id="note"></div>',
    hint: `Drag the blue disc (start) or the green one (goal slot), their small discs turn them.
        Drag an obstacle to move it, its orange knob to rotate it; click one to select it, then Delete removes it.
        The maneuver is re-planned while you drag (warm-started from the last one, in a Web Worker).
        Drag the background to pan, scroll to zoom.`,
  }),
  keys: ['sequence', 'cost', 'totalLength', 'kappaMax', 'dkappaMax', 'clearance', 'duration'],
  samples: (r) => r.timing,
  state: () => ({
    presetId: 'thesis-garage',
    /** Sizes of the scene-family builder (parkingScene). */
    family: { family: 'parallel', gap: 7.5, bay: 2.6, width: 2.6, street: 6, startOffset: 0 },
    car: { wheelbase: 2.3, maxSteer: 0.464, maxCurvatureRate: 2.5, rearOverhang: 0.6, frontOverhang: 0.75, width: 1.6 },
    /** Obstacles as a centre, a rotation and vertices relative to the centre. */
    obstacles: [],
    start: { x: 7, y: -6, theta: 3 * Math.PI / 4, delta: 0 },
    goal: { x: 0.7, y: 0, theta: Math.PI, delta: 0 },
    goalMode: 'forward',
    /** Which maneuver the cold search returns: 'fewestPaths' (the thesis' rule) or 'lowestCost'. */
    prefer: 'fewestPaths',
    weights: [0.5, 0.2, 0.3],
    /** The warm start the shown maneuver was planned from (null: a full search). */
    warmStart: null,
    maxPaths: 3,
    show: { swept: false, path: true },
  }),
  async setup(ctx) {
    let result = null;
    let warm = null;
    let presets = [];

    const { state, banner, panel } = ctx;
    const noteEl = ctx.$('note');
    const view = ctx.view(new WorldView(ctx.$('canvas'), { center: [3, -2], scale: 30, onDraw: drawScene }));

    // ---- obstacles ------------------------------------------------------------------------------
    const rot = ([x, y], a) => [x * Math.cos(a) - y * Math.sin(a), x * Math.sin(a) + y * Math.cos(a)];
    function worldPolygon(o) {
      return o.local.map((p) => { const [x, y] = rot(p, o.angle); return [o.center[0] + x, o.center[1] + y]; });
    }
    function fromPolygon(pts) {
      const c = pts.reduce((a, p) => [a[0] + p[0] / pts.length, a[1] + p[1] / pts.length], [0, 0]);
      return { center: c, angle: 0, local: pts.map((p) => [p[0] - c[0], p[1] - c[1]]) };
    }
    function insidePolygon([x, y], poly) {
      let c = false;
      for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
        const [xi, yi] = poly[i], [xj, yj] = poly[j];
        if ((yi > y) !== (yj > y) && x < xi + ((y - yi) / (yj - yi)) * (xj - xi)) c = !c;
      }
      return c;
    }

    let selected = null;
    class ObstacleItem {
      constructor(o) { this.o = o; this.part = null; }
      radius() { return Math.max(...this.o.local.map((p) => Math.hypot(p[0], p[1]))); }
      knob() { const [x, y] = rot([this.radius() + 0.5, 0], this.o.angle); return [this.o.center[0] + x, this.o.center[1] + y]; }
      which(sx, sy, v) {
        // The rotation knob exists only on the selected obstacle.
        const [kx, ky] = v.toScreen(...this.knob());
        if (selected === this && Math.hypot(sx - kx, sy - ky) <= 10) return 'rot';
        return insidePolygon(v.toWorld(sx, sy), worldPolygon(this.o)) ? 'move' : null;
      }
      hit(sx, sy, v) { return this.which(sx, sy, v ?? view) !== null; }
      grab(wx, wy) {
        const [sx, sy] = view.toScreen(wx, wy);
        this.part = this.which(sx, sy, view);
        this.offset = [this.o.center[0] - wx, this.o.center[1] - wy];
        this.angle0 = this.o.angle - Math.atan2(wy - this.o.center[1], wx - this.o.center[0]);
        select(this);
      }
      drag(wx, wy) {
        if (this.part === 'move') this.o.center = [wx + this.offset[0], wy + this.offset[1]];
        else if (this.part === 'rot') this.o.angle = this.angle0 + Math.atan2(wy - this.o.center[1], wx - this.o.center[0]);
        sceneChanged();
      }
      end() { this.part = null; }
      draw(ctx, v) {
        const poly = worldPolygon(this.o).map((p) => v.toScreen(...p));
        ctx.save();
        ctx.beginPath();
        poly.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
        ctx.closePath();
        ctx.fillStyle = '#64748baa';
        ctx.fill();
        ctx.strokeStyle = selected === this ? '#f97316' : '#334155';
        ctx.lineWidth = selected === this ? 2.5 : 1.2;
        ctx.stroke();
        if (selected === this) {
          const [kx, ky] = v.toScreen(...this.knob());
          const [cx, cy] = v.toScreen(...this.o.center);
          ctx.strokeStyle = '#f97316';
          ctx.beginPath(); ctx.moveTo(cx, cy); ctx.lineTo(kx, ky); ctx.stroke();
          ctx.fillStyle = '#f97316';
          ctx.beginPath(); ctx.arc(kx, ky, 7, 0, 2 * Math.PI); ctx.fill();
        }
        ctx.restore();
      }
    }
    let obstacleItems = [];
    function select(item) { selected = item; view.requestDraw(); }
    function setObstacles(list) {
      view.items = view.items.filter((it) => !(it instanceof ObstacleItem));
      state.obstacles = list;
      obstacleItems = list.map((o) => new ObstacleItem(o));
      // Obstacles go under the pose handles (the view hit-tests the last item first).
      view.items.unshift(...obstacleItems);
      selected = null;
    }
    function addObstacle(cx, cy, w = 1.2, h = 1.2) {
      const o = { center: [cx, cy], angle: 0, local: [[-w / 2, -h / 2], [w / 2, -h / 2], [w / 2, h / 2], [-w / 2, h / 2]] };
      const item = new ObstacleItem(o);
      state.obstacles.push(o);
      obstacleItems.push(item);
      view.items.unshift(item);
      select(item);
      sceneChanged();
      return state.obstacles.length - 1;
    }
    function deleteSelected() {
      if (!selected) return;
      const i = obstacleItems.indexOf(selected);
      obstacleItems.splice(i, 1);
      state.obstacles.splice(i, 1);
      view.items = view.items.filter((it) => it !== selected);
      selected = null;
      sceneChanged();
    }
    ctx.on(window, 'keydown', (e) => {
      const target = e.composedPath?.()[0] ?? e.target;
      if ((e.key === 'Delete' || e.key === 'Backspace') && selected && !target.closest?.('input, select, textarea')) {
        e.preventDefault();
        deleteSelected();
      }
    });

    const handles = {
      start: new PoseHandle(view, { pose: state.start, label: 'start', color: '#2563eb', onChange: () => sceneChanged() }),
      goal: new PoseHandle(view, { pose: state.goal, label: 'goal', color: '#059669', onChange: () => sceneChanged() }),
    };

    // ---- planning in the worker -----------------------------------------------------------------
    const worker = ctx.worker();
    const planner = { busy: false, queued: null, version: 0, done: -1, plans: 0, lastMs: 0, warmMs: [], progress: null, progressLog: [], cancelled: 0 };
    /** Cancel the running search (the shared worker protocol: a started call is stopped by
     *  terminating the worker, which respawns on the next plan). */
    function cancelSearch() {
      if (!planner.busy) return;
      worker.cancel();
      planner.busy = false;
      planner.queued = null;
      planner.done = planner.version;
      planner.cancelled++;
      planner.progress = null;
      showProgress();
      status.textContent = 'search cancelled';
    }

    function options(withWarm) {
      const o = {
        car: { ...state.car },
        obstacles: state.obstacles.map(worldPolygon),
        start: { ...state.start },
        goal: { ...state.goal },
        goalMode: state.goalMode,
        weights: [...state.weights],
        maxPaths: state.maxPaths,
        samples: 200,
      };
      if (state.prefer !== 'fewestPaths') o.prefer = state.prefer;
      if (withWarm && warm) o.warmStart = warm;
      return o;
    }

    /** Ask for a plan of the current scene; warm-started unless `cold`. Requests made while the
     *  worker is busy are merged: only the latest scene is planned next. */
    function requestPlan({ cold = false } = {}) {
      planner.version++;
      planner.queued = { cold: cold || planner.queued?.cold === true };
      pump();
    }
    function pump() {
      if (planner.busy || !planner.queued) return;
      const { cold } = planner.queued;
      planner.queued = null;
      planner.busy = true;
      status.textContent = cold ? 'searching all sequences…' : 're-planning…';
      const id = planner.version, o = options(!cold);
      // A cold search shows the progress row (with Cancel) from the start; the worker reports
      // its stage ('started' once the wasm module is loaded and the call runs), then the
      // search's own reports (fraction of the evaluation budget, evaluations, search stage).
      planner.progress = cold ? { stage: 'queued', cold, fraction: null, evaluations: 0 } : null;
      if (cold) planner.progressLog = [];
      showProgress();
      worker.start('planParking', o, {
        onProgress: (m) => {
          if (!planner.progress) return;
          planner.progress = { ...planner.progress, stage: m.stage, ...(m.progress ? { fraction: m.progress.fraction, evaluations: m.progress.evaluations, search: m.progress.stage } : {}) };
          if (m.progress) planner.progressLog.push(m.progress.fraction);
          showProgress();
        },
      }).then((r) => onPlan(id, o, r));
    }
    function onPlan(id, o, { ok, value, error, ms, cancelled }) {
      if (cancelled) return; // cancelSearch has already reset the planner
      planner.busy = false;
      planner.progress = null;
      showProgress();
      planner.done = id;
      planner.plans++;
      planner.lastMs = ms;
      if (ok) {
        banner.clear();
        result = value;
        warm = value.warmStart;
        state.warmStart = o.warmStart ?? null;
        if (value.warmStarted) planner.warmMs.push(ms);
        showResult(ms);
      } else {
        banner.show(error.message);
        result = null;
        readout.set({ sequence: '—', 'plan time': `${ms.toFixed(0)} ms` });
        updatePlots();
        animator.setDuration(0);
      }
      status.textContent = planner.queued ? 're-planning…' : '';
      view.requestDraw();
      if (planner.plans === 1) {
        // Ready once the first maneuver (or its error) is shown; park the car part-way along it.
        if (result) animator.seek(0.45 * result.duration);
      }
      ctx.planned(result, { fn: 'planParking', options: o });
      pump();
    }

    function sceneChanged() {
      view.requestDraw();
      requestPlan();
    }

    // ---- controls -------------------------------------------------------------------------------
    const h = ctx.section;
    h('Scene');
    const presetSel = document.createElement('select');
    presetSel.setAttribute('aria-label', 'preset scene');
    presetSel.style.width = '100%';
    panel.append(presetSel);
    presetSel.addEventListener('change', () => loadPreset(presetSel.value));
    buttons(panel, {
      'add obstacle': () => { const [x, y] = view.toWorld(view.width / 2, view.height / 2); addObstacle(x, y); },
      'delete selected': () => deleteSelected(),
      'search all sequences': () => requestPlan({ cold: true }),
    });
    const modeSel = choice(panel, {
      label: 'last move', ariaLabel: 'goal mode', value: state.goalMode,
      options: [['forward', 'forward (front parking)'], ['backward', 'backward'], ['any', 'either']],
      onChange: (v) => { state.goalMode = v; requestPlan(); },
    });
    const preferSel = choice(panel, {
      label: 'prefer', value: state.prefer,
      options: [['fewestPaths', 'fewest paths (thesis)'], ['lowestCost', 'lowest J (any number of paths)']],
      onChange: (v) => { state.prefer = v; requestPlan({ cold: true }); },
    });
    const maxPathsSlider = slider(panel, { label: 'max paths', min: 1, max: 3, step: 1, value: state.maxPaths, onInput: (v) => { state.maxPaths = v; requestPlan(); } });

    h('Weights of J = λ1·max|κ| + λ2·max|κ̇| + λ3·length');
    const weightSliders = ['λ1', 'λ2', 'λ3'].map((label, i) => slider(panel, {
      label, min: 0, max: 1, step: 0.01, value: state.weights[i],
      title: ['weight of the largest curvature (1/m)', 'weight of the largest curvature rate (1/m²)', 'weight of the total length (m)'][i],
      onInput: (v) => { state.weights[i] = v; requestPlan(); },
    }));
    const mixed = document.createElement('p');
    mixed.className = 'hint';
    mixed.textContent = 'The units are mixed (1/m, 1/m², m): the weights depend on the scene\'s scale.';
    panel.append(mixed);

    h('Scene family (builder)');
    const famSel = choice(panel, {
      label: 'family', ariaLabel: 'scene family', value: state.family.family,
      options: [['parallel', 'parallel parking'], ['perpendicular', 'perpendicular bay'], ['garage', 'garage from a street'], ['three-point-turn', 'three-point turn']],
      onChange: (v) => setFamily(v),
    });
    const famSliders = {
      gap: slider(panel, { label: 'gap', min: 4.5, max: 12, step: 0.05, value: state.family.gap, unit: 'm', title: 'parallel: gap between the parked cars', onInput: (v) => { state.family.gap = v; } }),
      bay: slider(panel, { label: 'bay', min: 2.0, max: 4, step: 0.05, value: state.family.bay, unit: 'm', title: 'perpendicular: bay width', onInput: (v) => { state.family.bay = v; } }),
      width: slider(panel, { label: 'garage', min: 2.0, max: 4, step: 0.05, value: state.family.width, unit: 'm', title: 'garage: inside width', onInput: (v) => { state.family.width = v; } }),
      street: slider(panel, { label: 'street', min: 4.5, max: 14, step: 0.1, value: state.family.street, unit: 'm', title: 'garage / three-point turn: street width', onInput: (v) => { state.family.street = v; } }),
      startOffset: slider(panel, { label: 'start', min: -12, max: 12, step: 0.1, value: state.family.startOffset, unit: 'm', title: 'start offset along the street', onInput: (v) => { state.family.startOffset = v; } }),
    };
    /** Switch the builder to `family`, with that family's default start offset and street. */
    function setFamily(family) {
      state.family.family = family;
      state.family.startOffset = { parallel: 0, perpendicular: -6, garage: -6, 'three-point-turn': 0 }[family];
      state.family.street = family === 'garage' ? 6 : 10;
      syncFamilyPanel();
    }
    /** Show the builder's state (after a family preset or a scene built from code). */
    function syncFamilyPanel() {
      famSel.value = state.family.family;
      for (const [k, sl] of Object.entries(famSliders)) sl.set(state.family[k]);
    }
    buttons(panel, { 'build scene': () => buildFamilyScene() });

    /** The parkingScene options of the builder's family and sizes, for the current car. */
    function familyOptions() {
      const f = state.family;
      const o = { family: f.family, car: { ...state.car }, startOffset: f.startOffset };
      if (f.family === 'parallel') o.gap = f.gap;
      if (f.family === 'perpendicular') o.bay = f.bay;
      if (f.family === 'garage') { o.width = f.width; o.street = f.street; }
      if (f.family === 'three-point-turn') o.street = f.street;
      return o;
    }
    /** Build a scene of the selected family with the panel's sizes and car, and plan it. */
    function buildFamilyScene() {
      const r = call('parkingScene', familyOptions());
      if (!r.ok) { banner.show(r.error.message); return null; }
      banner.clear();
      applyPreset(r.value);
      return r.value;
    }

    h('Car');
    const carSliders = {
      wheelbase: slider(panel, { label: 'wheelbase', min: 1.5, max: 4, step: 0.01, value: state.car.wheelbase, unit: 'm', title: 'l: rear axle to front axle', onInput: (v) => { state.car.wheelbase = v; sceneChanged(); } }),
      width: slider(panel, { label: 'width', min: 1.2, max: 2.5, step: 0.01, value: state.car.width, unit: 'm', onInput: (v) => { state.car.width = v; sceneChanged(); } }),
      rearOverhang: slider(panel, { label: 'rear overhang', min: 0, max: 1.5, step: 0.01, value: state.car.rearOverhang, unit: 'm', onInput: (v) => { state.car.rearOverhang = v; sceneChanged(); } }),
      frontOverhang: slider(panel, { label: 'front overhang', min: 0, max: 1.5, step: 0.01, value: state.car.frontOverhang, unit: 'm', onInput: (v) => { state.car.frontOverhang = v; sceneChanged(); } }),
    };
    const steerSlider = slider(panel, { label: 'δM', min: 0.2, max: 0.7, step: 0.001, value: state.car.maxSteer, unit: 'rad', title: 'maximum steering angle: κM = tan δM / l', onInput: (v) => { state.car.maxSteer = v; requestPlan(); } });
    const rateSlider = slider(panel, { label: 'κ̇M', min: 0.2, max: 5, step: 0.01, value: state.car.maxCurvatureRate, unit: '1/m²', title: 'bound on |dκ/ds|', onInput: (v) => { state.car.maxCurvatureRate = v; requestPlan(); } });

    h('Display');
    const toggles = document.createElement('div');
    toggles.className = 'toggles';
    for (const [key, label] of [['path', 'rear-axle paths'], ['swept', 'swept area (occupancy span)']]) {
      const l = document.createElement('label');
      l.innerHTML = `<input type="checkbox" ${state.show[key] ? 'checked' : ''} data-show="${key}"> ${label}`;
      l.querySelector('input').addEventListener('change', (e) => { state.show[key] = e.target.checked; view.requestDraw(); });
      toggles.append(l);
    }
    panel.append(toggles);

    h('Maneuver');
    const status = document.createElement('p');
    status.className = 'hint';
    status.setAttribute('aria-live', 'polite');
    panel.append(status);
    const progressRow = document.createElement('div');
    progressRow.className = 'progress-row';
    progressRow.hidden = true;
    // Indeterminate until the search reports (the shared worker protocol forwards planParking's
    // progress callback: the fraction of the evaluation budget spent).
    progressRow.innerHTML = '<progress aria-label="search progress" max="1" style="width: 40%"></progress> <span class="progress-text"></span> <button type="button">cancel</button>';
    progressRow.querySelector('button').addEventListener('click', () => cancelSearch());
    panel.append(progressRow);
    const progressBar = progressRow.querySelector('progress');
    const progressText = progressRow.querySelector('.progress-text');
    function showProgress() {
      const p = planner.progress;
      progressRow.hidden = !p;
      if (!p) return;
      if (p.fraction === null || p.fraction === undefined) {
        progressBar.removeAttribute('value');
        progressText.textContent = p.stage === 'queued' ? 'loading…' : 'searching…';
      } else {
        progressBar.value = p.fraction;
        progressText.textContent = `${Math.round(100 * p.fraction)} %${p.search ? ` (${p.search})` : ''}`;
      }
    }
    const readout = ctx.readout();
    const attemptsEl = document.createElement('p');
    attemptsEl.className = 'hint';
    panel.append(attemptsEl);

    // ---- plots & animation ----------------------------------------------------------------------
    const plotsEl = ctx.$('plots');
    const plots = {
      kappa: new SignalPlot(plotsEl, { title: 'curvature κ(s)', xLabel: 's [m]', series: [{ label: 'κ [1/m]' }] }),
      dkappa: new SignalPlot(plotsEl, { title: 'curvature rate κ̇(s)', xLabel: 's [m]', series: [{ label: 'κ̇ [1/m²]', color: '#dc2626' }] }),
      delta: new SignalPlot(plotsEl, { title: 'steering δ(t)', xLabel: 't [s]', series: [{ label: 'δ [rad]', color: '#7c3aed' }] }),
      v: new SignalPlot(plotsEl, { title: 'speed v(t) (< 0 backward)', xLabel: 't [s]', series: [{ label: 'v [m/s]', color: '#059669' }] }),
    };

    let carPose = null;
    const animator = new Animator(ctx.$('anim'), {
      onFrame: (t) => {
        if (!result) { carPose = null; return; }
        carPose = sampleAt(result.timing, 't', t, ['x', 'y', 'theta', 'delta', 's', 'v']);
        plots.kappa.setCursor(carPose.s);
        plots.dkappa.setCursor(carPose.s);
        plots.delta.setCursor(t);
        plots.v.setCursor(t);
        view.requestDraw();
      },
    });

    function concatenated(key) {
      const s = [], y = [];
      let offset = 0;
      for (const p of result.paths) {
        for (let i = 0; i < p.s.length; i++) { s.push(offset + p.s[i]); y.push(p[key][i]); }
        offset += p.length;
      }
      return [s, y];
    }

    function updatePlots() {
      if (!result) {
        for (const p of Object.values(plots)) p.setData([0, 1], [NaN, NaN]);
        return;
      }
      const km = result.kappaBound, dkm = result.dkappaBound;
      plots.kappa.setData(...concatenated('kappa'));
      plots.kappa.setBounds([-km, km]);
      plots.dkappa.setData(...concatenated('dkappa'));
      plots.dkappa.setBounds([-dkm, dkm]);
      plots.delta.setData(result.timing.t, result.timing.delta);
      plots.delta.setBounds([-state.car.maxSteer, state.car.maxSteer]);
      plots.v.setData(result.timing.t, result.timing.v);
      plots.v.setBounds([-1.5, 1.5]);
    }

    function showResult(ms) {
      readout.set({
        sequence: result.sequence,
        'max |κ|': `${format(result.kappaMax)} 1/m (κM ${format(result.kappaBound)})`,
        'max |κ̇|': `${format(result.dkappaMax)} 1/m² (κ̇M ${format(result.dkappaBound)})`,
        length: `${result.totalLength.toFixed(3)} m`,
        'J (cost)': format(result.cost),
        clearance: result.clearance === null ? 'no obstacles' : `${result.clearance.toFixed(3)} m`,
        duration: `${result.duration.toFixed(2)} s`,
        cusps: result.cusps.map((c) => `(${c.x.toFixed(2)}, ${c.y.toFixed(2)})`).join(' ') || 'none',
        'plan time': `${ms.toFixed(0)} ms (${result.warmStarted ? 'warm' : 'full search'}, ${result.evaluations} evaluations)`,
      });
      attemptsEl.textContent = 'Tried: ' + result.attempts.map((a) => `${a.sequence} ${a.feasible && a.cost !== null ? `✓ J = ${format(a.cost)}` : `✗ (${a.reason})`}`).join('; ');
      updatePlots();
      animator.setDuration(result.duration);
      if (fitOnResult) {
        fitOnResult = false;
        fitView(result.paths.flatMap((p) => Array.from(p.x, (x, i) => [x, p.y[i]])));
      }
    }
    let fitOnResult = false;

    // ---- presets --------------------------------------------------------------------------------
    /** Load a preset scene; `overrides` (a partial state, e.g. an embed's `state`) go on top. */
    function loadPreset(id, overrides = null) {
      const p = presets.find((q) => q.id === id);
      if (!p) return;
      applyPreset(p, overrides);
    }

    /** The note shown over the scene: the thesis scenes say what is placeholder. */
    function presetNote(p) {
      return p.id.startsWith('thesis')
        ? `${p.name}. ${p.note} The thesis gives no obstacle geometry and no car body: both are placeholders (body per spec §5.0).`
        : `${p.name}. ${p.note}`;
    }

    /** Load a scene (a shipped preset or one built by parkingScene) and plan it from scratch. */
    function applyPreset(p, overrides = null) {
      state.presetId = p.id;
      if (presets.some((q) => q.id === p.id)) presetSel.value = p.id;
      const o = p.options;
      Object.assign(state.car, o.car);
      Object.assign(state.start, o.start);
      Object.assign(state.goal, o.goal);
      state.goalMode = o.goalMode;
      state.weights = [...o.weights];
      state.maxPaths = o.maxPaths;
      // A family's preset (or a scene built by the builder) selects that family in the builder.
      if ([...famSel.options].some((x) => x.value === p.id) && state.family.family !== p.id) setFamily(p.id);
      if (overrides) mergeState(state, overrides);
      setObstacles(o.obstacles.map(fromPolygon));
      handles.start.set(state.start, { silent: true });
      handles.goal.set(state.goal, { silent: true });
      modeSel.value = state.goalMode;
      preferSel.value = state.prefer;
      maxPathsSlider.set(state.maxPaths);
      weightSliders.forEach((s, i) => s.set(state.weights[i]));
      steerSlider.set(state.car.maxSteer);
      rateSlider.set(state.car.maxCurvatureRate);
      for (const [k, sl] of Object.entries(carSliders)) sl.set(state.car[k]);
      syncFamilyPanel();
      noteEl.textContent = presetNote(p);
      fitView();
      fitOnResult = true;
      warm = null;
      state.warmStart = null;
      result = null;
      requestPlan({ cold: true });
    }

    function fitView(extra = []) {
      const pts = [[state.start.x, state.start.y], [state.goal.x, state.goal.y], ...state.obstacles.flatMap(worldPolygon), ...extra];
      const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
      view.fit([Math.min(...xs) - 3, Math.min(...ys) - 3, Math.max(...xs) + 3, Math.max(...ys) + 3], 0.03);
    }

    // ---- drawing --------------------------------------------------------------------------------
    function drawScene(ctx, v) {
      const carOpts = { ...state.car };
      // Goal slot outline.
      draw.car(ctx, v, state.goal, { ...carOpts, color: '#059669' });
      if (!result) return;
      if (state.show.swept) {
        // The occupancy span: the body outline at every second sample, lightly filled.
        const { rearOverhang: r, wheelbase: l, frontOverhang: f, width: w } = state.car;
        ctx.save();
        ctx.fillStyle = '#60a5fa14';
        ctx.strokeStyle = '#60a5fa55';
        ctx.lineWidth = 0.7;
        for (const p of result.paths) {
          for (let i = 0; i < p.x.length; i += 2) {
            const c = Math.cos(p.theta[i]), sn = Math.sin(p.theta[i]);
            ctx.beginPath();
            [[-r, -w / 2], [l + f, -w / 2], [l + f, w / 2], [-r, w / 2]].forEach(([a, b], k) => {
              const [sx, sy] = v.toScreen(p.x[i] + a * c - b * sn, p.y[i] + a * sn + b * c);
              if (k) ctx.lineTo(sx, sy); else ctx.moveTo(sx, sy);
            });
            ctx.closePath();
            ctx.fill();
            ctx.stroke();
          }
        }
        ctx.restore();
      }
      if (state.show.path) {
        result.paths.forEach((p) => draw.polyline(ctx, v, p.x, p.y, { color: p.direction > 0 ? '#111827' : '#dc2626', width: 2.2, dash: p.direction > 0 ? null : [7, 4] }));
        const cx = result.cusps.map((c) => c.x), cy = result.cusps.map((c) => c.y);
        draw.dots(ctx, v, cx, cy, { color: '#f59e0b', r: 5 });
      }
      if (carPose) draw.car(ctx, v, carPose, { ...carOpts, steer: carPose.delta, color: carPose.v < -1e-9 ? '#dc2626' : '#f59e0b' });
    }

    // ---- start ----------------------------------------------------------------------------------
    await ready;
    const list = call('parkingPresets');
    presets = list.ok ? list.value : [];
    for (const p of presets) {
      const o = document.createElement('option');
      o.value = p.id; o.textContent = p.name;
      presetSel.append(o);
    }
    if (location.hash === '#swept') state.show.swept = true;
    ctx.container.querySelector('[data-show="swept"]').checked = state.show.swept;
    if (ctx.restored && ctx.saved.obstacles) {
      // A permalink / embed state: the scene as saved (a full search, as after loading a preset).
      presetSel.value = state.presetId;
      setObstacles(state.obstacles);
      const p = presets.find((q) => q.id === state.presetId);
      if (p) noteEl.textContent = presetNote(p);
      warm = state.warmStart;
      requestPlan({ cold: !warm });
    } else if (presets.some((q) => q.id === state.presetId)) {
      loadPreset(state.presetId, ctx.saved);
    } else {
      // A built scene saved without its obstacles: rebuild it from the family sizes (or fall back
      // to the first preset).
      const r = call('parkingScene', familyOptions());
      if (r.ok && r.value.id === state.presetId) applyPreset(r.value, ctx.saved);
      else if (presets.length) loadPreset(presets[0].id, ctx.saved);
    }

    // Hooks for the end-to-end tests and the curious (window.kinolab in the console).
    return {
      view,
      handles,
      planner,
      /** True when the last finished plan is of the current scene and nothing is pending. */
      get settled() { return !planner.busy && !planner.queued && planner.done === planner.version; },
      /** World polygons of the obstacles, as sent to the planner. */
      polygons: () => state.obstacles.map(worldPolygon),
      addObstacle,
      loadPreset,
      buildFamilyScene,
      cancelSearch,
      ...handleHooks(view, handles), // handleClient, toClient(x, y), toWorld
    };

  },
});
