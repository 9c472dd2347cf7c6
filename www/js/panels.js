// The read-only panels: every link transform and the chain's product as 4x4 matrices, the tool
// pose in several orientation conventions, and the Jacobian with its singularity report. Each
// panel builds its DOM once per robot and then only rewrites the text that changed.

import { fmt, fmtAngle, fmtSci, subscript } from './format.js';

const SUP = '⁰¹²³⁴⁵⁶⁷⁸⁹';
const superscript = (n) => String(n).split('').map((c) => SUP[+c]).join('');

/**
 * Writes `text` into `el` only if it differs (keeps per-frame DOM work small); into its one text
 * node where it has one, which costs less than replacing the node (as textContent does).
 */
function setText(el, text) {
  const node = el.firstChild;
  if (node !== null && node === el.lastChild && node.nodeType === 3 && text !== '') {
    if (node.data !== text) node.data = text;
  } else if (el.textContent !== text) el.textContent = text;
}

/**
 * Cells that show numbers with `decimals` fixed decimals, rewritten every frame: `set(k, x)` formats
 * x only when it differs from the number cell k shows, and writes the text only when that differs
 * (most cells of a matrix do not change when one joint moves, nor any while the view orbits).
 */
function numberCells(cells, decimals = 4) {
  const shown = new Float64Array(cells.length).fill(NaN); // NaN never equals: the first set formats
  // each cell's one text node, whose data is rewritten (cheaper than replacing it by textContent)
  const nodes = cells.map((c) => { c.textContent = ''; return c.appendChild(document.createTextNode('')); });
  return function set(k, x) {
    if (x === shown[k]) return;
    shown[k] = x;
    const text = fmt(x, decimals);
    if (nodes[k].data !== text) nodes[k].data = text;
  };
}

/** A 4x4 (or r x c) matrix <table> whose cells can be rewritten; returns { table, cells }. */
function matrixTable(rows, cols, label, rowHeads) {
  const table = document.createElement('table');
  table.className = 'matrix';
  table.setAttribute('aria-label', label);
  const cells = [];
  for (let i = 0; i < rows; i++) {
    const tr = table.insertRow();
    if (rowHeads) {
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = rowHeads[i];
      tr.appendChild(th);
    }
    for (let j = 0; j < cols; j++) {
      const td = tr.insertCell();
      if (cols === 4 && j === 3 && i < 3) td.className = 'translation';
      cells.push(td);
    }
  }
  return { table, cells };
}

/** Fills the cells of a 4x4 made by matrixTable (their numberCells `set`) from column-major `m` at `offset`. */
function fill4(set, m, offset = 0) {
  for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) set(4 * i + j, m[offset + 4 * j + i]);
}

function isIdentity(rows) {
  return rows.every((r, i) => r.every((x, j) => Math.abs(x - (i === j ? 1 : 0)) < 1e-15));
}

export function createTransformsPanel(container, note) {
  let figures = [];
  return {
    /** Rebuilds the figures for robot description `desc`. */
    rebuild(desc) {
      container.textContent = '';
      const n = desc.links.length;
      const formula = desc.convention === 'modified' ? 'Aᵢ = Rx(αᵢ₋₁)·Tx(aᵢ₋₁)·Rz(θᵢ)·Tz(dᵢ) (modified DH)' : 'Aᵢ = Rz(θᵢ)·Tz(dᵢ)·Tx(aᵢ)·Rx(αᵢ) (standard DH)';
      setText(note, `${formula}; Aᵢ = ⁱ⁻¹Tᵢ maps frame i coordinates to frame i−1. Rows of each matrix: [R | p; 0 0 0 1], p (shaded) in metres.`);
      const specs = [];
      if (!isIdentity(desc.base)) specs.push({ key: 'base', caption: 'base (world ← frame 0)' });
      for (let i = 1; i <= n; i++) specs.push({ key: `A${i}`, i, caption: `A${subscript(i)} = ${superscript(i - 1)}T${subscript(i)}` });
      specs.push({ key: '0Tn', caption: `${superscript(0)}T${subscript(n)} = base·A${subscript(1)}⋯A${subscript(n)}` });
      if (!isIdentity(desc.tool)) specs.push({ key: 'tool', caption: 'tool (frame n ← tool)' });
      specs.push({ key: 'T', caption: `T = ${superscript(0)}T${subscript(n)}·tool = fkine(q)` });
      figures = specs.map((s) => {
        const fig = document.createElement('figure');
        fig.className = 'mat';
        fig.dataset.key = s.key;
        const cap = document.createElement('figcaption');
        cap.textContent = s.caption;
        const { table, cells } = matrixTable(4, 4, s.caption);
        fig.append(cap, table);
        container.appendChild(fig);
        return { ...s, set: numberCells(cells, 4), cap };
      });
    },
    /** `k` = { A (16n), frames (16(n+1)), T (16), base (16), tool (16) } column-major. */
    update(k) {
      const n = k.A.length / 16;
      for (const f of figures) {
        if (f.key === 'base') fill4(f.set, k.base);
        else if (f.key === 'tool') fill4(f.set, k.tool);
        else if (f.key === 'T') fill4(f.set, k.T);
        else if (f.key === '0Tn') fill4(f.set, k.frames, 16 * n);
        else fill4(f.set, k.A, 16 * (f.i - 1));
      }
    },
  };
}

const RPY_TEXT = {
  zyx: 'R = Rz(yaw)·Ry(pitch)·Rx(roll) (zyx, vehicle)',
  xyz: 'R = Rx(yaw)·Ry(pitch)·Rz(roll) (xyz, arm)',
  yxz: 'R = Ry(yaw)·Rx(pitch)·Rz(roll) (yxz, camera)',
};

export function createPosePanel(container, app) {
  container.innerHTML = `
    <dl class="stats">
      <dt>position [x, y, z]</dt><dd id="pose-p"></dd>
      <dt><label for="rpy-order">roll-pitch-yaw</label></dt>
      <dd><select id="rpy-order" aria-describedby="rpy-formula">
        <option value="zyx">zyx</option><option value="xyz">xyz</option><option value="yxz">yxz</option></select>
        <span id="pose-rpy"></span></dd>
      <dt></dt><dd class="muted" id="rpy-formula"></dd>
      <dt>Euler ZYZ [φ, θ, ψ]</dt><dd id="pose-zyz"></dd>
      <dt></dt><dd class="muted" id="zyz-formula">intrinsic: R = Rz(φ)·Ry′(θ)·Rz″(ψ), θ in [0, 180°]</dd>
      <dt>quaternion [w, x, y, z]</dt><dd id="pose-quat"></dd>
      <dt></dt><dd class="muted">scalar first, unit norm, w ≥ 0</dd>
      <dt>axis-angle [x, y, z], θ</dt><dd id="pose-aa"></dd>
    </dl>
    <p class="muted">The pose of the tool frame in the world frame: T = fkine(q) (base, links and tool).</p>`;
  const $ = (id) => container.querySelector(id);
  const order = $('#rpy-order');
  order.addEventListener('change', () => app.setRpyOrder(order.value));
  const els = { formula: $('#rpy-formula'), p: $('#pose-p'), rpy: $('#pose-rpy'), zyz: $('#pose-zyz'), zyzFormula: $('#zyz-formula'), quat: $('#pose-quat'), aa: $('#pose-aa') };
  // the rotation, order and units the orientation texts were made for: while the view orbits or
  // only the position changes (a prismatic joint) the core's conversions are not asked again
  const shownR = new Float64Array(9).fill(NaN);
  let shownFor = '';
  return {
    /** `state`: the core's robot.state(q) (its tool `rotation` and `position`). */
    update(state, core, units) {
      if (order.value !== app.rpyOrder) order.value = app.rpyOrder;
      const R = state.rotation, p = state.position;
      setText(els.p, `[${fmt(p[0])}, ${fmt(p[1])}, ${fmt(p[2])}] m`);
      const key = `${app.rpyOrder} ${units}`;
      if (key === shownFor && R.every((x, i) => x === shownR[i])) return;
      shownFor = ''; // (until the texts below are all written)
      const a = (x) => fmtAngle(x, units);
      // every form comes with the frame's one core call (robot.state(q).orientation, 20 numbers)
      const o = state.orientation;
      const at = RPY_OFFSET[app.rpyOrder];
      const rpy = at === undefined ? core.matrixToRpy(R, app.rpyOrder) : o.subarray(at, at + 3);
      setText(els.rpy, ` [${a(rpy[0])}, ${a(rpy[1])}, ${a(rpy[2])}]`);
      // gimbal lock (pitch ±90°, or θ = 0 or 180°): the first and third angle turn about the same
      // axis, so only their combination is fixed, and the core shows the third as 0 (the default
      // Puma pose is exactly there, and nothing had said so)
      const rpyLock = Math.abs(Math.cos(rpy[1])) < 1e-9;
      setText(els.formula, `${RPY_TEXT[app.rpyOrder]}${rpyLock ? ' — gimbal lock: at pitch ±90° roll and yaw turn about the same axis, so only their combination is fixed; yaw is shown as 0' : ''}`);
      const zyz = o.subarray(9, 12);
      setText(els.zyz, `[${a(zyz[0])}, ${a(zyz[1])}, ${a(zyz[2])}]`);
      const zyzLock = Math.abs(Math.sin(zyz[1])) < 1e-9;
      setText(els.zyzFormula, `intrinsic: R = Rz(φ)·Ry′(θ)·Rz″(ψ), θ in [0, 180°]${zyzLock ? ' — gimbal lock: at θ = 0 or 180° φ and ψ turn about the same axis, so only their combination is fixed; ψ is shown as 0' : ''}`);
      const qt = o.subarray(12, 16);
      setText(els.quat, `[${fmt(qt[0], 5)}, ${fmt(qt[1], 5)}, ${fmt(qt[2], 5)}, ${fmt(qt[3], 5)}]`);
      const aa = o.subarray(16, 20);
      setText(els.aa, aa[3] < 1e-9 ? `no rotation (θ = 0)` : `[${fmt(aa[0])}, ${fmt(aa[1])}, ${fmt(aa[2])}], ${a(aa[3])}`);
      shownR.set(R);
      shownFor = key;
    },
  };
}

/** Where robot.state(q).orientation holds roll, pitch, yaw for each order name. */
const RPY_OFFSET = { zyx: 0, vehicle: 0, xyz: 3, arm: 3, yxz: 6, camera: 6 };

const ROWS = ['vx', 'vy', 'vz', 'ωx', 'ωy', 'ωz'];

export function createJacobianPanel(els) {
  let set = () => {};
  let n = 0;
  return {
    rebuild(desc) {
      n = desc.links.length;
      els.table.textContent = '';
      const head = els.table.createTHead().insertRow();
      head.appendChild(document.createElement('th'));
      for (let j = 0; j < n; j++) {
        const th = document.createElement('th');
        th.scope = 'col';
        th.textContent = `q${subscript(j + 1)}${desc.links[j].joint === 'P' ? ' (P)' : ''}`;
        head.appendChild(th);
      }
      const body = els.table.createTBody();
      const cells = [];
      for (let i = 0; i < 6; i++) {
        const tr = body.insertRow();
        const th = document.createElement('th');
        th.scope = 'row';
        th.textContent = ROWS[i];
        tr.appendChild(th);
        for (let j = 0; j < n; j++) cells.push(tr.insertCell());
      }
      set = numberCells(cells, 4);
    },
    /** `J`: 6n column-major; `s`: the core's singularity report. */
    update(J, s) {
      for (let i = 0; i < 6; i++) for (let j = 0; j < n; j++) set(n * i + j, J[6 * j + i]);
      // the core judges the task rows it names (all six for 6+ joints, x, y, phi for a planar arm)
      const k = s.rows.split(',').length;
      const rows = [
        ['judged on rows', s.rows],
        ['rank', `${s.rank} of ${s.full}`],
        ['det J', s.determinant === null || s.determinant === undefined ? `— (${k} rows × ${n} joints, not square)` : fmtSci(s.determinant)],
        ['manipulability √det(J Jᵀ)', k > n ? `0 (${k} rows, ${n} joints)` : fmtSci(s.manipulability)],
        ['condition number σmax/σmin', s.condition === null ? '∞ (singular)' : fmtSci(s.condition)],
        // (Array.from: a Float64Array's own map would turn the text back into numbers, and
        // "5.41e−5" with its minus sign into NaN)
        ['singular values', Array.from(s.singularValues, (x) => fmtSci(x)).join(', ')],
      ];
      const dl = els.stats;
      if (dl.children.length !== rows.length * 2) {
        dl.textContent = '';
        for (const [k] of rows) {
          const dt = document.createElement('dt'); dt.textContent = k;
          dl.append(dt, document.createElement('dd'));
        }
      }
      rows.forEach(([, v], i) => setText(dl.children[2 * i + 1], v));
      let warning = '';
      if (s.singular) warning = `Singular: the Jacobian rows ${s.rows} have rank ${s.rank} < ${s.full}. ${s.causes.join('. ')}.`;
      else if (s.condition !== null && s.condition > 1e3) warning = `Close to a singularity: condition number ${fmtSci(s.condition)} (small joint-space steps can need large joint speeds).`;
      els.warning.hidden = warning === '';
      setText(els.warning, warning);
    },
  };
}
