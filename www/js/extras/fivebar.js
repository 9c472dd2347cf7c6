// Planar five-bar section: drag or type the end point -> the core's IK (all branches, the working
// mode's one chosen) -> the linkage drawn from the core's geometry(), over the workspace grid.

import { hiDpi, polyline, label, targetMarker } from './canvas.js';
import { $, say, readNumbers, writeNumbers, fmtPoint, fmtDeg, fmt, DEG, el } from './ui.js';

export function createFiveBar(core) {
  const canvas = $('fivebar-canvas');
  const inputs = ['fb-x', 'fb-y'].map($);
  inputs.forEach((i, k) => { i.dataset.name = 'xy'[k]; });
  const angleInputs = ['fb-t1', 'fb-t2'].map($);
  angleInputs.forEach((i, k) => { i.dataset.name = `θ${k + 1}`; });
  const status = $('fb-status'), viewStatus = $('fivebar-view-status');
  const state = { fb: null, grid: null, angles: null, end: null, geometry: null, singularity: null, target: null, unreachable: null, solutions: null };

  const view = hiDpi(canvas, draw);

  /** World (x, y) <-> canvas pixels, fitted to the workspace grid. */
  function mapping(w, h) {
    const g = state.grid;
    const x0 = g.xmin, y0 = Math.min(g.ymin, -0.05), x1 = g.xmin + g.nx * g.cell, y1 = g.ymin + g.ny * g.cell;
    const s = Math.min((w - 24) / (x1 - x0), (h - 24) / (y1 - y0));
    const ox = (w - s * (x1 - x0)) / 2 - s * x0, oy = (h + s * (y1 - y0)) / 2 + s * y0;
    return { to: ([x, y]) => [ox + s * x, oy - s * y], from: (px, py) => [(px - ox) / s, (oy - py) / s], s };
  }

  function build(params) {
    const fb = new core.FiveBar(params);
    state.fb?.free();
    state.fb = fb;
    state.grid = fb.workspace(90);
  }

  function solve(p, source) {
    state.target = Array.from(p);
    if (source !== 'typed') writeNumbers(inputs, state.target, 1, 5);
    say($('fb-msg'), ''); // the fields now hold a good end point
    const ik = state.fb.ikine(state.target);
    if (!ik.reachable) {
      state.unreachable = ik.reason || 'unreachable';
      status.className = 'ik-status fail';
      status.textContent = `End point ${fmtPoint(state.target)} unreachable: ${state.unreachable}. The drawing keeps the last reachable pose.`;
      say(viewStatus, `Unreachable: ${state.unreachable}`);
      viewStatus.classList.add('fail');
      view.redraw();
      return false;
    }
    state.solutions = ik.solutions;
    const fk = state.fb.fkine(Array.from(ik.angles));
    show(Array.from(ik.angles), fk);
    status.className = 'ik-status ok';
    status.textContent = `IK: θ = (${state.angles.map((a) => fmtDeg(a, 3)).join(', ')}); FK returns ${fmtPoint(fk.position)}.`;
    return true;
  }

  /** Shows the linkage at motor angles `a` whose FK result (with a chosen root) is `fk`. */
  function show(a, fk) {
    state.unreachable = null;
    viewStatus.classList.remove('fail');
    state.angles = a;
    state.geometry = state.fb.geometry(a);
    state.end = fk.position;
    state.singularity = state.fb.singularity(fk.position, a);
    say(viewStatus, state.singularity.singular ? 'Singular configuration (see the measures)' : '');
    canvas.setAttribute('aria-label', `Five-bar drawing: end point at ${fmtPoint(fk.position)}, motor angles ${a.map((x) => fmtDeg(x, 1)).join(', ')}${state.singularity.singular ? ', singular' : ''}. Drag or use the arrow keys to move the end point.`);
    writeNumbers(angleInputs, a, DEG, 4);
    say($('fb-fk-msg'), '');
    renderResults(fk);
    view.redraw();
  }

  function solveAngles(a) {
    const fk = state.fb.fkine(a);
    if (fk.position === null) {
      angleInputs.forEach((i) => i.setAttribute('aria-invalid', 'true'));
      say($('fb-fk-msg'), `No assembly for these angles: ${fk.reason || 'the distal links cannot meet'}. The pose shown is unchanged.`);
      return;
    }
    say($('fb-fk-msg'), '');
    state.target = Array.from(fk.position);
    writeNumbers(inputs, state.target, 1, 5);
    say($('fb-msg'), ''); // the end-point fields now hold this pose's point: their old complaint goes
    state.solutions = null;
    show(a, fk);
    status.className = 'ik-status ok';
    status.textContent = `FK: end point ${fmtPoint(fk.position)} (${fk.solutions.length / 2} real root(s) of the two-circle intersection).`;
  }

  function renderResults(fk) {
    const parts = [];
    if (state.solutions) {
      const list = el('ol', { class: 'fk-solutions', 'aria-label': 'All inverse-kinematics branches' });
      for (let k = 0; k < state.solutions.length / 2; k++) {
        const a = [state.solutions[2 * k], state.solutions[2 * k + 1]];
        const chosen = a[0] === state.angles[0] && a[1] === state.angles[1];
        list.append(el('li', { class: chosen ? 'chosen' : '', text: `(${a.map((x) => fmtDeg(x, 2)).join(', ')})${chosen ? ' — this working mode' : ''}` }));
      }
      parts.push(el('p', { class: 'small', text: `Inverse kinematics: ${state.solutions.length / 2} real branch(es) (θ₁, θ₂):` }), list);
    }
    const roots = el('ol', { class: 'fk-solutions', 'aria-label': 'Forward kinematics: every real solution' });
    for (let k = 0; k < fk.solutions.length / 2; k++) {
      const chosen = k === fk.chosen;
      roots.append(el('li', { class: chosen ? 'chosen' : '', text: `${fmtPoint(fk.solutions.subarray(2 * k, 2 * k + 2))}${chosen ? ' — this assembly mode' : ''}` }));
    }
    parts.push(el('p', { class: 'small', text: `Forward kinematics: ${fk.solutions.length / 2} real end point(s) for these motor angles:` }), roots);
    const s = state.singularity;
    const dl = el('dl', { class: 'stats', id: 'fb-stats' });
    const add = (k, v) => dl.append(el('dt', { text: k }), el('dd', { text: v }));
    add('motor angles', state.angles.map((a) => fmtDeg(a, 3)).join(', '));
    add('inverse-singularity measures', `${Array.from(s.inverse, (v) => fmt(v, 3)).join(', ')} (0 = a leg stretched or folded: workspace boundary)`);
    add('direct-singularity measure', `${fmt(s.direct, 3)} (0 = distal links aligned: the end point gains a freedom)`);
    add('singular', s.singular ? 'yes' : 'no');
    $('fb-results').replaceChildren(...parts, dl);
  }

  function draw(ctx, w, h) {
    const m = mapping(w, h), g = state.grid;
    // workspace cells: filled region, boundary cells outlined
    for (let iy = 0; iy < g.ny; iy++) for (let ix = 0; ix < g.nx; ix++) {
      const c = g.cells[iy * g.nx + ix];
      if (!c) continue;
      const [px, py] = m.to([g.xmin + ix * g.cell, g.ymin + (iy + 1) * g.cell]);
      ctx.fillStyle = c === 2 ? '#8fb0e6' : '#dbe6fa';
      ctx.fillRect(px, py, m.s * g.cell + 0.6, m.s * g.cell + 0.6);
    }
    const axis = [m.to([g.xmin, 0]), m.to([g.xmin + g.nx * g.cell, 0])];
    ctx.setLineDash([4, 4]); polyline(ctx, axis, '#b4b9c3', 1); ctx.setLineDash([]);
    label(ctx, 'x', axis[1][0] - 10, axis[1][1] - 10, '#5b616e');
    const geo = state.geometry;
    if (geo) {
      const pt = (a, i) => m.to([a[2 * i], a[2 * i + 1]]);
      polyline(ctx, [pt(geo.motors, 0), pt(geo.motors, 1)], '#1d1f24', 4);
      const end = geo.end ? m.to([geo.end[0], geo.end[1]]) : null;
      for (let i = 0; i < 2; i++) {
        if (end) polyline(ctx, [pt(geo.elbows, i), end], '#6b7280', 4);
        polyline(ctx, [pt(geo.motors, i), pt(geo.elbows, i)], '#2a62b8', 6);
        const mo = pt(geo.motors, i), eb = pt(geo.elbows, i);
        ctx.fillStyle = '#1d1f24'; ctx.beginPath(); ctx.arc(mo[0], mo[1], 6, 0, 2 * Math.PI); ctx.fill();
        ctx.fillStyle = '#fff'; ctx.strokeStyle = '#2a62b8'; ctx.lineWidth = 2; ctx.beginPath(); ctx.arc(eb[0], eb[1], 4, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
        label(ctx, `θ${'₁₂'[i]}`, mo[0] + (i ? 8 : -26), mo[1] + 14);
      }
      if (end) { ctx.fillStyle = '#d9751e'; ctx.beginPath(); ctx.arc(end[0], end[1], 5, 0, 2 * Math.PI); ctx.fill(); }
    }
    if (state.target) {
      const t = m.to(state.target);
      targetMarker(ctx, t[0], t[1], !!state.unreachable);
    }
  }

  let dragging = false;
  const local = (e) => { const r = canvas.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top]; };
  canvas.addEventListener('pointerdown', (e) => {
    canvas.setPointerCapture(e.pointerId);
    dragging = true;
    const { w, h } = view.size();
    solve(mapping(w, h).from(...local(e)), 'drag');
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!dragging) return;
    const { w, h } = view.size();
    solve(mapping(w, h).from(...local(e)), 'drag');
  });
  canvas.addEventListener('pointerup', () => { dragging = false; });
  canvas.addEventListener('pointercancel', () => { dragging = false; });
  canvas.addEventListener('keydown', (e) => {
    const d = 0.005;
    const moves = { ArrowLeft: [-d, 0], ArrowRight: [d, 0], ArrowUp: [0, d], ArrowDown: [0, -d] };
    if (!moves[e.key] || !state.target) return;
    e.preventDefault();
    solve([state.target[0] + moves[e.key][0], state.target[1] + moves[e.key][1]], 'key');
  });

  $('fivebar-form').addEventListener('submit', (e) => {
    e.preventDefault();
    const r = readNumbers(inputs);
    say($('fb-msg'), r.error ? `${r.error} — the pose shown is unchanged.` : '');
    if (!r.error) solve(r.values, 'typed');
  });
  $('fivebar-fk-form').addEventListener('submit', (e) => {
    e.preventDefault();
    const r = readNumbers(angleInputs, DEG);
    if (r.error) { say($('fb-fk-msg'), `${r.error} — the pose shown is unchanged.`); return; }
    solveAngles(r.values);
  });
  $('fb-singular').addEventListener('click', () => {
    // theta = (180°, 0°): both proximal links along the base line; the core reports whether it is singular
    writeNumbers(angleInputs, [Math.PI, 0], DEG, 4);
    solveAngles([Math.PI, 0]);
  });
  // the dimensions last accepted by the core (FiveBar has no params() getter to read them back)
  let dims = { base: 0.2, proximal: [0.2, 0.2], distal: [0.3, 0.3] };
  const modes = () => ({ workingMode: $('fb-working').value.split(',').map(Number), assemblyMode: Number($('fb-assembly').value) });
  /** Rebuilds with `params`; on a refusal keeps the linkage and returns the message. */
  function rebuild(params) {
    try { build(params); } catch (err) { return err.message; }
    if (!solve(state.target, 'typed')) {
      // the old end point is outside the new workspace: start from the top of the new one
      const fk = state.fb.fkine([Math.PI * 0.6, Math.PI * 0.4]);
      if (fk.position) solve(Array.from(fk.position), 'reset');
    }
    return null;
  }
  for (const id of ['fb-working', 'fb-assembly']) {
    $(id).addEventListener('change', () => {
      const e = rebuild({ ...dims, ...modes() });
      say($('fb-msg'), e ? `${e} — the linkage is unchanged.` : '');
    });
  }
  const pf = $('fb-params-form');
  pf.addEventListener('submit', (e) => {
    e.preventDefault();
    const r = readNumbers(['base', 'a1', 'a2', 'b1', 'b2'].map((n) => pf[n]));
    if (r.error) { say($('fb-params-msg'), `${r.error} — the linkage is unchanged.`); return; }
    const [base, a1, a2, b1, b2] = r.values;
    const next = { base, proximal: [a1, a2], distal: [b1, b2] };
    const err = rebuild({ ...next, ...modes() });
    if (err) { say($('fb-params-msg'), `${err} — the linkage is unchanged.`); return; }
    dims = next;
    say($('fb-params-msg'), '');
  });

  build({ ...dims, ...modes() });
  solve([0.02, 0.32], 'start');
  return { state, solve, solveAngles };
}
