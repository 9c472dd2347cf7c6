// The "beyond the serial arm" page: loads the wasm core, then starts each section. A section that
// fails to start (or whose core API is missing from this build) says so in place; the others run.

import init, * as core from '../../pkg/armature.js';
import { createSymbolic } from './symbolic.js';
import { createDelta } from './delta.js';
import { createFiveBar } from './fivebar.js';
import { createCounts } from './counts.js';
import { $, say, el } from './ui.js';

const app = { core, sections: {}, errors: [] };
window.__extras = app; // for the browser test and the curious

/** Runs `start()` for the section `id`; on failure shows the reason inside the section. */
async function section(id, needs, start) {
  const missing = needs.filter((n) => !(n in core));
  const host = $(id);
  if (missing.length) {
    host.append(el('p', { class: 'warn', text: `This build of the core lacks ${missing.join(', ')}: the section is not available yet.` }));
    return null;
  }
  try {
    return await start();
  } catch (e) {
    app.errors.push(`${id}: ${e.message}`);
    host.append(el('p', { class: 'error', role: 'alert', text: `This section failed to start: ${e.message}` }));
    console.error(e);
    return null;
  }
}

async function main() {
  await init();
  say($('load-message'), '');
  const presets = core.Robot.presets().map((name) => {
    const r = core.Robot.preset(name);
    const label = `${r.name} (${r.convention === 'modified' ? 'modified DH' : 'standard DH'}, ${r.dof} joints)`;
    r.free();
    return { name, label };
  });
  app.presets = presets;
  const arms = []; // arms offered to the workspace section: presets, then custom ones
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
  app.sections.delta = await section('sec-delta', ['Delta'], () => createDelta(core));
  app.sections.fivebar = await section('sec-fivebar', ['FiveBar'], () => createFiveBar(core));
  app.sections.counts = await section('sec-counts', ['grueblerKutzbach', 'mechanismLoops', 'parallelConnectivitySum'], () => createCounts(core));
  app.sections.frames = await section('sec-frames', ['MobileManipulator'], async () => (await import('./frames.js')).createFrames(core));
  app.sections.tendon = await section('sec-tendon', [], async () => (await import('./tendon.js')).createTendon(core));
  app.sections.workspace = await section('sec-workspace', ['sampleWorkspace'], async () => (await import('./workspace.js')).createWorkspace(core, { presets, customArms: arms }));
  app.ready = true;
  document.body.dataset.ready = '1';
}

main().catch((e) => {
  say($('load-message'), `The kinematics core failed to load: ${e.message}`);
  console.error(e);
});
