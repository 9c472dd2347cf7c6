//! Six-joint arms whose last three axes meet in a point (Pieper's spherical wrist): the wrist
//! centre's position depends on joints 1-3 only, the orientation then fixes joints 4-6.
//!
//! Recognised from the joint axes (so from a DH table in either convention), not per model.
//! The position part has two forms:
//! - axes 2 and 3 parallel (Puma 560, IRB 140, KR5): joint 1 from the wrist centre's offset
//!   along axis 2 (Paden-Kahan subproblem 4, two roots: right and left arm), then a planar 2R
//!   problem for joints 2 and 3 (subproblem 3, the lecture's kappa: elbow up and down);
//! - axes 1 and 2 intersecting (Stanford arm, prismatic or revolute third joint): joint 3 from the
//!   wrist centre's distance to that point, then joint 2 by subproblem 4 and joint 1 by
//!   subproblem 1.
//!
//! The wrist: joints 4 and 5 turn axis 6 onto its target direction: joint 4 by subproblem 4 (two
//! roots: flip and no flip), joint 5 then by subproblem 1, joint 6 the remaining angle
//! (subproblem 1). Up to 8 solutions. Only `atan2`s of dot products: near the wrist singularity
//! (axis 6 in line with axis 4, q5 -> 0) joint 4 comes from the small part of axis 6's target
//! off axis 4, which is accurate however small, so both wrists of every arm branch are found
//! there; exactly at it (q4 and q6 turn against each other) the pair with q4 at the reference q's
//! value and the one with q4 + pi are returned. Likewise joint 1 with the wrist centre on its
//! axis (the shoulder singularity of an arm without offset along axis 2).
//!
//! Branch labels (geometric, so they mean the same on every arm):
//! - `right arm` when the wrist centre lies ahead of joint 1's axis (on the side it is at q = 0,
//!   measured along the normal of axes 1 and 2 turned by q1), `left arm` when behind it;
//! - `elbow up` when the elbow (axis 3) lies above the line from the shoulder (axis 2) to the
//!   wrist centre, "above" meaning along joint 1's axis (axes 2 and 3 parallel); where axes 1
//!   and 2 meet instead, when the elbow bends positively about axis 3 (`(elbow - shoulder) x
//!   (wrist - elbow)` along it: see `bend_label`); for a prismatic third joint the two roots are
//!   `slide out` (the longer) and `slide in`;
//! - `no flip` when `(z4 x z5) . z6 >= 0` for the world directions of axes 4, 5, 6 (the sign of
//!   sin(q5) on a wrist that is singular at q5 = 0), `flip` otherwise.

use super::geometry::{
    any_perpendicular, intersection, line_distance, move_point, parallel, perp, rotv, sp1, sp1_cs,
    sp3, sp3_planar, sp4, Home, HomeAxis, GEOMETRY_TOLERANCE,
};
use super::Candidate;
use crate::error::{Error, Result};
use crate::transform::transform_point;
use nalgebra::{Matrix3, Matrix4, Vector3};

/// Joints 1-3 of one solution: values, `(cos, sin)` of each, and the arm and elbow labels.
#[derive(Debug, Clone, Copy)]
struct ArmSolution {
    q: [f64; 3],
    cs: [(f64, f64); 3],
    side: &'static str,
    elbow: &'static str,
}

impl Default for ArmSolution {
    fn default() -> Self {
        ArmSolution {
            q: [0.0; 3],
            cs: [(1.0, 0.0); 3],
            side: "",
            elbow: "",
        }
    }
}

#[derive(Debug, Clone, Copy)]
enum Arm {
    /// Axes 2 and 3 parallel.
    Parallel23,
    /// Axes 1 and 2 meet at this point.
    Intersect12(Vector3<f64>),
}

/// A recognised spherical-wrist arm.
#[derive(Debug, Clone)]
pub struct SphericalWrist {
    ax: [HomeAxis; 6],
    centre: Vector3<f64>,
    arm: Arm,
    home_inv: Matrix4<f64>,
    forward: Vector3<f64>,
    /// `(z4 x z5) . R(z5, q5) z6 = flip.0 + flip.1 cos q5 + flip.2 sin q5`.
    flip: (f64, f64, f64),
}

/// Coefficients of `(z4 x z5) . R(z5, q5) z6` as `a + b cos q5 + c sin q5`.
pub(crate) fn flip_coefficients(
    w4: &Vector3<f64>,
    w5: &Vector3<f64>,
    w6: &Vector3<f64>,
) -> (f64, f64, f64) {
    let u = w4.cross(w5);
    let (uk, vk) = (u.dot(w5), w6.dot(w5));
    (
        uk * vk,
        perp(&u, w5).dot(&perp(w6, w5)),
        w5.dot(&w6.cross(&u)),
    )
}

impl SphericalWrist {
    pub(crate) fn new(home: &Home) -> Result<SphericalWrist> {
        let ax: [HomeAxis; 6] = home
            .axes
            .as_slice()
            .try_into()
            .map_err(|_| Error::new("robot", "needs 6 joints"))?;
        if let Some(i) = (3..6).find(|&i| ax[i].prismatic) {
            return Err(Error::new(
                "robot",
                format!(
                    "joint {} is prismatic (a spherical wrist has three revolute joints)",
                    i + 1
                ),
            ));
        }
        let meet = |i: usize, j: usize| -> Result<Vector3<f64>> {
            if parallel(&ax[i].dir, &ax[j].dir) {
                return Err(Error::new(
                    "robot",
                    format!(
                        "axes {} and {} are parallel, so they cannot meet in a wrist centre",
                        i + 1,
                        j + 1
                    ),
                ));
            }
            let d = line_distance(&ax[i], &ax[j]);
            if d > GEOMETRY_TOLERANCE {
                return Err(Error::new(
                    "robot",
                    format!(
                        "axes {} and {} do not intersect (they are {d:.4} apart)",
                        i + 1,
                        j + 1
                    ),
                ));
            }
            intersection(&ax[i], &ax[j]).ok_or_else(|| Error::new("robot", "axes do not intersect"))
        };
        let c45 = meet(3, 4)?;
        let c56 = meet(4, 5)?;
        if (c45 - c56).norm() > GEOMETRY_TOLERANCE {
            return Err(Error::new(
                "robot",
                format!(
                    "axes 4 and 5 meet, and 5 and 6 meet, but {:.4} apart: no common wrist centre",
                    (c45 - c56).norm()
                ),
            ));
        }
        if ax[0].prismatic || ax[1].prismatic {
            return Err(Error::new(
                "robot",
                "joints 1 and 2 must be revolute for this closed form",
            ));
        }
        if parallel(&ax[0].dir, &ax[1].dir) {
            return Err(Error::new(
                "robot",
                "axes 1 and 2 are parallel (this closed form needs them to cross)",
            ));
        }
        let arm = if !ax[2].prismatic && parallel(&ax[1].dir, &ax[2].dir) {
            Arm::Parallel23
        } else if line_distance(&ax[0], &ax[1]) <= GEOMETRY_TOLERANCE {
            Arm::Intersect12(
                intersection(&ax[0], &ax[1])
                    .ok_or_else(|| Error::new("robot", "axes 1 and 2 do not intersect"))?,
            )
        } else {
            return Err(Error::new(
                "robot",
                format!(
                    "the wrist is spherical, but the first three joints fit no closed form here: axes 2 and 3 are not parallel and axes 1 and 2 do not intersect ({:.4} apart)",
                    line_distance(&ax[0], &ax[1])
                ),
            ));
        };
        let centre = c45;
        Ok(SphericalWrist {
            ax,
            centre,
            arm,
            home_inv: crate::transform::transform_inverse(&home.tool),
            forward: forward_direction(&ax[0], &ax[1], &centre),
            flip: flip_coefficients(&ax[3].dir, &ax[4].dir, &ax[5].dir),
        })
    }

    /// Candidates for `target`; at an exact shoulder or wrist singularity (joint 1 or joint 4
    /// free) the members of the self-motion nearest `reference` (see [`sp4`]).
    pub(crate) fn solve(&self, target: &Matrix4<f64>, reference: &[f64], out: &mut Vec<Candidate>) {
        let ax = &self.ax;
        let g = target * self.home_inv;
        let rg: Matrix3<f64> = g.fixed_view::<3, 3>(0, 0).into_owned();
        let pc = transform_point(&g, &self.centre);
        let (w1, w2, w3) = (ax[0].dir, ax[1].dir, ax[2].dir);
        let up = w1;
        let mut arms = [ArmSolution::default(); 4];
        let mut count = 0;
        match self.arm {
            Arm::Parallel23 => {
                let (r1, r2, r3) = (ax[0].point, ax[1].point, ax[2].point);
                for (th, c1, s1) in sp4(
                    &w2,
                    &w1,
                    &(pc - r1),
                    w2.dot(&(self.centre - r1)),
                    -reference[0],
                )
                .iter_cs()
                {
                    // th = -q1 undoes joint 1
                    let pp = r1 + rotv(&w1, c1, s1, &(pc - r1));
                    let side = self.side(c1, -s1, &pc);
                    let delta = perp(&(pp - r2), &w2).norm();
                    for (q3, c3, s3) in
                        sp3_planar(&w3, &(self.centre - r3), &(r2 - r3), delta).iter_cs()
                    {
                        let y = r3 + rotv(&w3, c3, s3, &(self.centre - r3));
                        let (q2, c2, s2) = sp1_cs(&w2, &(y - r2), &(pp - r2));
                        let elbow = r2 + rotv(&w2, c2, s2, &(r3 - r2));
                        arms[count] = ArmSolution {
                            q: [-th, q2, q3],
                            cs: [(c1, -s1), (c2, s2), (c3, s3)],
                            side,
                            elbow: elbow_label(&up, &w2, &r2, &elbow, &pp),
                        };
                        count += 1;
                    }
                }
            }
            Arm::Intersect12(r12) => {
                let delta = (pc - r12).norm();
                let r3 = ax[2].point;
                let mut q3s = [0.0; 2];
                let mut labels = ["", ""];
                let mut n3 = 0;
                if ax[2].prismatic {
                    // |c + t w3 - r12| = delta: t^2 + 2 b t + |c - r12|^2 - delta^2 = 0
                    let w = self.centre - r12;
                    let b = w3.dot(&w);
                    let disc = b * b - w.norm_squared() + delta * delta;
                    if disc >= -1e-12 * (1.0 + delta * delta) {
                        let s = disc.max(0.0).sqrt();
                        q3s = [-b + s, -b - s];
                        labels = ["slide out", "slide in"];
                        n3 = if s > 1e-12 { 2 } else { 1 };
                    }
                } else {
                    let t = sp3(&w3, &(self.centre - r3), &(r12 - r3), delta);
                    q3s = t.v;
                    n3 = t.n;
                }
                for (i, &q3) in q3s.iter().enumerate().take(n3) {
                    let (s3, c3) = if ax[2].prismatic {
                        (0.0, 1.0)
                    } else {
                        q3.sin_cos()
                    };
                    let y = if ax[2].prismatic {
                        self.centre + w3 * q3
                    } else {
                        r3 + rotv(&w3, c3, s3, &(self.centre - r3))
                    };
                    // R1 R2 (y - r12) = pc - r12: w1 . R2 (y - r12) = w1 . (pc - r12) gives joint 2
                    // (subproblem 4), then joint 1 by subproblem 1
                    let (p, q) = (y - r12, pc - r12);
                    for (q2, c2, s2) in sp4(&w1, &w2, &p, w1.dot(&q), reference[1]).iter_cs() {
                        let (q1, c1, s1) = sp1_cs(&w1, &rotv(&w2, c2, s2, &p), &q);
                        let elbow_tag = if ax[2].prismatic {
                            labels[i]
                        } else {
                            // with joint 1 undone: the wrist centre, the elbow (axis 3's point)
                            // and axis 3, turned by joint 2
                            let pp = r12 + rotv(&w1, c1, -s1, &(pc - r12));
                            let elbow = r12 + rotv(&w2, c2, s2, &(r3 - r12));
                            bend_label(&rotv(&w2, c2, s2, &w3), &r12, &elbow, &pp)
                        };
                        arms[count] = ArmSolution {
                            q: [q1, q2, q3],
                            cs: [(c1, s1), (c2, s2), (c3, s3)],
                            side: self.side(c1, s1, &pc),
                            elbow: elbow_tag,
                        };
                        count += 1;
                    }
                }
            }
        }
        let (w4, w5, w6) = (ax[3].dir, ax[4].dir, ax[5].dir);
        let v6 = any_perpendicular(&w6);
        // R4 R5 R6 = R123^T Rg: apply the inverse arm rotations to the two vectors needed
        let (a6, b6) = (rg * w6, rg * v6);
        for &ArmSolution {
            q: qa,
            cs,
            side,
            elbow,
        } in arms.iter().take(count)
        {
            let undo = |v: &Vector3<f64>| {
                let v = rotv(&w1, cs[0].0, -cs[0].1, v);
                let v = rotv(&w2, cs[1].0, -cs[1].1, &v);
                rotv(&w3, cs[2].0, -cs[2].1, &v)
            };
            let (rw6, rwv) = (undo(&a6), undo(&b6));
            // R4 R5 w6 = rw6, so w5 . R4^T rw6 = w5 . w6: joint 4 by subproblem 4 (th = -q4),
            // from dot products with the part of rw6 off axis 4, accurate however small it is
            // (near q5 = 0), then joint 5 by subproblem 1: no acos of a number near 1
            for (th, c4, s4) in sp4(&w5, &w4, &rw6, w5.dot(&w6), -reference[3]).iter_cs() {
                let y = rotv(&w4, c4, s4, &rw6);
                let (q5, c5, s5) = sp1_cs(&w5, &w6, &y);
                let x = rotv(&w5, c5, -s5, &rotv(&w4, c4, s4, &rwv));
                let q6 = sp1(&w6, &v6, &x);
                let flip = self.flip.0 + self.flip.1 * c5 + self.flip.2 * s5 < 0.0;
                out.push(Candidate {
                    q: [qa[0], qa[1], qa[2], -th, q5, q6],
                    branch: [side, elbow, if flip { "flip" } else { "no flip" }],
                });
            }
        }
    }

    /// The branch labels of a joint configuration, by the same geometric tests as [`Self::solve`].
    pub(crate) fn labels(&self, q: &[f64]) -> [&'static str; 3] {
        let ax = &self.ax;
        // the wrist centre with joint 1 undone (pp), and in the world (pc)
        let pp = move_point(&ax[1], q[1], &move_point(&ax[2], q[2], &self.centre));
        let pc = move_point(&ax[0], q[0], &pp);
        let (s1, c1) = q[0].sin_cos();
        let side = self.side(c1, s1, &pc);
        let elbow = match self.arm {
            Arm::Parallel23 => elbow_label(
                &ax[0].dir,
                &ax[1].dir,
                &ax[1].point,
                &move_point(&ax[1], q[1], &ax[2].point),
                &pp,
            ),
            Arm::Intersect12(r12) if ax[2].prismatic => {
                // the two roots of the slider lie either side of -b (see solve)
                if q[2] >= -ax[2].dir.dot(&(self.centre - r12)) {
                    "slide out"
                } else {
                    "slide in"
                }
            }
            Arm::Intersect12(r12) => {
                let (s2, c2) = q[1].sin_cos();
                bend_label(
                    &rotv(&ax[1].dir, c2, s2, &ax[2].dir),
                    &r12,
                    &move_point(&ax[1], q[1], &ax[2].point),
                    &pp,
                )
            }
        };
        let (s5, c5) = q[4].sin_cos();
        let flip = self.flip.0 + self.flip.1 * c5 + self.flip.2 * s5 < 0.0;
        [side, elbow, if flip { "flip" } else { "no flip" }]
    }

    /// The arm side for joint 1 at (cos q1, sin q1).
    fn side(&self, c1: f64, s1: f64, wrist: &Vector3<f64>) -> &'static str {
        side_label(&self.ax[0], &self.forward, c1, s1, wrist)
    }
}

/// The arm's forward direction at q = 0: the common normal of axes 1 and 2, pointing to the side
/// of axis 1 where `point` (the wrist) is.
pub(crate) fn forward_direction(
    a1: &HomeAxis,
    a2: &HomeAxis,
    point: &Vector3<f64>,
) -> Vector3<f64> {
    let f = a1.dir.cross(&a2.dir).normalize();
    if (point - a1.point).dot(&f) < -GEOMETRY_TOLERANCE {
        -f
    } else {
        f
    }
}

/// `right arm` if `wrist` lies ahead of axis 1 along `forward` turned by q1, else `left arm`.
pub(crate) fn side_label(
    a1: &HomeAxis,
    forward: &Vector3<f64>,
    c1: f64,
    s1: f64,
    wrist: &Vector3<f64>,
) -> &'static str {
    if (wrist - a1.point).dot(&rotv(&a1.dir, c1, s1, forward)) >= 0.0 {
        "right arm"
    } else {
        "left arm"
    }
}

/// For arms whose axes 1 and 2 meet and whose third joint is revolute: `elbow up` when the elbow
/// bends positively about axis 3 (`axis`, its direction where the elbow is), that is when
/// `(elbow - shoulder) x (wrist - elbow)` points along it, else `elbow down`. The two roots of
/// joint 3 always bend opposite ways (they mirror the wrist across the plane of axis 3 and the
/// shoulder), where "above the line from shoulder to wrist" along joint 1's axis need not tell
/// them apart: on the Panda's and the iiwa's chains with joint 7 held (this family reversed) it
/// did not, on a quarter and on all of the targets.
fn bend_label(
    axis: &Vector3<f64>,
    shoulder: &Vector3<f64>,
    elbow: &Vector3<f64>,
    wrist: &Vector3<f64>,
) -> &'static str {
    if axis.dot(&(elbow - shoulder).cross(&(wrist - elbow))) >= 0.0 {
        "elbow up"
    } else {
        "elbow down"
    }
}

/// `elbow up` if `elbow` lies on the `up` side of the line from `shoulder` to `wrist`, all seen in
/// the plane perpendicular to `k` (pass zero for no projection).
pub(crate) fn elbow_label(
    up: &Vector3<f64>,
    k: &Vector3<f64>,
    shoulder: &Vector3<f64>,
    elbow: &Vector3<f64>,
    wrist: &Vector3<f64>,
) -> &'static str {
    let v = perp(&(wrist - shoulder), k);
    let u = perp(&(elbow - shoulder), k);
    let vv = v.norm_squared();
    let off = if vv > 1e-300 {
        u - v * (u.dot(&v) / vv)
    } else {
        u
    };
    if off.dot(up) >= 0.0 {
        "elbow up"
    } else {
        "elbow down"
    }
}
