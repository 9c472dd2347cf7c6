// Hostile input to the "beyond the serial arm" API (the extras package) through the real package:
// every input below is sent 10 000 times, then the same objects and the module are used again and
// checked against independent plain-JS computation (the Delta's loop-closure equations and its
// FK(IK(x)) = x, a frame tree's transforms multiplied out by hand, the five-bar's link lengths, a
// tendon map as B theta, a vehicle's pose by the unicycle arc and a plain-JS DH chain).
//
// Before the boundary rewrite a JS exception thrown while a call was inside wasm leaked ~416 B of
// wasm-bindgen's shadow stack, and after a few thousand throws every call trapped; `&mut self`
// objects (FrameTree, MobileManipulator) stayed borrowed ("recursive use of an object detected");
// `sampleWorkspace(robot, ...)` with a freed Robot entered wasm with a null pointer. 10 000
// repetitions are well past the point where any of that showed.
//
// usage: node tests/node/extras-hostile.test.cjs path/to/guarded/entry.cjs
//   The entry must be the package entry with the freed-object guard applied (src/binding/js/freed.js,
//   guardAllFreed over the exports), i.e. the full build (cargo feature "extras") as shipped.
'use strict';
const assert = require('assert');
const path = require('path');
const { PlainDH } = require('../../bench/dh_plain.cjs');
const { hostileKit, hostileTargets, detachedF64, withGetter, throwingProxy, revoked, valueOfThrows, cyclic } = require('./hostile-kit.cjs');

if (!process.argv[2]) {
  console.error('usage: node tests/node/extras-hostile.test.cjs path/to/guarded/entry.cjs (the extras package with guardAllFreed applied)');
  process.exit(2);
}
const pkg = require(path.resolve(process.argv[2]));
const REPS = Number(process.env.HOSTILE_REPS || 10000);

const maxdiff = (a, b) => { assert.strictEqual(a.length, b.length); let m = 0; for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i])); return m; };
// column-major 4x4 helpers
const mul4 = (a, b) => { const o = new Array(16).fill(0); for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) for (let k = 0; k < 4; k++) o[4 * c + r] += a[4 * k + r] * b[4 * c + k]; return o; };
const rotz = (t) => [Math.cos(t), Math.sin(t), 0, 0, -Math.sin(t), Math.cos(t), 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
const rotx = (t) => [1, 0, 0, 0, 0, Math.cos(t), Math.sin(t), 0, 0, -Math.sin(t), Math.cos(t), 0, 0, 0, 0, 1];
const transl = (x, y, z) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1];
const apply = (m, p) => [0, 1, 2].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);

// ---------------------------------------------------------------------------------------------
// The objects under attack, and what each must still answer

const tree = new pkg.FrameTree();
const Twa = mul4(transl(1, 2, 0), rotz(0.7));
const Tab = mul4(transl(0, 0.5, 0.2), rotx(-0.4));
tree.addFrame('a', 'world', Twa);
tree.addFrame('b', 'a', Tab);

const delta = new pkg.Delta();
const P = delta.params();
const deltaTarget = [0.05, -0.03, -0.75];

const fiveBar = new pkg.FiveBar({ base: 0.2, proximal: [0.2, 0.2], distal: [0.3, 0.3] });

const vehicle = new pkg.MobileManipulator();
const armQ = [0.3, -1.0, 0.8, 0.2, 1.1, -0.5];
vehicle.setJoints(armQ);
vehicle.setBasePose(0.5, -0.25, 0.3);
const arm = vehicle.robot();
const plainArm = new PlainDH(arm.description());

const routing = [
  { radii: [0.01, 0.008], signs: [1, 1] },
  { radii: [0.01, 0.008], signs: [1, -1] },
  { radii: [0.012, 0], signs: [-1, 0] },
];
const puma = pkg.Robot.preset('puma560');
const plainPuma = new PlainDH(puma.description());
const planar2 = pkg.Robot.preset('planar2');

/** The Delta's loop closure, written out here: |P + Rz(phi_i) [r, 0, 0] - J_i(theta_i)| = l. */
function deltaCloses(p, angles) {
  let worst = 0;
  for (let i = 0; i < 3; i++) {
    const phi = (2 * Math.PI * i) / 3, t = angles[i];
    const rad = P.baseRadius + P.upperArm * Math.cos(t);
    const J = [Math.cos(phi) * rad, Math.sin(phi) * rad, -P.upperArm * Math.sin(t)];
    const E = [p[0] + Math.cos(phi) * P.effectorRadius, p[1] + Math.sin(phi) * P.effectorRadius, p[2]];
    worst = Math.max(worst, Math.abs(Math.hypot(E[0] - J[0], E[1] - J[1], E[2] - J[2]) - P.forearm));
  }
  return worst;
}

/** The five-bar's links, written out here: |P - E_i(theta_i)| = b_i, E_i = A_i + a_i [cos, sin]. */
function fiveBarCloses(p, angles) {
  let worst = 0;
  for (let i = 0; i < 2; i++) {
    const ax = i === 0 ? -0.1 : 0.1;
    const E = [ax + 0.2 * Math.cos(angles[i]), 0.2 * Math.sin(angles[i])];
    worst = Math.max(worst, Math.abs(Math.hypot(p[0] - E[0], p[1] - E[1]) - 0.3));
  }
  return worst;
}

/** Every object under attack, and the module, still answer, correctly. */
function stillWorks(what) {
  // frame tree: the products by hand; nothing a refused call did changed it
  const Twb = mul4(Twa, Tab);
  assert.ok(maxdiff(tree.transform('b', 'world'), Twb) < 1e-12, `${what}: the frame tree answers wrongly afterwards`);
  assert.ok(maxdiff(tree.transformPoint('b', 'world', [1, 2, 3]), apply(Twb, [1, 2, 3])) < 1e-12, `${what}: transformPoint`);
  assert.strictEqual(tree.frames().length, 3, `${what}: the frame tree changed`);
  // Delta: IK satisfies the loop closure, FK(IK(x)) = x
  const ik = delta.ikine(deltaTarget);
  assert.ok(ik.reachable && deltaCloses(deltaTarget, ik.angles) < 1e-9, `${what}: Delta IK does not close the loops`);
  assert.ok(maxdiff(delta.fkine(ik.angles).position, deltaTarget) < 1e-9, `${what}: Delta FK(IK(x)) != x`);
  // five-bar: IK angles put the distal links at their lengths, FK returns the point
  const xy = [0.02, 0.32];
  const fik = fiveBar.ikine(xy);
  assert.ok(fik.reachable && fiveBarCloses(xy, fik.angles) < 1e-12, `${what}: five-bar IK wrong`);
  assert.ok(maxdiff(fiveBar.fkine(fik.angles).position, xy) < 1e-9, `${what}: five-bar FK(IK(x)) != x`);
  // vehicle: world_T_tool = world_T_base * Trans(0.25, 0, 0.4) * fkine(q), by hand and plain DH
  const [x, y, h] = vehicle.basePose();
  assert.ok(maxdiff([x, y, h], [0.5, -0.25, 0.3]) < 1e-15, `${what}: the vehicle moved`);
  const armT = new Float64Array(16);
  plainArm.fkine(vehicle.joints(), armT);
  const want = mul4(mul4(mul4(transl(x, y, 0), rotz(h)), transl(0.25, 0, 0.4)), Array.from(armT));
  assert.ok(maxdiff(vehicle.tree().transform('tool', 'world'), want) < 1e-12, `${what}: the vehicle's tool pose is wrong`);
  // tendons: pulley angles = (B theta)_k / r_k1
  const q = [0.4, -0.7];
  const m = pkg.tendonMap(routing, q);
  assert.ok(maxdiff(m.pulleyAngles, [0.4 + 0.8 * -0.7, 0.4 - 0.8 * -0.7, -0.4]) < 1e-15, `${what}: tendon map wrong`);
  // workspace samples are the fkine of their q (plain DH)
  const s = puma.sampleWorkspace(3, 5);
  const T = new Float64Array(16);
  for (let k = 0; k < 3; k++) {
    plainPuma.fkine(s.q.subarray(6 * k, 6 * k + 6), T);
    assert.ok(maxdiff(s.points.subarray(3 * k, 3 * k + 3), [T[12], T[13], T[14]]) < 1e-12, `${what}: workspace sample ${k} is not fkine(q)`);
  }
  // the module still makes objects
  const fresh = new pkg.FrameTree();
  fresh.addFrame('c', 'world', transl(0, 0, 1));
  assert.ok(maxdiff(fresh.transformPoint('c', 'world', [0, 0, 0]), [0, 0, 1]) === 0, `${what}: the module no longer makes frame trees`);
  fresh.free();
}

const { hostile, answers, tally, cases } = hostileKit({ reps: REPS, stillWorks });

/** Hostile versions of an array of `n` numbers like `good`. */
function hostileArrays(good) {
  const n = good.length;
  return [
    ['BigInt64Array', () => new BigInt64Array(n)],
    ['BigUint64Array', () => new BigUint64Array(n)],
    ['detached Float64Array', () => detachedF64(n)],
    ['Proxy whose get throws', () => throwingProxy(good.slice())],
    ['revoked Proxy', () => revoked(good.slice())],
    ['getter that throws', () => withGetter(good, n - 1, () => { throw new Error('boom from a getter'); })],
    ['getter returning a Symbol', () => withGetter(good, 0, () => Symbol('s'))],
    ['element whose valueOf throws', () => withGetter(good, n - 1, () => valueOfThrows)],
    ['BigInt element', () => { const a = good.slice(); a[0] = 1n; return a; }],
    ['DataView', () => new DataView(new ArrayBuffer(8 * n))],
    ['Symbol', () => Symbol('s')],
  ];
}

/** Hostile values for a number argument (never coerced). */
const hostileNumbers = [
  ['BigInt', 1n],
  ['Symbol', Symbol('n')],
  ['object whose valueOf throws', valueOfThrows],
  ['numeric string', '1'],
  ['NaN', NaN],
  ['Infinity', Infinity],
  ['Proxy whose get throws', throwingProxy({})],
];

/** Hostile values for a string argument. */
const hostileStrings = [
  ['Symbol', Symbol('a')],
  ['BigInt', 1n],
  ['object whose toString throws', valueOfThrows],
  ['Proxy whose get throws', throwingProxy({})],
  ['String object', new String('a')],
  ['number', 1],
];

/** Hostile parameter / routing objects (copied by the boundary into plain data). */
function hostileObjects(good, key) {
  return [
    ['cyclic', () => cyclic(good)],
    ['keys that throw (Proxy)', () => throwingProxy({})],
    ['a getter that throws', () => { const o = { ...good }; Object.defineProperty(o, key, { get() { throw new Error('boom'); }, enumerable: true }); return o; }],
    ['a BigInt inside', () => ({ ...good, [key]: 3n })],
    ['a BigInt64Array inside', () => ({ ...good, [key]: new BigInt64Array(2) })],
    ['a getter that throws one level down', () => ({ ...good, [key]: { get x() { throw new Error('boom one level down'); } } })],
    ['revoked Proxy', () => revoked({})],
    ['Symbol', () => Symbol('p')],
  ];
}

const I4 = transl(0, 0, 0);

// ---------------------------------------------------------------------------------------------
// FrameTree

for (const [what, make] of hostileArrays(I4)) {
  const T = make();
  hostile(`${what} as T (addFrame)`, 'T', () => tree.addFrame('c', 'world', T));
  hostile(`${what} as T (setTransform)`, 'T', () => tree.setTransform('a', T));
}
for (const [what, make] of hostileArrays([0, 0, 0])) {
  const p = make();
  hostile(`${what} as p (transformPoint)`, 'p', () => tree.transformPoint('b', 'world', p));
  hostile(`${what} as v (transformVector)`, 'v', () => tree.transformVector('b', 'world', p));
}
for (const [what, make] of hostileArrays([0, 0, 0, 0, 0, 0])) {
  const twist = make();
  hostile(`${what} as twist (setVelocity)`, 'twist', () => tree.setVelocity('a', twist));
}
for (const [what, v] of hostileStrings) {
  hostile(`${what} as name (addFrame)`, 'name', () => tree.addFrame(v, 'world', I4));
  hostile(`${what} as parent (addFrame)`, 'parent', () => tree.addFrame('c', v, I4));
  hostile(`${what} as from (transform)`, 'from', () => tree.transform(v, 'world'));
  hostile(`${what} as to (transformPoint)`, 'to', () => tree.transformPoint('a', v, [0, 0, 0]));
  hostile(`${what} as name (has)`, 'name', () => tree.has(v));
}
for (const [what, v] of hostileNumbers) hostile(`${what} as dt (advance)`, 'dt', () => tree.advance(v));
hostile('nested rows with a throwing getter as T', 'T', () => tree.setTransform('a', [[1, 0, 0, 0], [0, 1, 0, 0], withGetter([0, 0, 1, 0], 2, () => { throw new Error('boom'); }), [0, 0, 0, 1]]));
hostile('a matrix that is not rigid as T', 'T', () => tree.setTransform('a', [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]));
for (const [what, out] of hostileTargets(16)) {
  hostile(`${what} as out (transform)`, 'out', () => tree.transform('b', 'world', out));
  hostile(`${what} as out (worldTransforms)`, 'out', () => tree.worldTransforms(out));
}

// a getter that calls the same tree (reads, and changes) while its argument is read: the outer
// call still gets a correct answer, and no borrow is left behind
{
  const Tnew = mul4(transl(0, 0, 1), rotz(0.2));
  const T = withGetter(Tnew, 12, () => { tree.transform('b', 'world'); tree.setTransform('a', transl(9, 9, 9)); tree.has('a'); return Tnew[12]; });
  answers('getter that calls the same tree (setTransform)', () => {
    tree.setTransform('a', T);
    const got = tree.transform('a', 'world');
    tree.setTransform('a', Twa);
    return got;
  }, (got) => maxdiff(got, Tnew) < 1e-12);
  const p = withGetter([1, 2, 3], 1, () => { tree.setTransform('a', Twa); tree.worldTransforms(); return 2; });
  const want = apply(mul4(Twa, Tab), [1, 2, 3]);
  answers('getter that calls the same tree (transformPoint)', () => tree.transformPoint('b', 'world', p), (got) => maxdiff(got, want) < 1e-12);
}

// ---------------------------------------------------------------------------------------------
// MobileManipulator

for (const [what, make] of hostileArrays(armQ)) {
  const q = make();
  hostile(`${what} as q (setJoints)`, 'q', () => vehicle.setJoints(q));
}
hostile('short q (setJoints)', 'q', () => vehicle.setJoints([1, 2]));
for (const [what, v] of hostileNumbers) {
  hostile(`${what} as x (setBasePose)`, 'x', () => vehicle.setBasePose(v, 0, 0));
  hostile(`${what} as heading (setBasePose)`, 'heading', () => vehicle.setBasePose(0, 0, v));
  hostile(`${what} as v (drive)`, 'v', () => vehicle.drive(v, 0, 1));
  hostile(`${what} as dt (drive)`, 'dt', () => vehicle.drive(0.5, 0.1, v));
}
{
  // the getter drives the vehicle and moves the arm while q is read; the outer setJoints wins
  const q = withGetter(armQ, 2, () => { vehicle.drive(1, 1, 1); vehicle.setJoints([0, 0, 0, 0, 0, 0]); vehicle.tree(); return armQ[2]; });
  answers('getter that calls the same vehicle (setJoints)', () => { vehicle.setJoints(q); vehicle.setBasePose(0.5, -0.25, 0.3); return vehicle.joints(); }, (got) => maxdiff(got, armQ) === 0);
}

// ---------------------------------------------------------------------------------------------
// Delta

for (const [what, make] of hostileObjects({ forearm: 0.8, upperArm: 0.3 }, 'forearm')) {
  const params = make();
  hostile(`params with ${what} (new Delta)`, 'params', () => new pkg.Delta(params));
}
hostile('unknown Delta parameter', 'params.forarm', () => new pkg.Delta({ forarm: 0.8 }));
hostile('NaN Delta parameter', 'params.upperArm', () => new pkg.Delta({ upperArm: NaN }));
hostile('negative forearm', 'params.forearm', () => new pkg.Delta({ forearm: -1 }));
hostile('limits reversed', 'params.limits', () => new pkg.Delta({ limits: [1, 0] }));
for (const [what, make] of hostileArrays(deltaTarget)) {
  const v = make();
  hostile(`${what} as xyz (Delta.ikine)`, 'xyz', () => delta.ikine(v));
  hostile(`${what} as angles (Delta.fkine)`, 'angles', () => delta.fkine(v));
  hostile(`${what} as angles (Delta.geometry)`, 'angles', () => delta.geometry(v));
  hostile(`${what} as angles (Delta.singularity)`, 'angles', () => delta.singularity(deltaTarget, v));
}
const badWhole = [...hostileNumbers, ['negative', -1], ['fraction', 1.5]];
for (const [what, v] of [...badWhole, ['200 001', 200001]]) hostile(`${what} as count (Delta.workspace)`, 'count', () => delta.workspace(v, 1));
for (const [what, v] of [...badWhole, ['2^32', 2 ** 32]]) hostile(`${what} as seed (Delta.workspace)`, 'seed', () => delta.workspace(1, v));
{
  // a getter that calls the same Delta, including a call that grows the wasm memory
  const ik0 = delta.ikine(deltaTarget);
  const xyz = withGetter(deltaTarget, 2, () => { delta.fkine(ik0.angles); delta.workspace(20, 3); return deltaTarget[2]; });
  answers('getter that calls the same Delta (ikine)', () => delta.ikine(xyz), (r) => r.reachable && deltaCloses(deltaTarget, r.angles) < 1e-9);
  const params = { upperArm: 0.3, get forearm() { delta.ikine(deltaTarget); return 0.8; } };
  answers('params getter that calls a Delta (new Delta)', () => { const d = new pkg.Delta(params); const p = d.params(); d.free(); return p; }, (p) => p.forearm === 0.8 && p.baseRadius === 0.2);
}

// ---------------------------------------------------------------------------------------------
// FiveBar

for (const [what, make] of hostileObjects({ base: 0.2, proximal: [0.2, 0.2] }, 'proximal')) {
  const params = make();
  hostile(`params with ${what} (new FiveBar)`, 'params', () => new pkg.FiveBar(params));
}
hostile('working mode 2', 'params.workingMode[1]', () => new pkg.FiveBar({ workingMode: [1, 2] }));
hostile('working mode 1.5', 'params.workingMode', () => new pkg.FiveBar({ workingMode: [1.5, 1] }));
hostile('one row of limits', 'params.limits', () => new pkg.FiveBar({ limits: [[0, 1]] }));
for (const [what, make] of hostileArrays([0.02, 0.32])) {
  const v = make();
  hostile(`${what} as xy (FiveBar.ikine)`, 'xy', () => fiveBar.ikine(v));
  hostile(`${what} as angles (FiveBar.fkine)`, 'angles', () => fiveBar.fkine(v));
}
for (const [what, v] of [...hostileNumbers, ['1', 1], ['1001', 1001]]) hostile(`${what} as resolution (FiveBar.workspace)`, 'resolution', () => fiveBar.workspace(v));
{
  const xy = withGetter([0.02, 0.32], 0, () => { fiveBar.workspace(20); fiveBar.geometry([1, 2]); return 0.02; });
  answers('getter that calls the same five-bar (ikine)', () => fiveBar.ikine(xy), (r) => r.reachable && fiveBarCloses([0.02, 0.32], r.angles) < 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Tendons

for (const [what, make] of hostileObjects({ tendons: routing }, 'tendons')) {
  const r = make();
  hostile(`routing with ${what} (tendonMap)`, 'routing', () => pkg.tendonMap(r, [0, 0]));
}
hostile('routing with a throwing getter in a tendon', 'routing', () => pkg.tendonValidate([routing[0], { get radii() { throw new Error('boom'); }, signs: [1, 1] }]));
hostile('routing with a string radius', 'routing[1].radii', () => pkg.tendonValidate([routing[0], { radii: ['0.01', 0.008], signs: [1, 1] }]));
hostile('routing with an unknown field', 'routing[0].radius', () => pkg.tendonValidate([{ radius: [0.01], radii: [0.01], signs: [1] }]));
hostile('routing of 257 tendons', 'routing', () => pkg.tendonValidate(Array.from({ length: 257 }, () => ({ radii: [0.01], signs: [1] }))));
hostile('routing of 257 joints', 'routing[0].radii', () => pkg.tendonValidate([{ radii: new Array(257).fill(0.01), signs: new Array(257).fill(1) }]));
for (const [what, make] of hostileArrays([0.4, -0.7])) {
  const q = make();
  hostile(`${what} as q (tendonMap)`, 'q', () => pkg.tendonMap(routing, q));
}
for (const [what, make] of hostileArrays([0, 0, 0])) {
  const a = make();
  hostile(`${what} as pulleyAngles (tendonInverse)`, 'pulleyAngles', () => pkg.tendonInverse(routing, a));
}

// ---------------------------------------------------------------------------------------------
// Workspaces, symbolic FK, mechanism counts

for (const [what, v] of [...badWhole, ['200 001', 200001]]) hostile(`${what} as count (sampleWorkspace)`, 'count', () => puma.sampleWorkspace(v, 1));
for (const [what, v] of [...badWhole, ['2^32', 2 ** 32]]) hostile(`${what} as seed (sampleWorkspace)`, 'seed', () => puma.sampleWorkspace(1, v));
for (const [what, v] of [...badWhole, ['1', 1], ['1001', 1001]]) hostile(`${what} as resolution (planarWorkspace)`, 'resolution', () => planar2.planarWorkspace(100, 1, v));
{
  // a getter that makes the module grow its memory (16 MB of samples) while an argument is read
  const T = withGetter(I4, 13, () => { puma.sampleWorkspace(200000, 2); return 0.5; });
  const reps = Math.min(REPS, 20);
  for (let i = 0; i < reps; i++) {
    tree.setTransform('a', T);
    assert.ok(maxdiff(tree.transform('a', 'world'), transl(0, 0.5, 0)) === 0, 'memory grown during a read');
  }
  tree.setTransform('a', Twa);
  stillWorks('a getter that grows the wasm memory');
  tally();
}
{
  const long = new pkg.Robot({ convention: 'standard', links: Array.from({ length: 200 }, () => ({ a: 0.01 })) });
  hostile('10^4 samples of a 200-joint arm', 'count', () => long.sampleWorkspace(10001, 1));
  long.free();
}
for (const [what, make] of hostileObjects(puma.description(), 'links')) {
  const d = make();
  hostile(`description with ${what} (symbolicFkine)`, 'description', () => pkg.symbolicFkine(d));
}
for (const [what, v] of hostileNumbers) {
  hostile(`${what} as links (mechanismLoops)`, 'links', () => pkg.mechanismLoops(v, 3));
  hostile(`${what} as dof (parallelConnectivitySum)`, 'dof', () => pkg.parallelConnectivitySum('spatial', v));
}
for (const [what, v] of hostileStrings) hostile(`${what} as space (parallelConnectivitySum)`, 'space', () => pkg.parallelConnectivitySum(v, 6));
hostile('10^7 links (mechanismLoops)', 'links', () => pkg.mechanismLoops(1e7, 3));

// ---------------------------------------------------------------------------------------------
// Freed objects: a plain Error, forever, without entering wasm; free() twice is harmless

{
  const r = pkg.Robot.preset('planar2');
  r.free();
  r.free();
  hostile('a freed Robot (sampleWorkspace)', 'this Robot was freed', () => r.sampleWorkspace(10, 1));
  hostile('a freed Robot (planarWorkspace)', 'this Robot was freed', () => r.planarWorkspace(100, 1, 20));
  hostile('a freed Robot (symbolicFkine)', 'this Robot was freed', () => r.symbolicFkine());
  hostile('a Robot method called on another object', 'this Robot was freed', () => pkg.Robot.prototype.sampleWorkspace.call({}, 10, 1));
  const t = new pkg.FrameTree();
  t.free();
  t.free();
  hostile('a freed FrameTree (addFrame)', 'this FrameTree was freed', () => t.addFrame('a', 'world', I4));
  hostile('a freed FrameTree (transform)', 'this FrameTree was freed', () => t.transform('world', 'world'));
  const snapshot = vehicle.tree();
  snapshot.free();
  hostile('a freed tree snapshot (transformPoint)', 'this FrameTree was freed', () => snapshot.transformPoint('lidar', 'world', [0, 0, 0]));
  const m = new pkg.MobileManipulator();
  m.free();
  hostile('a freed MobileManipulator (drive)', 'this MobileManipulator was freed', () => m.drive(1, 0, 1));
  hostile('a freed MobileManipulator (tree)', 'this MobileManipulator was freed', () => m.tree());
  const d = new pkg.Delta();
  d.free();
  hostile('a freed Delta (ikine)', 'this Delta was freed', () => d.ikine(deltaTarget));
  hostile('a freed Delta (workspace)', 'this Delta was freed', () => d.workspace(10, 1));
  const f = new pkg.FiveBar();
  f.free();
  hostile('a freed FiveBar (workspace)', 'this FiveBar was freed', () => f.workspace(10));
  hostile('a FiveBar method called on a plain object', 'this FiveBar was freed', () => pkg.FiveBar.prototype.ikine.call({ __wbg_ptr: 0 }, [0, 0.3]));
  {
    // another class's live object must not be read as a FiveBar's memory
    const delta = new pkg.Delta();
    hostile('a FiveBar method called on a live Delta', 'this FiveBar was freed', () => pkg.FiveBar.prototype.ikine.call(delta, [0, 0.3]));
    hostile('a MobileManipulator getter-like method called on a FrameTree', 'this MobileManipulator was freed', () => pkg.MobileManipulator.prototype.basePose.call(new pkg.FrameTree()));
    delta.free();
  }
}

// ---------------------------------------------------------------------------------------------
// Results own their memory, and out targets are filled and returned

{
  const results = [tree.transform('b', 'world'), tree.worldTransforms(), vehicle.basePose(), vehicle.joints(), delta.ikine(deltaTarget).angles, delta.params().limits,
    fiveBar.workspace(20).cells, puma.sampleWorkspace(4, 1).q, planar2.planarWorkspace(500, 1, 10).cells, pkg.tendonStructureMatrix(routing), pkg.tendonMap(routing, [0.1, 0.2]).displacements];
  for (const r of results) assert.ok(r instanceof Float64Array && r.byteOffset === 0 && r.buffer.byteLength === 8 * r.length, 'a result owns its buffer');
  const out = new Float64Array(16);
  assert.strictEqual(tree.transform('b', 'world', out), out);
  assert.ok(maxdiff(out, mul4(Twa, Tab)) < 1e-12);
  const p = new Float64Array(3);
  assert.strictEqual(tree.transformPoint('b', 'world', [1, 2, 3], p), p);
  assert.ok(maxdiff(p, apply(mul4(Twa, Tab), [1, 2, 3])) < 1e-12);
  const all = new Float64Array(48);
  assert.strictEqual(tree.worldTransforms(all), all);
  assert.ok(maxdiff(all.subarray(32), mul4(Twa, Tab)) < 1e-12);
  tally();
}

console.log(`extras-hostile.test: ${cases()} cases, each hostile input sent ${REPS} times; the same objects and the module kept answering correctly`);
