// The "beyond the serial arm" JS API through the generated CommonJS package: symbolic forward
// kinematics, frame trees and the vehicle example, Delta and five-bar, tendons, workspaces.
// Results are checked against independent computation done here in plain JS (numeric fkine,
// explicit matrix products, the constraint equations); bad input must throw an Error naming the
// argument, never trap.
// usage: node tests/node/extras.test.cjs [path/to/armature.js]
'use strict';
const assert = require('assert');
const path = require('path');
const pkg = require(process.argv[2] ? path.resolve(process.argv[2]) : path.join(__dirname, '../../target/pkg-node/armature.js'));

let checks = 0;
const results = [];
function test(name, fn) {
  try {
    fn();
    results.push([name, null]);
  } catch (e) {
    results.push([name, e]);
  }
}
const close = (a, b, tol, what) => {
  assert.strictEqual(a.length, b.length, `${what}: length ${a.length} vs ${b.length}`);
  for (let i = 0; i < a.length; i++) assert.ok(Math.abs(a[i] - b[i]) <= tol, `${what}[${i}]: ${a[i]} vs ${b[i]}`);
  checks++;
};
function throwsNaming(fn, arg, what) {
  let err = null;
  try { fn(); } catch (e) { err = e; }
  assert.ok(err, `${what}: expected an Error naming ${arg}`);
  assert.ok(err instanceof Error, `${what}: threw a non-Error ${err}`);
  assert.ok(!(err instanceof WebAssembly.RuntimeError), `${what}: trapped: ${err.message}`);
  assert.ok(err.message.startsWith(arg), `${what}: message "${err.message}" does not start with "${arg}"`);
  checks++;
}
// column-major 4x4 helpers
const mul4 = (a, b) => { const o = new Array(16).fill(0); for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) for (let k = 0; k < 4; k++) o[4 * c + r] += a[4 * k + r] * b[4 * c + k]; return o; };
const rotz = (t) => [Math.cos(t), Math.sin(t), 0, 0, -Math.sin(t), Math.cos(t), 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
const rotx = (t) => [1, 0, 0, 0, 0, Math.cos(t), Math.sin(t), 0, 0, -Math.sin(t), Math.cos(t), 0, 0, 0, 0, 1];
const transl = (x, y, z) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1];
const apply = (m, p) => [0, 1, 2].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
let seed = 12345;
const rand = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed / 2147483648; };

// ---------------------------------------------------------------------------------------------
test('symbolic fkine evaluates to numeric fkine (plain-JS evaluator of the plain strings)', () => {
  // evaluate the `plain` strings ourselves: c1 -> cos(theta_1), s23 -> sin(theta_2 + theta_3), a2, d4
  for (const name of ['puma560', 'puma560_modified', 'stanford', 'planar3', 'ur5']) {
    const robot = pkg.Robot.preset(name);
    const desc = robot.description();
    const sym = pkg.symbolicFkine(desc);
    const viaMethod = robot.symbolicFkine();
    assert.deepStrictEqual(viaMethod.total.plain, sym.total.plain);
    assert.strictEqual(sym.links.length, robot.dof);
    const modified = desc.convention === 'modified';
    for (let k = 0; k < 5; k++) {
      const q = desc.links.map(() => (rand() - 0.5) * 4);
      const theta = desc.links.map((l, i) => (l.joint === 'P' ? 0 : l.theta + q[i]));
      const value = (tok) => {
        const m = /^([csad])(\d+)$/.exec(tok);
        if (!m) return Number(tok);
        const idx = m[2].split('').map(Number);
        if (m[1] === 'c') return Math.cos(idx.reduce((s, j) => s + theta[j - 1], 0));
        if (m[1] === 's') return Math.sin(idx.reduce((s, j) => s + theta[j - 1], 0));
        const j = Number(m[2]);
        if (m[1] === 'a') return desc.links[modified ? j : j - 1].a;
        const l = desc.links[j - 1];
        return l.d + (l.joint === 'P' ? q[j - 1] : 0);
      };
      const evalPlain = (s) => s.replace(/ - /g, ' + -').split(' + ').reduce((acc, term) => {
        let sign = 1;
        if (term.startsWith('-')) { sign = -1; term = term.slice(1); }
        return acc + sign * term.split('*').reduce((p, f) => p * value(f), 1);
      }, 0);
      const T = [];
      for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) T.push(evalPlain(sym.total.plain[r][c]));
      // fkine = base * 0T_n * tool
      const base = pkg.transformInverse(desc.base), tool = pkg.transformInverse(desc.tool);
      const want = mul4(mul4(base, Array.from(robot.fkine(q))), tool);
      close(T, want, 1e-9, `${name} 0T_n`);
    }
    assert.ok(sym.total.mathml.startsWith('<math'), 'mathml element');
    assert.ok(sym.total.latex.includes('\\begin{bmatrix}'), 'latex matrix');
  }
  const planar = pkg.symbolicFkine(pkg.Robot.preset('planar3').description());
  assert.strictEqual(planar.total.entries[0][0], 'c_{123}');
  checks++;
  throwsNaming(() => pkg.symbolicFkine({ convention: 'standard', links: [{ joint: 'X' }] }), 'links[0].joint', 'bad joint');
  throwsNaming(() => pkg.symbolicFkine(undefined), 'description', 'missing description');
});

// ---------------------------------------------------------------------------------------------
test('frame tree equals explicit products; sensor points into the world', () => {
  const tree = new pkg.FrameTree();
  const wa = mul4(transl(1, 2, 0), rotz(0.7));
  const ab = mul4(transl(0, 0.5, 0.2), rotx(-0.4));
  tree.addFrame('a', 'world', wa);
  tree.addFrame('b', 'a', ab);
  const wb = mul4(wa, ab);
  close(Array.from(tree.transform('b', 'world')), wb, 1e-12, 'world_T_b');
  close(Array.from(tree.transformPoint('b', 'world', [1, 2, 3])), apply(wb, [1, 2, 3]), 1e-12, 'point');
  close(Array.from(tree.transformVector('b', 'world', [1, 0, 0])), apply(wb, [1, 0, 0]).map((x, i) => x - wb[12 + i]), 1e-12, 'vector');
  // b_T_world composed with world_T_b is I
  close(mul4(Array.from(tree.transform('world', 'b')), wb), transl(0, 0, 0), 1e-12, 'inverse');
  tree.setTransform('a', transl(0, 0, 1));
  close(Array.from(tree.transformPoint('b', 'world', [0, 0, 0])), [0, 0.5, 1.2], 1e-12, 'after setTransform');
  assert.strictEqual(tree.frames().length, 3);
  assert.strictEqual(tree.worldTransforms().length, 48);
  throwsNaming(() => tree.addFrame('a', 'world', transl(0, 0, 0)), 'name', 'duplicate');
  throwsNaming(() => tree.addFrame('c', 'nowhere', transl(0, 0, 0)), 'parent', 'unknown parent');
  throwsNaming(() => tree.addFrame('c', 'world', [1, 2, 3]), 'T', 'bad T');
  throwsNaming(() => tree.addFrame(undefined, 'world', transl(0, 0, 0)), 'name', 'undefined name');
  throwsNaming(() => tree.transform('a', 'x'), 'to', 'unknown to');
  throwsNaming(() => tree.transformPoint('a', 'b', [1, 2]), 'p', 'short point');
  throwsNaming(() => tree.setVelocity('a', [1, 2, 3]), 'twist', 'short twist');
  throwsNaming(() => tree.advance(NaN), 'dt', 'NaN dt');
});

test('vehicle: driving the base moves the arm and sensors with it', () => {
  const m = new pkg.MobileManipulator();
  const q = [0.3, -1.0, 0.8, 0.2, 1.1, -0.5];
  m.setJoints(q);
  m.drive(0.5, 0.2, 3.0);
  const [x, y, h] = m.basePose();
  // the unicycle arc, by hand: radius v / omega
  const r = 0.5 / 0.2;
  close([x, y, h], [r * Math.sin(0.6), r * (1 - Math.cos(0.6)), 0.6], 1e-12, 'pose');
  // world_T_tool = world_T_base * base_T_mount * fkine(q), mount = Trans(0.25, 0, 0.40)
  const arm = m.robot();
  const want = mul4(mul4(mul4(transl(x, y, 0), rotz(h)), transl(0.25, 0, 0.4)), Array.from(arm.fkine(q)));
  close(Array.from(m.transform('tool', 'world')), want, 1e-12, 'tool in world');
  const names = m.frames().map((f) => f.name);
  for (const n of ['base', 'lidar', 'imu', 'camera', 'link6', 'tool']) assert.ok(names.includes(n), n);
  throwsNaming(() => m.setJoints([1, 2]), 'q', 'short q');
  throwsNaming(() => m.drive(NaN, 0, 1), 'v', 'NaN v');
});

// ---------------------------------------------------------------------------------------------
let failed = 0;
for (const [name, err] of results) {
  if (err) {
    failed++;
    console.error(`FAIL ${name}\n  ${err && err.stack ? err.stack : err}`);
  }
}
console.log(`extras.test.cjs: ${results.length - failed}/${results.length} tests passed, ${checks} checks${failed ? `, ${failed} FAILED` : ''}`);
process.exit(failed ? 1 : 0);
