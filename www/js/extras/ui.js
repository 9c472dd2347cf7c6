// Small DOM helpers for the extras page: inline messages, reading typed numbers (the main page's
// parser: "pi/2", "0.4318", "-3*pi/4"), marking bad fields without touching their text.

import { parseNumber, readCell, fmt, DEG } from '../format.js';

export const $ = (id) => document.getElementById(id);

/** Shows `text` in the message element `el` (hides it for empty text). */
export function say(el, text) {
  el.hidden = !text;
  el.textContent = text || '';
}

/**
 * Reads the numbers typed in `inputs` (`scale` multiplies each; DEG reads degrees, with `pi` still
 * radians as on the main page). Marks bad fields with
 * aria-invalid and returns { values } or { error } naming the field by its label text.
 */
export function readNumbers(inputs, scale = 1) {
  const values = [];
  let error = null;
  for (const input of inputs) {
    // fields in degrees read through readCell: pi always means radians (pi/2 is 90°, not 1.57°)
    const angle = scale === DEG;
    const r = angle ? readCell(input.value, true, 'deg') : parseNumber(input.value);
    const name = input.dataset.name || input.closest('label')?.textContent.trim() || input.name || input.id;
    if (r.error) {
      input.setAttribute('aria-invalid', 'true');
      if (!error) error = `${name}: ${r.error}`;
    } else {
      input.removeAttribute('aria-invalid');
      values.push(angle ? r.value : r.value * scale);
    }
  }
  return error ? { error } : { values };
}

/** Writes numbers into inputs (display text; `scale` divides, e.g. DEG). */
export function writeNumbers(inputs, values, scale = 1, decimals = 4) {
  inputs.forEach((input, i) => {
    input.value = String(+(values[i] / scale).toFixed(decimals));
    input.removeAttribute('aria-invalid');
  });
}

/** Length with unit: "0.1234 m", compact (small values in mm). */
export function fmtLen(x, decimals = 4) {
  return `${fmt(x, decimals)} m`;
}
/** A point as "(x, y, z) m". */
export function fmtPoint(p, decimals = 4) {
  return `(${Array.from(p, (v) => fmt(v, decimals)).join(', ')}) m`;
}
/** Angle in degrees with unit. */
export function fmtDeg(rad, decimals = 2) {
  return `${fmt(rad / DEG, decimals)}°`;
}

/** Copies text to the clipboard; falls back to a selected textarea. Resolves to true on success. */
export async function copyText(text) {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    const t = document.createElement('textarea');
    t.value = text;
    t.setAttribute('readonly', '');
    t.style.position = 'fixed';
    t.style.opacity = '0';
    document.body.append(t);
    t.select();
    let ok = false;
    try { ok = document.execCommand('copy'); } catch { ok = false; }
    t.remove();
    return ok;
  }
}

/** A definition list from [term, value] pairs. */
export function fillStats(dl, pairs) {
  dl.replaceChildren();
  for (const [k, v] of pairs) {
    const dt = document.createElement('dt');
    dt.textContent = k;
    const dd = document.createElement('dd');
    dd.textContent = v;
    dl.append(dt, dd);
  }
}

/** Element helper: el('td', { class: 'x' }, 'text'). */
export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

export { DEG, fmt };
