// Armature's numerical IK (robot.ikine(T), Levenberg-Marquardt, from JS through the wasm boundary)
// side by side with the JS peer closed-chain-ik (npm closed-chain-ik@0.0.3, by Garrett Johnson:
// damped least squares on a finite-difference Jacobian), on the same arms and the same random
// reachable targets, in node.
//
// What it measures, per arm (puma560, ur5, panda, irb140, stanford):
//   - targets: q uniform within the joint limits clamped to [-3, 3] (xorshift32, fixed seed),
//     T = armature fkine(q); the same targets for every solver;
//   - armature: r.ikine(T) with its defaults (seed: the middle of each joint's range, tolerance
//     1e-10, up to 100 random restarts), lean build and full build (two wasm instances, same process);
//   - closed-chain-ik: the same arm built from armature's DH description (robot.description(): links,
//     convention, base and tool) as Link / Joint / Goal frames, one Solver, seeded at the same
//     mid-range q, in the configurations of PEER_CONFIGS below (see there for every option);
//   - success judged independently of either solver's own flag: armature's fkine (double precision)
//     of the returned q against T, position error |p - p_T| and orientation error (the angle of
//     R^T R_T) both below 1e-6, and separately both below 1e-9, and q within the joint limits (1e-6
//     slack, for closed-chain-ik's float32 copy of the limits);
//   - time per solve: process.hrtime.bigint() around the one call (for closed-chain-ik: writing its
//     options, the seed and the goal, solver.solve(), the restarts where a configuration has them,
//     reading q back; for armature: ikine(T) and its report object); after a warm-up on 100 other
//     targets, every solver solves every target once, in alternation by blocks of 50 targets: each
//     solver solves the block in turn, the order of the solvers rotating from block to block (so load
//     drift on a shared machine falls on all alike). Per-target alternation (--block 1) puts each
//     short armature call right after milliseconds of the peer's JS and inflates armature's times
//     several-fold (cold caches and scheduling; a plain JS spin loop before each call does it too),
//     which measures the alternation rather than either library;
//   - a floor, untimed: armature's own solutions with q rounded to float32 (closed-chain-ik keeps its
//     joint values in a Float32Array), judged the same way.
//
// Before timing anything it checks that both models have the same forward kinematics on 100 random q:
//   (a) closed-chain-ik's composition rule (Frame: mat4.fromRotationTranslation(quaternion, position);
//       Joint: matrix * matrixDoF, matrixDoF from quat.fromEuler of the DoF values; world =
//       parent.world * local) re-evaluated with the library's own gl-matrix on Float64Arrays, from
//       the exact frame parameters given to it, against armature's fkine: max |element| < 1e-9;
//   (b) the library's own end-effector matrixWorld, which it keeps in Float32Arrays (closed-chain-ik
//       0.0.3 stores every frame, joint value and limit as float32, by design: its CHANGELOG
//       "Frame and Joint matrices from using Float64Array to using Float32Array"), against armature's
//       fkine: max |element| < 1e-5 (observed 4e-7 to 6e-7: float32 rounding).
// Either failing exits with status 1 before timing.
//
// usage (from this directory, after `npm install`):
//   node closed-chain-ik.mjs [options] [path/to/armature.js ...]
//     armature paths: built with --target nodejs; default: the repository's target/pkg-node/armature.js
//     and target/pkg-node-extras/armature.js (`scripts/build.sh nodejs`; both must exist); one or
//     more paths may be given, each timed as its own solver and ratio
//     column (label: lean for .../pkg-node/, full for .../pkg-node-extras/, else the directory name)
//   --n 1000            targets per arm (default 1000)
//   --arms a,b,c        arms (default puma560,ur5,panda,irb140,stanford)
//   --block 50          targets per block of the alternation (default 50; 1 = every target alternates)
//   --peer '{"...":..}' extra closed-chain-ik configuration (JSON: Solver options plus "restarts"),
//                       timed beside the built-in ones
//   --only-peer-extra   time only the --peer configuration (with armature), for trying settings
//   --fk-only           run the forward-kinematics check and exit
// A default run (5 arms x 1000 targets, 2 armature builds, 3 closed-chain-ik configurations) takes
// about 50 s on a 2-CPU machine, almost all of it in closed-chain-ik. Output: per arm, one row per
// solver (success at 1e-6 and 1e-9, median / p99 / mean microseconds, the peer's median over each
// armature build's, the median pose error, the peer's final statuses and attempts, armature's mean
// iterations and restarts), then the float32 floor row.
import { createRequire } from 'module';
import fs from 'fs';
import os from 'os';
import path from 'path';
import { fileURLToPath } from 'url';
import { mat4, quat } from 'gl-matrix';
import { Link, Joint, Goal, Solver, DOF, SOLVE_STATUS, SOLVE_STATUS_NAMES } from 'closed-chain-ik/src/core/index.js';
import { RAD2DEG } from 'closed-chain-ik/src/core/utils/constants.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(import.meta.url);

// ---------------------------------------------------------------- command line
const argv = process.argv.slice(2);
const opt = { n: 1000, block: 50, arms: ['puma560', 'ur5', 'panda', 'irb140', 'stanford'], peer: null, onlyPeerExtra: false, fkOnly: false, paths: [] };
for (let i = 0; i < argv.length; i++) {
  const a = argv[i];
  if (a === '--n') opt.n = parseInt(argv[++i], 10);
  else if (a === '--block') opt.block = Math.max(1, parseInt(argv[++i], 10));
  else if (a === '--arms') opt.arms = argv[++i].split(',');
  else if (a === '--peer') opt.peer = JSON.parse(argv[++i]);
  else if (a === '--only-peer-extra') opt.onlyPeerExtra = true;
  else if (a === '--fk-only') opt.fkOnly = true;
  else if (a.startsWith('--')) { console.error(`unknown option ${a}`); process.exit(2); }
  else opt.paths.push(path.resolve(a));
}
if (opt.paths.length === 0) {
  const repo = path.resolve(here, '../..');
  opt.paths = ['pkg-node', 'pkg-node-extras'].map((d) => path.join(repo, 'target', d, 'armature.js'));
  for (const p of opt.paths) if (!fs.existsSync(p)) { console.error(`no build at ${p}: run scripts/build.sh nodejs first`); process.exit(2); }
}
const buildLabel = (p) => ({ 'pkg-node': 'lean', 'pkg-node-extras': 'full' }[path.basename(path.dirname(p))] ?? path.basename(path.dirname(p)));
const builds = opt.paths.map((p) => ({ label: buildLabel(p), path: p, pkg: require(p) }));

// ---------------------------------------------------------------- closed-chain-ik configurations
// Solver options (closed-chain-ik README, "Solver"); the ones not listed keep the library's defaults
// (translationStep = rotationStep = 1e-3 for the finite-difference Jacobian, translationFactor =
// rotationFactor = 1). The library is made for interactive use (its examples: maxIterations 3 per
// frame, convergence 1e-3 m / 1e-5); for one-shot solves these were chosen from a sweep on 100-200
// targets per arm, before the timed runs (dampingFactor {0.001, 0.01, 0.02, 0.05}, error clamps {0.05, 0.1,
// 0.25}, divergeThreshold {0.01, 0.05, 0.25, off}, maxIterations {50, 100, 300, 2000} with 20 or 40
// restarts, stallThreshold {1e-4, 1e-7, 1e-9}):
//   dampingFactor 0.02: the default 0.001 diverges or stalls on most of these targets (with the
//     library's defaults and 20 restarts: 42-86% success); 0.01 (what the library's own
//     benchmark/solve.js uses, "higher damping for stability") and 0.02 do best, 0.05 converges
//     more slowly;
//   translationErrorClamp = rotationErrorClamp = 0.1 (the default);
//   divergeThreshold off (Infinity): a step that raises the error by more than it is reverted and
//     ends the solve; with 0.05 or 0.01 success is the same or lower;
//   stallThreshold 1e-9 (the default 1e-4 stops short of 1e-6; 1e-7 changed nothing);
//   restPoseFactor 0: no joint has a rest pose, and 0 skips the null-space term;
//   useSVD false (the default; its README warns that SVD can diverge).
// Convergence: the library stops when |position error| and |quaternion difference| are both below its
// thresholds; the quaternion difference is about half the rotation angle, so 5e-7 there is 1e-6 rad.
// Successful solves take 10-70 iterations, and an attempt not converged by then is stuck (a joint
// locked at a limit, or a local minimum), so an attempt is capped at 50 iterations (100 without restarts).
// closed-chain-ik has no restarts of its own: "restarts" here are the bench's, each from a random q
// within the limits (a fixed pseudo-random sequence per target), taken while the library's own status
// is not CONVERGED (the only signal its user has). The 1e-10 configuration cannot converge (float32
// frames, see above): it always runs to its cap, so it gets no restarts; it shows the accuracy floor.
const BASE = {
  useSVD: false,
  dampingFactor: 0.02,
  translationErrorClamp: 0.1,
  rotationErrorClamp: 0.1,
  divergeThreshold: Infinity,
  stallThreshold: 1e-9,
  restPoseFactor: 0,
};
let PEER_CONFIGS = [
  { label: 'ccik 1e-6', maxIterations: 100, translationConvergeThreshold: 1e-6, rotationConvergeThreshold: 5e-7, restarts: 0 },
  { label: 'ccik 1e-6 +40 restarts', maxIterations: 50, translationConvergeThreshold: 1e-6, rotationConvergeThreshold: 5e-7, restarts: 40 },
  { label: 'ccik 1e-10', maxIterations: 200, translationConvergeThreshold: 1e-10, rotationConvergeThreshold: 5e-11, restarts: 0 },
].map((c) => ({ ...BASE, ...c }));
if (opt.peer) {
  const extra = { ...BASE, label: 'ccik --peer', restarts: 0, ...opt.peer };
  PEER_CONFIGS = opt.onlyPeerExtra ? [extra] : [...PEER_CONFIGS, extra];
}
const SOLVER_KEYS = ['useSVD', 'maxIterations', 'stallThreshold', 'dampingFactor', 'divergeThreshold', 'restPoseFactor',
  'translationConvergeThreshold', 'rotationConvergeThreshold', 'translationFactor', 'rotationFactor',
  'translationStep', 'rotationStep', 'translationErrorClamp', 'rotationErrorClamp'];

// ---------------------------------------------------------------- double-precision 4x4 helpers (column-major)
const ident = () => { const M = new Float64Array(16); M[0] = M[5] = M[10] = M[15] = 1; return M; };
const mul = (A, B) => { const C = new Float64Array(16); for (let j = 0; j < 4; j++) for (let i = 0; i < 4; i++) { let s = 0; for (let k = 0; k < 4; k++) s += A[k * 4 + i] * B[j * 4 + k]; C[j * 4 + i] = s; } return C; };
const rotZ = (t) => { const M = ident(), c = Math.cos(t), s = Math.sin(t); M[0] = c; M[1] = s; M[4] = -s; M[5] = c; return M; };
const rotX = (t) => { const M = ident(), c = Math.cos(t), s = Math.sin(t); M[5] = c; M[6] = s; M[9] = -s; M[10] = c; return M; };
const transl = (x, y, z) => { const M = ident(); M[12] = x; M[13] = y; M[14] = z; return M; };
const fromRows = (R) => { if (R.length === 16) return Float64Array.from(R); const M = new Float64Array(16); for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) M[j * 4 + i] = R[i][j]; return M; };
// unit quaternion [x, y, z, w] (closed-chain-ik's and gl-matrix's order) of the rotation part of M
const quatOf = (M) => {
  const m00 = M[0], m10 = M[1], m20 = M[2], m01 = M[4], m11 = M[5], m21 = M[6], m02 = M[8], m12 = M[9], m22 = M[10];
  const t = m00 + m11 + m22;
  let x, y, z, w;
  if (t > 0) { const s = 2 * Math.sqrt(t + 1); w = s / 4; x = (m21 - m12) / s; y = (m02 - m20) / s; z = (m10 - m01) / s; }
  else if (m00 > m11 && m00 > m22) { const s = 2 * Math.sqrt(1 + m00 - m11 - m22); w = (m21 - m12) / s; x = s / 4; y = (m01 + m10) / s; z = (m02 + m20) / s; }
  else if (m11 > m22) { const s = 2 * Math.sqrt(1 + m11 - m00 - m22); w = (m02 - m20) / s; x = (m01 + m10) / s; y = s / 4; z = (m12 + m21) / s; }
  else { const s = 2 * Math.sqrt(1 + m22 - m00 - m11); w = (m10 - m01) / s; x = (m02 + m20) / s; y = (m12 + m21) / s; z = s / 4; }
  const n = Math.hypot(x, y, z, w);
  return [x / n, y / n, z / n, w / n];
};
const maxDiff = (A, B) => { let m = 0; for (let i = 0; i < 16; i++) m = Math.max(m, Math.abs(A[i] - B[i])); return m; };
// position error and orientation error (rad) of pose F against target T
const poseError = (F, T) => {
  const p = Math.hypot(F[12] - T[12], F[13] - T[13], F[14] - T[14]);
  const E = new Float64Array(9); // E = R_F^T R_T
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) { let s = 0; for (let k = 0; k < 3; k++) s += F[i * 4 + k] * T[j * 4 + k]; E[j * 3 + i] = s; }
  const tr = E[0] + E[4] + E[8];
  const v = Math.hypot(E[5] - E[7], E[6] - E[2], E[1] - E[3]) / 2;
  return [p, Math.atan2(v, (tr - 1) / 2)];
};

// ---------------------------------------------------------------- pseudo-random numbers
const xorshift = (seed) => { let s = seed >>> 0 || 1; return () => { s ^= s << 13; s >>>= 0; s ^= s >>> 17; s ^= s << 5; s >>>= 0; return s / 4294967296; }; };

// ---------------------------------------------------------------- the arm in closed-chain-ik
// Each DH link i becomes Joint_i (local frame `pre`, one DoF: EZ for revolute, Z for prismatic)
// followed by Link_i (local frame `post`); the base is the root Link's frame, the tool is folded into
// the last Link's frame. Standard DH, A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i):
//   revolute: pre = I, DoF Rz(q), post = Rz(theta) Tz(d) Tx(a) Rx(alpha);
//   prismatic: pre = Rz(theta), DoF Tz(q), post = Tz(d) Tx(a) Rx(alpha).
// Modified DH (Craig), A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i):
//   revolute: pre = Rx(alpha) Tx(a), DoF Rz(q), post = Rz(theta) Tz(d);
//   prismatic: pre = Rx(alpha) Tx(a) Rz(theta), DoF Tz(q), post = Tz(d).
function buildPeer(desc) {
  const frames = []; // double-precision local frames, in chain order: { kind, M, dof }
  const base = desc.base ? fromRows(desc.base) : ident();
  const tool = desc.tool ? fromRows(desc.tool) : ident();
  frames.push({ kind: 'link', M: base });
  desc.links.forEach((L, i) => {
    const a = L.a ?? 0, alpha = L.alpha ?? 0, d = L.d ?? 0, theta = L.theta ?? 0, rev = L.joint === 'R';
    let pre, post;
    if (desc.convention === 'standard') {
      pre = rev ? ident() : rotZ(theta);
      post = mul(mul(rev ? mul(rotZ(theta), transl(0, 0, d)) : transl(0, 0, d), transl(a, 0, 0)), rotX(alpha));
    } else if (desc.convention === 'modified') {
      pre = mul(rotX(alpha), transl(a, 0, 0));
      if (!rev) pre = mul(pre, rotZ(theta));
      post = rev ? mul(rotZ(theta), transl(0, 0, d)) : transl(0, 0, d);
    } else throw new Error(`unknown convention ${desc.convention}`);
    if (i === desc.links.length - 1) post = mul(post, tool);
    frames.push({ kind: 'joint', M: pre, dof: rev ? DOF.EZ : DOF.Z });
    frames.push({ kind: 'link', M: post });
  });
  // give each frame exact double position and unit quaternion; the library stores them as float32
  for (const f of frames) { f.pos = [f.M[12], f.M[13], f.M[14]]; f.quat = quatOf(f.M); }
  const objs = frames.map((f) => {
    const o = f.kind === 'link' ? new Link() : new Joint();
    o.position.set(f.pos); o.quaternion.set(f.quat); o.setMatrixNeedsUpdate();
    if (f.kind === 'joint') o.setDoF(f.dof);
    return o;
  });
  for (let i = 1; i < objs.length; i++) objs[i - 1].addChild(objs[i]);
  const root = objs[0], ee = objs[objs.length - 1];
  const joints = objs.filter((o, i) => frames[i].kind === 'joint');
  const dofs = frames.filter((f) => f.kind === 'joint').map((f) => f.dof);
  const goal = new Goal(); // all six goal DoF: position and orientation
  goal.makeClosure(ee);
  const solver = new Solver([root, goal]);
  if (solver.solvers.length !== 1) throw new Error(`closed-chain-ik found ${solver.solvers.length} chains, expected 1`);
  return { frames, joints, dofs, root, ee, goal, solver };
}

// closed-chain-ik's composition rule evaluated in double with gl-matrix (check (a) above)
function peerFkDouble(peer, q) {
  let W = ident();
  let j = 0;
  const local = new Float64Array(16), dofM = new Float64Array(16), qt = new Float64Array(4), out = new Float64Array(16);
  for (const f of peer.frames) {
    mat4.fromRotationTranslation(local, f.quat, f.pos);
    if (f.kind === 'joint') {
      const v = new Float64Array(6); v[f.dof] = q[j++];
      quat.fromEuler(qt, v[DOF.EX] * RAD2DEG, v[DOF.EY] * RAD2DEG, v[DOF.EZ] * RAD2DEG);
      mat4.fromRotationTranslation(dofM, qt, v);
      mat4.multiply(out, local, dofM);
      local.set(out);
    }
    mat4.multiply(out, W, local);
    W = Float64Array.from(out);
  }
  return W;
}

const setPeerQ = (peer, q) => { for (let i = 0; i < q.length; i++) peer.joints[i].setDoFValue(peer.dofs[i], q[i]); };
const getPeerQ = (peer) => peer.joints.map((jt, i) => jt.dofValues[peer.dofs[i]]);

// one closed-chain-ik solve of T (column-major 4x4) from seed q0, with the bench's restarts
function peerSolve(peer, cfg, T, Tquat, q0, lim, rng) {
  const { goal, solver } = peer;
  goal.position[0] = T[12]; goal.position[1] = T[13]; goal.position[2] = T[14];
  goal.quaternion.set(Tquat);
  goal.setMatrixNeedsUpdate();
  let status = -1, attempts = 0;
  for (let a = 0; a <= cfg.restarts; a++) {
    if (a === 0) setPeerQ(peer, q0);
    else { const q = new Array(q0.length); for (let i = 0; i < q.length; i++) q[i] = lim[2 * i] + rng() * (lim[2 * i + 1] - lim[2 * i]); setPeerQ(peer, q); }
    attempts++;
    try { status = solver.solve()[0]; } catch (e) { status = 'THREW'; } // 0.0.3 throws when every joint has locked at a limit
    if (status === SOLVE_STATUS.CONVERGED) break;
  }
  return { status, attempts };
}

// ---------------------------------------------------------------- run
const pct = (x, n) => `${(100 * x / n).toFixed(1)}%`.padStart(7);
const us = (x) => (x < 1000 ? x.toFixed(1) : x.toFixed(0)).padStart(8);
const quantile = (s, f) => s[Math.min(s.length - 1, Math.floor(f * s.length))];
const t0All = process.hrtime.bigint();
let fkFailed = false;

console.log(`closed-chain-ik ${JSON.parse(fs.readFileSync(path.join(here, 'node_modules/closed-chain-ik/package.json'))).version} vs armature (${builds.map((b) => `${b.label}: ${b.path}`).join(', ')}); node ${process.version}`);
console.log(`load average at start ${os.loadavg().map((x) => x.toFixed(2)).join(' ')} (${os.cpus().length} CPUs)`);
console.log(`targets per arm: ${opt.n}, in blocks of ${opt.block}; success = armature fkine of the returned q within 1e-6 (and 1e-9) of T in position (m) and orientation (rad), q within limits (+-1e-6)`);
const show = (o) => JSON.stringify(o, (k, v) => (v === Infinity ? 'Infinity' : v));
console.log(`closed-chain-ik base options: ${show(BASE)}`);
for (const c of PEER_CONFIGS) console.log(`  ${c.label}: maxIterations ${c.maxIterations}, translationConvergeThreshold ${c.translationConvergeThreshold}, rotationConvergeThreshold ${c.rotationConvergeThreshold}, restarts ${c.restarts}${Object.keys(c).some((k) => !(k in BASE) && !['label', 'maxIterations', 'translationConvergeThreshold', 'rotationConvergeThreshold', 'restarts'].includes(k)) ? ` ${show(c)}` : ''}`);

// every arm's models are checked before anything is timed
const arms = [];
for (const arm of opt.arms) {
  const robots = builds.map((b) => b.pkg.Robot.preset(arm));
  const r = robots[0];
  const desc = r.description();
  const n = r.dof;
  const lim = Array.from(r.qlim());
  const peer = buildPeer(desc);
  const rng = xorshift([...arm].reduce((h, c) => Math.imul(h ^ c.charCodeAt(0), 16777619) >>> 0, 0x2545f491));
  const randomQ = () => Array.from({ length: n }, (_, i) => { const lo = Math.max(lim[2 * i], -3), hi = Math.min(lim[2 * i + 1], 3); return lo + rng() * (hi - lo); });
  // forward-kinematics agreement, before any timing
  let fkD = 0, fk32 = 0, fkBuilds = 0;
  for (let k = 0; k < 100; k++) {
    const q = randomQ();
    const T = r.fkine(q);
    fkD = Math.max(fkD, maxDiff(peerFkDouble(peer, q), T));
    setPeerQ(peer, q); peer.ee.updateMatrixWorld();
    fk32 = Math.max(fk32, maxDiff(peer.ee.matrixWorld, T));
    for (const other of robots.slice(1)) fkBuilds = Math.max(fkBuilds, maxDiff(other.fkine(q), T)); // the armature builds agree too
  }
  const fkOk = fkD < 1e-9 && fk32 < 1e-5 && fkBuilds < 1e-9;
  console.log(`${arm} (${desc.name}, ${desc.convention} DH, ${n} joints): FK agreement on 100 random q: closed-chain-ik's frames in double ${fkD.toExponential(1)} (< 1e-9), its float32 matrixWorld ${fk32.toExponential(1)} (< 1e-5)${robots.length > 1 ? `, armature builds ${fkBuilds.toExponential(1)} (< 1e-9)` : ''} ${fkOk ? 'ok' : 'FAILED'}`);
  if (!fkOk) fkFailed = true;
  arms.push({ arm, robots, r, desc, n, lim, peer, randomQ });
}
if (fkFailed) { console.error('forward kinematics disagree: nothing timed'); process.exit(1); }
if (opt.fkOnly) process.exit(0);

const rows = [];
for (const { arm, robots, r, desc, n, lim, peer, randomQ } of arms) {
  console.log(`\n${arm} (${desc.name}, ${desc.convention} DH, ${n} joints)`);

  // closed-chain-ik: joint limits (float32 copies) and the mid-range seed, as armature's default
  for (let i = 0; i < n; i++) { peer.joints[i].setMinLimit(peer.dofs[i], lim[2 * i]); peer.joints[i].setMaxLimit(peer.dofs[i], lim[2 * i + 1]); }
  const mid = Array.from({ length: n }, (_, i) => (Number.isFinite(lim[2 * i]) && Number.isFinite(lim[2 * i + 1]) ? (lim[2 * i] + lim[2 * i + 1]) / 2 : 0));

  const solvers = [
    ...robots.map((rb, b) => { const st = { label: `armature ${builds[b].label}`, kind: 'armature', iterations: 0, restarts: 0 }; st.solve = (T) => { st.last = rb.ikine(T); return st.last.q; }; return st; }),
    ...PEER_CONFIGS.map((cfg) => {
      const st = { label: cfg.label, kind: 'peer', cfg, statuses: {}, attempts: 0 };
      st.solve = (T, Tq, k) => {
        for (const key of SOLVER_KEYS) if (key in cfg) peer.solver[key] = cfg[key];
        const res = peerSolve(peer, cfg, T, Tq, mid, lim, xorshift(0x9e3779b9 ^ (k * 2654435761)));
        st.last = res;
        return getPeerQ(peer);
      };
      return st;
    }),
  ];
  // the options are written into the Solver in every timed call (14 property writes), so the
  // configurations can alternate; that is part of the peer's time (well under a microsecond)

  const targets = Array.from({ length: opt.n }, () => r.fkine(randomQ()));
  const tquats = targets.map(quatOf);
  const warm = Array.from({ length: 100 }, () => r.fkine(randomQ()));
  for (const s of solvers) for (let k = 0; k < warm.length; k++) s.solve(warm[k], quatOf(warm[k]), -1 - k);

  for (const s of solvers) { s.times = []; s.ok6 = 0; s.ok9 = 0; s.outside = 0; s.worstP = 0; s.worstO = 0; s.errs = []; }
  // blocks of opt.block targets: each solver solves the block's targets in turn, the order of the
  // solvers rotating from block to block (with --block 1, every target alternates between solvers)
  for (let b0 = 0, blk = 0; b0 < targets.length; b0 += opt.block, blk++) {
    for (let m = 0; m < solvers.length; m++) {
      const s = solvers[(blk + m) % solvers.length];
      for (let k = b0; k < Math.min(b0 + opt.block, targets.length); k++) {
        const T = targets[k];
        const t0 = process.hrtime.bigint();
        const q = s.solve(T, tquats[k], k);
        const dt = Number(process.hrtime.bigint() - t0) / 1e3;
        s.times.push(dt);
        if (s.kind === 'peer') { const nm = SOLVE_STATUS_NAMES[s.last.status] ?? s.last.status; s.statuses[nm] = (s.statuses[nm] || 0) + 1; s.attempts += s.last.attempts; }
        else { s.iterations += s.last.iterations; s.restarts += s.last.restarts; }
        const [pe, oe] = poseError(r.fkine(q), T);
        const inLim = q.every((v, i) => v >= lim[2 * i] - 1e-6 && v <= lim[2 * i + 1] + 1e-6);
        if (!inLim) s.outside++;
        if (inLim && pe < 1e-6 && oe < 1e-6) s.ok6++;
        if (inLim && pe < 1e-9 && oe < 1e-9) s.ok9++;
        s.errs.push(Math.max(pe, oe));
      }
    }
  }
  const arma = solvers.filter((s) => s.kind === 'armature');
  for (const s of solvers) {
    s.times.sort((a, b) => a - b); s.errs.sort((a, b) => a - b);
    s.median = quantile(s.times, 0.5); s.p99 = quantile(s.times, 0.99);
    s.mean = s.times.reduce((x, y) => x + y, 0) / s.times.length;
  }
  console.log(`  ${'solver'.padEnd(24)} ${'ok 1e-6'.padStart(7)} ${'ok 1e-9'.padStart(7)} ${'median'.padStart(8)} ${'p99'.padStart(8)} ${'mean'.padStart(8)}  ${arma.map((a) => `/${a.label.replace('armature ', '')}`.padStart(16)).join(' ')}  median error  notes`);
  for (const s of solvers) {
    const ratios = arma.map((a) => (s.kind === 'peer' ? `${(s.median / a.median).toFixed(1)}x`.padStart(16) : ''.padStart(16))).join(' ');
    const notes = s.kind === 'peer' ? `status ${Object.entries(s.statuses).map(([k, v]) => `${k} ${v}`).join(', ')}; mean attempts ${(s.attempts / opt.n).toFixed(2)}` : `mean iterations ${(s.iterations / opt.n).toFixed(1)}, mean restarts ${(s.restarts / opt.n).toFixed(2)}`;
    console.log(`  ${s.label.padEnd(24)} ${pct(s.ok6, opt.n)} ${pct(s.ok9, opt.n)} ${us(s.median)} ${us(s.p99)} ${us(s.mean)}  ${ratios}  ${quantile(s.errs, 0.5).toExponential(1).padStart(12)}  ${s.outside ? `${s.outside} outside limits; ` : ''}${notes}`);
    rows.push({ arm, ...s });
  }
  {
    const a = arma[0];
    let f6 = 0, f9 = 0; const fe = [];
    for (let k = 0; k < targets.length; k++) {
      const q32 = Array.from(Float32Array.from(robots[0].ikine(targets[k]).q));
      const [pe, oe] = poseError(r.fkine(q32), targets[k]);
      if (pe < 1e-6 && oe < 1e-6) f6++;
      if (pe < 1e-9 && oe < 1e-9) f9++;
      fe.push(Math.max(pe, oe));
    }
    fe.sort((x, y) => x - y);
    console.log(`  ${'f32 floor (untimed)'.padEnd(24)} ${pct(f6, opt.n)} ${pct(f9, opt.n)} ${''.padStart(8)} ${''.padStart(8)} ${''.padStart(8)}  ${arma.map(() => ''.padStart(16)).join(' ')}  ${quantile(fe, 0.5).toExponential(1).padStart(12)}  ${a.label}'s solutions with q rounded to float32`);
  }
}
console.log(`\ntimes in microseconds per solve (process.hrtime.bigint, one call per target per solver, alternating in blocks of ${opt.block} targets); "/lean", "/full" columns: the peer's median over that armature build's median; median error: the median over targets of max(position error, orientation error) of the returned q`);
console.log(`load average at end ${os.loadavg().map((x) => x.toFixed(2)).join(' ')}`);
console.log(`total run time ${(Number(process.hrtime.bigint() - t0All) / 1e9).toFixed(1)} s`);
