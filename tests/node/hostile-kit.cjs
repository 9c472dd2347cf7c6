// What the hostile-input tests share: the repetition that sends one hostile input many times and
// then checks that the object and the module still work, and the hostile values themselves.
'use strict';
const assert = require('assert');

/**
 * `hostile(what, arg, fn)`: `fn` throws a plain Error (never a wasm trap) whose message starts with
 * `arg`, `reps` times; `answers(what, fn, check)`: `fn` gives an answer `check` accepts, `reps`
 * times. After each, `stillWorks(what)` checks the same objects and the module against an
 * independent computation. `cases()` counts them (and what `tally()` adds: other checks).
 */
function hostileKit({ reps, stillWorks }) {
  let cases = 0;
  function hostile(what, arg, fn) {
    let last = null;
    for (let i = 0; i < reps; i++) {
      let err = null;
      try { fn(); } catch (e) { err = e; }
      assert.ok(err, `${what}: no error (rep ${i})`);
      assert.ok(err instanceof Error && !(err instanceof WebAssembly.RuntimeError), `${what}: ${err && err.constructor && err.constructor.name}: ${err && err.message}`);
      assert.ok(err.message.startsWith(arg), `${what}: "${err.message}" does not name ${arg}`);
      last = err.message;
    }
    stillWorks(what);
    cases++;
    if (process.env.VERBOSE) console.log(`  ${what}: ${last}`);
  }
  function answers(what, fn, check) {
    for (let i = 0; i < reps; i++) assert.ok(check(fn()), `${what}: wrong answer (rep ${i})`);
    stillWorks(what);
    cases++;
  }
  return { hostile, answers, tally: () => { cases++; }, cases: () => cases };
}

/** A Float64Array of `n` whose buffer was transferred (as postMessage with a transfer list does). */
function detachedF64(n) { const a = new Float64Array(n); structuredClone(a.buffer, { transfer: [a.buffer] }); return a; }
/** A copy of `values` whose element `index` is a getter. */
function withGetter(values, index, get) { const a = values.slice(); Object.defineProperty(a, index, { get, enumerable: true }); return a; }
/** A Proxy whose reads, key listing and descriptors throw. */
const throwingProxy = (target) => new Proxy(target, { get() { throw new Error('boom from a get trap'); }, ownKeys() { throw new Error('boom from ownKeys'); }, getOwnPropertyDescriptor() { throw new Error('boom from a descriptor trap'); } });
/** A revoked Proxy of `target` (every operation on it throws). */
const revoked = (target) => { const p = Proxy.revocable(target, {}); p.revoke(); return p.proxy; };
/** An object whose conversion to a number or string throws. */
const valueOfThrows = { valueOf() { throw new Error('boom from valueOf'); }, toString() { throw new Error('boom from toString'); } };
/** A copy of `o` that refers to itself. */
const cyclic = (o) => { const c = { ...o }; c.self = c; return c; };

/** Wrong result targets for a result of `n` numbers (each must give an Error naming `out`). */
function hostileTargets(n) {
  return [
    ['plain Array', new Array(n).fill(0)],
    ['Float32Array', new Float32Array(n)],
    ['short Float64Array', new Float64Array(n - 1)],
    ['detached Float64Array', detachedF64(n)],
    ['BigInt64Array', new BigInt64Array(n)],
    ['Proxy that throws', throwingProxy(new Float64Array(n))],
  ];
}

module.exports = { hostileKit, hostileTargets, detachedF64, withGetter, throwingProxy, revoked, valueOfThrows, cyclic };
