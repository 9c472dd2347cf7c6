// Inverse kinematics for the page: the core's `robot.ikine` / `robot.ikineAll`. The panel: a typed target pose, the solver status (honest about
// unreachable targets) and, for arms with a closed form, every solution by branch.

import { DEG, fmt, fmtAngle, readCell, markInvalid, markNote } from './format.js';

/** The task components each IK mode solves for, as the core's mask [x, y, z, rx, ry, rz]. */
export const IK_MASKS = {
  pose: [1, 1, 1, 1, 1, 1],
  position: [1, 1, 1, 0, 0, 0],
  planar: [1, 1, 0, 0, 0, 1], // x, y and the angle about z: a planar arm's whole task
};

/** One IK solve with the core's numerical solver, starting from the current q. */
export function solveIk(app, Tt, mode, interactive = false) {
  const options = { q0: Array.from(app.q), mask: IK_MASKS[mode] };
  // While dragging, a few restarts keep the page responsive when the target is out of reach.
  if (interactive) Object.assign(options, { maxRestarts: 3, timeBudgetMs: 12 });
  try {
    return app.robot.ikine(Tt, options);
  } catch (e) {
    return { q: app.q, success: false, iterations: 0, restarts: 0, residual: { position: NaN, orientation: NaN }, reason: e.message, method: 'core', branch: null };
  }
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
  els.form.querySelector('#ik-current').addEventListener('click', () => fillFromPose(app.state));
  els.form.querySelector('#ik-solve').addEventListener('click', () => {
    const v = [];
    for (const f of fields) {
      const r = readCell(f.input.value, f.angle, app.units);
      if (r.error) { markInvalid(f.input, f.msg, r.error); f.input.focus(); return; }
      markNote(f.input, f.msg, r.note);
      v.push(r.value);
    }
    const R = app.core.rpyToMatrix(v.slice(3), app.rpyOrder);
    app.solveTarget(R, v.slice(0, 3));
  });

  /** Fills the fields with the tool pose of `state` (the core's robot.state(q)). */
  function fillFromPose(state) {
    const rpy = app.core.matrixToRpy(state.rotation, app.rpyOrder);
    const vals = [...state.position, ...rpy];
    fields.forEach((f, k) => { f.input.value = String(+(f.angle && app.units === 'deg' ? vals[k] / DEG : vals[k]).toFixed(6)); markInvalid(f.input, f.msg, null); });
  }

  /** Joint values as text: revolute in the page's angle unit, prismatic in metres. */
  function qList(q) {
    return Array.from(q, (x, i) => (app.desc.links[i]?.joint === 'P' ? `${fmt(x, 3)} m` : fmtAngle(x, app.units, app.units === 'deg' ? 1 : 3))).join(', ');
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
      els.form.querySelector('#ik-solver').textContent = `Orientation typed as roll-pitch-yaw, order ${app.rpyOrder} (see Tool pose). Solver: the core's robot.ikine.`;
      if (app.state) fillFromPose(app.state);
      els.branches.textContent = '';
      els.status.textContent = '';
      els.status.className = 'ik-status';
    },
    /** Forgets the last report and branches (the arm was moved by hand: they no longer apply). */
    clear() {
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
      try { list = app.robot.ikineAll(T, app.q); } catch (e) {
        const p = document.createElement('p'); p.className = 'muted'; p.textContent = `No closed form: ${e.message}`; els.branches.appendChild(p); return;
      }
      const current = Array.from(app.q);
      const h = document.createElement('p');
      h.textContent = list.length ? `Closed-form solutions (${list.length}); choose one:` : 'The closed form finds no solution for this pose.';
      const box = document.createElement('div');
      box.className = 'branches';
      box.setAttribute('role', 'group');
      box.setAttribute('aria-label', 'Closed-form solutions');
      list.forEach((s, k) => {
        const row = document.createElement('div');
        row.className = 'branch';
        const b = document.createElement('button');
        b.type = 'button';
        const outside = s.withinLimits === false;
        b.textContent = outside ? `${s.branch} (outside limits)` : s.branch;
        // the joint values as text beside the button, in the page's units (not only in a tooltip)
        const qText = document.createElement('span');
        qText.className = 'branch-q muted';
        qText.id = `branch-q-${k}`;
        qText.textContent = `q = [${qList(s.q)}]`;
        b.setAttribute('aria-describedby', qText.id);
        b.setAttribute('aria-pressed', String(current !== null && s.q.every((x, i) => Math.abs(x - current[i]) < 1e-6)));
        b.addEventListener('click', () => {
          app.setQ(Float64Array.from(s.q), { keepTarget: true });
          for (const o of box.querySelectorAll('button')) o.setAttribute('aria-pressed', String(o === b));
          els.status.className = `ik-status ${outside ? 'warn' : 'ok'}`;
          els.status.textContent = `Switched to branch ${s.branch}${outside ? ' (outside the joint limits)' : ''}: the same tool pose, q = [${qList(s.q)}].`;
        });
        row.append(b, qText);
        box.appendChild(row);
      });
      els.branches.append(h, box);
    },
  };
}


