// Delta robot section: typed or dragged platform target -> the core's closed-form IK -> motor
// angles; typed motor angles -> every real FK root with the assembled one chosen; singularity
// measures; the workspace as a faint cloud. The drawing uses the core's geometry() points.

import { unproject } from '../camera.js';
import { fmtSci } from '../format.js';
import { hiDpi, orbitControls, polyline, triad, label, targetMarker, scaleColour, css } from './canvas.js';
import { $, say, readNumbers, writeNumbers, fmtPoint, fmtDeg, fmt, DEG, el } from './ui.js';

const START_ANGLES = [30 * DEG, 30 * DEG, 30 * DEG];
const IDENTITY = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

export function createDelta(core) {
  const canvas = $('delta-canvas');
  const targetInputs = ['delta-x', 'delta-y', 'delta-z'].map($);
  const angleInputs = ['delta-t1', 'delta-t2', 'delta-t3'].map($);
  targetInputs.forEach((i, k) => { i.dataset.name = 'xyz'[k]; });
  angleInputs.forEach((i, k) => { i.dataset.name = `θ${k + 1}`; });
  const status = $('delta-ik-status'), viewStatus = $('delta-view-status');

  const state = {
    delta: new core.Delta(), angles: null, fk: null, geometry: null, singularity: null,
    target: null, unreachable: null, cloud: null, lastIk: null,
  };

  const view = hiDpi(canvas, draw);
  const controls = orbitControls(canvas, {
    size: 0.62, centre: [0, 0, -0.42], redraw: view.redraw,
    onPointerDown(x, y) {
      if (!state.target) return false;
      const { w, h } = view.size();
      const p = controls.projector(w, h).project(state.target);
      return Math.hypot(p[0] - x, p[1] - y) < 18;
    },
    onKey(e) {
      // shift + arrows move the target in x / y, Page Up / Page Down in z (5 mm steps)
      const d = 0.005;
      const moves = e.shiftKey ? { ArrowLeft: [-d, 0, 0], ArrowRight: [d, 0, 0], ArrowUp: [0, d, 0], ArrowDown: [0, -d, 0] } : {};
      Object.assign(moves, { PageUp: [0, 0, d], PageDown: [0, 0, -d] });
      const m = moves[e.key];
      if (!m || !state.target) return false;
      solveTarget(state.target.map((v, i) => v + m[i]), 'key');
      return true;
    },
    onPointerMove(x, y) {
      const { w, h } = view.size();
      const p = unproject(controls.effective(w, h), w, h, x, y, state.target);
      if (p) solveTarget(p, 'drag');
    },
  });

  function sampleCloud() {
    const ws = state.delta.workspace(1500, 7);
    state.cloud = ws;
  }

  /** IK for `p`; on success updates the pose, otherwise keeps the last good one and says why. */
  function solveTarget(p, source) {
    state.target = Array.from(p);
    if (source !== 'typed') writeNumbers(targetInputs, state.target, 1, 5);
    say($('delta-target-msg'), ''); // the fields now hold a good target
    const ik = state.delta.ikine(state.target);
    state.lastIk = ik;
    if (!ik.reachable) {
      state.unreachable = ik.reason || 'unreachable';
      status.className = 'ik-status fail';
      status.textContent = `Target ${fmtPoint(state.target)} unreachable: ${state.unreachable}. The drawing keeps the last reachable pose.`;
      say(viewStatus, `Unreachable target: ${state.unreachable}`);
      viewStatus.classList.add('fail');
      view.redraw();
      return false;
    }
    state.unreachable = null;
    setAngles(Array.from(ik.angles));
    writeNumbers(angleInputs, state.angles, DEG, 4);
    say($('delta-angles-msg'), '');
    const err = state.fk.position ? Math.hypot(...state.fk.position.map((v, i) => v - state.target[i])) : NaN;
    status.className = 'ik-status ok';
    status.textContent = `IK (elbow-out branch): θ = (${state.angles.map((a) => fmtDeg(a, 3)).join(', ')}); FK of these angles lands ${fmtSci(err)} m from the target.`;
    status.dataset.fkError = String(err);
    return true;
  }

  /** FK for motor angles `a`; returns the core's result (the pose updates if a root is chosen). */
  function setAngles(a) {
    const fk = state.delta.fkine(a);
    if (fk.position === null) return fk;
    state.angles = a;
    state.fk = fk;
    state.geometry = state.delta.geometry(a);
    state.singularity = state.delta.singularity(fk.position, a);
    say(viewStatus, state.singularity.singular ? 'Singular configuration (see the measures)' : '');
    viewStatus.classList.toggle('fail', false);
    canvas.setAttribute('aria-label', `Delta robot drawing: platform at ${fmtPoint(fk.position)}, motor angles ${a.map((x) => fmtDeg(x, 1)).join(', ')}${state.singularity.singular ? ', singular' : ''}. Drag the target to move the platform.`);
    renderResults();
    view.redraw();
    return fk;
  }

  function renderResults() {
    const out = $('delta-results');
    const fk = state.fk, s = state.singularity;
    const list = el('ol', { class: 'fk-solutions', 'aria-label': 'Forward kinematics: every real solution' });
    for (let k = 0; k < fk.solutions.length / 3; k++) {
      const p = fk.solutions.subarray(3 * k, 3 * k + 3);
      const chosen = k === fk.chosen;
      list.append(el('li', { class: chosen ? 'chosen' : '', text: `${fmtPoint(p)}${chosen ? ' — chosen (platform below the base, the assembled branch)' : ' — other root (mirror assembly)'}` }));
    }
    const dl = el('dl', { class: 'stats', id: 'delta-stats' });
    const add = (k, v) => dl.append(el('dt', { text: k }), el('dd', { text: v }));
    add('platform (FK)', fmtPoint(fk.position));
    add('motor angles', state.angles.map((a) => fmtDeg(a, 3)).join(', '));
    add('inverse-singularity measures', `${Array.from(s.inverse, (v) => fmt(v, 3)).join(', ')} (per arm; 0 = arm stretched or folded)`);
    add('direct-singularity measure', `${fmt(s.direct, 3)} (0 = the platform gains a freedom)`);
    add('singular', s.singular ? 'yes' : 'no');
    const jac = el('table', { class: 'matrix', 'aria-label': 'Jacobian dP/dθ, metres per radian' });
    if (s.jacobian) {
      for (let r = 0; r < 3; r++) {
        const tr = el('tr', {}, el('th', { text: 'xyz'[r] }));
        for (let c = 0; c < 3; c++) tr.append(el('td', { text: fmt(s.jacobian[3 * c + r], 4) }));
        jac.append(tr);
      }
    }
    const solHead = el('p', { class: 'small', text: `Forward kinematics: ${fk.solutions.length / 3} real solution(s) of the three-sphere intersection, lowest first:` });
    const jacHead = el('p', { class: 'small', text: s.jacobian ? 'Jacobian dP/dθ (m/rad; column j = motor j):' : 'Jacobian: not defined here (singular).' });
    out.replaceChildren(solHead, list, dl, jacHead, el('div', { class: 'table-wrap' }, jac));
  }

  function draw(ctx, w, h) {
    const pr = controls.projector(w, h);
    const P = state.delta.params();
    // base disc outline and frame
    const ring = [];
    for (let k = 0; k <= 48; k++) ring.push(pr.project([P.baseRadius * 1.25 * Math.cos(k * Math.PI / 24), P.baseRadius * 1.25 * Math.sin(k * Math.PI / 24), 0]));
    ctx.fillStyle = '#eceef3';
    ctx.beginPath(); ring.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1]))); ctx.fill();
    polyline(ctx, ring, '#9aa1ad', 1.5);
    triad(ctx, pr, IDENTITY, 0, P.baseRadius * 0.8, 2);
    // workspace cloud
    if (state.cloud) {
      const pts = state.cloud.points, m = state.cloud.measure;
      for (let k = 0; k < m.length; k++) {
        const q = pr.project([pts[3 * k], pts[3 * k + 1], pts[3 * k + 2]]);
        ctx.fillStyle = css(scaleColour(m[k] * 1.5), 0.28);
        ctx.fillRect(q[0] - 1.2, q[1] - 1.2, 2.4, 2.4);
      }
    }
    const g = state.geometry;
    if (g && g.effector) {
      const pt = (a, i) => [a[3 * i], a[3 * i + 1], a[3 * i + 2]];
      for (let i = 0; i < 3; i++) {
        const phi = (2 * Math.PI * i) / 3, t = [-Math.sin(phi), Math.cos(phi), 0], wd = P.effectorRadius * 0.45;
        const off = (p, s) => [p[0] + s * wd * t[0], p[1] + s * wd * t[1], p[2]];
        const mo = pt(g.motors, i), eb = pt(g.elbows, i), at = pt(g.attachments, i);
        // the parallelogram forearm: two rods and the two short bars
        for (const s of [-1, 1]) polyline(ctx, [pr.project(off(eb, s)), pr.project(off(at, s))], '#6b7280', 2);
        polyline(ctx, [pr.project(off(eb, -1)), pr.project(off(eb, 1))], '#6b7280', 2);
        polyline(ctx, [pr.project(off(at, -1)), pr.project(off(at, 1))], '#6b7280', 2);
        polyline(ctx, [pr.project(mo), pr.project(eb)], '#2a62b8', 5);
        const pm = pr.project(mo);
        ctx.fillStyle = '#1d1f24';
        ctx.beginPath(); ctx.arc(pm[0], pm[1], 5, 0, 2 * Math.PI); ctx.fill();
        label(ctx, `${i + 1}`, pm[0] + 8, pm[1] - 8);
      }
      const plat = [0, 1, 2, 0].map((i) => pr.project(pt(g.attachments, i)));
      ctx.fillStyle = 'rgba(217,117,30,0.35)';
      ctx.beginPath(); plat.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1]))); ctx.fill();
      polyline(ctx, plat, '#d9751e', 3);
      const e = pr.project(Array.from(g.effector));
      ctx.fillStyle = '#d9751e';
      ctx.beginPath(); ctx.arc(e[0], e[1], 4, 0, 2 * Math.PI); ctx.fill();
    }
    if (state.target) {
      const t = pr.project(state.target);
      const x = Math.min(w - 16, Math.max(16, t[0])), y = Math.min(h - 16, Math.max(16, t[1]));
      const off = x !== t[0] || y !== t[1];
      targetMarker(ctx, x, y, !!state.unreachable);
      const text = `${state.unreachable ? 'unreachable' : 'target'}${off ? ' (outside the view)' : ''}`;
      label(ctx, text, x + (x > w - 160 ? -14 : 14), y + (y > h - 30 ? -14 : 12), state.unreachable ? '#b3261e' : '#0a7d32', x > w - 160 ? 'right' : 'left');
    }
    label(ctx, 'z = 0: motor plane', 8, 14, '#5b616e');
  }

  $('delta-target-form').addEventListener('submit', (e) => {
    e.preventDefault();
    const r = readNumbers(targetInputs);
    say($('delta-target-msg'), r.error ? `${r.error} — the pose shown is unchanged.` : '');
    if (!r.error) solveTarget(r.values, 'typed');
  });
  $('delta-angles-form').addEventListener('submit', (e) => {
    e.preventDefault();
    const r = readNumbers(angleInputs, DEG);
    if (r.error) { say($('delta-angles-msg'), `${r.error} — the pose shown is unchanged.`); return; }
    const fk = setAngles(r.values);
    if (fk.position === null) {
      say($('delta-angles-msg'), `No assembly for these angles: ${fk.reason || 'the three spheres do not meet'}. The pose shown is unchanged.`);
      angleInputs.forEach((i) => i.setAttribute('aria-invalid', 'true'));
      return;
    }
    say($('delta-angles-msg'), '');
    state.target = Array.from(fk.position);
    state.unreachable = null;
    writeNumbers(targetInputs, state.target, 1, 5);
    // FK holds at any angles, but a motor beyond its limits cannot get there: said, not hidden
    const [lo, hi] = state.delta.params().limits;
    const beyond = r.values.flatMap((a, i) => (a < lo - 1e-12 || a > hi + 1e-12 ? [`motor ${i + 1} at ${fmtDeg(a, 1)}`] : []));
    status.className = beyond.length ? 'ik-status warn' : 'ik-status ok';
    status.textContent = `FK: platform at ${fmtPoint(fk.position)} (${fk.solutions.length / 3} real root(s)).${beyond.length ? ` Outside the motor limits [${fmtDeg(lo, 1)}, ${fmtDeg(hi, 1)}]: ${beyond.join(', ')}; the robot itself cannot reach this pose.` : ''}`;
    view.redraw();
  });

  const paramsForm = $('delta-params-form');
  function fillParams() {
    const P = state.delta.params();
    paramsForm.baseRadius.value = P.baseRadius; paramsForm.effectorRadius.value = P.effectorRadius;
    paramsForm.upperArm.value = P.upperArm; paramsForm.forearm.value = P.forearm;
    paramsForm.lo.value = +(P.limits[0] / DEG).toFixed(4); paramsForm.hi.value = +(P.limits[1] / DEG).toFixed(4);
  }
  paramsForm.addEventListener('submit', (e) => {
    e.preventDefault();
    const inputs = ['baseRadius', 'effectorRadius', 'upperArm', 'forearm', 'lo', 'hi'].map((n) => paramsForm[n]);
    const r = readNumbers(inputs);
    if (r.error) { say($('delta-params-msg'), `${r.error} — the robot is unchanged.`); return; }
    const [baseRadius, effectorRadius, upperArm, forearm, lo, hi] = r.values;
    let d;
    try {
      d = new core.Delta({ baseRadius, effectorRadius, upperArm, forearm, limits: [lo * DEG, hi * DEG] });
    } catch (err) {
      // the core names its field (params.forearm): said as the form labels it
      const words = { baseRadius: 'base radius', effectorRadius: 'effector radius', upperArm: 'upper arm', forearm: 'forearm', limits: 'motor limits' };
      say($('delta-params-msg'), `${err.message.replace(/^params\.(\w+)/, (m, f) => words[f] ?? f)} — the robot is unchanged.`);
      return;
    }
    say($('delta-params-msg'), '');
    state.delta.free();
    state.delta = d;
    sampleCloud();
    if (!solveTarget(state.target, 'typed')) {
      const fk = setAngles(START_ANGLES);
      if (fk.position) solveTarget(Array.from(fk.position), 'reset');
    }
  });

  sampleCloud();
  fillParams();
  const fk0 = setAngles(START_ANGLES);
  solveTarget(Array.from(fk0.position), 'start');
  /** The target's position on the canvas in CSS pixels (for tests and tools). */
  function targetPixel() {
    const { w, h } = view.size();
    return controls.projector(w, h).project(state.target);
  }
  return { state, solveTarget, setAngles, targetPixel, redraw: view.redraw };
}
