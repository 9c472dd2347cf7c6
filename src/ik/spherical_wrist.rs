//! Six-joint arms whose last three axes meet in a point (Pieper's spherical wrist): the wrist
//! centre's position depends on joints 1-3 only, the orientation then fixes joints 4-6.
//!
//! Recognised from the joint axes (so from a DH table in either convention), not per model.
//! The position part has two forms:
//! - axes 2 and 3 parallel (Puma 560, IRB 140, KR5): joint 1 from the wrist centre's offset
//!   along axis 2 (Paden-Kahan subproblem 4, two roots: right and left arm), then a planar 2R
//!   problem for joints 2 and 3 (subproblem 3, the lecture's kappa: elbow up and down);
//! - axes 1 and 2 intersecting (Stanford arm, prismatic or revolute third joint): joint 3 from the
//!   wrist centre's distance to that point, then joints 1 and 2 by subproblem 2.
//!
//! The wrist: joints 4 and 5 turn axis 6 onto its target direction (subproblem 2, two roots:
//! flip and no flip), joint 6 the remaining angle (subproblem 1). Up to 8 solutions.
//!
//! Branch labels (geometric, so they mean the same on every arm):
//! - `right arm` when the wrist centre lies ahead of joint 1's axis (on the side it is at q = 0,
//!   measured along the normal of axes 1 and 2 turned by q1), `left arm` when behind it;
//! - `elbow up` when the elbow (axis 3) lies above the line from the shoulder (axis 2) to the
//!   wrist centre, "above" meaning along joint 1's axis; for a prismatic third joint the two roots
//!   are `slide out` (the longer) and `slide in`;
//! - `no flip` when `(z4 x z5) . z6 >= 0` for the world directions of axes 4, 5, 6 (the sign of
//!   sin(q5) on a wrist that is singular at q5 = 0), `flip` otherwise.

use super::geometry::{intersection, line_distance, parallel, perp, rot, sp1, sp2, sp3, sp3_planar, sp4, Home, HomeAxis, GEOMETRY_TOLERANCE};
use super::planar::{any_perpendicular, transform_point};
use super::Candidate;
use crate::error::{Error, Result};
use nalgebra::{Matrix3, Matrix4, Vector3};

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
}

impl SphericalWrist {
    pub(crate) fn new(home: &Home) -> Result<SphericalWrist> {
        let ax: [HomeAxis; 6] = home.axes.as_slice().try_into().map_err(|_| Error::new("robot", "needs 6 joints"))?;
        if let Some(i) = (3..6).find(|&i| ax[i].prismatic) {
            return Err(Error::new("robot", format!("joint {} is prismatic (a spherical wrist has three revolute joints)", i + 1)));
        }
        let meet = |i: usize, j: usize| -> Result<Vector3<f64>> {
            if parallel(&ax[i].dir, &ax[j].dir) {
                return Err(Error::new("robot", format!("axes {} and {} are parallel, so they cannot meet in a wrist centre", i + 1, j + 1)));
            }
            let d = line_distance(&ax[i], &ax[j]);
            if d > GEOMETRY_TOLERANCE {
                return Err(Error::new("robot", format!("axes {} and {} do not intersect (they are {d:.4} apart)", i + 1, j + 1)));
            }
            intersection(&ax[i], &ax[j]).ok_or_else(|| Error::new("robot", "axes do not intersect"))
        };
        let c45 = meet(3, 4)?;
        let c56 = meet(4, 5)?;
        if (c45 - c56).norm() > GEOMETRY_TOLERANCE {
            return Err(Error::new("robot", format!("axes 4 and 5 meet, and 5 and 6 meet, but {:.4} apart: no common wrist centre", (c45 - c56).norm())));
        }
        if ax[0].prismatic || ax[1].prismatic {
            return Err(Error::new("robot", "joints 1 and 2 must be revolute for this closed form"));
        }
        if parallel(&ax[0].dir, &ax[1].dir) {
            return Err(Error::new("robot", "axes 1 and 2 are parallel (this closed form needs them to cross)"));
        }
        let arm = if !ax[2].prismatic && parallel(&ax[1].dir, &ax[2].dir) {
            Arm::Parallel23
        } else if line_distance(&ax[0], &ax[1]) <= GEOMETRY_TOLERANCE {
            Arm::Intersect12(intersection(&ax[0], &ax[1]).ok_or_else(|| Error::new("robot", "axes 1 and 2 do not intersect"))?)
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
        Ok(SphericalWrist { ax, centre, arm, home_inv: crate::transform::transform_inverse(&home.tool), forward: forward_direction(&ax[0], &ax[1], &centre) })
    }

    pub(crate) fn solve(&self, target: &Matrix4<f64>, out: &mut Vec<Candidate>) {
        let ax = &self.ax;
        let g = target * self.home_inv;
        let rg: Matrix3<f64> = g.fixed_view::<3, 3>(0, 0).into_owned();
        let pc = transform_point(&g, &self.centre);
        let (w1, w2, w3) = (ax[0].dir, ax[1].dir, ax[2].dir);
        let up = w1;
        let mut arms: [([f64; 3], &'static str, &'static str); 4] = [([0.0; 3], "", ""); 4];
        let mut count = 0;
        match self.arm {
            Arm::Parallel23 => {
                let r1 = ax[0].point;
                for th in sp4(&w2, &w1, &(pc - r1), w2.dot(&(self.centre - r1))).iter() {
                    let q1 = -th;
                    let pp = r1 + rot(&w1, th) * (pc - r1);
                    let (r2, r3) = (ax[1].point, ax[2].point);
                    let delta = perp(&(pp - r2), &w2).norm();
                    for q3 in sp3_planar(&w3, &(self.centre - r3), &(r2 - r3), delta).iter() {
                        let y = r3 + rot(&w3, q3) * (self.centre - r3);
                        let q2 = sp1(&w2, &(y - r2), &(pp - r2));
                        let elbow = r2 + rot(&w2, q2) * (r3 - r2);
                        arms[count] = ([q1, q2, q3], self.side(q1, &pc), elbow_label(&up, &w2, &r2, &elbow, &pp));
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
                    let y = if ax[2].prismatic { self.centre + w3 * q3 } else { r3 + rot(&w3, q3) * (self.centre - r3) };
                    let (pairs, np) = sp2(&w1, &w2, &(y - r12), &(pc - r12));
                    for &(q1, q2) in pairs.iter().take(np) {
                        let elbow_tag = if ax[2].prismatic {
                            labels[i]
                        } else {
                            let pp = r12 + rot(&w1, -q1) * (pc - r12);
                            let elbow = r12 + rot(&w2, q2) * (r3 - r12);
                            elbow_label(&up, &Vector3::zeros(), &r12, &elbow, &pp)
                        };
                        arms[count] = ([q1, q2, q3], self.side(q1, &pc), elbow_tag);
                        count += 1;
                    }
                }
            }
        }
        let (w4, w5, w6) = (ax[3].dir, ax[4].dir, ax[5].dir);
        let v6 = any_perpendicular(&w6);
        for &(qa, side, elbow) in arms.iter().take(count) {
            let r3 = if ax[2].prismatic { Matrix3::identity() } else { rot(&w3, qa[2]) };
            let r123 = rot(&w1, qa[0]) * rot(&w2, qa[1]) * r3;
            let rw = r123.transpose() * rg;
            let (pairs, np) = sp2(&w4, &w5, &w6, &(rw * w6));
            for &(q4, q5) in pairs.iter().take(np) {
                let r45 = rot(&w4, q4) * rot(&w5, q5);
                let q6 = sp1(&w6, &v6, &(r45.transpose() * rw * v6));
                let flip = w4.cross(&w5).dot(&(rot(&w5, q5) * w6)) < 0.0;
                out.push(Candidate { q: [qa[0], qa[1], qa[2], q4, q5, q6], branch: [side, elbow, if flip { "flip" } else { "no flip" }] });
            }
        }
    }

    fn side(&self, q1: f64, wrist: &Vector3<f64>) -> &'static str {
        side_label(&self.ax[0], &self.forward, q1, wrist)
    }
}

/// The arm's forward direction at q = 0: the common normal of axes 1 and 2, pointing to the side
/// of axis 1 where `point` (the wrist) is.
pub(crate) fn forward_direction(a1: &HomeAxis, a2: &HomeAxis, point: &Vector3<f64>) -> Vector3<f64> {
    let f = a1.dir.cross(&a2.dir).normalize();
    if (point - a1.point).dot(&f) < -GEOMETRY_TOLERANCE {
        -f
    } else {
        f
    }
}

/// `right arm` if `wrist` lies ahead of axis 1 along `forward` turned by q1, else `left arm`.
pub(crate) fn side_label(a1: &HomeAxis, forward: &Vector3<f64>, q1: f64, wrist: &Vector3<f64>) -> &'static str {
    if (wrist - a1.point).dot(&(rot(&a1.dir, q1) * forward)) >= 0.0 {
        "right arm"
    } else {
        "left arm"
    }
}

/// `elbow up` if `elbow` lies on the `up` side of the line from `shoulder` to `wrist`, all seen in
/// the plane perpendicular to `k` (pass zero for no projection).
pub(crate) fn elbow_label(up: &Vector3<f64>, k: &Vector3<f64>, shoulder: &Vector3<f64>, elbow: &Vector3<f64>, wrist: &Vector3<f64>) -> &'static str {
    let v = perp(&(wrist - shoulder), k);
    let u = perp(&(elbow - shoulder), k);
    let vv = v.norm_squared();
    let off = if vv > 1e-300 { u - v * (u.dot(&v) / vv) } else { u };
    if off.dot(up) >= 0.0 {
        "elbow up"
    } else {
        "elbow down"
    }
}
