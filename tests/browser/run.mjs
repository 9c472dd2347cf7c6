// The page in real headless Chromium (Debian's /usr/bin/chromium driven by playwright-core).
// Serves www/ itself, runs every check, saves screenshots into tests/browser/screenshots/, prints
// what it checked and the measured frame times, and exits non-zero on any failure.
// Frame times are measured and printed, never asserted.
//
// usage: node tests/browser/run.mjs   (after scripts/build.sh web)

import { chromium } from 'playwright-core';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from '../../scripts/serve.mjs';
import { targetOnScreen } from './lib/harness.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '../..');
const shots = path.join(here, 'screenshots');
fs.mkdirSync(shots, { recursive: true });
if (!fs.existsSync(path.join(root, 'www/pkg/index.js'))) {
  console.error('www/pkg/index.js is missing: run scripts/build.sh web first');
  process.exit(1);
}

const PORT = 8000 + Math.floor(Math.random() * 900) + 100;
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
    console.log(`  FAIL  ${name}\n        ${String(e && e.stack || e).split('\n').slice(0, 3).join('\n        ')}`);
  }
}
function assert(cond, message) {
  if (!cond) throw new Error(message);
}

async function openPage(url = '', viewport = { width: 1280, height: 900 }) {
  const page = await browser.newPage({ viewport, deviceScaleFactor: 2 });
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') consoleProblems.push(`${url || '/'}: console ${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => consoleProblems.push(`${url || '/'}: page error: ${e.message}`));
  await page.goto(BASE + url);
  await page.waitForSelector('body[data-ready=true]', { timeout: 10000 });
  await settle(page);
  return page;
}
/** Waits for two animation frames (the page renders on requestAnimationFrame). */
const settle = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
const shot = (page, name, opts = {}) => page.screenshot({ path: path.join(shots, `${name}.png`), ...opts });

/** Counts canvas pixels that are not background (the arm, grid excluded by a saturation test). */
const armPixels = (page) => page.evaluate(() => {
  const c = document.getElementById('canvas');
  // Read through a copy made for reading, so that the page's own context stays fast.
  const copy = document.createElement('canvas');
  copy.width = c.width; copy.height = c.height;
  const cc = copy.getContext('2d', { willReadFrequently: true });
  cc.drawImage(c, 0, 0);
  const d = cc.getImageData(0, 0, c.width, c.height).data;
  let n = 0, hash = 0;
  for (let i = 0; i < d.length; i += 4) {
    const mx = Math.max(d[i], d[i + 1], d[i + 2]), mn = Math.min(d[i], d[i + 1], d[i + 2]);
    if (mx - mn > 60) n++; // coloured: joints, links are grey but joints and triads are saturated
    hash = (hash * 31 + d[i] + 7 * d[i + 1] + 13 * d[i + 2]) >>> 0;
  }
  return { n, hash };
});
const matrixText = (page, key) => page.$eval(`#transforms figure[data-key="${key}"] table`, (t) => t.innerText);
const toolPose = (page) => page.evaluate(() => Array.from(window.__armature.lastT));
const maxDiff = (a, b) => Math.max(...a.map((x, i) => Math.abs(x - b[i])));

console.log(`browser tests: Chromium at /usr/bin/chromium, page served from www/ on port ${PORT}`);

// --- the default page ---------------------------------------------------------------------------
const t0 = Date.now();
const page = await openPage();
const loadWall = Date.now() - t0;

await check('the page loads: Puma 560 at qn in the spatial view', async () => {
  const s = await page.evaluate(() => ({ name: window.__armature.desc.name, q: Array.from(window.__armature.q), mode: window.__armature.cam.mode, preset: window.__armature.presetName }));
  assert(s.name === 'Puma 560' && s.preset === 'puma560', `robot ${s.name}`);
  // the toolbox's qn, with q3 = -pi (its pi is outside joint 3's limits; the same pose)
  assert(maxDiff(s.q, [0, Math.PI / 4, -Math.PI, 0, Math.PI / 4, 0]) < 1e-15, `q ${s.q}`);
  assert(s.mode === '3d', `view ${s.mode}`);
  const firstDraw = await page.evaluate(() => performance.getEntriesByName('armature-first-draw')[0]?.startTime);
  measurements.push(`time to first drawing: ${firstDraw.toFixed(0)} ms after navigation start (page ready in ${loadWall} ms wall clock, from localhost)`);
  return `first drawing ${firstDraw.toFixed(0)} ms after navigation start`;
});
await shot(page, '01-default-puma', { fullPage: true });
await shot(page, '01-default-puma-view');

await check('camera: projection, inverse projection and depth order', async () => {
  const r = await page.evaluate(async () => {
    const { projector, unproject, depthOrder, defaultCamera, orbit } = await import('./js/camera.js');
    const out = [];
    for (const mode of ['3d', 'xy', 'xz', 'yz']) {
      const cam = orbit({ ...defaultCamera(mode, 1, [0.1, 0.2, 0.3]) }, 37, -12);
      const P = projector(cam, 800, 600);
      const c = P.project(cam.target);
      // the orbit target projects to the canvas centre, at the camera distance
      out.push(Math.abs(c[0] - 400) < 1e-9 && Math.abs(c[1] - 300) < 1e-9 && Math.abs(c[2] - cam.dist) < 1e-9);
      // unproject inverts project on the plane through the target facing the viewer
      const p = unproject(cam, 800, 600, 123, 456, cam.target);
      const back = P.project(p);
      out.push(Math.abs(back[0] - 123) < 1e-6 && Math.abs(back[1] - 456) < 1e-6);
      // a point moved towards the eye is nearer (smaller depth) and sorts after (drawn later)
      const f = P.basis.forward;
      const near = P.project([cam.target[0] - f[0] * 0.2, cam.target[1] - f[1] * 0.2, cam.target[2] - f[2] * 0.2]);
      const order = depthOrder([{ depth: near[2], id: 'near' }, { depth: c[2], id: 'far' }]).map((x) => x.id).join();
      out.push(near[2] < c[2] && order === 'far,near');
    }
    // world z is up on screen in the spatial and the two vertical planar views; x is right in XY
    for (const mode of ['3d', 'xz', 'yz']) {
      const P = projector(defaultCamera(mode, 1, [0, 0, 0]), 800, 600);
      out.push(P.project([0, 0, 0.1])[1] < P.project([0, 0, 0])[1]);
    }
    const Pxy = projector(defaultCamera('xy', 1, [0, 0, 0]), 800, 600);
    out.push(Pxy.project([0.1, 0, 0])[0] > 400 && Pxy.project([0, 0.1, 0])[1] < 300);
    return out;
  });
  assert(r.every(Boolean), `failed property checks: ${r.map((x, i) => (x ? '' : i)).filter((x) => x !== '').join(', ')}`);
  return `${r.length} properties`;
});

await check('every control has an accessible name and is reachable by keyboard', async () => {
  const r = await page.evaluate(() => {
    const missing = [];
    const controls = [...document.querySelectorAll('input, select, textarea, button, canvas:not([aria-hidden=true])')].filter((el) => el.offsetParent !== null);
    for (const el of controls) {
      const named = el.getAttribute('aria-label') || (el.labels && el.labels.length) || el.closest('label') || (el.tagName === 'BUTTON' && el.textContent.trim());
      const focusable = el.tabIndex >= 0 && !el.disabled;
      if (!named || !focusable) missing.push(el.outerHTML.slice(0, 80));
    }
    return { n: controls.length, missing };
  });
  assert(r.missing.length === 0, r.missing.join('\n'));
  return `${r.n} controls`;
});

await check('cell parsing and number formatting', async () => {
  const r = await page.evaluate(async () => {
    const { parseNumber, fmt, cellText } = await import('./js/format.js');
    const ok = { '0.4318': 0.4318, 'pi/2': Math.PI / 2, '-3*pi/4': -3 * Math.PI / 4, '2pi': 2 * Math.PI, 'π': Math.PI, '1e-3': 1e-3, '(1+2)*3': 9, ' 90 ': 90, '−90': -90 };
    const bad = ['', 'abc', '0.15x', '1/0', 'pi pi)', '--', '1,5', '--1', '+-1', '2 - -1'];
    return {
      ok: Object.entries(ok).filter(([t, v]) => parseNumber(t).value !== v).map(([t]) => t),
      bad: bad.filter((t) => !parseNumber(t).error),
      fmt: [fmt(-1e-9), fmt(0.70710678), fmt(-0.5), fmt(Infinity), cellText(90.00000000000001), cellText(-0.0000001)],
    };
  });
  assert(r.ok.length === 0, `misread: ${r.ok}`);
  assert(r.bad.length === 0, `accepted: ${r.bad}`);
  assert(JSON.stringify(r.fmt) === JSON.stringify(['0', '0.7071', '−0.5000', '∞', '90', '0']), JSON.stringify(r.fmt));
  return r.fmt.join(' | ');
});

await check('the canvas shows an arm', async () => {
  const { n } = await armPixels(page);
  assert(n > 20000, `only ${n} coloured pixels`);
  return `${n} coloured pixels`;
});

await check('the tool pose matches the toolbox value at qn (0.5963, -0.1501, 0.6575)', async () => {
  const T = await toolPose(page);
  assert(maxDiff([T[12], T[13], T[14]], [0.5963, -0.15005, 0.65748]) < 5e-5, `p = ${T.slice(12, 15)}`);
  const text = await page.$eval('#pose-p', (e) => e.textContent);
  assert(text.includes('0.5963') && text.includes('−0.1501') && text.includes('0.6575'), text);
  return text;
});

await check('every panel states its convention', async () => {
  const text = await page.evaluate(() => document.body.innerText);
  for (const s of ['Aᵢ = Rz(θᵢ) · Tz(dᵢ) · Tx(aᵢ) · Rx(αᵢ)', 'quaternion [w, x, y, z]', '[vx, vy, vz, ωx, ωy, ωz]', 'R = Rz(yaw)·Ry(pitch)·Rx(roll)', 'Euler ZYZ', 'dᵢ (m)', 'θᵢ (°)']) assert(text.includes(s), `missing "${s}"`);
});

await check('view controls: orbit by drag, pan by shift-drag, zoom by wheel, reset, planar projections', async () => {
  const cam = () => page.evaluate(() => structuredClone(window.__armature.cam));
  const box = await page.$eval('#canvas', (c) => { const r = c.getBoundingClientRect(); return { x: r.x, y: r.y, w: r.width, h: r.height }; });
  const c0 = await cam();
  // drag from an empty corner (not the IK target)
  await page.mouse.move(box.x + 40, box.y + 40);
  await page.mouse.down();
  await page.mouse.move(box.x + 140, box.y + 60, { steps: 5 });
  await page.mouse.up();
  const c1 = await cam();
  assert(Math.abs(c1.yaw - c0.yaw) > 0.3 && c1.dist === c0.dist, `orbit: yaw ${c0.yaw} -> ${c1.yaw}`);
  await page.keyboard.down('Shift');
  await page.mouse.move(box.x + 40, box.y + 40);
  await page.mouse.down();
  await page.mouse.move(box.x + 90, box.y + 40, { steps: 3 });
  await page.mouse.up();
  await page.keyboard.up('Shift');
  const c2 = await cam();
  assert(Math.hypot(c2.target[0] - c1.target[0], c2.target[1] - c1.target[1], c2.target[2] - c1.target[2]) > 0.01 && c2.yaw === c1.yaw, 'pan');
  await page.mouse.move(box.x + box.w / 2, box.y + box.h / 2);
  await page.mouse.wheel(0, 300);
  await settle(page);
  const c3 = await cam();
  assert(c3.dist > c2.dist * 1.2, `zoom: ${c2.dist} -> ${c3.dist}`);
  await page.click('#view-reset');
  const c4 = await cam();
  assert(Math.abs(c4.yaw - c0.yaw) < 1e-12 && Math.abs(c4.dist - c0.dist) < 1e-9, 'reset');
  for (const mode of ['xy', 'xz', 'yz']) {
    await page.selectOption('#view-mode', mode);
    await settle(page);
    const { n } = await armPixels(page);
    assert(n > 5000, `${mode}: only ${n} coloured pixels`);
    await shot(page, `02-planar-${mode}-view`, { clip: await page.$eval('#panel-view', (e) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y, width: r.width, height: r.height }; }) });
  }
  await page.selectOption('#view-mode', '3d');
  await settle(page);
  return `yaw ${(c0.yaw * 180 / Math.PI).toFixed(0)}° -> ${(c1.yaw * 180 / Math.PI).toFixed(0)}°, zoom ×${(c3.dist / c2.dist).toFixed(2)}`;
});

await check('moving a slider changes the drawing and the matrices', async () => {
  const before = await armPixels(page);
  const A2 = await matrixText(page, 'A2');
  const T = await matrixText(page, 'T');
  await page.focus('#q-range-1');
  for (let k = 0; k < 50; k++) await page.keyboard.press('ArrowRight');
  await settle(page);
  const after = await armPixels(page);
  assert(after.hash !== before.hash, 'canvas unchanged');
  assert((await matrixText(page, 'A2')) !== A2, 'A2 unchanged');
  assert((await matrixText(page, 'T')) !== T, 'T unchanged');
  const q2 = await page.evaluate(() => window.__armature.q[1]);
  assert(Math.abs(q2 - 50 * Math.PI / 180) < 1e-9, `q2 = ${q2}`);
  return `q₂ ${(q2 * 180 / Math.PI).toFixed(1)}°`;
});
await shot(page, '02-slider-moved-view');

await check('editing a DH cell changes the matrices', async () => {
  const A2 = await matrixText(page, 'A2');
  const T = await toolPose(page);
  await page.fill('#dh-body input[data-row="1"][data-field="a"]', '0.5');
  await settle(page);
  assert((await matrixText(page, 'A2')) !== A2, 'A2 unchanged');
  const a = await page.evaluate(() => window.__armature.desc.links[1].a);
  assert(a === 0.5, `a2 = ${a}`);
  assert(maxDiff(await toolPose(page), T) > 0.01, 'T unchanged');
  await page.fill('#dh-body input[data-row="1"][data-field="a"]', '0.4318');
  await settle(page);
  assert(maxDiff(await toolPose(page), T) < 1e-15, 'restoring the cell does not restore the pose');
});

await check('pi means radians in degrees mode: pi/2 in a DH cell and a joint cell is pi/2 rad, shown as 90°', async () => {
  assert(await page.evaluate(() => window.__armature.units) === 'deg', 'not in degrees mode');
  const sel = '#dh-body input[data-row="0"][data-field="theta"]';
  await page.fill(sel, 'pi/2');
  await settle(page);
  const dh = await page.$eval(sel, (el) => {
    const app = window.__armature;
    const msg = document.getElementById(el.getAttribute('aria-describedby'));
    const desc = app.robot.description();
    desc.links[0].theta = Math.PI / 2;
    const want = Array.from(new app.core.Robot(desc).fkine(app.q));
    return { theta: app.desc.links[0].theta, text: el.value, note: msg.hidden ? '' : msg.textContent, invalid: el.getAttribute('aria-invalid'), T: Array.from(app.lastT), want };
  });
  assert(dh.theta === Math.PI / 2, `theta = ${dh.theta}, want pi/2`);
  assert(dh.text === 'pi/2' && dh.note === '= 90°' && dh.invalid === null, JSON.stringify(dh));
  assert(maxDiff(dh.T, dh.want) < 1e-15, 'tool pose is not fkine with theta = pi/2');
  await shot(page, '02b-pi-cell', { clip: await page.$eval('#panel-table', (e) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y + window.scrollY, width: r.width, height: Math.min(r.height, 260) }; }), fullPage: true });
  await page.fill(sel, '0');
  await settle(page);
  const num = '#joints .joint:nth-child(2) .num input';
  await page.fill(num, 'pi/2');
  await settle(page);
  const j = await page.$eval(num, (el) => {
    const app = window.__armature;
    const msg = document.getElementById(el.getAttribute('aria-describedby'));
    return { q1: app.q[1], note: msg.hidden ? '' : msg.textContent, T: Array.from(app.lastT), want: Array.from(app.robot.fkine(app.q)) };
  });
  assert(j.q1 === Math.PI / 2 && j.note === '= 90°', JSON.stringify({ q1: j.q1, note: j.note }));
  assert(maxDiff(j.T, j.want) < 1e-15, 'tool pose is not fkine at the typed q');
  await page.fill(num, '--1');
  await settle(page);
  const dbl = await page.$eval(num, (el) => ({ invalid: el.getAttribute('aria-invalid'), msg: document.getElementById(el.getAttribute('aria-describedby')).textContent, q1: window.__armature.q[1] }));
  assert(dbl.invalid === 'true' && /two signs/.test(dbl.msg) && dbl.q1 === Math.PI / 2, JSON.stringify(dbl));
  await page.click('button[data-config="qn"]');
  await settle(page);
  return `DH theta1 "pi/2" ${dh.note}; joint 2 "pi/2" ${j.note}; "--1": ${dbl.msg}`;
});

await check('a bad cell is flagged and loses nothing', async () => {
  const T = await toolPose(page);
  const sel = '#dh-body input[data-row="2"][data-field="d"]';
  await page.fill(sel, '0.15x');
  await settle(page);
  const st = await page.$eval(sel, (el) => ({ invalid: el.getAttribute('aria-invalid'), value: el.value, msg: document.getElementById(el.getAttribute('aria-describedby')).textContent, shown: !document.getElementById(el.getAttribute('aria-describedby')).hidden }));
  assert(st.invalid === 'true', 'no aria-invalid');
  assert(st.value === '0.15x', `typed text lost: ${st.value}`);
  assert(st.shown && st.msg.length > 3, 'no visible message');
  assert(!(await page.$eval('#table-error', (e) => e.hidden)), 'no table message');
  assert(maxDiff(await toolPose(page), T) === 0, 'arm changed');
  await shot(page, '03-bad-cell', { clip: await page.$eval('#panel-table', (e) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y + window.scrollY, width: r.width, height: Math.min(r.height, 700) }; }), fullPage: true });
  // a limit pair with lo > hi is refused, said in the table's unit (degrees here): arm unchanged
  const lo = '#dh-body input[data-row="0"][data-field="qlo"]';
  await page.fill(lo, '170');
  await settle(page);
  const core = await page.$eval(lo, (el) => ({ invalid: el.getAttribute('aria-invalid'), value: el.value, table: document.getElementById('table-error').textContent, cell: document.getElementById(el.getAttribute('aria-describedby')).textContent }));
  assert(core.invalid === 'true' && core.value === '170' && /q min 170° is above q max 160°/.test(core.cell) && /q min 170°/.test(core.table) && !/rad/.test(core.table), `limit error not shown in degrees: ${core.cell} / ${core.table}`);
  assert(maxDiff(await toolPose(page), T) === 0, 'arm changed');
  await page.fill(lo, '-160');
  await page.fill(sel, '0.15005');
  await settle(page);
  assert(await page.$eval(sel, (el) => !el.hasAttribute('aria-invalid')), 'still invalid after fixing');
  assert(await page.$eval('#table-error', (e) => e.hidden), 'message stays after fixing');
  return `message: "${st.msg}"; core: "${core.table.slice(0, 80)}…"`;
});

await check('standard/modified convert keeps the pose; headers change meaning', async () => {
  const T = await toolPose(page);
  await page.click('#convert');
  await settle(page);
  const s = await page.evaluate(() => ({ c: window.__armature.desc.convention, head: document.getElementById('dh-head').innerText }));
  assert(s.c === 'modified', `convention ${s.c}`);
  assert(s.head.includes('aᵢ₋₁') && s.head.includes('αᵢ₋₁'), `headers ${s.head}`);
  assert(maxDiff(await toolPose(page), T) < 1e-12, 'pose changed');
  await shot(page, '04-converted-modified', { fullPage: true });
  await page.click('#convert');
  await settle(page);
  assert(maxDiff(await toolPose(page), T) < 1e-12, 'pose changed converting back');
  // the switch alone reinterprets the same numbers: a different arm
  await page.check('input[name=convention][value=modified]');
  await settle(page);
  const moved = maxDiff(await toolPose(page), T);
  assert(moved > 1e-3, 'reinterpreting the table did not change the arm');
  await page.check('input[name=convention][value=standard]');
  await settle(page);
  assert(maxDiff(await toolPose(page), T) < 1e-12, 'switching back did not restore');
  return `reinterpreting moves the tool by up to ${moved.toFixed(3)}; convert keeps it within 1e-12`;
});

await check('IK: dragging the target reaches a reachable target', async () => {
  await page.click('button[data-config="qn"]');
  await settle(page);
  await page.$eval('#canvas', (c) => c.scrollIntoView({ block: 'center' }));
  const start = await page.evaluate(() => {
    const app = window.__armature;
    const c = document.getElementById('canvas').getBoundingClientRect();
    return { p: app.targetPoint(), c: { x: c.x, y: c.y } };
  });
  const screen = await page.evaluate(async (p) => {
    const { projector } = await import('./js/camera.js');
    const c = document.getElementById('canvas').getBoundingClientRect();
    const s = projector(window.__armature.cam, c.width, c.height).project(p);
    return [s[0] + c.x, s[1] + c.y];
  }, start.p);
  await page.mouse.move(screen[0], screen[1]);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(screen[0] - 4 * k, screen[1] + 3 * k);
  await page.mouse.up();
  await settle(page);
  const r = await page.evaluate(() => ({ target: window.__armature.target, T: Array.from(window.__armature.lastT), status: document.getElementById('ik-status').textContent }));
  assert(r.target && r.target.reachable, `not reached: ${r.status} (${r.target?.reason}; q ${await page.evaluate(() => Array.from(window.__armature.q))})`);
  const moved = Math.hypot(r.target.p[0] - start.p[0], r.target.p[1] - start.p[1], r.target.p[2] - start.p[2]);
  assert(moved > 0.02, `target moved only ${moved}`);
  const err = Math.hypot(r.T[12] - r.target.p[0], r.T[13] - r.target.p[1], r.T[14] - r.target.p[2]);
  assert(err < 1e-6, `tool is ${err} from the target`);
  assert(/Reached/.test(r.status), r.status);
  await shot(page, '05-ik-reached-view');
  // far away: honest failure, target red, reason shown, arm keeps a valid state
  await page.mouse.move(screen[0] - 40, screen[1] + 30);
  const cur = await targetOnScreen(page);
  await page.mouse.move(cur[0], cur[1]);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(cur[0] + 60 * k, cur[1] - 10 * k);
  await page.mouse.up();
  await settle(page);
  const f = await page.evaluate(() => {
    const over = document.getElementById('view-status');
    return {
      target: window.__armature.target, status: document.getElementById('ik-status').textContent,
      over: document.getElementById('view-status-text').textContent, overHeight: over.getBoundingClientRect().height,
      detailsOpen: document.getElementById('view-status-details').open, why: document.getElementById('view-status-why').textContent,
    };
  });
  assert(f.target && f.target.reachable === false, 'far target reported reachable');
  // one plain sentence over the canvas (one line), the solver's detail behind a closed <details>
  assert(/^✖ Out of reach[^.]*\.$/.test(f.over) && f.overHeight < 40, `over the canvas: "${f.over}" (${f.overHeight} px tall)`);
  assert(!f.detailsOpen && f.why === f.target.reason && f.why.length > 20, `details: ${f.detailsOpen} "${f.why}"`);
  assert(/^Out of reach/.test(f.status), f.status);
  await shot(page, '06-ik-unreachable-view');
  await page.click('#view-status-details summary');
  assert(await page.$eval('#view-status-details', (d) => d.open && d.querySelector('p').getBoundingClientRect().height > 10), 'details do not open');
  await shot(page, '06a-ik-unreachable-details-open');
  await page.click('#view-status-details summary');
  return `moved ${(moved * 1000).toFixed(0)} mm, residual ${(err * 1e9).toFixed(2)} nm; far target: "${f.status.slice(0, 90)}…"`;
});

await check('IK: a typed pose is solved', async () => {
  // A pose reachable by construction: the tool pose of a nearby configuration.
  await page.evaluate(() => window.__armature.setQ([0.3, 0.6, 2.9, 0.2, 0.6, 0.1]));
  await settle(page);
  await page.click('#ik-current');
  const want = await toolPose(page);
  await page.click('button[data-config="qn"]');
  await settle(page);
  await page.click('#ik-solve');
  await settle(page);
  const r = await page.evaluate(() => ({ T: Array.from(window.__armature.lastT), status: document.getElementById('ik-status').textContent }));
  // the typed fields hold 6 decimals, so the pose is reproduced to about 1e-6
  assert(maxDiff(r.T, want) < 1e-5, `pose off by ${maxDiff(r.T, want)}: ${r.status}`);
  return r.status.slice(0, 80);
});

await check('IK: closed-form solutions are listed by branch and clicking one switches to it', async () => {
  if (!(await page.evaluate(() => typeof window.__armature.robot.ikineAll === 'function'))) throw new Skip('robot.ikineAll is not in this build of the package');
  const want = await toolPose(page);
  const buttons = await page.$$('#ik-branches button');
  assert(buttons.length >= 2, `only ${buttons.length} branches listed`);
  const labels = await page.$$eval('#ik-branches button', (bs) => bs.map((b) => b.textContent));
  await buttons[1].click();
  await settle(page);
  const T = await toolPose(page);
  assert(maxDiff(T, want) < 1e-6, `branch ${labels[1]} moves the tool by ${maxDiff(T, want)}`);
  // the status names the branch now shown; each branch's q is readable as text, in degrees here
  const after = await page.evaluate(() => ({
    status: document.getElementById('ik-status').textContent,
    qTexts: [...document.querySelectorAll('#ik-branches .branch-q')].map((e) => e.textContent),
    q: Array.from(window.__armature.q),
    pressed: [...document.querySelectorAll('#ik-branches button')].map((b) => b.getAttribute('aria-pressed')),
  }));
  const branch1 = labels[1].replace(' (outside limits)', '');
  assert(after.status.includes(`Switched to branch ${branch1}`) && !after.status.includes('Reached'), after.status);
  assert(after.qTexts.length === labels.length && after.pressed[1] === 'true' && after.pressed.filter((x) => x === 'true').length === 1, JSON.stringify(after));
  const shown = after.qTexts[1].replace(/^q = \[|\]$/g, '').split(', ').map((t) => parseFloat(t.replace('−', '-')));
  assert(maxDiff(shown, after.q.map((x) => x * 180 / Math.PI)) < 0.051, `${after.qTexts[1]} vs ${after.q}`);
  await shot(page, '06b-ik-branch-switched', { clip: await page.$eval('#panel-ik', (e) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y + window.scrollY, width: r.width, height: r.height }; }), fullPage: true });
  // moving a slider by hand: the report and the branches no longer apply and go
  const slider = await page.$('#q-range-0');
  await slider.focus();
  await page.keyboard.press('ArrowRight');
  await settle(page);
  const moved = await page.evaluate(() => ({ status: document.getElementById('ik-status').textContent, branches: document.querySelectorAll('#ik-branches button').length }));
  assert(moved.status === '' && moved.branches === 0, JSON.stringify(moved));
  return `${labels.length} branches: ${labels.join('; ')}; after a click: "${after.status.slice(0, 90)}…"`;
});

await check('IK on the planar 3R holds x, y and the angle in the plane', async () => {
  await page.selectOption('#preset', 'planar3');
  await settle(page);
  const T0 = await toolPose(page);
  const phi0 = Math.atan2(T0[1], T0[0]);
  await page.$eval('#canvas', (c) => c.scrollIntoView({ block: 'center' }));
  const screen = await targetOnScreen(page);
  await page.mouse.move(screen[0], screen[1]);
  await page.mouse.down();
  await page.mouse.move(screen[0] - 30, screen[1] + 20, { steps: 6 });
  await page.mouse.up();
  await settle(page);
  const r = await page.evaluate(() => ({ target: window.__armature.target, T: Array.from(window.__armature.lastT), status: document.getElementById('ik-status').textContent, label: document.getElementById('ik-pose-label').textContent }));
  assert(r.target.reachable, r.status);
  const phi = Math.atan2(r.T[1], r.T[0]);
  assert(Math.abs(phi - phi0) < 1e-6, `angle changed ${phi0} -> ${phi}`);
  assert(Math.hypot(r.T[12] - r.target.p[0], r.T[13] - r.target.p[1]) < 1e-6, 'not at the target');
  assert(/φ/.test(r.label), r.label);
  return r.status.slice(0, 80);
});

await check('a shared URL reproduces the state', async () => {
  await page.selectOption('#preset', 'ur5');
  await page.focus('#q-range-2');
  for (let k = 0; k < 7; k++) await page.keyboard.press('ArrowLeft');
  await page.fill('#dh-body input[data-row="3"][data-field="d"]', '0.2');
  await page.check('#dh-body tr[data-row="2"] th input[type=checkbox]');
  await page.check('input[name=units][value=rad]');
  await page.focus('#canvas');
  for (let k = 0; k < 5; k++) await page.keyboard.press('ArrowLeft');
  await page.waitForTimeout(400); // the fragment is written 250 ms after the last change
  const url = page.url();
  const want = await page.evaluate(() => ({ desc: window.__armature.desc, q: Array.from(window.__armature.q), cam: window.__armature.cam, units: window.__armature.units, frames: window.__armature.frames, shown: [...window.__armature.shownFrames], T: Array.from(window.__armature.lastT) }));
  const other = await openPage(url.slice(BASE.length));
  const got = await other.evaluate(() => ({ desc: window.__armature.desc, q: Array.from(window.__armature.q), cam: window.__armature.cam, units: window.__armature.units, frames: window.__armature.frames, shown: [...window.__armature.shownFrames], T: Array.from(window.__armature.lastT) }));
  assert(JSON.stringify(got.desc) === JSON.stringify(want.desc), 'description differs');
  assert(maxDiff(got.q, want.q) === 0, `q differs ${got.q} vs ${want.q}`);
  assert(maxDiff(got.T, want.T) === 0, 'pose differs');
  assert(got.units === 'rad' && got.frames === want.frames && got.shown.join() === '3' && want.shown.join() === '3', `settings differ: ${JSON.stringify([got.shown, want.shown])}`);
  assert(Math.abs(got.cam.yaw - want.cam.yaw) < 1e-5 && got.cam.mode === want.cam.mode, 'camera differs');
  await shot(other, '07-shared-url', { fullPage: true });
  await other.close();
  return `${url.length} characters`;
});

await check('the Embed dialog gives an iframe of the current state', async () => {
  await page.click('#embed-code');
  await page.waitForFunction(() => document.getElementById('embed-dialog').open && document.getElementById('embed-snippet').value.includes('<iframe'), null, { timeout: 5000 });
  const msg = await page.$eval('#embed-snippet', (e) => e.value);
  const m = /<iframe src="([^"]+)" width="(\d+)" height="(\d+)"/.exec(msg);
  assert(m, `no iframe in "${msg.slice(0, 80)}"`);
  const src = m[1].replace(/&amp;/g, '&');
  assert(src.includes('?embed&panels=view,joints#') && src.includes('robot=') === false && src.includes('desc='), src.slice(0, 120));
  assert(m[2] === '720' && m[3] === '620', `size ${m[2]} x ${m[3]}`);
  await page.click('#embed-close');
  assert(!(await page.$eval('#embed-dialog', (d) => d.open)), 'the dialog did not close');
  return src.slice(0, 90) + '…';
});

await check('pasting another link into the address bar loads it', async () => {
  await page.evaluate(() => { location.hash = 'robot=planar3&q=0.1,0.2,0.3&view=xy'; });
  await page.waitForFunction(() => window.__armature.desc.name === 'Planar 3R');
  await settle(page);
  const s = await page.evaluate(() => ({ q: Array.from(window.__armature.q), mode: window.__armature.cam.mode }));
  assert(maxDiff(s.q, [0.1, 0.2, 0.3]) === 0 && s.mode === 'xy', JSON.stringify(s));
});

await check('base and tool transforms are editable', async () => {
  await page.selectOption('#preset', 'puma560');
  await settle(page);
  await page.evaluate(() => { document.getElementById('base-tool').open = true; });
  const T = await toolPose(page);
  await page.fill('input[data-bt="base.z"]', '0.5');
  await settle(page);
  const T2 = await toolPose(page);
  assert(Math.abs(T2[14] - T[14] - 0.5) < 1e-12 && Math.abs(T2[12] - T[12]) < 1e-12, `z ${T[14]} -> ${T2[14]}`);
  await page.fill('input[data-bt="tool.z"]', '0.1');
  await settle(page);
  const T3 = await toolPose(page);
  // the tool offset is along the last frame's z axis
  const dz = [T3[12] - T2[12], T3[13] - T2[13], T3[14] - T2[14]];
  assert(maxDiff(dz, [0.1 * T2[8], 0.1 * T2[9], 0.1 * T2[10]]) < 1e-12, `tool offset ${dz}`);
  await page.fill('input[data-bt="tool.yaw"]', 'oops');
  const bad = await page.$eval('input[data-bt="tool.yaw"]', (e) => e.getAttribute('aria-invalid'));
  assert(bad === 'true' && maxDiff(await toolPose(page), T3) === 0, 'bad tool cell');
  await page.fill('input[data-bt="tool.yaw"]', '0');
  assert(await page.$eval('#transforms', (e) => e.innerText.includes('base (world ← frame 0)') && e.innerText.includes('tool (frame n ← tool)')), 'base and tool matrices not shown');
});

await check('a bad URL fragment falls back to the default with a message', async () => {
  const bad = await openPage('#robot=puma999&q=1,2');
  const s = await bad.evaluate(() => ({ name: window.__armature.desc.name, msg: document.getElementById('message-text').textContent, hidden: document.getElementById('message').hidden }));
  assert(s.name === 'Puma 560' && !s.hidden && /puma999/.test(s.msg), JSON.stringify(s));
  const bad2 = await openPage('#desc=%7B%22links%22%3A5%7D');
  const s2 = await bad2.evaluate(() => ({ name: window.__armature.desc.name, msg: document.getElementById('message-text').textContent }));
  assert(s2.name === 'Puma 560' && /could not be used/.test(s2.msg), JSON.stringify(s2));
  await shot(bad2, '08-bad-fragment');
  await bad.close(); await bad2.close();
  return s2.msg.slice(0, 100);
});

await check('oversized links: a 2 MB fragment gives a small message box; a 20 000-link #desc is refused quickly and the arm on screen stays', async () => {
  const big = await openPage(`#robot=${'x'.repeat(2_000_000)}`);
  const m = await big.evaluate(() => ({ name: window.__armature.desc.name, text: document.getElementById('message-text').textContent, h: document.getElementById('message').getBoundingClientRect().height }));
  assert(m.name === 'Puma 560' && /unknown preset "x{200}…"/.test(m.text), m.text.slice(0, 300));
  assert(m.text.length < 600 && m.h < 150, `message ${m.text.length} characters, ${m.h} px tall`);
  await shot(big, '08b-2mb-fragment', { clip: { x: 0, y: 0, width: 1280, height: 260 } });
  await big.close();
  const p = await openPage('#robot=planar2');
  const links = Array.from({ length: 20000 }, () => ({ joint: 'R', a: 0.01, alpha: 0, d: 0, theta: 0 }));
  const hash = `#desc=${encodeURIComponent(JSON.stringify({ name: 'huge', convention: 'standard', links }))}`;
  const t = await p.evaluate(async (h) => {
    const t0 = performance.now();
    location.hash = h;
    await new Promise((r) => window.addEventListener('hashchange', () => setTimeout(r, 0), { once: true }));
    return { ms: performance.now() - t0, name: window.__armature.desc.name, dof: window.__armature.robot.dof, text: document.getElementById('message-text').textContent, nodes: document.getElementsByTagName('*').length, rows: document.querySelectorAll('#dh-body tr').length };
  }, hash);
  assert(t.name === 'Planar 2R' && t.dof === 2 && t.rows === 2, JSON.stringify({ ...t, text: t.text.slice(0, 200) }));
  assert(/20000 links; this page shows at most 100/.test(t.text) && /unchanged/.test(t.text), t.text.slice(0, 300));
  assert(t.ms < 3000 && t.nodes < 5000, `${t.ms.toFixed(0)} ms, ${t.nodes} DOM nodes`);
  await settle(p);
  await shot(p, '08c-20000-links', { clip: { x: 0, y: 0, width: 1280, height: 500 } });
  await p.close();
  return `2 MB: ${m.text.length} characters, ${m.h.toFixed(0)} px tall; 20 000 links: ${t.ms.toFixed(0)} ms, ${t.nodes} DOM nodes, "${t.text.slice(0, 120)}"`;
});

await check('every preset loads and draws', async () => {
  const names = await page.evaluate(() => [...document.querySelectorAll('#preset option')].map((o) => o.value).filter(Boolean));
  assert(names.length >= 10, `only ${names.length} presets`);
  const out = [];
  for (const name of names) {
    await page.selectOption('#preset', name);
    await settle(page);
    const s = await page.evaluate(() => ({ rows: document.querySelectorAll('#dh-body tr').length, dof: window.__armature.robot.dof, sliders: document.querySelectorAll('#joints input[type=range]').length }));
    assert(s.rows === s.dof && s.sliders === s.dof, `${name}: ${JSON.stringify(s)}`);
    const { n } = await armPixels(page);
    assert(n > 3000, `${name}: only ${n} coloured pixels`);
    await shot(page, `09-preset-${name}`, { clip: await page.$eval('#panel-view', (e) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y, width: r.width, height: r.height }; }) });
    out.push(`${name} (${s.dof})`);
  }
  return out.join(', ');
});

await check('a singular configuration is named in the Jacobian panel', async () => {
  await page.selectOption('#preset', 'puma560');
  await page.click('button[data-config="qz"]');
  await settle(page);
  const w = await page.$eval('#singular-warning', (e) => ({ hidden: e.hidden, text: e.textContent }));
  assert(!w.hidden && /Singular/.test(w.text) && /joints/.test(w.text), JSON.stringify(w));
  return w.text.slice(0, 110);
});

await check('planar arms are judged on their task rows: a 2R on x, y (det J = l1 l2 sin q2), a 20-link planar arm on x, y, phi', async () => {
  const stats = (p) => p.$$eval('#jac-stats dt', (dts) => Object.fromEntries(dts.map((dt) => [dt.textContent, dt.nextElementSibling.textContent])));
  const p2 = await openPage('#robot=planar2&q=0.3,0.9');
  const st = await stats(p2);
  const core = await p2.evaluate(() => {
    const r = window.__armature.robot, q = [0.3, 0.9];
    const a = r.singularity(q), b = r.state(q).singularity;
    return { a: { ...a, singularValues: Array.from(a.singularValues), nullMotions: [] }, same: JSON.stringify({ ...a, singularValues: Array.from(a.singularValues), nullMotions: a.nullMotions.map(Array.from) }) === JSON.stringify({ ...b, singularValues: Array.from(b.singularValues), nullMotions: b.nullMotions.map(Array.from) }), m: r.manipulability(q, [0, 1]), mAll: r.manipulability(q, 'all'), mDefault: r.manipulability(q), mPlanar: r.manipulability(q, 'planar'), mReport: a.manipulability };
  });
  const want = Math.sin(0.9); // l1 = l2 = 1
  assert(core.a.rows === 'x, y' && core.a.rank === 2 && core.a.full === 2 && !core.a.singular, JSON.stringify(core.a));
  assert(Math.abs(core.a.determinant - want) < 1e-15 && Math.abs(core.m - want) < 1e-15 && Math.abs(core.mReport - core.m) < 1e-15, `det ${core.a.determinant}, w ${core.m}, report ${core.mReport}, want ${want}`);
  assert(core.same, 'robot.state(q).singularity differs from robot.singularity(q)');
  // manipulability(q) without rows is the contract's, over all six rows: 0 for two joints
  assert(core.mAll === 0 && core.mDefault === 0 && core.mPlanar === 0, `all ${core.mAll}, default ${core.mDefault}, planar ${core.mPlanar} (3 rows, 2 joints)`);
  assert(st['judged on rows'] === 'x, y' && st.rank === '2 of 2' && st['det J'] === want.toFixed(4) && st['manipulability √det(J Jᵀ)'] === want.toFixed(4), JSON.stringify(st));
  const bad = await p2.evaluate(() => ['xy', [0, 0], [6], [1.5], []].map((rows) => { try { window.__armature.robot.singularity([0, 0], rows); return 'accepted'; } catch (e) { return e.message; } }));
  assert(bad.every((m) => /^rows/.test(m)), JSON.stringify(bad));
  // stretched: singular, rank 1 of 2, named in the panel
  await p2.goto(BASE + '#robot=planar2&q=0.3,0');
  await p2.reload();
  await p2.waitForSelector('body[data-ready=true]');
  await settle(p2);
  const st0 = await stats(p2);
  const w0 = await p2.$eval('#singular-warning', (e) => (e.hidden ? '' : e.textContent));
  assert(st0.rank === '1 of 2' && /Singular/.test(w0), JSON.stringify({ st0, w0 }));
  await shot(p2, '10b-planar2-stretched-jacobian', { clip: await p2.$eval('#panel-jacobian', (e) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y + window.scrollY, width: r.width, height: r.height }; }), fullPage: true });
  await p2.close();
  const links = Array.from({ length: 20 }, () => ({ joint: 'R', a: 0.1, alpha: 0, d: 0, theta: 0 }));
  const q = Array.from({ length: 20 }, (_, k) => (0.1 + 0.01 * k).toFixed(3)).join(',');
  const p20 = await openPage(`#desc=${encodeURIComponent(JSON.stringify({ name: 'Planar 20R', convention: 'standard', links }))}&q=${q}`);
  const st20 = await stats(p20);
  const w20 = await p20.$eval('#singular-warning', (e) => (e.hidden ? '' : e.textContent));
  assert(st20['judged on rows'] === 'x, y, phi' && st20.rank === '3 of 3' && !/Singular/.test(w20), JSON.stringify({ st20, w20 }));
  await shot(p20, '10c-planar20-jacobian', { clip: await p20.$eval('#panel-jacobian', (e) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y + window.scrollY, width: Math.min(r.width, 1200), height: Math.min(r.height, 400) }; }), fullPage: true });
  await p20.close();
  return `2R at q2 = 0.9: rows ${st['judged on rows']}, rank ${st.rank}, det J ${st['det J']} (sin 0.9 = ${want.toFixed(4)}); stretched: rank ${st0.rank}; 20R: rows ${st20['judged on rows']}, rank ${st20.rank}; bad rows: ${bad[0]}`;
});

await check('the velocity ellipsoid is drawn from the core: semi-axes are robot.state\'s and span J_v J_vᵀ (planar 2R)', async () => {
  await page.evaluate(() => { location.hash = 'robot=planar2&q=0.3,1.2&view=xy&ell=1'; });
  await page.waitForFunction(() => window.__armature.desc.name === 'Planar 2R' && window.__armature.q[1] === 1.2);
  await settle(page);
  const r = await page.evaluate(async () => {
    const draw = await import('./js/draw.js');
    const app = window.__armature;
    const s = app.state;
    const k = 0.25;
    const items = draw.buildScene(s, app.desc, app.q, { frames: 'ends', ellipsoid: s.ellipsoid, ellipsoidScale: k, target: null, size: app.size });
    const ellipses = items.filter((it) => it.kind === 'polyline' && String(it.colour) === '160,40,170');
    // The principal ellipses (axes 0-1, 0-2, 1-2) start at their first semi-axis and pass the
    // second a quarter turn on (point 10 of 40).
    const c = s.position;
    const semi = (pts, i) => [0, 1, 2].map((d) => (pts[i][d] - c[d]) / k);
    const drawn = ellipses.length === 3 ? [semi(ellipses[0].pts, 0), semi(ellipses[0].pts, 10), semi(ellipses[1].pts, 10)] : [];
    const core = [0, 1, 2].map((j) => [0, 1, 2].map((d) => s.ellipsoid.axes[3 * j + d] * s.ellipsoid.lengths[j]));
    // Independently of the core's ellipsoid: sum of a aᵀ over the drawn semi-axes = J_v J_vᵀ.
    const n = app.robot.dof, J = s.jacobian;
    let worst = 0;
    for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) {
      let jj = 0;
      for (let col = 0; col < n; col++) jj += J[6 * col + i] * J[6 * col + j];
      const aa = drawn.reduce((sum, a) => sum + a[i] * a[j], 0);
      worst = Math.max(worst, Math.abs(aa - jj));
    }
    return { count: ellipses.length, drawn, core, worst, lengths: Array.from(s.ellipsoid.lengths) };
  });
  assert(r.count === 3, `${r.count} principal ellipses drawn`);
  const off = Math.max(...r.drawn.map((a, j) => maxDiff(a, r.core[j])));
  assert(off < 1e-12, `drawn semi-axes differ from state.ellipsoid by ${off}`);
  assert(r.worst < 1e-12, `drawn semi-axes do not span J_v J_vᵀ (off by ${r.worst})`);
  assert(r.lengths[0] >= r.lengths[1] && r.lengths[1] >= r.lengths[2] && r.lengths[2] < 1e-12, `lengths ${r.lengths}`);
  return `semi-axes ${r.lengths.map((x) => x.toFixed(4)).join(', ')} m/s; Σ a aᵀ = J_v J_vᵀ within ${r.worst.toExponential(1)}`;
});

await check('the page does no linear algebra of its own: no eigen-solver in its modules, and the ellipsoid toggle still draws', async () => {
  const r = await page.evaluate(async () => {
    const names = ['main', 'draw', 'panels', 'dh-table', 'ik', 'joints', 'view', 'camera', 'format', 'url-state'];
    const found = [];
    for (const name of names) {
      const m = await import(`./js/${name}.js`);
      const src = await (await fetch(`./js/${name}.js`)).text();
      if ('symmetricEigen3' in m || /symmetricEigen3|Jacobi rotation|rowsToColumnMajor/.test(src)) found.push(name);
    }
    return found;
  });
  assert(r.length === 0, `still in ${r.join(', ')}`);
  const purple = () => page.evaluate(() => {
    const c = document.getElementById('canvas');
    const copy = document.createElement('canvas');
    copy.width = c.width; copy.height = c.height;
    const cc = copy.getContext('2d', { willReadFrequently: true });
    cc.drawImage(c, 0, 0);
    const d = cc.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 100 && d[i] > 120 && d[i + 2] > 120 && d[i + 1] < 110 && Math.abs(d[i] - d[i + 2]) < 60) n++;
    return n;
  });
  const on = await purple();
  await page.uncheck('#show-ellipsoid');
  await settle(page);
  const off = await purple();
  await page.check('#show-ellipsoid');
  await settle(page);
  const again = await purple();
  assert(on > 300 && off < on / 20 && again === on, `ellipsoid pixels: on ${on}, off ${off}, on again ${again}`);
  return `ellipsoid pixels: ${on} shown, ${off} hidden`;
});
await shot(page, '09b-planar2-ellipsoid-view', { clip: await page.$eval('#panel-view', (e) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y, width: r.width, height: r.height }; }) });

await check('rows can be added, moved and removed', async () => {
  await page.selectOption('#preset', 'planar2');
  await settle(page);
  await page.click('#add-row');
  await settle(page);
  assert((await page.evaluate(() => window.__armature.robot.dof)) === 3, 'add');
  await page.fill('#dh-body input[data-row="2"][data-field="a"]', '0.5');
  await page.click('#dh-body tr[data-row="2"] button[data-action="up"]');
  await settle(page);
  const a = await page.evaluate(() => window.__armature.desc.links.map((l) => l.a));
  assert(a[1] === 0.5 && a[2] === 1, `moved: ${a}`);
  await page.click('#dh-body tr[data-row="0"] button[data-action="remove"]');
  await settle(page);
  assert((await page.evaluate(() => window.__armature.robot.dof)) === 2, 'remove');
});

await check('JSON export and import round-trip the description', async () => {
  await page.selectOption('#preset', 'stanford');
  await page.evaluate(() => { document.getElementById('json-io').open = true; });
  await page.click('#json-export');
  const text = await page.$eval('#json-text', (e) => e.value);
  const parsed = JSON.parse(text);
  assert(parsed.links.length === 6 && parsed.links[2].joint === 'P', 'export');
  parsed.name = 'Imported arm';
  parsed.links[0].d = 0.5;
  await page.fill('#json-text', JSON.stringify(parsed));
  await page.click('#json-import');
  await settle(page);
  const s = await page.evaluate(() => ({ name: window.__armature.desc.name, d: window.__armature.desc.links[0].d }));
  assert(s.name === 'Imported arm' && s.d === 0.5, JSON.stringify(s));
  await page.fill('#json-text', '{"convention":"standard","links":[{"joint":"X"}]}');
  await page.click('#json-import');
  const err = await page.$eval('#json-error', (e) => ({ hidden: e.hidden, text: e.textContent }));
  assert(!err.hidden && /links\[0\]\.joint/.test(err.text), JSON.stringify(err));
  assert((await page.evaluate(() => window.__armature.desc.name)) === 'Imported arm', 'bad import changed the arm');
  return `bad import: "${err.text.slice(0, 70)}…"`;
});

await check('frame time: a slider move on the 7-DOF Panda (measured, not asserted)', async () => {
  await page.selectOption('#preset', 'panda');
  await page.selectOption('#frames-shown', 'all');
  await settle(page);
  await page.evaluate(() => {
    window.__armature.timings.length = 0;
    // The slider's input handler (setQ: the undo step, the link, the IK panel's reset) runs once
    // per move, outside the frame the page times itself: timed from a capturing listener on the
    // window (first) to a bubbling one (last).
    window.__inputMs = [];
    let t0 = 0;
    window.addEventListener('input', () => { t0 = performance.now(); }, true);
    window.addEventListener('input', () => { window.__inputMs.push(performance.now() - t0); });
  });
  await page.focus('#q-range-3');
  for (let k = 0; k < 80; k++) {
    await page.keyboard.press(k < 40 ? 'ArrowRight' : 'ArrowLeft');
    await settle(page);
  }
  const { frames: t, input } = await page.evaluate(() => ({ frames: window.__armature.timings.slice(), input: window.__inputMs.slice() }));
  assert(t.length >= 60, `only ${t.length} frames rendered`);
  // one input event, then one frame, per key press: their sum is the JavaScript a move costs
  if (input.length === t.length) t.forEach((x, i) => { x.input = input[i]; x.move = input[i] + x.total; });
  const stat = (key) => {
    const v = t.map((x) => x[key]).sort((a, b) => a - b);
    return { median: v[Math.floor(v.length / 2)], mean: v.reduce((a, b) => a + b, 0) / v.length, p95: v[Math.floor(v.length * 0.95)], max: v[v.length - 1] };
  };
  // performance.now() is clamped to 0.1 ms here (with jitter): the means are unbiased, the medians are whole ticks
  const f = (s) => `median ${s.median.toFixed(2)} ms (mean ${s.mean.toFixed(2)}), 95th percentile ${s.p95.toFixed(2)} ms, max ${s.max.toFixed(2)} ms`;
  const move = t[0].move !== undefined;
  if (move) measurements.push(`7-DOF Panda slider move, ${t.length} moves, all the page's JavaScript per move (input handler + frame): ${f(stat('move'))}`);
  measurements.push(`${move ? '   the frame alone' : '7-DOF Panda slider move'}, ${t.length} frames (kinematics + canvas drawing + all panels): ${f(stat('total'))}`);
  measurements.push(`   of which kinematics (one core call, robot.state): ${f(stat('kinematics'))}; drawing: ${f(stat('draw'))}; panels: ${f(stat('panels'))}${move ? `; the input handler before the frame: ${f(stat('input'))}` : ''}`);
  await shot(page, '10-panda-all-frames-view');
  // The same move with the canvas rasterised inside the measurement: a 1-pixel read-back forces
  // Chromium to finish drawing (software rasterisation here: --disable-gpu). On its own page,
  // because read-backs make Chromium print a performance hint on the console.
  const bench = await browser.newPage({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 2 });
  await bench.goto(`${BASE}#robot=panda&frames=all`);
  await bench.waitForSelector('body[data-ready=true]', { timeout: 10000 });
  const full = await bench.evaluate(() => {
    const app = window.__armature;
    const ctx = document.getElementById('canvas').getContext('2d');
    const q = Float64Array.from(app.q);
    const times = [];
    for (let k = 0; k < 200; k++) {
      q[3] = -2.2 + 0.6 * Math.sin(k / 15);
      const t0 = performance.now();
      app.setQ(q);
      app.renderNow();
      ctx.getImageData(0, 0, 1, 1);
      times.push(performance.now() - t0);
    }
    return times.sort((a, b) => a - b);
  });
  await bench.close();
  const fs_ = { median: full[100], mean: full.reduce((a, b) => a + b, 0) / full.length, p95: full[190], max: full[199] };
  measurements.push(`   the same with rasterisation forced inside the measurement (200 frames, software raster, 2x device pixels): ${f(fs_)}`);
  return `${t.length} frames, JS work ${f(stat(move ? 'move' : 'total'))}${move ? ' (input handler + frame)' : ''}; with rasterisation ${f(fs_)}`;
});

await page.close();

// --- narrow screens and embedding --------------------------------------------------------------
await check('usable at 360 px wide: nothing wider than the screen', async () => {
  const p = await openPage('', { width: 360, height: 740 });
  const s = await p.evaluate(() => ({ doc: document.documentElement.scrollWidth, canvas: document.getElementById('canvas').getBoundingClientRect().width }));
  await shot(p, '11-narrow-360');
  for (const id of ['panel-joints', 'panel-table', 'panel-pose', 'panel-jacobian', 'panel-ik', 'panel-transforms']) {
    await p.locator(`#${id}`).screenshot({ path: path.join(shots, `11-narrow-360-${id}.png`) });
  }
  await p.close();
  assert(s.doc <= 360, `page is ${s.doc} px wide`);
  assert(s.canvas > 300, `canvas only ${s.canvas} px`);
  return `canvas ${s.canvas.toFixed(0)} px wide`;
});

await check('touch: a two-finger pinch zooms the view', async () => {
  const p = await browser.newPage({ viewport: { width: 360, height: 740 }, deviceScaleFactor: 2, hasTouch: true, isMobile: true });
  p.on('pageerror', (e) => consoleProblems.push(`touch page: page error: ${e.message}`));
  await p.goto(BASE);
  await p.waitForSelector('body[data-ready=true]', { timeout: 10000 });
  const box = await p.$eval('#canvas', (c) => { const r = c.getBoundingClientRect(); return { x: r.x + r.width / 2, y: r.y + r.height / 2 }; });
  const before = await p.evaluate(() => window.__armature.cam.dist);
  const cdp = await p.context().newCDPSession(p);
  const touch = (type, d) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x: box.x - d, y: box.y, id: 1 }, { x: box.x + d, y: box.y, id: 2 }] });
  await touch('touchStart', 20);
  for (let d = 25; d <= 100; d += 5) await touch('touchMove', d);
  await touch('touchEnd', 0);
  await settle(p);
  const after = await p.evaluate(() => window.__armature.cam.dist);
  await p.close();
  assert(after < before * 0.5, `distance ${before} -> ${after}`);
  return `camera distance ×${(after / before).toFixed(2)} for fingers spreading 40 -> 200 px`;
});

await check('at 720 x 620 (the embed code\'s size): nothing wider than the window', async () => {
  const p = await openPage('#robot=panda&frames=all', { width: 720, height: 620 });
  const full = await p.evaluate(() => document.documentElement.scrollWidth);
  await shot(p, '13-720x620-panda');
  await shot(p, '13-720x620-panda-full', { fullPage: true });
  const e = await openPage('?embed&panels=view,joints#robot=panda', { width: 720, height: 620 });
  const embed = await e.evaluate(() => document.documentElement.scrollWidth);
  await shot(e, '13-720x620-embed-panda');
  await p.close(); await e.close();
  assert(full <= 720 && embed <= 720, `page ${full} px, embed ${embed} px wide`);
  return `page ${full} px, embed ${embed} px`;
});

await check('embed mode shows only the chosen panels', async () => {
  const p = await openPage('?embed&panels=view,joints#robot=planar2&q=0.5,0.5', { width: 640, height: 480 });
  const s = await p.evaluate(() => ({ table: document.getElementById('panel-table').hidden, view: document.getElementById('panel-view').hidden, joints: document.getElementById('panel-joints').hidden, name: window.__armature.desc.name, mode: window.__armature.cam.mode }));
  await shot(p, '12-embed-planar2');
  await p.close();
  assert(s.table && !s.view && !s.joints, JSON.stringify(s));
  assert(s.name === 'Planar 2R' && s.mode === 'xy', JSON.stringify(s));
  return `${s.name}, planar ${s.mode} view`;
});

await check('no console errors or warnings on any page', async () => {
  assert(consoleProblems.length === 0, consoleProblems.join('\n'));
});

await browser.close();
server.close();

console.log('\nmeasured:');
for (const m of measurements) console.log(`  ${m}`);
console.log(`screenshots in ${path.relative(process.cwd(), shots) || shots}`);
const failed = results.filter((r) => !r.ok);
const skipped = results.filter((r) => r.skipped);
console.log(`\n${results.length - failed.length - skipped.length} of ${results.length} browser checks passed${skipped.length ? `, ${skipped.length} skipped` : ''}${failed.length ? `, ${failed.length} FAILED` : ''}`);
process.exit(failed.length ? 1 : 0);
