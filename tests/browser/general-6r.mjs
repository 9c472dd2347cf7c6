// A general 6R arm on the page (issue 11): an arm that fits no closed-form family (random twists
// and offsets, typed as a DH table) gets every IK solution from Raghavan & Roth's elimination,
// which lives in the full build: the IK panel loads it on first need. Each listed solution is a
// button with its q as text and its own label ("general 6R, k of n"); choosing any of them keeps
// the tool where it was (to 1e-9), and the generating q is among them; the Motion panel lists the
// same solutions to move between. Screenshot in screenshots/.
//
// usage: node tests/browser/general-6r.mjs   (after scripts/build.sh web)

import { startHarness, assert, settle, shot } from './lib/harness.mjs';

const { check, openPage, finish } = await startHarness();
console.log('browser tests (general 6R inverse kinematics): Chromium at /usr/bin/chromium');

const maxdiff = (a, b) => Math.max(...a.map((x, i) => Math.abs(x - b[i])));
const wrap = (d) => d - 2 * Math.PI * Math.round(d / (2 * Math.PI));

const desc = {
  name: 'skew 6R',
  convention: 'standard',
  links: [
    { joint: 'R', a: 0.12, alpha: 1.1, d: 0.35, theta: 0.2 },
    { joint: 'R', a: 0.4, alpha: -0.4, d: 0.05, theta: 0 },
    { joint: 'R', a: 0.08, alpha: 1.9, d: -0.1, theta: 0.3 },
    { joint: 'R', a: 0.05, alpha: -1.2, d: 0.3, theta: 0 },
    { joint: 'R', a: 0.03, alpha: 0.8, d: 0.02, theta: -0.4 },
    { joint: 'R', a: 0.02, alpha: 0.3, d: 0.1, theta: 0 },
  ],
};
const q0 = [0.4, -0.6, 0.9, 0.3, -1.1, 0.7];
// (this q has a second solution near it: q1 0.43, q3 0.75)

await check('a general 6R arm: Solve lists every solution from the full build, each keeps the tool, the generating q among them', async () => {
  const page = await openPage(`#desc=${encodeURIComponent(JSON.stringify(desc))}&q=${q0.join(',')}`);
  await page.click('#ik-current');
  await page.click('#ik-solve');
  await page.waitForSelector('#ik-branches .branch', { timeout: 20000 });
  await settle(page);
  const before = await page.evaluate(() => ({ T: Array.from(window.__armature.lastT), q: Array.from(window.__armature.q) }));
  const labels = await page.$$eval('#ik-branches .branch button', (b) => b.map((x) => x.textContent));
  assert(labels.length >= 2 && labels.length <= 16, `${labels.length} solutions`);
  assert(labels.every((l) => /^general 6R, \d+ of \d+/.test(l)), labels.join(' | '));
  assert(new Set(labels).size === labels.length, 'each solution has its own label');
  let generating = 0;
  for (let k = 0; k < labels.length; k++) {
    await page.click(`#ik-branches .branch:nth-of-type(${k + 1}) button`);
    await settle(page);
    const now = await page.evaluate(() => ({ T: Array.from(window.__armature.lastT), q: Array.from(window.__armature.q) }));
    assert(maxdiff(now.T, before.T) < 1e-9, `${labels[k]}: the tool moved by ${maxdiff(now.T, before.T)}`);
    // the target is the pose as the IK fields show it (rounded), so the generating q is met to 1e-4
    if (now.q.every((v, i) => Math.abs(wrap(v - q0[i])) < 1e-4)) generating++;
  }
  assert(generating === 1, `the generating q was listed ${generating} times: ${(await page.$$eval('#ik-branches .branch-q', (b) => b.map((x) => x.textContent))).join(' | ')}`);
  // the Motion panel's "To IK branch" lists the same solutions (from the full build, now loaded)
  await page.focus('#motion-branch');
  await settle(page);
  const options = await page.$$eval('#motion-branch option', (o) => o.map((x) => x.textContent));
  assert(options.length === labels.length && options.every((o) => /^general 6R, \d+ of \d+/.test(o)), `Motion lists ${options.join(' | ')}`);
  await shot(page, 'general-6r');
  await page.close();
  return `${labels.length} solutions (${labels[0]} ...), each reaching the pose to 1e-9, the generating q among them`;
});

await finish();
