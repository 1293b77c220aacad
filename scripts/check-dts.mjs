// Compares two builds of pkg/kinolab.d.ts type by type, with the TypeScript compiler: every type
// and function exported by the old file must exist in the new one with an identical type
// (structurally: same fields, field types and optionality; doc comments may differ).
//
//   node scripts/check-dts.mjs OLD.d.ts [NEW.d.ts (default pkg/kinolab.d.ts)]
//
// Needs `tsc` (TypeScript): on PATH, or TSC=/path/to/tsc. Prints one line per export that is not
// identical (and whether each direction of assignment still holds) and exits 1 if there is one.
import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';

const [oldPath, newPath = 'pkg/kinolab.d.ts'] = process.argv.slice(2);
if (!oldPath) {
  console.error('usage: node scripts/check-dts.mjs OLD.d.ts [NEW.d.ts]');
  process.exit(2);
}
const dir = mkdtempSync(join(tmpdir(), 'check-dts-'));
copyFileSync(resolve(oldPath), join(dir, 'old.d.ts'));
copyFileSync(resolve(newPath), join(dir, 'new.d.ts'));

const exported = (text, kind) => [...text.matchAll(new RegExp(`^export (?:declare )?${kind} (\\w+)`, 'gm'))].map((m) => m[1]);
const oldText = readFileSync(resolve(oldPath), 'utf8');
const types = [...new Set([...exported(oldText, 'interface'), ...exported(oldText, 'type')])].filter((n) => n !== 'InitInput' && n !== 'SyncInitInput' && n !== 'InitOutput');
const fns = [...new Set(exported(oldText, 'function'))].filter((n) => n !== '__wbg_init' && n !== 'initSync');

const lines = [
  "import type * as O from './old';",
  "import type * as N from './new';",
  "import * as o from './old';",
  "import * as n from './new';",
  'type Eq<A, B> = (<T>() => T extends A ? 1 : 2) extends (<T>() => T extends B ? 1 : 2) ? true : false;',
  'type To<A, B> = [A] extends [B] ? true : false;',
];
const checks = []; // [line number, export, test]
const add = (name, test, expr) => {
  lines.push(`const _${checks.length}: ${expr} = true;`);
  checks.push([lines.length, name, test]);
};
for (const t of types) {
  add(t, 'identical', `Eq<O.${t}, N.${t}>`);
  add(t, 'old → new', `To<O.${t}, N.${t}>`);
  add(t, 'new → old', `To<N.${t}, O.${t}>`);
}
for (const f of fns) {
  add(f, 'identical', `Eq<typeof o.${f}, typeof n.${f}>`);
  add(f, 'old → new', `To<typeof o.${f}, typeof n.${f}>`);
  add(f, 'new → old', `To<typeof n.${f}, typeof o.${f}>`);
}
writeFileSync(join(dir, 'check.ts'), lines.join('\n') + '\n');

let out = '';
try {
  execFileSync(process.env.TSC || 'tsc', ['--noEmit', '--strict', '--skipLibCheck', 'false', '--lib', 'es2022,dom', join(dir, 'check.ts')], { encoding: 'utf8' });
} catch (e) {
  out = `${e.stdout || ''}${e.stderr || ''}`;
  if (!out.includes('check.ts')) throw e;
}
const failedLines = new Set([...out.matchAll(/check\.ts[:(](\d+)/g)].map((m) => Number(m[1])));
const missing = [...out.matchAll(/has no exported member '(\w+)'/g)].map((m) => m[1]);
const bad = new Map();
for (const [line, name, test] of checks) if (failedLines.has(line)) bad.set(name, [...(bad.get(name) || []), test]);
for (const m of new Set(missing)) console.log(`${m}: missing in the new file`);
for (const [name, tests] of bad) if (!missing.includes(name)) console.log(`${name}: not ${tests.join(', not ')}`);
console.log(`${types.length} types and ${fns.length} functions compared: ${types.length + fns.length - bad.size} identical, ${bad.size} not`);
process.exit(bad.size ? 1 : 0);
