//! Unit quaternions `[w, x, y, z]` (scalar first, the lecture's e0..e3), on nalgebra's
//! `Quaternion` / `UnitQuaternion`.
//!
//! The product is Hamilton's: `i^2 = j^2 = k^2 = ijk = -1`, so `R(a b) = R(a) R(b)`. (The lecture's
//! printed product has two sign slips, see ERRATA.md 1; its quaternion-to-matrix has more, ERRATA 2.)

use crate::error::{check_len, Error, Result};
use nalgebra::{Quaternion, Rotation3, UnitQuaternion, Vector3};

/// `[w, x, y, z]` to nalgebra's quaternion (not normalised). Checks length and finiteness.
pub fn quaternion_from_slice(arg: &str, q: &[f64]) -> Result<Quaternion<f64>> {
    check_len(arg, q, 4)?;
    Ok(Quaternion::new(q[0], q[1], q[2], q[3]))
}

/// A quaternion as `[w, x, y, z]`.
pub fn quaternion_to_array(q: &Quaternion<f64>) -> [f64; 4] {
    [q.w, q.i, q.j, q.k]
}

/// The unit quaternion of `q`, refusing zero (and anything that is not near unit norm when
/// `require_unit` is set, tolerance 1e-6 on the norm).
pub fn unit_quaternion(
    arg: &str,
    q: &Quaternion<f64>,
    require_unit: bool,
) -> Result<UnitQuaternion<f64>> {
    let n = q.norm();
    if n < 1e-12 {
        return Err(Error::new(arg, "the zero quaternion is not a rotation"));
    }
    if require_unit && (n - 1.0).abs() > 1e-6 {
        return Err(Error::new(
            arg,
            format!("not a unit quaternion: norm is {n:.9} (normalise it first)"),
        ));
    }
    Ok(UnitQuaternion::from_quaternion(*q))
}

/// The representative with `w >= 0` (q and -q are the same rotation). At `w == 0` the first
/// non-zero of x, y, z is made positive, so the result is unique.
pub fn canonical(q: &UnitQuaternion<f64>) -> UnitQuaternion<f64> {
    let c = q.quaternion();
    let flip = if c.w != 0.0 {
        c.w < 0.0
    } else {
        [c.i, c.j, c.k]
            .iter()
            .find(|v| **v != 0.0)
            .is_some_and(|v| *v < 0.0)
    };
    if flip {
        UnitQuaternion::new_unchecked(-c)
    } else {
        *q
    }
}

/// Hamilton product `a b`.
pub fn quaternion_multiply(a: &Quaternion<f64>, b: &Quaternion<f64>) -> Quaternion<f64> {
    a * b
}

/// Conjugate `w - xi - yj - zk`.
pub fn quaternion_conjugate(q: &Quaternion<f64>) -> Quaternion<f64> {
    q.conjugate()
}

/// Inverse `q* / |q|^2`; the zero quaternion has none.
pub fn quaternion_inverse(q: &Quaternion<f64>) -> Result<Quaternion<f64>> {
    q.try_inverse()
        .ok_or_else(|| Error::new("q", "the zero quaternion has no inverse"))
}

/// Rotates vector `p` by unit quaternion `q` as the lecture does: `q (0, p) q*`.
pub fn quaternion_rotate(q: &UnitQuaternion<f64>, p: &Vector3<f64>) -> Vector3<f64> {
    let pq = Quaternion::from_imag(*p);
    (q.quaternion() * pq * q.quaternion().conjugate()).imag()
}

/// The rotation matrix of a unit quaternion (ERRATA 2 gives the correct entries).
pub fn quaternion_to_rotation(q: &UnitQuaternion<f64>) -> Rotation3<f64> {
    q.to_rotation_matrix()
}

/// The unit quaternion of a rotation matrix, canonical (`w >= 0`).
pub fn rotation_to_quaternion(r: &Rotation3<f64>) -> UnitQuaternion<f64> {
    canonical(&UnitQuaternion::from_rotation_matrix(r))
}

/// Spherical linear interpolation from `a` (t = 0) to `b` (t = 1) along the shorter arc.
/// Safe everywhere: for rotations 180 degrees apart (quaternion dot 0) the path is still
/// well-defined; for nearly equal ones it falls back to normalised linear interpolation.
pub fn slerp(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>, t: f64) -> UnitQuaternion<f64> {
    let qa = a.quaternion();
    let mut qb = *b.quaternion();
    let mut dot = qa.dot(&qb);
    if dot < 0.0 {
        qb = -qb;
        dot = -dot;
    }
    if dot > 1.0 - 1e-12 {
        return UnitQuaternion::from_quaternion(qa * (1.0 - t) + qb * t);
    }
    let theta = dot.min(1.0).acos();
    let s = theta.sin();
    let q = qa * (((1.0 - t) * theta).sin() / s) + qb * ((t * theta).sin() / s);
    UnitQuaternion::from_quaternion(q)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::orientation::{rot_x, rot_y, rot_z};
    use std::f64::consts::PI;

    fn q(w: f64, x: f64, y: f64, z: f64) -> Quaternion<f64> {
        Quaternion::new(w, x, y, z)
    }

    #[test]
    fn hamilton_units_multiply_as_ij_equals_k() {
        let (i, j, k) = (q(0., 1., 0., 0.), q(0., 0., 1., 0.), q(0., 0., 0., 1.));
        assert_eq!(quaternion_multiply(&i, &j), k);
        assert_eq!(quaternion_multiply(&j, &i), -k);
        assert_eq!(quaternion_multiply(&i, &i), q(-1., 0., 0., 0.));
        // the lecture's scalar part has + a3 b3; it is - a3 b3 (ERRATA 1)
        assert_eq!(quaternion_multiply(&k, &k).w, -1.0);
    }

    #[test]
    fn product_composes_rotations_in_order() {
        let a = UnitQuaternion::from_rotation_matrix(&(rot_z(0.4) * rot_x(1.0)));
        let b = UnitQuaternion::from_rotation_matrix(&(rot_y(-0.8)));
        let ab =
            UnitQuaternion::from_quaternion(quaternion_multiply(a.quaternion(), b.quaternion()));
        let want = quaternion_to_rotation(&a) * quaternion_to_rotation(&b);
        assert!(
            (quaternion_to_rotation(&ab).matrix() - want.matrix())
                .abs()
                .max()
                < 1e-14
        );
    }

    #[test]
    fn matrix_entries_match_errata_2() {
        let u = UnitQuaternion::from_quaternion(q(0.3, -0.5, 0.7, 0.2));
        let [e0, e1, e2, e3] = quaternion_to_array(u.quaternion());
        let r = quaternion_to_rotation(&u);
        let want = nalgebra::Matrix3::new(
            1. - 2. * (e2 * e2 + e3 * e3),
            2. * (e1 * e2 - e0 * e3),
            2. * (e1 * e3 + e0 * e2),
            2. * (e1 * e2 + e0 * e3),
            1. - 2. * (e1 * e1 + e3 * e3),
            2. * (e2 * e3 - e0 * e1),
            2. * (e1 * e3 - e0 * e2),
            2. * (e2 * e3 + e0 * e1),
            1. - 2. * (e1 * e1 + e2 * e2),
        );
        assert!((r.matrix() - want).abs().max() < 1e-15);
    }

    #[test]
    fn rotate_vector_by_q_p_qconj_matches_the_matrix() {
        let u = UnitQuaternion::from_quaternion(q(0.9, 0.1, -0.3, 0.2));
        let p = Vector3::new(0.3, -1.2, 2.0);
        let via_q = quaternion_rotate(&u, &p);
        assert!((via_q - quaternion_to_rotation(&u) * p).norm() < 1e-14);
    }

    #[test]
    fn matrix_round_trip_is_canonical_including_180_degrees() {
        for r in [
            rot_x(PI),
            rot_y(PI),
            rot_z(PI) * rot_x(PI / 2.0),
            rot_z(1e-9),
            rot_x(0.0),
        ] {
            let u = rotation_to_quaternion(&r);
            assert!(u.w >= 0.0);
            assert!(
                (quaternion_to_rotation(&u).matrix() - r.matrix())
                    .abs()
                    .max()
                    < 1e-14
            );
        }
    }

    #[test]
    fn conjugate_inverse_and_norm() {
        let a = q(1., 2., -3., 0.5);
        let inv = quaternion_inverse(&a).unwrap();
        let one = quaternion_multiply(&a, &inv);
        assert!((one - q(1., 0., 0., 0.)).norm() < 1e-15);
        assert_eq!(quaternion_conjugate(&a), q(1., -2., 3., -0.5));
        assert!(quaternion_inverse(&q(0., 0., 0., 0.)).is_err());
        assert!(unit_quaternion("q", &a, true).is_err());
        assert!((unit_quaternion("q", &a, false).unwrap().norm() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn slerp_is_safe_at_180_degrees_and_hits_the_ends() {
        let a = UnitQuaternion::identity();
        let b = UnitQuaternion::from_rotation_matrix(&rot_z(PI));
        let mid = slerp(&a, &b, 0.5);
        assert!((mid.angle() - PI / 2.0).abs() < 1e-12);
        assert!(mid.quaternion().coords.iter().all(|v| v.is_finite()));
        assert!(slerp(&a, &b, 0.0).angle_to(&a) < 1e-12);
        assert!(slerp(&a, &b, 1.0).angle_to(&b) < 1e-12);
        // opposite signs of the same rotation: no spin
        let c = UnitQuaternion::new_unchecked(-*b.quaternion());
        assert!(slerp(&b, &c, 0.5).angle_to(&b) < 1e-12);
    }
}
