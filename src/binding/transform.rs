//! JS functions for rigid transforms (4x4 column-major), twists `[vx, vy, vz, wx, wy, wz]`,
//! screws and the transformation groups.

use super::input::float64_array;
use super::input::{
    items, matrix3, matrix4, number, numbers, numbers_n, optional_number, rigid, rotation, vector3,
};
use super::{js_error, to_js};
use crate::error::Error;
use crate::transform as t;
use js_sys::Float64Array;
use nalgebra::{DMatrix, Matrix4, Vector4, Vector6};
use wasm_bindgen::prelude::*;

fn m4_out(m: &Matrix4<f64>) -> Float64Array {
    float64_array(m.as_slice())
}

/// `exp` of twist `[vx, vy, vz, wx, wy, wz]` (linear first): a 4x4 rigid transform (16 numbers,
/// column-major). Modern Robotics' `MatrixExp6` takes `[w, v]`: swap the halves.
#[wasm_bindgen(js_name = expSE3)]
pub fn exp_se3(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] twist: JsValue,
) -> Result<Float64Array, JsError> {
    let x = numbers_n("twist", &twist, 6).map_err(js_error)?;
    Ok(m4_out(&t::exp_se3(&Vector6::from_column_slice(&x))))
}

/// `log` of a rigid transform: the twist `[v, w]` with `|w|` in [0, pi].
#[wasm_bindgen(js_name = logSE3)]
pub fn log_se3(
    #[wasm_bindgen(unchecked_param_type = "Matrix4Like")] m: JsValue,
) -> Result<Float64Array, JsError> {
    let m = rigid("T", &m).map_err(js_error)?;
    Ok(float64_array(t::log_se3(&m).as_slice()))
}

/// Inverse of a rigid transform by parts: `[[R^T, -R^T p], [0, 1]]`.
#[wasm_bindgen(js_name = transformInverse)]
pub fn transform_inverse(
    #[wasm_bindgen(unchecked_param_type = "Matrix4Like")] m: JsValue,
) -> Result<Float64Array, JsError> {
    let m = rigid("T", &m).map_err(js_error)?;
    Ok(m4_out(&t::transform_inverse(&m)))
}

/// `[[R, p], [0, 0, 0, 1]]` from a rotation `R` and a translation `p`.
#[wasm_bindgen(js_name = transformFromParts)]
pub fn transform_from_parts(
    #[wasm_bindgen(unchecked_param_type = "Matrix3Like")] r: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] p: JsValue,
) -> Result<Float64Array, JsError> {
    let r = rotation("R", &r).map_err(js_error)?;
    let p = vector3("p", &p).map_err(js_error)?;
    let mut m = r.to_homogeneous();
    m.fixed_view_mut::<3, 1>(0, 3).copy_from(&p);
    Ok(m4_out(&m))
}

/// The lecture's `Trans(u, v, w)`.
#[wasm_bindgen]
pub fn trans(
    #[wasm_bindgen(unchecked_param_type = "number")] u: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] v: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] w: JsValue,
) -> Result<Float64Array, JsError> {
    let (u, v, w) = (
        number("u", &u).map_err(js_error)?,
        number("v", &v).map_err(js_error)?,
        number("w", &w).map_err(js_error)?,
    );
    Ok(m4_out(&t::trans(u, v, w)))
}

/// `Rot_x(theta)` as a 4x4.
#[wasm_bindgen(js_name = trotX)]
pub fn trot_x(
    #[wasm_bindgen(unchecked_param_type = "number")] theta: JsValue,
) -> Result<Float64Array, JsError> {
    Ok(m4_out(&t::rot_x4(
        number("theta", &theta).map_err(js_error)?,
    )))
}

/// `Rot_y(theta)` as a 4x4.
#[wasm_bindgen(js_name = trotY)]
pub fn trot_y(
    #[wasm_bindgen(unchecked_param_type = "number")] theta: JsValue,
) -> Result<Float64Array, JsError> {
    Ok(m4_out(&t::rot_y4(
        number("theta", &theta).map_err(js_error)?,
    )))
}

/// `Rot_z(theta)` as a 4x4.
#[wasm_bindgen(js_name = trotZ)]
pub fn trot_z(
    #[wasm_bindgen(unchecked_param_type = "number")] theta: JsValue,
) -> Result<Float64Array, JsError> {
    Ok(m4_out(&t::rot_z4(
        number("theta", &theta).map_err(js_error)?,
    )))
}

/// The product `T1 T2 ... Tn` of an array of rigid transforms.
#[wasm_bindgen]
pub fn compose(
    #[wasm_bindgen(unchecked_param_type = "Matrix4Like[]")] transforms: JsValue,
) -> Result<Float64Array, JsError> {
    let transforms = items("transforms", &transforms).map_err(js_error)?;
    let ms = transforms
        .iter()
        .enumerate()
        .map(|(i, v)| rigid(&format!("transforms[{i}]"), v))
        .collect::<Result<Vec<_>, Error>>()
        .map_err(js_error)?;
    Ok(m4_out(&t::compose(&ms)))
}

/// Point `p` (3 numbers, written in {B}) mapped by `T = A_B T` into {A}; or 4 numbers
/// `[rho x, rho y, rho z, rho]` in homogeneous coordinates, the scale divided out (rho = 0 refused).
#[wasm_bindgen(js_name = transformPoint)]
pub fn transform_point(
    #[wasm_bindgen(unchecked_param_type = "Matrix4Like")] m: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] p: JsValue,
) -> Result<Float64Array, JsError> {
    let m = matrix4("T", &m).map_err(js_error)?;
    let p = numbers("p", &p).map_err(js_error)?;
    let point = match p.len() {
        3 => t::transform_homogeneous_point(&m, &Vector4::new(p[0], p[1], p[2], 1.0)),
        4 => t::transform_homogeneous_point(&m, &Vector4::new(p[0], p[1], p[2], p[3])),
        n => Err(Error::new(
            "p",
            format!("a point is 3 numbers or 4 homogeneous ones, got {n}"),
        )),
    }
    .map_err(js_error)?;
    Ok(float64_array(point.as_slice()))
}

/// Free vector `v` (a direction) mapped by `T`: only the rotation acts.
#[wasm_bindgen(js_name = transformVector)]
pub fn transform_vector(
    #[wasm_bindgen(unchecked_param_type = "Matrix4Like")] m: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] v: JsValue,
) -> Result<Float64Array, JsError> {
    let m = rigid("T", &m).map_err(js_error)?;
    let v = vector3("v", &v).map_err(js_error)?;
    Ok(float64_array(t::transform_vector(&m, &v).as_slice()))
}

/// The screw (Chasles) of a rigid displacement: `{ axis, point, angle, translation, pitch }`
/// (`axis` and `point` Float64Arrays of 3)
/// (pitch is `Infinity` for a pure translation, serialised as `null`).
#[wasm_bindgen(
    unchecked_return_type = "{ axis: Float64Array; point: Float64Array; angle: number; translation: number; pitch: number | null }"
)]
pub fn screw(
    #[wasm_bindgen(unchecked_param_type = "Matrix4Like")] m: JsValue,
) -> Result<JsValue, JsError> {
    let m = rigid("T", &m).map_err(js_error)?;
    let s = t::screw_from_transform(&m).map_err(js_error)?;
    #[derive(serde::Serialize)]
    struct Out {
        axis: super::robot::Vector,
        point: super::robot::Vector,
        angle: f64,
        translation: f64,
        pitch: Option<f64>,
    }
    to_js(&Out {
        axis: super::robot::Vector::new(s.axis.as_slice()),
        point: super::robot::Vector::new(s.point.as_slice()),
        angle: s.angle,
        translation: s.translation,
        pitch: s.pitch.is_finite().then_some(s.pitch),
    })
}

/// Classifies a homogeneous 3x3 (plane) or 4x4 (space) matrix (column-major or nested rows) into
/// the projective / affine / similarity / Euclidean group:
/// `{ group, dimension, dof, scale, reflection, invariants }`.
#[wasm_bindgen(
    js_name = classifyTransform,
    unchecked_return_type = "{ group: \"projective\" | \"affine\" | \"similarity\" | \"euclidean\"; dimension: number; dof: number; scale: number | null; reflection: boolean; invariants: string[] }"
)]
pub fn classify_transform(
    #[wasm_bindgen(unchecked_param_type = "MatrixLike")] h: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "number")] tolerance: Option<JsValue>,
) -> Result<JsValue, JsError> {
    let tolerance = tolerance.unwrap_or_default();
    let flat = numbers("H", &h).ok();
    let m = match flat.as_ref().map(|f| f.len()) {
        Some(16) => DMatrix::from_column_slice(4, 4, flat.as_ref().unwrap()),
        Some(9) => DMatrix::from_column_slice(3, 3, flat.as_ref().unwrap()),
        _ => match matrix4("H", &h) {
            Ok(m4) => DMatrix::from_column_slice(4, 4, m4.as_slice()),
            Err(_) => {
                DMatrix::from_column_slice(3, 3, matrix3("H", &h).map_err(js_error)?.as_slice())
            }
        },
    };
    let tol = optional_number("tolerance", &tolerance)
        .map_err(js_error)?
        .unwrap_or(1e-9);
    to_js(&t::classify_transform(&m, tol).map_err(js_error)?)
}
