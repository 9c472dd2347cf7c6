// The full build (www/pkg-extras), loaded the first time the page needs it, once. The lean
// package that the page loads has a size budget (150 KiB gzipped) that trajectories (jtraj, ctraj,
// ikinePath: 7 KB) and the general 6R inverse kinematics (9 KB) would break, so the Motion panel
// and the IK panel of a general 6R arm ask for this instead.

let loading = null;
let loaded = null;

/** The full build's module, initialised; the same promise for every caller. */
export function fullCore() {
  loading ??= import('../pkg-extras/index.js').then(async (m) => { await m.default(); loaded = m; return m; });
  return loading;
}

/** The full build's module if it has been loaded already, else null (for code that cannot wait). */
export function loadedFullCore() {
  return loaded;
}

/**
 * `f(robot)` with the arm of `desc` built in the full build `core`, freed afterwards (also when `f`
 * throws). For a URDF robot `desc` is its derived DH table: the same tool pose for every q.
 */
export function withFullRobot(core, desc, f) {
  const robot = new core.Robot(desc);
  try { return f(robot); } finally { robot.free(); }
}
