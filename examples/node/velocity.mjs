// kinolab from Node, no bundler: the minimum-time jerk-bounded velocity profile of the thesis'
// Example 1 (spec ch1). Run after `bash scripts/build.sh`:
//   node examples/node/velocity.mjs
// (In another project: `npm install <kinolab>/pkg` and `import { planVelocity } from 'kinolab'`.)
import { planVelocity } from '../../pkg/node.js';

const r = planVelocity({ distance: 3.25, v0: 0, a0: 0, vf: 2.25, af: 1.5, jMax: 0.5, samples: 5 });
console.log(`planVelocity: tf = ${r.tf.toFixed(6)} s, family ${r.family}, ${r.t.length} samples, v(tf) = ${r.v.at(-1).toFixed(6)} m/s`);
