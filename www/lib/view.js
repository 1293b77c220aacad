// A canvas showing a world in metres (y up): pan by dragging empty space, zoom with the wheel
// or a pinch, crisp on HiDPI screens, resized with its container. Interactive items (pose
// handles, …) register with the view and get pointer events in world coordinates first.
import { trackSize, beginFrame, localPoint } from './canvas.js';

export class WorldView {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {{ center?: [number, number], scale?: number, onDraw: (ctx: CanvasRenderingContext2D, view: WorldView) => void }} opts
   *   scale in CSS pixels per metre.
   */
  constructor(canvas, { center = [0, 0], scale = 40, onDraw }) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.cx = center[0];
    this.cy = center[1];
    this.scale = scale;
    this.onDraw = onDraw;
    this.items = [];
    this.width = 0;
    this.height = 0;
    this._pending = false;
    this._pointers = new Map();
    this._active = null;
    canvas.style.touchAction = 'none';
    trackSize(canvas, (w, h) => { this.width = w; this.height = h; this.draw(); });
    canvas.addEventListener('pointerdown', (e) => this._down(e));
    canvas.addEventListener('pointermove', (e) => this._move(e));
    canvas.addEventListener('pointerup', (e) => this._up(e));
    canvas.addEventListener('pointercancel', (e) => this._up(e));
    canvas.addEventListener('wheel', (e) => {
      e.preventDefault();
      const [sx, sy] = this._local(e);
      this.zoomAt(sx, sy, Math.exp(-e.deltaY * 0.0015));
    }, { passive: false });
  }

  /** Screen (CSS px, relative to the canvas) → world. */
  toWorld(sx, sy) {
    return [this.cx + (sx - this.width / 2) / this.scale, this.cy - (sy - this.height / 2) / this.scale];
  }
  /** World → screen (CSS px). */
  toScreen(x, y) {
    return [this.width / 2 + (x - this.cx) * this.scale, this.height / 2 - (y - this.cy) * this.scale];
  }

  zoomAt(sx, sy, factor) {
    const [wx, wy] = this.toWorld(sx, sy);
    // From 0.5 mm to 2 km per pixel (the tile planner's aircraft map is 24 km wide).
    this.scale = Math.min(2000, Math.max(5e-4, this.scale * factor));
    const [nx, ny] = this.toWorld(sx, sy);
    this.cx += wx - nx;
    this.cy += wy - ny;
    this.requestDraw();
  }

  /** Show the box [x0, y0, x1, y1] with a margin (fraction of the view). */
  fit([x0, y0, x1, y1], margin = 0.1) {
    const w = Math.max(x1 - x0, 1e-6), h = Math.max(y1 - y0, 1e-6);
    this.cx = (x0 + x1) / 2;
    this.cy = (y0 + y1) / 2;
    this.scale = Math.min(this.width / w, this.height / h) * (1 - 2 * margin);
    this.requestDraw();
  }

  /** Register an interactive item: { hit(sx, sy) → boolean, drag(wx, wy, e), end?(), draw?(ctx, view) }. */
  add(item) {
    this.items.push(item);
    this.requestDraw();
    return item;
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
    beginFrame(this.ctx, this.width, this.height);
    this.drawTo(this.ctx);
  }

  /** Draw the grid, the scene and the items into any 2-D context (the canvas, or an SVG recorder). */
  drawTo(ctx) {
    this._grid(ctx);
    this.onDraw?.(ctx, this);
    for (const item of this.items) item.draw?.(ctx, this);
  }

  _grid(ctx = this.ctx) {
    const step = niceStep(80 / this.scale);
    const [x0, y1] = this.toWorld(0, 0);
    const [x1, y0] = this.toWorld(this.width, this.height);
    ctx.lineWidth = 1;
    ctx.font = '11px system-ui, sans-serif';
    ctx.fillStyle = '#8a94a6';
    for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) {
      const [sx] = this.toScreen(x, 0);
      ctx.strokeStyle = Math.abs(x) < step / 2 ? '#c9d1dc' : '#eef1f5';
      ctx.beginPath(); ctx.moveTo(sx + 0.5, 0); ctx.lineTo(sx + 0.5, this.height); ctx.stroke();
      ctx.fillText(fmt(x), sx + 3, this.height - 4);
    }
    for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) {
      const [, sy] = this.toScreen(0, y);
      ctx.strokeStyle = Math.abs(y) < step / 2 ? '#c9d1dc' : '#eef1f5';
      ctx.beginPath(); ctx.moveTo(0, sy + 0.5); ctx.lineTo(this.width, sy + 0.5); ctx.stroke();
      ctx.fillText(fmt(y), 3, sy - 3);
    }
  }

  _local(e) {
    return localPoint(this.canvas, e);
  }

  _down(e) {
    const [sx, sy] = this._local(e);
    this._pointers.set(e.pointerId, [sx, sy]);
    this.canvas.setPointerCapture(e.pointerId);
    if (this._pointers.size === 1) {
      const item = [...this.items].reverse().find((it) => it.hit?.(sx, sy, this));
      this._active = item ?? 'pan';
      if (item) item.grab?.(...this.toWorld(sx, sy), e);
    } else {
      this._active = 'pinch';
    }
  }

  _move(e) {
    if (!this._pointers.has(e.pointerId)) {
      const [sx, sy] = this._local(e);
      const over = this.items.some((it) => it.hit?.(sx, sy, this));
      this.canvas.style.cursor = over ? 'grab' : 'default';
      return;
    }
    const prev = this._pointers.get(e.pointerId);
    const cur = this._local(e);
    if (this._active === 'pinch' && this._pointers.size === 2) {
      const other = [...this._pointers.entries()].find(([id]) => id !== e.pointerId)[1];
      const before = dist(prev, other);
      const after = dist(cur, other);
      this._pointers.set(e.pointerId, cur);
      if (before > 0) this.zoomAt((cur[0] + other[0]) / 2, (cur[1] + other[1]) / 2, after / before);
      return;
    }
    this._pointers.set(e.pointerId, cur);
    if (this._active === 'pan') {
      this.cx -= (cur[0] - prev[0]) / this.scale;
      this.cy += (cur[1] - prev[1]) / this.scale;
      this.requestDraw();
    } else if (this._active && this._active.drag) {
      this._active.drag(...this.toWorld(cur[0], cur[1]), e);
      this.requestDraw();
    }
  }

  _up(e) {
    this._pointers.delete(e.pointerId);
    if (this._pointers.size === 0) {
      if (this._active && this._active.end) this._active.end();
      this._active = null;
    }
  }
}

function dist(a, b) {
  return Math.hypot(a[0] - b[0], a[1] - b[1]);
}

export function niceStep(raw) {
  const p = 10 ** Math.floor(Math.log10(raw));
  const m = raw / p;
  return (m < 2 ? 2 : m < 5 ? 5 : 10) * p;
}

function fmt(v) {
  return Math.abs(v) < 1e-9 ? '0' : +v.toPrecision(6) + '';
}
