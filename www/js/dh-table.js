// The DH table editor: a <table> of native inputs, one row per link, plus the base and tool
// transforms. A cell that does not parse is marked (aria-invalid and a message beside it) and
// nothing is applied; a cell that parses is applied through `app.applyDescription`, which asks the
// core and, if the core says no, leaves the arm as it was and returns the error to show.

import { DEG, cellText, readCell, markInvalid, markNote } from './format.js';

// `head` is what the header shows, `spoken` what a screen reader says for it (the subscripts
// read aloud as "alpha sub i minus 1", not as the characters of "a_{i-1}").
const COLUMNS = {
  standard: [
    { field: 'theta', head: (u) => `θᵢ (${u})`, angle: true, spoken: 'theta sub i' },
    { field: 'd', head: () => 'dᵢ (m)', spoken: 'd sub i' },
    { field: 'a', head: () => 'aᵢ (m)', spoken: 'a sub i' },
    { field: 'alpha', head: (u) => `αᵢ (${u})`, angle: true, spoken: 'alpha sub i' },
  ],
  modified: [
    { field: 'alpha', head: (u) => `αᵢ₋₁ (${u})`, angle: true, spoken: 'alpha sub i minus 1' },
    { field: 'a', head: () => 'aᵢ₋₁ (m)', spoken: 'a sub i minus 1' },
    { field: 'theta', head: (u) => `θᵢ (${u})`, angle: true, spoken: 'theta sub i' },
    { field: 'd', head: () => 'dᵢ (m)', spoken: 'd sub i' },
  ],
};

// (in format.js, so that the element's read-only table, dh-readout.js, need not load this editor)
export { FORMULA } from './format.js';

const unitLabel = (units) => (units === 'deg' ? '°' : 'rad');
const unitWord = (units) => (units === 'deg' ? 'degrees' : 'radians');
const toDisplay = (x, angle, units) => (angle && units === 'deg' ? x / DEG : x);

export function createDhTable(els, app) {
  // Text the user typed that does not parse yet, by "row:field", so a re-render keeps it.
  let pending = new Map();
  let inputs = new Map();

  function showError(text) {
    els.error.hidden = !text;
    els.error.textContent = text || '';
  }

  function cellInput(i, field, value, angle, label) {
    const td = document.createElement('td');
    const input = document.createElement('input');
    input.type = 'text';
    input.autocomplete = 'off';
    input.spellcheck = false;
    input.dataset.row = i;
    input.dataset.field = field;
    input.setAttribute('aria-label', label);
    const msg = document.createElement('span');
    msg.className = 'cell-msg';
    msg.id = `msg-${i}-${field}`;
    msg.hidden = true;
    input.setAttribute('aria-describedby', msg.id);
    const key = `${i}:${field}`;
    if (pending.has(key)) {
      input.value = pending.get(key).text;
      markInvalid(input, msg, pending.get(key).message);
    } else input.value = value === null ? '' : cellText(toDisplay(value, angle, app.units));
    input.addEventListener('input', () => onCell(input, msg, i, field, angle));
    td.append(input, msg);
    inputs.set(key, { input, msg });
    return td;
  }

  function onCell(input, msg, i, field, angle) {
    const key = `${i}:${field}`;
    const desc = structuredClone(app.desc);
    const link = desc.links[i];
    const text = input.value;
    if (field === 'qlo' || field === 'qhi') {
      const lo = inputs.get(`${i}:qlo`), hi = inputs.get(`${i}:qhi`);
      if (lo.input.value.trim() === '' && hi.input.value.trim() === '') {
        pending.delete(`${i}:qlo`); pending.delete(`${i}:qhi`);
        markInvalid(lo.input, lo.msg, null); markInvalid(hi.input, hi.msg, null);
        delete link.qlim;
        return apply(desc, input, msg, key);
      }
      const ang = link.joint === 'R';
      const r = readCell(text, ang, app.units);
      // one limit emptied: the way to no limits said with it
      if (r.error) return invalid(input, msg, key, text, text.trim() === '' ? 'empty: type a limit, or clear both q min and q max for no limits' : r.error);
      const other = field === 'qlo' ? hi : lo;
      const ro = readCell(other.input.value, ang, app.units);
      if (ro.error) return invalid(input, msg, key, text, null, 'set the other limit too (or clear both for no limits)');
      pending.delete(`${i}:qlo`); pending.delete(`${i}:qhi`);
      markNote(other.input, other.msg, ro.note);
      link.qlim = field === 'qlo' ? [r.value, ro.value] : [ro.value, r.value];
      if (link.qlim[0] > link.qlim[1]) {
        // said here in the table's units (the core's message would give radians)
        const show = (x) => (ang ? `${cellText(toDisplay(x, true, app.units))}${app.units === 'deg' ? '°' : ' rad'}` : `${cellText(x)} m`);
        return invalid(input, msg, key, text, `q min ${show(link.qlim[0])} is above q max ${show(link.qlim[1])} (want q min ≤ q max)`);
      }
      return apply(desc, input, msg, key, r.note);
    }
    const r = readCell(text, angle, app.units);
    if (r.error) return invalid(input, msg, key, text, r.error);
    link[field] = r.value;
    pending.delete(key);
    apply(desc, input, msg, key, r.note);
  }

  /** The edit's name for undo: "link 2 a", "link 1 q max". */
  const editOf = (key) => {
    const [row, field] = key.split(':');
    const col = COLUMNS[app.desc.convention].find((c) => c.field === field);
    return { label: `DH cell: link ${Number(row) + 1} ${col ? col.spoken : field === 'qlo' ? 'q min' : 'q max'}`, group: `cell:${key}` };
  };

  function invalid(input, msg, key, text, message, soft) {
    pending.set(key, { text, message: message || soft });
    markInvalid(input, msg, message || soft);
    showError(`Link ${Number(key.split(':')[0]) + 1}: ${message || soft}. The arm keeps its last valid state until this is fixed.`);
  }

  function apply(desc, input, msg, key, note) {
    const err = app.applyDescription(desc, { keepTable: true, edit: editOf(key) });
    if (err) {
      pending.set(key, { text: input.value, message: err });
      markInvalid(input, msg, err);
      showError(`${err}. The arm keeps its last valid state.`);
    } else {
      markNote(input, msg, note);
      showError(pending.size ? `${pending.size} cell(s) still need fixing.` : '');
    }
  }

  function onJointType(i, select) {
    const desc = structuredClone(app.desc);
    const link = desc.links[i];
    link.joint = select.value;
    // A limit in radians means nothing for a slider in metres (and back): start from a default.
    link.qlim = link.joint === 'P' ? [0, 0.5] : [-Math.PI, Math.PI];
    pending.delete(`${i}:qlo`); pending.delete(`${i}:qhi`);
    // and the joint's value likewise: 45° had become 0.785 m, beyond the slider's [0, 0.5] m
    const q = Array.from(app.q);
    q[i] = 0;
    const err = app.applyDescription(desc, { q, edit: { label: `link ${i + 1} joint type ${link.joint}` } });
    showError(err ? `${err}. The arm keeps its last valid state.` : '');
  }

  function rowAction(i, action) {
    const desc = structuredClone(app.desc);
    const q = Array.from(app.q);
    if (action === 'remove') {
      if (desc.links.length <= 1) return showError('A robot needs at least one link.');
      desc.links.splice(i, 1); q.splice(i, 1);
    } else {
      const j = action === 'up' ? i - 1 : i + 1;
      if (j < 0 || j >= desc.links.length) return;
      [desc.links[i], desc.links[j]] = [desc.links[j], desc.links[i]];
      [q[i], q[j]] = [q[j], q[i]];
    }
    pending = new Map();
    delete desc.configurations; // named configurations no longer fit a reshaped chain
    const err = app.applyDescription(desc, { q, edit: { label: `${action === 'remove' ? 'remove' : `move ${action}`} link ${i + 1}` } });
    showError(err ? `${err}.` : '');
    const focusRow = action === 'remove' ? Math.min(i, desc.links.length - 1) : action === 'up' ? i - 1 : i + 1;
    els.body.querySelector(`tr[data-row="${focusRow}"] button[data-action="${action === 'remove' ? 'remove' : action}"]`)?.focus();
  }

  function addRow() {
    const desc = structuredClone(app.desc);
    desc.links.push({ joint: 'R', a: 0.2, alpha: 0, d: 0, theta: 0, qlim: [-Math.PI, Math.PI] });
    delete desc.configurations;
    const q = Array.from(app.q).concat([0]);
    const err = app.applyDescription(desc, { q, edit: { label: 'add a link' } });
    showError(err ? `${err}.` : '');
  }
  els.add.addEventListener('click', addRow);

  function render() {
    const desc = app.desc;
    const u = unitLabel(app.units);
    const cols = COLUMNS[desc.convention];
    inputs = new Map();
    els.head.textContent = '';
    const hr = els.head.insertRow();
    const heads = [['i (show frame)'], ['joint'], ...cols.map((c) => [c.head(u), `${c.spoken}, ${c.angle ? unitWord(app.units) : 'metres'}`]), ['q min'], ['q max'], ['row']];
    for (const [h, spoken] of heads) {
      const th = document.createElement('th');
      th.scope = 'col';
      if (spoken) {
        const shown = document.createElement('span');
        shown.setAttribute('aria-hidden', 'true');
        shown.textContent = h;
        const said = document.createElement('span');
        said.className = 'visually-hidden';
        said.textContent = spoken;
        th.append(shown, said);
      } else th.textContent = h;
      hr.appendChild(th);
    }
    els.caption.textContent = `Revolute (R): θᵢ = θ + qᵢ, so θ is the joint's offset; prismatic (P): dᵢ = d + qᵢ. Limits in ${u} for R joints, m for P joints; empty limits = none. Cells accept numbers or pi expressions (pi/2); pi always means radians, in either unit.`;
    els.body.textContent = '';
    desc.links.forEach((link, i) => {
      const tr = els.body.insertRow();
      tr.dataset.row = i;
      if (i === app.selected) tr.className = 'selected';
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = String(i + 1);
      tr.appendChild(th);
      const tdj = tr.insertCell();
      const sel = document.createElement('select');
      sel.setAttribute('aria-label', `Link ${i + 1} joint type`);
      sel.innerHTML = '<option value="R">R</option><option value="P">P</option>';
      sel.value = link.joint;
      sel.addEventListener('change', () => onJointType(i, sel));
      tdj.appendChild(sel);
      for (const c of cols) {
        const variable = (c.field === 'theta' && link.joint === 'R') || (c.field === 'd' && link.joint === 'P');
        const label = `Link ${i + 1} ${c.spoken}${variable ? ` offset (plus q ${i + 1})` : ''}, ${c.angle ? unitWord(app.units) : 'metres'}`;
        tr.appendChild(cellInput(i, c.field, link[c.field], !!c.angle, label));
      }
      const ang = link.joint === 'R';
      const lu = ang ? (app.units === 'deg' ? 'degrees' : 'radians') : 'metres';
      tr.appendChild(cellInput(i, 'qlo', link.qlim ? link.qlim[0] : null, ang, `Link ${i + 1} lower joint limit, ${lu}`));
      tr.appendChild(cellInput(i, 'qhi', link.qlim ? link.qlim[1] : null, ang, `Link ${i + 1} upper joint limit, ${lu}`));
      const show = document.createElement('input');
      show.type = 'checkbox';
      show.checked = app.shownFrames.has(i + 1);
      show.setAttribute('aria-label', `Show the triad of frame ${i + 1}`);
      show.title = show.getAttribute('aria-label');
      show.addEventListener('change', () => app.showFrame(i + 1, show.checked));
      th.append(' ', show);
      const tda = tr.insertCell();
      for (const [action, text, label] of [['up', '↑', 'up'], ['down', '↓', 'down'], ['remove', '✕', 'remove']]) {
        const b = document.createElement('button');
        b.type = 'button';
        b.textContent = text;
        b.dataset.action = action;
        b.setAttribute('aria-label', action === 'remove' ? `Remove link ${i + 1}` : `Move link ${i + 1} ${label}`);
        b.title = b.getAttribute('aria-label');
        b.addEventListener('click', () => rowAction(i, action));
        tda.appendChild(b);
      }
      tr.addEventListener('focusin', () => app.select(i));
      tr.addEventListener('click', () => app.select(i));
    });
    renderBaseTool();
  }

  // Base and tool as translation plus roll-pitch-yaw (zyx); applied only when the user edits them,
  // so a preset's exact matrices are not rounded through the display.
  function renderBaseTool() {
    const box = els.baseTool;
    box.textContent = '';
    const note = document.createElement('p');
    note.className = 'muted';
    note.textContent = `Each as position [x, y, z] (m) and roll-pitch-yaw zyx: R = Rz(yaw)·Ry(pitch)·Rx(roll) (${unitLabel(app.units)}). fkine = base · A₁⋯Aₙ · tool.`;
    box.appendChild(note);
    for (const which of ['base', 'tool']) {
      // robot.base() / robot.tool(), column-major. The core has no call that hands back a
      // transform's R and p (robot.state(q) does so for the tool pose only), so its columns are
      // read here as they are, for display.
      const T = app[which];
      const rpy = app.core.matrixToRpy([T[0], T[1], T[2], T[4], T[5], T[6], T[8], T[9], T[10]], 'zyx');
      const vals = [T[12], T[13], T[14], rpy[0], rpy[1], rpy[2]];
      const names = ['x', 'y', 'z', 'roll', 'pitch', 'yaw'];
      const h = document.createElement('h3');
      h.textContent = which === 'base' ? 'Base (world ← frame 0)' : 'Tool (frame n ← tool)';
      h.style.fontSize = '13px';
      h.style.margin = '6px 0 0';
      const grid = document.createElement('div');
      grid.className = 'bt-grid';
      const fields = names.map((name, k) => {
        const angle = k >= 3;
        const label = document.createElement('label');
        label.textContent = `${name} (${angle ? unitLabel(app.units) : 'm'})`;
        const input = document.createElement('input');
        input.type = 'text';
        input.dataset.bt = `${which}.${name}`;
        const key = `${which}:${name}`;
        const msg = document.createElement('span');
        msg.className = 'cell-msg';
        msg.hidden = true;
        if (pending.has(key)) { input.value = pending.get(key).text; markInvalid(input, msg, pending.get(key).message); } else input.value = cellText(toDisplay(vals[k], angle, app.units));
        label.append(input, msg);
        grid.appendChild(label);
        return { input, msg, angle, key };
      });
      for (const f of fields) f.input.addEventListener('input', () => onBaseTool(which, fields, f));
      box.append(h, grid);
    }
  }

  function onBaseTool(which, fields, changed) {
    const values = [];
    for (const f of fields) {
      const r = readCell(f.input.value, f.angle, app.units);
      if (r.error) {
        if (f === changed) { pending.set(f.key, { text: f.input.value, message: r.error }); markInvalid(f.input, f.msg, r.error); showError(`${which} ${f.key.split(':')[1]}: ${r.error}. The arm keeps its last valid state.`); }
        return;
      }
      values.push(r.value);
      f.note = r.note;
    }
    for (const f of fields) { pending.delete(f.key); markNote(f.input, f.msg, f.note); }
    const R = app.core.rpyToMatrix(values.slice(3), 'zyx');
    const desc = structuredClone(app.desc);
    // 16 numbers column-major, as descriptions accept; the core's description() gives rows back.
    desc[which] = Array.from(app.core.transformFromParts(R, values.slice(0, 3)));
    const err = app.applyDescription(desc, { keepTable: true, edit: { label: `${which} ${changed.key.split(':')[1]}`, group: `bt:${changed.key}` } });
    if (err) { markInvalid(changed.input, changed.msg, err); showError(`${err}.`); } else showError('');
  }

  return {
    render,
    /** Forget typed-but-invalid text (a different robot was loaded). */
    reset() { pending = new Map(); showError(''); },
    hasPending: () => pending.size > 0,
    select(i) {
      for (const tr of els.body.rows) tr.classList.toggle('selected', Number(tr.dataset.row) === i);
    },
  };
}

