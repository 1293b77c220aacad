// Fuzz campaign over every export of pkg/ (issue #10). Run: node --test tests/fuzz/
// (after `bash scripts/build.sh`). KINOLAB_FUZZ=N multiplies the input counts and asserts the
// per-call budget; KINOLAB_FUZZ_ONLY=export:i replays one input; KINOLAB_FUZZ_REPORT=file.json
// writes the figures.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import { performance } from 'node:perf_hooks';
import { BUDGET_MS, KINDS, MAX_MESSAGE, MULT, campaign, instantiate, sparse } from './harness.mjs';
import { CANARY, families } from './exports.mjs';

const COUNTS = { cheap: 10_000, expensive: 100 };

/**
 * Findings already reported and owned elsewhere (issue #10), printed as "known open" without
 * failing the run. Remove an entry when its fix lands: the campaign then guards it.
 */
const KNOWN = [
];
const known = (family, f) => KNOWN.find((k) => k.check === f.check && k.re.test(f.detail)
  && (!k.input || k.input.test(f.input)) && (!k.only || k.only === family.name));

const state = { ...(await instantiate()) };
state.reinstantiate = async () => Object.assign(state, await instantiate());

// The README numbers, from a fresh instance.
const reference = {
  eta3Spline: state.api.eta3Spline(CANARY.eta3Spline).length,
  dubinsPath: state.api.dubinsPath(CANARY.dubinsPath).length,
};
state.canary = (api) => {
  for (const [name, options] of Object.entries(CANARY)) {
    try {
      const got = api[name](options).length;
      if (got !== reference[name]) return `${name} README example gives ${got}, not ${reference[name]}`;
    } catch (e) {
      return `${name} README example throws ${e?.name}: ${String(e?.message).slice(0, 100)}`;
    }
  }
  return null;
};

const all = families(state.api);
const figures = [];

test('every export is fuzzed', () => {
  const exported = Object.keys(state.api).filter((k) => typeof state.api[k] === 'function' && !['default', 'initSync', 'start'].includes(k));
  const listed = new Set(all.map((f) => f.export || f.name));
  assert.deepEqual(exported.filter((k) => !listed.has(k)), [], 'add the new export to tests/fuzz/exports.mjs');
});

// `KINOLAB_FUZZ_FAMILIES=agvInversion,dubinsPath` runs the campaign of those exports only (a
// long run of the exports a change touched; the other tests still run).
const FAMILIES = process.env.KINOLAB_FUZZ_FAMILIES ? new Set(process.env.KINOLAB_FUZZ_FAMILIES.split(',')) : null;

for (const family of all) {
  const count = Math.ceil(COUNTS[family.cost] * MULT);
  const skip = FAMILIES && !FAMILIES.has(family.name) ? 'not in KINOLAB_FUZZ_FAMILIES' : false;
  test(`${family.name}: ${count} mutated inputs`, { skip }, async () => {
    const fig = await campaign(family, count, state);
    figures.push(fig);
    const errs = Object.entries(fig.errors).map(([k, n]) => `${k} ${n}`).join(', ');
    console.log(`# ${family.name}: ${fig.inputs} inputs, ${fig.ok} ok, errors ${errs}; max ${fig.maxMs.toFixed(1)} ms `
      + `(${fig.maxInput}), total ${(fig.totalMs / 1000).toFixed(1)} s, wasm memory ${fig.memoryMB.toFixed(0)} MB, `
      + `${fig.reinstantiations} re-instantiations`);
    for (const f of fig.findings.slice(0, 40)) {
      const k = known(family, f);
      console.log(`#   ${k ? `known open (${k.owner}) ` : ''}${f.check}: ${f.detail.slice(0, 200)}\n#     input ${f.input}`);
    }
    assert.ok(fig.inputs >= count || process.env.KINOLAB_FUZZ_ONLY, `${fig.inputs} inputs`);
    // A call over BUDGET_MS (a hang in the normal run, the budget in the long run) is a finding.
    assert.deepEqual(fig.findings.filter((f) => !known(family, f)).map((f) => `${f.check}: ${f.detail} [${f.input}]`), []);
  });
}

// Length 2³² − 1 makes JSON.stringify throw at once (the reader then names the array and its
// length); 10⁶ holes are 5 MB of JSON that the reader refuses at the first null (0.5–1 s on the
// loaded 2-core machine).
test('sparse arrays of length 10⁶ and 2³² − 1 in any export: refused or read, without a hang', () => {
  const slow = [];
  for (const [family, length] of all.filter((f) => !f.call).flatMap((f) => [[f, 1e6], [f, 2 ** 32 - 1]])) {
    const options = structuredClone(family.seeds[0]);
    const key = Object.keys(options).find((k) => typeof options[k] === 'number' || Array.isArray(options[k]));
    options[key] = sparse(length);
    const t0 = performance.now();
    let error;
    try { state.api[family.export || family.name](options); } catch (e) { error = e; }
    const ms = performance.now() - t0;
    console.log(`# sparse array of length ${length} as ${family.name}.${key}: ${ms.toFixed(0)} ms, ${error?.kind}: ${String(error?.message).slice(0, 120)}`);
    if (ms > BUDGET_MS) slow.push(`${family.name}.${key} (length ${length}): ${ms.toFixed(0)} ms`);
    assert.ok(error instanceof Error && KINDS.has(error.kind), `${family.name}.${key}: ${error?.name} ${error?.message}`);
    assert.ok(error.message.length < MAX_MESSAGE, error.message);
  }
  assert.deepEqual(slow, []);
  assert.equal(state.canary(state.api), null);
});

test('the README examples still give their numbers after the campaign', () => {
  assert.equal(state.canary(state.api), null);
  if (process.env.KINOLAB_FUZZ_REPORT) writeFileSync(process.env.KINOLAB_FUZZ_REPORT, JSON.stringify(figures, null, 2));
});
