// The page's wiring: the state (robot, q, view), loading presets and links, and one render per
// animation frame that asks the wasm core for everything it draws in one call (`robot.state(q)`)
// and hands the parts to the drawing and the panels. The page does no kinematics of its own.

// The package entry (the generated glue with the freed-object guard), as users of the package get it.
import init, * as core from '../pkg/index.js';
import { defaultCamera, projector } from './camera.js';
import { buildScene, drawScene, drawGrid, armSize, armPoints } from './draw.js';
import { createView } from './view.js';
import { createDhTable, FORMULA } from './dh-table.js';
import { createJoints } from './joints.js';
import { createTransformsPanel, createPosePanel, createJacobianPanel } from './panels.js';
import { createIkPanel, solveIk } from './ik.js';
import { createMotionPanel } from './motion.js';
import { encodeState, decodeState, embedOptions } from './url-state.js';
import { clip, sentence, robotName, unreachedSentence, descriptionJson } from './format.js';
import { createHistory, snapshotOf } from './history.js';
import { createEmbedDialog } from './embed-dialog.js';
import { wrapToRange } from './joints.js';
import { readUrdf, startingQ, fileNameOf as fileNameOfUrl, isDataAddress, MAX_URDF_FILE_BYTES } from './urdf.js';

const DEFAULT_PRESET = 'puma560';
// The most links the page builds controls for (about 70 DOM nodes each, and a drawing per frame):
// checked before the core or any DOM sees a description, so a huge one cannot hang the tab.
export const MAX_PAGE_LINKS = 100;
const PRESET_LABELS = {
  puma560: 'Puma 560 (standard DH)', puma560_modified: 'Puma 560 (modified DH)', panda: 'Franka Panda (7 DOF)', iiwa14: 'KUKA LBR iiwa 14 (7 DOF)', ur5: 'UR5', irb140: 'ABB IRB 140',
  stanford: 'Stanford arm (RRPRRR)', cobra600: 'SCARA: Adept Cobra 600', planar2: 'Planar 2R', planar3: 'Planar 3R', rrp: 'RRP (planar + slider)',
};
const $ = (id) => document.getElementById(id);

// the presets' own names (their descriptions'), read once when first needed
let presetNames = null;
/** Whether `name` is a preset's own name (so an arm of that name and no preset is an edited one). */
function isPresetName(name) {
  presetNames ??= new Set(core.Robot.presets().map((key) => { const r = core.Robot.preset(key); const n = r.description().name; r.free(); return n; }));
  return presetNames.has(name);
}

/**
 * The arm's name as the page shows it (format.js robotName), and "(edited)" after a preset's name
 * once the table no longer is that preset (as the chooser says).
 */
function shownName() {
  const edited = !app.presetName && !app.urdf && isPresetName(app.desc.name);
  return `${robotName(app.desc.name)}${edited ? ' (edited)' : ''}`;
}

const app = {
  core, robot: null, desc: null, presetName: null, q: new Float64Array(0),
  // urdf: for a robot read from a URDF, the page's record of it (urdf.js readUrdf: the derived
  // tables, the joint names, the source), else null; the arm itself is its derived DH table
  urdf: null,
  // skeleton: a URDF robot's joint origins in its DH frames, to draw it through (draw.js
  // skeletonOf), or null
  skeleton: null,
  units: 'deg', cam: null, frames: 'ends', ellipsoid: true, selected: -1, rpyOrder: 'zyx',
  // state: the core's robot.state(q) of the last frame drawn; lastT: its pose, lastScene: its
  // drawing (draw.js buildScene's items) (kept for the tests
  // and the console); base, tool: the robot's base and tool transforms (column-major).
  target: null, ikPositionOnly: false, state: null, lastT: null, lastScene: null, base: null, tool: null, size: 1, shownFrames: new Set(),
  timings: [], firstDrawMs: null,
};
window.__armature = app; // for the browser tests and for curious students in the console
app.renderNow = () => renderNow();

let view, table, joints, transforms, pose, jacobian, ik, embedDialog, motion;
const undoHistory = createHistory();
let restoring = false; // true while undo / redo puts a stored state back (that is not a new edit)
let renderQueued = false;
let urlTimer = 0;

/**
 * The message bar under the header, for what concerns the whole page (a link that could not be
 * used, a page that could not start or draw); it stays in view while the page scrolls. Messages
 * about one control are shown beside that control instead.
 */
function showMessage(text) {
  const m = $('message');
  m.hidden = !text;
  // values echoed inside are clipped where they are quoted; this is the backstop for the whole
  $('message-text').textContent = clip(text || '', 4000);
}

/** True for an arm whose joint axes are all vertical and offsets in the plane (planar 2R, 3R). */
function isPlanar(desc) {
  return desc.links.every((l) => l.joint === 'R' && Math.abs(Math.sin(l.alpha)) < 1e-12 && l.d === 0);
}

/**
 * Makes `desc` the robot (through the core). Returns null, or the core's error message (the
 * previous robot then stays). Options: q (joint values), atConfiguration (without q: start at the
 * arm's own named configuration, startConfiguration), presetName, keepTable, resetView (fit
 * the camera anew), fitView (fit the camera to the arm, keeping the view's angles), edit: { label,
 * group } naming the edit for undo (see history.js), urdf: the URDF record `desc` is derived from
 * (without it the arm is an ordinary DH robot: editing a URDF robot's cell makes it one).
 */
app.applyDescription = function applyDescription(desc, opts = {}) {
  const count = Array.isArray(desc?.links) ? desc.links.length : 0;
  if (count > MAX_PAGE_LINKS) return `links: ${count} links; this page shows at most ${MAX_PAGE_LINKS} (the library itself takes up to 1000)`;
  let robot;
  try {
    robot = new core.Robot(desc);
  } catch (e) {
    return e.message;
  }
  const old = app.robot;
  app.robot = robot;
  old?.free();
  app.desc = robot.description();
  app.base = robot.base();
  app.tool = robot.tool();
  app.presetName = opts.presetName ?? null;
  app.urdf = opts.urdf ?? null;
  const n = robot.dof;
  // a URDF robot is drawn through its own joint origins (draw.js skeletonOf)
  const skeleton = app.urdf?.skeleton?.[app.desc.convention];
  app.skeleton = skeleton?.joints.length === n ? skeleton : null;
  let q = opts.q ? Float64Array.from(opts.q) : opts.atConfiguration ? startConfiguration(robot) : Float64Array.from(app.q);
  if (q.length !== n) { const r = new Float64Array(n); r.set(q.subarray(0, Math.min(n, q.length))); q = r; }
  app.q = q;
  app.size = armSize(app.desc, app.tool, app.skeleton);
  app.planar = isPlanar(app.desc);
  if (app.selected >= n) app.selected = -1;
  for (const k of app.shownFrames) if (k > n) app.shownFrames.delete(k);
  if (!opts.keepTable) table.render();
  syncConventionControls();
  joints.render();
  transforms.rebuild(app.desc);
  jacobian.rebuild(app.desc);
  app.target = null;
  if (opts.resetView || !app.cam) resetCamera(opts.mode);
  // (an edit that takes the arm out of the view, a₁ = 3 on the planar 2R, refits it too)
  else if (opts.fitView || !armInView()) resetCamera(app.cam.mode, { keepAngles: true });
  $('robot-name').textContent = `— ${shownName()}${app.urdf ? ' · URDF skeleton (meshes are not drawn)' : ''}`;
  syncUrdfNote();
  $('bar-robot-name').textContent = shownName();
  renderNow();
  ik.render();
  motion.render();
  scheduleUrl();
  commitEdit(opts.edit);
  return null;
};

/** Records the state an edit produced, for undo (not while undo itself restores one). */
function commitEdit(edit = {}) {
  if (restoring || !app.robot) return;
  undoHistory.commit(snapshotOf(app), edit.label ?? 'edit', edit.group ?? null);
  syncHistoryButtons();
}

const historyLabels = { undo: undefined, redo: undefined }; // what the buttons say now (a slider drag commits every frame)
function syncHistoryButtons() {
  const next = undoHistory.next();
  for (const [id, label, verb] of [['undo', next.undo, 'Undo'], ['redo', next.redo, 'Redo']]) {
    if (historyLabels[id] === label) continue;
    historyLabels[id] = label;
    const b = $(id);
    // aria-disabled, not disabled: the button stays in the Tab order and says why it does nothing
    b.setAttribute('aria-disabled', String(label === null));
    b.title = label === null ? `Nothing to ${verb.toLowerCase()}` : `${verb}: ${label} (${id === 'undo' ? 'Ctrl+Z' : 'Ctrl+Shift+Z or Ctrl+Y'})`;
  }
}

/** Puts a stored state back: its description, preset and q (undo and redo). */
function restoreState(state) {
  const desc = JSON.parse(state.desc);
  const robotChanged = state.presetName !== app.presetName || desc.links.length !== app.desc.links.length || (state.urdf && app.urdf && state.urdf !== app.urdf);
  restoring = true;
  try {
    table.reset();
    const err = app.applyDescription(desc, { q: state.q, presetName: state.presetName ?? undefined, urdf: state.urdf ?? undefined, resetView: robotChanged });
    if (err) showMessage(`Could not restore this step: ${err}`);
    $('preset').value = app.presetName ?? '';
  } finally {
    restoring = false;
  }
}

function undo() {
  const step = undoHistory.undo();
  if (!step) return;
  restoreState(step.state);
  conventionNote(''); // it spoke of the step undone ("Converted to modified DH: ...")
  $('history-msg').textContent = `Undone: ${step.label}`;
  syncHistoryButtons();
}
function redo() {
  const step = undoHistory.redo();
  if (!step) return;
  restoreState(step.state);
  conventionNote('');
  $('history-msg').textContent = `Redone: ${step.label}`;
  syncHistoryButtons();
}
app.undo = undo;
app.redo = redo;

/** True for a field with its own text undo (the browser's Ctrl+Z applies there, not the page's). */
function hasOwnUndo(el) {
  if (!el) return false;
  if (el.isContentEditable || el.tagName === 'TEXTAREA') return true;
  return el.tagName === 'INPUT' && ['text', 'number', 'search', 'url', 'email', 'tel', 'password'].includes(el.type);
}

/**
 * Fits the camera to the arm as it stands now (the box around its frames and tool). `keepAngles`
 * keeps the spatial view's yaw and pitch (a refit), otherwise the view starts from its defaults.
 */
function resetCamera(mode, { keepAngles = false } = {}) {
  const m = mode ?? (app.planar ? 'xy' : '3d');
  // Fit the arm as it stands now: the box around its frames (a URDF robot's joints) and tool.
  const pts = armPoints(app.robot.state(app.q), app.skeleton);
  const lo = [0, 1, 2].map((i) => Math.min(...pts.map((p) => p[i])));
  const hi = [0, 1, 2].map((i) => Math.max(...pts.map((p) => p[i])));
  const centre = lo.map((l, i) => (l + hi[i]) / 2);
  const radius = Math.max(Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 2, 0.35 * app.size) * 1.1;
  const start = keepAngles && app.cam ? { ...app.cam, mode: m } : defaultCamera(m, app.size, centre);
  app.cam = { ...start, target: centre, dist: view.fitDistance(radius) };
  $('view-mode').value = m;
}

/** True when every frame origin and the tool project inside the canvas, and the arm is not a speck (under 2% of the canvas: a camera fitted to a degenerate size). */
function armInView() {
  const [w, h] = view.size();
  const P = projector(app.cam, w, h);
  const pts = armPoints(app.robot.state(app.q), app.skeleton);
  const xy = pts.map((p) => P.project(p));
  const extent = Math.max(Math.max(...xy.map((p) => p[0])) - Math.min(...xy.map((p) => p[0])), Math.max(...xy.map((p) => p[1])) - Math.min(...xy.map((p) => p[1])));
  const speck = pts.length > 1 && extent < 0.02 * Math.min(w, h) && app.size > 0;
  return !speck && xy.every(([x, y]) => x >= 0 && x <= w && y >= 0 && y <= h);
}
/** After the canvas changed size (a window resize, a rotated phone): refit if the arm left the view. */
app.onViewResize = function onViewResize() {
  if (!app.robot || !app.cam || armInView()) return;
  resetCamera(app.cam.mode, { keepAngles: true });
  app.requestRender();
  scheduleUrl();
};

/**
 * Where an arm loaded whole (a preset, a JSON import) starts: its named configuration qn, qr or
 * qz, else its first one, else zeros.
 */
function startConfiguration(robot) {
  const c = robot.configurations();
  return Float64Array.from(c.qn ?? c.qr ?? c.qz ?? Object.values(c)[0] ?? new Float64Array(robot.dof));
}

function loadPreset(name, opts = {}) {
  const robot = core.Robot.preset(name);
  const desc = robot.description();
  robot.free();
  table.reset();
  app.selected = -1;
  if (!opts.keepShown) app.shownFrames = new Set();
  const err = app.applyDescription(desc, { q: opts.q, atConfiguration: true, presetName: name, resetView: true, edit: opts.edit ?? { label: `robot ${PRESET_LABELS[name] ?? name}` } });
  if (err) throw new Error(err);
  $('preset').value = name;
}

function syncConventionControls() {
  const c = app.desc.convention;
  for (const r of document.querySelectorAll('input[name=convention]')) r.checked = r.value === c;
  const other = c === 'standard' ? 'modified' : 'standard';
  $('convert').textContent = `Convert to ${other} DH (same arm, same pose)`;
  $('formula').textContent = FORMULA[c];
  if (!app.presetName) $('preset').value = '';
  // a URDF robot's switch shows its table derived in the other convention (the same arm)
  $('convention-group').querySelector('legend').textContent = app.urdf ? 'Convention (the URDF chain derived in either: the same arm)' : 'Convention (reinterprets the numbers)';
  const custom = $('preset').querySelector('option[value=""]');
  // an arm from a description that is no edited preset (a #desc= link, a URDF's derived table
  // in an embed) is named, not called edited
  const named = !app.urdf && app.desc.name && !isPresetName(app.desc.name);
  if (custom) custom.textContent = app.urdf ? `(URDF: ${clip(app.urdf.robotName, 40)})` : named ? `(${clip(robotName(app.desc.name), 40)})` : '(edited arm)';
}

app.setQ = function setQ(q, opts = {}) {
  motion.stop();
  app.q = Float64Array.from(q);
  // moved by hand (slider, field, named configuration): the last IK report and branches are stale
  if (!opts.keepTarget) { app.target = null; ik.clear(); }
  // a jump (a named configuration) that takes the arm out of the view refits it (the Puma's qr
  // had put its wrist off the top); a slider's drag keeps the camera still
  if (opts.fitIfOutside && app.cam && !armInView()) resetCamera(app.cam.mode, { keepAngles: true });
  app.requestRender();
  scheduleUrl();
  commitEdit(opts.edit ?? { label: 'joint values' });
};
/** Draws q without recording an undo step (the Motion panel's frames; see motion.js). */
app.showQ = function showQ(q) { app.q = Float64Array.from(q); app.requestRender(); scheduleUrl(); };
/** Records the current state as one undo step named `label` (the end of a motion). */
app.commit = (label) => commitEdit({ label });
app.setCam = function setCam(cam) { app.cam = cam; app.requestRender(); scheduleUrl(); };
app.select = function select(i) {
  if (app.selected === i) return;
  app.selected = i;
  table.select(i);
  app.requestRender();
  scheduleUrl();
};
app.showFrame = function showFrame(k, on) {
  if (on) app.shownFrames.add(k); else app.shownFrames.delete(k);
  app.requestRender();
  scheduleUrl();
};
/** What IK solves for: the whole pose, or x, y, φ for a planar arm, or the position only. */
app.ikMode = function ikMode() {
  if (app.ikPositionOnly) return 'position';
  if (app.robot.dof >= 6) return 'pose';
  return app.planar && app.robot.dof >= 3 ? 'planar' : 'position';
};
app.setRpyOrder = function setRpyOrder(o) { app.rpyOrder = o; ik.render(); app.requestRender(); scheduleUrl(); };

// IK target: shown at the tool until dragged; red when the solver cannot reach it.
app.targetPoint = () => (app.target ? app.target.p : app.state ? Array.from(app.state.position) : null);
let targetMoves = 0; // numbers each drag (or run of key presses), one undo step each
app.startTargetDrag = () => {
  targetMoves += 1;
  app.target = { p: Array.from(app.state.position), R: app.state.rotation, reachable: true };
};
app.dragTarget = (p) => {
  app.target.p = p;
  ik.targetMoved(app.target.R, p);
  solveAndShow(core.transformFromParts(app.target.R, p), false, true, { label: 'IK target drag', group: `ik-drag-${targetMoves}` });
};
/** Moves the IK target by `dp` (metres, world frame) and solves: the keyboard's drag. */
app.nudgeTarget = (dp) => {
  if (!app.target) app.target = { p: Array.from(app.state.position), R: app.state.rotation, reachable: true };
  const p = app.target.p.map((x, i) => x + dp[i]);
  app.target.p = p;
  ik.targetMoved(app.target.R, p);
  // each press is a new target: its solutions listed at once (a drag lists them when it ends)
  solveAndShow(core.transformFromParts(app.target.R, p), true, true, { label: 'IK target moved by keys', group: 'ik-keys' });
};
app.endTargetDrag = () => { if (app.target?.reachable) ik.branches(app.lastT); };
/** Solves for the tool pose with rotation `R` (9, column-major) at position `p` (3). */
app.solveTarget = (R, p) => {
  app.target = { p: Array.from(p), R: Float64Array.from(R), reachable: true };
  solveAndShow(core.transformFromParts(R, p), true, false, { label: 'IK solve' });
};

function solveAndShow(Tt, listBranches, interactive, edit) {
  const r = solveIk(app, Tt, app.ikMode(), interactive);
  app.target.reachable = !!r.success;
  app.target.reason = r.reason;
  app.target.status = r.status;
  app.target.residual = r.residual;
  // revolute joints without limits shown in (-180°, 180°], as their sliders are
  if (r.success) app.q = wrapToRange(r.q, app.desc.links);
  ik.report(r);
  app.requestRender();
  scheduleUrl();
  if (r.success) commitEdit(edit);
  if (listBranches) ik.branches(Tt, r.success);
}

app.requestRender = function requestRender() {
  if (renderQueued) return;
  renderQueued = true;
  requestAnimationFrame(() => { renderQueued = false; renderNow(); });
};

/** One frame: kinematics from the core, the drawing, the panels; times each part. */
function renderNow() {
  if (!app.robot || !view) return;
  try {
    renderFrame();
  } catch (e) {
    // Never leave a half-drawn page without saying why (the state itself is kept).
    showMessage(`Could not draw this state: ${e.message}`);
  }
}

let canvasLabel = '';
function renderFrame() {
  const t0 = performance.now();
  const s = app.robot.state(app.q);
  app.state = s;
  app.lastT = s.pose;
  const t1 = performance.now();
  const [w, h] = view.size();
  const target = app.target ? { p: app.target.p, reachable: app.target.reachable } : { p: s.position, reachable: true };
  const items = buildScene(s, app.desc, app.q, { frames: app.frames, shown: app.shownFrames, selected: app.selected, ellipsoid: app.ellipsoid ? s.ellipsoid : null, ellipsoidScale: 0.25, target, size: app.size, skeleton: app.skeleton });
  app.lastScene = items;
  view.gridFor(app.cam, app.size, drawGrid);
  drawScene(view.ctx, w, h, app.cam, items);
  const t2 = performance.now();
  joints.update();
  transforms.update({ A: s.links, frames: s.frames, T: s.pose, base: app.base, tool: app.tool });
  pose.update(s, core, app.units);
  jacobian.update(s.jacobian, s.singularity);
  motion.update(s.jacobian);
  viewStatus(s.singularity);
  const [x, y, z] = s.position;
  const label = `${shownName()}, ${app.cam.mode === '3d' ? 'spatial view' : `planar ${app.cam.mode.toUpperCase()} view`}; tool at x ${x.toFixed(3)}, y ${y.toFixed(3)}, z ${z.toFixed(3)} m${app.target && !app.target.reachable ? '; IK target out of reach' : ''}`;
  if (label !== canvasLabel) { canvasLabel = label; $('canvas').setAttribute('aria-label', label); }
  const t3 = performance.now();
  app.timings.push({ kinematics: t1 - t0, draw: t2 - t1, panels: t3 - t2, total: t3 - t0 });
  if (app.timings.length > 600) app.timings.splice(0, 300);
  if (app.firstDrawMs === null) { app.firstDrawMs = t2; performance.mark('armature-first-draw'); }
}

/**
 * A one-line status over the canvas (so an embedded view alone still says what is wrong): one
 * plain sentence, and the solver's or the singularity report's detail behind "Details".
 */
function viewStatus(sing) {
  const failed = app.target && !app.target.reachable;
  let text = '', why = '';
  if (failed) { text = `✖ ${unreachedSentence(app.target.status, app.target.residual)}`; why = app.target.reason ?? ''; }
  else if (sing.singular) { text = '⚠ Singular: the tool cannot move in every direction here.'; why = sing.causes.length ? sing.causes.join('. ') : `rank ${sing.rank} of ${sing.full}`; }
  const el = $('view-status');
  if ($('view-status-text').textContent !== text) {
    $('view-status-text').textContent = text;
    el.hidden = !text;
    el.className = `view-status${failed ? ' fail' : ''}`;
  }
  if ($('view-status-why').textContent !== why) {
    $('view-status-why').textContent = why;
    $('view-status-details').hidden = !why;
  }
}

function scheduleUrl() {
  clearTimeout(urlTimer);
  urlTimer = setTimeout(writeUrl, 250);
}
function writeUrl() {
  if (!app.robot) return;
  const frag = encodeState(app);
  history.replaceState(null, '', `${location.pathname}${location.search}#${frag}`);
  $('open-full').href = `${location.pathname}#${frag}`;
}

let linkLoads = 0; // numbers the links applied, so that a slow URDF fetch cannot undo a later link

/**
 * Applies a link's fragment; on any problem keeps the arm on screen (or, at start, shows the
 * default) and says why. A `urdf=` link fetches its file first (the returned promise settles once
 * the arm is shown or refused).
 */
async function loadFromFragment(fragment) {
  const token = ++linkLoads;
  let s;
  // the settings a failed link must not leave half-changed when an arm is already on screen
  const keep = app.robot && { units: app.units, frames: app.frames, ellipsoid: app.ellipsoid, rpyOrder: app.rpyOrder, shownFrames: app.shownFrames };
  try {
    s = decodeState(fragment);
    if (!s) { loadPreset(DEFAULT_PRESET); return; }
    if (s.units) app.units = s.units;
    if (s.frames) app.frames = s.frames;
    if (s.ellipsoid !== undefined) app.ellipsoid = s.ellipsoid;
    if (s.rpyOrder) app.rpyOrder = s.rpyOrder;
    app.shownFrames = new Set(s.shown ?? []);
    syncSettingControls();
    if (s.presetName) {
      if (!core.Robot.presets().includes(s.presetName)) throw new Error(`robot: unknown preset "${clip(s.presetName)}"`);
      if (s.q && s.q.length !== core.Robot.preset(s.presetName).dof) throw new Error(`q: ${s.q.length} values for a ${s.presetName} arm`);
      loadPreset(s.presetName, { q: s.q, keepShown: true, edit: { label: 'link' } });
    } else if (s.urdf) {
      const text = await fetchUrdf(s.urdf.url);
      if (token !== linkLoads) return; // a later link took over while this one was fetched
      let meta;
      try { meta = readUrdf(core, text, { source: { url: s.urdf.url }, base: s.urdf.base, tip: s.urdf.tip }); } catch (e) { throw new Error(`urdf: ${clip(fileNameOfUrl(s.urdf.url), 80)}: ${e.message}`); }
      const desc = meta.derived[s.urdf.convention ?? 'standard'];
      if (s.q && s.q.length !== desc.links.length) throw new Error(`q: ${s.q.length} values for a ${desc.links.length}-joint URDF chain`);
      table.reset();
      const err = app.applyDescription(desc, { q: s.q ?? meta.start?.q ?? startingQ(desc), urdf: meta, resetView: true, mode: s.cam?.mode ?? s.mode, edit: { label: 'link' } });
      if (err) throw new Error(`urdf: ${err}`);
      clearUrdfMessages();
    } else {
      table.reset();
      const n = s.desc && Array.isArray(s.desc.links) ? s.desc.links.length : 0;
      if (s.q && s.q.length !== n) throw new Error(`q: ${s.q.length} values for a ${n}-link arm`);
      const err = app.applyDescription(s.desc, { q: s.q, resetView: true, mode: s.cam?.mode ?? s.mode, edit: { label: 'link' } });
      if (err) throw new Error(`desc: ${err}`);
    }
    if (s.cam) { app.cam = s.cam; $('view-mode').value = s.cam.mode; }
    else if (s.mode && s.mode !== app.cam.mode) { resetCamera(s.mode); }
    if (s.selected !== undefined && s.selected < app.robot.dof) { app.selected = s.selected; table.render(); }
    app.requestRender();
  } catch (e) {
    if (token !== linkLoads) return;
    const why = clip(e.message, 300);
    if (keep) {
      // a link pasted over a working arm: the arm on screen stays
      Object.assign(app, keep);
      syncSettingControls();
      writeUrl(); // the address bar shows the arm on screen again, not the refused link
      showMessage(`This link's state could not be used (${why}); the arm on screen is unchanged.`);
      app.requestRender();
      return;
    }
    showMessage(`This link's state could not be used (${why}); showing the default ${PRESET_LABELS[DEFAULT_PRESET]} at qn instead.`);
    app.units = 'deg'; app.frames = 'ends'; app.ellipsoid = true; app.rpyOrder = 'zyx'; app.selected = -1;
    syncSettingControls();
    loadPreset(DEFAULT_PRESET);
  }
}

function syncSettingControls() {
  for (const r of document.querySelectorAll('input[name=units]')) r.checked = r.value === app.units;
  $('frames-shown').value = app.frames;
  $('show-ellipsoid').checked = app.ellipsoid;
}

function wireControls() {
  const sel = $('preset');
  const custom = document.createElement('option');
  custom.value = '';
  custom.textContent = '(edited arm)';
  custom.disabled = true;
  sel.appendChild(custom);
  for (const name of core.Robot.presets()) {
    const o = document.createElement('option');
    o.value = name;
    o.textContent = PRESET_LABELS[name] ?? name;
    sel.appendChild(o);
  }
  sel.addEventListener('change', () => { if (sel.value) { showMessage(''); conventionNote(''); loadPreset(sel.value); } });
  for (const r of document.querySelectorAll('input[name=units]')) {
    r.addEventListener('change', () => { app.units = r.value; table.render(); joints.render(); ik.render(); motion.render(); app.requestRender(); scheduleUrl(); });
  }
  for (const r of document.querySelectorAll('input[name=convention]')) {
    r.addEventListener('change', () => {
      if (app.urdf) { showDerived(r.value); return; }
      const desc = structuredClone(app.desc);
      desc.convention = r.value;
      table.reset();
      // the same numbers make a different arm, which can stand outside the old view: refit
      const err = app.applyDescription(desc, { fitView: true, edit: { label: `convention ${r.value}` } });
      if (err) syncConventionControls();
      conventionNote(err ? `${sentence(err)} The arm is unchanged.` : `The same numbers read as ${r.value} DH: a different arm (the tool moved). To keep the arm and re-express it, use "Convert" instead.`, Boolean(err));
    });
  }
  $('convert').addEventListener('click', () => {
    const other = app.desc.convention === 'standard' ? 'modified' : 'standard';
    if (app.urdf) { showDerived(other); return; }
    let converted;
    try { converted = app.robot.converted(other); } catch (e) { conventionNote(`${sentence(e.message)} The arm is unchanged.`, true); return; }
    const desc = converted.description();
    converted.free();
    table.reset();
    const err = app.applyDescription(desc, { edit: { label: `convert to ${other} DH` } });
    conventionNote(err ? `${sentence(err)} The arm is unchanged.` : `Converted to ${other} DH: the same arm, the same tool pose; the joint frames in between moved, and leftover factors went into the ${other === 'modified' ? 'tool' : 'base'} transform.`, Boolean(err));
  });
  $('view-mode').addEventListener('change', () => { resetCamera($('view-mode').value); app.requestRender(); scheduleUrl(); });
  $('view-reset').addEventListener('click', () => { resetCamera(app.cam.mode); app.requestRender(); scheduleUrl(); });
  $('frames-shown').addEventListener('change', () => { app.frames = $('frames-shown').value; app.requestRender(); scheduleUrl(); });
  $('show-ellipsoid').addEventListener('change', () => { app.ellipsoid = $('show-ellipsoid').checked; app.requestRender(); scheduleUrl(); });
  $('ellipsoid-note').textContent = 'Manipulability (velocity) ellipsoid, translational part (purple): the tool speeds {J_v q̇ : |q̇| = 1}, drawn at 0.25 m per m/s.';
  $('share').addEventListener('click', async () => {
    writeUrl();
    const note = $('share-msg');
    try { await navigator.clipboard.writeText(location.href); note.textContent = 'Link copied: it reproduces this arm, pose and view.'; } catch { note.textContent = 'Copy the address from the address bar: it reproduces this arm.'; }
    clearTimeout(note.timer);
    note.timer = setTimeout(() => { note.textContent = ''; }, 6000);
  });
  $('embed-code').addEventListener('click', () => { writeUrl(); embedDialog.open(); });
  wireUrdfControls();
  $('json-export').addEventListener('click', () => { $('json-text').value = descriptionJson(app.desc); });
  $('json-download').addEventListener('click', () => {
    const blob = new Blob([descriptionJson(app.desc)], { type: 'application/json' });
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = `${robotName(app.desc.name).replace(/[^a-z0-9]+/gi, '_')}.json`;
    a.click();
    URL.revokeObjectURL(a.href);
  });
  $('json-import').addEventListener('click', () => {
    const box = $('json-error');
    let desc;
    try { desc = JSON.parse($('json-text').value); } catch (e) { box.hidden = false; box.textContent = `Not valid JSON: ${e.message}`; $('json-text').setAttribute('aria-invalid', 'true'); return; }
    table.reset();
    // the imported arm starts at its own named configuration, as a preset does (it had kept the
    // last arm's joint values, joint by joint)
    const err = app.applyDescription(desc, { atConfiguration: true, resetView: true, edit: { label: 'JSON import' } });
    box.hidden = !err;
    box.textContent = err ? `${sentence(clip(err, 300))} The arm is unchanged.` : '';
    if (err) $('json-text').setAttribute('aria-invalid', 'true'); else $('json-text').removeAttribute('aria-invalid');
  });
  $('message-close').addEventListener('click', () => showMessage(''));
  window.addEventListener('hashchange', () => {
    // a panel link (#panel-ik) is not a state: the links themselves move the focus (below)
    if (/^panel-/.test(location.hash.slice(1))) return;
    showMessage('');
    loadFromFragment(location.hash.slice(1));
  });
  // the panel links: focus the panel (so the next Tab is inside it) without touching the state in the URL
  for (const a of document.querySelectorAll('#panel-nav a[href^="#panel-"]')) {
    a.addEventListener('click', (e) => {
      const target = $(a.getAttribute('href').slice(1));
      if (!target || target.hidden) return;
      e.preventDefault();
      target.focus();
    });
  }
  $('undo').addEventListener('click', undo);
  $('redo').addEventListener('click', redo);
  document.addEventListener('keydown', (e) => {
    if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
    const key = e.key.toLowerCase();
    const wantsUndo = key === 'z' && !e.shiftKey;
    const wantsRedo = (key === 'z' && e.shiftKey) || (key === 'y' && !e.shiftKey);
    if (!wantsUndo && !wantsRedo) return;
    if (hasOwnUndo(e.target)) return; // the field's own text undo
    e.preventDefault();
    if (wantsUndo) undo(); else redo();
  });
}

/** The note beside the convention controls (what a switch or a conversion did, or why not). */
function conventionNote(text, isError = false) {
  const el = $('convention-msg');
  el.hidden = !text;
  el.textContent = text;
  el.classList.toggle('error', isError);
}

// --- URDF robots: loading (file picker, drop onto the view, paste, #urdf= links) and the note ---

/** A function that shows `text` in the inline message `id` (hidden when empty). */
const inlineMessage = (id, textId = id) => (text) => {
  $(id).hidden = !text;
  $(textId).textContent = text ? clip(text, 600) : '';
};
const sayHeader = inlineMessage('urdf-msg');
const sayView = inlineMessage('drop-msg', 'drop-msg-text');
const sayDialog = inlineMessage('urdf-paste-msg');
function clearUrdfMessages() { sayHeader(''); sayView(''); sayDialog(''); }

/** The text of a URDF at `url` (relative to the page); throws an Error that says why not. */
async function fetchUrdf(url) {
  let response;
  try {
    response = await fetch(new URL(url, document.baseURI));
  } catch (e) {
    if (isDataAddress(url)) throw new Error(`urdf: the link's URDF text is damaged (${e.message}: a data: address needs base64 after its comma)`);
    throw new Error(`urdf: could not fetch "${clip(url, 120)}" (${e.message}; a file on another site must allow this page by CORS)`);
  }
  if (!response.ok) throw new Error(`urdf: could not fetch "${clip(url, 120)}" (HTTP ${response.status})`);
  const size = Number(response.headers.get('content-length'));
  if (size > MAX_URDF_FILE_BYTES) throw new Error(`urdf: "${clip(url, 120)}" is ${(size / 1048576).toFixed(1)} MB, too big for a URDF`);
  return response.text();
}

/**
 * Shows the URDF record `meta` (urdf.js readUrdf) as the arm, through its derived table in
 * `convention` (default: the page's current one). Returns true, or says why not with `say`.
 */
function applyUrdf(meta, say, { convention, q, edit } = {}) {
  const desc = meta.derived[convention ?? app.desc?.convention ?? 'standard'];
  const previous = { selected: app.selected, shownFrames: app.shownFrames };
  table.reset();
  app.selected = -1;
  app.shownFrames = new Set();
  const err = app.applyDescription(desc, { q: q ?? meta.start?.q ?? startingQ(desc), urdf: meta, resetView: true, edit: edit ?? { label: `URDF ${meta.fileName}` } });
  if (err) {
    Object.assign(app, previous);
    say(`Could not show ${meta.fileName}: ${sentence(clip(err, 300))} The arm on screen is unchanged.`);
    return false;
  }
  clearUrdfMessages();
  showMessage('');
  conventionNote('');
  return true;
}

/** Reads URDF `text` (from a file called `fileName`, or pasted) and shows it; a problem is said by `say`, the arm stays. */
function loadUrdfText(text, fileName, say) {
  let meta;
  try {
    meta = readUrdf(core, text, { source: { fileName } });
  } catch (e) {
    say(`Could not load ${clip(fileName, 80)}: ${sentence(clip(e.message, 300))} The arm on screen is unchanged.`);
    return false;
  }
  return applyUrdf(meta, say);
}

/** Reads a File (picked or dropped) and shows it; a problem is said by `say`, the arm stays. */
async function loadUrdfFile(file, say) {
  if (file.size > MAX_URDF_FILE_BYTES) {
    say(`Could not load ${clip(file.name, 80)}: it is ${(file.size / 1048576).toFixed(1)} MB, too big for a URDF (the library reads at most 8 388 608 characters). The arm on screen is unchanged.`);
    return false;
  }
  let text;
  try { text = await file.text(); } catch (e) { say(`Could not read ${clip(file.name, 80)}: ${e.message}. The arm on screen is unchanged.`); return false; }
  return loadUrdfText(text, file.name, say);
}

/** A URDF robot's table in the other convention: its derived table there (the same arm), not the same numbers reread. */
function showDerived(convention) {
  table.reset();
  const err = app.applyDescription(app.urdf.derived[convention], { urdf: app.urdf, q: app.q, edit: { label: `derived table in ${convention} DH` } });
  if (err) syncConventionControls();
  conventionNote(err ? `${sentence(err)} The arm is unchanged.` : `The URDF chain's table derived in ${convention} DH: the same arm and the same tool pose for every q (the joint frames in between differ).`, Boolean(err));
}

/** The "derived from URDF" note above the DH table (with the tip chooser), the table's mark and the Copy link note. */
function syncUrdfNote() {
  const u = app.urdf;
  const note = $('urdf-note');
  const hadFocus = document.activeElement?.id === 'urdf-tip';
  note.hidden = !u;
  note.textContent = '';
  $('dh').classList.toggle('derived', Boolean(u));
  $('dh').querySelector('caption').textContent = u ? `DH parameters derived from the URDF ${u.fileName}, one row per joint` : 'DH parameters, one row per link';
  $('share-note').hidden = !u || Boolean(u.address);
  if (!u) return;
  const head = document.createElement('p');
  const strong = document.createElement('strong');
  strong.textContent = 'Derived from URDF: ';
  const where = !u.source.url ? `file ${clip(u.fileName, 80)}` : isDataAddress(u.source.url) ? `${clip(u.fileName, 80)}, carried in the link` : `loaded from ${clip(u.source.url, 120)}`;
  head.append(strong, `${clip(u.robotName, 80)} (${where}). The chain from ${clip(u.root ?? 'the root link', 60)} to ${clip(u.tip ?? 'its tip', 60)}, ${u.jointNames.length} joints (${u.jointNames.map((n) => clip(n, 30)).join(', ')}), re-expressed as a ${app.desc.convention} DH table (the library's dhDescription): the same tool pose for every q. Meshes and visuals are not drawn: the view shows the skeleton.`);
  note.appendChild(head);
  /** Appends a paragraph of `text` to the note. */
  const paragraph = (text, className = '') => {
    const p = document.createElement('p');
    p.className = className;
    p.textContent = text;
    note.appendChild(p);
  };
  // joints whose <limit> gives no range (the URDF default for a missing lower and upper is 0, as
  // the minitaur's knees have it): their sliders cannot move until the table's limits are set
  const stuck = app.desc.links.map((l, i) => (l.qlim && l.qlim[0] === l.qlim[1] ? u.jointNames[i] : null)).filter(Boolean);
  if (stuck.length) {
    paragraph(`${stuck.length === 1 ? 'Joint' : 'Joints'} ${stuck.slice(0, 6).map((n) => clip(n, 40)).join(', ')}${stuck.length > 6 ? ` and ${stuck.length - 6} more` : ''} ${stuck.length === 1 ? 'has' : 'have'} no range: lower = upper in the file (URDF reads a <limit> without lower and upper as 0 and 0). Set q min and q max in the table to move ${stuck.length === 1 ? 'it' : 'them'}.`, 'warn');
  }
  const startNote = startSentence(u);
  if (startNote) paragraph(startNote);
  const far = farDhFrame();
  if (far) {
    const axes = far.pairs.slice(0, 3).map(([i, deg]) => `axes ${i} and ${i + 1} are ${deg.toPrecision(2)}° from parallel`).join(', ');
    const frames = far.frames.length === 1 ? `DH frame ${far.frames[0]} lies` : `DH frames ${far.frames.slice(0, -1).join(', ')} and ${far.frames.at(-1)} lie up to`;
    paragraph(`${frames} ${far.distance < 100 ? far.distance.toPrecision(3) : Math.round(far.distance)} m from the links${axes ? `: ${axes}` : ''}. The DH rules put each frame where the common normal of two consecutive axes meets them, and almost parallel axes have theirs far off (a file that writes pi/2 as 1.5708 makes such axes). The view draws the links through the URDF's joint origins; ${far.frames.length === 1 ? 'that frame\'s triad lies' : 'those frames\' triads (and the DH paths of their rows) lie'} out of view.`, 'warn');
  }
  if (u.links.length > 1) {
    const p = document.createElement('p');
    const label = document.createElement('label');
    label.textContent = 'Tip link (the chain ends here) ';
    const sel = document.createElement('select');
    sel.id = 'urdf-tip';
    const leafNames = new Set(u.leaves.map((l) => l.name));
    const groups = [['leaves', u.leaves], ['other links', u.links.filter((l) => !leafNames.has(l.name))]];
    for (const [name, links] of groups) {
      if (!links.length) continue;
      const g = document.createElement('optgroup');
      g.label = name;
      for (const l of links) {
        const o = document.createElement('option');
        o.value = l.name;
        o.textContent = `${clip(l.name, 60)} (${l.movable} joint${l.movable === 1 ? '' : 's'})`;
        g.appendChild(o);
      }
      sel.appendChild(g);
    }
    sel.value = u.tip ?? '';
    const msg = document.createElement('span');
    msg.id = 'urdf-tip-msg';
    msg.className = 'cell-msg';
    msg.hidden = true;
    sel.setAttribute('aria-describedby', msg.id);
    sel.addEventListener('change', () => chooseTip(sel.value));
    label.appendChild(sel);
    p.append(label, ' ', msg);
    const why = { branch: 'the chain ends where the tree branches', hand: 'the chain ends at the hand that carries the fingers', longest: 'the longest chain' };
    if (u.leaves.length > 1) p.append(` ${u.leaves.length} leaves; ${u.tipChosen ? 'chosen' : (why[u.tipRule] ?? why.branch)}.`);
    note.appendChild(p);
    if (hadFocus) sel.focus();
  }
  const edit = document.createElement('p');
  edit.className = 'muted';
  edit.textContent = 'Editing a cell makes it an ordinary DH robot (Undo brings the URDF robot back).';
  note.appendChild(edit);
}

/** What the URDF note says of where the robot `u` started (urdf.js startOf), or '' for q = 0. */
function startSentence(u) {
  const start = u.start;
  if (!start) return '';
  const name = (i) => `${i + 1} (${clip(u.jointNames[i] ?? '', 30)})`;
  const outside = start.outside.length
    ? `${start.outside.length === 1 ? 'Joint' : 'Joints'} ${start.outside.map(name).join(', ')} ${start.outside.length === 1 ? 'starts' : 'start'} at the middle of ${start.outside.length === 1 ? 'its range: 0 is outside it' : 'their ranges: 0 is outside them'}. `
    : '';
  const zero = start.outside.length ? 'At q = 0 (or the middle of a range without 0)' : 'At q = 0';
  const cause = start.cause ? `: ${start.cause}` : '';
  switch (start.rule) {
    case 'middle': return `${outside}It starts with each joint at the middle of its range, where the arm is not singular. ${zero} it is${cause}.`;
    case 'offset': return `${outside}It starts with each joint off the middle of its range by an eighth of it (at most 30°), where the arm is not singular. ${zero} and at the middle of the ranges it is${cause}.`;
    case 'singular': return `${outside}The arm is singular where it starts, as at the middle of its joints' ranges and off it${cause}.`;
    default: return outside.trim();
  }
}

/**
 * For a URDF robot drawn through its joint origins: the DH frames more than five arm sizes from
 * them and the tool, as { frames: their numbers, distance: the farthest one's (metres), pairs:
 * [[i, degrees]]: the consecutive axes i and i + 1 that are almost but not exactly parallel
 * (under 0.06°) }; null when there are none.
 */
function farDhFrame() {
  if (!app.skeleton) return null;
  const state = app.robot.state(app.q);
  const pts = armPoints(state, app.skeleton);
  const frames = [];
  let distance = 0;
  for (let k = 0; k < state.frames.length / 16; k++) {
    const o = state.frames.subarray(16 * k + 12, 16 * k + 15);
    const d = Math.min(...pts.map((p) => Math.hypot(p[0] - o[0], p[1] - o[1], p[2] - o[2])));
    if (d > 5 * app.size) { frames.push(k); distance = Math.max(distance, d); }
  }
  if (!frames.length) return null;
  // the angle between axes i and i + 1: link i's alpha in standard DH, link i + 1's in modified
  const links = app.desc.links, modified = app.desc.convention === 'modified';
  const pairs = [];
  for (let i = 1; i < links.length; i++) {
    const s = Math.abs(Math.sin(links[modified ? i : i - 1].alpha));
    if (s > 1e-12 && s < 1e-3) pairs.push([i, (Math.asin(s) * 180) / Math.PI]);
  }
  return { frames, distance, pairs };
}

/** Ends the URDF robot's chain at link `tip` (an undoable step). */
function chooseTip(tip) {
  const u = app.urdf;
  const say = (text) => { const m = $('urdf-tip-msg'); if (m) { m.hidden = !text; m.textContent = text; } };
  let meta;
  try {
    meta = readUrdf(core, u.text, { source: u.source, base: u.base ?? undefined, tip });
  } catch (e) {
    $('urdf-tip').value = u.tip ?? '';
    say(`${sentence(clip(e.message, 300))} The arm is unchanged.`);
    return;
  }
  const q = meta.jointNames.length === u.jointNames.length ? app.q : undefined;
  applyUrdf(meta, say, { convention: app.desc.convention, q, edit: { label: `URDF tip ${tip}` } });
}

function wireUrdfControls() {
  const file = $('urdf-file');
  $('urdf-open').addEventListener('click', () => file.click());
  file.addEventListener('change', async () => {
    const f = file.files[0];
    if (f) await loadUrdfFile(f, sayHeader);
    file.value = ''; // the same file can be chosen again
  });
  const dialog = $('urdf-dialog');
  $('urdf-paste').addEventListener('click', () => { sayDialog(''); dialog.showModal(); $('urdf-text').focus(); });
  $('urdf-load').addEventListener('click', () => {
    if (loadUrdfText($('urdf-text').value, 'pasted text', sayDialog)) dialog.close();
  });
  for (const a of dialog.querySelectorAll('a[href^="#urdf="]')) a.addEventListener('click', () => dialog.close());
  // drop a URDF file (or its text) onto the view
  const wrap = $('canvas-wrap');
  const carries = (dt) => dt && [...dt.types].some((t) => t === 'Files' || t === 'text/plain');
  wrap.addEventListener('dragover', (e) => {
    if (!carries(e.dataTransfer)) return;
    e.preventDefault();
    e.dataTransfer.dropEffect = 'copy';
    wrap.classList.add('dropping');
  });
  wrap.addEventListener('dragleave', () => wrap.classList.remove('dropping'));
  wrap.addEventListener('drop', (e) => {
    e.preventDefault();
    wrap.classList.remove('dropping');
    const dt = e.dataTransfer;
    if (dt.files.length) { loadUrdfFile(dt.files[0], sayView); return; }
    const text = dt.getData('text/plain');
    if (text.trimStart().startsWith('<')) loadUrdfText(text, 'dropped text', sayView);
    else sayView('Drop a URDF file (or its XML text) here to load it. The arm on screen is unchanged.');
  });
  $('drop-msg-close').addEventListener('click', () => sayView(''));
  // a file dropped beside the view would make the browser leave the page for it
  document.addEventListener('dragover', (e) => { if ([...(e.dataTransfer?.types ?? [])].includes('Files')) e.preventDefault(); });
  document.addEventListener('drop', (e) => {
    if (wrap.contains(e.target) || ![...(e.dataTransfer?.types ?? [])].includes('Files')) return;
    e.preventDefault();
    sayHeader('To load a URDF file, drop it onto the view (the drawing).');
  });
  // paste a URDF's text onto the page (not into a field)
  document.addEventListener('paste', (e) => {
    if (hasOwnUndo(e.target) || dialog.open) return; // a field takes its own paste
    const text = e.clipboardData?.getData('text/plain') ?? '';
    if (!text.trimStart().startsWith('<')) return;
    e.preventDefault();
    loadUrdfText(text, 'pasted text', sayHeader);
  });
}

async function boot() {
  const opts = embedOptions(location.search);
  if (opts.embed) {
    document.body.classList.add('embed');
    document.body.classList.toggle('locked', opts.lock);
    for (const s of document.querySelectorAll('[data-panel]')) s.hidden = !opts.panels.has(s.dataset.panel);
    // the view takes the room the other panels leave: they go into one column beside or under it
    const side = document.createElement('div');
    side.className = 'embed-side';
    for (const s of document.querySelectorAll('[data-panel]:not([data-panel=view])')) if (!s.hidden) side.appendChild(s);
    if (side.children.length) $('layout').appendChild(side);
  }
  await init();
  view = createView($('canvas'), $('grid-canvas'), app);
  table = createDhTable({ head: $('dh-head'), body: $('dh-body'), caption: $('dh-caption'), error: $('table-error'), add: $('add-row'), baseTool: $('base-tool-fields') }, app);
  joints = createJoints({ joints: $('joints'), configs: $('configs'), limits: $('limits-note') }, app);
  transforms = createTransformsPanel($('transforms'), $('tf-note'));
  pose = createPosePanel($('pose'), app);
  jacobian = createJacobianPanel({ table: $('jacobian'), stats: $('jac-stats'), warning: $('singular-warning') });
  ik = createIkPanel({ form: $('ik-form'), status: $('ik-status'), branches: $('ik-branches') }, app);
  motion = createMotionPanel({ root: $('motion') }, app);
  app.motion = motion.state;
  embedDialog = createEmbedDialog(app);
  wireControls();
  view.resize();
  await loadFromFragment(location.hash.slice(1));
  undoHistory.reset(snapshotOf(app)); // nothing to undo before the arm the page opened with
  syncHistoryButtons();
  document.body.dataset.ready = 'true';
}

boot().catch((e) => {
  showMessage(`The page could not start: ${e.message}`);
  console.error(e);
});
