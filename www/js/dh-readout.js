// A read-only DH table for course pages (the <armature-arm> element's "table" panel): one row per
// link in the description's own convention, and in each row the joint variable's cell showing its
// value now (the offset plus q_i), so a student sees which entry the joint moves. The page's
// editable table is dh-table.js.

import { DEG, fmt, robotName, subscript, FORMULA } from './format.js';

// [field, heading, angle?] in the order each convention writes its row
const COLUMNS = {
  standard: [['theta', 'θᵢ', true], ['d', 'dᵢ', false], ['a', 'aᵢ', false], ['alpha', 'αᵢ', true]],
  modified: [['alpha', 'αᵢ₋₁', true], ['a', 'aᵢ₋₁', false], ['theta', 'θᵢ', true], ['d', 'dᵢ', false]],
};

/** The link's parameter `field` now: theta (R) or d (P) is the offset plus q_i. */
function parameter(link, field, qi) {
  const variable = (field === 'theta' && link.joint === 'R') || (field === 'd' && link.joint === 'P');
  return variable ? link[field] + qi : link[field];
}

/** `els` = { formula, table, caption } (a <p>, an empty <table>, a <p>). */
export function createDhReadout(els) {
  let desc = null;
  let units = 'deg';
  let cells = []; // { td, link, field, angle } for every value cell

  const show = (x, angle) => (angle ? (units === 'deg' ? fmt(x / DEG, 2) : fmt(x, 4)) : fmt(x, 4));

  return {
    /** Builds the rows of `description` with angles in `unitsShown` ('deg' or 'rad'). */
    build(description, unitsShown) {
      desc = description;
      units = unitsShown;
      const cols = COLUMNS[desc.convention];
      const u = units === 'deg' ? '°' : 'rad';
      els.formula.textContent = FORMULA[desc.convention];
      els.table.textContent = '';
      const caption = els.table.createCaption();
      caption.textContent = `DH parameters of ${robotName(desc.name)}, one row per link`;
      caption.className = 'visually-hidden';
      const head = els.table.createTHead().insertRow();
      for (const text of ['i', 'joint', ...cols.map(([, h, angle]) => `${h} (${angle ? u : 'm'})`)]) {
        const th = document.createElement('th');
        th.scope = 'col';
        th.textContent = text;
        head.appendChild(th);
      }
      const body = els.table.createTBody();
      cells = [];
      desc.links.forEach((link, i) => {
        const tr = body.insertRow();
        const th = document.createElement('th');
        th.scope = 'row';
        th.textContent = String(i + 1);
        tr.appendChild(th);
        tr.insertCell().textContent = link.joint;
        for (const [field, , angle] of cols) {
          const td = tr.insertCell();
          if (parameter(link, field, 1) !== link[field]) {
            td.className = 'variable';
            td.title = `${field === 'theta' ? 'θ' : 'd'}${subscript(i + 1)} = offset ${show(link[field], angle)} + q${subscript(i + 1)}`;
          }
          cells.push({ td, link, field, angle, i });
        }
      });
      els.caption.textContent = `Shaded: the joint variable as it is now, θᵢ = θ + qᵢ (revolute) or dᵢ = d + qᵢ (prismatic). Lengths in metres, angles in ${units === 'deg' ? 'degrees' : 'radians'}.`;
    },
    /** Rewrites the cells for joint values `q`. */
    update(q) {
      for (const c of cells) {
        const text = show(parameter(c.link, c.field, q[c.i]), c.angle);
        if (c.td.textContent !== text) c.td.textContent = text;
      }
    },
  };
}
