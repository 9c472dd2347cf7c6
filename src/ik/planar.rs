//! Planar arms: every joint axis parallel (planar 2R, the lecture's 3R, and the same with one
//! slider along the axes, e.g. the RRP arm or a SCARA such as the Cobra 600).
//!
//! The lecture's method, in world-frame form: with three revolute joints the orientation gives
//! `phi = theta_1 + theta_2 + theta_3` (signed by each axis's direction); the last revolute axis's
//! point (the "wrist") is then placed by a 2R arm, whose elbow angle satisfies
//! `cos(theta_2) = kappa = (r^2 - a_1^2 - a_2^2) / (2 a_1 a_2)` with two real roots when
//! `|kappa| < 1` (elbow up and down), one when `|kappa| = 1` (stretched or folded), none beyond
//! (out of reach). With two revolute joints the task is the tool point only (the orientation of a
//! 2R arm follows from its position). A slider along the axes commutes with the rotations, so its
//! value is the target's offset along the axes.
//!
//! Branch: `"elbow up"` when, looking down joint 1's axis, the elbow lies on the
//! counter-clockwise side of the line from joint 1's axis to the wrist point.

use super::geometry::{
    any_perpendicular, move_point, parallel, perp, rot, sp1, sp3_planar, Home, HomeAxis,
};
use super::Candidate;
use crate::chain::Robot;
use crate::error::{Error, Result};
use crate::transform::transform_point;
use nalgebra::{Matrix4, Vector3};

/// A recognised planar arm.
#[derive(Debug, Clone)]
pub struct Planar {
    revolute: Vec<usize>,
    slider: Option<usize>,
    axes: Vec<HomeAxis>,
    /// `M^-1`, the inverse of the home tool pose.
    home_inv: Matrix4<f64>,
    home_tool_point: Vector3<f64>,
}

impl Planar {
    pub(crate) fn new(robot: &Robot, home: &Home) -> Result<Planar> {
        let n = robot.dof();
        let axes = &home.axes;
        if n < 2 || axes.len() != n {
            return Err(Error::new(
                "robot",
                "a planar arm needs at least two joints",
            ));
        }
        let k = axes[0].dir;
        if let Some(i) = axes.iter().position(|a| !parallel(&a.dir, &k)) {
            let angle = k.dot(&axes[i].dir).clamp(-1.0, 1.0).acos().to_degrees();
            return Err(Error::new(
                "robot",
                format!(
                    "not all axes parallel: joint {}'s axis is at {angle:.1} deg to joint 1's",
                    i + 1
                ),
            ));
        }
        let revolute: Vec<usize> = (0..n).filter(|&i| !axes[i].prismatic).collect();
        let sliders: Vec<usize> = (0..n).filter(|&i| axes[i].prismatic).collect();
        if !(2..=3).contains(&revolute.len()) || sliders.len() > 1 {
            return Err(Error::new(
                "robot",
                format!("all axes are parallel, but a planar closed form needs 2 or 3 revolute joints and at most one slider (this arm has {} and {})", revolute.len(), sliders.len()),
            ));
        }
        let home_inv = crate::transform::transform_inverse(&home.tool);
        let home_tool_point = Vector3::new(home.tool[(0, 3)], home.tool[(1, 3)], home.tool[(2, 3)]);
        Ok(Planar {
            revolute,
            slider: sliders.first().copied(),
            axes: axes.clone(),
            home_inv,
            home_tool_point,
        })
    }

    /// Position always; orientation too with three revolute joints.
    pub(crate) fn task_mask(&self) -> [f64; 6] {
        let o = if self.revolute.len() == 3 { 1.0 } else { 0.0 };
        [1.0, 1.0, 1.0, o, o, o]
    }

    /// The branch label of a joint configuration, by the same geometric test as [`Self::solve`].
    pub(crate) fn labels(&self, q: &[f64]) -> [&'static str; 3] {
        let k = self.axes[0].dir;
        let (ia, ib) = (self.revolute[0], self.revolute[1]);
        let (a, b) = (&self.axes[ia], &self.axes[ib]);
        // the point the 2R arm places: the last revolute axis's point, or the tool point
        let x = self
            .revolute
            .get(2)
            .map_or(self.home_tool_point, |&c| self.axes[c].point);
        let x = self.slider.map_or(x, |s| x + self.axes[s].dir * q[s]);
        let xt = move_point(a, q[ia], &move_point(b, q[ib], &x));
        let elbow = move_point(a, q[ia], &b.point);
        let up = k.dot(&(xt - a.point).cross(&(elbow - a.point))) >= 0.0;
        ["", if up { "elbow up" } else { "elbow down" }, ""]
    }

    pub(crate) fn solve(&self, target: &Matrix4<f64>, out: &mut Vec<Candidate>) {
        let g = target * self.home_inv;
        let k = self.axes[0].dir;
        let (ia, ib) = (self.revolute[0], self.revolute[1]);
        let (a, b) = (&self.axes[ia], &self.axes[ib]);
        // the point the 2R arm places, at home (x) and at the target (xt)
        let (x, xt, phi) = if self.revolute.len() == 3 {
            let c = &self.axes[self.revolute[2]];
            let rg = g.fixed_view::<3, 3>(0, 0).into_owned();
            let v = any_perpendicular(&k);
            (
                c.point,
                transform_point(&g, &c.point),
                sp1(&k, &v, &(rg * v)),
            )
        } else {
            (
                self.home_tool_point,
                Vector3::new(target[(0, 3)], target[(1, 3)], target[(2, 3)]),
                0.0,
            )
        };
        let mut q = [0.0; 6];
        // the slider commutes with rotations about parallel axes: it supplies the offset along k
        let x = match self.slider {
            Some(s) => {
                let d = self.axes[s].dir;
                q[s] = d.dot(&(xt - x));
                x + d * q[s]
            }
            None => x,
        };
        let delta = perp(&(xt - a.point), &k).norm();
        for qb in sp3_planar(&b.dir, &(x - b.point), &(a.point - b.point), delta).iter() {
            let y = b.point + rot(&b.dir, qb) * (x - b.point);
            let qa = sp1(&a.dir, &(y - a.point), &(xt - a.point));
            q[ia] = qa;
            q[ib] = qb;
            if let Some(&ic) = self.revolute.get(2) {
                let sum = a.dir.dot(&k) * qa + b.dir.dot(&k) * qb;
                q[ic] = self.axes[ic].dir.dot(&k) * (phi - sum);
            }
            let elbow = a.point + rot(&a.dir, qa) * (b.point - a.point);
            let up = k.dot(&(xt - a.point).cross(&(elbow - a.point))) >= 0.0;
            out.push(Candidate {
                q,
                branch: ["", if up { "elbow up" } else { "elbow down" }, ""],
            });
        }
    }
}
