// The canvas: sizing for high-DPI screens and window resizes, and the pointer / wheel / keyboard
// controls (orbit, pan, zoom, drag the IK target). Drawing itself is in draw.js.

import { orbit, pan, zoom, projector, unproject, basis, FOV } from './camera.js';

/**
 * The view on `canvas` (the arm) over `gridCanvas` (the grid). The wheel zooms only while the canvas
 * has focus, so a view in a longer page (an embed, an <armature-arm>) never takes its scrolling.
 */
export function createView(canvas, gridCanvas, app) {
  const ctx = canvas.getContext('2d');
  const gridCtx = gridCanvas.getContext('2d', { alpha: false });
  let cssW = 0, cssH = 0;
  let gridKey = '';

  function resize() {
    const r = canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    // a change of size, or the first real size after a degenerate one (the canvas laid out at 0)
    const degenerate = cssW <= 1 || cssH <= 1;
    const changed = degenerate ? cssW > 0 && r.width > 1 && r.height > 1 : Math.abs(cssW - r.width) > 1 || Math.abs(cssH - r.height) > 1;
    cssW = Math.max(1, r.width);
    cssH = Math.max(1, r.height);
    const w = Math.round(cssW * dpr), h = Math.round(cssH * dpr);
    for (const [c, cx] of [[canvas, ctx], [gridCanvas, gridCtx]]) {
      if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
      cx.setTransform(dpr, 0, 0, dpr, 0, 0);
    }
    gridKey = '';
    if (changed) app.onViewResize?.();
    app.requestRender();
  }

  /**
   * Redraws the grid layer if the camera, the size or the arm's scale changed. The same camera
   * object (the page replaces app.cam whenever the view moves) at the same sizes is the common
   * case, a joint moving: known without building the key.
   */
  let gridSeen = { cam: null, size: 0, w: 0, h: 0 };
  function gridFor(cam, size, draw) {
    if (gridKey !== '' && cam === gridSeen.cam && size === gridSeen.size && cssW === gridSeen.w && cssH === gridSeen.h) return;
    gridSeen = { cam, size, w: cssW, h: cssH };
    const key = JSON.stringify([cam, size, cssW, cssH]);
    if (key !== gridKey) { draw(gridCtx, cssW, cssH, cam, size); gridKey = key; }
  }
  new ResizeObserver(resize).observe(canvas);

  /** Distance at which a sphere of radius `r` fits the canvas (the vertical FOV and the aspect). */
  function fitDistance(r) {
    // the canvas as laid out now (a fit asked mid-layout, before the resize observer ran, must not
    // take a 1-pixel width for the aspect and put the camera hundreds of radii away)
    const b = canvas.getBoundingClientRect();
    const w = b.width > 1 ? b.width : cssW, h = b.height > 1 ? b.height : cssH;
    const aspect = w > 1 && h > 1 ? Math.min(1, w / h) : 1;
    return (r / Math.tan(FOV / 2) / aspect) * 1.15;
  }

  const pointers = new Map();
  let drag = null;

  function targetHit(x, y) {
    const p = app.targetPoint();
    if (!p) return false;
    const [sx, sy] = projector(app.cam, cssW, cssH).project(p);
    return Math.hypot(sx - x, sy - y) < 18;
  }

  const local = (e) => { const r = canvas.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top]; };

  canvas.addEventListener('pointerdown', (e) => {
    canvas.focus({ preventScroll: true }); // a click gives the view the wheel (see below)
    canvas.setPointerCapture(e.pointerId);
    const [x, y] = local(e);
    pointers.set(e.pointerId, [x, y]);
    if (pointers.size === 2) {
      const [a, b] = [...pointers.values()];
      drag = { kind: 'pinch', d: Math.hypot(a[0] - b[0], a[1] - b[1]) };
      return;
    }
    if (targetHit(x, y)) { drag = { kind: 'target', plane: app.targetPoint() }; app.startTargetDrag(); }
    else if (e.shiftKey || e.button === 1 || e.button === 2 || app.cam.mode !== '3d') drag = { kind: 'pan' };
    else drag = { kind: 'orbit' };
    drag.x = x; drag.y = y;
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!pointers.has(e.pointerId) || !drag) return;
    const [x, y] = local(e);
    pointers.set(e.pointerId, [x, y]);
    if (drag.kind === 'pinch') {
      if (pointers.size < 2) return;
      const [a, b] = [...pointers.values()];
      const d = Math.hypot(a[0] - b[0], a[1] - b[1]);
      if (d > 0 && drag.d > 0) app.setCam(zoom(app.cam, drag.d / d));
      drag.d = d;
      return;
    }
    const dx = x - drag.x, dy = y - drag.y;
    drag.x = x; drag.y = y;
    if (drag.kind === 'orbit') app.setCam(orbit(app.cam, dx, dy));
    else if (drag.kind === 'pan') app.setCam(pan(app.cam, dx, dy, cssH));
    else if (drag.kind === 'target') {
      const p = unproject(app.cam, cssW, cssH, x, y, drag.plane);
      if (p) app.dragTarget(p);
    }
  });
  const end = (e) => {
    pointers.delete(e.pointerId);
    if (drag && drag.kind === 'target') app.endTargetDrag();
    if (pointers.size === 0) drag = null;
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());
  // The wheel zooms only a view that has focus (a click or Tab gives it), so that scrolling a
  // course page that embeds this one is never taken over by the canvas under the pointer.
  let hintTimer = 0;
  canvas.addEventListener('wheel', (e) => {
    if (canvas.getRootNode().activeElement !== canvas) {
      // the page scrolls; the main page says how to zoom (an <armature-arm> has no hint)
      const hint = canvas.ownerDocument.getElementById('view-hint');
      if (hint && canvas.getRootNode() === canvas.ownerDocument) {
        hint.hidden = false;
        clearTimeout(hintTimer);
        hintTimer = setTimeout(() => { hint.hidden = true; }, 1800);
      }
      return;
    }
    e.preventDefault();
    app.setCam(zoom(app.cam, Math.exp(e.deltaY * 0.0015)));
  }, { passive: false });
  canvas.addEventListener('focus', () => {
    // (an <armature-arm>'s page has no hint)
    const hint = canvas.ownerDocument.getElementById('view-hint');
    if (hint) hint.hidden = true;
  });
  canvas.addEventListener('keydown', (e) => {
    const step = 12;
    const planar = app.cam.mode !== '3d';
    const moves = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] };
    if (e.shiftKey && (moves[e.key] || ((e.key === 'PageUp' || e.key === 'PageDown') && !planar))) {
      app.nudgeTarget(targetStep(e.key));
    } else if (moves[e.key]) {
      const [dx, dy] = moves[e.key];
      app.setCam(planar || e.ctrlKey ? pan(app.cam, dx, dy, cssH) : orbit(app.cam, dx, dy));
    } else if ((e.key === 'PageUp' || e.key === 'PageDown') && !planar && !e.ctrlKey) {
      app.nudgeTarget(targetStep(e.key));
    } else if (e.key === '+' || e.key === '=') app.setCam(zoom(app.cam, 1 / 1.15));
    else if (e.key === '-' || e.key === '_') app.setCam(zoom(app.cam, 1.15));
    else return;
    e.preventDefault();
  });

  /**
   * One key press of the IK target (shift + arrows, Page Up / Down), in metres in the world frame:
   * a hundredth of the arm's size, along world x and y in the spatial view (Page Up / Down: z), and
   * along the screen's right and up in a planar view.
   */
  function targetStep(key) {
    const d = app.size / 100;
    if (app.cam.mode === '3d') {
      return { ArrowLeft: [-d, 0, 0], ArrowRight: [d, 0, 0], ArrowUp: [0, d, 0], ArrowDown: [0, -d, 0], PageUp: [0, 0, d], PageDown: [0, 0, -d] }[key];
    }
    const { right, up } = basis(app.cam);
    const along = (v, s) => v.map((x) => x * s * d);
    return { ArrowLeft: along(right, -1), ArrowRight: along(right, 1), ArrowUp: along(up, 1), ArrowDown: along(up, -1) }[key];
  }

  return {
    ctx,
    gridFor,
    size: () => [cssW, cssH],
    resize,
    fitDistance,
  };
}
