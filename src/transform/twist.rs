//! Twists, the exponential and logarithm of se(3), and the screw of a displacement (Chasles).
//!
//! A twist is `[v, w] = [vx, vy, vz, wx, wy, wz]` (linear first, the Robotics Toolbox's order;
//! Modern Robotics writes `[w, v]`). `exp([v, w])` is the displacement reached by moving along the
//! twist for unit time; with `|w| = theta` it rotates by `theta` about the axis `w / theta`.

use crate::error::{Error, Result};
use crate::orientation::{exp_so3, log_so3, skew};
use crate::transform::rigid::split;
use nalgebra::{Matrix3, Matrix4, Rotation3, Vector3, Vector6};

/// Below this rotation angle (radians) the series forms of the coefficients are used: the closed
/// forms lose digits to cancellation as the angle shrinks (truncation error here is below 1e-20).
const SMALL_ANGLE: f64 = 1e-2;

/// `V(w) = I + (1 - cos t)/t^2 [w] + (t - sin t)/t^3 [w]^2`, the map from `v` to the translation
/// of `exp([v, w])`.
fn left_jacobian(w: &Vector3<f64>) -> Matrix3<f64> {
    let t = w.norm();
    let k = skew(w);
    let t2 = t * t;
    let (b, c) = if t < SMALL_ANGLE {
        (
            0.5 - t2 / 24.0 + t2 * t2 / 720.0,
            1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0,
        )
    } else {
        // 1 - cos t written as 2 sin^2(t/2): no cancellation
        (2.0 * (0.5 * t).sin().powi(2) / t2, (t - t.sin()) / (t2 * t))
    };
    Matrix3::identity() + k * b + k * k * c
}

/// `exp` of a twist `[v, w]` as a 4x4 homogeneous transform.
pub fn exp_se3(twist: &Vector6<f64>) -> Matrix4<f64> {
    let v = Vector3::new(twist[0], twist[1], twist[2]);
    let w = Vector3::new(twist[3], twist[4], twist[5]);
    let r = exp_so3(&w);
    let p = left_jacobian(&w) * v;
    let mut m = r.to_homogeneous();
    m.fixed_view_mut::<3, 1>(0, 3).copy_from(&p);
    m
}

/// `log` of a rigid transform: the twist `[v, w]` with `|w|` in `[0, pi]` and `exp(log T) = T`.
pub fn log_se3(m: &Matrix4<f64>) -> Vector6<f64> {
    let (r, p) = split(m);
    let w = log_so3(&Rotation3::from_matrix_unchecked(r));
    let t = w.norm();
    let k = skew(&w);
    // V^-1 = I - [w]/2 + (1/t^2) (1 - (t sin t) / (2 (1 - cos t))) [w]^2, and
    // t sin t / (2 (1 - cos t)) = (t/2) / tan(t/2)
    let t2 = t * t;
    let c = if t < SMALL_ANGLE {
        1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0
    } else {
        (1.0 - 0.5 * t / (0.5 * t).tan()) / t2
    };
    let v_inv = Matrix3::identity() - k * 0.5 + k * k * c;
    let v = v_inv * p;
    Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
}

/// The screw of a rigid displacement (Chasles' theorem): every displacement is a rotation about a
/// line combined with a translation along that same line.
#[derive(Debug, Clone, PartialEq)]
pub struct Screw {
    /// Unit direction of the screw axis (for a pure translation: the direction of travel).
    pub axis: Vector3<f64>,
    /// The point on the axis nearest the origin (the origin itself for a pure translation).
    pub point: Vector3<f64>,
    /// Rotation about the axis, radians, in `[0, pi]`.
    pub angle: f64,
    /// Translation along the axis, in length units (may be negative).
    pub translation: f64,
    /// Translation per radian of rotation (`translation / angle`); infinite for a pure translation.
    pub pitch: f64,
}

/// The screw of displacement `m` (assumed rigid). The identity has no axis and is refused.
pub fn screw_from_transform(m: &Matrix4<f64>) -> Result<Screw> {
    let (r, p) = split(m);
    let w = log_so3(&Rotation3::from_matrix_unchecked(r));
    let angle = w.norm();
    if angle < 1e-12 {
        let d = p.norm();
        if d < 1e-12 {
            return Err(Error::new(
                "T",
                "the identity displacement has no screw axis",
            ));
        }
        return Ok(Screw {
            axis: p / d,
            point: Vector3::zeros(),
            angle: 0.0,
            translation: d,
            pitch: f64::INFINITY,
        });
    }
    let axis = w / angle;
    let translation = axis.dot(&p);
    let p_perp = p - axis * translation;
    // Solve (I - R) q = p_perp with q perpendicular to the axis:
    // q = (p_perp + cot(angle / 2) axis x p_perp) / 2.
    let point = (p_perp + axis.cross(&p_perp) / (angle / 2.0).tan()) * 0.5;
    Ok(Screw {
        axis,
        point,
        angle,
        translation,
        pitch: translation / angle,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::transform::rigid::{rot_x4, rot_z4, trans, transform_point};
    use std::f64::consts::PI;

    fn tw(v: [f64; 3], w: [f64; 3]) -> Vector6<f64> {
        Vector6::new(v[0], v[1], v[2], w[0], w[1], w[2])
    }

    #[test]
    fn exp_matches_the_matrix_series() {
        let x = tw([0.3, -0.2, 0.5], [0.4, 0.1, -0.7]);
        let mut xi = Matrix4::zeros();
        xi.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&skew(&Vector3::new(x[3], x[4], x[5])));
        xi.fixed_view_mut::<3, 1>(0, 3)
            .copy_from(&Vector3::new(x[0], x[1], x[2]));
        let (mut term, mut sum) = (Matrix4::identity(), Matrix4::identity());
        for n in 1..30 {
            term = term * xi / n as f64;
            sum += term;
        }
        assert!((exp_se3(&x) - sum).abs().max() < 1e-14);
    }

    #[test]
    fn log_inverts_exp_near_zero_and_near_pi() {
        for (w, scale) in [
            ([0.0, 0.0, 0.0], 1.0),
            ([1e-9, 0.0, 0.0], 1.0),
            ([0.3, 0.2, -0.1], 1.0),
            ([0.0, 0.0, PI - 1e-9], 1.0),
            ([1.0, 1.0, 1.0], 1.5),
        ] {
            let x = tw([0.1, 0.5, -0.3], [w[0] * scale, w[1] * scale, w[2] * scale]);
            let t = exp_se3(&x);
            let back = exp_se3(&log_se3(&t));
            assert!((back - t).abs().max() < 1e-12, "{w:?}");
        }
    }

    #[test]
    fn screw_of_a_rotation_about_an_offset_axis() {
        // rotate 90 degrees about the z axis through (1, 0, 0), then advance 0.5 along it
        let t = trans(1.0, 0.0, 0.5) * rot_z4(PI / 2.0) * trans(-1.0, 0.0, 0.0);
        let s = screw_from_transform(&t).unwrap();
        assert!((s.axis - Vector3::z()).norm() < 1e-12);
        assert!((s.point - Vector3::new(1.0, 0.0, 0.0)).norm() < 1e-12);
        assert!((s.angle - PI / 2.0).abs() < 1e-12 && (s.translation - 0.5).abs() < 1e-12);
        assert!((s.pitch - 0.5 / (PI / 2.0)).abs() < 1e-12);
        // points on the axis only slide along it
        let q = transform_point(&t, &s.point);
        assert!((q - s.point - s.axis * s.translation).norm() < 1e-12);
    }

    #[test]
    fn screw_of_general_and_degenerate_displacements() {
        let t = trans(0.2, -0.7, 1.1) * rot_x4(1.3) * rot_z4(-0.4);
        let s = screw_from_transform(&t).unwrap();
        let q = transform_point(&t, &s.point);
        assert!((q - s.point - s.axis * s.translation).norm() < 1e-12);
        let pure = screw_from_transform(&trans(0.0, 2.0, 0.0)).unwrap();
        assert!(pure.pitch.is_infinite() && (pure.axis - Vector3::y()).norm() < 1e-15);
        assert!(screw_from_transform(&Matrix4::identity()).is_err());
    }
}
