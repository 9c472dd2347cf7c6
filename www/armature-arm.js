// <armature-arm>: one arm for a course page, as a custom element (CONVENTIONS.md, "The custom
// element"; the element itself is js/arm-element.js, which says what its attributes mean).
//
//   <script type="module" src="armature-arm.js"></script>
//   <armature-arm robot="planar2" q="0.5236,1.0472" panels="view,joints" view="xy"></armature-arm>
//
// This file has no static imports, so that it runs as soon as it arrives: it starts downloading
// and compiling the lean package's wasm (pkg/armature_bg.wasm beside it) and every module the
// element needs at once, instead of one level of imports after another, then defines the element.
// One fetch of the wasm for the whole page.

performance.mark('armature-arm:module');

const wasmUrl = new URL('./pkg/armature_bg.wasm', import.meta.url);
const wasmModule = fetch(wasmUrl).then((response) => {
  if (!response.ok) throw new Error(`HTTP ${response.status} fetching ${response.url}`);
  // compiled while it downloads where the server says it is wasm (compileStreaming needs that)
  if (typeof WebAssembly.compileStreaming === 'function' && /^application\/wasm\b/.test(response.headers.get('content-type') ?? '')) {
    return WebAssembly.compileStreaming(response);
  }
  return response.arrayBuffer().then((bytes) => WebAssembly.compile(bytes));
});
wasmModule.catch(() => {}); // each element says so inside itself if it fails

// The element's module graph (js/arm-element.js and what it imports, directly or not), requested
// together: imports found one level at a time cost a round trip per level. A module missing here
// still loads through its importer, only later; tests/browser/element.mjs checks the list.
export const ELEMENT_MODULES = [
  'js/arm-element.js', 'js/camera.js', 'js/draw.js', 'js/view.js', 'js/joints.js', 'js/dh-readout.js',
  'js/panels.js', 'js/ik.js', 'js/urdf.js', 'js/full-core.js', 'js/url-state.js', 'js/format.js', 'pkg/index.js', 'pkg/armature.js', 'pkg/freed.js',
];
const element = import('./js/arm-element.js');
for (const m of ELEMENT_MODULES.slice(1)) import(new URL(`./${m}`, import.meta.url).href).catch(() => {}); // (a failure shows in arm-element.js's import)

const { ArmatureArm, useWasmModule } = await element;
useWasmModule(wasmModule);
if (!customElements.get('armature-arm')) customElements.define('armature-arm', ArmatureArm);

export { ArmatureArm };
