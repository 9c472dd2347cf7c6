// The public JS API through the generated CommonJS package (the real wasm-bindgen glue):
// bad input throws Error objects naming the argument, never a RuntimeError (trap), and the same
// instance keeps answering correctly. usage: node tests/node/api.test.cjs [path/to/armature.js]
'use strict';
const assert = require('assert');
const { assertThrowsNaming } = require('./expect-error.cjs');
const path = require('path');
const fs = require('fs');
const pkg = require(process.argv[2] ? path.resolve(process.argv[2]) : path.join(__dirname, '../../target/pkg-node/armature.js'));
const robots = JSON.parse(fs.readFileSync(path.join(__dirname, '../data/robots.json'), 'utf8'));

let checks = 0;
const cm = (M) => { const o = []; for (let j = 0; j < M[0].length; j++) for (let i = 0; i < M.length; i++) o.push(M[i][j]); return o; };
const maxdiff = (a, b) => { assert.strictEqual(a.length, b.length); let m = 0; for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i])); return m; };

function throwsNaming(fn, arg, what) {
  assertThrowsNaming(fn, arg, what);
  checks++;
}

const puma = pkg.Robot.preset('puma560');
const I3 = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
const bad = [
  [() => pkg.eulerToMatrix('XXY', [1, 2, 3]), 'seq', 'repeated axis'],
  [() => pkg.eulerToMatrix('ABC', [1, 2, 3]), 'seq', 'unknown letters'],
  [() => pkg.eulerToMatrix(undefined, [1, 2, 3]), 'seq', 'undefined sequence'],
  [() => pkg.eulerToMatrix('ZYX', [1, 2]), 'angles', 'two angles'],
  [() => pkg.eulerToMatrix('ZYX', [1, NaN, 2]), 'angles', 'NaN angle'],
  [() => pkg.eulerToMatrix('ZYX', ['1', 2, 3]), 'angles', 'string angle'],
  [() => pkg.eulerToMatrix('ZYX', 5), 'angles', 'number for angles'],
  [() => pkg.eulerToMatrix('ZYX'), 'angles', 'missing angles'],
  [() => pkg.matrixToEuler('ZYX', [[2, 0, 0], [0, 1, 0], [0, 0, 1]]), 'R', 'scaled R'],
  [() => pkg.matrixToEuler('ZYX', new Float64Array(8)), 'R', '8 numbers'],
  [() => pkg.matrixToQuaternion([[1, 0, 0], [0, 1, 0], [0, 0, -1]]), 'R', 'reflection'],
  [() => pkg.quaternionToMatrix([0, 0, 0, 0]), 'q', 'zero quaternion'],
  [() => pkg.quaternionToMatrix([1, 0, 0, 0, 0]), 'q', 'five numbers'],
  [() => pkg.quaternionToMatrix([3, 0, 0, 0]), 'q', 'not unit'],
  [() => pkg.quaternionMultiply([1, 0, 0, 0], null), 'b', 'null b'],
  [() => pkg.axisAngleToMatrix([0, 0, 0], 1), 'axis', 'zero axis'],
  [() => pkg.axisAngleToMatrix([0, 0, 1], Infinity), 'angle', 'infinite angle'],
  [() => pkg.matrixToAxisAngle({}), 'R', 'object for R'],
  [() => pkg.expSE3([1, 2, 3, 4, 5]), 'twist', 'five-number twist'],
  [() => pkg.logSE3(new Float64Array(16)), 'T', 'zero matrix'],
  [() => pkg.transformInverse([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 1]]), 'T', 'bad bottom row'],
  [() => new pkg.Robot(), 'description', 'no description'],
  [() => new pkg.Robot('puma'), 'description', 'string description'],
  [() => new pkg.Robot({ convention: 'standard', links: [] }), 'links', 'empty links'],
  [() => new pkg.Robot({ convention: 'standard', links: [{ joint: 'Q' }] }), 'links[0].joint', 'unknown joint'],
  [() => new pkg.Robot({ convention: 'standard', links: [{ joint: 'R', qlim: [2, 1] }] }), 'links[0].qlim', 'reversed qlim'],
  [() => new pkg.Robot({ convention: 'standard', links: [{ joint: 'R', d: NaN }] }), 'links[0].d', 'NaN d'],
  [() => new pkg.Robot({ convention: 'standard', links: [{}], base: I3 }), 'base', '3x3 base'],
  [() => new pkg.Robot({ links: [{}] }), 'convention', 'missing convention'],
  [() => pkg.Robot.preset('nope'), 'name', 'unknown preset'],
  [() => puma.fkine([0, 0, 0]), 'q', 'short q'],
  [() => puma.fkine([0, 0, 0, 0, 0, 0, 0]), 'q', 'long q'],
  [() => puma.fkine([0, 0, 0, 0, 0, NaN]), 'q', 'NaN q'],
  [() => puma.fkine('000000'), 'q', 'string q'],
  [() => puma.fkine(), 'q', 'missing q'],
  [() => puma.jacob0([0, 0, 0, 0, 0, undefined]), 'q', 'undefined in q'],
  [() => puma.fkineAll(new Float64Array(2)), 'q', 'short typed q'],
  [() => puma.manipulability(null), 'q', 'null q'],
  [() => puma.converted('craig'), 'convention', 'bad convention'],
  [() => puma.fkineBatch(new Float64Array(7), new Float64Array(32)), 'qs', 'batch length'],
];
for (const [fn, arg, what] of bad) throwsNaming(fn, arg, what);

// the same instance still answers, and agrees with roboticstoolbox-python
const ref = robots.find((e) => e.robot.name === 'Puma 560');
for (const c of ref.cases) {
  assert.ok(maxdiff(puma.fkine(c.q), cm(c.T)) < 1e-9); checks++;
  assert.ok(maxdiff(puma.jacob0(new Float64Array(c.q)), cm(c.jacob0)) < 1e-9); checks++;
}

// batch path equals single calls
const qs = new Float64Array(ref.cases.flatMap((c) => c.q));
const out = new Float64Array(16 * ref.cases.length);
puma.fkineBatch(qs, out);
ref.cases.forEach((c, i) => { assert.ok(maxdiff(out.subarray(16 * i, 16 * i + 16), cm(c.T)) < 1e-9); checks++; });

// description round-trips; conversion keeps fkine for every preset; named configurations exist
for (const name of pkg.Robot.presets()) {
  const r = pkg.Robot.preset(name);
  const again = new pkg.Robot(r.description());
  const other = r.converted(r.convention === 'standard' ? 'modified' : 'standard');
  const configs = r.configurations();
  assert.ok(configs.qz instanceof Float64Array && configs.qz.length === r.dof, `${name} has qz`);
  for (let k = 0; k < 10; k++) {
    const q = Array.from({ length: r.dof }, (_, i) => Math.sin(1.3 * k + 0.7 * i));
    assert.ok(maxdiff(again.fkine(q), r.fkine(q)) < 1e-15, `${name} round-trip`);
    assert.ok(maxdiff(other.fkine(q), r.fkine(q)) < 1e-12, `${name} conversion`);
    checks += 2;
  }
}

// typed arrays are array-likes everywhere, also inside a description
const I4 = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.1, 0.2, 0.3, 1]);
const typed = new pkg.Robot({ convention: 'standard', links: [{ joint: 'R', a: 1, qlim: new Float64Array([-1, 1]) }], base: I4, tool: I4 });
assert.ok(maxdiff(typed.fkine([0]).subarray(12, 15), [1.2, 0.4, 0.6]) < 1e-15); checks++;

// a matrix of the wrong shape is said in rows when it came as rows
for (const [m, want] of [
  [[[1, 0, 0], [0, 1, 0], [0, 0, 1]], 'T: a 4x4 matrix is 16 numbers column-major or 4 nested rows; got 3 rows'],
  [[[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 0]], 'T: row 0 of a 4x4 matrix must have 4 numbers, got 3'],
]) {
  assert.throws(() => pkg.transformInverse(m), (e) => e instanceof Error && e.message === want, want); checks++;
}

// numeric vectors inside result objects are Float64Arrays too (README), values checked by hand:
// rotX(0.3) is ZYX (yaw, pitch, roll) = (0, 0, 0.3); a screw of 1 rad about x through (0, 1, 0)
// with 0.5 along it: trotX(1) moved by (0, 1, 0) there and back, then shifted 0.5 along x
{
  const info = pkg.matrixToEulerInfo('ZYX', pkg.rotX(0.3));
  assert.ok(info.angles instanceof Float64Array && maxdiff(info.angles, [0, 0, 0.3]) < 1e-15 && info.gimbalLock === false, JSON.stringify(info)); checks++;
  const c = Math.cos(1), s = Math.sin(1);
  // T = Trans(0.5, 0, 0) Trans(0, 1, 0) RotX(1) Trans(0, -1, 0): p = (0.5, 1 - c, -s)
  const T = [1, 0, 0, 0, 0, c, s, 0, 0, -s, c, 0, 0.5, 1 - c, -s, 1];
  const sc = pkg.screw(T);
  assert.ok(sc.axis instanceof Float64Array && sc.point instanceof Float64Array, 'screw axis and point are Float64Arrays'); checks++;
  assert.ok(maxdiff(sc.axis, [1, 0, 0]) < 1e-12 && Math.abs(sc.point[1] - 1) < 1e-12 && Math.abs(sc.point[2]) < 1e-12, JSON.stringify({ axis: Array.from(sc.axis), point: Array.from(sc.point) })); checks++;
  assert.ok(Math.abs(sc.angle - 1) < 1e-12 && Math.abs(sc.translation - 0.5) < 1e-12 && Math.abs(sc.pitch - 0.5) < 1e-12, JSON.stringify(sc)); checks++;
}
throwsNaming(() => new pkg.Robot({ convention: 'standard', links: [{}], base: new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, NaN, 0, 0, 1]) }), 'base', 'NaN inside a typed base');

// Puma 560 golden values (roboticstoolbox-python): fkine(qn) position and manipulability
const qn = puma.configurations().qn;
const T = puma.fkine(qn);
assert.ok(maxdiff([T[12], T[13], T[14]], [0.5963, -0.15005, 0.65748]) < 5e-5);
assert.ok(Math.abs(puma.manipulability(qn) - 0.0786) < 5e-5);
assert.strictEqual(puma.singularity(puma.configurations().qr).rank, 5);
const wrist = puma.singularity([0.1, 0.5, -0.3, 0.4, 0, 0.2]);
assert.ok(wrist.singular && wrist.causes.some((c) => /joints 4 and 6 .*collinear/.test(c)), JSON.stringify(wrist.causes));
checks += 4;

// robot.state(q): one call with what a viewer draws; its tool orientation in every form, each
// turned back into a rotation here in plain JS (independently of the core) and compared with R
{
  const colMajor3 = (m) => [m[0][0], m[1][0], m[2][0], m[0][1], m[1][1], m[2][1], m[0][2], m[1][2], m[2][2]];
  const mul3 = (a, b) => a.map((row) => [0, 1, 2].map((j) => row[0] * b[0][j] + row[1] * b[1][j] + row[2] * b[2][j]));
  const rx = (t) => [[1, 0, 0], [0, Math.cos(t), -Math.sin(t)], [0, Math.sin(t), Math.cos(t)]];
  const ry = (t) => [[Math.cos(t), 0, Math.sin(t)], [0, 1, 0], [-Math.sin(t), 0, Math.cos(t)]];
  const rz = (t) => [[Math.cos(t), -Math.sin(t), 0], [Math.sin(t), Math.cos(t), 0], [0, 0, 1]];
  for (const q of [[0.1, 0.2, 0.3, 0.4, 0.5, 0.6], [-1.2, 0.7, -0.4, 2.1, -0.9, 1.5], [0, 0, 0, 0, 0, 0]]) {
    const st = puma.state(q);
    assert.ok(maxdiff(st.pose, puma.fkine(q)) < 1e-15 && maxdiff(st.jacobian, puma.jacob0(q)) < 1e-15);
    const R = st.rotation, o = st.orientation;
    assert.ok(o instanceof Float64Array && o.length === 20);
    const [r, p, y] = o.subarray(0, 3); // Rz(yaw) Ry(pitch) Rx(roll)
    assert.ok(maxdiff(colMajor3(mul3(mul3(rz(y), ry(p)), rx(r))), R) < 1e-12, 'rpy zyx');
    const [r2, p2, y2] = o.subarray(3, 6); // Rx(yaw) Ry(pitch) Rz(roll)
    assert.ok(maxdiff(colMajor3(mul3(mul3(rx(y2), ry(p2)), rz(r2))), R) < 1e-12, 'rpy xyz');
    const [r3, p3, y3] = o.subarray(6, 9); // Ry(yaw) Rx(pitch) Rz(roll)
    assert.ok(maxdiff(colMajor3(mul3(mul3(ry(y3), rx(p3)), rz(r3))), R) < 1e-12, 'rpy yxz');
    const [a, b, c] = o.subarray(9, 12); // intrinsic ZYZ: Rz(a) Ry(b) Rz(c)
    assert.ok(maxdiff(colMajor3(mul3(mul3(rz(a), ry(b)), rz(c))), R) < 1e-12, 'zyz');
    const [w, x, yq, z] = o.subarray(12, 16);
    assert.ok(Math.abs(w * w + x * x + yq * yq + z * z - 1) < 1e-12 && w >= 0);
    const Rq = [[1 - 2 * (yq * yq + z * z), 2 * (x * yq - w * z), 2 * (x * z + w * yq)], [2 * (x * yq + w * z), 1 - 2 * (x * x + z * z), 2 * (yq * z - w * x)], [2 * (x * z - w * yq), 2 * (yq * z + w * x), 1 - 2 * (x * x + yq * yq)]];
    assert.ok(maxdiff(colMajor3(Rq), R) < 1e-12, 'quaternion');
    const [kx, ky, kz, th] = o.subarray(16, 20); // Rodrigues
    const K = [[0, -kz, ky], [kz, 0, -kx], [-ky, kx, 0]], K2 = mul3(K, K);
    const Ra = [0, 1, 2].map((i) => [0, 1, 2].map((j) => (i === j ? 1 : 0) + Math.sin(th) * K[i][j] + (1 - Math.cos(th)) * K2[i][j]));
    assert.ok(maxdiff(colMajor3(Ra), R) < 1e-12 && th >= 0 && th <= Math.PI, 'axis-angle');
    checks += 8;
  }
}

console.log(`api.test: ${checks} checks passed (${bad.length} bad inputs rejected by name, no traps)`);
