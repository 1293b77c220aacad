// Labelled sliders bound to numeric inputs, labelled selects, the error banner, and small readouts.

/**
 * A parameter control: a range slider and a numeric input showing the same value.
 * With `log: true` the slider moves in log space (min, max > 0). The numeric input accepts any
 * text; what is not a number is passed on as NaN so the core can explain what is wrong.
 * @returns {{ el: HTMLElement, get value(): number, set(v: number, silent?: boolean): void }}
 */
export function slider(parent, { label, min, max, step = 'any', value, log = false, unit = '', title = '', onInput }) {
  const row = document.createElement('label');
  row.className = 'param';
  if (title) row.title = title;
  const name = document.createElement('span');
  name.className = 'param-name';
  name.innerHTML = label;
  const range = document.createElement('input');
  range.type = 'range';
  const res = 1000;
  const toRange = (v) => (log ? (Math.log(v / min) / Math.log(max / min)) * res : v);
  const fromRange = (r) => (log ? min * Math.exp((r / res) * Math.log(max / min)) : r);
  if (log) {
    range.min = 0; range.max = res; range.step = 1;
  } else {
    range.min = min; range.max = max; range.step = step;
  }
  const num = document.createElement('input');
  num.type = 'text';
  num.inputMode = 'decimal';
  num.className = 'param-num';
  num.setAttribute('aria-label', label.replace(/<[^>]+>/g, ''));
  const u = document.createElement('span');
  u.className = 'param-unit';
  u.innerHTML = unit;
  row.append(name, range, num, u);
  parent.append(row);
  let current = value;
  const show = (v, fromText = false) => {
    if (Number.isFinite(v)) range.value = String(toRange(Math.min(max, Math.max(min, v))));
    if (!fromText) num.value = format(v);
  };
  range.addEventListener('input', () => {
    current = fromRange(Number(range.value));
    show(current);
    onInput?.(current);
  });
  num.addEventListener('input', () => {
    const t = num.value.trim();
    current = t === '' ? NaN : Number(t);
    show(current, true);
    onInput?.(current);
  });
  show(value);
  return {
    el: row,
    input: num,
    get value() { return current; },
    set(v, silent = true) {
      current = v;
      show(v);
      if (!silent) onInput?.(v);
    },
  };
}

export function format(v) {
  if (!Number.isFinite(v)) return String(v);
  if (v === 0) return '0';
  const a = Math.abs(v);
  return a >= 1e4 || a < 1e-3 ? v.toExponential(3) : String(+v.toPrecision(4));
}

/** The banner that shows the core's message when a call throws. */
export class ErrorBanner {
  constructor(el) {
    this.el = el;
    el.setAttribute('role', 'alert');
    this.clear();
  }
  show(message) {
    this.el.textContent = message;
    this.el.hidden = false;
  }
  clear() {
    this.el.textContent = '';
    this.el.hidden = true;
  }
}

/** A key/value readout list; `set({ key: text })`. */
export class Readout {
  constructor(el) {
    this.el = el;
    this.rows = new Map();
  }
  set(values) {
    for (const [k, v] of Object.entries(values)) {
      let dd = this.rows.get(k);
      if (!dd) {
        const dt = document.createElement('dt');
        dt.innerHTML = k;
        dd = document.createElement('dd');
        this.el.append(dt, dd);
        this.rows.set(k, dd);
      }
      dd.textContent = v;
    }
  }
}

/**
 * A labelled select in a parameter row (the layout of {@link slider}); `options` are
 * [value, text] pairs, `ariaLabel` (also its name) names it for assistive technology and tests.
 * @returns {HTMLSelectElement}
 */
export function choice(parent, { label, ariaLabel = label, options, value, onChange }) {
  const row = document.createElement('label');
  row.className = 'param';
  const name = document.createElement('span');
  name.className = 'param-name';
  name.textContent = label;
  const sel = document.createElement('select');
  sel.setAttribute('aria-label', ariaLabel);
  sel.name = ariaLabel;
  sel.style.gridColumn = 'span 3';
  for (const [v, text] of options) sel.append(new Option(text, v));
  sel.value = value;
  sel.addEventListener('change', () => onChange?.(sel.value));
  row.append(name, sel);
  parent.append(row);
  return sel;
}

/** A row of buttons; `items` maps label → handler. */
export function buttons(parent, items, className = 'presets') {
  const row = document.createElement('div');
  row.className = className;
  for (const [label, fn] of Object.entries(items)) {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = label;
    b.addEventListener('click', fn);
    row.append(b);
  }
  parent.append(row);
  return row;
}
