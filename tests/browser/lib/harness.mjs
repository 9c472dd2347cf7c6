// The browser tests' shared harness: serve www/, launch Debian's Chromium through playwright-core
// (never a downloaded browser), named checks with pass / fail / skip, screenshots, and the colour
// maths the contrast checks need (WCAG 2 relative luminance). Lives under lib/ so that the test
// script, which runs every tests/browser/*.mjs, does not run it as a test.

import { chromium } from 'playwright-core';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from '../../../scripts/serve.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
export const root = path.resolve(here, '../../..');
export const shots = path.join(root, 'tests/browser/screenshots');

export async function startHarness() {
  fs.mkdirSync(shots, { recursive: true });
  if (!fs.existsSync(path.join(root, 'www/pkg/index.js'))) {
    console.error('www/pkg/index.js is missing: run scripts/build.sh web first');
    process.exit(1);
  }
  const port = 8000 + Math.floor(Math.random() * 900) + 100;
  const server = await serve(path.join(root, 'www'), port);
  const base = `http://127.0.0.1:${port}/`;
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

  /** Records a page's console errors and warnings, except those matching one of `allowed` (regular expressions a test expects, such as a 404 it asked for). */
  function watch(page, label, allowed = []) {
    page.on('console', (m) => {
      if (m.type() !== 'error' && m.type() !== 'warning') return;
      if (allowed.some((re) => re.test(m.text()))) return;
      consoleProblems.push(`${label}: console ${m.type()}: ${m.text()}`);
    });
    page.on('pageerror', (e) => consoleProblems.push(`${label}: page error: ${e.message}`));
  }

  /** A page of the app at `url` (relative to www/), ready and drawn; `allowConsole`: console messages the test expects (regular expressions). */
  async function openPage(url = '', viewport = { width: 1280, height: 900 }, { allowConsole = [] } = {}) {
    const page = await browser.newPage({ viewport, deviceScaleFactor: 2 });
    watch(page, url || '/', allowConsole);
    await page.goto(base + url);
    await page.waitForSelector('body[data-ready=true]', { timeout: 10000 });
    await settle(page);
    return page;
  }

  /**
   * A course page (served at `name`, same origin) that holds `body` (HTML), for loading embeds
   * inside iframes of given sizes.
   */
  async function openHost(body, viewport = { width: 1280, height: 900 }, name = 'course-page.html') {
    const page = await browser.newPage({ viewport, deviceScaleFactor: 1 });
    watch(page, name);
    await page.route(base + name, (r) => r.fulfill({ contentType: 'text/html; charset=utf-8', body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>course page</title></head><body style="margin:0; font: 16px sans-serif">${body}</body></html>` }));
    await page.goto(base + name);
    return page;
  }

  async function finish() {
    await check('no console errors or warnings on any page', async () => {
      if (consoleProblems.length) throw new Error(consoleProblems.join('\n'));
    });
    await browser.close();
    server.close();
    const failed = results.filter((r) => !r.ok);
    console.log(`screenshots in ${path.relative(process.cwd(), shots) || shots}`);
    console.log(`\n${results.length - failed.length} of ${results.length} browser checks passed${failed.length ? `, ${failed.length} FAILED` : ''}`);
    process.exit(failed.length ? 1 : 0);
  }

  return { base, browser, check, openPage, openHost, finish };
}

export function assert(cond, message) {
  if (!cond) throw new Error(message);
}

/** Waits for two animation frames (the page renders on requestAnimationFrame). */
export const settle = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

/** A screenshot into screenshots/; a `clip` is in page coordinates (as clipOf gives). */
export const shot = (page, name, opts = {}) => page.screenshot({ path: path.join(shots, `${name}.png`), ...(opts.clip ? { fullPage: true } : {}), ...opts });

/** The bounding box of `selector` on `page` as a screenshot clip (page coordinates). */
/** Where the IK target (app.targetPoint()) is drawn on the screen: page coordinates [x, y] of the view's canvas. */
export const targetOnScreen = (page) => page.evaluate(async () => {
  const { projector } = await import('./js/camera.js');
  const c = document.getElementById('canvas').getBoundingClientRect();
  const s = projector(window.__armature.cam, c.width, c.height).project(window.__armature.targetPoint());
  return [s[0] + c.x, s[1] + c.y];
});

export const clipOf = (page, selector) => page.$eval(selector, (e) => { const r = e.getBoundingClientRect(); return { x: r.x + scrollX, y: r.y + scrollY, width: r.width, height: r.height }; });

/** [r, g, b] of a CSS colour "rgb(r, g, b)" / "rgba(...)" / "#rrggbb". */
export function rgbOf(css) {
  const hex = /^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(css.trim());
  if (hex) return hex.slice(1).map((h) => parseInt(h, 16));
  const m = /rgba?\(([^)]+)\)/.exec(css);
  if (!m) throw new Error(`not a colour: ${css}`);
  return m[1].split(/[\s,/]+/).filter(Boolean).slice(0, 3).map(Number);
}

/** WCAG 2 contrast ratio of two CSS colours. */
export function contrast(a, b) {
  const lum = (c) => {
    const [r, g, bl] = rgbOf(c).map((v) => v / 255).map((v) => (v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4));
    return 0.2126 * r + 0.7152 * g + 0.0722 * bl;
  };
  const [x, y] = [lum(a), lum(b)];
  return (Math.max(x, y) + 0.05) / (Math.min(x, y) + 0.05);
}
