// Node benchmark of URDF import: Robot.fromUrdf of the Franka Panda, fkine of the URDF chain against
// fkine of its own derived DH table (the same arm, the same q) and against the plain-JS DH baseline,
// and dhDescription. Prints the median of 7 rounds and the ratios; nothing here is asserted.
// usage: node bench/urdf.cjs [path/to/the package's node entry]   (build: scripts/build.sh nodejs)
'use strict';
const fs = require('fs');
const path = require('path');
const pkg = require(process.argv[2] ? path.resolve(process.argv[2]) : path.join(__dirname, '../target/pkg-node/armature.js'));
const { PlainDH } = require('./dh_plain.cjs');
const data = JSON.parse(fs.readFileSync(path.join(__dirname, '../tests/data/urdf.json'), 'utf8'));

function time(fn, reps) {
  for (let i = 0; i < Math.max(1, reps >> 3); i++) fn();
  const rounds = [];
  for (let round = 0; round < 7; round++) {
    const t0 = process.hrtime.bigint();
    for (let i = 0; i < reps; i++) fn();
    rounds.push(Number(process.hrtime.bigint() - t0) / reps);
  }
  rounds.sort((a, b) => a - b);
  return rounds[3]; // ns per call
}

const K = 1000;
let sink = 0;
console.log('| robot | fromUrdf | dhDescription | fkine URDF chain | fkine derived DH | plain-JS DH | URDF / DH |');
console.log('|---|---:|---:|---:|---:|---:|---:|');
for (const r of data.robots) {
  const options = { base: r.base, tip: r.tip };
  const parse = time(() => { const x = pkg.Robot.fromUrdf(r.urdf, options); sink += x.dof; x.free(); }, 200);
  const urdf = pkg.Robot.fromUrdf(r.urdf, options);
  const derive = time(() => { sink += urdf.dhDescription('standard').links.length; }, 2000);
  const desc = urdf.dhDescription('standard');
  const dh = new pkg.Robot(desc);
  const plain = new PlainDH(desc);
  const n = urdf.dof;
  const qs = Array.from({ length: K }, (_, k) => Float64Array.from({ length: n }, (_, i) => Math.sin(0.37 * (7 * k + 3 * i))));
  const out = new Float64Array(16);
  let k = 0;
  const tUrdf = time(() => { urdf.fkine(qs[k = (k + 1) % K], out); sink += out[12]; }, 200000);
  const tDh = time(() => { dh.fkine(qs[k = (k + 1) % K], out); sink += out[12]; }, 200000);
  const tPlain = time(() => { plain.fkine(qs[k = (k + 1) % K], out); sink += out[12]; }, 200000);
  const us = (ns) => `${(ns / 1000).toFixed(1)} µs`;
  console.log(`| ${r.name} (${n} joints) | ${us(parse)} | ${us(derive)} | ${tUrdf.toFixed(0)} ns | ${tDh.toFixed(0)} ns | ${tPlain.toFixed(0)} ns | ${(tUrdf / tDh).toFixed(2)} |`);
  urdf.free(); dh.free();
}
if (sink === 42) console.log('');
