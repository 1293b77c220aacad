// Canvas plumbing shared by the 2-D world view, the 3-D view and the demos' own canvases: a
// backing store kept at the device pixel ratio of the element's CSS size, a context drawing in
// CSS pixels, and pointer coordinates relative to the canvas.

/**
 * Keep `canvas`'s backing store at devicePixelRatio × its CSS size, now and on every resize;
 * `onResize(width, height)` gets the CSS size (then redraw).
 */
export function trackSize(canvas, onResize) {
  const fit = () => {
    const r = canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.round(r.width * dpr);
    canvas.height = Math.round(r.height * dpr);
    onResize(r.width, r.height);
  };
  new ResizeObserver(fit).observe(canvas);
  fit();
}

/** Reset `ctx` to CSS-pixel coordinates and clear `width` × `height`. */
export function beginFrame(ctx, width, height) {
  const dpr = window.devicePixelRatio || 1;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, width, height);
}

/** The pointer event's position in CSS pixels relative to the canvas. */
export function localPoint(canvas, e) {
  const r = canvas.getBoundingClientRect();
  return [e.clientX - r.left, e.clientY - r.top];
}

/** Client (page) coordinates of a canvas-relative point. */
export function clientPoint(canvas, [sx, sy]) {
  const r = canvas.getBoundingClientRect();
  return [r.left + sx, r.top + sy];
}
