// The animation loop: play / pause, a scrub bar, a speed selector and a clock, driving any
// trajectory in time. `sampleAt` interpolates a trajectory's samples at a time.

export class Animator {
  /**
   * @param {HTMLElement} parent where the controls go
   * @param {{ onFrame: (t: number) => void, loop?: boolean }} opts
   */
  constructor(parent, { onFrame, loop = true }) {
    this.onFrame = onFrame;
    this.loop = loop;
    this.duration = 0;
    this.t = 0;
    this.speed = 1;
    this.playing = false;
    this._last = null;
    const bar = document.createElement('div');
    bar.className = 'anim';
    this.playBtn = document.createElement('button');
    this.playBtn.type = 'button';
    this.playBtn.className = 'play';
    this.playBtn.addEventListener('click', () => (this.playing ? this.pause() : this.play()));
    this.scrub = document.createElement('input');
    this.scrub.type = 'range';
    this.scrub.min = 0; this.scrub.max = 1000; this.scrub.step = 1; this.scrub.value = 0;
    this.scrub.setAttribute('aria-label', 'time');
    this.scrub.addEventListener('input', () => {
      const t = (Number(this.scrub.value) / 1000) * this.duration; // read before pause() re-renders
      this.pause();
      this.seek(t);
    });
    this.speedSel = document.createElement('select');
    this.speedSel.setAttribute('aria-label', 'playback speed');
    for (const s of [0.25, 0.5, 1, 2, 4]) {
      const o = document.createElement('option');
      o.value = String(s); o.textContent = `${s}×`;
      if (s === 1) o.selected = true;
      this.speedSel.append(o);
    }
    this.speedSel.addEventListener('change', () => (this.speed = Number(this.speedSel.value)));
    this.clock = document.createElement('span');
    this.clock.className = 'clock';
    bar.append(this.playBtn, this.scrub, this.speedSel, this.clock);
    parent.append(bar);
    this._render();
    this._tick = this._tick.bind(this);
  }

  /** A new trajectory duration; keeps the relative position. */
  setDuration(duration) {
    const frac = this.duration > 0 ? this.t / this.duration : 0;
    this.duration = Number.isFinite(duration) && duration > 0 ? duration : 0;
    this.seek(frac * this.duration);
  }

  play() {
    if (this.duration <= 0) return;
    if (this.t >= this.duration) this.t = 0;
    this.playing = true;
    this._last = null;
    requestAnimationFrame(this._tick);
    this._render();
  }

  pause() {
    this.playing = false;
    this._render();
  }

  seek(t) {
    this.t = Math.min(Math.max(t, 0), this.duration);
    this._render();
    this.onFrame(this.t);
  }

  _tick(now) {
    if (!this.playing) return;
    if (this._last !== null) {
      let t = this.t + ((now - this._last) / 1000) * this.speed;
      if (t >= this.duration) {
        if (this.loop) t = 0;
        else { t = this.duration; this.playing = false; }
      }
      this.seek(t);
    }
    this._last = now;
    if (this.playing) requestAnimationFrame(this._tick);
    else this._render();
  }

  _render() {
    this.playBtn.textContent = this.playing ? '❚❚ pause' : '▶ play';
    this.scrub.value = String(this.duration > 0 ? Math.round((this.t / this.duration) * 1000) : 0);
    this.clock.textContent = `t = ${this.t.toFixed(2)} / ${this.duration.toFixed(2)} s`;
  }
}

/** Index i with xs[i] ≤ x < xs[i+1] in an increasing array (clamped). */
export function bracket(xs, x) {
  let lo = 0, hi = xs.length - 1;
  if (x <= xs[0]) return 0;
  if (x >= xs[hi]) return Math.max(0, hi - 1);
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (xs[mid] <= x) lo = mid; else hi = mid;
  }
  return lo;
}

/** Linear interpolation of each array of `fields` in `traj` at abscissa value x of `traj[key]`. */
export function sampleAt(traj, key, x, fields) {
  const xs = traj[key];
  const i = bracket(xs, x);
  const j = Math.min(i + 1, xs.length - 1);
  const w = xs[j] > xs[i] ? (x - xs[i]) / (xs[j] - xs[i]) : 0;
  const out = {};
  for (const f of fields) out[f] = traj[f][i] + w * (traj[f][j] - traj[f][i]);
  return out;
}
