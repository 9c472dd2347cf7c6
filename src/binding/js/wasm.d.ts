// Types of the `armature-kinematics/wasm` (and `/extras/wasm`) subpath: a bundler gives the wasm
// file's URL as the default export (esbuild's --loader:.wasm=file, vite's ?url).
declare const url: string;
export default url;
