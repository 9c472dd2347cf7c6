// Workspaces: the core samples joint vectors within the limits and returns tool points with their
// manipulability; planar arms also get the core's occupancy grid (a filled region). This module
// draws the cloud coloured (and sized) by manipulability, the near-singular samples as crosses.

import { hiDpi, orbitControls, scaleColour, css, label, groundGrid } from './canvas.js';
import { $, say, fillStats, fmt, el } from './ui.js';

const SINGULAR_FRACTION = 0.05; // samples below 5 % of the largest measure are marked as near singular

export function createWorkspace(core, { presets, customArms, deltaParams }) {
  const sel = $('ws-preset'), countSel = $('ws-count'), viewSel = $('ws-view');
  for (const p of presets) sel.append(el('option', { value: `preset:${p.name}`, text: p.label }));
  if (core.Delta) sel.append(el('option', { value: 'parallel:delta', text: 'Delta robot (parallel; the Delta section\'s dimensions)' }));
  const customs = [];
  const state = { sample: null, grid: null, max: 0, order: null, seed: 1, name: '', planar: false };

  /** Adds a custom arm (from the symbolic section) to the chooser, once. */
  function offer(desc, presetName) {
    if (presetName) return;
    const key = JSON.stringify(desc);
    if (customs.some((d) => JSON.stringify(d) === key)) return;
    customs.push(desc);
    const value = `custom:${customs.length - 1}`;
    sel.append(el('option', { value, text: `custom: ${desc.name ?? 'arm'} (from the symbolic section)` }));
  }
  for (const d of customArms) offer(d, null);

  const canvas = $('ws-canvas');
  const view = hiDpi(canvas, draw);
  const controls = orbitControls(canvas, { size: 1, centre: [0, 0, 0.3], redraw: view.redraw });
  const legend = hiDpi($('ws-legend'), drawLegend);

  function robotFor(value) {
    if (value.startsWith('preset:')) return core.Robot.preset(value.slice(7));
    return new core.Robot(customs[Number(value.slice(7))]);
  }

  /** The Delta's workspace: motor angles drawn within its limits, coloured by the smallest singularity measure. */
  function computeDelta(resetView) {
    const count = Number(countSel.value);
    let d, ws;
    try {
      const params = deltaParams?.();
      d = new core.Delta(params ?? undefined);
      ws = d.workspace(count, state.seed);
    } catch (e) {
      d?.free();
      say($('ws-msg'), `${e.message} — the workspace shown is still the last one.`);
      return;
    }
    d.free();
    say($('ws-msg'), '');
    show({ name: 'Delta robot', points: ws.points, values: ws.measure, grid: null, resetView,
      measure: 'smallest singularity measure (per-arm inverse and direct, each in [0, 1])', extra: ['motor angles', 'within the limits of the Delta section'], ground: false });
  }

  function compute(resetView) {
    if (sel.value === 'parallel:delta') { computeDelta(resetView); return; }
    let robot, sample, grid = null;
    const count = Number(countSel.value);
    try {
      robot = robotFor(sel.value);
      sample = robot.sampleWorkspace(count, state.seed);
    } catch (e) {
      robot?.free();
      say($('ws-msg'), `${e.message} — the workspace shown is still the last one.`);
      return;
    }
    try {
      grid = robot.planarWorkspace(Math.max(40000, count * 6), state.seed, 72);
    } catch {
      grid = null; // not a planar arm: the core says so by throwing, and the 3D cloud is the picture
    }
    say($('ws-msg'), '');
    const name = robot.name;
    robot.free();
    show({ name, points: sample.points, values: sample.manipulability, grid, resetView,
      measure: sample.measure === 'full' ? 'manipulability: Yoshikawa √det(J Jᵀ) (6 × n Jacobian)' : `manipulability: translational, rank ${sample.rank} (product of singular values)` });
  }

  function show({ name, points, values, grid, resetView, measure, extra, ground = true }) {
    state.name = name;
    state.ground = ground;
    state.measureName = measure.startsWith('manipulability') ? 'manipulability' : 'singularity measure';
    state.sample = { points, manipulability: values };
    state.grid = grid;
    state.planar = grid !== null;
    const mm = values;
    state.max = mm.reduce((a, b) => Math.max(a, b), 0);
    // draw the best-conditioned samples first so the near-singular ones stay visible on top
    state.order = Array.from(mm.keys()).sort((a, b) => mm[b] - mm[a]);
    let singular = 0;
    for (const v of mm) if (v < SINGULAR_FRACTION * state.max) singular++;
    const box = bounds(points);
    if (resetView) {
      const mode = state.planar ? 'xy' : '3d';
      viewSel.value = mode;
      controls.reset(box.size * 0.55, box.centre, mode);
    }
    fillStats($('ws-stats'), [
      ['arm', state.name],
      ['samples', `${mm.length} (seed ${state.seed})`],
      ['colour', measure],
      ...(extra ? [extra] : []),
      ['largest', fmt(state.max, 4)],
      ['near singular (< 5 % of largest)', `${singular} samples (${fmt((100 * singular) / mm.length, 1)} %)`],
      ['extent x, y, z', `${box.extent.map((v) => fmt(v, 3)).join(' × ')} m`],
      ...(ground ? [['planar region', state.planar ? `${state.grid.nx} × ${state.grid.ny} cells of ${fmt(state.grid.cell * 1000, 1)} mm` : 'not a planar arm']] : []),
    ]);
    $('ws-legend-text').textContent = `Colour and dot size both grow with the ${measure.split(':')[0].split(' (')[0]} (0 to ${fmt(state.max, 3)}); × crosses mark samples below 5 % of the largest, i.e. on or near a singular surface.${state.planar ? ' Shaded: the reached region (darker rim: its boundary cells).' : ''}`;
    view.redraw();
    legend.redraw();
  }

  function bounds(pts) {
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let k = 0; k < pts.length; k += 3) for (let i = 0; i < 3; i++) { lo[i] = Math.min(lo[i], pts[k + i]); hi[i] = Math.max(hi[i], pts[k + i]); }
    const extent = hi.map((h, i) => h - lo[i]);
    return { centre: hi.map((h, i) => (h + lo[i]) / 2), extent, size: Math.max(0.05, ...extent) };
  }

  function draw(ctx, w, h) {
    const s = state.sample;
    if (!s) return;
    const pr = controls.projector(w, h);
    if (controls.cam.mode === '3d' && state.ground) groundGrid(ctx, pr, { step: 0.25, n: 12 });
    const g = state.grid;
    if (g) {
      const z = s.points[2];
      for (let iy = 0; iy < g.ny; iy++) for (let ix = 0; ix < g.nx; ix++) {
        const c = g.cells[iy * g.nx + ix];
        if (!c) continue;
        const x0 = g.xmin + ix * g.cell, y0 = g.ymin + iy * g.cell;
        const q = [[x0, y0, z], [x0 + g.cell, y0, z], [x0 + g.cell, y0 + g.cell, z], [x0, y0 + g.cell, z]].map(pr.project);
        ctx.fillStyle = c === 2 ? '#9db7e6' : '#e1e9f8';
        ctx.beginPath(); q.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1]))); ctx.closePath(); ctx.fill();
      }
    }
    const pts = s.points, mm = s.manipulability, max = state.max || 1;
    const singularOnly = $('ws-singular-only').checked;
    for (const k of state.order) {
      const t = mm[k] / max;
      if (singularOnly && t >= SINGULAR_FRACTION) continue;
      const p = pr.project([pts[3 * k], pts[3 * k + 1], pts[3 * k + 2]]);
      if (t < SINGULAR_FRACTION) {
        ctx.strokeStyle = css(scaleColour(t), 0.95);
        ctx.lineWidth = 1.3;
        ctx.beginPath();
        ctx.moveTo(p[0] - 2.5, p[1] - 2.5); ctx.lineTo(p[0] + 2.5, p[1] + 2.5);
        ctx.moveTo(p[0] + 2.5, p[1] - 2.5); ctx.lineTo(p[0] - 2.5, p[1] + 2.5);
        ctx.stroke();
      } else {
        const r = 0.8 + 1.6 * t;
        ctx.fillStyle = css(scaleColour(t), state.planar ? 0.6 : 0.75);
        ctx.fillRect(p[0] - r, p[1] - r, 2 * r, 2 * r);
      }
    }
    label(ctx, `${state.name} — ${controls.cam.mode === '3d' ? 'drag or arrow keys orbit' : `${controls.cam.mode.toUpperCase()} projection`}`, 8, 14, '#5b616e');
  }

  function drawLegend(ctx, w) {
    const x0 = 8, x1 = w - 8, y = 6, hBar = 14;
    for (let x = x0; x <= x1; x++) {
      ctx.fillStyle = css(scaleColour((x - x0) / (x1 - x0)));
      ctx.fillRect(x, y, 1.5, hBar);
    }
    ctx.strokeStyle = '#1d1f24';
    ctx.lineWidth = 1.5;
    const sx = x0 + SINGULAR_FRACTION * (x1 - x0);
    ctx.beginPath(); ctx.moveTo(sx, y - 2); ctx.lineTo(sx, y + hBar + 2); ctx.stroke();
    label(ctx, '0 (singular)', x0, y + hBar + 12);
    label(ctx, fmt(state.max / 2, 3), (x0 + x1) / 2, y + hBar + 12, '#1d1f24', 'center');
    label(ctx, fmt(state.max, 3), x1, y + hBar + 12, '#1d1f24', 'right');
    label(ctx, '× crosses: below 5 % (near singular)', x0, y + hBar + 32);
    label(ctx, `■ squares: size grows with the ${state.measureName}`, x0, y + hBar + 50);
  }

  sel.addEventListener('change', () => compute(true));
  countSel.addEventListener('change', () => compute(false));
  viewSel.addEventListener('change', () => { controls.reset(undefined, undefined, viewSel.value); });
  $('ws-singular-only').addEventListener('change', view.redraw);
  $('ws-resample').addEventListener('click', () => { state.seed++; compute(false); });
  sel.value = 'preset:puma560';
  compute(true);
  return { state, offer, compute };
}
