// Drawing helpers in world coordinates: polylines, arrows, points, and a car body.

/** Stroke the polyline (xs[i], ys[i]). */
export function polyline(ctx, view, xs, ys, { color = '#111827', width = 2, dash = null } = {}) {
  if (!xs || xs.length === 0) return;
  ctx.save();
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  if (dash) ctx.setLineDash(dash);
  ctx.beginPath();
  for (let i = 0; i < xs.length; i++) {
    const [sx, sy] = view.toScreen(xs[i], ys[i]);
    if (i === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
  }
  ctx.stroke();
  ctx.restore();
}

/** Small filled dots at (xs[i], ys[i]). */
export function dots(ctx, view, xs, ys, { color = '#6b7280', r = 3 } = {}) {
  ctx.save();
  ctx.fillStyle = color;
  for (let i = 0; i < xs.length; i++) {
    const [sx, sy] = view.toScreen(xs[i], ys[i]);
    ctx.beginPath(); ctx.arc(sx, sy, r, 0, 2 * Math.PI); ctx.fill();
  }
  ctx.restore();
}

/** An arrow from (x, y) along (dx, dy), lengths in pixels. */
export function arrow(ctx, view, x, y, dx, dy, { color = '#6b7280', len = 36, width = 1.5 } = {}) {
  const n = Math.hypot(dx, dy) || 1;
  const [sx, sy] = view.toScreen(x, y);
  const ex = sx + (dx / n) * len, ey = sy - (dy / n) * len;
  const a = Math.atan2(ey - sy, ex - sx);
  ctx.save();
  ctx.strokeStyle = color;
  ctx.fillStyle = color;
  ctx.lineWidth = width;
  ctx.beginPath(); ctx.moveTo(sx, sy); ctx.lineTo(ex, ey); ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(ex, ey);
  ctx.lineTo(ex - 8 * Math.cos(a - 0.4), ey - 8 * Math.sin(a - 0.4));
  ctx.lineTo(ex - 8 * Math.cos(a + 0.4), ey - 8 * Math.sin(a + 0.4));
  ctx.closePath(); ctx.fill();
  ctx.restore();
}

/**
 * A car body seen from above. The pose is the rear-axle midpoint and heading; the body spans
 * from −rearOverhang to wheelbase + frontOverhang along the heading. `steer` turns the front wheels.
 */
export function car(ctx, view, { x, y, theta }, {
  wheelbase = 2.3, rearOverhang = 0.7, frontOverhang = 0.8, width = 1.7, steer = 0, color = '#f59e0b',
} = {}) {
  const c = Math.cos(theta), s = Math.sin(theta);
  const pt = (a, b) => view.toScreen(x + a * c - b * s, y + a * s + b * c);
  const poly = (pts) => {
    ctx.beginPath();
    pts.forEach(([a, b], i) => { const [px, py] = pt(a, b); if (i) ctx.lineTo(px, py); else ctx.moveTo(px, py); });
    ctx.closePath();
  };
  const w2 = width / 2;
  ctx.save();
  ctx.fillStyle = color + '55';
  ctx.strokeStyle = color;
  ctx.lineWidth = 2;
  poly([[-rearOverhang, -w2], [wheelbase + frontOverhang, -w2], [wheelbase + frontOverhang, w2], [-rearOverhang, w2]]);
  ctx.fill(); ctx.stroke();
  // wheels
  ctx.fillStyle = '#1f2937';
  const wheel = (ax, ay, ang) => {
    const l = 0.35, t = 0.12, ca = Math.cos(ang), sa = Math.sin(ang);
    poly([[-l, -t], [l, -t], [l, t], [-l, t]].map(([a, b]) => [ax + a * ca - b * sa, ay + a * sa + b * ca]));
    ctx.fill();
  };
  wheel(0, -w2 + 0.2, 0); wheel(0, w2 - 0.2, 0);
  wheel(wheelbase, -w2 + 0.2, steer); wheel(wheelbase, w2 - 0.2, steer);
  // rear-axle reference point
  const [rx, ry] = pt(0, 0);
  ctx.fillStyle = color;
  ctx.beginPath(); ctx.arc(rx, ry, 3, 0, 2 * Math.PI); ctx.fill();
  ctx.restore();
}

/**
 * A tricycle AGV seen from above (thesis ch. 3): two fixed rear wheels on the rear axle and one
 * steered, driven front wheel at distance `wheelbase` ahead, turned by `steer` (rad). The pose is
 * the rear-axle midpoint and heading. The front wheel is drawn in `wheelColor`.
 */
export function tricycle(ctx, view, { x, y, theta }, {
  wheelbase = 1.1, rearOverhang = 0.35, frontOverhang = 0.35, width = 0.9, steer = 0,
  color = '#0d9488', wheelColor = '#dc2626',
} = {}) {
  const c = Math.cos(theta), s = Math.sin(theta);
  const pt = (a, b) => view.toScreen(x + a * c - b * s, y + a * s + b * c);
  const poly = (pts) => {
    ctx.beginPath();
    pts.forEach(([a, b], i) => { const [px, py] = pt(a, b); if (i) ctx.lineTo(px, py); else ctx.moveTo(px, py); });
    ctx.closePath();
  };
  const w2 = width / 2;
  const wheel = (ax, ay, ang, l, t) => {
    const ca = Math.cos(ang), sa = Math.sin(ang);
    poly([[-l, -t], [l, -t], [l, t], [-l, t]].map(([a, b]) => [ax + a * ca - b * sa, ay + a * sa + b * ca]));
    ctx.fill();
  };
  ctx.save();
  ctx.fillStyle = color + '40';
  ctx.strokeStyle = color;
  ctx.lineWidth = 2;
  poly([[-rearOverhang, -w2], [wheelbase + frontOverhang, -w2 * 0.6], [wheelbase + frontOverhang, w2 * 0.6], [-rearOverhang, w2]]);
  ctx.fill(); ctx.stroke();
  // rear axle and the link to the front wheel
  ctx.beginPath();
  let [ax, ay] = pt(0, -w2); ctx.moveTo(ax, ay); [ax, ay] = pt(0, w2); ctx.lineTo(ax, ay);
  [ax, ay] = pt(0, 0); ctx.moveTo(ax, ay); [ax, ay] = pt(wheelbase, 0); ctx.lineTo(ax, ay);
  ctx.stroke();
  ctx.fillStyle = '#1f2937';
  const r = Math.min(0.3, wheelbase * 0.25), t = Math.min(0.09, width * 0.1);
  wheel(0, -w2, 0, r, t); wheel(0, w2, 0, r, t);
  ctx.fillStyle = wheelColor;
  wheel(wheelbase, 0, steer, r, t * 1.3);
  const [rx, ry] = pt(0, 0);
  ctx.fillStyle = color;
  ctx.beginPath(); ctx.arc(rx, ry, 3, 0, 2 * Math.PI); ctx.fill();
  ctx.restore();
}
