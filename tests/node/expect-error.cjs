// The shared assertion of the node tests: `fn()` throws a plain JS Error (never a wasm trap, a
// WebAssembly.RuntimeError) whose message starts with the argument's name.
'use strict';
const assert = require('assert');

function assertThrowsNaming(fn, arg, what) {
  let err = null;
  try { fn(); } catch (e) { err = e; }
  assert.ok(err, `${what}: expected an Error naming ${arg}`);
  assert.ok(err instanceof Error, `${what}: threw a non-Error ${err}`);
  assert.ok(!(err instanceof WebAssembly.RuntimeError), `${what}: trapped: ${err.message}`);
  assert.ok(err.message.startsWith(arg), `${what}: message "${err.message}" does not start with "${arg}"`);
}

module.exports = { assertThrowsNaming };
