//! The JS binding (wasm-bindgen). It only converts: JS values in, a core call, JS values out,
//! errors mapped to JS `Error`s whose message names the argument. No mathematics lives here.
//!
//! - Matrices go out as `Float64Array`, column-major (3x3 -> 9, 4x4 -> 16, 6xn -> 6n). Every
//!   numeric result is a fresh `Float64Array` that owns its buffer, or, where the caller passes a
//!   target as the optional last argument (`fkine(q, out)`), that target filled and returned.
//! - Vectors and matrices come in as any array-like of numbers (Array or typed array); a matrix may
//!   also be nested rows (`[[r11, r12, r13], ...]`).
//! - Descriptions and options cross as JSON text (read in JS by [`input`]), results as plain
//!   objects (serde-wasm-bindgen), numeric vectors inside them as `Float64Array`s.
//!
//! Only [`input`] reads caller-supplied JS values, through `src/binding/js/boundary.js`, whose
//! functions never throw: a JS exception unwinding through wasm frames would leak wasm-bindgen's
//! shadow stack and leave the object borrowed. Methods take `&self` (shared borrows nest), so a
//! getter that calls back into the same object while its argument is read gets a correct answer.

#[cfg(feature = "extras")]
pub mod extras;
pub mod ik;
pub mod input;
#[cfg(feature = "extras")]
pub mod motion;
pub mod orientation;
pub mod robot;
pub mod robot_state;
pub mod transform;

use wasm_bindgen::prelude::*;
use wasm_bindgen::JsError;

#[wasm_bindgen(typescript_custom_section)]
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

/// A serialisable value as a plain JS object (maps become objects, not `Map`s). Numeric vectors
/// that should be `Float64Array`s are carried as `JsValue` fields with
/// `#[serde(with = "serde_wasm_bindgen::preserve")]`.
pub(crate) fn to_js<T: serde::Serialize + ?Sized>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| {
            JsError::new(&format!(
                "internal: could not convert the result to JS: {e}"
            ))
        })
}
