// The view camera: an orbit camera (world z up) for the spatial view, orthographic cameras for
// the planar XY / XZ / YZ views, projection of world points to canvas pixels, and the inverse
// (a pixel to a point on a plane) that dragging the IK target needs. Pure functions, no DOM.

const UP = [0, 0, 1];
export const FOV = 40 * Math.PI / 180;

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
export const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const normalize = (a) => scale(a, 1 / Math.hypot(a[0], a[1], a[2]));

/** The camera a robot of characteristic size `size` (metres) starts with in view `mode`. */
export function defaultCamera(mode, size, centre = [0, 0, size * 0.4]) {
  return { mode, yaw: -55 * Math.PI / 180, pitch: 22 * Math.PI / 180, dist: Math.max(size, 0.05) * 3.2, target: centre.slice() };
}

/** The camera's basis: `forward` points into the screen, `right` and `up` span the screen. */
export function basis(cam) {
  switch (cam.mode) {
    case 'xy': return { forward: [0, 0, -1], right: [1, 0, 0], up: [0, 1, 0] };
    case 'xz': return { forward: [0, 1, 0], right: [1, 0, 0], up: [0, 0, 1] };
    case 'yz': return { forward: [-1, 0, 0], right: [0, 1, 0], up: [0, 0, 1] };
    default: {
      const cp = Math.cos(cam.pitch);
      const toEye = [cp * Math.cos(cam.yaw), cp * Math.sin(cam.yaw), Math.sin(cam.pitch)];
      const forward = scale(toEye, -1);
      const right = normalize(cross(forward, UP));
      return { forward, right, up: cross(right, forward) };
    }
  }
}

/**
 * A projector for one frame: `project(p)` -> [x px, y px, depth] (depth grows away from the
 * viewer), `pxPerMetre(depth)` for sizes. Orthographic for the planar views, perspective otherwise.
 */
export function projector(cam, width, height) {
  const b = basis(cam);
  const ortho = cam.mode !== '3d';
  const eye = sub(cam.target, scale(b.forward, cam.dist));
  const f = (height / 2) / Math.tan(FOV / 2);
  const orthoScale = f / cam.dist; // the same apparent size as perspective at the target
  const cx = width / 2, cy = height / 2;
  const near = cam.dist * 0.02;
  const [r0, r1, r2] = b.right, [u0, u1, u2] = b.up, [f0, f1, f2] = b.forward;
  const [e0, e1, e2] = eye;
  // called hundreds of times a frame: the same sums as dot(sub(p, eye), axis), without the arrays
  function project(p) {
    const d0 = p[0] - e0, d1 = p[1] - e1, d2 = p[2] - e2;
    const xc = d0 * r0 + d1 * r1 + d2 * r2, yc = d0 * u0 + d1 * u1 + d2 * u2, zc = d0 * f0 + d1 * f1 + d2 * f2;
    if (ortho) return [cx + orthoScale * xc, cy - orthoScale * yc, zc];
    const z = Math.max(zc, near);
    return [cx + f * xc / z, cy - f * yc / z, zc];
  }
  const pxPerMetre = ortho ? () => orthoScale : (depth) => f / Math.max(depth, near);
  /** Direction from a world point towards the viewer (for back-face culling and shading). */
  const toViewer = ortho ? () => scale(b.forward, -1) : (p) => normalize(sub(eye, p));
  return { project, pxPerMetre, toViewer, basis: b, eye, ortho };
}

/**
 * The world point under pixel (x, y) on the plane through `onPlane` facing the viewer (the plane a
 * dragged target moves in). Returns null if the ray misses (it never does for a facing plane).
 */
export function unproject(cam, width, height, x, y, onPlane) {
  const b = basis(cam);
  const f = (height / 2) / Math.tan(FOV / 2);
  const u = (x - width / 2), v = (height / 2 - y);
  const eye = sub(cam.target, scale(b.forward, cam.dist));
  if (cam.mode !== '3d') {
    const s = f / cam.dist;
    const onScreen = add(add(eye, scale(b.right, u / s)), scale(b.up, v / s));
    const t = dot(sub(onPlane, onScreen), b.forward);
    return add(onScreen, scale(b.forward, t));
  }
  const dir = normalize(add(add(b.forward, scale(b.right, u / f)), scale(b.up, v / f)));
  const denom = dot(dir, b.forward);
  if (Math.abs(denom) < 1e-9) return null;
  const t = dot(sub(onPlane, eye), b.forward) / denom;
  return add(eye, scale(dir, t));
}

/** Orbit by a pixel drag (spatial view only); pitch stays short of the poles. */
export function orbit(cam, dx, dy) {
  if (cam.mode !== '3d') return cam;
  const lim = 89 * Math.PI / 180;
  return { ...cam, yaw: cam.yaw - dx * 0.008, pitch: Math.min(lim, Math.max(-lim, cam.pitch + dy * 0.008)) };
}

/** Move the target with the picture by a pixel drag. */
export function pan(cam, dx, dy, height) {
  const b = basis(cam);
  const metresPerPx = cam.dist * Math.tan(FOV / 2) / (height / 2);
  const t = add(add(cam.target, scale(b.right, -dx * metresPerPx)), scale(b.up, dy * metresPerPx));
  return { ...cam, target: t };
}

/** Zoom by `factor` (> 1 zooms out). */
export function zoom(cam, factor) {
  return { ...cam, dist: Math.min(1e4, Math.max(1e-3, cam.dist * factor)) };
}

/** Back-to-front order of draw items by their `depth` (painter's algorithm): far first. */
export function depthOrder(items) {
  return items.slice().sort((a, b) => b.depth - a.depth);
}
