// kinolab from Node, no bundler: an η³-spline between two poses (spec ch2 §3).
//   node examples/node/eta.mjs   (after `bash scripts/build.sh`)
import { eta3Spline, eta4Spline } from '../../pkg/node.js';

const start = { x: 0, y: 0, theta: 0, kappa: 0, dkappa: 0 };
const end = { x: 12, y: 5, theta: 0.6, kappa: 0, dkappa: 0 };
const r3 = eta3Spline({ start, end, eta: [13, 13, 0, 0, 0, 0], samples: 100 });
const r4 = eta4Spline({ start: { ...start, ddkappa: 0 }, end: { ...end, ddkappa: 0 }, eta: [13, 13, 0, 0, 0, 0, 0, 0], samples: 100 });
console.log(`eta3Spline: length ${r3.length.toFixed(4)} m, max |κ| ${r3.kappaMax.toFixed(4)} 1/m; end (${r3.x.at(-1).toFixed(6)}, ${r3.y.at(-1).toFixed(6)})`);
console.log(`eta4Spline: length ${r4.length.toFixed(4)} m, max |κ| ${r4.kappaMax.toFixed(4)} 1/m`);
