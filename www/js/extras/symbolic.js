// Symbolic forward kinematics section: a preset, a pasted description or the main page's link
// fragment in; the core's closed-form A_i and 0T_n (MathML it typesets, LaTeX for copying) out.

import { decodeState } from '../url-state.js';
import { $, say, copyText, el, fmt, DEG } from './ui.js';

const FORMULAS = {
  standard: 'standard DH: Aᵢ = Rz(θᵢ) Tz(dᵢ) Tx(aᵢ) Rx(αᵢ)',
  modified: 'modified DH (Craig): Aᵢ = Rx(αᵢ₋₁) Tx(aᵢ₋₁) Rz(θᵢ) Tz(dᵢ)',
};

/** Reads `#robot=...` / `#desc=...` (the main page's fragment) if the fragment holds one. */
export function descriptionFromFragment(core, hash) {
  const frag = hash.replace(/^#/, '');
  if (!/(^|&)(robot|desc)=/.test(frag)) return null;
  const s = decodeState(frag); // throws naming the bad part
  if (s.desc) return { desc: s.desc, source: 'the link (#desc=…)' };
  const robot = core.Robot.preset(s.presetName);
  const desc = robot.description();
  robot.free();
  return { desc, preset: s.presetName, source: `the link (#robot=${s.presetName})` };
}

export function createSymbolic(core, { presets, onArm }) {
  const select = $('sym-preset'), text = $('sym-json'), err = $('sym-error'), status = $('sym-copy-status');
  const state = { desc: null, result: null, source: '' };

  for (const p of presets) select.append(el('option', { value: p.name, text: p.label }));
  select.append(el('option', { value: 'custom', text: 'custom (the JSON below)' }));

  function figure(m, title) {
    const copy = el('button', { type: 'button', text: 'Copy LaTeX', 'aria-label': `Copy ${title} as LaTeX` });
    copy.addEventListener('click', () => copyLatex(m.latex, title));
    const cap = el('figcaption', {}, el('span', { text: title }), copy);
    const math = el('div', { class: 'math' });
    math.innerHTML = m.mathml; // the core's Presentation MathML (no user text in it)
    return el('figure', { 'data-name': title }, cap, math);
  }

  async function copyLatex(latex, title) {
    const ok = await copyText(latex);
    say(status, ok ? `Copied the LaTeX of ${title}.` : `Could not reach the clipboard: the LaTeX of ${title} is in the box below, select and copy it.`);
    if (!ok) { $('sym-latex-src').value = latex; $('sym-latex-box').open = true; }
  }

  function render() {
    const r = state.result, n = r.links.length;
    $('sym-caption').textContent = `${state.desc.name ?? 'arm'} (${n} joints) — ${FORMULAS[r.convention] ?? r.convention}; from ${state.source}.`;
    $('sym-errata').hidden = !/puma/i.test(state.desc.name ?? '');
    $('sym-total').replaceChildren(figure(r.total, `⁰T${subscript(n)} (tool position in the last column)`));
    $('sym-entries').replaceChildren(...entries(r.total.mathml, r.total.factoredMathml));
    $('sym-links').replaceChildren(...r.links.map((m, i) => figure(m, `${superscript(i)}A${subscript(i + 1)}`)));
    const table = $('sym-symbols');
    table.replaceChildren(el('tr', {}, el('th', { scope: 'col', text: 'symbol' }), el('th', { scope: 'col', text: 'LaTeX' }), el('th', { scope: 'col', text: 'value' })));
    for (const s of r.symbols) {
      const angle = s.name.startsWith('theta');
      const constant = angle ? `${fmt(s.value / DEG, 3)}°` : `${fmt(s.value, 5)} m`;
      const value = s.variable ? `joint variable q (constant offset ${constant})` : constant;
      table.append(el('tr', {}, el('th', { scope: 'row', text: pretty(s.name) }), el('td', { text: s.latex }), el('td', { text: value })));
    }
    $('sym-latex-src').value = allLatex();
  }

  /**
   * The entries of 0T_n one by one (r_ij of the rotation, p_x, p_y, p_z), each its own MathML
   * equation made from the core's matrix cells: long entries read better (and scroll alone on a
   * phone) than inside the whole matrix.
   */
  function entries(mathml, factored) {
    const holder = document.createElement('div');
    holder.innerHTML = mathml;
    const out = [];
    holder.querySelectorAll('mtable > mtr').forEach((tr, i) => {
      if (i > 2) return; // the constant bottom row 0 0 0 1
      tr.querySelectorAll(':scope > mtd').forEach((td, j) => {
        const lhs = j < 3 ? `<msub><mi>r</mi><mn>${i + 1}${j + 1}</mn></msub>` : `<msub><mi>p</mi><mi>${'xyz'[i]}</mi></msub>`;
        const div = el('div', { class: 'entry' });
        div.innerHTML = `<math><mrow>${lhs}<mo>=</mo>${td.innerHTML}</mrow></math>`;
        out.push(div);
        // the lecture's factored form beside it, where it differs (c1(...) - s1(...))
        const f = factored?.[i]?.[j];
        if (f && f.replace(/<\/?mrow>/g, '') !== td.innerHTML.replace(/<\/?mrow>/g, '')) {
          const fd = el('div', { class: 'entry-factored' });
          fd.innerHTML = `<math><mrow><mo>=</mo>${f}</mrow></math>`;
          fd.setAttribute('aria-label', 'factored as in the lecture');
          out.push(fd);
        }
      });
    });
    return out;
  }

  function allLatex() {
    const r = state.result;
    return [...r.links.map((m) => m.latex), r.total.latex].join('\n\n');
  }

  /** Derives from `desc`; on error keeps the last result and returns the message. */
  function apply(desc, source, preset = null) {
    let result;
    try {
      result = core.symbolicFkine(desc);
    } catch (e) {
      return e.message;
    }
    state.desc = desc;
    state.preset = preset;
    state.result = result;
    state.source = source;
    render();
    return null;
  }

  /** Shows preset `name`; `keepMessage` leaves a message about an unusable link in place. */
  function usePreset(name, keepMessage = false) {
    const robot = core.Robot.preset(name);
    const desc = robot.description();
    robot.free();
    const e = apply(desc, `the preset ${name}`, name);
    if (e) { say(err, `${e} — the matrices shown are still those of ${state.desc?.name ?? 'the last arm'}.`); return; }
    text.value = formatDescription(desc);
    text.removeAttribute('aria-invalid');
    if (!keepMessage) say(err, '');
    onArm?.(desc, name);
  }

  select.addEventListener('change', () => {
    if (select.value === 'custom') { $('sym-json-box').open = true; text.focus(); return; }
    usePreset(select.value);
  });
  $('sym-json-apply').addEventListener('click', () => {
    let desc;
    try {
      desc = JSON.parse(text.value);
    } catch (e) {
      text.setAttribute('aria-invalid', 'true');
      say(err, `Not valid JSON (${e.message}); the matrices shown are still those of ${state.desc?.name ?? 'the last arm'}.`);
      return;
    }
    const e = apply(desc, 'the pasted description');
    if (e) {
      text.setAttribute('aria-invalid', 'true');
      say(err, `${e} — the matrices shown are still those of ${state.desc?.name ?? 'the last arm'}.`);
      return;
    }
    text.removeAttribute('aria-invalid');
    say(err, '');
    select.value = 'custom';
    onArm?.(desc, null);
  });
  $('sym-json-current').addEventListener('click', () => { text.value = formatDescription(state.desc); text.removeAttribute('aria-invalid'); say(err, ''); });
  $('sym-copy-all').addEventListener('click', () => copyLatex(allLatex(), 'all the matrices'));
  $('sym-copy-link').addEventListener('click', async () => {
    // the main page's fragment form: robot=<preset> for an unmodified preset, else desc=<JSON>
    const p = new URLSearchParams();
    if (state.preset) p.set('robot', state.preset); else p.set('desc', JSON.stringify(state.desc));
    const url = `${location.origin}${location.pathname}#${p}`;
    const ok = await copyText(url);
    say(status, ok ? 'Copied a link that opens this page with this arm.' : `Could not reach the clipboard; the link is: ${url}`);
  });

  // A latex fallback box (also handy for reading the source).
  const box = el('details', { id: 'sym-latex-box' }, el('summary', { text: 'LaTeX source' }));
  const label = el('label', { for: 'sym-latex-src', class: 'block-label', text: 'LaTeX of every matrix (read-only)' });
  const src = el('textarea', { id: 'sym-latex-src', rows: '6', readonly: '', spellcheck: 'false' });
  box.append(label, src);
  $('sec-symbolic').append(box);

  /** Starts from the link fragment if it names an arm, else from `fallback`. */
  function start(fallback) {
    let fromLink = null;
    try {
      fromLink = descriptionFromFragment(core, location.hash);
    } catch (e) {
      say(err, `The link's arm could not be read: ${e.message}`);
      $('sym-json-box').open = true;
    }
    if (fromLink) {
      const e = apply(fromLink.desc, fromLink.source, fromLink.preset ?? null);
      if (!e) {
        text.value = formatDescription(fromLink.desc);
        select.value = fromLink.preset && [...select.options].some((o) => o.value === fromLink.preset) ? fromLink.preset : 'custom';
        onArm?.(fromLink.desc, fromLink.preset ?? null);
        return;
      }
      say(err, `The link's arm was refused: ${e}`);
      $('sym-json-box').open = true;
    }
    select.value = fallback;
    usePreset(fallback, true);
  }

  return { state, start, apply };
}

/** A description as readable JSON: one line per link, matrices as one line of rows. */
function formatDescription(desc) {
  const field = ([k, v]) => `  ${JSON.stringify(k)}: ${k === 'links' && Array.isArray(v) ? `[\n${v.map((l) => `    ${JSON.stringify(l)}`).join(',\n')}\n  ]` : JSON.stringify(v)}`;
  return `{\n${Object.entries(desc).map(field).join(',\n')}\n}`;
}

const SUB = '₀₁₂₃₄₅₆₇₈₉', SUP = '⁰¹²³⁴⁵⁶⁷⁸⁹';
/** "theta_1" -> θ₁, "a_2" -> a₂. */
const pretty = (name) => name.replace(/^theta/, 'θ').replace(/_(\d+)$/, (_, d) => subscript(d));
const subscript = (n) => String(n).replace(/\d/g, (d) => SUB[d]);
const superscript = (n) => String(n).replace(/\d/g, (d) => SUP[d]);
