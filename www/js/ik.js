// Inverse kinematics for the page: the core's `robot.ikine` / `robot.ikineAll` when the package
// has them (feature-detected), otherwise a small damped-least-squares loop here that uses only the
// core's fkine and jacob0. The panel: a typed target pose, the solver status (honest about
// unreachable targets) and, for arms with a closed form, every solution by branch.

import { DEG, fmt, parseNumber, markInvalid } from './format.js';

/** Solves a 6 x 6 (or k x k) linear system by Gaussian elimination with partial pivoting. */
function solveLinear(A, b) {
  const k = b.length;
  const M = A.map((r, i) => r.concat([b[i]]));
  for (let c = 0; c < k; c++) {
    let p = c;
    for (let r = c + 1; r < k; r++) if (Math.abs(M[r][c]) > Math.abs(M[p][c])) p = r;
    [M[c], M[p]] = [M[p], M[c]];
    const d = M[c][c];
    if (Math.abs(d) < 1e-300) return null;
    for (let r = c + 1; r < k; r++) {
      const f = M[r][c] / d;
      for (let j = c; j <= k; j++) M[r][j] -= f * M[c][j];
    }
  }
  const x = new Array(k).fill(0);
  for (let r = k - 1; r >= 0; r--) {
    let s = M[r][k];
    for (let j = r + 1; j < k; j++) s -= M[r][j] * x[j];
    x[r] = s / M[r][r];
  }
  return x;
}

/** World-frame pose error [p_t - p, log(R_t R^T)] of column-major 4x4s via the core's logSO3. */
function poseError(core, Tt, T) {
  const e = [Tt[12] - T[12], Tt[13] - T[13], Tt[14] - T[14]];
  const Rt = (i, j) => Tt[4 * j + i], R = (i, j) => T[4 * j + i];
  const E = new Float64Array(9); // R_t R^T column-major
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) {
    let s = 0;
    for (let k = 0; k < 3; k++) s += Rt(i, k) * R(j, k);
    E[3 * j + i] = s;
  }
  let w;
  try { w = core.logSO3(E); } catch { w = [0, 0, 0]; }
  return e.concat([w[0], w[1], w[2]]);
}

/**
 * Page-side fallback: damped least squares on the masked rows, clamped to the joint limits.
 * Returns the same shape as the core's ikine report.
 */
/** The task components each IK mode solves for, as the core's mask [x, y, z, rx, ry, rz]. */
export const IK_MASKS = {
  pose: [1, 1, 1, 1, 1, 1],
  position: [1, 1, 1, 0, 0, 0],
  planar: [1, 1, 0, 0, 0, 1], // x, y and the angle about z: a planar arm's whole task
};

export function fallbackIkine(core, robot, Tt, q0, mask, qlim) {
  const n = robot.dof;
  const rows = [0, 1, 2, 3, 4, 5].filter((r) => mask[r] !== 0);
  const q = Float64Array.from(q0);
  let lambda = 0.02;
  let err = poseError(core, Tt, robot.fkine(q));
  const norm = (e) => Math.hypot(...rows.map((r) => e[r]));
  let iterations = 0;
  for (; iterations < 300 && norm(err) > 1e-10; iterations++) {
    const J = robot.jacob0(q);
    const k = rows.length;
    const A = rows.map((ri) => rows.map((rj) => { let s = 0; for (let c = 0; c < n; c++) s += J[6 * c + ri] * J[6 * c + rj]; return s + (ri === rj ? lambda * lambda : 0); }));
    const y = solveLinear(A, rows.map((r) => err[r]));
    if (!y) break;
    const trial = Float64Array.from(q);
    for (let c = 0; c < n; c++) {
      let s = 0;
      for (let a = 0; a < k; a++) s += J[6 * c + rows[a]] * y[a];
      // Never push a joint further outside its limits than where it started.
      trial[c] = Math.min(Math.max(qlim[2 * c + 1], q0[c]), Math.max(Math.min(qlim[2 * c], q0[c]), q[c] + s));
    }
    const e2 = poseError(core, Tt, robot.fkine(trial));
    if (norm(e2) < norm(err)) { q.set(trial); err = e2; lambda = Math.max(1e-4, lambda * 0.5); } else { lambda *= 4; if (lambda > 1e3) break; }
  }
  const position = Math.hypot(...[0, 1, 2].filter((r) => mask[r]).map((r) => err[r]));
  const orientation = Math.hypot(...[3, 4, 5].filter((r) => mask[r]).map((r) => err[r]));
  const success = position < 1e-6 && orientation < 1e-6;
  let reason = success ? 'converged' : `did not reach the target: ${fmt(position * 1000, 2)} mm and ${fmt(orientation / DEG, 2)}° away after ${iterations} iterations (out of reach, or blocked by joint limits)`;
  return { q, success, iterations, restarts: 0, residual: { position, orientation }, reason, method: 'page DLS (fallback)', branch: null };
}

export const hasCoreIk = (robot) => typeof robot.ikine === 'function';

/** One IK solve with the best solver available. */
export function solveIk(app, Tt, mode, interactive = false) {
  const robot = app.robot;
  const mask = IK_MASKS[mode];
  if (hasCoreIk(robot)) {
    const options = { q0: Array.from(app.q), mask };
    try {
      // While dragging, a few restarts keep the page responsive when the target is out of reach.
      if (interactive) {
        try { return robot.ikine(Tt, { ...options, maxRestarts: 3, timeBudgetMs: 12 }); } catch (e) { if (!/maxRestarts|timeBudgetMs/.test(e.message)) throw e; }
      }
      return robot.ikine(Tt, options);
    } catch (e) {
      return { q: app.q, success: false, iterations: 0, restarts: 0, residual: { position: NaN, orientation: NaN }, reason: e.message, method: 'core', branch: null };
    }
  }
  return fallbackIkine(app.core, robot, Tt, app.q, mask, app.robot.qlim());
}

export function createIkPanel(els, app) {
  const names = ['x', 'y', 'z', 'roll', 'pitch', 'yaw'];
  els.form.innerHTML = `
    <fieldset class="inline"><legend>Solve for</legend>
      <label><input type="radio" name="ik-mode" value="pose"> <span id="ik-pose-label">position and orientation</span></label>
      <label><input type="radio" name="ik-mode" value="position"> position only</label></fieldset>
    <div class="bt-grid" id="ik-fields"></div>
    <div class="row-actions"><button type="button" id="ik-solve">Solve</button><button type="button" id="ik-current">Use current tool pose</button></div>
    <p class="muted" id="ik-solver"></p>`;
  const grid = els.form.querySelector('#ik-fields');
  const fields = names.map((name, k) => {
    const label = document.createElement('label');
    const span = document.createElement('span');
    const input = document.createElement('input');
    input.type = 'text';
    input.id = `ik-${name}`;
    const msg = document.createElement('span');
    msg.className = 'cell-msg';
    msg.hidden = true;
    label.append(span, input, msg);
    grid.appendChild(label);
    return { name, span, input, msg, angle: k >= 3 };
  });
  const modeInputs = els.form.querySelectorAll('input[name=ik-mode]');
  modeInputs.forEach((r) => r.addEventListener('change', () => { app.ikPositionOnly = r.value === 'position'; }));
  // (the mode itself is app.ikMode(): 'pose', 'planar' or 'position')
  els.form.querySelector('#ik-current').addEventListener('click', () => fillFromPose(app.lastT));
  els.form.querySelector('#ik-solve').addEventListener('click', () => {
    const v = [];
    for (const f of fields) {
      const r = parseNumber(f.input.value);
      if (r.error) { markInvalid(f.input, f.msg, r.error); f.input.focus(); return; }
      markInvalid(f.input, f.msg, null);
      v.push(f.angle && app.units === 'deg' ? r.value * DEG : r.value);
    }
    const R = app.core.rpyToMatrix(v.slice(3), app.rpyOrder);
    app.solveTarget(Float64Array.from([R[0], R[1], R[2], 0, R[3], R[4], R[5], 0, R[6], R[7], R[8], 0, v[0], v[1], v[2], 1]));
  });

  function fillFromPose(T) {
    const R = [T[0], T[1], T[2], T[4], T[5], T[6], T[8], T[9], T[10]];
    const rpy = app.core.matrixToRpy(R, app.rpyOrder);
    const vals = [T[12], T[13], T[14], ...rpy];
    fields.forEach((f, k) => { f.input.value = String(+(f.angle && app.units === 'deg' ? vals[k] / DEG : vals[k]).toFixed(6)); markInvalid(f.input, f.msg, null); });
  }

  return {
    /** Labels and solver note for the current robot and units. */
    render() {
      const u = app.units === 'deg' ? '°' : 'rad';
      fields.forEach((f) => { f.span.textContent = `${f.name} (${f.angle ? u : 'm'})`; });
      // Fewer than six joints cannot hold a full pose in general: position only, and say so; a
      // planar arm with three or more joints can hold x, y and its angle in the plane.
      const mode = app.ikMode();
      const few = mode === 'position' && app.robot.dof < 6;
      els.form.querySelector('#ik-pose-label').textContent = app.robot.dof < 6 && app.planar ? 'position and angle in the xy plane (x, y, φ)' : 'position and orientation';
      modeInputs.forEach((r) => {
        r.checked = (r.value === 'position') === (mode === 'position');
        if (r.value === 'pose') {
          r.disabled = few && !app.ikPositionOnly;
          r.parentElement.title = r.disabled ? `needs 6 joints, or 3 in a plane (this arm has ${app.robot.dof})` : '';
        }
      });
      els.form.querySelector('#ik-solver').textContent = `Orientation typed as roll-pitch-yaw, order ${app.rpyOrder} (see Tool pose). Solver: ${hasCoreIk(app.robot) ? 'the core\'s robot.ikine' : 'page-side damped least squares on the core\'s fkine and jacob0 (robot.ikine is not in this build)'}.`;
      if (app.lastT) fillFromPose(app.lastT);
      els.branches.textContent = '';
      els.status.textContent = '';
      els.status.className = 'ik-status';
    },
    /** Shows a solver report. */
    report(r) {
      const res = r.residual || {};
      els.status.className = `ik-status ${r.success ? 'ok' : 'fail'}`;
      els.status.textContent = r.success
        ? `Reached (${r.method}${r.branch ? `, branch: ${r.branch}` : ''}): ${r.iterations} iterations, residual ${fmt((res.position ?? 0) * 1000, 4)} mm, ${fmt((res.orientation ?? 0) / DEG, 4)}°.`
        : `Target not reached: ${r.reason}`;
    },
    /** Lists closed-form solutions (or says why there are none). */
    branches(T) {
      els.branches.textContent = '';
      if (typeof app.robot.ikineAll !== 'function') return;
      let list;
      try { list = app.robot.ikineAll(T, Array.from(app.q)); } catch (e) {
        const p = document.createElement('p'); p.className = 'muted'; p.textContent = `No closed form: ${e.message}`; els.branches.appendChild(p); return;
      }
      const current = Array.from(app.q);
      const h = document.createElement('p');
      h.textContent = list.length ? `Closed-form solutions (${list.length}); choose one:` : 'The closed form finds no solution for this pose.';
      const box = document.createElement('div');
      box.className = 'branches';
      box.setAttribute('role', 'group');
      box.setAttribute('aria-label', 'Closed-form solutions');
      for (const s of list) {
        const b = document.createElement('button');
        b.type = 'button';
        const outside = s.withinLimits === false;
        b.textContent = outside ? `${s.branch} (outside limits)` : s.branch;
        b.title = `q = [${Array.from(s.q, (x) => fmt(x, 3)).join(', ')}] (rad / m)`;
        b.setAttribute('aria-pressed', String(current !== null && s.q.every((x, i) => Math.abs(x - current[i]) < 1e-6)));
        b.addEventListener('click', () => {
          app.setQ(Float64Array.from(s.q), { keepTarget: true });
          for (const o of box.children) o.setAttribute('aria-pressed', String(o === b));
        });
        box.appendChild(b);
      }
      els.branches.append(h, box);
    },
  };
}


