// The npm package as its users get it: `npm pack` of target/package, installed from the tarball into
// a fresh project in a temporary folder, then used the three ways the README shows:
//   node ESM      import { Robot } from 'armature-kinematics' (and '.../extras')
//   node CommonJS require('armature-kinematics') (and '.../extras')
//   a browser     a page bundled with esbuild (as a user's bundler would), the wasm URL from
//                 'armature-kinematics/wasm', served on a free localhost port and loaded in
//                 headless Chromium (Debian's /usr/bin/chromium driven by playwright-core)
// Each computes the Puma 560's fkine at qz, compared with roboticstoolbox-python's value in
// tests/data/robots.json to 1e-9, and checks that a freed Robot throws "was freed".
// Prints what it checked and exits non-zero on any failure (the temporary folder is then kept).
//
// usage: node tests/package/run.mjs   (after scripts/build.sh package)

import { chromium } from 'playwright-core';
import * as esbuild from 'esbuild';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from '../../scripts/serve.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '../..');
const packageDir = path.join(root, 'target/package');
if (!fs.existsSync(path.join(packageDir, 'package.json'))) {
  console.error('target/package/package.json is missing: run scripts/build.sh package first');
  process.exit(1);
}
const manifest = JSON.parse(fs.readFileSync(path.join(packageDir, 'package.json'), 'utf8'));
const name = manifest.name;

// The expected pose: the Puma 560 at q = 0, from roboticstoolbox-python (nested rows -> column-major).
const robots = JSON.parse(fs.readFileSync(path.join(root, 'tests/data/robots.json'), 'utf8'));
const pumaCase = robots.find((r) => r.robot.name === 'Puma 560').cases.find((c) => c.q.every((x) => x === 0));
const expected = [0, 1, 2, 3].flatMap((j) => pumaCase.T.map((row) => row[j]));

const results = [];
async function check(title, fn) {
  try {
    const detail = await fn();
    results.push(true);
    console.log(`  ok    ${title}${detail ? ` — ${detail}` : ''}`);
  } catch (e) {
    results.push(false);
    console.log(`  FAIL  ${title}\n        ${String(e && e.stack || e).split('\n').slice(0, 3).join('\n        ')}`);
  }
}
function assert(cond, message) {
  if (!cond) throw new Error(message);
}
function assertPose(got, label) {
  assert(Array.isArray(got) && got.length === 16, `${label}: want 16 numbers, got ${JSON.stringify(got)}`);
  const err = Math.max(...got.map((x, i) => Math.abs(x - expected[i])));
  assert(err < 1e-9, `${label}: fkine(qz) differs from roboticstoolbox-python by ${err}`);
  return err;
}
function assertFreed(message, label) {
  assert(/^Error: this Robot was freed/.test(message), `${label}: a freed Robot's fkine gave ${JSON.stringify(message)}`);
}
const run = (cmd, args, cwd) => execFileSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'armature-package-'));
const project = path.join(work, 'project');
console.log(`package ${name}@${manifest.version} from target/package, tested in ${work}`);

let packed;
await check('npm pack: the tarball holds every file the exports name, and only the package folders', () => {
  [packed] = JSON.parse(run('npm', ['pack', packageDir, '--pack-destination', work, '--json', '--silent'], work));
  const files = packed.files.map((f) => f.path);
  const targets = [];
  const walk = (v) => { if (typeof v === 'string') targets.push(v.replace(/^\.\//, '')); else Object.values(v).forEach(walk); };
  walk(manifest.exports);
  targets.push(manifest.main.replace(/^\.\//, ''), manifest.types.replace(/^\.\//, ''));
  const missing = targets.filter((t) => !files.includes(t));
  assert(missing.length === 0, `not in the tarball: ${missing.join(', ')}`);
  const folders = manifest.files.map((f) => f.replace(/\/?$/, '/'));
  const stray = files.filter((f) => !['package.json', 'README.md', 'LICENSE'].includes(f) && !folders.some((d) => f.startsWith(d)));
  assert(files.includes('LICENSE') && files.includes('README.md'), 'no LICENSE or README.md in the tarball');
  assert(stray.length === 0, `outside "files": ${stray.join(', ')}`);
  const wasm = files.filter((f) => f.endsWith('.wasm'));
  assert(wasm.length === 4, `want the four builds' wasm files, got ${wasm.join(', ')}`);
  return `${packed.filename}: ${files.length} files, ${(packed.size / 1024).toFixed(0)} KiB packed`;
});

await check('npm install of the tarball into a fresh project (offline: the package has no dependencies)', () => {
  fs.mkdirSync(project);
  fs.writeFileSync(path.join(project, 'package.json'), JSON.stringify({ name: 'package-test', private: true }, null, 2));
  run('npm', ['install', '--offline', '--no-audit', '--no-fund', path.join(work, packed.filename)], project);
  const installed = JSON.parse(fs.readFileSync(path.join(project, 'node_modules', name, 'package.json'), 'utf8'));
  assert(installed.version === manifest.version, `installed ${installed.version}, packed ${manifest.version}`);
  return `node_modules/${name}@${installed.version}`;
});

// The node scripts print what they computed; the checks here compare it with the expectations.
const nodeScript = (kind) => `
  const out = {};
  for (const [sub, lib] of [['lean', lean], ['extras', extras]]) {
    const puma = lib.Robot.preset('puma560');
    out[sub] = { fkine: Array.from(puma.fkine(puma.configurations().qz)), symbolicFkine: typeof lib.symbolicFkine };
    puma.free();
    try { puma.fkine([0, 0, 0, 0, 0, 0]); out[sub].freed = 'no error'; }
    catch (e) { out[sub].freed = e.constructor.name + ': ' + e.message; }
  }
  out.resolved = [${kind === 'esm' ? `import.meta.resolve('${name}'), import.meta.resolve('${name}/extras')` : `require.resolve('${name}'), require.resolve('${name}/extras')`}];
  console.log(JSON.stringify(out));
`;
function checkNodeResult(out, entry) {
  const lean = assertPose(out.lean.fkine, `${name}`);
  const extras = assertPose(out.extras.fkine, `${name}/extras`);
  assertFreed(out.lean.freed, name);
  assertFreed(out.extras.freed, `${name}/extras`);
  assert(out.lean.symbolicFkine === 'undefined' && out.extras.symbolicFkine === 'function',
    `symbolicFkine should be only in extras: lean ${out.lean.symbolicFkine}, extras ${out.extras.symbolicFkine}`);
  const want = [`/node_modules/${name}/node/${entry}`, `/node_modules/${name}/node-extras/${entry}`];
  assert(out.resolved.every((r, i) => r.endsWith(want[i])), `resolved to ${out.resolved.join(', ')}, want .../node/${entry}`);
  return `fkine(qz) within ${Math.max(lean, extras).toExponential(1)}, freed Robot throws, entries ${want.map((w) => w.split(`${name}/`)[1]).join(' and ')}`;
}

await check(`node ESM: import { Robot } from '${name}' and '${name}/extras'`, () => {
  fs.writeFileSync(path.join(project, 'esm.mjs'),
    `import * as lean from '${name}';\nimport * as extras from '${name}/extras';\n${nodeScript('esm')}`);
  const said = checkNodeResult(JSON.parse(run(process.execPath, ['esm.mjs'], project)), 'index.mjs');
  // code written for the browser entry runs under node too: a default init that does nothing
  fs.writeFileSync(path.join(project, 'browser-style.mjs'),
    `import init, { Robot } from '${name}';\nimport initExtras from '${name}/extras';\nawait init(); await initExtras({ module_or_path: 'ignored' });\nconsole.log(JSON.stringify(Array.from(Robot.preset('puma560').fkine([0, 0, 0, 0, 0, 0]))));`);
  assertPose(JSON.parse(run(process.execPath, ['browser-style.mjs'], project)), `${name} after await init()`);
  return `${said}; import init ... await init() runs too`;
});

await check(`node CommonJS: require('${name}') and require('${name}/extras')`, () => {
  fs.writeFileSync(path.join(project, 'cjs.cjs'),
    `'use strict';\nconst lean = require('${name}');\nconst extras = require('${name}/extras');\n${nodeScript('cjs')}`);
  return checkNodeResult(JSON.parse(run(process.execPath, ['cjs.cjs'], project)), 'index.cjs');
});

// Code a user writes against the generated types, type-checked by tsc --strict as their editor
// would: right calls pass, wrong ones (each marked @ts-expect-error) must fail, in node (ESM and
// CommonJS, nodenext) and for a bundler (with the ./wasm subpath's types).
await check('TypeScript (tsc --strict, nodenext and bundler resolution) accepts the README\'s calls and refuses wrong ones', () => {
  const dir = path.join(project, 'ts');
  fs.mkdirSync(dir);
  const uses = (lib) => `
const puma = ${lib}.Robot.preset('puma560');
const T: Float64Array = puma.fkine([0, 0, 0, 0, 0, 0]);
const J: Float64Array = puma.jacob0([0, 0, 0, 0, 0, 0], new Float64Array(36));
const report = puma.ikine(T, { q0: [0, 0.1, 0, 0, 0.2, 0], mask: [1, 1, 1, 0, 0, 0], maxRestarts: 3 });
const ok: boolean = report.success;
const status: 'reached' | 'unreachable' | 'outsideLimits' | 'timeBudgetExhausted' | 'attemptsExhausted' = report.status;
const branches: string[] = puma.ikineAll(T, { q0: [0, 0, 0, 0, 0, 0] }).map((s) => s.branch);
const qn: Float64Array | undefined = puma.configurations().qn;
const angles: Float64Array = ${lib}.matrixToEulerInfo('ZYX', ${lib}.rotX(0.3)).angles;
// @ts-expect-error: q is numbers, not a string
puma.fkine('abc');
// @ts-expect-error: an unknown method
puma.ikine(T, { method: 'newton' });
// @ts-expect-error: an unknown option
puma.ikine(T, { maxRestart: 3 });
// @ts-expect-error: dof is read-only
puma.dof = 3;
export const seen = [J, ok, status, branches, qn, angles];
`;
  fs.writeFileSync(path.join(dir, 'esm.mts'), `import init, { Robot, matrixToEulerInfo, rotX } from '${name}';
import * as extras from '${name}/extras';
await init();
const lean = { Robot, matrixToEulerInfo, rotX };
${uses('lean')}
const psi: number | undefined = extras.Robot.preset('iiwa14').armAngle([0.1, 0.5, 0, -1, 0, 1, 0]);
export const more = [psi];
`);
  fs.writeFileSync(path.join(dir, 'cjs.cts'), `import lib = require('${name}');
${uses('lib')}
`);
  fs.writeFileSync(path.join(dir, 'bundler.ts'), `import init, * as lib from '${name}';
import wasmUrl from '${name}/wasm';
import extrasWasmUrl from '${name}/extras/wasm';
const url: string = wasmUrl + extrasWasmUrl;
await init({ module_or_path: new URL(wasmUrl, import.meta.url) });
${uses('lib')}
export const u = url;
`);
  const options = { strict: true, noEmit: true, target: 'es2022', lib: ['esnext', 'dom'], types: [] };
  fs.writeFileSync(path.join(dir, 'tsconfig.node.json'), JSON.stringify({ compilerOptions: { ...options, module: 'nodenext', moduleResolution: 'nodenext' }, files: ['esm.mts', 'cjs.cts'] }));
  fs.writeFileSync(path.join(dir, 'tsconfig.bundler.json'), JSON.stringify({ compilerOptions: { ...options, module: 'esnext', moduleResolution: 'bundler' }, files: ['bundler.ts'] }));
  const tsc = path.join(root, 'node_modules/typescript/bin/tsc');
  for (const config of ['tsconfig.node.json', 'tsconfig.bundler.json']) {
    try { run(process.execPath, [tsc, '-p', config], dir); } catch (e) { throw new Error(`tsc -p ${config}:\n${e.stdout}${e.stderr}`); }
  }
  return `${run(process.execPath, [tsc, '--version'], dir).trim()}: esm.mts, cjs.cts (nodenext), bundler.ts (bundler), 4 wrong calls refused in each`;
});

// A page as a user would write it, bundled by esbuild, with each wasm file's URL from the package.
const pageDir = path.join(project, 'page');
const distDir = path.join(pageDir, 'dist');
await check(`esbuild bundles a page that imports '${name}' and '${name}/extras' (wasm via --loader:.wasm=file)`, async () => {
  fs.mkdirSync(pageDir);
  fs.writeFileSync(path.join(pageDir, 'main.js'), `
import init, { Robot } from '${name}';
import wasmUrl from '${name}/wasm';
import initExtras, * as extras from '${name}/extras';
import extrasWasmUrl from '${name}/extras/wasm';

// a course author's first slip: using the library before loading it
try { Robot.preset('puma560'); document.getElementById('before').textContent = 'no error'; }
catch (e) { document.getElementById('before').textContent = e.constructor.name + ': ' + e.message; }
await init({ module_or_path: new URL(wasmUrl, import.meta.url) });
await initExtras({ module_or_path: new URL(extrasWasmUrl, import.meta.url) });
for (const [id, lib] of [['lean', { Robot }], ['extras', extras]]) {
  const puma = lib.Robot.preset('puma560');
  const T = puma.fkine(puma.configurations().qz);
  document.getElementById(id).textContent = Array.from(T).join(' ');
  puma.free();
  let freed = 'no error';
  try { puma.fkine([0, 0, 0, 0, 0, 0]); } catch (e) { freed = e.constructor.name + ': ' + e.message; }
  document.getElementById(id + '-freed').textContent = freed;
}
document.body.dataset.ready = 'true';
`);
  const result = await esbuild.build({
    absWorkingDir: project, entryPoints: ['page/main.js'], bundle: true, format: 'esm', platform: 'browser',
    loader: { '.wasm': 'file' }, outdir: distDir, logLevel: 'silent',
  });
  assert(result.errors.length === 0 && result.warnings.length === 0,
    `esbuild: ${[...result.errors, ...result.warnings].map((m) => m.text).join('; ')}`);
  // the page beside dist/, not in it (the README's layout: the wasm URL resolved against the script)
  fs.writeFileSync(path.join(pageDir, 'index.html'), `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>${name} from a bundle</title><link rel="icon" href="data:,">
<script type="module" src="dist/main.js"></script></head>
<body><h1>Puma 560, fkine(qz), column-major</h1>
<p>before init: <output id="before"></output></p>
<p>lean: <output id="lean"></output></p><p>freed: <output id="lean-freed"></output></p>
<p>extras: <output id="extras"></output></p><p>freed: <output id="extras-freed"></output></p></body></html>
`);
  const out = fs.readdirSync(distDir);
  assert(out.filter((f) => f.endsWith('.wasm')).length === 2, `want two wasm files beside the bundle, got ${out.join(', ')}`);
  return out.join(', ');
});

await check('the bundled page in headless Chromium: a call before init says to await init(), then the Puma\'s fkine(qz) is shown and a freed Robot throws, no console errors', async () => {
  const server = await serve(pageDir, 0); // port 0: the system picks a free one
  const browser = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  try {
    const page = await browser.newPage();
    const problems = [];
    page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') problems.push(`console ${m.type()}: ${m.text()}`); });
    page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
    await page.goto(`http://127.0.0.1:${server.address().port}/`);
    await page.waitForSelector('body[data-ready=true]', { timeout: 20000 }).catch(() => {
      throw new Error(`the page did not finish: ${problems.join('; ') || 'no console output'}`);
    });
    const shown = await page.evaluate(() => Object.fromEntries(['before', 'lean', 'lean-freed', 'extras', 'extras-freed']
      .map((id) => [id, document.getElementById(id).textContent])));
    const errs = ['lean', 'extras'].map((id) => assertPose(shown[id].split(' ').map(Number), `page ${id}`));
    assertFreed(shown['lean-freed'], 'page lean');
    assertFreed(shown['extras-freed'], 'page extras');
    assert(shown.before.startsWith('Error: armature: Robot.preset was called before the wasm was loaded; `await init()`'),
      `Robot.preset before init said ${JSON.stringify(shown.before)}`);
    assert(problems.length === 0, problems.join('; '));
    return `before init "${shown.before.slice(0, 60)}..."; shown fkine within ${Math.max(...errs).toExponential(1)}; "${shown['lean-freed'].slice(0, 32)}..."`;
  } finally {
    await browser.close();
    server.close();
  }
});

const passed = results.filter(Boolean).length;
console.log(`\npackage: ${passed} of ${results.length} checks passed`);
if (passed === results.length) fs.rmSync(work, { recursive: true, force: true });
else console.log(`kept ${work} for a look`);
process.exit(passed === results.length ? 0 : 1);
