// The Motion panel: animations of the arm computed by the core, and the tool velocity J q̇.
//
// - To a named configuration or to another IK branch of the current tool pose: a joint-space
//   quintic (the core's `jtraj`, rest to rest), sampled at SAMPLES points over the duration.
// - Along a straight line to a typed pose (x y z roll pitch yaw, or the IK panel's fields): the
//   core's `ctraj` (roboticstoolbox's trapezoidal speed profile, slerp for the rotation), then
//   `robot.ikinePath` from the current q (each pose solved from the previous one).
// Play / pause and a time slider (scrubbing). What the path meets is listed beside the player:
// joints at or beyond their limits, near-singular stretches, poses IK could not reach and branch
// jumps, each with its time. Between samples the drawn q is interpolated linearly.
//
// Undo: an animation's frames are not undo steps; when playing reaches the end, the final state
// is committed as one step ("motion to qr"), so Undo puts the arm back where the motion started.
// Pausing or scrubbing commits nothing (the next edit records wherever the arm then stands).

import { fmt, fmtSci, readCell, readField, writeField, markInvalid, subscript } from './format.js';
import { limitBreaches } from './ik.js';
import { fullCore, loadedFullCore, withFullRobot } from './full-core.js';

/** Samples of a motion (odd, so that the middle of the slider is a sample). */
export const SAMPLES = 201;
/** The longest motion the panel plays (s): beyond, a typed duration is surely a typo. */
const MAX_DURATION = 600;
/** A stretch whose manipulability falls below this fraction of the path's largest is "near a singularity". */
export const NEAR_SINGULAR = 0.1;
const SLIDER_MAX = 1000;

export function createMotionPanel(els, app) {
  const root = els.root;
  root.innerHTML = `
    <div class="motion-grid">
      <div>
        <div class="row-actions"><label>To configuration <select id="motion-config"></select></label><button type="button" id="motion-go-config">Move</button></div>
        <div class="row-actions" id="motion-branch-row"><label>To IK branch (same tool pose) <select id="motion-branch"></select></label><button type="button" id="motion-go-branch">Move</button></div>
        <p class="muted small" id="motion-branch-note"></p>
        <form id="motion-line" novalidate>
          <p class="small">Straight line to the tool pose (m, and roll-pitch-yaw in the page's order and units):</p>
          <div class="bt-grid" id="motion-fields"></div>
          <div class="row-actions"><button type="submit" id="motion-go-line">Move along the line</button><button type="button" id="motion-from-ik">Use the IK fields</button><button type="button" id="motion-from-tool">Use the current tool pose</button></div>
        </form>
        <div class="row-actions"><label>Duration (s) <input type="text" id="motion-duration" value="2" size="4" autocomplete="off" aria-describedby="motion-duration-msg"></label><span class="cell-msg" id="motion-duration-msg" hidden></span></div>
        <div class="player row-actions"><button type="button" id="motion-play" aria-disabled="true" title="Start a motion first">▶ Play</button>
          <input type="range" id="motion-time" min="0" max="${SLIDER_MAX}" step="1" value="0" aria-disabled="true" aria-label="Time along the motion">
          <output id="motion-time-label" for="motion-time">no motion</output></div>
        <p class="muted small" id="motion-about"></p>
      </div>
      <div class="motion-side">
        <h3 class="small">Along the way</h3>
        <p id="motion-now" role="status" aria-live="polite" class="small"></p>
        <ul id="motion-warnings" class="motion-warnings"></ul>
      </div>
    </div>
    <details id="motion-velocity-box" open>
      <summary>Tool velocity J q̇</summary>
      <fieldset class="inline"><legend>Frame</legend>
        <label><input type="radio" name="motion-frame" value="world" checked> world (jacob0)</label>
        <label><input type="radio" name="motion-frame" value="tool"> tool (jacobe)</label></fieldset>
      <div class="bt-grid" id="motion-qd"></div>
      <table class="matrix" id="motion-velocity"><tbody></tbody></table>
      <p class="muted small">q̇ in rad/s (revolute) or m/s (prismatic); v in m/s, ω in rad/s, rows [vx, vy, vz, ωx, ωy, ωz] of J q̇ at the arm's current q.</p>
    </details>`;
  const $ = (id) => root.querySelector(`#${id}`);
  const names = ['x', 'y', 'z', 'roll', 'pitch', 'yaw'];
  const fields = names.map((name) => {
    const label = document.createElement('label');
    const span = document.createElement('span');
    const input = document.createElement('input');
    input.type = 'text'; input.id = `motion-${name}`; input.autocomplete = 'off';
    const msg = document.createElement('span');
    msg.className = 'cell-msg'; msg.id = `motion-${name}-msg`; msg.hidden = true;
    input.setAttribute('aria-describedby', msg.id);
    label.append(span, input, msg);
    $('motion-fields').appendChild(label);
    return { name, span, input, msg, angle: name.length > 1 };
  });
  const vel = $('motion-velocity').tBodies[0];
  ['vx (m/s)', 'vy (m/s)', 'vz (m/s)', 'ωx (rad/s)', 'ωy (rad/s)', 'ωz (rad/s)'].forEach((h) => {
    const tr = vel.insertRow(); const th = document.createElement('th'); th.scope = 'row'; th.textContent = h; tr.append(th); tr.insertCell();
  });
  let qdInputs = [];
  let qd = []; // the joint speeds typed (0 for text that is not a number), read when they are typed

  // the motion: samples q (k x n, row-major), per-sample flags, duration (s), label; time t (s)
  let anim = null;
  let playing = false, raf = 0, lastStamp = 0;
  // busy: a motion is being computed (the first one waits for the full build to load)
  let busy = 0;
  const state = { get anim() { return anim; }, get playing() { return playing; }, get busy() { return busy > 0; } };
  /** Runs `action` (async) with `busy` set while it runs. */
  // the arm (its description) the typed joint speeds are for: kept through a units switch
  let speedsOf = null;
  /** Whether the typed duration is good; a bad one is said beside it (it had silently become 2 s). */
  const durationOk = () => {
    const d = readDuration();
    markInvalid($('motion-duration'), $('motion-duration-msg'), d.error ?? null);
    if (d.error) $('motion-duration').focus();
    return !d.error;
  };
  // a motion starts only with a good duration
  const computing = async (action) => {
    if (!durationOk()) return;
    busy++;
    try { await action(); } finally { busy--; }
  };

  function fillFromPose(T) {
    const rpy = app.core.matrixToRpy(T.subarray ? rot(T) : T, app.rpyOrder);
    writeLine([T[12], T[13], T[14], ...rpy]);
  }
  const rot = (T) => Float64Array.from([T[0], T[1], T[2], T[4], T[5], T[6], T[8], T[9], T[10]]);
  /** The arm, units and roll-pitch-yaw order the line's fields were written for. */
  let lineFor = null;
  /** Rewrites the line's end, typed for `old` ({ units, order }), in the units and order now; false when a field does not read. */
  function retypeLine(old) {
    const v = [];
    for (const f of fields) {
      const r = readField(f, old.units);
      if (r.error) return false;
      v.push(r.value);
    }
    const rpy = old.order === app.rpyOrder ? v.slice(3) : Array.from(app.core.matrixToRpy(app.core.rpyToMatrix(v.slice(3), old.order), app.rpyOrder));
    writeLine([...v.slice(0, 3), ...rpy]);
    return true;
  }
  /** Writes the line's end `vals` ([x, y, z, roll, pitch, yaw], radians) into its fields, in the page's units. */
  const writeLine = (vals) => fields.forEach((f, i) => writeField(f, vals[i], app.units));

  /** The typed duration (s) as { value } or { error }: a positive number of seconds, at most 600. */
  function readDuration() {
    const r = readCell($('motion-duration').value, false, app.units);
    if (r.error) return { error: `duration: ${r.error}` };
    if (!(r.value > 0)) return { error: 'duration: a positive number of seconds' };
    if (r.value > MAX_DURATION) return { error: `duration: at most ${MAX_DURATION} s` };
    return { value: r.value };
  }
  /** The duration of a motion about to start (a bad one is refused before, by `computing`). */
  function duration() {
    return readDuration().value ?? 2;
  }

  /** The joint values at time t, linear between samples. */
  function qAt(t) {
    const n = app.robot.dof, k = anim.k;
    const x = Math.min(Math.max(t / anim.duration, 0), 1) * (k - 1);
    const i = Math.min(Math.floor(x), k - 2), f = x - i;
    const q = new Float64Array(n);
    for (let j = 0; j < n; j++) q[j] = f === 0 ? anim.q[i * n + j] : (1 - f) * anim.q[i * n + j] + f * anim.q[(i + 1) * n + j];
    return q;
  }
  const sampleAt = (t) => Math.round(Math.min(Math.max(t / anim.duration, 0), 1) * (anim.k - 1));

  function show(t) {
    anim.t = t;
    app.showQ(qAt(t));
    $('motion-time').value = String(Math.round((t / anim.duration) * SLIDER_MAX));
    $('motion-time-label').value = `t = ${t.toFixed(2)} s of ${anim.duration.toFixed(2)} s`;
    $('motion-time-label').textContent = $('motion-time-label').value;
    const i = sampleAt(t), now = [];
    if (!anim.success[i]) now.push('IK lost here: the arm holds its last reached pose');
    if (anim.jump[i]) now.push('branch jump at this step');
    if (!anim.withinLimits[i]) now.push('joint limit reached');
    if (anim.singular[i] || anim.manipulability[i] < NEAR_SINGULAR * anim.mMax) now.push(`near a singularity (manipulability ${fmtSci(anim.manipulability[i])})`);
    $('motion-now').textContent = now.length ? `⚠ Now: ${now.join('; ')}.` : '';
    for (const li of $('motion-warnings').children) li.classList.toggle('passed', Number(li.dataset.t) <= t + 1e-9);
  }

  function setPlaying(on) {
    playing = on;
    $('motion-play').textContent = on ? '⏸ Pause' : '▶ Play';
    cancelAnimationFrame(raf);
    if (!on) return;
    if (anim.t >= anim.duration) anim.t = 0;
    lastStamp = performance.now();
    const step = (now) => {
      if (!playing) return;
      const t = Math.min(anim.t + (now - lastStamp) / 1000, anim.duration);
      lastStamp = now;
      show(t);
      if (t >= anim.duration) { setPlaying(false); app.commit(`motion ${anim.label}`); return; }
      raf = requestAnimationFrame(step);
    };
    raf = requestAnimationFrame(step);
  }

  /**
   * Starts a motion from samples `q` (k x n) with flags from the core (ikinePath) or null (then
   * limits and singularity are judged here, per sample, by the core's withinLimits and singularity).
   */
  function start(q, flags, label, about) {
    const n = app.robot.dof, k = q.length / n;
    const f = flags ?? { success: new Array(k).fill(true), jump: new Array(k).fill(false), withinLimits: [], manipulability: new Float64Array(k), singular: [] };
    const causes = [];
    if (!flags) {
      for (let i = 0; i < k; i++) {
        const qi = q.subarray(i * n, (i + 1) * n);
        f.withinLimits.push(app.robot.withinLimits(qi));
        const s = app.robot.singularity(qi);
        f.manipulability[i] = s.manipulability; f.singular.push(s.singular); causes[i] = s.causes;
      }
    }
    const d = duration();
    anim = { q, k, duration: d, t: 0, label, ...f, mMax: Math.max(...f.manipulability) };
    app.target = null; // the IK target follows the tool while the arm moves
    listWarnings(causes);
    $('motion-about').textContent = about;
    for (const id of ['motion-play', 'motion-time']) $(id).setAttribute('aria-disabled', 'false');
    $('motion-play').title = '';
    show(0);
    setPlaying(true);
  }

  /** The warnings of the whole motion: one line per stretch, with the time it begins. */
  function listWarnings(causes) {
    const ul = $('motion-warnings');
    ul.textContent = '';
    const n = app.robot.dof, dt = anim.duration / (anim.k - 1);
    const add = (i, text) => { const li = document.createElement('li'); li.dataset.t = String(i * dt); li.textContent = `t = ${(i * dt).toFixed(2)} s: ${text}`; ul.appendChild(li); };
    const near = (i) => anim.singular[i] || anim.manipulability[i] < NEAR_SINGULAR * anim.mMax;
    for (let i = 0; i < anim.k; i++) {
      const qi = anim.q.subarray(i * n, (i + 1) * n);
      if (!anim.success[i] && (i === 0 || anim.success[i - 1])) add(i, 'IK lost: the pose cannot be reached (within limits) from here; the arm holds');
      if (anim.jump[i] && !anim.jump[i - 1]) {
        let big = 0; for (let j = i; j < anim.k && anim.jump[j]; j++) big = Math.max(big, anim.step[j]);
        add(i, `branch jump: a joint moves up to ${fmt(big, 2)} rad (or m) per step here (the IK solution changed branch)`);
      }
      if (!anim.withinLimits[i] && (i === 0 || anim.withinLimits[i - 1])) add(i, `joint limit reached: ${limitBreaches(qi, app.desc.links, app.units).join('; ') || 'at a limit'}`);
      if (near(i) && (i === 0 || !near(i - 1))) {
        // the lowest point of this stretch
        let m = i; for (let j = i; j < anim.k && near(j); j++) if (anim.manipulability[j] < anim.manipulability[m]) m = j;
        const why = causes[m] ?? app.robot.singularity(anim.q.subarray(m * n, (m + 1) * n)).causes;
        add(i, `near a singularity${anim.singular[m] ? ' (singular)' : ''}: manipulability down to ${fmtSci(anim.manipulability[m])} at t = ${(m * dt).toFixed(2)} s${why.length ? `; ${why.join('; ')}` : ''}`);
      }
    }
    if (!ul.children.length) { const li = document.createElement('li'); li.className = 'ok'; li.dataset.t = '0'; li.textContent = 'Nothing to report: within limits, away from singularities, every pose reached.'; ul.appendChild(li); }
  }

  async function jointMove(target, label) {
    const core = await fullCore();
    const r = core.jtraj(app.q, target, SAMPLES);
    start(r.q, null, label, `Joint-space quintic (jtraj, rest to rest) over ${duration()} s, ${SAMPLES} samples; each joint moves monotonically from its start to its target.`);
  }

  $('motion-go-config').addEventListener('click', () => {
    const name = $('motion-config').value;
    const q = configs[name];
    if (q) computing(() => jointMove(Float64Array.from(q), `to ${name}`));
  });
  // the branches of the pose the arm stands at now (the list may be from an earlier pose)
  $('motion-go-branch').addEventListener('click', () => {
    const want = branches[Number($('motion-branch').value)]?.branch;
    listBranches();
    const i = branches.findIndex((b) => b.branch === want);
    if (i < 0) return;
    $('motion-branch').value = String(i);
    computing(() => jointMove(branches[i].q, `to branch ${branches[i].branch}`));
  });
  $('motion-branch').addEventListener('focus', () => { const v = $('motion-branch').value; listBranches(); $('motion-branch').value = v; });
  $('motion-from-ik').addEventListener('click', () => {
    for (const f of fields) { const src = document.getElementById(`ik-${f.name}`); if (src && src.closest('label') && !src.closest('label').hidden) f.input.value = src.value; }
  });
  $('motion-from-tool').addEventListener('click', () => fillFromPose(app.lastT));
  $('motion-line').addEventListener('submit', async (e) => {
    e.preventDefault();
    if (!durationOk()) return;
    const v = [];
    for (const f of fields) {
      const r = readCell(f.input.value, f.angle, app.units);
      if (r.error) { markInvalid(f.input, f.msg, r.error); f.input.focus(); return; }
      markInvalid(f.input, f.msg, null);
      v.push(r.value);
    }
    const R = app.core.rpyToMatrix(v.slice(3), app.rpyOrder);
    const Tt = app.core.transformFromParts(R, v.slice(0, 3));
    busy++;
    let core;
    try { core = await fullCore(); } finally { busy--; }
    const poses = core.ctraj(app.lastT, Tt, SAMPLES);
    // the same arm in the full build: its DH description (for a URDF robot the derived table, the
    // same tool pose for every q)
    const r = withFullRobot(core, app.desc, (robot) => robot.ikinePath(poses, app.q));
    start(r.q, r, 'along a line', `Straight line (ctraj: trapezoidal speed, slerp for the rotation), ${SAMPLES} poses, then ikinePath (${r.solver}) from the current q: ${r.reached} of ${SAMPLES} poses reached.`);
  });
  // a bad duration said as it is typed (and refused when a motion would start)
  $('motion-duration').addEventListener('input', () => { const d = readDuration(); markInvalid($('motion-duration'), $('motion-duration-msg'), d.error ?? null); });
  $('motion-play').addEventListener('click', () => { if (anim) setPlaying(!playing); });
  $('motion-time').addEventListener('input', () => {
    if (!anim) { $('motion-time').value = '0'; return; }
    setPlaying(false);
    show((Number($('motion-time').value) / SLIDER_MAX) * anim.duration);
  });
  const frameRadios = [...root.querySelectorAll('input[name=motion-frame]')];
  for (const r of frameRadios) r.addEventListener('change', () => update());

  let branches = [];
  let configs = {};
  /** The IK branches of the current tool pose (closed-form arms), for "To IK branch". */
  function listBranches() {
    const sel = $('motion-branch');
    sel.textContent = '';
    branches = [];
    let note = '';
    // a 7-joint arm: the branches with joint 7 held where it is (the IK panel's list)
    const redundant = app.robot.dof === 7;
    const solveAll = (robot) => (redundant ? robot.ikineAll(app.lastT, { free: app.q[6], q0: app.q }) : robot.ikineAll(app.lastT, app.q));
    try {
      branches = solveAll(app.robot);
      if (redundant && branches.length) note = `Branches with ${app.urdf?.jointNames?.[6] ?? 'q₇'} held where it is.`;
    } catch (e) {
      note = `No closed form for this arm (${e.message.replace(/^robot: /, '').replace(/; use ikine \(numerical\)$/, '')}), so no branches to move between.`;
      // a general 6R arm: its solutions come from the full build (loaded once, then listed again)
      if (/full build/.test(e.message)) {
        const core = loadedFullCore();
        if (!core) { note = 'This arm is solved by the full build (general 6R, or axes 2-4 parallel with a skew wrist): loading it…'; fullCore().then(() => listBranches(), () => {}); } else {
          try { branches = withFullRobot(core, app.desc, solveAll); note = ''; } catch (e2) { note = `No closed form: ${e2.message}`; }
        }
      }
    }
    branches.forEach((b, i) => { const o = document.createElement('option'); o.value = String(i); o.textContent = `${b.branch}${b.withinLimits ? '' : ' (outside limits)'}`; sel.appendChild(o); });
    $('motion-branch-row').hidden = !branches.length;
    $('motion-branch-note').textContent = note;
  }

  /**
   * J q̇ for the typed joint speeds at the current q. `jacobian0`: the world-frame Jacobian at
   * app.q when the caller has it (the frame's robot.state), so that a frame asks the core once;
   * all speeds zero (as they start) need no Jacobian at all.
   */
  function update(jacobian0) {
    if (!app.robot || qdInputs.length !== app.robot.dof) return;
    const tool = frameRadios.find((r) => r.checked)?.value === 'tool';
    const moving = qd.some((x) => x !== 0);
    const J = !moving ? null : tool ? app.robot.jacobe(app.q) : (jacobian0 ?? app.robot.jacob0(app.q));
    for (let r = 0; r < 6; r++) {
      let s = 0;
      if (J) for (let j = 0; j < qd.length; j++) s += J[6 * j + r] * qd[j];
      const cell = vel.rows[r].cells[1];
      const text = fmt(s, 4);
      if (cell.textContent !== text) { cell.textContent = text; cell.dataset.value = String(s); }
    }
  }

  return {
    state,
    /** A new robot (or units): stop, rebuild the lists and fields. */
    render() {
      setPlaying(false);
      anim = null;
      for (const id of ['motion-play', 'motion-time']) $(id).setAttribute('aria-disabled', 'true');
      $('motion-play').title = 'Start a motion first';
      $('motion-time').value = '0';
      $('motion-time-label').textContent = 'no motion';
      $('motion-warnings').textContent = ''; $('motion-now').textContent = ''; $('motion-about').textContent = '';
      const sel = $('motion-config');
      sel.textContent = '';
      configs = app.robot.configurations();
      for (const name of Object.keys(configs)) { const o = document.createElement('option'); o.value = name; o.textContent = name; sel.appendChild(o); }
      sel.closest('.row-actions').hidden = !sel.options.length;
      const u = app.units === 'deg' ? '°' : 'rad';
      fields.forEach((f) => { f.span.textContent = `${f.name} (${f.angle ? u : 'm'})`; });
      // a units or roll-pitch-yaw order switch on the same arm keeps the typed line's end, re-expressed
      const same = lineFor && lineFor.desc === app.desc && (lineFor.units !== app.units || lineFor.order !== app.rpyOrder);
      if (!(same && retypeLine(lineFor)) && app.lastT) fillFromPose(app.lastT);
      lineFor = { desc: app.desc, units: app.units, order: app.rpyOrder };
      const box = $('motion-qd');
      const kept = speedsOf === app.desc ? qdInputs.map((input) => input.value) : [];
      speedsOf = app.desc;
      box.textContent = '';
      qdInputs = app.desc.links.map((l, i) => {
        const label = document.createElement('label');
        const span = document.createElement('span');
        span.textContent = `q̇${subscript(i + 1)} (${l.joint === 'P' ? 'm/s' : 'rad/s'})`;
        const input = document.createElement('input');
        // the speed typed before a rebuild (a units switch: speeds are rad/s or m/s either way)
        input.type = 'text'; input.id = `motion-qd-${i}`; input.value = kept[i] ?? '0'; input.autocomplete = 'off';
        const msg = document.createElement('span');
        msg.className = 'cell-msg'; msg.id = `motion-qd-${i}-msg`; msg.hidden = true;
        input.setAttribute('aria-describedby', msg.id);
        // read as the other cells are (pi/2 and 1e-3 too); a bad one is said beside it and its
        // last good speed stays (junk had silently counted as 0)
        input.addEventListener('input', () => {
          const r = readCell(input.value, false, app.units);
          markInvalid(input, msg, r.error ?? null);
          if (r.error) return;
          qd[i] = r.value;
          update();
        });
        label.append(span, input, msg);
        box.appendChild(label);
        return input;
      });
      qd = qdInputs.map((input) => { const r = readCell(input.value, false, app.units); return r.error ? 0 : r.value; });
      listBranches();
      update();
    },
    /** After each frame: the velocity at the drawn q; branches when the arm stands still. */
    update,
    listBranches,
    /** The arm was moved by hand: an animation in progress stops where it is. */
    stop() { if (playing) setPlaying(false); },
  };
}
