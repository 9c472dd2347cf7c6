// The package entry for node's require(): the wasm-bindgen `--target nodejs` glue (armature.cjs,
// beside this file; it loads the wasm synchronously, so there is no init) with the freed-object
// guard applied. scripts/build.sh copies this file into the npm package's node/ and node-extras/
// folders, beside the glue, index.mjs and freed.cjs (freed.js turned into CommonJS by esbuild).
'use strict';
const { guardAllFreed } = require('./freed.cjs');

// Written as a plain re-export, so that node's ESM loader can see the names (index.mjs).
module.exports = require('./armature.cjs');

// Before require() returns: a method of a freed object throws a plain Error in JS instead of
// entering wasm (freed.js says why that matters).
guardAllFreed(module.exports);
