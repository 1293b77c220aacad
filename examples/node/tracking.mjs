// kinolab from Node, no bundler: trajectory tracking by convex replanning (Method A) on the thesis
// reference (spec ch4 §6.4), measured every second under bounded noise, against Samson's controller.
//   node examples/node/tracking.mjs   (after `bash scripts/build.sh`)
import { simulateTracking } from '../../pkg/node.js';

const points = [[-4, -2], [-3, -5], [0, -5.5], [3, -5], [4.2, -2], [2, 0.5], [2.5, 3.5], [4, 6.5], [1, 8], [-1.5, 6], [-4, 7], [-4.5, 3.5], [-2, 1]];
const base = {
  model: 'unicycle', reference: { kind: 'bspline', points, speed: 1 }, period: 1, duration: 40,
  noise: { kind: 'uniform', amplitude: [0.5, 0.5, 0.5], hold: 0.1, seed: 1 }, samples: 401,
};
for (const method of ['convex', 'samson']) {
  const r = simulateTracking({ ...base, method });
  console.log(`simulateTracking (${method}): max ‖e‖ = ${r.maxError.toFixed(4)} m, rms ${r.rmsError.toFixed(4)} m, `
    + `max |e_θ| = ${r.maxHeadingError.toFixed(4)} rad, largest jump of ω at kT ${r.maxInputJump.omega.toFixed(4)} rad/s`);
}
