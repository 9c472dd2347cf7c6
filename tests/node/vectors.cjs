// Copied from ../shared/checks/vectors.js (the project's shared reference check, beside the checkout
// when this repository was made self-contained), changed only in this header, the usage line, and the
// package path, which is resolved against the working directory (the original `require`s it as given,
// and node resolves a relative path against this file's folder). scripts/test.sh runs it on both
// packages' node entries:
//   node tests/node/vectors.cjs target/package/node/index.cjs tests/data
// Checks the project's JS API against reference vectors (scipy / roboticstoolbox-python / modern_robotics).
// usage: node tests/node/vectors.cjs PKG_MAIN_JS VECTOR_DIR
'use strict';
const fs = require('fs');
const pkg = require(require('path').resolve(process.argv[2]));
const dir = process.argv[3];
const load = (f) => JSON.parse(fs.readFileSync(`${dir}/${f}`, 'utf8'));
const cm = (M) => { const out = []; for (let j = 0; j < M[0].length; j++) for (let i = 0; i < M.length; i++) out.push(M[i][j]); return out; };
const maxdiff = (a, b) => { if (!a || a.length !== b.length) return Infinity; let m = 0; for (let i = 0; i < b.length; i++) m = Math.max(m, Math.abs(a[i] - b[i])); return m; };
const wrap = (x) => Math.atan2(Math.sin(x), Math.cos(x));
const angdiff = (a, b) => { if (!a || a.length !== b.length) return Infinity; let m = 0; for (let i = 0; i < b.length; i++) m = Math.max(m, Math.abs(wrap(a[i] - b[i]))); return m; };
const TOL = 1e-8;
const tally = {}; const fails = {};
function check(group, fn) {
  tally[group] = tally[group] || [0, 0];
  let ok = false, why = '';
  try { const r = fn(); ok = r === true; if (!ok) why = String(r); } catch (e) { why = 'threw ' + (e && e.message || e); }
  tally[group][ok ? 0 : 1]++;
  if (!ok && (fails[group] = fails[group] || []).length < 3) fails[group].push(why);
}
const need = (name) => typeof pkg[name] === 'function';

const rot = load('rotations.json');
for (const c of rot.euler) {
  const R = cm(c.R);
  check('euler->R', () => need('eulerToMatrix') ? (maxdiff(pkg.eulerToMatrix(c.seq, c.angles), R) < TOL || `${c.seq} ${maxdiff(pkg.eulerToMatrix(c.seq, c.angles), R)}`) : 'no eulerToMatrix');
  check('R->euler roundtrip', () => {
    const a = pkg.matrixToEuler(c.seq, R);
    return maxdiff(pkg.eulerToMatrix(c.seq, a), R) < 1e-7 || `${c.seq} ${c.degenerate ? 'degenerate' : ''} err ${maxdiff(pkg.eulerToMatrix(c.seq, a), R)}`;
  });
  if (!c.degenerate) check('R->euler angles', () => { const a = pkg.matrixToEuler(c.seq, R); return angdiff(a, c.angles) < 1e-7 || `${c.seq} got ${Array.from(a)} want ${c.angles}`; });
}
for (const c of rot.quaternion) {
  const R = cm(c.R);
  check('quat->R', () => maxdiff(pkg.quaternionToMatrix(c.q), R) < TOL || 'mismatch');
  check('R->quat', () => { const q = pkg.matrixToQuaternion(R); const neg = c.q.map((x) => -x);
    return Math.min(maxdiff(q, c.q), Math.abs(c.q[0]) < 1e-9 ? maxdiff(q, neg) : Infinity) < 1e-7 || `got ${Array.from(q)} want ${c.q}`; });
}
for (const c of rot.axis_angle) {
  const R = cm(c.R);
  check('axisangle->R', () => maxdiff(pkg.axisAngleToMatrix(c.axis, c.angle), R) < TOL || 'mismatch');
  check('R->axisangle', () => {
    const r = pkg.matrixToAxisAngle(R);
    if (!r || r.length !== 4) return 'want [x,y,z,angle]';
    if (Math.abs(r[3] - c.angle) > 1e-7) return `angle ${r[3]} want ${c.angle}`;
    if (c.angle < 1e-6) return true;
    const ax = [r[0], r[1], r[2]];
    const d = maxdiff(ax, c.axis), dn = maxdiff(ax, c.axis.map((x) => -x));
    return (d < 1e-6 || (Math.PI - c.angle < 1e-6 && dn < 1e-6)) || `axis ${ax} want ${c.axis}`;
  });
}
for (const c of rot.quaternion_product) {
  check('quat product', () => { const p = pkg.quaternionMultiply(c.a, c.b); return Math.min(maxdiff(p, c.ab), maxdiff(p, c.ab.map((x) => -x))) < TOL || 'mismatch'; });
}
const se3 = load('se3.json');
for (const c of se3.exp) {
  const tw = c.v.concat(c.omega);
  check('expSE3', () => maxdiff(pkg.expSE3(tw), cm(c.T)) < 1e-8 || 'mismatch');
  check('logSE3 roundtrip', () => maxdiff(pkg.expSE3(pkg.logSE3(cm(c.T))), cm(c.T)) < 1e-8 || 'mismatch');
  check('transformInverse', () => maxdiff(pkg.transformInverse(cm(c.T)), cm(c.T_inv)) < 1e-8 || 'mismatch');
}
const robots = load('robots.json');
for (const { robot, cases } of robots) {
  let r;
  check('Robot(description)', () => { r = new pkg.Robot(robot); return r.dof === robot.links.length || `dof ${r.dof}`; });
  if (!r) continue;
  for (const c of cases) {
    const n = robot.links.length;
    check('fkine', () => maxdiff(r.fkine(c.q), cm(c.T)) < TOL || `${robot.name} ${maxdiff(r.fkine(c.q), cm(c.T))}`);
    check('fkineAll', () => maxdiff(r.fkineAll(c.q), c.frames.flatMap(cm)) < TOL || `${robot.name}`);
    check('jacob0', () => maxdiff(r.jacob0(c.q), cm(c.jacob0)) < 1e-8 || `${robot.name} ${maxdiff(r.jacob0(c.q), cm(c.jacob0))}`);
    check('jacobe', () => maxdiff(r.jacobe(c.q), cm(c.jacobe)) < 1e-8 || `${robot.name}`);
    check('manipulability', () => Math.abs(r.manipulability(c.q) - c.manipulability) < 1e-7 || `${robot.name} ${r.manipulability(c.q)} want ${c.manipulability}`);
  }
  if (r.free) r.free();
}
let pass = 0, total = 0;
for (const [g, [p, f]] of Object.entries(tally)) {
  pass += p; total += p + f;
  console.log(`${f ? 'FAIL' : 'ok  '} ${g}: ${p}/${p + f}` + (f ? '  e.g. ' + fails[g].join(' | ') : ''));
}
console.log(`vectors: ${pass}/${total} passed`);
process.exit(pass === total ? 0 : 1);
