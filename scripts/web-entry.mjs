// Writes a web entry (index.js) beside the wasm-bindgen `--target web` glue: the hand-written head
// src/binding/js/index.js, then one guarded export for each function and each class the glue
// exports, read from its text (wasm-bindgen is pinned exactly, so its output's form is fixed):
//   export function rotX(theta) { loaded || notLoaded('rotX'); return generated.rotX(theta); }
//   export const Robot = guardClass(generated.Robot, 'Robot');
// Each function keeps the glue's own parameters (no rest arguments on the hot path). A glue whose
// exports this does not recognise stops the build, so that none goes out unguarded.
//
// usage: node scripts/web-entry.mjs OUT_DIR   (OUT_DIR holds armature.js; index.js is written there)
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const out = process.argv[2];
if (!out) throw new Error('usage: node scripts/web-entry.mjs OUT_DIR');
const glue = fs.readFileSync(path.join(out, 'armature.js'), 'utf8');
const head = fs.readFileSync(path.join(root, 'src/binding/js/index.js'), 'utf8');

const lines = [];
const seen = new Set();
for (const line of glue.split('\n')) {
  if (!line.startsWith('export ')) continue;
  let m;
  if ((m = /^export function (\w+)\(([\w, ]*)\) \{$/.exec(line))) {
    const [, name, params] = m;
    lines.push(`export function ${name}(${params}) { loaded || notLoaded('${name}'); return generated.${name}(${params}); }`);
  } else if ((m = /^export class (\w+) \{$/.exec(line))) {
    lines.push(`export const ${m[1]} = guardClass(generated.${m[1]}, '${m[1]}');`);
  } else if (line === 'export { initSync, __wbg_init as default };') {
    continue; // the head's own init and initSync
  } else {
    throw new Error(`${out}/armature.js: an export scripts/web-entry.mjs does not know: ${line}`);
  }
  seen.add(m[1]);
}
if (seen.size === 0) throw new Error(`${out}/armature.js: no exports found`);
fs.writeFileSync(path.join(out, 'index.js'), `// Made by scripts/web-entry.mjs from src/binding/js/index.js and armature.js: edit those.\n${head}${lines.join('\n')}\n`);
console.log(`${out}/index.js: ${seen.size} guarded exports`);
