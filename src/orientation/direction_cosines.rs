//! Direction cosines: a rotation from two frames' axes (the lecture's table of dot products).

use crate::error::{Error, Result};
use nalgebra::{Matrix3, Rotation3, Vector3};

/// How far a set of axes may be from orthonormal (entries of `M^T M - I`) and still be accepted.
pub const AXES_TOLERANCE: f64 = 1e-6;

/// Checks that `axes` (x, y, z of one frame, written in a common reference) are a right-handed
/// orthonormal set; `arg` names the set in the error.
pub fn check_frame_axes(arg: &str, axes: &[Vector3<f64>; 3]) -> Result<()> {
    let m = Matrix3::from_columns(axes);
    if m.iter().any(|v| !v.is_finite()) {
        return Err(Error::new(arg, "contains a non-finite number"));
    }
    for (i, a) in axes.iter().enumerate() {
        if (a.norm() - 1.0).abs() > AXES_TOLERANCE {
            return Err(Error::new(
                arg,
                format!(
                    "axis {} has length {:.6}, not 1",
                    ["x", "y", "z"][i],
                    a.norm()
                ),
            ));
        }
    }
    let g = m.transpose() * m - Matrix3::identity();
    if g.abs().max() > AXES_TOLERANCE {
        return Err(Error::new(
            arg,
            format!(
                "axes are not mutually perpendicular (largest dot product {:.3e})",
                g.abs().max()
            ),
        ));
    }
    if m.determinant() < 0.0 {
        return Err(Error::new(
            arg,
            "axes are left-handed (x cross y = -z); a frame must be right-handed",
        ));
    }
    Ok(())
}

/// `A_B R` from the axes of {A} and {B} written in any common frame: entry `(i, j)` is
/// `b_j . a_i`, the cosine of the angle between B's j-th axis and A's i-th axis. Columns are
/// therefore {B}'s axes written in {A}, as the lecture's table shows.
///
/// ```
/// use armature::orientation::rotation_from_direction_cosines;
/// use nalgebra::Vector3;
/// let a = [Vector3::x(), Vector3::y(), Vector3::z()];
/// let b = [Vector3::y(), -Vector3::x(), Vector3::z()]; // {B} turned 90 degrees about z
/// let r = rotation_from_direction_cosines(&a, &b).unwrap();
/// assert!((r.matrix()[(1, 0)] - 1.0).abs() < 1e-15);
/// ```
pub fn rotation_from_direction_cosines(
    a: &[Vector3<f64>; 3],
    b: &[Vector3<f64>; 3],
) -> Result<Rotation3<f64>> {
    check_frame_axes("a_axes", a)?;
    check_frame_axes("b_axes", b)?;
    let m = Matrix3::from_fn(|i, j| b[j].dot(&a[i]));
    Ok(Rotation3::from_matrix_unchecked(m))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::orientation::{rot_y, rot_z};

    #[test]
    fn dot_product_table_recovers_the_relative_rotation() {
        let ra = rot_z(0.3) * rot_y(-0.2);
        let rab = rot_y(1.1) * rot_z(0.4);
        let rb = ra * rab;
        let cols = |r: &Rotation3<f64>| [0, 1, 2].map(|j| r.matrix().column(j).into_owned());
        let got = rotation_from_direction_cosines(&cols(&ra), &cols(&rb)).unwrap();
        assert!((got.matrix() - rab.matrix()).abs().max() < 1e-14);
    }

    #[test]
    fn refuses_left_handed_skewed_and_unnormalised_axes() {
        let i = [Vector3::x(), Vector3::y(), Vector3::z()];
        let left = [Vector3::x(), Vector3::y(), -Vector3::z()];
        assert!(rotation_from_direction_cosines(&i, &left)
            .unwrap_err()
            .message
            .contains("left-handed"));
        let skewed = [
            Vector3::x(),
            Vector3::new(0.1, 1.0, 0.0).normalize(),
            Vector3::z(),
        ];
        assert!(rotation_from_direction_cosines(&skewed, &i)
            .unwrap_err()
            .message
            .contains("perpendicular"));
        let long = [Vector3::x() * 2.0, Vector3::y(), Vector3::z()];
        assert_eq!(
            rotation_from_direction_cosines(&i, &long).unwrap_err().arg,
            "b_axes"
        );
    }
}
