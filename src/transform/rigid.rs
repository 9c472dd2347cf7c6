//! Homogeneous transforms: building, checking, composing, inverting by parts, applying.

use crate::error::{Error, Result};
use crate::orientation::{check_rotation, rot_x, rot_y, rot_z, ROTATION_TOLERANCE};
use nalgebra::{
    Isometry3, Matrix3, Matrix4, Point3, Rotation3, Translation3, UnitQuaternion, Vector3, Vector4,
};

/// `[[R, p], [0, 0, 0, 1]]` as an isometry.
pub fn transform_from_parts(r: &Rotation3<f64>, p: &Vector3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::from(*p),
        UnitQuaternion::from_rotation_matrix(r),
    )
}

/// The lecture's `Trans(u, v, w)`: a pure translation.
pub fn trans(u: f64, v: f64, w: f64) -> Matrix4<f64> {
    Matrix4::new_translation(&Vector3::new(u, v, w))
}

/// `Rot_x(theta)` as a 4x4 homogeneous transform.
pub fn rot_x4(theta: f64) -> Matrix4<f64> {
    rot_x(theta).to_homogeneous()
}

/// `Rot_y(theta)` as a 4x4 homogeneous transform.
pub fn rot_y4(theta: f64) -> Matrix4<f64> {
    rot_y(theta).to_homogeneous()
}

/// `Rot_z(theta)` as a 4x4 homogeneous transform.
pub fn rot_z4(theta: f64) -> Matrix4<f64> {
    rot_z(theta).to_homogeneous()
}

/// Accepts `m` as a rigid transform: bottom row `[0, 0, 0, 1]` and a rotation block, both within
/// [`ROTATION_TOLERANCE`]. The error names `arg` and says which part fails.
pub fn check_rigid(arg: &str, m: &Matrix4<f64>) -> Result<Matrix4<f64>> {
    if let Some(i) = m.iter().position(|v| !v.is_finite()) {
        return Err(Error::new(
            arg,
            format!(
                "element {i} (column-major) is {} (every number must be finite)",
                m[i]
            ),
        ));
    }
    let dev = [m[(3, 0)], m[(3, 1)], m[(3, 2)], m[(3, 3)] - 1.0]
        .iter()
        .fold(0.0_f64, |d, x| d.max(x.abs()));
    if dev > ROTATION_TOLERANCE {
        return Err(Error::new(
            arg,
            format!(
                "not a rigid transform: bottom row is [{}, {}, {}, {}], want [0, 0, 0, 1]",
                m[(3, 0)],
                m[(3, 1)],
                m[(3, 2)],
                m[(3, 3)]
            ),
        ));
    }
    let r = Matrix3::new(
        m[(0, 0)],
        m[(0, 1)],
        m[(0, 2)],
        m[(1, 0)],
        m[(1, 1)],
        m[(1, 2)],
        m[(2, 0)],
        m[(2, 1)],
        m[(2, 2)],
    );
    check_rotation(arg, &r)
        .map_err(|e| Error::new(arg, format!("rotation block: {}", e.message)))?;
    Ok(*m)
}

/// Rotation block and translation of a 4x4 (no checks).
pub fn split(m: &Matrix4<f64>) -> (Matrix3<f64>, Vector3<f64>) {
    (
        m.fixed_view::<3, 3>(0, 0).into_owned(),
        m.fixed_view::<3, 1>(0, 3).into_owned(),
    )
}

/// The inverse of a rigid transform by parts: `[[R^T, -R^T p], [0, 1]]` (ERRATA 4), exact for
/// any rotation block and cheaper than a general 4x4 inverse.
pub fn transform_inverse(m: &Matrix4<f64>) -> Matrix4<f64> {
    let (r, p) = split(m);
    let rt = r.transpose();
    let mut out = Matrix4::identity();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&rt);
    out.fixed_view_mut::<3, 1>(0, 3).copy_from(&(-rt * p));
    out
}

/// `T1 T2 ... Tn` (the identity for an empty chain): `A_C T = A_B T B_C T`.
pub fn compose(chain: &[Matrix4<f64>]) -> Matrix4<f64> {
    chain.iter().fold(Matrix4::identity(), |acc, t| acc * t)
}

/// A point in homogeneous coordinates `[rho x, rho y, rho z, rho]` mapped by `m`, with the scale
/// divided out. `rho = 0` is a point at infinity (a direction) and is refused.
pub fn transform_homogeneous_point(m: &Matrix4<f64>, p: &Vector4<f64>) -> Result<Vector3<f64>> {
    if p[3].abs() < 1e-300 {
        return Err(Error::new(
            "p",
            "scale rho is 0: a point at infinity (use transform_vector for directions)",
        ));
    }
    let q = m * p;
    if q[3].abs() < 1e-300 {
        return Err(Error::new(
            "p",
            "maps to a point at infinity (the transform is projective)",
        ));
    }
    Ok(Vector3::new(q[0] / q[3], q[1] / q[3], q[2] / q[3]))
}

/// A point `p` written in {B} to {A}: `A_p = R B_p + p_B`.
pub fn transform_point(m: &Matrix4<f64>, p: &Vector3<f64>) -> Vector3<f64> {
    let (r, t) = split(m);
    r * p + t
}

/// A free vector (direction, velocity) written in {B} to {A}: only the rotation acts.
pub fn transform_vector(m: &Matrix4<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    split(m).0 * v
}

/// A rigid 4x4 as nalgebra's `Isometry3` (assumes `check_rigid` passed).
pub fn to_isometry(m: &Matrix4<f64>) -> Isometry3<f64> {
    let (r, p) = split(m);
    transform_from_parts(&Rotation3::from_matrix_unchecked(r), &p)
}

/// `Point3` convenience for `transform_point`.
pub fn apply(m: &Matrix4<f64>, p: &Point3<f64>) -> Point3<f64> {
    Point3::from(transform_point(m, &p.coords))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn lecture_tutorial_problem() {
        // {B} at [0 3 1] in {A}, rotated 90 degrees about x (the solution's matrix).
        let t = trans(0.0, 3.0, 1.0) * rot_x4(FRAC_PI_2);
        let want = Matrix4::new(
            1., 0., 0., 0., 0., 0., -1., 3., 0., 1., 0., 1., 0., 0., 0., 1.,
        );
        assert!((t - want).abs().max() < 1e-15);
        let a_p = transform_point(&t, &Vector3::new(0.0, 1.0, 1.0));
        assert!((a_p - Vector3::new(0.0, 2.0, 2.0)).norm() < 1e-15);
        // the same through homogeneous coordinates with a scale rho = 2
        let h = transform_homogeneous_point(&t, &Vector4::new(0.0, 2.0, 2.0, 2.0)).unwrap();
        assert!((h - a_p).norm() < 1e-15);
    }

    #[test]
    fn inverse_by_parts_gives_identity_both_ways() {
        let t = trans(0.3, -1.0, 2.0) * rot_z4(0.4) * rot_y4(-1.2) * rot_x4(2.5);
        let ti = transform_inverse(&t);
        assert!((t * ti - Matrix4::identity()).abs().max() < 1e-14);
        assert!((ti * t - Matrix4::identity()).abs().max() < 1e-14);
        assert!((ti - t.try_inverse().unwrap()).abs().max() < 1e-14);
    }

    #[test]
    fn composition_follows_the_chain_rule_of_the_lecture() {
        let ab = trans(1.0, 0.0, 0.0) * rot_z4(FRAC_PI_2);
        let bc = trans(0.0, 2.0, 0.0) * rot_x4(0.3);
        let ac = compose(&[ab, bc]);
        let (rab, pab) = split(&ab);
        let (rbc, pbc) = split(&bc);
        let (rac, pac) = split(&ac);
        assert!((rac - rab * rbc).abs().max() < 1e-15);
        assert!((pac - (pab + rab * pbc)).norm() < 1e-15);
        // free vectors ignore translation
        assert!((transform_vector(&ab, &Vector3::x()) - Vector3::y()).norm() < 1e-15);
    }

    #[test]
    fn check_rigid_names_the_failing_part() {
        let mut m = rot_x4(0.3);
        assert!(check_rigid("T", &m).is_ok());
        m[(3, 0)] = 0.5;
        assert!(check_rigid("T", &m)
            .unwrap_err()
            .message
            .contains("bottom row"));
        let mut s = rot_x4(0.3);
        s[(0, 0)] = 2.0;
        assert!(check_rigid("T", &s)
            .unwrap_err()
            .message
            .contains("rotation block"));
        assert!(transform_homogeneous_point(&s, &Vector4::new(1., 1., 1., 0.)).is_err());
    }
}
