// Tendon-driven transmissions: a routing (pulley radii and signs per tendon) in; the core's
// structure matrix, solvability report, joint -> tendon map and its inverse out. Feature-detected:
// the section explains itself if the core has no tendon maps.

import { $, say, readNumbers, writeNumbers, fillStats, fmt, DEG, el } from './ui.js';
import { hiDpi, label } from './canvas.js';

const EXAMPLES = {
  lecture: [
    { radii: [0.01, 0.008], signs: [1, 1] },
    { radii: [0.01, 0.008], signs: [1, -1] },
    { radii: [0.012, 0], signs: [-1, 0] },
  ],
  antagonist: [
    { radii: [0.015], signs: [1] },
    { radii: [0.015], signs: [-1] },
  ],
  bad: [
    { radii: [0.01, 0.01], signs: [1, 1] },
    { radii: [0.02, 0.02], signs: [1, 1] },
  ],
};

const NEEDS = ['tendonMap', 'tendonInverse', 'tendonValidate', 'tendonStructureMatrix'];

export function createTendon(core) {
  const missing = NEEDS.filter((n) => typeof core[n] !== 'function');
  if (missing.length) {
    $('tendon-missing').hidden = false;
    $('tendon-missing').textContent = `This build of the core has no tendon maps yet (${missing.join(', ')} not exported).`;
    $('tendon-body').hidden = true;
    return null;
  }
  const text = $('tendon-json'), sel = $('tendon-example');
  const state = { routing: null, report: null, q: null, map: null };

  function format(routing) {
    return `[\n${routing.map((t) => `  ${JSON.stringify(t)}`).join(',\n')}\n]`;
  }

  function fields(host, count, prefix, title) {
    host.replaceChildren();
    const inputs = [];
    for (let i = 0; i < count; i++) {
      const input = el('input', { type: 'text', inputmode: 'decimal', id: `${prefix}${i + 1}`, value: '0' });
      input.dataset.name = `${title}${i + 1}`;
      host.append(el('label', {}, `${title}${sub(i + 1)} `, input));
      inputs.push(input);
    }
    return inputs;
  }

  let qInputs = [], pInputs = [];

  /** Makes `routing` current; a malformed one is refused and the previous one stays. */
  function use(routing) {
    let report, B;
    try {
      report = core.tendonValidate(routing);
      B = core.tendonStructureMatrix(routing);
    } catch (e) {
      text.setAttribute('aria-invalid', 'true');
      say($('tendon-json-msg'), `${e.message} — still using the previous routing.`);
      return false;
    }
    text.removeAttribute('aria-invalid');
    say($('tendon-json-msg'), report.solvable ? '' : `This routing cannot drive the joints: ${report.reason}. Joint → tendon still works; the inverse is refused.`);
    state.routing = routing;
    state.report = report;
    state.B = B;
    fillStats($('tendon-report'), [
      ['tendons m × joints n', `${report.tendons} × ${report.joints}`],
      ['rank of B', `${report.rank}`],
      ['joints determined by the pulleys', report.solvable ? 'yes' : 'no'],
      ['tension-controllable', report.tensionControllable === null ? '—' : report.tensionControllable ? 'yes (m ≥ n + 1, all tendons can stay taut)' : 'no'],
      ['balancing tensions (Bᵀ f = 0)', report.tensions ? Array.from(report.tensions, (v) => fmt(v, 3)).join(', ') : '—'],
    ]);
    qInputs = fields($('tendon-q-fields'), report.joints, 'tq', 'θ');
    pInputs = fields($('tendon-p-fields'), report.tendons, 'tp', 'φ');
    say($('tendon-q-msg'), ''); say($('tendon-p-msg'), '');
    const start = Array.from({ length: report.joints }, (_, i) => (i % 2 ? -20 : 30) * DEG);
    writeNumbers(qInputs, start, DEG, 4);
    mapJoints();
    return true;
  }

  function mapJoints() {
    const r = readNumbers(qInputs, DEG);
    if (r.error) { say($('tendon-q-msg'), `${r.error} — the values shown are for the last good input.`); return; }
    let map;
    try { map = core.tendonMap(state.routing, r.values); } catch (e) { say($('tendon-q-msg'), `${e.message} — the values shown are for the last good input.`); return; }
    say($('tendon-q-msg'), '');
    state.q = r.values;
    state.map = map;
    writeNumbers(pInputs, Array.from(map.pulleyAngles), DEG, 4);
    renderTable();
  }

  function invert() {
    const r = readNumbers(pInputs, DEG);
    if (r.error) { say($('tendon-p-msg'), `${r.error} — the joints shown are unchanged.`); return; }
    let q;
    try { q = core.tendonInverse(state.routing, r.values); } catch (e) {
      pInputs.forEach((i) => i.setAttribute('aria-invalid', 'true'));
      say($('tendon-p-msg'), `${e.message} — the joints shown are unchanged.`);
      return;
    }
    pInputs.forEach((i) => i.removeAttribute('aria-invalid'));
    say($('tendon-p-msg'), '');
    writeNumbers(qInputs, Array.from(q), DEG, 4);
    mapJoints();
  }

  const view = hiDpi($('tendon-canvas'), draw);

  /** The routing schematic: columns = joints, rows = tendons, drawn from the routing and the core's map. */
  function draw(ctx, w, h) {
    if (!state.routing || !state.map) return;
    const routing = Array.isArray(state.routing) ? state.routing : state.routing.tendons;
    const n = state.report.joints, m = state.report.tendons;
    const rMax = Math.max(...routing.flatMap((t) => t.radii));
    const colW = (w - 70 - 104) / Math.max(1, n), rowH = (h - 24) / m;
    if (colW < 8 || rowH < 8) return; // not laid out yet (or far too small to draw)
    const size = (r) => (r / rMax) * Math.min(colW * 0.32, rowH * 0.36);
    const colours = ['#2a62b8', '#d9751e', '#0a7d32', '#8e44ad', '#b3261e', '#1b7f8c'];
    for (let i = 0; i < n; i++) label(ctx, i === 0 ? 'joint 1 (drive)' : `joint ${i + 1}`, 70 + colW * (i + 0.5), 10, '#5b616e', 'center');
    routing.forEach((t, k) => {
      const y = 24 + rowH * (k + 0.5), colour = colours[k % colours.length];
      label(ctx, `tendon ${k + 1}`, 4, y, colour);
      // the tendon: over (+1) or under (-1) each pulley it passes
      ctx.strokeStyle = colour;
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.moveTo(62, y);
      for (let i = 0; i < n; i++) {
        const x = 70 + colW * (i + 0.5), r = t.radii[i] > 0 ? size(t.radii[i]) : 0;
        ctx.lineTo(x, y - t.signs[i] * r);
      }
      ctx.lineTo(w - 100, y);
      ctx.stroke();
      for (let i = 0; i < n; i++) {
        if (!(t.radii[i] > 0)) continue;
        const x = 70 + colW * (i + 0.5), r = size(t.radii[i]);
        const angle = i === 0 ? state.map.pulleyAngles[k] : state.q[i];
        ctx.fillStyle = '#fff';
        ctx.strokeStyle = '#1d1f24';
        ctx.lineWidth = 1.5;
        ctx.beginPath(); ctx.arc(x, y, r, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
        ctx.beginPath(); ctx.moveTo(x, y); ctx.lineTo(x + r * Math.cos(angle), y - r * Math.sin(angle)); ctx.stroke();
        label(ctx, `r ${fmt(t.radii[i] * 1000, 1)} mm`, x - r - 4, y + r * 0.5 + 5, '#5b616e', 'right');
      }
      label(ctx, `x = ${fmt(state.map.displacements[k] * 1000, 2)} mm`, w - 4, y, colour, 'right');
    });
  }

  function renderTable() {
    view.redraw();
    const t = $('tendon-table'), n = state.report.joints, m = state.report.tendons;
    const head = el('tr', {}, el('th', { scope: 'col', text: 'tendon' }));
    for (let i = 0; i < n; i++) head.append(el('th', { scope: 'col', text: `B·,${i + 1} (mm/rad)` }));
    head.append(el('th', { scope: 'col', text: 'displacement x' }), el('th', { scope: 'col', text: 'pulley angle' }));
    t.replaceChildren(head);
    $('tendon-table-note').textContent = 'Structure matrix B (row k = tendon k: B[k][i] = σₖᵢ rₖᵢ), the tendon displacements x = B θ and the driving-pulley angles:';
    for (let k = 0; k < m; k++) {
      const tr = el('tr', {}, el('th', { scope: 'row', text: `${k + 1}` }));
      for (let i = 0; i < n; i++) tr.append(el('td', { text: fmt(state.B[m * i + k] * 1000, 2) }));
      tr.append(el('td', { text: `${fmt(state.map.displacements[k] * 1000, 3)} mm` }), el('td', { text: `${fmt(state.map.pulleyAngles[k] / DEG, 2)}°` }));
      t.append(tr);
    }
  }

  sel.addEventListener('change', () => {
    if (sel.value === 'custom') { text.focus(); return; }
    text.value = format(EXAMPLES[sel.value]);
    use(EXAMPLES[sel.value]);
  });
  $('tendon-apply').addEventListener('click', () => {
    let routing;
    try { routing = JSON.parse(text.value); } catch (e) {
      text.setAttribute('aria-invalid', 'true');
      say($('tendon-json-msg'), `Not valid JSON (${e.message}) — still using the previous routing.`);
      return;
    }
    if (use(routing)) sel.value = Object.keys(EXAMPLES).find((k) => JSON.stringify(EXAMPLES[k]) === JSON.stringify(routing)) ?? 'custom';
  });
  $('tendon-q-form').addEventListener('submit', (e) => { e.preventDefault(); mapJoints(); });
  $('tendon-p-form').addEventListener('submit', (e) => { e.preventDefault(); invert(); });

  text.value = format(EXAMPLES.lecture);
  use(EXAMPLES.lecture);
  return { state, use, invert, mapJoints };
}

const sub = (n) => String(n).replace(/\d/g, (d) => '₀₁₂₃₄₅₆₇₈₉'[d]);
