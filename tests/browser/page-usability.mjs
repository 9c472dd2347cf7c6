// The page as people use it (issue 10): an embed that fits the iframe a course page gives it, the
// Embed dialog, a wheel that never takes over a course page's scrolling, IK angles within the
// sliders' range, messages beside the control that caused them, the keyboard (panel links, the IK
// target by keys, Enter solves), contrast, spoken table headers, matrices that fit, undo / redo,
// and two tasks done as a student and an instructor would, with screenshots.
//
// usage: node tests/browser/page-usability.mjs   (after scripts/build.sh web)

import path from 'node:path';
import { startHarness, assert, settle, shot, clipOf, contrast, shots, targetOnScreen } from './lib/harness.mjs';

const { base, check, openPage, openHost, finish } = await startHarness();
console.log('browser tests (page usability): Chromium at /usr/bin/chromium');

const README_EMBED = '?embed&panels=view,joints#robot=planar2&q=0.5236,1.0472&view=xy';
const DEG = Math.PI / 180;

/** The app's frame inside iframe `#embed` of a host page, ready and drawn. */
async function embedFrame(host) {
  const frame = await (await host.$('#embed')).contentFrame();
  await frame.waitForSelector('body[data-ready=true]', { timeout: 10000 });
  await settle(frame);
  return frame;
}

/** Layout facts of an embed from inside its frame. */
const embedLayout = (frame) => frame.evaluate(() => {
  const d = document.documentElement;
  const box = (el) => { const r = el.getBoundingClientRect(); return { top: r.top, bottom: r.bottom, left: r.left, right: r.right, height: r.height }; };
  return {
    scrollHeight: d.scrollHeight, clientHeight: d.clientHeight, scrollWidth: d.scrollWidth, clientWidth: d.clientWidth,
    innerScroll: [...document.querySelectorAll('main, .embed-side')].map((el) => el.scrollHeight - el.clientHeight),
    sliders: [...document.querySelectorAll('#joints input[type=range]')].map(box),
    canvas: box(document.getElementById('canvas')),
    width: innerWidth, height: innerHeight,
  };
});

// --- 1. the embed fits its iframe ------------------------------------------------------------------
for (const [w, h] of [[720, 620], [360, 620]]) {
  for (const [arm, url] of [['planar 2R (the README\'s embed)', README_EMBED], ['Puma 560, six sliders', '?embed&panels=view,joints#robot=puma560']]) {
    await check(`embed ${w} x ${h}, ${arm}: no scrolling, every slider inside the iframe`, async () => {
      const host = await openHost(`<iframe id="embed" src="${base}${url}" width="${w}" height="${h}" style="border:0; display:block" title="Armature"></iframe>`, { width: w + 40, height: h + 40 });
      const frame = await embedFrame(host);
      const L = await embedLayout(frame);
      await shot(host, `20-embed-${w}x${h}-${arm.startsWith('planar') ? 'planar2' : 'puma560'}`, { clip: { x: 0, y: 0, width: w, height: h } });
      await host.close();
      assert(L.width === w && L.height === h, `frame is ${L.width} x ${L.height}`);
      assert(L.scrollHeight <= L.clientHeight && L.scrollWidth <= L.clientWidth, `content ${L.scrollWidth} x ${L.scrollHeight} in ${L.clientWidth} x ${L.clientHeight}`);
      assert(L.innerScroll.every((x) => x <= 0), `a panel column scrolls inside: ${L.innerScroll}`);
      assert(L.sliders.length >= 2 && L.sliders.every((s) => s.top >= 0 && s.bottom <= h && s.left >= 0 && s.right <= w), `sliders at ${JSON.stringify(L.sliders.map((s) => [Math.round(s.top), Math.round(s.bottom)]))}`);
      assert(L.canvas.height >= 150, `canvas only ${L.canvas.height} px tall`);
      return `content ${L.scrollWidth} x ${L.scrollHeight}; last slider ends at ${Math.round(L.sliders.at(-1).bottom)} px; canvas ${Math.round(L.canvas.height)} px tall`;
    });
  }
}

await check('the wheel over an unfocused embed scrolls the course page; once the canvas has focus it zooms', async () => {
  const host = await openHost(`<p style="height:120px">Course text before the embed.</p><iframe id="embed" src="${base}${README_EMBED}" width="720" height="620" style="border:0; display:block" title="Armature"></iframe><p style="height:1600px">Course text after.</p>`, { width: 1000, height: 900 });
  const frame = await embedFrame(host);
  const canvasCentre = async () => {
    const f = await (await host.$('#embed')).boundingBox();
    const c = await frame.$eval('#canvas', (el) => { const r = el.getBoundingClientRect(); return { x: r.x, y: r.y, w: r.width, h: r.height }; });
    return { x: f.x + c.x + c.w * 0.25, y: f.y + c.y + c.h * 0.75 }; // off the arm and its target
  };
  const dist = () => frame.evaluate(() => window.__armature.cam.dist);
  const d0 = await dist();
  let at = await canvasCentre();
  await host.mouse.move(at.x, at.y);
  await host.mouse.wheel(0, 240);
  await host.waitForTimeout(300);
  const scrolled = await host.evaluate(() => scrollY);
  const d1 = await dist();
  const hint = await frame.$eval('#view-hint', (e) => !e.hidden);
  assert(scrolled > 100 && d1 === d0, `unfocused: page scrolled ${scrolled} px, camera distance ${d0} -> ${d1}`);
  assert(hint, 'no hint that a click gives the view the wheel');
  at = await canvasCentre();
  await host.mouse.click(at.x, at.y);
  assert(await frame.evaluate(() => document.activeElement === document.getElementById('canvas')), 'a click did not focus the canvas');
  const before = await host.evaluate(() => scrollY);
  await host.mouse.wheel(0, 240);
  await host.waitForTimeout(300);
  const d2 = await dist();
  const after = await host.evaluate(() => scrollY);
  await host.close();
  assert(d2 > d0 * 1.2 && after === before, `focused: camera distance ${d0} -> ${d2}, page scroll ${before} -> ${after}`);
  return `unfocused: page scrolled ${scrolled} px, zoom unchanged; focused: zoom ×${(d2 / d0).toFixed(2)}, page still`;
});

await check('on the full page too the wheel scrolls the page until the canvas has focus (Tab), then zooms', async () => {
  const page = await openPage('#robot=planar3&view=xy');
  const c = await page.$eval('#canvas', (el) => { const r = el.getBoundingClientRect(); return { x: r.x + 30, y: r.y + r.height - 30 }; });
  const d0 = await page.evaluate(() => window.__armature.cam.dist);
  await page.mouse.move(c.x, c.y);
  await page.mouse.wheel(0, 300);
  await page.waitForTimeout(300);
  const s1 = await page.evaluate(() => ({ y: scrollY, d: window.__armature.cam.dist }));
  assert(s1.y > 100 && s1.d === d0, `page scroll ${s1.y}, distance ${d0} -> ${s1.d}`);
  // keyboard: the View panel link, then Tab through the view's controls to the canvas
  await page.evaluate(() => { scrollTo(0, 0); document.activeElement?.blur(); });
  await page.keyboard.press('Tab');
  await page.keyboard.press('Enter');
  let tabs = 0;
  while (tabs < 10 && !(await page.evaluate(() => document.activeElement?.id === 'canvas'))) { await page.keyboard.press('Tab'); tabs++; }
  assert(await page.evaluate(() => document.activeElement?.id === 'canvas'), 'Tab did not reach the canvas');
  const c2 = await page.$eval('#canvas', (el) => { const r = el.getBoundingClientRect(); return { x: r.x + 30, y: r.y + r.height - 30 }; });
  await page.mouse.move(c2.x, c2.y);
  const y0 = await page.evaluate(() => scrollY);
  await page.mouse.wheel(0, 300);
  await page.waitForTimeout(300);
  const s2 = await page.evaluate(() => ({ y: scrollY, d: window.__armature.cam.dist }));
  await page.close();
  assert(s2.d > d0 * 1.2 && s2.y === y0, `focused: distance ${d0} -> ${s2.d}, scroll ${y0} -> ${s2.y}`);
  return `the canvas is ${tabs} Tabs after the View link; zoom ×${(s2.d / d0).toFixed(2)}`;
});

await check('Embed dialog: panels, size presets, custom size (bad size flagged beside it), lock, live preview, snippet', async () => {
  const page = await openPage('#robot=planar2&q=0.5236,1.0472&view=xy');
  await page.click('#embed-code');
  await page.waitForFunction(() => document.getElementById('embed-dialog').open);
  const snippet = () => page.$eval('#embed-snippet', (e) => e.value);
  const parse = (s) => { const m = /<iframe src="([^"]+)" width="(\d+)" height="(\d+)"/.exec(s); return m && { src: m[1].replace(/&amp;/g, '&'), w: +m[2], h: +m[3] }; };
  const first = parse(await snippet());
  assert(first && first.w === 720 && first.h === 620 && first.src.includes('?embed&panels=view,joints#robot=planar2'), `default snippet ${JSON.stringify(first)}`);
  await page.check('input[name=embed-panel][value=ik]');
  await page.check('input[name=embed-size][value=phone]');
  await page.check('#embed-lock');
  const second = parse(await snippet());
  assert(second.w === 360 && second.h === 620 && second.src.includes('panels=view,joints,ik&lock#'), `after choosing: ${JSON.stringify(second)}`);
  // the preview is the snippet's address at the snippet's size
  await page.waitForFunction((src) => document.getElementById('embed-preview').src === src, second.src);
  const preview = await page.$eval('#embed-preview', (f) => ({ w: f.offsetWidth, h: f.offsetHeight }));
  assert(preview.w === 360 && preview.h === 620, `preview ${preview.w} x ${preview.h}`);
  const pf = await (await page.$('#embed-preview')).contentFrame();
  await pf.waitForSelector('body[data-ready=true]');
  const inPreview = await pf.evaluate(() => ({ chooser: getComputedStyle(document.getElementById('preset-field')).display, name: document.getElementById('bar-robot-name').textContent, ik: !document.getElementById('panel-ik').hidden }));
  assert(inPreview.chooser === 'none' && inPreview.name === 'Planar 2R' && inPreview.ik, `locked preview: ${JSON.stringify(inPreview)}`);
  await settle(page);
  await page.waitForTimeout(300);
  await shot(page, '21-embed-dialog');
  // a custom size out of range: flagged beside the fields, the last good snippet stays
  await page.check('input[name=embed-size][value=custom]');
  await page.fill('#embed-width', '50');
  const bad = await page.$eval('#embed-width', (e) => ({ invalid: e.getAttribute('aria-invalid'), msg: document.getElementById('embed-size-msg').textContent, visible: !document.getElementById('embed-size-msg').hidden }));
  assert(bad.invalid === 'true' && bad.visible && /200 to 2000/.test(bad.msg), JSON.stringify(bad));
  assert(parse(await snippet()).w === 360, 'a bad size changed the snippet');
  // the alert is written once: ticking a panel meanwhile does not announce it again
  await page.evaluate(() => {
    window.sizeMsgWrites = 0;
    new MutationObserver((m) => { window.sizeMsgWrites += m.length; }).observe(document.getElementById('embed-size-msg'), { childList: true, characterData: true, subtree: true });
  });
  await page.uncheck('input[name=embed-panel][value=ik]');
  await page.check('input[name=embed-panel][value=ik]');
  const rewrites = await page.evaluate(() => window.sizeMsgWrites);
  assert(rewrites === 0, `the size alert was rewritten ${rewrites} times by two checkbox changes`);
  await page.fill('#embed-width', '500');
  await page.fill('#embed-height', '400');
  const custom = parse(await snippet());
  assert(custom.w === 500 && custom.h === 400, JSON.stringify(custom));
  await page.keyboard.press('Escape');
  assert(!(await page.$eval('#embed-dialog', (d) => d.open)), 'Escape did not close the dialog');
  await page.close();
  return `${second.src.slice(second.src.indexOf('?'), second.src.indexOf('#'))} at ${second.w} x ${second.h}; bad width: "${bad.msg}"`;
});

// --- 2. IK angles within the sliders' range ----------------------------------------------------------
await check('IK angles within slider range: planar 2R to (0.5, 1.2), "elbow up": every angle in (−180°, 180°], slider = shown value', async () => {
  const page = await openPage('#robot=planar2&q=0.3,0.5&view=xy');
  await page.fill('#ik-x', '0.5');
  await page.fill('#ik-y', '1.2');
  await page.press('#ik-y', 'Enter'); // Enter in an IK field solves
  await settle(page);
  const status = await page.$eval('#ik-status', (e) => e.textContent);
  assert(/^Reached/.test(status), `Enter did not solve: ${status}`);
  // the count in words a student reads: "1 iteration", "4 iterations"
  const count = /: (\d+) (iterations?),/.exec(status);
  assert(count && (count[1] === '1') === (count[2] === 'iteration'), `iteration count in words: ${status}`);
  const raw = await page.evaluate(() => {
    const app = window.__armature;
    return app.robot.ikineAll(app.lastT, app.q).map((s) => ({ branch: s.branch, q: Array.from(s.q) }));
  });
  const up = (await page.$$('#ik-branches button')).length;
  assert(up === 2, `${up} branches listed`);
  await page.click('#ik-branches button:text("elbow up")');
  await settle(page);
  const s = await page.evaluate(() => {
    const app = window.__armature;
    return {
      q: Array.from(app.q), p: Array.from(app.state.position),
      fields: [...document.querySelectorAll('#joints .num input')].map((e) => Number(e.value)),
      sliders: [...document.querySelectorAll('#joints input[type=range]')].map((e) => ({ v: Number(e.value), min: Number(e.min), max: Number(e.max) })),
      branchText: [...document.querySelectorAll('#ik-branches .branch-q')].map((e) => e.textContent),
    };
  });
  await shot(page, '22-ik-elbow-up-in-range', { clip: await clipOf(page, '#panel-joints') });
  await page.close();
  assert(Math.hypot(s.p[0] - 0.5, s.p[1] - 1.2) < 1e-9, `tool at ${s.p}`);
  s.fields.forEach((v, i) => {
    assert(v > -180 && v <= 180, `q${i + 1} shown as ${v}°`);
    assert(Math.abs(s.sliders[i].v - v) <= 0.05 && v >= s.sliders[i].min && v <= s.sliders[i].max, `q${i + 1}: slider ${s.sliders[i].v}, field ${v}`);
    assert(Math.abs(s.q[i] / DEG - v) < 0.006, `q${i + 1}: ${s.q[i] / DEG}° shown as ${v}`);
  });
  for (const t of s.branchText) for (const x of t.replace(/^q = \[|\]$/g, '').split(', ').map((v) => parseFloat(v.replace('−', '-')))) assert(x > -180 && x <= 180, `branch text ${t}`);
  const rawUp = raw.find((r) => /elbow up/.test(r.branch));
  return `the core's elbow-up q = [${rawUp.q.map((x) => (x / DEG).toFixed(2)).join(', ')}]°, shown [${s.fields.join(', ')}]°, sliders [${s.sliders.map((x) => x.v).join(', ')}]`;
});

// --- 3. feedback beside the control ------------------------------------------------------------------
/** The message `msgSel` is shown, inside the viewport, and within `gap` px (vertically) of `controlSel`. */
async function besideControl(page, controlSel, msgSel, gap = 120) {
  return page.evaluate(([c, m, g]) => {
    const control = document.querySelector(c), msg = document.querySelector(m);
    const a = control.getBoundingClientRect(), b = msg.getBoundingClientRect();
    const shown = !msg.hidden && b.height > 0 && msg.textContent.trim() !== '';
    const inView = b.top >= 0 && b.bottom <= innerHeight;
    const distance = b.top > a.bottom ? b.top - a.bottom : a.top > b.bottom ? a.top - b.bottom : 0;
    return { ok: shown && inView && distance <= g, shown, inView, distance: Math.round(distance), text: msg.textContent.slice(0, 90), topBar: !document.getElementById('message').hidden };
  }, [controlSel, msgSel, gap]);
}

await check('each message appears beside the control that caused it (DH cell, joint field, IK field, JSON import, convention switch); a bad URL stays in view', async () => {
  const page = await openPage('#robot=puma560');
  const out = [];
  const expectBeside = async (what, controlSel, msgSel) => {
    await page.$eval(controlSel, (e) => e.scrollIntoView({ block: 'center' }));
    const r = await besideControl(page, controlSel, msgSel);
    assert(r.ok && !r.topBar, `${what}: ${JSON.stringify(r)}`);
    out.push(`${what} ${r.distance} px`);
  };
  const cell = '#dh-body input[data-row="1"][data-field="a"]';
  await page.fill(cell, '0.4x');
  await expectBeside('DH cell', cell, '#msg-1-a');
  await shot(page, '23-message-beside-dh-cell', { clip: await clipOf(page, '#panel-table') });
  await page.fill(cell, '0.4318');
  const joint = '#joints .joint:nth-child(2) .num input';
  await page.fill(joint, '1x');
  await expectBeside('joint field', joint, '#q-msg-1');
  await page.click('button[data-config="qn"]');
  await page.fill('#ik-x', 'far');
  await page.press('#ik-x', 'Enter');
  await expectBeside('IK field', '#ik-x', '#ik-x-msg');
  await page.click('#ik-current');
  await page.evaluate(() => { document.getElementById('json-io').open = true; });
  await page.fill('#json-text', '{"links": [');
  await page.click('#json-import');
  await expectBeside('JSON import', '#json-import', '#json-error');
  await page.check('input[name=convention][value=modified]');
  await expectBeside('convention switch', 'input[name=convention][value=modified]', '#convention-msg');
  await shot(page, '23b-message-beside-convention', { clip: await clipOf(page, '#panel-table') });
  // a link that cannot be used, pasted while the page is scrolled down: the page-level bar is in view
  await page.evaluate(() => scrollTo(0, document.body.scrollHeight));
  await page.evaluate(() => { location.hash = 'robot=puma999'; });
  await page.waitForFunction(() => !document.getElementById('message').hidden);
  const url = await page.$eval('#message', (e) => { const b = e.getBoundingClientRect(); return { top: b.top, bottom: b.bottom, y: scrollY, text: e.textContent }; });
  assert(url.y > 500 && url.top >= 0 && url.bottom <= 900 && /puma999/.test(url.text), JSON.stringify(url));
  await shot(page, '23c-bad-link-scrolled');
  out.push(`URL: bar at ${Math.round(url.top)} px while scrolled ${Math.round(url.y)} px`);
  await page.close();
  return out.join('; ');
});

/** Whether every frame origin and the tool project inside the canvas for camera `cam` (the app's own if null). */
const armInView = (page, cam = null) => page.evaluate(async (c) => {
  const { projector } = await import('./js/camera.js');
  const app = window.__armature;
  const el = document.getElementById('canvas').getBoundingClientRect();
  const P = projector(c ?? app.cam, el.width, el.height);
  const s = app.robot.state(app.q);
  const pts = [s.position];
  for (let k = 0; k < s.frames.length / 16; k++) pts.push(s.frames.subarray(16 * k + 12, 16 * k + 15));
  return pts.every((p) => { const [x, y] = P.project(p); return x >= 0 && x <= el.width && y >= 0 && y <= el.height; });
}, cam);

await check('the camera is refitted after a convention switch and after a window resize that left the arm outside', async () => {
  // an arm whose modified reading stands far from its standard one (long a and d, alpha 90°)
  const desc = { name: 'L arm', convention: 'standard', links: [{ joint: 'R', a: 0, alpha: Math.PI / 2, d: 1.2, theta: 0 }, { joint: 'R', a: 1.4, alpha: 0, d: 0, theta: 0 }, { joint: 'R', a: 0.2, alpha: Math.PI / 2, d: 0, theta: 0 }] };
  const page = await openPage(`#desc=${encodeURIComponent(JSON.stringify(desc))}&q=0,0.3,0.5&view=3d`);
  const before = await page.evaluate(() => structuredClone(window.__armature.cam));
  await page.check('input[name=convention][value=modified]');
  await settle(page);
  const oldCamFits = await armInView(page, before);
  const fits = await armInView(page);
  assert(!oldCamFits, 'the modified reading fits the old camera: the check would prove nothing');
  assert(fits, 'after the switch the arm is not all in view');
  await shot(page, '24-refit-after-convention', { clip: await clipOf(page, '#panel-view') });
  // resize: a wide window, then a narrow one; the wide window's camera would cut the arm off
  await page.setViewportSize({ width: 1280, height: 900 });
  await page.click('#view-reset');
  await settle(page);
  const wide = await page.evaluate(() => structuredClone(window.__armature.cam));
  await page.setViewportSize({ width: 360, height: 900 });
  await page.waitForTimeout(300);
  await settle(page);
  const wideFitsNarrow = await armInView(page, wide);
  const fitsNarrow = await armInView(page);
  await shot(page, '24b-refit-after-resize', { clip: await clipOf(page, '#panel-view') });
  await page.close();
  assert(!wideFitsNarrow, 'the test arm fits the narrow canvas even with the wide camera: the check would prove nothing');
  assert(fitsNarrow, 'after the resize the arm is not all in view');
  return `switch: the old camera would cut the arm off, refitted fits; resize 1280 → 360 px: the old camera would cut the arm off, refitted fits`;
});

// --- 4. keyboard and contrast ----------------------------------------------------------------------
await check('keyboard only: the IK panel link, then a few Tabs reach Solve, and Enter solves', async () => {
  const page = await openPage('#robot=puma560');
  let tabs = 0;
  const active = () => page.evaluate(() => ({ id: document.activeElement?.id, text: document.activeElement?.textContent?.trim().slice(0, 30) }));
  while (tabs < 20 && (await active()).text !== 'IK') { await page.keyboard.press('Tab'); tabs++; }
  assert((await active()).text === 'IK', 'no IK panel link in the first 20 Tabs');
  const toLink = tabs;
  await page.keyboard.press('Enter');
  assert(await page.evaluate(() => document.activeElement?.id === 'panel-ik'), 'the link did not move the focus to the IK panel');
  while (tabs < 40 && (await active()).id !== 'ik-solve') { await page.keyboard.press('Tab'); tabs++; }
  assert((await active()).id === 'ik-solve', 'Tab did not reach Solve');
  assert(tabs <= 15, `${tabs} Tabs to Solve`);
  await shot(page, '25-keyboard-solve-focused', { clip: await clipOf(page, '#panel-ik') });
  await page.keyboard.press('Enter');
  await settle(page);
  const status = await page.$eval('#ik-status', (e) => e.textContent);
  await page.close();
  assert(/^Reached/.test(status), status);
  return `${toLink} Tabs to the IK link, Enter, ${tabs - toLink} Tabs to Solve (${tabs} in all; it was 105): "${status.slice(0, 50)}…"`;
});

await check('the IK target moves with shift + arrow keys on the focused canvas; the focus ring is drawn inside the canvas with 3:1 contrast', async () => {
  const page = await openPage('#robot=puma560');
  await page.keyboard.press('Tab'); // the View panel link
  await page.keyboard.press('Enter');
  for (let k = 0; k < 10 && !(await page.evaluate(() => document.activeElement?.id === 'canvas')); k++) await page.keyboard.press('Tab');
  assert(await page.evaluate(() => document.activeElement?.id === 'canvas'), 'Tab did not reach the canvas');
  const p0 = await page.evaluate(() => Array.from(window.__armature.state.position));
  const step = await page.evaluate(() => window.__armature.size / 100);
  for (let k = 0; k < 5; k++) await page.keyboard.press('Shift+ArrowRight');
  await page.keyboard.press('Shift+ArrowUp');
  await page.keyboard.press('PageUp');
  await settle(page);
  const r = await page.evaluate(() => ({ target: window.__armature.target, p: Array.from(window.__armature.state.position), status: document.getElementById('ik-status').textContent }));
  const want = [p0[0] + 5 * step, p0[1] + step, p0[2] + step];
  assert(r.target && r.target.reachable && Math.hypot(...r.target.p.map((x, i) => x - want[i])) < 1e-9, `target ${r.target?.p} want ${want}: ${r.status}`);
  assert(Math.hypot(...r.p.map((x, i) => x - want[i])) < 1e-6, `tool at ${r.p}, target ${want}`);
  // the ring: its colour against the canvas background, inside the clipping wrap, and in the picture
  const ring = await page.evaluate(() => {
    const s = getComputedStyle(document.getElementById('canvas'));
    return { colour: s.outlineColor, width: parseFloat(s.outlineWidth), offset: parseFloat(s.outlineOffset), style: s.outlineStyle, bg: getComputedStyle(document.querySelector('.canvas-wrap')).backgroundColor };
  });
  const ratio = contrast(ring.colour, ring.bg);
  assert(ring.style !== 'none' && ring.width >= 2 && ring.offset + ring.width <= 0, `ring ${JSON.stringify(ring)} is clipped or missing`);
  assert(ratio >= 3, `ring ${ring.colour} on ${ring.bg}: ${ratio.toFixed(2)}:1`);
  const clip = await clipOf(page, '.canvas-wrap');
  const png = await page.screenshot({ clip, fullPage: true });
  await shot(page, '26-canvas-focus-ring', { clip });
  const px = await page.evaluate(async ({ b64, inset }) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width; c.height = img.height;
    const cx = c.getContext('2d', { willReadFrequently: true });
    cx.drawImage(img, 0, 0);
    const at = (x, y) => Array.from(cx.getImageData(x, y, 1, 1).data.slice(0, 3));
    const k = Math.round(inset * 2); // device pixels (scale factor 2)
    return [at(k, img.height / 2), at(img.width - 1 - k, img.height / 2), at(img.width / 2, k), at(img.width / 2, img.height - 1 - k)];
  }, { b64: png.toString('base64'), inset: 3.5 }); // the wrap's 1 px border, then the middle of the ring
  await page.close();
  const ringRgb = ring.colour;
  for (const p of px) assert(contrast(`rgb(${p.join(',')})`, ring.bg) >= 3, `the picture has ${p} where the ring should be (ring ${ringRgb})`);
  return `target moved 5 right, 1 up, 1 z step (${(step * 1000).toFixed(0)} mm each), reached; ring ${ring.colour} ${ratio.toFixed(1)}:1, seen on all four edges of the screenshot`;
});

await check('green (and red, blue) axis text has at least 4.5:1 contrast, computed from the page\'s colours', async () => {
  const page = await openPage('#robot=puma560');
  const r = await page.evaluate(async () => {
    const { AXIS_COLOURS } = await import('./js/draw.js');
    const background = (el) => { for (let e = el; e; e = e.parentElement) { const c = getComputedStyle(e).backgroundColor; if (!/rgba\(0, 0, 0, 0\)|transparent/.test(c)) return c; } return 'rgb(255, 255, 255)'; };
    const legend = ['x', 'y', 'z'].map((a) => { const el = document.querySelector(`.legend .axis-${a}`); return { a, colour: getComputedStyle(el).color, bg: background(el) }; });
    return { legend, canvas: AXIS_COLOURS, canvasBg: getComputedStyle(document.querySelector('.canvas-wrap')).backgroundColor };
  });
  await page.close();
  const out = [];
  for (const l of r.legend) {
    const ratio = contrast(l.colour, l.bg);
    assert(ratio >= 4.5, `legend ${l.a}: ${l.colour} on ${l.bg} is ${ratio.toFixed(2)}:1`);
    out.push(`legend ${l.a} ${ratio.toFixed(2)}`);
  }
  for (const [a, c] of Object.entries(r.canvas)) {
    const ratio = contrast(c, r.canvasBg);
    assert(ratio >= 4.5, `canvas label ${a}: ${c} on ${r.canvasBg} is ${ratio.toFixed(2)}:1`);
    out.push(`canvas ${a} ${ratio.toFixed(2)}`);
  }
  return out.join(', ');
});

await check('DH table headers are read aloud by name ("alpha sub i minus 1, degrees"), not as "a_{i-1}"', async () => {
  const page = await openPage('#robot=puma560_modified');
  const modified = await page.locator('#dh-head').ariaSnapshot();
  const cellName = await page.$eval('#dh-body input[data-row="0"][data-field="alpha"]', (e) => e.getAttribute('aria-label'));
  await page.selectOption('#preset', 'puma560');
  await settle(page);
  const standard = await page.locator('#dh-head').ariaSnapshot();
  await page.close();
  for (const name of ['alpha sub i minus 1, degrees', 'a sub i minus 1, metres', 'theta sub i, degrees', 'd sub i, metres']) assert(modified.includes(`columnheader "${name}"`), `modified headers:\n${modified}`);
  for (const name of ['theta sub i, degrees', 'alpha sub i, degrees']) assert(standard.includes(`columnheader "${name}"`), `standard headers:\n${standard}`);
  assert(!/[_{}ᵢ₋₁]/.test(modified + standard + cellName), `symbols read aloud: ${modified}`);
  assert(cellName === 'Link 1 alpha sub i minus 1, degrees', cellName);
  return modified.split('\n').filter((l) => /sub/.test(l)).map((l) => l.trim()).join(' | ');
});

// --- 5. the low items -------------------------------------------------------------------------------
await check('the transforms (⁰T₇ of the Panda) fit their panel at 360 px, in an embed and on the wide page', async () => {
  const out = [];
  for (const [url, viewport] of [['#robot=panda', { width: 360, height: 740 }], ['#robot=panda', { width: 1000, height: 800 }], ['?embed&panels=transforms#robot=panda', { width: 360, height: 620 }]]) {
    const page = await openPage(url, viewport);
    const r = await page.evaluate(() => {
      const panel = document.getElementById('panel-transforms').getBoundingClientRect();
      const figs = [...document.querySelectorAll('#transforms figure.mat')];
      const cut = figs.filter((f) => f.getBoundingClientRect().right > panel.right + 0.5 || (f.scrollWidth > f.clientWidth && getComputedStyle(f).overflowX !== 'auto'));
      return { n: figs.length, cut: cut.map((f) => f.dataset.key), doc: document.documentElement.scrollWidth, width: innerWidth };
    });
    const el = await page.$('#transforms figure[data-key="0Tn"]');
    await el.scrollIntoViewIfNeeded();
    await el.screenshot({ path: path.join(shots, `27-0T7-${viewport.width}${url.startsWith('?') ? '-embed' : ''}.png`) });
    await page.close();
    assert(r.cut.length === 0 && r.doc <= r.width, `${url} at ${viewport.width}: cut off ${r.cut}, page ${r.doc} px`);
    out.push(`${viewport.width} px${url.startsWith('?') ? ' embed' : ''}: ${r.n} matrices inside`);
  }
  return out.join('; ');
});

await check('planar arms get x, y (and φ when the arm can hold it) as IK fields, no z, roll, pitch', async () => {
  const out = [];
  for (const [robot, want] of [['planar2', 'x,y'], ['planar3', 'x,y,phi'], ['puma560', 'x,y,z,roll,pitch,yaw']]) {
    const page = await openPage(`#robot=${robot}`);
    const shown = await page.$$eval('#ik-fields input', (ins) => ins.filter((i) => i.offsetParent !== null).map((i) => i.id.slice(3)).join(','));
    if (robot === 'planar3') {
      // planar 3R: x, y, φ solved (the angle held), and Enter solves
      await page.fill('#ik-x', '1.2');
      await page.fill('#ik-y', '1.1');
      await page.fill('#ik-phi', '60');
      await page.press('#ik-phi', 'Enter');
      await settle(page);
      const r = await page.evaluate(() => ({ p: Array.from(window.__armature.state.position), R: Array.from(window.__armature.state.rotation), status: document.getElementById('ik-status').textContent }));
      assert(/^Reached/.test(r.status) && Math.hypot(r.p[0] - 1.2, r.p[1] - 1.1) < 1e-6 && Math.abs(Math.atan2(r.R[1], r.R[0]) - 60 * DEG) < 1e-6, JSON.stringify(r));
      await shot(page, '28-planar3-ik-fields', { clip: await clipOf(page, '#panel-ik') });
    }
    await page.close();
    assert(shown === want, `${robot}: fields ${shown}, want ${want}`);
    out.push(`${robot}: ${shown}`);
  }
  return out.join('; ');
});

await check('JSON export is compact (one link, one matrix row per line) and loads back', async () => {
  const page = await openPage('#robot=panda');
  await page.evaluate(() => { document.getElementById('json-io').open = true; });
  await page.click('#json-export');
  const text = await page.$eval('#json-text', (e) => e.value);
  const lines = text.trim().split('\n');
  const lone = lines.filter((l) => /^\s*-?[\d.e+-]+,?\s*$/.test(l));
  const desc = await page.evaluate(() => window.__armature.desc);
  assert(lone.length === 0, `lines holding one number: ${lone.length}`);
  assert(JSON.stringify(JSON.parse(text)) === JSON.stringify(desc), 'the text is not the description');
  assert(lines.length <= 2 * desc.links.length + 20, `${lines.length} lines for ${desc.links.length} links`);
  await page.fill('#json-text', text.replace('"Panda"', '"Panda again"'));
  await page.click('#json-import');
  await settle(page);
  const name = await page.evaluate(() => window.__armature.desc.name);
  await page.close();
  assert(name === 'Panda again', name);
  return `${lines.length} lines, e.g. ${lines.find((l) => l.includes('"joint"')).trim().slice(0, 80)}…`;
});

await check('the extras page is linked from the header\'s navigation', async () => {
  const page = await openPage('');
  const r = await page.evaluate(() => {
    const a = document.querySelector('header #panel-nav a[href="extras.html"]');
    const b = a?.getBoundingClientRect();
    return a && { text: a.textContent, top: b.top, visible: b.width > 0 && b.height > 0 };
  });
  assert(r && r.visible && r.top < 120, JSON.stringify(r));
  await page.click('header #panel-nav a[href="extras.html"]');
  await page.waitForURL(/extras\.html/);
  await page.close();
  return `"${r.text}" at ${Math.round(r.top)} px`;
});

// --- 6. undo and redo ------------------------------------------------------------------------------
await check('undo / redo every kind of edit: DH cell, joint value, convention, robot, JSON import, IK solve (keys and buttons)', async () => {
  const page = await openPage('#robot=puma560');
  const state = () => page.evaluate(() => ({ desc: JSON.stringify(window.__armature.desc), q: Array.from(window.__armature.q), preset: window.__armature.presetName, cellA2: document.querySelector('#dh-body input[data-row="1"][data-field="a"]')?.value }));
  const states = [await state()];
  const idle = () => page.evaluate(() => document.activeElement?.blur());
  // 1. a DH cell (typing in one cell is one edit)
  await page.click('#dh-body input[data-row="1"][data-field="a"]');
  await page.keyboard.press('End');
  await page.keyboard.type('9');
  for (let k = 0; k < 3; k++) await page.keyboard.press('Backspace');
  await page.keyboard.type('25');
  await settle(page);
  states.push(await state());
  assert(JSON.parse(states[1].desc).links[1].a === 0.4325, `a2 = ${JSON.parse(states[1].desc).links[1].a}`);
  // 2. a joint by its slider (keys on the slider: one edit)
  await page.focus('#q-range-0');
  for (let k = 0; k < 5; k++) await page.keyboard.press('ArrowRight');
  states.push(await state());
  // 3. the convention switch
  await page.check('input[name=convention][value=modified]');
  states.push(await state());
  // 4. the robot
  await page.selectOption('#preset', 'planar3');
  await settle(page);
  states.push(await state());
  // 5. a JSON import
  await page.evaluate(() => { document.getElementById('json-io').open = true; });
  await page.click('#json-export');
  await page.fill('#json-text', (await page.$eval('#json-text', (e) => e.value)).replace('"Planar 3R"', '"Imported 3R"'));
  await page.click('#json-import');
  states.push(await state());
  // 6. an IK solve applied
  await page.fill('#ik-x', '1.5');
  await page.press('#ik-x', 'Enter');
  await settle(page);
  states.push(await state());
  assert(new Set(states.map((s) => JSON.stringify(s))).size === states.length, 'an edit did not change the state');
  // Ctrl+Z inside a text field is the field's own undo: the page's history does not move
  await page.fill('#ik-y', '0.77');
  await page.focus('#ik-y');
  await page.keyboard.press('Control+z');
  const field = await page.$eval('#ik-y', (e) => e.value);
  const afterFieldUndo = await state();
  assert(JSON.stringify(afterFieldUndo) === JSON.stringify(states[6]), 'Ctrl+Z in a text field undid a page edit');
  await idle();
  const names = [];
  for (let k = states.length - 2; k >= 0; k--) {
    await page.keyboard.press(k % 2 ? 'Control+z' : 'Control+Z');
    await settle(page);
    const s = await state();
    assert(JSON.stringify(s) === JSON.stringify(states[k]), `undo to step ${k}: ${JSON.stringify(s).slice(0, 200)} vs ${JSON.stringify(states[k]).slice(0, 200)}`);
    names.push(await page.$eval('#history-msg', (e) => e.textContent));
  }
  await shot(page, '29-undo-back-to-start', { clip: { x: 0, y: 0, width: 1280, height: 700 } });
  assert(await page.$eval('#undo', (b) => b.getAttribute('aria-disabled') === 'true'), 'Undo is not marked disabled at the start');
  await page.keyboard.press('Control+Shift+Z');
  assert(JSON.stringify(await state()) === JSON.stringify(states[1]), 'Ctrl+Shift+Z did not redo');
  await page.keyboard.press('Control+y');
  assert(JSON.stringify(await state()) === JSON.stringify(states[2]), 'Ctrl+Y did not redo');
  await page.click('#redo');
  assert(JSON.stringify(await state()) === JSON.stringify(states[3]), 'the Redo button did not redo');
  await page.click('#undo');
  assert(JSON.stringify(await state()) === JSON.stringify(states[2]), 'the Undo button did not undo');
  const title = await page.$eval('#undo', (b) => b.title);
  await page.close();
  return `6 edits undone in turn (${names.join('; ')}); field undo left "${field}" in the field and the arm alone; redo by Ctrl+Shift+Z, Ctrl+Y, button; Undo says "${title}"`;
});

// --- found by a walk through the page as a student and an instructor (stop 16) ---------------------
await check('Copy link says "Link copied" under its button without moving the header\'s other buttons, at 1280 and at 360 px', async () => {
  const out = [];
  for (const width of [1280, 360]) {
    const page = await openPage('', { width, height: 800 });
    await page.context().grantPermissions(['clipboard-read', 'clipboard-write']).catch(() => {});
    const boxes = () => page.$$eval('header button', (bs) => bs.map((b) => { const r = b.getBoundingClientRect(); return [b.id, Math.round(r.x), Math.round(r.y)]; }));
    const before = await boxes();
    await page.click('#share');
    await page.waitForFunction(() => document.getElementById('share-msg').textContent !== '');
    const after = await boxes();
    const msg = await page.$eval('#share-msg', (e) => { const r = e.getBoundingClientRect(); return { text: e.textContent, right: r.right, width: innerWidth }; });
    await page.close();
    assert(JSON.stringify(after) === JSON.stringify(before), `${width} px: buttons moved: ${JSON.stringify(before)} -> ${JSON.stringify(after)}`);
    assert(msg.right <= msg.width + 1, `${width} px: the message runs off the page (${msg.right} of ${msg.width})`);
    out.push(`${width} px: "${msg.text}"`);
  }
  return out.join('; ');
});

await check('a URDF robot in a view and joints embed keeps usable sliders beside its joint names, at 720 x 620 and 600 x 500', async () => {
  const out = [];
  for (const [width, height] of [[720, 620], [600, 500]]) {
    const page = await openPage('?embed&panels=view,joints#urdf=robots/puma560.urdf', { width, height });
    await page.waitForFunction(() => window.__armature.urdf?.fileName === 'puma560.urdf', null, { timeout: 10000 });
    await settle(page);
    const widths = await page.$$eval('#joints .joint input[type=range]', (rs) => rs.map((r) => Math.round(r.getBoundingClientRect().width)));
    const names = await page.$$eval('#joints .joint label', (ls) => ls.map((l) => l.textContent));
    await page.close();
    assert(widths.length === 6 && widths.every((w) => w >= 60), `${width} x ${height}: slider widths ${widths} px`);
    assert(names.join() === 'j1,j2,j3,j4,j5,j6', `${names}`);
    out.push(`${width} x ${height}: sliders ${Math.min(...widths)}-${Math.max(...widths)} px`);
  }
  return out.join('; ');
});

await check('a link with a 200 000-character robot name: the name is shown cut to 60 characters and the page stays its width', async () => {
  const desc = { name: 'n'.repeat(200000), convention: 'standard', links: [{ joint: 'R', a: 1 }, { joint: 'R', a: 1 }] };
  const page = await openPage(`#desc=${encodeURIComponent(JSON.stringify(desc))}&view=xy`);
  const s = await page.evaluate(() => ({ heading: document.getElementById('robot-name').textContent, doc: document.documentElement.scrollWidth, win: innerWidth, dof: window.__armature.robot.dof }));
  await shot(page, '40-long-robot-name', { clip: { x: 0, y: 0, width: 1280, height: 300 } });
  await page.close();
  assert(s.dof === 2, `the arm did not load: ${s.dof} joints`);
  assert(s.heading.length <= 70 && s.heading.endsWith('…'), `heading ${s.heading.length} characters: ${s.heading.slice(0, 80)}`);
  assert(s.doc <= s.win, `page ${s.doc} px wide in a ${s.win} px window`);
  // a locked embed's top bar shows it cut too, inside the frame
  const host = await openHost(`<iframe id="embed" src="${base}?embed&lock#desc=${encodeURIComponent(JSON.stringify(desc))}" width="720" height="620"></iframe>`);
  const frame = await (await host.$('iframe')).contentFrame();
  await frame.waitForSelector('body[data-ready=true]');
  const bar = await frame.evaluate(() => { const e = document.getElementById('bar-robot-name'); const r = e.getBoundingClientRect(); return { right: r.right, w: innerWidth, doc: document.documentElement.scrollWidth, text: e.textContent.length }; });
  await shot(host, '40b-long-robot-name-embed');
  await host.close();
  assert(bar.right <= bar.w && bar.doc <= bar.w && bar.text <= 70, JSON.stringify(bar));
  return `heading "${s.heading.slice(0, 24)}…" (${s.heading.length} characters); embed bar ${bar.text} characters, inside ${bar.w} px`;
});

await check('typing 1e400 key by key into a degrees cell: 1e4 and 1e40 (on the way) are refused as too large, so the arm moves only to 1°, the first key', async () => {
  const page = await openPage('#robot=puma560');
  const cell = '#joints .num input';
  const seen = [];
  await page.click(cell, { clickCount: 3 });
  for (const key of '1e400') {
    await page.keyboard.type(key);
    await settle(page);
    seen.push(await page.evaluate(() => ({ q1: window.__armature.q[0], msg: document.getElementById('q-msg-0').hidden ? '' : document.getElementById('q-msg-0').textContent })));
  }
  await shot(page, '41-typed-1e400', { clip: await clipOf(page, '#panel-joints') });
  const url = await page.evaluate(() => location.hash);
  await page.close();
  const most = Math.max(...seen.map((x) => Math.abs(x.q1)));
  assert(Math.abs(seen[4].q1 - DEG) < 1e-12 && most <= DEG + 1e-12, `q1 went to ${most / DEG}° (${seen.map((x) => x.q1 / DEG).join(', ')})`);
  assert(/too large/.test(seen[2].msg) && /too large/.test(seen[3].msg) && /too large: beyond the largest number/.test(seen[4].msg), JSON.stringify(seen.map((x) => x.msg)));
  assert(!/e\+/.test(url), `the link holds ${url}`);
  return seen.map((x, k) => `"${'1e400'.slice(0, k + 1)}": ${x.msg || `q1 = ${(x.q1 / DEG).toFixed(1)}°`}`).join('; ');
});

await check('after a solve, moving the IK target (a drag in the view, shift + arrow keys) puts the target in the IK fields and drops the last target\'s solutions: a drag out of reach lists none, so none can move the tool back; each key press lists the new target\'s, and choosing one keeps the tool there', async () => {
  const page = await openPage('#robot=puma560');
  await page.click('#ik-current');
  await page.click('#ik-solve');
  await page.waitForSelector('#ik-branches .branch');
  await page.$eval('#canvas', (c) => c.scrollIntoView({ block: 'center' }));
  const fields = () => page.evaluate(() => ['x', 'y', 'z'].map((n) => Number(document.getElementById(`ik-${n}`).value)));
  // drag the target far out of reach, in the view
  const screen = await targetOnScreen(page);
  await page.mouse.move(screen[0], screen[1]);
  await page.mouse.down();
  for (let k = 1; k <= 12; k++) await page.mouse.move(screen[0] + 30 * k, screen[1] - 25 * k);
  await page.mouse.up();
  await settle(page);
  const far = await page.evaluate(() => ({ target: window.__armature.target, listed: document.querySelectorAll('#ik-branches .branch').length, status: document.getElementById('ik-status').textContent }));
  const typed = await fields();
  assert(far.target && !far.target.reachable, `the drag was not out of reach: ${far.status}`);
  assert(far.listed === 0, `${far.listed} solutions of the earlier target still listed after an unreachable drag`);
  assert(typed.every((x, i) => Math.abs(x - far.target.p[i]) < 1e-6), `IK fields ${typed}, target ${far.target.p}`);
  // back to a reachable target, by keys: each press lists its solutions
  await page.click('#ik-current');
  await page.click('#ik-solve');
  await page.focus('#canvas');
  for (let k = 0; k < 3; k++) await page.keyboard.press('Shift+ArrowLeft');
  await settle(page);
  const keys = await page.evaluate(() => ({ target: window.__armature.target, listed: document.querySelectorAll('#ik-branches .branch').length }));
  const typed2 = await fields();
  assert(keys.target.reachable && keys.listed >= 2, `after the keys: reachable ${keys.target.reachable}, ${keys.listed} listed`);
  assert(typed2.every((x, i) => Math.abs(x - keys.target.p[i]) < 1e-6), `IK fields ${typed2}, target ${keys.target.p}`);
  await page.click('#ik-branches .branch:nth-of-type(2) button');
  await settle(page);
  const T = await page.evaluate(() => Array.from(window.__armature.lastT));
  const gap = Math.hypot(T[12] - keys.target.p[0], T[13] - keys.target.p[1], T[14] - keys.target.p[2]);
  await page.close();
  assert(gap < 1e-6, `the chosen solution puts the tool ${gap} m from the target`);
  return `out of reach: ${far.listed} listed, fields at the target; after 3 key presses ${keys.listed} listed for the new target, one chosen: tool ${gap.toExponential(1)} m from it`;
});

await check('the Motion panel on a 7-joint arm offers the IK branches with q7 held (the row had shown empty, with a note that no closed form exists)', async () => {
  const page = await openPage('#robot=panda');
  await page.click('a[href="#panel-motion"]').catch(() => {});
  await page.focus('#motion-branch').catch(() => {});
  await settle(page);
  const m = await page.evaluate(() => ({
    shown: getComputedStyle(document.getElementById('motion-branch-row')).display !== 'none',
    options: [...document.querySelectorAll('#motion-branch option')].map((o) => o.textContent),
    note: document.getElementById('motion-branch-note').textContent,
  }));
  // and a hidden row is hidden whatever its class says
  const hiddenRow = await page.evaluate(() => { const r = document.getElementById('motion-branch-row'); r.hidden = true; const d = getComputedStyle(r).display; r.hidden = false; return d; });
  await page.close();
  assert(m.shown && m.options.length >= 2 && /held/.test(m.note) && !/No closed form/.test(m.note), JSON.stringify(m));
  assert(hiddenRow === 'none', `a hidden row displays as ${hiddenRow}`);
  return `${m.options.length} branches ("${m.options[0]}", ...); "${m.note}"`;
});

await check('a newcomer\'s typing gets words about what is wrong: a decimal comma ("0,5": write 0.5), 5000 nested parentheses (no "Maximum call stack size exceeded"), 0/0, and pi in a length cell is said to be a length; the arm stays', async () => {
  const page = await openPage('#robot=puma560');
  const q0 = await page.evaluate(() => Array.from(window.__armature.q));
  const said = async (sel, text, msgSel, enter = false) => {
    await page.fill(sel, text);
    if (enter) await page.press(sel, 'Enter');
    await settle(page);
    return page.$eval(msgSel, (e) => (e.hidden ? '' : e.textContent));
  };
  const joint = '#joints .joint:nth-child(1) .num input';
  const comma = await said(joint, '0,5', '#q-msg-0');
  const deep = await said(joint, `${'('.repeat(5000)}1${')'.repeat(5000)}`, '#q-msg-0');
  const nothing = await said('#ik-x', '0/0', '#ik-x-msg', true);
  const q1 = await page.evaluate(() => Array.from(window.__armature.q));
  const length = await said('#dh-body input[data-row="1"][data-field="a"]', 'pi/8', '#msg-1-a');
  await page.close();
  assert(/write decimals with a point \(0\.5\)/.test(comma), comma);
  assert(/more than 50 parentheses/.test(deep) && !/stack/i.test(deep), deep);
  assert(/division by zero/.test(nothing), nothing);
  assert(/= 0\.392699 \(a length\)/.test(length), length);
  assert(q1.every((x, i) => x === q0[i]), `the arm moved: ${q1}`);
  return [comma, deep, nothing, length].map((t) => `"${t}"`).join('; ');
});

await check('from a walk-through of the panels: small singular values read in scientific form at a singularity (they read NaN); the tool pose says gimbal lock at the Puma\'s qn; a bad motion duration is said and starts nothing (it became 2 s); a joint speed of pi/2 counts and junk is said; Undo clears a convention note; R to P starts the joint at 0; a table edit or a named configuration that takes the arm out of the view refits it', async () => {
  const page = await openPage('#robot=puma560&q=0.2,0.5,-0.5,0.3,0,0.2');
  const values = await page.$$eval('#jac-stats dt', (dts) => dts.find((d) => d.textContent === 'singular values').nextElementSibling.textContent);
  // the pose panel at qn: pitch exactly 90°
  await page.click('button[data-config="qn"]');
  await settle(page);
  const rpyNote = await page.$eval('#rpy-formula', (e) => e.textContent);
  // Motion: a bad duration, then a good one
  await page.fill('#motion-duration', 'abc');
  await page.click('#motion-go-config');
  await settle(page);
  const bad = await page.evaluate(() => ({ msg: document.getElementById('motion-duration-msg').hidden ? '' : document.getElementById('motion-duration-msg').textContent, label: document.getElementById('motion-time-label').value ?? document.getElementById('motion-time-label').textContent }));
  await page.fill('#motion-duration', '0');
  const zero = await page.$eval('#motion-duration-msg', (e) => (e.hidden ? '' : e.textContent));
  await page.fill('#motion-duration', '1.5');
  const good = await page.$eval('#motion-duration-msg', (e) => (e.hidden ? '' : e.textContent));
  // joint speeds: pi/2 rad/s on joint 1 counts; junk is said and leaves the last good speed
  await page.fill('#motion-qd-0', 'pi/2');
  await settle(page);
  const J = await page.evaluate(() => Array.from(window.__armature.robot.jacob0(window.__armature.q)));
  const v = await page.$$eval('#motion-velocity tr td:nth-child(2)', (tds) => tds.map((td) => Number(td.dataset.value ?? td.textContent)));
  await page.fill('#motion-qd-0', 'abc');
  const junk = await page.$eval('#motion-qd-0-msg', (e) => (e.hidden ? '' : e.textContent));
  // convention: switch, then undo: the note goes
  await page.click('input[name=convention][value=modified]');
  await settle(page);
  const noteBefore = await page.$eval('#convention-msg', (e) => (e.hidden ? '' : e.textContent));
  await page.click('#undo');
  await settle(page);
  const noteAfter = await page.$eval('#convention-msg', (e) => (e.hidden ? '' : e.textContent));
  // R to P
  await page.selectOption('#dh-body tr[data-row="1"] select', 'P');
  await settle(page);
  const q2 = await page.evaluate(() => window.__armature.q[1]);
  await page.close();
  // the planar 2R with a₁ = 3: the arm stays in the view
  const inViewOf = (p) => p.evaluate(async () => {
    const { projector } = await import('./js/camera.js');
    const app = window.__armature;
    const c = document.getElementById('canvas').getBoundingClientRect();
    const P = projector(app.cam, c.width, c.height);
    const f = app.robot.fkineAll(app.q), T = app.lastT;
    const pts = [...Array.from({ length: f.length / 16 }, (_, i) => [f[16 * i + 12], f[16 * i + 13], f[16 * i + 14]]), [T[12], T[13], T[14]]];
    return pts.map((p) => P.project(p)).every(([x, y]) => x >= 0 && x <= c.width && y >= 0 && y <= c.height);
  });
  const planar = await openPage('#robot=planar2&view=xy');
  await planar.fill('#dh-body input[data-row="0"][data-field="a"]', '3');
  await settle(planar);
  const inView = await inViewOf(planar);
  await planar.close();
  // the Puma's own named configuration qr (its wrist had stood off the top of the view)
  const puma = await openPage('#robot=puma560');
  await puma.click('button[data-config="qr"]');
  await settle(puma);
  const qrInView = await inViewOf(puma);
  await puma.close();
  assert(!/NaN/.test(values) && /e−\d/.test(values), `singular values "${values}"`);
  assert(/gimbal lock/.test(rpyNote), `at qn: "${rpyNote}"`);
  assert(/duration: not a number/.test(bad.msg) && /positive/.test(zero) && good === '', JSON.stringify({ bad, zero, good }));
  const want = J.slice(0, 6).map((x) => x * Math.PI / 2);
  assert(v.length >= 6 && want.every((x, r) => Math.abs(v[r] - x) < 1e-4), `J q̇ ${v} want ${want}`);
  assert(/not a number/.test(junk), `junk speed: "${junk}"`);
  assert(/different arm/.test(noteBefore) && noteAfter === '', `note "${noteBefore}" then "${noteAfter}"`);
  assert(q2 === 0 && inView && qrInView, `q2 after R to P ${q2}; planar 2R with a1 = 3 in view: ${inView}; the Puma at qr: ${qrInView}`);
  return `σ ${values.trim()}; "${rpyNote.slice(-60)}"; duration "${bad.msg}", "${zero}"; speed "${junk}"`;
});

await check('a typed IK target and Motion line end survive a units switch, re-expressed (pitch 45° typed reads 0.785398 rad, and 45 again), and an order switch keeps the rotation; a JSON import starts at its own configuration', async () => {
  const page = await openPage('#robot=puma560');
  await page.fill('#ik-pitch', '45');
  await page.fill('#ik-roll', '20');
  await page.fill('#ik-yaw', '10');
  await page.fill('#ik-x', '0.4');
  await page.fill('#motion-pitch', '30');
  await page.click('input[name=units][value=rad]');
  await settle(page);
  const rad = await page.evaluate(() => ({ pitch: document.getElementById('ik-pitch').value, x: document.getElementById('ik-x').value, line: document.getElementById('motion-pitch').value }));
  await page.click('input[name=units][value=deg]');
  await settle(page);
  const deg = await page.evaluate(() => ({ pitch: document.getElementById('ik-pitch').value, line: document.getElementById('motion-pitch').value }));
  // the order: the same rotation read in xyz
  const before = await page.evaluate(() => ['roll', 'pitch', 'yaw'].map((n) => Number(document.getElementById(`ik-${n}`).value) * Math.PI / 180));
  await page.selectOption('#rpy-order', 'xyz');
  await settle(page);
  const after = await page.evaluate(() => ['roll', 'pitch', 'yaw'].map((n) => Number(document.getElementById(`ik-${n}`).value) * Math.PI / 180));
  const same = await page.evaluate(({ before, after }) => {
    const c = window.__armature.core;
    const a = c.rpyToMatrix(before, 'zyx'), b = c.rpyToMatrix(after, 'xyz');
    return Math.max(...Array.from(a, (x, i) => Math.abs(x - b[i])));
  }, { before, after });
  // JSON import of a 3R with only a "home" configuration
  await page.evaluate(() => { document.getElementById('json-io').open = true; });
  await page.fill('#json-text', JSON.stringify({ name: 'three', convention: 'standard', links: [0, 1, 2].map(() => ({ joint: 'R', a: 0.3, alpha: 0, d: 0, theta: 0 })), configurations: { home: [0.1, 0.2, 0.3] } }));
  await page.click('#json-import');
  await settle(page);
  const q = await page.evaluate(() => Array.from(window.__armature.q));
  await page.close();
  assert(rad.pitch === '0.785398' && rad.x === '0.4' && rad.line === '0.523599', JSON.stringify(rad));
  assert(deg.pitch === '45' && deg.line === '30', JSON.stringify(deg));
  assert(same < 1e-6 && Math.abs(after[0] - before[0]) > 0.01, `the order switch changed the rotation by ${same} (roll ${before[0]} -> ${after[0]})`);
  assert(q.every((x, i) => Math.abs(x - [0.1, 0.2, 0.3][i]) < 1e-12), `imported arm at q ${q}`);
  return `rad ${JSON.stringify(rad)}, deg ${JSON.stringify(deg)}; order switch keeps R to ${same.toExponential(1)}; imported at [${q}]`;
});

await check('IK "position only": the orientation fields are not offered; the closed-form list is that of the pose reached, and holds the arm\'s own branch', async () => {
  const page = await openPage('#robot=puma560');
  await page.check('input[name=ik-mode][value=position]');
  await page.fill('#ik-x', '0.7');
  await page.fill('#ik-y', '0');
  await page.fill('#ik-z', '1.0');
  await page.press('#ik-z', 'Enter');
  await settle(page);
  const s = await page.evaluate(() => ({
    status: document.getElementById('ik-status').textContent,
    head: document.querySelector('#ik-branches p')?.textContent ?? '',
    pressed: [...document.querySelectorAll('#ik-branches button')].filter((b) => b.getAttribute('aria-pressed') === 'true').map((b) => b.textContent),
    p: Array.from(window.__armature.state.position),
    // the orientation is not asked for: its fields are not offered
    hidden: ['roll', 'pitch', 'yaw'].map((n) => document.getElementById(`ik-${n}`).closest('label').hidden),
  }));
  await page.$eval('#panel-ik', (e) => e.scrollIntoView());
  await shot(page, '42-ik-position-only');
  await page.check('input[name=ik-mode][value=pose]');
  const back = await page.evaluate(() => ['roll', 'pitch', 'yaw'].map((n) => document.getElementById(`ik-${n}`).closest('label').hidden));
  await page.close();
  assert(s.hidden.every(Boolean) && !back.some(Boolean), `orientation fields hidden in position mode ${s.hidden}, in pose mode ${back}`);
  assert(/^Reached/.test(s.status) && Math.hypot(s.p[0] - 0.7, s.p[1], s.p[2] - 1.0) < 1e-6, `${s.status} at ${s.p}`);
  const branch = /branch: ([^)]+)\)/.exec(s.status)?.[1];
  assert(branch && s.pressed.length === 1 && s.pressed[0].startsWith(branch), `status branch "${branch}", pressed ${JSON.stringify(s.pressed)}`);
  assert(/pose reached/.test(s.head), s.head);
  return `${s.status.slice(0, 80)}; list: "${s.head}"`;
});

await check('IK of a Puma pose reachable only beyond its limits says so and names the joint', async () => {
  const page = await openPage('#robot=puma560');
  // a pose of q = (16.1, 188.2, -23.8, 16.6, 105.0, 4.4)°: each of its eight solutions has a joint beyond its limits
  const T = await page.evaluate(() => Array.from(window.__armature.robot.fkine([16.1, 188.2, -23.8, 16.6, 105.0, 4.4].map((v) => v * Math.PI / 180))));
  await page.evaluate((t) => { const R = [t[0], t[1], t[2], t[4], t[5], t[6], t[8], t[9], t[10]]; window.__armature.solveTarget(R, [t[12], t[13], t[14]]); }, T);
  await settle(page);
  const status = await page.$eval('#ik-status', (e) => e.textContent);
  await page.$eval('#panel-ik', (e) => e.scrollIntoView());
  await shot(page, '43-ik-beyond-limits');
  await page.close();
  assert(/Out of reach within the joint limits/.test(status), status);
  assert(/joint 5 at/.test(status), status);
  return status;
});

await check('an edited preset is named so: the view heading says "(edited)" once a cell changes', async () => {
  const page = await openPage('#robot=planar2&view=xy');
  const before = await page.$eval('#robot-name', (e) => e.textContent);
  await page.fill('#dh-body input[data-row="0"][data-field="a"]', '0.8');
  await settle(page);
  const after = await page.$eval('#robot-name', (e) => e.textContent);
  const chooser = await page.$eval('#preset option[value=""]', (o) => o.textContent);
  await page.close();
  assert(!/edited/.test(before) && /Planar 2R \(edited\)/.test(after) && chooser === '(edited arm)', `${before} -> ${after}; chooser "${chooser}"`);
  // an arm from a #desc= link that is no preset is named in the chooser, not called edited
  const desc = { name: 'two-link demo', convention: 'standard', links: [{ joint: 'R', a: 0.5, alpha: 0, d: 0, theta: 0 }, { joint: 'R', a: 0.3, alpha: 0, d: 0, theta: 0 }] };
  const linked = await openPage(`#desc=${encodeURIComponent(JSON.stringify(desc))}`);
  const named = await linked.$eval('#preset option[value=""]', (o) => o.textContent);
  await linked.close();
  assert(named === '(two-link demo)', `chooser for a #desc= arm: "${named}"`);
  return `"${before}" -> "${after}", chooser "${chooser}"; a #desc= arm: "${named}"`;
});

// --- as a person would -----------------------------------------------------------------------------
await check('a student: picks the Puma, types pi/2 in a degrees cell, solves IK, undoes the solve', async () => {
  const page = await openPage('#robot=planar2&view=xy');
  await page.selectOption('#preset', 'puma560');
  await settle(page);
  const cell = '#dh-body input[data-row="0"][data-field="theta"]';
  await page.click(cell);
  await page.fill(cell, '');
  await page.keyboard.type('pi/2');
  await settle(page);
  const note = await page.$eval('#msg-0-theta', (e) => (e.hidden ? '' : e.textContent));
  assert(note === '= 90°', `note beside the cell: "${note}"`);
  await shot(page, '30-student-pi-cell', { clip: await clipOf(page, '#panel-table') });
  const beforeIk = await page.evaluate(() => ({ q: Array.from(window.__armature.q), theta: window.__armature.desc.links[0].theta }));
  assert(beforeIk.theta === Math.PI / 2, `theta1 = ${beforeIk.theta}`);
  await page.click('#ik-current');
  const x = +(Number(await page.$eval('#ik-x', (e) => e.value)) - 0.1).toFixed(4);
  await page.fill('#ik-x', String(x));
  await page.press('#ik-x', 'Enter');
  await settle(page);
  const solved = await page.evaluate(() => ({ q: Array.from(window.__armature.q), status: document.getElementById('ik-status').textContent, p: Array.from(window.__armature.state.position) }));
  assert(/^Reached/.test(solved.status) && Math.abs(solved.p[0] - x) < 1e-6, `${solved.status} x ${solved.p[0]} want ${x}`);
  await page.$eval('#panel-ik', (e) => e.scrollIntoView());
  await shot(page, '30b-student-ik-solved');
  await page.click('#undo');
  await settle(page);
  const undone = await page.evaluate(() => ({ q: Array.from(window.__armature.q), theta: window.__armature.desc.links[0].theta, cell: document.querySelector('#dh-body input[data-row="0"][data-field="theta"]').value }));
  await page.evaluate(() => scrollTo(0, 0));
  await shot(page, '30c-student-after-undo');
  await page.close();
  assert(undone.q.every((v, i) => v === beforeIk.q[i]) && undone.theta === Math.PI / 2 && undone.cell === '90', JSON.stringify(undone));
  return `cell "pi/2" ${note}; IK reached x = ${x}; undo put q back, θ₁ stays 90°`;
});

await check('an instructor at 360 px: makes a 360 x 620 embed with the dialog and pastes it into a course page', async () => {
  const page = await openPage('#robot=planar3&q=0.3,0.6,-0.4&view=xy', { width: 360, height: 740 });
  await page.click('#embed-code');
  await page.waitForFunction(() => document.getElementById('embed-dialog').open);
  await page.check('input[name=embed-size][value=phone]');
  await page.check('#embed-lock');
  const snippet = await page.$eval('#embed-snippet', (e) => e.value);
  await page.waitForFunction(() => document.getElementById('embed-preview').src.includes('lock'));
  const pf = await (await page.$('#embed-preview')).contentFrame();
  await pf.waitForSelector('body[data-ready=true]');
  await page.waitForTimeout(300);
  const dialog = await page.evaluate(() => {
    const d = document.getElementById('embed-dialog').getBoundingClientRect();
    const box = document.getElementById('embed-preview-box').getBoundingClientRect();
    return { left: d.left, right: d.right, boxRight: box.right, boxWidth: box.width, doc: document.documentElement.scrollWidth, note: document.getElementById('embed-preview-note').textContent };
  });
  await shot(page, '31-instructor-dialog-360');
  await page.$eval('#embed-preview-box', (e) => e.scrollIntoView());
  await shot(page, '31b-instructor-dialog-360-preview');
  await page.click('#embed-copy');
  // the message comes when the clipboard's promise settles (a CI run once read it before that)
  await page.waitForFunction(() => document.getElementById('embed-copy-msg').textContent.length > 5, null, { timeout: 5000 }).catch(() => {});
  const copied = await page.$eval('#embed-copy-msg', (e) => e.textContent);
  await page.close();
  assert(dialog.left >= 0 && dialog.right <= 360 && dialog.boxRight <= dialog.right && dialog.doc <= 360, JSON.stringify(dialog));
  assert(/width="360" height="620"/.test(snippet) && /&amp;lock#/.test(snippet), snippet.slice(0, 160));
  assert(copied.length > 5, 'no word on the copy');
  // the course page: the pasted snippet, as is
  const host = await openHost(`<h1 style="font-size:18px">Week 3: the planar 3R arm</h1>${snippet.replace(' loading="lazy"', '')}<p>Move the sliders.</p>`, { width: 360, height: 740 });
  const frame = await (await host.$('iframe')).contentFrame();
  await frame.waitForSelector('body[data-ready=true]');
  await settle(frame);
  const L = await embedLayout(frame);
  const chooser = await frame.$eval('#preset-field', (e) => getComputedStyle(e).display);
  await shot(host, '31c-instructor-course-page');
  await host.close();
  assert(L.scrollHeight <= L.clientHeight && L.scrollWidth <= L.clientWidth && L.sliders.every((s) => s.bottom <= 620), JSON.stringify(L));
  assert(chooser === 'none', `robot chooser shown (${chooser})`);
  return `dialog ${Math.round(dialog.right - dialog.left)} px wide, ${dialog.note}; course page: embed ${L.clientWidth} x ${L.clientHeight}, no scrolling, no chooser; "${copied}"`;
});

await check('keyboard and screen reader: Tab in the embed dialog never enters the preview and Escape closes it; field errors are alerts; a bad IK field clears the last status', async () => {
  const page = await openPage('#robot=puma560', { width: 1280, height: 900 });
  await page.focus('#embed-code');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.getElementById('embed-dialog').open);
  await page.waitForFunction(() => document.getElementById('embed-preview').src !== '');
  // 60 presses: more than the dialog's own stops, so that focus goes round it
  const stops = [];
  for (let k = 0; k < 60; k++) {
    await page.keyboard.press('Tab');
    stops.push(await page.evaluate(() => ({ id: document.activeElement?.id || document.activeElement?.tagName, inPreview: document.activeElement?.id === 'embed-preview' })));
  }
  await page.keyboard.press('Escape');
  const open = await page.evaluate(() => document.getElementById('embed-dialog').open);
  assert(!stops.some((s) => s.inPreview), `focus entered the preview: ${stops.map((s) => s.id).join(' ')}`);
  assert(!open, 'Escape left the embed dialog open');
  // a joint field's error is an alert; a note (pi/2 read in degrees) a polite status
  await page.fill('#joints .joint:nth-child(1) input[type=text]', 'abc');
  const jointMsg = await page.$eval('#q-msg-0', (m) => ({ role: m.getAttribute('role'), text: m.textContent, hidden: m.hidden }));
  await page.fill('#joints .joint:nth-child(1) input[type=text]', 'pi/2');
  const noteMsg = await page.$eval('#q-msg-0', (m) => ({ role: m.getAttribute('role'), text: m.textContent, hidden: m.hidden }));
  assert(jointMsg.role === 'alert' && !jointMsg.hidden && /abc/.test(jointMsg.text), JSON.stringify(jointMsg));
  assert(noteMsg.role === 'status' && !noteMsg.hidden && /90/.test(noteMsg.text), JSON.stringify(noteMsg));
  // the same note again (a space typed after pi/2) is not written, so not read out, again
  await page.evaluate(() => {
    window.noteWrites = 0;
    new MutationObserver((m) => { window.noteWrites += m.length; }).observe(document.getElementById('q-msg-0'), { childList: true, characterData: true, subtree: true });
  });
  await page.type('#joints .joint:nth-child(1) input[type=text]', ' ');
  const noteAgain = await page.evaluate(() => ({ writes: window.noteWrites, text: document.getElementById('q-msg-0').textContent }));
  assert(noteAgain.writes === 0 && noteAgain.text === noteMsg.text, `the note was rewritten: ${JSON.stringify(noteAgain)}`);
  // an unreachable target, then a bad field: the old status goes
  await page.fill('#ik-x', '50');
  await page.click('#ik-solve');
  await page.waitForFunction(() => document.getElementById('ik-status').textContent.length > 0);
  const before = await page.$eval('#ik-status', (e) => e.textContent);
  await page.fill('#ik-y', 'zz');
  await page.click('#ik-solve');
  const after = await page.evaluate(() => ({ status: document.getElementById('ik-status').textContent, msg: document.getElementById('ik-y-msg').textContent, role: document.getElementById('ik-y-msg').getAttribute('role') }));
  await page.close();
  assert(/reach/i.test(before), `the unreachable solve said ${JSON.stringify(before)}`);
  assert(after.status === '' && /zz/.test(after.msg) && after.role === 'alert', JSON.stringify(after));
  return `${stops.length} Tabs in the dialog, none in the preview; Escape closed it; "${jointMsg.text}" (alert), "${noteMsg.text}" (status); "${before.slice(0, 30)}..." cleared by "${after.msg}"`;
});

await check('a reader with a larger default font (24 px, as the browser setting gives): the page\'s text follows it and nothing spills sideways', async () => {
  const page = await openPage('#robot=puma560', { width: 1280, height: 900 });
  const at = async () => page.evaluate(() => ({
    body: parseFloat(getComputedStyle(document.body).fontSize),
    h2: parseFloat(getComputedStyle(document.querySelector('h2')).fontSize),
    cell: parseFloat(getComputedStyle(document.querySelector('#dh-body input[type=text]')).fontSize),
    wide: document.documentElement.scrollWidth,
  }));
  const normal = await at();
  await page.addStyleTag({ content: 'html { font-size: 24px; }' });
  await settle(page);
  const large = await at();
  await shot(page, '32-font-24px');
  await page.close();
  assert(normal.body === 14 && normal.h2 === 15, `at the default 16 px: ${JSON.stringify(normal)}`);
  assert(large.body === 21 && large.h2 === 22.5 && large.cell > normal.cell && large.h2 > large.body, JSON.stringify(large));
  assert(large.wide <= 1280, `the page is ${large.wide} px wide at 24 px`);
  return `body ${normal.body} -> ${large.body} px, panel titles ${normal.h2} -> ${large.h2} px, DH cells ${normal.cell} -> ${large.cell} px; ${large.wide} px wide`;
});

await finish();
