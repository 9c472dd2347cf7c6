// The package entry for browsers and bundlers: the wasm-bindgen `--target web` glue (armature.js,
// beside this file) with the freed-object guard applied. scripts/build.sh copies this file, index.d.ts
// and freed.js beside the generated glue: into www/pkg and www/pkg-extras (the pages import them) and
// into the npm package's web/ and web-extras/ folders. Nothing works until the wasm is loaded:
//   await init();                          // fetches armature_bg.wasm beside armature.js
//   await init({ module_or_path: url });   // or from a URL (or bytes, or a WebAssembly.Module)
import * as generated from './armature.js';
import { guardAllFreed } from './freed.js';

// Before anyone gets the classes: a method of a freed object throws a plain Error in JS instead of
// entering wasm (freed.js says why that matters).
guardAllFreed(generated);

export * from './armature.js';
export { default } from './armature.js';
