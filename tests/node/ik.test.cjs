// Inverse kinematics through the real wasm boundary (the generated CommonJS package):
// robot.ikine and robot.ikineAll checked against robot.fkine of the returned q, against the
// generating q, against roboticstoolbox-python's Puma 560 ikine_a, and for honest failures.
// usage: node tests/node/ik.test.cjs [path/to/armature.js]
'use strict';
const assert = require('assert');
const { assertThrowsNaming } = require('./expect-error.cjs');
const path = require('path');
const pkg = require(process.argv[2] ? path.resolve(process.argv[2]) : path.join(__dirname, '../../target/pkg-node/armature.js'));
const { Robot } = pkg;

let checks = 0;
const maxdiff = (a, b) => { assert.strictEqual(a.length, b.length); let m = 0; for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i])); return m; };
const wrapDiff = (d) => d - 2 * Math.PI * Math.round(d / (2 * Math.PI));
// same q, revolute joints modulo 2 pi (the description tells which joints are prismatic)
const sameQ = (robot, a, b, tol) => robot.description().links.every((l, i) => Math.abs(l.joint === 'P' ? a[i] - b[i] : wrapDiff(a[i] - b[i])) < tol);

// xorshift: deterministic configurations within limits
let state = 0x9e3779b9;
const rand = () => { state ^= state << 13; state >>>= 0; state ^= state >>> 17; state ^= state << 5; state >>>= 0; return state / 4294967296; };
const randomQ = (robot) => { const lim = robot.qlim(); const q = []; for (let i = 0; i < robot.dof; i++) { const lo = Math.max(lim[2 * i], -Math.PI), hi = Math.min(lim[2 * i + 1], Math.PI); q.push(lo + rand() * (hi - lo)); } return q; };
const withinLimits = (robot, q) => { const lim = robot.qlim(); return q.every((v, i) => v >= lim[2 * i] - 1e-12 && v <= lim[2 * i + 1] + 1e-12); };

function throwsNaming(fn, arg, what) {
  assertThrowsNaming(fn, arg, what);
  checks++;
}

// closed form: every solution reproduces T, the generating q is among them
const closed = { puma560: 8, puma560_modified: 8, ur5: 8, irb140: 8, stanford: 8, planar3: 2, cobra600: 2 };
for (const [name, most] of Object.entries(closed)) {
  const r = Robot.preset(name);
  let sawMost = false;
  for (let k = 0; k < 100; k++) {
    const q = randomQ(r);
    const T = r.fkine(q);
    const sols = r.ikineAll(T);
    assert.ok(Array.isArray(sols) && sols.every((s) => s.q instanceof Float64Array));
    sawMost ||= sols.length === most;
    for (const s of sols) {
      assert.ok(maxdiff(r.fkine(s.q), T) < 1e-9, `${name}: ${s.q} misses T by ${maxdiff(r.fkine(s.q), T)}`);
      assert.strictEqual(typeof s.branch, 'string');
      assert.strictEqual(s.withinLimits, withinLimits(r, s.q));
      checks++;
    }
    assert.ok(sols.some((s) => sameQ(r, s.q, q, 1e-7)), `${name}: generating q ${q} not among the solutions`);
  }
  assert.ok(sawMost, `${name}: never ${most} solutions`);
}

// sorted by distance to the given q
{
  const r = Robot.preset('ur5');
  const q = [0.3, -0.4, 0.5, 0.6, 0.7, -0.8];
  const sols = r.ikineAll(new Float64Array(r.fkine(q)), q);
  assert.strictEqual(sols.length, 8);
  assert.ok(maxdiff(sols[0].q, q) < 1e-9);
  assert.strictEqual(new Set(sols.map((s) => s.branch)).size, 8);
  checks++;
}

// the typed-array path gives the same solutions in the same order
{
  const r = Robot.preset('irb140');
  const q = [0.2, -0.3, 0.4, 0.5, -0.6, 0.7];
  const T = new Float64Array(r.fkine(q));
  const sols = r.ikineAll(T, q);
  const out = new Float64Array(16 * 6);
  const into = r.ikineAllInto(T, new Float64Array(q), out);
  assert.strictEqual(into.buffer, out.buffer, 'the solutions are written into out');
  assert.strictEqual(into.length, 6 * sols.length);
  for (let i = 0; i < sols.length; i++) assert.ok(maxdiff(out.subarray(6 * i, 6 * i + 6), sols[i].q) === 0);
  const fresh = r.ikineAllInto(T, q);
  assert.ok(fresh instanceof Float64Array && fresh.byteOffset === 0 && fresh.buffer.byteLength === 8 * fresh.length);
  assert.ok(maxdiff(fresh, into) === 0);
  throwsNaming(() => r.ikineAllInto(T, undefined, new Float64Array(6)), 'out', 'short out');
  throwsNaming(() => r.ikineAllInto(T, undefined, new Array(96).fill(0)), 'out', 'plain Array as out');
  throwsNaming(() => r.ikineAllInto(new Float64Array(15), undefined, out), 'T', 'short T');
  checks++;
}

// roboticstoolbox-python: Puma560().ikine_a(fkine([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]), "lun")
{
  const r = Robot.preset('puma560');
  const want = [2.1012, 1.1163, 0.3, 0.9528, -1.6505, -0.9860];
  const sols = r.ikineAll(r.fkine([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]));
  const hit = sols.find((s) => sameQ(r, s.q, want, 1e-4));
  assert.ok(hit, 'the toolbox\'s lun solution is among ours');
  assert.ok(hit.branch.startsWith('left arm, elbow up'), hit.branch);
  checks++;
}

// general 6R (Raghavan & Roth's elimination): random arms of both conventions fit no family, yet
// every solution comes back (at most 16), each reproducing T, the generating q among them. The
// solver is in the full build (the lean one's size budget), which has trajectories too; the lean
// build says where it is.
const fullBuild = typeof pkg.jtraj === 'function';
if (!fullBuild) {
  const links = [0.3, -0.7, 1.1, 2.0, -2.4, 0.9].map((alpha, i) => ({ joint: 'R', a: 0.1 + 0.05 * i, alpha, d: 0.1, theta: 0 }));
  const r = new Robot({ name: 'general', convention: 'standard', links });
  throwsNaming(() => r.ikineAll(r.fkine([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])), 'robot', 'general 6R in the lean build');
  assert.match((() => { try { r.ikineAll(r.fkine([0, 0, 0, 0, 0, 0])); } catch (e) { return e.message; } return ''; })(), /general 6R solver is in the full build/);
  r.free();
} else {
  let found = 0, total = 0, most = 0;
  for (let arm = 0; arm < 20; arm++) {
    const links = [];
    for (let i = 0; i < 6; i++) links.push({ joint: 'R', a: 0.05 + 0.45 * rand(), alpha: Math.PI * (2 * rand() - 1), d: rand() - 0.5, theta: Math.PI * (2 * rand() - 1) });
    const r = new Robot({ name: `random ${arm}`, convention: arm % 2 ? 'modified' : 'standard', links });
    for (let k = 0; k < 10; k++) {
      const q = randomQ(r);
      const T = r.fkine(q);
      const sols = r.ikineAll(T, q);
      assert.ok(sols.length <= 16, `${sols.length} solutions`);
      most = Math.max(most, sols.length);
      for (const s of sols) {
        assert.ok(maxdiff(r.fkine(s.q), T) < 1e-9, 'a general 6R solution misses T');
        assert.match(s.branch, /^general 6R, \d+ of \d+$/);
      }
      assert.strictEqual(new Set(sols.map((s) => s.branch)).size, sols.length, 'each solution has its own label');
      total++;
      if (sols.some((s) => sameQ(r, s.q, q, 1e-7))) found++;
      checks++;
    }
  }
  assert.ok(found >= 0.99 * total, `general 6R: generating q found on ${found} of ${total}`);
  assert.ok(most >= 6, `most solutions seen ${most}`);
}

// no closed form: an Error that says which condition failed
throwsNaming(() => Robot.preset('panda').ikineAll(Robot.preset('panda').fkine([0, -0.3, 0, -2.2, 0, 2, 0.7])), 'robot', 'panda has no closed form');

// numerical: random reachable targets within limits, success only when true
for (const name of ['puma560', 'ur5', 'panda', 'irb140', 'stanford']) {
  const r = Robot.preset(name);
  let solved = 0;
  const count = 300;
  for (let k = 0; k < count; k++) {
    const q = randomQ(r);
    const T = r.fkine(q);
    const rep = r.ikine(T);
    assert.ok(rep.q.every(Number.isFinite) && Number.isFinite(rep.residual.position) && Number.isFinite(rep.residual.orientation));
    assert.strictEqual(rep.method, 'lm');
    if (rep.success) {
      assert.ok(maxdiff(r.fkine(rep.q), T) < 1e-9 && withinLimits(r, rep.q), `${name}: false success`);
      solved++;
    }
    checks++;
  }
  assert.ok(solved >= 0.995 * count, `${name}: ${solved}/${count}`);
}

// every method runs and never claims a false success; singular seeds give no NaN
{
  const r = Robot.preset('puma560');
  const T = r.fkine([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]);
  const configs = r.configurations();
  for (const method of ['lm', 'nr', 'jt', 'ccd']) {
    for (const seed of ['qr', 'qz']) {
      const rep = r.ikine(T, { method, q0: configs[seed], maxRestarts: 3 });
      assert.ok(rep.q.every(Number.isFinite), `${method} from ${seed}`);
      if (rep.success) assert.ok(maxdiff(r.fkine(rep.q), T) < 1e-9);
      if (method === 'lm' || method === 'nr') assert.ok(rep.success, `${method} from ${seed}: ${rep.reason}`);
      checks++;
    }
  }
}

// a success's reason: the words the core writes natively (reached_reason in src/ik/numeric.rs,
// Rust's {:.1e} of each residual), which boundary.js writes from the residual; a success with
// damped steps (Newton-Raphson from a singular seed) gets its whole reason from the core
{
  // {:.1e} by digits rather than by toExponential: the first digit by the decimal exponent, then
  // one decimal rounded (the residuals are never exact decimal ties)
  const rust1e = (x) => {
    if (x === 0) return '0.0e0';
    let e = Math.floor(Math.log10(x));
    let m = Math.round((x / 10 ** e) * 10);
    if (m >= 100) { m /= 10; e += 1; }
    return `${Math.floor(m / 10)}.${m % 10}e${e}`;
  };
  const r = Robot.preset('puma560');
  for (let k = 0; k < 200; k++) {
    const rep = r.ikine(r.fkine(randomQ(r)));
    assert.ok(rep.success, rep.reason);
    const { position, orientation } = rep.residual;
    assert.strictEqual(rep.reason, `reached the target: position error ${rust1e(position)}, orientation error ${rust1e(orientation)} rad`);
  }
  const damped = r.ikine(r.fkine([0.3, -0.5, 0.8, 0.2, 0.6, -0.4]), { method: 'nr', q0: [0, 0, 0, 0, 0, 0] });
  assert.ok(damped.success && /^reached the target: position error \d\.\de-\d+, orientation error \d\.\de-\d+ rad; \d+ near-singular steps were damped$/.test(damped.reason), damped.reason);
  checks += 201;
}

// unreachable: success false with distances in the reason
{
  const r = Robot.preset('puma560');
  const T = Array.from(r.fkine([0, 0, 0, 0, 0, 0]));
  T[12] = 3.2;
  const rep = r.ikine(T);
  assert.strictEqual(rep.success, false);
  assert.ok(/from the shoulder/.test(rep.reason) && /reach/.test(rep.reason), rep.reason);
  assert.deepStrictEqual(r.ikineAll(T), []);
  checks++;
}

// fewer than six joints with a full-pose target: honest failure, success with a mask
{
  const r = Robot.preset('planar3');
  const T = r.fkine([0.3, 0.5, -0.4]);
  const tilted = Array.from(T);
  // rotate the target 0.3 rad about its x axis: out of the arm's plane
  const c = Math.cos(0.3), s = Math.sin(0.3);
  for (let i = 0; i < 3; i++) { const y = T[4 + i], z = T[8 + i]; tilted[4 + i] = c * y + s * z; tilted[8 + i] = -s * y + c * z; }
  const rep = r.ikine(tilted, { maxRestarts: 2 });
  assert.strictEqual(rep.success, false);
  assert.ok(/mask/.test(rep.reason), rep.reason);
  const ok = r.ikine(tilted, { mask: [1, 1, 0, 0, 0, 1] });
  assert.ok(ok.success, ok.reason);
  const back = r.fkine(ok.q);
  assert.ok(Math.abs(back[12] - T[12]) < 1e-9 && Math.abs(back[13] - T[13]) < 1e-9);
  checks++;
}

// options: named errors, unknown fields refused; bad T named; the instance keeps working
{
  const r = Robot.preset('puma560');
  const T = r.fkine([0, 0, 0, 0, 0, 0]);
  throwsNaming(() => r.ikine(T, { tolerence: 1e-9 }), 'options.tolerence', 'unknown option');
  throwsNaming(() => r.ikine(T, { method: 'bfgs' }), 'options.method', 'unknown method');
  throwsNaming(() => r.ikine(T, { tolerance: -1 }), 'options.tolerance', 'negative tolerance');
  throwsNaming(() => r.ikine(T, { maxIterations: 2.5 }), 'options.maxIterations', 'fractional count');
  throwsNaming(() => r.ikine(T, { q0: [0, 0] }), 'options.q0', 'short q0');
  throwsNaming(() => r.ikine(T, { mask: [1, 1, 1] }), 'options.mask', 'short mask');
  throwsNaming(() => r.ikine(T, { weights: [1, 1, 1, 1, 1, 0] }), 'options.weights', 'zero weight');
  throwsNaming(() => r.ikine(T, 'fast'), 'options', 'a string');
  throwsNaming(() => r.ikine([1, 2, 3]), 'T', 'short T');
  throwsNaming(() => r.ikineAll(T, [0, 0]), 'q', 'short q');
  const rep = r.ikine(T, { q0: new Float64Array(6), seed: 7, tolerance: 1e-10, maxRestarts: 5, timeBudgetMs: 100, mask: new Float64Array([1, 1, 1, 1, 1, 1]), weights: [1, 1, 1, 1, 1, 1] });
  assert.ok(rep.success && maxdiff(r.fkine(rep.q), T) < 1e-9, rep.reason);
  assert.ok(typeof rep.branch === 'string', 'branch reported for an arm with a closed form');
  checks++;
}

// time budgets: checked inside the iterations (measured by Date.now through the binding), so a
// 5 ms budget with iteration counts that would take hours returns within the budget (design
// target 5 ms more; 50 ms more asserted for loaded machines) and says so
{
  const r = Robot.preset('puma560');
  const T = Array.from(r.fkine([0, 0, 0, 0, 0, 0]));
  T[12] = 0.95; T[14] = 0.67; // inside the bounding sphere, out of reach: every attempt fails
  for (const method of ['lm', 'nr', 'jt', 'ccd']) {
    const start = Date.now();
    const rep = r.ikine(T, { method, maxIterations: 1e12, maxRestarts: 1e12, timeBudgetMs: 5 });
    const ms = Date.now() - start;
    assert.ok(ms < 55, `${method}: ${ms} ms for a 5 ms budget`);
    assert.strictEqual(rep.success, false);
    assert.strictEqual(rep.status, 'timeBudgetExhausted', rep.reason);
    assert.ok(/stopped by the time budget of 5 ms after/.test(rep.reason), rep.reason);
  }
  assert.strictEqual(r.ikine(r.fkine([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])).status, 'reached');
  T[12] = 3.2;
  assert.strictEqual(r.ikine(T).status, 'unreachable');
  // without a budget, planned work beyond about half a second is refused up front
  throwsNaming(() => r.ikine(T, { maxIterations: 1e12 }), 'options.maxIterations', 'unbounded iterations');
  checks++;
}

// the result objects (built in JS by boundary.js, not by serde) have exactly the fields the
// generated types declare, with each status and method named as in the types
{
  const fs = require('fs');
  const modulePath = require.resolve(process.argv[2] ? path.resolve(process.argv[2]) : path.join(__dirname, '../../target/pkg-node/armature.js'));
  const dir = path.dirname(modulePath);
  const dts = fs.readFileSync(fs.existsSync(path.join(dir, 'armature.d.cts')) ? path.join(dir, 'armature.d.cts') : path.join(dir, 'armature.d.ts'), 'utf8');
  // field name -> declared type, of `export interface name { ... }` (comment lines skipped)
  const declared = (name) => {
    const body = dts.match(new RegExp(`export interface ${name} \\{\\n([\\s\\S]*?)\\n\\}`))[1];
    return Object.fromEntries(body.split('\n').map((l) => l.match(/^\s+(\w+): (.*);$/)).filter(Boolean).map((m) => [m[1], m[2]]));
  };
  const report = declared('IkReport'), solution = declared('IkSolution'), residual = declared('Residual');
  const union = (type) => type.split(' | ').map((t) => JSON.parse(t));
  const r = Robot.preset('puma560');
  const far = Array.from(r.fkine([0, 0, 0, 0, 0, 0]));
  far[12] = 3.2;
  const inside = Array.from(far);
  inside[12] = 0.95; inside[14] = 0.67;
  const reports = [
    [r.ikine(r.fkine([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])), 'reached', 'lm'],
    [r.ikine(far, { method: 'nr' }), 'unreachable', 'nr'],
    [r.ikine(inside, { method: 'jt', maxIterations: 50, maxRestarts: 1 }), 'attemptsExhausted', 'jt'],
    [r.ikine(inside, { method: 'ccd', maxIterations: 1e12, maxRestarts: 1e12, timeBudgetMs: 2 }), 'timeBudgetExhausted', 'ccd'],
  ];
  for (const [rep, status, method] of reports) {
    assert.deepStrictEqual(Object.keys(rep), Object.keys(report));
    assert.deepStrictEqual(Object.keys(rep.residual), Object.keys(residual));
    assert.ok(rep.q instanceof Float64Array && rep.q.length === 6);
    assert.strictEqual(rep.status, status, rep.reason);
    assert.ok(union(report.status).includes(rep.status));
    assert.strictEqual(rep.method, method);
    assert.ok(union(report.method).includes(rep.method));
    assert.strictEqual(typeof rep.reason, 'string');
    assert.strictEqual(rep.branch === null, status !== 'reached');
    for (const k of ['success', 'iterations', 'restarts']) assert.strictEqual(typeof rep[k], report[k]);
    for (const k of ['position', 'orientation']) assert.strictEqual(typeof rep.residual[k], residual[k]);
  }
  const sols = r.ikineAll(r.fkine([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]));
  assert.strictEqual(sols.length, 8);
  for (const s of sols) {
    assert.deepStrictEqual(Object.keys(s), Object.keys(solution));
    assert.ok(s.q instanceof Float64Array && s.q.length === 6 && s.q.buffer !== sols[0].q.buffer || s === sols[0]);
    assert.strictEqual(typeof s.branch, solution.branch);
    assert.strictEqual(typeof s.withinLimits, solution.withinLimits);
  }
  assert.strictEqual(new Set(sols.map((s) => s.branch)).size, 8, 'eight distinct branch labels');
  assert.deepStrictEqual(r.ikineAll(far), []);
  checks++;
}

// a target that every random seed misses: the Panda's from stops 13 and 14, reached only with
// joint 7 within about 0.005 rad of 2.531. The solve falls back to the free-joint closed form and
// says so; the q it returns is checked here by forward kinematics and the limits
{
  const r = Robot.preset('panda');
  const T = r.fkine([1.5156, -0.4986, 0.0297, -0.4631, -0.0091, 1.7089, 2.5328]);
  const rep = r.ikine(T);
  assert.ok(rep.success, rep.reason);
  assert.strictEqual(rep.status, 'reached');
  assert.match(rep.reason, /^reached the target: position error .*; 101 numerical attempts missed it, so this is one of the arm's closed-form solutions with joint 7 at 2\.5\d+, of those the nearest the middle of the joint ranges within the joint limits$/);
  assert.ok(maxdiff(r.fkine(rep.q), T) < 1e-10 && withinLimits(r, rep.q), rep.q);
  // a 6-joint arm with one attempt from a far q0: the misses come back from the closed form
  const puma = Robot.preset('puma560');
  const q0 = [2.5, -2.0, 2.5, -2.5, 1.5, -2.5];
  let rescued = 0;
  for (let k = 0; k < 100; k++) {
    const T = puma.fkine(randomQ(puma));
    const rep = puma.ikine(T, { q0, maxRestarts: 0 });
    assert.ok(rep.success && maxdiff(puma.fkine(rep.q), T) < 1e-10 && withinLimits(puma, rep.q), rep.reason);
    if (/closed-form solutions, of those the nearest q0/.test(rep.reason)) {
      rescued++;
      const nearest = puma.ikineAll(T, q0).find((s) => s.withinLimits);
      assert.ok(maxdiff(nearest.q, rep.q) < 1e-9 && nearest.branch === rep.branch, rep.reason);
    }
  }
  assert.ok(rescued > 0, 'no target needed the closed form');
  checks++;
}

// sizes beyond the limits are refused by name: 10^6 links by the boundary before the description
// is copied into wasm, 1001 by the core
{
  throwsNaming(() => new Robot({ convention: 'standard', links: new Array(1e6).fill({}) }), 'description', '10^6 links');
  throwsNaming(() => new Robot({ convention: 'standard', links: new Array(1001).fill({ a: 0.001 }) }), 'links', '1001 links');
  assert.strictEqual(new Robot({ convention: 'standard', links: new Array(1000).fill({ a: 0.001 }) }).dof, 1000);
  checks++;
}

// options of the wrong kind are said in words, as fkine's q is (a string read as an array once
// leaked JS's "TypeError: Reflect.get called on non-object"); the robot answers afterwards
{
  const r = Robot.preset('puma560');
  const T = r.fkine([0, 0, 0, 0, 0, 0]);
  const says = (fn, want) => {
    let e = null;
    for (let k = 0; k < 2000; k++) { try { fn(); } catch (x) { e = x; } }
    assert.ok(e instanceof Error && e.message === want, `want "${want}", got "${e && e.message}"`);
    checks++;
  };
  says(() => r.ikine(T, { mask: 'x' }), 'options.mask: is the string "x", expected an array');
  says(() => r.ikine(T, { weights: 'abc' }), 'options.weights: is the string "abc", expected an array');
  says(() => r.ikine(T, { q0: 7 }), 'options.q0: is a number, expected an array');
  says(() => r.ikineAll(T, { q0: 'abc' }), 'options.q0: is the string "abc", expected an array');
  says(() => r.ikine(T, 'lm'), 'options: must be an object, got a string');
  says(() => r.ikine(T, []), 'options: must be an object, got an array');
  says(() => r.ikine(T, { maxIterations: 1.5 }), 'options.maxIterations: is a number, expected a whole number from 0 up');
  says(() => r.ikine(T, { seed: -1 }), 'options.seed: is a number, expected a whole number from 0 up');
  assert.ok(r.ikine(T).success && maxdiff(r.fkine(r.ikine(T).q), T) < 1e-9); checks++;
  r.free();
}

console.log(`ik.test: ${checks} checks passed`);
