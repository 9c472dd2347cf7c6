// URDF robots on the page (issue 9), in headless Chromium: the three URDFs of tests/data/urdf.json
// (roboticstoolbox-python 1.5.0's rtb-data, xacro expanded) loaded by dropping a File onto the view
// (real drop events with a DataTransfer), by the file picker, by pasting their text and by a
// `#urdf=` link to a served file; the tool pose the page computes against the toolbox's samples to
// 1e-6 in both derived conventions; the URDF's joint names on the sliders; the table marked as
// derived; a cell edit that makes it a DH robot, undone back to the URDF robot; the tip chooser of
// a tree with several leaves and the links that reproduce each robot; bad URDFs (truncated, 50 MB,
// a missing file) said inline with the arm kept. Screenshots of each robot in screenshots/.
//
// usage: node tests/browser/urdf.mjs   (after scripts/build.sh web)

import fs from 'node:fs';
import path from 'node:path';
import { startHarness, assert, settle, shot, clipOf, root } from './lib/harness.mjs';

const { base, check, openPage, openHost, finish } = await startHarness();
console.log('browser tests (URDF on the page): Chromium at /usr/bin/chromium');

const data = JSON.parse(fs.readFileSync(path.join(root, 'tests/data/urdf.json'), 'utf8'));
const FILES = { Panda: 'panda.urdf', Puma560: 'puma560.urdf', px150: 'px150.urdf' };
const robots = data.robots.map((r) => ({ ...r, file: FILES[r.name] }));
const byName = (name) => robots.find((r) => r.name === name);
// the page's example files are the data's URDF texts, unchanged
for (const r of robots) assert(fs.readFileSync(path.join(root, 'www/robots', r.file), 'utf8') === r.urdf, `www/robots/${r.file} differs from tests/data/urdf.json`);

/** Drops a File holding `text` onto the view's canvas, as a user's drop does (dragenter, dragover, drop). */
async function dropFile(page, text, name) {
  await page.evaluate(({ text, name }) => {
    const dt = new DataTransfer();
    dt.items.add(new File([text], name, { type: 'application/xml' }));
    const canvas = document.getElementById('canvas');
    for (const type of ['dragenter', 'dragover', 'drop']) canvas.dispatchEvent(new DragEvent(type, { bubbles: true, cancelable: true, dataTransfer: dt }));
  }, { text, name });
}

/** Waits until the page shows the URDF robot read from `fileName`. */
async function urdfShown(page, fileName) {
  await page.waitForFunction((f) => window.__armature.urdf?.fileName === f, fileName, { timeout: 10000 });
  await settle(page);
}

/** What the page shows of its arm: the URDF record's facts, the slider labels, the note, the table's mark. */
const shown = (page) => page.evaluate(() => {
  const app = window.__armature;
  return {
    urdf: app.urdf ? { fileName: app.urdf.fileName, tip: app.urdf.tip, url: app.urdf.source.url ?? null, jointNames: app.urdf.jointNames } : null,
    convention: app.desc.convention, dof: app.robot.dof, desc: JSON.stringify(app.desc),
    labels: [...document.querySelectorAll('#joints .joint label')].map((l) => l.textContent),
    note: document.getElementById('urdf-note').hidden ? '' : document.getElementById('urdf-note').textContent,
    derivedMark: document.getElementById('dh').classList.contains('derived'),
    robotName: document.getElementById('robot-name').textContent,
    heads: [...document.querySelectorAll('#dh-head th')].map((t) => t.textContent),
    shareNote: !document.getElementById('share-note').hidden,
  };
});

/** Largest |page's tool pose - sample T| over the samples of `robot`, each set as the page's q. */
async function poseError(page, robot) {
  return page.evaluate(async (samples) => {
    const app = window.__armature;
    let worst = 0;
    for (const s of samples) {
      app.setQ(s.q);
      app.renderNow();
      const T = app.lastT; // column-major: row i, column j at 4 j + i
      for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) worst = Math.max(worst, Math.abs(T[4 * j + i] - s.T[i][j]));
    }
    return worst;
  }, robot.samples);
}

/** The position the pose panel prints (its numbers, as text). */
const posePanelPosition = (page) => page.$eval('#pose-p', (e) => e.textContent.replace(/\u2212/g, '-').match(/-?\d+(\.\d+)?(e-?\d+)?/g).map(Number));
// the console errors of the fetches these tests make fail on purpose
const EXPECTED_404 = { allowConsole: [/Failed to load resource: the server responded with a status of 404/] };

// --- each robot dropped onto the view, in both conventions ------------------------------------------
for (const robot of robots) {
  await check(`${robot.name}: dropped onto the view, ${robot.joints.length} joints named on the sliders, the table marked derived, fkine = the toolbox's samples to 1e-6 in standard and modified DH`, async () => {
    const page = await openPage();
    const before = await shown(page);
    await dropFile(page, robot.urdf, robot.file);
    await urdfShown(page, robot.file);
    let s = await shown(page);
    const leaves = await page.evaluate(() => window.__armature.urdf.leaves.map((l) => l.name));
    const notes = [];
    if (leaves.length > 1) {
      // several leaves: the chain ends where the tree branches and the leaves are offered; choose the sample's tip
      const options = await page.$$eval('#urdf-tip option', (os) => os.map((o) => o.value));
      assert(leaves.every((l) => options.includes(l)) && options.includes(robot.tip), `tip options ${options}`);
      notes.push(`default tip ${s.urdf.tip} of ${leaves.length} leaves`);
      await page.selectOption('#urdf-tip', robot.tip);
      await settle(page);
      s = await shown(page);
      assert(s.urdf.tip === robot.tip && (await page.$eval('#urdf-tip', (e) => e.value)) === robot.tip, `tip ${s.urdf.tip}`);
    }
    assert(before.urdf === null && s.urdf.fileName === robot.file, JSON.stringify(s.urdf));
    assert(JSON.stringify(s.labels) === JSON.stringify(robot.joints), `slider labels ${s.labels} (want ${robot.joints})`);
    assert(s.note.includes('Derived from URDF') && s.note.includes(robot.file) && s.note.includes('Meshes and visuals are not drawn') && s.derivedMark, `note "${s.note}", mark ${s.derivedMark}`);
    assert(/meshes are not drawn/.test(s.robotName), s.robotName);
    assert(s.convention === 'standard' && s.heads.some((h) => h.startsWith('θᵢ')) && s.heads.some((h) => h.startsWith('aᵢ (m)')), `${s.convention} ${s.heads}`);
    const errStandard = await poseError(page, robot);
    assert(errStandard < 1e-6, `standard: max |T - sample| ${errStandard}`);
    // the pose panel prints the same position (to its 4 decimals)
    await page.evaluate((q) => window.__armature.setQ(q), robot.samples[3].q);
    await settle(page);
    const printed = await posePanelPosition(page);
    const want = robot.samples[3].T.slice(0, 3).map((row) => row[3]);
    assert(printed.length >= 3 && want.every((x, i) => Math.abs(printed[i] - x) < 6e-5), `pose panel ${printed} vs ${want}`);
    await page.click('#view-reset'); // the camera fits the arm at this q
    await settle(page);
    // framed: the frame origins, projected by the page's camera, span a good part of the view (a
    // fit made mid-layout once left the arm a speck in the middle)
    const framed = await page.evaluate(async () => {
      const { projector } = await import('./js/camera.js');
      const a = window.__armature, c = document.getElementById('canvas').getBoundingClientRect();
      const P = projector(a.cam, c.width, c.height);
      const f = a.robot.state(a.q).frames, xs = [], ys = [];
      for (let k = 0; k < f.length / 16; k++) { const [x, y] = P.project(f.subarray(16 * k + 12, 16 * k + 15)); xs.push(x); ys.push(y); }
      return Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys)) / Math.min(c.width, c.height);
    });
    assert(framed > 0.25, `after Reset view the arm spans ${(100 * framed).toFixed(1)}% of the view`);
    await shot(page, `urdf-${robot.name.toLowerCase()}`, { clip: await clipOf(page, '#panel-view') });
    await shot(page, `urdf-${robot.name.toLowerCase()}-table`, { clip: await clipOf(page, '#panel-table') });
    await shot(page, `urdf-${robot.name.toLowerCase()}-joints`, { clip: await clipOf(page, '#panel-joints') });
    // modified: the table derived in the other convention; the same arm
    await page.click('input[name=convention][value=modified]');
    await settle(page);
    const m = await shown(page);
    assert(m.convention === 'modified' && m.urdf?.fileName === robot.file && m.heads.some((h) => h.startsWith('αᵢ₋₁')), `${m.convention} ${m.heads}`);
    assert(JSON.stringify(m.labels) === JSON.stringify(robot.joints) && m.note.includes('modified DH table') && m.derivedMark, m.note);
    const errModified = await poseError(page, robot);
    assert(errModified < 1e-6, `modified: max |T - sample| ${errModified}`);
    await page.evaluate((q) => window.__armature.setQ(q), robot.samples[5].q);
    await page.click('#view-reset');
    await settle(page);
    await shot(page, `urdf-${robot.name.toLowerCase()}-modified`, { clip: await clipOf(page, '#panel-view') });
    await page.close();
    return `${notes.join('; ')}${notes.length ? '; ' : ''}max |T - sample| ${errStandard.toExponential(1)} (standard), ${errModified.toExponential(1)} (modified) over ${robot.samples.length} samples`;
  });
}

await check('a cell edit makes the Panda an ordinary DH robot (one undo step); Undo brings the URDF robot back, redo the edit', async () => {
  const robot = byName('Panda');
  const page = await openPage();
  await dropFile(page, robot.urdf, robot.file);
  await urdfShown(page, robot.file);
  await page.selectOption('#urdf-tip', robot.tip);
  await settle(page);
  const derived = await shown(page);
  const cell = page.locator('#dh-body tr[data-row="2"] input[data-field="d"]');
  await cell.fill('0.4');
  await settle(page);
  const edited = await shown(page);
  assert(edited.urdf === null && edited.note === '' && !edited.derivedMark, `after the edit: ${JSON.stringify(edited.urdf)} "${edited.note}"`);
  assert(JSON.parse(edited.desc).links[2].d === 0.4 && edited.labels[0].startsWith('q₁'), `${edited.labels}`);
  const undoTitle = await page.$eval('#undo', (b) => b.title);
  await page.click('#undo');
  await settle(page);
  const back = await shown(page);
  assert(back.urdf?.fileName === robot.file && back.urdf.tip === robot.tip && back.desc === derived.desc, `after undo: ${JSON.stringify(back.urdf)}`);
  assert(JSON.stringify(back.labels) === JSON.stringify(robot.joints) && back.note.includes('Derived from URDF') && back.derivedMark, `${back.labels}`);
  await page.click('#redo');
  await settle(page);
  const again = await shown(page);
  assert(again.urdf === null && JSON.parse(again.desc).links[2].d === 0.4, 'redo');
  await page.keyboard.press('Control+z');
  await settle(page);
  // (the samples are set as q, which are edits of their own: checked last)
  const err = await poseError(page, robot);
  assert(err < 1e-6, `after undo: max |T - sample| ${err}`);
  await page.close();
  return `undo button said "${undoTitle}"`;
});

await check('#urdf= with a served file (and tip=, dh=): the Panda at q, joint names, Copy link keeps urdf= and the tip; the link reproduces the arm', async () => {
  const robot = byName('Panda');
  const q = robot.samples[4].q;
  const page = await openPage(`#urdf=robots/panda.urdf&tip=panda_link8&dh=modified&q=${q.join(',')}`);
  await urdfShown(page, 'panda.urdf');
  const s = await shown(page);
  assert(s.urdf.url === 'robots/panda.urdf' && s.urdf.tip === 'panda_link8' && s.convention === 'modified' && JSON.stringify(s.labels) === JSON.stringify(robot.joints), JSON.stringify(s));
  assert(s.note.includes('loaded from robots/panda.urdf') && !s.shareNote, s.note);
  const T = await page.evaluate(() => Array.from(window.__armature.lastT));
  const want = robot.samples[4].T;
  const err = Math.max(...[0, 1, 2, 3].flatMap((i) => [0, 1, 2, 3].map((j) => Math.abs(T[4 * j + i] - want[i][j]))));
  assert(err < 1e-6, `max |T - sample| ${err}`);
  await page.click('#share');
  await settle(page);
  const hash = await page.evaluate(() => location.hash);
  const p = new URLSearchParams(hash.slice(1));
  assert(p.get('urdf') === 'robots/panda.urdf' && p.get('tip') === 'panda_link8' && p.get('dh') === 'modified' && !p.has('desc'), hash);
  await page.close();
  const again = await openPage(hash);
  await urdfShown(again, 'panda.urdf');
  const T2 = await again.evaluate(() => Array.from(window.__armature.lastT));
  const s2 = await shown(again);
  await again.close();
  assert(T2.every((x, k) => Math.abs(x - T[k]) < 1e-12) && s2.desc === s.desc, 'the copied link shows another arm');
  return `copied: #${decodeURIComponent(hash.slice(1, 80))}…`;
});

await check('px150 by link: the tip chooser lists the leaves; the chosen tip goes into the link', async () => {
  const robot = byName('px150');
  const page = await openPage('#urdf=robots/px150.urdf');
  await urdfShown(page, 'px150.urdf');
  const first = await shown(page);
  const leaves = await page.$$eval('#urdf-tip optgroup[label=leaves] option', (os) => os.map((o) => o.value));
  await page.selectOption('#urdf-tip', robot.tip);
  await settle(page);
  await page.click('#share');
  await settle(page);
  const hash = await page.evaluate(() => decodeURIComponent(location.hash));
  const s = await shown(page);
  const err = await poseError(page, robot);
  await page.close();
  assert(leaves.length === 4 && leaves.includes('/ee_gripper_link'), `leaves ${leaves}`);
  assert(s.urdf.tip === robot.tip && hash.includes('tip=/ee_gripper_link') && hash.includes('urdf=robots/px150.urdf'), hash);
  assert(JSON.stringify(s.labels) === JSON.stringify(robot.joints) && err < 1e-6, `${s.labels}, err ${err}`);
  assert(first.urdf.tip === '/ee_arm_link' && first.dof === 5, `default tip ${first.urdf.tip} (${first.dof} joints)`);
  return `default tip ${first.urdf.tip} (${first.dof} joints, where the tree branches); leaves ${leaves.join(', ')}`;
});

await check('the file picker (setInputFiles) loads a URDF; the paste dialog loads another', async () => {
  const page = await openPage();
  const puma = byName('Puma560'), px = byName('px150');
  await page.setInputFiles('#urdf-file', { name: puma.file, mimeType: 'application/xml', buffer: Buffer.from(puma.urdf) });
  await urdfShown(page, puma.file);
  const a = await shown(page);
  await shot(page, 'urdf-header', { clip: await clipOf(page, '#bar') });
  await page.click('#urdf-paste');
  await page.locator('#urdf-text').fill(px.urdf);
  await shot(page, 'urdf-paste-dialog');
  await page.click('#urdf-load');
  await urdfShown(page, 'pasted text');
  const b = await shown(page);
  const open = await page.$eval('#urdf-dialog', (d) => d.open);
  await page.close();
  assert(JSON.stringify(a.labels) === JSON.stringify(puma.joints), `${a.labels}`);
  assert(b.urdf.fileName === 'pasted text' && b.labels.length >= 5 && !open, `${JSON.stringify(b.urdf)} dialog open ${open}`);
  return `picked: ${a.labels.join(', ')}; pasted: ${b.labels.length} joints ending at ${b.urdf.tip}`;
});

await check('bad URDFs are said inline beside their control and the arm stays: truncated (dropped, pasted in the dialog), 50 MB pasted onto the page, a missing and a broken #urdf= file', async () => {
  const robot = byName('Panda');
  const page = await openPage('', undefined, EXPECTED_404);
  await dropFile(page, robot.urdf, robot.file);
  await urdfShown(page, robot.file);
  const kept = await shown(page);
  const same = async (what) => { const s = await shown(page); assert(s.desc === kept.desc && s.urdf?.fileName === robot.file, `${what}: the arm changed`); };
  const out = [];
  // truncated, dropped onto the view: the message over the view
  await dropFile(page, robot.urdf.slice(0, 3000), 'cut.urdf');
  await page.waitForSelector('#drop-msg:not([hidden])');
  const dropMsg = await page.$eval('#drop-msg-text', (e) => e.textContent);
  assert(/cut\.urdf: urdf: line \d+/.test(dropMsg) && /unchanged/.test(dropMsg), dropMsg);
  await same('truncated drop');
  out.push(dropMsg.slice(0, 70));
  await shot(page, 'urdf-bad-drop', { clip: await clipOf(page, '#panel-view') });
  await page.click('#drop-msg-close');
  // truncated, in the paste dialog: the message in the dialog, which stays open
  await page.click('#urdf-paste');
  await page.locator('#urdf-text').fill(robot.urdf.slice(0, 5000));
  await page.click('#urdf-load');
  const dialogMsg = await page.$eval('#urdf-paste-msg', (e) => (e.hidden ? '' : e.textContent));
  assert(/pasted text: urdf: line \d+/.test(dialogMsg) && (await page.$eval('#urdf-dialog', (d) => d.open)), dialogMsg);
  await same('truncated paste');
  await page.click('#urdf-dialog-close');
  // 50 MB of URDF text pasted onto the page (not into a field): the message beside the URDF controls
  const t0 = Date.now();
  await page.evaluate((text) => {
    const big = text.repeat(Math.ceil(50e6 / text.length));
    const dt = new DataTransfer();
    dt.setData('text/plain', big);
    document.body.dispatchEvent(new ClipboardEvent('paste', { clipboardData: dt, bubbles: true, cancelable: true }));
  }, robot.urdf);
  const bigMsg = await page.$eval('#urdf-msg', (e) => (e.hidden ? '' : e.textContent));
  assert(/at most 8388608/.test(bigMsg) && /unchanged/.test(bigMsg), bigMsg);
  await same('50 MB paste');
  out.push(`50 MB in ${Date.now() - t0} ms: ${bigMsg.slice(0, 80)}`);
  // a missing file and a served broken one by link: the page's message bar, the arm kept
  for (const [url, want] of [['robots/missing.urdf', /HTTP 404/], ['robots/broken.urdf', /broken\.urdf: urdf: line \d+/]]) {
    await page.route(base + 'robots/broken.urdf', (r) => r.fulfill({ contentType: 'application/xml', body: robot.urdf.replace('<joint name="panda_joint2"', '<joint name="panda_joint2" type="bogus"') }));
    await page.evaluate((u) => { location.hash = `urdf=${u}`; }, url);
    await page.waitForSelector('#message:not([hidden])');
    const msg = await page.$eval('#message-text', (e) => e.textContent);
    assert(want.test(msg) && /unchanged/.test(msg), msg);
    await same(url);
    out.push(msg.slice(0, 90));
    await page.click('#message-close');
  }
  await page.close();
  return out.join(' | ');
});

await check('a tree whose longest chain runs through a mimic finger (as the PR2\'s does) loads along the longest chain the library can read', async () => {
  // base -> shoulder -> elbow -> palm; the palm carries a tool frame (fixed) and a finger whose
  // second joint mimics the first: 4 movable joints to the fingertip, 2 to the tool frame; and a
  // wheel at the base, so that the tree branches before any movable joint
  const rev = (name, parent, child, xyz = '0 0 0.3') => `<joint name="${name}" type="revolute"><parent link="${parent}"/><child link="${child}"/><origin xyz="${xyz}"/><axis xyz="0 1 0"/><limit lower="-2" upper="2"/></joint>`;
  const text = `<robot name="mimic_finger">${['base', 'wheel', 'upper', 'fore', 'tool', 'finger', 'tip'].map((l) => `<link name="${l}"/>`).join('')}
    <joint name="wheel_joint" type="continuous"><parent link="base"/><child link="wheel"/><axis xyz="0 1 0"/></joint>
    ${rev('shoulder', 'base', 'upper')}${rev('elbow', 'upper', 'fore')}
    <joint name="tool_joint" type="fixed"><parent link="fore"/><child link="tool"/><origin xyz="0 0 0.1"/></joint>
    ${rev('finger_joint', 'fore', 'finger', '0 0.02 0.1')}
    <joint name="tip_joint" type="revolute"><parent link="finger"/><child link="tip"/><origin xyz="0 0 0.05"/><axis xyz="0 1 0"/><limit lower="-2" upper="2"/><mimic joint="finger_joint"/></joint></robot>`;
  const page = await openPage();
  await dropFile(page, text, 'mimic_finger.urdf');
  await urdfShown(page, 'mimic_finger.urdf');
  const s = await shown(page);
  const msg = await page.evaluate(() => document.querySelector('.drop-msg, .urdf-msg')?.textContent ?? '');
  await page.close();
  assert(s.urdf.tip === 'tool' && s.dof === 2 && s.urdf.jointNames.join() === 'shoulder,elbow', `${JSON.stringify(s.urdf)}; ${msg}`);
  return `tip ${s.urdf.tip}, joints ${s.urdf.jointNames.join(', ')} (the fingertip's chain, 4 movable joints, goes through a mimic joint)`;
});

await check('a mobile manipulator whose arm ends in a hand (as the TIAGo\'s and Baxter\'s do) loads to the hand, not a fingertip; so does a palm whose fingers mimic (the PR2\'s), not its LED frame; a torso\'s arms keep their hands', async () => {
  // base -> wheel, and base -> lift -> shoulder -> elbow -> wrist -> hand; the elbow also carries
  // a fixed camera frame (a fixed branch is no hand); the hand carries two fingers, one of two
  // joints: the longest chain (7 movable joints) ends at that fingertip, the hand is 5 deep
  const joint = (name, type, parent, child, axis = '0 1 0') => `<joint name="${name}" type="${type}"><parent link="${parent}"/><child link="${child}"/><origin xyz="0 0 0.2"/><axis xyz="${axis}"/>${type === 'fixed' || type === 'continuous' ? '' : '<limit lower="-1" upper="1"/>'}</joint>`;
  const links = (names) => names.map((l) => `<link name="${l}"/>`).join('');
  const mobile = `<robot name="mobile_hand">${links(['base', 'wheel', 'lift', 'upper', 'fore', 'camera', 'wrist', 'hand', 'finger_a', 'tip_a', 'finger_b'])}
    ${joint('wheel_joint', 'continuous', 'base', 'wheel')}${joint('lift_joint', 'prismatic', 'base', 'lift', '0 0 1')}
    ${joint('shoulder', 'revolute', 'lift', 'upper')}${joint('elbow', 'revolute', 'upper', 'fore')}
    ${joint('camera_joint', 'fixed', 'fore', 'camera')}${joint('wrist_joint', 'revolute', 'fore', 'wrist', '1 0 0')}
    ${joint('hand_joint', 'revolute', 'wrist', 'hand', '0 0 1')}
    ${joint('finger_a_joint', 'revolute', 'hand', 'finger_a')}${joint('tip_a_joint', 'revolute', 'finger_a', 'tip_a')}
    ${joint('finger_b_joint', 'prismatic', 'hand', 'finger_b', '1 0 0')}</robot>`;
  // a torso that carries two arms of three joints, no fingers: the fork above either hand is the
  // chest, with more joints below it than above, so the longest chain is kept to its hand
  const arm = (side) => `${joint(`${side}_1`, 'revolute', 'chest', `${side}_upper`)}${joint(`${side}_2`, 'revolute', `${side}_upper`, `${side}_fore`)}${joint(`${side}_3`, 'revolute', `${side}_fore`, `${side}_hand`, '1 0 0')}`;
  const torso = `<robot name="two_arms">${links(['base', 'wheel', 'chest', 'left_upper', 'left_fore', 'left_hand', 'right_upper', 'right_fore', 'right_hand'])}
    ${joint('wheel_joint', 'continuous', 'base', 'wheel')}${joint('waist', 'revolute', 'base', 'chest', '0 0 1')}${arm('left')}${arm('right')}</robot>`;
  // a palm whose two fingers end in mimic joints (as the PR2's do: the library reads neither) and
  // that carries a fixed LED frame, the longest chain it can read: the chain ends at the palm
  const mimicTip = (name, parent, child) => `<joint name="${name}" type="revolute"><parent link="${parent}"/><child link="${child}"/><origin xyz="0 0 0.05"/><axis xyz="0 1 0"/><limit lower="-1" upper="1"/><mimic joint="finger_l_joint"/></joint>`;
  const pr2 = `<robot name="mimic_palm">${links(['base', 'wheel', 'upper', 'fore', 'palm', 'led', 'finger_l', 'tip_l', 'finger_r', 'tip_r'])}
    ${joint('wheel_joint', 'continuous', 'base', 'wheel')}${joint('shoulder', 'revolute', 'base', 'upper')}
    ${joint('elbow', 'revolute', 'upper', 'fore')}${joint('wrist_joint', 'revolute', 'fore', 'palm', '1 0 0')}
    ${joint('led_joint', 'fixed', 'palm', 'led')}
    ${joint('finger_l_joint', 'revolute', 'palm', 'finger_l')}${mimicTip('tip_l_joint', 'finger_l', 'tip_l')}
    ${mimicTip('finger_r_joint', 'palm', 'finger_r')}${mimicTip('tip_r_joint', 'finger_r', 'tip_r')}</robot>`;
  const out = [];
  for (const [text, file, tip, joints, why] of [
    [mobile, 'mobile_hand.urdf', 'hand', 'lift_joint,shoulder,elbow,wrist_joint,hand_joint', 'the chain ends at the hand'],
    [torso, 'two_arms.urdf', 'left_hand', 'waist,left_1,left_2,left_3', 'the longest chain'],
    [pr2, 'mimic_palm.urdf', 'palm', 'shoulder,elbow,wrist_joint', 'the chain ends at the hand'],
  ]) {
    const page = await openPage();
    await dropFile(page, text, file);
    await urdfShown(page, file);
    const s = await shown(page);
    await page.close();
    assert(s.urdf.tip === tip && s.urdf.jointNames.join() === joints, `${file}: ${JSON.stringify(s.urdf)}`);
    // the note says which rule chose the chain
    assert(s.note.includes(why), `${file}: note "${s.note}"`);
    out.push(`${file}: tip ${s.urdf.tip} (${s.dof} joints)`);
  }
  return out.join('; ');
});

await check('a URDF robot that is singular at q = 0 and at the middle of its ranges (the Puma: its wrist) starts off the middle by an eighth of each range (at most 30°, on the side that puts the tool higher) and says so, and a first 2 cm nudge of the IK target is reached; the PincherX starts at q = 0, the Panda too but for joint 4, whose range [-176°, -4°] does not hold 0: at its middle', async () => {
  const out = [];
  for (const robot of robots) {
    const page = await openPage();
    await dropFile(page, robot.urdf, robot.file);
    await urdfShown(page, robot.file);
    const s = await page.evaluate(() => {
      const app = window.__armature;
      const zero = app.desc.links.map((l) => (l.qlim && (l.qlim[0] > 0 || l.qlim[1] < 0) ? 0.5 * l.qlim[0] + 0.5 * l.qlim[1] : 0));
      const ranged = (f) => app.desc.links.map((l, i) => (l.qlim && l.qlim[0] < l.qlim[1] ? f(l.qlim[0], l.qlim[1], l.joint) : zero[i]));
      const off = (sign) => ranged((lo, hi, j) => (lo + hi) / 2 + sign * Math.min(0.125 * (hi - lo), j === 'R' ? (30 * Math.PI) / 180 : Infinity));
      const [plus, minus] = [off(1), off(-1)];
      // of the two offset poses, the one with the tool higher first
      const higher = app.robot.fkine(minus)[14] > app.robot.fkine(plus)[14];
      const poses = [zero, ranged((lo, hi) => (lo + hi) / 2), higher ? minus : plus, higher ? plus : minus];
      return { q: Array.from(app.q), poses, singular: poses.map((q) => app.robot.singularity(q).singular), singularHere: app.robot.singularity(app.q).singular, note: document.getElementById('urdf-note').textContent };
    });
    const which = Math.max(0, s.singular.indexOf(false));
    const rule = Math.min(which, 2);
    assert(s.q.every((v, i) => Math.abs(v - s.poses[which][i]) < 1e-12), `${robot.file}: starts at ${s.q} (want ${s.poses[which]}; singular at zero, middle, an eighth past: ${s.singular})`);
    const said = ['', 'at the middle of its range', 'off the middle of its range by an eighth of it (at most 30°)'][rule];
    assert(rule ? s.note.includes(said) : !/It starts with each joint/.test(s.note), `${robot.file}: note "${s.note}"`);
    assert(robot.name !== 'Puma560' || which >= 2, `the Puma starts at pose ${which}`);
    if (robot.name === 'Panda') {
      assert(Math.abs(s.q[3] - (-1.5708)) < 0.01 && s.q.every((v, i) => i === 3 || v === 0), `the Panda starts at ${s.q}`);
      assert(/Joint 4 \(panda_joint4\) starts at the middle of its range: 0 is outside it\./.test(s.note), s.note);
    }
    assert(!s.singularHere || which === 0, `${robot.file}: singular at its start`);
    // the student's first move: the IK target 2 cm along x from the tool, orientation kept
    await page.click('#ik-current');
    const x = Number(await page.inputValue('#ik-x'));
    await page.fill('#ik-x', String(x + 0.02));
    await page.click('#ik-solve');
    await settle(page);
    const status = await page.$eval('#ik-status', (e) => e.textContent);
    await page.close();
    if (!s.singularHere) assert(/^Reached/.test(status), `${robot.file}: a 2 cm nudge from the start: ${status}`);
    out.push(`${robot.name}: ${['zero', 'middle', 'off the middle', 'off the middle'][which]} (${status.slice(0, 40)}…)`);
  }
  return out.join('; ');
});

await check('a joint slider reaches its limits exactly with End and Home (the Puma URDF\'s +-1.570796325 rad, not a step short at 89.9°), in degrees and radians', async () => {
  const page = await openPage('#urdf=robots/puma560.urdf');
  await page.waitForFunction(() => window.__armature.urdf?.fileName === 'puma560.urdf', null, { timeout: 10000 });
  await settle(page);
  const out = [];
  for (const units of ['deg', 'rad']) {
    if (units === 'rad') { await page.click('input[name=units][value=rad]'); await settle(page); }
    for (const [key, end] of [['End', 1], ['Home', 0]]) {
      await page.focus('#q-range-1');
      await page.keyboard.press(key);
      await settle(page);
      const r = await page.evaluate((end) => ({ q: window.__armature.q[1], lim: window.__armature.desc.links[1].qlim[end], num: document.querySelector('#joints .joint:nth-child(2) input[type=text]')?.value }), end);
      assert(r.q === r.lim, `${units} ${key}: q2 = ${r.q}, limit ${r.lim}`);
      out.push(`${units} ${key}: ${r.num}`);
    }
  }
  await page.close();
  return out.join(', ');
});

await check('a pose a few microradians off what the arm can hold (a lift axis tilted 5e-6 rad, as the Stretch\'s) says how near the solver came, and the arm stays', async () => {
  const text = `<robot name="tilted_lift"><link name="base"/><link name="carriage"/><link name="tool"/>
    <joint name="lift" type="prismatic"><parent link="base"/><child link="carriage"/><origin xyz="0 0 0.2"/><axis xyz="0.000005 0 1"/><limit lower="0" upper="1"/></joint>
    <joint name="tool_joint" type="fixed"><parent link="carriage"/><child link="tool"/><origin xyz="0.3 0 0"/></joint></robot>`;
  const page = await openPage();
  await dropFile(page, text, 'tilted_lift.urdf');
  await urdfShown(page, 'tilted_lift.urdf');
  await page.click('#ik-current');
  const z = Number(await page.inputValue('#ik-z'));
  await page.fill('#ik-z', String(z + 0.02));
  await page.click('#ik-solve');
  await settle(page);
  const r = await page.evaluate(() => ({
    status: document.getElementById('ik-status').textContent,
    branches: document.getElementById('ik-branches').textContent,
    q: Array.from(window.__armature.q),
  }));
  await page.close();
  // 0.02 m along an axis 5e-6 rad off: 1e-7 m off the vertical target, 1e-4 mm
  assert(/^Not reached exactly: the closest pose the solver found is \d\.\de−\d mm and [\d.e−]+° away\./.test(r.status), r.status);
  assert(r.q[0] === 0, `the arm moved: ${r.q}`);
  // an arm with no closed form (five joints) solved to its own pose: the list below says so in
  // the page's words, without the library's argument name and its advice to callers
  const rev = (k, axis) => `<joint name="j${k}" type="revolute"><parent link="l${k - 1}"/><child link="l${k}"/><origin xyz="0.1 0 0.2"/><axis xyz="${axis}"/><limit lower="-2" upper="2"/></joint>`;
  const five = `<robot name="five"><link name="l0"/>${[1, 2, 3, 4, 5].map((k) => `<link name="l${k}"/>`).join('')}${rev(1, '0 0 1')}${rev(2, '0 1 0')}${rev(3, '1 0 0')}${rev(4, '0 1 0')}${rev(5, '0 0 1')}</robot>`;
  const second = await openPage();
  await dropFile(second, five, 'five.urdf');
  await urdfShown(second, 'five.urdf');
  await second.click('#ik-current');
  await second.click('#ik-solve');
  await settle(second);
  const list = await second.$eval('#ik-branches', (e) => e.textContent);
  await second.close();
  assert(/^No closed form for this 5-joint arm: .*\. The solve above is numerical\.$/.test(list) && !/robot: |use ikine/.test(list), list);
  return `${r.status} | ${list.slice(0, 60)}…`;
});

// a front leg of pybullet_data's quadruped/minitaur.urdf, its numbers as there (rpy 1.57075 for
// pi/2 leaves the knee's axis 4.6e-5 rad from antiparallel to the motor's), and its mirror
const quadrupedLeg = (side, y, yaw) => `<link name="chassis_${side}"/><link name="motor_${side}"/><link name="upper_${side}"/><link name="lower_${side}"/>
    <joint name="chassis_${side}_joint" type="fixed"><parent link="body"/><child link="chassis_${side}"/><origin rpy="0.0872665 0 0" xyz="0.0 ${y} 0.0"/></joint>
    <joint name="motor_${side}_joint" type="continuous"><axis xyz="0 0 1"/><parent link="chassis_${side}"/><child link="motor_${side}"/><origin rpy="1.57075 0 ${yaw}" xyz="0.21 0.025 0"/></joint>
    <joint name="upper_${side}_joint" type="fixed"><parent link="motor_${side}"/><child link="upper_${side}"/><origin rpy="-1.57075 0 0" xyz="0.0 0.06 -0.015"/></joint>
    <joint name="knee_${side}" type="revolute"><axis xyz="0 1 0"/><parent link="upper_${side}"/><child link="lower_${side}"/><origin rpy="0 0 0" xyz="0.0 0.01 .055"/><limit lower="-2" upper="2" effort="100" velocity="100"/></joint>`;
const quadruped = `<?xml version="0.0" ?>\n<robot name="quadruped"><link name="body"/>${quadrupedLeg('left', 0.1, 3.141592)}${quadrupedLeg('right', -0.1, 0)}</robot>`;

await check('a quadruped as pybullet ships it (<?xml version="0.0"?>, knee axes 4.6e-5 rad from antiparallel) loads with a leg as the chain and the others offered', async () => {
  // the browser's XML parser refuses version "0.0" (the page's outline of the tree came back
  // empty, so only the library's "options.tip: missing" was shown); the legs' derived DH tables
  // were refused until the common normal was taken from the cross product
  const text = quadruped;
  const page = await openPage();
  await dropFile(page, text, 'quadruped.urdf');
  await urdfShown(page, 'quadruped.urdf');
  const s = await shown(page);
  const pose = await page.evaluate(() => Array.from(window.__armature.robot.fkine([0.3, -0.4])));
  // the joint names (16 characters and more) are shown whole, each on a line above its slider
  const cut = await page.$$eval('#joints .joint label', (ls) => ls.filter((l) => l.scrollWidth > l.clientWidth + 1).map((l) => l.textContent));
  await shot(page, 'urdf-quadruped-joints', { clip: await clipOf(page, '#panel-joints') });
  await page.close();
  assert(cut.length === 0, `joint names cut: ${cut}`);
  assert(s.urdf.tip === 'lower_left' && s.dof === 2 && s.urdf.jointNames.join() === 'motor_left_joint,knee_left', JSON.stringify(s.urdf));
  assert(!/no range/.test(s.note), `a note of stuck joints where there is none: ${s.note}`);
  // the tip lies on the knee's axis: singular at every start, and the note says why
  assert(/The arm is singular where it starts, as at the middle of its joints' ranges and off it: joint 2 moves without moving the tool/.test(s.note), s.note);
  assert(pose.every(Number.isFinite), `pose ${pose}`);
  // as pybullet ships it, the knee's <limit> has only effort and velocity: URDF reads its range as
  // [0, 0], and the note says so beside the table
  const stuckText = text.replaceAll('<limit lower="-2" upper="2" effort="100" velocity="100"/>', '<limit effort="100" velocity="100"/>');
  const again = await openPage();
  await dropFile(again, stuckText, 'quadruped-stuck.urdf');
  await urdfShown(again, 'quadruped-stuck.urdf');
  const s2 = await shown(again);
  await again.close();
  assert(/Joint knee_left has no range: lower = upper in the file/.test(s2.note), s2.note);
  return `tip ${s.urdf.tip} of 2 leaves, joints ${s.urdf.jointNames.join(', ')}; without lower and upper: "${/Joint knee_left[^.]*\./.exec(s2.note)?.[0]}"`;
});

// --- a URDF robot drawn through its own joint origins ------------------------------------------
// The test's own URDF forward kinematics (4x4 row-major): origin = translation xyz, rotation
// Rz(yaw) Ry(pitch) Rx(roll); a joint's motion is Rodrigues' rotation about its axis, or a slide.
const matMul = (A, B) => A.map((row) => [0, 1, 2, 3].map((j) => row.reduce((sum, a, k) => sum + a * B[k][j], 0)));
function originMatrix(xyz, [r, p, y]) {
  const [cr, sr, cp, sp, cy, sy] = [Math.cos(r), Math.sin(r), Math.cos(p), Math.sin(p), Math.cos(y), Math.sin(y)];
  return [
    [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, xyz[0]],
    [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr, xyz[1]],
    [-sp, cp * sr, cp * cr, xyz[2]],
    [0, 0, 0, 1],
  ];
}
function motionMatrix([x, y, z], q, prismatic) {
  if (prismatic) return [[1, 0, 0, x * q], [0, 1, 0, y * q], [0, 0, 1, z * q], [0, 0, 0, 1]];
  const c = Math.cos(q), s = Math.sin(q), v = 1 - c;
  return [
    [c + x * x * v, x * y * v - z * s, x * z * v + y * s, 0],
    [y * x * v + z * s, c + y * y * v, y * z * v - x * s, 0],
    [z * x * v - y * s, z * y * v + x * s, c + z * z * v, 0],
    [0, 0, 0, 1],
  ];
}
/** Each movable joint's origin and axis in the world at q, for a chain given as [{ xyz, rpy, axis, prismatic }] (axis null: fixed). */
function jointOrigins(chain, q) {
  let T = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
  const out = [];
  let k = 0;
  for (const j of chain) {
    T = matMul(T, originMatrix(j.xyz, j.rpy));
    if (!j.axis) continue;
    out.push({ p: [T[0][3], T[1][3], T[2][3]], axis: [0, 1, 2].map((r) => T[r][0] * j.axis[0] + T[r][1] * j.axis[1] + T[r][2] * j.axis[2]) });
    T = matMul(T, motionMatrix(j.axis, q[k++], j.prismatic));
  }
  return { joints: out, tip: [T[0][3], T[1][3], T[2][3]] };
}

/** What the page draws at `q`: its arm size, where the joints' labels are and the links' end points. */
const drawnAt = (page, q) => page.evaluate((q) => {
  const app = window.__armature;
  app.setQ(q);
  app.renderNow();
  return {
    size: app.size,
    labels: app.lastScene.filter((it) => it.kind === 'label' && /^J\d$/.test(it.text)).map((it) => it.p),
    lines: app.lastScene.filter((it) => it.kind === 'line').flatMap((it) => [it.a, it.b]),
  };
}, q);

await check('URDF robots are drawn through their own joint origins, not along the DH path: the quadruped\'s leg (its derived DH frame 2.5 km off) and a lift with a sliding joint, in both conventions; the note says which frame lies far off and why', async () => {
  const lift = `<?xml version="1.0"?><robot name="lift"><link name="base"/><link name="mast"/><link name="carriage"/><link name="arm"/><link name="hand"/>
    <joint name="mast_fixed" type="fixed"><parent link="base"/><child link="mast"/><origin xyz="0.1 -0.05 0.2" rpy="0 0 0.3"/></joint>
    <joint name="lift" type="prismatic"><parent link="mast"/><child link="carriage"/><origin xyz="0 0.04 0.1"/><axis xyz="0 0 1"/><limit lower="0" upper="0.8" effort="1" velocity="1"/></joint>
    <joint name="shoulder" type="revolute"><parent link="carriage"/><child link="arm"/><origin xyz="0.15 0 0.05" rpy="0.2 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
    <joint name="hand_fixed" type="fixed"><parent link="arm"/><child link="hand"/><origin xyz="0.3 0 0"/></joint></robot>`;
  const robots = [
    {
      text: quadruped, file: 'quadruped.urdf', q: [0.3, -0.4],
      chain: [{ xyz: [0, 0.1, 0], rpy: [0.0872665, 0, 0] }, { xyz: [0.21, 0.025, 0], rpy: [1.57075, 0, 3.141592], axis: [0, 0, 1] },
        { xyz: [0, 0.06, -0.015], rpy: [-1.57075, 0, 0] }, { xyz: [0, 0.01, 0.055], rpy: [0, 0, 0], axis: [0, 1, 0] }],
    },
    {
      text: lift, file: 'lift.urdf', q: [0.45, 0.7],
      chain: [{ xyz: [0.1, -0.05, 0.2], rpy: [0, 0, 0.3] }, { xyz: [0, 0.04, 0.1], rpy: [0, 0, 0], axis: [0, 0, 1], prismatic: true },
        { xyz: [0.15, 0, 0.05], rpy: [0.2, 0, 0], axis: [0, 1, 0] }, { xyz: [0.3, 0, 0], rpy: [0, 0, 0] }],
    },
  ];
  const summary = [];
  for (const robot of robots) {
    const page = await openPage();
    await dropFile(page, robot.text, robot.file);
    await urdfShown(page, robot.file);
    const want = jointOrigins(robot.chain, robot.q);
    for (const convention of ['standard', 'modified']) {
      if (convention === 'modified') { await page.click('input[name=convention][value=modified]'); await settle(page); }
      const drawn = await drawnAt(page, robot.q);
      const more = await page.evaluate(() => {
        const app = window.__armature;
        const far = app.robot.state(app.q).frames;
        let farthest = 0;
        for (let k = 0; k < far.length / 16; k++) farthest = Math.max(farthest, Math.hypot(far[16 * k + 12], far[16 * k + 13], far[16 * k + 14]));
        // each row selected in turn: its DH path is drawn in amber where it lies near the links
        const rowLines = app.desc.links.map((_, row) => {
          app.selected = row;
          app.renderNow();
          return app.lastScene.filter((it) => it.kind === 'line').flatMap((it) => [it.a, it.b]);
        });
        app.selected = -1;
        app.renderNow();
        return { rowLines, dist: app.cam.dist, convention: app.desc.convention, farthest, note: document.getElementById('urdf-note').textContent };
      });
      const got = { ...drawn, ...more };
      assert(got.convention === convention, got.convention);
      // joint i's label sits 0.07 arm sizes along its axis from where the joint is drawn
      got.labels.forEach((p, i) => {
        const o = want.joints[i].p, a = want.joints[i].axis;
        const err = Math.max(...[0, 1, 2].map((r) => Math.abs(p[r] - 0.07 * got.size * a[r] - o[r])));
        assert(err < 1e-9, `${robot.file} ${convention}: joint ${i + 1} drawn ${err} m from its URDF origin`);
      });
      assert(got.labels.length === want.joints.length, `${got.labels.length} joint labels`);
      // the links run from the base through the joints (a slider's from its origin out by q) to the tool
      const ends = got.lines.map((p) => Math.hypot(...p));
      const reach = Math.hypot(...want.tip) + 0.5;
      assert(ends.every((r) => r < reach), `${robot.file} ${convention}: a link drawn ${Math.max(...ends)} m out`);
      got.rowLines.forEach((ls, row) => {
        const far = Math.max(...ls.map((p) => Math.hypot(...p)));
        assert(far < reach, `${robot.file} ${convention}: row ${row + 1} selected draws a line ${far} m out (its DH path)`);
      });
      if (robot.file === 'lift.urdf') assert(got.rowLines.every((ls) => ls.length > got.lines.length), `${robot.file} ${convention}: a selected row's DH path not drawn`);
      const close = (p, o) => Math.max(...[0, 1, 2].map((r) => Math.abs(p[r] - o[r]))) < 1e-9;
      assert(got.lines.some((p) => close(p, want.tip)), `${robot.file} ${convention}: no link ends at the tool ${want.tip}`);
      if (robot.chain[1].prismatic) {
        const slid = want.joints[0].p.map((v, r) => v + robot.q[0] * want.joints[0].axis[r]);
        assert(got.lines.some((p) => close(p, slid)), `${robot.file}: no link starts where the slider has moved its child to`);
      }
      assert(got.size < 2 && got.dist < 10, `${robot.file} ${convention}: arm size ${got.size} m, camera ${got.dist} m away`);
      if (robot.file === 'quadruped.urdf') {
        const said = /DH frames? ([\d, and]+) lie(?:s| up to) (\d+) m from the links: axes 1 and 2 are 0\.0027° from parallel/.exec(got.note);
        assert(got.farthest > 1000 && said && Number(said[2]) > 1000, `${convention}: farthest frame ${got.farthest} m; note: ${got.note}`);
        if (convention === 'standard') await shot(page, 'urdf-quadruped-leg', { clip: await clipOf(page, '#panel-view') });
        summary.push(`${convention}: ${said[0]}`);
      } else {
        assert(!/from the links/.test(got.note), `a far-frame note where there is none: ${got.note}`);
      }
    }
    await page.close();
  }
  return summary.join('; ');
});

/** The chain from the root to `tip` of a URDF text, as jointOrigins takes it (the test's own reading of <joint> elements with a type). */
function chainTo(text, tip) {
  const joints = new Map();
  for (const m of text.matchAll(/<joint\s+name="([^"]*)"\s+type="([^"]*)"\s*>([\s\S]*?)<\/joint>/g)) {
    const body = m[3];
    const attr = (tag, key, fallback) => {
      const t = new RegExp(`<${tag}\\b[^>]*\\b${key}="([^"]*)"`).exec(body);
      return t ? t[1] : fallback;
    };
    const nums = (v) => v.trim().split(/\s+/).map(Number);
    joints.set(attr('child', 'link'), {
      parent: attr('parent', 'link'), xyz: nums(attr('origin', 'xyz', '0 0 0')), rpy: nums(attr('origin', 'rpy', '0 0 0')),
      axis: m[2] === 'fixed' ? null : nums(attr('axis', 'xyz', '1 0 0')), prismatic: m[2] === 'prismatic',
    });
  }
  const chain = [];
  for (let link = tip; joints.has(link); link = joints.get(link).parent) chain.unshift(joints.get(link));
  return chain;
}

await check('the toolbox\'s Panda and PincherX 150 are drawn with each joint at its origin in the file (the test reads the <joint> elements and composes them itself), in standard and modified DH', async () => {
  const out = [];
  for (const robot of [byName('Panda'), byName('px150')]) {
    const page = await openPage();
    await dropFile(page, robot.urdf, robot.file);
    await urdfShown(page, robot.file);
    const tip = (await shown(page)).urdf.tip;
    const chain = chainTo(robot.urdf, tip);
    const q = robot.samples[3].q.slice(0, chain.filter((j) => j.axis).length);
    const want = jointOrigins(chain, q);
    let worst = 0;
    for (const convention of ['standard', 'modified']) {
      if (convention === 'modified') { await page.click('input[name=convention][value=modified]'); await settle(page); }
      const got = await drawnAt(page, q);
      assert(got.labels.length === want.joints.length, `${robot.file}: ${got.labels.length} joints drawn, the file's chain to ${tip} has ${want.joints.length}`);
      got.labels.forEach((p, i) => {
        const o = want.joints[i].p, a = want.joints[i].axis;
        worst = Math.max(worst, ...[0, 1, 2].map((r) => Math.abs(p[r] - 0.07 * got.size * a[r] - o[r])));
      });
    }
    await page.close();
    assert(worst < 1e-9, `${robot.file}: a joint drawn ${worst} m from its origin in the file`);
    out.push(`${robot.name} (tip ${tip}, ${want.joints.length} joints): within ${worst.toExponential(1)} m`);
  }
  return out.join('; ');
});

await check('a URDF with Drake\'s undeclared prefixes (drake:acceleration, <drake:member>), as airo-models\' UR3e has, loads with a default tip', async () => {
  // the browser's parser refuses an undeclared prefix; the library reads it as a plain name
  const text = `<?xml version="1.0" ?><robot name="drake_arm"><link name="base_link"/><link name="base"/><link name="upper"/><link name="tool0"/>
    <joint name="base_fixed" type="fixed"><parent link="base_link"/><child link="base"/></joint>
    <joint name="shoulder" type="revolute"><parent link="base_link"/><child link="upper"/><origin xyz="0 0 0.15"/><axis xyz="0 0 1"/><limit drake:acceleration="2.5" lower="-3" upper="3" effort="1" velocity="1"/></joint>
    <joint name="elbow" type="revolute"><parent link="upper"/><child link="tool0"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/><limit drake:acceleration="2.5" lower="-3" upper="3" effort="1" velocity="1"/></joint>
    <drake:collision_filter_group name="g"><drake:member link="upper"/><drake:member link="tool0"/></drake:collision_filter_group></robot>`;
  const page = await openPage();
  await dropFile(page, text, 'drake_arm.urdf');
  await urdfShown(page, 'drake_arm.urdf');
  const s = await shown(page);
  await page.close();
  assert(s.urdf.tip === 'tool0' && s.dof === 2 && s.urdf.jointNames.join() === 'shoulder,elbow', JSON.stringify(s.urdf));
  return `tip ${s.urdf.tip}, joints ${s.urdf.jointNames.join(', ')}`;
});

/** The <joint> elements of a URDF text, as the test reads them (name, type and its parts' attributes, in order). */
const jointsOf = (text) => [...text.matchAll(/<joint\b[^>]*>[\s\S]*?<\/joint>/g)].map((m) => {
  const body = m[0];
  const attrs = (tag) => { const t = new RegExp(`<${tag}\\b([^>]*?)/?>`).exec(body); return t ? [...t[1].matchAll(/([\w-]+)="([^"]*)"/g)].map((a) => `${a[1]}=${a[2]}`).sort().join(' ') : ''; };
  return ['joint', 'parent', 'child', 'origin', 'axis', 'limit', 'mimic'].map(attrs).join(' | ');
});

await check('a dropped file travels in Copy link as #urdf=data:... (its links and joints only: no meshes or inertia), and the link, the embed and an <armature-arm> with that address show the URDF robot: its joint names, drawn through the file\'s joint origins, at the same pose', async () => {
  const robot = byName('Panda');
  const page = await openPage();
  await dropFile(page, robot.urdf, robot.file);
  await urdfShown(page, robot.file);
  const s = await shown(page);
  await page.click('#embed-code');
  const embedNoteShown = await page.$eval('#embed-urdf-note', (e) => !e.hidden);
  const embedSrc = await page.$eval('#embed-snippet', (e) => /src="([^"]*)"/.exec(e.value)[1].replace(/&amp;/g, '&'));
  await page.keyboard.press('Escape');
  const q = robot.samples[2].q.slice(0, s.dof);
  await page.evaluate((q) => window.__armature.setQ(q), q);
  await page.click('#share');
  await settle(page);
  const hash = await page.evaluate(() => location.hash);
  const T = await page.evaluate(() => Array.from(window.__armature.lastT));
  await page.close();
  assert(!s.shareNote && !embedNoteShown, `a note still says the link holds the derived table (beside Copy link ${s.shareNote}, in the Embed dialog ${embedNoteShown})`);
  const p = new URLSearchParams(hash.slice(1));
  const address = p.get('urdf') ?? '';
  const head = 'data:application/xml;name=panda.urdf;base64,';
  assert(address.startsWith(head) && !p.has('desc') && new URLSearchParams(embedSrc.split('#')[1]).get('urdf') === address, `link ${hash.slice(0, 160)}`);
  // what the link carries, read here: every <joint> of the file with the same attributes, and no visuals
  const carried = Buffer.from(address.slice(head.length), 'base64').toString('utf8');
  const fileJoints = jointsOf(robot.urdf), carriedJoints = jointsOf(carried);
  assert(JSON.stringify(carriedJoints) === JSON.stringify(fileJoints), `joints differ:\n${fileJoints.join('\n')}\n--\n${carriedJoints.join('\n')}`);
  assert(!/<(visual|collision|inertial|mesh)\b/.test(carried) && /<robot name="panda"/.test(carried), carried.slice(0, 300));
  // the reopened link: the URDF robot, named joints, the same pose, joints drawn at the file's origins
  const chain = chainTo(robot.urdf, s.urdf.tip);
  const want = jointOrigins(chain, q);
  const reopen = async (url, viewport) => {
    const again = await openPage(url, viewport);
    await urdfShown(again, robot.file);
    const r = { s: await shown(again), T: await again.evaluate(() => Array.from(window.__armature.lastT)), drawn: await drawnAt(again, q) };
    // every name shows whole (a 720 px embed's label column had cut all seven to "panda_…")
    const cut = await again.$$eval('#joints .joint label', (ls) => ls.filter((l) => l.scrollWidth > l.clientWidth + 1 || l.getBoundingClientRect().width < 8).map((l) => l.textContent));
    await shot(again, `urdf-data-link-${viewport ? 'embed' : 'page'}`);
    await again.close();
    const worst = Math.max(...r.drawn.labels.map((pt, i) => Math.max(...[0, 1, 2].map((k) => Math.abs(pt[k] - 0.07 * r.drawn.size * want.joints[i].axis[k] - want.joints[i].p[k])))));
    assert(JSON.stringify(r.s.labels) === JSON.stringify(robot.joints.slice(0, s.dof)) && !cut.length, `${url.slice(0, 30)}: labels ${r.s.labels}, cut short: ${cut}`);
    assert(r.T.every((x, k) => Math.abs(x - T[k]) < 1e-12), `${url.slice(0, 30)}: another pose`);
    assert(r.drawn.labels.length === want.joints.length && worst < 1e-9, `${url.slice(0, 30)}: ${r.drawn.labels.length} joints drawn, worst ${worst} m from the file's origins`);
    return r;
  };
  const link = await reopen(hash);
  // the same link after a mail program turned its %2B into '+' (which reads back as a space)
  await reopen(hash.replace(/%2B/g, '+'));
  assert(link.s.note.includes('panda.urdf, carried in the link') && !link.s.shareNote, link.s.note.slice(0, 200));
  await reopen(`?embed&panels=view,joints${hash}`, { width: 720, height: 620 });
  // the element, given the same address
  const host = await openHost(`<script type="module" src="armature-arm.js"></script><armature-arm id="a" urdf="${address}" urdf-tip="${s.urdf.tip}" q="${q.join(',')}" panels="view,joints,pose"></armature-arm>`, { width: 800, height: 700 });
  await host.waitForFunction(() => document.getElementById('a').shadowRoot?.querySelectorAll('.joint label').length > 0, null, { timeout: 10000 });
  const labels = await host.evaluate(() => [...document.getElementById('a').shadowRoot.querySelectorAll('.joint label')].map((l) => l.textContent));
  const elementCut = await host.evaluate(() => [...document.getElementById('a').shadowRoot.querySelectorAll('.joint label')].filter((l) => l.scrollWidth > l.clientWidth + 1).map((l) => l.textContent));
  assert(!elementCut.length, `element: names cut short: ${elementCut}`);
  await host.close();
  assert(JSON.stringify(labels) === JSON.stringify(robot.joints.slice(0, s.dof)), `element labels ${labels}`);
  return `the link's URDF ${carried.length} characters (the file ${robot.urdf.length}), the whole hash ${hash.length}; link, embed and element show ${labels.length} named joints`;
});

await check('a dropped URDF whose links and joints would need over 64 KB in the link travels as its derived DH table (#desc=), and the page says so beside Copy link and in the Embed dialog', async () => {
  const robot = byName('Puma560');
  // the Puma with 600 fixed sensor frames on its base link, each with a long name
  const sensors = Array.from({ length: 600 }, (_, k) => `<link name="skin_sensor_frame_number_${k}"/><joint name="skin_sensor_mount_joint_number_${k}" type="fixed"><parent link="${robot.urdf.match(/<parent link="([^"]*)"/)[1]}"/><child link="skin_sensor_frame_number_${k}"/><origin xyz="0.0${k % 10} 0.1 0.2" rpy="0 0 0"/></joint>`).join('');
  const big = robot.urdf.replace(/<\/robot>\s*$/, `${sensors}</robot>`);
  const page = await openPage();
  await dropFile(page, big, 'puma-skin.urdf');
  await urdfShown(page, 'puma-skin.urdf');
  const s = await shown(page);
  const noteText = await page.$eval('#share-note', (e) => e.textContent);
  await page.click('#embed-code');
  const embedNote = await page.$eval('#embed-urdf-note', (e) => (e.hidden ? '' : e.textContent));
  await page.keyboard.press('Escape');
  assert(/over 64 KB/.test(embedNote) && /derived DH table/.test(embedNote) && /#urdf=/.test(embedNote), `embed dialog: "${embedNote}"`);
  await page.evaluate((q) => window.__armature.setQ(q), robot.samples[2].q);
  await page.click('#share');
  await settle(page);
  const hash = await page.evaluate(() => location.hash);
  const T = await page.evaluate(() => Array.from(window.__armature.lastT));
  await page.close();
  const p = new URLSearchParams(hash.slice(1));
  assert(s.shareNote && /the link holds the derived DH table/.test(noteText), noteText);
  assert(p.has('desc') && !p.has('urdf') && JSON.parse(p.get('desc')).links.length === 6, hash.slice(0, 120));
  const again = await openPage(hash);
  const T2 = await again.evaluate(() => Array.from(window.__armature.lastT));
  const s2 = await shown(again);
  await again.close();
  assert(T2.every((x, k) => Math.abs(x - T[k]) < 1e-9) && s2.urdf === null, 'the #desc= link shows another arm');
  return `"${noteText}"; the link (${hash.length} characters) reopens the same pose`;
});

await check('a sensor\'s fixed frame on a link mid-arm (a wrist camera on the Panda\'s link 6, an IMU on link 3) is no branch: the chain still ends at the hand, 7 joints; a fixed frame with another name still is one (the PincherX\'s chain ends before its gripper)', async () => {
  const robot = byName('Panda');
  const out = [];
  for (const [link, frame] of [['panda_link6', 'wrist_camera_optical_frame'], ['panda_link3', 'elbow_imu_link']]) {
    const camera = `<link name="${frame}"/><joint name="${frame}_joint" type="fixed"><parent link="${link}"/><child link="${frame}"/><origin xyz="0.05 0 0.02" rpy="0 0 0"/></joint>`;
    const text = robot.urdf.replace(/<\/robot>\s*$/, `${camera}</robot>`);
    const page = await openPage();
    await dropFile(page, text, `panda-${frame}.urdf`);
    await urdfShown(page, `panda-${frame}.urdf`);
    const s = await shown(page);
    await page.close();
    assert(s.urdf.tip === 'panda_hand' && s.dof === 7, `${frame} on ${link}: tip ${s.urdf.tip}, ${s.dof} joints`);
    out.push(`${frame} on ${link}: tip ${s.urdf.tip}, ${s.dof} joints`);
  }
  return out.join('; ');
});

await check('<armature-arm urdf=...> without urdf-tip, on trees with several leaves (the Panda, the PincherX 150), ends where the page ends them: at the hand, at the link before the gripper', async () => {
  const robot = byName('Panda');
  // <armature-arm urdf=...> with no urdf-tip on trees with several leaves: the page's tip
  const host = await openHost(`<script type="module" src="armature-arm.js"></script><armature-arm id="a" urdf="robots/panda.urdf"></armature-arm><armature-arm id="b" urdf="robots/px150.urdf" q="0,3,3,3,0"></armature-arm>`, { width: 900, height: 1400 });
  await host.waitForFunction(() => ['a', 'b'].every((id) => document.getElementById(id).shadowRoot?.querySelectorAll('.joint label').length > 0), null, { timeout: 10000 });
  const labels = await host.evaluate(() => ['a', 'b'].map((id) => [...document.getElementById(id).shadowRoot.querySelectorAll('.joint label')].map((l) => l.textContent)));
  // beyond its limits the element names the joints as the page does ("shoulder (q₂)"), not q₂ alone
  const limits = await host.evaluate(() => document.getElementById('b').shadowRoot.querySelector('.limits').textContent);
  await host.close();
  assert(JSON.stringify(labels[0]) === JSON.stringify(robot.joints) && labels[1].length === 5, `element labels ${JSON.stringify(labels)}`);
  assert(new RegExp(`${labels[1][1]} \\(q₂\\) = `).test(limits), `limits note: "${limits}"`);
  return `element without urdf-tip: Panda ${labels[0].length} joints, PincherX ${labels[1].length}; "${limits.slice(0, 90)}…"`;
});

await check('a #urdf= link that cannot be fetched at start shows the default arm and says why', async () => {
  const page = await openPage('#urdf=robots/nothing-here.urdf', undefined, EXPECTED_404);
  const msg = await page.$eval('#message-text', (e) => e.textContent);
  const s = await shown(page);
  await page.close();
  assert(/HTTP 404/.test(msg) && /default/.test(msg) && s.urdf === null && s.dof === 6, msg);
  // a link whose carried URDF was damaged in transit (not base64), and one that is not a URDF
  const damaged = await openPage('#urdf=data%3Aapplication%2Fxml%3Bname%3Dpanda.urdf%3Bbase64%2C%40%40%40not-base64', undefined, { allowConsole: [/Failed to load resource|net::ERR_INVALID_URL/] });
  const msg2 = await damaged.$eval('#message-text', (e) => e.textContent);
  const s2 = await shown(damaged);
  await damaged.close();
  assert(/URDF text is damaged/.test(msg2) && s2.urdf === null && s2.dof === 6, msg2);
  const notUrdf = await openPage(`#urdf=${encodeURIComponent(`data:application/xml;name=x.urdf;base64,${Buffer.from('<html></html>').toString('base64')}`)}`);
  const msg3 = await notUrdf.$eval('#message-text', (e) => e.textContent);
  await notUrdf.close();
  assert(/x\.urdf/.test(msg3) && /default/.test(msg3), msg3);
  return `${msg.slice(0, 100)} | ${msg2.slice(0, 100)} | ${msg3.slice(0, 100)}`;
});

await finish();
