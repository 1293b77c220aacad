// kinolab from Node, no bundler: the hierarchical tile planner (TILEPLAN, H = 4) and a seeded
// kinodynamic RRT on the playground's maze: 24 × 24 cells of 4 m, walls, a slow door, a fast lane.
//   node examples/node/tiles.mjs   (after `bash scripts/build.sh`)
import { planTiles } from '../../pkg/node.js';

const cols = 24, rows = 24;
// 0: obstacle, else the speed limit of the cell (m/s); row 0 at the bottom.
const cells = Array.from({ length: cols * rows }, (_, i) => {
  const k = i % cols, r = Math.floor(i / cols);
  return r === 0 || r === rows - 1 || k === 0 || k === cols - 1 ? 0 : 2;
});
const set = (k, r, v) => { cells[r * cols + k] = v; };
for (let r = 1; r <= 18; r++) { set(11, r, 0); set(12, r, 0); }
for (let k = 9; k <= 14; k++) { set(k, 8, 1.25); set(k, 7, 0); set(k, 9, 0); }
for (let k = 1; k < cols - 1; k++) for (let r = 19; r <= 22; r++) set(k, r, 3.5);
for (let r = 3; r <= 15; r++) if (r !== 9) { set(5, r, 0); set(18, r, 0); }
for (let k = 1; k <= 4; k++) set(k, 15, 0);
for (let k = 19; k <= 22; k++) set(k, 15, 0);

const world = { grid: { cols, rows, cellSize: 4, cells }, start: { x: 30, y: 38, theta: 0, v: 1 }, goal: { col: 16, row: 9 } };
for (const planner of ['tiles', 'rrt']) {
  const r = planTiles({ ...world, planner, seed: 1 });
  console.log(r.success
    ? `planTiles (${planner}): travel time ${r.cost.toFixed(3)} s through ${r.channel.length} cells, ${r.t.length} samples`
    : `planTiles (${planner}): no path (${r.reason})`);
}
