// Canvas plumbing shared by the sections of the extras page: high-DPI sizing, an orbit camera
// driven by pointer and keyboard (the main page's camera.js does the projection), the colour
// scale for measures, and small drawing helpers. Drawing only: no kinematics here.

import { defaultCamera, orbit, zoom, projector } from '../camera.js';

/**
 * Keeps `canvas` at device-pixel resolution. `draw(ctx, w, h)` gets CSS-pixel sizes (the context
 * is scaled by devicePixelRatio). Returns { redraw, size() }.
 */
export function hiDpi(canvas, draw) {
  const ctx = canvas.getContext('2d');
  let w = 1, h = 1, queued = false;
  function paint() {
    queued = false;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    const dpr = canvas.width / w;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    draw(ctx, w, h);
  }
  function resize() {
    const r = canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    w = Math.max(1, r.width);
    h = Math.max(1, r.height);
    const pw = Math.round(w * dpr), ph = Math.round(h * dpr);
    if (canvas.width !== pw || canvas.height !== ph) { canvas.width = pw; canvas.height = ph; }
    paint();
  }
  new ResizeObserver(resize).observe(canvas);
  const redraw = () => { if (!queued) { queued = true; requestAnimationFrame(paint); } };
  return { redraw, size: () => ({ w, h }), now: paint };
}

/**
 * An orbit camera on `canvas`: drag orbits (unless `onPointerDown` claims the drag), wheel and
 * + / − zoom, arrow keys orbit (unless `onKey` handles the key). Returns the state object
 * { cam, reset(), projector(w, h) }.
 */
export function orbitControls(canvas, { size, centre, redraw, onPointerDown, onPointerMove, onPointerUp, onKey, mode = '3d' }) {
  const state = {
    cam: defaultCamera(mode, size, centre),
    reset(newSize = size, newCentre = centre, newMode = state.cam.mode) { size = newSize; centre = newCentre; state.cam = defaultCamera(newMode, size, centre); redraw(); },
    /** The camera as drawn on a w x h canvas: pulled back on narrow canvases so the scene fits the width too. */
    effective: (w, h) => ({ ...state.cam, dist: state.cam.dist / Math.min(1, w / h) }),
    projector: (w, h) => projector(state.effective(w, h), w, h),
  };
  let drag = null;
  const local = (e) => { const r = canvas.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top]; };
  canvas.addEventListener('pointerdown', (e) => {
    const [x, y] = local(e);
    canvas.setPointerCapture(e.pointerId);
    if (onPointerDown && onPointerDown(x, y)) { drag = { custom: true }; return; }
    drag = { x: e.clientX, y: e.clientY };
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    if (drag.custom) { const [x, y] = local(e); onPointerMove?.(x, y); return; }
    state.cam = orbit(state.cam, e.clientX - drag.x, e.clientY - drag.y);
    drag.x = e.clientX; drag.y = e.clientY;
    redraw();
  });
  const end = () => { if (drag?.custom) onPointerUp?.(); drag = null; };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  canvas.addEventListener('wheel', (e) => { e.preventDefault(); state.cam = zoom(state.cam, e.deltaY > 0 ? 1.1 : 1 / 1.1); redraw(); }, { passive: false });
  canvas.addEventListener('keydown', (e) => {
    if (onKey && onKey(e)) { e.preventDefault(); return; }
    const step = 12;
    const moves = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] };
    if (moves[e.key]) { state.cam = orbit(state.cam, ...moves[e.key]); redraw(); e.preventDefault(); }
    else if (e.key === '+' || e.key === '=') { state.cam = zoom(state.cam, 1 / 1.15); redraw(); e.preventDefault(); }
    else if (e.key === '-' || e.key === '_') { state.cam = zoom(state.cam, 1.15); redraw(); e.preventDefault(); }
  });
  return state;
}

// A perceptually ordered colour scale (viridis stops), dark = low (near singular), yellow = high.
const STOPS = [[68, 1, 84], [71, 44, 122], [59, 81, 139], [44, 113, 142], [33, 144, 141], [39, 173, 129], [92, 200, 99], [170, 220, 50], [253, 231, 37]];

/** Colour of `t` in [0, 1] as [r, g, b]. */
export function scaleColour(t) {
  const x = Math.min(1, Math.max(0, Number.isFinite(t) ? t : 0)) * (STOPS.length - 1);
  const i = Math.min(STOPS.length - 2, Math.floor(x)), f = x - i;
  return STOPS[i].map((c, k) => Math.round(c + f * (STOPS[i + 1][k] - c)));
}
export const css = ([r, g, b], a = 1) => `rgba(${r},${g},${b},${a})`;

/** A line through projected points. */
export function polyline(ctx, pts, style, width = 2) {
  ctx.strokeStyle = style;
  ctx.lineWidth = width;
  ctx.beginPath();
  pts.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1])));
  ctx.stroke();
}

/** A coordinate triad for a column-major 4x4 `T` at `offset`, axes `len` long. */
export function triad(ctx, pr, T, offset, len, width = 2) {
  const o = [T[offset + 12], T[offset + 13], T[offset + 14]];
  const colours = ['#c81e1e', '#1e7d1e', '#1f5fd6']; // as the main page's axes (4.5:1 as text)
  const p0 = pr.project(o);
  for (let a = 0; a < 3; a++) {
    const e = [o[0] + len * T[offset + 4 * a], o[1] + len * T[offset + 4 * a + 1], o[2] + len * T[offset + 4 * a + 2]];
    polyline(ctx, [p0, pr.project(e)], colours[a], width);
  }
  return p0;
}

/** A ground grid of `n` x `n` cells of `step` metres at height z, centred on (cx, cy). */
export function groundGrid(ctx, pr, { cx = 0, cy = 0, z = 0, step = 0.1, n = 10 }) {
  ctx.lineWidth = 1;
  ctx.strokeStyle = '#e3e6ec';
  const half = (n * step) / 2;
  ctx.beginPath();
  for (let k = 0; k <= n; k++) {
    const s = -half + k * step;
    for (const [a, b] of [[[cx + s, cy - half, z], [cx + s, cy + half, z]], [[cx - half, cy + s, z], [cx + half, cy + s, z]]]) {
      const pa = pr.project(a), pb = pr.project(b);
      ctx.moveTo(pa[0], pa[1]);
      ctx.lineTo(pb[0], pb[1]);
    }
  }
  ctx.stroke();
}

/** Text with a white halo (readable over drawings). */
export function label(ctx, text, x, y, colour = '#1d1f24', align = 'left') {
  ctx.font = '12px system-ui, sans-serif';
  ctx.textAlign = align;
  ctx.textBaseline = 'middle';
  ctx.lineWidth = 3;
  ctx.strokeStyle = 'rgba(255,255,255,0.9)';
  ctx.strokeText(text, x, y);
  ctx.fillStyle = colour;
  ctx.fillText(text, x, y);
}

/** The ⊕ target marker; `bad` draws it red and dashed. */
export function targetMarker(ctx, x, y, bad = false) {
  ctx.strokeStyle = bad ? '#b3261e' : '#0a7d32';
  ctx.lineWidth = 2;
  ctx.setLineDash(bad ? [3, 3] : []);
  ctx.beginPath();
  ctx.arc(x, y, 9, 0, 2 * Math.PI);
  ctx.moveTo(x - 13, y); ctx.lineTo(x + 13, y);
  ctx.moveTo(x, y - 13); ctx.lineTo(x, y + 13);
  ctx.stroke();
  ctx.setLineDash([]);
}
