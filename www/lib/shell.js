// The demo shell: what every kinolab demo shares, so that a demo is a declaration plus its own
// drawing. A demo page (`www/demos/<id>/main.js`) exports a declaration; the shell renders its
// markup, header, error banner and export bar, keeps its whole state in the URL hash (debounced,
// restored exactly on load), exposes the test hooks (`window.kinolab`), and mounts it either as
// the page (`runPage`) or inside a `<kinolab-demo>` element (`mount`, used by embed.js), any
// number of times on one page (each mount has its own state, handles, plots and animation).
//
// Usage (www/demos/<id>/main.js):
//
//   import { defineDemo, layout } from '../../lib/shell.js';
//   export default defineDemo({
//     id: 'eta3', url: import.meta.url,
//     title: 'η³-splines', subtitle: 'G³ interpolation (Lini 2012)',
//     html: layout({ label: 'path view: drag the poses', hint: 'Drag a white disc…' }), // or your own markup
//     css: ['velocity.css'],            // optional stylesheets, relative to main.js
//     state: () => ({ start: {...}, eta: [13, 13] }),  // JSON-serialisable defaults: the whole state
//     keys: ['length', 'kappaMax'],     // optional: result numbers that "copy as code" prints
//     samples: (result) => ({ s: result.s, x: result.x }),  // optional: where the CSV columns are
//                                       // (their arrays of the most common length; default: the result)
//     async setup(ctx) {
//       // ctx.state: the state (defaults merged with the permalink / embed state: ctx.restored,
//       //   ctx.saved is what was given, possibly partial)
//       // ctx.$(id), ctx.$$(selector): elements of this mount (never document.getElementById)
//       // ctx.panel, ctx.banner (ErrorBanner), ctx.section(title), ctx.readout(): panel helpers
//       // ctx.view(worldView): register the main view (its pan/zoom joins the state, PNG/SVG export)
//       // ctx.solve(fn, options, { readout }): a planner call on this thread, timed, errors to the banner
//       // ctx.worker(): a PlanWorker (www/lib/worker.js: start / progress / result / cancel)
//       // ctx.planned(result, { fn, options }): after each plan (result may be null). The first
//       //   call resolves `ready`; the call record feeds "copy as code".
//       // ctx.changed(): state changed outside a plan (the shell also watches input events)
//       // ctx.on(target, type, fn): a listener removed when the mount is destroyed; ctx.onDestroy(fn)
//       // ctx.api: the hooks object (window.kinolab on a page, element.kinolab when embedded)
//       ...build the panel and views from ctx.state, plan, call ctx.planned(...)
//       return { view, handles, plots, animator };  // demo-specific test hooks
//     },
//   });
//
// and www/demos/<id>/index.html runs it (the shell adds uPlot's and the demo's stylesheets):
//   <!doctype html>
//   <html lang="en" data-kinolab="eta"><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
//   <title>η³-splines — kinolab</title><link rel="stylesheet" href="../../style.css">
//   <script type="module">import { runPage } from '../../lib/shell.js'; import demo from './main.js'; runPage(demo);</script>
//   </html>
//
// Hooks every demo gets (beside its own): `kinolab.state()` (a JSON copy of the whole state; as a
// property, `kinolab.state.x` still reads the live state), `kinolab.result()` (the last result;
// `kinolab.result.x` reads it, `kinolab.result` is null when there is none), `kinolab.ready` (a
// promise resolved after the first plan), `kinolab.call` (the last { fn, options }), and
// `kinolab.exports`: png() (data URL), svg(), csv(), json(), code(), link(), embed() (strings).
import { call } from './kinolab.js';
import { ErrorBanner, Readout } from './controls.js';
import { PlanWorker } from './worker.js';
import * as ex from './export.js';

/** The root of the playground (the folder holding index.html, lib/, demos/, pkg/). */
export const ROOT = new URL('../', import.meta.url);

const DEBOUNCE_MS = 250; // the hash / change event follow 250 ms after the last change …
const MAX_WAIT_MS = 1000; // … and at least once a second during a long drag

/** Declare a demo (checks the declaration; returns it). */
export function defineDemo(decl) {
  for (const k of ['id', 'title', 'state', 'setup']) if (!decl[k]) throw new Error(`demo declaration: missing ${k}`);
  return decl;
}

/** The standard demo markup: a canvas, the animation bar, a hint, the panel and the plots. */
export function layout({ label = 'demo view', hint = '', notes = '<div class="warnings" id="warnings" hidden></div>', plots = true } = {}) {
  return `<div class="banner" id="error" hidden></div>
  ${notes}
  <main class="demo">
    <section class="stage">
      <canvas id="canvas" aria-label="${label}"></canvas>
      <div id="anim"></div>
      <p class="hint">${hint}</p>
    </section>
    <aside class="panel" id="panel"></aside>
  </main>
  ${plots ? '<section class="plots" id="plots"></section>' : ''}`;
}

// ---- state helpers ------------------------------------------------------------------------------
const isObj = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);
const clone = (v) => (v === undefined ? undefined : JSON.parse(JSON.stringify(ex.plain(v))));

/** Defaults overlaid with a saved state: objects merge key by key, everything else is replaced. */
export function mergeState(defaults, saved) {
  if (!isObj(saved)) return defaults;
  const out = isObj(defaults) ? defaults : {};
  for (const [k, v] of Object.entries(saved)) {
    out[k] = isObj(v) && isObj(out[k]) ? mergeState(out[k], v) : clone(v);
  }
  return out;
}

/** base64url of the UTF-8 JSON of a state (what goes after `#state=`). */
export function encodeState(s) {
  const bytes = new TextEncoder().encode(JSON.stringify(s));
  let bin = '';
  for (const b of bytes) bin += String.fromCharCode(b);
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/** The state of a `#state=` hash value or an embed `state` attribute (JSON or base64url). */
export function decodeState(text) {
  if (!text) return null;
  const t = text.trim();
  try {
    if (t.startsWith('{')) return JSON.parse(t);
    const bin = atob(t.replace(/-/g, '+').replace(/_/g, '/'));
    return JSON.parse(new TextDecoder().decode(Uint8Array.from(bin, (c) => c.charCodeAt(0))));
  } catch {
    return null;
  }
}

/** The state in a URL hash (`#state=…`), or null. */
export function stateFromHash(hash = location.hash) {
  const m = /(?:^#|&)state=([^&]*)/.exec(hash);
  return m ? decodeState(decodeURIComponent(m[1])) : null;
}

/**
 * A hook that is both a function and the live object: `hook()` returns `snapshot()`, `hook.k`
 * reads (and writes) `get().k`. Lets `kinolab.state()` / `kinolab.result()` coexist with the
 * older property-style hooks (`kinolab.state.speed`, `kinolab.result.x`).
 */
function liveHook(get, snapshot) {
  const obj = () => Object(get());
  return new Proxy(() => {}, {
    apply: () => snapshot(),
    get: (_, k) => Reflect.get(obj(), k),
    set: (_, k, v) => Reflect.set(obj(), k, v),
    has: (_, k) => k in obj(),
    ownKeys: () => Reflect.ownKeys(obj()),
    getOwnPropertyDescriptor: (_, k) => {
      const d = Reflect.getOwnPropertyDescriptor(obj(), k);
      if (d) d.configurable = true;
      return d;
    },
  });
}

// ---- mounting -----------------------------------------------------------------------------------
/**
 * Mount a demo into `container` (queried through `root`: the document or a shadow root).
 * @param {object} decl the demo declaration
 * @param {HTMLElement} container
 * @param {{ root?: Document | ShadowRoot, state?: object, embedded?: boolean, controls?: 'full' | 'minimal' | 'none',
 *   onChange?: (state) => void, onPlanned?: (result) => void, autoplay?: boolean, expose?: (api) => void }} opts
 *   expose gets the hooks object before the demo's setup runs (it fills in during setup).
 * @returns {Promise<{ api: object, state: () => object, result: () => any, ready: Promise<void>, destroy: () => void }>}
 */
export async function mount(decl, container, opts = {}) {
  const { root = document, embedded = false, controls = 'full', onChange, onPlanned, autoplay = false } = opts;
  const saved = opts.state && isObj(opts.state) ? clone(opts.state) : null;
  const savedView = saved?.view;
  if (saved) delete saved.view;
  const state = mergeState(decl.state(), saved);

  const demoUrl = decl.url ? new URL('./', decl.url) : new URL(`demos/${decl.id}/`, ROOT);
  container.classList.add('kinolab', `kinolab-${decl.id}`, `controls-${controls}`);
  container.innerHTML = `${embedded ? '' : `<header class="top">
    <a href="../../">kinolab</a>
    <h1>${decl.title}</h1>
    ${decl.subtitle ? `<span class="sub">${decl.subtitle}</span>` : ''}
  </header>`}${decl.html ?? layout()}`;
  if (!embedded) for (const href of [new URL('style.css', ROOT).href, new URL('vendor/uplot/dist/uPlot.min.css', ROOT).href, ...(decl.css ?? [])]) {
    if ([...document.querySelectorAll('link[rel=stylesheet]')].some((l) => l.href === new URL(href, demoUrl).href)) continue;
    const link = document.createElement('link');
    link.rel = 'stylesheet';
    link.href = new URL(href, demoUrl).href;
    document.head.append(link);
  }
  const $ = (id) => container.querySelector(`#${CSS.escape(id)}`);
  const $$ = (sel) => container.querySelectorAll(sel);

  const abort = new AbortController();
  const cleanups = [];
  const workers = [];
  let result = null;
  let lastCall = null;
  let mainView = null;
  let resolveReady;
  const ready = new Promise((ok) => { resolveReady = ok; });
  let first = true;
  let destroyed = false;

  const fullState = () => {
    const s = clone(state);
    if (mainView) s.view = { center: [mainView.cx, mainView.cy], scale: mainView.scale };
    return s;
  };

  // Change detection: after each plan and each user input, compare the serialised state.
  let lastSnapshot = null;
  let timer = null;
  let waitingSince = 0;
  const check = () => {
    timer = null;
    waitingSince = 0;
    if (destroyed) return;
    const s = fullState();
    const text = JSON.stringify(s);
    if (text === lastSnapshot) return;
    lastSnapshot = text;
    onChange?.(s);
  };
  const changed = () => {
    const now = performance.now();
    if (timer) clearTimeout(timer);
    if (!waitingSince) waitingSince = now;
    timer = setTimeout(check, now - waitingSince >= MAX_WAIT_MS ? 0 : DEBOUNCE_MS);
  };
  for (const type of ['input', 'change', 'pointerup', 'keyup', 'wheel', 'click']) {
    container.addEventListener(type, changed, { signal: abort.signal, passive: true });
  }

  // After the first plan (and whatever fitting the demo does on it), the saved pan / zoom.
  ready.then(() => {
    if (savedView && mainView && Array.isArray(savedView.center)) {
      mainView.cx = savedView.center[0];
      mainView.cy = savedView.center[1];
      mainView.scale = savedView.scale;
      mainView.requestDraw();
    }
    lastSnapshot = JSON.stringify(fullState());
  });

  const api = {};
  opts.expose?.(api);
  const panel = $('panel');
  const errorEl = $('error');
  const ctx = {
    decl, state, root, container, embedded, controls, api,
    restored: saved !== null,
    saved, // the state given to this mount (permalink / embed; may be partial), or null
    $, $$,
    panel,
    banner: errorEl ? new ErrorBanner(errorEl) : null,
    section(title) {
      const e = document.createElement('h2');
      e.textContent = title;
      panel.append(e);
      return e;
    },
    readout(parent = panel) {
      const el = document.createElement('dl');
      el.className = 'readout';
      parent.append(el);
      return new Readout(el);
    },
    view(v) {
      mainView = v;
      return v;
    },
    /**
     * Run kinolab's `fn(options)` on this thread: its time goes into `readout` (under `timeKey`),
     * an error's message into the banner (cleared on success). Returns kinolab.js `call`'s record.
     */
    solve(fn, options, { readout = null, timeKey = 'solve time' } = {}) {
      const r = call(fn, options);
      readout?.set({ [timeKey]: r.ms < 1 ? `${(r.ms * 1000).toFixed(0)} µs` : `${r.ms.toFixed(2)} ms` });
      if (r.ok) ctx.banner?.clear(); else ctx.banner?.show(r.error.message);
      return r;
    },
    worker() {
      const w = new PlanWorker();
      workers.push(w);
      return w;
    },
    planned(r, call) {
      if (destroyed) return;
      result = r ?? null;
      if (call) lastCall = { fn: call.fn, options: clone(call.options) };
      if (first) {
        first = false;
        resolveReady();
      } else {
        changed();
      }
      onPlanned?.(result);
    },
    changed,
    on(target, type, fn, o = {}) {
      target.addEventListener(type, fn, { ...o, signal: abort.signal });
    },
    onDestroy(fn) {
      cleanups.push(fn);
    },
  };

  // The export bar.
  const bar = document.createElement('div');
  bar.className = 'exports';
  bar.setAttribute('role', 'toolbar');
  bar.setAttribute('aria-label', 'export');
  const stage = container.querySelector('.stage') ?? container;
  const hint = stage.querySelector(':scope > .hint');
  if (hint) stage.insertBefore(bar, hint); else stage.append(bar);

  // The hooks every demo has (its own join them after setup).
  const shellHooks = {
    state: { configurable: true, enumerable: true, get: () => liveHook(() => state, fullState) },
    result: { configurable: true, enumerable: true, get: () => (result == null ? null : liveHook(() => result, () => result)) },
    ready: { configurable: true, enumerable: true, value: ready },
    call: { configurable: true, enumerable: true, get: () => lastCall },
    demo: { configurable: true, enumerable: true, value: decl.id },
  };
  Object.defineProperties(api, shellHooks);
  const hooks = (await decl.setup(ctx)) ?? {};
  Object.defineProperties(api, Object.getOwnPropertyDescriptors(hooks));
  Object.defineProperties(api, shellHooks);

  // ---- exports ----------------------------------------------------------------------------------
  const samples = () => (result ? ex.defaultSamples(decl.samples ? decl.samples(result) : result) : {});
  const keys = () => decl.keys ?? Object.keys(ex.keyNumbers(result));
  const plots = () => Object.values(api.plots ?? {}).filter((p) => p && p.data && p.u);
  const canvases = () => {
    if (decl.canvases) return decl.canvases(ctx, api);
    if (mainView) return [mainView.canvas];
    return plots().map((p) => p.u.ctx.canvas);
  };
  const pageLink = () => {
    const u = new URL(demoUrl);
    u.hash = `state=${encodeState(fullState())}`;
    return u.href;
  };
  const embedCode = () => {
    const json = JSON.stringify(fullState()).replace(/&/g, '&amp;').replace(/'/g, '&#39;');
    return `<script type="module" src="${new URL('embed.js', ROOT).href}"></script>\n`
      + `<kinolab-demo demo="${decl.id}" controls="full" height="420" state='${json}'></kinolab-demo>\n`;
  };
  const exportsApi = {
    canvas: () => (canvases().length === 1 ? canvases()[0] : ex.stackCanvases(canvases())),
    async pngBlob() { return ex.canvasPng(exportsApi.canvas()); },
    async png() {
      const blob = await exportsApi.pngBlob();
      return new Promise((ok) => { const r = new FileReader(); r.onload = () => ok(r.result); r.readAsDataURL(blob); });
    },
    svg() {
      const parts = [];
      if (decl.svg) parts.push(decl.svg(ctx, api));
      else if (mainView) parts.push(ex.recordSvg(mainView.width, mainView.height, (c) => mainView.drawTo(c)));
      const ps = plots();
      if (ps.length) parts.push(ex.plotsSvg(ps.map((p) => ({ title: p.title, data: p.data }))));
      return parts.length === 1 ? parts[0] : ex.stackSvg(parts);
    },
    samples,
    csv: () => ex.toCsv(samples()),
    json: () => ex.toJson(result),
    code: () => (lastCall ? ex.toCode(lastCall, keys(), { page: decl.id }) : ''),
    keys,
    link: pageLink,
    embed: embedCode,
  };
  const note = document.createElement('span');
  note.className = 'export-note';
  note.setAttribute('aria-live', 'polite');
  const flash = (text) => { note.textContent = text; setTimeout(() => { if (note.textContent === text) note.textContent = ''; }, 2000); };
  const button = (label, title, fn) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = label;
    b.title = title;
    b.addEventListener('click', () => Promise.resolve(fn()).catch((e) => flash(`failed: ${e.message}`)));
    bar.append(b);
  };
  const file = (ext) => `kinolab-${decl.id}.${ext}`;
  button('PNG', 'the canvas as a PNG at device pixel ratio', async () => ex.download(file('png'), await exportsApi.pngBlob()));
  button('SVG', 'the scene and paths as SVG', () => ex.download(file('svg'), exportsApi.svg(), 'image/svg+xml'));
  button('CSV', 'the result samples as CSV', () => ex.download(file('csv'), exportsApi.csv(), 'text/csv'));
  button('JSON', 'the result as JSON', () => ex.download(file('json'), exportsApi.json(), 'application/json'));
  button('copy as code', 'the JS call that reproduces this result', async () => flash((await ex.copyText(exportsApi.code())) ? 'code copied' : 'copy failed'));
  button('copy link', 'a link to this exact state', async () => flash((await ex.copyText(pageLink())) ? 'link copied' : 'copy failed'));
  button('copy embed code', 'HTML that embeds this demo in this state', async () => flash((await ex.copyText(embedCode())) ? 'embed code copied' : 'copy failed'));
  bar.append(note);

  Object.defineProperty(api, 'exports', { configurable: true, enumerable: true, value: exportsApi });

  ready.then(() => {
    if (autoplay && !matchMedia('(prefers-reduced-motion: reduce)').matches) api.animator?.play?.();
  });

  const destroy = () => {
    destroyed = true;
    abort.abort();
    if (timer) clearTimeout(timer);
    for (const w of workers) w.terminate();
    api.animator?.pause?.();
    for (const fn of cleanups) { try { fn(); } catch { /* keep destroying */ } }
    container.innerHTML = '';
  };
  return { api, state: fullState, result: () => result, ready, destroy };
}

/**
 * Run a demo as the whole page: mount it into document.body with the state of the URL hash,
 * keep the hash up to date, expose `window.kinolab`, and set `body[data-ready]` after the first plan.
 */
export async function runPage(decl) {
  const saved = stateFromHash();
  const inst = await mount(decl, document.body, {
    state: saved,
    expose: (api) => { window.kinolab = api; },
    onChange: (s) => {
      history.replaceState(null, '', `${location.pathname}${location.search}#state=${encodeState(s)}`);
    },
  });
  window.kinolab = inst.api;
  await inst.ready;
  document.body.dataset.ready = 'true';
  return inst;
}
