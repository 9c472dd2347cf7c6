// Types of index.js: everything the generated armature.d.ts declares, and its default export
// (init), which `export *` alone does not carry.
export * from './armature.js';
export { default } from './armature.js';
