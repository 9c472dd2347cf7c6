// <armature-arm>: one arm for a course page, as a custom element (CONVENTIONS.md, "The custom
// element"; the element itself is js/arm-element.js, which says what its attributes mean).
//
//   <script type="module" src="armature-arm.js"></script>
//   <armature-arm robot="planar2" q="0.5236,1.0472" panels="view,joints" view="xy"></armature-arm>
//
// This file has no static imports, so that it runs as soon as it arrives: it starts downloading
// and compiling the lean package's wasm (pkg/armature_bg.wasm beside it) while the element's
// modules load, instead of after them, then defines the element. One fetch for the whole page.

performance.mark('armature-arm:module');

const wasmModule = fetch(new URL('./pkg/armature_bg.wasm', import.meta.url))
  .then((response) => {
    if (!response.ok) throw new Error(`HTTP ${response.status} fetching ${response.url}`);
    return response.arrayBuffer();
  })
  .then((bytes) => WebAssembly.compile(bytes));
wasmModule.catch(() => {}); // each element says so inside itself if it fails

const { ArmatureArm, useWasmModule } = await import('./js/arm-element.js');
useWasmModule(wasmModule);
if (!customElements.get('armature-arm')) customElements.define('armature-arm', ArmatureArm);

export { ArmatureArm };
