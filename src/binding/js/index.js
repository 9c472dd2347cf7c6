// The package entry for browsers and bundlers: the wasm-bindgen `--target web` glue (armature.js,
// beside this file) with two guards. Nothing works until the wasm is loaded:
//   await init();                          // fetches armature_bg.wasm beside armature.js
//   await init({ module_or_path: url });   // or from a URL (or bytes, or a WebAssembly.Module)
//   initSync({ module: bytes });           // or synchronously, from bytes or a WebAssembly.Module
// - The load check: every function, constructor and static method throws a plain Error that says
//   to await init() when called before the wasm is loaded (the glue's own failure is "TypeError:
//   Cannot read properties of undefined (reading 'robot_new')"). Methods need no check: there is
//   no object to call them on before a constructor or a static method has run.
// - The freed-object guard (freed.js): a method of a freed object throws a plain Error in JS
//   instead of entering wasm (freed.js says why that matters).
// This file is the hand-written head of the entry: scripts/web-entry.mjs appends one guarded
// export for each function and class of the glue (a local export takes precedence over the same
// name from `export *`), and scripts/build.sh writes the result into www/pkg and www/pkg-extras
// (the pages import them) and so into the npm package's web/ and web-extras/ folders.
import * as generated from './armature.js';
import { guardAllFreed } from './freed.js';

guardAllFreed(generated);

let loaded = false;

/** Throws the load check's Error for `name` (a function, `new Class` or `Class.method`). */
function notLoaded(name) {
  throw new Error(`armature: ${name} was called before the wasm was loaded; \`await init()\` (the package's default export) first, or call initSync`);
}

/** Loads the wasm (the glue's init: fetches armature_bg.wasm beside armature.js unless told where). */
export default async function init(moduleOrPath) {
  const exports = await generated.default(moduleOrPath);
  loaded = true;
  return exports;
}

/** Loads the wasm synchronously from bytes or a WebAssembly.Module (the glue's initSync). */
export function initSync(module) {
  const exports = generated.initSync(module);
  loaded = true;
  return exports;
}

/**
 * `cls` with the load check on its static methods (in place) and on `new` (through a Proxy, so
 * that `instanceof`, the prototype and the statics stay the class's own).
 */
function guardClass(cls, name) {
  for (const key of Object.getOwnPropertyNames(cls)) {
    const d = Object.getOwnPropertyDescriptor(cls, key);
    if (key.startsWith('__') || typeof d.value !== 'function' || !d.writable) continue;
    const f = d.value;
    // every argument passed on (statics are not on a hot path: preset, fromUrdf, ...)
    d.value = function (...args) {
      if (!loaded) notLoaded(`${name}.${key}`);
      return f.apply(this, args);
    };
    // the glue's name and parameter count (Robot.preset.name is 'preset', .length 1)
    Object.defineProperty(d.value, 'name', { value: f.name });
    Object.defineProperty(d.value, 'length', { value: f.length });
    Object.defineProperty(cls, key, d);
  }
  const guarded = new Proxy(cls, {
    construct(target, args, newTarget) {
      if (!loaded) notLoaded(`new ${name}`);
      return Reflect.construct(target, args, newTarget);
    },
  });
  // an object's constructor is the exported class: Robot.preset(...).constructor === Robot
  Object.defineProperty(cls.prototype, 'constructor', { value: guarded, writable: true, configurable: true });
  return guarded;
}

export * from './armature.js';

// The guarded exports, one per function and class of the glue (scripts/web-entry.mjs):
