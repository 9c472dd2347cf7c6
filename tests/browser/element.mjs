// <armature-arm> (www/armature-arm.js) in real headless Chromium (Debian's /usr/bin/chromium
// driven by playwright-core): the course page www/course.html and small pages made here for each
// check (served under www/ by routing, so that they load the element as a course page would).
// Prints what it checked and the measured ready time (never asserted), saves screenshots into
// tests/browser/screenshots/, exits non-zero on any failure.
//
// usage: node tests/browser/element.mjs   (after scripts/build.sh web)

import { chromium } from 'playwright-core';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from '../../scripts/serve.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '../..');
const shots = path.join(here, 'screenshots');
fs.mkdirSync(shots, { recursive: true });
if (!fs.existsSync(path.join(root, 'www/pkg/index.js'))) {
  console.error('www/pkg/index.js is missing: run scripts/build.sh web first');
  process.exit(1);
}

const PORT = 9000 + Math.floor(Math.random() * 900);
const server = await serve(path.join(root, 'www'), PORT);
const BASE = `http://127.0.0.1:${PORT}/`;
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
});

const results = [];
const consoleProblems = [];
const measurements = [];

/** Thrown by a check whose feature is not in this build: reported as skipped, not as passed. */
class Skip extends Error {}

async function check(name, fn) {
  try {
    const detail = await fn();
    results.push({ name, ok: true });
    console.log(`  ok    ${name}${detail ? ` — ${detail}` : ''}`);
  } catch (e) {
    if (e instanceof Skip) {
      results.push({ name, ok: true, skipped: true });
      console.log(`  skip  ${name} — ${e.message}`);
      return;
    }
    results.push({ name, ok: false });
    console.log(`  FAIL  ${name}\n        ${String((e && e.stack) || e).split('\n').slice(0, 3).join('\n        ')}`);
  }
}
function assert(cond, message) {
  if (!cond) throw new Error(message);
}
const shot = (page, name, opts = {}) => page.screenshot({ path: path.join(shots, `${name}.png`), ...opts });

/**
 * A test page at BASE + name (beside armature-arm.js, as a course page would be): `css` in its
 * head, `body`, and, unless `module` is false, the element's module. Every `change` event that
 * reaches the document is recorded in window.__changes.
 */
function fixture(name, { css = '', body, module = true }) {
  return `<!doctype html><html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<link rel="icon" href="data:,"><title>${name}</title><style>${css}</style>
<script>window.__changes = []; document.addEventListener('change', (e) => { window.__changes.push({ id: e.target.id, tag: e.target.localName, q: e.detail && e.detail.q ? Array.from(e.detail.q) : null, float64: e.detail ? e.detail.q instanceof Float64Array : false }); });</script>
${module ? '<script type="module" src="armature-arm.js"></script>' : ''}</head><body>${body}</body></html>`;
}

/** Opens `url` (a file under www/, or a fixture given as { name, ...fixture options }). */
async function openPage(url, { viewport = { width: 900, height: 900 }, wasmRequests, missingWasm = false } = {}) {
  const page = await browser.newPage({ viewport, deviceScaleFactor: 1 });
  let target = url;
  if (typeof url === 'object') {
    target = `${url.name}.html`;
    await page.route(BASE + target, (route) => route.fulfill({ contentType: 'text/html; charset=utf-8', body: fixture(url.name, url) }));
  }
  // missingWasm: the server answers 404 for the wasm (the browser then logs that one failed load)
  if (missingWasm) await page.route(/armature_bg\.wasm$/, (route) => route.fulfill({ status: 404, body: 'not found' }));
  page.on('console', (m) => {
    if (missingWasm && /Failed to load resource.*404/.test(m.text())) return;
    if (m.type() === 'error' || m.type() === 'warning') consoleProblems.push(`${target}: console ${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => consoleProblems.push(`${target}: uncaught exception: ${e.message}`));
  if (wasmRequests) page.on('request', (r) => { if (r.url().endsWith('armature_bg.wasm')) wasmRequests.push(r.url()); });
  await page.goto(BASE + target);
  if (typeof url !== 'object' || url.module !== false) await ready(page);
  return page;
}

/** Waits until every <armature-arm> has shown its attributes, then two animation frames. */
async function ready(page) {
  await page.waitForFunction(() => customElements.get('armature-arm'), null, { timeout: 10000 });
  await page.evaluate(() => Promise.all([...document.querySelectorAll('armature-arm')].map((e) => e.ready)));
  await settle(page);
}
const settle = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

/** The element's arm canvas: how many pixels are coloured (the arm, not the grey grid), and a hash of all. */
const armPixels = (page, id) => page.evaluate((id) => {
  const c = document.getElementById(id).shadowRoot.querySelector('canvas.arm');
  if (!c.width || !c.height) return { n: 0, hash: 0, width: c.width };
  const copy = document.createElement('canvas');
  copy.width = c.width; copy.height = c.height;
  const cc = copy.getContext('2d', { willReadFrequently: true });
  cc.drawImage(c, 0, 0);
  const d = cc.getImageData(0, 0, c.width, c.height).data;
  let n = 0, hash = 0;
  for (let i = 0; i < d.length; i += 4) {
    if (Math.max(d[i], d[i + 1], d[i + 2]) - Math.min(d[i], d[i + 1], d[i + 2]) > 60) n++;
    hash = (hash * 31 + d[i] + 7 * d[i + 1] + 13 * d[i + 2] + 17 * d[i + 3]) >>> 0;
  }
  return { n, hash, width: c.width };
}, id);
/** Text of the first match of `selector` inside element `id`'s shadow root ('' if none). */
const shadowText = (page, id, selector) => page.evaluate(([id, s]) => document.getElementById(id).shadowRoot.querySelector(s)?.textContent ?? '', [id, selector]);
const message = (page, id) => page.evaluate((id) => { const m = document.getElementById(id).shadowRoot.querySelector('.message'); return m.hidden ? '' : m.textContent; }, id);
const qOf = (page, id) => page.evaluate((id) => Array.from(document.getElementById(id).q), id);
const changes = (page) => page.evaluate(() => window.__changes.splice(0));
const numbers = (text) => (text.replace(/−/g, '-').match(/-?\d+(\.\d+)?/g) ?? []).map(Number);
const maxDiff = (a, b) => Math.max(...a.map((x, i) => Math.abs(x - b[i])));

/** The planar 2R arm's tool position by hand (unit links, the lecture's x = L1 c1 + L2 c12). */
const planar2 = (q) => [Math.cos(q[0]) + Math.cos(q[0] + q[1]), Math.sin(q[0]) + Math.sin(q[0] + q[1])];
/** The tool position the element's pose panel prints (4 decimals). */
const posePosition = async (page, id) => numbers(await shadowText(page, id, '#pose-p'));

console.log(`browser tests of <armature-arm>: Chromium at /usr/bin/chromium, www/ served on port ${PORT}`);

// --- the course page ----------------------------------------------------------------------------

await check('course page: three elements drawn from one wasm fetch; ready time measured', async () => {
  const wasm = [];
  const page = await openPage('course.html', { wasmRequests: wasm });
  const r = await page.evaluate(() => {
    const module = performance.getEntriesByName('armature-arm:module')[0].startTime;
    const draws = performance.getEntriesByName('armature-arm:first-draw').map((m) => m.startTime);
    const file = performance.getEntriesByType('resource').find((e) => e.name.endsWith('/armature-arm.js'));
    const arms = [...document.querySelectorAll('armature-arm')].map((e) => ({ id: e.id, q: Array.from(e.q), title: e.shadowRoot.querySelector('.title').textContent }));
    return { module, draws, fileEnd: file.responseEnd, arms };
  });
  const pixels = await Promise.all(r.arms.map((a) => armPixels(page, a.id)));
  await shot(page, 'element-01-course', { fullPage: true });
  await page.close();
  assert(wasm.length === 1, `armature_bg.wasm fetched ${wasm.length} times`);
  assert(r.draws.length === 3, `${r.draws.length} first drawings`);
  assert(pixels.every((p) => p.n > 200), `coloured pixels ${pixels.map((p) => p.n)}`);
  assert(r.arms.map((a) => a.title).join() === 'Planar 3R,Puma 560,Planar 3R', r.arms.map((a) => a.title).join());
  const last = Math.max(...r.draws);
  measurements.push(`<armature-arm> ready (all three drawn on course.html) ${(last - r.fileEnd).toFixed(0)} ms after armature-arm.js arrived (the first ${(Math.min(...r.draws) - r.fileEnd).toFixed(0)} ms), ${(last - r.module).toFixed(0)} ms after it began to run, ${last.toFixed(0)} ms after navigation start, from localhost`);
  return `ready ${(last - r.fileEnd).toFixed(0)} ms after armature-arm.js arrived; one wasm fetch`;
});

await check('armature-arm.js requests the element\'s whole module graph at once (its ELEMENT_MODULES list is complete)', async () => {
  const page = await openPage('course.html');
  const r = await page.evaluate(async () => {
    const { ELEMENT_MODULES } = await import('./armature-arm.js');
    const loaded = performance.getEntriesByType('resource').map((e) => new URL(e.name).pathname.slice(1))
      .filter((p) => p.endsWith('.js') && p !== 'armature-arm.js' && !p.startsWith('pkg/snippets/'));
    return { listed: ELEMENT_MODULES, loaded };
  });
  await page.close();
  const missing = r.loaded.filter((m) => !r.listed.includes(m));
  const unused = r.listed.filter((m) => !r.loaded.includes(m));
  assert(missing.length === 0 && unused.length === 0, `not in ELEMENT_MODULES: ${missing.join(', ') || 'none'}; listed but not loaded: ${unused.join(', ') || 'none'}`);
  return `${r.listed.length} modules (the wasm-bindgen snippet, under a hashed path, is found through pkg/armature.js)`;
});

await check('elements made after the first share the same wasm instance (still one fetch)', async () => {
  const wasm = [];
  const page = await openPage({ name: 'element-late', body: '<armature-arm id="a" robot="planar2"></armature-arm><div id="later"></div>' }, { wasmRequests: wasm });
  await page.evaluate(() => {
    for (const [id, robot] of [['b', 'puma560'], ['c', 'rrp']]) {
      const e = document.createElement('armature-arm');
      e.id = id;
      e.setAttribute('robot', robot);
      document.getElementById('later').appendChild(e);
    }
  });
  await ready(page);
  const drawn = await Promise.all(['a', 'b', 'c'].map((id) => armPixels(page, id)));
  await page.close();
  assert(wasm.length === 1, `armature_bg.wasm fetched ${wasm.length} times`);
  assert(drawn.every((p) => p.n > 200), `coloured pixels ${drawn.map((p) => p.n)}`);
  return `3 elements, ${wasm.length} fetch`;
});

// --- attributes and properties ------------------------------------------------------------------

const one = { name: 'element-one', body: '<armature-arm id="a" robot="planar2" q="0.5,0.5" panels="view,joints,pose"></armature-arm>' };

await check('setting the q attribute redraws: the canvas and the pose read-out change, as the hand calculation says', async () => {
  const page = await openPage(one);
  const before = await armPixels(page, 'a');
  const p0 = await posePosition(page, 'a');
  await page.evaluate(() => document.getElementById('a').setAttribute('q', '0.1,1.2'));
  await settle(page);
  const after = await armPixels(page, 'a');
  const p1 = await posePosition(page, 'a');
  const q = await qOf(page, 'a');
  await page.close();
  assert(maxDiff(p0, [...planar2([0.5, 0.5]), 0]) < 1e-4, `pose before ${p0}`);
  assert(before.hash !== after.hash && after.n > 200, 'the canvas did not change');
  assert(maxDiff(q, [0.1, 1.2]) === 0, `q ${q}`);
  assert(maxDiff(p1, [...planar2([0.1, 1.2]), 0]) < 1e-4, `pose after ${p1}, by hand ${planar2([0.1, 1.2])}`);
  return `tool [${p0.slice(0, 2)}] -> [${p1.slice(0, 2)}]`;
});

await check('setting the q and robot properties writes their attributes and redraws', async () => {
  const page = await openPage(one);
  const before = await armPixels(page, 'a');
  const r = await page.evaluate(() => {
    const e = document.getElementById('a');
    e.q = Float64Array.of(-0.25, 0.75);
    return { attribute: e.getAttribute('q') };
  });
  await settle(page);
  const mid = await armPixels(page, 'a');
  const p = await posePosition(page, 'a');
  const q = await qOf(page, 'a');
  const r2 = await page.evaluate(() => {
    const e = document.getElementById('a');
    e.robot = 'planar3';
    e.removeAttribute('q');
    return { attribute: e.getAttribute('robot'), property: e.robot };
  });
  await settle(page);
  const after = await armPixels(page, 'a');
  const s = await page.evaluate(() => {
    const e = document.getElementById('a');
    return { title: e.shadowRoot.querySelector('.title').textContent, sliders: e.shadowRoot.querySelectorAll('input[type=range]').length, q: Array.from(e.q), isF64: e.q instanceof Float64Array, fresh: e.q !== e.q };
  });
  await page.close();
  assert(r.attribute === '-0.25,0.75', `q attribute "${r.attribute}"`);
  assert(maxDiff(q, [-0.25, 0.75]) === 0 && mid.hash !== before.hash, `q ${q}`);
  assert(maxDiff(p, [...planar2([-0.25, 0.75]), 0]) < 1e-4, `pose ${p}`);
  assert(r2.attribute === 'planar3' && r2.property === 'planar3', JSON.stringify(r2));
  assert(s.title === 'Planar 3R' && s.sliders === 3 && s.q.length === 3 && s.isF64 && s.fresh, JSON.stringify(s));
  assert(after.hash !== mid.hash, 'the canvas did not change for the new robot');
  return `q [-0.25, 0.75]; then ${s.title} with ${s.sliders} sliders at q [${s.q.map((x) => x.toFixed(3))}]`;
});

await check('view, panels, frames and desc attributes take effect', async () => {
  const page = await openPage(one);
  const xy = await armPixels(page, 'a');
  await page.evaluate(() => document.getElementById('a').setAttribute('view', '3d'));
  await settle(page);
  const spatial = await armPixels(page, 'a');
  await page.evaluate(() => document.getElementById('a').setAttribute('panels', 'view,table,jacobian,transforms'));
  await settle(page);
  const shown = await page.evaluate(() => [...document.getElementById('a').shadowRoot.querySelectorAll('section[data-panel]')].filter((s) => !s.hidden).map((s) => s.dataset.panel));
  const cells = await page.evaluate(() => [...document.getElementById('a').shadowRoot.querySelectorAll('table.dh td.variable')].map((td) => td.textContent));
  const matrices = await page.evaluate(() => document.getElementById('a').shadowRoot.querySelectorAll('figure.mat').length);
  const jac = numbers(await shadowText(page, 'a', 'table.jacobian'));
  await page.evaluate(() => document.getElementById('a').setAttribute('units', 'rad'));
  await settle(page);
  const radians = await page.evaluate(() => [...document.getElementById('a').shadowRoot.querySelectorAll('table.dh td.variable')].map((td) => td.textContent));
  const ends = await armPixels(page, 'a');
  await page.evaluate(() => document.getElementById('a').setAttribute('frames', 'none'));
  await settle(page);
  const noFrames = await armPixels(page, 'a');
  // a one-link prismatic arm from a JSON description
  await page.evaluate(() => document.getElementById('a').setAttribute('desc', JSON.stringify({ name: 'slider', convention: 'standard', links: [{ joint: 'P', a: 0, alpha: 0, d: 0, theta: 0, qlim: [0, 0.5] }] })));
  await page.evaluate(() => document.getElementById('a').setAttribute('q', '0.3'));
  await settle(page);
  const slider = await page.evaluate(() => ({ title: document.getElementById('a').shadowRoot.querySelector('.title').textContent, q: Array.from(document.getElementById('a').q), d: document.getElementById('a').shadowRoot.querySelector('table.dh td.variable').textContent }));
  await page.close();
  assert(xy.hash !== spatial.hash, 'view="3d" did not redraw');
  assert(shown.join() === 'view,table,jacobian,transforms', `shown ${shown}`);
  // q = (0.5, 0.5) rad shown in degrees: theta_1 = 28.65, theta_2 = 28.65
  assert(cells.join() === '28.65,28.65', `DH variable cells ${cells}`);
  assert(radians.join() === '0.5000,0.5000', `DH variable cells in radians ${radians}`);
  assert(noFrames.hash !== ends.hash && noFrames.n < ends.n, `frames="none": ${noFrames.n} coloured pixels, ${ends.n} with base and tool frames`);
  assert(matrices === 4, `${matrices} transforms (A1, A2, 0T2, T)`);
  // J0 of the planar 2R, column 1 = [-y, x, 0, 0, 0, 1] by hand
  const [x, y] = planar2([0.5, 0.5]);
  assert(Math.abs(jac[0] + y) < 1e-4 && Math.abs(jac[2] - x) < 1e-4, `Jacobian ${jac.slice(0, 6)}`);
  assert(slider.title === 'slider' && slider.q[0] === 0.3 && slider.d === '0.3000', JSON.stringify(slider));
  return `DH θ cells ${cells}; desc → "${slider.title}" with d₁ = ${slider.d}`;
});

// --- the change event ---------------------------------------------------------------------------

await check('moving a slider with the keyboard fires change with the right q (hand forward kinematics)', async () => {
  const page = await openPage(one);
  const slider = page.locator('#a input[type=range]').first();
  await slider.focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await settle(page);
  const got = await changes(page);
  const q = await qOf(page, 'a');
  const p = await posePosition(page, 'a');
  await page.close();
  assert(got.length === 2 && got.every((c) => c.tag === 'armature-arm' && c.id === 'a' && c.float64), JSON.stringify(got));
  const last = got[1].q;
  // the slider shows degrees, step 0.1: two steps from 0.5 rad
  const expected = Math.round(((0.5 * 180) / Math.PI) * 10 + 2) / 10 * (Math.PI / 180);
  assert(Math.abs(last[0] - expected) < 1e-12 && last[1] === 0.5, `q ${last}, want [${expected}, 0.5]`);
  assert(maxDiff(q, last) === 0, `element q ${q}`);
  assert(maxDiff(p, [...planar2(last), 0]) < 1e-4, `pose ${p}, by hand ${planar2(last)}`);
  return `q₁ ${last[0].toFixed(6)} rad, tool [${p.slice(0, 2)}]`;
});

await check('typing "pi/4" in a joint field moves the arm and the field keeps the text', async () => {
  const page = await openPage(one);
  const field = page.locator('#a .joint .num input').first();
  await field.fill('');
  await field.type('pi/4');
  await settle(page);
  const text = await field.inputValue();
  const q = await qOf(page, 'a');
  const got = await changes(page);
  await page.close();
  assert(text === 'pi/4', `the field reads "${text}"`);
  assert(Math.abs(q[0] - Math.PI / 4) < 1e-15, `q ${q}`);
  assert(got.length > 0 && maxDiff(got[got.length - 1].q, q) === 0, JSON.stringify(got));
  return `q₁ = ${q[0]}`;
});

const ikPage = { name: 'element-ik', body: '<armature-arm id="a" robot="planar2" q="0.3,1.1" panels="view,ik,pose"></armature-arm><armature-arm id="b" robot="planar2" q="0.3,1.1" panels="view,ik"></armature-arm>' };

await check('IK: a typed target fires change with a q whose hand forward kinematics is the target', async () => {
  const page = await openPage(ikPage);
  // a planar arm's IK fields are x and y (z stays the tool's; the page's rule since the IK panel's planar fields)
  for (const [name, value] of [['x', '1.2'], ['y', '0.8']]) await page.locator(`#a #ik-${name}`).fill(value);
  await page.locator('#a #ik-solve').click();
  await settle(page);
  const got = await changes(page);
  const status = await shadowText(page, 'a', '.ik-status');
  const p = await posePosition(page, 'a');
  const qb = await qOf(page, 'b');
  await page.close();
  assert(got.length === 1 && got[0].id === 'a' && got[0].float64, JSON.stringify(got));
  const reached = planar2(got[0].q);
  assert(maxDiff(reached, [1.2, 0.8]) < 1e-6, `q ${got[0].q} reaches ${reached}`);
  assert(/Reached/.test(status), status);
  assert(maxDiff(p, [1.2, 0.8, 0]) < 1e-4, `pose ${p}`);
  assert(maxDiff(qb, [0.3, 1.1]) === 0, `the other element moved: ${qb}`);
  return `q [${got[0].q.map((x) => x.toFixed(5))}] -> [${reached.map((x) => x.toFixed(7))}]`;
});

await check('IK: dragging the ⊕ target fires change; an unreachable target says so and keeps q', async () => {
  const page = await openPage(ikPage);
  // the target sits on the tool: find it on screen from the pose, through the element's canvas box
  const box = await page.locator('#a canvas.arm').boundingBox();
  const before = await armPixels(page, 'a');
  // planar xy view: the tool projects to where the ⊕ is drawn; locate it as the green ring's pixels
  const ring = await page.evaluate(() => {
    const c = document.getElementById('a').shadowRoot.querySelector('canvas.arm');
    const cc = document.createElement('canvas'); cc.width = c.width; cc.height = c.height;
    const x = cc.getContext('2d'); x.drawImage(c, 0, 0);
    const d = x.getImageData(0, 0, c.width, c.height).data;
    let sx = 0, sy = 0, n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] < 30 && d[i + 1] > 100 && d[i + 1] < 150 && d[i + 2] > 30 && d[i + 2] < 70) { sx += (i / 4) % c.width; sy += Math.floor(i / 4 / c.width); n++; }
    const scale = c.width / c.getBoundingClientRect().width;
    return { x: sx / n / scale, y: sy / n / scale, n };
  });
  assert(ring.n > 20, `the target's ring has ${ring.n} pixels`);
  await page.mouse.move(box.x + ring.x, box.y + ring.y);
  await page.mouse.down();
  for (let k = 1; k <= 5; k++) await page.mouse.move(box.x + ring.x - 6 * k, box.y + ring.y + 4 * k);
  await page.mouse.up();
  await settle(page);
  const dragged = await changes(page);
  const after = await armPixels(page, 'a');
  // now a target far out of reach (the arm is 2 long)
  for (const [name, value] of [['x', '3'], ['y', '2']]) await page.locator(`#a #ik-${name}`).fill(value);
  const qBefore = await qOf(page, 'a');
  await page.locator('#a #ik-solve').click();
  await settle(page);
  const none = await changes(page);
  const status = await shadowText(page, 'a', '.ik-status');
  const overlay = await shadowText(page, 'a', '.view-status');
  const qAfter = await qOf(page, 'a');
  await shot(page, 'element-02-ik-unreachable');
  await page.close();
  assert(dragged.length >= 3 && dragged.every((c) => c.id === 'a' && c.q.length === 2), `${dragged.length} change events while dragging`);
  assert(after.hash !== before.hash, 'the arm did not move');
  assert(none.length === 0 && maxDiff(qBefore, qAfter) === 0, `unreachable: ${none.length} change events, q ${qAfter}`);
  // (the IK panel's one sentence, as on the page: "Out of reach: ...")
  assert(/out of reach|not reached/i.test(status) && /not reached|out of reach/i.test(overlay), `${status} / ${overlay}`);
  return `${dragged.length} change events while dragging; unreachable: "${status.slice(0, 60)}…"`;
});

await check('two elements on one page are independent', async () => {
  const page = await openPage({ name: 'element-two', body: '<armature-arm id="a" robot="planar2" q="0.5,0.5"></armature-arm><armature-arm id="b" robot="planar2" q="0.5,0.5"></armature-arm>' });
  const b0 = await armPixels(page, 'b');
  await page.locator('#a input[type=range]').nth(1).focus();
  for (let k = 0; k < 20; k++) await page.keyboard.press('ArrowLeft');
  await page.evaluate(() => document.getElementById('a').setAttribute('view', '3d'));
  await settle(page);
  const got = await changes(page);
  const qa = await qOf(page, 'a'), qb = await qOf(page, 'b');
  const b1 = await armPixels(page, 'b');
  const ids = await page.evaluate(() => [...document.querySelectorAll('armature-arm')].map((e) => e.shadowRoot.querySelector('input[type=range]').id));
  await page.close();
  assert(got.length === 20 && got.every((c) => c.id === 'a'), `change events from ${[...new Set(got.map((c) => c.id))]}`);
  assert(Math.abs(qa[1] - (0.5 - 2 * Math.PI / 180)) < 1e-3, `a: ${qa}`);
  assert(maxDiff(qb, [0.5, 0.5]) === 0 && b0.hash === b1.hash, `b moved: ${qb}`);
  assert(ids[0] === ids[1], 'the ids inside each element are its own (shadow scoped)');
  return `a: q₂ ${qa[1].toFixed(4)}; b unchanged`;
});

// --- bad attributes -----------------------------------------------------------------------------

await check('bad attribute values give an inline message naming what is wrong and keep the last good arm', async () => {
  const page = await openPage(one);
  const good = await armPixels(page, 'a');
  const cases = [
    ['robot', 'nope', /robot: unknown preset "nope" \(one of .*planar2/],
    ['desc', '{not json', /desc: not valid JSON/],
    ['desc', JSON.stringify({ convention: 'standard', links: [{ joint: 'X' }] }), /desc: links\[0\]\.joint/],
    ['q', '1,2,3', /q: 3 values for a 2-joint arm/],
    ['q', '0.1,abc', /q: not a comma-separated list of numbers/],
    ['view', 'top', /view: "top" \(want 3d, xy, xz or yz\)/],
    ['panels', 'view,bogus', /panels: unknown "bogus"/],
    ['frames', 'some', /frames: "some"/],
  ];
  const seen = [];
  for (const [name, value, want] of cases) {
    // each from the good arm: the last good state first
    await page.evaluate(([n, v]) => document.getElementById('a').setAttribute(n, v), [name, value]);
    await settle(page);
    const text = await message(page, 'a');
    const q = await qOf(page, 'a');
    const title = await shadowText(page, 'a', '.title');
    const px = await armPixels(page, 'a');
    if (name === 'q') await shot(page, 'element-03-bad-q');
    assert(want.test(text), `${name}="${value}": message "${text}"`);
    assert(/Showing the last good arm \(Planar 2R\)/.test(text), `${name}: ${text}`);
    assert(title === 'Planar 2R' && maxDiff(q, [0.5, 0.5]) === 0, `${name}: ${title} at ${q}`);
    assert(px.hash === good.hash, `${name}="${value}" changed the drawing`);
    seen.push(text.split('.')[0]);
    // and back: the message goes
    await page.evaluate(([n]) => { const e = document.getElementById('a'); if (n === 'robot' || n === 'desc') e.setAttribute('robot', 'planar2'); else if (n === 'q') e.setAttribute('q', '0.5,0.5'); else if (n === 'panels') e.setAttribute('panels', 'view,joints,pose'); else e.removeAttribute(n); if (n === 'desc') e.removeAttribute('desc'); }, [name]);
    await settle(page);
    const cleared = await message(page, 'a');
    assert(cleared === '', `after fixing ${name}: "${cleared}"`);
  }
  await page.close();
  return `${cases.length} bad values, each named: ${seen.slice(0, 3).join('; ')}; …`;
});

await check('an element that starts with a bad robot says so (no arm yet), then shows a good one', async () => {
  const page = await openPage({ name: 'element-bad-start', body: '<armature-arm id="a" robot="puma"></armature-arm><armature-arm id="b" desc="[1,2"></armature-arm>' });
  const a = await message(page, 'a');
  const b = await message(page, 'b');
  await page.evaluate(() => { document.getElementById('a').robot = 'puma560'; });
  await settle(page);
  const fixed = await message(page, 'a');
  const px = await armPixels(page, 'a');
  await page.close();
  assert(/robot: unknown preset "puma"/.test(a) && /No arm to show yet/.test(a), a);
  assert(/desc: not valid JSON/.test(b), b);
  assert(fixed === '' && px.n > 200, `after robot = puma560: "${fixed}", ${px.n} coloured pixels`);
  return a.slice(0, 60);
});

await check('urdf attribute: "URDF needs a newer package" where Robot.fromUrdf is missing', async () => {
  const page = await openPage({ name: 'element-urdf', body: '<armature-arm id="a" robot="planar2"></armature-arm>' });
  const has = await page.evaluate(async () => typeof (await import('./pkg/index.js')).Robot.fromUrdf === 'function');
  if (has) { await page.close(); throw new Skip('this package has Robot.fromUrdf (the URDF check belongs with it)'); }
  await page.evaluate(() => document.getElementById('a').setAttribute('urdf', 'robots/arm.urdf'));
  await settle(page);
  const text = await message(page, 'a');
  const title = await shadowText(page, 'a', '.title');
  await page.close();
  assert(/urdf: URDF needs a newer package/.test(text) && title === 'Planar 2R', `${text} (${title})`);
  return text.split('.')[0];
});

await check('a wasm that cannot be fetched is said inside each element, without an uncaught exception', async () => {
  const page = await openPage({ name: 'element-no-wasm', body: '<armature-arm id="a" robot="planar2"></armature-arm><armature-arm id="b" robot="puma560"></armature-arm>' }, { missingWasm: true });
  const a = await message(page, 'a'), b = await message(page, 'b');
  await page.close();
  assert(/could not load the kinematics core \(HTTP 404/.test(a) && /could not load the kinematics core/.test(b), `${a} / ${b}`);
  return a.split('.')[0];
});

await check('urdf attribute against the contract (a stand-in Robot.fromUrdf): fetched, base/tip passed, joint names on the sliders', async () => {
  // Robot.fromUrdf, jointNames and dhDescription as CONVENTIONS.md states them, stood in for by the
  // planar 2R so that the element's side is checked here (the package's own is checked with it)
  const body = `<armature-arm id="a" urdf="robots/two.urdf" urdf-tip="tool" panels="view,joints,table"></armature-arm>
<script type="module">
  import { Robot } from './pkg/index.js';
  window.__urdfCalls = [];
  Robot.fromUrdf = (text, options) => {
    window.__urdfCalls.push({ text, options });
    const robot = Robot.preset('planar2');
    robot.jointNames = () => ['shoulder_pan', 'elbow'];
    robot.dhDescription = (convention) => ({ ...robot.description(), name: undefined, convention });
    return robot;
  };
  await import('./armature-arm.js');
</script>`;
  const page = await browser.newPage({ viewport: { width: 900, height: 900 } });
  await page.route(BASE + 'element-urdf-contract.html', (route) => route.fulfill({ contentType: 'text/html; charset=utf-8', body: fixture('element-urdf-contract', { body, module: false }) }));
  await page.route(BASE + 'robots/two.urdf', (route) => route.fulfill({ contentType: 'application/xml', body: '<robot name="two"><link name="base"/></robot>' }));
  page.on('pageerror', (e) => consoleProblems.push(`element-urdf-contract: uncaught exception: ${e.message}`));
  await page.goto(BASE + 'element-urdf-contract.html');
  await ready(page);
  const r = await page.evaluate(() => {
    const s = document.getElementById('a').shadowRoot;
    return { calls: window.__urdfCalls, labels: [...s.querySelectorAll('.joint label')].map((l) => l.textContent), title: s.querySelector('.title').textContent, rows: s.querySelectorAll('table.dh tbody tr').length, message: s.querySelector('.message').hidden ? '' : s.querySelector('.message').textContent };
  });
  const px = await armPixels(page, 'a');
  await page.close();
  assert(r.calls.length === 1 && r.calls[0].text.includes('<robot name="two">') && JSON.stringify(r.calls[0].options) === '{"tip":"tool"}', JSON.stringify(r.calls));
  assert(r.labels.join() === 'shoulder_pan,elbow', `labels ${r.labels}`);
  assert(r.title === 'two.urdf' && r.rows === 2 && r.message === '' && px.n > 200, JSON.stringify(r));
  return `labels ${r.labels.join(', ')}; ${r.rows} DH rows`;
});

await check('urdf attribute with the real Robot.fromUrdf: the Panda (urdf-tip panda_link8) and the PincherX 150 (urdf-tip /ee_gripper_link); joint names on the sliders, the tool position = the toolbox\'s sample', async () => {
  const has = await (async () => { const p = await openPage({ name: 'element-urdf-probe', body: '<armature-arm id="a" robot="planar2"></armature-arm>' }); const h = await p.evaluate(async () => typeof (await import('./pkg/index.js')).Robot.fromUrdf === 'function'); await p.close(); return h; })();
  if (!has) throw new Skip('this package has no Robot.fromUrdf');
  const data = JSON.parse(fs.readFileSync(path.join(root, 'tests/data/urdf.json'), 'utf8'));
  const cases = [['Panda', 'robots/panda.urdf'], ['px150', 'robots/px150.urdf']].map(([name, url]) => ({ robot: data.robots.find((r) => r.name === name), url }));
  const body = cases.map(({ robot, url }, k) => `<armature-arm id="u${k}" urdf="${url}" urdf-tip="${robot.tip}" q="${robot.samples[4].q.join(',')}" panels="view,joints,pose"></armature-arm>`).join('\n');
  const page = await openPage({ name: 'element-urdf-real', body });
  const out = [];
  for (const [k, { robot }] of cases.entries()) {
    const id = `u${k}`;
    const labels = await page.evaluate((id) => [...document.getElementById(id).shadowRoot.querySelectorAll('.joint label')].map((l) => l.textContent), id);
    const p = await posePosition(page, id);
    const want = robot.samples[4].T.slice(0, 3).map((row) => row[3]);
    const text = await message(page, id);
    const px = await armPixels(page, id);
    assert(text === '' && px.n > 200, `${robot.name}: message "${text}", ${px.n} coloured pixels`);
    assert(JSON.stringify(labels) === JSON.stringify(robot.joints), `${robot.name}: labels ${labels}`);
    assert(p.length >= 3 && maxDiff(p.slice(0, 3), want) < 6e-5, `${robot.name}: pose panel ${p} vs ${want}`);
    out.push(`${robot.name}: ${labels.length} names, tool at ${p.slice(0, 3).join(', ')}`);
  }
  await shot(page, 'element-urdf-real', { fullPage: true });
  await page.close();
  return out.join('; ');
});

await check('urdf attribute without q: the arm starts where the page starts it (the Puma URDF, singular at q = 0 and at the middle of its ranges: off the middle, 30° and 22.5°)', async () => {
  const has = await (async () => { const p = await openPage({ name: 'element-urdf-probe', body: '<armature-arm id="a" robot="planar2"></armature-arm>' }); const h = await p.evaluate(async () => typeof (await import('./pkg/index.js')).Robot.fromUrdf === 'function'); await p.close(); return h; })();
  if (!has) throw new Skip('this package has no Robot.fromUrdf');
  const page = await openPage({ name: 'element-urdf-start', body: '<armature-arm id="a" urdf="robots/puma560.urdf" panels="view,joints"></armature-arm>' });
  const q = await qOf(page, 'a');
  const singular = await page.evaluate(async (q) => {
    const core = await import('./pkg/index.js');
    const text = await (await fetch('robots/puma560.urdf')).text();
    const r = core.Robot.fromUrdf(text);
    try { return [r.singularity(new Float64Array(6)).singular, r.singularity(q).singular]; } finally { r.free(); }
  }, q);
  await page.close();
  const deg = q.map((v) => +(v * 180 / Math.PI).toFixed(6));
  // ranges [-180°, 180°] for joint 1 and [-90°, 90°] for the others: the middle is 0, and an eighth
  // is 45° (at most 30°) and 22.5°, on the side that puts the tool higher
  const want = [30, 22.5, 22.5, 22.5, 22.5, 22.5];
  const side = Math.sign(deg[0]);
  assert(singular[0] && !singular[1] && deg.every((v, i) => Math.abs(v - side * want[i]) < 1e-6), `q ${deg} (singular at 0 and here: ${singular})`);
  return `q ${deg.join(', ')}°`;
});

await check('urdf attribute in a 360 px column: the sliders beside the joint names stay usable (the Panda\'s panda_joint1, ...)', async () => {
  const has = await (async () => { const p = await openPage({ name: 'element-urdf-probe', body: '<armature-arm id="a" robot="planar2"></armature-arm>' }); const h = await p.evaluate(async () => typeof (await import('./pkg/index.js')).Robot.fromUrdf === 'function'); await p.close(); return h; })();
  if (!has) throw new Skip('this package has no Robot.fromUrdf');
  const page = await openPage({ name: 'element-urdf-narrow', css: 'body { margin: 0; } .column { width: 360px; }', body: '<div class="column"><armature-arm id="a" urdf="robots/panda.urdf" urdf-tip="panda_hand" panels="view,joints"></armature-arm></div>' }, { viewport: { width: 360, height: 800 } });
  const r = await page.evaluate(() => {
    const root = document.getElementById('a').shadowRoot;
    return { widths: [...root.querySelectorAll('.joint input[type=range]')].map((x) => Math.round(x.getBoundingClientRect().width)), labels: [...root.querySelectorAll('.joint label')].map((l) => l.textContent) };
  });
  await page.close();
  assert(r.labels.length === 7 && r.labels[0] === 'panda_joint1', `labels ${r.labels}`);
  assert(r.widths.every((w) => w >= 60), `slider widths ${r.widths} px`);
  return `sliders ${Math.min(...r.widths)}-${Math.max(...r.widths)} px`;
});

// --- embedding ----------------------------------------------------------------------------------

await check('removed and re-added, the element works again (same arm, same q, sliders live)', async () => {
  const page = await openPage({ name: 'element-move', body: '<div id="one"><armature-arm id="a" robot="planar2" q="0.5,0.5"></armature-arm></div><div id="two"></div>' });
  const q0 = await qOf(page, 'a');
  await page.evaluate(() => { const e = document.getElementById('a'); e.remove(); window.__removed = e; });
  await page.evaluate(() => new Promise((r) => setTimeout(r, 50)));
  await page.evaluate(() => { document.getElementById('two').appendChild(window.__removed); });
  await settle(page);
  await page.evaluate(() => document.getElementById('a').ready);
  const px = await armPixels(page, 'a');
  await page.locator('#a input[type=range]').first().focus();
  await page.keyboard.press('ArrowRight');
  await settle(page);
  const got = await changes(page);
  // and moved in one step (disconnect and connect in the same task)
  await page.evaluate(() => document.getElementById('one').appendChild(document.getElementById('a')));
  await page.evaluate(() => document.getElementById('a').setAttribute('q', '1,0.2'));
  await settle(page);
  const p = await page.evaluate(() => Array.from(document.getElementById('a').q));
  const px2 = await armPixels(page, 'a');
  await page.close();
  assert(maxDiff(q0, [0.5, 0.5]) === 0 && px.n > 200, `after re-adding: ${px.n} coloured pixels`);
  assert(got.length === 1 && got[0].q[0] > 0.5, JSON.stringify(got));
  assert(maxDiff(p, [1, 0.2]) === 0 && px2.hash !== px.hash, `after moving: q ${p}`);
  return `q after the slider: [${got[0].q.map((x) => x.toFixed(4))}]`;
});

await check('fits a 360 px column with every panel (nothing wider than the column)', async () => {
  const page = await openPage({
    name: 'element-360', css: 'body { margin: 0; } .column { width: 360px; }',
    body: '<div class="column"><armature-arm id="a" robot="puma560" panels="view,joints,table,pose,ik,jacobian,transforms"></armature-arm><armature-arm id="b" robot="planar2" panels="view,joints,table,pose,ik"></armature-arm></div>',
  }, { viewport: { width: 360, height: 740 } });
  const r = await page.evaluate(() => [...document.querySelectorAll('armature-arm')].map((e) => {
    const root = e.shadowRoot.querySelector('.root');
    const wide = [...e.shadowRoot.querySelectorAll('.root *')].filter((n) => n.getBoundingClientRect().right > 360.5 && !n.closest('.table-wrap'));
    return { width: e.getBoundingClientRect().width, scroll: root.scrollWidth, canvas: e.shadowRoot.querySelector('canvas.arm').getBoundingClientRect().width, wide: wide.map((n) => n.className || n.localName).slice(0, 5) };
  }));
  const doc = await page.evaluate(() => document.documentElement.scrollWidth);
  await shot(page, 'element-04-360-column', { fullPage: true });
  await page.locator('#b').screenshot({ path: path.join(shots, 'element-04-360-planar2.png') });
  await page.close();
  assert(doc <= 360, `the page is ${doc} px wide`);
  for (const e of r) {
    assert(e.width <= 360 && e.scroll <= 360, JSON.stringify(e));
    assert(e.canvas > 300, `canvas ${e.canvas} px wide`);
    assert(e.wide.length === 0, `wider than the column: ${e.wide}`);
  }
  return `canvas ${r[0].canvas} px wide; the page ${doc} px`;
});

await check('wide, the panels go beside the view; in a flex row of the page each element keeps a width, beside text too', async () => {
  const page = await openPage({
    name: 'element-wide', css: 'body { margin: 0; width: 1000px; } .row { display: flex; gap: 8px; width: 800px; }',
    body: '<armature-arm id="a" robot="planar2" panels="view,joints"></armature-arm><div class="row"><armature-arm id="b" robot="planar2" panels="view"></armature-arm><armature-arm id="c" robot="planar2" panels="view,joints"></armature-arm></div>'
      // beside a paragraph in a narrow flex row (a phone-width article)
      + `<div class="row" style="width: 340px"><p>${'A paragraph of the course text beside the arm. '.repeat(12)}</p><armature-arm id="d" robot="planar2" panels="view,joints"></armature-arm></div>`,
  }, { viewport: { width: 1000, height: 900 } });
  const r = await page.evaluate(() => {
    const box = (id, s) => document.getElementById(id).shadowRoot.querySelector(s).getBoundingClientRect();
    return { view: box('a', 'section.view'), joints: box('a', 'section[data-panel=joints]'), b: document.getElementById('b').getBoundingClientRect().width, c: document.getElementById('c').getBoundingClientRect().width, canvasC: box('c', 'canvas.arm').width, d: document.getElementById('d').getBoundingClientRect().width };
  });
  const px = await armPixels(page, 'b');
  await shot(page, 'element-06-wide-and-flex-row', { fullPage: true });
  await page.close();
  assert(r.joints.left >= r.view.right && Math.abs(r.joints.top - r.view.top) < 30, `joints at ${r.joints.left},${r.joints.top}; view ends at ${r.view.right}`);
  assert(r.b > 250 && r.c > 250 && r.canvasC > 250 && px.n > 200, JSON.stringify(r));
  assert(r.d >= 240, `beside a paragraph in a 340 px flex row the element is ${r.d} px wide`);
  return `beside: joints from x ${Math.round(r.joints.left)} px; flex row: ${Math.round(r.b)} and ${Math.round(r.c)} px wide; beside a paragraph in 340 px: ${Math.round(r.d)} px`;
});

await check('a narrow element on a singular arm (the UR5 at its qz) names the singularity without covering the arm', async () => {
  const page = await openPage({
    name: 'element-narrow-singular', css: 'body { margin: 0; } .col { width: 300px; }',
    body: '<div class="col"><armature-arm id="n" robot="ur5" panels="view"></armature-arm></div><armature-arm id="w" robot="ur5" panels="view"></armature-arm>',
  }, { viewport: { width: 800, height: 900 } });
  await settle(page);
  const r = await page.evaluate(() => Object.fromEntries(['n', 'w'].map((id) => {
    const root = document.getElementById(id).shadowRoot;
    const st = root.querySelector('.view-status'), cv = root.querySelector('canvas.arm');
    return [id, { text: st.textContent, hidden: st.hidden, h: st.getBoundingClientRect().height, canvasH: cv.getBoundingClientRect().height }];
  })));
  await shot(page, 'element-07-narrow-singular');
  await page.close();
  assert(!r.n.hidden && /^⚠ Singular: [^:]+$/.test(r.n.text) && r.n.h < 0.25 * r.n.canvasH, `narrow: ${JSON.stringify(r.n)}`);
  assert(!r.w.hidden && r.w.text.startsWith(r.n.text + ': '), `wide: ${JSON.stringify(r.w)}`);
  return `300 px: "${r.n.text}" (${Math.round(r.n.h)} of ${Math.round(r.n.canvasH)} px); 800 px: "${r.w.text.slice(0, 50)}..."`;
});

const hostileCss = `
  * { font-size: 40px !important; line-height: 3 !important; letter-spacing: 4px !important; color: #f0f !important; }
  canvas { display: none !important; }
  input { display: none !important; width: 3px !important; }
  div, section, p, table { padding: 50px !important; border: 9px solid red !important; }
  :root { --fg: red; --line: red; --accent: red; }`;

await check('hostile page CSS does not break the element', async () => {
  const page = await openPage({ name: 'element-hostile', css: hostileCss, body: '<armature-arm id="a" robot="planar2" q="0.5,0.5" panels="view,joints"></armature-arm>' });
  const s = await page.evaluate(() => {
    const r = document.getElementById('a').shadowRoot;
    const cs = (n) => getComputedStyle(n);
    const canvas = r.querySelector('canvas.arm'), range = r.querySelector('input[type=range]');
    return {
      canvas: cs(canvas).display, canvasWidth: canvas.getBoundingClientRect().width,
      range: cs(range).display, rangeWidth: range.getBoundingClientRect().width,
      font: cs(r.querySelector('.joint label')).fontSize, colour: cs(r.querySelector('.joint label')).color,
      padding: cs(r.querySelector('section.panel')).paddingLeft,
    };
  });
  const px = await armPixels(page, 'a');
  await page.locator('#a input[type=range]').first().focus();
  await page.keyboard.press('ArrowRight');
  const got = await changes(page);
  await shot(page, 'element-05-hostile-css', { fullPage: true });
  await page.close();
  assert(s.canvas === 'block' && s.canvasWidth > 200 && px.n > 200, JSON.stringify(s));
  assert(s.range !== 'none' && s.rangeWidth > 60, JSON.stringify(s));
  assert(s.font === '14px' && s.colour !== 'rgb(255, 0, 255)' && s.padding === '10px', JSON.stringify(s));
  assert(got.length === 1, `${got.length} change events from the slider`);
  return `canvas ${s.canvasWidth} px, slider ${s.rangeWidth} px, labels ${s.font}`;
});

await check('the element does not restyle the course page', async () => {
  const body = '<p id="p">A paragraph.</p><input id="i" type="range"><input id="t" type="text"><button id="btn">A button</button><canvas id="c" width="50" height="20"></canvas><h3 id="h">A heading</h3><table id="tb"><tr><td>1</td></tr></table><div class="root" id="r">a div of class root</div><armature-arm robot="planar2" panels="view,joints,table,pose,ik"></armature-arm>';
  const page = await openPage({ name: 'element-neutral', module: false, body });
  const styles = () => page.evaluate(() => ['p', 'i', 't', 'btn', 'c', 'h', 'tb', 'r'].map((id) => {
    const cs = getComputedStyle(document.getElementById(id));
    return [id, cs.font, cs.color, cs.background, cs.padding, cs.margin, cs.border, cs.display, cs.width, cs.outline].join(' | ');
  }));
  const before = await styles();
  await page.evaluate(() => import('./armature-arm.js'));
  await ready(page);
  const after = await styles();
  await page.close();
  const changed = before.filter((s, i) => s !== after[i]);
  assert(changed.length === 0, `restyled: ${changed.join('\n')}`);
  return `${before.length} page elements styled as before`;
});

await check('keyboard: the canvas takes focus and orbits with the arrow keys; sliders are inputs', async () => {
  const page = await openPage({ name: 'element-keys', body: '<button id="before">before</button><armature-arm id="a" robot="puma560"></armature-arm>' });
  await page.locator('#before').focus();
  await page.keyboard.press('Tab');
  const focused = await page.evaluate(() => { const e = document.getElementById('a'); return document.activeElement === e && e.shadowRoot.activeElement?.className; });
  const before = await armPixels(page, 'a');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  await settle(page);
  const after = await armPixels(page, 'a');
  await page.keyboard.press('Tab');
  const next = await page.evaluate(() => document.getElementById('a').shadowRoot.activeElement?.outerHTML.slice(0, 60));
  await page.close();
  assert(focused === 'arm', `focused: ${focused}`);
  assert(before.hash !== after.hash, 'arrow keys did not orbit');
  assert(/<(button|input)/.test(next), `after the canvas, Tab reaches ${next}`);
  return `Tab: canvas, then ${next.split(' ')[0]}…>`;
});

await check('the wheel scrolls the course page until the canvas has focus, then zooms', async () => {
  const page = await openPage({ name: 'element-wheel', css: '.tall { height: 1500px; }', body: '<p>top</p><armature-arm id="a" robot="planar2" q="0.5,0.5"></armature-arm><div class="tall"></div>' }, { viewport: { width: 700, height: 600 } });
  const box = await page.locator('#a canvas.arm').boundingBox();
  const px0 = await armPixels(page, 'a');
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, 200);
  await page.waitForTimeout(300);
  const scrolled = await page.evaluate(() => window.scrollY);
  const px1 = await armPixels(page, 'a');
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.locator('#a canvas.arm').focus();
  const box2 = await page.locator('#a canvas.arm').boundingBox();
  await page.mouse.move(box2.x + box2.width / 2, box2.y + box2.height / 2);
  await page.mouse.wheel(0, 200);
  await page.waitForTimeout(300);
  await settle(page);
  const stayed = await page.evaluate(() => window.scrollY);
  const px2 = await armPixels(page, 'a');
  await page.close();
  assert(scrolled > 0 && px1.hash === px0.hash, `unfocused: scrolled ${scrolled} px, drawing changed ${px1.hash !== px0.hash}`);
  assert(stayed === 0 && px2.hash !== px1.hash, `focused: scrolled ${stayed} px, zoomed ${px2.hash !== px1.hash}`);
  return `unfocused: the page scrolled ${scrolled} px; focused: zoomed, no scroll`;
});

await check('no uncaught exceptions, console errors or warnings on any page', async () => {
  assert(consoleProblems.length === 0, consoleProblems.join('\n'));
});

await browser.close();
server.close();

console.log('\nmeasured:');
for (const m of measurements) console.log(`  ${m}`);
console.log(`screenshots in ${path.relative(process.cwd(), shots) || shots}`);
const failed = results.filter((r) => !r.ok);
const skipped = results.filter((r) => r.skipped);
console.log(`\n${results.length - failed.length - skipped.length} of ${results.length} element checks passed${skipped.length ? `, ${skipped.length} skipped` : ''}${failed.length ? `, ${failed.length} FAILED` : ''}`);
process.exit(failed.length ? 1 : 0);
