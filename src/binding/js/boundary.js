// The boundary: every JS value the library reads, and every numeric result it hands out, passes
// through these functions, and only these touch caller-supplied JS values.
//
// Why in JS: a JS exception that unwinds through wasm frames does not restore wasm-bindgen's
// shadow-stack pointer (about 416 B leak per throw; the module dies after a few thousand) and
// leaves the object's borrow flag set. So nothing here throws: each function catches whatever the
// caller's value does (a Proxy trap, a getter, a BigInt, a detached buffer, a getter that calls
// the library again) and answers with a status; the words of a failure wait in `problem` for the
// Rust side to take (`takeProblem`) and prefix with the argument's name. The Rust imports are
// also declared `catch`, for anything that escapes (such as a stack overflow on entry).
//
// Conventions: matrices are column-major (3x3 -> 9 numbers, 4x4 -> 16); a matrix may also come as
// n nested rows of n numbers. Every number must be finite.

let memory = null;
let heap = null;
let problem = '';

/** Hands over the wasm memory once (its buffer changes when memory grows; `view` checks). */
export function setMemory(m) {
  memory = m;
}

function view() {
  if (heap === null || heap.buffer !== memory.buffer) heap = new Float64Array(memory.buffer);
  return heap;
}

/** The words of the last failure, cleared. */
export function takeProblem() {
  const p = problem;
  problem = '';
  return p;
}

function fail(words) {
  problem = words;
  return -1;
}

/** A short description of any value, that never runs the value's own code. */
function describe(v) {
  try {
    if (v === undefined) return 'undefined';
    if (v === null) return 'null';
    switch (typeof v) {
      case 'string': return v.length > 40 ? `a string of ${v.length} characters` : `the string ${JSON.stringify(v)}`;
      case 'number': return `the number ${v}`;
      case 'bigint': return 'a BigInt';
      case 'symbol': return 'a Symbol';
      case 'boolean': return `the boolean ${v}`;
      case 'function': return 'a function';
      default: break;
    }
    if (ArrayBuffer.isView(v)) return `a ${typedArrayName(v)}`;
    if (Array.isArray(v)) return 'an Array';
    return 'an object';
  } catch (e) {
    return 'an object that cannot be inspected';
  }
}

// The constructor name of a typed array from its internal slot, not from its (overridable) properties.
const typedArrayTag = Object.getOwnPropertyDescriptor(Object.getPrototypeOf(Int8Array.prototype), Symbol.toStringTag).get;
function typedArrayName(v) {
  return typedArrayTag.call(v) || 'DataView';
}
const typedLength = Object.getOwnPropertyDescriptor(Object.getPrototypeOf(Int8Array.prototype), 'length').get;
const typedBuffer = Object.getOwnPropertyDescriptor(Object.getPrototypeOf(Int8Array.prototype), 'buffer').get;
// Float64Array methods as loaded, called on our own arrays or on a caller's checked target: a
// subclass cannot put its own `set` or `slice` in their place
const f64Set = Float64Array.prototype.set;
const f64Slice = Float64Array.prototype.slice;
const f64Subarray = Float64Array.prototype.subarray;

function describeError(e) {
  try {
    if (e instanceof RangeError) return 'is nested too deeply or too large to read';
    const m = e instanceof Error ? String(e.message) : describe(e);
    return `could not be read: reading it threw ${m.length > 120 ? m.slice(0, 120) + '...' : m}`;
  } catch (e2) {
    return 'could not be read: reading it threw';
  }
}

function notFinite(i, x) {
  return typeof x === 'number' ? `element ${i} is ${x} (every number must be finite)` : `element ${i} is ${describe(x)}, not a number`;
}

// Reads `src` (an array-like of numbers) into a plain JS array or returns the typed array itself:
// a genuine typed array's elements cannot run caller code, other array-likes' can (getters,
// Proxies), so those are copied out before wasm memory is touched (caller code may grow it).
// Returns the length, or -1 (problem set). `want` < 0: any length.
function measure(src, want) {
  if (src === null || typeof src !== 'object') {
    return fail(`must be an array of numbers, got ${describe(src)}`);
  }
  let n;
  if (ArrayBuffer.isView(src)) {
    // isView is true only for a genuine typed array (never a Proxy), so instanceof runs no trap
    const name = src instanceof Float64Array ? 'Float64Array' : typedArrayName(src);
    if (name === 'DataView') return fail('must be an array of numbers, got a DataView');
    if (name === 'BigInt64Array' || name === 'BigUint64Array') return fail(`must hold numbers, got a ${name} (convert it with Float64Array.from(x, Number))`);
    n = typedLength.call(src);
    if (n === 0 && want !== 0 && typedBuffer.call(src).byteLength === 0) {
      return fail(`is a ${name} whose buffer is empty (transferred to a worker or detached?)`);
    }
  } else {
    if (!Array.isArray(src)) return fail(`must be an array of numbers, got ${describe(src)}`);
    n = src.length;
  }
  if (want >= 0 && n !== want) return fail(`expected ${want} numbers, got ${n}`);
  return n;
}

/** Copies exactly `len` numbers from `src` to wasm memory at `ptr`: `len`, or -1 (problem set). */
export function readExactly(src, ptr, len) {
  try {
    if (measure(src, len) < 0) return -1;
    return copyIn(src, 0, len, ptr);
  } catch (e) {
    return fail(describeError(e));
  }
}

/** The length of an array-like of numbers, or -1 (problem set). */
export function lengthOf(src) {
  try {
    return measure(src, -1);
  } catch (e) {
    return fail(describeError(e));
  }
}

/** Copies `src[from .. from + len]` (measured by `lengthOf`) to wasm memory at `ptr`. */
export function readRange(src, from, len, ptr) {
  try {
    return copyIn(src, from, len, ptr);
  } catch (e) {
    return fail(describeError(e));
  }
}

function copyIn(src, from, len, ptr) {
  const at = ptr / 8;
  if (ArrayBuffer.isView(src)) {
    const h = view();
    for (let i = 0; i < len; i++) {
      const x = src[from + i];
      if (!Number.isFinite(x)) return fail(notFinite(from + i, x));
      h[at + i] = x;
    }
    return len;
  }
  const values = new Array(len);
  for (let i = 0; i < len; i++) {
    const x = src[from + i];
    if (typeof x !== 'number' || !Number.isFinite(x)) return fail(notFinite(from + i, x));
    values[i] = x;
  }
  const h = view();
  for (let i = 0; i < len; i++) h[at + i] = values[i];
  return len;
}

/**
 * A square n x n matrix to wasm memory at `ptr`, column-major: from n*n numbers column-major or n
 * nested rows of n numbers. n*n, or -1 (problem set).
 */
export function readMatrix(src, n, ptr) {
  try {
    if (!Array.isArray(src) || src.length !== n || !src.every((r) => r !== null && typeof r === 'object')) {
      // nested rows, but not n of them (a 3x3 given for a 4x4): say rows, not numbers
      if (Array.isArray(src) && src.length > 0 && src.every((r) => Array.isArray(r) || ArrayBuffer.isView(r))) {
        return fail(`a ${n}x${n} matrix is ${n * n} numbers column-major or ${n} nested rows; got ${src.length} rows`);
      }
      const len = measure(src, -1);
      if (len < 0) return fail(`${takeProblem()} (a ${n}x${n} matrix is ${n * n} numbers column-major or ${n} nested rows)`);
      if (len !== n * n) return fail(`a ${n}x${n} matrix is ${n * n} numbers column-major or ${n} nested rows; got ${len} numbers`);
      return copyIn(src, 0, len, ptr);
    }
    const values = new Array(n * n);
    for (let i = 0; i < n; i++) {
      const row = src[i];
      const len = measure(row, -1);
      if (len < 0) return fail(`row ${i}: ${takeProblem()}`);
      if (len !== n) return fail(`row ${i} of a ${n}x${n} matrix must have ${n} numbers, got ${len}`);
      for (let j = 0; j < n; j++) {
        const x = row[j];
        if (typeof x !== 'number' || !Number.isFinite(x)) return fail(`row ${i}: ${notFinite(j, x)}`);
        values[j * n + i] = x;
      }
    }
    const h = view();
    const at = ptr / 8;
    for (let k = 0; k < n * n; k++) h[at + k] = values[k];
    return n * n;
  } catch (e) {
    return fail(describeError(e));
  }
}

/** A number argument: the number, or NaN (problem set) for anything that is not a finite number. */
/**
 * 0: undefined or null; 1: an Array, typed array or DataView; 2: another object; 3: anything else,
 * or a value that threw when asked (a revoked Proxy). Never throws.
 */
export function kindOf(v) {
  if (v === undefined || v === null) return 0;
  if (typeof v !== 'object') return 3;
  try {
    return Array.isArray(v) || ArrayBuffer.isView(v) ? 1 : 2;
  } catch {
    return 3;
  }
}

/** The length of a string primitive, -1 for anything else (never throws: no caller code runs). */
export function stringLength(v) {
  return typeof v === 'string' ? v.length : -1;
}

export function numberOf(v) {
  if (typeof v === 'number' && Number.isFinite(v)) return v;
  problem = typeof v === 'number' ? `is ${v} (must be a finite number)` : `must be a finite number, got ${describe(v)}`;
  return NaN;
}

/**
 * A numeric result of `len` numbers at `ptr`: a fresh Float64Array (its own buffer, byteOffset 0),
 * or, when the caller passed a target `out`, that target filled and returned. undefined (problem
 * set) if `out` is not a Float64Array of exactly `len` numbers.
 */
export function writeResult(out, ptr, len) {
  try {
    if (out === undefined || out === null) return copyOut(ptr, len);
    const n = targetLength(out);
    if (n < 0) return undefined;
    if (n !== len) {
      problem = `has ${n} numbers; this result is ${len} numbers`;
      return undefined;
    }
    return copyInto(out, 0, ptr, len);
  } catch (e) {
    problem = `could not be written: ${describeError(e)}`;
    return undefined;
  }
}

/** A fresh Float64Array (its own buffer, byteOffset 0) holding `len` numbers at `ptr`. */
export function copyOut(ptr, len) {
  const at = ptr / 8;
  return f64Slice.call(view(), at, at + len);
}

/**
 * The length of `out`, a caller's result target, or -1 (problem set) if it is not a usable
 * Float64Array.
 */
export function targetLength(out) {
  try {
    if (out === null || typeof out !== 'object' || !ArrayBuffer.isView(out)) {
      return fail(`must be a Float64Array to write the result into, got ${describe(out)}`);
    }
    if (!(out instanceof Float64Array)) return fail(`must be a Float64Array to write the result into, got a ${typedArrayName(out)}`);
    const n = typedLength.call(out);
    if (n === 0 && typedBuffer.call(out).byteLength === 0) return fail('is a Float64Array whose buffer is empty (transferred to a worker or detached?)');
    return n;
  } catch (e) {
    return fail(describeError(e));
  }
}

/** Writes `len` numbers at `ptr` into `out` (checked by `targetLength`) from index `from`. */
export function copyInto(out, from, ptr, len) {
  const at = ptr / 8;
  const h = view();
  if (len <= 32) {
    for (let i = 0; i < len; i++) out[from + i] = h[at + i];
  } else {
    f64Set.call(out, f64Subarray.call(h, at, at + len), from);
  }
  return out;
}

/** A copy of the items of an array (at most `maxItems`), or undefined (problem set). */
export function itemsOf(src, maxItems) {
  try {
    if (!Array.isArray(src)) {
      problem = `must be an array, got ${describe(src)}`;
      return undefined;
    }
    if (src.length > maxItems) {
      problem = `has ${src.length} items; at most ${maxItems}`;
      return undefined;
    }
    return Array.from(src);
  } catch (e) {
    problem = describeError(e);
    return undefined;
  }
}

/** The first `len` numbers of a caller's target, as a view (undefined if that fails: problem set). */
export function prefixOf(out, len) {
  try {
    return f64Subarray.call(out, 0, len);
  } catch (e) {
    problem = `could not be viewed: ${describeError(e)}`;
    return undefined;
  }
}

// The fields of ikine's options that the quick reader takes, as bits of its answer, and where it
// writes them: q0 (n numbers at ptr), mask (6 numbers after it), maxRestarts, timeBudgetMs.
const QUICK_Q0 = 2, QUICK_MASK = 4, QUICK_RESTARTS = 8, QUICK_BUDGET = 16;

/**
 * The options of the common numerical solves, read without the general reader: the page's drags
 * pass `{ q0, mask, maxRestarts, timeBudgetMs }`, a tracking loop `{ q0 }`. If `options` is an
 * object whose own enumerable keys are among those four, with `q0` exactly `n` finite numbers,
 * `mask` 6, `maxRestarts` a non-negative safe integer and `timeBudgetMs` a finite number, writes
 * them to wasm memory at `ptr` (q0, then mask, then the two numbers) and answers 1 plus the bits
 * of the fields present. Anything else answers 0 and leaves no problem: the general reader
 * (plainCopy, then serde) then reads the object and names whatever is wrong, so both paths accept
 * and refuse the same objects. An undefined field counts as absent, as in plainCopy.
 */
export function quickIkOptions(options, ptr, n) {
  try {
    if (options === null || typeof options !== 'object' || Array.isArray(options) || ArrayBuffer.isView(options)) return 0;
    let bits = 1;
    const at = ptr / 8;
    for (const key of Object.keys(options)) {
      const v = options[key];
      if (v === undefined) continue;
      if (key === 'q0' || key === 'mask') {
        const len = key === 'q0' ? n : 6, from = key === 'q0' ? ptr : ptr + 8 * n;
        if (measure(v, len) < 0 || copyIn(v, 0, len, from) < 0) return quickRefused();
        bits |= key === 'q0' ? QUICK_Q0 : QUICK_MASK;
      } else if (key === 'maxRestarts' && Number.isSafeInteger(v) && v >= 0) {
        view()[at + n + 6] = v;
        bits |= QUICK_RESTARTS;
      } else if (key === 'timeBudgetMs' && Number.isFinite(v)) {
        view()[at + n + 7] = v;
        bits |= QUICK_BUDGET;
      } else {
        return 0;
      }
    }
    return bits;
  } catch (e) {
    return quickRefused();
  }
}

function quickRefused() {
  problem = '';
  return 0;
}

/**
 * A plain copy of a plain object (a description, options, parameters): own enumerable data only,
 * typed arrays as Arrays, functions left out, NaN and infinities as the strings "NaN",
 * "Infinity", "-Infinity" (JSON has no word for them). The copy is ours, so the
 * Rust side reads it without running caller code. Arrays longer than `maxItems`, more than
 * `maxValues` values in all, nesting deeper than `maxDepth`, cycles and BigInts are refused.
 * undefined (problem set) if the value cannot be copied.
 */
export function plainCopy(value, maxItems, maxValues, maxDepth) {
  try {
    const budget = { values: maxValues };
    return copyValue(value, '', 0, maxItems, budget, maxDepth, []);
  } catch (e) {
    problem = e instanceof CopyProblem ? e.words : describeError(e);
    return undefined;
  }
}

class CopyProblem {
  constructor(words) {
    this.words = words;
  }
}

function at(path) {
  return path === '' ? '' : ` at ${path}`;
}

function copyValue(v, path, depth, maxItems, budget, maxDepth, open) {
  if (--budget.values < 0) throw new CopyProblem('holds too many values to read');
  switch (typeof v) {
    // non-finite numbers as words, so that readers say "got the string NaN" instead of taking
    // JSON's null for a value left out
    case 'number': return Number.isFinite(v) ? v : String(v);
    case 'string': case 'boolean': case 'undefined': return v;
    case 'bigint': throw new CopyProblem(`holds a BigInt${at(path)} (use numbers)`);
    case 'symbol': throw new CopyProblem(`holds a Symbol${at(path)}`);
    case 'function': return undefined;
    default: break;
  }
  if (v === null) return null;
  if (depth >= maxDepth) throw new CopyProblem(`is nested more than ${maxDepth} levels deep${at(path)}`);
  if (open.includes(v)) throw new CopyProblem(`refers to itself${at(path)} (a cycle): it must be plain data`);
  if (ArrayBuffer.isView(v)) {
    const name = typedArrayName(v);
    if (name === 'BigInt64Array' || name === 'BigUint64Array') throw new CopyProblem(`holds a ${name}${at(path)} (use numbers)`);
    if (name === 'DataView') throw new CopyProblem(`holds a DataView${at(path)} (use an array of numbers)`);
    const n = typedLength.call(v);
    if (n > maxItems) throw new CopyProblem(`has an array of ${n} numbers${at(path)}; at most ${maxItems}`);
    budget.values -= n;
    // non-finite elements as words too (a typed array holds numbers only)
    return Array.from(v, (x) => (Number.isFinite(x) ? x : String(x)));
  }
  open.push(v);
  let out;
  if (Array.isArray(v)) {
    const n = v.length;
    if (n > maxItems) throw new CopyProblem(`has an array of ${n} items${at(path)}; at most ${maxItems}`);
    out = new Array(n);
    for (let i = 0; i < n; i++) out[i] = copyValue(v[i], `${path}[${i}]`, depth + 1, maxItems, budget, maxDepth, open);
  } else {
    out = {};
    for (const key of Object.keys(v)) {
      const x = copyValue(v[key], path === '' ? key : `${path}.${key}`, depth + 1, maxItems, budget, maxDepth, open);
      if (x !== undefined) out[key] = x;
    }
  }
  open.pop();
  return out;
}

// Result objects of inverse kinematics, built here rather than by serde-wasm-bindgen, which sets
// each field through Reflect.set with a key string made per call (about 1.5 us per ikine report,
// and most of ikineAll's time from JS). Their shapes are IkReport and IkSolution in the generated
// armature.d.ts (src/binding/ik.rs declares them); tests/node/ik.test.cjs checks the two agree.
// Status and method names arrive once, from the Rust enums, and are then passed as indices.
let ikStatuses = [];
let ikMethods = [];

/** The names of IkStatus's and IkMethod's variants, in declaration order (once per module). */
export function setIkNames(statuses, methods) {
  ikStatuses = statuses;
  ikMethods = methods;
}

/**
 * A number as Rust's `{:.1e}` writes it: one decimal, the exponent without a plus sign
 * ("1.2e-11", "3.0e0"). toExponential rounds the exact binary value as Rust does, except that an
 * exact tie goes up here and to even there (no residual below 1 is an exact decimal tie).
 */
function sci1(x) {
  return x.toExponential(1).replace('e+', 'e');
}

/**
 * The reason of a successful solve, in the words of reached_reason (src/ik/numeric.rs), written
 * here from the residual: formatting the two numbers in wasm and decoding the string was about 4%
 * of a solve. (A success with damped steps comes with its reason from the core.)
 */
function reachedReason(position, orientation) {
  return `reached the target: position error ${sci1(position)}, orientation error ${sci1(orientation)} rad`;
}

/**
 * An ikine report: q is a fresh Float64Array of the `n` numbers at `ptr`; `reason` undefined for a
 * success whose words are written here.
 */
export function ikReport(ptr, n, success, status, iterations, restarts, position, orientation, reason, method, branch) {
  return {
    q: copyOut(ptr, n),
    success,
    status: ikStatuses[status],
    iterations,
    restarts,
    residual: { position, orientation },
    reason: reason ?? reachedReason(position, orientation),
    method: ikMethods[method],
    branch: branch ?? null,
  };
}

/**
 * ikineAll's solutions: `count` of `dof` numbers back to back at `ptr`, each a fresh
 * Float64Array; `branches` their labels joined by newlines; `within[i]` 1 if solution i is within
 * the joint limits.
 */
export function ikSolutions(ptr, count, dof, branches, within) {
  const labels = count === 0 ? [] : branches.split('\n');
  const out = new Array(count);
  // one look at the memory's buffer for all of them (each copyOut would look again)
  const h = view(), at = ptr / 8;
  for (let i = 0; i < count; i++) {
    const from = at + dof * i;
    out[i] = { q: f64Slice.call(h, from, from + dof), branch: labels[i], withinLimits: within[i] === 1 };
  }
  return out;
}
