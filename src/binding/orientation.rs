//! JS functions for orientation: rotation matrices, Euler / fixed angles, roll-pitch-yaw,
//! quaternions `[w, x, y, z]`, axis-angle, direction cosines, so(3).

use super::input::float64_array;
use super::input::{matrix3, number, numbers_n, optional_string, rotation, string, vector3};
use super::{js_error, to_js};
use crate::orientation as o;
use js_sys::Float64Array;
use nalgebra::{Rotation3, UnitQuaternion};
use wasm_bindgen::prelude::*;

fn rot_out(r: &Rotation3<f64>) -> Float64Array {
    float64_array(r.matrix().as_slice())
}

/// The optional roll-pitch-yaw `order` (default `"zyx"`).
fn rpy_order(order: Option<JsValue>) -> Result<o::RpyOrder, JsError> {
    let order = optional_string("order", &order.unwrap_or_default()).map_err(js_error)?;
    o::RpyOrder::parse(order.as_deref().unwrap_or("zyx")).map_err(js_error)
}

fn quat_out(q: &UnitQuaternion<f64>) -> Float64Array {
    float64_array(&o::quaternion_to_array(o::canonical(q).quaternion()))
}

fn quat_in(arg: &str, q: &JsValue) -> Result<nalgebra::Quaternion<f64>, JsError> {
    let v = numbers_n(arg, q, 4).map_err(js_error)?;
    Ok(nalgebra::Quaternion::new(v[0], v[1], v[2], v[3]))
}

fn unit_in(arg: &str, q: &JsValue) -> Result<UnitQuaternion<f64>, JsError> {
    o::unit_quaternion(arg, &quat_in(arg, q)?, true).map_err(js_error)
}

/// The rotation matrix (9 numbers, column-major) for Euler / fixed angles. `seq`: three letters
/// from x/y/z, UPPER = intrinsic (moving axes), lower = extrinsic (fixed axes); `angles[i]` (radians)
/// is about `seq[i]`. `eulerToMatrix("ZYX", [a, b, c]) = Rz(a) Ry(b) Rx(c) = eulerToMatrix("xyz", [c, b, a])`.
#[wasm_bindgen(js_name = eulerToMatrix)]
pub fn euler_to_matrix(
    #[wasm_bindgen(unchecked_param_type = "string")] seq: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] angles: JsValue,
) -> Result<Float64Array, JsError> {
    let s = o::EulerSequence::parse(&string("seq", &seq).map_err(js_error)?).map_err(js_error)?;
    let a = numbers_n("angles", &angles, 3).map_err(js_error)?;
    Ok(rot_out(&o::euler_to_rotation(s, [a[0], a[1], a[2]])))
}

/// Euler / fixed angles (radians) of rotation `R` (9 numbers column-major or nested rows) in
/// sequence `seq`: first and third in (-pi, pi], second in [-pi/2, pi/2] (Tait-Bryan) or [0, pi]
/// (proper Euler). At gimbal lock the third is 0 (see `matrixToEulerInfo` for the flag).
#[wasm_bindgen(js_name = matrixToEuler)]
pub fn matrix_to_euler(
    #[wasm_bindgen(unchecked_param_type = "string")] seq: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Matrix3Like")] r: JsValue,
) -> Result<Float64Array, JsError> {
    let s = o::EulerSequence::parse(&string("seq", &seq).map_err(js_error)?).map_err(js_error)?;
    let r = rotation("R", &r).map_err(js_error)?;
    Ok(float64_array(&o::rotation_to_euler(s, &r).angles))
}

/// Like `matrixToEuler` but returns `{ angles: Float64Array [a, b, c], gimbalLock: boolean }`: at gimbal lock
/// only the sum (or difference) of the first and third angle is determined.
#[wasm_bindgen(
    js_name = matrixToEulerInfo,
    unchecked_return_type = "{ angles: Float64Array; gimbalLock: boolean }"
)]
pub fn matrix_to_euler_info(
    #[wasm_bindgen(unchecked_param_type = "string")] seq: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Matrix3Like")] r: JsValue,
) -> Result<JsValue, JsError> {
    let s = o::EulerSequence::parse(&string("seq", &seq).map_err(js_error)?).map_err(js_error)?;
    let r = rotation("R", &r).map_err(js_error)?;
    let e = o::rotation_to_euler(s, &r);
    #[derive(serde::Serialize)]
    #[serde(rename_all = "camelCase")]
    struct Info {
        angles: super::robot::Vector,
        gimbal_lock: bool,
    }
    to_js(&Info {
        angles: super::robot::Vector::new(&e.angles),
        gimbal_lock: e.gimbal_lock,
    })
}

/// Roll-pitch-yaw `[roll, pitch, yaw]` (radians) to a rotation, in spatialmath's named orders:
/// `"zyx"` (vehicle: Rz(yaw) Ry(pitch) Rx(roll)), `"xyz"` (arm: Rx(yaw) Ry(pitch) Rz(roll)),
/// `"yxz"` (camera: Ry(yaw) Rx(pitch) Rz(roll)).
#[wasm_bindgen(js_name = rpyToMatrix)]
pub fn rpy_to_matrix(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] rpy: JsValue,
    #[wasm_bindgen(
        unchecked_optional_param_type = r#""zyx" | "xyz" | "yxz" | "vehicle" | "arm" | "camera""#
    )]
    order: Option<JsValue>,
) -> Result<Float64Array, JsError> {
    let ord = rpy_order(order)?;
    let a = numbers_n("rpy", &rpy, 3).map_err(js_error)?;
    Ok(rot_out(&o::rpy_to_rotation(ord, [a[0], a[1], a[2]])))
}

/// `[roll, pitch, yaw]` of a rotation in the named order (default `"zyx"`).
#[wasm_bindgen(js_name = matrixToRpy)]
pub fn matrix_to_rpy(
    #[wasm_bindgen(unchecked_param_type = "Matrix3Like")] r: JsValue,
    #[wasm_bindgen(
        unchecked_optional_param_type = r#""zyx" | "xyz" | "yxz" | "vehicle" | "arm" | "camera""#
    )]
    order: Option<JsValue>,
) -> Result<Float64Array, JsError> {
    let ord = rpy_order(order)?;
    let r = rotation("R", &r).map_err(js_error)?;
    Ok(float64_array(&o::rotation_to_rpy(ord, &r).angles))
}

/// Rotation about x by `theta` radians (9 numbers, column-major).
#[wasm_bindgen(js_name = rotX)]
pub fn rot_x(
    #[wasm_bindgen(unchecked_param_type = "number")] theta: JsValue,
) -> Result<Float64Array, JsError> {
    Ok(rot_out(&o::rot_x(
        number("theta", &theta).map_err(js_error)?,
    )))
}

/// Rotation about y by `theta` radians.
#[wasm_bindgen(js_name = rotY)]
pub fn rot_y(
    #[wasm_bindgen(unchecked_param_type = "number")] theta: JsValue,
) -> Result<Float64Array, JsError> {
    Ok(rot_out(&o::rot_y(
        number("theta", &theta).map_err(js_error)?,
    )))
}

/// Rotation about z by `theta` radians.
#[wasm_bindgen(js_name = rotZ)]
pub fn rot_z(
    #[wasm_bindgen(unchecked_param_type = "number")] theta: JsValue,
) -> Result<Float64Array, JsError> {
    Ok(rot_out(&o::rot_z(
        number("theta", &theta).map_err(js_error)?,
    )))
}

/// True if `R` is a rotation: orthonormal with det +1 within 1e-6 (entrywise on R R^T - I).
#[wasm_bindgen(js_name = isRotation)]
pub fn is_rotation(#[wasm_bindgen(unchecked_param_type = "Matrix3Like")] r: JsValue) -> bool {
    matrix3("R", &r)
        .ok()
        .is_some_and(|m| o::check_rotation("R", &m).is_ok())
}

/// The rotation nearest to a 3x3 matrix (SVD projection): repairs round-off drift.
#[wasm_bindgen(js_name = nearestRotation)]
pub fn nearest_rotation(
    #[wasm_bindgen(unchecked_param_type = "MatrixLike")] m: JsValue,
) -> Result<Float64Array, JsError> {
    let m = matrix3("R", &m).map_err(js_error)?;
    Ok(rot_out(&o::nearest_rotation(&m).map_err(js_error)?))
}

/// The Robotics Toolbox's `trnorm`: re-orthonormalise keeping the approach (third) axis.
#[wasm_bindgen(js_name = normalizeRotation)]
pub fn normalize_rotation(
    #[wasm_bindgen(unchecked_param_type = "MatrixLike")] m: JsValue,
) -> Result<Float64Array, JsError> {
    let m = matrix3("R", &m).map_err(js_error)?;
    Ok(rot_out(&o::normalize_keep_approach(&m).map_err(js_error)?))
}

/// `A_B R` from direction cosines: `aAxes` and `bAxes` are each three axis vectors (x, y, z of a
/// frame) in a common reference; entry (i, j) = b_j . a_i. Both sets must be right-handed orthonormal.
#[wasm_bindgen(js_name = directionCosineMatrix)]
pub fn direction_cosine_matrix(
    #[wasm_bindgen(unchecked_param_type = "Matrix3Like", js_name = "aAxes")] a_axes: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Matrix3Like", js_name = "bAxes")] b_axes: JsValue,
) -> Result<Float64Array, JsError> {
    let read = |arg: &str, v: &JsValue| -> Result<[nalgebra::Vector3<f64>; 3], JsError> {
        let m = matrix3(arg, v).map_err(js_error)?;
        // nested rows here are the three axis vectors, so take rows
        let t = m.transpose();
        Ok([0, 1, 2].map(|i| t.column(i).into_owned()))
    };
    let (a, b) = (read("aAxes", &a_axes)?, read("bAxes", &b_axes)?);
    let r = o::rotation_from_direction_cosines(&a, &b).map_err(|mut e| {
        e.arg = if e.arg == "a_axes" {
            "aAxes".into()
        } else {
            "bAxes".into()
        };
        js_error(e)
    })?;
    Ok(rot_out(&r))
}

/// The rotation matrix of quaternion `q = [w, x, y, z]` (must be unit within 1e-6).
#[wasm_bindgen(js_name = quaternionToMatrix)]
pub fn quaternion_to_matrix(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
) -> Result<Float64Array, JsError> {
    Ok(rot_out(&o::quaternion_to_rotation(&unit_in("q", &q)?)))
}

/// The unit quaternion `[w, x, y, z]` (w >= 0) of rotation `R`.
#[wasm_bindgen(js_name = matrixToQuaternion)]
pub fn matrix_to_quaternion(
    #[wasm_bindgen(unchecked_param_type = "Matrix3Like")] r: JsValue,
) -> Result<Float64Array, JsError> {
    let r = rotation("R", &r).map_err(js_error)?;
    Ok(quat_out(&o::rotation_to_quaternion(&r)))
}

/// Hamilton product `a b` of `[w, x, y, z]` quaternions (any norm): `R(a b) = R(a) R(b)`.
#[wasm_bindgen(js_name = quaternionMultiply)]
pub fn quaternion_multiply(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] a: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] b: JsValue,
) -> Result<Float64Array, JsError> {
    let p = o::quaternion_multiply(&quat_in("a", &a)?, &quat_in("b", &b)?);
    Ok(float64_array(&o::quaternion_to_array(&p)))
}

/// Conjugate `[w, -x, -y, -z]`.
#[wasm_bindgen(js_name = quaternionConjugate)]
pub fn quaternion_conjugate(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
) -> Result<Float64Array, JsError> {
    Ok(float64_array(&o::quaternion_to_array(
        &o::quaternion_conjugate(&quat_in("q", &q)?),
    )))
}

/// Inverse `q* / |q|^2` (error for the zero quaternion).
#[wasm_bindgen(js_name = quaternionInverse)]
pub fn quaternion_inverse(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
) -> Result<Float64Array, JsError> {
    let inv = o::quaternion_inverse(&quat_in("q", &q)?).map_err(js_error)?;
    Ok(float64_array(&o::quaternion_to_array(&inv)))
}

/// Euclidean norm of `[w, x, y, z]`.
#[wasm_bindgen(js_name = quaternionNorm)]
pub fn quaternion_norm(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
) -> Result<f64, JsError> {
    Ok(quat_in("q", &q)?.norm())
}

/// `q / |q|`, canonical (w >= 0); error for the zero quaternion.
#[wasm_bindgen(js_name = quaternionNormalize)]
pub fn quaternion_normalize(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
) -> Result<Float64Array, JsError> {
    let u = o::unit_quaternion("q", &quat_in("q", &q)?, false).map_err(js_error)?;
    Ok(quat_out(&u))
}

/// Vector `p` rotated by unit quaternion `q` as `q (0, p) q*`.
#[wasm_bindgen(js_name = quaternionRotate)]
pub fn quaternion_rotate(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] p: JsValue,
) -> Result<Float64Array, JsError> {
    let u = unit_in("q", &q)?;
    let p = vector3("p", &p).map_err(js_error)?;
    Ok(float64_array(o::quaternion_rotate(&u, &p).as_slice()))
}

/// Spherical linear interpolation from unit `a` (t = 0) to `b` (t = 1), shorter arc; safe at 180 deg.
#[wasm_bindgen(js_name = quaternionSlerp)]
pub fn quaternion_slerp(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] a: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] b: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] t: JsValue,
) -> Result<Float64Array, JsError> {
    let t = number("t", &t).map_err(js_error)?;
    Ok(quat_out(&o::slerp(
        &unit_in("a", &a)?,
        &unit_in("b", &b)?,
        t,
    )))
}

/// Rotation by `angle` radians about `axis` (any non-zero length) (Rodrigues).
#[wasm_bindgen(js_name = axisAngleToMatrix)]
pub fn axis_angle_to_matrix(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] axis: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] angle: JsValue,
) -> Result<Float64Array, JsError> {
    let ax = vector3("axis", &axis).map_err(js_error)?;
    let angle = number("angle", &angle).map_err(js_error)?;
    Ok(rot_out(
        &o::axis_angle_to_rotation(&ax, angle).map_err(js_error)?,
    ))
}

/// `[x, y, z, angle]` of a rotation: unit axis, angle in [0, pi] (identity: axis [0, 0, 1]).
#[wasm_bindgen(js_name = matrixToAxisAngle)]
pub fn matrix_to_axis_angle(
    #[wasm_bindgen(unchecked_param_type = "Matrix3Like")] r: JsValue,
) -> Result<Float64Array, JsError> {
    let r = rotation("R", &r).map_err(js_error)?;
    let (a, t) = o::rotation_to_axis_angle(&r);
    Ok(float64_array(&[a.x, a.y, a.z, t]))
}

/// `exp([w]x)`: the rotation of rotation vector `w` (angle * axis), 9 numbers column-major.
#[wasm_bindgen(js_name = expSO3)]
pub fn exp_so3(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] w: JsValue,
) -> Result<Float64Array, JsError> {
    Ok(rot_out(&o::exp_so3(&vector3("w", &w).map_err(js_error)?)))
}

/// `log(R)`: the rotation vector (angle * axis, angle in [0, pi]).
#[wasm_bindgen(js_name = logSO3)]
pub fn log_so3(
    #[wasm_bindgen(unchecked_param_type = "Matrix3Like")] r: JsValue,
) -> Result<Float64Array, JsError> {
    let r = rotation("R", &r).map_err(js_error)?;
    Ok(float64_array(o::log_so3(&r).as_slice()))
}

/// The skew-symmetric matrix `[w]x` (9 numbers column-major): `[w]x v = w x v`.
#[wasm_bindgen]
pub fn skew(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] w: JsValue,
) -> Result<Float64Array, JsError> {
    Ok(float64_array(
        o::skew(&vector3("w", &w).map_err(js_error)?).as_slice(),
    ))
}

/// All 24 Euler sequences (12 intrinsic UPPER, 12 extrinsic lower).
#[wasm_bindgen(js_name = eulerSequences)]
pub fn euler_sequences() -> Vec<String> {
    o::all_sequences()
}
