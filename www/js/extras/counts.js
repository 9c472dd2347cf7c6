// Mobility counts: the core's Grübler–Kutzbach count, loop count, the lecture's 6N − 5M and the
// symmetric-parallel-manipulator connectivity sum, for a few example mechanisms or typed input.

import { $, say, fillStats } from './ui.js';

const EXAMPLES = {
  fivebar: { space: 'planar', links: 5, freedoms: '1, 1, 1, 1, 1', legs: 2, dof: 2, note: 'Two legs (R-R each) closing on the end point: 2 freedoms, one loop.' },
  delta: { space: 'spatial', links: 8, freedoms: '1, 1, 1, 3, 3, 3, 3, 3, 3', legs: 3, dof: 3,
    note: 'Each parallelogram forearm modelled as one rod with a ball joint at each end (3-RSS). The count includes one idle spin of each rod about its own axis: 9 − 3 = 6 passive, so the platform has 3 (translations; the parallelograms keep it parallel to the base).' },
  stewart: { space: 'spatial', links: 14, freedoms: '2, 2, 2, 2, 2, 2, 1, 1, 1, 1, 1, 1, 3, 3, 3, 3, 3, 3', legs: 6, dof: 6, note: 'Six U-P-S legs (universal, prismatic, spherical); 6 freedoms, 5 loops.' },
  rrr3: { space: 'planar', links: 8, freedoms: '1, 1, 1, 1, 1, 1, 1, 1, 1', legs: 3, dof: 3, note: 'Planar 3-RRR parallel manipulator: 3 freedoms (x, y, rotation), 2 loops.' },
  serial6r: { space: 'spatial', links: 7, freedoms: '1, 1, 1, 1, 1, 1', legs: null, dof: 6, note: "An open chain for comparison: no loops; the lecture's 6N − 5M with N = 6 moving links and M = 6 one-freedom joints agrees (ERRATA 7: N excludes the ground)." },
  custom: null,
};

export function createCounts(core) {
  const form = $('gk-form'), example = $('gk-example'), msg = $('gk-msg');
  let legs = 2, dof = 2;

  function fill(name) {
    const ex = EXAMPLES[name];
    if (!ex) return;
    form.space.value = ex.space;
    form.links.value = ex.links;
    form.freedoms.value = ex.freedoms;
    legs = ex.legs; dof = ex.dof;
    $('gk-note').textContent = ex.note;
  }

  function count() {
    const links = Number(form.links.value.trim());
    const parts = form.freedoms.value.split(',').map((s) => s.trim()).filter((s) => s !== '');
    const freedoms = parts.map(Number);
    const bad = !Number.isInteger(links) || links < 1 ? form.links : freedoms.some((f) => !Number.isInteger(f) || f < 1 || f > 6) || !parts.length ? form.freedoms : null;
    form.links.toggleAttribute('aria-invalid', bad === form.links);
    form.freedoms.toggleAttribute('aria-invalid', bad === form.freedoms);
    if (bad === form.links) { say(msg, `Links N: "${form.links.value}" is not a whole number ≥ 1 — the counts shown are for the last good input.`); return; }
    if (bad) { say(msg, `Joint freedoms: want whole numbers 1 to 6, comma-separated ("${form.freedoms.value.slice(0, 40)}") — the counts shown are for the last good input.`); return; }
    let m, loops, sum, lecture = null, need = null;
    try {
      m = core.grueblerKutzbach(form.space.value, links, freedoms);
      loops = core.mechanismLoops(links, freedoms.length);
      need = core.parallelConnectivitySum(form.space.value, dof);
      if (form.space.value === 'spatial' && freedoms.every((f) => f === 1) && core.lectureDof) lecture = core.lectureDof(links - 1, freedoms.length);
    } catch (e) {
      say(msg, `${e.message} — the counts shown are for the last good input.`);
      return;
    }
    say(msg, '');
    sum = freedoms.reduce((s, f) => s + f, 0);
    const lambda = form.space.value === 'spatial' ? 6 : 3;
    const pairs = [
      ['mobility M (Grübler–Kutzbach)', `${m} = ${lambda}(${links} − 1 − ${freedoms.length}) + ${sum}`],
      ['independent loops L = J − N + 1', `${loops}`],
      ['joints J, Σ fᵢ', `${freedoms.length}, ${sum}`],
    ];
    if (example.value !== 'custom' && legs) {
      pairs.push([`symmetric parallel, m = ${legs} legs`, `L = m − 1 = ${legs - 1}`]);
      pairs.push([`limb connectivity sum for F = ${dof}`, `Σ Cₖ = (λ + 1)F − λ = ${need}${need === sum ? ' = Σ fᵢ ✓' : ` (but Σ fᵢ = ${sum})`}`]);
    }
    if (lecture !== null) pairs.push(["lecture's 6N − 5M (N moving links)", `${lecture}`]);
    fillStats($('gk-out'), pairs);
  }

  example.addEventListener('change', () => { fill(example.value); if (example.value !== 'custom') count(); });
  form.addEventListener('input', (e) => { if (e.target !== example) { example.value = 'custom'; $('gk-note').textContent = ''; } });
  form.addEventListener('submit', (e) => { e.preventDefault(); count(); });
  fill('fivebar');
  count();
  return { count };
}
