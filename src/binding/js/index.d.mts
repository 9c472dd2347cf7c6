// Types of index.mjs (node's import): the node glue's names, and the default `init`, which does
// nothing in node (the wasm loads with the module) and takes what the web entry's init takes.
export * from './armature.cjs';
export default function init(options?: unknown): Promise<void>;
