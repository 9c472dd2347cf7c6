// Hostile input through the real package: every input below is sent 10 000 times, then the same
// object and the module are used again and checked against an independent plain-JS chain.
//
// Before this, a JS exception thrown while a call was inside wasm (a BigInt64Array as q, a Proxy or
// getter that throws, a detached buffer) leaked ~416 B of wasm-bindgen's shadow stack per call,
// and after ~2 520 calls every call of every object trapped; the Robot itself stayed borrowed
// ("recursive use of an object detected"). 10 000 repetitions are well past that point.
//
// Also: results own their memory (no shared pool), and `out` targets.
// usage: node tests/node/hostile.test.cjs path/to/package/node/entry.cjs
'use strict';
const assert = require('assert');
const path = require('path');
const { PlainDH } = require('../../bench/dh_plain.cjs');
const { hostileKit, hostileTargets, detachedF64, withGetter, throwingProxy, revoked, valueOfThrows } = require('./hostile-kit.cjs');

const pkg = require(path.resolve(process.argv[2]));
const { Robot } = pkg;
const REPS = Number(process.env.HOSTILE_REPS || 10000);

const maxdiff = (a, b) => { assert.strictEqual(a.length, b.length); let m = 0; for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i])); return m; };

const puma = Robot.preset('puma560');
const plain = new PlainDH(puma.description());
const qn = [0, Math.PI / 4, Math.PI, 0, Math.PI / 4, 0];
function plainPose(q) { const o = new Float64Array(16); plain.fkine(q, o); return o; }

/** The same robot and the module still answer, correctly. */
function stillWorks(what) {
  const q = [0.3, -0.2, 0.5, 0.1, 0.7, -0.4];
  assert.ok(maxdiff(puma.fkine(q), plainPose(q)) < 1e-12, `${what}: the robot answers wrongly afterwards`);
  const fresh = Robot.preset('panda');
  assert.strictEqual(fresh.fkine(new Float64Array(7)).length, 16, `${what}: the module no longer makes robots`);
  fresh.free();
  const R = pkg.eulerToMatrix('ZYX', [0.1, 0.2, 0.3]);
  assert.ok(Math.abs(R[0] - Math.cos(0.1) * Math.cos(0.2)) < 1e-15, `${what}: module functions answer wrongly`);
}

const { hostile, answers, cases } = hostileKit({ reps: REPS, stillWorks });
const T0 = puma.fkine(qn);
const T0rows = [0, 1, 2, 3].map((i) => [0, 1, 2, 3].map((j) => T0[4 * j + i]));

// URDF text and options (Robot.fromUrdf): a string is read only after its length is checked
{
  const urdf = '<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>';
  const huge = ' '.repeat(100 * 1024 * 1024);
  for (const [what, arg, make] of [
    ['a 100 MB string as URDF', 'urdf', () => [huge]],
    ['a BigInt as URDF', 'urdf', () => [10n]],
    ['a Symbol as URDF', 'urdf', () => [Symbol('u')]],
    ['a String object as URDF', 'urdf', () => [new String(urdf)]],
    ['a Proxy as URDF', 'urdf', () => [throwingProxy({})]],
    ['a Proxy as URDF options', 'options', () => [urdf, throwingProxy({ tip: 'b' })]],
    ['a revoked Proxy as URDF options', 'options', () => [urdf, revoked({})]],
    ['a throwing getter in URDF options', 'options', () => [urdf, Object.defineProperty({}, 'tip', { get() { throw new Error('boom'); }, enumerable: true })]],
    ['a tip that is a BigInt', 'options', () => [urdf, { tip: 1n }]],
    ['a tip that is a number', 'options.tip', () => [urdf, { tip: 7 }]],
    ['a tip that is not a link', 'options.tip', () => [urdf, { tip: 'c'.repeat(100000) }]],
    ['a truncated URDF', 'urdf', () => [urdf.slice(0, 100)]],
    ['elements nested 100 000 deep', 'urdf', () => ['<robot>' + '<a>'.repeat(100000)]],
  ]) {
    const args = make();
    hostile(what, arg, () => Robot.fromUrdf(...args));
  }
  // a getter in the options that calls back into the library while they are read
  const reentrant = { get tip() { return Robot.fromUrdf(urdf).jointNames()[0] === 'j' ? 'b' : 'x'; } };
  answers('a getter in URDF options that calls fromUrdf', () => { const r = Robot.fromUrdf(urdf, reentrant); const d = r.dof; r.free(); return d; }, (d) => d === 1);
  const r = Robot.fromUrdf(urdf);
  const T = r.fkine([Math.PI / 2]);
  assert.ok(Math.abs(T[1] - 1) < 1e-15 && Math.abs(T[4] + 1) < 1e-15, 'a URDF robot still answers');
  r.free();
}

// ikineAll's options object ({ q0, free }) on a 7-joint arm
{
  const panda = Robot.preset('panda');
  const q7 = [0.3, -0.4, 0.2, -1.6, 0.5, 1.4, 0.2];
  const T7 = panda.fkine(q7);
  for (const [what, arg, options] of [
    ['a Proxy as ikineAll options', 'options', throwingProxy({ free: 0.2 })],
    ['a throwing getter in ikineAll options', 'options', Object.defineProperty({}, 'free', { get() { throw new Error('boom'); }, enumerable: true })],
    ['free as a BigInt', 'options', { free: 2n }],
    ['free as NaN', 'options.free', { free: NaN }],
    ['q0 of the wrong length', 'options.q0', { free: 0.2, q0: [1, 2, 3] }],
    ['a revoked Proxy as ikineAll options', 'q', revoked({ free: 0.2 })],
  ]) {
    hostile(what, arg, () => panda.ikineAll(T7, options));
  }
  answers('ikineAll with a free value after the hostile options', () => panda.ikineAll(T7, { free: 0.2 }), (sols) => sols.length > 0 && sols.every((s) => maxdiff(panda.fkine(s.q), T7) < 1e-9));
  panda.free();
}

// joint values
for (const [what, make] of [
  ['BigInt64Array as q', () => new BigInt64Array(6)],
  ['BigUint64Array as q', () => new BigUint64Array(6)],
  ['detached Float64Array as q', () => detachedF64(6)],
  ['Proxy whose get throws as q', () => throwingProxy([0, 0, 0, 0, 0, 0])],
  ['revoked Proxy as q', () => revoked([0, 0, 0, 0, 0, 0])],
  ['getter that throws in q', () => withGetter(qn, 2, () => { throw new Error('boom from a getter'); })],
  ['getter returning a Symbol in q', () => withGetter(qn, 1, () => Symbol('s'))],
  ['object whose valueOf throws in q', () => withGetter(qn, 4, () => valueOfThrows)],
  ['BigInt in q', () => [0, 0, 1n, 0, 0, 0]],
  ['DataView as q', () => new DataView(new ArrayBuffer(48))],
]) {
  const q = make();
  for (const m of ['fkine', 'fkineAll', 'jacob0', 'jacobe', 'linkTransforms', 'manipulability', 'singularity', 'withinLimits', 'state']) {
    hostile(`${what} (${m})`, 'q', () => puma[m](q));
  }
}

// a getter that calls the same robot while its argument is read: a correct answer, no wedging
{
  class Sly extends Float64Array { get length() { throw new Error('boom'); } set() { throw new Error('boom'); } subarray() { throw new Error('boom'); } static get [Symbol.species]() { throw new Error('boom'); } }
  const zero = plainPose([0, 0, 0, 0, 0, 0]);
  answers('Float64Array subclass with throwing length, set, subarray and species as q', () => puma.fkine(new Sly(6)), (T) => maxdiff(T, zero) < 1e-12);
  const out = new Sly(16);
  answers('the same subclass as out', () => puma.fkine(new Sly(6), out), (T) => T === out && maxdiff(Float64Array.from(out), zero) < 1e-12);
  hostile('the same subclass as ikineAllInto out', 'out', () => puma.ikineAllInto(T0, undefined, new Sly(96)));
  const q = withGetter(qn, 3, () => { puma.fkine(qn); puma.jacob0(qn); return 0.25; });
  const want = plainPose([qn[0], qn[1], qn[2], 0.25, qn[4], qn[5]]);
  answers('getter that calls the same robot (fkine)', () => puma.fkine(q), (T) => maxdiff(T, want) < 1e-12);
  const opts = { get q0() { puma.ikine(T0, { maxRestarts: 0 }); return qn; } };
  answers('options getter that calls the same robot (ikine)', () => puma.ikine(T0, opts), (r) => r.success && maxdiff(plainPose(r.q), T0) < 1e-9);
}

// poses and matrices
hostile('BigInt64Array as T', 'T', () => puma.ikine(new BigInt64Array(16)));
hostile('nested rows with a throwing getter as T', 'T', () => puma.ikine([T0rows[0], T0rows[1], withGetter(T0rows[2], 0, () => { throw new Error('boom'); }), T0rows[3]]));
hostile('Proxy that throws as T', 'T', () => puma.ikineAll(throwingProxy([])));
hostile('detached Float64Array as T', 'T', () => puma.ikineAllInto(detachedF64(16)));
hostile('Proxy that throws as R', 'R', () => pkg.matrixToEuler('ZYX', throwingProxy([])));
hostile('BigInt64Array as angles', 'angles', () => pkg.eulerToMatrix('ZYX', new BigInt64Array(3)));
hostile('Proxy that throws as transforms', 'transforms', () => pkg.compose(throwingProxy([])));

// number arguments are never coerced
hostile('BigInt as theta', 'theta', () => pkg.rotX(1n));
hostile('Symbol as theta', 'theta', () => pkg.rotX(Symbol('s')));
hostile('object whose valueOf throws as theta', 'theta', () => pkg.rotX(valueOfThrows));
hostile('string as angle', 'angle', () => pkg.axisAngleToMatrix([0, 0, 1], '1'));

// options
hostile('options whose keys throw', 'options', () => puma.ikine(T0, throwingProxy({})));
hostile('options with a throwing getter', 'options', () => puma.ikine(T0, { get method() { throw new Error('boom'); } }));
hostile('cyclic options', 'options', () => { const o = { method: 'lm' }; o.self = o; return puma.ikine(T0, o); });
hostile('BigInt in options', 'options', () => puma.ikine(T0, { seed: 3n }));
hostile('BigInt64Array in options', 'options', () => puma.ikine(T0, { q0: new BigInt64Array(6) }));
hostile('unknown option', 'options.foo', () => puma.ikine(T0, { foo: 1 }));
// { q0, mask, maxRestarts, timeBudgetMs } (the page's drags) take a quick reader (boundary.js
// quickIkOptions); whatever it does not take, the general reader reads and names, so each of these
// is refused as it is with any other key beside them
{
  const q0Cases = [
    ['a q0 getter that throws', () => ({ get q0() { throw new Error('boom'); } })],
    ['a Proxy that throws as q0', () => ({ q0: throwingProxy(new Float64Array(6)) })],
    ['a q0 with a throwing element getter', () => ({ q0: withGetter(qn, 2, () => { throw new Error('boom'); }) })],
    ['a detached Float64Array as q0', () => ({ q0: detachedF64(6) })],
    ['a q0 holding NaN', () => ({ q0: [0, 0, NaN, 0, 0, 0] })],
    ['a q0 holding a string', () => ({ q0: [0, 0, '1', 0, 0, 0] })],
    ['a short q0', () => ({ q0: new Float64Array(5) })],
    ['a Proxy of { q0 } whose reads throw', () => new Proxy({ q0: qn }, { get() { throw new Error('boom'); } })],
    ['a short mask', () => ({ q0: qn, mask: [1, 1, 1] })],
    ['a mask holding NaN', () => ({ q0: qn, mask: [1, 1, 1, NaN, 0, 0] })],
    ['a mask getter that throws', () => ({ q0: qn, get mask() { throw new Error('boom'); } })],
    ['a fractional maxRestarts', () => ({ q0: qn, maxRestarts: 2.5 })],
    ['a negative maxRestarts', () => ({ q0: qn, maxRestarts: -1 })],
    ['a string maxRestarts', () => ({ q0: qn, maxRestarts: '3' })],
    ['a NaN timeBudgetMs', () => ({ q0: qn, timeBudgetMs: NaN })],
    ['a BigInt timeBudgetMs', () => ({ q0: qn, timeBudgetMs: 12n })],
  ];
  for (const [what, make] of q0Cases) {
    const o = make();
    hostile(`options with ${what}`, 'options', () => puma.ikine(T0, o));
  }
  // the quick reader and the general one agree: each shape against itself plus seed: 1 (the
  // default seed; the extra key sends it to the general reader), on Arrays and Float64Arrays
  const same = (a, b) => a.status === b.status && a.iterations === b.iterations && a.restarts === b.restarts && a.q.every((x, i) => Object.is(x, b.q[i]));
  const far = plainPose([1, -0.5, 2, 0.3, 1, 0.2]);
  for (const [what, o] of [
    ['{ q0 }', { q0: qn }],
    ['{ q0, mask } (position only)', { q0: qn, mask: [1, 1, 1, 0, 0, 0] }],
    // the page's keys (its 12 ms budget would make the pair's answers depend on the machine's
    // load: this unreachable target takes 0.6-0.9 ms, and a descheduled process can take longer)
    ['the page\'s drag options', { q0: Float64Array.from(qn), mask: new Float64Array([1, 1, 1, 1, 1, 1]), maxRestarts: 3, timeBudgetMs: 10000 }],
    ['{ maxRestarts: 0 } with q0 undefined', { q0: undefined, maxRestarts: 0 }],
  ]) {
    answers(`${what} as with seed: 1`, () => [puma.ikine(far, o), puma.ikine(far, { ...o, seed: 1 })], ([a, b]) => same(a, b));
  }
}
hostile('NaN tolerance', 'options.tolerance', () => puma.ikine(T0, { tolerance: NaN }));

// descriptions
const desc = puma.description();
hostile('cyclic description', 'description', () => { const d = { ...desc }; d.self = d; return new Robot(d); });
let deep = {};
for (let i = 0; i < 1e5; i++) deep = { a: deep };
hostile('10^5-deep description', 'description', () => new Robot({ ...desc, name: deep }));
hostile('description whose keys throw', 'description', () => new Robot(throwingProxy({})));
hostile('links with a throwing getter', 'description', () => new Robot({ ...desc, links: withGetter(desc.links, 1, () => { throw new Error('boom'); }) }));
const hugeLinks = new Array(1e8);
hostile('10^8 links', 'description', () => new Robot({ convention: 'standard', links: hugeLinks }));
hostile('BigInt64Array as base', 'description', () => new Robot({ ...desc, base: new BigInt64Array(16) }));

// result targets
for (const [what, out] of hostileTargets(16)) {
  hostile(`${what} as out (fkine)`, 'out', () => puma.fkine(qn, out));
  hostile(`${what} as out (fkineBatch)`, 'out', () => puma.fkineBatch(new Float64Array(6), out));
  hostile(`${what} as out (ikineAllInto)`, 'out', () => puma.ikineAllInto(T0, undefined, out));
}

// sizes, refused by name before anything is allocated
const hugeQs = new Array(5e8);
hostile('fkineBatch of new Array(5e8)', 'qs', () => puma.fkineBatch(hugeQs, new Float64Array(16)));
const manyQs = new Float64Array(6 * 2e6);
hostile('fkineBatch of 2 * 10^6 poses', 'qs', () => puma.fkineBatch(manyQs));

// motion: jtraj, ctraj, robot.ikinePath (every argument through input.rs); in the full build only
// (the lean package leaves trajectories out for its size budget), so the lean run says it skips them
if (typeof pkg.jtraj !== 'function') console.log('  (no jtraj in this build: the motion cases run on the full build)');
else {
  const I = Float64Array.from([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  const hostileValues = [
    ['BigInt64Array', () => new BigInt64Array(6)],
    ['detached Float64Array', () => detachedF64(6)],
    ['Proxy whose get throws', () => throwingProxy([0, 0, 0, 0, 0, 0])],
    ['revoked Proxy', () => revoked([0, 0, 0, 0, 0, 0])],
    ['getter that throws', () => withGetter(qn, 2, () => { throw new Error('boom from a getter'); })],
    ['getter returning a Symbol', () => withGetter(qn, 1, () => Symbol('s'))],
    ['BigInt inside', () => [0, 0, 1n, 0, 0, 0]],
    ['DataView', () => new DataView(new ArrayBuffer(48))],
  ];
  for (const [what, make] of hostileValues) {
    const v = make();
    hostile(`${what} as jtraj q0`, 'q0', () => pkg.jtraj(v, qn, 5));
    hostile(`${what} as jtraj q1`, 'q1', () => pkg.jtraj(qn, v, 5));
    hostile(`${what} as jtraj t`, 't', () => pkg.jtraj(qn, qn, v));
    hostile(`${what} as jtraj qd0`, 'qd0', () => pkg.jtraj(qn, qn, 5, v));
    hostile(`${what} as ikinePath q0`, 'q0', () => puma.ikinePath(T0, v));
    hostile(`${what} as ctraj t`, 't', () => pkg.ctraj(T0, T0, v));
  }
  for (const [what, t] of [['a BigInt', 5n], ['a Symbol', Symbol('t')], ['an object whose valueOf throws', valueOfThrows], ['NaN', NaN], ['-1', -1], ['2.5', 2.5], ['10^9', 1e9], ['new Array(5e8)', new Array(5e8)]]) {
    hostile(`${what} as jtraj t`, 't', () => pkg.jtraj(qn, qn, t));
    hostile(`${what} as ctraj t`, 't', () => pkg.ctraj(T0, T0, t));
  }
  hostile('BigInt64Array as ctraj T0', 'T0', () => pkg.ctraj(new BigInt64Array(16), I, 5));
  hostile('Proxy that throws as ctraj T1', 'T1', () => pkg.ctraj(I, throwingProxy([]), 5));
  hostile('detached Float64Array as ctraj T0', 'T0', () => pkg.ctraj(detachedF64(16), I, 5));
  for (const [what, out] of hostileTargets(16 * 5)) hostile(`${what} as out (ctraj)`, 'out', () => pkg.ctraj(T0, I, 5, out));
  for (const [what, poses] of [
    ['BigInt64Array', new BigInt64Array(16)], ['Proxy that throws', throwingProxy([])], ['revoked Proxy', revoked([])],
    ['detached Float64Array', detachedF64(32)], ['new Array(5e8)', new Array(5e8)], ['10 001 poses', new Float64Array(16 * 10001)],
    ['a getter that throws', withGetter(Array.from(T0), 5, () => { throw new Error('boom'); })], ['a string', 'poses'], ['17 numbers', new Float64Array(17)],
  ]) hostile(`${what} as ikinePath poses`, 'poses', () => puma.ikinePath(poses));
  for (const [what, j] of [['a BigInt', 1n], ['a Symbol', Symbol('j')], ['an object whose valueOf throws', valueOfThrows], ['NaN', NaN], ['0', 0], ['a string', '1']]) {
    hostile(`${what} as ikinePath jumpThreshold`, 'jumpThreshold', () => puma.ikinePath(T0, qn, j));
  }
  // a getter in t that calls back into the library while t is read: a correct answer
  const times = withGetter([0, 0.5, 1], 1, () => (pkg.jtraj([0], [1], 3).q[1] === 0.5 ? 0.5 : 0.7));
  answers('a getter in jtraj t that calls jtraj', () => pkg.jtraj([0], [2], times).q, (q) => q.length === 3 && q[1] === 1 && q[2] === 2);
  const qGetter = withGetter(qn, 0, () => { puma.ikinePath(T0, qn); return 0; });
  answers('a getter in ikinePath q0 that calls ikinePath', () => puma.ikinePath(T0, qGetter), (r) => r.success[0] && maxdiff(plainPose(r.q), T0) < 1e-9);
  // and the motion functions still answer correctly (the rest-to-rest quintic at tau = 1/2 is halfway)
  const j = pkg.jtraj([0, 1], [2, -1], 3);
  assert.ok(maxdiff(j.q, [0, 1, 1, 0, 2, -1]) < 1e-15, 'jtraj answers after the hostile inputs');
  const p = puma.ikinePath(pkg.ctraj(plainPose(qn), plainPose([0.1, 0.7, 3.0, 0.1, 0.6, 0.1]), 10), qn);
  assert.ok(p.reached === 10, 'ikinePath answers after the hostile inputs');
}

// freed objects: a plain Error, forever, and free() twice is harmless
{
  const r = Robot.preset('ur5');
  r.free();
  r.free();
  hostile('a freed Robot (fkine)', 'this Robot was freed', () => r.fkine([0, 0, 0, 0, 0, 0]));
  hostile('a freed Robot (dof)', 'this Robot was freed', () => r.dof);
  hostile('a Robot method called on another object', 'this Robot was freed', () => Robot.prototype.fkine.call({}, qn));
}

// results own their memory: no result shares a buffer with another
{
  const a = puma.fkine(qn), b = puma.fkine(qn), J = puma.jacob0(qn);
  for (const r of [a, b, J, puma.fkineAll(qn), pkg.eulerToMatrix('ZYX', [1, 2, 3]), puma.ikine(T0).q, puma.ikineAll(T0)[0].q, puma.state(qn).pose]) {
    assert.ok(r instanceof Float64Array && r.byteOffset === 0 && r.buffer.byteLength === 8 * r.length, 'a result owns its buffer');
  }
  structuredClone(a.buffer, { transfer: [a.buffer] }); // sent to a worker
  assert.strictEqual(a.length, 0);
  assert.ok(maxdiff(b, plainPose(qn)) < 1e-12, 'transferring one result leaves the others');
  new Float64Array(b.buffer).fill(7);
  assert.ok(maxdiff(puma.fkine(qn), plainPose(qn)) < 1e-12, 'writing through one result buffer changes no other');
  // out targets: the same array, filled and returned
  const out = new Float64Array(16);
  assert.strictEqual(puma.fkine(qn, out), out);
  assert.ok(maxdiff(out, plainPose(qn)) < 1e-12);
  const frames = new Float64Array(16 * 7);
  assert.strictEqual(puma.fkineAll(qn, frames), frames);
  assert.ok(maxdiff(frames.subarray(96), puma.fkineAll(qn).subarray(96)) === 0);
  const Jout = new Float64Array(36);
  assert.strictEqual(puma.jacob0(qn, Jout), Jout);
  assert.ok(maxdiff(Jout, J) === 0);
  // the batch path, with and without a target, equals single calls
  const K = 1000, qs = new Float64Array(6 * K);
  for (let i = 0; i < qs.length; i++) qs[i] = Math.sin(0.37 * i);
  const poses = puma.fkineBatch(qs);
  assert.strictEqual(poses.length, 16 * K);
  for (const k of [0, 255, 256, 999]) assert.ok(maxdiff(poses.subarray(16 * k, 16 * k + 16), plainPose(qs.subarray(6 * k, 6 * k + 6))) < 1e-12, `pose ${k}`);
  const into = new Float64Array(16 * K);
  assert.strictEqual(puma.fkineBatch(Array.from(qs), into), into);
  assert.ok(maxdiff(into, poses) === 0);
  // one behaviour whatever the length (7 and 8 joints alike)
  for (const n of [7, 8, 40]) {
    const r = new Robot({ convention: 'standard', links: Array.from({ length: n }, () => ({ a: 0.1 })) });
    const f = r.fkineAll(new Float64Array(n));
    assert.ok(f.byteOffset === 0 && f.buffer.byteLength === 8 * 16 * (n + 1));
    r.free();
  }
}

console.log(`hostile.test: ${cases()} cases, each hostile input sent ${REPS} times; the same robot and the module kept answering correctly`);
