// Tile-planner lab: a grid world to paint, start and goal, the lifted search animated (the cells
// of expanded lifted vertices), then the executed tiles and the vehicle; RRT / T-RRT trees on the
// same map; a cost table for H = 4, 5, 6 and 20 seeded RRT runs. Plans run in a Worker.
const canvas = document.getElementById('map');
const ctx = canvas.getContext('2d');
const $ = (id) => document.getElementById(id);
const banner = $('error');

function preset(name) {
  const cols = 24, rows = 24;
  const border = (fill) => Array.from({ length: cols * rows }, (_, i) => {
    const k = i % cols, r = Math.floor(i / cols);
    return r === 0 || r === rows - 1 || k === 0 || k === cols - 1 ? 0 : fill;
  });
  const set = (c, k, r, v) => { c[r * cols + k] = v; };
  if (name === 'lanes') {
    const c = border(2.5);
    for (let k = 1; k < cols - 1; k++) {
      for (let r = 1; r <= 4; r++) set(c, k, r, 2);
      for (let r = 12; r <= 16; r++) set(c, k, r, 1.25);
      for (let r = 18; r <= 22; r++) set(c, k, r, 3.5);
      for (const r of [5, 11, 17]) set(c, k, r, k <= 2 || k >= cols - 3 ? 1.25 : 0);
    }
    return { grid: { cols, rows, cellSize: 4, cells: c }, start: { x: 10, y: 34, theta: 0, v: 1.25 }, goal: { col: 21, row: 8 }, vehicle: { model: 'particle' } };
  }
  if (name === 'maze') {
    const c = border(2);
    for (let r = 1; r <= 18; r++) { set(c, 11, r, 0); set(c, 12, r, 0); }
    for (let k = 9; k <= 14; k++) { set(c, k, 9, 1.25); set(c, k, 8, 0); set(c, k, 10, 0); }
    for (let k = 1; k < cols - 1; k++) for (let r = 19; r <= 22; r++) set(c, k, r, 3.5);
    for (let r = 3; r <= 15; r++) if (r !== 9) { set(c, 5, r, 0); set(c, 18, r, 0); }
    for (let k = 1; k <= 4; k++) set(c, k, 15, 0);
    for (let k = 19; k <= 22; k++) set(c, k, 15, 0);
    return { grid: { cols, rows, cellSize: 4, cells: c }, start: { x: 30, y: 38, theta: 0, v: 1 }, goal: { col: 16, row: 9 }, vehicle: { model: 'particle' } };
  }
  if (name === 'aircraft') {
    const n = 12, c = Array(n * n).fill(4);
    let k = 0, r = n - 1; c[r * n + k] = 1;
    while (k < n - 1 || r > 0) { if (k < n - 1) { k++; c[r * n + k] = 1; } if (r > 0) { r--; c[r * n + k] = 1; } }
    for (const [kk, rr] of [[2, 5], [3, 5], [2, 4], [8, 8], [8, 9], [9, 9]]) c[rr * n + kk] = 0;
    return { grid: { cols: n, rows: n, cellSize: 2000, cells: c }, start: { x: 1000, y: 23000, theta: 0, v: 85 }, goal: { col: n - 1, row: 0 }, vehicle: { model: 'aircraft' }, dt: 2 };
  }
  return { grid: { cols: 12, rows: 12, cellSize: 4, cells: Array(144).fill(2.5) }, start: { x: 2, y: 2, theta: 0, v: 1 }, goal: { col: 10, row: 10 }, vehicle: { model: 'particle' } };
}

let world = preset('lanes');
let result = null, rrtResult = null, anim = null;

function scale() { const g = world.grid; return canvas.width / (Math.max(g.cols, g.rows) * g.cellSize); }
function toPx(x, y) { const s = scale(); return [x * s, canvas.height - y * s]; }
function cellColor(v) {
  if (v <= 0) return '#222';
  if (world.vehicle.model === 'aircraft') { const g = Math.round(255 - v * 25); return `rgb(${g},${g},${g})`; }
  const t = Math.min(1, v / 3.5); const g = Math.round(120 + 130 * t); return `rgb(${g},${Math.round(g * 0.9)},${Math.round(150 + 100 * t)})`;
}

function draw(progress = 1) {
  const g = world.grid, s = scale(), d = g.cellSize * s;
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  for (let r = 0; r < g.rows; r++) for (let k = 0; k < g.cols; k++) {
    ctx.fillStyle = cellColor(g.cells[r * g.cols + k]);
    ctx.fillRect(k * d, canvas.height - (r + 1) * d, d, d);
  }
  ctx.strokeStyle = 'rgba(0,0,0,0.08)';
  for (let k = 0; k <= g.cols; k++) { ctx.beginPath(); ctx.moveTo(k * d, 0); ctx.lineTo(k * d, canvas.height); ctx.stroke(); }
  for (let r = 0; r <= g.rows; r++) { ctx.beginPath(); ctx.moveTo(0, canvas.height - r * d); ctx.lineTo(canvas.width, canvas.height - r * d); ctx.stroke(); }
  const cellCenter = ([k, r]) => toPx((k + 0.5) * g.cellSize, (r + 0.5) * g.cellSize);
  if (result) {
    const order = result.stats.order, n = Math.floor(order.length / 2 * Math.min(1, progress * 2));
    ctx.fillStyle = 'rgba(255,200,0,0.12)';
    for (let i = 0; i < n; i++) ctx.fillRect(order[2 * i] * d, canvas.height - (order[2 * i + 1] + 1) * d, d, d);
    ctx.strokeStyle = '#000'; ctx.lineWidth = 1; ctx.setLineDash([4, 3]); ctx.beginPath();
    result.stats.geometricChannel.forEach((c, i) => { const [x, y] = cellCenter(c); i ? ctx.lineTo(x, y) : ctx.moveTo(x, y); });
    ctx.stroke(); ctx.setLineDash([]);
  }
  const trajectory = (r, color) => {
    const m = Math.floor(r.x.length * Math.max(0, Math.min(1, progress * 2 - 1)));
    ctx.strokeStyle = color; ctx.lineWidth = 2; ctx.beginPath();
    for (let i = 0; i < m; i++) { const [x, y] = toPx(r.x[i], r.y[i]); i ? ctx.lineTo(x, y) : ctx.moveTo(x, y); }
    ctx.stroke();
    if (m > 0) { const [x, y] = toPx(r.x[m - 1], r.y[m - 1]); ctx.fillStyle = color; ctx.beginPath(); ctx.arc(x, y, 5, 0, 2 * Math.PI); ctx.fill(); }
  };
  if (rrtResult && rrtResult.tree) {
    const t = rrtResult.tree; ctx.strokeStyle = 'rgba(0,140,0,0.35)'; ctx.lineWidth = 1; ctx.beginPath();
    for (let i = 1; i < t.x.length; i++) { const p = t.parent[i]; const [x0, y0] = toPx(t.x[p], t.y[p]); const [x1, y1] = toPx(t.x[i], t.y[i]); ctx.moveTo(x0, y0); ctx.lineTo(x1, y1); }
    ctx.stroke();
    if (rrtResult.success) trajectory(rrtResult, '#0a0');
  }
  if (result && result.success) trajectory(result, '#06f');
  const [sx, sy] = toPx(world.start.x, world.start.y);
  ctx.fillStyle = '#e00'; ctx.beginPath(); ctx.arc(sx, sy, 6, 0, 2 * Math.PI); ctx.fill();
  ctx.strokeStyle = '#e00'; ctx.beginPath(); ctx.moveTo(sx, sy); ctx.lineTo(sx + 14 * Math.cos(world.start.theta), sy - 14 * Math.sin(world.start.theta)); ctx.stroke();
  ctx.strokeStyle = '#e00'; ctx.lineWidth = 3; ctx.strokeRect(world.goal.col * d + 2, canvas.height - (world.goal.row + 1) * d + 2, d - 4, d - 4);
}

// ---- worker ------------------------------------------------------------------------------
let worker = null, seq = 0;
function run(jobs, done) {
  if (worker) worker.terminate();
  worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  const my = ++seq;
  $('progress').value = 0;
  worker.onmessage = (e) => {
    if (e.data.seq !== my) return;
    if (e.data.progress !== undefined) { $('progress').value = e.data.progress; return; }
    if (!e.data.ok) { banner.hidden = false; banner.textContent = e.data.message; return; }
    banner.hidden = true; done(e.data.values, e.data.ms);
  };
  worker.postMessage({ seq: my, jobs });
}

function options(extra = {}) {
  const o = { ...world, planner: $('planner').value, H: Number($('H').value), delta: Number($('delta').value), seed: Number($('seed').value), ...extra };
  if (world.vehicle.model === 'aircraft' && o.planner === 'tiles') o.maxNodes = 3000;
  return o;
}

function animate() {
  if (anim) cancelAnimationFrame(anim);
  const t0 = performance.now();
  const step = () => { const p = (performance.now() - t0) / 3000; draw(p); if (p < 1) anim = requestAnimationFrame(step); else window.kinolab.animating = false; };
  window.kinolab.animating = true;
  step();
}

function plan() {
  const o = options();
  window.kinolab.planning = true;
  run([o], ([r], ms) => {
    if (o.planner === 'tiles') { result = r; } else { rrtResult = r; }
    window.kinolab.lastResult = r;
    window.kinolab.planning = false;
    window.kinolab.plans++;
    $('readout').textContent = r.success
      ? `${o.planner}: cost ${r.cost.toFixed(3)}, ${r.channel.length} cells, ${o.planner === 'tiles' ? `${r.stats.expanded} lifted vertices, ${r.stats.solves} MPC solves` : `${r.stats.nodes} nodes`}, ${ms.toFixed(0)} ms`
      : `${o.planner}: no path: ${r.reason}`;
    animate();
  });
}

function table() {
  const jobs = [4, 5, 6].map((H) => options({ planner: 'tiles', H }));
  for (let s = 1; s <= 20; s++) jobs.push(options({ planner: 'rrt', seed: s, maxNodes: 20000 }));
  run(jobs, (vals) => {
    const rrt = vals.slice(3).filter((r) => r.success).map((r) => r.cost);
    const mean = rrt.reduce((a, b) => a + b, 0) / Math.max(1, rrt.length);
    $('costs').innerHTML = '<tr><th>planner</th><th>cost</th></tr>'
      + [4, 5, 6].map((H, i) => `<tr><td>tiles H = ${H}</td><td>${vals[i].success ? vals[i].cost.toFixed(2) : '–'}</td></tr>`).join('')
      + `<tr><td>RRT mean (${rrt.length}/20)</td><td>${rrt.length ? mean.toFixed(2) : '–'}</td></tr>`
      + `<tr><td>RRT min / max</td><td>${rrt.length ? `${Math.min(...rrt).toFixed(2)} / ${Math.max(...rrt).toFixed(2)}` : '–'}</td></tr>`;
  });
}

// ---- painting ----------------------------------------------------------------------------
function cellAt(ev) {
  const rect = canvas.getBoundingClientRect();
  const px = (ev.clientX - rect.left) * canvas.width / rect.width, py = (ev.clientY - rect.top) * canvas.height / rect.height;
  const s = scale(); const x = px / s, y = (canvas.height - py) / s;
  const g = world.grid;
  const col = Math.floor(x / g.cellSize), row = Math.floor(y / g.cellSize);
  return col >= 0 && row >= 0 && col < g.cols && row < g.rows ? { col, row, x, y } : null;
}
function apply(ev) {
  const c = cellAt(ev); if (!c) return;
  const tool = $('tool').value;
  if (tool === 'start') {
    if (ev.shiftKey) world.start.theta = Math.atan2(c.y - world.start.y, c.x - world.start.x);
    else { world.start.x = c.x; world.start.y = c.y; }
  } else if (tool === 'goal') world.goal = { col: c.col, row: c.row };
  else paint(c.col, c.row, Number(tool));
  draw();
}
function paint(col, row, value) { world.grid.cells[row * world.grid.cols + col] = value; result = null; rrtResult = null; draw(); }
let down = false;
canvas.addEventListener('pointerdown', (e) => { down = true; apply(e); });
canvas.addEventListener('pointermove', (e) => { if (down && !['start', 'goal'].includes($('tool').value)) apply(e); });
window.addEventListener('pointerup', () => { down = false; });
$('preset').addEventListener('change', () => { world = preset($('preset').value); result = null; rrtResult = null; draw(); });
$('plan').addEventListener('click', plan);
$('table').addEventListener('click', table);
$('cancel').addEventListener('click', () => { if (worker) { worker.terminate(); worker = null; window.kinolab.planning = false; } });

window.kinolab = {
  ready: true, planning: false, animating: false, plans: 0, lastResult: null,
  plan, paint, world: () => world, setPreset: (n) => { world = preset(n); result = null; rrtResult = null; draw(); },
};
draw();
