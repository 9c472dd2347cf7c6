//! Six-joint arms with three consecutive parallel axes, 2, 3 and 4 (the UR family), whose axes
//! 5 and 6 meet. Recognised from the joint axes, not per model.
//!
//! Rotations about axes parallel to `z2` keep every point's offset along `z2`, so:
//! 1. the point where axes 5 and 6 meet is fixed by the target; its offset along `z2` (turned by
//!    joint 1) is that of the chain at home: joint 1 by subproblem 4 (right and left arm);
//! 2. `R6 R^T R1 z2 = R5^T z2` (rotations about `z2` leave it alone), so
//!    `z5 . R6 (R^T R1 z2) = z5 . z2` gives joint 6 (subproblem 4: no flip and flip), and
//!    `R5 (R6 R^T R1 z2) = z2` joint 5 (subproblem 1): no `acos` of a number near 1, so near
//!    the wrist singularity (q5 -> 0, axis 6 along axes 2-4) both wrists are still found;
//! 3. the sum `q2 + q3 + q4` (signed by the axis directions) by subproblem 1;
//! 4. axis 4's point is then known, and joints 2 and 3 are a planar 2R problem (subproblem 3, the
//!    lecture's kappa: elbow up and down); joint 4 is what remains of the sum.
//!
//! Exactly at the wrist singularity q6 and the sum trade freely (the arm joints move with them):
//! the members with q6 at the reference q's value and at it + pi are returned, or, when the arm
//! cannot reach those, the members where the elbow just reaches.
//!
//! Branch labels as for the spherical wrist ([`super::spherical_wrist`]): `right arm` / `left arm`
//! by where the axis-5/6 point lies relative to joint 1's axis; `elbow up` / `elbow down` by axis
//! 3 relative to the line from axis 2 to axis 4; `no flip` when `(z4 x z5) . z6 >= 0`.

use super::geometry::{
    any_perpendicular, intersection, line_distance, move_point, parallel, perp, rotv, sp1_cs,
    sp3_planar, sp4, Home, HomeAxis, GEOMETRY_TOLERANCE,
};
use super::spherical_wrist::{elbow_label, flip_coefficients, forward_direction, side_label};
use super::Candidate;
use crate::error::{Error, Result};
use crate::transform::transform_point;
use nalgebra::{Matrix3, Matrix4, Vector3};

/// A recognised arm with axes 2, 3, 4 parallel.
#[derive(Debug, Clone)]
pub struct ParallelAxes {
    ax: [HomeAxis; 6],
    c56: Vector3<f64>,
    home_inv: Matrix4<f64>,
    forward: Vector3<f64>,
    /// See [`flip_coefficients`].
    flip: (f64, f64, f64),
}

impl ParallelAxes {
    pub(crate) fn new(home: &Home) -> Result<ParallelAxes> {
        let ax: [HomeAxis; 6] = home
            .axes
            .as_slice()
            .try_into()
            .map_err(|_| Error::new("robot", "needs 6 joints"))?;
        if let Some(i) = ax.iter().position(|a| a.prismatic) {
            return Err(Error::new(
                "robot",
                format!(
                    "joint {} is prismatic (this closed form needs six revolute joints)",
                    i + 1
                ),
            ));
        }
        for i in [2, 3] {
            if !parallel(&ax[1].dir, &ax[i].dir) {
                let angle = ax[1]
                    .dir
                    .dot(&ax[i].dir)
                    .clamp(-1.0, 1.0)
                    .acos()
                    .to_degrees();
                return Err(Error::new(
                    "robot",
                    format!(
                        "axes 2 and {} are not parallel ({angle:.1} deg apart)",
                        i + 1
                    ),
                ));
            }
        }
        if parallel(&ax[0].dir, &ax[1].dir) {
            return Err(Error::new("robot", "axis 1 is parallel to axes 2, 3, 4 (four parallel axes leave the offset along them uncontrolled)"));
        }
        if parallel(&ax[4].dir, &ax[1].dir) {
            return Err(Error::new("robot", "axis 5 is parallel to axes 2, 3, 4"));
        }
        if parallel(&ax[4].dir, &ax[5].dir) || line_distance(&ax[4], &ax[5]) > GEOMETRY_TOLERANCE {
            return Err(Error::new(
                "robot",
                format!(
                    "axes 5 and 6 do not intersect (they are {:.4} apart)",
                    line_distance(&ax[4], &ax[5])
                ),
            ));
        }
        let c56 = intersection(&ax[4], &ax[5])
            .ok_or_else(|| Error::new("robot", "axes 5 and 6 do not intersect"))?;
        Ok(ParallelAxes {
            ax,
            c56,
            home_inv: crate::transform::transform_inverse(&home.tool),
            forward: forward_direction(&ax[0], &ax[1], &c56),
            flip: flip_coefficients(&ax[3].dir, &ax[4].dir, &ax[5].dir),
        })
    }

    /// The branch labels of a joint configuration, by the same geometric tests as [`Self::solve`].
    pub(crate) fn labels(&self, q: &[f64]) -> [&'static str; 3] {
        let ax = &self.ax;
        let after1 = |x: &Vector3<f64>| {
            move_point(
                &ax[1],
                q[1],
                &move_point(&ax[2], q[2], &move_point(&ax[3], q[3], x)),
            )
        };
        let p5 = move_point(&ax[0], q[0], &after1(&self.c56));
        let (s1, c1) = q[0].sin_cos();
        let side = side_label(&ax[0], &self.forward, c1, s1, &p5);
        // axis 4's point with joint 1 undone, and the elbow (axis 3's point)
        let pp = move_point(&ax[1], q[1], &move_point(&ax[2], q[2], &ax[3].point));
        let elbow = move_point(&ax[1], q[1], &ax[2].point);
        let (s5, c5) = q[4].sin_cos();
        let flip = self.flip.0 + self.flip.1 * c5 + self.flip.2 * s5 < 0.0;
        [
            side,
            elbow_label(&ax[0].dir, &ax[1].dir, &ax[1].point, &elbow, &pp),
            if flip { "flip" } else { "no flip" },
        ]
    }

    /// Candidates for `target`; at an exact wrist singularity (q5 = 0 or pi: axis 6 parallel to
    /// axes 2, 3, 4, joint 6 free) the members of the self-motion with q6 nearest `reference`'s
    /// (see [`sp4`]).
    pub(crate) fn solve(&self, target: &Matrix4<f64>, reference: &[f64], out: &mut Vec<Candidate>) {
        let ax = &self.ax;
        let g = target * self.home_inv;
        let rg: Matrix3<f64> = g.fixed_view::<3, 3>(0, 0).into_owned();
        let p5 = transform_point(&g, &self.c56);
        let [w1, w2, w3, w4, w5, w6] = [
            ax[0].dir, ax[1].dir, ax[2].dir, ax[3].dir, ax[4].dir, ax[5].dir,
        ];
        let (r1, r2, r3, r4) = (ax[0].point, ax[1].point, ax[2].point, ax[3].point);
        let (s3, s4) = (w3.dot(&w2), w4.dot(&w2));
        let v2 = any_perpendicular(&w2);
        let e = self.c56 - r4;
        let (d1, k1) = (w2.dot(&(self.c56 - r1)), -reference[0]);
        // th = -q1, with its cosine c1 and sine s1: rotv(w1, c1, s1, .) undoes joint 1
        for (th, c1, s1) in sp4(&w2, &w1, &(p5 - r1), d1, k1).iter_cs() {
            let side = side_label(&ax[0], &self.forward, c1, -s1, &p5);
            // a = R1^T rg = R234 R5 R6, with R234 about w2: R6 a^T w2 = R5^T w2, so
            // w5 . R6 a^T w2 = w5 . w2 gives joint 6 by subproblem 4, from dot products with the
            // part of a^T w2 off axis 6, accurate however small it is (near q5 = 0), then joint
            // 5 by subproblem 1 (R5 R6 a^T w2 = w2): no acos of a number near 1
            let atw2 = rg.transpose() * rotv(&w1, c1, -s1, &w2);
            // the point of axes 5 and 6 with joint 1 undone
            let p5u = r1 + rotv(&w1, c1, s1, &(p5 - r1));
            for (q6, c6, s6) in sp4(&w5, &w6, &atw2, w5.dot(&w2), reference[5]).iter_cs() {
                let (q5, c5, s5) = sp1_cs(&w5, &rotv(&w6, c6, s6, &atw2), &w2);
                // R234 v2 = a R6^T R5^T v2 gives the sum phi = q2 + q3 + q4 (signed)
                let v = rotv(&w6, c6, -s6, &rotv(&w5, c5, -s5, &v2));
                let phi = sp1_cs(&w2, &v2, &rotv(&w1, c1, s1, &(rg * v)));
                let flip = self.flip.0 + self.flip.1 * c5 + self.flip.2 * s5 < 0.0;
                // the sums to try: this one, and where the wrist is exactly singular and the arm
                // cannot reach it, the members of the self-motion where it just can
                let mut tries = [(phi, q6); 3];
                let (mut k, mut m) = (0, 1);
                while k < m {
                    let ((phi, cp, sp), q6) = tries[k];
                    k += 1;
                    let pp = p5u - rotv(&w2, cp, sp, &e);
                    let delta = perp(&(pp - r2), &w2).norm();
                    let roots = sp3_planar(&w3, &(r4 - r3), &(r2 - r3), delta);
                    for (q3, c3, s3r) in roots.iter_cs() {
                        let y = r3 + rotv(&w3, c3, s3r, &(r4 - r3));
                        let (q2, c2, s2) = sp1_cs(&w2, &(y - r2), &(pp - r2));
                        let elbow = r2 + rotv(&w2, c2, s2, &(r3 - r2));
                        out.push(Candidate {
                            q: [-th, q2, q3, s4 * (phi - q2 - s3 * q3), q5, q6],
                            branch: [
                                side,
                                elbow_label(&w1, &w2, &r2, &elbow, &pp),
                                if flip { "flip" } else { "no flip" },
                            ],
                        });
                    }
                    if k == 1 && roots.n == 0 && atw2.cross(&w6).norm() < 1e-12 {
                        // exactly singular (axis 6 along axes 2-4): phi + s q6 is fixed and the
                        // member nearest the reference is out of the arm's reach; take those
                        // where the elbow just reaches (stretched or folded)
                        let s = rotv(&w1, c1, -s1, &w2).dot(&(rg * w6)).signum();
                        let (l2, l3) = (perp(&(r3 - r2), &w2).norm(), perp(&(r4 - r3), &w2).norm());
                        let edge = if delta > l2 + l3 {
                            l2 + l3
                        } else {
                            (l2 - l3).abs()
                        };
                        for phi_b in sp3_planar(&w2, &e, &(p5u - r2), edge).iter_cs() {
                            tries[m] = (phi_b, q6 + s * (phi - phi_b.0));
                            m += 1;
                        }
                    }
                }
            }
        }
    }
}
