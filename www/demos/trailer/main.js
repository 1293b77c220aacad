// Truck-and-trailer lab (spec ch2 §2.2, §6, §8): drag the trailer's start and goal poses, set
// the hitch angle and steering at each end and the shaping parameters κ̈A, κ̈B, η1…η8; the core
// plans the trailer's η⁴-spline, inverts it into truck heading and steering, and the truck and
// trailer drive along it. The thesis' four optimisations run in a Web Worker.
import { ready, call } from '../../lib/kinolab.js';
import { WorldView } from '../../lib/view.js';
import { PoseHandle, handleHooks } from '../../lib/handles.js';
import { slider, buttons, format } from '../../lib/controls.js';
import { defineDemo, layout } from '../../lib/shell.js';
import { SignalPlot } from '../../lib/plot.js';
import { Animator, sampleAt, bracket } from '../../lib/anim.js';
import * as draw from '../../lib/draw.js';

const { PI } = Math;
const DEG = PI / 180;
/** Derivative order of each η (η1, η2 scale with length, η3, η4 with length², …). */
const ETA_ORDER = [1, 1, 2, 2, 3, 3, 4, 4];

// The thesis example (§2.2.3) with the corrected start heading: trailer θ1 = 3π/4, truck θ0 = π/2
// (the thesis prints them swapped; spec §0 item 1).
const THESIS = {
  start: { x: 18, y: 3, theta1: 3 * PI / 4, phi: -PI / 4, delta: PI / 12 },
  goal: { x: 0, y: 0, theta1: PI, phi: 0, delta: 0 },
};
/** The four thesis problems and the optima it reports (spec §6.3). */
const PROBLEMS = {
  '(2.84)': { objective: { steer: 1, length: 0 }, parameters: 'full', reported: { ddkappaA: -0.0783, ddkappaB: -0.124, eta: [35.14, 22.73, 70.40, -0.5326, -1367, -17.42, 7013, 214.6] } },
  '(2.86)': { objective: { steer: 1, length: 0 }, parameters: 'simple', reported: { ddkappaA: -0.0353, ddkappaB: -0.0825, eta: [30.33, 17.31, 0, 0, 0, 0, 0, 0] } },
  '(2.87)': { objective: { steer: 0.95, length: 0.05 }, parameters: 'full', reported: { ddkappaA: -0.0642, ddkappaB: -0.1401, eta: [28.14, 23.18, 19.28, 1.054, -737.7, -18.08, 885.3, 346.3] } },
  '(2.88)': { objective: { steer: 0.95, length: 0.05 }, parameters: 'simple', reported: { ddkappaA: -0.0341, ddkappaB: -0.1069, eta: [26.05, 15.78, 0, 0, 0, 0, 0, 0] } },
};
/** Shape families of Figs. 2.15–2.18 (spec §6.2): η3…η8 = 0. */
const FAMILIES = {
  'Fig. 2.15: κ̈A ∈ [−3, 3]': (v) => ({ ddkappaA: v, ddkappaB: 0, eta: [10, 10] }),
  'Fig. 2.16: κ̈B ∈ [−3, 3]': (v) => ({ ddkappaA: 0, ddkappaB: v, eta: [10, 10] }),
  'Fig. 2.17: η1 ∈ [4, 25]': (v) => ({ ddkappaA: 0, ddkappaB: 0, eta: [v, 10] }),
  'Fig. 2.18: η2 ∈ [4, 25]': (v) => ({ ddkappaA: 0, ddkappaB: 0, eta: [10, v] }),
};
const FAMILY_VALUES = {
  'Fig. 2.15: κ̈A ∈ [−3, 3]': [-3, -2, -1, 0, 1, 2, 3],
  'Fig. 2.16: κ̈B ∈ [−3, 3]': [-3, -2, -1, 0, 1, 2, 3],
  'Fig. 2.17: η1 ∈ [4, 25]': [4, 7.5, 11, 14.5, 18, 21.5, 25],
  'Fig. 2.18: η2 ∈ [4, 25]': [4, 7.5, 11, 14.5, 18, 21.5, 25],
};

/** The obstacle preset: a 2 m box on the thesis (2.86) optimum's path, halfway along it, and a
 *  wall segment south of the goal. */
const OBSTACLE_SCENE = [
  [[7.97, 5.87], [9.97, 5.87], [9.97, 7.87], [7.97, 7.87]],
  [[-6, -3.2], [4, -3.2], [4, -2.4], [-6, -2.4]],
];
export default defineDemo({
  id: 'trailer',
  url: import.meta.url,
  title: 'Truck and trailer',
  subtitle: 'η⁴-spline trailer paths, flatness-based steering, minimum-steering optimisation (Lini 2012, §2.2)',
  html: layout({
    label: "plan view: drag the trailer's start and goal poses",
    hint: `The discs are the trailer-axle midpoints A (start) and B (goal); the small disc turns the trailer
        heading θ1. The truck's heading follows from the hitch angle φ = θ0 − θ1 set in the panel. Grey polygons are obstacles: drag one to move it;
        a body overlapping one turns red. Drag the background to
        pan, scroll to zoom; a selected pose moves with the arrow keys, [ and ] turn it.`,
  }),
  keys: ['deltaMax', 'length', 'clearance', 'collides'],
  state: () => ({
    truck: { d0: 3, d1: 4 },
    limit: { on: true, value: 0.8 },
    start: { ...THESIS.start },
    goal: { ...THESIS.goal },
    params: { ddkappaA: -0.0353, ddkappaB: -0.0825, eta: [30.33, 17.31, 0, 0, 0, 0, 0, 0] },
    direction: 'forward',
    fromCurrent: false,
    lambda2: 0.05,
    simulate: true,
    speed: 2,
    samples: 300,
    family: null,
    /** Obstacle polygons [[x, y], …] (drag one to move it). */
    obstacles: [],
  }),
  async setup(ctx) {
    let result = null;
    let familyPaths = [];
    let version = 0; // bumps whenever the configurations or the truck change
    let lastOptimisation = null;

    const { state, banner, panel } = ctx;
    const warnEl = ctx.$('warnings');
    const view = ctx.view(new WorldView(ctx.$('canvas'), { center: [8, 3], scale: 30, onDraw: drawScene }));

    // ---- configurations ----------------------------------------------------------------------------
    const config = (c) => ({ x: c.x, y: c.y, theta1: c.theta1, theta0: c.theta1 + c.phi, delta: c.delta });
    const chord = () => Math.max(Math.hypot(state.goal.x - state.start.x, state.goal.y - state.start.y), 0.5);
    let lastChord = chord();

    function onPose(which) {
      return (pose) => {
        state[which].x = pose.x;
        state[which].y = pose.y;
        state[which].theta1 = pose.theta;
        // Keep the path shape roughly while the chord changes: η scale with length^order.
        const ratio = chord() / lastChord;
        if (Number.isFinite(ratio) && ratio > 0) {
          state.params.eta = state.params.eta.map((e, i) => e * ratio ** ETA_ORDER[i]);
          syncParamSliders();
        }
        lastChord = chord();
        version++;
        solve();
      };
    }
    const handles = {
      start: new PoseHandle(view, { x: state.start.x, y: state.start.y, theta: state.start.theta1, label: 'A', color: '#2563eb', onChange: onPose('start') }),
      goal: new PoseHandle(view, { x: state.goal.x, y: state.goal.y, theta: state.goal.theta1, label: 'B', color: '#dc2626', onChange: onPose('goal') }),
    };

    // Obstacles move by dragging their inside (registered before the pose handles, so the handles win).
    let dragObstacle = null;
    view.items.unshift({
      hit: (sx, sy, v) => state.obstacles.some((o) => inPolygon(v.toWorld(sx, sy), o)),
      grab: (wx, wy) => {
        const i = state.obstacles.findIndex((o) => inPolygon([wx, wy], o));
        dragObstacle = i < 0 ? null : { i, last: [wx, wy] };
      },
      drag: (wx, wy) => {
        if (!dragObstacle) return;
        const [lx, ly] = dragObstacle.last;
        state.obstacles[dragObstacle.i] = state.obstacles[dragObstacle.i].map(([x, y]) => [x + wx - lx, y + wy - ly]);
        dragObstacle.last = [wx, wy];
        solve();
      },
      end: () => { dragObstacle = null; },
    });

    // ---- controls ----------------------------------------------------------------------------------
    const h = ctx.section;
    const toggle = (label, checked, onChange) => {
      const l = document.createElement('label');
      l.innerHTML = `<input type="checkbox" ${checked ? 'checked' : ''}> ${label}`;
      l.querySelector('input').addEventListener('change', (e) => onChange(e.target.checked));
      return l;
    };

    h('Presets');
    buttons(panel, {
      'Thesis §2.2.3': () => loadThesis(PROBLEMS['(2.86)'].reported),
      'base case (κ̈ = 0, η = 10)': () => loadThesis({ ddkappaA: 0, ddkappaB: 0, eta: [10, 10, 0, 0, 0, 0, 0, 0] }),
      'push it back (backward)': () => pushBack(),
      'obstacle in the way': () => loadObstacles(),
      'clear obstacles': () => { state.obstacles = []; solve(); },
    });
    const famRow = buttons(panel, Object.fromEntries(Object.keys(FAMILIES).map((k) => [k.split(':')[0], () => showFamily(k)])));
    famRow.title = 'shape families of the thesis (spec §6.2), drawn faint behind the current path';
    buttons(panel, Object.fromEntries(Object.entries(PROBLEMS).map(([k, p]) => [`thesis optimum ${k}`, () => loadThesis(p.reported)])));

    h('Optimise (thesis problems)');
    const optRow = buttons(panel, Object.fromEntries(Object.keys(PROBLEMS).map((k) => [`Solve ${k}`, () => optimise(k)])), 'presets optimise');
    const optNote = document.createElement('p');
    optNote.className = 'hint';
    optNote.textContent = '(2.84), (2.87): all ten parameters; (2.86), (2.88): κ̈A, κ̈B, η1, η2. (2.84), (2.86) minimise δ_max; (2.87), (2.88) minimise J = λ1 δ_max + λ2 s_f (thesis: λ2 = 0.05).';
    panel.append(optNote);
    slider(panel, { label: 'λ2', min: 0, max: 0.5, step: 0.01, value: state.lambda2, title: 'weight of the length in J = λ1 δ_max + λ2 s_f for (2.87), (2.88); λ1 = 1 − λ2', onInput: (v) => { state.lambda2 = v; } });
    const optToggles = document.createElement('div');
    optToggles.className = 'toggles';
    optToggles.append(toggle('start from the current parameters (else κ̈ = 0, η = (d, d, 0…))', state.fromCurrent, (v) => { state.fromCurrent = v; }));
    panel.append(optToggles);

    h('Vehicle');
    const d0Slider = slider(panel, { label: 'd0', min: 1, max: 8, step: 0.1, value: state.truck.d0, unit: 'm', title: 'truck wheelbase', onInput: (v) => { state.truck.d0 = v; version++; solve(); } });
    const d1Slider = slider(panel, { label: 'd1', min: 1, max: 12, step: 0.1, value: state.truck.d1, unit: 'm', title: 'trailer axle to hitch', onInput: (v) => { state.truck.d1 = v; version++; solve(); } });
    slider(panel, { label: 'δM', min: 0.1, max: 1.5, step: 0.01, value: state.limit.value, unit: 'rad', title: 'steering limit (an assumption: the thesis gives none)', onInput: (v) => { state.limit.value = v; version++; solve(); } });
    const limToggles = document.createElement('div');
    limToggles.className = 'toggles';
    limToggles.append(toggle('enforce the steering limit δM in the optimisation', state.limit.on, (v) => { state.limit.on = v; version++; solve(); }));
    panel.append(limToggles);

    const dirRow = document.createElement('div');
    dirRow.className = 'toggles';
    dirRow.innerHTML = `<label><input type="radio" name="dir" value="forward" ${state.direction === 'forward' ? 'checked' : ''}> forward (truck pulls)</label>
  <label><input type="radio" name="dir" value="backward" ${state.direction === 'backward' ? 'checked' : ''}> backward (truck pushes)</label>`;
    dirRow.addEventListener('change', (e) => { state.direction = e.target.value; version++; solve(); });
    panel.append(dirRow);

    const endSliders = {};
    for (const [which, name] of [['start', 'Start A'], ['goal', 'Goal B']]) {
      h(`${name}: hitch and steering`);
      endSliders[which] = {
        phi: slider(panel, { label: 'φ', min: -85, max: 85, step: 0.5, value: state[which].phi / DEG, unit: '°', title: 'hitch angle θ0 − θ1', onInput: (v) => { state[which].phi = v * DEG; version++; solve(); } }),
        delta: slider(panel, { label: 'δ', min: -85, max: 85, step: 0.5, value: state[which].delta / DEG, unit: '°', title: 'steering angle', onInput: (v) => { state[which].delta = v * DEG; version++; solve(); } }),
      };
    }

    h('Shape parameters (free)');
    const ddSliders = {
      ddkappaA: slider(panel, { label: 'κ̈A', min: -3, max: 3, step: 0.001, value: state.params.ddkappaA, unit: '1/m³', onInput: (v) => { state.params.ddkappaA = v; solve(); } }),
      ddkappaB: slider(panel, { label: 'κ̈B', min: -3, max: 3, step: 0.001, value: state.params.ddkappaB, unit: '1/m³', onInput: (v) => { state.params.ddkappaB = v; solve(); } }),
    };
    const ETA_RANGE = [null, null, 400, 400, 8000, 8000, 1.6e4, 1.6e4];
    const etaSliders = [];
    for (let i = 0; i < 8; i++) {
      const log = i < 2;
      etaSliders.push(slider(panel, {
        label: `η${i + 1}`,
        min: log ? 1 : -ETA_RANGE[i],
        max: log ? 100 : ETA_RANGE[i],
        step: log ? undefined : ETA_RANGE[i] / 1000,
        log,
        value: state.params.eta[i],
        unit: ETA_ORDER[i] === 1 ? 'm' : `m${'⁰¹²³⁴'[ETA_ORDER[i]]}`,
        title: ['curve speed at A', 'curve speed at B', 'tangential acceleration at A', 'tangential acceleration at B',
          'tangential jerk at A', 'tangential jerk at B', 'jerk derivative at A', 'jerk derivative at B'][i],
        onInput: (v) => { state.params.eta[i] = v; solve(); },
      }));
    }
    buttons(panel, { 'η3…η8 = 0': () => { state.params.eta = state.params.eta.map((e, i) => (i < 2 ? e : 0)); syncParamSliders(); solve(); } });

    h('Display');
    const dispToggles = document.createElement('div');
    dispToggles.className = 'toggles';
    dispToggles.append(toggle('open-loop simulation check (integrates the model with the computed inputs)', state.simulate, (v) => { state.simulate = v; solve(); }));
    panel.append(dispToggles);
    slider(panel, { label: 'speed', min: 0.5, max: 10, step: 0.1, value: state.speed, unit: 'm/s', title: 'trailer speed in the animation', onInput: (v) => { state.speed = v; updateAnimation(); } });

    h('Result');
    const readout = ctx.readout();

    // ---- plots & animation -------------------------------------------------------------------------
    const plotsEl = ctx.$('plots');
    const plots = {
      delta: new SignalPlot(plotsEl, { title: 'steering angle δ(s)', xLabel: 's [m]', series: [{ label: 'δ [rad]', color: '#2563eb' }] }),
      phi: new SignalPlot(plotsEl, { title: 'hitch angle φ(s) = θ0 − θ1', xLabel: 's [m]', series: [{ label: 'φ [rad]', color: '#d97706' }] }),
      kappa: new SignalPlot(plotsEl, { title: 'trailer-path curvature κ(s)', xLabel: 's [m]', series: [{ label: 'κ [1/m]', color: '#059669' }] }),
    };

    let pose = null;
    const animator = new Animator(ctx.$('anim'), {
      onFrame: (t) => {
        if (!result) return;
        const s = Math.min(t * state.speed, result.length);
        pose = { ...poseAt(s), s };
        for (const p of Object.values(plots)) p.setCursor(s);
        view.requestDraw();
      },
    });
    const poseAt = (s) => sampleAt(result, 's', s, ['x', 'y', 'theta1', 'x0', 'y0', 'theta0', 'delta']);

    // ---- solving -----------------------------------------------------------------------------------
    function options(extra = {}) {
      return {
        truck: { ...state.truck, ...(state.limit.on ? { maxSteer: state.limit.value } : {}) },
        start: config(state.start),
        goal: config(state.goal),
        direction: state.direction,
        params: { ddkappaA: state.params.ddkappaA, ddkappaB: state.params.ddkappaB, eta: state.params.eta.slice() },
        samples: state.samples,
        simulate: state.simulate,
        ...(state.obstacles.length ? { obstacles: state.obstacles.map((o) => o.map((v) => v.slice())) } : {}),
        ...extra,
      };
    }

    function solve() {
      const o = options();
      const r = ctx.solve('planTrailer', o, { readout, timeKey: 'plan time' });
      if (!r.ok) {
        view.requestDraw();
        ctx.planned(result);
        return;
      }
      show(r.value);
      ctx.planned(result, { fn: 'planTrailer', options: o });
    }

    function show(value) {
      result = value;
      const warnings = [...result.warnings];
      if (lastOptimisation) warnings.push(lastOptimisation);
      warnEl.hidden = warnings.length === 0;
      warnEl.textContent = warnings.join(' ');
      const e = result.ends;
      readout.set({
        'δ_max': `${result.deltaMax.toFixed(4)} rad (${(result.deltaMax / DEG).toFixed(2)}°)`,
        's_f': `${result.length.toFixed(3)} m`,
        'J = λ1 δ_max + λ2 s_f': ((1 - state.lambda2) * result.deltaMax + state.lambda2 * result.length).toFixed(4),
        'κA, κ̇A': `${format(e.start.kappa)}, ${format(e.start.dkappa)}`,
        'κB, κ̇B': `${format(e.goal.kappa)}, ${format(e.goal.dkappa)}`,
        'open-loop drift': result.simulation ? `${result.simulation.maxDrift.toExponential(2)} m` : '—',
        'clearance to obstacles': state.obstacles.length
          ? (result.collides ? `${result.clearance.toFixed(3)} m — collides (obstacle ${result.collision.obstacle}, s = ${result.collision.s.toFixed(2)} m)` : `${result.clearance.toFixed(3)} m`)
          : '—',
      });
      refreshPlots();
      updateAnimation();
      view.requestDraw();
    }

    function refreshPlots() {
      if (!result) return;
      const L = result.length;
      plots.delta.setData(result.s, result.delta);
      plots.delta.setBounds(state.limit.on ? [-state.limit.value, state.limit.value] : []);
      plots.delta.setTargets([{ x: 0, y: state.start.delta }, { x: L, y: state.goal.delta }]);
      plots.phi.setData(result.s, result.phi);
      plots.phi.setTargets([{ x: 0, y: state.start.phi }, { x: L, y: state.goal.phi }]);
      plots.kappa.setData(result.s, result.kappa);
    }

    function updateAnimation() {
      if (!result) return;
      animator.setDuration(result.length / state.speed);
    }

    // ---- optimisation in a worker ------------------------------------------------------------------
    const worker = ctx.worker();
    const inWorker = (opts) => worker.start('planTrailer', opts);

    let busy = false;
    async function optimise(name) {
      if (busy) return null;
      const p = PROBLEMS[name];
      const weighted = p.objective.length > 0;
      const objective = weighted ? { steer: 1 - state.lambda2, length: state.lambda2 } : p.objective;
      const opts = options({ optimize: true, objective, parameters: p.parameters, simulate: false });
      if (!state.fromCurrent) delete opts.params;
      busy = true;
      const asked = version;
      for (const b of optRow.querySelectorAll('button')) b.disabled = true;
      readout.set({ optimiser: `running ${name}…` });
      const r = await inWorker(opts);
      busy = false;
      for (const b of optRow.querySelectorAll('button')) b.disabled = false;
      if (!r.ok) {
        readout.set({ optimiser: `${name} failed` });
        banner.show(r.error.message);
        return r;
      }
      const o = r.value.optimizer;
      readout.set({ optimiser: `${name}: ${o.evaluations} evaluations, ${o.runs} runs, ${o.converged ? 'converged' : 'budget spent'}, ${r.ms.toFixed(0)} ms; penalised J ${o.startCost.toFixed(4)} → ${o.cost.toFixed(4)}` });
      if (asked !== version) {
        lastOptimisation = `The configuration changed while ${name} was running; its result was discarded — run it again.`;
        solve();
        lastOptimisation = null;
        return r;
      }
      state.params = { ddkappaA: r.value.params.ddkappaA, ddkappaB: r.value.params.ddkappaB, eta: Array.from(r.value.params.eta) };
      syncParamSliders();
      solve(); // re-plan on the main thread with the display options (simulation, samples)
      return r;
    }

    // ---- presets -----------------------------------------------------------------------------------
    function syncParamSliders() {
      ddSliders.ddkappaA.set(state.params.ddkappaA);
      ddSliders.ddkappaB.set(state.params.ddkappaB);
      etaSliders.forEach((s, i) => s.set(state.params.eta[i]));
    }

    function setParams(p) {
      const eta = [...p.eta, 0, 0, 0, 0, 0, 0, 0, 0].slice(0, 8);
      state.params = { ddkappaA: p.ddkappaA, ddkappaB: p.ddkappaB, eta };
      syncParamSliders();
    }

    function loadThesis(params, keepFamily = false, reversed = false) {
      state.start = { ...(reversed ? THESIS.goal : THESIS.start) };
      state.goal = { ...(reversed ? THESIS.start : THESIS.goal) };
      state.direction = reversed ? 'backward' : 'forward';
      dirRow.querySelector(`input[value=${state.direction}]`).checked = true;
      state.truck = { d0: 3, d1: 4 };
      d0Slider.set(3);
      d1Slider.set(4);
      if (!keepFamily) { state.family = null; familyPaths = []; }
      state.obstacles = [];
      handles.start.set({ x: state.start.x, y: state.start.y, theta: state.start.theta1 }, { silent: true });
      handles.goal.set({ x: state.goal.x, y: state.goal.y, theta: state.goal.theta1 }, { silent: true });
      for (const w of ['start', 'goal']) {
        endSliders[w].phi.set(state[w].phi / DEG);
        endSliders[w].delta.set(state[w].delta / DEG);
      }
      lastChord = chord();
      setParams(params);
      version++;
      view.fit([-6, -6, 21, 12], 0.03);
      solve();
    }

    /** The thesis manoeuvre reversed: the truck pushes the trailer from the goal back to the start
     *  along the same path (reversal identity, spec §3.3: κ̈ and the odd-order η change sign). */
    function loadObstacles() {
      loadThesis(PROBLEMS['(2.86)'].reported);
      state.obstacles = OBSTACLE_SCENE.map((o) => o.map((v) => v.slice()));
      solve();
    }

    function pushBack() {
      const p = PROBLEMS['(2.86)'].reported;
      const e = p.eta;
      loadThesis({ ddkappaA: -p.ddkappaB, ddkappaB: -p.ddkappaA, eta: [e[1], e[0], -e[3], -e[2], e[5], e[4], -e[7], -e[6]] }, false, true);
    }

    function showFamily(name) {
      state.family = name;
      familyPaths = familyOf(name);
      // The current path is the family's base case (κ̈A = κ̈B = 0, η1 = η2 = 10), a member of all four.
      loadThesis({ ddkappaA: 0, ddkappaB: 0, eta: [10, 10] }, true);
    }

    /** The faint paths of a shape family (thesis configuration). */
    function familyOf(name) {
      if (!FAMILY_VALUES[name]) return [];
      return FAMILY_VALUES[name].map((v) => {
        const p = FAMILIES[name](v);
        const r = call('planTrailer', { ...options({ simulate: false, samples: 200 }), truck: { d0: 3, d1: 4 }, start: config(THESIS.start), goal: config(THESIS.goal), direction: 'forward', params: p });
        return r.ok ? { x: r.value.x, y: r.value.y, v } : null;
      }).filter(Boolean);
    }

    // ---- drawing -----------------------------------------------------------------------------------
    const centroid = (o) => o.reduce(([a, b], [x, y]) => [a + x / o.length, b + y / o.length], [0, 0]);

    function inPolygon([px, py], o) {
      let odd = false;
      for (let k = 0, j = o.length - 1; k < o.length; j = k++) {
        const [ax, ay] = o[k], [bx, by] = o[j];
        if ((ay > py) !== (by > py) && px < ax + ((py - ay) * (bx - ax)) / (by - ay)) odd = !odd;
      }
      return odd;
    }

    function drawObstacles(ctx, v) {
      const hit = result?.collides ? result.collision.obstacle - 1 : -1;
      state.obstacles.forEach((o, i) => {
        ctx.beginPath();
        o.forEach(([x, y], k) => { const [sx, sy] = v.toScreen(x, y); if (k) ctx.lineTo(sx, sy); else ctx.moveTo(sx, sy); });
        ctx.closePath();
        ctx.fillStyle = i === hit ? '#fca5a5' : '#9ca3afaa';
        ctx.strokeStyle = i === hit ? '#dc2626' : '#4b5563';
        ctx.lineWidth = 1.5;
        ctx.fill();
        ctx.stroke();
        const [cx, cy] = v.toScreen(...centroid(o));
        ctx.fillStyle = '#1f2937';
        ctx.font = '12px system-ui, sans-serif';
        ctx.fillText(String(i + 1), cx - 3, cy + 4);
      });
    }

    /** Does the truck / trailer overlap an obstacle at arc length s (the core's per-sample flags)? */
    function hitAt(s) {
      if (!result?.hits) return { truck: false, trailer: false };
      const n = result.s.length;
      const i = Math.max(0, Math.min(n - 1, Math.round((s / result.length) * (n - 1))));
      return { truck: result.hits.truck[i] === 1, trailer: result.hits.trailer[i] === 1 };
    }

    function trailerBody(ctx, v, p, red = false) {
      const { d1 } = state.truck;
      const c = Math.cos(p.theta1), s = Math.sin(p.theta1);
      const w2 = 1.1, back = 1.4, front = Math.max(0.6, d1 - 1.2);
      const pt = (a, b) => v.toScreen(p.x + a * c - b * s, p.y + a * s + b * c);
      ctx.save();
      ctx.fillStyle = red ? '#ef444488' : '#6b728055';
      ctx.strokeStyle = red ? '#b91c1c' : '#374151';
      ctx.lineWidth = 2;
      ctx.beginPath();
      [[-back, -w2], [front, -w2], [front, w2], [-back, w2]].forEach(([a, b], i) => { const [x, y] = pt(a, b); if (i) ctx.lineTo(x, y); else ctx.moveTo(x, y); });
      ctx.closePath(); ctx.fill(); ctx.stroke();
      // drawbar to the hitch
      const [fx, fy] = pt(front, 0);
      const [hx, hy] = v.toScreen(p.x0, p.y0);
      ctx.beginPath(); ctx.moveTo(fx, fy); ctx.lineTo(hx, hy); ctx.stroke();
      ctx.fillStyle = '#1f2937';
      for (const b of [-w2 + 0.2, w2 - 0.2]) {
        ctx.beginPath();
        [[-0.4, b - 0.13], [0.4, b - 0.13], [0.4, b + 0.13], [-0.4, b + 0.13]].forEach(([a, bb], i) => { const [x, y] = pt(a, bb); if (i) ctx.lineTo(x, y); else ctx.moveTo(x, y); });
        ctx.closePath(); ctx.fill();
      }
      ctx.beginPath(); ctx.arc(hx, hy, 4, 0, 2 * PI); ctx.fill();
      ctx.restore();
    }

    function drawScene(ctx, v) {
      for (const f of familyPaths) draw.polyline(ctx, v, f.x, f.y, { color: '#c4b5fd', width: 1.5 });
      drawObstacles(ctx, v);
      if (!result) return;
      draw.polyline(ctx, v, result.x0, result.y0, { color: '#93c5fd', width: 1.5, dash: [6, 4] });
      draw.polyline(ctx, v, result.x, result.y, { color: '#111827', width: 2.5 });
      if (result.simulation) draw.polyline(ctx, v, result.simulation.x, result.simulation.y, { color: '#f43f5e', width: 1, dash: [2, 3] });
      if (result.hits) {
        // Path samples where a body overlaps an obstacle, in red.
        const { x, y } = result;
        ctx.fillStyle = '#dc2626';
        for (let i = 0; i < x.length; i++) {
          if (result.hits.truck[i] || result.hits.trailer[i]) { const [sx, sy] = v.toScreen(x[i], y[i]); ctx.fillRect(sx - 2, sy - 2, 4, 4); }
        }
      }
      if (pose) {
        const hit = hitAt(pose.s);
        trailerBody(ctx, v, pose, hit.trailer);
        draw.car(ctx, v, { x: pose.x0, y: pose.y0, theta: pose.theta0 },
          { wheelbase: state.truck.d0, rearOverhang: 0.9, frontOverhang: 1.1, width: 2.2, steer: pose.delta, color: hit.truck ? '#dc2626' : '#2563eb' });
      }
    }

    // ---- start -------------------------------------------------------------------------------------
    await ready;
    view.fit([-6, -6, 21, 12], 0.03);
    if (state.family) familyPaths = familyOf(state.family);
    solve();
    animator.seek(0);

    // Hooks for the end-to-end tests and for the curious (window.kinolab in the console).
    const hooks = handleHooks(view, handles);
    return {
      get busy() { return busy; },
      view,
      handles,
      plots,
      animator,
      optimise,
      /** Truck rear-axle positions of the animation at `n` instants over its duration. */
      animationPath(n = 11) {
        if (!result) return [];
        const out = [];
        for (let i = 0; i < n; i++) {
          const p = poseAt((result.length * i) / (n - 1));
          out.push([p.x0, p.y0, p.theta0]);
        }
        return out;
      },
      ...hooks, // handleClient(which = 'start' | 'goal', part = 'pos' | 'head'), toClient, toWorld
      /** Client coordinates of obstacle i's centroid (to drag it). */
      obstacleClient(i) { return hooks.toClient(...centroid(state.obstacles[i])); },
      loadObstacles,
      bracket,
    };

  },
});
