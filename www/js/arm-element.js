// The <armature-arm> element (CONVENTIONS.md, "The custom element"): the class, which
// www/armature-arm.js (the file course pages load) defines once the wasm is on its way. It loads the
// lean package (../pkg/index.js) once for the whole page, draws with the page's own modules (draw.js,
// view.js, the panels) inside a shadow root, so the course page's CSS neither breaks it nor is
// changed by it, and like the page asks the core once per frame for everything it shows
// (`robot.state(q)`).
//
// Attributes: robot (a preset name), desc (a JSON description), urdf (a URL; with urdf-base and
// urdf-tip for Robot.fromUrdf's base and tip links; without urdf-tip, a tree with several leaves
// ends where the page ends it, urdf.js defaultTip), q (comma-separated radians, metres for
// prismatic joints), panels (view, joints, table, pose, jacobian, ik, transforms; default
// view,joints), view (3d, xy, xz, yz; default xy for a planar arm, 3d otherwise), frames (none,
// ends, all; default ends), units (deg, rad: how angles are shown; default deg).
// Of robot, desc and urdf the last one set gives the arm. Properties: `robot` and `q` (a
// Float64Array of the arm as drawn) reflect their attributes; `ready`, a promise settled once the
// element has shown its attributes the first time. When the user moves the arm (a slider, a
// number, a named configuration, IK) the element fires `change` (bubbles) with `detail.q`, a fresh
// Float64Array. A bad attribute value is named in a message inside the element and the arm on
// screen stays.

import init, * as core from '../pkg/index.js';
import { defaultCamera } from './camera.js';
import { buildScene, drawScene, drawGrid, armSize, armPoints } from './draw.js';
import { skeletonsOf, startOf, fileNameOf, urdfOutline, defaultTip, isDataAddress } from './urdf.js';
import { createView } from './view.js';
import { createJoints, layOutNames, LONG_NAME } from './joints.js';
import { createDhReadout } from './dh-readout.js';
import { createTransformsPanel, createPosePanel, createJacobianPanel } from './panels.js';
import { createIkPanel, solveIk } from './ik.js';
import { PANELS } from './url-state.js';
import { clip, robotName, subscript } from './format.js';

const SOURCES = ['robot', 'desc', 'urdf'];
const VIEWS = ['3d', 'xy', 'xz', 'yz'];
const FRAMES = ['none', 'ends', 'all'];
const UNITS = ['deg', 'rad'];
const DEFAULT_PANELS = ['view', 'joints'];
const DEFAULT_PRESET = 'puma560';
// The element's width from which the panels go beside the view. A ResizeObserver, not a container
// query: size containment would give the element no width of its own in a flex row of the page.
const WIDE = 720;
// As on the page: a description is refused before anything is built for it beyond this many links.
const MAX_LINKS = 100;

let wasmModule; // a promise of the compiled WebAssembly.Module, from useWasmModule, or undefined
let wasm = null;
/**
 * Gives the elements the package's wasm as a promise of a compiled WebAssembly.Module (which
 * armature-arm.js starts fetching before this module and its imports have loaded); without it the
 * package's init fetches armature_bg.wasm itself.
 */
export function useWasmModule(modulePromise) {
  wasmModule = modulePromise;
}
/** The one wasm instance all the elements on a page share: fetched and compiled once. */
function loadWasm() {
  wasm ??= init(wasmModule ? { module_or_path: wasmModule } : undefined);
  return wasm;
}

/** True for an arm whose joint axes are all vertical and offsets in the plane (as the page). */
function isPlanar(desc) {
  return desc.links.every((l) => l.joint === 'R' && Math.abs(Math.sin(l.alpha)) < 1e-12 && l.d === 0);
}

/** The numbers of a comma-separated list, or an Error naming attribute `name`. */
function numberList(text, name) {
  const v = text.split(',').map((s) => (s.trim() === '' ? NaN : Number(s)));
  if (v.some((x) => !Number.isFinite(x))) throw new Error(`${name}: not a comma-separated list of numbers ("${clip(text, 60)}")`);
  return v;
}

/** A problem found in the attributes, shown inside the element (never thrown out of it). */
class AttributeProblem extends Error {}

const TEMPLATE = document.createElement('template');
TEMPLATE.innerHTML = `
<style>
  /* at least 240 px (or its container's width): a flex item beside text shrinks to its content's
     minimum otherwise, which is about nothing (the canvas follows the element) */
  :host { display: block; min-width: min(240px, 100%); }
  :host([hidden]) { display: none; }
  .root {
    all: initial; display: grid; grid-template-columns: minmax(0, 1fr); gap: 8px;
    font: 14px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: #1d1f24; text-align: left;
    --fg: #1d1f24; --muted: #5b616e; --line: #d7dae0; --accent: #1f5fd6; --warn: #8a5a00; --warnbg: #fff4d6; --err: #b3261e; --errbg: #fdecea; --ok: #0a7d32;
  }
  /* wide (720 px and more, see WIDE): the view on the left and the other panels beside it */
  .root.wide.beside { grid-template-columns: minmax(0, 1fr) minmax(0, 1fr); align-items: start; }
  .root.wide.beside > .message { grid-column: 1 / -1; }
  .root.wide.beside section.view { grid-row: span 6; }
  * { box-sizing: border-box; }
  [hidden] { display: none !important; }
  h3 { font-size: 14px; margin: 0 0 6px; }
  p { margin: 6px 0; }
  button, select, input { font: inherit; color: inherit; }
  button { border: 1px solid #aab; background: #fff; border-radius: 5px; padding: 3px 9px; cursor: pointer; min-height: 28px; }
  button:hover { background: #eef2fb; }
  button[aria-pressed="true"] { background: var(--accent); color: #fff; border-color: var(--accent); }
  :focus-visible { outline: 3px solid #ffb000; outline-offset: 1px; }
  select, input[type=text] { border: 1px solid #aab; border-radius: 4px; background: #fff; padding: 3px 5px; min-width: 0; }
  input[aria-invalid="true"] { border: 2px solid var(--err); background: var(--errbg); }
  fieldset { border: 0; padding: 0; margin: 0; display: flex; flex-wrap: wrap; gap: 4px 10px; align-items: center; }
  legend { float: left; margin-right: 8px; padding: 0; font-weight: 600; }
  section { min-width: 0; }
  section.panel { border: 1px solid var(--line); border-radius: 8px; padding: 8px 10px; background: #fff; }
  .message { margin: 0; padding: 6px 10px; background: var(--warnbg); color: var(--warn); border: 1px solid #e6c36a; border-radius: 5px; overflow-wrap: anywhere; }
  .message p { margin: 0; }
  .message p::before { content: "⚠ "; }
  .title { margin: 0 0 4px; font-weight: 600; overflow-wrap: anywhere; }
  .canvas-wrap { position: relative; width: 100%; aspect-ratio: 4 / 3; max-height: 75vh; min-height: 200px; border: 1px solid var(--line); border-radius: 6px; overflow: hidden; background: #fbfbfd; }
  .canvas-wrap canvas { display: block; position: absolute; inset: 0; width: 100%; height: 100%; }
  canvas.arm { touch-action: none; cursor: grab; }
  canvas.arm:active { cursor: grabbing; }
  .view-status { position: absolute; left: 6px; right: 6px; bottom: 6px; margin: 0; padding: 3px 8px; border-radius: 5px; background: rgba(255,244,214,0.95); color: var(--warn); border: 1px solid #e6c36a; font-size: 12.5px; pointer-events: none; }
  .view-status.fail { background: rgba(253,236,234,0.96); color: var(--err); border-color: #f0b6b1; font-weight: 600; }
  .legend { font-size: 12px; color: var(--muted); margin: 4px 0 0; }
  .muted { color: var(--muted); font-weight: normal; }
  .warn { color: var(--warn); background: var(--warnbg); border: 1px solid #e6c36a; border-radius: 5px; padding: 5px 8px; margin: 6px 0; }
  .warn::before { content: "⚠ "; }
  .configs { display: flex; flex-wrap: wrap; gap: 6px; margin-bottom: 6px; align-items: center; }
  .joint { display: grid; grid-template-columns: minmax(3.2em, auto) minmax(0, 1fr) 5.5em; gap: 2px 8px; align-items: center; margin: 2px 0; }
  .joint label { font-weight: 600; white-space: nowrap; overflow: hidden; text-overflow: ellipsis; max-width: 9em; }
  .joint input[type=range] { width: 100%; min-width: 0; margin: 0; }
  .joint .num { display: contents; }
  .joint .num .cell-msg:not([hidden]) { grid-column: 2 / 4; order: 1; text-align: right; }
  .joint .num input { width: 100%; text-align: right; font-variant-numeric: tabular-nums; }
  .joint .range-ends { grid-column: 2; display: flex; justify-content: space-between; font-size: 11px; color: var(--muted); margin-top: -4px; }
  .joints-long .joint { grid-template-columns: minmax(0, 1fr) 5.5em; }
  .joints-long .joint label { grid-column: 1 / -1; white-space: normal; overflow-wrap: anywhere; max-width: none; }
  .joints-long .joint .range-ends { grid-column: 1; }
  .joints-long .joint .num .cell-msg:not([hidden]) { grid-column: 1 / 3; }
  .cell-msg { display: block; color: var(--err); font-size: 11px; }
  .cell-msg.note { color: var(--muted); }
  .formula { font-family: ui-monospace, Menlo, Consolas, monospace; font-size: 12.5px; background: #f3f6fc; border-radius: 4px; padding: 3px 6px; overflow-wrap: anywhere; }
  .table-wrap { overflow-x: auto; max-width: 100%; }
  table.dh { border-collapse: collapse; font-size: 13px; font-variant-numeric: tabular-nums; }
  table.dh th, table.dh td { border-bottom: 1px solid var(--line); padding: 2px 5px; text-align: right; white-space: nowrap; }
  table.dh td.variable { background: #fff3cf; font-weight: 600; }
  .small { font-size: 12px; }
  .visually-hidden { position: absolute; width: 1px; height: 1px; overflow: hidden; clip: rect(0 0 0 0); white-space: nowrap; }
  dl.stats { display: grid; grid-template-columns: fit-content(45%) minmax(0, 1fr); gap: 2px 10px; margin: 4px 0; }
  dl.stats dt { color: var(--muted); }
  dl.stats dd { margin: 0; min-width: 0; overflow-wrap: anywhere; font: 12.5px/1.4 ui-monospace, Menlo, Consolas, monospace; }
  table.matrix { border-collapse: collapse; font: 12px/1.3 ui-monospace, Menlo, Consolas, monospace; font-variant-numeric: tabular-nums; }
  table.matrix td { padding: 1px 4px; text-align: right; min-width: 5.2em; }
  table.matrix td:first-child, table.matrix th + td { border-left: 1.5px solid #444; }
  table.matrix td:last-child { border-right: 1.5px solid #444; }
  table.matrix th { font-weight: 600; text-align: right; padding-right: 6px; color: var(--muted); }
  table.matrix td.translation { background: #f3f6fc; }
  .matrices { display: flex; flex-wrap: wrap; gap: 8px 16px; }
  figure.mat { margin: 0; }
  figure.mat figcaption { font-size: 12px; font-weight: 600; margin-bottom: 2px; }
  .bt-grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(6em, 1fr)); gap: 6px; margin: 6px 0; }
  .bt-grid label { display: flex; flex-direction: column; font-size: 12px; }
  .bt-grid input { width: 100%; }
  .row-actions { display: flex; flex-wrap: wrap; gap: 6px; margin: 6px 0; }
  .ik-status.ok { color: var(--ok); } .ik-status.fail { color: var(--err); font-weight: 600; } .ik-status.warn { color: var(--warn); }
  .ik-status.ok::before { content: "✔ "; } .ik-status.fail::before { content: "✖ "; } .ik-status.warn::before { content: "⚠ "; }
  .branches { display: flex; flex-wrap: wrap; gap: 6px; }
  .branch { display: flex; flex-direction: column; gap: 2px; }
  .branch-q { font-size: 11.5px; font-variant-numeric: tabular-nums; }
</style>
<div class="root" part="root">
  <div class="message" role="status" aria-live="polite" hidden></div>
  <section class="view" data-panel="view">
    <p class="title"></p>
    <div class="canvas-wrap">
      <canvas class="grid" aria-hidden="true"></canvas>
      <canvas class="arm" tabindex="0" role="img" aria-label="The arm"></canvas>
      <p class="view-status" role="status" aria-live="polite" hidden></p>
    </div>
    <p class="legend"></p>
  </section>
  <section class="panel" data-panel="joints">
    <h3>Joints</h3>
    <div class="configs" role="group" aria-label="Named configurations"></div>
    <div class="joints"></div>
    <p class="warn limits" hidden></p>
  </section>
  <section class="panel" data-panel="table">
    <h3>DH table</h3>
    <p class="formula"></p>
    <div class="table-wrap"><table class="dh"></table></div>
    <p class="muted small dh-caption"></p>
  </section>
  <section class="panel" data-panel="pose">
    <h3>Tool pose</h3>
    <div class="pose"></div>
  </section>
  <section class="panel" data-panel="jacobian">
    <h3>Jacobian and singularity</h3>
    <div class="warn singular" role="alert" hidden></div>
    <dl class="stats jac-stats"></dl>
    <p class="muted small">J₀ (6 × n) of the tool point in the world frame; rows [vx, vy, vz, ωx, ωy, ωz], column j = joint j.</p>
    <div class="table-wrap"><table class="matrix jacobian"></table></div>
  </section>
  <section class="panel" data-panel="ik">
    <h3>Inverse kinematics</h3>
    <p class="muted small">Drag the ⊕ target in the view, or type a tool pose and press Solve.</p>
    <div class="ik-form"></div>
    <p class="ik-status" role="status" aria-live="polite"></p>
    <div class="ik-branches"></div>
  </section>
  <section class="panel" data-panel="transforms">
    <h3>Transforms</h3>
    <p class="muted small tf-note"></p>
    <div class="matrices"></div>
  </section>
</div>`;

export class ArmatureArm extends HTMLElement {
  static observedAttributes = ['robot', 'desc', 'urdf', 'urdf-base', 'urdf-tip', 'q', 'panels', 'view', 'frames', 'units'];

  #app;
  #els;
  #view;
  #joints;
  #table;
  #pose;
  #jacobian;
  #transforms;
  #ik;
  #panels = new Set(DEFAULT_PANELS);
  /** Which of robot, desc, urdf gives the arm: the last one set. */
  #source = null;
  /** The arm on screen: { key, desc, jointNames } (the URDF joint names, or null), kept to rebuild it after a reconnect. */
  #arm = null;
  /** Attributes changed since the last sync. */
  #changed = new Set(ArmatureArm.observedAttributes);
  #syncQueued = false;
  #syncs = Promise.resolve();
  /** Messages by the attribute they are about. */
  #problems = new Map();
  #renderQueued = false;
  #settleReady;
  /** The panels whose DOM is built for the arm on screen and the units (see #buildShownPanels). */
  #built = new Set();

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    root.appendChild(TEMPLATE.content.cloneNode(true));
    const $ = (s) => root.querySelector(s);
    this.#els = {
      root: $('.root'), message: $('.message'), title: $('.title'), canvas: $('canvas.arm'), grid: $('canvas.grid'),
      status: $('.view-status'), legend: $('.legend'), sections: [...root.querySelectorAll('section[data-panel]')],
    };
    /** Settled once the element has shown its attributes the first time (an arm, or a message). */
    this.ready = new Promise((resolve) => { this.#settleReady = resolve; });
    this.#app = this.#makeApp();
    const app = this.#app;
    this.#view = createView(this.#els.canvas, this.#els.grid, app);
    this.#joints = createJoints({ joints: $('.joints'), configs: $('.configs'), limits: $('.limits') }, app);
    this.#table = createDhReadout({ formula: $('.formula'), table: $('table.dh'), caption: $('.dh-caption') });
    this.#pose = createPosePanel($('.pose'), app);
    this.#jacobian = createJacobianPanel({ table: $('table.jacobian'), stats: $('.jac-stats'), warning: $('.singular') });
    this.#transforms = createTransformsPanel($('.matrices'), $('.tf-note'));
    this.#ik = createIkPanel({ form: $('.ik-form'), status: $('.ik-status'), branches: $('.ik-branches') }, app);
    this.#showPanels();
    new ResizeObserver(([entry]) => {
      this.#els.root.classList.toggle('wide', entry.contentRect.width >= WIDE);
    }).observe(this);
  }

  // --- properties -------------------------------------------------------------------------------

  /** The preset name (the `robot` attribute). */
  get robot() { return this.getAttribute('robot'); }
  set robot(name) {
    if (name === null || name === undefined) this.removeAttribute('robot');
    else this.setAttribute('robot', String(name));
  }

  /** The joint values of the arm as drawn (a fresh Float64Array); setting writes the `q` attribute. */
  get q() { return Float64Array.from(this.#app.q); }
  set q(values) {
    if (values === null || values === undefined) this.removeAttribute('q');
    else this.setAttribute('q', Array.from(values, String).join(','));
  }

  // --- lifecycle --------------------------------------------------------------------------------

  attributeChangedCallback(name, _old, value) {
    if (SOURCES.includes(name)) {
      if (value !== null) this.#source = name;
      else if (this.#source === name) this.#source = SOURCES.find((s) => this.hasAttribute(s)) ?? null;
    }
    // panels need no wasm: shown at once, so the layout does not jump when the arm arrives
    if (name === 'panels') this.#readPanels();
    this.#changed.add(name);
    this.#queueSync();
  }

  connectedCallback() {
    this.#changed.add('connected');
    this.#queueSync();
  }

  disconnectedCallback() {
    // The robot's wasm memory goes with the element; #arm keeps what rebuilds it if it comes back.
    this.#app.robot?.free();
    this.#app.robot = null;
  }

  /** Applies the changed attributes once per task, in order (a URDF fetch holds the next ones). */
  #queueSync() {
    if (this.#syncQueued) return;
    this.#syncQueued = true;
    queueMicrotask(() => {
      this.#syncQueued = false;
      this.#syncs = this.#syncs.then(() => this.#sync()).catch((e) => {
        // a bug of ours, not the course page's: still said inside the element, never thrown
        this.#problems.set('element', `could not show this arm (${e.message})`);
        this.#showProblems();
        this.#settleReady();
      });
    });
  }

  async #sync() {
    if (!this.isConnected) return;
    try {
      await loadWasm();
    } catch (e) {
      this.#problems.set('core', `could not load the kinematics core (${e.message})`);
      this.#showProblems();
      this.#settleReady();
      return;
    }
    if (!this.isConnected) return;
    const changed = this.#changed;
    this.#changed = new Set();
    const app = this.#app;

    if (changed.has('units')) this.#readChoice('units', UNITS, 'deg', (v) => { app.units = v; });
    if (changed.has('frames')) this.#readChoice('frames', FRAMES, 'ends', (v) => { app.frames = v; });

    let newArm = false;
    const sourceChanged = SOURCES.some((s) => changed.has(s)) || (this.#source === 'urdf' && (changed.has('urdf-base') || changed.has('urdf-tip')));
    if (sourceChanged || !this.#arm) {
      const arm = await this.#readSource();
      if (!this.isConnected) { if (arm) this.#arm = arm; return; }
      if (arm && arm.key !== this.#arm?.key) { this.#arm = arm; newArm = true; }
    }
    if (!this.#arm) { this.#showProblems(); this.#settleReady(); return; }
    if (newArm || !app.robot) this.#buildRobot();
    if (newArm || changed.has('q')) this.#readQ(newArm);
    // the shown panels' DOM first, then the view's size (one layout with them in it), then a drawing
    if (newArm || changed.has('units')) {
      this.#built.clear();
      this.#els.title.textContent = robotName(app.desc.name);
    }
    this.#buildShownPanels();
    if (newArm || changed.has('panels') || changed.has('connected')) this.#view.resize();
    if (newArm || changed.has('view')) this.#readView();
    if (changed.size) { app.target = null; this.#ik.clear(); }
    this.#renderNow();
    if (this.#panels.has('ik') && !this.#built.has('ik')) { this.#ik.render(); this.#built.add('ik'); }
    this.#showProblems();
    this.#settleReady();
  }

  // --- attributes -------------------------------------------------------------------------------

  /** The arm the source attribute names, checked by the core, or null (the problem is recorded). */
  async #readSource() {
    const which = this.#source ?? 'robot';
    const text = this.getAttribute(which) ?? DEFAULT_PRESET;
    try {
      const arm = which === 'robot' ? this.#presetArm(text) : which === 'desc' ? this.#descArm(text) : await this.#urdfArm(text);
      this.#problems.delete('source');
      return arm;
    } catch (e) {
      if (!(e instanceof AttributeProblem)) throw e;
      this.#problems.set('source', e.message);
      return null;
    }
  }

  #presetArm(name) {
    const names = core.Robot.presets();
    if (!names.includes(name)) throw new AttributeProblem(`robot: unknown preset "${clip(name, 60)}" (one of ${names.join(', ')})`);
    const robot = core.Robot.preset(name);
    const desc = robot.description();
    robot.free();
    return { key: `robot:${name}`, desc, jointNames: null };
  }

  #descArm(text) {
    let desc;
    try { desc = JSON.parse(text); } catch (e) { throw new AttributeProblem(`desc: not valid JSON (${clip(e.message, 120)})`); }
    const count = Array.isArray(desc?.links) ? desc.links.length : 0;
    if (count > MAX_LINKS) throw new AttributeProblem(`desc: ${count} links; this element shows at most ${MAX_LINKS}`);
    let robot;
    try { robot = new core.Robot(desc); } catch (e) { throw new AttributeProblem(`desc: ${clip(e.message, 300)}`); }
    const normal = robot.description();
    robot.free();
    return { key: `desc:${text}`, desc: normal, jointNames: null };
  }

  /**
   * The arm of a URDF file: Robot.fromUrdf's chain, drawn and computed through its DH description
   * (robot.dhDescription, whose fkine equals the URDF chain's for every q), with the URDF's joint
   * names on the sliders.
   */
  async #urdfArm(url) {
    const options = {};
    if (this.hasAttribute('urdf-base')) options.base = this.getAttribute('urdf-base');
    if (this.hasAttribute('urdf-tip')) options.tip = this.getAttribute('urdf-tip');
    const key = `urdf:${url}\n${options.base ?? ''}\n${options.tip ?? ''}`;
    if (typeof core.Robot.fromUrdf !== 'function') throw new AttributeProblem('urdf: URDF needs a newer package (this one has no Robot.fromUrdf)');
    let text;
    try {
      const response = await fetch(new URL(url, document.baseURI));
      if (!response.ok) throw new Error(`HTTP ${response.status}`);
      text = await response.text();
    } catch (e) {
      if (isDataAddress(url)) throw new AttributeProblem(`urdf: the URDF text in this data: address is damaged (${e.message}: it needs base64 after its comma)`);
      throw new AttributeProblem(`urdf: could not fetch "${clip(url, 120)}" (${e.message})`);
    }
    // the library's messages already begin "urdf: " (not said twice)
    const problem = (e) => new AttributeProblem(`urdf: ${clip(e.message.replace(/^urdf: /, ''), 300)}`);
    let robot;
    try {
      robot = core.Robot.fromUrdf(text, options);
    } catch (e) {
      // a tree with several leaves and no urdf-tip: the tip the page takes (urdf.js defaultTip)
      const outline = !options.tip && /^options\.tip: missing/.test(e.message) ? urdfOutline(text, options.base) : null;
      if (!outline?.leaves.length) throw problem(e);
      try { robot = core.Robot.fromUrdf(text, { ...options, tip: defaultTip(outline).name }); } catch (e2) { throw problem(e2); }
    }
    try {
      const jointNames = robot.jointNames();
      const desc = robot.dhDescription('standard');
      const named = new core.Robot({ ...desc, name: desc.name ?? fileNameOf(url) });
      const normal = named.description();
      named.free();
      let skeleton = null; // (should it fail, the arm is drawn along its DH path)
      try { skeleton = skeletonsOf(core, robot, { standard: normal }).standard; } catch { skeleton = null; }
      return { key, desc: normal, jointNames, skeleton, start: startOf(robot, normal).q };
    } catch (e) {
      throw problem(e);
    } finally {
      robot.free();
    }
  }

  /** Makes the robot of #arm (frees the one it replaces). */
  #buildRobot() {
    const app = this.#app;
    const desc = this.#arm.desc;
    const robot = new core.Robot(desc);
    app.robot?.free();
    app.robot = robot;
    app.desc = robot.description();
    app.base = robot.base();
    app.tool = robot.tool();
    app.skeleton = this.#arm.skeleton ?? null;
    // a URDF robot's joint names, where the shared modules look for them (the limits note, the IK
    // solutions' tooltips: "torso_lift_joint (q₁)", as on the page)
    app.urdf = this.#arm.jointNames ? { jointNames: this.#arm.jointNames } : null;
    app.size = armSize(app.desc, app.tool, app.skeleton);
    app.planar = isPlanar(app.desc);
    app.target = null;
    if (app.q.length !== robot.dof) app.q = new Float64Array(robot.dof);
  }

  /** The q attribute; for a new arm without a usable one, its first named configuration (qn, qr, qz), a URDF robot's start as the page's (urdf.js startOf), or zeros. */
  #readQ(newArm) {
    const app = this.#app;
    const n = app.robot.dof;
    const text = this.getAttribute('q');
    let q = null;
    if (text !== null && text.trim() !== '') {
      try {
        const v = numberList(text, 'q');
        if (v.length !== n) throw new Error(`q: ${v.length} value${v.length === 1 ? '' : 's'} for a ${n}-joint arm (${robotName(app.desc.name)})`);
        q = Float64Array.from(v);
        this.#problems.delete('q');
      } catch (e) {
        this.#problems.set('q', e.message);
      }
    } else this.#problems.delete('q');
    if (q) app.q = q;
    else if (newArm) {
      const configs = app.robot.configurations();
      app.q = Float64Array.from(configs.qn ?? configs.qr ?? configs.qz ?? this.#arm.start ?? new Float64Array(n));
    }
  }

  /** The view attribute, and a camera that fits the arm as it stands. */
  #readView() {
    const app = this.#app;
    let mode = app.planar ? 'xy' : '3d';
    const text = this.getAttribute('view');
    if (text !== null && !VIEWS.includes(text)) this.#problems.set('view', `view: "${clip(text, 40)}" (want 3d, xy, xz or yz)`);
    else {
      this.#problems.delete('view');
      if (text !== null) mode = text;
    }
    // Fit the box around the frames (a URDF robot's joints) and the tool, as the page does.
    const pts = armPoints(app.robot.state(app.q), app.skeleton);
    const lo = [0, 1, 2].map((i) => Math.min(...pts.map((p) => p[i])));
    const hi = [0, 1, 2].map((i) => Math.max(...pts.map((p) => p[i])));
    const centre = lo.map((l, i) => (l + hi[i]) / 2);
    const radius = Math.max(Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 2, 0.35 * app.size) * 1.1;
    app.cam = { ...defaultCamera(mode, app.size, centre), dist: this.#view.fitDistance(radius) };
  }

  #readPanels() {
    const text = this.getAttribute('panels');
    if (text === null) { this.#panels = new Set(DEFAULT_PANELS); this.#problems.delete('panels'); }
    else {
      const names = text.split(',').map((s) => s.trim()).filter((s) => s !== '');
      const unknown = names.filter((s) => !PANELS.includes(s));
      const known = names.filter((s) => PANELS.includes(s));
      // like every bad value, one unknown name changes nothing
      if (unknown.length || !known.length) {
        this.#problems.set('panels', `panels: ${unknown.length ? `unknown ${unknown.map((s) => `"${clip(s, 30)}"`).join(', ')}` : 'none named'} (want any of ${PANELS.join(', ')})`);
      } else {
        this.#problems.delete('panels');
        this.#panels = new Set(known);
      }
    }
    this.#showPanels();
  }

  #readChoice(name, allowed, fallback, apply) {
    const text = this.getAttribute(name);
    if (text !== null && !allowed.includes(text)) {
      this.#problems.set(name, `${name}: "${clip(text, 40)}" (want ${allowed.join(', ')})`);
      return;
    }
    this.#problems.delete(name);
    apply(text ?? fallback);
  }

  #showPanels() {
    const order = [...this.#panels];
    for (const s of this.#els.sections) {
      s.hidden = !this.#panels.has(s.dataset.panel);
      s.style.order = String(order.indexOf(s.dataset.panel));
    }
    this.#els.root.classList.toggle('beside', this.#panels.has('view') && this.#panels.size > 1);
    const ik = this.#panels.has('ik');
    this.#els.legend.textContent = `Drag to orbit (planar views: to pan), shift-drag to pan; click the view, then wheel or + / − zoom and arrow keys orbit.${ik ? ' Drag the ⊕ target to solve IK.' : ''}`;
  }

  /** The inline message: every attribute problem, and that the arm on screen stays. */
  #showProblems() {
    const box = this.#els.message;
    box.textContent = '';
    for (const text of this.#problems.values()) {
      const p = document.createElement('p');
      p.textContent = text;
      box.appendChild(p);
    }
    if (this.#problems.size) {
      const p = document.createElement('p');
      p.textContent = this.#app.robot ? `Showing the last good arm (${robotName(this.#app.desc.name)}).` : 'No arm to show yet.';
      box.appendChild(p);
    }
    box.hidden = this.#problems.size === 0;
  }

  // --- the arm ----------------------------------------------------------------------------------

  /** The state the shared page modules (view, joints, panels, IK) read and the calls they make. */
  #makeApp() {
    const element = this;
    const app = {
      core, robot: null, desc: null, q: new Float64Array(0), units: 'deg', cam: null, frames: 'ends', selected: -1,
      rpyOrder: 'zyx', target: null, ikPositionOnly: false, state: null, lastT: null, base: null, tool: null, size: 1,
      planar: false, shownFrames: new Set(), skeleton: null, urdf: null,
      requestRender: () => element.#requestRender(),
      /** The user moved the arm (a slider, a number, a named configuration, a branch). */
      setQ(q, opts = {}) {
        app.q = Float64Array.from(q);
        if (!opts.keepTarget) { app.target = null; element.#ik.clear(); }
        app.requestRender();
        element.#fireChange();
      },
      setCam(cam) { app.cam = cam; app.requestRender(); },
      select() {},
      showFrame() {},
      setRpyOrder(order) { app.rpyOrder = order; element.#ik.render(); app.requestRender(); },
      /** What IK solves for: the whole pose, or x, y, φ for a planar arm, or the position only. */
      ikMode() {
        if (app.ikPositionOnly) return 'position';
        if (app.robot.dof >= 6) return 'pose';
        return app.planar && app.robot.dof >= 3 ? 'planar' : 'position';
      },
      // The IK target (only with the ik panel): at the tool until dragged; red when out of reach.
      targetPoint: () => (!element.#panels.has('ik') || !app.state ? null : app.target ? app.target.p : Array.from(app.state.position)),
      startTargetDrag() { app.target = { p: Array.from(app.state.position), R: app.state.rotation, reachable: true }; },
      dragTarget(p) {
        app.target.p = p;
        element.#solve(core.transformFromParts(app.target.R, p), false, true);
      },
      endTargetDrag() { if (app.target?.reachable) element.#ik.branches(app.lastT); },
      solveTarget(R, p) {
        app.target = { p: Array.from(p), R: Float64Array.from(R), reachable: true };
        element.#solve(core.transformFromParts(R, p), true);
      },
    };
    return app;
  }

  #solve(T, listBranches, interactive = false) {
    const app = this.#app;
    const r = solveIk(app, T, app.ikMode(), interactive);
    app.target.reachable = !!r.success;
    app.target.reason = r.reason;
    this.#ik.report(r);
    if (r.success) {
      app.q = Float64Array.from(r.q);
      this.#fireChange();
    }
    app.requestRender();
    if (listBranches) this.#ik.branches(T, r.success);
  }

  #fireChange() {
    this.dispatchEvent(new CustomEvent('change', { bubbles: true, detail: { q: Float64Array.from(this.#app.q) } }));
  }

  /**
   * The DOM of the shown panels not yet built for this arm and these units (#built); a hidden
   * panel is built when it is first shown (most elements show two or three of the seven).
   */
  #buildShownPanels() {
    const app = this.#app;
    const build = (name, make) => {
      if (!this.#panels.has(name) || this.#built.has(name)) return;
      make();
      this.#built.add(name);
    };
    build('joints', () => {
      this.#joints.render();
      const names = this.#arm.jointNames;
      if (names) {
        const section = this.#els.sections.find((s) => s.dataset.panel === 'joints');
        section.querySelectorAll('.joint label').forEach((label, i) => {
          label.textContent = names[i] ?? label.textContent;
          label.title = `q${subscript(i + 1)}: ${names[i]}`;
        });
        // names the label column cannot show whole get a line of their own above their slider
        layOutNames(section, true, names.some((n) => n.length > LONG_NAME));
      }
    });
    build('table', () => this.#table.build(app.desc, app.units));
    build('transforms', () => this.#transforms.rebuild(app.desc));
    build('jacobian', () => this.#jacobian.rebuild(app.desc));
    // (the ik panel is filled after the drawing, from its state: see #sync)
  }

  #requestRender() {
    if (this.#renderQueued) return;
    this.#renderQueued = true;
    requestAnimationFrame(() => { this.#renderQueued = false; this.#renderNow(); });
  }

  #renderNow() {
    if (!this.#app.robot || !this.#app.cam) return;
    try {
      this.#renderFrame();
      if (this.#problems.delete('draw')) this.#showProblems();
    } catch (e) {
      this.#problems.set('draw', `could not draw this state (${e.message})`);
      this.#showProblems();
    }
  }

  /** One frame: one core call, then the drawing and the panels that are shown. */
  #renderFrame() {
    const app = this.#app;
    const shown = this.#panels;
    const s = app.robot.state(app.q);
    app.state = s;
    app.lastT = s.pose;
    if (shown.has('view')) {
      const [w, h] = this.#view.size();
      const target = !shown.has('ik') ? null : app.target ? { p: app.target.p, reachable: app.target.reachable } : { p: s.position, reachable: true };
      // the velocity ellipsoid belongs with the Jacobian: drawn when that panel explains it
      const ellipsoid = shown.has('jacobian') ? s.ellipsoid : null;
      const items = buildScene(s, app.desc, app.q, { frames: app.frames, shown: app.shownFrames, selected: -1, ellipsoid, ellipsoidScale: 0.25, target, size: app.size, skeleton: app.skeleton });
      this.#view.gridFor(app.cam, app.size, drawGrid);
      drawScene(this.#view.ctx, w, h, app.cam, items);
      this.#viewStatus(s.singularity);
      const [x, y, z] = s.position;
      this.#els.canvas.setAttribute('aria-label', `${robotName(app.desc.name)}, ${app.cam.mode === '3d' ? 'spatial view' : `planar ${app.cam.mode.toUpperCase()} view`}; tool at x ${x.toFixed(3)}, y ${y.toFixed(3)}, z ${z.toFixed(3)}${app.target && !app.target.reachable ? '; IK target out of reach' : ''}`);
    }
    if (shown.has('joints')) this.#joints.update();
    if (shown.has('table')) this.#table.update(app.q);
    if (shown.has('pose')) this.#pose.update(s, core, app.units);
    if (shown.has('jacobian')) this.#jacobian.update(s.jacobian, s.singularity);
    if (shown.has('transforms')) this.#transforms.update({ A: s.links, frames: s.frames, T: s.pose, base: app.base, tool: app.tool });
    if (!this.#drawn) { this.#drawn = true; performance.mark('armature-arm:first-draw'); }
  }

  #drawn = false;

  /** A one-line status over the canvas: an unreachable IK target, or a singularity. */
  #viewStatus(sing) {
    const app = this.#app;
    const failed = app.target && !app.target.reachable;
    let text = '';
    if (failed) text = `✖ IK target not reached: ${app.target.reason}`;
    else if (sing.singular) {
      // each cause reads "name: why" ("elbow singularity: the axis of joint 4 lies ..."): a narrow
      // view keeps the name, as the whole sentence would cover most of its arm (the Jacobian
      // panel has the rest)
      const cause = sing.causes[0] ?? `rank ${sing.rank}`;
      text = `⚠ Singular: ${this.#els.canvas.clientWidth < 420 ? cause.split(': ')[0] : cause}`;
    }
    const el = this.#els.status;
    if (el.textContent !== text) { el.textContent = text; el.hidden = !text; el.className = `view-status${failed ? ' fail' : ''}`; }
  }
}

