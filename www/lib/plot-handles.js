// Handles dragged on a SignalPlot: points (e.g. a boundary value at t = 0 or t = tf) and
// horizontal lines (e.g. a bound ±aMax), moved vertically with the pointer. While a handle is
// dragged the plot's y range is frozen, so the handle stays under the pointer even though the
// data (and hence the auto range) change on every move.

const R = 6; // handle radius (CSS px)

export class PlotHandles {
  /**
   * @param {import('./plot.js').SignalPlot} plot
   * @param {{ id: string, kind?: 'point' | 'hline', x?: () => number, y: () => number,
   *           color?: string, label?: string, onDrag: (y: number) => void, onEnd?: () => void,
   *           enabled?: () => boolean }[]} handles
   */
  constructor(plot, handles) {
    this.plot = plot;
    this.handles = handles;
    this.active = null;
    const over = plot.u.over;
    over.style.touchAction = 'none';
    plot.addDraw((u, ctx) => this._draw(u, ctx));
    over.addEventListener('pointerdown', (e) => this._down(e), true);
    over.addEventListener('pointermove', (e) => this._move(e), true);
    const end = (e) => this._up(e);
    over.addEventListener('pointerup', end, true);
    over.addEventListener('pointercancel', end, true);
  }

  _enabled(h) {
    return h.enabled ? h.enabled() : true;
  }

  /** CSS-pixel position of a handle inside the plotting area (the uPlot "over" element). */
  position(id) {
    const h = this.handles.find((k) => k.id === id);
    const u = this.plot.u;
    const x = h.kind === 'hline' ? u.bbox.width / devicePixelRatio * 0.5 : u.valToPos(h.x(), 'x');
    return [x, u.valToPos(h.y(), 'y')];
  }

  /** Client (page) coordinates of a handle, for tests. */
  client(id) {
    const r = this.plot.u.over.getBoundingClientRect();
    const [x, y] = this.position(id);
    return [r.left + x, r.top + y];
  }

  _hit(px, py) {
    let best = null, bd = Infinity;
    for (const h of this.handles) {
      if (!this._enabled(h) || !Number.isFinite(h.y())) continue;
      const [x, y] = this.position(h.id);
      const d = h.kind === 'hline' ? Math.abs(py - y) + 2 : Math.hypot(px - x, py - y);
      if (d <= R + 4 && d < bd) { best = h; bd = d; }
    }
    return best;
  }

  _local(e) {
    const r = this.plot.u.over.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  _down(e) {
    const [px, py] = this._local(e);
    const h = this._hit(px, py);
    if (!h) return;
    e.preventDefault();
    e.stopPropagation();
    this.active = h;
    this.plot.freezeY(true);
    this.plot.u.over.setPointerCapture?.(e.pointerId);
  }

  _move(e) {
    const [px, py] = this._local(e);
    if (!this.active) {
      this.plot.u.over.style.cursor = this._hit(px, py) ? 'ns-resize' : '';
      return;
    }
    e.preventDefault();
    e.stopPropagation();
    const v = this.plot.u.posToVal(py, 'y');
    if (Number.isFinite(v)) this.active.onDrag(v);
  }

  _up(e) {
    if (!this.active) return;
    e.stopPropagation();
    const h = this.active;
    this.active = null;
    this.plot.u.over.releasePointerCapture?.(e.pointerId);
    this.plot.freezeY(false);
    h.onEnd?.();
  }

  _draw(u, ctx) {
    const dpr = devicePixelRatio;
    const { left, top, width } = u.bbox;
    for (const h of this.handles) {
      if (!this._enabled(h) || !Number.isFinite(h.y())) continue;
      const y = u.valToPos(h.y(), 'y', true);
      ctx.fillStyle = h.color ?? '#111827';
      ctx.strokeStyle = '#fff';
      ctx.lineWidth = 1.5 * dpr;
      if (h.kind === 'hline') {
        // a grip in the middle of the bound line
        const x = left + width / 2;
        ctx.beginPath(); ctx.rect(x - 14 * dpr, y - 4 * dpr, 28 * dpr, 8 * dpr);
        ctx.fill(); ctx.stroke();
        if (h.label) { ctx.font = `${10 * dpr}px system-ui, sans-serif`; ctx.fillText(h.label, x + 17 * dpr, y - 5 * dpr); }
      } else {
        const x = u.valToPos(h.x(), 'x', true);
        ctx.beginPath(); ctx.arc(x, y, R * dpr, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
        if (h.label) {
          ctx.font = `${10 * dpr}px system-ui, sans-serif`;
          ctx.textBaseline = 'bottom';
          const tx = x + (x > left + width / 2 ? -10 * dpr - ctx.measureText(h.label).width : 9 * dpr);
          ctx.fillText(h.label, tx, y - 5 * dpr);
        }
      }
    }
  }
}
