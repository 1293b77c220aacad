// kinolab from Node, no bundler: the minimum-lap-time line of the linear bicycle on the thesis
// ellipse (spec seed001 §4.4), against the minimum-curvature line, with the SCP progress.
//   node examples/node/raceline.mjs   (after `bash scripts/build.sh`)
import { raceLine } from '../../pkg/node.js';

const track = { kind: 'ellipse', width: 10 };
const mc = raceLine({ track, method: 'min-curvature', ds: 2 });
const ocp = raceLine({ track, ds: 2, onProgress: (p) => process.stdout.write(`\rSCP iteration ${p.iteration}: T = ${p.time.toFixed(3)} s`) });
console.log(`\nraceLine: track ${ocp.trackLength.toFixed(3)} m; minimum curvature ${mc.time.toFixed(3)} s, `
  + `optimal ${ocp.time.toFixed(3)} s (${ocp.status} after ${ocp.iterations} iterations), top speed ${Math.max(...ocp.v).toFixed(2)} m/s`);
