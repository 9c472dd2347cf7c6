// Motion through the package: jtraj, ctraj and robot.ikinePath, each checked against plain-JS
// computations written here (the quintic by its boundary conditions, rtb's trapezoidal profile,
// the quaternion slerp, forward kinematics by bench/dh_plain.cjs), and bad input refused by name.
// usage: node tests/node/motion.test.cjs path/to/package/node/entry.cjs
'use strict';
const assert = require('assert');
const path = require('path');
const { assertThrowsNaming } = require('./expect-error.cjs');
const { PlainDH } = require('../../bench/dh_plain.cjs');

const pkg = require(path.resolve(process.argv[2] || path.join(__dirname, '../../target/package/node/index.cjs')));
const { Robot } = pkg;
let checks = 0;
const ok = (cond, msg) => { assert.ok(cond, msg); checks++; };
const maxdiff = (a, b) => { assert.strictEqual(a.length, b.length); let m = 0; for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i])); return m; };

// ---- jtraj: against the quintic solved from its six boundary conditions (Gaussian elimination)
function solve(A, b) {
  const n = b.length, M = A.map((r, i) => [...r, b[i]]);
  for (let c = 0; c < n; c++) {
    let p = c; for (let r = c + 1; r < n; r++) if (Math.abs(M[r][c]) > Math.abs(M[p][c])) p = r;
    [M[c], M[p]] = [M[p], M[c]];
    for (let r = 0; r < n; r++) if (r !== c) { const f = M[r][c] / M[c][c]; for (let k = c; k <= n; k++) M[r][k] -= f * M[c][k]; }
  }
  return M.map((r, i) => r[n] / r[i]);
}
function quintic(q0, q1, v0, v1, T, t) {
  const c = solve([
    [1, 0, 0, 0, 0, 0], [0, 1, 0, 0, 0, 0], [0, 0, 2, 0, 0, 0],
    [1, T, T ** 2, T ** 3, T ** 4, T ** 5], [0, 1, 2 * T, 3 * T ** 2, 4 * T ** 3, 5 * T ** 4], [0, 0, 2, 6 * T, 12 * T ** 2, 20 * T ** 3],
  ], [q0, v0, 0, q1, v1, 0]);
  return [c.reduce((s, k, i) => s + k * t ** i, 0), c.reduce((s, k, i) => s + (i ? i * k * t ** (i - 1) : 0), 0), c.reduce((s, k, i) => s + (i > 1 ? i * (i - 1) * k * t ** (i - 2) : 0), 0)];
}
{
  const q0 = [0.2, -1, 3], q1 = [1.5, 0.5, -2], v0 = [0.3, 0, -0.1], v1 = [0, 0.4, 0.2];
  const times = Array.from({ length: 26 }, (_, i) => 1.7 * i / 25);
  const r = pkg.jtraj(q0, q1, times, v0, v1);
  ok(r.q instanceof Float64Array && r.q.length === 78 && r.qd.length === 78 && r.qdd.length === 78 && r.t.length === 26, 'jtraj shapes');
  let worst = 0;
  times.forEach((t, i) => { for (let j = 0; j < 3; j++) { const w = quintic(q0[j], q1[j], v0[j], v1[j], 1.7, t); worst = Math.max(worst, Math.abs(r.q[3 * i + j] - w[0]), Math.abs(r.qd[3 * i + j] - w[1]), Math.abs(r.qdd[3 * i + j] - w[2]) / 10); } });
  ok(worst < 1e-10, `jtraj with times and boundary velocities matches the quintic (worst ${worst})`);
  // a count: [0, 1], rest to rest; q at tau = 0.25 is q0 + (q1 - q0)(10 tau^3 - 15 tau^4 + 6 tau^5)
  const c = pkg.jtraj(q0, q1, 5);
  const s = 10 * 0.25 ** 3 - 15 * 0.25 ** 4 + 6 * 0.25 ** 5;
  ok(maxdiff(c.t, [0, 0.25, 0.5, 0.75, 1]) === 0, 'jtraj count times');
  ok(maxdiff(c.q.subarray(3, 6), q0.map((a, j) => a + (q1[j] - a) * s)) < 1e-15, 'jtraj count at tau = 1/4');
  ok(maxdiff(c.q.subarray(12), q1) < 1e-15 && maxdiff(c.q.subarray(0, 3), q0) === 0, 'jtraj endpoints');
  ok(maxdiff(c.qd.subarray(0, 3), [0, 0, 0]) === 0 && maxdiff(c.qdd.subarray(12), [0, 0, 0]) < 1e-12, 'jtraj rests at the ends');
}

// ---- ctraj: rtb's trapezoidal s, straight line, slerp
const rpyPose = (r, p, y, x) => { // Rz(y) Ry(p) Rx(r), translation x; column-major
  const [cr, sr, cp, sp, cy, sy] = [Math.cos(r), Math.sin(r), Math.cos(p), Math.sin(p), Math.cos(y), Math.sin(y)];
  const R = [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr], [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr], [-sp, cp * sr, cp * cr]];
  const T = new Float64Array(16); for (let c = 0; c < 3; c++) for (let i = 0; i < 3; i++) T[4 * c + i] = R[i][c];
  T[12] = x[0]; T[13] = x[1]; T[14] = x[2]; T[15] = 1; return T;
};
function quatOf(T, o = 0) { // [w, x, y, z] of the rotation in T (column-major) at offset o
  const m = (i, j) => T[o + 4 * j + i];
  const w = Math.sqrt(Math.max(0, 1 + m(0, 0) + m(1, 1) + m(2, 2))) / 2;
  const x = Math.sqrt(Math.max(0, 1 + m(0, 0) - m(1, 1) - m(2, 2))) / 2 * Math.sign(m(2, 1) - m(1, 2) || 1);
  const y = Math.sqrt(Math.max(0, 1 - m(0, 0) + m(1, 1) - m(2, 2))) / 2 * Math.sign(m(0, 2) - m(2, 0) || 1);
  const z = Math.sqrt(Math.max(0, 1 - m(0, 0) - m(1, 1) + m(2, 2))) / 2 * Math.sign(m(1, 0) - m(0, 1) || 1);
  return [w, x, y, z];
}
{
  const A = rpyPose(0.1, 0.2, 0.3, [0.5, -0.2, 0.4]), B = rpyPose(-0.8, 0.6, 2.2, [-0.1, 0.6, 0.9]);
  const n = 16, P = pkg.ctraj(A, B, n);
  ok(P instanceof Float64Array && P.length === 16 * n, 'ctraj shape');
  ok(maxdiff(P.subarray(0, 16), A) < 1e-15 && maxdiff(P.subarray(16 * (n - 1)), B) < 1e-14, 'ctraj endpoints');
  const tf = n - 1, V = 1.5 / tf, tb = tf / 3, a = V / tb;
  const sOf = (t) => (t <= tb ? a / 2 * t * t : t <= tf - tb ? (1 - V * tf) / 2 + V * t : 1 - a / 2 * tf * tf + a * tf * t - a / 2 * t * t);
  const qa = quatOf(A); let qb = quatOf(B);
  let dot = qa.reduce((s, x, i) => s + x * qb[i], 0);
  if (dot < 0) { qb = qb.map((x) => -x); dot = -dot; }
  const th = Math.acos(Math.min(1, dot));
  let worstLine = 0, worstS = 0, worstQ = 0;
  for (let i = 0; i < n; i++) {
    const s = sOf(i), o = 16 * i;
    for (let k = 0; k < 3; k++) worstLine = Math.max(worstLine, Math.abs(P[o + 12 + k] - ((1 - s) * A[12 + k] + s * B[12 + k])));
    const d = [0, 1, 2].map((k) => B[12 + k] - A[12 + k]), p = [0, 1, 2].map((k) => P[o + 12 + k] - A[12 + k]);
    worstS = Math.max(worstS, Math.abs(p.reduce((t, x, k) => t + x * d[k], 0) / d.reduce((t, x) => t + x * x, 0) - s));
    const want = qa.map((x, k) => (Math.sin((1 - s) * th) * x + Math.sin(s * th) * qb[k]) / Math.sin(th));
    let got = quatOf(P, o); if (got.reduce((t, x, k) => t + x * want[k], 0) < 0) got = got.map((x) => -x);
    worstQ = Math.max(worstQ, maxdiff(got, want));
  }
  ok(worstLine < 1e-14 && worstS < 1e-13, `ctraj positions on the line at rtb's trapezoidal s (${worstLine}, ${worstS})`);
  ok(worstQ < 1e-12, `ctraj rotations are the shortest-arc slerp (${worstQ})`);
  const out = new Float64Array(16 * n);
  ok(pkg.ctraj(A, B, n, out) === out && maxdiff(out, P) === 0, 'ctraj into out');
  const byTime = pkg.ctraj(A, B, Array.from({ length: n }, (_, i) => 0.2 * i));
  ok(maxdiff(byTime, P) < 1e-14, 'ctraj with times: the same profile on t / max t');
}

// ---- ikinePath: each pose reproduced (plain-JS fkine), on one branch
{
  const puma = Robot.preset('puma560');
  const plain = new PlainDH(puma.description());
  const fk = (q) => { const o = new Float64Array(16); plain.fkine(q, o); return o; };
  const qa = [0, 0.6, -2.6, 0.1, 0.7, 0.2], qb = [0.4, 0.3, -2.9, -0.2, 0.9, 0.5];
  const n = 50, P = pkg.ctraj(fk(qa), fk(qb), n);
  const r = puma.ikinePath(P, qa);
  ok(r.solver === 'closed form' && r.reached === n && r.success.every(Boolean) && r.jump.every((j) => !j), 'Puma line: every pose, no jump');
  let worst = 0;
  for (let i = 0; i < n; i++) worst = Math.max(worst, maxdiff(fk(r.q.subarray(6 * i, 6 * i + 6)), P.subarray(16 * i, 16 * i + 16)));
  ok(worst < 1e-9, `Puma line reproduced to ${worst}`);
  ok(Math.max(...r.step) < 0.1 && maxdiff(r.q.subarray(6 * (n - 1)), qb) < 1e-8, 'Puma line: small steps, ends at qb');
  // through the wrist singularity q5 = 0: flagged, still on one branch
  const qc = [0, 0.6, -2.6, 0.8, 0.3, 0.2], qd = [0, 0.6, -2.6, 0.8, -0.3, 0.2];
  const w = puma.ikinePath(pkg.ctraj(fk(qc), fk(qd), 41), qc);
  ok(w.singular[20] && w.manipulability[20] < 1e-9 && w.manipulability[0] > 1e-3, 'the wrist singularity is flagged');
  ok(w.jump.every((j) => !j) && w.success.every(Boolean), 'no jump through the wrist singularity');
  // an unreachable pose: not reached, the arm holds
  const far = Float64Array.from([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1]);
  const u = puma.ikinePath(far, qa);
  ok(!u.success[0] && u.reached === 0 && maxdiff(u.q, qa) === 0, 'unreachable: success false, q held');
  // Panda (7 joints): numerical, seeded at the previous q
  const panda = Robot.preset('panda');
  const pp = new PlainDH(panda.description());
  const pfk = (q) => { const o = new Float64Array(16); pp.fkine(q, o); return o; };
  const q7a = [0, -0.3, 0, -2.2, 0, 2, 0.8], q7b = [0.3, -0.1, 0.2, -1.9, 0.1, 1.9, 0.6];
  const P7 = pkg.ctraj(pfk(q7a), pfk(q7b), 30), r7 = panda.ikinePath(P7, q7a);
  let w7 = 0;
  for (let i = 0; i < 30; i++) w7 = Math.max(w7, maxdiff(pfk(r7.q.subarray(7 * i, 7 * i + 7)), P7.subarray(16 * i, 16 * i + 16)));
  ok(r7.solver === 'lm' && r7.reached === 30 && w7 < 1e-9 && Math.max(...r7.step) < 0.2, `Panda line (numerical) reproduced to ${w7}`);
  // a 2R arm whose elbow bends one way: past its base it must change elbow: one jump
  const arm = new Robot({ convention: 'standard', links: [{ a: 1 }, { a: 1, qlim: [0, Math.PI] }] });
  const T = (x, y) => Float64Array.from([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, 0, 1]);
  const start = arm.ikineAll(T(0.01, -1.2)).find((s) => s.withinLimits).q;
  const j = arm.ikinePath(pkg.ctraj(T(0.01, -1.2), T(0.01, 1.2), 30), start);
  ok(j.jump.filter(Boolean).length === 1 && Math.max(...j.step) > 2.5 && j.withinLimits.every(Boolean), 'the 2R elbow change is one jump');
  const tight = arm.ikinePath(pkg.ctraj(T(0.01, -1.2), T(0.01, 1.2), 30), start, 0.01);
  ok(tight.jump.filter(Boolean).length > 1, 'a smaller jumpThreshold flags more');
  for (const r0 of [puma, panda, arm]) r0.free();
}

// ---- bad input, refused by name
{
  const puma = Robot.preset('puma560');
  const I = Float64Array.from([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  for (const [fn, arg, what] of [
    [() => pkg.jtraj([0, 0], [1], 5), 'q1', 'short q1'],
    [() => pkg.jtraj([0], [NaN], 5), 'q1', 'NaN q1'],
    [() => pkg.jtraj([0], [1], 1), 't', 'one sample'],
    [() => pkg.jtraj([0], [1], 1.5), 't', 'fractional count'],
    [() => pkg.jtraj([0], [1], 100001), 't', 'too many samples'],
    [() => pkg.jtraj([0], [1], [0, 2, 1]), 't', 'decreasing times'],
    [() => pkg.jtraj([0], [1], [0, 0]), 't', 'all-zero times'],
    [() => pkg.jtraj([0], [1], 'ten'), 't', 'string t'],
    [() => pkg.jtraj([0], [1], 5, [1, 2]), 'qd0', 'long qd0'],
    [() => pkg.jtraj([0], [1], 5, undefined, [NaN]), 'qd1', 'NaN qd1'],
    [() => pkg.jtraj(new Float64Array(1001), new Float64Array(1001), 5), 'q0', '1001 joints'],
    [() => pkg.jtraj(new Float64Array(100), new Float64Array(100), 100000), 't', '10^7 values'],
    [() => pkg.ctraj([[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], I, 5), 'T0', 'scaled T0'],
    [() => pkg.ctraj(I, new Float64Array(15), 5), 'T1', 'short T1'],
    [() => pkg.ctraj(I, I, 0), 't', 'zero samples'],
    [() => pkg.ctraj(I, I, 5, new Float64Array(16)), 'out', 'short out'],
    [() => puma.ikinePath(new Float64Array(15)), 'poses', '15 numbers'],
    [() => puma.ikinePath(new Float64Array(16 * 10001)), 'poses', '10001 poses'],
    [() => puma.ikinePath(Float64Array.from([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])), 'poses[1]', 'a scaled second pose'],
    [() => puma.ikinePath(I, [0, 0, 0]), 'q0', 'short q0'],
    [() => puma.ikinePath(I, undefined, -1), 'jumpThreshold', 'negative threshold'],
    [() => puma.ikinePath(I, undefined, '1'), 'jumpThreshold', 'string threshold'],
  ]) { assertThrowsNaming(fn, arg, what); checks++; }
  // a 1000-joint arm: the path's work is bounded by name before any solve
  const big = new Robot({ convention: 'standard', links: Array.from({ length: 1000 }, () => ({ a: 0.001 })) });
  assertThrowsNaming(() => big.ikinePath(new Float64Array(16 * 400)), 'poses', '400 poses of 1000 joints'); checks++;
  big.free(); puma.free();
}

console.log(`motion.test: ${checks} checks passed`);
