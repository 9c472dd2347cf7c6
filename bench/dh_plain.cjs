// A plain-JS DH chain written as well as we can, as the baseline for the wasm benchmarks:
// flat Float64Arrays, constants precomputed, no allocation in the loop, the same fused product
// (Rz Tz then Tx Rx on a 3x4 block) the Rust core uses.
'use strict';

class PlainDH {
  constructor(description) {
    const links = description.links;
    this.n = links.length;
    this.modified = description.convention === 'modified';
    this.prismatic = new Uint8Array(this.n);
    this.k = new Float64Array(8 * this.n); // a, d, theta, cos alpha, sin alpha, cos theta, sin theta
    links.forEach((l, i) => {
      this.prismatic[i] = l.joint === 'P' ? 1 : 0;
      const o = 8 * i;
      this.k[o] = l.a || 0; this.k[o + 1] = l.d || 0; this.k[o + 2] = l.theta || 0;
      this.k[o + 3] = Math.cos(l.alpha || 0); this.k[o + 4] = Math.sin(l.alpha || 0);
      this.k[o + 5] = Math.cos(l.theta || 0); this.k[o + 6] = Math.sin(l.theta || 0);
    });
    const rows = (M) => { const o = new Float64Array(12); for (let c = 0; c < 4; c++) for (let r = 0; r < 3; r++) o[3 * c + r] = M[r][c]; return o; };
    const I = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
    this.base = rows(description.base || I);
    this.tool = rows(description.tool || I);
    this.m = new Float64Array(12);
    this.axes = new Float64Array(6 * this.n);
  }

  // out: Float64Array(16), column-major base A1..An tool
  fkine(q, out) {
    const m = this.m; m.set(this.base);
    this.chain(q, m, null);
    this.finish(m, out);
  }

  chain(q, m, axes) {
    const k = this.k, n = this.n, mod = this.modified;
    for (let i = 0; i < n; i++) {
      const o = 8 * i;
      let ct, st, d;
      if (this.prismatic[i]) { ct = k[o + 5]; st = k[o + 6]; d = k[o + 1] + q[i]; } else { const t = k[o + 2] + q[i]; ct = Math.cos(t); st = Math.sin(t); d = k[o + 1]; }
      const a = k[o], ca = k[o + 3], sa = k[o + 4];
      if (mod) { txrx(m, a, ca, sa); if (axes) saveAxis(m, axes, i); rztz(m, ct, st, d); } else { if (axes) saveAxis(m, axes, i); rztz(m, ct, st, d); txrx(m, a, ca, sa); }
    }
  }

  finish(m, out) {
    const t = this.tool;
    for (let c = 0; c < 4; c++) {
      for (let r = 0; r < 3; r++) out[4 * c + r] = m[r] * t[3 * c] + m[3 + r] * t[3 * c + 1] + m[6 + r] * t[3 * c + 2] + (c === 3 ? m[9 + r] : 0);
      out[4 * c + 3] = c === 3 ? 1 : 0;
    }
  }

  // tOut: Float64Array(16); jOut: Float64Array(6n) column-major, rows [v; w]
  jacob0(q, tOut, jOut) {
    const m = this.m; m.set(this.base);
    const ax = this.axes;
    this.chain(q, m, ax);
    this.finish(m, tOut);
    const px = tOut[12], py = tOut[13], pz = tOut[14];
    for (let i = 0; i < this.n; i++) {
      const o = 6 * i;
      const ox = ax[o], oy = ax[o + 1], oz = ax[o + 2], zx = ax[o + 3], zy = ax[o + 4], zz = ax[o + 5];
      if (this.prismatic[i]) { jOut[o] = zx; jOut[o + 1] = zy; jOut[o + 2] = zz; jOut[o + 3] = 0; jOut[o + 4] = 0; jOut[o + 5] = 0; } else {
        const rx = px - ox, ry = py - oy, rz = pz - oz;
        jOut[o] = zy * rz - zz * ry; jOut[o + 1] = zz * rx - zx * rz; jOut[o + 2] = zx * ry - zy * rx;
        jOut[o + 3] = zx; jOut[o + 4] = zy; jOut[o + 5] = zz;
      }
    }
  }
}

function saveAxis(m, axes, i) { const o = 6 * i; axes[o] = m[9]; axes[o + 1] = m[10]; axes[o + 2] = m[11]; axes[o + 3] = m[6]; axes[o + 4] = m[7]; axes[o + 5] = m[8]; }
function rztz(m, c, s, d) { for (let r = 0; r < 3; r++) { const x = m[r], y = m[3 + r]; m[r] = c * x + s * y; m[3 + r] = c * y - s * x; m[9 + r] += d * m[6 + r]; } }
function txrx(m, a, c, s) { for (let r = 0; r < 3; r++) { const y = m[3 + r], z = m[6 + r]; m[9 + r] += a * m[r]; m[3 + r] = c * y + s * z; m[6 + r] = c * z - s * y; } }

module.exports = { PlainDH };
