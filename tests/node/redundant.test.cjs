// Closed forms by rewriting the chain, through the real package: ikineAll(T, { free }) on 7-joint
// arms (the Franka Panda, the KUKA iiwa 14: every solution with joint 7 at the given value) and a
// sweep of the free value (a continuous self-motion); each solution checked by fkine.
// usage: node tests/node/redundant.test.cjs path/to/package/node/entry.cjs
'use strict';
const assert = require('assert');
const path = require('path');
const { Robot } = require(path.resolve(process.argv[2]));

const maxdiff = (a, b) => { let m = 0; for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i])); return m; };
const angleDiff = (a, b) => { const d = a - b; return Math.abs(d - 2 * Math.PI * Math.round(d / (2 * Math.PI))); };
let seed = 99;
const random = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed / 2147483648; };
let checks = 0;

for (const name of ['panda', 'iiwa14']) {
  const r = Robot.preset(name);
  const lim = r.qlim();
  let found = 0;
  const count = 200;
  for (let k = 0; k < count; k++) {
    const q = Array.from({ length: 7 }, (_, i) => lim[2 * i] + random() * (lim[2 * i + 1] - lim[2 * i]));
    const T = r.fkine(q);
    const sols = r.ikineAll(T, { free: q[6], q0: q });
    assert.ok(sols.length >= 1 && sols.length <= 8, `${name}: ${sols.length} solutions`);
    for (const s of sols) {
      assert.ok(maxdiff(r.fkine(s.q), T) < 1e-9, `${name}: a solution misses T`);
      assert.ok(angleDiff(s.q[6], q[6]) < 1e-12, `${name}: q7 is the free value`);
      checks++;
    }
    if (sols.some((s) => s.q.every((v, i) => angleDiff(v, q[i]) < 1e-7))) found++;
  }
  assert.ok(found >= 0.99 * count, `${name}: the generating q is among the solutions on ${found} of ${count} targets`);
  // the sweep: nearest solution to the previous one, small steps all the way
  const q0 = [0.3, -0.4, 0.2, -1.6, 0.5, 1.4, 0.2];
  const T = r.fkine(q0);
  let previous = q0;
  for (let i = 1; i <= 100; i++) {
    const sols = r.ikineAll(T, { free: q0[6] + 0.5 * i / 100, q0: previous });
    const jump = Math.max(...sols[0].q.map((v, j) => Math.abs(v - previous[j])));
    assert.ok(jump < 0.05, `${name}: the self-motion jumps by ${jump} at step ${i}`);
    previous = Array.from(sols[0].q);
    checks++;
  }
  // without a free value: an Error that says how to give one
  assert.throws(() => r.ikineAll(T), (e) => e.message.startsWith('robot') && e.message.includes('{ free: value }'));
  // bad options: named
  for (const [options, arg] of [[{ free: NaN }, 'options.free'], [{ free: '1' }, 'options.free'], [{ fre: 1 }, 'options.fre'], [{ q0: [1, 2] }, 'options.q0']]) {
    assert.throws(() => r.ikineAll(T, options), (e) => e instanceof Error && e.message.startsWith(arg), JSON.stringify(options));
    checks++;
  }
  r.free();
}
// the iiwa by arm angle: the angle computed here from its frames (S, E, W = the origins of frames
// 1, 3, 5 of its DH table), every solution at that angle, the generating q among them
{
  const r = Robot.preset('iiwa14');
  const lim = r.qlim();
  const armAngle = (q) => {
    const f = r.fkineAll(q);
    const o = (i) => [f[16 * i + 12], f[16 * i + 13], f[16 * i + 14]];
    const [S, E, W] = [o(1), o(3), o(5)];
    const sub = (a, b) => a.map((x, i) => x - b[i]);
    const dot = (a, b) => a.reduce((t, x, i) => t + x * b[i], 0);
    const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    const unit = (a) => { const n = Math.hypot(...a); return a.map((x) => x / n); };
    const u = unit(sub(W, S));
    const perp = (v) => unit(v.map((x, i) => x - u[i] * dot(u, v)));
    const ref = perp([0, 0, 1]), el = perp(sub(E, S));
    return Math.atan2(dot(u, cross(ref, el)), dot(ref, el));
  };
  let found = 0;
  const count = 200;
  for (let k = 0; k < count; k++) {
    const q = Array.from({ length: 7 }, (_, i) => lim[2 * i] + random() * (lim[2 * i + 1] - lim[2 * i]));
    const T = r.fkine(q);
    const psi = armAngle(q);
    const sols = r.ikineAll(T, { armAngle: psi, q0: q });
    for (const s of sols) {
      assert.ok(maxdiff(r.fkine(s.q), T) < 1e-9, 'an arm-angle solution misses T');
      assert.ok(angleDiff(armAngle(s.q), psi) < 1e-9, 'a solution has another arm angle');
      checks++;
    }
    if (sols.some((s) => s.q.every((v, i) => angleDiff(v, q[i]) < 1e-7))) found++;
    // the full build's robot.armAngle(q) reads the same angle (the lean build has no room for it)
    if (typeof r.armAngle === 'function') {
      assert.ok(angleDiff(r.armAngle(q), psi) < 1e-9, `armAngle(q) ${r.armAngle(q)} against ${psi}`);
      checks++;
    }
  }
  assert.ok(found >= 0.99 * count, `iiwa by arm angle: the generating q is among the solutions on ${found} of ${count}`);
  assert.throws(() => Robot.preset('panda').ikineAll(Robot.preset('panda').fkine([0, 0, 0, -1, 0, 1, 0]), { armAngle: 0 }), (e) => e.message.startsWith('options.armAngle') && e.message.includes('not an S-R-S arm'));
  assert.throws(() => r.ikineAll(r.fkine([0, 0.5, 0, -1, 0, 1, 0]), { armAngle: 0, free: 0 }), (e) => e.message.startsWith('options') && e.message.includes('not both'));
  if (typeof r.armAngle === 'function') {
    assert.throws(() => Robot.preset('puma560').armAngle([0, 0, 0, 0, 0, 0]), (e) => /^robot: .*7-joint/.test(e.message));
    assert.strictEqual(r.armAngle([0, 0, 0, 0, 0, 0, 0]), undefined, 'stretched straight up: no arm angle');
    assert.throws(() => r.armAngle([0, 0, 0]), (e) => e.message.startsWith('q'));
  }
  r.free();
}

// a 6R arm for which free makes no sense
assert.throws(() => Robot.preset('puma560').ikineAll(Robot.preset('puma560').fkine([0, 0, 0, 0, 0.3, 0]), { free: 0.1 }), (e) => e.message.startsWith('options.free'));

console.log(`redundant.test: ${checks} checks; every solution of the Panda and the iiwa with q7 given, and of the iiwa at an arm angle, reproduces T, the generating q is among them, the self-motion sweeps continuously`);
