//! Motion: joint-space and Cartesian trajectories, and inverse kinematics along a path (the layer
//! after [`crate::ik`]).
//!
//! - [`jtraj`]: a quintic from `q0` to `q1` per joint, as roboticstoolbox-python's
//!   `jtraj(q0, qf, t, qd0, qd1)`: zero start and end acceleration, start and end velocity zero
//!   unless given. Samples are a count `n` (normalised time `t_i = i / (n - 1)` over `[0, 1]`,
//!   velocities per unit of that time) or times in seconds (`t / max(t)` is the normalised time,
//!   velocities in units per second, accelerations per second squared). Every result is row-major
//!   per sample: value `j` of sample `i` is at `i * dof + j`.
//! - [`ctraj`]: a straight line between two poses, as roboticstoolbox-python's `ctraj(T0, T1, t)`:
//!   the path fraction `s` follows its `trapezoidal(0, 1, t)` profile (one third of the time
//!   accelerating, one third at constant speed 1.5, one third braking; [`trapezoidal_s`]), and
//!   each pose is [`interp`]`(T0, T1, s)`.
//! - [`interp`]: spatialmath's `trinterp(T0, T1, s)`: position linear, `(1 - s) p0 + s p1`;
//!   rotation by slerp on the shortest arc, `R0 exp(s log(R0^T R1))` (the unit-quaternion slerp
//!   with the sign of `q1` chosen so that `q0 . q1 >= 0`), so for uniform `s` the rotation turns
//!   at a constant rate about one fixed axis.
//! - [`ikine_path`]: inverse kinematics of every pose of a path, each solved from the previous
//!   sample's q (branch continuity), with per-sample success, branch jumps, joint limits and
//!   singularity (manipulability) along the way.
//!
//! Units: radians and the robot's length units; poses are rigid 4x4 transforms.

use crate::chain::Robot;
use crate::error::{Error, Result};
use crate::ik::{ClosedForm, IkOptions};
use nalgebra::{Matrix3, Matrix4, Vector3};

/// The most samples of one trajectory (`jtraj`, `ctraj`, `trinterp`).
pub const MAX_TRAJECTORY_SAMPLES: usize = 100_000;
/// The most numbers (samples x joints) of each array a `jtraj` returns (16 MB each).
pub const MAX_TRAJECTORY_VALUES: usize = 2_000_000;
/// The most poses one `ikine_path` call solves (each is one IK solve: ~1 s at this limit for
/// a 6-joint arm solved numerically).
pub const MAX_PATH_POSES: usize = 10_000;
/// The default branch-jump threshold of [`ikine_path`]: a joint that moves more than this
/// between consecutive samples (radians, or length units for a slider).
pub const DEFAULT_JUMP_THRESHOLD: f64 = 0.5;

/// The samples of a trajectory: a count over `[0, 1]` or times.
#[derive(Debug, Clone, PartialEq)]
pub enum Samples {
    /// `n >= 2` samples, normalised time `i / (n - 1)`.
    Count(usize),
    /// Times (seconds): finite, non-negative, non-decreasing, the last positive.
    Times(Vec<f64>),
}

impl Samples {
    /// The normalised times `tau_i` in `[0, 1]` and the time scale (`max t`, 1 for a count);
    /// errors name `arg`.
    pub fn normalised(&self, arg: &str) -> Result<(Vec<f64>, f64)> {
        match self {
            Samples::Count(n) => {
                crate::limits::check_count(arg, "samples", *n, MAX_TRAJECTORY_SAMPLES)?;
                if *n < 2 {
                    return Err(Error::new(arg, "needs at least 2 samples"));
                }
                let d = (*n - 1) as f64;
                Ok(((0..*n).map(|i| i as f64 / d).collect(), 1.0))
            }
            Samples::Times(t) => {
                crate::limits::check_count(arg, "times", t.len(), MAX_TRAJECTORY_SAMPLES)?;
                let last = t.last().copied().unwrap_or(0.0);
                let ok = t.iter().all(|x| x.is_finite() && *x >= 0.0)
                    && t.windows(2).all(|w| w[0] <= w[1])
                    && last > 0.0;
                if !ok {
                    return Err(Error::new(
                        arg,
                        "times must be finite, non-negative and non-decreasing, the last positive",
                    ));
                }
                Ok((t.iter().map(|x| x / last).collect(), last))
            }
        }
    }
}

/// A joint-space trajectory: `k` samples of `dof` joints, each array row-major per sample.
#[derive(Debug, Clone, PartialEq)]
pub struct JointTrajectory {
    /// The sample times: `i / (n - 1)` for a count, else the times given.
    pub t: Vec<f64>,
    /// Positions, `k * dof`.
    pub q: Vec<f64>,
    /// Velocities (per unit normalised time for a count, per second for times).
    pub qd: Vec<f64>,
    /// Accelerations (per unit normalised time squared, or per second squared).
    pub qdd: Vec<f64>,
}

/// The quintic from `q0` to `q1` (rtb's `jtraj`): per joint, with `T` the time scale,
/// `A = 6 (q1 - q0) - 3 (qd1 + qd0) T`, `B = -15 (q1 - q0) + (8 qd0 + 7 qd1) T`,
/// `C = 10 (q1 - q0) - (6 qd0 + 4 qd1) T`, `E = qd0 T`, and at normalised time `tau`
/// `q = A tau^5 + B tau^4 + C tau^3 + E tau + q0`, `qd = dq/dtau / T`, `qdd = d2q/dtau2 / T^2`.
/// `qd0`, `qd1` (default zero) are in units per second for times, per unit time for a count.
pub fn jtraj(
    q0: &[f64],
    q1: &[f64],
    samples: &Samples,
    qd0: Option<&[f64]>,
    qd1: Option<&[f64]>,
) -> Result<JointTrajectory> {
    let n = q0.len();
    let same = |arg: &str, v: &[f64]| {
        if v.len() != n || v.iter().any(|x| !x.is_finite()) {
            return Err(Error::new(arg, "must hold as many finite numbers as q0"));
        }
        Ok(())
    };
    same("q0", q0)?;
    same("q1", q1)?;
    let zeros = vec![0.0; n];
    let v0 = qd0.unwrap_or(&zeros);
    let v1 = qd1.unwrap_or(&zeros);
    same("qd0", v0)?;
    same("qd1", v1)?;
    let (tau, scale) = samples.normalised("t")?;
    let k = tau.len();
    crate::limits::check_count(
        "t",
        "values (samples x joints)",
        k.saturating_mul(n),
        MAX_TRAJECTORY_VALUES,
    )?;
    let mut out = JointTrajectory {
        t: match samples {
            Samples::Times(t) => t.clone(),
            Samples::Count(_) => tau.clone(),
        },
        q: vec![0.0; k * n],
        qd: vec![0.0; k * n],
        qdd: vec![0.0; k * n],
    };
    for j in 0..n {
        let d = q1[j] - q0[j];
        let a = 6.0 * d - 3.0 * (v1[j] + v0[j]) * scale;
        let b = -15.0 * d + (8.0 * v0[j] + 7.0 * v1[j]) * scale;
        let c = 10.0 * d - (6.0 * v0[j] + 4.0 * v1[j]) * scale;
        let e = v0[j] * scale;
        for (i, &s) in tau.iter().enumerate() {
            let at = i * n + j;
            out.q[at] = (((a * s + b) * s + c) * s * s + e) * s + q0[j];
            out.qd[at] = (((5.0 * a * s + 4.0 * b) * s + 3.0 * c) * s * s + e) / scale;
            out.qdd[at] = ((20.0 * a * s + 12.0 * b) * s + 6.0 * c) * s / (scale * scale);
        }
    }
    Ok(out)
}

/// rtb's `trapezoidal(0, 1, ...)` path fraction at normalised time `tau` in `[0, 1]`: speed 1.5,
/// blends of a third: `s = 9/4 tau^2` to `tau = 1/3`, `1.5 tau - 1/4` to `2/3`, then
/// `1 - 9/4 (1 - tau)^2`.
pub fn trapezoidal_s(tau: f64) -> f64 {
    if tau <= 0.0 {
        0.0
    } else if tau <= 1.0 / 3.0 {
        2.25 * tau * tau
    } else if tau <= 2.0 / 3.0 {
        1.5 * tau - 0.25
    } else if tau < 1.0 {
        1.0 - 2.25 * (1.0 - tau) * (1.0 - tau)
    } else {
        1.0
    }
}

/// The pose a fraction `s` of the way from `t0` to `t1` (spatialmath's `trinterp`): position
/// `(1 - s) p0 + s p1`, rotation `R0 exp(s log(R0^T R1))` (shortest-arc slerp). Both must be
/// rigid (checked by the callers); `s` outside `[0, 1]` extrapolates.
pub fn interp(t0: &Matrix4<f64>, t1: &Matrix4<f64>, s: f64) -> Matrix4<f64> {
    let (r0, p0) = crate::transform::split(t0);
    let (r1, p1) = crate::transform::split(t1);
    let w = crate::ik::rotation_vector(&(r0.transpose() * r1));
    let r: Matrix3<f64> = r0 * crate::orientation::axis_angle::exp_so3(&(w * s)).into_inner();
    let p: Vector3<f64> = p0 * (1.0 - s) + p1 * s;
    let mut m = Matrix4::identity();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
    m.fixed_view_mut::<3, 1>(0, 3).copy_from(&p);
    m
}

/// The straight-line path from `t0` to `t1` (rtb's `ctraj`): a pose per sample at
/// `s = trapezoidal_s(tau)`. Errors name `T0`, `T1` or `t`.
pub fn ctraj(t0: &Matrix4<f64>, t1: &Matrix4<f64>, samples: &Samples) -> Result<Vec<Matrix4<f64>>> {
    let t0 = crate::transform::check_rigid("T0", t0)?;
    let t1 = crate::transform::check_rigid("T1", t1)?;
    let (tau, _) = samples.normalised("t")?;
    Ok(tau
        .iter()
        .map(|&x| interp(&t0, &t1, trapezoidal_s(x)))
        .collect())
}

/// Inverse kinematics along a path ([`ikine_path`]); every vector has one entry per pose except
/// `q` (`poses * dof`, row-major per sample).
#[derive(Debug, Clone, PartialEq)]
pub struct PathReport {
    /// The joint values of each sample; where IK found no solution, the previous sample's (the
    /// arm holds); a pose the closed form reaches only outside the limits takes that solution
    /// (with `success` and `within_limits` false).
    pub q: Vec<f64>,
    /// The pose was reached (within 1e-9 for a closed form, the solver's 1e-10 numerically)
    /// and within the joint limits.
    pub success: Vec<bool>,
    /// Some joint moved more than the jump threshold from the previous sample (the first
    /// sample is compared with the start q).
    pub jump: Vec<bool>,
    /// The largest joint step from the previous sample (radians or length units).
    pub step: Vec<f64>,
    /// Every joint within its limits.
    pub within_limits: Vec<bool>,
    /// Yoshikawa's manipulability on the robot's task rows (as `singularity`).
    pub manipulability: Vec<f64>,
    /// The Jacobian lost rank on those rows.
    pub singular: Vec<bool>,
    /// True when the robot's closed form solved the path, false for the numerical solver.
    pub closed_form: bool,
}

/// Inverse kinematics of each pose in order, each from the previous sample's q (the first from
/// `q0`, default the middle of the joint ranges): with a closed form, the solution nearest the
/// previous q (preferring one within limits), else Levenberg-Marquardt seeded at the previous q
/// without restarts (a restart would land on any branch), on the robot's task components (its
/// [`Robot::task_rows`]: the whole pose for six or more joints, x, y, phi for a planar arm, else
/// the position). A pose with no solution keeps the previous q; one the closed form reaches only
/// outside the limits takes that solution, with `success` false. A step of more than `jump_threshold`
/// (radians, or length units for a slider; [`DEFAULT_JUMP_THRESHOLD`] is 0.5) in any joint
/// between consecutive samples is a jump.
pub fn ikine_path(
    robot: &Robot,
    poses: &[Matrix4<f64>],
    q0: Option<&[f64]>,
    jump_threshold: f64,
) -> Result<PathReport> {
    crate::limits::check_count("poses", "poses", poses.len(), MAX_PATH_POSES)?;
    if let Some(q) = q0 {
        robot.check_q(q).map_err(|e| Error::new("q0", e.message))?;
    }
    if !(jump_threshold > 0.0 && jump_threshold.is_finite()) {
        return Err(Error::new("jumpThreshold", "must be a positive number"));
    }
    // bounded work: each pose may take a whole numerical attempt (at most 80 iterations)
    let lm = crate::ik::IkMethod::Lm;
    let per_pose =
        (lm.iterations_per_attempt(None) as u64).saturating_mul(lm.iteration_units(robot.dof()));
    let most = (2 * crate::limits::MAX_IK_WORK / per_pose.max(1)) as usize;
    crate::limits::check_count(
        "poses",
        "poses (for an arm of this many joints)",
        poses.len(),
        most,
    )?;
    for (i, t) in poses.iter().enumerate() {
        crate::transform::check_rigid("", t).map_err(|e| e.within(&format!("poses[{i}]")))?;
    }
    let n = robot.dof();
    let mut prev = q0.map_or_else(|| crate::ik::default_reference(robot), |q| q.to_vec());
    let cf = ClosedForm::new(robot).ok();
    let rows = robot.task_rows(&robot.joint_axes(&prev)?.0);
    let k = poses.len();
    let mut r = PathReport {
        q: Vec::with_capacity(k * n),
        success: Vec::with_capacity(k),
        jump: Vec::with_capacity(k),
        step: Vec::with_capacity(k),
        within_limits: Vec::with_capacity(k),
        manipulability: Vec::with_capacity(k),
        singular: Vec::with_capacity(k),
        closed_form: cf.is_some(),
    };
    let mut mask = [0.0; 6];
    for i in rows.indices() {
        mask[i] = 1.0;
    }
    let mut opts = IkOptions {
        max_restarts: 0,
        mask,
        ..IkOptions::default()
    };
    for t in poses {
        opts.q0 = Some(prev.clone());
        let numeric = |opts: &IkOptions| -> Result<Option<(Vec<f64>, bool)>> {
            let rep = robot.ikine(t, opts)?;
            Ok(rep.success.then_some((rep.q, true)))
        };
        let found = match &cf {
            Some(cf) => {
                let sols = cf.solve(robot, t, Some(&prev), None);
                let best = sols
                    .iter()
                    .find(|s| s.within_limits)
                    .or(sols.first())
                    .map(|s| (s.q.clone(), s.within_limits));
                // at a singularity the closed form picks the free joints arbitrarily (q4 = 0 at
                // a wrist singularity): a jump there gets a numerical step from the previous q,
                // kept if it reaches the pose with a smaller step
                let step = best.as_ref().map_or(0.0, |(q, _)| max_step(q, &prev));
                if step > jump_threshold {
                    opts.mask = cf.task_mask();
                    match numeric(&opts)? {
                        Some(nq) if max_step(&nq.0, &prev) < step => Some(nq),
                        _ => best,
                    }
                } else {
                    best
                }
            }
            None => numeric(&opts)?,
        };
        let (q, ok) = match found {
            Some((q, within)) => (q, within),
            None => (prev.clone(), false),
        };
        let step = max_step(&q, &prev);
        // the task rows' singular values: their product is the manipulability, and a
        // smallest below RANK_TOLERANCE times the largest is a lost direction
        let jr = rows.select(&robot.jacob0(&q)?);
        let full = jr.nrows() <= jr.ncols();
        let sv = crate::svd::singular_values(&jr);
        let (hi, lo) = sv
            .iter()
            .fold((0.0, f64::INFINITY), |(h, l), &x| (x.max(h), x.min(l)));
        r.success.push(ok);
        r.jump.push(step > jump_threshold);
        r.step.push(step);
        r.within_limits
            .push(robot.within_limits(&q, crate::ik::LIMIT_TOLERANCE));
        r.manipulability
            .push(if full { sv.iter().product() } else { 0.0 });
        r.singular
            .push(lo <= crate::chain::RANK_TOLERANCE * hi || lo.is_nan());
        r.q.extend_from_slice(&q);
        prev = q;
    }
    Ok(r)
}

/// The largest change of any joint between two configurations.
fn max_step(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::presets::preset;
    use nalgebra::Rotation3;

    fn max_diff(a: &[f64], b: &[f64]) -> f64 {
        assert_eq!(a.len(), b.len());
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    }

    /// The quintic written independently: solve the 6x6 boundary system for the coefficients in
    /// real time (p(0) = q0, p(T) = q1, p'(0) = v0, p'(T) = v1, p''(0) = p''(T) = 0).
    fn quintic_by_solve(q0: f64, q1: f64, v0: f64, v1: f64, tf: f64, t: f64) -> [f64; 3] {
        let m = nalgebra::Matrix6::<f64>::from_row_slice(&[
            1.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0, //
            0.0,
            1.0,
            0.0,
            0.0,
            0.0,
            0.0, //
            0.0,
            0.0,
            2.0,
            0.0,
            0.0,
            0.0, //
            1.0,
            tf,
            tf.powi(2),
            tf.powi(3),
            tf.powi(4),
            tf.powi(5), //
            0.0,
            1.0,
            2.0 * tf,
            3.0 * tf.powi(2),
            4.0 * tf.powi(3),
            5.0 * tf.powi(4), //
            0.0,
            0.0,
            2.0,
            6.0 * tf,
            12.0 * tf.powi(2),
            20.0 * tf.powi(3),
        ]);
        let b = nalgebra::Vector6::new(q0, v0, 0.0, q1, v1, 0.0);
        let c = m.lu().solve(&b).unwrap();
        let p = (0..6).map(|i| c[i] * t.powi(i as i32)).sum();
        let pd = (1..6).map(|i| i as f64 * c[i] * t.powi(i as i32 - 1)).sum();
        let pdd = (2..6)
            .map(|i| (i * (i - 1)) as f64 * c[i] * t.powi(i as i32 - 2))
            .sum();
        [p, pd, pdd]
    }

    #[test]
    fn jtraj_matches_the_quintic_solved_independently() {
        let q0 = [0.1, -0.4, 2.0];
        let q1 = [1.3, 0.6, -1.0];
        let v0 = [0.2, 0.0, -0.3];
        let v1 = [0.0, 0.5, 0.1];
        // times in seconds, not starting at a round number of steps
        let times: Vec<f64> = (0..41).map(|i| 2.5 * i as f64 / 40.0).collect();
        let tr = jtraj(
            &q0,
            &q1,
            &Samples::Times(times.clone()),
            Some(&v0),
            Some(&v1),
        )
        .unwrap();
        for (i, &t) in times.iter().enumerate() {
            for j in 0..3 {
                let want = quintic_by_solve(q0[j], q1[j], v0[j], v1[j], 2.5, t);
                assert!((tr.q[3 * i + j] - want[0]).abs() < 1e-12, "q {i} {j}");
                assert!((tr.qd[3 * i + j] - want[1]).abs() < 1e-11, "qd {i} {j}");
                assert!((tr.qdd[3 * i + j] - want[2]).abs() < 1e-10, "qdd {i} {j}");
            }
        }
        // a count: over [0, 1], endpoints exact, zero boundary velocity and acceleration
        let tr = jtraj(&q0, &q1, &Samples::Count(11), None, None).unwrap();
        assert_eq!(tr.t.len(), 11);
        assert_eq!(&tr.q[..3], &q0);
        assert!(max_diff(&tr.q[30..], &q1) < 1e-15);
        for a in [&tr.qd[..3], &tr.qd[30..], &tr.qdd[..3], &tr.qdd[30..]] {
            assert!(a.iter().all(|x| x.abs() < 1e-12), "{a:?}");
        }
        // the midpoint of a rest-to-rest quintic is halfway, at peak speed 15/8 (q1 - q0)
        for j in 0..3 {
            assert!((tr.q[15 + j] - 0.5 * (q0[j] + q1[j])).abs() < 1e-15);
            assert!((tr.qd[15 + j] - 1.875 * (q1[j] - q0[j])).abs() < 1e-13);
        }
    }

    #[test]
    fn jtraj_velocities_are_finite_differences_of_positions() {
        let q0 = [0.0, 1.0];
        let q1 = [2.0, -1.0];
        let n = 2001;
        let tr = jtraj(&q0, &q1, &Samples::Count(n), None, None).unwrap();
        let h = 1.0 / (n - 1) as f64;
        for i in (1..n - 1).step_by(37) {
            for j in 0..2 {
                let fd = (tr.q[2 * (i + 1) + j] - tr.q[2 * (i - 1) + j]) / (2.0 * h);
                let fdd = (tr.q[2 * (i + 1) + j] - 2.0 * tr.q[2 * i + j] + tr.q[2 * (i - 1) + j])
                    / (h * h);
                assert!((fd - tr.qd[2 * i + j]).abs() < 1e-5, "qd {i}");
                assert!((fdd - tr.qdd[2 * i + j]).abs() < 1e-3, "qdd {i}");
            }
        }
    }

    #[test]
    fn jtraj_refuses_bad_input_by_name() {
        let e = |r: Result<JointTrajectory>| r.unwrap_err().arg;
        assert_eq!(
            e(jtraj(&[0.0], &[1.0, 2.0], &Samples::Count(5), None, None)),
            "q1"
        );
        assert_eq!(
            e(jtraj(&[0.0], &[f64::NAN], &Samples::Count(5), None, None)),
            "q1"
        );
        assert_eq!(
            e(jtraj(&[0.0], &[1.0], &Samples::Count(1), None, None)),
            "t"
        );
        assert_eq!(
            e(jtraj(&[0.0], &[1.0], &Samples::Count(100_001), None, None)),
            "t"
        );
        assert_eq!(
            e(jtraj(
                &[0.0],
                &[1.0],
                &Samples::Times(vec![0.0, 2.0, 1.0]),
                None,
                None
            )),
            "t"
        );
        assert_eq!(
            e(jtraj(
                &[0.0],
                &[1.0],
                &Samples::Times(vec![0.0, 0.0]),
                None,
                None
            )),
            "t"
        );
        assert_eq!(
            e(jtraj(
                &[0.0],
                &[1.0],
                &Samples::Count(5),
                Some(&[1.0, 2.0]),
                None
            )),
            "qd0"
        );
        let big = vec![0.0; 100];
        assert_eq!(
            e(jtraj(&big, &big, &Samples::Count(100_000), None, None)),
            "t"
        );
    }

    fn pose(rpy: [f64; 3], p: [f64; 3]) -> Matrix4<f64> {
        let r = Rotation3::from_euler_angles(rpy[0], rpy[1], rpy[2]);
        let mut m = Matrix4::identity();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(r.matrix());
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&Vector3::from(p));
        m
    }

    #[test]
    fn ctraj_is_a_straight_line_with_rtb_trapezoidal_spacing() {
        let a = pose([0.1, 0.2, 0.3], [0.5, -0.2, 0.4]);
        let b = pose([-1.0, 0.7, 2.5], [-0.1, 0.6, 0.9]);
        let n = 31;
        let path = ctraj(&a, &b, &Samples::Count(n)).unwrap();
        assert_eq!(path.len(), n);
        assert!((path[0] - a).abs().max() < 1e-15);
        assert!((path[n - 1] - b).abs().max() < 1e-14);
        let p0 = a.fixed_view::<3, 1>(0, 3).into_owned();
        let d = b.fixed_view::<3, 1>(0, 3) - p0;
        // rtb's trapezoidal(0, 1, n): tf = n - 1, V = 1.5 / tf, blend time tb = tf / 3
        let tf = (n - 1) as f64;
        let (v, tb) = (1.5 / tf, tf / 3.0);
        let acc = v / tb;
        for (i, m) in path.iter().enumerate() {
            let t = i as f64;
            let s = if t <= tb {
                acc / 2.0 * t * t
            } else if t <= tf - tb {
                (1.0 - v * tf) / 2.0 + v * t
            } else {
                1.0 - acc / 2.0 * tf * tf + acc * tf * t - acc / 2.0 * t * t
            };
            let p = m.fixed_view::<3, 1>(0, 3) - p0;
            // collinear with the line, at fraction s of it
            assert!(p.cross(&d).norm() < 1e-14, "off the line at {i}");
            assert!(
                (p.dot(&d) / d.norm_squared() - s).abs() < 1e-14,
                "spacing at {i}"
            );
        }
        // times: the same profile on t / max(t)
        let times: Vec<f64> = (0..n).map(|i| 0.1 * i as f64).collect();
        let by_time = ctraj(&a, &b, &Samples::Times(times)).unwrap();
        for (x, y) in by_time.iter().zip(&path) {
            assert!((x - y).abs().max() < 1e-14);
        }
        assert_eq!(
            ctraj(&(a * 2.0), &b, &Samples::Count(3)).unwrap_err().arg,
            "T0"
        );
    }

    /// Hamilton quaternion [w, x, y, z] of a rotation matrix (Shepperd), written here for the test.
    fn quat(r: &Matrix3<f64>) -> [f64; 4] {
        let t = r.trace();
        let q = if t > 0.0 {
            let s = 2.0 * (t + 1.0).sqrt();
            [
                s / 4.0,
                (r[(2, 1)] - r[(1, 2)]) / s,
                (r[(0, 2)] - r[(2, 0)]) / s,
                (r[(1, 0)] - r[(0, 1)]) / s,
            ]
        } else if r[(0, 0)] > r[(1, 1)] && r[(0, 0)] > r[(2, 2)] {
            let s = 2.0 * (1.0 + r[(0, 0)] - r[(1, 1)] - r[(2, 2)]).sqrt();
            [
                (r[(2, 1)] - r[(1, 2)]) / s,
                s / 4.0,
                (r[(0, 1)] + r[(1, 0)]) / s,
                (r[(0, 2)] + r[(2, 0)]) / s,
            ]
        } else if r[(1, 1)] > r[(2, 2)] {
            let s = 2.0 * (1.0 + r[(1, 1)] - r[(0, 0)] - r[(2, 2)]).sqrt();
            [
                (r[(0, 2)] - r[(2, 0)]) / s,
                (r[(0, 1)] + r[(1, 0)]) / s,
                s / 4.0,
                (r[(1, 2)] + r[(2, 1)]) / s,
            ]
        } else {
            let s = 2.0 * (1.0 + r[(2, 2)] - r[(0, 0)] - r[(1, 1)]).sqrt();
            [
                (r[(1, 0)] - r[(0, 1)]) / s,
                (r[(0, 2)] + r[(2, 0)]) / s,
                (r[(1, 2)] + r[(2, 1)]) / s,
                s / 4.0,
            ]
        };
        if q[0] < 0.0 {
            q.map(|x| -x)
        } else {
            q
        }
    }

    #[test]
    fn interp_rotation_is_the_shortest_arc_slerp_at_a_constant_rate() {
        for (ra, rb) in [
            ([0.1, 0.2, 0.3], [-1.0, 0.7, 2.5]),
            ([0.0, 0.0, 0.0], [0.0, 0.0, 3.0]), // 172 degrees about z
            ([2.0, -1.0, 0.5], [-2.5, 1.2, -2.9]),
        ] {
            let a = pose(ra, [0.0; 3]);
            let b = pose(rb, [1.0, 2.0, 3.0]);
            let (qa, mut qb) = (
                quat(&a.fixed_view::<3, 3>(0, 0).into_owned()),
                quat(&b.fixed_view::<3, 3>(0, 0).into_owned()),
            );
            let mut dot: f64 = (0..4).map(|i| qa[i] * qb[i]).sum();
            if dot < 0.0 {
                qb = qb.map(|x| -x);
                dot = -dot;
            }
            let theta = dot.min(1.0).acos();
            let n = 20;
            let mut prev: Option<Matrix3<f64>> = None;
            let mut steps = vec![];
            for i in 0..=n {
                let s = i as f64 / n as f64;
                let m = interp(&a, &b, s);
                let r = m.fixed_view::<3, 3>(0, 0).into_owned();
                // the textbook slerp of the quaternions
                let (ka, kb) = (
                    ((1.0 - s) * theta).sin() / theta.sin(),
                    (s * theta).sin() / theta.sin(),
                );
                let q: Vec<f64> = (0..4).map(|j| ka * qa[j] + kb * qb[j]).collect();
                let mut got = quat(&r);
                if got.iter().zip(&q).map(|(x, y)| x * y).sum::<f64>() < 0.0 {
                    got = got.map(|x| -x);
                }
                assert!(max_diff(&got, &q) < 1e-12, "slerp at s = {s}");
                // the position is linear
                let p = m.fixed_view::<3, 1>(0, 3);
                assert!((p - Vector3::new(s, 2.0 * s, 3.0 * s)).norm() < 1e-14);
                if let Some(pr) = prev {
                    let c = (((pr.transpose() * r).trace() - 1.0) / 2.0).clamp(-1.0, 1.0);
                    steps.push(c.acos());
                }
                prev = Some(r);
            }
            // uniform s: equal angles between consecutive rotations, summing to the whole arc
            let total: f64 = steps.iter().sum();
            assert!(
                (total - 2.0 * theta).abs() < 1e-9,
                "{total} vs {}",
                2.0 * theta
            );
            assert!(steps
                .iter()
                .all(|x| (x - 2.0 * theta / n as f64).abs() < 1e-9));
        }
    }

    fn ok_path(
        robot: &Robot,
        q_start: &[f64],
        q_end: &[f64],
        n: usize,
    ) -> (Vec<Matrix4<f64>>, PathReport) {
        let a = robot.fkine(q_start).unwrap();
        let b = robot.fkine(q_end).unwrap();
        let path = ctraj(&a, &b, &Samples::Count(n)).unwrap();
        let r = ikine_path(robot, &path, Some(q_start), DEFAULT_JUMP_THRESHOLD).unwrap();
        (path, r)
    }

    #[test]
    fn ikine_path_follows_a_line_on_one_branch() {
        // closed form (Puma) and numerical (Panda, 7 joints)
        for (name, qa, qb) in [
            (
                "puma560",
                vec![0.0, 0.6, -2.6, 0.1, 0.7, 0.2],
                vec![0.4, 0.3, -2.9, -0.2, 0.9, 0.5],
            ),
            (
                "panda",
                vec![0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8],
                vec![0.3, -0.1, 0.2, -1.9, 0.1, 1.9, 0.6],
            ),
        ] {
            let robot = preset(name).unwrap();
            let n = robot.dof();
            let (path, r) = ok_path(&robot, &qa, &qb, 40);
            assert_eq!(r.closed_form, name == "puma560");
            assert!(r.success.iter().all(|&s| s), "{name}: {:?}", r.success);
            assert!(r.jump.iter().all(|&j| !j), "{name}: jumps {:?}", r.step);
            for (i, t) in path.iter().enumerate() {
                let q = &r.q[i * n..(i + 1) * n];
                let f = robot.fkine(q).unwrap();
                assert!(
                    (f - t).abs().max() < 1e-9,
                    "{name}: pose {i} off by {}",
                    (f - t).abs().max()
                );
            }
            // continuity: each step small, the end near the end configuration's branch
            assert!(r.step.iter().all(|&s| s < 0.2), "{name}: {:?}", r.step);
            if name == "puma560" {
                assert!(max_diff(&r.q[(39 * n)..], &qb) < 1e-8);
            }
        }
    }

    #[test]
    fn ikine_path_flags_a_singularity_and_the_jump_through_it() {
        // Puma: the wrist passes through q5 = 0 (joints 4 and 6 collinear)
        let robot = preset("puma560").unwrap();
        let qa = [0.0, 0.6, -2.6, 0.8, 0.3, 0.2];
        let qb = [0.0, 0.6, -2.6, 0.8, -0.3, 0.2];
        let (_, r) = ok_path(&robot, &qa, &qb, 41);
        let ms = r
            .manipulability
            .iter()
            .cloned()
            .fold(f64::INFINITY, f64::min);
        assert!(
            ms < 1e-3 * r.manipulability[0],
            "manipulability dips to {ms}"
        );
        assert!(r.singular[20], "q5 = 0 mid-path is singular");
        // through it on one branch: the closed form's arbitrary q4 = 0 at the singular sample
        // is replaced by a numerical step from the previous q, so no joint jumps
        assert!(
            r.success.iter().all(|&s| s) && r.jump.iter().all(|&j| !j),
            "{:?}",
            r.step
        );
        assert!(max_diff(&r.q[40 * 6..], &qb) < 1e-8);
        // a planar 2R arm (unit links) whose elbow bends one way only (q2 in [0, pi]) on the line
        // x = 0.01 past its base: folding past pi would leave the limits, so the arm must
        // change elbow, q1 swinging by nearly pi between two samples: a jump
        let arm = Robot::new(
            "2R, elbow one way",
            crate::chain::Convention::Standard,
            vec![
                crate::chain::Link::revolute(1.0, 0.0, 0.0, 0.0),
                crate::chain::Link::revolute(1.0, 0.0, 0.0, 0.0)
                    .with_qlim(0.0, std::f64::consts::PI),
            ],
            Matrix4::identity(),
            Matrix4::identity(),
        )
        .unwrap();
        let a = Matrix4::new_translation(&Vector3::new(0.01, -1.2, 0.0));
        let b = Matrix4::new_translation(&Vector3::new(0.01, 1.2, 0.0));
        let path = ctraj(&a, &b, &Samples::Count(30)).unwrap();
        let sols = arm.ikine_all(&a, None).unwrap();
        let start = sols.iter().find(|s| s.within_limits).unwrap().q.clone();
        let r = ikine_path(&arm, &path, Some(&start), DEFAULT_JUMP_THRESHOLD).unwrap();
        assert!(r.success.iter().all(|&s| s) && r.within_limits.iter().all(|&s| s));
        let big = r.step.iter().cloned().fold(0.0, f64::max);
        assert!(
            r.jump.iter().filter(|&&j| j).count() == 1 && big > 2.5,
            "q1 swings: {:?}",
            r.step
        );
        // |det J| = |sin q2| for unit links: near zero where the elbow folds by the base
        let m0 = r.manipulability[0];
        let mmin = r
            .manipulability
            .iter()
            .cloned()
            .fold(f64::INFINITY, f64::min);
        assert!(mmin < 0.1 && m0 > 0.5, "{m0} {mmin}");
        for (i, t) in path.iter().enumerate() {
            let f = arm.fkine(&r.q[2 * i..2 * i + 2]).unwrap();
            assert!((f.fixed_view::<3, 1>(0, 3) - t.fixed_view::<3, 1>(0, 3)).norm() < 1e-9);
        }
        // an unreachable pose: the sample fails and holds the previous q
        let far = Matrix4::new_translation(&Vector3::new(5.0, 0.0, 0.0));
        let r = ikine_path(&robot, &[far], Some(&qa), DEFAULT_JUMP_THRESHOLD).unwrap();
        assert!(!r.success[0]);
        assert_eq!(r.q, qa.to_vec());
        let e = ikine_path(&robot, &[far * 2.0], None, DEFAULT_JUMP_THRESHOLD).unwrap_err();
        assert_eq!(e.arg, "poses[0]");
    }
}
