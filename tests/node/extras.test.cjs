// The "beyond the serial arm" JS API through the generated CommonJS package: symbolic forward
// kinematics, frame trees and the vehicle example, Delta and five-bar, tendons, workspaces.
// Results are checked against independent computation done here in plain JS (numeric fkine,
// explicit matrix products, the constraint equations); bad input must throw an Error naming the
// argument, never trap.
// usage: node tests/node/extras.test.cjs [path/to/armature.js]
'use strict';
const assert = require('assert');
const { assertThrowsNaming } = require('./expect-error.cjs');
const path = require('path');
const pkg = require(process.argv[2] ? path.resolve(process.argv[2]) : path.join(__dirname, '../../target/pkg-node-extras/armature.js'));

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
  assertThrowsNaming(fn, arg, what);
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
test('symbolic fkine evaluates to numeric fkine (a plain-JS evaluator of the LaTeX entries)', () => {
  // evaluate the LaTeX ourselves: c_{1} -> cos(theta_1), s_{23} -> sin(theta_2 + theta_3), a_{2}, d_{4}
  for (const name of ['puma560', 'puma560_modified', 'stanford', 'planar3', 'ur5', 'cobra600', 'panda']) {
    const robot = pkg.Robot.preset(name);
    const desc = robot.description();
    const sym = pkg.symbolicFkine(desc);
    const viaMethod = robot.symbolicFkine();
    assert.deepStrictEqual(viaMethod.total.entries, sym.total.entries);
    assert.strictEqual(sym.links.length, robot.dof);
    const modified = desc.convention === 'modified';
    for (let k = 0; k < 5; k++) {
      const q = desc.links.map(() => (rand() - 0.5) * 4);
      const theta = desc.links.map((l, i) => (l.joint === 'P' ? 0 : l.theta + q[i]));
      const angle = (sub) => {
        // "23" = theta_2 + theta_3, "9,10" for joints from 10 on, "1+2-4" with explicit signs
        if (/^[0-9,]+$/.test(sub)) return (sub.includes(',') ? sub.split(',') : sub.split('')).reduce((s, j) => s + theta[Number(j) - 1], 0);
        return (sub.match(/[+-]?\d+/g) || []).reduce((s, t) => s + Math.sign(Number(t) || 1) * theta[Math.abs(Number(t)) - 1], 0);
      };
      const value = (tok) => {
        const m = /^([csad])_\{([^}]*)\}$/.exec(tok);
        if (!m) { assert.ok(/^[0-9.]+$/.test(tok), `token ${tok}`); return Number(tok); }
        if (m[1] === 'c') return Math.cos(angle(m[2]));
        if (m[1] === 's') return Math.sin(angle(m[2]));
        const j = Number(m[2]);
        if (m[1] === 'a') return desc.links[modified ? j : j - 1].a;
        const l = desc.links[j - 1];
        return l.d + (l.joint === 'P' ? q[j - 1] : 0);
      };
      const evalLatex = (s) => s.replace(/ - /g, ' + -').split(' + ').reduce((acc, term) => {
        let sign = 1;
        if (term.startsWith('-')) { sign = -1; term = term.slice(1); }
        return acc + sign * term.split(' ').reduce((p, f) => p * value(f), 1);
      }, 0);
      const T = [];
      for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) T.push(evalLatex(sym.total.entries[r][c]));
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
  throwsNaming(() => tree.advance('1'), 'dt', 'a string is not a number');
  throwsNaming(() => tree.has(undefined), 'name', 'has(undefined)');
  assert.ok(tree.has('b') && !tree.has('c'));
  // optional targets: filled and returned
  const out = new Float64Array(16), p = new Float64Array(3), all = new Float64Array(48);
  assert.strictEqual(tree.transform('b', 'world', out), out);
  close(Array.from(out), mul4(transl(0, 0, 1), ab), 1e-12, 'transform into out');
  assert.strictEqual(tree.transformPoint('b', 'world', [0, 0, 0], p), p);
  close(Array.from(p), [0, 0.5, 1.2], 1e-12, 'point into out');
  assert.strictEqual(tree.worldTransforms(all), all);
  throwsNaming(() => tree.transform('b', 'world', new Float64Array(15)), 'out', 'short out');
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
  close(Array.from(m.tree().transform('tool', 'world')), want, 1e-12, 'tool in world');
  // a lidar return 4 m ahead, into the world: world_T_base * Trans(-0.2, 0, 0.8) * p
  const lidar = mul4(mul4(transl(x, y, 0), rotz(h)), transl(-0.2, 0, 0.8));
  close(Array.from(m.tree().transformPoint('lidar', 'world', [4, 0, 0])), apply(lidar, [4, 0, 0]), 1e-12, 'lidar point');
  const names = m.tree().frames().map((f) => f.name);
  for (const n of ['base', 'lidar', 'imu', 'camera', 'link6', 'tool']) assert.ok(names.includes(n), n);
  throwsNaming(() => m.setJoints([1, 2]), 'q', 'short q');
  throwsNaming(() => m.drive(NaN, 0, 1), 'v', 'NaN v');
});

// ---------------------------------------------------------------------------------------------
test('Delta: FK(IK(x)) = x over the workspace, loop closure checked in JS, honest statuses', () => {
  const d = new pkg.Delta();
  const P = d.params();
  const ws = d.workspace(300, 4);
  const k = ws.measure.length;
  assert.ok(k > 200 && ws.points.length === 3 * k, `workspace gave ${k} points`);
  let checked = 0;
  for (let n = 0; n < k; n++) {
    const p = Array.from(ws.points.subarray(3 * n, 3 * n + 3));
    const ik = d.ikine(p);
    if (!ik.reachable) { assert.ok(typeof ik.reason === 'string' && ik.angles === null); continue; }
    // the loop-closure equations, written out here: |P + r_i - J_i| = l
    for (let i = 0; i < 3; i++) {
      const phi = (2 * Math.PI * i) / 3, t = ik.angles[i];
      const rad = P.baseRadius + P.upperArm * Math.cos(t);
      const J = [Math.cos(phi) * rad, Math.sin(phi) * rad, -P.upperArm * Math.sin(t)];
      const E = [p[0] + Math.cos(phi) * P.effectorRadius, p[1] + Math.sin(phi) * P.effectorRadius, p[2]];
      assert.ok(Math.abs(Math.hypot(E[0] - J[0], E[1] - J[1], E[2] - J[2]) - P.forearm) < 1e-9, 'forearm length');
    }
    const fk = d.fkine(ik.angles);
    close(Array.from(fk.position), p, 1e-8, 'FK(IK(x))');
    checked++;
  }
  assert.ok(checked > 150, `checked ${checked}`);
  const far = d.ikine([0, 0, -5]);
  assert.strictEqual(far.reachable, false);
  assert.ok(/reach/.test(far.reason));
  const two = d.fkine([0.3, 0.4, 0.5]);
  assert.strictEqual(two.solutions.length, 6);
  assert.strictEqual(two.chosen, 0);
  const g = d.geometry([0.3, 0.4, 0.5]);
  assert.strictEqual(g.elbows.length, 9);
  const s = d.singularity(two.position, [0.3, 0.4, 0.5]);
  assert.strictEqual(s.singular, false);
  assert.strictEqual(s.jacobian.length, 9);
  throwsNaming(() => new pkg.Delta({ forearm: -1 }), 'params.forearm', 'negative forearm');
  throwsNaming(() => new pkg.Delta({ forarm: 1 }), 'params.forarm', 'misspelt field');
  throwsNaming(() => new pkg.Delta({ limits: [0, NaN] }), 'params.limits', 'NaN limit');
  throwsNaming(() => d.workspace(200001, 0), 'count', 'too many samples');
  throwsNaming(() => d.ikine([0, 0]), 'xyz', 'short xyz');
  throwsNaming(() => d.fkine([0, NaN, 0]), 'angles', 'NaN angle');
  throwsNaming(() => d.workspace(-1, 0), 'count', 'negative count');
});

test('five-bar: FK(IK(x)) = x on the workspace grid, singular pose reported', () => {
  const f = new pkg.FiveBar({ base: 0.2, proximal: [0.2, 0.2], distal: [0.3, 0.3] });
  const g = f.workspace(30);
  let checked = 0;
  for (let iy = 0; iy < g.ny; iy++) for (let ix = 0; ix < g.nx; ix++) {
    const c = g.cells[iy * g.nx + ix];
    const x = g.xmin + (ix + 0.5) * g.cell, y = g.ymin + (iy + 0.5) * g.cell;
    // independently: reachable iff both |P - A_i| in [|a - b|, a + b] and, with the elbows of
    // the default working mode [1, -1] (law of cosines: E = A + a [cos(phi + s g), sin(phi + s g)],
    // phi the direction of P - A, cos g = (a^2 + r^2 - b^2) / (2 a r)), P lies left of E1 -> E2
    // (the default assembly mode 1)
    const elbows = [];
    const inReach = [[-0.1, 1], [0.1, -1]].every(([ax, s]) => {
      const r = Math.hypot(x - ax, y);
      const g = Math.acos(Math.max(-1, Math.min(1, (0.04 + r * r - 0.09) / (0.4 * r))));
      const t = Math.atan2(y, x - ax) + s * g;
      elbows.push([ax + 0.2 * Math.cos(t), 0.2 * Math.sin(t)]);
      return r >= 0.1 && r <= 0.5;
    });
    const [e1, e2] = elbows;
    const ok = inReach && (e2[0] - e1[0]) * (y - e1[1]) - (e2[1] - e1[1]) * (x - e1[0]) > 0;
    assert.strictEqual(c !== 0, ok, `cell ${ix},${iy}`);
    if (!ok) continue;
    const ik = f.ikine([x, y]);
    assert.ok(ik.reachable);
    // forward kinematics of the answer, in the assembly mode, gives the point back
    const fk = f.fkine(ik.angles);
    assert.ok(Math.hypot(fk.position[0] - x, fk.position[1] - y) < 1e-9, 'FK(IK(x))');
    checked++;
  }
  assert.ok(checked > 100);
  const aligned = f.fkine([Math.PI, 0]);
  assert.strictEqual(aligned.solutions.length, 2);
  assert.ok(f.singularity(aligned.position, [Math.PI, 0]).singular);
  throwsNaming(() => new pkg.FiveBar({ workingMode: [1, 2] }), 'params.workingMode[1]', 'bad mode');
  throwsNaming(() => new pkg.FiveBar({ distal: [0.3, -0.3] }), 'params.distal[1]', 'negative length');
  throwsNaming(() => f.workspace(1001), 'resolution', 'resolution too large');
  throwsNaming(() => new pkg.FiveBar({ limits: [[0, 1]] }), 'params.limits', 'bad limits');
  throwsNaming(() => f.ikine([1]), 'xy', 'short xy');
});

test('mechanism counts', () => {
  assert.strictEqual(pkg.grueblerKutzbach('planar', 5, [1, 1, 1, 1, 1]), 2);
  assert.strictEqual(pkg.grueblerKutzbach('spatial', 7, [1, 1, 1, 1, 1, 1]), 6);
  assert.strictEqual(pkg.mechanismLoops(14, 18), 5);
  assert.strictEqual(pkg.parallelConnectivitySum('spatial', 6), 36);
  checks += 4;
  throwsNaming(() => pkg.grueblerKutzbach('curved', 5, [1]), 'space', 'unknown space');
});

test('tendons: map and inverse are the circuit equations; bad routings are clear errors', () => {
  const routing = [
    { radii: [0.01, 0.008], signs: [1, 1] },
    { radii: [0.01, 0.008], signs: [1, -1] },
    { radii: [0.012, 0], signs: [-1, 0] },
  ];
  const q = [0.4, -0.7];
  const m = pkg.tendonMap(routing, q);
  // the lecture: theta_{j,0} = theta_1 +- (r_{j+1} / r_j) theta_2
  close(Array.from(m.pulleyAngles), [0.4 + 0.8 * -0.7, 0.4 - 0.8 * -0.7, -0.4], 1e-15, 'pulley angles');
  close(Array.from(pkg.tendonInverse(routing, m.pulleyAngles)), q, 1e-12, 'inverse');
  const v = pkg.tendonValidate(routing);
  assert.ok(v.solvable && v.rank === 2 && v.tensionControllable === true);
  const B = pkg.tendonStructureMatrix(routing);
  // B^T f = 0: the tensions balance (column-major B, 3 x 2)
  for (let i = 0; i < 2; i++) assert.ok(Math.abs([0, 1, 2].reduce((s, k) => s + B[3 * i + k] * v.tensions[k], 0)) < 1e-12);
  const rank1 = [{ radii: [0.01, 0.01], signs: [1, 1] }, { radii: [0.02, 0.02], signs: [1, 1] }];
  assert.strictEqual(pkg.tendonValidate(rank1).solvable, false);
  throwsNaming(() => pkg.tendonInverse(rank1, [0, 0]), 'routing', 'unsolvable');
  throwsNaming(() => pkg.tendonInverse(routing, [0.1, 0.2, 0.3]), 'pulleyAngles', 'inconsistent');
  throwsNaming(() => pkg.tendonMap([{ radii: [0.01, -1], signs: [1, 1] }], q), 'routing[0].radii[1]', 'negative radius');
  throwsNaming(() => pkg.tendonMap(routing, [1]), 'q', 'short q');
  throwsNaming(() => pkg.tendonMap(undefined, q), 'routing', 'missing routing');
  // the { tendons } form, and typed arrays inside, read the same
  close(Array.from(pkg.tendonMap({ tendons: routing.map((t) => ({ radii: Float64Array.from(t.radii), signs: t.signs })) }, q).pulleyAngles), Array.from(m.pulleyAngles), 0, '{ tendons } form');
  throwsNaming(() => pkg.tendonMap([{ radii: [0.01, 'x'], signs: [1, 1] }], q), 'routing[0].radii', 'a string radius');
  throwsNaming(() => pkg.tendonMap([{ radii: [0.01, 0.01], signs: [1, 0.5] }], q), 'routing[0].signs', 'a fractional sign');
  throwsNaming(() => pkg.tendonMap({ tendons: routing, extra: 1 }, q), 'routing.extra', 'unknown field');
});

test('workspace sampling: points are fkine of their q, within limits; planar region', () => {
  const robot = pkg.Robot.preset('puma560');
  const s = robot.sampleWorkspace(100, 3);
  assert.strictEqual(s.measure, 'full');
  const lim = robot.qlim();
  for (let k = 0; k < 100; k++) {
    const q = Array.from(s.q.subarray(6 * k, 6 * k + 6));
    q.forEach((x, i) => assert.ok(x >= lim[2 * i] && x <= lim[2 * i + 1], 'within limits'));
    const T = robot.fkine(q);
    close(Array.from(s.points.subarray(3 * k, 3 * k + 3)), [T[12], T[13], T[14]], 1e-12, 'point');
  }
  const planar = pkg.Robot.preset('planar2');
  const s2 = planar.sampleWorkspace(50, 1);
  assert.strictEqual(s2.measure, 'translational');
  // 2R: |det J| = a1 a2 |sin q2|
  for (let k = 0; k < 50; k++) assert.ok(Math.abs(s2.manipulability[k] - Math.abs(Math.sin(s2.q[2 * k + 1]))) < 1e-12);
  checks++;
  const g = planar.planarWorkspace(20000, 2, 30);
  assert.strictEqual(g.cells.length, g.nx * g.ny);
  assert.ok(g.cells instanceof Float64Array && g.cells.every((c) => c === 0 || c === 1 || c === 2), 'cells: a Float64Array of 0, 1, 2');
  // the centre cell is reached, a corner is not (the disc of radius 2)
  assert.ok(g.cells[Math.floor(g.ny / 2) * g.nx + Math.floor(g.nx / 2)] !== 0 && g.cells[0] === 0);
  throwsNaming(() => robot.planarWorkspace(100, 1, 20), 'robot', 'not planar');
  throwsNaming(() => robot.sampleWorkspace(1.5, 1), 'count', 'fractional count');
  throwsNaming(() => robot.sampleWorkspace(200001, 1), 'count', 'too many samples');
  throwsNaming(() => robot.sampleWorkspace(10, 2 ** 32), 'seed', 'seed too large');
  throwsNaming(() => planar.planarWorkspace(100, 1, 1001), 'resolution', 'resolution too large');
  throwsNaming(() => planar.planarWorkspace(100, 1, 1), 'resolution', 'resolution too small');
  const long = new pkg.Robot({ convention: 'standard', links: Array.from({ length: 100 }, () => ({ a: 0.1 })) });
  throwsNaming(() => long.sampleWorkspace(20001, 1), 'count', 'too many joint values');
  long.free();
  // time budgets: every sampler stops inside its loop (design target: budget + 5 ms; 50 ms more
  // asserted for a loaded machine), says it did not finish, and what it returns is still right
  const delta = new pkg.Delta(), five = new pkg.FiveBar();
  const long200 = new pkg.Robot({ convention: 'standard', links: Array.from({ length: 10 }, () => ({ a: 0.1, alpha: 0.3 })) });
  for (const [what, run] of [
    ['sampleWorkspace', () => long200.sampleWorkspace(200000, 1, 5)],
    ['planarWorkspace', () => planar.planarWorkspace(200000, 1, 1000, 5)],
    ['Delta.workspace', () => delta.workspace(200000, 1, 5)],
    ['FiveBar.workspace', () => five.workspace(1000, 5)],
  ]) {
    run(); // warm up
    const start = Date.now();
    const r = run();
    const ms = Date.now() - start;
    assert.ok(ms < 55, `${what}: ${ms} ms for a 5 ms budget`);
    assert.strictEqual(r.complete, false, `${what} finished 200 000 samples in 5 ms?`);
  }
  const part = long200.sampleWorkspace(200000, 1, 5);
  const n10 = part.q.length / 10;
  assert.ok(n10 > 0 && part.points.length === 3 * n10, 'the samples drawn before the budget ran out');
  const T10 = long200.fkine(part.q.subarray(0, 10));
  close(Array.from(part.points.subarray(0, 3)), [T10[12], T10[13], T10[14]], 1e-12, 'a budgeted sample is fkine(q)');
  assert.strictEqual(long200.sampleWorkspace(10, 1, 1000).complete, true);
  for (const bad of [0, -1, NaN, '5', 5n]) throwsNaming(() => long200.sampleWorkspace(10, 1, bad), 'timeBudgetMs', `timeBudgetMs ${String(bad)}`);
  long200.free(); delta.free(); five.free();
  // the free functions of earlier versions are gone: a freed robot cannot reach wasm through them
  assert.strictEqual(pkg.sampleWorkspace, undefined);
  assert.strictEqual(pkg.planarWorkspace, undefined);
  // 500 000 samples of a 1000-joint arm would be 4 GB of q (it trapped): refused before sampling
  const long1000 = new pkg.Robot({ convention: 'standard', links: new Array(1000).fill({ a: 0.001 }) });
  throwsNaming(() => long1000.sampleWorkspace(500000, 1), 'count', 'samples x joints over the limit');
  long1000.free();
  throwsNaming(() => pkg.symbolicFkine({ convention: 'standard', links: new Array(1e6).fill({}) }), 'description', '10^6 links');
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
