// Where the bytes of a wasm module go, by group (crate, planner family, serde, fmt, …) and by
// function, read from the module's name section (issue #9's size work).
//
//   node scripts/wasm-size.mjs target/wasm32-unknown-unknown/release/kinolab.wasm   # before inlining by wasm-opt
//   node scripts/wasm-size.mjs FILE.wasm --top 40             # the 40 largest functions too
//   node scripts/wasm-size.mjs FILE.wasm --group clarabel     # every function of one group
//
// cargo's own output keeps its names (rustc's wasm target writes a name section); for the module
// after wasm-bindgen and wasm-opt, keep them with `wasm-bindgen --keep-debug` and `wasm-opt -g`.
// After wasm-opt, most code is inlined into the exports' shims, so read cargo's output for the
// attribution by crate. "gzip" is each group's function bodies gzipped together (-9): an
// estimate of the group's share of the gzipped module.
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';

const args = process.argv.slice(2);
const file = args.find((a, i) => !a.startsWith('--') && !['--top', '--group'].includes(args[i - 1]));
if (!file) {
  console.error('usage: node scripts/wasm-size.mjs FILE.wasm [--top N] [--group NAME]');
  process.exit(2);
}
const top = args.includes('--top') ? Number(args[args.indexOf('--top') + 1]) : 0;
const only = args.includes('--group') ? args[args.indexOf('--group') + 1] : null;

// ---- the module: section sizes, function bodies, function names --------------------------------
const b = readFileSync(file);
let p = 8;
const leb = () => {
  let r = 0, s = 0, x;
  do { x = b[p++]; r += (x & 0x7f) * 2 ** s; s += 7; } while (x & 0x80);
  return r;
};
const sections = [];
const bodies = [];
const names = new Map();
let imported = 0;
while (p < b.length) {
  const id = b[p++];
  const len = leb();
  const end = p + len;
  let label = ['custom', 'type', 'import', 'function', 'table', 'memory', 'global', 'export', 'start', 'element', 'code', 'data', 'datacount'][id] ?? `#${id}`;
  if (id === 0) {
    const n = leb();
    label = `custom "${b.subarray(p, p + n).toString()}"`;
    p += n;
    if (label === 'custom "name"') {
      while (p < end) {
        const sub = b[p++];
        const size = leb();
        const next = p + size;
        if (sub === 1) {
          for (let i = 0, count = leb(); i < count; i++) {
            const index = leb();
            const l = leb();
            names.set(index, b.subarray(p, p + l).toString());
            p += l;
          }
        }
        p = next;
      }
    }
  } else if (id === 2) {
    for (let i = 0, count = leb(); i < count; i++) {
      const skip = () => { const n = leb(); p += n; }; // (`p += leb()` would read p before leb moves it)
      skip(); // module
      skip(); // field
      const kind = b[p++];
      if (kind === 0) { imported++; leb(); }
      else if (kind === 1) { p++; if (leb() & 1) { leb(); leb(); } else leb(); }
      else if (kind === 2) { if (leb() & 1) { leb(); leb(); } else leb(); }
      else if (kind === 3) p += 2;
      else if (kind === 4) { p++; leb(); }
    }
  } else if (id === 10) {
    for (let i = 0, count = leb(); i < count; i++) {
      const l = leb();
      bodies.push([p, l]);
      p += l;
    }
  }
  sections.push([label, len]);
  p = end;
}

// ---- names: rustc's legacy mangling (_ZN…E) decoded, v0 (_R…) made readable -------------------
const demangle = (s) => {
  if (s.startsWith('_ZN')) {
    const parts = [];
    let i = 3;
    while (i < s.length && s[i] !== 'E') {
      let n = 0;
      while (s[i] >= '0' && s[i] <= '9') n = n * 10 + Number(s[i++]);
      parts.push(s.slice(i, i + n));
      i += n;
    }
    if (/^h[0-9a-f]{16}$/.test(parts.at(-1) ?? '')) parts.pop();
    const codes = { LT: '<', GT: '>', C: ',', RF: '&', BP: '*', SP: '@', LP: '(', RP: ')', u20: ' ', u27: "'", u3b: ';', u5b: '[', u5d: ']', u7b: '{', u7d: '}', u7e: '~' };
    return parts.join('::').replace(/\$([A-Za-z0-9]+)\$/g, (m, c) => codes[c] ?? m).replace(/\.\./g, '::').replace(/^_</, '<');
  }
  if (s.startsWith('_R')) return s.replace(/Cs[0-9A-Za-z_]+?_/g, '').replace(/\d+/g, ':');
  return s;
};

// ---- groups: first match wins -----------------------------------------------------------------
const GROUPS = [
  ['tape serializer (results)', /wasm::tape|wasm::to_js|serde_core::ser|serde::ser|Serialize for kinolab|as serde_core::ser::/],
  ['serde/serde_json deserialisation (options)', /Deserialize|serde_json|serde_path_to_error|wasm::parse|serde_core::de|serde::de|serde::private::de|Visitor|tsify/],
  ['clarabel', /clarabel|\bamd::/],
  ['nalgebra', /nalgebra/],
  ['argmin', /argmin/],
  ['core::fmt / panics / error text', /core::fmt|:fmt:|alloc::fmt|flt2dec|:flt:dec:|Display|Debug|panic|format|kinolab::error|rustc_demangle|backtrace|anyhow/],
  ['wasm-bindgen / js-sys glue', /wasm_bindgen|js_sys|web_sys|__wbg|__wbindgen|__externref|externref shim|multivalue shim/],
  ['std / alloc / core (other)', /^(alloc::|core::|std::|hashbrown|dlmalloc|_R|<alloc|<core|<std|<&|<\[|compiler_builtins|memcpy|memset|memmove|memcmp|<T as alloc|<T as core|<dlmalloc|<hashbrown)/],
];
const FAMILIES = ['velocity', 'eta', 'dubins', 'agv', 'parking', 'trailer', 'tracking', 'raceline', 'tiles', 'sampling', 'collision', 'vehicle', 'numeric', 'profile', 'path', 'geometry'];
const groupOf = (name) => {
  const binding = name.match(/kinolab::wasm::(\w+)::/);
  if (binding && FAMILIES.includes(binding[1]) && !/Deserialize|Visitor/.test(name)) return `binding ${binding[1]}`;
  const g = GROUPS.find(([, re]) => re.test(name));
  if (g) return g[0];
  const f = FAMILIES.find((f) => name.includes(`kinolab::${f}::`));
  return f ? `core ${f}` : 'other';
};

const rows = bodies.map(([at, len], i) => {
  const name = demangle(names.get(i + imported) ?? `f${i + imported}`);
  return { len, at, name, group: groupOf(name) };
});
const total = rows.reduce((a, r) => a + r.len, 0);

if (only) {
  for (const r of rows.filter((r) => r.group === only).sort((x, y) => y.len - x.len)) console.log(String(r.len).padStart(8), r.name);
  process.exit(0);
}
console.log(`${file}: ${b.length} bytes, ${gzipSync(b, { level: 9 }).length} gzipped`);
for (const [label, len] of sections) console.log(`  section ${label.padEnd(36)} ${String(len).padStart(9)}`);
console.log(`\ncode by group (${rows.length} functions, ${total} bytes of bodies${names.size ? '' : '; no name section'}):`);
const byGroup = new Map();
for (const r of rows) (byGroup.get(r.group) ?? byGroup.set(r.group, []).get(r.group)).push(r);
const table = [...byGroup].map(([g, rs]) => {
  const bytes = rs.reduce((a, r) => a + r.len, 0);
  const gz = gzipSync(Buffer.concat(rs.map((r) => b.subarray(r.at, r.at + r.len))), { level: 9 }).length;
  return [g, bytes, gz, rs.length];
}).sort((x, y) => y[1] - x[1]);
console.log(`${'bytes'.padStart(9)} ${'share'.padStart(6)} ${'gzip'.padStart(8)} ${'fns'.padStart(5)}  group`);
for (const [g, bytes, gz, n] of table) {
  console.log(`${String(bytes).padStart(9)} ${(100 * bytes / total).toFixed(1).padStart(5)}% ${String(gz).padStart(8)} ${String(n).padStart(5)}  ${g}`);
}
if (top) {
  console.log(`\nlargest ${top} functions:`);
  for (const r of [...rows].sort((x, y) => y.len - x.len).slice(0, top)) console.log(`${String(r.len).padStart(9)}  ${r.name.slice(0, 160)}  [${r.group}]`);
}
