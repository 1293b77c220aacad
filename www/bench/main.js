// The benchmark page: times every exported planner on the user's machine (see cases.js).
import { ready, wasm, call, planner } from '../lib/kinolab.js';
import { CASES, MORE_CASES, measure } from './cases.js';

const run = document.getElementById('run');
const status = document.getElementById('status');
const body = document.querySelector('#results tbody');
const fmt = (v) => (v === null || v === undefined ? '–' : v < 100 ? v.toFixed(2) : v.toFixed(0));
const results = {};
// `?quick`: few short batches (the end-to-end test); the figures are then rough.
const quick = new URLSearchParams(location.search).has('quick');
const settings = quick ? { batches: 1, n: 5 } : {};

function row(label, r) {
  const tr = document.createElement('tr');
  for (const v of [label, fmt(r.full), fmt(r.layer), fmt(r.reuse), fmt(r.core), fmt(r.overhead), fmt(r.layerOverhead), fmt(r.reuseOverhead)]) {
    const td = document.createElement('td');
    td.textContent = v;
    tr.append(td);
  }
  body.append(tr);
}

async function runAll() {
  run.disabled = true;
  body.replaceChildren();
  await ready;
  const all = { ...CASES, ...MORE_CASES };
  const labels = Object.keys(all);
  for (const [i, label] of labels.entries()) {
    status.textContent = `timing ${label} (${i + 1}/${labels.length}) …`;
    await new Promise((ok) => setTimeout(ok, 0)); // let the page paint between rows
    const [fn, opts, calls] = all[label];
    const one = { [label]: quick && calls ? [fn, opts, 1] : all[label] };
    const r = measure(wasm, one, { ...settings, layer: (name, o) => call(name, o), planner })[label];
    results[label] = r;
    row(label, r);
  }
  status.textContent = 'done';
  run.disabled = false;
  window.kinolab.done = true;
}

window.kinolab = { results, done: false, run: runAll };
run.addEventListener('click', runAll);
