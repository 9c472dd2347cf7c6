// Node benchmark: fkine and jacob0 for Puma 560 and Panda, wasm core vs the plain-JS baseline.
// usage: node bench/kinematics.cjs [path/to/the package's node entry]   (build: scripts/build.sh nodejs)
// Prints ns per pose for each path and the ratio to plain JS (lower is faster).
'use strict';
const path = require('path');
const pkg = require(process.argv[2] ? path.resolve(process.argv[2]) : path.join(__dirname, '../target/pkg-node/armature.js'));
const { PlainDH } = require('./dh_plain.cjs');

const K = 1000; // poses per batch
function configs(r, count, seed) {
  const lim = r.qlim(); const n = r.dof; const qs = new Float64Array(count * n);
  let s = seed;
  const rnd = () => { s = (s * 1103515245 + 12345) % 2147483648; return s / 2147483648; };
  for (let k = 0; k < count; k++) for (let i = 0; i < n; i++) {
    const lo = Number.isFinite(lim[2 * i]) ? lim[2 * i] : -Math.PI, hi = Number.isFinite(lim[2 * i + 1]) ? lim[2 * i + 1] : Math.PI;
    qs[k * n + i] = lo + (hi - lo) * rnd();
  }
  return qs;
}

function time(fn, reps) {
  for (let i = 0; i < Math.max(1, reps >> 3); i++) fn(); // warm up
  const best = [];
  for (let round = 0; round < 7; round++) {
    const t0 = process.hrtime.bigint();
    for (let i = 0; i < reps; i++) fn();
    best.push(Number(process.hrtime.bigint() - t0) / reps);
  }
  best.sort((a, b) => a - b);
  return best[3]; // median of 7 rounds, ns per call
}

const rows = [];
let sink = 0;
for (const name of ['puma560', 'panda']) {
  const r = pkg.Robot.preset(name);
  const n = r.dof;
  const plain = new PlainDH(r.description());
  const qs = configs(r, K, 7);
  const qArrays = Array.from({ length: K }, (_, k) => Array.from(qs.subarray(k * n, (k + 1) * n)));
  const qTyped = Array.from({ length: K }, (_, k) => qs.slice(k * n, (k + 1) * n));
  const out = new Float64Array(16), jout = new Float64Array(6 * n), outs = new Float64Array(16 * K);
  // the two implementations agree before we time them
  for (let k = 0; k < K; k++) { plain.fkine(qTyped[k], out); const w = r.fkine(qTyped[k]); for (let i = 0; i < 16; i++) if (Math.abs(w[i] - out[i]) > 1e-12) throw new Error('mismatch'); }

  // plain JS in the two forms a caller writes: allocating its result, or into a preallocated one
  const jsAlloc = time(() => { for (let k = 0; k < K; k++) { const o = new Float64Array(16); plain.fkine(qTyped[k], o); sink += o[12]; } }, 20) / K;
  const jsInto = time(() => { for (let k = 0; k < K; k++) { plain.fkine(qTyped[k], out); sink += out[12]; } }, 20) / K;
  const alloc = time(() => { for (let k = 0; k < K; k++) sink += r.fkine(qTyped[k])[12]; }, 20) / K;
  const allocArr = time(() => { for (let k = 0; k < K; k++) sink += r.fkine(qArrays[k])[12]; }, 20) / K;
  const into = time(() => { for (let k = 0; k < K; k++) sink += r.fkine(qTyped[k], out)[12]; }, 20) / K;
  const jsBatch = time(() => { for (let k = 0; k < K; k++) plain.fkine(qs.subarray(k * n, (k + 1) * n), outs.subarray(16 * k, 16 * k + 16)); sink += outs[12]; }, 20) / K;
  const batch = time(() => { r.fkineBatch(qs, outs); sink += outs[12]; }, 20) / K;
  const jjs = time(() => { for (let k = 0; k < K; k++) { plain.jacob0(qTyped[k], out, jout); sink += jout[0]; } }, 20) / K;
  const jw = time(() => { for (let k = 0; k < K; k++) sink += r.jacob0(qTyped[k], jout)[0]; }, 20) / K;
  const st = time(() => { for (let k = 0; k < K; k += 10) sink += r.state(qTyped[k]).pose[12]; }, 20) / (K / 10);
  rows.push([name, 'fkine, plain JS allocating its result', jsAlloc, 1]);
  rows.push([name, 'fkine, robot.fkine(q: Float64Array), fresh result', alloc, alloc / jsAlloc]);
  rows.push([name, 'fkine, robot.fkine(q: Array), fresh result', allocArr, allocArr / jsAlloc]);
  rows.push([name, 'fkine, plain JS into a preallocated array', jsInto, 1]);
  rows.push([name, 'fkine, robot.fkine(q, out)', into, into / jsInto]);
  rows.push([name, `fkine, plain JS loop over ${K} poses into one array`, jsBatch, 1]);
  rows.push([name, `fkine, robot.fkineBatch(qs, out) (${K} poses)`, batch, batch / jsBatch]);
  rows.push([name, 'jacob0, plain JS into preallocated arrays', jjs, 1]);
  rows.push([name, 'jacob0, robot.jacob0(q, out)', jw, jw / jjs]);
  rows.push([name, 'robot.state(q) (everything the page draws)', st, NaN]);
}
console.log('| robot | path | ns per pose | ratio to plain JS |');
console.log('|---|---|---:|---:|');
for (const [n, p, t, ratio] of rows) console.log(`| ${n} | ${p} | ${t.toFixed(0)} | ${Number.isNaN(ratio) ? '' : ratio.toFixed(2)} |`);
if (sink === 42) console.log('');
