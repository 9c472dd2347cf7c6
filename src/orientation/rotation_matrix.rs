//! Rotation matrices: elementary rotations, the SO(3) membership check, and the nearest rotation.

use crate::error::{Error, Result};
use nalgebra::{Matrix3, Rotation3, Vector3};

/// How far a matrix may be from SO(3) and still be accepted as a rotation: every entry of
/// `R R^T - I` and `det R - 1` within this. Loose enough for matrices typed with 7 digits or
/// produced in f32; tight enough to catch a scaled or sheared matrix.
pub const ROTATION_TOLERANCE: f64 = 1e-6;

/// Rotation by `theta` about x: `[[1,0,0],[0,c,-s],[0,s,c]]`.
pub fn rot_x(theta: f64) -> Rotation3<f64> {
    Rotation3::from_axis_angle(&Vector3::x_axis(), theta)
}

/// Rotation by `theta` about y: `[[c,0,s],[0,1,0],[-s,0,c]]`.
pub fn rot_y(theta: f64) -> Rotation3<f64> {
    Rotation3::from_axis_angle(&Vector3::y_axis(), theta)
}

/// Rotation by `theta` about z: `[[c,-s,0],[s,c,0],[0,0,1]]`.
pub fn rot_z(theta: f64) -> Rotation3<f64> {
    Rotation3::from_axis_angle(&Vector3::z_axis(), theta)
}

/// Rotation by `theta` about coordinate axis `axis` (0 = x, 1 = y, 2 = z).
pub fn rot_axis(axis: usize, theta: f64) -> Rotation3<f64> {
    match axis {
        0 => rot_x(theta),
        1 => rot_y(theta),
        _ => rot_z(theta),
    }
}

/// The largest entry of `|R R^T - I|`, by plain sums: `(R R^T)(i, j)` is row i . row j, with
/// `R(i, k) = a[3k + i]` (every transform argument is checked here, and a size build does not
/// inline nalgebra's product).
fn orthonormality_error(m: &Matrix3<f64>) -> f64 {
    let a = m.as_slice();
    let mut ortho = 0.0_f64;
    for i in 0..3 {
        for j in 0..3 {
            let dot = a[i] * a[j] + a[3 + i] * a[3 + j] + a[6 + i] * a[6 + j];
            let identity = if i == j { 1.0 } else { 0.0 };
            ortho = ortho.max((dot - identity).abs());
        }
    }
    ortho
}

/// How far `m` is from SO(3): the largest of `|R R^T - I|` (entrywise) and `|det R - 1|`.
pub fn rotation_error(m: &Matrix3<f64>) -> f64 {
    orthonormality_error(m).max((m.determinant() - 1.0).abs())
}

/// Accepts `m` as a rotation if it is orthonormal with det +1 within [`ROTATION_TOLERANCE`];
/// otherwise the error names `arg` and says which property fails.
///
/// ```
/// use armature::orientation::{check_rotation, rot_z};
/// assert!(check_rotation("R", rot_z(0.3).matrix()).is_ok());
/// assert!(check_rotation("R", &(rot_z(0.3).matrix() * 2.0)).is_err());
/// ```
pub fn check_rotation(arg: &str, m: &Matrix3<f64>) -> Result<Rotation3<f64>> {
    if let Some(i) = m.iter().position(|v| !v.is_finite()) {
        return Err(Error::new(
            arg,
            format!("element {i} is {} (every number must be finite)", m[i]),
        ));
    }
    let ortho = orthonormality_error(m);
    if ortho > ROTATION_TOLERANCE {
        return Err(Error::new(
            arg,
            format!("not a rotation matrix: R R^T differs from I by {ortho:.3e} (tolerance {ROTATION_TOLERANCE:e})"),
        ));
    }
    let det = m.determinant();
    if (det - 1.0).abs() > ROTATION_TOLERANCE {
        return Err(Error::new(
            arg,
            format!("not a rotation matrix: determinant is {det:.6} (a rotation has +1; -1 is a reflection)"),
        ));
    }
    Ok(Rotation3::from_matrix_unchecked(*m))
}

/// The rotation nearest to `m` in the Frobenius norm: `U diag(1, 1, det(U V^T)) V^T` from the SVD
/// `m = U S V^T`. The usual repair for a matrix that drifted from SO(3) through round-off.
/// Returns an error if `m` has rank below 2 (no unique nearest rotation).
pub fn nearest_rotation(m: &Matrix3<f64>) -> Result<Rotation3<f64>> {
    if m.iter().any(|v| !v.is_finite()) {
        return Err(Error::new("R", "contains a non-finite number"));
    }
    // the Jacobians' SVD (crate::svd): values largest first, V complete; of m over its largest
    // entry (the nearest rotation does not depend on a positive scale), so that no singular value
    // of a matrix near f64::MAX overflows
    let top = m.amax();
    let scaled = if top > 0.0 { m / top } else { *m };
    let svd = crate::svd::svd(&nalgebra::DMatrix::from_column_slice(
        3,
        3,
        scaled.as_slice(),
    ));
    let sv = &svd.singular_values;
    if sv[1] <= 1e-12 * sv[0] {
        return Err(Error::new("R", "rank below 2: no unique nearest rotation"));
    }
    let v = Matrix3::from_column_slice(svd.v.as_slice());
    // U's third column from the other two (right-handed, so det U = 1): it is A v_3 / s_3 only
    // up to sign, and undefined when s_3 = 0; the reflection, if any, is then fixed on the
    // smallest value: diag(1, 1, det V)
    let u1 = Vector3::new(svd.u[(0, 0)], svd.u[(1, 0)], svd.u[(2, 0)]);
    let u2 = Vector3::new(svd.u[(0, 1)], svd.u[(1, 1)], svd.u[(2, 1)]);
    let u = Matrix3::from_columns(&[u1, u2, u1.cross(&u2)]);
    let fix = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, v.determinant().signum()));
    Ok(Rotation3::from_matrix_unchecked(u * fix * v.transpose()))
}

/// The Robotics Toolbox's `trnorm`: keep the approach axis `a` (third column) exactly in
/// direction, rebuild `n = o x a` and `o = a x n`, normalise each. Unlike [`nearest_rotation`] it
/// favours the tool's pointing direction, which is what a gripper cares about.
pub fn normalize_keep_approach(m: &Matrix3<f64>) -> Result<Rotation3<f64>> {
    let o = m.column(1).into_owned();
    let a = m.column(2).into_owned();
    let n = o.cross(&a);
    let o = a.cross(&n);
    let (nn, on, an) = (n.norm(), o.norm(), a.norm());
    if nn.is_nan()
        || on.is_nan()
        || an.is_nan()
        || nn <= 1e-12
        || on <= 1e-12
        || an <= 1e-12
        || !nn.is_finite()
        || !on.is_finite()
    {
        return Err(Error::new(
            "R",
            "second and third columns are parallel or zero: cannot normalise",
        ));
    }
    Ok(Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[
        n / nn,
        o / on,
        a / an,
    ])))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn close(a: &Matrix3<f64>, b: &Matrix3<f64>, tol: f64) -> bool {
        (a - b).abs().max() < tol
    }

    #[test]
    fn elementary_rotations_match_the_lecture_matrices() {
        let (c, s) = (0.3f64.cos(), 0.3f64.sin());
        assert!(close(
            rot_x(0.3).matrix(),
            &Matrix3::new(1., 0., 0., 0., c, -s, 0., s, c),
            1e-15
        ));
        assert!(close(
            rot_y(0.3).matrix(),
            &Matrix3::new(c, 0., s, 0., 1., 0., -s, 0., c),
            1e-15
        ));
        assert!(close(
            rot_z(0.3).matrix(),
            &Matrix3::new(c, -s, 0., s, c, 0., 0., 0., 1.),
            1e-15
        ));
    }

    #[test]
    fn inverse_is_transpose() {
        let r = rot_z(0.4) * rot_y(-1.1) * rot_x(2.0);
        assert!(close(
            &(r.matrix() * r.matrix().transpose()),
            &Matrix3::identity(),
            1e-15
        ));
        assert!(close(r.inverse().matrix(), &r.matrix().transpose(), 1e-15));
    }

    #[test]
    fn check_rejects_scaled_sheared_and_reflected() {
        let r = *rot_x(FRAC_PI_2).matrix();
        assert!(check_rotation("R", &r).is_ok());
        assert!(check_rotation("R", &(r * 1.01))
            .unwrap_err()
            .message
            .contains("R R^T"));
        let mut refl = r;
        refl.column_mut(0).neg_mut();
        assert!(check_rotation("R", &refl)
            .unwrap_err()
            .message
            .contains("determinant"));
        let mut nan = r;
        nan[(1, 1)] = f64::NAN;
        assert!(check_rotation("R", &nan)
            .unwrap_err()
            .message
            .contains("finite"));
    }

    #[test]
    fn nearest_rotation_repairs_noise_and_is_identity_on_rotations() {
        let r = rot_z(0.7) * rot_x(-0.2);
        let noisy = r.matrix() + Matrix3::new(1e-4, -2e-4, 0., 3e-4, 0., 1e-4, 0., -1e-4, 2e-4);
        let fixed = nearest_rotation(&noisy).unwrap();
        assert!(rotation_error(fixed.matrix()) < 1e-14);
        assert!(close(fixed.matrix(), r.matrix(), 1e-3));
        assert!(close(
            nearest_rotation(r.matrix()).unwrap().matrix(),
            r.matrix(),
            1e-14
        ));
        assert!(nearest_rotation(&Matrix3::zeros()).is_err());
    }

    #[test]
    fn nearest_rotation_is_the_polar_factor_and_fixes_reflections_on_the_smallest_value() {
        // against the polar factor M (M^T M)^(-1/2) from the symmetric eigendecomposition (an
        // independent method), on random matrices with a positive determinant
        let mut rng = crate::test_rng::Rng(0x9e37_79b9);
        let mut checked = 0;
        while checked < 500 {
            let m = Matrix3::from_fn(|_, _| rng.signed());
            if m.determinant() < 0.05 {
                continue;
            }
            let e = (m.transpose() * m).symmetric_eigen();
            let inv_sqrt = e.eigenvectors
                * Matrix3::from_diagonal(&e.eigenvalues.map(|x| 1.0 / x.sqrt()))
                * e.eigenvectors.transpose();
            let want = m * inv_sqrt;
            let got = nearest_rotation(&m).unwrap();
            assert!(close(got.matrix(), &want, 1e-9), "{m}");
            assert!(rotation_error(got.matrix()) < 1e-14);
            checked += 1;
        }
        // a reflection: the nearest rotation flips the direction of the smallest value
        let m = Matrix3::from_diagonal(&Vector3::new(2.0, 1.0, -0.5));
        assert!(close(
            nearest_rotation(&m).unwrap().matrix(),
            &Matrix3::identity(),
            1e-15
        ));
        let m = Matrix3::from_diagonal(&Vector3::new(-0.5, 2.0, 1.0));
        assert!(close(
            nearest_rotation(&m).unwrap().matrix(),
            &Matrix3::identity(),
            1e-15
        ));
        // rank 2: the third direction completes the frame; rank 1 is refused
        let r = rot_z(0.4) * rot_x(1.1);
        let flat = r.matrix() * Matrix3::from_diagonal(&Vector3::new(1.0, 3.0, 0.0));
        assert!(close(
            nearest_rotation(&flat).unwrap().matrix(),
            r.matrix(),
            1e-14
        ));
        let line = r.matrix() * Matrix3::from_diagonal(&Vector3::new(1.0, 0.0, 0.0));
        assert!(nearest_rotation(&line)
            .unwrap_err()
            .message
            .contains("rank below 2"));
        // the same at the ends of the f64 range: a rotation times 1.7e308, 1e-300 or 1e-310 (subnormal)
        for scale in [1.7e308, 1e-300, 1e-310] {
            let got = nearest_rotation(&(r.matrix() * scale)).unwrap();
            assert!(close(got.matrix(), r.matrix(), 1e-12), "{scale}");
        }
        // singular values beyond f64::MAX (sqrt 2 x 1.7e308): a turn by -45 degrees about z
        let big = 1.7e308;
        let m = Matrix3::new(big, big, 0.0, -big, big, 0.0, 0.0, 0.0, big);
        let got = nearest_rotation(&m).unwrap();
        assert!(close(
            got.matrix(),
            rot_z(-std::f64::consts::FRAC_PI_4).matrix(),
            1e-15
        ));
    }

    #[test]
    fn normalize_keeps_the_approach_axis_direction() {
        let r = rot_y(0.5) * rot_z(0.25);
        let noisy = r.matrix() * 1.001 + Matrix3::new(0., 1e-3, 0., 0., 0., 0., 2e-3, 0., 0.);
        let fixed = normalize_keep_approach(&noisy).unwrap();
        assert!(rotation_error(fixed.matrix()) < 1e-14);
        let a = noisy.column(2).normalize();
        assert!((fixed.matrix().column(2) - a).norm() < 1e-15);
    }
}
