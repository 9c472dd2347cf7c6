// The package's web entry (web/index.js: browsers and bundlers) before and after the wasm is
// loaded, in node (which can import it: the glue only fetches when init() is given no bytes).
// Before init, every export the glue has (each function, each constructor, each static method)
// throws a plain Error that names it and says to await init(), 5000 times each; nothing enters
// wasm. Then initSync/init load the wasm and the same names work: the Puma 560's fkine(qz)
// against roboticstoolbox-python's value (tests/data/robots.json), instanceof, statics, the
// freed-object guard.
// usage: node tests/node/web-entry.test.mjs target/package/web   (or .../web-extras)
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const dir = path.resolve(process.argv[2] ?? path.join(here, '../../target/package/web'));
const entry = await import(pathToFileURL(path.join(dir, 'index.js')).href);
const glue = await import(pathToFileURL(path.join(dir, 'armature.js')).href);

// what the glue exports, read independently of scripts/web-entry.mjs: its module namespace
const isClass = (v) => typeof v === 'function' && /^class\b/.test(Function.prototype.toString.call(v));
const names = Object.keys(glue).filter((k) => k !== 'default' && k !== 'initSync');
const calls = [];
for (const name of names) {
  const v = glue[name];
  assert.equal(typeof entry[name], 'function', `the web entry lacks ${name}`);
  if (isClass(v)) {
    if (/\bconstructor\(/.test(Function.prototype.toString.call(v))) calls.push([`new ${name}`, () => new entry[name]()]);
    for (const key of Object.getOwnPropertyNames(v)) {
      if (typeof v[key] === 'function' && !key.startsWith('__')) calls.push([`${name}.${key}`, () => entry[name][key]()]);
    }
  } else {
    calls.push([name, () => entry[name]()]);
  }
}
assert.ok(calls.length > 40, `only ${calls.length} calls found in the glue`);
for (const [label, call] of calls) {
  for (let k = 0; k < 5000; k++) {
    let thrown;
    try { call(); } catch (e) { thrown = e; }
    assert.ok(thrown instanceof Error && !(thrown instanceof TypeError), `${label} before init: ${thrown}`);
    assert.equal(thrown.message.startsWith(`armature: ${label} was called before the wasm was loaded; \`await init()\``), true, `${label} before init said: ${thrown.message}`);
  }
}

// loaded from bytes, as a page without fetch would (initSync), or as the README's init does
const bytes = fs.readFileSync(path.join(dir, 'armature_bg.wasm'));
if (process.argv.includes('--async')) await entry.default({ module_or_path: bytes });
else entry.initSync({ module: bytes });

const robots = JSON.parse(fs.readFileSync(path.join(here, '../data/robots.json'), 'utf8'));
const pumaCase = robots.find((r) => r.robot.name === 'Puma 560').cases.find((c) => c.q.every((x) => x === 0));
const expected = [0, 1, 2, 3].flatMap((j) => pumaCase.T.map((row) => row[j]));
const puma = entry.Robot.preset('puma560');
assert.ok(puma instanceof entry.Robot && puma instanceof glue.Robot, 'a preset is an instance of the exported Robot');
assert.ok(puma.constructor === entry.Robot && entry.Robot.prototype.constructor === entry.Robot, 'its constructor is the exported Robot');
assert.ok(entry.Robot.preset.name === 'preset' && entry.Robot.preset.length === 1, `a guarded static keeps its name and length (${entry.Robot.preset.name}, ${entry.Robot.preset.length})`);
const T = puma.fkine(puma.configurations().qz);
const err = Math.max(...Array.from(T, (x, i) => Math.abs(x - expected[i])));
assert.ok(err < 1e-9, `fkine(qz) differs from roboticstoolbox-python by ${err}`);
const built = new entry.Robot(puma.description());
assert.ok(built instanceof entry.Robot && built.dof === 6, 'new Robot(description) after init');
assert.ok(Math.abs(entry.rotX(Math.PI / 2)[4]) < 1e-15 && entry.rotX(Math.PI / 2)[5] === 1 && entry.eulerSequences().length === 24, 'functions after init');
assert.ok(entry.Robot.presets().includes('puma560'), 'a static after init');
// a static's second argument reaches the glue: the tip chosen, not the default leaf
const urdf = '<robot name="r"><link name="a"/><link name="b"/><link name="c"/>'
  + '<joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1"/></joint>'
  + '<joint name="j2" type="revolute"><parent link="b"/><child link="c"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1"/></joint></robot>';
assert.equal(entry.Robot.fromUrdf(urdf).dof, 2, 'fromUrdf to the leaf');
assert.equal(entry.Robot.fromUrdf(urdf, { tip: 'b' }).dof, 1, 'fromUrdf(text, { tip }) passes its options on');
puma.free();
assert.throws(() => puma.fkine([0, 0, 0, 0, 0, 0]), /this Robot was freed/);
console.log(`web entry ${path.relative(process.cwd(), dir)}: ${calls.length} functions, constructors and statics throw the load Error before init (5000 times each); after ${process.argv.includes('--async') ? 'init' : 'initSync'} they work (fkine(qz) within ${err.toExponential(1)})`);
