// A small perspective view of a 3-D world (metres, z up) on a 2-D canvas: an orbit camera
// around a target point (drag to rotate, Shift-drag or two-finger drag to pan, wheel or pinch to
// zoom, arrow keys rotate when the canvas has focus, double-click resets), HiDPI, resized with
// its container. Drawing helpers project world polylines, points and a ground grid. No WebGL:
// a few thousand segments per frame is all a planner demo needs.
import { trackSize, beginFrame, localPoint } from './canvas.js';

const UP = [0, 0, 1];

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a) => { const n = Math.hypot(a[0], a[1], a[2]) || 1; return [a[0] / n, a[1] / n, a[2] / n]; };

export class View3D {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {{ onDraw: (ctx: CanvasRenderingContext2D, view: View3D) => void, yaw?: number,
   *   pitch?: number, distance?: number, target?: number[], fov?: number, zScale?: number }} opts
   *   yaw: azimuth of the camera around +z (rad, 0 = looking from +x); pitch: elevation (rad);
   *   fov: vertical field of view (rad); zScale: vertical exaggeration applied to every z.
   */
  constructor(canvas, { onDraw, yaw = -2.2, pitch = 0.45, distance = 100, target = [0, 0, 0], fov = 0.8, zScale = 1 }) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.onDraw = onDraw;
    this.yaw = yaw;
    this.pitch = pitch;
    this.distance = distance;
    this.target = target.slice();
    this.fov = fov;
    this.zScale = zScale;
    this._home = { yaw, pitch };
    this.width = 0;
    this.height = 0;
    this._pending = false;
    this._pointers = new Map();
    this._mode = null;
    canvas.style.touchAction = 'none';
    if (!canvas.hasAttribute('tabindex')) canvas.tabIndex = 0;
    trackSize(canvas, (w, h) => { this.width = w; this.height = h; this.draw(); });
    canvas.addEventListener('pointerdown', (e) => this._down(e));
    canvas.addEventListener('pointermove', (e) => this._move(e));
    canvas.addEventListener('pointerup', (e) => this._up(e));
    canvas.addEventListener('pointercancel', (e) => this._up(e));
    canvas.addEventListener('wheel', (e) => {
      e.preventDefault();
      this.zoom(Math.exp(e.deltaY * 0.0015));
    }, { passive: false });
    canvas.addEventListener('dblclick', () => this.orbitTo(this._home.yaw, this._home.pitch));
    canvas.addEventListener('keydown', (e) => {
      const step = e.shiftKey ? 0.3 : 0.08;
      const keys = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] };
      if (keys[e.key]) {
        e.preventDefault();
        this.orbit(...keys[e.key]);
      } else if (e.key === '+' || e.key === '=') this.zoom(0.9);
      else if (e.key === '-') this.zoom(1.1);
    });
  }

  /** Rotate the camera by (dyaw, dpitch) radians; the pitch stays in (−85°, 85°). */
  orbit(dyaw, dpitch) {
    this.orbitTo(this.yaw + dyaw, this.pitch + dpitch);
  }

  orbitTo(yaw, pitch) {
    this.yaw = yaw;
    this.pitch = Math.max(-1.48, Math.min(1.48, pitch));
    this.requestDraw();
  }

  /** Multiply the camera distance by `factor` (< 1 zooms in). */
  zoom(factor) {
    this.distance = Math.max(1e-3, Math.min(1e9, this.distance * factor));
    this.requestDraw();
  }

  /** Aim at the centre of the box [x0, y0, z0, x1, y1, z1] (z before zScale) and back off so it fits. */
  fit([x0, y0, z0, x1, y1, z1], margin = 1.15) {
    const s = this.zScale;
    this.target = [(x0 + x1) / 2, (y0 + y1) / 2, ((z0 + z1) / 2) * s];
    const r = 0.5 * Math.hypot(x1 - x0, y1 - y0, (z1 - z0) * s) || 1;
    const half = Math.min(this.fov, this.fov * (this.width / Math.max(this.height, 1))) / 2;
    this.distance = (r * margin) / Math.sin(half);
    this.requestDraw();
  }

  /** Camera position and orthonormal basis (right, up, forward). */
  camera() {
    const cp = Math.cos(this.pitch);
    const eye = [
      this.target[0] + this.distance * cp * Math.cos(this.yaw),
      this.target[1] + this.distance * cp * Math.sin(this.yaw),
      this.target[2] + this.distance * Math.sin(this.pitch),
    ];
    const f = norm(sub(this.target, eye));
    const r = norm(cross(f, UP));
    const u = cross(r, f);
    return { eye, f, r, u };
  }

  /** World (x, y, z) → [sx, sy, depth] in CSS px, or null when behind the camera. */
  project(x, y, z, cam = this._cam ?? this.camera()) {
    const d = sub([x, y, z * this.zScale], cam.eye);
    const zc = dot(d, cam.f);
    if (zc <= this.distance * 1e-3) return null;
    const focal = this.height / 2 / Math.tan(this.fov / 2);
    return [this.width / 2 + (focal * dot(d, cam.r)) / zc, this.height / 2 - (focal * dot(d, cam.u)) / zc, zc];
  }

  /** Pixels per metre at the target (for sizing glyphs in world units). */
  pixelsPerMetre() {
    return this.height / 2 / Math.tan(this.fov / 2) / this.distance;
  }

  requestDraw() {
    if (this._pending) return;
    this._pending = true;
    requestAnimationFrame(() => {
      this._pending = false;
      this.draw();
    });
  }

  draw() {
    const { ctx } = this;
    beginFrame(ctx, this.width, this.height);
    this._cam = this.camera();
    try {
      this.onDraw?.(ctx, this);
    } finally {
      this._cam = null;
    }
  }

  /** Stroke the polyline through (xs[i], ys[i], zs[i]); `zs` may be a number (a level line). */
  polyline(xs, ys, zs, { color = '#111827', width = 2, dash = null, alpha = 1 } = {}) {
    const { ctx } = this;
    ctx.save();
    ctx.strokeStyle = color;
    ctx.lineWidth = width;
    ctx.globalAlpha = alpha;
    if (dash) ctx.setLineDash(dash);
    ctx.beginPath();
    let pen = false;
    for (let i = 0; i < xs.length; i++) {
      const p = this.project(xs[i], ys[i], typeof zs === 'number' ? zs : zs[i]);
      if (!p) { pen = false; continue; }
      if (pen) ctx.lineTo(p[0], p[1]); else ctx.moveTo(p[0], p[1]);
      pen = true;
    }
    ctx.stroke();
    ctx.restore();
  }

  /** A segment between two world points. */
  line(a, b, opts) {
    this.polyline([a[0], b[0]], [a[1], b[1]], [a[2], b[2]], opts);
  }

  /** A filled dot (radius in px) at a world point. */
  dot(x, y, z, { color = '#111827', r = 4 } = {}) {
    const p = this.project(x, y, z);
    if (!p) return;
    this.ctx.save();
    this.ctx.fillStyle = color;
    this.ctx.beginPath(); this.ctx.arc(p[0], p[1], r, 0, 2 * Math.PI); this.ctx.fill();
    this.ctx.restore();
  }

  /** Text at a world point, offset by (dx, dy) px. */
  label(x, y, z, text, { color = '#374151', dx = 6, dy = -6, font = '12px system-ui, sans-serif' } = {}) {
    const p = this.project(x, y, z);
    if (!p) return;
    this.ctx.save();
    this.ctx.fillStyle = color;
    this.ctx.font = font;
    this.ctx.fillText(text, p[0] + dx, p[1] + dy);
    this.ctx.restore();
  }

  /** A filled polygon through world points [[x, y, z], …]. */
  polygon(points, { fill = '#2563eb55', stroke = null, width = 1 } = {}) {
    const ps = points.map((q) => this.project(q[0], q[1], q[2]));
    if (ps.some((p) => !p)) return;
    const { ctx } = this;
    ctx.save();
    ctx.beginPath();
    ps.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1])));
    ctx.closePath();
    if (fill) { ctx.fillStyle = fill; ctx.fill(); }
    if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = width; ctx.stroke(); }
    ctx.restore();
  }

  /** A square grid at height z over [x0, x1] × [y0, y1] with spacing `step` (m). */
  grid(x0, y0, x1, y1, z, step, { color = '#e5e7eb', axis = '#c9d1dc' } = {}) {
    const n = Math.ceil((x1 - x0) / step) + Math.ceil((y1 - y0) / step);
    if (!(n > 0 && n < 400)) return;
    const gx0 = Math.floor(x0 / step) * step, gy0 = Math.floor(y0 / step) * step;
    for (let x = gx0; x <= x1 + 1e-9; x += step) {
      this.polyline([x, x], [gy0, y1], z, { color: Math.abs(x) < step / 2 ? axis : color, width: 1 });
    }
    for (let y = gy0; y <= y1 + 1e-9; y += step) {
      this.polyline([gx0, x1], [y, y], z, { color: Math.abs(y) < step / 2 ? axis : color, width: 1 });
    }
  }

  _local(e) {
    return localPoint(this.canvas, e);
  }

  _down(e) {
    this.canvas.focus({ preventScroll: true });
    this._pointers.set(e.pointerId, this._local(e));
    this.canvas.setPointerCapture(e.pointerId);
    this._mode = this._pointers.size === 2 ? 'pinch' : e.shiftKey || e.button === 2 ? 'pan' : 'orbit';
  }

  _move(e) {
    if (!this._pointers.has(e.pointerId)) return;
    const prev = this._pointers.get(e.pointerId);
    const cur = this._local(e);
    this._pointers.set(e.pointerId, cur);
    const dx = cur[0] - prev[0], dy = cur[1] - prev[1];
    if (this._mode === 'pinch' && this._pointers.size === 2) {
      const other = [...this._pointers.entries()].find(([id]) => id !== e.pointerId)[1];
      const before = Math.hypot(prev[0] - other[0], prev[1] - other[1]);
      const after = Math.hypot(cur[0] - other[0], cur[1] - other[1]);
      if (after > 0) this.zoom(before / after);
      this._pan(dx / 2, dy / 2);
    } else if (this._mode === 'pan') {
      this._pan(dx, dy);
    } else if (this._mode === 'orbit') {
      this.orbit(-dx * 0.008, dy * 0.008);
    }
  }

  _pan(dx, dy) {
    const { r, u } = this.camera();
    const k = 1 / this.pixelsPerMetre();
    for (let i = 0; i < 3; i++) this.target[i] += (-dx * r[i] + dy * u[i]) * k;
    this.requestDraw();
  }

  _up(e) {
    this._pointers.delete(e.pointerId);
    if (this._pointers.size === 0) this._mode = null;
    else if (this._pointers.size === 1) this._mode = 'orbit';
  }
}
