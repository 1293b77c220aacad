// kinolab from Node, no bundler: a multi-optimised parking maneuver of the first preset scene.
//   node examples/node/parking.mjs   (after `bash scripts/build.sh`)
import { parkingPresets, planParking } from '../../pkg/node.js';

const [preset] = parkingPresets();
const r = planParking({ ...preset.options, samples: 100 });
console.log(`planParking (${preset.name}): ${r.sequence}, J = ${r.cost.toFixed(4)}, length ${r.totalLength.toFixed(3)} m, clearance ${r.clearance.toFixed(3)} m, ${r.paths.length} paths`);
