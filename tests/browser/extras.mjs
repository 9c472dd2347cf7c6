// The "beyond the serial arm" page (www/extras.html) in real headless Chromium (Debian's
// /usr/bin/chromium driven by playwright-core). Serves the site itself, runs every check, saves
// screenshots into tests/browser/screenshots/extras-*.png, prints what it checked and exits
// non-zero on any failure. No timing is asserted.
//
// usage: node tests/browser/extras.mjs            (serves www/, after scripts/build.sh web)
//        ARMATURE_SITE=/tmp/extras-site node tests/browser/extras.mjs

import { chromium } from 'playwright-core';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from '../../scripts/serve.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '../..');
const site = path.resolve(process.env.ARMATURE_SITE || path.join(root, 'www'));
const shots = path.join(here, 'screenshots');
fs.mkdirSync(shots, { recursive: true });
if (!fs.existsSync(path.join(site, 'pkg-extras/index.js'))) {
  console.error(`${site}/pkg-extras/index.js is missing: build the wasm package first (scripts/build.sh web)`);
  process.exit(1);
}

const server = await serve(site, 0); // port 0: the system picks a free one (other engineers serve too)
const PORT = server.address().port;
const BASE = `http://127.0.0.1:${PORT}/extras.html`;
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
});

const results = [];
const consoleProblems = [];
async function check(name, fn) {
  try {
    const detail = await fn();
    results.push({ name, ok: true });
    console.log(`  ok    ${name}${detail ? ` — ${detail}` : ''}`);
  } catch (e) {
    results.push({ name, ok: false });
    console.log(`  FAIL  ${name}\n        ${String((e && e.stack) || e).split('\n').slice(0, 3).join('\n        ')}`);
  }
}
function assert(cond, message) {
  if (!cond) throw new Error(message);
}

async function openPage(fragment = '', viewport = { width: 1280, height: 900 }) {
  const page = await browser.newPage({ viewport, deviceScaleFactor: 2 });
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') consoleProblems.push(`${fragment || '/'} @${viewport.width}: console ${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => consoleProblems.push(`${fragment || '/'} @${viewport.width}: page error: ${e.message}`));
  await page.goto(BASE + fragment);
  await page.waitForFunction(() => document.body.dataset.ready === '1', null, { timeout: 30000 });
  return page;
}

/** Pixels of a canvas that are clearly coloured (not grey / white / transparent). */
function colouredPixels(page, id) {
  return page.evaluate((id) => {
    // read a copy (reading the page's own canvas back would slow its later drawing)
    const src = document.getElementById(id);
    const c = document.createElement('canvas');
    c.width = src.width; c.height = src.height;
    const ctx = c.getContext('2d', { willReadFrequently: true });
    ctx.drawImage(src, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (d[i + 3] > 128 && Math.max(d[i], d[i + 1], d[i + 2]) - Math.min(d[i], d[i + 1], d[i + 2]) > 40) n++;
    }
    return n;
  }, id);
}
const frame = () => new Promise((r) => setTimeout(r, 0));
async function settle(page) {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}
async function typeInto(page, selector, text) {
  await page.fill(selector, text);
}
const num = (s) => Number(String(s).replace('−', '-'));

console.log(`extras page from ${site}`);
const page = await openPage();
let coreMissing = [];

await check('every section starts (no section reports a failure)', async () => {
  const { errors, missing } = await page.evaluate(() => ({ errors: window.__extras.errors, missing: window.__extras.missing }));
  coreMissing = missing;
  assert(missing.length === 0, `the core package lacks ${missing.join(', ')} (stale pkg-extras/? rebuild it)`);
  assert(errors.length === 0, `section errors: ${errors.join('; ')}`);
  const started = await page.evaluate(() => Object.entries(window.__extras.sections).filter(([, v]) => v).map(([k]) => k));
  for (const s of ['symbolic', 'delta', 'fivebar', 'counts', 'frames', 'tendon', 'workspace']) assert(started.includes(s), `section ${s} did not start (started: ${started})`);
  return started.join(', ');
});

if (coreMissing.length) {
  // the sections that need them are disabled: every further check would only time out
  console.log(`\nextras.mjs: stopped — the wasm package in ${site}/pkg-extras is missing parts of the API the page needs`);
  await browser.close();
  server.close();
  process.exit(1);
}

await check('each canvas section renders coloured pixels at device resolution', async () => {
  await settle(page);
  const out = [];
  for (const id of ['delta-canvas', 'fivebar-canvas', 'frames-canvas', 'tendon-canvas', 'ws-canvas', 'ws-legend']) {
    const n = await colouredPixels(page, id);
    assert(n > 200, `${id}: only ${n} coloured pixels`);
    const dims = await page.evaluate((id) => { const c = document.getElementById(id); const r = c.getBoundingClientRect(); return [c.width, c.height, r.width, r.height]; }, id);
    assert(Math.abs(dims[0] - Math.round(dims[2] * 2)) <= 1 && Math.abs(dims[1] - Math.round(dims[3] * 2)) <= 1, `${id}: backing store ${dims[0]}x${dims[1]} for ${dims[2]}x${dims[3]} CSS px at DPR 2`);
    out.push(`${id} ${n}`);
  }
  return out.join(', ');
});

await check('symbolic Puma 560: MathML for A1..A6 and 0T6 with c23 / s23 terms, entry list (p_z = … d4 c23), LaTeX source', async () => {
  const info = await page.evaluate(() => ({
    total: document.querySelector('#sym-total math')?.textContent ?? '',
    links: document.querySelectorAll('#sym-links math').length,
    mtable: document.querySelectorAll('#sym-total math mtable mtr').length,
    latex: document.getElementById('sym-latex-src').value,
    caption: document.getElementById('sym-caption').textContent,
  }));
  assert(info.links === 6, `${info.links} link matrices`);
  assert(info.mtable === 4, `0T6 has ${info.mtable} rows`);
  assert(/c23/.test(info.total) && /s23/.test(info.total), `0T6 text lacks c23/s23: ${info.total.slice(0, 120)}`);
  assert(info.latex.includes('c_{23}') && info.latex.includes('\\begin{bmatrix}'), 'LaTeX source lacks c_{23} or a bmatrix');
  assert(/standard DH/.test(info.caption), `caption states no convention: ${info.caption}`);
  const entries = await page.evaluate(() => Array.from(document.querySelectorAll('#sym-entries .entry math'), (m) => m.textContent.replace(/\u2062/g, '')));
  assert(entries.length === 12 && entries[11].startsWith('pz=') && entries[11].includes('d4c23'), `entry list: ${entries.length}, last ${entries[11]}`);
  // the lecture's factored form beside the expanded one: r11 = c1(c23(...) - s23s5c6) - s1(...)
  const factored = await page.evaluate(() => Array.from(document.querySelectorAll('#sym-entries .entry-factored math'), (m) => m.textContent.replace(/\u2062/g, '')));
  assert(factored.length >= 6 && factored[0].startsWith('=c1(c23(') && factored[0].includes('−s1('), `factored entries: ${factored.length}, first ${factored[0]}`);
  const bbox = await page.evaluate(() => document.querySelector('#sym-total math').getBoundingClientRect().height);
  assert(bbox > 40, `0T6 typeset height ${bbox}px (MathML not laid out as a table?)`);
  return `0T6 typeset ${Math.round(bbox)} px high; r11 factored ${factored[0]}`;
});

await check('symbolic: planar 3R gives c123; Copy LaTeX reports the copy', async () => {
  await page.selectOption('#sym-preset', 'planar3');
  const t = await page.evaluate(() => document.querySelector('#sym-total math').textContent);
  assert(t.includes('c123') && t.includes('s123'), `planar3 0T3 lacks c123: ${t.slice(0, 80)}`);
  await page.context().grantPermissions(['clipboard-read', 'clipboard-write'], { origin: `http://127.0.0.1:${PORT}` });
  await page.click('#sym-total figcaption button');
  await page.waitForFunction(() => document.getElementById('sym-copy-status').textContent !== '');
  const status = await page.textContent('#sym-copy-status');
  let clip = '';
  try { clip = await page.evaluate(() => navigator.clipboard.readText()); } catch { clip = ''; }
  assert(/Copied|clipboard/.test(status), status);
  assert(clip === '' || clip.includes('c_{123}'), `clipboard holds ${clip.slice(0, 60)}`);
  await page.click('#sym-copy-link');
  await page.waitForFunction(() => /link/.test(document.getElementById('sym-copy-status').textContent));
  let link = '';
  try { link = await page.evaluate(() => navigator.clipboard.readText()); } catch { link = ''; }
  assert(link === '' || link.endsWith('extras.html#robot=planar3'), `copied link ${link}`);
  await page.selectOption('#sym-preset', 'puma560');
  const errata = await page.evaluate(() => !document.getElementById('sym-errata').hidden);
  assert(errata, 'the Puma errata note is not shown');
  return `${status}${clip ? ' (clipboard checked)' : ''}; link ${link || '(clipboard not readable)'}`;
});

await check('symbolic bad input: invalid JSON and a refused description are flagged; text and matrices stay', async () => {
  await page.click('#sym-json-box summary');
  const bad = '{"convention": "standard", "links": [ {"joint": "R", "a": 0';
  await typeInto(page, '#sym-json', bad);
  await page.click('#sym-json-apply');
  let s = await page.evaluate(() => ({ msg: document.getElementById('sym-error').textContent, hidden: document.getElementById('sym-error').hidden,
    invalid: document.getElementById('sym-json').getAttribute('aria-invalid'), text: document.getElementById('sym-json').value, total: document.querySelector('#sym-total math').textContent }));
  assert(!s.hidden && /JSON/.test(s.msg), `no JSON error shown: ${s.msg}`);
  assert(s.invalid === 'true' && s.text === bad, 'the typed text was not kept or not marked');
  assert(s.total.includes('c23'), 'the last good matrices were lost');
  const refused = '{"convention": "standard", "links": [{"joint": "X", "a": 0, "alpha": 0, "d": 0, "theta": 0}]}';
  await typeInto(page, '#sym-json', refused);
  await page.click('#sym-json-apply');
  s = await page.evaluate(() => ({ msg: document.getElementById('sym-error').textContent, text: document.getElementById('sym-json').value, total: document.querySelector('#sym-total math').textContent }));
  assert(/links\[0\]\.joint/.test(s.msg), `the core's message naming the field is not shown: ${s.msg}`);
  assert(s.text === refused && s.total.includes('c23'), 'text or last good matrices lost');
  await page.screenshot({ path: path.join(shots, 'extras-symbolic-bad-input.png'), clip: await page.evaluate(() => { const r = document.getElementById('sec-symbolic').getBoundingClientRect(); return { x: 0, y: r.top + scrollY, width: innerWidth, height: Math.min(r.height, 900) }; }) });
  // a good custom description (a 2R arm) is accepted and derived
  const good = '{"name": "my 2R", "convention": "standard", "links": [{"joint": "R", "a": 0.5, "alpha": 0, "d": 0, "theta": 0}, {"joint": "R", "a": 0.3, "alpha": 0, "d": 0, "theta": 0}]}';
  await typeInto(page, '#sym-json', good);
  await page.click('#sym-json-apply');
  s = await page.evaluate(() => ({ hidden: document.getElementById('sym-error').hidden, total: document.querySelector('#sym-total math').textContent, preset: document.getElementById('sym-preset').value }));
  assert(s.hidden && s.total.includes('c12') && s.preset === 'custom', `custom 2R not derived: ${s.total.slice(0, 60)}`);
  await page.selectOption('#sym-preset', 'puma560');
  return 'JSON error, core error (links[0].joint), then a custom 2R with c12';
});

await check('Delta typed target -> IK angles -> FK back to the target', async () => {
  await page.locator('#sec-delta').scrollIntoViewIfNeeded();
  const target = [0.05, -0.03, -0.75];
  for (const [i, v] of target.entries()) await typeInto(page, `#delta-${'xyz'[i]}`, String(v));
  await page.click('#delta-target-form button[type=submit]');
  const status = await page.textContent('#delta-ik-status');
  assert(/^IK\b/.test(status) && /lands/.test(status), `IK status: ${status}`);
  const angles = await page.evaluate(() => ['delta-t1', 'delta-t2', 'delta-t3'].map((id) => document.getElementById(id).value));
  assert(angles.every((a) => Number.isFinite(Number(a))), `angles ${angles}`);
  // FK of the displayed angles: the page puts the chosen root back into the target fields
  for (const id of ['delta-x', 'delta-y', 'delta-z']) await typeInto(page, `#${id}`, '0');
  await page.click('#delta-angles-form button[type=submit]');
  // the angles as displayed (4 decimals of a degree) go through FK: back to the target within their rounding
  const back = await page.evaluate(() => Array.from(window.__extras.sections.delta.state.fk.position));
  const err = Math.hypot(...back.map((v, i) => v - target[i]));
  assert(err < 1e-5, `FK(IK(target)) = ${back} (error ${err} m)`);
  const fields = await page.evaluate(() => ['delta-x', 'delta-y', 'delta-z'].map((id) => Number(document.getElementById(id).value)));
  assert(Math.hypot(...fields.map((v, i) => v - back[i])) < 1e-4, `target fields ${fields} do not show the FK result`);
  const roots = await page.evaluate(() => document.querySelectorAll('#delta-results .fk-solutions li').length);
  assert(roots >= 1, 'no FK roots listed');
  return `angles ${angles.map((a) => `${(+a).toFixed(3)}°`).join(', ')}; FK back within ${err.toExponential(1)} m; ${roots} root(s) listed`;
});

await check('Delta drag and keys: moving the target solves IK and FK of the new angles is the new target', async () => {
  const before = await page.evaluate(() => Array.from(window.__extras.sections.delta.state.angles));
  const at = await page.evaluate(() => document.getElementById('delta-canvas').getBoundingClientRect().toJSON());
  const px = await page.evaluate(() => window.__extras.sections.delta.targetPixel());
  assert(px, 'no target pixel');
  await page.mouse.move(at.x + px[0], at.y + px[1]);
  await page.mouse.down();
  for (let k = 1; k <= 5; k++) await page.mouse.move(at.x + px[0] + 6 * k, at.y + px[1] + 4 * k);
  await page.mouse.up();
  const s = await page.evaluate(() => { const st = window.__extras.sections.delta.state; return { angles: Array.from(st.angles), target: st.target, pos: Array.from(st.fk.position), bad: st.unreachable }; });
  assert(!s.bad, `drag ended unreachable: ${s.bad}`);
  const moved = Math.hypot(...s.angles.map((a, i) => a - before[i]));
  assert(moved > 1e-3, 'the drag did not change the motor angles');
  const err = Math.hypot(...s.pos.map((v, i) => v - s.target[i]));
  assert(err < 1e-9, `FK(IK) after drag off by ${err}`);
  const fields = await page.evaluate(() => ['delta-x', 'delta-y', 'delta-z'].map((id) => Number(document.getElementById(id).value)));
  assert(Math.hypot(...fields.map((v, i) => v - s.target[i])) < 1e-5, 'target fields do not follow the drag');
  // the keyboard path: shift + arrow moves the target 5 mm in x, Page Down 5 mm down
  await page.focus('#delta-canvas');
  await page.keyboard.press('Shift+ArrowRight');
  await page.keyboard.press('PageDown');
  const k = await page.evaluate(() => { const st = window.__extras.sections.delta.state; return { target: st.target, pos: Array.from(st.fk.position) }; });
  assert(Math.abs(k.target[0] - s.target[0] - 0.005) < 1e-12 && Math.abs(k.target[2] - s.target[2] + 0.005) < 1e-12, `keys moved the target to ${k.target}`);
  assert(Math.hypot(...k.pos.map((v, i) => v - k.target[i])) < 1e-9, 'FK(IK) after the key moves');
  return `angles moved by ${moved.toFixed(4)} rad; FK error ${err.toExponential(1)} m; keyboard moves solved too`;
});

await check('Delta unreachable target is reported; the last good pose and typed text stay', async () => {
  const before = await page.evaluate(() => Array.from(window.__extras.sections.delta.state.angles));
  await typeInto(page, '#delta-x', '0');
  await typeInto(page, '#delta-y', '0');
  await typeInto(page, '#delta-z', '-5');
  await page.click('#delta-target-form button[type=submit]');
  const s = await page.evaluate(() => ({ status: document.getElementById('delta-ik-status').textContent, cls: document.getElementById('delta-ik-status').className,
    view: document.getElementById('delta-view-status'), angles: Array.from(window.__extras.sections.delta.state.angles), z: document.getElementById('delta-z').value }));
  const viewText = await page.evaluate(() => ({ hidden: document.getElementById('delta-view-status').hidden, text: document.getElementById('delta-view-status').textContent }));
  assert(/unreachable/i.test(s.status) && /fail/.test(s.cls), `status: ${s.status}`);
  assert(!viewText.hidden && /nreachable/.test(viewText.text), 'no status over the drawing');
  assert(s.angles.every((a, i) => a === before[i]), 'the last good angles changed');
  assert(s.z === '-5', 'typed text lost');
  await settle(page);
  await page.locator('#sec-delta').screenshot({ path: path.join(shots, 'extras-delta-unreachable.png') });
  return s.status.slice(0, 110);
});

await check('Delta bad typed number is flagged; angles and the other fields stay', async () => {
  const before = await page.evaluate(() => Array.from(window.__extras.sections.delta.state.angles));
  await typeInto(page, '#delta-z', '-0.7');
  await typeInto(page, '#delta-x', '0.1abc');
  await page.click('#delta-target-form button[type=submit]');
  const s = await page.evaluate(() => ({ msg: document.getElementById('delta-target-msg'), inv: document.getElementById('delta-x').getAttribute('aria-invalid'), x: document.getElementById('delta-x').value, z: document.getElementById('delta-z').value, angles: Array.from(window.__extras.sections.delta.state.angles) }));
  const msg = await page.evaluate(() => ({ hidden: document.getElementById('delta-target-msg').hidden, text: document.getElementById('delta-target-msg').textContent }));
  assert(!msg.hidden && /^x/.test(msg.text), `message: ${msg.text}`);
  assert(s.inv === 'true' && s.x === '0.1abc' && s.z === '-0.7', 'field not marked or text lost');
  assert(s.angles.every((a, i) => a === before[i]), 'angles changed on bad input');
  // Delta dimensions: a negative forearm is refused by the core, naming the field
  await page.click('#delta-params-form >> xpath=ancestor::details/summary');
  await typeInto(page, '#delta-params-form input[name=forearm]', '-1');
  await page.click('#delta-params-form button[type=submit]');
  const p = await page.evaluate(() => ({ text: document.getElementById('delta-params-msg').textContent, forearm: window.__extras.sections.delta.state.delta.params().forearm }));
  assert(/forearm/.test(p.text) && p.forearm === 0.8, `params: ${p.text} / ${p.forearm}`);
  await typeInto(page, '#delta-params-form input[name=forearm]', '0.8');
  await typeInto(page, '#delta-x', '0');
  await page.click('#delta-target-form button[type=submit]');
  return `${msg.text.slice(0, 60)}; ${p.text.slice(0, 60)}`;
});

await check('five-bar: typed end point, drag, keyboard nudge, typed motor angles (FK roots), singular pose reported, unreachable point', async () => {
  await page.locator('#sec-fivebar').scrollIntoViewIfNeeded();
  await typeInto(page, '#fb-x', '0.05');
  await typeInto(page, '#fb-y', '0.3');
  await page.click('#fivebar-form button[type=submit]');
  let s = await page.evaluate(() => { const st = window.__extras.sections.fivebar.state; return { t: st.target, end: Array.from(st.end), n: st.solutions.length / 2, bad: st.unreachable }; });
  assert(!s.bad && Math.hypot(s.end[0] - 0.05, s.end[1] - 0.3) < 1e-9, `FK(IK) ${s.end}`);
  // a drag on the drawing: the end point follows the pointer (IK, then FK back to it)
  const box = await page.locator('#fivebar-canvas').boundingBox();
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.3);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.55, box.y + box.height * 0.25, { steps: 4 });
  await page.mouse.up();
  const dr = await page.evaluate(() => { const st = window.__extras.sections.fivebar.state; return { t: st.target, end: Array.from(st.end), bad: st.unreachable }; });
  assert(!dr.bad && Math.hypot(dr.end[0] - dr.t[0], dr.end[1] - dr.t[1]) < 1e-9 && Math.abs(dr.t[0] - 0.05) > 1e-4, `five-bar drag: ${JSON.stringify(dr)}`);
  await typeInto(page, '#fb-x', '0.05');
  await page.click('#fivebar-form button[type=submit]');
  await page.focus('#fivebar-canvas');
  await page.keyboard.press('ArrowRight');
  s = await page.evaluate(() => ({ t: window.__extras.sections.fivebar.state.target, x: document.getElementById('fb-x').value }));
  assert(Math.abs(s.t[0] - 0.055) < 1e-12 && Math.abs(Number(s.x) - 0.055) < 1e-9, `arrow key moved to ${s.t}`);
  await typeInto(page, '#fb-x', '0');
  await typeInto(page, '#fb-y', '0.9');
  await page.click('#fivebar-form button[type=submit]');
  const st = await page.textContent('#fb-status');
  assert(/unreachable/i.test(st), st);
  // typed motor angles -> FK (every root listed, the assembly mode's one chosen); the folded pose is singular
  await typeInto(page, '#fb-t1', '120');
  await typeInto(page, '#fb-t2', '60');
  await page.click('#fivebar-fk-form button[type=submit]');
  const fk = await page.evaluate(() => { const st = window.__extras.sections.fivebar.state; return { a: st.angles, end: Array.from(st.end), x: document.getElementById('fb-x').value, roots: document.querySelectorAll('#fb-results ol[aria-label^=Forward] li').length }; });
  assert(Math.abs(fk.a[0] - 120 * Math.PI / 180) < 1e-12 && fk.roots === 2 && Math.abs(Number(fk.x) - fk.end[0]) < 1e-5, `five-bar FK: ${JSON.stringify(fk)}`);
  await page.click('#fb-singular');
  const sing = await page.evaluate(() => window.__extras.sections.fivebar.state.singularity.singular);
  const singText = await page.evaluate(() => ({ view: document.getElementById('fivebar-view-status').textContent, dl: document.getElementById('fb-stats').textContent }));
  assert(sing === true && /Singular/.test(singText.view) && /singularyes/.test(singText.dl.replace(/\s/g, '')), `singular pose not reported: ${singText.view} / ${singText.dl}`);
  const dl = await page.textContent('#fb-stats');
  assert(/direct-singularity/.test(dl) && /singular/.test(dl), 'no singularity report');
  await typeInto(page, '#fb-x', '0.02');
  await typeInto(page, '#fb-y', '0.32');
  await page.click('#fivebar-form button[type=submit]');
  // dimensions: a negative length is refused by the core (message names it), the linkage stays
  await page.click('#fb-params-form >> xpath=ancestor::details/summary');
  const cellsBefore = await page.evaluate(() => window.__extras.sections.fivebar.state.grid.cells.length);
  await typeInto(page, '#fb-params-form input[name=b1]', '-0.3');
  await page.click('#fb-params-form button[type=submit]');
  const pm = await page.evaluate(() => ({ msg: document.getElementById('fb-params-msg').textContent, v: document.querySelector('#fb-params-form input[name=b1]').value, end: Array.from(window.__extras.sections.fivebar.state.end) }));
  assert(/distal/.test(pm.msg) && pm.v === '-0.3' && Math.hypot(pm.end[0] - 0.02, pm.end[1] - 0.32) < 1e-9, `five-bar dimensions: ${pm.msg}`);
  await typeInto(page, '#fb-params-form input[name=b1]', '0.35');
  await page.click('#fb-params-form button[type=submit]');
  const ok = await page.evaluate(() => ({ hidden: document.getElementById('fb-params-msg').hidden, end: Array.from(window.__extras.sections.fivebar.state.end), t: window.__extras.sections.fivebar.state.target }));
  assert(ok.hidden && Math.hypot(ok.end[0] - ok.t[0], ok.end[1] - ok.t[1]) < 1e-9, 'new dimensions not applied');
  await typeInto(page, '#fb-params-form input[name=b1]', '0.3');
  await page.click('#fb-params-form button[type=submit]');
  assert(cellsBefore > 0, 'no workspace grid');
  await settle(page);
  await page.locator('#sec-fivebar').screenshot({ path: path.join(shots, 'extras-fivebar.png') });
  return st.slice(0, 90);
});

await check('five-bar: a refused typed end point\'s message goes once a button writes good numbers there; Delta FK at motor angles beyond the limits says so; a refused dimension is named as its field is; the workspace chooser says a convention once', async () => {
  await page.locator('#sec-fivebar').scrollIntoViewIfNeeded();
  await typeInto(page, '#fb-x', '0,1');
  await page.click('#fivebar-form button[type=submit]');
  const refused = await page.textContent('#fb-msg');
  await page.click('#fb-singular');
  const after = await page.evaluate(() => ({ msg: document.getElementById('fb-msg').hidden ? '' : document.getElementById('fb-msg').textContent, x: document.getElementById('fb-x').value }));
  assert(/0,1/.test(refused) && after.msg === '', `before "${refused}", after the button "${after.msg}" (x ${after.x})`);
  await page.locator('#sec-delta').scrollIntoViewIfNeeded();
  for (const id of ['delta-t1', 'delta-t2', 'delta-t3']) await typeInto(page, `#${id}`, '120');
  await page.click('#delta-angles-form button[type=submit]');
  const fk = await page.evaluate(() => ({ text: document.getElementById('delta-ik-status').textContent, cls: document.getElementById('delta-ik-status').className }));
  assert(/Outside the motor limits \[−?-?40\.0°, 100\.0°\]: motor 1 at 120\.0°, motor 2 at 120\.0°, motor 3 at 120\.0°/.test(fk.text) && /warn/.test(fk.cls), JSON.stringify(fk));
  for (const id of ['delta-t1', 'delta-t2', 'delta-t3']) await typeInto(page, `#${id}`, '20');
  await page.click('#delta-angles-form button[type=submit]');
  const inside = await page.evaluate(() => ({ text: document.getElementById('delta-ik-status').textContent, cls: document.getElementById('delta-ik-status').className }));
  assert(!/Outside/.test(inside.text) && /ok/.test(inside.cls), JSON.stringify(inside));
  const forearm = await page.$('#delta-params-form input[name=forearm]');
  const old = await forearm.inputValue();
  await forearm.fill('-1');
  await page.click('#delta-params-form button[type=submit]');
  const dim = await page.textContent('#delta-params-msg');
  await forearm.fill(old);
  await page.click('#delta-params-form button[type=submit]');
  assert(/^forearm: /.test(dim) && !/params\./.test(dim), dim);
  const options = await page.$$eval('#ws-preset option', (os) => os.map((o) => o.textContent));
  const twice = options.filter((o) => /modified DH.*modified DH/.test(o));
  assert(!twice.length && options.some((o) => /modified DH/.test(o)), `workspace chooser: ${options.join(' | ')}`);
  return `"${refused}" then cleared; "${fk.text.slice(0, 140)}…"; "${dim}"`;
});

await check('mobility counts: five-bar 2, Delta (3-RSS) 9, Stewart 6; a bad count is flagged', async () => {
  const mob = async (ex) => { await page.selectOption('#gk-example', ex); return page.evaluate(() => document.querySelector('#gk-out dd').textContent); };
  const five = await mob('fivebar'), delta = await mob('delta'), stewart = await mob('stewart');
  assert(five.startsWith('2 ') && delta.startsWith('9 ') && stewart.startsWith('6 '), `${five} / ${delta} / ${stewart}`);
  const serial = await mob('serial6r');
  const lecture = await page.textContent('#gk-out');
  assert(serial.startsWith('6 ') && /6N − 5M \(N moving links\)6/.test(lecture), `serial 6R: ${lecture}`);
  await page.selectOption('#gk-example', 'stewart');
  const sum = await page.textContent('#gk-out');
  assert(/\(λ \+ 1\)F − λ = 36 = Σ fᵢ/.test(sum), `connectivity sum line: ${sum}`);
  await typeInto(page, '#gk-form input[name=links]', 'seven');
  await page.click('#gk-form button[type=submit]');
  const s = await page.evaluate(() => ({ msg: document.getElementById('gk-msg').textContent, out: document.querySelector('#gk-out dd').textContent, v: document.querySelector('#gk-form input[name=links]').value }));
  assert(/Links N/.test(s.msg) && s.out.startsWith('6 ') && s.v === 'seven', `bad count: ${s.msg}`);
  return `${five.split(' ')[0]}, ${delta.split(' ')[0]}, ${stewart.split(' ')[0]}`;
});

await check('frame tree: lidar point into world after driving matches world_T_base Trans(-0.2, 0, 0.8) p, and the shown matrix', async () => {
  await page.locator('#sec-frames').scrollIntoViewIfNeeded();
  await page.click('#drive-step');
  await page.click('#drive-step');
  await page.selectOption('#re-from', 'lidar');
  await page.selectOption('#re-to', 'world');
  await page.selectOption('#re-kind', 'point');
  await typeInto(page, '#re-x', '4');
  await typeInto(page, '#re-y', '0.5');
  await typeInto(page, '#re-z', '-0.2');
  await page.click('#reexpress-form button[type=submit]');
  const s = await page.evaluate(() => {
    const f = window.__extras.sections.frames.state;
    return { out: JSON.parse(document.getElementById('re-result').dataset.out), pose: Array.from(f.m.basePose()), T: f.result.T,
      cells: Array.from(document.querySelectorAll('#re-matrix td'), (td) => td.textContent) };
  });
  const [x, y, h] = s.pose;
  assert(Math.hypot(x, y) > 0.1, `the base did not move: ${s.pose}`);
  const pb = [-0.2 + 4, 0.5, 0.8 - 0.2]; // the lidar mount, then the point in base coordinates
  const want = [x + Math.cos(h) * pb[0] - Math.sin(h) * pb[1], y + Math.sin(h) * pb[0] + Math.cos(h) * pb[1], pb[2]];
  const err = Math.hypot(...s.out.map((v, i) => v - want[i]));
  assert(err < 1e-9, `lidar point ${s.out} vs ${want}`);
  // the displayed 4x4 (4 decimals), applied to p, agrees to display precision
  const M = s.cells.map(num); // row by row
  const viaMatrix = [0, 1, 2].map((r) => M[4 * r] * 4 + M[4 * r + 1] * 0.5 + M[4 * r + 2] * -0.2 + M[4 * r + 3]);
  assert(Math.hypot(...viaMatrix.map((v, i) => v - want[i])) < 1e-3, `shown matrix gives ${viaMatrix}`);
  // vector: rotation only
  await page.selectOption('#re-kind', 'vector');
  const v = await page.evaluate(() => JSON.parse(document.getElementById('re-result').dataset.out));
  const wantV = [Math.cos(h) * 4 - Math.sin(h) * 0.5, Math.sin(h) * 4 + Math.cos(h) * 0.5, -0.2];
  assert(Math.hypot(...v.map((c, i) => c - wantV[i])) < 1e-9, `vector ${v} vs ${wantV}`);
  await page.selectOption('#re-kind', 'point');
  // bad input keeps the result
  await typeInto(page, '#re-y', 'half');
  await page.click('#reexpress-form button[type=submit]');
  const b = await page.evaluate(() => ({ msg: document.getElementById('re-msg').textContent, out: JSON.parse(document.getElementById('re-result').dataset.out), y: document.getElementById('re-y').value }));
  assert(/^y/.test(b.msg) && b.y === 'half' && Math.hypot(...b.out.map((c, i) => c - want[i])) < 1e-9, `bad input: ${b.msg}`);
  await typeInto(page, '#re-y', '0.5');
  await page.click('#reexpress-form button[type=submit]');
  await settle(page);
  await page.locator('#sec-frames').screenshot({ path: path.join(shots, 'extras-frames.png') });
  return `base at (${x.toFixed(3)}, ${y.toFixed(3)}), heading ${(h * 180 / Math.PI).toFixed(1)}°; point error ${err.toExponential(1)} m`;
});

await check('frames: Run drives the base continuously (toggle pressed state), Stop halts it', async () => {
  const before = await page.evaluate(() => Array.from(window.__extras.sections.frames.state.m.basePose()));
  await page.click('#drive-run');
  assert(await page.getAttribute('#drive-run', 'aria-pressed') === 'true', 'Run not pressed');
  await page.waitForFunction((b) => { const p = window.__extras.sections.frames.state.m.basePose(); return Math.hypot(p[0] - b[0], p[1] - b[1]) > 0.01; }, before);
  await page.click('#drive-run');
  const stopped = await page.evaluate(() => Array.from(window.__extras.sections.frames.state.m.basePose()));
  await settle(page);
  await settle(page);
  const later = await page.evaluate(() => Array.from(window.__extras.sections.frames.state.m.basePose()));
  assert(await page.getAttribute('#drive-run', 'aria-pressed') === 'false' && later.every((v, i) => v === stopped[i]), 'the base kept moving after Stop');
  return `moved ${Math.hypot(stopped[0] - before[0], stopped[1] - before[1]).toFixed(3)} m while running`;
});

await check('frames: moving an arm joint moves the wrist camera in the world', async () => {
  const before = await page.evaluate(() => Array.from(window.__extras.sections.frames.state.tree.transformPoint('camera', 'world', [0, 0, 0])));
  await page.click('#frames-joints-box summary');
  await page.focus('#fr-q1');
  for (let k = 0; k < 10; k++) await page.keyboard.press('ArrowRight');
  const after = await page.evaluate(() => Array.from(window.__extras.sections.frames.state.tree.transformPoint('camera', 'world', [0, 0, 0])));
  const d = Math.hypot(...after.map((v, i) => v - before[i]));
  assert(d > 0.01, `camera moved ${d} m`);
  return `camera moved ${d.toFixed(3)} m for q1 + 10°`;
});

await check('tendons: map and inverse round-trip; a bad routing is a clear error and the last routing stays', async () => {
  await page.locator('#sec-tendon').scrollIntoViewIfNeeded();
  await typeInto(page, '#tq1', '40');
  await typeInto(page, '#tq2', '-25');
  await page.click('#tendon-q-form button[type=submit]');
  const p = await page.evaluate(() => Array.from(window.__extras.sections.tendon.state.map.pulleyAngles));
  // the lecture: theta_{j,0} = theta_1 +- (r2 / r1) theta_2 for the first two tendons
  const d = Math.PI / 180;
  assert(Math.abs(p[0] - (40 + 0.8 * -25) * d) < 1e-12 && Math.abs(p[1] - (40 - 0.8 * -25) * d) < 1e-12, `pulley angles ${p}`);
  await typeInto(page, '#tq1', '0');
  await page.click('#tendon-p-form button[type=submit]');
  const q = await page.evaluate(() => [document.getElementById('tq1').value, document.getElementById('tq2').value].map(Number));
  assert(Math.abs(q[0] - 40) < 1e-3 && Math.abs(q[1] + 25) < 1e-3, `inverse gave ${q}`);
  const text = '[{"radii": [0.01, -0.02], "signs": [1, 1]}]';
  await typeInto(page, '#tendon-json', text);
  await page.click('#tendon-apply');
  const bad = await page.evaluate(() => ({ msg: document.getElementById('tendon-json-msg').textContent, text: document.getElementById('tendon-json').value, tendons: window.__extras.sections.tendon.state.report.tendons }));
  assert(/routing\[0\]\.radii\[1\]/.test(bad.msg) && bad.text === text && bad.tendons === 3, `bad routing: ${bad.msg}`);
  await page.selectOption('#tendon-example', 'bad');
  await page.click('#tendon-p-form button[type=submit]');
  const inv = await page.textContent('#tendon-p-msg');
  assert(/routing/.test(inv), `unsolvable inverse: ${inv}`);
  await settle(page);
  await page.locator('#sec-tendon').screenshot({ path: path.join(shots, 'extras-tendon.png') });
  await page.selectOption('#tendon-example', 'lecture');
  return `${bad.msg.slice(0, 70)}; ${inv.slice(0, 70)}`;
});

await check('workspace: Puma cloud with legend; planar 2R as a filled region; the Delta robot workspace', async () => {
  await page.locator('#sec-workspace').scrollIntoViewIfNeeded();
  let s = await page.evaluate(() => { const w = window.__extras.sections.workspace.state; return { n: w.sample.manipulability.length, planar: w.planar, max: w.max }; });
  assert(s.n === 6000 && !s.planar && s.max > 0, JSON.stringify(s));
  const legend = await page.textContent('#ws-legend-text');
  assert(/crosses/.test(legend) && /size/.test(legend), 'the legend does not name a cue besides colour');
  await settle(page);
  await page.locator('#sec-workspace').screenshot({ path: path.join(shots, 'extras-workspace-puma.png') });
  const all = await colouredPixels(page, 'ws-canvas');
  await page.check('#ws-singular-only');
  await settle(page);
  const few = await colouredPixels(page, 'ws-canvas');
  assert(few > 50 && few < all / 2, `near-singular only: ${few} of ${all} coloured pixels`);
  await page.locator('#sec-workspace').screenshot({ path: path.join(shots, 'extras-workspace-puma-singular.png') });
  await page.uncheck('#ws-singular-only');
  await page.selectOption('#ws-preset', 'preset:planar2');
  s = await page.evaluate(() => { const w = window.__extras.sections.workspace.state; return { planar: w.planar, mode: document.getElementById('ws-view').value, cells: w.grid && w.grid.cells.filter((c) => c).length }; });
  assert(s.planar && s.mode === 'xy' && s.cells > 100, JSON.stringify(s));
  await settle(page);
  const n = await colouredPixels(page, 'ws-canvas');
  assert(n > 1000, `planar region: ${n} coloured pixels`);
  await page.locator('#sec-workspace').screenshot({ path: path.join(shots, 'extras-workspace-planar.png') });
  await page.selectOption('#ws-preset', 'parallel:delta');
  const d = await page.evaluate(() => { const w = window.__extras.sections.workspace.state; return { n: w.sample.manipulability.length, planar: w.planar, below: Array.from(w.sample.points).filter((v, i) => i % 3 === 2 && v >= 0).length, msg: document.getElementById('ws-msg').hidden }; });
  assert(d.n > 1000 && !d.planar && d.below === 0 && d.msg, `Delta workspace: ${JSON.stringify(d)}`);
  await settle(page);
  assert(await colouredPixels(page, 'ws-canvas') > 1000, 'Delta workspace not drawn');
  await page.locator('#sec-workspace').screenshot({ path: path.join(shots, 'extras-workspace-delta.png') });
  await page.selectOption('#ws-preset', 'preset:puma560');
  return `${s.cells} reached cells for the planar 2R; Delta cloud of ${d.n} points, all below the base`;
});

await check('every visible control has a name and canvases are focusable', async () => {
  const unnamed = await page.evaluate(() => {
    const bad = [];
    for (const e of document.querySelectorAll('input, select, textarea, button')) {
      if (!e.offsetParent && e.type !== 'hidden') continue;
      const name = e.labels?.length ? [...e.labels].map((l) => l.textContent).join(' ').trim() : (e.getAttribute('aria-label') || e.textContent || '').trim();
      if (!name) bad.push(e.id || e.name || e.outerHTML.slice(0, 60));
    }
    for (const c of document.querySelectorAll('canvas[role=img]')) if (!c.getAttribute('aria-label')) bad.push(c.id);
    return bad;
  });
  assert(unnamed.length === 0, `unnamed: ${unnamed.join(', ')}`);
  const tabbable = await page.evaluate(() => ['delta-canvas', 'fivebar-canvas', 'frames-canvas', 'ws-canvas'].every((id) => document.getElementById(id).tabIndex === 0));
  assert(tabbable, 'a canvas is not focusable');
  await page.screenshot({ path: path.join(shots, 'extras-desktop.png'), fullPage: true });
});
await page.close();

await check('link fragment: #robot=planar3 and #desc=<JSON> choose the symbolic arm', async () => {
  const p1 = await openPage('#robot=planar3');
  const t1 = await p1.evaluate(() => ({ total: document.querySelector('#sym-total math').textContent, cap: document.getElementById('sym-caption').textContent }));
  assert(t1.total.includes('c123') && /#robot=planar3/.test(t1.cap), `#robot: ${t1.cap}`);
  await p1.close();
  const desc = { name: 'link arm', convention: 'modified', links: [{ joint: 'R', a: 0, alpha: 0, d: 0, theta: 0 }, { joint: 'R', a: 0.4, alpha: 0, d: 0, theta: 0 }] };
  const p2 = await openPage(`#desc=${encodeURIComponent(JSON.stringify(desc))}&q=0,0&units=deg`);
  const t2 = await p2.evaluate(() => ({ total: document.querySelector('#sym-total math').textContent, cap: document.getElementById('sym-caption').textContent, ws: [...document.getElementById('ws-preset').options].some((o) => /link arm/.test(o.textContent)) }));
  assert(/modified DH/.test(t2.cap) && t2.total.includes('c12') && t2.ws, `#desc: ${t2.cap}`);
  await p2.close();
  const p3 = await openPage('#desc=%7Bnot-json');
  const t3 = await p3.evaluate(() => ({ err: document.getElementById('sym-error').textContent, total: document.querySelector('#sym-total math').textContent }));
  assert(/desc/.test(t3.err) && t3.total.includes('c23'), `bad #desc: ${t3.err}`);
  await p3.close();
  return 'preset, description, and a broken link (reported, Puma shown)';
});

await check('pi means radians in a degree field: five-bar motor angles pi/2 and pi/4 are 90° and 45°', async () => {
  const p = await openPage();
  await p.locator('#sec-fivebar').scrollIntoViewIfNeeded();
  await p.fill('#fb-t1', 'pi/2');
  await p.fill('#fb-t2', '45');
  await p.click('#fivebar-fk-form button[type=submit]');
  await settle(p);
  const a = await p.evaluate(() => Array.from(window.__extras.sections.fivebar.state.angles));
  await p.close();
  assert(Math.abs(a[0] - Math.PI / 2) < 1e-15 && Math.abs(a[1] - Math.PI / 4) < 1e-15, `angles ${a}`);
  return `θ = [${a.map((x) => (x * 180 / Math.PI).toFixed(1)).join(', ')}]°`;
});

await check('usable at 360 px: no horizontal page scroll, sections stacked', async () => {
  const p = await openPage('', { width: 360, height: 780 });
  await settle(p);
  const s = await p.evaluate(() => ({ sw: document.documentElement.scrollWidth, cw: document.documentElement.clientWidth, canvas: document.getElementById('delta-canvas').getBoundingClientRect().width }));
  assert(s.sw <= s.cw + 1, `page scrolls sideways: ${s.sw} > ${s.cw}`);
  assert(s.canvas > 300, `Delta canvas ${s.canvas}px wide`);
  await p.screenshot({ path: path.join(shots, 'extras-360.png'), fullPage: true });
  await p.close();
  return `scrollWidth ${s.sw} for ${s.cw}`;
});

await check('no console errors or warnings on any page load', async () => {
  assert(consoleProblems.length === 0, consoleProblems.join('\n        '));
});

await browser.close();
server.close();
const failed = results.filter((r) => !r.ok).length;
console.log(`\nextras.mjs: ${results.length - failed}/${results.length} checks passed${failed ? `, ${failed} FAILED` : ''}; screenshots in ${path.relative(root, shots)}/extras-*.png`);
process.exit(failed ? 1 : 0);
