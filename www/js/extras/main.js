// The "beyond the serial arm" page: loads the wasm core, then starts each section. A section that
// fails to start (or whose core API is missing from this build) says so in place; the others run.

// The extras build: the lean package in pkg/ (what course pages load) leaves these modules out.
import init, * as core from '../../pkg-extras/index.js';
import { createSymbolic } from './symbolic.js';
import { createDelta } from './delta.js';
import { createFiveBar } from './fivebar.js';
import { createCounts } from './counts.js';
import { $, say, el } from './ui.js';

const app = { core, sections: {}, errors: [], missing: [] };
window.__extras = app; // for the browser test and the curious

/** True if the core exports `path` ("Delta", "MobileManipulator.prototype.tree"). */
function has(path) {
  let o = core;
  for (const part of path.split('.')) {
    if (o === undefined || o === null || !(part in Object(o))) return false;
    o = o[part];
  }
  return true;
}

/** Leaves a section that cannot run inert: its controls disabled, its forms not submitting. */
function disable(host) {
  for (const f of host.querySelectorAll('form')) f.addEventListener('submit', (e) => e.preventDefault());
  for (const c of host.querySelectorAll('input, select, textarea, button')) c.disabled = true;
}

/** Runs `start()` for the section `id` if the core has `needs`; otherwise, or on failure, says why in place. */
async function section(id, needs, start) {
  const missing = needs.filter((n) => !has(n));
  const host = $(id);
  if (missing.length) {
    app.missing.push(...missing);
    host.append(el('p', { class: 'warn', text: `This build of the core lacks ${missing.join(', ')}: the section is not available yet.` }));
    disable(host);
    return null;
  }
  try {
    return await start();
  } catch (e) {
    app.errors.push(`${id}: ${e.message}`);
    host.append(el('p', { class: 'error', role: 'alert', text: `This section failed to start: ${e.message}` }));
    disable(host);
    console.error(e);
    return null;
  }
}

async function main() {
  await init();
  say($('load-message'), '');
  const presets = core.Robot.presets().map((name) => {
    const r = core.Robot.preset(name);
    const convention = r.convention === 'modified' ? 'modified DH' : 'standard DH';
    // (a name that already says its convention, "Puma 560 (modified DH)", does not say it twice)
    const label = r.name.includes(convention) ? `${r.name} (${r.dof} joints)` : `${r.name} (${convention}, ${r.dof} joints)`;
    r.free();
    return { name, label };
  });
  app.presets = presets;
  const arms = []; // custom arms loaded before the workspace section starts (it offers them too)
  app.sections.workspace = null;
  const onArm = (desc, presetName) => {
    if (!presetName) arms.push(desc);
    app.sections.workspace?.offer?.(desc, presetName);
  };
  app.sections.symbolic = await section('sec-symbolic', ['symbolicFkine'], () => {
    const s = createSymbolic(core, { presets, onArm });
    s.start('puma560');
    return s;
  });
  app.sections.delta = await section('sec-delta', ['Delta.prototype.geometry', 'Delta.prototype.singularity'], () => createDelta(core));
  app.sections.fivebar = await section('sec-fivebar', ['FiveBar.prototype.geometry', 'FiveBar.prototype.workspace'], () => createFiveBar(core));
  app.sections.counts = await section('sec-counts', ['grueblerKutzbach', 'mechanismLoops', 'parallelConnectivitySum'], () => createCounts(core));
  app.sections.frames = await section('sec-frames', ['MobileManipulator.prototype.tree', 'FrameTree.prototype.worldTransforms'], async () => (await import('./frames.js')).createFrames(core));
  app.sections.tendon = await section('sec-tendon', [], async () => (await import('./tendon.js')).createTendon(core));
  app.sections.workspace = await section('sec-workspace', ['Robot.prototype.sampleWorkspace', 'Robot.prototype.planarWorkspace'], async () => (await import('./workspace.js')).createWorkspace(core, { presets, customArms: arms, deltaParams: () => {
    const p = app.sections.delta?.state.delta.params();
    return p && { ...p, limits: Array.from(p.limits) };
  } }));
  app.ready = true;
  document.body.dataset.ready = '1';
}

main().catch((e) => {
  say($('load-message'), `The kinematics core failed to load: ${e.message}`);
  console.error(e);
});
