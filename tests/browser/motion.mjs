// The Motion panel in headless Chromium: a move between named configurations ends drawn at the
// target; scrubbing the time slider draws the quintic computed here; a Cartesian move keeps the
// tool on the straight line; a path through a singularity and one that must change branch are
// reported beside the panel; J q̇ of a planar 2R arm equals the hand computation. Forward
// kinematics for the checks is plain JS (bench/dh_plain.cjs), never the page's own numbers.
//
// usage: node tests/browser/motion.mjs   (after scripts/build.sh web)

import { createRequire } from 'node:module';
import { startHarness, assert, settle, shot, clipOf } from './lib/harness.mjs';

const require = createRequire(import.meta.url);
const { PlainDH } = require('../../bench/dh_plain.cjs');
const { check, openPage, finish } = await startHarness();
console.log('browser tests (motion): Chromium at /usr/bin/chromium');
const DEG = Math.PI / 180;
const maxdiff = (a, b) => { assert(a.length === b.length, `lengths ${a.length} ${b.length}`); let m = 0; for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i])); return m; };

const page = await openPage('');
const desc = await page.evaluate(() => window.__armature.desc);
const plain = new PlainDH(desc);
const fk = (q) => { const o = new Float64Array(16); plain.fkine(q, o); return o; };
const configs = await page.evaluate(() => { const c = window.__armature.robot.configurations(); return Object.fromEntries(Object.entries(c).map(([k, v]) => [k, Array.from(v)])); });
const appQ = () => page.evaluate(() => Array.from(window.__armature.q));
const drawnT = () => page.evaluate(() => Array.from(window.__armature.lastT));
// a motion is computed after the full build has loaded (the first time): wait for that, then for the end
const waitStarted = () => page.waitForFunction(() => !window.__armature.motion.busy && window.__armature.motion.anim, null, { timeout: 20000 });
const waitStopped = async () => { await waitStarted(); await page.waitForFunction(() => !window.__armature.motion.playing, null, { timeout: 20000 }); };
const scrub = async (v) => { await page.$eval('#motion-time', (el, v) => { el.value = String(v); el.dispatchEvent(new Event('input', { bubbles: true })); }, v); await settle(page); };
/** Roll, pitch, yaw of R (column-major 4x4) in the page's default order zyx: R = Rz(yaw) Ry(pitch) Rx(roll). */
const rpyOf = (T) => [Math.atan2(T[6], T[10]), -Math.asin(T[2]), Math.atan2(T[1], T[0])];
async function typePose(T) {
  const [r, p, y] = rpyOf(T);
  const vals = { x: T[12], y: T[13], z: T[14], roll: r / DEG, pitch: p / DEG, yaw: y / DEG };
  for (const [k, v] of Object.entries(vals)) await page.fill(`#motion-${k}`, v.toPrecision(17));
}

await check('play between two named configurations: the drawn arm ends at the target, one undo step', async () => {
  const q0 = await appQ();
  await page.selectOption('#motion-config', 'qr');
  await page.fill('#motion-duration', '0.6');
  await page.click('#motion-go-config');
  await waitStopped();
  await settle(page);
  const q = await appQ();
  assert(maxdiff(q, configs.qr) < 1e-12, `q ${q} vs qr ${configs.qr}`);
  const T = await drawnT();
  assert(maxdiff(T, fk(configs.qr)) < 1e-9, 'the drawn pose is fkine(qr)');
  const sliders = await page.$$eval('input[id^=q-range-]', (els) => els.map((e) => Number(e.value)));
  assert(maxdiff(sliders, configs.qr.map((x) => x / DEG)) <= 0.05 + 1e-9, `joint sliders ${sliders}`);
  const undoTitle = await page.getAttribute('#undo', 'title');
  assert(/motion to qr/.test(undoTitle), `undo says ${undoTitle}`);
  await page.click('#undo');
  await settle(page);
  assert(maxdiff(await appQ(), q0) < 1e-12, 'undo puts the arm back where the motion started');
  return `ended at qr to ${maxdiff(T, fk(configs.qr)).toExponential(1)}; undo: "${undoTitle}"`;
});

await check('scrubbing the time slider draws the quintic at that time', async () => {
  const q0 = await appQ(), q1 = configs.qz;
  await page.selectOption('#motion-config', 'qz');
  await page.fill('#motion-duration', '30');
  await page.click('#motion-go-config');
  await waitStarted();
  await page.click('#motion-play'); // pause
  const out = [];
  for (const [v, tau] of [[500, 0.5], [250, 0.25], [875, 0.875]]) {
    await scrub(v);
    const s = 10 * tau ** 3 - 15 * tau ** 4 + 6 * tau ** 5; // the rest-to-rest quintic
    const want = q0.map((a, j) => a + (q1[j] - a) * s);
    const q = await appQ();
    assert(maxdiff(q, want) < 1e-12, `tau ${tau}: q ${q} vs ${want}`);
    assert(maxdiff(await drawnT(), fk(want)) < 1e-9, `tau ${tau}: the drawn pose`);
    const label = await page.textContent('#motion-time-label');
    assert(label.includes(`t = ${(30 * tau).toFixed(2)} s`), label);
    out.push(`${tau}: ${maxdiff(q, want).toExponential(1)}`);
  }
  assert(!(await page.evaluate(() => window.__armature.motion.playing)), 'scrubbing pauses');
  await shot(page, 'motion-scrub', { clip: await clipOf(page, '#panel-motion') });
  return out.join(', ');
});

await check('a Cartesian move: the tool positions along it are collinear, the end is the typed pose', async () => {
  await page.evaluate(() => window.__armature.setQ([0, 0.6, -2.6, 0.1, 0.7, 0.2]));
  await settle(page);
  const T0 = await drawnT();
  const T1 = fk([0.4, 0.3, -2.9, -0.2, 0.9, 0.5]);
  await typePose(T1);
  await page.fill('#motion-duration', '0.8');
  await page.click('#motion-go-line');
  await waitStopped();
  await settle(page);
  assert(maxdiff(await drawnT(), T1) < 1e-9, 'the motion ends at the typed pose');
  const line = [0, 1, 2].map((k) => T1[12 + k] - T0[12 + k]);
  const L = Math.hypot(...line);
  const off = (T) => { const p = [0, 1, 2].map((k) => T[12 + k] - T0[12 + k]); const c = [p[1] * line[2] - p[2] * line[1], p[2] * line[0] - p[0] * line[2], p[0] * line[1] - p[1] * line[0]]; return Math.hypot(...c) / L; };
  // every sample of the motion, by plain forward kinematics of its q
  const { qs, k } = await page.evaluate(() => ({ qs: Array.from(window.__armature.motion.anim.q), k: window.__armature.motion.anim.k }));
  let worst = 0;
  for (let i = 0; i < k; i++) worst = Math.max(worst, off(fk(qs.slice(6 * i, 6 * i + 6))));
  assert(worst < 1e-9, `a sample is ${worst} m off the line`);
  // and the arm as drawn at slider points that fall on samples
  let drawn = 0;
  for (const v of [125, 250, 500, 750, 875]) { await scrub(v); drawn = Math.max(drawn, off(await drawnT())); }
  assert(drawn < 1e-9, `the drawn tool is ${drawn} m off the line`);
  const warnings = await page.textContent('#motion-warnings');
  assert(/Nothing to report/.test(warnings), warnings);
  return `${k} samples within ${worst.toExponential(1)} m of the line, drawn within ${drawn.toExponential(1)} m`;
});

await check('a path through the wrist singularity is reported beside the panel', async () => {
  await page.evaluate(() => window.__armature.setQ([0, 0.6, -2.6, 0.8, 0.3, 0.2]));
  await settle(page);
  await typePose(fk([0, 0.6, -2.6, 0.8, -0.3, 0.2]));
  await page.fill('#motion-duration', '0.5');
  await page.click('#motion-go-line');
  await waitStopped();
  const items = await page.$$eval('#motion-warnings li', (els) => els.map((e) => e.textContent));
  assert(items.some((t) => /near a singularity \(singular\)/.test(t) && /collinear/.test(t)), items.join(' | '));
  await scrub(500);
  const now = await page.textContent('#motion-now');
  assert(/near a singularity/.test(now), `at the middle: ${now}`);
  await shot(page, 'motion-singularity', { clip: await clipOf(page, '#panel-motion') });
  return items.join(' | ');
});

await check('a path that must change branch reports the jump', async () => {
  const err = await page.evaluate(() => window.__armature.applyDescription({ name: '2R, elbow one way', convention: 'standard', links: [{ joint: 'R', a: 1 }, { joint: 'R', a: 1, qlim: [0, Math.PI] }] }, { q: [-1.5708, 0.5], resetView: true }));
  assert(err === null, err);
  await settle(page);
  // from (x, y) = tool now to its mirror across the base line x = 0.01
  await page.evaluate(() => { const app = window.__armature; const s = app.robot.ikineAll([[1, 0, 0, 0.01], [0, 1, 0, -1.2], [0, 0, 1, 0], [0, 0, 0, 1]]).find((x) => x.withinLimits); app.setQ(s.q); });
  await settle(page);
  const T1 = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.01, 1.2, 0, 1];
  await page.fill('#motion-x', '0.01');
  await page.fill('#motion-y', '1.2');
  await page.fill('#motion-duration', '0.5');
  await page.click('#motion-go-line');
  await waitStopped();
  await settle(page); // the frame that draws the final q
  const items = await page.$$eval('#motion-warnings li', (els) => els.map((e) => e.textContent));
  assert(items.some((t) => /branch jump/.test(t)), items.join(' | '));
  const T = await drawnT();
  assert(Math.hypot(T[12] - T1[12], T[13] - T1[13]) < 1e-9, 'the 2R ends at the typed point');
  await shot(page, 'motion-jump', { clip: await clipOf(page, '#panel-motion') });
  return items.join(' | ');
});

await check('J q̇ of a planar 2R arm equals the hand computation, world and tool frame', async () => {
  await page.selectOption('#preset', 'planar2');
  await settle(page);
  const [q1, q2, w1, w2] = [0.3, 0.5, 1.0, -2.0];
  await page.evaluate(([a, b]) => window.__armature.setQ([a, b]), [q1, q2]);
  await page.fill('#motion-qd-0', String(w1));
  await page.fill('#motion-qd-1', String(w2));
  await settle(page);
  const read = () => page.$$eval('#motion-velocity td', (tds) => tds.map((td) => Number(td.dataset.value)));
  // unit links: p = (c1 + c12, s1 + s12); v = dp/dt, omega_z = q1' + q2'
  const [s1, c1, s12, c12] = [Math.sin(q1), Math.cos(q1), Math.sin(q1 + q2), Math.cos(q1 + q2)];
  const vx = -(s1 + s12) * w1 - s12 * w2, vy = (c1 + c12) * w1 + c12 * w2, wz = w1 + w2;
  const world = await read();
  assert(maxdiff(world, [vx, vy, 0, 0, 0, wz]) < 1e-12, `world ${world}`);
  await page.check('input[name=motion-frame][value=tool]');
  await settle(page);
  const tool = await read();
  // the tool frame is the world turned by q1 + q2 about z: v_tool = Rz(q1 + q2)^T v
  const want = [c12 * vx + s12 * vy, -s12 * vx + c12 * vy, 0, 0, 0, wz];
  assert(maxdiff(tool, want) < 1e-12, `tool ${tool} vs ${want}`);
  await shot(page, 'motion-velocity', { clip: await clipOf(page, '#motion-velocity-box') });
  return `world [${world.map((x) => x.toFixed(4))}], tool [${tool.map((x) => x.toFixed(4))}]`;
});

await page.close();
await finish();
