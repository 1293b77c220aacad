// kinolab from Node, no bundler: the truck-and-trailer path of the thesis example (§2.2.3, (2.86) optimum).
//   node examples/node/trailer.mjs   (after `bash scripts/build.sh`)
import { planTrailer } from '../../pkg/node.js';

const { PI } = Math;
const r = planTrailer({
  truck: { d0: 3, d1: 4, maxSteer: 0.8 },
  start: { x: 18, y: 3, theta1: 3 * PI / 4, theta0: PI / 2, delta: PI / 12 },
  goal: { x: 0, y: 0, theta1: PI, theta0: PI, delta: 0 },
  direction: 'forward',
  params: { ddkappaA: -0.0353, ddkappaB: -0.0825, eta: [30.33, 17.31, 0, 0, 0, 0, 0, 0] },
  samples: 200,
});
console.log(`planTrailer: δ_max = ${r.deltaMax.toFixed(4)} rad, s_f = ${r.length.toFixed(3)} m, ${r.s.length} samples`);
