// The package entry for node's import: the same module as require() gives (index.cjs, guarded),
// so both forms share one wasm instance. Node finds the names through index.cjs's re-export.
export * from './index.cjs';

/**
 * Does nothing: node loads the wasm when the module loads. The web entry's default export is the
 * `init` that fetches it, so code written for the browser (`import init, { Robot } from
 * 'armature-kinematics'; await init();`) runs unchanged under node (tests, server-side rendering).
 */
export default async function init() {}
