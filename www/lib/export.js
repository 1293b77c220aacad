// Exports shared by every demo (used by shell.js): PNG of a canvas at device pixel ratio, SVG of
// a drawing (by replaying the demo's own canvas drawing into an SVG-recording 2-D context, so the
// SVG shows exactly what the canvas shows) and of signal plots, CSV and JSON of result samples,
// and the JS call that reproduces a result ("copy as code").

const esc = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
const num = (v) => (Number.isFinite(v) ? +v.toFixed(3) : 0);

/** Split '#rrggbbaa' (and '#rgb', '#rgba') into an SVG colour and an opacity. */
function paint(c) {
  if (typeof c !== 'string') return ['none', 1];
  const m = /^#([0-9a-f]{3,8})$/i.exec(c.trim());
  if (m) {
    let h = m[1];
    if (h.length === 3 || h.length === 4) h = [...h].map((x) => x + x).join('');
    if (h.length === 8) return [`#${h.slice(0, 6)}`, parseInt(h.slice(6), 16) / 255];
    return [`#${h.slice(0, 6)}`, 1];
  }
  return [c, 1];
}

/**
 * A recording stand-in for CanvasRenderingContext2D covering what kinolab's drawing code uses
 * (paths, arcs, rects, text, dashes, alpha, save/restore, transforms, clip). `toString()` gives
 * the SVG body; coordinates are in the CSS pixels of the drawing.
 */
export class SvgContext {
  constructor(width, height) {
    this.width = width;
    this.height = height;
    this.out = [];
    this._stack = [];
    this._path = [];
    this._m = [1, 0, 0, 1, 0, 0];
    this._clipId = 0;
    this._clip = null;
    this.strokeStyle = '#000'; this.fillStyle = '#000'; this.lineWidth = 1; this.globalAlpha = 1;
    this.font = '10px sans-serif'; this.textAlign = 'start'; this.textBaseline = 'alphabetic';
    this.lineCap = 'butt'; this.lineJoin = 'miter'; this._dash = [];
    this.canvas = { width, height };
  }
  // -- state
  save() {
    this._stack.push({ s: this.strokeStyle, f: this.fillStyle, w: this.lineWidth, a: this.globalAlpha, font: this.font,
      ta: this.textAlign, tb: this.textBaseline, d: this._dash, m: this._m.slice(), c: this._clip });
  }
  restore() {
    const t = this._stack.pop();
    if (!t) return;
    this.strokeStyle = t.s; this.fillStyle = t.f; this.lineWidth = t.w; this.globalAlpha = t.a; this.font = t.font;
    this.textAlign = t.ta; this.textBaseline = t.tb; this._dash = t.d; this._m = t.m; this._clip = t.c;
  }
  setLineDash(d) { this._dash = d ? d.slice() : []; }
  getLineDash() { return this._dash.slice(); }
  setTransform(a, b, c, d, e, f) {
    if (typeof a === 'object') ({ a, b, c, d, e, f } = a);
    this._m = [a, b, c, d, e, f];
  }
  resetTransform() { this._m = [1, 0, 0, 1, 0, 0]; }
  transform(a, b, c, d, e, f) {
    const [A, B, C, D, E, F] = this._m;
    this._m = [A * a + C * b, B * a + D * b, A * c + C * d, B * c + D * d, A * e + C * f + E, B * e + D * f + F];
  }
  translate(x, y) { this.transform(1, 0, 0, 1, x, y); }
  scale(x, y) { this.transform(x, 0, 0, y, 0, 0); }
  rotate(a) { const c = Math.cos(a), s = Math.sin(a); this.transform(c, s, -s, c, 0, 0); }
  _p(x, y) { const [a, b, c, d, e, f] = this._m; return [a * x + c * y + e, b * x + d * y + f]; }
  _k() { const [a, b, c, d] = this._m; return Math.sqrt(Math.abs(a * d - b * c)) || 1; }
  // -- paths
  beginPath() { this._path = []; }
  moveTo(x, y) { const [X, Y] = this._p(x, y); this._path.push(`M${num(X)} ${num(Y)}`); }
  lineTo(x, y) { const [X, Y] = this._p(x, y); this._path.push(`L${num(X)} ${num(Y)}`); }
  closePath() { this._path.push('Z'); }
  quadraticCurveTo(cx, cy, x, y) { const [a, b] = this._p(cx, cy), [c, d] = this._p(x, y); this._path.push(`Q${num(a)} ${num(b)} ${num(c)} ${num(d)}`); }
  bezierCurveTo(c1x, c1y, c2x, c2y, x, y) {
    const [a, b] = this._p(c1x, c1y), [c, d] = this._p(c2x, c2y), [e, f] = this._p(x, y);
    this._path.push(`C${num(a)} ${num(b)} ${num(c)} ${num(d)} ${num(e)} ${num(f)}`);
  }
  rect(x, y, w, h) { this.moveTo(x, y); this.lineTo(x + w, y); this.lineTo(x + w, y + h); this.lineTo(x, y + h); this.closePath(); }
  arc(x, y, r, a0, a1, ccw = false) { this.ellipse(x, y, r, r, 0, a0, a1, ccw); }
  ellipse(x, y, rx, ry, rot, a0, a1, ccw = false) {
    // As short line segments (exact enough for a drawing, and transform-safe).
    let sweep = a1 - a0;
    if (!ccw && sweep < 0) sweep = (sweep % (2 * Math.PI)) + 2 * Math.PI;
    if (ccw && sweep > 0) sweep = (sweep % (2 * Math.PI)) - 2 * Math.PI;
    if (Math.abs(a1 - a0) >= 2 * Math.PI) sweep = ccw ? -2 * Math.PI : 2 * Math.PI;
    const n = Math.max(8, Math.ceil(Math.abs(sweep) / (Math.PI / 24)));
    const cr = Math.cos(rot), sr = Math.sin(rot);
    for (let i = 0; i <= n; i++) {
      const a = a0 + (sweep * i) / n;
      const ex = rx * Math.cos(a), ey = ry * Math.sin(a);
      const px = x + ex * cr - ey * sr, py = y + ex * sr + ey * cr;
      if (i === 0 && this._path.length === 0) this.moveTo(px, py); else this.lineTo(px, py);
    }
  }
  _attrs(kind) {
    const [c, o] = paint(kind === 'stroke' ? this.strokeStyle : this.fillStyle);
    const a = o * this.globalAlpha;
    let s = kind === 'stroke'
      ? `fill="none" stroke="${esc(c)}" stroke-width="${num(this.lineWidth * this._k())}"${this._dash.length ? ` stroke-dasharray="${this._dash.map((d) => num(d * this._k())).join(' ')}"` : ''}`
      : `fill="${esc(c)}"`;
    if (a < 1) s += ` ${kind === 'stroke' ? 'stroke' : 'fill'}-opacity="${+a.toFixed(3)}"`;
    if (this._clip) s += ` clip-path="url(#${this._clip})"`;
    return s;
  }
  stroke() { if (this._path.length) this.out.push(`<path d="${this._path.join('')}" ${this._attrs('stroke')}/>`); }
  fill() { if (this._path.length) this.out.push(`<path d="${this._path.join('')}" ${this._attrs('fill')}/>`); }
  clip() {
    const id = `clip${++this._clipId}`;
    this.out.push(`<clipPath id="${id}"><path d="${this._path.join('')}"/></clipPath>`);
    this._clip = id;
  }
  fillRect(x, y, w, h) { const p = this._path; this.beginPath(); this.rect(x, y, w, h); this.fill(); this._path = p; }
  strokeRect(x, y, w, h) { const p = this._path; this.beginPath(); this.rect(x, y, w, h); this.stroke(); this._path = p; }
  clearRect() {}
  fillText(text, x, y) {
    const [X, Y] = this._p(x, y);
    const [c, o] = paint(this.fillStyle);
    const m = /(\d+(?:\.\d+)?)px/.exec(this.font);
    const size = (m ? Number(m[1]) : 10) * this._k();
    const weight = /\b(bold|[5-9]00)\b/.exec(this.font)?.[1] ?? 'normal';
    const anchor = { center: 'middle', right: 'end', end: 'end' }[this.textAlign] ?? 'start';
    const base = { top: 'hanging', middle: 'middle', bottom: 'text-after-edge' }[this.textBaseline] ?? 'auto';
    this.out.push(`<text x="${num(X)}" y="${num(Y)}" font-family="system-ui, sans-serif" font-size="${num(size)}" font-weight="${weight}"`
      + ` text-anchor="${anchor}" dominant-baseline="${base}" fill="${esc(c)}"${o * this.globalAlpha < 1 ? ` fill-opacity="${+(o * this.globalAlpha).toFixed(3)}"` : ''}>${esc(text)}</text>`);
  }
  strokeText(text, x, y) { this.fillText(text, x, y); }
  measureText(text) { const m = /(\d+(?:\.\d+)?)px/.exec(this.font); return { width: String(text).length * 0.55 * (m ? Number(m[1]) : 10) }; }
  drawImage() {}
  createLinearGradient() { return { addColorStop() {} }; }
  toString() { return this.out.join('\n'); }
}

/** Replay `drawFn(ctx)` into an SVG document of `width` × `height` CSS pixels. */
export function recordSvg(width, height, drawFn) {
  const ctx = new SvgContext(width, height);
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, width, height);
  drawFn(ctx);
  return `<svg xmlns="http://www.w3.org/2000/svg" width="${num(width)}" height="${num(height)}" viewBox="0 0 ${num(width)} ${num(height)}">\n${ctx}\n</svg>\n`;
}

/** An SVG chart of signal plots ({ title, data: [x, ...ys] }), stacked, `width` wide. */
export function plotsSvg(plots, width = 640, height = 200) {
  const colors = ['#2563eb', '#d97706', '#7c3aed', '#dc2626', '#059669'];
  const parts = [];
  plots.forEach((p, k) => {
    const [xs, ...ys] = p.data;
    const oy = k * (height + 20);
    const pad = { l: 56, r: 12, t: 22, b: 26 };
    const finite = (a) => Array.from(a).filter(Number.isFinite);
    const allY = ys.flatMap(finite), allX = finite(xs);
    if (!allX.length || !allY.length) return;
    let [x0, x1] = [Math.min(...allX), Math.max(...allX)], [y0, y1] = [Math.min(...allY), Math.max(...allY)];
    if (!(x1 > x0)) x1 = x0 + 1;
    if (!(y1 > y0)) { y0 -= 1; y1 += 1; }
    const X = (x) => pad.l + ((x - x0) / (x1 - x0)) * (width - pad.l - pad.r);
    const Y = (y) => oy + pad.t + (1 - (y - y0) / (y1 - y0)) * (height - pad.t - pad.b);
    parts.push(`<g><text x="${pad.l}" y="${oy + 14}" font-family="system-ui, sans-serif" font-size="12" font-weight="600">${esc(p.title ?? '')}</text>`);
    parts.push(`<rect x="${pad.l}" y="${num(oy + pad.t)}" width="${width - pad.l - pad.r}" height="${height - pad.t - pad.b}" fill="none" stroke="#d1d5db"/>`);
    for (const [v, yy] of [[y0, Y(y0)], [y1, Y(y1)]]) parts.push(`<text x="${pad.l - 4}" y="${num(yy + 4)}" text-anchor="end" font-family="system-ui, sans-serif" font-size="10" fill="#6b7280">${+v.toPrecision(4)}</text>`);
    for (const [v, xx] of [[x0, X(x0)], [x1, X(x1)]]) parts.push(`<text x="${num(xx)}" y="${num(oy + height - 8)}" text-anchor="middle" font-family="system-ui, sans-serif" font-size="10" fill="#6b7280">${+v.toPrecision(4)}</text>`);
    ys.forEach((y, i) => {
      let d = '', pen = false;
      for (let j = 0; j < xs.length; j++) {
        if (!Number.isFinite(xs[j]) || !Number.isFinite(y[j])) { pen = false; continue; }
        d += `${pen ? 'L' : 'M'}${num(X(xs[j]))} ${num(Y(y[j]))}`;
        pen = true;
      }
      if (d) parts.push(`<path d="${d}" fill="none" stroke="${colors[i % colors.length]}" stroke-width="1.6"/>`);
    });
    parts.push('</g>');
  });
  const h = plots.length * (height + 20);
  return `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${h}" viewBox="0 0 ${width} ${h}">\n<rect width="${width}" height="${h}" fill="#fff"/>\n${parts.join('\n')}\n</svg>\n`;
}

/** Stack two SVG documents vertically into one. */
export function stackSvg(docs) {
  let y = 0, w = 0;
  const inner = [];
  for (const d of docs.filter(Boolean)) {
    const m = /width="([\d.]+)" height="([\d.]+)"/.exec(d);
    const dw = Number(m?.[1] ?? 0), dh = Number(m?.[2] ?? 0);
    inner.push(`<g transform="translate(0 ${y})">${d.replace(/^<svg[^>]*>/, '').replace(/<\/svg>\s*$/, '')}</g>`);
    y += dh + 10;
    w = Math.max(w, dw);
  }
  return `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${y}" viewBox="0 0 ${w} ${y}">\n${inner.join('\n')}\n</svg>\n`;
}

/** Typed arrays → arrays, recursively (what JSON.stringify should see). */
export function plain(v) {
  if (ArrayBuffer.isView(v)) return Array.from(v);
  if (Array.isArray(v)) return v.map(plain);
  if (v && typeof v === 'object') return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, plain(x)]));
  return v;
}

/** The result as JSON (typed arrays as arrays; non-finite numbers, which kinolab never returns, as null). */
export function toJson(result) {
  return `${JSON.stringify(plain(result), null, 1)}\n`;
}

/**
 * The result's samples as columns: the top-level typed arrays of the most common length (a demo
 * may declare its own `samples(result)` instead).
 */
export function defaultSamples(result) {
  if (!result || typeof result !== 'object') return {};
  const arrays = Object.entries(result).filter(([, v]) => ArrayBuffer.isView(v) || (Array.isArray(v) && v.every((x) => typeof x === 'number')));
  const counts = new Map();
  for (const [, v] of arrays) counts.set(v.length, (counts.get(v.length) ?? 0) + 1);
  const n = [...counts.entries()].sort((a, b) => b[1] - a[1] || b[0] - a[0])[0]?.[0];
  return Object.fromEntries(arrays.filter(([, v]) => v.length === n && n > 1));
}

/** CSV text of columns { name: array }: a header, then one row per sample. */
export function toCsv(columns) {
  const keys = Object.keys(columns);
  const n = keys.length ? Math.min(...keys.map((k) => columns[k].length)) : 0;
  const rows = [keys.join(',')];
  for (let i = 0; i < n; i++) rows.push(keys.map((k) => String(columns[k][i])).join(','));
  return `${rows.join('\n')}\n`;
}

/** The scalar numbers of a result (the "key numbers" that copy-as-code prints). */
export function keyNumbers(result, keys) {
  const out = {};
  const pick = keys ?? Object.keys(result ?? {}).filter((k) => typeof result[k] === 'number');
  for (const k of pick) {
    const v = k.split('.').reduce((o, p) => o?.[p], result);
    if (typeof v === 'number' || typeof v === 'string' || typeof v === 'boolean') out[k] = v;
  }
  return out;
}

/**
 * A standalone ES module that reproduces a result: imports the function from the `kinolab`
 * package (Node: `npm install <dist>/pkg`; in a page, import `<dist>/pkg/index.js` and `await
 * load()` first), calls it with the same options, and prints the key numbers as JSON.
 */
export function toCode({ fn, options }, keys, { page = '' } = {}) {
  const opts = JSON.stringify(plain(options), null, 2);
  const lines = [
    `// kinolab: ${fn}${page ? ` (from ${page})` : ''}`,
    '// Node: npm install <kinolab dist>/pkg, then run this file as an ES module (node call.mjs).',
    `// In a page: import { load, ${fn} } from '<kinolab dist>/pkg/index.js'; await load();`,
    `import { ${fn} } from 'kinolab';`,
    '',
    `const result = ${fn}(${opts});`,
    '',
    `const keys = ${JSON.stringify(keys)};`,
    "const pick = (k) => k.split('.').reduce((o, p) => o?.[p], result);",
    'console.log(JSON.stringify(Object.fromEntries(keys.map((k) => [k, pick(k)]))));',
    '',
  ];
  return lines.join('\n');
}

/** PNG (a Blob) of a canvas at its backing-store resolution (device pixel ratio × CSS size). */
export function canvasPng(canvas) {
  return new Promise((ok, fail) => canvas.toBlob((b) => (b ? ok(b) : fail(new Error('the canvas could not be encoded'))), 'image/png'));
}

/** One canvas stacking several (uPlot's, a demo's views), at their backing-store resolution. */
export function stackCanvases(canvases) {
  const list = canvases.filter((c) => c && c.width > 0 && c.height > 0);
  const out = document.createElement('canvas');
  out.width = Math.max(1, ...list.map((c) => c.width));
  out.height = Math.max(1, list.reduce((h, c) => h + c.height, 0));
  const ctx = out.getContext('2d');
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, out.width, out.height);
  let y = 0;
  for (const c of list) { ctx.drawImage(c, 0, y); y += c.height; }
  return out;
}

/** Offer `data` (a string or Blob) as a download named `name`. */
export function download(name, data, type = 'text/plain') {
  const blob = data instanceof Blob ? data : new Blob([data], { type });
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.style.display = 'none';
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

/** Copy text to the clipboard; falls back to a prompt-free hidden textarea. */
export async function copyText(text) {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    const t = document.createElement('textarea');
    t.value = text;
    t.style.position = 'fixed'; t.style.opacity = '0';
    document.body.append(t);
    t.select();
    let ok = false;
    try { ok = document.execCommand('copy'); } catch { ok = false; }
    t.remove();
    return ok;
  }
}
