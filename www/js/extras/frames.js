// Frames on a mobile platform: the core's MobileManipulator (a vehicle with a UR5, an IMU, a
// lidar and a wrist camera as a frame tree). Drive the base, move the arm, re-express a point or
// vector between any two frames. Every transform comes from the core; this module only draws.

import { hiDpi, orbitControls, polyline, triad, label, groundGrid } from './canvas.js';
import { $, say, readNumbers, fmtPoint, fmtDeg, fmt, DEG, el } from './ui.js';

// The body outline in the base frame (metres): drawing only, not part of the kinematics.
const BODY = { x: [-0.42, 0.42], y: [-0.3, 0.3], z: [0.08, 0.34] };
const SHOWN_LABELS = new Set(['world', 'base', 'imu', 'lidar', 'arm_mount', 'tool', 'camera']);

export function createFrames(core) {
  const m = new core.MobileManipulator();
  const state = { m, tree: m.tree(), frames: null, world: null, result: null, running: false, lastGood: null };
  state.frames = state.tree.frames();
  const fromSel = $('re-from'), toSel = $('re-to'), kindSel = $('re-kind');
  const pInputs = ['re-x', 're-y', 're-z'].map($);
  pInputs.forEach((i, k) => { i.dataset.name = 'xyz'[k]; });
  for (const f of state.frames) {
    fromSel.append(el('option', { value: f.name, text: f.name }));
    toSel.append(el('option', { value: f.name, text: f.name }));
  }
  // the tree as nested lists, from the core's (name, parent) pairs
  const children = new Map();
  for (const f of state.frames) children.set(f.parent, [...(children.get(f.parent) ?? []), f.name]);
  const branch = (parent) => el('ul', {}, ...(children.get(parent) ?? []).map((name) => {
    const li = el('li', { text: name });
    if (children.has(name)) li.append(branch(name));
    return li;
  }));
  $('frames-tree').replaceChildren(branch(null));
  fromSel.value = 'lidar';
  toSel.value = 'world';

  const view = hiDpi($('frames-canvas'), draw);
  const controls = orbitControls($('frames-canvas'), { size: 0.8, centre: [0.2, 0, 0.45], redraw: view.redraw });

  function refresh() {
    state.tree.free();
    state.tree = m.tree();
    state.world = state.tree.worldTransforms();
    const [x, y, h] = m.basePose();
    if ($('drive-follow').checked) controls.cam = { ...controls.cam, target: [x + 0.2, y, 0.45] };
    $('drive-pose').textContent = `Base pose: x = ${fmt(x, 3)} m, y = ${fmt(y, 3)} m, heading = ${fmtDeg(h, 1)} (about world z).`;
    reexpress(false);
    view.redraw();
  }

  /** Re-expresses the typed point; bad input keeps the last good result (and says so if asked). */
  function reexpress(report = true) {
    const r = readNumbers(pInputs);
    if (r.error) {
      if (report) say($('re-msg'), `${r.error} — the result shown is for the last good input.`);
      return;
    }
    const from = fromSel.value, to = toSel.value, kind = kindSel.value;
    let out, T;
    try {
      out = kind === 'point' ? state.tree.transformPoint(from, to, r.values) : state.tree.transformVector(from, to, r.values);
      T = state.tree.transform(from, to);
    } catch (e) {
      say($('re-msg'), `${e.message} — the result shown is for the last good input.`);
      return;
    }
    say($('re-msg'), '');
    state.lastGood = { from, to, kind, p: r.values };
    state.result = { from, to, kind, p: r.values, out: Array.from(out), T: Array.from(T),
      world: Array.from(kind === 'point' ? state.tree.transformPoint(from, 'world', r.values) : state.tree.transformVector(from, 'world', r.values)) };
    const res = $('re-result');
    const unit = kind === 'point' ? ' m' : '';
    res.textContent = `${kind} (${r.values.map((v) => fmt(v, 4)).join(', ')})${unit} in ${from}  =  (${state.result.out.map((v) => fmt(v, 4)).join(', ')})${unit} in ${to}`;
    res.dataset.out = JSON.stringify(state.result.out);
    const table = el('table', { class: 'matrix', 'aria-label': `${to}_T_${from}` });
    for (let i = 0; i < 4; i++) {
      const tr = el('tr');
      for (let j = 0; j < 4; j++) tr.append(el('td', { class: j === 3 && i < 3 ? 'translation' : '', text: fmt(T[4 * j + i], 4) }));
      table.append(tr);
    }
    const cap = el('figcaption', {}, el('sup', { text: to }), 'T', el('sub', { text: from }), ` (maps ${from} coordinates into ${to}; last column in m)`);
    $('re-matrix').replaceChildren(el('figure', { class: 'mat' }, cap, el('div', { class: 'table-wrap' }, table)));
    view.redraw();
  }

  function draw(ctx, w, h) {
    const pr = controls.projector(w, h);
    groundGrid(ctx, pr, { step: 0.25, n: 16 });
    const W = state.world, frames = state.frames;
    if (!W) return;
    const origin = (k) => [W[16 * k + 12], W[16 * k + 13], W[16 * k + 14]];
    // the vehicle body: its corners re-expressed from the base frame by the core
    const c = (x, y, z) => pr.project(Array.from(state.tree.transformPoint('base', 'world', [x, y, z])));
    const { x: X, y: Y, z: Z } = BODY;
    const top = [c(X[0], Y[0], Z[1]), c(X[1], Y[0], Z[1]), c(X[1], Y[1], Z[1]), c(X[0], Y[1], Z[1]), c(X[0], Y[0], Z[1])];
    const bottom = [c(X[0], Y[0], Z[0]), c(X[1], Y[0], Z[0]), c(X[1], Y[1], Z[0]), c(X[0], Y[1], Z[0]), c(X[0], Y[0], Z[0])];
    ctx.fillStyle = 'rgba(120,130,150,0.18)';
    ctx.beginPath(); top.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1]))); ctx.fill();
    polyline(ctx, bottom, '#8a91a0', 1.5);
    polyline(ctx, top, '#5b616e', 1.5);
    for (let i = 0; i < 4; i++) polyline(ctx, [top[i], bottom[i]], '#8a91a0', 1.5);
    polyline(ctx, [c(X[1] - 0.12, 0, Z[1]), c(X[1] + 0.08, 0, Z[1])], '#5b616e', 3); // forward mark
    // the tree: a line from each frame's origin to its parent's
    const index = new Map(frames.map((f, k) => [f.name, k]));
    frames.forEach((f, k) => {
      if (f.parent === null) return;
      const isArm = /^(arm_base|link\d+|tool)$/.test(f.name) && f.parent !== 'base';
      polyline(ctx, [pr.project(origin(index.get(f.parent))), pr.project(origin(k))], isArm ? '#2a62b8' : '#9aa1ad', isArm ? 5 : 1.5);
    });
    frames.forEach((f, k) => {
      const big = SHOWN_LABELS.has(f.name);
      const p = triad(ctx, pr, W, 16 * k, big ? 0.16 : 0.07, big ? 2 : 1.2);
      if (big) f.name === 'camera' || f.name === 'imu' ? label(ctx, f.name, p[0] - 8, p[1] + 10, '#1d1f24', 'right') : label(ctx, f.name, p[0] + 6, p[1] - 8);
      if (state.result && f.name === state.result.from) {
        ctx.strokeStyle = '#f0aa00'; ctx.lineWidth = 2.5;
        ctx.beginPath(); ctx.arc(p[0], p[1], 11, 0, 2 * Math.PI); ctx.stroke();
      }
    });
    const r = state.result;
    if (r) {
      const o = origin(index.get(r.from));
      const end = r.kind === 'point' ? r.world : [o[0] + r.world[0], o[1] + r.world[1], o[2] + r.world[2]];
      const a = pr.project(o), b = pr.project(end);
      ctx.setLineDash([5, 4]); polyline(ctx, [a, b], '#b36a10', 1.5); ctx.setLineDash([]);
      ctx.fillStyle = '#b36a10';
      ctx.beginPath(); ctx.moveTo(b[0], b[1] - 7); ctx.lineTo(b[0] + 7, b[1]); ctx.lineTo(b[0], b[1] + 7); ctx.lineTo(b[0] - 7, b[1]); ctx.closePath(); ctx.fill();
      label(ctx, r.kind === 'point' ? `point (${r.world.map((v) => fmt(v, 2)).join(', ')}) m in world` : 'vector', b[0] + 10, b[1]);
    }
  }

  // drive controls
  const vIn = $('drive-v'), wIn = $('drive-w');
  const showDrive = () => { $('drive-v-out').textContent = `${fmt(+vIn.value, 2)} m/s`; $('drive-w-out').textContent = `${fmt(+wIn.value, 0)}°/s`; };
  vIn.addEventListener('input', showDrive);
  wIn.addEventListener('input', showDrive);
  showDrive();
  const drive = (dt) => { m.drive(+vIn.value, +wIn.value * DEG, dt); refresh(); };
  $('drive-step').addEventListener('click', () => drive(0.5));
  $('drive-reset').addEventListener('click', () => { m.setBasePose(0, 0, 0); refresh(); });
  const runBtn = $('drive-run');
  let last = 0;
  function tick(t) {
    if (!state.running) return;
    const dt = last ? Math.min(0.05, (t - last) / 1000) : 0;
    last = t;
    if (dt > 0) drive(dt);
    requestAnimationFrame(tick);
  }
  runBtn.addEventListener('click', () => {
    state.running = !state.running;
    runBtn.setAttribute('aria-pressed', String(state.running));
    runBtn.textContent = state.running ? 'Stop' : 'Run';
    last = 0;
    if (state.running) requestAnimationFrame(tick);
  });

  // arm joints
  const jointsHost = $('frames-joints');
  const q = Array.from(m.joints());
  const start = [0, -60, 90, -120, -90, 0].map((d) => d * DEG);
  start.forEach((v, i) => { q[i] = v; });
  m.setJoints(q);
  q.forEach((v, i) => {
    const id = `fr-q${i + 1}`;
    const lab = el('label', { for: id, text: `q${i + 1}` });
    const input = el('input', { type: 'range', id, min: '-180', max: '180', step: '1', value: String(Math.round(v / DEG)) });
    const out = el('output', { for: id, text: `${Math.round(v / DEG)}°` });
    input.addEventListener('input', () => {
      q[i] = +input.value * DEG;
      out.textContent = `${input.value}°`;
      m.setJoints(q);
      refresh();
    });
    jointsHost.append(lab, input, out);
  });

  $('reexpress-form').addEventListener('submit', (e) => { e.preventDefault(); reexpress(true); });
  for (const s of [fromSel, toSel, kindSel]) s.addEventListener('change', () => reexpress(true));
  refresh();
  return { state, refresh, reexpress, drive };
}
