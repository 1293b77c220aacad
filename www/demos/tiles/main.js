// Tile-planner lab: a grid world to paint, start and goal, the lifted search animated (the cells
// of expanded lifted vertices), then the executed tiles and the vehicle; RRT / T-RRT trees on the
// same map; a cost table for H = 4, 5, 6 and 20 seeded RRT runs. Plans run in a Web Worker
// through the shared protocol of www/lib/worker.js (a newer plan cancels the running one); the
// world (cells, start, goal), the planner and its parameters are the permalink state.
import { ready } from '../../lib/kinolab.js';
import { WorldView } from '../../lib/view.js';
import { clientPoint, localPoint } from '../../lib/canvas.js';
import { defineDemo } from '../../lib/shell.js';
import { Animator, sampleAt } from '../../lib/anim.js';

/** The preset worlds: a grid (0 = obstacle, else the speed limit or cost rate), start, goal. */
function preset(name) {
  const cols = 24, rows = 24;
  const border = (fill) => Array.from({ length: cols * rows }, (_, i) => {
    const k = i % cols, r = Math.floor(i / cols);
    return r === 0 || r === rows - 1 || k === 0 || k === cols - 1 ? 0 : fill;
  });
  const set = (c, k, r, v) => { c[r * cols + k] = v; };
  if (name === 'lanes') {
    // The direct 2 lane (rows 1–4) between 3.5 run-ups; behind walls a 1.25 lane, the 3.5 fast
    // lane (the long way round, T3) and a 2.5 lane.
    const c = border(3.5);
    for (let k = 8; k <= 15; k++) {
      for (let r = 1; r < rows - 1; r++) {
        set(c, k, r, r <= 4 ? 2 : r === 5 || r === 10 || r === 18 ? 0 : r <= 9 ? 1.25 : r <= 17 ? 3.5 : 2.5);
      }
    }
    return { grid: { cols, rows, cellSize: 4, cells: c }, start: { x: 10, y: 10, theta: 0, v: 1.25 }, goal: { col: 21, row: 2 }, vehicle: { model: 'particle' } };
  }
  if (name === 'maze') {
    const c = border(2);
    for (let r = 1; r <= 18; r++) { set(c, 11, r, 0); set(c, 12, r, 0); }
    // The slow short-cut at row 8, one row below the start–goal line.
    for (let k = 9; k <= 14; k++) { set(c, k, 8, 1.25); set(c, k, 7, 0); set(c, k, 9, 0); }
    for (let k = 1; k < cols - 1; k++) for (let r = 19; r <= 22; r++) set(c, k, r, 3.5);
    for (let r = 3; r <= 15; r++) if (r !== 9) { set(c, 5, r, 0); set(c, 18, r, 0); }
    for (let k = 1; k <= 4; k++) set(c, k, 15, 0);
    for (let k = 19; k <= 22; k++) set(c, k, 15, 0);
    return { grid: { cols, rows, cellSize: 4, cells: c }, start: { x: 30, y: 38, theta: 0, v: 1 }, goal: { col: 16, row: 9 }, vehicle: { model: 'particle' } };
  }
  if (name === 'aircraft') {
    // Cost 6 but for a cheap L-shaped lane (south along column 1, east along row 2): its corner
    // cell cannot be turned in by the aircraft (r_min 2023 m, cells of 2 km).
    const n = 12, m = 13, c = Array(n * m).fill(6);
    for (let r = 2; r <= 11; r++) c[r * n + 1] = 1;
    for (let k = 1; k <= 10; k++) c[2 * n + k] = 1;
    return { grid: { cols: n, rows: m, cellSize: 2000, cells: c }, start: { x: 3000, y: 23000, theta: -Math.PI / 2, v: 85 }, goal: { col: 10, row: 2 }, vehicle: { model: 'aircraft' }, dt: 2 };
  }
  return { grid: { cols: 12, rows: 12, cellSize: 4, cells: Array(144).fill(2.5) }, start: { x: 2, y: 2, theta: 0, v: 1 }, goal: { col: 10, row: 10 }, vehicle: { model: 'particle' } };
}


/** A preset as the demo's world state (dt: null when the planner's default applies). */
function world(name) {
  const p = preset(name);
  return { preset: name, grid: p.grid, start: p.start, goal: p.goal, vehicle: p.vehicle, dt: p.dt ?? null };
}

const DEFAULT_PRESET = 'maze';

export default defineDemo({
  id: 'tiles',
  url: import.meta.url,
  title: 'Hierarchical tile planner (TILEPLAN)',
  subtitle: 'lifted H-history search, effective target sets, MPC on clarabel — against kinodynamic RRT and T-RRT (Cowlagi &amp; Tsiotras)',
  css: ['tiles.css'],
  html: `<div class="banner" id="error" hidden></div>
  <main class="demo">
    <section class="stage">
      <canvas id="canvas" aria-label="tile map: paint obstacles and speed zones, set the start and the goal"></canvas>
      <div id="anim"></div>
      <p class="hint">Click or drag on the map with the chosen tool: paint obstacles or speed zones (darker = slower),
        set the start (shift-click: heading towards the click) or the goal cell; the plan follows when you let go.
        Light overlay: lifted vertices expanded; black: the geometric (single-edge) channel; blue: the executed
        trajectory; green: RRT / T-RRT tree and path. Drag outside the map (or with the pan tool) to pan, scroll to zoom.</p>
    </section>
    <aside class="panel" id="panel">
      <h2>World</h2>
      <div class="row"><label>preset <select id="preset" aria-label="preset">
        <option value="lanes">lanes</option><option value="maze">maze</option><option value="aircraft">aircraft</option><option value="empty">empty</option>
      </select></label></div>
      <div class="row"><label>tool <select id="tool" aria-label="tool">
        <option value="0">obstacle</option><option value="1.25">v 1.25</option><option value="2">v 2</option>
        <option value="2.5">v 2.5</option><option value="3.5">v 3.5</option><option value="start">start</option><option value="goal">goal</option><option value="pan">pan</option>
      </select></label></div>
      <h2>Planner</h2>
      <div class="row"><label>planner <select id="planner" aria-label="planner"><option>tiles</option><option>rrt</option><option>t-rrt</option></select></label>
        <label>H <select id="H" aria-label="H"><option>1</option><option>2</option><option>3</option><option>4</option><option>5</option><option>6</option></select></label>
        <label title="estimate: a kinematic price during the search, TILEPLAN on the path found; exact: TILEPLAN prices every edge the search pops (slower)">pricing <select id="pricing" aria-label="pricing"><option>estimate</option><option>exact</option></select></label></div>
      <div class="row"><label>δ <input id="delta" type="number" step="0.5" min="0.1" style="width:4em" aria-label="delta"></label>
        <label>seed <input id="seed" type="number" min="0" style="width:4em" aria-label="seed"></label></div>
      <div class="row"><button type="button" id="plan">plan</button><button type="button" id="table">cost table</button><button type="button" id="cancel">cancel</button>
        <progress id="progress" max="1" value="0" aria-label="planner progress"></progress></div>
      <h2>Result</h2>
      <div id="readout" aria-live="polite"></div>
      <table class="costs" id="costs"></table>
    </aside>
  </main>`,
  keys: ['success', 'cost', 'channel.length', 'stats.expanded', 'stats.solves', 'stats.nodes'],
  samples: (r) => ({ t: r.t, x: r.x, y: r.y, theta: r.theta, v: r.v, a: r.a, omega: r.omega }),
  state: () => ({ ...world(DEFAULT_PRESET), planner: 'tiles', H: 4, pricing: 'estimate', delta: 1, seed: 1 }),
  async setup(ctx) {
    const { state, banner } = ctx;
    const $ = ctx.$;
    let result = null, rrtResult = null; // the last tiles and RRT / T-RRT results on this world
    let lastResult = null, plans = 0, planning = false, animating = false;
    let reveal = 1, revealRaf = 0, planTimer = null, planId = 0;
    const reducedMotion = () => matchMedia('(prefers-reduced-motion: reduce)').matches;

    const view = ctx.view(new WorldView($('canvas'), { center: [48, 48], scale: 6, onDraw: drawScene }));
    const size = () => [state.grid.cols * state.grid.cellSize, state.grid.rows * state.grid.cellSize];
    const fitView = () => { const [w, h] = size(); view.fit([0, 0, w, h], 0.03); };

    // ---- drawing --------------------------------------------------------------------------------
    function cellColor(v) {
      if (v <= 0) return '#222';
      if (state.vehicle.model === 'aircraft') { const g = Math.round(255 - v * 25); return `rgb(${g},${g},${g})`; }
      const t = Math.min(1, v / 3.5); const g = Math.round(120 + 130 * t); return `rgb(${g},${Math.round(g * 0.9)},${Math.round(150 + 100 * t)})`;
    }
    /** The current trajectory shown: the tiles plan when it succeeded, else the RRT's. */
    const shown = () => (result?.success ? result : rrtResult?.success ? rrtResult : null);

    function drawScene(c, v) {
      const g = state.grid, cs = g.cellSize, d = cs * v.scale;
      const cell = (k, r) => { const [x, y] = v.toScreen(k * cs, (r + 1) * cs); return [x, y]; };
      for (let r = 0; r < g.rows; r++) for (let k = 0; k < g.cols; k++) {
        c.fillStyle = cellColor(g.cells[r * g.cols + k]);
        const [x, y] = cell(k, r);
        c.fillRect(x, y, d + 0.5, d + 0.5);
      }
      c.save();
      c.strokeStyle = 'rgba(0,0,0,0.08)';
      c.lineWidth = 1;
      c.beginPath();
      const [x0, y0] = v.toScreen(0, g.rows * cs), [x1, y1] = v.toScreen(g.cols * cs, 0);
      for (let k = 0; k <= g.cols; k++) { c.moveTo(x0 + k * d, y0); c.lineTo(x0 + k * d, y1); }
      for (let r = 0; r <= g.rows; r++) { c.moveTo(x0, y1 - r * d); c.lineTo(x1, y1 - r * d); }
      c.stroke();
      const center = ([k, r]) => v.toScreen((k + 0.5) * cs, (r + 0.5) * cs);
      if (result) {
        const order = result.stats.order, n = Math.floor((order.length / 2) * Math.min(1, reveal * 2));
        c.fillStyle = 'rgba(255,200,0,0.12)';
        for (let i = 0; i < n; i++) { const [x, y] = cell(order[2 * i], order[2 * i + 1]); c.fillRect(x, y, d, d); }
        c.strokeStyle = '#000'; c.lineWidth = 1; c.setLineDash([4, 3]); c.beginPath();
        result.stats.geometricChannel.forEach((q, i) => { const [x, y] = center(q); if (i) c.lineTo(x, y); else c.moveTo(x, y); });
        c.stroke(); c.setLineDash([]);
      }
      const trajectory = (r, color) => {
        const m = Math.floor(r.x.length * Math.max(0, Math.min(1, reveal * 2 - 1)));
        c.strokeStyle = color; c.lineWidth = 2; c.beginPath();
        for (let i = 0; i < m; i++) { const [x, y] = v.toScreen(r.x[i], r.y[i]); if (i) c.lineTo(x, y); else c.moveTo(x, y); }
        c.stroke();
        // While the search is revealed, a dot leads the trajectory; then the vehicle follows the animation.
        const p = reveal < 1 ? (m > 0 ? { x: r.x[m - 1], y: r.y[m - 1], theta: r.theta[m - 1] } : null)
          : r === shown() && r.t.length ? sampleAt(r, 't', Math.min(animator.t, r.t[r.t.length - 1]), ['x', 'y', 'theta']) : null;
        if (p) {
          const [x, y] = v.toScreen(p.x, p.y);
          c.fillStyle = color; c.beginPath(); c.arc(x, y, 5, 0, 2 * Math.PI); c.fill();
          c.strokeStyle = color; c.beginPath(); c.moveTo(x, y); c.lineTo(x + 12 * Math.cos(p.theta), y - 12 * Math.sin(p.theta)); c.stroke();
        }
      };
      if (rrtResult && rrtResult.tree) {
        const t = rrtResult.tree; c.strokeStyle = 'rgba(0,140,0,0.35)'; c.lineWidth = 1; c.beginPath();
        for (let i = 1; i < t.x.length; i++) {
          const p = t.parent[i];
          if (p < 0) continue;
          const [xa, ya] = v.toScreen(t.x[p], t.y[p]); const [xb, yb] = v.toScreen(t.x[i], t.y[i]);
          c.moveTo(xa, ya); c.lineTo(xb, yb);
        }
        c.stroke();
        if (rrtResult.success) trajectory(rrtResult, '#0a0');
      }
      if (result && result.success) trajectory(result, '#06f');
      const [sx, sy] = v.toScreen(state.start.x, state.start.y);
      c.fillStyle = '#e00'; c.beginPath(); c.arc(sx, sy, 6, 0, 2 * Math.PI); c.fill();
      c.strokeStyle = '#e00'; c.lineWidth = 2; c.beginPath(); c.moveTo(sx, sy); c.lineTo(sx + 14 * Math.cos(state.start.theta), sy - 14 * Math.sin(state.start.theta)); c.stroke();
      const [gx, gy] = cell(state.goal.col, state.goal.row);
      c.strokeStyle = '#e00'; c.lineWidth = 3; c.strokeRect(gx + 2, gy + 2, d - 4, d - 4);
      c.restore();
    }

    const animator = new Animator($('anim'), { onFrame: () => view.requestDraw() });

    /** Reveal the search, then the trajectory, over 3 s (at once if the reader prefers reduced motion). */
    function animate() {
      cancelAnimationFrame(revealRaf);
      const r = shown();
      animator.setDuration(r && r.t.length ? r.t[r.t.length - 1] : 0);
      animator.seek(0);
      if (reducedMotion()) { reveal = 1; animating = false; view.requestDraw(); return; }
      const t0 = performance.now();
      animating = true;
      const step = () => {
        reveal = Math.min(1, (performance.now() - t0) / 3000);
        view.requestDraw();
        if (reveal < 1) revealRaf = requestAnimationFrame(step); else animating = false;
      };
      step();
    }
    ctx.onDestroy(() => cancelAnimationFrame(revealRaf));

    // ---- planning (in workers: one for plans, one for the cost table) ----------------------------
    const worker = ctx.worker();
    const tableWorker = ctx.worker();
    const progressEl = $('progress');

    function options(extra = {}) {
      const o = { grid: state.grid, start: state.start, goal: state.goal, vehicle: state.vehicle, planner: state.planner, H: state.H, delta: state.delta, seed: state.seed, ...extra };
      if (state.dt !== null) o.dt = state.dt;
      if (o.planner === 'tiles' && state.pricing === 'exact') o.pricing = 'exact';
      if (state.vehicle.model === 'aircraft' && o.planner === 'tiles' && o.maxNodes === undefined) o.maxNodes = 3000;
      return JSON.parse(JSON.stringify(o));
    }

    /** Plan the current world now; a plan still running is cancelled (its world is stale). */
    function plan() {
      clearTimeout(planTimer);
      planTimer = null;
      if (planning) worker.cancel();
      const id = ++planId;
      const o = options();
      planning = true;
      progressEl.removeAttribute('value');
      $('readout').textContent = `${o.planner}: planning…`;
      worker.start('planTiles', o).then((m) => {
        if (m.cancelled || id !== planId) return;
        planning = false;
        plans++;
        progressEl.value = 1;
        if (!m.ok) {
          banner.show(m.error.message);
          lastResult = null;
          $('readout').textContent = `${o.planner}: ${m.error.message}`;
          ctx.planned(null, { fn: 'planTiles', options: o });
          view.requestDraw();
          return;
        }
        banner.clear();
        const r = m.value;
        if (o.planner === 'tiles') result = r; else rrtResult = r;
        lastResult = r;
        $('readout').textContent = r.success
          ? `${o.planner}: cost ${r.cost.toFixed(3)}, ${r.channel.length} cells, ${o.planner === 'tiles' ? `${r.stats.expanded} lifted vertices, ${r.stats.solves} MPC solves` : `${r.stats.nodes} nodes`}, ${m.ms.toFixed(0)} ms`
          : `${o.planner}: no path: ${r.reason}`;
        ctx.planned(r, { fn: 'planTiles', options: o });
        animate();
      });
    }
    /** Plan soon (after a burst of edits through the hooks). */
    function planSoon() {
      clearTimeout(planTimer);
      planTimer = setTimeout(plan, 300);
    }
    ctx.onDestroy(() => clearTimeout(planTimer));

    function table() {
      tableWorker.cancel();
      const jobs = [4, 5, 6].map((H) => options({ planner: 'tiles', H }));
      for (let s = 1; s <= 20; s++) jobs.push(options({ planner: 'rrt', seed: s, maxNodes: 20000 }));
      let done = 0;
      progressEl.value = 0;
      Promise.all(jobs.map((o) => tableWorker.start('planTiles', o).then((m) => { if (!m.cancelled) progressEl.value = ++done / jobs.length; return m; }))).then((ms) => {
        if (ms.some((m) => m.cancelled)) return;
        const failed = ms.find((m) => !m.ok);
        if (failed) { banner.show(failed.error.message); return; }
        const vals = ms.map((m) => m.value);
        const rrt = vals.slice(3).filter((r) => r.success).map((r) => r.cost);
        const mean = rrt.reduce((a, b) => a + b, 0) / Math.max(1, rrt.length);
        $('costs').innerHTML = '<tr><th>planner</th><th>cost</th></tr>'
          + [4, 5, 6].map((H, i) => `<tr><td>tiles H = ${H}</td><td>${vals[i].success ? vals[i].cost.toFixed(2) : '–'}</td></tr>`).join('')
          + `<tr><td>RRT mean (${rrt.length}/20)</td><td>${rrt.length ? mean.toFixed(2) : '–'}</td></tr>`
          + `<tr><td>RRT min / max</td><td>${rrt.length ? `${Math.min(...rrt).toFixed(2)} / ${Math.max(...rrt).toFixed(2)}` : '–'}</td></tr>`;
      });
    }

    function cancel() {
      clearTimeout(planTimer);
      planTimer = null;
      if (planning) { worker.cancel(); planId++; planning = false; $('readout').textContent = 'cancelled'; }
      tableWorker.cancel();
      progressEl.value = 0;
    }

    // ---- painting -------------------------------------------------------------------------------
    function cellAt(wx, wy) {
      const g = state.grid;
      const col = Math.floor(wx / g.cellSize), row = Math.floor(wy / g.cellSize);
      return col >= 0 && row >= 0 && col < g.cols && row < g.rows ? { col, row, x: wx, y: wy } : null;
    }
    /** Set one cell (0: obstacle, else a speed limit / cost rate); the results on the old world go. */
    function paint(col, row, value) {
      state.grid.cells[row * state.grid.cols + col] = value;
      result = null; rrtResult = null;
      view.requestDraw();
    }
    let stroke = false;
    function apply(wx, wy, e) {
      const c = cellAt(wx, wy);
      if (!c) return;
      const tool = $('tool').value;
      if (tool === 'start') {
        if (e?.shiftKey) state.start.theta = Math.atan2(c.y - state.start.y, c.x - state.start.x);
        else { state.start.x = c.x; state.start.y = c.y; }
      } else if (tool === 'goal') state.goal = { col: c.col, row: c.row };
      else if (state.grid.cells[c.row * state.grid.cols + c.col] !== Number(tool)) paint(c.col, c.row, Number(tool));
      stroke = true;
      view.requestDraw();
    }
    view.add({
      hit: (sx, sy, v) => $('tool').value !== 'pan' && cellAt(...v.toWorld(sx, sy)) !== null,
      grab: (wx, wy, e) => { stroke = false; apply(wx, wy, e); },
      drag: (wx, wy, e) => { if (!['start', 'goal'].includes($('tool').value)) apply(wx, wy, e); },
      end: () => { if (stroke) plan(); stroke = false; },
    });

    // ---- controls -------------------------------------------------------------------------------
    const sel = { preset: $('preset'), planner: $('planner'), H: $('H'), pricing: $('pricing') };
    sel.preset.value = state.preset;
    sel.planner.value = state.planner;
    sel.H.value = String(state.H);
    sel.pricing.value = state.pricing ?? 'estimate';
    $('delta').value = String(state.delta);
    $('seed').value = String(state.seed);
    function setPreset(name) {
      Object.assign(state, world(name));
      sel.preset.value = name;
      result = null; rrtResult = null;
      fitView();
      plan();
    }
    sel.preset.addEventListener('change', () => setPreset(sel.preset.value));
    sel.planner.addEventListener('change', () => { state.planner = sel.planner.value; plan(); });
    sel.H.addEventListener('change', () => { state.H = Number(sel.H.value); plan(); });
    sel.pricing.addEventListener('change', () => { state.pricing = sel.pricing.value; plan(); });
    for (const k of ['delta', 'seed']) $(k).addEventListener('change', () => { state[k] = Number($(k).value); plan(); });
    $('plan').addEventListener('click', plan);
    $('table').addEventListener('click', table);
    $('cancel').addEventListener('click', cancel);

    // ---- start ----------------------------------------------------------------------------------
    await ready;
    fitView();
    plan();

    // Hooks for the end-to-end tests and the curious (window.kinolab in the console).
    return {
      get planning() { return planning; },
      get animating() { return animating; },
      get plans() { return plans; },
      get lastResult() { return lastResult; },
      /** True when nothing is pending and the last plan is of the current world. */
      get settled() { return !planning && planTimer === null && plans > 0; },
      view,
      animator,
      plan,
      /** Paint a cell and re-plan soon (plan() plans at once). */
      paint: (col, row, value) => { paint(col, row, value); planSoon(); },
      world: () => ({ grid: state.grid, start: state.start, goal: state.goal, vehicle: state.vehicle, ...(state.dt !== null ? { dt: state.dt } : {}) }),
      setPreset,
      table,
      cancel,
      /** Client (page) coordinates of the centre of cell (col, row). */
      cellClient(col, row) { const cs = state.grid.cellSize; return clientPoint(view.canvas, view.toScreen((col + 0.5) * cs, (row + 0.5) * cs)); },
      /** The world point under client (page) coordinates. */
      toWorld(clientX, clientY) { return view.toWorld(...localPoint(view.canvas, { clientX, clientY })); },
    };
  },
});
