// Inverse kinematics for the page: the core's `robot.ikine` / `robot.ikineAll`. The panel: a typed target pose, the solver status (honest about
// unreachable targets) and, for arms with a closed form, every solution by branch.

import { DEG, fmt, fmtAngle, readCell, readField, writeField, markInvalid, markNote, unreachedSentence } from './format.js';
import { wrapToRange } from './joints.js';
import { fullCore, withFullRobot } from './full-core.js';

/** The task components each IK mode solves for, as the core's mask [x, y, z, rx, ry, rz]. */
export const IK_MASKS = {
  pose: [1, 1, 1, 1, 1, 1],
  position: [1, 1, 1, 0, 0, 0],
  planar: [1, 1, 0, 0, 0, 1], // x, y and the angle about z: a planar arm's whole task
};

/** The numerical methods' names (the core's `method`), as the status line says them. */
const METHOD_NAMES = { lm: 'Levenberg-Marquardt', nr: 'Newton-Raphson', jt: 'Jacobian transpose', ccd: 'cyclic coordinate descent' };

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

/**
 * The joints of `q` beyond their limits, as text in the page's units ("joint 3 at 240.0°, limits
 * [−160°, 160°]"); with `names` (a URDF's joint names) "joint 3 (elbow) at ...".
 */
export function limitBreaches(q, links, units, names = null) {
  const show = (x, link) => jointValue(x, link, units);
  return Array.from(q).flatMap((x, i) => {
    const link = links[i];
    if (!link?.qlim || (x >= link.qlim[0] - 1e-9 && x <= link.qlim[1] + 1e-9)) return [];
    return [`joint ${i + 1}${names?.[i] ? ` (${names[i]})` : ''} at ${show(x, link)}, limits [${show(link.qlim[0], link)}, ${show(link.qlim[1], link)}]`];
  });
}

/** A joint value as text: a prismatic joint's in metres, a revolute joint's in the page's `units`. */
function jointValue(x, link, units) {
  return link?.joint === 'P' ? `${fmt(x, 3)} m` : fmtAngle(x, units, units === 'deg' ? 1 : 3);
}

export function createIkPanel(els, app) {
  // the task fields; a planar arm has x, y and, when it can hold it, φ (its angle in the plane)
  const names = ['x', 'y', 'z', 'roll', 'pitch', 'yaw', 'phi'];
  els.form.innerHTML = `
    <form id="ik-task" novalidate>
    <fieldset class="inline"><legend>Solve for</legend>
      <label><input type="radio" name="ik-mode" value="pose"> <span id="ik-pose-label">position and orientation</span></label>
      <label><input type="radio" name="ik-mode" value="position"> position only</label></fieldset>
    <div class="bt-grid" id="ik-fields"></div>
    <div class="row-actions"><button type="submit" id="ik-solve">Solve</button><button type="button" id="ik-current">Use current tool pose</button></div>
    </form>
    <p class="muted" id="ik-solver"></p>`;
  const grid = els.form.querySelector('#ik-fields');
  const fields = names.map((name) => {
    const label = document.createElement('label');
    const span = document.createElement('span');
    const input = document.createElement('input');
    input.type = 'text';
    input.id = `ik-${name}`;
    input.autocomplete = 'off';
    const msg = document.createElement('span');
    msg.className = 'cell-msg';
    msg.id = `ik-${name}-msg`;
    msg.hidden = true;
    input.setAttribute('aria-describedby', msg.id);
    label.append(span, input, msg);
    grid.appendChild(label);
    return { name, label, span, input, msg, angle: ['roll', 'pitch', 'yaw', 'phi'].includes(name) };
  });
  const field = (name) => fields.find((f) => f.name === name);
  const why = document.createElement('details');
  why.className = 'ik-details';
  why.hidden = true;
  why.innerHTML = '<summary>Details</summary><p></p>';
  els.status.after(why);

  /** The fields this arm and mode use: x, y (and φ) for a planar arm, else the whole pose (x, y, z only in position-only mode, where the orientation is not asked for). */
  function shownFields() {
    if (!app.planar) return fields.filter((f) => f.name !== 'phi' && !(f.angle && app.ikMode() === 'position'));
    return fields.filter((f) => f.name === 'x' || f.name === 'y' || (f.name === 'phi' && app.ikMode() === 'planar'));
  }
  function showFields() {
    const shown = new Set(shownFields());
    for (const f of fields) f.label.hidden = !shown.has(f);
    const note = els.form.querySelector('#ik-solver');
    if (note) {
      note.textContent = app.planar
        ? 'A planar arm: the target lies in its xy plane (z stays the tool\'s); φ is the tool\'s angle about z. Solver: the core\'s robot.ikine.'
        : app.ikMode() === 'position'
          ? 'Position only: the solver chooses the orientation. Solver: the core\'s robot.ikine.'
          : `Orientation typed as roll-pitch-yaw, order ${app.rpyOrder} (see Tool pose). Solver: the core's robot.ikine.`;
    }
  }

  const modeInputs = els.form.querySelectorAll('input[name=ik-mode]');
  modeInputs.forEach((r) => r.addEventListener('change', () => { app.ikPositionOnly = r.value === 'position'; showFields(); }));
  // (the mode itself is app.ikMode(): 'pose', 'planar' or 'position')
  els.form.querySelector('#ik-current').addEventListener('click', () => fillFromPose(app.state));
  // Solve, by the button or Enter in any field (the fields are one form)
  els.form.querySelector('#ik-task').addEventListener('submit', (e) => {
    e.preventDefault();
    const v = {};
    for (const f of shownFields()) {
      const r = readCell(f.input.value, f.angle, app.units);
      // the last solve's status would read as this target's result: cleared
      if (r.error) { markInvalid(f.input, f.msg, r.error); setStatus('', ''); f.input.focus(); return; }
      markNote(f.input, f.msg, r.note);
      v[f.name] = r.value;
    }
    if (app.planar) {
      // the plane's z stays the tool's; the rotation is Rz(φ), or the tool's own when only x, y count
      const R = 'phi' in v ? app.core.rotZ(v.phi) : app.state.rotation;
      app.solveTarget(R, [v.x, v.y, app.state.position[2]]);
    } else {
      // position only: the orientation is not asked for (the tool's own stands in)
      const R = 'roll' in v ? app.core.rpyToMatrix([v.roll, v.pitch, v.yaw], app.rpyOrder) : app.state.rotation;
      app.solveTarget(R, [v.x, v.y, v.z]);
    }
    // the result in sight (a 360 x 620 embed's panel column had left it below the fold)
    els.status.scrollIntoView({ block: 'nearest' });
  });

  /** The arm, units and roll-pitch-yaw order the fields' text was written for. */
  let typedFor = null;
  /**
   * Rewrites the fields' target, typed for `old` ({ units, order }), in the page's units and order
   * now; false (nothing written) when a field does not read as a number.
   */
  function retype(old) {
    const v = {};
    for (const f of fields) {
      const r = readField(f, old.units);
      if (r.error) return false;
      v[f.name] = r.value; // radians for the angles
    }
    if (old.order !== app.rpyOrder) {
      const R = app.core.rpyToMatrix([v.roll, v.pitch, v.yaw], old.order);
      [v.roll, v.pitch, v.yaw] = app.core.matrixToRpy(R, app.rpyOrder);
    }
    writeFields(v);
    return true;
  }

  /** Writes `v` (name -> value, radians for the angles) into the fields, in the page's units. */
  const writeFields = (v) => fields.forEach((f) => writeField(f, v[f.name], app.units));

  /** Fills the fields with the tool pose of `state` (the core's robot.state(q)). */
  function fillFromPose(state) {
    const rpy = app.core.matrixToRpy(state.rotation, app.rpyOrder);
    const phi = app.core.matrixToRpy(state.rotation, 'zyx')[2]; // about z, for a planar arm
    writeFields({ x: state.position[0], y: state.position[1], z: state.position[2], roll: rpy[0], pitch: rpy[1], yaw: rpy[2], phi });
  }

  /** Joint values as text: revolute in the page's angle unit, prismatic in metres; `named` puts a URDF's joint names before them. */
  function qList(q, named = false) {
    const names = named ? app.urdf?.jointNames : null;
    return Array.from(q, (x, i) => `${names?.[i] ? `${names[i]} ` : ''}${jointValue(x, app.desc.links[i], app.units)}`).join(', ');
  }

  function setStatus(kind, text, detail = '') {
    els.status.className = `ik-status${kind ? ` ${kind}` : ''}`;
    els.status.textContent = text;
    why.hidden = !detail;
    why.querySelector('p').textContent = detail;
  }

  /**
   * The self-motion of a 7-joint arm at the tool pose T: a slider for its free parameter, joint 7
   * (robot.ikineAll(T, { free })) or, on an S-R-S arm (the iiwa), its arm angle if chosen (the
   * elbow's angle about the shoulder-wrist line: ikineAll(T, { armAngle })). Moving the slider, or
   * Sweep, puts the arm on the solution with that value nearest the current q, so the tool stays
   * where it is while the elbow swings; `listed(sols, at)` lists the solutions (`at`: the words
   * for the value, "with q₇ = 30°"): first `list`, those with joint 7 where it is.
   */
  function selfMotion(T, list, listed) {
    const box = document.createElement('div');
    box.className = 'self-motion';
    const link = app.desc.links[6] ?? {};
    const jointName = app.urdf?.jointNames?.[6] ?? 'q₇';
    const angle = (v) => jointValue(v, { joint: 'R' }, app.units);
    /** The free parameters: joint 7, and the arm angle where the arm is S-R-S (the core says). */
    const joint7 = {
      key: 'free', name: jointName, what: 'the free joint', range: link.qlim ?? [-Math.PI, Math.PI], show: (v) => jointValue(v, link, app.units),
      value: () => app.q[6], solve: (v) => app.robot.ikineAll(T, { free: v, q0: app.q }),
    };
    const armAngle = {
      key: 'armAngle', name: 'arm angle ψ', what: 'the elbow about the shoulder-wrist line', range: [-Math.PI, Math.PI], show: angle,
      // read from the current q by the full build (robot.armAngle; the lean package has no room for it)
      value: () => armAngle.now, now: null, solve: (v) => app.robot.ikineAll(T, { armAngle: v, q0: app.q }),
    };
    let srs = true;
    try { app.robot.ikineAll(T, { armAngle: 0, q0: app.q }); } catch { srs = false; }
    let param = joint7;
    const label = document.createElement('label');
    label.htmlFor = 'self-motion-q7';
    const slider = document.createElement('input');
    Object.assign(slider, { type: 'range', id: 'self-motion-q7' });
    const sweep = document.createElement('button');
    sweep.type = 'button';
    sweep.textContent = 'Sweep';
    const range = document.createElement('p');
    range.className = 'muted small self-motion-range';
    const note = document.createElement('p');
    note.className = 'muted self-motion-note';
    note.setAttribute('role', 'status');
    const at = (v) => ` with ${param.name} = ${param.show(v)}`;
    /** Moves the arm to the nearest solution with the parameter at v; false if there is none. */
    const follow = (v, editLabel) => {
      let sols;
      try { sols = param.solve(v); } catch (e) { note.textContent = e.message; return false; }
      if (!sols.length) { note.textContent = `No solution with ${param.name} = ${param.show(v)}: the pose is out of reach with that value, so the arm stays where it is.`; return false; }
      app.setQ(wrapToRange(sols[0].q, app.desc.links), { keepTarget: true, edit: { label: editLabel } });
      if (param === armAngle) armAngle.now = v;
      note.textContent = `${param.name} = ${param.show(v)}: ${sols.length} solution${sols.length === 1 ? '' : 's'}, the nearest shown.`;
      listed(sols, at(v));
      return true;
    };
    // where along the parameter's range this pose has solutions, sampled: the sweep stays on the
    // stretch the arm is on (over the whole range it had held still over the gaps, then jumped)
    const SAMPLES = 120;
    let stretches = [];
    /** Whether the pose has a solution with the parameter at v. */
    const solvable = (v) => { try { return param.solve(v).length > 0; } catch { return false; } };
    /** Between a value with solutions (`good`) and one without (`bad`): the last with, to 1/256 of the gap. */
    const edge = (good, bad) => {
      for (let i = 0; i < 8; i++) { const m = 0.5 * (good + bad); if (solvable(m)) good = m; else bad = m; }
      return good;
    };
    /** The stretch of `stretches` the arm is on now (or the nearest), as [from, to]. */
    const stretchNow = () => {
      const now = param.value();
      let best = null, gap = Infinity;
      for (const [a, b] of stretches) {
        const d = now < a ? a - now : now > b ? now - b : 0;
        if (d < gap) { gap = d; best = [a, b]; }
      }
      return best;
    };
    /** Sets the slider up for `param` at its current value: its range, the stretches with solutions. */
    function setUp() {
      const [lo, hi] = param.range;
      label.textContent = `Self-motion: ${param.name} (${param.what}; the tool stays put) `;
      Object.assign(slider, { min: String(lo), max: String(hi), step: String((hi - lo) / 1000) });
      slider.value = String(param.value());
      const sample = (k) => (k === SAMPLES ? hi : lo + ((hi - lo) * k) / SAMPLES);
      const has = Array.from({ length: SAMPLES + 1 }, (_, k) => solvable(sample(k)));
      // each stretch's ends found between their samples (a sample step short, the sweep stopped short)
      stretches = [];
      for (let k = 0; k <= SAMPLES; k++) {
        if (!has[k] || (k > 0 && has[k - 1])) continue;
        let e = k;
        while (e < SAMPLES && has[e + 1]) e++;
        stretches.push([k > 0 ? edge(sample(k), sample(k - 1)) : lo, e < SAMPLES ? edge(sample(e), sample(e + 1)) : hi]);
        k = e;
      }
      const none = !stretches.length;
      slider.hidden = sweep.hidden = none;
      const full = stretches.length === 1 && stretches[0][0] === lo && stretches[0][1] === hi;
      range.textContent = none
        ? `No ${param.name} in its range gives a solution for this pose (sampled every ${param.show((hi - lo) / SAMPLES)}): it is out of reach.`
        : full
          ? `Every ${param.name} in its range has solutions for this pose.`
          : `${param.name} has solutions for this pose ${stretches.map(([a, b]) => `from ${param.show(a)} to ${param.show(b)}`).join(', and ')}; Sweep runs along the stretch the arm is on.`;
    }
    let followed = true;
    slider.addEventListener('input', () => { followed = follow(Number(slider.value), `self-motion ${param.name}`); });
    // let go where no solution is: the slider goes back to where the arm is (the note says why)
    slider.addEventListener('change', () => { if (!followed) { slider.value = String(param.value()); followed = true; } });
    let playing = 0;
    const stop = () => { if (playing) { cancelAnimationFrame(playing); playing = 0; sweep.textContent = 'Sweep'; } };
    sweep.addEventListener('click', () => {
      if (playing) { stop(); return; }
      // from the current value up to the stretch's upper end, down to its lower, and back, in about
      // 6 s: the stretch the arm is on now (the slider may have taken it to another since)
      const [a, b] = stretchNow() ?? param.range;
      const start = Math.min(b, Math.max(a, param.value())), span = b - a || 1e-9, t0 = performance.now(), period = 6000;
      sweep.textContent = 'Stop';
      const step = (now) => {
        // the list this slider belongs to is gone (a new target, a solve, a hand-moved joint): stop
        // (a sweep left running had kept moving the arm on the old pose, 0.12 m from the new target)
        if (!box.isConnected) { playing = 0; return; }
        const u = Math.min(1, (now - t0) / period);
        const phase = (((start - a) / span + 2 * u) % 2);
        const v = a + span * (phase <= 1 ? phase : 2 - phase);
        slider.value = String(v);
        follow(v, `self-motion sweep ${param.name}`);
        if (u < 1) playing = requestAnimationFrame(step);
        else { playing = 0; sweep.textContent = 'Sweep'; }
      };
      playing = requestAnimationFrame(step);
    });
    if (srs) {
      // an S-R-S arm: the arm angle as the free parameter instead, if chosen
      const choice = document.createElement('fieldset');
      choice.className = 'inline self-motion-choice';
      const legend = document.createElement('legend');
      legend.textContent = 'Free parameter';
      choice.appendChild(legend);
      const chooseMsg = document.createElement('span');
      chooseMsg.className = 'cell-msg';
      chooseMsg.hidden = true;
      for (const p of [joint7, armAngle]) {
        const l = document.createElement('label');
        const r = document.createElement('input');
        Object.assign(r, { type: 'radio', name: 'self-motion-param', value: p.key, checked: p === joint7 });
        r.addEventListener('change', async () => {
          if (!r.checked) return;
          stop();
          if (p === armAngle && armAngle.now === null) {
            chooseMsg.hidden = false;
            chooseMsg.textContent = 'reading the arm angle (the full build)…';
            try {
              const core = await fullCore();
              armAngle.now = withFullRobot(core, app.desc, (robot) => robot.armAngle(app.q)) ?? null;
            } catch (e) { armAngle.now = null; chooseMsg.textContent = e.message; }
            if (armAngle.now === null) {
              chooseMsg.textContent = 'this pose has no arm angle (the elbow lies on the shoulder-wrist line): joint 7 stays the free parameter';
              choice.querySelector('input[value=free]').checked = true;
              return;
            }
            chooseMsg.hidden = true;
          }
          param = p;
          if (p === joint7) armAngle.now = null; // the arm may have moved since: read again when chosen
          setUp();
          note.textContent = '';
          // the list says the solutions with this parameter where the arm is (it had kept the other's)
          try { listed(param.solve(param.value()), at(param.value())); } catch { /* the list stays */ }
        });
        l.append(r, ` ${p === joint7 ? `${jointName} (joint 7)` : 'arm angle ψ'}`);
        choice.appendChild(l);
      }
      choice.appendChild(chooseMsg);
      box.appendChild(choice);
    }
    setUp();
    box.append(label, slider, sweep, range, note);
    listed(list, at(param.value()));
    return box;
  }

  /** Bumped by every new listing, so a listing finished late (in the full build) shows only if still current. */
  let branchesToken = 0;

  return {
    /** Labels and solver note for the current robot and units. */
    render() {
      const u = app.units === 'deg' ? '°' : 'rad';
      fields.forEach((f) => { f.span.textContent = `${f.name === 'phi' ? 'φ' : f.name} (${f.angle ? u : 'm'})`; });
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
      showFields();
      // a units or roll-pitch-yaw order switch on the same arm keeps the typed target, re-expressed
      // (it had been replaced by the tool pose: pitch 45 typed in degrees came back as 0)
      const same = typedFor && typedFor.desc === app.desc && (typedFor.units !== app.units || typedFor.order !== app.rpyOrder);
      if (!(same && retype(typedFor)) && app.state) fillFromPose(app.state);
      typedFor = { desc: app.desc, units: app.units, order: app.rpyOrder };
      branchesToken++;
      els.branches.textContent = '';
      setStatus('', '');
    },
    /**
     * The target was moved in the view (dragged, or by the keys) to rotation `R` and position `p`:
     * its pose goes into the fields (Solve then solves for it, not for the last typed one) and the
     * listed solutions, which solve the last target, go (choosing one had moved the tool back there).
     */
    targetMoved(R, p) {
      fillFromPose({ rotation: R, position: p });
      branchesToken++;
      if (els.branches.firstChild) els.branches.textContent = '';
    },
    /** Forgets the last report and branches (the arm was moved by hand: they no longer apply). */
    clear() {
      // called on every slider move: writes only when there is something to clear (a listing
      // still loading from the full build is dropped)
      branchesToken++;
      if (els.branches.firstChild) els.branches.textContent = '';
      if (els.status.textContent !== '' || els.status.className !== 'ik-status' || !why.hidden) setStatus('', '');
    },
    /** Shows a solver report: one sentence, the solver's detail on demand. */
    report(r) {
      const res = r.residual || {};
      if (r.success) {
        const method = METHOD_NAMES[r.method] ?? r.method;
        setStatus('ok', `Reached (${method}${r.branch ? `, branch: ${r.branch}` : ''}): ${r.iterations} ${r.iterations === 1 ? 'iteration' : 'iterations'}, residual ${fmt((res.position ?? 0) * 1000, 4)} mm, ${fmt((res.orientation ?? 0) / DEG, 4)}°.`);
        return;
      }
      // joints beyond their limits said in the page's units (the core's reason gives radians)
      const breaches = r.status === 'outsideLimits' ? limitBreaches(r.q, app.desc.links, app.units, app.urdf?.jointNames) : [];
      setStatus('fail', `${unreachedSentence(r.status, r.residual)}${breaches.length ? ` Nearest solution: ${breaches.join('; ')}.` : ''}`, r.reason ?? '');
    },
    /**
     * Lists closed-form solutions (or says why there are none); for a 7-joint arm, those with its
     * joint 7 as it is, and a slider for joint 7 that moves the arm through its self-motion.
     * In "position only" mode the solve chose the orientation, so the list is that of the pose
     * the arm now has (holding its own configuration), and nothing when the solve did not reach
     * its target (`solved` false).
     */
    branches(T, solved = true) {
      els.branches.textContent = '';
      if (typeof app.robot.ikineAll !== 'function') return;
      const positionOnly = app.ikMode() === 'position';
      if (positionOnly && !solved) return;
      if (positionOnly) T = app.robot.fkine(app.q);
      const words = positionOnly ? ' for the pose reached (position as typed, orientation as the solver left it)' : '';
      // a 7-joint arm: every solution with joint 7 at its current value, and the self-motion slider
      const redundant = app.robot.dof === 7;
      const solveAll = (robot) => (redundant ? robot.ikineAll(T, { free: app.q[6], q0: app.q }) : robot.ikineAll(T, app.q));
      // the library's "why not" for this page: without its argument name ("robot: ") and its
      // advice to callers ("use ikine (numerical)"), which the Solve above already is
      const noClosedForm = (e) => {
        const words = e.message.replace(/^robot: /, '').replace(/; use ikine \(numerical\)$/, '');
        return `${/^no closed form/.test(words) ? words[0].toUpperCase() + words.slice(1) : `No closed form: ${words}`}. The solve above is numerical.`;
      };
      const say = (text) => { const p = document.createElement('p'); p.className = 'muted'; p.textContent = text; els.branches.textContent = ''; els.branches.appendChild(p); };
      const token = ++branchesToken;
      let list;
      try { list = solveAll(app.robot); } catch (e) {
        // a general 6R arm: its solver is in the full build, loaded on first need (as for motion)
        if (!/full build/.test(e.message)) { say(noClosedForm(e)); return; }
        say('This arm is solved by the full build (general 6R, or axes 2-4 parallel with a skew wrist): loading it…');
        fullCore().then((core) => {
          if (token !== branchesToken) return; // the arm or the target changed meanwhile
          let all;
          try { all = withFullRobot(core, app.desc, solveAll); } catch (e2) { say(noClosedForm(e2)); return; }
          els.branches.textContent = '';
          show(all, T, words);
        }, () => { if (token === branchesToken) say(`No closed form here: ${e.message}`); });
        return;
      }
      show(list, T, words);
    },
  };

  /**
   * The closed-form solutions as buttons, each with its q as text; for a 7-joint arm below its
   * self-motion slider, listing those with joint 7 at the slider's value as it moves. `words`
   * say which pose they solve, after "Closed-form solutions" (see branches).
   */
  function show(list, T, words) {
    const solutions = document.createElement('div');
    if (app.robot.dof === 7) els.branches.appendChild(selfMotion(T, list, (sols, at) => fillSolutions(solutions, sols, words, at)));
    else fillSolutions(solutions, list, words);
    els.branches.append(solutions);
  }

  /** Fills `container` with the solutions in `list` (a 7-joint arm's with its free parameter as `at` says: " with q₇ = 30°"). */
  function fillSolutions(container, list, words, at = '') {
    container.textContent = '';
    const current = Array.from(app.q);
    const h = document.createElement('p');
    h.textContent = list.length ? `Closed-form solutions${words}${at} (${list.length}); choose one:` : `The closed form finds no solution for this pose${at}.`;
    const box = document.createElement('div');
    box.className = 'branches';
    box.setAttribute('role', 'group');
    box.setAttribute('aria-label', 'Closed-form solutions');
    list.forEach((s, k) => {
      // shown, and applied, as the sliders can show them (see wrapToRange)
      const q = wrapToRange(s.q, app.desc.links);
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
      qText.textContent = `q = [${qList(q)}]`;
      if (app.urdf) qText.title = qList(q, true);
      b.setAttribute('aria-describedby', qText.id);
      b.setAttribute('aria-pressed', String(current !== null && q.every((x, i) => Math.abs(x - current[i]) < 1e-6)));
      b.addEventListener('click', () => {
        app.setQ(q, { keepTarget: true, edit: { label: `IK branch ${s.branch}` } });
        for (const o of box.querySelectorAll('button')) o.setAttribute('aria-pressed', String(o === b));
        const breaches = outside ? limitBreaches(q, app.desc.links, app.units, app.urdf?.jointNames) : [];
        setStatus(outside ? 'warn' : 'ok', `Switched to branch ${s.branch}${outside ? ` (outside the joint limits: ${breaches.join('; ')})` : ''}: the same tool pose, q = [${qList(q, true)}].`);
      });
      row.append(b, qText);
      box.appendChild(row);
    });
    container.append(h, box);
    const alike = twins(list);
    if (alike) {
      const p = document.createElement('p');
      p.className = 'muted small branch-twins';
      p.textContent = `${alike} of these put every joint at the same point as another one does: their joint values differ by half turns about axes that meet (as q + 180°, −q, q + 180° on three joints through one point), so the view draws them alike.`;
      container.appendChild(p);
    }
  }

  /** How many solutions in `list` have every joint's origin (robot.fkineAll) where another solution has it, to 1e-9 m. */
  function twins(list) {
    const origins = list.map((s) => {
      const f = app.robot.fkineAll(s.q);
      return Array.from({ length: f.length / 16 }, (_, i) => [f[16 * i + 12], f[16 * i + 13], f[16 * i + 14]]);
    });
    const same = (a, b) => a.every((p, i) => Math.hypot(p[0] - b[i][0], p[1] - b[i][1], p[2] - b[i][2]) < 1e-9);
    return origins.filter((o, k) => origins.some((other, j) => j !== k && same(o, other))).length;
  }
}
