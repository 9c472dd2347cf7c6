//! A DH table for any serial chain: the frames placed on the joint axes by the DH rules.
//!
//! [`Robot::dh_description`] takes the chain's joint axes at `q = 0` as lines in the world frame
//! (point `p_i`, unit direction `u_i`, in the direction positive q turns or slides) and places
//! frames on them:
//!
//! - **z along each axis, in its own direction**, so every joint keeps its sign and the derived
//!   robot takes the same q. Constant offsets go into theta (revolute) or d (prismatic).
//! - **x along the common normal** `N_i` of consecutive axes i and i+1 (0-based), directed from
//!   axis i towards axis i+1 (so `a >= 0`). For axes that intersect, `x = u_i x u_{i+1}` and
//!   `a = 0`.
//! - **Degenerate pairs**, by the rule that makes d zero (as Craig does). Parallel axes have a
//!   common normal at every height: take the one through the point where the previous normal meets
//!   axis i (for the first axis: the foot of the base origin on it), so the d between them is 0.
//!   Coincident axes (parallel and on one line) also leave the direction of x free: keep the
//!   previous x, so theta's offset and a are 0 as well.
//!
//! Standard DH (`A_i = Rz Tz Tx Rx`): frame i-1 has its z on axis i, so frame k (k = 1..n-1) sits
//! where `N_{k-1}` meets axis k with x along it. Frame 0 is the base frame itself when its z axis
//! is axis 1 (the usual case, base = identity), else the frame on axis 1 at the foot of `N_0`
//! with x along it (theta_1 = d_1 = 0; the derived base holds the rest). Frame n (whose z is
//! free) is put at the tool point with z along axis n and x towards the tool point from axis n
//! (or along the tool's x when the tool point is on the axis), so the flange distance shows as
//! `d_n`, as in the usual tables, and the tool transform is a pure rotation.
//!
//! Modified DH (Craig, `A_i = Rx Tx Rz Tz`): frame k has its z on axis k, its origin at the foot of
//! `N_k` on it and x along `N_k` (k = 1..n-1); frame n has x parallel to frame n-1's and its
//! origin where `N_{n-1}` meets axis n (theta_n = d_n = 0). Frame 0 is the base frame when its x
//! axis is a common normal of its z axis and axis 1 (in particular when its z axis is axis 1),
//! else frame 1 at q = 0 (a_0 = alpha_0 = 0). The tool transform holds what is left.
//!
//! Either way the derived robot's `fkine(q)` equals the chain's for every q: each step is checked
//! against the chain at a few q before the table is returned, and a chain too close to a
//! degenerate case for the rules (axes almost but not exactly parallel, far apart) is refused.

use crate::chain::{Convention, Link, Robot};
use crate::error::{Error, Result};
use nalgebra::{Matrix3, Matrix4, Vector3};

/// Directions closer than this (sine of the angle) are parallel.
const PARALLEL: f64 = 1e-10;

/// A DH frame in the world frame: origin and unit x and z (y = z x x).
#[derive(Clone, Copy)]
struct Frame {
    o: Vector3<f64>,
    x: Vector3<f64>,
    z: Vector3<f64>,
}

impl Frame {
    fn matrix(&self) -> Matrix4<f64> {
        let r = Matrix3::from_columns(&[self.x, self.z.cross(&self.x), self.z]);
        let mut m = r.to_homogeneous();
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.o);
        m
    }

    fn of(m: &Matrix4<f64>) -> Frame {
        Frame {
            o: m.fixed_view::<3, 1>(0, 3).into(),
            x: m.fixed_view::<3, 1>(0, 0).into(),
            z: m.fixed_view::<3, 1>(0, 2).into(),
        }
    }
}

/// The common normal of axes i and i+1: its feet on each, and its direction.
#[derive(Clone, Copy)]
struct Normal {
    on_this: Vector3<f64>,
    on_next: Vector3<f64>,
    x: Vector3<f64>,
}

/// The unit vector along the part of `v` perpendicular to unit `u`, if that part is not tiny.
fn perpendicular_unit(v: &Vector3<f64>, u: &Vector3<f64>, tiny: f64) -> Option<Vector3<f64>> {
    let w = v - u * u.dot(v);
    let n = w.norm();
    (n > tiny).then(|| w / n)
}

/// The common normals of consecutive axes, by the rules in the module docs. `start` is the
/// reference point on axis 0 and `start_x` the direction to keep for coincident axes there.
fn common_normals(
    axes: &[(Vector3<f64>, Vector3<f64>)],
    start: Vector3<f64>,
    start_x: Vector3<f64>,
    tiny: f64,
) -> Vec<Normal> {
    let mut normals = Vec::with_capacity(axes.len().saturating_sub(1));
    let (mut reference, mut previous_x) = (start, start_x);
    for w in axes.windows(2) {
        let ((p, u), (q, v)) = (w[0], w[1]);
        let c = u.cross(&v);
        let normal = if c.norm() > PARALLEL {
            // skew or intersecting: the feet of the shortest segment between the lines, from the
            // cross product c (|c|^2, not 1 - (u . v)^2: axes 3e-8 rad from parallel left that
            // difference with no correct digits, and the feet 3 cm off on ARMAR-4's legs)
            let r = q - p;
            let den = c.norm_squared();
            let s = r.cross(&v).dot(&c) / den;
            let t = r.cross(&u).dot(&c) / den;
            let (on_this, on_next) = (p + u * s, q + v * t);
            let mut x = c.normalize();
            if (on_next - on_this).dot(&x) < -tiny {
                x = -x;
            }
            Normal {
                on_this,
                on_next,
                x,
            }
        } else {
            // parallel: the normal through the reference point
            let on_next = q + v * v.dot(&(reference - q));
            let x = perpendicular_unit(&(on_next - reference), &u, tiny)
                .or_else(|| perpendicular_unit(&previous_x, &u, 1e-6))
                .unwrap_or_else(|| crate::ik::geometry::any_perpendicular(&u));
            Normal {
                on_this: reference,
                on_next,
                x,
            }
        };
        reference = normal.on_next;
        previous_x = normal.x;
        normals.push(normal);
    }
    normals
}

/// `atan2` of the signed angle from unit `a` to unit `b` about unit `k` (both perpendicular to
/// `k`).
fn angle_about(a: &Vector3<f64>, b: &Vector3<f64>, k: &Vector3<f64>) -> f64 {
    a.cross(b).dot(k).atan2(a.dot(b))
}

impl Robot {
    /// The chain as a DH robot in `convention` (rules in the module docs): same joint types, limits
    /// and named configurations, with base and tool such that its `fkine(q)` equals this robot's
    /// for every q. Works for DH robots too (it converts between conventions).
    pub fn dh_description(&self, convention: Convention) -> Result<Robot> {
        let n = self.dof();
        let zeros = vec![0.0; n];
        let (axes, tool_pose) = self.joint_axes(&zeros)?;
        let lines: Vec<(Vector3<f64>, Vector3<f64>)> = axes
            .iter()
            .map(|a| (a.origin, a.direction.normalize()))
            .collect();
        let scale = 1.0
            + lines
                .iter()
                .map(|(p, _)| p.norm())
                .fold(tool_pose.fixed_view::<3, 1>(0, 3).norm(), f64::max);
        let tiny = 1e-10 * scale;
        let base = Frame::of(&self.base);
        let tool = Frame::of(&tool_pose);
        let (p0, u0) = lines[0];
        let on_axis = |f: &Frame, (p, u): (Vector3<f64>, Vector3<f64>)| {
            (f.z - u).norm() < PARALLEL && (f.o - p - u * u.dot(&(f.o - p))).norm() < tiny
        };
        let foot0 = p0 + u0 * u0.dot(&(base.o - p0));
        let start_x = perpendicular_unit(&base.x, &u0, 1e-6)
            .unwrap_or_else(|| crate::ik::geometry::any_perpendicular(&u0));
        let normals = common_normals(&lines, foot0, start_x, tiny);
        // the x to keep when nothing else fixes it: the last normal's, or the base's for one joint
        let last_x = normals.last().map_or(start_x, |nm| nm.x);
        let (p_last, u_last) = lines[n - 1];
        let last_foot = normals.last().map_or(foot0, |nm| nm.on_next);

        let mut frames: Vec<Frame> = Vec::with_capacity(n + 1);
        match convention {
            Convention::Standard => {
                frames.push(if on_axis(&base, lines[0]) {
                    base
                } else {
                    let (o, x) = normals
                        .first()
                        .map_or((foot0, start_x), |nm| (nm.on_this, nm.x));
                    Frame { o, x, z: u0 }
                });
                for k in 1..n {
                    let nm = &normals[k - 1];
                    frames.push(Frame {
                        o: nm.on_next,
                        x: nm.x,
                        z: lines[k].1,
                    });
                }
                // frame n at the tool point, z along axis n
                let d = tool.o - p_last;
                let x = perpendicular_unit(&d, &u_last, tiny)
                    .or_else(|| perpendicular_unit(&tool.x, &u_last, 1e-6))
                    .or_else(|| perpendicular_unit(&tool.z.cross(&tool.x), &u_last, 1e-6))
                    .unwrap_or(last_x);
                frames.push(Frame {
                    o: tool.o,
                    x,
                    z: u_last,
                });
            }
            Convention::Modified => {
                let base_fits = (base.x.dot(&u0)).abs() < PARALLEL && {
                    // the base x line meets axis 1 (or axis 1 is the base z line)
                    let w = p0 - base.o;
                    let c = base.x.cross(&u0);
                    if c.norm() > PARALLEL {
                        (w.dot(&c) / c.norm()).abs() < tiny
                    } else {
                        false
                    }
                } || on_axis(&base, lines[0]);
                let first = normals.first().map_or(
                    Frame {
                        o: last_foot,
                        x: last_x,
                        z: u0,
                    },
                    |nm| Frame {
                        o: nm.on_this,
                        x: nm.x,
                        z: u0,
                    },
                );
                frames.push(if base_fits { base } else { first });
                for k in 0..n - 1 {
                    let nm = &normals[k];
                    frames.push(Frame {
                        o: nm.on_this,
                        x: nm.x,
                        z: lines[k].1,
                    });
                }
                frames.push(Frame {
                    o: last_foot,
                    x: perpendicular_unit(&last_x, &u_last, 1e-6).unwrap_or(last_x),
                    z: u_last,
                });
            }
        }

        let links: Vec<Link> = (1..=n)
            .map(|k| {
                let (f, g) = (&frames[k - 1], &frames[k]);
                let r = g.o - f.o;
                let (a, alpha, d, theta) = match convention {
                    Convention::Standard => (
                        r.dot(&g.x),
                        angle_about(&f.z, &g.z, &g.x),
                        r.dot(&f.z),
                        angle_about(&f.x, &g.x, &f.z),
                    ),
                    Convention::Modified => (
                        r.dot(&f.x),
                        angle_about(&f.z, &g.z, &f.x),
                        r.dot(&g.z),
                        angle_about(&f.x, &g.x, &g.z),
                    ),
                };
                let own = &self.links[k - 1];
                Link {
                    joint: own.joint,
                    a: clean(a, tiny),
                    alpha: clean(alpha, 1e-13),
                    d: clean(d, tiny),
                    theta: clean(theta, 1e-13),
                    qlim: own.qlim,
                }
            })
            .collect();
        let frame_n = frames[n].matrix();
        // frame n is rigid, so its inverse exists; the product is rigid to rounding
        let derived_tool = crate::transform::transform_inverse(&frame_n) * tool_pose;
        let mut robot = Robot::new(
            &self.name,
            convention,
            links,
            frames[0].matrix(),
            derived_tool,
        )?;
        robot.configurations = self.configurations.clone();
        robot.source = Some(match &self.source {
            Some(s) => format!("{} DH derived from {s}", convention.as_str()),
            None => format!("{} DH derived from {}", convention.as_str(), self.name),
        });
        self.check_same_fkine(&robot, 1e-9 * scale)?;
        Ok(robot)
    }

    /// Errors unless `other` has this robot's fkine at q = 0 and at a few spread q.
    fn check_same_fkine(&self, other: &Robot, tolerance: f64) -> Result<()> {
        let n = self.dof();
        for trial in 0..4 {
            let q: Vec<f64> = (0..n)
                .map(|i| {
                    if trial == 0 {
                        0.0
                    } else {
                        // fixed, spread values (no randomness: the check is reproducible)
                        (0.7 * (i as f64 + 1.0) * trial as f64 + 0.3 * trial as f64).sin() * 1.3
                    }
                })
                .collect();
            let (a, b) = (self.fkine(&q)?, other.fkine(&q)?);
            if (a - b).abs().max() > tolerance {
                return Err(Error::new(
                    "convention",
                    format!(
                        "the {} DH table derived for this chain does not reproduce its forward kinematics (axes almost, but not exactly, parallel or intersecting?)",
                        other.convention.as_str()
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// `x`, or 0 when it is within `tiny` of 0 (rounding noise of the construction).
fn clean(x: f64, tiny: f64) -> f64 {
    if x.abs() < tiny {
        0.0
    } else {
        x
    }
}
