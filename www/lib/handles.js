// A draggable pose: a position handle (disc) and a heading handle (small disc at the tip of an
// arrow). Pointer events, so mouse, pen and touch all work. Click a handle to select it; then
// the arrow keys nudge it (Shift: ×10, Alt: ×0.1) and [ / ] rotate the heading.
import { clientPoint, localPoint } from './canvas.js';

const R_POS = 9; // px
const R_HEAD = 7;
const ARM = 46; // px from the position to the heading handle

export class PoseHandle {
  /**
   * @param {import('./view.js').WorldView} view
   * @param {{ x: number, y: number, theta: number, pose?: { x: number, y: number, theta: number }, label?: string, color?: string, onChange: (pose) => void }} opts
   *   pose: an object to move in place (e.g. the demo's state), instead of a copy of x, y, theta.
   */
  constructor(view, { x, y, theta, pose, label = '', color = '#2563eb', onChange }) {
    this.view = view;
    this.pose = pose ?? { x, y, theta };
    this.label = label;
    this.color = color;
    this.onChange = onChange;
    this.part = null; // 'pos' | 'head' while dragging
    this.selected = false;
    this._offset = [0, 0];
    view.add(this);
    // (handles of views taken off the page, e.g. a re-mounted embedded demo, are dropped)
    PoseHandle.all = PoseHandle.all.filter((h) => h.view.canvas.isConnected);
    PoseHandle.all.push(this);
  }

  set(pose, { silent = false } = {}) {
    Object.assign(this.pose, pose);
    this.view.requestDraw();
    if (!silent) this.onChange?.({ ...this.pose });
  }

  /** Screen positions of the two handles. */
  screen() {
    const { x, y, theta } = this.pose;
    const [sx, sy] = this.view.toScreen(x, y);
    return { pos: [sx, sy], head: [sx + ARM * Math.cos(theta), sy - ARM * Math.sin(theta)] };
  }

  _which(sx, sy) {
    const { pos, head } = this.screen();
    if (Math.hypot(sx - head[0], sy - head[1]) <= R_HEAD + 4) return 'head';
    if (Math.hypot(sx - pos[0], sy - pos[1]) <= R_POS + 4) return 'pos';
    return null;
  }

  hit(sx, sy) {
    return this._which(sx, sy) !== null;
  }

  grab(wx, wy, e) {
    const [sx, sy] = this.view.toScreen(wx, wy);
    this.part = this._which(sx, sy);
    this._offset = [this.pose.x - wx, this.pose.y - wy];
    for (const h of PoseHandle.all) h.selected = h === this;
    PoseHandle.selected = this;
  }

  drag(wx, wy) {
    if (this.part === 'pos') {
      this.set({ x: wx + this._offset[0], y: wy + this._offset[1] });
    } else if (this.part === 'head') {
      const th = Math.atan2(wy - this.pose.y, wx - this.pose.x);
      // Keep the heading continuous with the previous value (no jump of 2π).
      const d = Math.atan2(Math.sin(th - this.pose.theta), Math.cos(th - this.pose.theta));
      this.set({ theta: this.pose.theta + d });
    }
  }

  end() {
    this.part = null;
  }

  draw(ctx) {
    const { pos, head } = this.screen();
    ctx.save();
    ctx.strokeStyle = this.color;
    ctx.fillStyle = this.color;
    ctx.lineWidth = 2;
    ctx.beginPath(); ctx.moveTo(pos[0], pos[1]); ctx.lineTo(head[0], head[1]); ctx.stroke();
    ctx.globalAlpha = 0.9;
    ctx.beginPath(); ctx.arc(head[0], head[1], R_HEAD, 0, 2 * Math.PI); ctx.fill();
    ctx.globalAlpha = 1;
    ctx.fillStyle = '#fff';
    ctx.beginPath(); ctx.arc(pos[0], pos[1], R_POS, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
    if (this.selected) {
      ctx.setLineDash([3, 3]);
      ctx.beginPath(); ctx.arc(pos[0], pos[1], R_POS + 5, 0, 2 * Math.PI); ctx.stroke();
      ctx.setLineDash([]);
    }
    if (this.label) {
      ctx.fillStyle = this.color;
      ctx.font = '600 12px system-ui, sans-serif';
      ctx.fillText(this.label, pos[0] + 12, pos[1] + 18);
    }
    ctx.restore();
  }
}

PoseHandle.all = [];
PoseHandle.selected = null;

window.addEventListener('keydown', (e) => {
  const h = PoseHandle.selected;
  const target = e.composedPath?.()[0] ?? e.target; // inside a shadow root (embedded demos) too
  if (!h || !h.view.canvas.isConnected || target.closest?.('input, select, textarea')) return;
  const step = (e.shiftKey ? 10 : e.altKey ? 0.1 : 1) * (20 / h.view.scale);
  const rot = (e.shiftKey ? 15 : e.altKey ? 0.5 : 3) * (Math.PI / 180);
  const moves = {
    ArrowLeft: { x: h.pose.x - step }, ArrowRight: { x: h.pose.x + step },
    ArrowUp: { y: h.pose.y + step }, ArrowDown: { y: h.pose.y - step },
    '[': { theta: h.pose.theta + rot }, ']': { theta: h.pose.theta - rot },
  };
  if (moves[e.key]) {
    e.preventDefault();
    h.set(moves[e.key]);
  } else if (e.key === 'Escape') {
    h.selected = false;
    PoseHandle.selected = null;
    h.view.requestDraw();
  }
});

/**
 * Test hooks shared by the demos (exposed on `window.kinolab`): page coordinates of a pose
 * handle and the world point under a page coordinate, for driving the page with a real mouse.
 * @param {import('./view.js').WorldView} view
 * @param {Record<string, PoseHandle>} handles
 */
export function handleHooks(view, handles) {
  return {
    /** Client (page) coordinates of a pose handle: which = a key of `handles`, part = 'pos' | 'head'. */
    handleClient(which, part = 'pos') {
      return clientPoint(view.canvas, handles[which].screen()[part]);
    },
    /** Client (page) coordinates of a world point. */
    toClient(x, y) {
      return clientPoint(view.canvas, view.toScreen(x, y));
    },
    /** The world point under client (page) coordinates. */
    toWorld(clientX, clientY) {
      return view.toWorld(...localPoint(view.canvas, { clientX, clientY }));
    },
  };
}
