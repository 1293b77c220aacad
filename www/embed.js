// <kinolab-demo>: any kinolab demo inside any page, from a copy of dist/ on any static server.
//
//   <script type="module" src="https://example.org/course/kinolab/embed.js"></script>
//   <kinolab-demo demo="parking" controls="minimal" height="420" state='{"weights":[0.5,0.2,0.3]}'></kinolab-demo>
//
// Attributes: demo (eta3, velocity, agv, parking, trailer, airplane, tracking, raceline, tiles:
// any folder of demos/),
// state (JSON or the base64url of a permalink's #state=…; missing keys keep their defaults),
// controls = full (panel, plots, export bar) | minimal (view and animation bar) | none (the view),
// height (CSS px of the main view, default 420), autoplay (play the animation once planned, unless
// the reader prefers reduced motion).
// Properties: state (get: a JSON copy of the whole state; set: re-mounts the demo in that state),
// result (the last planner result), ready (a promise resolved after the first plan), kinolab
// (the demo's hooks, as window.kinolab on its page). Events: change (detail: state, debounced),
// planned (detail: result). Several elements are independent; they share one wasm instance.
import { mount, decodeState, ROOT } from './lib/shell.js';

const EMBED_CSS = `
:host { display: block; width: 100%; container-type: inline-size; --kinolab-height: 420px;
  font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: #111827; text-align: left; }
:host([hidden]) { display: none; }
.kinolab { background: var(--bg); border: 1px solid var(--line); border-radius: 8px; }
.kinolab .demo { padding: .6rem; gap: .6rem; }
.kinolab .stage canvas { height: var(--kinolab-height); min-height: 0; }
.kinolab .panel { max-height: calc(var(--kinolab-height) + 4rem); }
.kinolab-airplane .stage .views canvas { height: calc(var(--kinolab-height) * .62); min-height: 0; }
.kinolab-airplane .stage .side canvas { height: calc(var(--kinolab-height) * .38); min-height: 0; }
.controls-minimal .panel, .controls-minimal .plots, .controls-minimal .tables, .controls-minimal .hint,
.controls-minimal .exports, .controls-minimal .legend,
.controls-none .panel, .controls-none .plots, .controls-none .tables, .controls-none .hint,
.controls-none .exports, .controls-none .legend, .controls-none #anim { display: none; }
.controls-minimal .demo, .controls-none .demo { grid-template-columns: minmax(0, 1fr); }
@container (max-width: 760px) { .kinolab .demo { grid-template-columns: minmax(0, 1fr); } .kinolab .panel { max-height: none; } }
`;

const loadDemo = (name) => import(new URL(`demos/${encodeURIComponent(name)}/main.js`, ROOT).href).then((m) => m.default);

function stylesheet(href) {
  const link = document.createElement('link');
  link.rel = 'stylesheet';
  link.href = href;
  const loaded = new Promise((ok) => { link.onload = ok; link.onerror = ok; });
  return { link, loaded };
}

export class KinolabDemo extends HTMLElement {
  static get observedAttributes() { return ['demo', 'state', 'controls', 'height', 'autoplay']; }

  constructor() {
    super();
    this.attachShadow({ mode: 'open' });
    this._inst = null;
    this._state = undefined; // a state set through the property, until its mount is ready
    this._gen = 0;
    this._ready = Promise.resolve();
  }

  connectedCallback() { this._mount(); }

  disconnectedCallback() {
    this._gen++;
    this._inst?.destroy();
    this._inst = null;
  }

  attributeChangedCallback(name, old, value) {
    if (old === value || !this.isConnected || !this._inst) return;
    if (name === 'height') this._size();
    else this._mount();
  }

  /** A JSON copy of the demo's whole state (what a permalink holds). */
  get state() {
    if (this._state !== undefined) return JSON.parse(JSON.stringify(this._state));
    return this._inst ? this._inst.state() : decodeState(this.getAttribute('state') ?? '');
  }

  set state(s) {
    this._state = JSON.parse(JSON.stringify(s ?? {}));
    this._mount();
  }

  /** The last planner result (null before the first plan). */
  get result() { return this._inst?.result() ?? null; }

  /** Resolves after the first plan of the current mount. */
  get ready() { return this._ready; }

  /** The demo's hooks (as window.kinolab on its own page). */
  get kinolab() { return this._inst?.api ?? null; }

  _size() {
    const h = Number(this.getAttribute('height'));
    this.style.setProperty('--kinolab-height', `${Number.isFinite(h) && h > 0 ? h : 420}px`);
  }

  _mount() {
    const gen = ++this._gen;
    let done;
    this._ready = new Promise((ok) => { done = ok; });
    const run = async () => {
      const name = this.getAttribute('demo') ?? 'eta3';
      const decl = await loadDemo(name);
      if (gen !== this._gen) return;
      this._inst?.destroy();
      this._inst = null;
      this._size();
      const root = this.shadowRoot;
      root.innerHTML = '';
      const demoUrl = new URL(decl.url ?? `demos/${name}/main.js`, ROOT);
      const sheets = [new URL('style.css', ROOT).href, new URL('vendor/uplot/dist/uPlot.min.css', ROOT).href,
        ...(decl.css ?? []).map((c) => new URL(c, demoUrl).href)].map(stylesheet);
      const style = document.createElement('style');
      style.textContent = EMBED_CSS;
      root.append(...sheets.map((s) => s.link), style);
      await Promise.all(sheets.map((s) => s.loaded));
      if (gen !== this._gen) return;
      const container = document.createElement('div');
      root.append(container);
      const given = this._state !== undefined ? this._state : decodeState(this.getAttribute('state') ?? '');
      const controls = ['full', 'minimal', 'none'].includes(this.getAttribute('controls')) ? this.getAttribute('controls') : 'full';
      const inst = await mount(decl, container, {
        root, embedded: true, controls, state: given,
        autoplay: this.hasAttribute('autoplay'),
        onChange: (s) => this.dispatchEvent(new CustomEvent('change', { detail: s })),
        onPlanned: (r) => this.dispatchEvent(new CustomEvent('planned', { detail: r })),
      });
      if (gen !== this._gen) { inst.destroy(); return; }
      this._inst = inst;
      await inst.ready;
      if (gen === this._gen) this._state = undefined;
    };
    run().then(() => done(), (e) => {
      const p = document.createElement('p');
      p.textContent = `kinolab: ${e.message}`;
      p.style.color = '#b91c1c';
      this.shadowRoot.append(p);
      console.error(e);
      done();
    });
  }
}

if (!customElements.get('kinolab-demo')) customElements.define('kinolab-demo', KinolabDemo);
