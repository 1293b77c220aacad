// kinolab from Node, no bundler: the hierarchical tile planner (TILEPLAN, H = 4) and a seeded
// kinodynamic RRT on a 12 × 12 grid of 4 m cells with a wall across the middle.
//   node examples/node/tiles.mjs   (after `bash scripts/build.sh`)
import { planTiles } from '../../pkg/node.js';

const cols = 12, rows = 12;
const cells = Array.from({ length: cols * rows }, (_, i) => {
  const k = i % cols, r = Math.floor(i / cols);
  return r === 6 && k >= 2 ? 0 : 2.5; // 0: obstacle, else the speed limit (m/s)
});
const world = { grid: { cols, rows, cellSize: 4, cells }, start: { x: 2, y: 2, theta: 0, v: 1 }, goal: { col: 10, row: 10 } };
for (const planner of ['tiles', 'rrt']) {
  const r = planTiles({ ...world, planner, seed: 1 });
  console.log(r.success
    ? `planTiles (${planner}): travel time ${r.cost.toFixed(3)} s through ${r.channel.length} cells, ${r.t.length} samples`
    : `planTiles (${planner}): no path (${r.reason})`);
}
