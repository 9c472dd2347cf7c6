//! Everything a viewer draws for one configuration, in one call: [`Robot::state`].
//!
//! Conventions as everywhere (CONVENTIONS.md): matrices column-major, the Jacobian 6 x n with rows
//! `[vx, vy, vz, wx, wy, wz]` in the world frame, lengths in the robot's units, angles in radians.

use crate::chain::{Robot, SingularityReport};
use crate::error::Result;
use nalgebra::{DMatrix, Matrix3, Vector3};

/// The translational velocity (manipulability) ellipsoid `{ v = J_v qdot : |qdot| <= 1 }`: its
/// semi-axes are the left singular vectors of the 3 x n linear-velocity rows `J_v`, with the
/// singular values as lengths (Yoshikawa). Largest first; a lost direction has length 0.
#[derive(Debug, Clone, PartialEq)]
pub struct VelocityEllipsoid {
    /// Unit semi-axis directions as the columns of a rotation (world frame).
    pub axes: Matrix3<f64>,
    /// Semi-axis lengths (length units per radian, or per length unit for prismatic joints).
    pub lengths: Vector3<f64>,
}

/// What a viewer draws for one configuration `q` (see [`Robot::state`]).
#[derive(Debug, Clone)]
pub struct RobotState {
    /// The tool pose `base A1 ... An tool`, column-major 4x4.
    pub pose: [f64; 16],
    /// The n + 1 frames `base, base A1, ..., base A1 ... An` (no tool), 16 numbers each.
    pub frames: Vec<f64>,
    /// The link transforms `A1(q1), ..., An(qn)`, 16 numbers each.
    pub links: Vec<f64>,
    /// The world-frame geometric Jacobian, 6n numbers column-major.
    pub jacobian: Vec<f64>,
    /// Rank, singular values, conditioning and causes in words.
    pub singularity: SingularityReport,
    /// The translational velocity ellipsoid at the tool point.
    pub ellipsoid: VelocityEllipsoid,
}

impl Robot {
    /// The tool pose, every frame, the link transforms, the Jacobian, its singularity report and
    /// the velocity ellipsoid at `q`: what the page draws each frame, in one call. The singularity
    /// report is [`Robot::singularity`]'s, judged on the robot's [`Robot::task_rows`].
    pub fn state(&self, q: &[f64]) -> Result<RobotState> {
        self.check_q(q)?;
        let n = self.dof();
        let frames: Vec<f64> = self
            .fkine_all(q)?
            .iter()
            .flat_map(|m| m.as_slice().to_vec())
            .collect();
        let links: Vec<f64> = (0..n)
            .flat_map(|i| self.link_transform(i, q[i]).as_slice().to_vec())
            .collect();
        let mut pose = [0.0; 16];
        let mut jacobian = vec![0.0; 6 * n];
        self.fkine_jacob0_into(q, &mut pose, &mut jacobian);
        let singularity = self.singularity(q)?;
        let ellipsoid = velocity_ellipsoid(&DMatrix::from_column_slice(6, n, &jacobian));
        Ok(RobotState {
            pose,
            frames,
            links,
            jacobian,
            singularity,
            ellipsoid,
        })
    }
}

/// The translational velocity ellipsoid of a 6 x n Jacobian (rows 0..3 are the linear velocity):
/// the SVD `J_v = U S V^T` gives the semi-axes (columns of U) and their lengths (S). U is taken as
/// the right singular vectors of `J_v^T` (one-sided Jacobi, `src/svd.rs`), complete whatever the
/// rank: a lost direction, or one an arm of fewer than three joints never had, is an axis of
/// length 0.
pub fn velocity_ellipsoid(j: &DMatrix<f64>) -> VelocityEllipsoid {
    let svd = crate::svd::svd(&j.rows(0, 3).transpose());
    let mut axes = Matrix3::from_fn(|r, c| svd.v[(r, c)]);
    let lengths = Vector3::from_fn(|i, _| svd.singular_values[i]);
    // a right-handed frame (each axis is fixed only up to sign)
    if axes.determinant() < 0.0 {
        axes.set_column(2, &(-axes.column(2)));
    }
    VelocityEllipsoid { axes, lengths }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::presets::preset;

    #[test]
    fn state_agrees_with_the_separate_calls() {
        let r = preset("puma560").unwrap();
        let q = [0.1, 0.7, -0.4, 0.3, 0.9, -1.2];
        let s = r.state(&q).unwrap();
        assert_eq!(s.singularity, r.singularity(&q).unwrap());
        assert!(
            (Matrix3::identity() - s.ellipsoid.axes.transpose() * s.ellipsoid.axes)
                .abs()
                .max()
                < 1e-12
        );
        let t = r.fkine(&q).unwrap();
        assert!(s
            .pose
            .iter()
            .zip(t.as_slice())
            .all(|(a, b)| (a - b).abs() < 1e-14));
        assert_eq!(s.frames.len(), 16 * 7);
        assert_eq!(s.links.len(), 16 * 6);
        let j = r.jacob0(&q).unwrap();
        assert!(s
            .jacobian
            .iter()
            .zip(j.as_slice())
            .all(|(a, b)| (a - b).abs() < 1e-14));
    }

    #[test]
    fn ellipsoid_of_one_or_no_moving_direction_is_still_a_frame() {
        let one = DMatrix::from_column_slice(6, 1, &[0.0, 2.0, 0.0, 0.0, 0.0, 1.0]);
        let e = velocity_ellipsoid(&one);
        assert!((e.lengths[0] - 2.0).abs() < 1e-12 && e.lengths[1] == 0.0 && e.lengths[2] == 0.0);
        assert!(
            (Matrix3::identity() - e.axes.transpose() * e.axes)
                .abs()
                .max()
                < 1e-12
        );
        assert!(e.axes.column(0).y.abs() > 1.0 - 1e-12);
    }

    #[test]
    fn ellipsoid_of_a_planar_2r_arm_is_the_textbook_one() {
        // planar 2R with l1 = l2 = 1 at q = (0, pi/2): J_v = [[-1, -1], [1, 0], [0, 0]]. J_v J_v^T
        // = [[2, -1, 0], [-1, 1, 0], [0, 0, 0]], eigenvalues (3 +- sqrt 5) / 2 and 0.
        let j = DMatrix::from_column_slice(
            6,
            2,
            &[-1.0, 1.0, 0.0, 0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
        );
        let e = velocity_ellipsoid(&j);
        let s5 = 5f64.sqrt();
        assert!((e.lengths[0] - ((3.0 + s5) / 2.0).sqrt()).abs() < 1e-12);
        assert!((e.lengths[1] - ((3.0 - s5) / 2.0).sqrt()).abs() < 1e-12);
        assert!(e.lengths[2].abs() < 1e-12);
        // the lost direction is z, and each axis satisfies J_v J_v^T u = l^2 u
        assert!(e.axes.column(2).z.abs() > 1.0 - 1e-12);
        let a = Matrix3::new(2.0, -1.0, 0.0, -1.0, 1.0, 0.0, 0.0, 0.0, 0.0);
        for k in 0..3 {
            let u = e.axes.column(k).into_owned();
            assert!((a * u - u * e.lengths[k].powi(2)).norm() < 1e-12);
        }
        assert!(e.axes.determinant() > 0.0);
    }
}
