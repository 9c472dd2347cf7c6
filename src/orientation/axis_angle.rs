//! Axis-angle (Rodrigues), rotation vectors, and the exponential and logarithm of so(3).
//!
//! Axis-angle is `[x, y, z, angle]` with a unit axis and angle in `[0, pi]`; a rotation vector is
//! `angle * axis`. Both directions are computed through the unit quaternion, which keeps full
//! precision near 0 (where the skew part of R vanishes) and near pi (where `1 + trace` vanishes).

use crate::error::{Error, Result};
use crate::orientation::quaternion::rotation_to_quaternion;
use nalgebra::{Matrix3, Rotation3, Unit, UnitQuaternion, Vector3};

/// The rotation by `angle` about `axis` (any non-zero length; normalised here).
pub fn axis_angle_to_rotation(axis: &Vector3<f64>, angle: f64) -> Result<Rotation3<f64>> {
    let n = axis.norm();
    if n.is_nan() || n <= 1e-12 || !n.is_finite() {
        return Err(Error::new(
            "axis",
            "the rotation axis must be a non-zero finite vector",
        ));
    }
    if !angle.is_finite() {
        return Err(Error::new("angle", "must be a finite number"));
    }
    Ok(Rotation3::from_axis_angle(
        &Unit::new_unchecked(axis / n),
        angle,
    ))
}

/// `(unit axis, angle)` with angle in `[0, pi]`. The identity returns axis `[0, 0, 1]`, angle 0.
/// At exactly pi, axis and its negative are the same rotation; the one whose first non-zero
/// component is positive is returned.
pub fn rotation_to_axis_angle(r: &Rotation3<f64>) -> (Vector3<f64>, f64) {
    let q = rotation_to_quaternion(r);
    let v = q.imag();
    let s = v.norm();
    if s < 1e-300 {
        return (Vector3::z(), 0.0);
    }
    (v / s, 2.0 * s.atan2(q.w))
}

/// The skew-symmetric matrix `[w]x` with `[w]x v = w x v` (the hat map of so(3)).
pub fn skew(w: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -w.z, w.y, w.z, 0.0, -w.x, -w.y, w.x, 0.0)
}

/// The vector of a skew-symmetric matrix (the vee map; the symmetric part is ignored).
pub fn unskew(m: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(
        m[(2, 1)] - m[(1, 2)],
        m[(0, 2)] - m[(2, 0)],
        m[(1, 0)] - m[(0, 1)],
    ) * 0.5
}

/// `exp([w]x)`: the rotation whose rotation vector is `w` (Rodrigues' formula, the lecture's
/// series `I + theta w^ + theta^2/2! w^2 + ...` summed in closed form).
pub fn exp_so3(w: &Vector3<f64>) -> Rotation3<f64> {
    UnitQuaternion::from_scaled_axis(*w).to_rotation_matrix()
}

/// `log(R)`: the rotation vector (`angle * axis`, angle in `[0, pi]`).
pub fn log_so3(r: &Rotation3<f64>) -> Vector3<f64> {
    let (axis, angle) = rotation_to_axis_angle(r);
    axis * angle
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::orientation::{rot_x, rot_z};
    use std::f64::consts::PI;

    #[test]
    fn rodrigues_matches_the_series_definition() {
        let w = Vector3::new(0.3, -0.4, 0.8);
        // sum the exponential series directly
        let k = skew(&w);
        let (mut term, mut sum) = (Matrix3::identity(), Matrix3::identity());
        for n in 1..30 {
            term = term * k / n as f64;
            sum += term;
        }
        assert!((exp_so3(&w).matrix() - sum).abs().max() < 1e-14);
    }

    #[test]
    fn log_inverts_exp_near_zero_mid_and_near_pi() {
        for angle in [0.0, 1e-12, 1e-7, 0.5, 2.0, PI - 1e-7, PI - 1e-12] {
            let axis = Vector3::new(0.2, 0.9, -0.4).normalize();
            let r = axis_angle_to_rotation(&axis, angle).unwrap();
            let (a2, t2) = rotation_to_axis_angle(&r);
            assert!((t2 - angle).abs() < 1e-12, "{angle} -> {t2}");
            if angle > 1e-10 {
                assert!(
                    (a2 - axis).norm() < 1e-8 || (PI - angle < 1e-6 && (a2 + axis).norm() < 1e-8),
                    "{angle}"
                );
            }
            let back = exp_so3(&log_so3(&r));
            assert!((back.matrix() - r.matrix()).abs().max() < 1e-14);
        }
    }

    #[test]
    fn axis_angle_of_elementary_rotations() {
        let (a, t) = rotation_to_axis_angle(&rot_z(-0.5));
        assert!((a - Vector3::new(0., 0., -1.)).norm() < 1e-15 && (t - 0.5).abs() < 1e-15);
        let (a, t) = rotation_to_axis_angle(&rot_x(PI));
        assert!((a - Vector3::x()).norm() < 1e-15 && (t - PI).abs() < 1e-15);
        assert!(axis_angle_to_rotation(&Vector3::zeros(), 1.0).is_err());
    }

    #[test]
    fn skew_and_unskew_are_inverse_and_give_the_cross_product() {
        let (w, v) = (Vector3::new(1., 2., 3.), Vector3::new(-0.5, 0.25, 2.));
        assert!((skew(&w) * v - w.cross(&v)).norm() < 1e-15);
        assert_eq!(unskew(&skew(&w)), w);
    }
}
