// kinolab from Node, no bundler: a planar Dubins path and a Dubins-airplane path.
//   node examples/node/dubins.mjs   (after `bash scripts/build.sh`)
import { dubinsPath, dubinsAirplane } from '../../pkg/node.js';

const p = dubinsPath({ start: { x: 0, y: 0, theta: 0 }, goal: { x: 500, y: 250, theta: Math.PI / 2 }, radius: 80, samples: 50 });
console.log(`dubinsPath: ${p.word}, length ${p.length.toFixed(4)} m`);
const a = dubinsAirplane({
  start: { x: 0, y: 0, z: 100, theta: 0 }, goal: { x: 500, y: 250, z: 180, theta: Math.PI / 2 },
  radius: 80, speed: 20, climbRate: 2, samples: 50,
});
console.log(`dubinsAirplane: ${a.regime} altitude, duration ${a.duration.toFixed(4)} s, ground length ${a.groundLength.toFixed(4)} m`);
