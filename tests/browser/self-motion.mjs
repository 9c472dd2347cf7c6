// The self-motion of a 7-joint arm on the page (issue 11): after an IK solve, the Panda and the
// iiwa get a slider for their free joint q7 (robot.ikineAll(T, { free })); moving it by keyboard,
// or Sweep, moves the arm while the tool pose stays where it was (checked against the pose before,
// to 1e-9), and the other joints change. Screenshots in screenshots/.
//
// usage: node tests/browser/self-motion.mjs   (after scripts/build.sh web)

import { startHarness, assert, settle, shot } from './lib/harness.mjs';

const { check, openPage, finish } = await startHarness();
console.log('browser tests (the self-motion of 7-joint arms): Chromium at /usr/bin/chromium');

const maxdiff = (a, b) => Math.max(...a.map((x, i) => Math.abs(x - b[i])));

for (const robot of ['panda', 'iiwa14']) {
  await check(`${robot}: Solve lists the solutions with q7 as it is, and the q7 slider and Sweep move the elbow with the tool kept`, async () => {
    const page = await openPage(`#robot=${robot}&q=0.3,-0.4,0.2,-1.6,0.5,1.4,0.2`);
    await page.click('#ik-current');
    await page.click('#ik-solve');
    await page.waitForSelector('#self-motion-q7', { timeout: 10000 });
    await settle(page);
    const before = await page.evaluate(() => ({ T: Array.from(window.__armature.lastT), q: Array.from(window.__armature.q) }));
    const listed = await page.$$eval('#ik-branches .branch', (b) => b.length);
    assert(listed >= 1, 'solutions listed');
    // the keyboard moves the free joint: 40 steps of the range's 1/1000
    await page.focus('#self-motion-q7');
    for (let i = 0; i < 40; i++) await page.keyboard.press('ArrowRight');
    await settle(page);
    const moved = await page.evaluate(() => ({ T: Array.from(window.__armature.lastT), q: Array.from(window.__armature.q), note: document.querySelector('.self-motion-note').textContent }));
    assert(maxdiff(moved.T, before.T) < 1e-9, `the tool moved by ${maxdiff(moved.T, before.T)}`);
    assert(Math.abs(moved.q[6] - before.q[6]) > 0.05, `q7 ${before.q[6]} -> ${moved.q[6]}`);
    assert(maxdiff(moved.q.slice(0, 6), before.q.slice(0, 6)) > 1e-3, 'the other joints follow');
    assert(/solution/.test(moved.note), moved.note);
    // the list follows the slider: the solutions with q7 at its new value, as many as the note says
    const list = await page.evaluate(() => ({ heading: document.querySelector('#ik-branches .branches').previousElementSibling.textContent, count: document.querySelectorAll('#ik-branches .branch').length }));
    const value = moved.note.split(':')[0].split('= ')[1];
    assert(list.heading.includes(`= ${value} (`), `the list's heading "${list.heading}" is not for ${value}`);
    assert(moved.note.includes(`: ${list.count} solution`), `${list.count} listed, note "${moved.note}"`);
    await shot(page, `self-motion-${robot}`);
    // Sweep for a second: the tool still stays, q keeps changing
    await page.click('.self-motion button');
    await page.waitForTimeout(1000);
    const swept = await page.evaluate(() => ({ T: Array.from(window.__armature.lastT), q: Array.from(window.__armature.q) }));
    await page.click('.self-motion button'); // stop
    assert(maxdiff(swept.T, before.T) < 1e-9, `the tool moved during the sweep by ${maxdiff(swept.T, before.T)}`);
    assert(maxdiff(swept.q, moved.q) > 1e-3, 'the sweep moves the arm');
    await page.close();
    return `${listed} solutions, then ${list.count} at the moved q7 ("${list.heading}"); q7 ${before.q[6].toFixed(3)} -> ${moved.q[6].toFixed(3)} by keyboard, ${swept.q[6].toFixed(3)} after 1 s of Sweep; tool kept to 1e-9`;
  });
}

await check('a pose whose q7 has solutions on two stretches of its range (the Panda here: about -166° to -80° and -8° to 100°): the page says where, and Sweep runs along the stretch the arm is on, never holding still over a gap and then jumping', async () => {
  const page = await openPage('#robot=panda&q=0,-0.3,0,-2.2,0,2,0.8');
  await page.click('#ik-current');
  await page.click('#ik-solve');
  await page.waitForSelector('#self-motion-q7', { timeout: 10000 });
  await settle(page);
  const text = await page.$eval('.self-motion-range', (e) => e.textContent);
  const stretches = [...text.matchAll(/from (−?-?[\d.]+)° to (−?-?[\d.]+)°/g)].map((m) => [m[1], m[2]].map((x) => Number(x.replace('−', '-'))));
  assert(stretches.length === 2 && stretches[1][0] < 0 && stretches[1][1] > 90 && stretches[0][1] < -70, text);
  const before = Array.from(await page.evaluate(() => window.__armature.lastT));
  await page.click('.self-motion button');
  const seen = [];
  for (let t = 0; t < 6200; t += 100) {
    await page.waitForTimeout(100);
    seen.push(await page.evaluate(() => ({ q7: window.__armature.q[6] * 180 / Math.PI, note: document.querySelector('.self-motion-note').textContent, T: Array.from(window.__armature.lastT) })));
  }
  await page.close();
  const [a, b] = stretches[1];
  const outside = seen.filter((s) => s.q7 < a - 3.1 || s.q7 > b + 3.1);
  const stuck = seen.filter((s) => /No solution/.test(s.note));
  const moved = Math.max(...seen.map((s) => Math.max(...s.T.map((x, k) => Math.abs(x - before[k])))));
  assert(!outside.length && !stuck.length, `q7 left its stretch [${a}, ${b}]: ${outside.map((s) => s.q7.toFixed(1))}; held over a gap: ${stuck.length} samples ("${stuck[0]?.note}")`);
  assert(moved < 1e-9, `the tool moved by ${moved}`);
  const q7s = seen.map((s) => s.q7);
  assert(Math.max(...q7s) > b - 10 && Math.min(...q7s) < a + 10, `the sweep went from ${Math.min(...q7s).toFixed(1)}° to ${Math.max(...q7s).toFixed(1)}°`);
  return `"${text}"; q7 swept ${Math.min(...q7s).toFixed(1)}° to ${Math.max(...q7s).toFixed(1)}° in ${seen.length} samples, tool kept`;
});

await check('Sweep stops when the target moves (it had kept moving the arm on the old pose, 0.12 m from the new target), runs along the stretch the slider took the arm to (the iiwa: Home puts q7 on another stretch), and an unreachable pose offers no slider; twins the view draws alike are said', async () => {
  const page = await openPage('#robot=iiwa14&q=0.3,-0.4,0.2,-1.6,0.5,1.4,0.2');
  await page.click('#ik-current');
  await page.click('#ik-solve');
  await page.waitForSelector('#self-motion-q7');
  const twinsNote = await page.$eval('.branch-twins', (e) => e.textContent).catch(() => '');
  // Home: q7 at its lower limit, on the first stretch; Sweep must stay on that one
  const text = await page.$eval('.self-motion-range', (e) => e.textContent);
  const first = [...text.matchAll(/from (−?-?[\d.]+)° to (−?-?[\d.]+)°/g)].map((m) => [m[1], m[2]].map((x) => Number(x.replace('−', '-'))))[0];
  await page.focus('#self-motion-q7');
  await page.keyboard.press('Home');
  await settle(page);
  await page.click('.self-motion button:text("Sweep")');
  const q7s = [];
  for (let t = 0; t < 2000; t += 100) { await page.waitForTimeout(100); q7s.push(await page.evaluate(() => window.__armature.q[6] * 180 / Math.PI)); }
  // the target moves by keys while the sweep runs: the sweep stops, the arm is at the new target
  await page.focus('#canvas');
  for (let k = 0; k < 8; k++) await page.keyboard.press('Shift+PageDown');
  await page.waitForTimeout(1500);
  const after = await page.evaluate(() => ({ target: window.__armature.target, T: Array.from(window.__armature.lastT), q: Array.from(window.__armature.q) }));
  await page.waitForTimeout(300);
  const later = await page.evaluate(() => Array.from(window.__armature.q));
  const gap = Math.hypot(after.T[12] - after.target.p[0], after.T[13] - after.target.p[1], after.T[14] - after.target.p[2]);
  // far out of reach: no slider, and a sentence that says so
  await page.fill('#ik-x', '2.5');
  await page.press('#ik-x', 'Enter');
  await page.waitForSelector('.self-motion-range');
  const far = await page.evaluate(() => ({ text: document.querySelector('.self-motion-range').textContent, slider: !document.getElementById('self-motion-q7').hidden }));
  await page.close();
  assert(q7s.every((v) => v >= first[0] - 0.5 && v <= first[1] + 0.5), `after Home the sweep left the stretch [${first}]: ${q7s.map((v) => v.toFixed(1))}`);
  assert(after.target.reachable && gap < 1e-6 && later.every((x, i) => x === after.q[i]), `after the target moved: tool ${gap} m from it, q still changing ${later.some((x, i) => x !== after.q[i])}`);
  assert(/out of reach/.test(far.text) && !far.slider, JSON.stringify(far));
  assert(/drawn alike|draws them alike/.test(twinsNote), `twins note: "${twinsNote}"`);
  return `stretch [${first}]: sweep ${Math.min(...q7s).toFixed(1)}..${Math.max(...q7s).toFixed(1)}°; target moved: tool ${gap.toExponential(1)} m from it, arm still; far: "${far.text}"; "${twinsNote.slice(0, 60)}…"`;
});

/** The iiwa's arm angle at q, computed here from its frames (as tests/ik_reduced.rs does): S, E, W the origins of frames 1, 3 and 5; the angle about S->W from the plane of S->W and z to that of S->W and E. */
const iiwaArmAngle = (page) => page.evaluate(() => {
  const f = window.__armature.robot.fkineAll(window.__armature.q);
  const o = (i) => [f[16 * i + 12], f[16 * i + 13], f[16 * i + 14]];
  const sub = (a, b) => a.map((x, i) => x - b[i]), dot = (a, b) => a.reduce((t, x, i) => t + x * b[i], 0);
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const [S, E, W] = [o(1), o(3), o(5)];
  const n = Math.hypot(...sub(W, S)), u = sub(W, S).map((x) => x / n);
  const perp = (v) => { const w = sub(v, u.map((x) => x * dot(u, v))); const m = Math.hypot(...w); return w.map((x) => x / m); };
  const r = perp([0, 0, 1]), el = perp(sub(E, S));
  return Math.atan2(dot(u, cross(r, el)), dot(r, el));
});

await check('iiwa14 (S-R-S): the arm angle can be the free parameter instead of q7; its slider starts at the arm\'s arm angle, and moving it by keyboard swings the elbow to that arm angle (measured here from the frames) with the tool kept', async () => {
  const page = await openPage('#robot=iiwa14&q=0.3,-0.4,0.2,-1.6,0.5,1.4,0.2');
  await page.click('#ik-current');
  await page.click('#ik-solve');
  await page.waitForSelector('input[name=self-motion-param][value=armAngle]', { timeout: 10000 });
  const before = await page.evaluate(() => ({ T: Array.from(window.__armature.lastT), q: Array.from(window.__armature.q) }));
  const psi0 = await iiwaArmAngle(page);
  await page.click('input[name=self-motion-param][value=armAngle]');
  await page.waitForFunction(() => /arm angle/.test(document.querySelector('label[for=self-motion-q7]').textContent), null, { timeout: 20000 });
  const start = await page.evaluate(() => Number(document.getElementById('self-motion-q7').value));
  assert(Math.abs(start - psi0) < 0.01, `the slider starts at ${start}, the arm angle is ${psi0}`);
  await page.focus('#self-motion-q7');
  for (let i = 0; i < 40; i++) await page.keyboard.press('ArrowRight');
  await settle(page);
  const after = await page.evaluate(() => ({ T: Array.from(window.__armature.lastT), q: Array.from(window.__armature.q), v: Number(document.getElementById('self-motion-q7').value), note: document.querySelector('.self-motion-note').textContent, heading: document.querySelector('#ik-branches .branches').previousElementSibling.textContent }));
  const psi = await iiwaArmAngle(page);
  await shot(page, 'self-motion-iiwa14-arm-angle');
  await page.close();
  assert(maxdiff(after.T, before.T) < 1e-9, `the tool moved by ${maxdiff(after.T, before.T)}`);
  assert(Math.abs(psi - after.v) < 1e-9 && Math.abs(after.v - start) > 0.2, `arm angle ${psi} at the slider's ${after.v} (from ${start})`);
  assert(maxdiff(after.q, before.q) > 1e-3 && /arm angle ψ = /.test(after.note) && /with arm angle ψ = /.test(after.heading), JSON.stringify(after));
  return `arm angle ${psi0.toFixed(4)} -> ${psi.toFixed(4)} rad (slider ${after.v.toFixed(4)}); "${after.heading}"`;
});

await finish();
