// Signal plots along arc length or time, on uPlot (served locally from node_modules).
// A plot shows one or more series against a shared x, optional horizontal bound lines (±κM),
// optional target markers (the endpoint values a spline must meet), and a cursor line that the
// animation moves.
import uPlot from '../vendor/uplot/dist/uPlot.esm.js';

const COLORS = ['#2563eb', '#dc2626', '#059669', '#d97706', '#7c3aed'];

export class SignalPlot {
  /**
   * @param {HTMLElement} parent
   * @param {{ title: string, xLabel: string, series: { label: string, color?: string }[], height?: number }} opts
   */
  constructor(parent, { title, xLabel, series, height = 170 }) {
    this.el = document.createElement('div');
    this.el.className = 'plot';
    this.title = title;
    parent.append(this.el);
    this.bounds = [];
    this.targets = [];
    this.cursorX = null;
    this.marks = [];
    this.extraDraw = [];
    this.frozenY = null;
    this.data = [[0, 1], ...series.map(() => [0, 0])];
    const self = this;
    this.u = new uPlot(
      {
        title,
        width: Math.max(200, (this.el.clientWidth || 330) - 10),
        height,
        scales: {
          x: { time: false },
          // Keep bound lines and target markers in view, with a little headroom.
          y: {
            range: (u, lo, hi) => {
              if (self.frozenY) return self.frozenY;
              const extra = [...self.bounds, ...self.targets.map((p) => p.y)];
              let a = Math.min(lo, ...extra), b = Math.max(hi, ...extra);
              if (!(b - a > 1e-12)) { a -= 1; b += 1; }
              const pad = 0.08 * (b - a);
              return [a - pad, b + pad];
            },
          },
        },
        legend: { show: true, live: false },
        cursor: { drag: { x: false, y: false } },
        axes: [{ label: xLabel, size: 40 }, { size: 56 }],
        series: [{ label: xLabel }, ...series.map((s, i) => ({
          label: s.label, stroke: s.color ?? COLORS[i % COLORS.length], width: s.width ?? 1.6,
          ...(s.dash ? { dash: s.dash } : {}), ...(s.spanGaps ? { spanGaps: true } : {}) }))],
        hooks: { draw: [(u) => self._overlay(u)] },
      },
      this.data,
      this.el,
    );
    new ResizeObserver(() => {
      const w = this.el.clientWidth - 10;
      if (w > 0 && Math.abs(w - this.u.width) > 1) this.u.setSize({ width: w, height });
    }).observe(this.el);
  }

  /** Replace the data: x and one array per series (typed arrays welcome). */
  setData(x, ...ys) {
    this.data = [Array.from(x), ...ys.map((y) => Array.from(y))];
    this.u.setData(this.data);
  }

  /** Dashed horizontal lines at these y values (e.g. [−κM, κM]). */
  setBounds(values) {
    this.bounds = values;
    this.u.redraw(false);
  }

  /** Markers [{ x, y }] drawn as rings (e.g. the endpoint values to interpolate). */
  setTargets(points) {
    this.targets = points;
    this.u.redraw(false);
  }

  /** A vertical line at x (null hides it). */
  setCursor(x) {
    this.cursorX = x;
    this.u.redraw(false);
  }

  /** Labelled vertical lines [{ x, label, color? }] (e.g. switch times t1, t2, tf). */
  setMarks(marks) {
    this.marks = marks;
    this.u.redraw(false);
  }

  /** Keep the y range fixed (e.g. while a handle is dragged); `false` returns to auto range. */
  freezeY(on) {
    this.frozenY = on ? [this.u.scales.y.min, this.u.scales.y.max] : null;
    if (!on) this.u.setData(this.data);
  }

  /** Extra drawing after the built-in overlay: fn(u, ctx) in canvas pixels (e.g. handles). */
  addDraw(fn) {
    this.extraDraw.push(fn);
  }

  _overlay(u) {
    const { ctx } = u;
    const { left, top, width, height } = u.bbox;
    ctx.save();
    ctx.beginPath();
    ctx.rect(left, top, width, height);
    ctx.clip();
    ctx.lineWidth = devicePixelRatio;
    ctx.setLineDash([6 * devicePixelRatio, 4 * devicePixelRatio]);
    ctx.strokeStyle = '#9ca3af';
    for (const b of this.bounds) {
      const y = u.valToPos(b, 'y', true);
      ctx.beginPath(); ctx.moveTo(left, y); ctx.lineTo(left + width, y); ctx.stroke();
    }
    ctx.setLineDash([]);
    ctx.strokeStyle = '#111827';
    for (const p of this.targets) {
      const x = u.valToPos(p.x, 'x', true), y = u.valToPos(p.y, 'y', true);
      ctx.beginPath(); ctx.arc(x, y, 5 * devicePixelRatio, 0, 2 * Math.PI); ctx.stroke();
    }
    ctx.font = `${11 * devicePixelRatio}px system-ui, sans-serif`;
    ctx.textBaseline = 'top';
    for (const m of this.marks) {
      if (!Number.isFinite(m.x)) continue;
      const x = u.valToPos(m.x, 'x', true);
      ctx.strokeStyle = m.color ?? '#6b7280';
      ctx.fillStyle = m.color ?? '#6b7280';
      ctx.setLineDash([2 * devicePixelRatio, 3 * devicePixelRatio]);
      ctx.beginPath(); ctx.moveTo(x, top); ctx.lineTo(x, top + height); ctx.stroke();
      ctx.setLineDash([]);
      if (m.label) ctx.fillText(m.label, x + 3 * devicePixelRatio, top + 2 * devicePixelRatio);
    }
    if (this.cursorX !== null) {
      const x = u.valToPos(this.cursorX, 'x', true);
      ctx.strokeStyle = '#f59e0b';
      ctx.lineWidth = 2 * devicePixelRatio;
      ctx.beginPath(); ctx.moveTo(x, top); ctx.lineTo(x, top + height); ctx.stroke();
    }
    ctx.restore();
    for (const fn of this.extraDraw) { ctx.save(); fn(u, ctx); ctx.restore(); }
  }
}
