// kinolab from Node, no bundler: the minimum-lap-time line of the linear bicycle on the thesis
// ellipse (spec seed001 §4.4), against the minimum-curvature line, with the SCP progress.
//   node examples/node/raceline.mjs   (after `bash scripts/build.sh`)
import { raceLine } from '../../pkg/node.js';

const track = { kind: 'ellipse', width: 10 };
const mc = raceLine({ track, method: 'min-curvature', ds: 2 });
const times = []; // T after each SCP iteration (onProgress)
const ocp = raceLine({ track, ds: 2, onProgress: (p) => times.push(p.time) });
console.log(`raceLine: track ${ocp.trackLength.toFixed(3)} m; minimum curvature ${mc.time.toFixed(3)} s, `
  + `optimal ${ocp.time.toFixed(3)} s (${ocp.status} after ${ocp.iterations} SCP iterations), top speed ${Math.max(...ocp.v).toFixed(2)} m/s`);
console.log(`SCP progress: T = ${times.map((t) => t.toFixed(3)).join(', ')} s`);
