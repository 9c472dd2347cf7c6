// Drawing the arm on a 2D canvas. `buildScene` turns the core's `robot.state(q)` (frames, tool
// pose, velocity ellipsoid) into a list of world-space primitives; `drawScene` projects them with a
// camera, orders them back to front and paints them. Nothing here computes kinematics or linear
// algebra: every frame, axis and length comes from the wasm core; this file only reads them out
// (and places a URDF robot's joint origins, which `skeletonOf` gives in those frames' coordinates).

import { projector, depthOrder, dot } from './camera.js';
import { subscript } from './format.js';


// axis colours as the page's CSS (--axis-x, -y, -z): at least 4.5:1 against the canvas background as text
export const AXIS_COLOURS = { x: '#c81e1e', y: '#1e7d1e', z: '#1f5fd6' };
const COLOURS = { ...AXIS_COLOURS, link: [120, 128, 140], revolute: [70, 130, 200], prismatic: [230, 140, 40], prismaticRod: [245, 190, 110], edited: [240, 170, 0], base: [90, 90, 100] };

const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const mul = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
const len = (a) => Math.hypot(a[0], a[1], a[2]);

/** Origin and axes of the column-major 4x4 at `o` in `m` (its columns, read as they are). */
function frameAt(m, o = 0) {
  return { p: [m[o + 12], m[o + 13], m[o + 14]], x: [m[o], m[o + 1], m[o + 2]], y: [m[o + 4], m[o + 5], m[o + 6]], z: [m[o + 8], m[o + 9], m[o + 10]] };
}

/** The tool frame of `state`: its position and the columns of its rotation (column-major). */
function toolFrame({ rotation: R, position: p }) {
  return { p: [p[0], p[1], p[2]], x: [R[0], R[1], R[2]], y: [R[3], R[4], R[5]], z: [R[6], R[7], R[8]] };
}

/**
 * A characteristic length of the arm (metres), for sizing the drawing: the sum of its offsets, or
 * for a URDF robot drawn through its joint origins (`skeleton`, see skeletonOf) the length of that
 * path; plus the prismatic joints' ranges.
 */
export function armSize(desc, tool, skeleton = null) {
  let s = skeleton ? skeleton.length : 0;
  for (const l of desc.links) {
    if (!skeleton) s += Math.abs(l.a) + Math.abs(l.d);
    if (l.joint === 'P' && l.qlim) s += Math.max(Math.abs(l.qlim[0]), Math.abs(l.qlim[1]));
  }
  if (tool && !skeleton) s += Math.hypot(tool[12], tool[13], tool[14]); // the tool's offset (column-major)
  return Math.max(s, 0.1);
}

/** The point whose coordinates in frame `f` are `v`. */
const pointIn = (f, v) => add(f.p, add(mul(f.x, v[0]), add(mul(f.y, v[1]), mul(f.z, v[2]))));

/**
 * How to draw a URDF robot through its own joint origins rather than along its derived DH table's
 * path: the DH rules put frame i-1 where the common normal of axes i-1 and i meets axis i, which
 * for axes almost but not exactly parallel is far off (pybullet's minitaur writes pi/2 as 1.57075:
 * its frame 0 sits 2.5 km from the leg). At one q (zeros), `urdfFrames` is the URDF robot's
 * fkineAll (its base, then each movable joint's child link, whose origin at q = 0 is the joint's
 * origin, on its axis), `dhFrames` the derived DH robot's fkineAll and `tip` the tool's position.
 * Gives { root, joints, length }: the base link's origin in DH frame 0's coordinates, joint i's
 * origin in frame i-1's (both constant: each rides on the link its frame is fixed to, in either
 * convention), and the length of the path base, joint 1, ..., joint n, tool (metres), all plain
 * arrays.
 */
export function skeletonOf(urdfFrames, dhFrames, tip) {
  const n = urdfFrames.length / 16 - 1;
  const local = (f, p) => { const d = sub(p, f.p); return [dot(d, f.x), dot(d, f.y), dot(d, f.z)]; };
  const origin = (k) => frameAt(urdfFrames, 16 * k).p;
  const joints = [];
  let length = 0;
  for (let i = 1; i <= n; i++) {
    joints.push(local(frameAt(dhFrames, 16 * (i - 1)), origin(i)));
    length += len(sub(origin(i), origin(i - 1)));
  }
  length += len(sub([tip[0], tip[1], tip[2]], origin(n)));
  return { root: local(frameAt(dhFrames, 0), origin(0)), joints, length };
}

/** The points the arm is drawn through (frame origins, or a URDF robot's joint origins) and the tool, for fitting a camera to it. */
export function armPoints(state, skeleton = null) {
  const { frames, position } = state;
  const pts = [Array.from(position)];
  if (skeleton) {
    pts.push(pointIn(frameAt(frames, 0), skeleton.root));
    skeleton.joints.forEach((v, i) => pts.push(pointIn(frameAt(frames, 16 * i), v)));
  } else {
    for (let k = 0; k < frames.length / 16; k++) pts.push(Array.from(frames.subarray(16 * k + 12, 16 * k + 15)));
  }
  return pts;
}

/**
 * The world-space primitives of one picture:
 *  - `state`: the core's robot.state(q); its `frames` (base, base A1, ..., base A1..An) and the
 *    tool pose as `rotation` (9, column-major) and `position` (3)
 *  - `desc`: the description (joint types, a, d, convention), `q`: joint values
 *  - `opts`: { frames: 'none' | 'ends' | 'all', selected: row index or -1, ellipsoid: the state's
 *    velocity ellipsoid { axes, lengths } or null (not drawn), ellipsoidScale (metres per m/s),
 *    target: { p, reachable } or null, size, shown: a Set of frame numbers whose triads are drawn
 *    whatever `frames` says, skeleton: a URDF robot's joint origins (skeletonOf) to draw its
 *    links and joints through instead of the DH path, or null }
 */
export function buildScene(state, desc, q, opts) {
  const { frames } = state;
  const n = desc.links.length;
  const L = opts.size;
  const items = [];
  const F = (k) => frameAt(frames, 16 * k);
  const modified = desc.convention === 'modified';
  const linkWidth = 0.022 * L;

  const segment = (a, b, width, colour) => {
    // Long segments are split so that depth order stays right against nearby joints (into at
    // most 64: a URDF robot's DH path can run kilometres beyond its links).
    const ab = sub(b, a);
    const pieces = Math.min(64, Math.max(1, Math.ceil(len(ab) / (0.25 * L))));
    for (let k = 0; k < pieces; k++) {
      items.push({ kind: 'line', a: add(a, mul(ab, k / pieces)), b: add(a, mul(ab, (k + 1) / pieces)), width, colour });
    }
  };

  const skeleton = opts.skeleton ?? null;
  // Base pedestal: a flat disc under frame 0 (a URDF robot's: under its base link's origin).
  const f0 = F(0);
  const root = skeleton ? pointIn(f0, skeleton.root) : f0.p;
  cylinder(items, root, f0.x, f0.y, f0.z, 0.06 * L, 0.008 * L, COLOURS.base, -0.008 * L);
  // a URDF robot's path so far: the origin of the last joint's child link
  let reached = root;

  for (let i = 1; i <= n; i++) {
    const link = desc.links[i - 1];
    const prev = F(i - 1), cur = F(i);
    const di = link.joint === 'P' ? link.d + q[i - 1] : link.d;
    // The DH path from frame i-1 to frame i: standard goes along z_{i-1} by d_i then x_i by a_i;
    // modified goes along x_{i-1} by a_{i-1} then z_i by d_i.
    const mid = modified ? add(prev.p, mul(prev.x, link.a)) : sub(cur.p, mul(cur.x, link.a));
    // The row being edited shows its two lengths: d along z, a along x, each labelled (on a URDF
    // robot as a thin path beside the links).
    const editing = opts.selected === i - 1;
    const [first, second] = modified ? ['a', 'd'] : ['d', 'a'];
    // Joint i moves about / along z_{i-1} at frame i-1 (standard) or z_i at frame i (modified); a
    // URDF robot's joint is drawn at its origin on that axis.
    const jf = modified ? cur : prev;
    const at = skeleton ? pointIn(prev, skeleton.joints[i - 1]) : jf.p;
    // the edited row's DH path, but on a URDF robot not where its DH frames lie far off (a d of
    // 2.5 km would be a band across the view; the URDF note says where they are)
    const near = (p) => len(sub(p, at)) < 5 * L;
    const pathShown = editing && (!skeleton || (near(prev.p) && near(mid) && near(cur.p)));
    if (skeleton) {
      segment(reached, at, linkWidth, COLOURS.link);
      reached = link.joint === 'P' ? add(at, mul(jf.z, q[i - 1])) : at;
      if (pathShown) {
        segment(prev.p, mid, linkWidth * 0.4, COLOURS.edited);
        segment(mid, cur.p, linkWidth * 0.4, COLOURS.edited);
      }
    } else {
      segment(prev.p, mid, linkWidth, editing ? COLOURS.edited : COLOURS.link);
      segment(mid, cur.p, linkWidth, editing ? COLOURS.edited : COLOURS.link);
    }
    if (pathShown) {
      const value = { a: link.a, d: di };
      const name = { a: modified ? `a${subscript(i - 1)}` : `a${subscript(i)}`, d: `d${subscript(i)}` };
      for (const [key, a, b] of [[first, prev.p, mid], [second, mid, cur.p]]) {
        if (len(sub(b, a)) > 1e-9) items.push({ kind: 'label', p: mul(add(a, b), 0.5), text: `${name[key]} = ${value[key].toFixed(4)} m`, colour: '#8a4b00', strong: true });
      }
    }
    const colour = link.joint === 'P' ? COLOURS.prismatic : COLOURS.revolute;
    if (link.joint === 'P') {
      // A fixed sleeve where the joint starts, and the sliding rod out to the current d_i (a URDF
      // joint's: out by q from its origin).
      const start = skeleton ? at : modified ? sub(cur.p, mul(cur.z, di)) : prev.p;
      const out = skeleton ? q[i - 1] : di;
      box(items, start, jf.x, jf.y, jf.z, 0.036 * L, 0.045 * L, colour);
      if (Math.abs(out) > 1e-9) box(items, add(start, mul(jf.z, out / 2)), jf.x, jf.y, jf.z, 0.018 * L, Math.abs(out) / 2, COLOURS.prismaticRod);
    } else {
      cylinder(items, at, jf.x, jf.y, jf.z, 0.032 * L, 0.05 * L, colour, 0);
    }
    items.push({ kind: 'label', p: add(at, mul(jf.z, 0.07 * L)), text: `J${i}`, colour: '#333', strong: false });
  }
  const fn = F(n), ft = toolFrame(state);
  const last = skeleton ? reached : fn.p;
  if (len(sub(ft.p, last)) > 1e-9) segment(last, ft.p, linkWidth * 0.7, COLOURS.link);

  const triadLength = 0.12 * L;
  const show = (k) => opts.frames === 'all' || (opts.frames === 'ends' && (k === 0 || k === n)) || (opts.shown && opts.shown.has(k));
  for (let k = 0; k <= n; k++) {
    const highlighted = opts.selected >= 0 && opts.selected + 1 === k;
    if (show(k) || highlighted) triad(items, F(k), subscript(k), triadLength * (highlighted ? 1.35 : 1), highlighted);
    if (highlighted) items.push({ kind: 'halo', p: F(k).p, text: `frame ${k} (row ${k})` });
  }
  // The tool frame gets its own triad only where it differs from frame n.
  const toolDiffers = len(sub(ft.p, fn.p)) > 1e-9 || len(sub(ft.z, fn.z)) > 1e-9 || len(sub(ft.x, fn.x)) > 1e-9;
  if (opts.frames !== 'none' && toolDiffers) triad(items, ft, 'ₜ', triadLength * 0.8, false);

  if (opts.ellipsoid) ellipsoid(items, ft.p, opts.ellipsoid, opts.ellipsoidScale);
  if (opts.target) items.push({ kind: 'target', p: opts.target.p, reachable: opts.target.reachable });
  return items;
}

function triad(items, f, sub_, length, strong) {
  for (const [axis, name] of [[f.x, 'x'], [f.y, 'y'], [f.z, 'z']]) {
    const tip = add(f.p, mul(axis, length));
    items.push({ kind: 'arrow', a: f.p, b: tip, colour: COLOURS[name], width: 0, px: strong ? 3.5 : 2 });
    items.push({ kind: 'label', p: add(f.p, mul(axis, length * 1.12)), text: name + sub_, colour: COLOURS[name], strong });
  }
}

/** Side faces and caps of a cylinder along `z` (faces carry outward normals for culling). */
function cylinder(items, c, x, y, z, radius, half, rgb, shift) {
  const N = 16;
  const centre = add(c, mul(z, shift));
  const ring = [];
  for (let k = 0; k < N; k++) {
    const t = (2 * Math.PI * k) / N;
    ring.push(add(mul(x, Math.cos(t)), mul(y, Math.sin(t))));
  }
  const low = add(centre, mul(z, -half)), high = add(centre, mul(z, half));
  const bottom = ring.map((r) => add(low, mul(r, radius)));
  const top = ring.map((r) => add(high, mul(r, radius)));
  // Drawn as its silhouette plus the cap that faces the viewer: two fills instead of a dozen faces
  // (the canvas rasterises in software in headless Chromium, and fills are what cost).
  items.push({ kind: 'cylinder', centre, z, bottom, top, rgb });
}

/** Convex hull of 2D points (Andrew's monotone chain), counter-clockwise. */
export function convexHull(points) {
  const p = points.slice().sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  if (p.length < 3) return p;
  const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const lower = [], upper = [];
  for (const q of p) { while (lower.length >= 2 && cross(lower[lower.length - 2], lower[lower.length - 1], q) <= 0) lower.pop(); lower.push(q); }
  for (let i = p.length - 1; i >= 0; i--) { const q = p[i]; while (upper.length >= 2 && cross(upper[upper.length - 2], upper[upper.length - 1], q) <= 0) upper.pop(); upper.push(q); }
  upper.pop(); lower.pop();
  return lower.concat(upper);
}

function box(items, c, x, y, z, w, half, rgb) {
  const corner = (sx, sy, sz) => add(add(add(c, mul(x, sx * w)), mul(y, sy * w)), mul(z, sz * half));
  const faces = [
    [[1, -1, -1], [1, 1, -1], [1, 1, 1], [1, -1, 1], x],
    [[-1, 1, -1], [-1, -1, -1], [-1, -1, 1], [-1, 1, 1], mul(x, -1)],
    [[1, 1, -1], [-1, 1, -1], [-1, 1, 1], [1, 1, 1], y],
    [[-1, -1, -1], [1, -1, -1], [1, -1, 1], [-1, -1, 1], mul(y, -1)],
    [[-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1], z],
    [[-1, 1, -1], [1, 1, -1], [1, -1, -1], [-1, -1, -1], mul(z, -1)],
  ];
  for (const f of faces) items.push({ kind: 'face', pts: f.slice(0, 4).map((s) => corner(...s)), normal: f[4], rgb });
}

/**
 * The translational velocity ellipsoid {Jv qdot : |qdot| = 1} as the core gives it (unit semi-axes
 * as the columns of `e.axes`, their `e.lengths` in m/s), drawn at `k` metres per m/s as its three
 * principal ellipses.
 */
function ellipsoid(items, centre, e, k) {
  const A = e.axes;
  const axes = [0, 1, 2].map((j) => mul([A[3 * j], A[3 * j + 1], A[3 * j + 2]], e.lengths[j] * k));
  const S = 40;
  for (const [a, b] of [[0, 1], [0, 2], [1, 2]]) {
    const pts = [];
    for (let s = 0; s <= S; s++) {
      const t = (2 * Math.PI * s) / S;
      pts.push(add(centre, add(mul(axes[a], Math.cos(t)), mul(axes[b], Math.sin(t)))));
    }
    items.push({ kind: 'polyline', pts, px: 1.5, colour: [160, 40, 170], alpha: 0.8 });
  }
}

const rgbText = (c, s = 1, alpha = 1) => (typeof c === 'string' ? c : `rgba(${Math.round(c[0] * s)},${Math.round(c[1] * s)},${Math.round(c[2] * s)},${alpha})`);

/**
 * The ground grid: the z = 0 plane in the spatial view, the projection plane in planar views.
 * A line whose two ends are both beyond the same edge of the picture (`width` x `height`) would
 * paint nothing there and is not stroked: a planar view's grid reaches three arm sizes out, so
 * most of its lines are off the canvas.
 */
function grid(ctx, P, mode, size, width, height) {
  const step = 10 ** Math.floor(Math.log10(size / 4));
  const lines = Math.ceil((size * (mode === '3d' ? 1.2 : 3)) / step);
  const ext = lines * step;
  const point = (u, v) => (mode === 'xz' ? [u, 0, v] : mode === 'yz' ? [0, u, v] : [u, v, 0]);
  const m = 2; // px: more than the 1 px line's half width and its antialiasing
  const off = (pa, pb) => (pa[0] < -m && pb[0] < -m) || (pa[0] > width + m && pb[0] > width + m) || (pa[1] < -m && pb[1] < -m) || (pa[1] > height + m && pb[1] > height + m);
  ctx.lineWidth = 1;
  let stroke = null;
  for (let k = -lines; k <= lines; k++) {
    const colour = k === 0 ? 'rgba(80,80,90,0.45)' : 'rgba(120,120,130,0.18)';
    for (const [a, b] of [[point(k * step, -ext), point(k * step, ext)], [point(-ext, k * step), point(ext, k * step)]]) {
      const pa = P.project(a), pb = P.project(b);
      if (off(pa, pb)) continue;
      if (colour !== stroke) { ctx.strokeStyle = colour; stroke = colour; }
      ctx.beginPath(); ctx.moveTo(pa[0], pa[1]); ctx.lineTo(pb[0], pb[1]); ctx.stroke();
    }
  }
  return step;
}

/**
 * Paints the background, the ground grid and its scale on their own canvas (`ctx`), which only
 * changes with the camera or the canvas size, not while a joint moves.
 */
export function drawGrid(ctx, width, height, cam, size) {
  const mode = cam.mode;
  const P = projector(cam, width, height);
  ctx.fillStyle = '#fbfbfd';
  ctx.fillRect(0, 0, width, height);
  const step = grid(ctx, P, mode, size, width, height);
  ctx.font = '12px system-ui, sans-serif';
  ctx.textAlign = 'right';
  ctx.textBaseline = 'top';
  ctx.fillStyle = '#5b616e';
  const plane = mode === 'xy' || mode === '3d' ? 'xy' : mode;
  // a narrow view (a phone, a course page's column) gets the short form: the long one spans half
  // of a 360 px canvas, where the arm's top frames overlap it
  const scale = `${+step.toPrecision(3)} m`;
  ctx.fillText(width < 480 ? `grid ${scale}` : `grid: ${scale} squares (${plane} plane${mode === '3d' ? ', z = 0' : ''})`, width - 8, 8);
  return step;
}

/**
 * The context's fill, stroke and font, set only when they change: the canvas parses every colour
 * and font string it is given (a frame sets them hundreds of times, mostly to the same few).
 */
function styles(ctx) {
  let fill = null, stroke = null, font = null;
  return {
    fill(s) { if (s !== fill) { ctx.fillStyle = s; fill = s; } },
    stroke(s) { if (s !== stroke) { ctx.strokeStyle = s; stroke = s; } },
    font(s) { if (s !== font) { ctx.font = s; font = s; } },
  };
}

// Label widths by font and text (measureText shapes the text each time; the labels are few and
// the same every frame).
const textWidths = new Map();
function textWidth(ctx, font, text) {
  const key = `${font}\n${text}`;
  let w = textWidths.get(key);
  if (w === undefined) {
    if (textWidths.size > 2000) textWidths.clear();
    w = ctx.measureText(text).width;
    textWidths.set(key, w);
  }
  return w;
}

/** Paints `items` with camera `cam` on a transparent context sized `width` x `height` CSS pixels. */
export function drawScene(ctx, width, height, cam, items) {
  const P = projector(cam, width, height);
  const style = styles(ctx);
  ctx.clearRect(0, 0, width, height);
  const light = [-0.4 * P.basis.forward[0] + 0.5 * P.basis.up[0] + 0.3 * P.basis.right[0], -0.4 * P.basis.forward[1] + 0.5 * P.basis.up[1] + 0.3 * P.basis.right[1], -0.4 * P.basis.forward[2] + 0.5 * P.basis.up[2] + 0.3 * P.basis.right[2]];
  const ll = Math.hypot(...light); light[0] /= ll; light[1] /= ll; light[2] /= ll;

  const drawable = [];
  const overlay = [];
  for (const it of items) {
    if (it.kind === 'label' || it.kind === 'halo' || it.kind === 'target') { overlay.push(it); continue; }
    if (it.kind === 'cylinder') {
      const b = it.bottom.map(P.project), t = it.top.map(P.project);
      const facing = dot(it.z, P.toViewer(it.centre));
      drawable.push({ it, hull: convexHull(b.concat(t)), cap: facing >= 0 ? t : b, facing, depth: P.project(it.centre)[2] });
    } else if (it.kind === 'polyline') {
      const pts = it.pts.map(P.project);
      drawable.push({ it, pts, depth: pts.reduce((s, p) => s + p[2], 0) / pts.length });
    } else if (it.kind === 'face') {
      const c = it.pts.reduce((s, p) => add(s, p), [0, 0, 0]).map((v) => v / it.pts.length);
      if (dot(it.normal, P.toViewer(c)) <= 0) continue; // back face
      const pts = it.pts.map(P.project);
      drawable.push({ it, pts, depth: pts.reduce((s, p) => s + p[2], 0) / pts.length });
    } else {
      const a = P.project(it.a), b = P.project(it.b);
      drawable.push({ it, pts: [a, b], depth: (a[2] + b[2]) / 2 });
    }
  }
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  for (const d of depthOrder(drawable)) {
    const it = d.it;
    if (it.kind === 'cylinder') {
      const path = (pts) => { ctx.beginPath(); pts.forEach((p, k) => (k ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1]))); ctx.closePath(); };
      style.fill(rgbText(it.rgb, 0.72));
      path(d.hull);
      ctx.fill();
      style.stroke(rgbText(it.rgb, 0.5));
      ctx.lineWidth = 1;
      ctx.stroke();
      if (Math.abs(d.facing) > 0.05) {
        const n = d.facing >= 0 ? it.z : mul(it.z, -1);
        style.fill(rgbText(it.rgb, 0.7 + 0.35 * Math.max(0, dot(n, light))));
        path(d.cap);
        ctx.fill();
        ctx.stroke();
      }
    } else if (it.kind === 'face') {
      const shade = 0.55 + 0.45 * Math.max(0, dot(it.normal, light));
      style.fill(rgbText(it.rgb, shade));
      ctx.beginPath();
      d.pts.forEach((p, k) => (k ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1])));
      ctx.closePath();
      ctx.fill();
    } else if (it.kind === 'polyline') {
      style.stroke(rgbText(it.colour, 1, it.alpha ?? 1));
      ctx.lineWidth = it.px;
      ctx.beginPath();
      d.pts.forEach((p, k) => (k ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1])));
      ctx.stroke();
    } else {
      const px = it.px ?? Math.max(1.5, it.width * P.pxPerMetre(d.depth));
      style.stroke(rgbText(it.colour, 1, it.alpha ?? 1));
      ctx.lineWidth = px;
      ctx.beginPath(); ctx.moveTo(d.pts[0][0], d.pts[0][1]); ctx.lineTo(d.pts[1][0], d.pts[1][1]); ctx.stroke();
      if (it.kind === 'arrow') arrowHead(ctx, style, d.pts[0], d.pts[1], it.colour, px);
    }
  }
  drawOverlay(ctx, style, P, overlay, width, height);
}

function arrowHead(ctx, style, a, b, colour, width) {
  const dx = b[0] - a[0], dy = b[1] - a[1];
  const l = Math.hypot(dx, dy);
  if (l < 6) return;
  const ux = dx / l, uy = dy / l, s = 5 + width;
  style.fill(colour);
  ctx.beginPath();
  ctx.moveTo(b[0] + ux * s * 0.6, b[1] + uy * s * 0.6);
  ctx.lineTo(b[0] - uy * s * 0.5, b[1] + ux * s * 0.5);
  ctx.lineTo(b[0] + uy * s * 0.5, b[1] - ux * s * 0.5);
  ctx.closePath();
  ctx.fill();
}

/** Labels, the highlight halo and the IK target, on top, placed so that labels do not overlap. */
// Where a label may go, tried in order: (x, y) multiples of (0.7 label widths, one label height).
const LABEL_OFFSETS = [0, 0, 0, -1, 0, 1, 1, 0, -1, 0, 1, -1, -1, 1, 0, -2, 0, 2];

function drawOverlay(ctx, style, P, overlay, width, height) {
  const placed = [];
  const overlaps = (x, y, w, h) => {
    for (const q of placed) if (x < q.x + q.w && q.x < x + w && y < q.y + q.h && q.y < y + h) return true;
    return false;
  };
  const place = (x, y, w, h) => {
    const dx = w * 0.7;
    for (let k = 0; k < LABEL_OFFSETS.length; k += 2) {
      const rx = x + LABEL_OFFSETS[k] * dx - w / 2, ry = y + LABEL_OFFSETS[k + 1] * h - h / 2;
      if (!overlaps(rx, ry, w, h)) { const r = { x: rx, y: ry, w, h }; placed.push(r); return r; }
    }
    return null; // no room: the label is left out rather than drawn over another
  };
  for (const it of overlay) {
    if (it.kind === 'label') continue; // (placed below, after the target and the halo)
    let [x, y] = P.project(it.p);
    if (it.kind === 'target') {
      // A target outside the picture is drawn at the edge, with an arrow towards where it is.
      const m = 16;
      const cx = Math.min(width - m, Math.max(m, x)), cy = Math.min(height - m, Math.max(m, y));
      if (cx !== x || cy !== y) {
        const a = Math.atan2(y - cy, x - cx);
        style.fill(it.reachable ? '#0a7d32' : '#c81e1e');
        ctx.beginPath();
        ctx.moveTo(cx + 14 * Math.cos(a), cy + 14 * Math.sin(a));
        ctx.lineTo(cx + 6 * Math.cos(a + 2.2), cy + 6 * Math.sin(a + 2.2));
        ctx.lineTo(cx + 6 * Math.cos(a - 2.2), cy + 6 * Math.sin(a - 2.2));
        ctx.fill();
        x = cx - 10 * Math.cos(a); y = cy - 10 * Math.sin(a);
      }
      ctx.lineWidth = 2.5;
      if (it.reachable) {
        style.stroke('#0a7d32');
        ctx.beginPath(); ctx.arc(x, y, 9, 0, 2 * Math.PI); ctx.stroke();
        ctx.beginPath(); ctx.moveTo(x - 13, y); ctx.lineTo(x + 13, y); ctx.moveTo(x, y - 13); ctx.lineTo(x, y + 13); ctx.stroke();
      } else {
        style.stroke('#c81e1e');
        style.fill('rgba(200,30,30,0.25)');
        ctx.beginPath(); ctx.arc(x, y, 10, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
        ctx.beginPath(); ctx.moveTo(x - 6, y - 6); ctx.lineTo(x + 6, y + 6); ctx.moveTo(x + 6, y - 6); ctx.lineTo(x - 6, y + 6); ctx.stroke();
      }
      placed.push({ x: x - 12, y: y - 12, w: 24, h: 24 });
    } else if (it.kind === 'halo') {
      style.stroke('rgba(240,170,0,0.95)');
      ctx.lineWidth = 3;
      ctx.setLineDash([5, 3]);
      ctx.beginPath(); ctx.arc(x, y, 14, 0, 2 * Math.PI); ctx.stroke();
      ctx.setLineDash([]);
    }
  }
  ctx.textBaseline = 'middle';
  ctx.textAlign = 'center';
  const ordered = overlay.filter((it) => it.kind === 'halo').concat(overlay.filter((it) => it.kind === 'label' && it.strong), overlay.filter((it) => it.kind === 'label' && !it.strong));
  for (const it of ordered) {
    const [x, y] = P.project(it.p);
    if (x < -20 || y < -20 || x > width + 20 || y > height + 20) continue;
    const halo = it.kind === 'halo';
    const font = halo || it.strong ? 'bold 13px system-ui, sans-serif' : '12px system-ui, sans-serif';
    style.font(font);
    const w = textWidth(ctx, font, it.text) + 6, h = 16;
    const r = place(x, halo ? y - 26 : y, w, h);
    if (!r) continue;
    style.fill(halo ? 'rgba(255,236,170,0.95)' : 'rgba(251,251,253,0.8)');
    ctx.fillRect(r.x, r.y, r.w, r.h);
    style.fill(halo ? '#5a3d00' : it.colour);
    ctx.fillText(it.text, r.x + r.w / 2, r.y + r.h / 2 + 0.5);
  }
}
