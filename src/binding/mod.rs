//! The JS binding (wasm-bindgen). It only converts: JS values in, a core call, JS values out,
//! errors mapped to JS `Error`s whose message names the argument. No mathematics lives here.
//!
//! - Matrices go out as `Float64Array`, column-major (3x3 -> 9, 4x4 -> 16, 6xn -> 6n).
//! - Vectors and matrices come in as any array-like of numbers (Array or typed array); a matrix may
//!   also be nested rows (`[[r11, r12, r13], ...]`).
//! - Descriptions, options and reports cross as plain objects (serde-wasm-bindgen).

#[cfg(feature = "extras")]
pub mod extras;
pub mod ik;
pub mod input;
pub mod orientation;
pub mod robot;
pub mod transform;

use wasm_bindgen::JsError;

#[wasm_bindgen::prelude::wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &'static str = r#"
/** A 3x3 matrix: 9 numbers column-major, or 3 nested rows. */
export type Matrix3Like = ArrayLike<number> | ArrayLike<number>[];
/** A 4x4 matrix: 16 numbers column-major, or 4 nested rows. */
export type Matrix4Like = ArrayLike<number> | ArrayLike<number>[];
/** A 3x3 (plane) or 4x4 (space) homogeneous matrix, flat column-major or nested rows. */
export type MatrixLike = ArrayLike<number> | ArrayLike<number>[];
/** One DH row. Standard: A = Rz(theta) Tz(d) Tx(a) Rx(alpha). Modified: a, alpha are a_{i-1}, alpha_{i-1} and A = Rx(alpha) Tx(a) Rz(theta) Tz(d). R: theta += q; P: d += q. Radians and metres. */
export interface LinkDescription { joint?: "R" | "P"; a?: number; alpha?: number; d?: number; theta?: number; qlim?: [number, number]; }
/** A robot description (CONVENTIONS.md); round-trips through `new Robot(d).description()`. */
export interface RobotDescription { name?: string; convention: "standard" | "modified"; links: LinkDescription[]; base?: Matrix4Like; tool?: Matrix4Like; configurations?: Record<string, number[]>; source?: string; }
"#;

/// A core error as a JS `Error` (message `"arg: what is wrong"`).
pub(crate) fn js_error(e: crate::error::Error) -> JsError {
    JsError::new(&e.to_string())
}

// Two tiny JS helpers that cross the boundary once per array instead of several times.
//
// Results up to 128 numbers are handed out as views into a shared 16 KiB ArrayBuffer pool, the
// way Node's Buffer pools small allocations: V8 allocates a typed array over 64 bytes outside its
// heap, which costs ~0.6-0.9 us here, more than a whole Puma fkine. Each result is its own
// non-overlapping view (writing to one never changes another); only `result.buffer` is shared,
// so code that needs an own ArrayBuffer should call `result.slice()`.
#[wasm_bindgen::prelude::wasm_bindgen(inline_js = "
const POOL_BYTES = 16384;
let pool = null, used = POOL_BYTES, heap = null;
let memory = null;
export function armatureSetMemory(m) { memory = m; }
export function armatureCopyOut(ptr, len) {
  if (heap === null || heap.buffer !== memory.buffer) heap = new Float64Array(memory.buffer);
  const at = ptr / 8;
  if (len > 128) return heap.slice(at, at + len);
  if (used + 8 * len > POOL_BYTES) { pool = new ArrayBuffer(POOL_BYTES); used = 0; }
  const out = new Float64Array(pool, used, len);
  used += 8 * len;
  for (let i = 0; i < len; i++) out[i] = heap[at + i];
  return out;
}
export function armaturePlain(v) {
  if (ArrayBuffer.isView(v)) return Array.from(v);
  if (Array.isArray(v)) return v.map(armaturePlain);
  if (v !== null && typeof v === 'object') {
    const o = {};
    for (const k of Object.keys(v)) o[k] = armaturePlain(v[k]);
    return o;
  }
  return v;
}
export function armatureReadInto(src, ptr, len) {
  // -1 for anything but an array-like of exactly len numbers (the caller then words the error)
  if (src === null || typeof src !== 'object' || src.length !== len) return -1;
  if (!ArrayBuffer.isView(src)) {
    for (let i = 0; i < len; i++) if (typeof src[i] !== 'number') return -1;
  }
  if (heap === null || heap.buffer !== memory.buffer) heap = new Float64Array(memory.buffer);
  const at = ptr / 8;
  for (let i = 0; i < len; i++) heap[at + i] = src[i];
  return len;
}
")]
extern "C" {
    #[wasm_bindgen::prelude::wasm_bindgen(js_name = armatureSetMemory)]
    fn set_memory(memory: &wasm_bindgen::JsValue);
    #[wasm_bindgen::prelude::wasm_bindgen(js_name = armatureCopyOut)]
    fn copy_out_raw(ptr: *const f64, len: usize) -> js_sys::Float64Array;
    #[wasm_bindgen::prelude::wasm_bindgen(js_name = armaturePlain)]
    fn plain(v: &wasm_bindgen::JsValue) -> wasm_bindgen::JsValue;
    #[wasm_bindgen::prelude::wasm_bindgen(js_name = armatureReadInto)]
    fn read_into_raw(src: &wasm_bindgen::JsValue, ptr: *mut f64, len: usize) -> i32;
}

/// Hands the JS helpers the wasm memory once (the Memory object stays the same when memory grows;
/// only its buffer changes, which the helpers check).
fn memory_ready() {
    use std::sync::atomic::{AtomicBool, Ordering};
    static READY: AtomicBool = AtomicBool::new(false);
    if !READY.load(Ordering::Relaxed) {
        set_memory(&wasm_bindgen::memory());
        READY.store(true, Ordering::Relaxed);
    }
}

/// A JS object (a description, parameters, a routing) as a JSON value, with typed arrays read as
/// arrays (the contract accepts any array-like of numbers). NaN and infinities become `null`,
/// which the readers refuse as "not a finite number". The error names `arg`.
pub(crate) fn json_value(arg: &str, v: &wasm_bindgen::JsValue) -> Result<serde_json::Value, crate::error::Error> {
    serde_wasm_bindgen::from_value(plain(v)).map_err(|e| crate::error::Error::new(arg, format!("is not plain JSON-like data: {e}")))
}

/// A `Float64Array` copy of `values`.
pub(crate) fn f64_array(values: &[f64]) -> js_sys::Float64Array {
    memory_ready();
    copy_out_raw(values.as_ptr(), values.len())
}

/// Reads exactly `dst.len()` numbers from a JS array-like into `dst`, in one call into JS. False
/// if `src` is not an array-like of that many numbers: the caller then words the error with the
/// slower, precise reader ([`input::numbers`]). Finiteness is the caller's check too.
pub(crate) fn read_numbers_into(src: &wasm_bindgen::JsValue, dst: &mut [f64]) -> bool {
    memory_ready();
    read_into_raw(src, dst.as_mut_ptr(), dst.len()) == dst.len() as i32
}

/// A serialisable value as a plain JS object (maps become objects, not `Map`s).
pub(crate) fn to_js<T: serde::Serialize + ?Sized>(value: &T) -> Result<wasm_bindgen::JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&format!("internal: could not convert the result to JS: {e}")))
}
