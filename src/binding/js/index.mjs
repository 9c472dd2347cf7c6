// The package entry for node's import: the same module as require() gives (index.cjs, guarded),
// so both forms share one wasm instance. Node finds the names through index.cjs's re-export.
export * from './index.cjs';
