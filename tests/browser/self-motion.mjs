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

await finish();
