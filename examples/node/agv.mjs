// kinolab from Node, no bundler: time-optimal dynamic path inversion of the thesis' AGV (ch. 3).
//   node examples/node/agv.mjs   (after `bash scripts/build.sh`)
import { agvInversion } from '../../pkg/node.js';

const d = Math.hypot(16, 8);
const r = agvInversion({
  start: { x: 0, y: 0, theta: 0, v: 1, a: -1, delta: 0, deltaRate: 0 },
  end: { x: 16, y: 8, theta: 0, v: 3, a: 0, delta: 0, deltaRate: 0 },
  wheelbase: 1.1, vMax: 3, aMax: 1, jMax: 0.5, eta: [d, d], samples: 200,
});
console.log(`agvInversion: tf = ${r.tf.toFixed(6)} s, front path ${r.forwardLength.toFixed(4)} m, rear path ${r.rearLength.toFixed(4)} m, ${r.t.length} samples`);
