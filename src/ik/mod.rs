//! Inverse kinematics: every closed-form solution where one exists, numerical solvers elsewhere,
//! and an honest status always.
//!
//! - [`Robot::ikine_all`] returns every closed-form solution, each with its branch label, for
//!   arms it recognises from their joint axes (so from a DH table in either convention):
//!   planar arms with parallel axes ([`planar`]: 2R position, 3R pose `(x, y, phi)`, an optional
//!   slider along the axes), 6-joint arms with a spherical wrist ([`spherical_wrist`]: Puma 560,
//!   IRB 140, KR5, Stanford arm) and 6-joint arms with three consecutive parallel axes
//!   ([`parallel_axes`]: the UR family), the same families on the inverse chain (`reduced`),
//!   and in the full build any other six revolute joints ([`general_6r`]: Raghavan & Roth's
//!   elimination, at most 16 solutions). An arm that fits none gets an error saying which
//!   condition failed.
//! - [`Robot::ikine`] runs a numerical solver ([`numeric`]: Levenberg-Marquardt, Newton-Raphson
//!   with the pseudo-inverse, Jacobian transpose, cyclic coordinate descent) with masks, joint
//!   limits, seeded restarts and budgets, and reports `success` only for a q that reaches the
//!   target within tolerance and limits (checked by forward kinematics of the returned q).
//!
//! Conventions: angles in radians, lengths in the robot's units; the target is the tool pose
//! `fkine(q)` (base and tool included). Errors are `[position; orientation]` in the world frame:
//! `p_target - p` and the rotation vector (axis times angle) of `R_target R^T`, so mask entries are
//! `[x, y, z, rx, ry, rz]` in world axes. Revolute joints are never wrapped blindly: a solution is
//! moved by whole turns only to bring it within limits or nearer the reference q; a prismatic
//! joint keeps its true value.

pub(crate) mod atan2;
#[cfg(feature = "extras")]
pub mod general_6r;
pub mod geometry;
pub mod numeric;
pub mod parallel_axes;
#[cfg(feature = "extras")]
pub mod parallel_skew;
pub mod planar;
pub(crate) mod reduced;
pub mod spherical_wrist;
pub mod srs;

use crate::chain::{Joint, Robot};
use crate::error::{Error, Result};
use crate::rounding;
use crate::scratch::Scratch;
use nalgebra::{Matrix3, Matrix4, Vector3};
use std::f64::consts::{PI, TAU};

pub use numeric::{IkMethod, IkOptions};

/// How a numerical solve ended; [`IkReport::reason`] says the same in words, with the numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IkStatus {
    /// `fkine(q)` reaches the target within tolerance and q is within the joint limits: the
    /// only status with `success`.
    Reached,
    /// The target lies farther from the shoulder than the links reach (decided before any
    /// iteration).
    Unreachable,
    /// Some attempt reached the pose only with joints beyond their limits, and none within; or
    /// every attempt missed and each of the arm's closed-form solutions has a joint beyond its
    /// limits (for a 7-joint arm, at the free joint's values tried).
    OutsideLimits,
    /// The time budget ran out first (the search was cut short, so a larger budget may succeed).
    TimeBudgetExhausted,
    /// Every attempt used up its iterations or stalled, and the restarts ran out.
    AttemptsExhausted,
}

impl IkStatus {
    /// Every status, in declaration order (the binding hands their names to JS once).
    pub const ALL: [IkStatus; 5] = [
        IkStatus::Reached,
        IkStatus::Unreachable,
        IkStatus::OutsideLimits,
        IkStatus::TimeBudgetExhausted,
        IkStatus::AttemptsExhausted,
    ];

    /// `"reached"`, `"unreachable"`, `"outsideLimits"`, `"timeBudgetExhausted"` or
    /// `"attemptsExhausted"`.
    pub fn as_str(self) -> &'static str {
        match self {
            IkStatus::Reached => "reached",
            IkStatus::Unreachable => "unreachable",
            IkStatus::OutsideLimits => "outsideLimits",
            IkStatus::TimeBudgetExhausted => "timeBudgetExhausted",
            IkStatus::AttemptsExhausted => "attemptsExhausted",
        }
    }
}

impl serde::Serialize for IkStatus {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

/// Pose error of `q` against a target: position in length units, orientation in radians.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Residual {
    /// `|p_target - p|` over the position components the mask selects.
    pub position: f64,
    /// Rotation angle of `R_target R^T` (over the orientation components the mask selects).
    pub orientation: f64,
}

/// One closed-form solution.
#[derive(Debug, Clone, PartialEq)]
pub struct IkSolution {
    /// Joint values (radians / length units), moved by whole turns into limits when possible.
    pub q: Vec<f64>,
    /// Branch, e.g. `"right arm, elbow up, no flip"` (see the solver modules for the definitions).
    pub branch: String,
    /// True if every joint is within its limits.
    pub within_limits: bool,
    /// Pose error of `fkine(q)` against the target, recomputed by forward kinematics.
    pub residual: Residual,
}

/// The result of [`Robot::ikine`].
#[derive(Debug, Clone, PartialEq)]
pub struct IkReport {
    /// The best joint values found (the solution when `success`).
    pub q: Vec<f64>,
    /// True only if `fkine(q)` reaches the target within tolerance (masked components) and q is
    /// within the joint limits (`status` is then [`IkStatus::Reached`]).
    pub success: bool,
    /// How the solve ended, for callers that branch on it (`reason` has the words).
    pub status: IkStatus,
    /// Solver iterations over all attempts.
    pub iterations: usize,
    /// Attempts after the first (random seeds).
    pub restarts: usize,
    /// Recomputed error of `fkine(q)`.
    pub residual: Residual,
    /// What happened, in words a student can act on.
    pub reason: String,
    /// `"lm"`, `"nr"`, `"jt"` or `"ccd"`.
    pub method: IkMethod,
    /// The closed-form branch of q when the arm has a closed form (see [`Robot::ikine_all`]).
    pub branch: Option<String>,
}

/// The pose error `[p_t - p; log(R_t R^T)]` (world frame) between a 4x4 `t` (column-major, 16)
/// and a target split into rotation and position. (Always inlined: it runs once per solver
/// iteration, and the package may be built for size.)
#[inline(always)]
pub(crate) fn pose_error(t: &[f64; 16], rt: &Matrix3<f64>, pt: &Vector3<f64>) -> [f64; 6] {
    // R_e = R_t R^T by plain sums: R_e(i, j) = sum_k R_t(i, k) R(j, k), with R(j, k) = t[4k + j]
    // and R_t(i, k) = a[3k + i] (nalgebra's 3x3 product and transpose are calls in a size build)
    let a = rt.as_slice();
    let mut re = Matrix3::zeros();
    for j in 0..3 {
        for i in 0..3 {
            re[(i, j)] = a[i] * t[j] + a[3 + i] * t[4 + j] + a[6 + i] * t[8 + j];
        }
    }
    let w = rotation_vector(&re);
    [pt.x - t[12], pt.y - t[13], pt.z - t[14], w.x, w.y, w.z]
}

/// The rotation vector (axis times angle, angle in [0, pi]) of a rotation matrix; exact near pi too.
#[inline(always)]
pub(crate) fn rotation_vector(r: &Matrix3<f64>) -> Vector3<f64> {
    let v = Vector3::new(
        r[(2, 1)] - r[(1, 2)],
        r[(0, 2)] - r[(2, 0)],
        r[(1, 0)] - r[(0, 1)],
    ) * 0.5;
    let c = ((r.trace() - 1.0) * 0.5).clamp(-1.0, 1.0);
    let s = v.norm();
    if c > 0.0 && s < 1e-4 {
        // a small angle (every solver iteration near convergence, every closed-form check):
        // asin(s) = s (1 + s^2/6 + 3 s^4/40 + ...), the dropped terms below 1e-17 relative,
        // without an atan2
        return v * (1.0 + s * s * (1.0 / 6.0));
    }
    if c > -0.99 {
        let angle = s.atan2(c);
        // angle / sin(angle) -> 1 as the angle goes to 0
        return if s < 1e-12 { v } else { v * (angle / s) };
    }
    rotation_vector_near_pi(r, &v, c, s)
}

/// [`rotation_vector`] for an angle near pi (cos below -0.99), where the antisymmetric part `v`
/// (`sin` times the axis, `s = |v|`) vanishes. Not inlined: it is rare, and `rotation_vector`
/// is inlined into every solver iteration.
#[inline(never)]
fn rotation_vector_near_pi(r: &Matrix3<f64>, v: &Vector3<f64>, c: f64, s: f64) -> Vector3<f64> {
    // read the axis from the symmetric part, (R + R^T)/2 - cos I = (1 - cos) a a^T, its largest
    // column
    let angle = s.atan2(c);
    let b = (r + r.transpose()) * 0.5 - Matrix3::identity() * c;
    let i = (0..3)
        .max_by(|&i, &j| b[(i, i)].total_cmp(&b[(j, j)]))
        .unwrap_or(0);
    let col: Vector3<f64> = b.column(i).into_owned();
    let n = col.norm();
    if n < 1e-300 {
        return Vector3::zeros();
    }
    let mut a = col / n;
    if a.dot(v) < 0.0 {
        a = -a;
    }
    a * angle
}

/// Residual of `q` against `target`, by forward kinematics, over the masked components.
pub(crate) fn residual_of(
    robot: &Robot,
    q: &[f64],
    target: &Matrix4<f64>,
    mask: &[f64; 6],
) -> Residual {
    let mut t = [0.0; 16];
    robot.fkine_into(q, &mut t);
    let (rt, pt) = crate::transform::split(target);
    masked_residual(&pose_error(&t, &rt, &pt), mask)
}

/// The norms of the position and orientation parts of a pose error over the masked components.
fn masked_residual(e: &[f64; 6], mask: &[f64; 6]) -> Residual {
    let m = |i: usize| if mask[i] != 0.0 { e[i] * e[i] } else { 0.0 };
    Residual {
        position: (m(0) + m(1) + m(2)).sqrt(),
        orientation: (m(3) + m(4) + m(5)).sqrt(),
    }
}

/// Every joint's value, revolute ones moved by whole turns to lie within limits (when some turn
/// does) and as near `reference` as possible; prismatic joints unchanged. Returns whether all
/// joints are then within limits.
pub(crate) fn settle_turns(robot: &Robot, q: &mut [f64], reference: &[f64]) -> bool {
    let mut ok = true;
    for ((qi, l), &r) in q.iter_mut().zip(&robot.links).zip(reference) {
        if l.joint == Joint::Prismatic {
            ok &= l.within_limits(*qi, LIMIT_TOLERANCE);
            continue;
        }
        let gap = r - *qi;
        if gap.abs() < PI && l.within_limits(*qi, LIMIT_TOLERANCE) {
            // already the nearest turn, within limits (the usual case: no rounding needed)
            continue;
        }
        let near = rounding::nearest(gap / TAU);
        match l.qlim {
            None => *qi += near * TAU,
            Some([lo, hi]) => {
                let kmin = rounding::ceil((lo - LIMIT_TOLERANCE - *qi) / TAU);
                let kmax = rounding::floor((hi + LIMIT_TOLERANCE - *qi) / TAU);
                if kmin <= kmax {
                    *qi += near.clamp(kmin, kmax) * TAU;
                } else {
                    *qi += near * TAU;
                    ok = false;
                }
            }
        }
    }
    ok
}

/// A joint value this close outside its limit still counts as within (rounding).
pub const LIMIT_TOLERANCE: f64 = 1e-12;

/// The reference q when the caller gives none: the middle of each joint's range (0 if unlimited).
pub(crate) fn default_reference(robot: &Robot) -> Vec<f64> {
    robot
        .links
        .iter()
        .map(|l| {
            l.qlim.map_or(0.0, |[lo, hi]| {
                if hi - lo < TAU {
                    0.5 * (lo + hi)
                } else {
                    0.0_f64.clamp(lo, hi)
                }
            })
        })
        .collect()
}

/// Weighted squared joint-space distance; revolute differences are taken as they are (call
/// [`settle_turns`] first to pick the nearest turn).
pub(crate) fn joint_distance(a: &[f64], b: &[f64], weights: Option<&[f64]>) -> f64 {
    a.iter()
        .zip(b)
        .enumerate()
        .map(|(i, (x, y))| {
            weights.and_then(|w| w.get(i)).copied().unwrap_or(1.0) * (x - y) * (x - y)
        })
        .sum()
}

/// An arm's reach, computed once from its joint axes at home: the shoulder (the point of joint 1's
/// axis nearest joint 2's axis, or the tool point) and an upper bound on how far the tool point can
/// be from it. A numerical solve refuses a target beyond it before any iteration.
#[derive(Debug, Clone, PartialEq)]
pub struct Reach {
    /// `None` for an arm without joints (every target then counts as at distance 0).
    shoulder: Option<Vector3<f64>>,
    /// Joint 1's axis if joint 1 is a slider: it moves the shoulder along it, so only the distance
    /// across it counts.
    slide: Option<Vector3<f64>>,
    /// The bound (length units): the distances between consecutive axes, plus slider travel.
    most: f64,
}

impl Reach {
    /// The reach of `robot` (base and tool included).
    pub fn of(robot: &Robot) -> Reach {
        let home = geometry::Home::of(robot);
        let axes = &home.axes;
        let tool = Vector3::new(home.tool[(0, 3)], home.tool[(1, 3)], home.tool[(2, 3)]);
        let Some(first) = axes.first() else {
            return Reach {
                shoulder: None,
                slide: None,
                most: 0.0,
            };
        };
        // the shoulder: the point of joint 1's axis nearest joint 2's axis (or the tool point)
        let next = axes.get(1).map_or(tool, |a| a.point);
        let shoulder = match axes.get(1).and_then(|a| geometry::intersection(first, a)) {
            Some(_) => {
                let w = first.point - axes[1].point;
                let k = first.dir.dot(&axes[1].dir);
                let s = (k * axes[1].dir.dot(&w) - first.dir.dot(&w)) / (1.0 - k * k);
                first.point + first.dir * s
            }
            None => first.point + first.dir * first.dir.dot(&(next - first.point)),
        };
        let mut most = 0.0;
        let mut prev = shoulder;
        for a in axes.iter().skip(1) {
            most += (a.point - prev).norm();
            prev = a.point;
        }
        most += (tool - prev).norm();
        for (a, l) in axes.iter().zip(&robot.links) {
            if a.prismatic {
                most += l
                    .qlim
                    .map_or(f64::INFINITY, |[lo, hi]| lo.abs().max(hi.abs()));
            }
        }
        Reach {
            shoulder: Some(shoulder),
            slide: first.prismatic.then_some(first.dir),
            most,
        }
    }

    /// How far `target` lies from the shoulder (length units; across joint 1's axis if it slides).
    pub fn distance(&self, target: &Vector3<f64>) -> f64 {
        let Some(shoulder) = self.shoulder else {
            return 0.0;
        };
        let d = target - shoulder;
        match self.slide {
            Some(dir) => geometry::perp(&d, &dir).norm(),
            None => d.norm(),
        }
    }

    /// The most the tool point can be from the shoulder (length units; an upper bound).
    pub fn most(&self) -> f64 {
        self.most
    }

    /// True when joint 1 slides (a torso lift, a linear axis): [`Reach::distance`] is then taken
    /// across its axis, not from a shoulder point.
    pub fn slides(&self) -> bool {
        self.slide.is_some()
    }
}

/// A closed-form solver recognised from a robot's joint axes.
#[derive(Debug, Clone)]
pub enum ClosedForm {
    /// All axes parallel (planar 2R / 3R, optionally one slider along the axes).
    Planar(planar::Planar),
    /// Six joints, the last three axes meeting in a point.
    SphericalWrist(spherical_wrist::SphericalWrist),
    /// Six joints, axes 2, 3, 4 parallel and axes 5, 6 meeting.
    ParallelAxes(parallel_axes::ParallelAxes),
    /// Six joints whose inverse chain (joints in reverse order, target `T^-1`) fits one of the
    /// above: e.g. the first three axes meet in a point (a spherical shoulder).
    Reversed(Box<ClosedForm>),
    /// Six revolute joints with none of the geometry above: Raghavan & Roth's elimination
    /// ([`general_6r`]), at most 16 solutions. In the full build only (the lean package's size
    /// budget).
    #[cfg(feature = "extras")]
    General(Box<general_6r::General6R>),
    /// Six revolute joints with axes 2, 3, 4 parallel and a wrist that is not UR-like
    /// ([`parallel_skew`]): every solution from a polynomial of degree 4 in joint 1, at most 16.
    /// In the full build only, beside the general solver.
    #[cfg(feature = "extras")]
    ParallelSkewWrist(Box<parallel_skew::ParallelSkewWrist>),
}

/// A raw closed-form candidate: joint values (any turn) and branch label.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Candidate {
    pub q: [f64; 6],
    /// Up to three parts (arm, elbow, wrist); empty parts are left out of the label.
    pub branch: [&'static str; 3],
}

/// A branch label part of an inverse chain's solver ([`ClosedForm::Reversed`]) in the arm's own
/// terms: the inverse chain's first joints are the arm's last, so its "right/left arm" (the two
/// roots of its joint 1) is the arm's wrist end, `"wrist right"` / `"wrist left"`, and its wrist
/// flip the arm's shoulder, `"shoulder flip"` / `"no shoulder flip"` (a spherical shoulder's
/// double cover). Its "elbow up/down" is measured along the inverse chain's axes ("up" along its
/// joint 1, the arm's last, or the bend about its joint 3), which say nothing of up or down on
/// the arm: `"elbow bend +"` / `"elbow bend -"`, the two roots told apart by that sign. (On the
/// page the Panda's q1 = 0 and q1 = 180 degrees had both read "left arm", and four solutions
/// whose elbows lay above and below the shoulder-wrist line all read "elbow down".)
pub(crate) fn reversed_part(part: &'static str) -> &'static str {
    match part {
        "right arm" => "wrist right",
        "left arm" => "wrist left",
        "elbow up" => "elbow bend +",
        "elbow down" => "elbow bend -",
        "flip" => "shoulder flip",
        "no flip" => "no shoulder flip",
        other => other,
    }
}

/// A branch label from its parts, the empty ones left out: `"right arm, elbow up, no flip"`.
pub(crate) fn label(parts: &[&str; 3]) -> String {
    let mut out = String::with_capacity(32);
    push_label(parts, &mut out);
    out
}

/// Appends the label of `parts` (see [`label`]) to `out`.
pub(crate) fn push_label(parts: &[&str; 3], out: &mut String) {
    for (k, part) in parts.iter().filter(|s| !s.is_empty()).enumerate() {
        if k > 0 {
            out.push_str(", ");
        }
        out.push_str(part);
    }
}

impl ClosedForm {
    /// The general 6R elimination ([`general_6r`]) for any arm of six revolute joints, whatever
    /// its geometry: what [`ClosedForm::new`] falls back to when no family fits, and a second,
    /// independent solver to compare a family's closed form with. Full build only.
    #[cfg(feature = "extras")]
    pub fn general_6r(robot: &Robot) -> Result<ClosedForm> {
        general_6r::General6R::new(&geometry::Home::of(robot))
            .map(|g| ClosedForm::General(Box::new(g)))
    }

    /// Recognises the arm; the error says which condition failed for each family.
    pub fn new(robot: &Robot) -> Result<ClosedForm> {
        let home = geometry::Home::of(robot);
        if robot.dof() == 7 && robot.free_joint().is_ok() {
            return Err(Error::new(
                "robot",
                "a 7-joint arm reaches a pose in a one-parameter family of ways: give the value of one joint, ikineAll(T, { free: value }) (joint 7's value), for every solution with it",
            ));
        }
        if robot.dof() != 6 {
            // planar arms have at most four joints (three revolute, one slider)
            let planar = match planar::Planar::new(robot, &home) {
                Ok(p) => return Ok(ClosedForm::Planar(p)),
                Err(e) => e,
            };
            return Err(Error::new(
                "robot",
                format!(
                    "no closed form for this {}-joint arm: closed forms cover planar arms ({}) and 6-joint arms with a spherical wrist or three consecutive parallel axes; use ikine (numerical)",
                    robot.dof(),
                    planar.message
                ),
            ));
        }
        ClosedForm::six(&home)
    }

    /// The closed form of a 6-joint chain from its axes: the direct families, then the same
    /// families on the inverse chain.
    pub(crate) fn six(home: &geometry::Home) -> Result<ClosedForm> {
        match ClosedForm::six_direct(home) {
            Ok(cf) => Ok(cf),
            Err(direct) => match ClosedForm::six_direct(&reduced::reversed(home)) {
                Ok(cf) => Ok(ClosedForm::Reversed(Box::new(cf))),
                Err(_) => general(home)
                    .map_err(|general| {
                        Error::new(
                            "robot",
                            format!(
                                "{} (nor does its inverse chain, joints in reverse order); general 6R: {}; use ikine (numerical)",
                                direct.message, general.message
                            ),
                        )
                    }),
            },
        }
    }

    fn six_direct(home: &geometry::Home) -> Result<ClosedForm> {
        // try the likelier family first: a failed recognition formats its reason, which costs
        let ax = &home.axes;
        if ax.len() != 6 {
            return Err(Error::new("robot", "could not read the joint axes"));
        }
        let parallel_234 = geometry::parallel(&ax[1].dir, &ax[2].dir)
            && geometry::parallel(&ax[1].dir, &ax[3].dir);
        let try_wrist =
            || spherical_wrist::SphericalWrist::new(home).map(ClosedForm::SphericalWrist);
        let try_par = || parallel_axes::ParallelAxes::new(home).map(ClosedForm::ParallelAxes);
        let (wrist_err, par_err) = if parallel_234 {
            let p = match try_par() {
                Ok(cf) => return Ok(cf),
                Err(e) => e,
            };
            let w = match try_wrist() {
                Ok(cf) => return Ok(cf),
                Err(e) => e,
            };
            (w, p)
        } else {
            let w = match try_wrist() {
                Ok(cf) => return Ok(cf),
                Err(e) => e,
            };
            let p = match try_par() {
                Ok(cf) => return Ok(cf),
                Err(e) => e,
            };
            (w, p)
        };
        Err(Error::new(
            "robot",
            format!(
                "no closed form for this 6-joint arm: spherical wrist: {}; three parallel axes: {}",
                wrist_err.message, par_err.message
            ),
        ))
    }

    /// True for the general 6R elimination (no geometric family).
    pub fn is_general(&self) -> bool {
        #[cfg(feature = "extras")]
        if let ClosedForm::General(_) = self {
            return true;
        }
        false
    }

    /// The name its solutions are numbered under (`"general 6R, 3 of 12"`), for the solvers
    /// whose branches have no geometric names.
    pub(crate) fn numbered(&self) -> Option<&'static str> {
        match self {
            #[cfg(feature = "extras")]
            ClosedForm::General(_) => Some("general 6R"),
            #[cfg(feature = "extras")]
            ClosedForm::ParallelSkewWrist(_) => Some("axes 2-4 parallel"),
            _ => None,
        }
    }

    /// The task the closed form solves, as a mask `[x, y, z, rx, ry, rz]` (all ones for 6 joints).
    pub fn task_mask(&self) -> [f64; 6] {
        match self {
            ClosedForm::Planar(p) => p.task_mask(),
            _ => [1.0; 6],
        }
    }

    /// The branch label of a joint configuration (whole turns do not matter).
    pub fn branch(&self, q: &[f64]) -> String {
        match self.parts(q) {
            Some(parts) => label(&parts),
            // the solvers whose solutions are numbered: the name they are numbered under
            None => self.numbered().unwrap_or_default().to_string(),
        }
    }

    /// The branch label's parts of a joint configuration; `None` for the solvers whose solutions
    /// are numbered instead.
    fn parts(&self, q: &[f64]) -> Option<[&'static str; 3]> {
        Some(match self {
            ClosedForm::Planar(p) => p.labels(q),
            ClosedForm::SphericalWrist(s) => s.labels(q),
            ClosedForm::ParallelAxes(p) => p.labels(q),
            ClosedForm::Reversed(inner) => {
                let mut r = q.to_vec();
                r.reverse();
                return inner.parts(&r).map(|p| p.map(reversed_part));
            }
            #[cfg(feature = "extras")]
            ClosedForm::General(_) | ClosedForm::ParallelSkewWrist(_) => return None,
        })
    }

    /// Raw candidates (no limit handling, no verification). `reference` (one value per joint)
    /// picks the members of a self-motion at an exact singularity (see [`geometry::sp4`]). False
    /// if they may be incomplete: the general 6R elimination degenerated for this target in every
    /// rewriting of the chain (see [`general_6r::General6R`]).
    pub(crate) fn candidates(
        &self,
        target: &Matrix4<f64>,
        reference: &[f64],
        out: &mut Vec<Candidate>,
    ) -> bool {
        match self {
            ClosedForm::Planar(p) => p.solve(target, out),
            ClosedForm::SphericalWrist(s) => s.solve(target, reference, out),
            ClosedForm::ParallelAxes(p) => p.solve(target, reference, out),
            ClosedForm::Reversed(inner) => {
                let from = out.len();
                let mut backwards = reference.to_vec();
                backwards.reverse();
                let complete = inner.candidates(
                    &crate::transform::transform_inverse(target),
                    &backwards,
                    out,
                );
                for c in &mut out[from..] {
                    c.q.reverse();
                    c.branch = c.branch.map(reversed_part);
                }
                return complete;
            }
            #[cfg(feature = "extras")]
            ClosedForm::General(g) => return g.solve(target, out),
            #[cfg(feature = "extras")]
            ClosedForm::ParallelSkewWrist(p) => return p.solve(target, out),
        }
        true
    }

    /// Every solution for `target`, verified by forward kinematics (each kept only if it reaches
    /// the target within [`CLOSED_FORM_TOLERANCE`] on the task components), revolute joints moved by whole
    /// turns into limits and near `reference`, duplicates removed, sorted by weighted distance
    /// to `current` when given.
    pub fn solve(
        &self,
        robot: &Robot,
        target: &Matrix4<f64>,
        current: Option<&[f64]>,
        weights: Option<&[f64]>,
    ) -> Vec<IkSolution> {
        self.solve_set(robot, target, current, weights)
            .into_solutions()
    }

    /// [`ClosedForm::solve`]'s solutions back to back (see [`SolutionSet`]): the same, without
    /// an allocation per solution.
    pub fn solve_set(
        &self,
        robot: &Robot,
        target: &Matrix4<f64>,
        current: Option<&[f64]>,
        weights: Option<&[f64]>,
    ) -> SolutionSet {
        let n = robot.dof();
        let mut raw = Vec::with_capacity(8);
        let reference = current.map_or_else(|| default_reference(robot), |c| c.to_vec());
        let complete = self.candidates(target, &reference, &mut raw);
        let extra = if complete {
            Vec::new()
        } else {
            numerical_candidates(robot, target, &reference)
        };
        // the candidates back to back (at most 6 joints each): on the stack for up to 16 of them,
        // as the closed forms give (the numerical fallback's may be more)
        let mut scratch = Scratch::<{ 16 * 6 }>::zeros((raw.len() + extra.len()) * n);
        let q: &mut [f64] = &mut scratch;
        for (k, c) in raw.iter().enumerate() {
            q[k * n..(k + 1) * n].copy_from_slice(&c.q[..n]);
        }
        for (k, c) in extra.iter().enumerate() {
            let k = raw.len() + k;
            q[k * n..(k + 1) * n].copy_from_slice(c);
        }
        // the numerical fallback's candidates have no branch names
        let parts = |k: usize| raw.get(k).map_or(["", "", ""], |c| c.branch);
        let mut set = verified(
            robot,
            target,
            q,
            &parts,
            &reference,
            current,
            weights,
            &self.task_mask(),
            None,
        );
        set.numbered = self.numbered().map(|name| (name, !complete));
        set
    }
}

/// Closed-form solutions, verified, back to back ([`ClosedForm::solve_set`]): what
/// [`ClosedForm::solve`] gives, in the same order, without an allocation per solution (their
/// joint values in one vector, their labels made when asked for). For callers that solve many
/// targets, like `ikineAllInto` from JS; [`SolutionSet::into_solutions`] makes the owned
/// [`IkSolution`]s. The accessors take a solution's index, below [`SolutionSet::count`] (they
/// panic otherwise, as slice indexing does).
#[derive(Debug)]
pub struct SolutionSet {
    /// Joints per solution.
    pub(crate) n: usize,
    /// Joint values, `n` per solution.
    pub(crate) q: Vec<f64>,
    /// Per solution: its label's parts, limit flag and residual.
    pub(crate) info: Vec<SolutionInfo>,
    /// For the solvers whose branches have no geometric names (the general 6R elimination,
    /// [`parallel_skew`]): the name the solutions are numbered under, and whether they came from
    /// the numerical fallback (see [`SolutionSet::push_label`]).
    pub(crate) numbered: Option<(&'static str, bool)>,
}

/// One solution's label parts, limit flag and residual, in a [`SolutionSet`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct SolutionInfo {
    pub parts: [&'static str; 3],
    pub within_limits: bool,
    pub residual: Residual,
}

impl SolutionSet {
    /// The number of solutions.
    pub fn count(&self) -> usize {
        self.info.len()
    }

    /// Solution `i`'s joint values (radians / length units), as [`IkSolution::q`].
    pub fn q(&self, i: usize) -> &[f64] {
        &self.q[i * self.n..(i + 1) * self.n]
    }

    /// Every solution's joint values back to back, [`SolutionSet::q`] of each in turn.
    pub fn all_q(&self) -> &[f64] {
        &self.q
    }

    /// Solution `i`'s branch label, as [`IkSolution::branch`].
    pub fn branch(&self, i: usize) -> String {
        let mut out = String::with_capacity(32);
        self.push_label(i, &mut out);
        out
    }

    /// Whether solution `i` is within every joint limit, as [`IkSolution::within_limits`].
    pub fn within_limits(&self, i: usize) -> bool {
        self.info[i].within_limits
    }

    /// Solution `i`'s residual, as [`IkSolution::residual`].
    pub fn residual(&self, i: usize) -> Residual {
        self.info[i].residual
    }

    /// Exchanges solutions `i` and `j`.
    fn swap(&mut self, i: usize, j: usize) {
        for k in 0..self.n {
            self.q.swap(i * self.n + k, j * self.n + k);
        }
        self.info.swap(i, j);
    }

    /// Appends solution `i`'s branch label to `out`: from its parts (see [`label`]), or, for
    /// the numbered families, `"general 6R, 3 of 8"` in the order of q1 within (-pi, pi] (then
    /// q2, ...), which does not depend on the current q; from the numerical fallback, the label
    /// says so.
    pub(crate) fn push_label(&self, i: usize, out: &mut String) {
        // the numbered families are in the full build only (the lean one has none to number)
        #[cfg(feature = "extras")]
        if let Some((name, numerical)) = self.numbered {
            return self.push_number(i, name, numerical, out);
        }
        push_label(&self.info[i].parts, out)
    }

    /// [`SolutionSet::push_label`] for the numbered families.
    #[cfg(feature = "extras")]
    fn push_number(&self, i: usize, name: &str, numerical: bool, out: &mut String) {
        let n = self.n.max(1);
        let key = |k: usize| {
            self.q[k * n..(k + 1) * n]
                .iter()
                .map(|&v| geometry::wrap(v))
        };
        let rank = (0..self.count())
            .filter(|&k| {
                key(k)
                    .zip(key(i))
                    .find(|(a, b)| a != b)
                    .is_some_and(|(a, b)| a < b)
            })
            .count();
        let count = self.count();
        out.push_str(&if numerical {
            format!(
                "{name}, {} of {count} (numerical: the elimination degenerates for this arm)",
                rank + 1
            )
        } else {
            format!("{name}, {} of {count}", rank + 1)
        });
    }

    /// The owned solutions of the Rust API.
    pub fn into_solutions(self) -> Vec<IkSolution> {
        (0..self.count())
            .map(|i| IkSolution {
                q: self.q(i).to_vec(),
                branch: self.branch(i),
                within_limits: self.within_limits(i),
                residual: self.residual(i),
            })
            .collect()
    }
}

/// The candidates (`candidates`: `n` joint values each; `parts(k)`: the branch label's parts of
/// the k-th) that reach `target` by forward kinematics (within [`CLOSED_FORM_TOLERANCE`] on the
/// masked components, after a few Newton steps if rounding near a singular configuration needs
/// them), revolute joints moved by whole turns into limits and near `reference` (the current q,
/// or [`default_reference`]), duplicates removed, sorted by weighted distance to `current` when
/// given. The Newton steps keep joint `held` (the free joint of a 7-joint arm) at its value.
#[allow(clippy::too_many_arguments)]
pub(crate) fn verified(
    robot: &Robot,
    target: &Matrix4<f64>,
    candidates: &[f64],
    parts: &dyn Fn(usize) -> [&'static str; 3],
    reference: &[f64],
    current: Option<&[f64]>,
    weights: Option<&[f64]>,
    mask: &[f64; 6],
    held: Option<usize>,
) -> SolutionSet {
    let n = robot.dof();
    let (rt, pt) = crate::transform::split(target);
    let mut t = [0.0; 16];
    let mut frames = crate::chain::FkineCache::default();
    let mut out = SolutionSet {
        n,
        q: Vec::with_capacity(candidates.len()),
        info: Vec::with_capacity(candidates.len() / n.max(1)),
        numbered: None,
    };
    // the candidate being checked: on the stack for the closed forms' chains (at most 7 joints)
    let mut scratch = Scratch::<8>::zeros(n);
    let q: &mut [f64] = &mut scratch;
    for (k, c) in candidates.chunks_exact(n.max(1)).enumerate() {
        if c.iter().any(|v| !v.is_finite()) {
            continue;
        }
        q.copy_from_slice(c);
        robot.fkine_cached(q, &mut frames, &mut t);
        let mut res = masked_residual(&pose_error(&t, &rt, &pt), mask);
        if res.position > POLISH_ABOVE || res.orientation > POLISH_ABOVE {
            // rounding near a singular configuration: a few Newton steps restore full accuracy
            numeric::polish(robot, q, target, mask, held);
            res = residual_of(robot, q, target, mask);
        }
        if !(res.position <= CLOSED_FORM_TOLERANCE && res.orientation <= CLOSED_FORM_TOLERANCE) {
            continue;
        }
        let within = settle_turns(robot, q, reference);
        let dup = out
            .q
            .chunks_exact(n.max(1))
            .any(|s| s.iter().zip(q.iter()).all(|(a, b)| (a - b).abs() < 1e-9));
        if !dup {
            out.q.extend_from_slice(q);
            out.info.push(SolutionInfo {
                parts: parts(k),
                within_limits: within,
                residual: res,
            });
        }
    }
    if let Some(cur) = current {
        // a few solutions: an insertion sort, stable (the standard library's stable sort costs
        // ~28 KB of wasm)
        let mut key: Vec<f64> = out
            .q
            .chunks_exact(n.max(1))
            .map(|s| joint_distance(s, cur, weights))
            .collect();
        for i in 1..key.len() {
            let mut k = i;
            while k > 0 && key[k - 1] > key[k] {
                key.swap(k - 1, k);
                out.swap(k - 1, k);
                k -= 1;
            }
        }
    }
    out
}

/// The general 6R solver for a chain that fits no family.
#[cfg(feature = "extras")]
fn general(home: &geometry::Home) -> Result<ClosedForm> {
    if let Ok(p) = parallel_skew::ParallelSkewWrist::new(home) {
        return Ok(ClosedForm::ParallelSkewWrist(Box::new(p)));
    }
    general_6r::General6R::new(home).map(|g| ClosedForm::General(Box::new(g)))
}

/// The general 6R solver's condition: six joints, all revolute.
fn six_revolute(home: &geometry::Home) -> Result<()> {
    if home.axes.len() != 6 {
        return Err(Error::new(
            "robot",
            "the general 6R solver needs six joints",
        ));
    }
    match home.axes.iter().position(|a| a.prismatic) {
        Some(i) => Err(Error::new(
            "robot",
            format!(
                "joint {} is prismatic: the general solver covers six revolute joints",
                i + 1
            ),
        )),
        None => Ok(()),
    }
}

/// In the lean build, the general 6R solver is left out (its size budget).
#[cfg(not(feature = "extras"))]
fn general(home: &geometry::Home) -> Result<ClosedForm> {
    six_revolute(home)?;
    Err(Error::new(
        "robot",
        "the general 6R solver is in the full build (armature-kinematics/extras)",
    ))
}

/// Where the general 6R elimination degenerates (an arm whose every rewriting makes `det M`
/// vanish, such as six parallel axes, whose solutions are not isolated): the distinct solutions
/// the numerical solver reaches from the reference and from 31 random q within the limits (the
/// solver's own restart seeding), so possibly not all of them.
fn numerical_candidates(robot: &Robot, target: &Matrix4<f64>, reference: &[f64]) -> Vec<Vec<f64>> {
    let mut found: Vec<Vec<f64>> = Vec::new();
    let reach = Reach::of(robot);
    let mut rng = numeric::SplitMix64(1);
    let mut q0 = reference.to_vec();
    for seed in 0..32 {
        if seed > 0 {
            numeric::random_q(robot, reference, &mut rng, &mut q0);
        }
        let options = IkOptions {
            q0: Some(q0.clone()),
            max_restarts: 0,
            ..IkOptions::default()
        };
        // no closed form: this is the general 6R solver's own fallback
        let report = numeric::solve(robot, target, &options, &reach, None, false);
        let distinct = !found.iter().any(|q| {
            q.iter()
                .zip(&report.q)
                .all(|(a, b)| geometry::wrap(a - b).abs() < 1e-6)
        });
        if report.status == IkStatus::Reached && distinct {
            found.push(report.q);
        }
    }
    found
}

/// A closed-form solution must reach the target this closely (length units / radians).
pub const CLOSED_FORM_TOLERANCE: f64 = 1e-9;
/// Closed-form solutions are accurate to ~1e-14 away from singular configurations; closer to
/// them rounding grows, and a solution worse than this gets a few Newton steps.
const POLISH_ABOVE: f64 = 1e-10;

impl Robot {
    /// The arguments every inverse-kinematics call shares: `T` a rigid transform, `current` (if
    /// given) one finite value per joint.
    pub(crate) fn check_target_and_current(
        &self,
        target: &Matrix4<f64>,
        current: Option<&[f64]>,
    ) -> Result<()> {
        crate::transform::check_rigid("T", target)?;
        match current {
            Some(c) => self.check_q(c),
            None => Ok(()),
        }
    }

    /// Every closed-form inverse-kinematics solution of `target` (a rigid 4x4, the tool pose),
    /// each with its branch, sorted by distance to `current` if given. Empty if the target is out
    /// of reach. An arm with no closed form gets an error that says which condition failed.
    ///
    /// ```
    /// use armature::chain::presets::preset;
    /// let puma = preset("puma560").unwrap();
    /// let q = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6];
    /// let t = puma.fkine(&q).unwrap();
    /// let sols = puma.ikine_all(&t, Some(&q)).unwrap();
    /// assert_eq!(sols.len(), 8);
    /// assert!(sols[0].q.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9));
    /// ```
    pub fn ikine_all(
        &self,
        target: &Matrix4<f64>,
        current: Option<&[f64]>,
    ) -> Result<Vec<IkSolution>> {
        self.check_target_and_current(target, current)?;
        let cf = ClosedForm::new(self)?;
        Ok(cf.solve(self, target, current, None))
    }

    /// [`Robot::ikine_all`] with the arm's closed form already recognised (`ClosedForm::new` of
    /// this robot), for callers that solve many targets.
    pub fn ikine_all_by(
        &self,
        cf: &ClosedForm,
        target: &Matrix4<f64>,
        current: Option<&[f64]>,
    ) -> Result<Vec<IkSolution>> {
        self.check_target_and_current(target, current)?;
        Ok(cf.solve(self, target, current, None))
    }

    /// Every closed-form solution of a 7-joint arm with the value of one joint given (`free`,
    /// radians or length units): holding it leaves a 6-joint arm, solved by the closed forms
    /// (directly or as its inverse chain). The joint held is the last one whose holding leaves a
    /// chain with a closed form: joint 7 for the Franka Panda and for S-R-S arms such as the KUKA
    /// iiwa (see [`Robot::free_joint`]). Each solution has the given value at that joint (moved by
    /// whole turns only into its limits). Sweeping `free` traces the arm's self-motion.
    pub fn ikine_all_free(
        &self,
        target: &Matrix4<f64>,
        free: f64,
        current: Option<&[f64]>,
    ) -> Result<Vec<IkSolution>> {
        self.check_target_and_current(target, current)?;
        self.ikine_all_free_set(target, free, current)
            .map(SolutionSet::into_solutions)
    }

    /// [`Robot::ikine_all_free`]'s solutions back to back (see [`SolutionSet`]), `target` and
    /// `current` already checked.
    pub(crate) fn ikine_all_free_set(
        &self,
        target: &Matrix4<f64>,
        free: f64,
        current: Option<&[f64]>,
    ) -> Result<SolutionSet> {
        if !free.is_finite() {
            return Err(Error::new("free", "must be a finite number"));
        }
        let k = self.free_joint()?;
        self.ikine_all_held_set(k, &geometry::Home::of(self), target, free, current)
    }

    /// [`Robot::ikine_all_free_set`] with the free joint `k` ([`Robot::free_joint`]) and the
    /// arm's home axes (`geometry::Home::of`) already found, and `free` finite: for callers that
    /// try many values.
    pub(crate) fn ikine_all_held_set(
        &self,
        k: usize,
        home: &geometry::Home,
        target: &Matrix4<f64>,
        free: f64,
        current: Option<&[f64]>,
    ) -> Result<SolutionSet> {
        let cf = ClosedForm::six(&reduced::with_joint_held(home, k, free)).map_err(|e| {
            Error::new(
                "free",
                format!("with joint {} at {free}: {}", k + 1, e.message),
            )
        })?;
        let mut raw = Vec::with_capacity(8);
        let reference = current.map_or_else(|| default_reference(self), |c| c.to_vec());
        let mut reference6 = reference.clone();
        reference6.remove(k);
        if !cf.candidates(target, &reference6, &mut raw) {
            return Err(Error::new(
                "free",
                format!(
                    "with joint {} at {free}: the general 6R elimination degenerates for this target; use ikine (numerical)",
                    k + 1
                ),
            ));
        }
        let mut q = Vec::with_capacity(raw.len() * 7);
        for c in &raw {
            q.extend_from_slice(&c.q[..k]);
            q.push(free);
            q.extend_from_slice(&c.q[k..]);
        }
        // the polish holds the free joint at its value
        let mut set = verified(
            self,
            target,
            &q,
            &|k| raw[k].branch,
            &reference,
            current,
            None,
            &[1.0; 6],
            Some(k),
        );
        set.numbered = cf.numbered().map(|name| (name, false));
        Ok(set)
    }

    /// The joint (0-based) that [`Robot::ikine_all_free`] holds: for a 7-joint arm, the last joint
    /// whose holding leaves a 6-joint chain with a closed form.
    pub fn free_joint(&self) -> Result<usize> {
        if self.dof() != 7 {
            return Err(Error::new(
                "free",
                format!(
                    "a free joint value is for 7-joint arms; this one has {} joints",
                    self.dof()
                ),
            ));
        }
        let home = geometry::Home::of(self);
        (0..7)
            .rev()
            .find(|&k| ClosedForm::six(&reduced::with_joint_held(&home, k, 0.3)).is_ok())
            .ok_or_else(|| {
                Error::new(
                    "robot",
                    "no closed form for this 7-joint arm with any one joint held; use ikine (numerical)",
                )
            })
    }

    /// Numerical inverse kinematics of `target` (a rigid 4x4, the tool pose); see [`IkOptions`].
    /// Never fails on an unreachable target: that is `success: false` with a reason.
    pub fn ikine(&self, target: &Matrix4<f64>, options: &IkOptions) -> Result<IkReport> {
        crate::transform::check_rigid("T", target)?;
        let reach = Reach::of(self);
        // no arm of more than six joints has a closed form without a free value (and recognising
        // a 7-joint arm's free joint costs tens of microseconds: the solve does it only if needed)
        let cf = if self.dof() <= 6 {
            ClosedForm::new(self).ok()
        } else {
            None
        };
        let prepared = IkPrepared {
            closed_form: cf.as_ref(),
            reach: &reach,
        };
        self.ikine_rigid_by(&prepared, target, options, true)
    }

    /// [`Robot::ikine`] with what every solve on this robot shares computed beforehand (see
    /// [`IkPrepared`]): for callers that solve many targets (recognising the arm takes longer
    /// than many solves). The same report as `ikine`.
    pub fn ikine_by(
        &self,
        prepared: &IkPrepared,
        target: &Matrix4<f64>,
        options: &IkOptions,
    ) -> Result<IkReport> {
        crate::transform::check_rigid("T", target)?;
        self.ikine_rigid_by(prepared, target, options, true)
    }

    /// [`Robot::ikine_by`] for a `target` the caller has already checked with
    /// [`crate::transform::check_rigid`] (the binding reads T that way): the check is not
    /// repeated (it was a tenth of a solve that starts at its solution, in the lean package).
    /// `reached_words`: see [`numeric::solve`] (the binding passes false and writes them in JS).
    pub(crate) fn ikine_rigid_by(
        &self,
        prepared: &IkPrepared,
        target: &Matrix4<f64>,
        options: &IkOptions,
        reached_words: bool,
    ) -> Result<IkReport> {
        options.validate(self)?;
        Ok(numeric::solve(
            self,
            target,
            options,
            prepared.reach,
            prepared.closed_form,
            reached_words,
        ))
    }
}

/// What the numerical solves of one robot share, for [`Robot::ikine_by`] (the JS Robot keeps
/// them): both must be of the same robot.
#[derive(Debug, Clone, Copy)]
pub struct IkPrepared<'a> {
    /// The arm's closed form (`ClosedForm::new`), which labels a solution's branch; `None` if
    /// the arm has none (no label).
    pub closed_form: Option<&'a ClosedForm>,
    /// The arm's reach (`Reach::of`).
    pub reach: &'a Reach,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::{Convention, Link};

    /// R = exp([axis]x angle) by Rodrigues' formula, independently of the code under test.
    fn rodrigues(axis: Vector3<f64>, angle: f64) -> Matrix3<f64> {
        let k = Matrix3::new(
            0.0, -axis.z, axis.y, axis.z, 0.0, -axis.x, -axis.y, axis.x, 0.0,
        );
        Matrix3::identity() + k * angle.sin() + k * k * (1.0 - angle.cos())
    }

    #[test]
    fn rotation_vector_is_axis_times_angle_from_tiny_angles_to_pi() {
        let axis = Vector3::new(0.3, -0.5, 0.8).normalize();
        for angle in [
            0.0,
            1e-15,
            1e-12,
            1e-9,
            1e-6,
            3e-5,
            9.9e-5,
            1e-4,
            1.1e-4,
            1e-3,
            0.1,
            1.0,
            2.0,
            3.1,
            PI - 1e-3,
        ] {
            let w = rotation_vector(&rodrigues(axis, angle));
            let want = axis * angle;
            // relative to the angle: the small-angle series and atan2 agree to rounding
            assert!(
                (w - want).norm() <= 1e-15 * angle.max(1e-300) + 1e-17 + 2e-16 * angle,
                "angle {angle}: {w:?} vs {want:?}"
            );
        }
    }

    #[test]
    fn settle_turns_picks_the_nearest_turn_within_limits() {
        // brute force over whole turns, against the fast path and the rounding path
        let limits = [None, Some([-2.0, 2.0]), Some([-7.0, 7.0]), Some([0.5, 1.0])];
        let links: Vec<Link> = limits
            .iter()
            .map(|l| {
                let mut link = Link::revolute(0.3, 0.0, 0.0, 0.0);
                link.qlim = *l;
                link
            })
            .collect();
        let robot = Robot::new(
            "turns",
            Convention::Standard,
            links,
            Matrix4::identity(),
            Matrix4::identity(),
        )
        .unwrap();
        let mut x = 0.123_f64;
        let mut next = || {
            x = (x * 997.0 + 0.377).fract();
            x
        };
        for _ in 0..2000 {
            let q: Vec<f64> = (0..4).map(|_| (next() - 0.5) * 20.0).collect();
            let reference: Vec<f64> = (0..4).map(|_| (next() - 0.5) * 8.0).collect();
            let mut got = q.clone();
            let ok = settle_turns(&robot, &mut got, &reference);
            let mut all_within = true;
            for i in 0..4 {
                let inside =
                    |v: f64| limits[i].map_or(true, |[lo, hi]| v >= lo - 1e-12 && v <= hi + 1e-12);
                let turns: Vec<f64> = (-6..=6).map(|k| q[i] + k as f64 * TAU).collect();
                let pool: Vec<f64> = if turns.iter().any(|&v| inside(v)) {
                    turns.iter().copied().filter(|&v| inside(v)).collect()
                } else {
                    all_within = false;
                    turns
                };
                let best = pool
                    .iter()
                    .copied()
                    .min_by(|a, b| {
                        (a - reference[i])
                            .abs()
                            .total_cmp(&(b - reference[i]).abs())
                    })
                    .unwrap();
                assert!(
                    (got[i] - best).abs() < 1e-9
                        || ((got[i] - reference[i]).abs() - (best - reference[i]).abs()).abs()
                            < 1e-9,
                    "joint {i}: q {} reference {} got {} want {best}",
                    q[i],
                    reference[i],
                    got[i]
                );
            }
            assert_eq!(ok, all_within);
        }
    }
}
