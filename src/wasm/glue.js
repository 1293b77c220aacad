// The JavaScript half of kinolab's wasm boundary (imported by src/wasm/parse.rs and
// src/wasm/tape.rs; wasm-bindgen ships it as pkg/snippets/…/glue.js). Two jobs, each one call
// per export, so that a call costs a few crossings instead of one per value:
// - `copyOptions`: the options as JSON text, for the strict reader in Rust;
// - `decode`: a result written by Rust as one tape of numbers, rebuilt as plain JS values.
// Both run while wasm frames are on the stack, so Rust calls them through catching imports: an
// exception (a getter, a Proxy trap, a polluted prototype) returns as an error and never
// unwinds through wasm (../shared/PITFALLS.md).

/** Marks a value that JSON cannot carry (`\u0001NaN`, `\u0001a function`, …). */
const MARK = '\u0001';
/** How many values the plain-data test visits before it gives up and marks instead. */
const PLAIN_BUDGET = 1e6;
/** Values nested deeper than this are refused before they are copied (serde_json reads at most
 *  128 levels anyway). */
const MAX_DEPTH = 200;
/** Arrays and typed arrays longer than this are refused (as src/wasm/parse.rs says). */
const MAX_ARRAY = 1e7;

/**
 * The options as JSON text. Plain data (finite numbers, strings, booleans, arrays, plain
 * objects, nothing with a `toJSON`) is copied by one `JSON.stringify`. Anything else is copied
 * with a replacer that marks what JSON would lose or change — NaN and ±Infinity, functions,
 * symbols, BigInts — and turns typed arrays into arrays, so that the reader can say exactly
 * what was wrong ("radius must be finite (got NaN)") and accepts a `Float64Array` where an
 * array of numbers is expected. Both copies give the same text for plain data.
 */
export function copyOptions(value) {
  let isPlain = false;
  try {
    isPlain = plain(value);
  } catch (e) {
    // A value too long or too deep is refused before any copy, whatever the caller's stack (a
    // recursive copy of 4000 levels overflows when called from deep in a page's code). A trap
    // or getter that throws here is met again (and located) by the copy if `JSON.stringify`
    // uses it too: the test itself decides nothing.
    if (e === TOO_LONG) throw new RangeError('an array is too long to read');
    if (e === TOO_DEEP) throw new RangeError('nested too deeply');
  }
  return isPlain ? JSON.stringify(value) : JSON.stringify(value, mark);
}

const TOO_LONG = Symbol('too long');
const TOO_DEEP = Symbol('too deep');

function mark(_key, v) {
  switch (typeof v) {
    case 'number':
      return v - v === 0 ? v : MARK + (v !== v ? 'NaN' : v > 0 ? 'Infinity' : '-Infinity');
    case 'function':
      return MARK + 'a function';
    case 'symbol':
      return MARK + 'a symbol';
    case 'bigint':
      return MARK + 'a BigInt';
    case 'object':
      if (v !== null && ArrayBuffer.isView(v)) {
        if (!(v.length <= MAX_ARRAY)) return MARK + 'a typed array too long to read';
        try {
          return Array.from(v);
        } catch {
          return MARK + 'a typed array that could not be read';
        }
      }
      return v;
    default:
      return v;
  }
}

/**
 * True when `JSON.stringify` copies `root` exactly as the marking copy would. Throws TOO_LONG
 * or TOO_DEEP for what no copy should attempt (checked over the whole value, up to the budget).
 */
function plain(root) {
  const stack = [root];
  const depths = [0];
  let budget = PLAIN_BUDGET;
  let isPlain = true;
  const seen = new Set();
  while (stack.length > 0) {
    const v = stack.pop();
    const depth = depths.pop();
    if (--budget < 0) return false;
    switch (typeof v) {
      case 'number':
        if (v - v !== 0) isPlain = false;
        continue;
      case 'string':
      case 'boolean':
      case 'undefined':
        continue;
      case 'object':
        break;
      default:
        isPlain = false;
        continue;
    }
    if (v === null) continue;
    if (depth > MAX_DEPTH) throw TOO_DEEP;
    // An object met twice (a cycle, or shared) is left to the marking copy, and not entered
    // again.
    if (seen.has(v)) {
      isPlain = false;
      continue;
    }
    seen.add(v);
    if (typeof v.toJSON === 'function' || ArrayBuffer.isView(v)) {
      isPlain = false;
      continue;
    }
    if (Array.isArray(v)) {
      // A sparse array can be billions of holes long: refuse it before copying it.
      if (v.length > MAX_ARRAY) throw TOO_LONG;
      if (v.length > budget) return false;
      for (let i = 0; i < v.length; i++) {
        stack.push(v[i]);
        depths.push(depth + 1);
      }
    } else {
      const proto = Object.getPrototypeOf(v);
      if (proto !== Object.prototype && proto !== null) isPlain = false;
      const keys = Object.keys(v);
      for (let i = 0; i < keys.length; i++) {
        stack.push(v[keys[i]]);
        depths.push(depth + 1);
      }
    }
  }
  return isPlain;
}

// ---- results ---------------------------------------------------------------------------------
// The tape (written by src/wasm/tape.rs): a sequence of f64 values, each value a tag and its
// payload. Keys and other static strings (struct fields, enum variants) are numbered once per
// instance (`addKey`), so a result carries numbers only.

const keys = [];

/** Learn static string number `id` (called once per string and instance). */
export function addKey(id, text) {
  keys[id] = text;
}

const NULL = 0, FALSE = 1, TRUE = 2, NUM = 3, STR = 4, KEY = 5, F64 = 6, U8 = 7, ARR = 8, OBJ = 9;

/** The value written on `tape` (a view of wasm memory: it is read, never kept). */
export function decode(tape) {
  let i = 0;
  const text = () => {
    const n = tape[i++];
    let s = '';
    if (n <= 64) {
      for (let j = 0; j < n; j++) s += String.fromCharCode(tape[i + j]);
    } else {
      for (let j = 0; j < n; j += 4096) {
        s += String.fromCharCode.apply(null, tape.subarray(i + j, i + Math.min(n, j + 4096)));
      }
    }
    i += n;
    return s;
  };
  const value = () => {
    switch (tape[i++]) {
      case NULL:
        return null;
      case FALSE:
        return false;
      case TRUE:
        return true;
      case NUM:
        return tape[i++];
      case STR:
        return text();
      case KEY:
        return keys[tape[i++]];
      case F64: {
        const n = tape[i++];
        const out = tape.slice(i, i + n);
        i += n;
        return out;
      }
      case U8: {
        const n = tape[i++];
        const out = Uint8Array.from(tape.subarray(i, i + n));
        i += n;
        return out;
      }
      case ARR: {
        const n = tape[i++];
        const out = new Array(n);
        for (let j = 0; j < n; j++) out[j] = value();
        return out;
      }
      case OBJ: {
        const n = tape[i++];
        const out = {};
        for (let j = 0; j < n; j++) {
          const k = tape[i++];
          const name = k >= 0 ? keys[k] : text();
          const v = value();
          // An inherited name (a setter someone put on Object.prototype) is defined, not assigned.
          if (name in out) Object.defineProperty(out, name, { value: v, enumerable: true, writable: true, configurable: true });
          else out[name] = v;
        }
        return out;
      }
      default:
        throw new Error(`kinolab: corrupt result tape at ${i - 1}`);
    }
  };
  return value();
}
