//! The JS binding (wasm-bindgen). It only converts: JS values in, a core call, JS values out,
//! errors mapped to JS `Error`s whose message names the argument. No mathematics lives here.
//!
//! - Matrices go out as `Float64Array`, column-major (3x3 -> 9, 4x4 -> 16, 6xn -> 6n).
//! - Vectors and matrices come in as any array-like of numbers (Array or typed array); a matrix may
//!   also be nested rows (`[[r11, r12, r13], ...]`).
//! - Descriptions, options and reports cross as plain objects (serde-wasm-bindgen).

pub mod extras;
pub mod ik;
pub mod input;
pub mod orientation;
pub mod render;
pub mod robot;
pub mod transform;

use wasm_bindgen::JsError;

/// A core error as a JS `Error` (message `"arg: what is wrong"`).
pub(crate) fn js_error(e: crate::error::Error) -> JsError {
    JsError::new(&e.to_string())
}

/// A `Float64Array` copy of `values`.
pub(crate) fn f64_array(values: &[f64]) -> js_sys::Float64Array {
    js_sys::Float64Array::from(values)
}

/// A serialisable value as a plain JS object (maps become objects, not `Map`s).
pub(crate) fn to_js<T: serde::Serialize + ?Sized>(value: &T) -> Result<wasm_bindgen::JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&format!("internal: could not convert the result to JS: {e}")))
}
