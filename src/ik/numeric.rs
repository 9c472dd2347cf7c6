//! Numerical inverse kinematics: the methods the lecture names.
//!
//! - `"lm"` Levenberg-Marquardt (damped least squares): `dq = W^-1 J^T (J W^-1 J^T + lambda I)^-1 e`
//!   with Marquardt's adaptive damping (lambda falls tenfold after a step that lowers the error,
//!   rises tenfold after one that does not; the step is then retried).
//! - `"nr"` Newton-Raphson with the (weighted) pseudo-inverse `J^+ = W^-1 J^T (J W^-1 J^T)^+`;
//!   directions with singular values below 1e-6 of the largest are dropped and steps longer
//!   than 1 (rad or length unit) are shortened: both are counted as damped steps.
//! - `"jt"` Jacobian transpose `dq = alpha J^T e` with the step length of Buss
//!   (`alpha = e.(J J^T e) / |J J^T e|^2`).
//! - `"ccd"` cyclic coordinate descent: from the last joint to the first, each joint takes the
//!   value that best aligns the tool with the target (closed form per joint).
//!
//! `e = [p_t - p; rotation vector of R_t R^T]` (world frame), each component times its mask
//! weight. Every method works on fixed-size 6x6 systems (`J W^-1 J^T` is 6x6 whatever the number of
//! joints) and preallocated buffers: nothing is allocated inside the iteration loop.
//!
//! Joint limits: each iterate is brought within limits (a revolute joint by whole turns when that
//! reaches the range, otherwise clamped; a prismatic joint clamped); joints without limits keep
//! their true values. An attempt that stalls or runs out of iterations is restarted from a
//! random q within limits drawn from a seeded generator, so results are reproducible.
//!
//! Time budgets: every evaluation and step is charged to a deadline (see [`crate::clock`]) that
//! reads the caller's clock about every 0.1 ms of work, inside the iterations and line searches
//! as well as between attempts; a solve that runs out stops within about a millisecond with
//! [`IkStatus::TimeBudgetExhausted`]. Without a budget nothing reads a clock and the results do
//! not depend on time.

use super::{
    default_reference, pose_error, residual_of, settle_turns, ClosedForm, IkReport, IkStatus,
    Reach, Residual, SolutionSet, LIMIT_TOLERANCE,
};
use crate::chain::robot::affine_from;
use crate::chain::{Joint, Link, Robot};
use crate::clock::{Clock, Deadline, TimeBudget};
use crate::error::{check_len, Error, Result};
use crate::limits::MAX_IK_WORK;
use crate::rounding;
use nalgebra::{Matrix3, Matrix4, Matrix6, Vector3, Vector6};
use std::f64::consts::{PI, TAU};

/// The numerical method.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IkMethod {
    /// Levenberg-Marquardt / damped least squares with adaptive damping.
    Lm,
    /// Newton-Raphson with the pseudo-inverse.
    Nr,
    /// Jacobian transpose.
    Jt,
    /// Cyclic coordinate descent.
    Ccd,
}

impl IkMethod {
    /// Every method, in declaration order (the binding hands their names to JS once).
    pub const ALL: [IkMethod; 4] = [IkMethod::Lm, IkMethod::Nr, IkMethod::Jt, IkMethod::Ccd];

    /// `"lm"`, `"nr"`, `"jt"` or `"ccd"`.
    pub fn parse(s: &str) -> Result<IkMethod> {
        match s {
            "lm" => Ok(IkMethod::Lm),
            "nr" => Ok(IkMethod::Nr),
            "jt" => Ok(IkMethod::Jt),
            "ccd" => Ok(IkMethod::Ccd),
            other => Err(Error::new(
                "options.method",
                format!("unknown method \"{other}\" (methods: \"lm\" Levenberg-Marquardt, \"nr\" Newton-Raphson, \"jt\" Jacobian transpose, \"ccd\" cyclic coordinate descent)"),
            )),
        }
    }

    /// The method's short name.
    pub fn as_str(self) -> &'static str {
        match self {
            IkMethod::Lm => "lm",
            IkMethod::Nr => "nr",
            IkMethod::Jt => "jt",
            IkMethod::Ccd => "ccd",
        }
    }

    /// Iterations per attempt when the caller gives none: the first-order methods converge
    /// linearly and need many more.
    pub fn default_iterations(self) -> usize {
        match self {
            // measured on random reachable targets of the 6- and 7-joint presets and of random
            // 6-8 joint chains: an attempt that has not converged (nor kept its error falling
            // tenfold per 5 steps, see IterationCap) in 14 steps rarely does, and a fresh seed is
            // then cheaper. Against 20: the same medians, p99 0.75-0.9x, 0.91x steps in all;
            // 10 lengthened the median on 6-joint chains (most attempts then restarted)
            IkMethod::Lm => 14,
            IkMethod::Nr => 30,
            IkMethod::Jt => 2000,
            IkMethod::Ccd => 1000,
        }
    }

    /// The most iterations one attempt may take: `max_iterations` if given, else the default
    /// extended up to fourfold (lm and nr; see [`IkOptions::max_iterations`]).
    pub fn iterations_per_attempt(self, max_iterations: Option<usize>) -> usize {
        match (max_iterations, self) {
            (Some(m), _) => m,
            (None, IkMethod::Lm | IkMethod::Nr) => 4 * self.default_iterations(),
            (None, _) => self.default_iterations(),
        }
    }

    /// The work of one iteration on an arm of `joints` joints, in work units of ~10 ns (see
    /// [`crate::clock`]). Measured natively with the line searches a typical iteration takes:
    /// lm ~0.26 us + 34 ns per joint (a 6x6 Cholesky), nr ~2.4 us + 60 ns per joint (a 6x6
    /// eigen-decomposition), jt ~0.06 us + 35 ns per joint, a ccd sweep ~113 ns per joint.
    pub fn iteration_units(self, joints: usize) -> u64 {
        let (per_step, per_joint) = match self {
            IkMethod::Lm => (26, 4),
            IkMethod::Nr => (240, 7),
            IkMethod::Jt => (6, 4),
            IkMethod::Ccd => (2, 12),
        };
        (per_joint as u64)
            .saturating_mul(joints as u64)
            .saturating_add(per_step)
    }

    /// [`IkMethod::iteration_units`] beyond the one evaluation (pose and Jacobian) of the
    /// iteration, which the solver charges to the deadline separately.
    fn step_units(self, joints: usize) -> usize {
        let evaluation = (EVALUATION_UNITS_PER_JOINT * joints) as u64;
        self.iteration_units(joints).saturating_sub(evaluation) as usize
    }
}

impl serde::Serialize for IkMethod {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

/// Options of [`Robot::ikine`]. Units: `tolerance` in length units for position and radians for
/// orientation (both must be met), `time_budget_ms` in milliseconds.
///
/// After the last attempt, if none reached the target and `max_iterations` is the default, the
/// lowest-cost one is continued for up to four attempts' iterations (its cap had cut it short
/// while it still converged slowly, near a joint limit or a singular configuration). Without a
/// time budget the planned work, `(max_restarts + 1)` attempts (`+ 4` for that final run) `x`
/// iterations per attempt `x`
/// [`IkMethod::iteration_units`], may be at most [`MAX_IK_WORK`] (about half a second natively);
/// with one the call stops within about a millisecond of the budget, whatever the iteration counts.
///
/// If that final run misses too (default `max_iterations` again), an arm with a closed form is
/// asked for its solutions: the one nearest `q0` (or the middle of the joint ranges) within the
/// limits is returned, as a success whose `reason` says so. For a 6-joint or planar arm with a
/// geometric closed form (not general 6R), its closed form, when the mask is the task it solves;
/// for a 7-joint arm with a free joint whose held chain has one (the Panda, S-R-S arms), every
/// component masked in, the free-joint closed form with that joint at up to 28 values near the
/// best attempt's, at q0's and across its range. On three sets of 20,000 random reachable
/// targets per arm, misses fell from 7 to 0 (IRB 140), 2 to 0 (UR5) and 15 to 0 (Panda). It adds
/// at most those closed-form solves to a solve that fails.
#[derive(Debug, Clone, PartialEq)]
pub struct IkOptions {
    /// Default `Lm`.
    pub method: IkMethod,
    /// The current q: the first attempt starts here and solutions are turned (by whole turns)
    /// to lie nearest it. Default: the middle of each joint's range (0 where unlimited).
    pub q0: Option<Vec<f64>>,
    /// Success threshold on the position and orientation error; default 1e-10.
    pub tolerance: f64,
    /// Iterations per attempt (a hard cap). Default per method: 14 for lm and 30 for nr, extended
    /// up to fourfold while the error still falls tenfold every 5 iterations (and for lm cut to 6
    /// when the attempt has stalled: its error still above about 0.045, its cost not even a third
    /// of what it was three iterations earlier); 2000 for jt; 1000 ccd sweeps.
    pub max_iterations: Option<usize>,
    /// Attempts after the first, each from a random q within limits; default 100.
    pub max_restarts: usize,
    /// Stop after this many milliseconds (checked inside the iterations and line searches, about
    /// every 0.1 ms of work); default none. The report then says the budget ran out.
    pub time_budget_ms: Option<f64>,
    /// The clock `time_budget_ms` is measured by: default [`Clock::system`] (`Instant`) natively,
    /// none on wasm32, where a budget needs a clock handed in (the JS binding passes `Date.now`).
    pub clock: Option<Clock>,
    /// Seed of the restart generator; default 1 (same inputs, same answer).
    pub seed: u64,
    /// Weights of `[x, y, z, rx, ry, rz]` (world frame); 0 drops a component from the task,
    /// e.g. `[1, 1, 1, 0, 0, 0]` position only, `[1, 1, 0, 0, 0, 1]` planar x, y, phi.
    pub mask: [f64; 6],
    /// Positive per-joint weights: a heavier joint moves less (weighted least-norm steps).
    pub weights: Option<Vec<f64>>,
}

impl Default for IkOptions {
    fn default() -> Self {
        IkOptions {
            method: IkMethod::Lm,
            q0: None,
            tolerance: 1e-10,
            max_iterations: None,
            max_restarts: 100,
            time_budget_ms: None,
            clock: Clock::system(),
            seed: 1,
            mask: [1.0; 6],
            weights: None,
        }
    }
}

impl IkOptions {
    /// Checks every field against `robot`; errors name `options.<field>`.
    pub fn validate(&self, robot: &Robot) -> Result<()> {
        let n = robot.dof();
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return Err(Error::new(
                "options.tolerance",
                format!("is {} (must be a positive number)", self.tolerance),
            ));
        }
        if let Some(q0) = &self.q0 {
            check_len("options.q0", q0, n).map_err(|e| {
                Error::new(
                    "options.q0",
                    format!("{} (the robot has {n} joints)", e.message),
                )
            })?;
        }
        if self.max_iterations == Some(0) {
            return Err(Error::new("options.maxIterations", "must be at least 1"));
        }
        match self.time_budget_ms {
            Some(t) if !(t.is_finite() && t > 0.0) => {
                return Err(Error::new(
                    "options.timeBudgetMs",
                    format!("is {t} (must be a positive number of milliseconds)"),
                ));
            }
            Some(_) if self.clock.is_none() => {
                return Err(Error::new("options.timeBudgetMs", "needs a clock to measure it by: on wasm32 the core has none of its own, so pass options.clock"));
            }
            Some(_) => {}
            None => self.check_planned_work(n)?,
        }
        if let Some(i) = self.mask.iter().position(|m| !(m.is_finite() && *m >= 0.0)) {
            return Err(Error::new(
                "options.mask",
                format!(
                    "element {i} is {} (weights must be finite and >= 0)",
                    self.mask[i]
                ),
            ));
        }
        if self.mask.iter().all(|m| *m == 0.0) {
            return Err(Error::new(
                "options.mask",
                "all six weights are 0: nothing to solve for",
            ));
        }
        if let Some(w) = &self.weights {
            check_len("options.weights", w, n).map_err(|e| {
                Error::new("options.weights", format!("{} (one per joint)", e.message))
            })?;
            if let Some(i) = w.iter().position(|x| *x <= 0.0) {
                return Err(Error::new(
                    "options.weights",
                    format!("element {i} is {} (joint weights must be positive)", w[i]),
                ));
            }
        }
        Ok(())
    }

    /// Without a time budget, refuses a call whose planned work exceeds [`MAX_IK_WORK`].
    fn check_planned_work(&self, joints: usize) -> Result<()> {
        let per_attempt = self.method.iterations_per_attempt(self.max_iterations);
        // the attempts, and with the default caps the final run from the best of them
        let final_attempts = if self.max_iterations.is_none() {
            FINAL_RUN
        } else {
            0
        };
        let attempts = (self.max_restarts as u64).saturating_add(1 + final_attempts as u64);
        let work = attempts
            .saturating_mul(per_attempt as u64)
            .saturating_mul(self.method.iteration_units(joints));
        if work <= MAX_IK_WORK {
            return Ok(());
        }
        let arg = if self.max_iterations.is_some() {
            "options.maxIterations"
        } else {
            "options.maxRestarts"
        };
        let iterations = match self.max_iterations {
            Some(m) => format!("{m} iterations"),
            None => format!(
                "up to {per_attempt} iterations (the {} default)",
                self.method.as_str()
            ),
        };
        Err(Error::new(
            arg,
            format!(
                "{attempts} attempts (maxRestarts + 1) of {iterations} on {joints} joints plan {:.1e} work units (about {:.1} s); at most {:.0e} without a time budget: lower maxIterations or maxRestarts, or set timeBudgetMs",
                work as f64,
                work as f64 * 1e-8,
                MAX_IK_WORK as f64
            ),
        ))
    }
}

/// What one attempt did.
#[derive(Debug, Clone, Copy, Default)]
struct Attempt {
    iterations: usize,
    converged: bool,
    damped: usize,
}

/// The pose, Jacobian and error at one q.
#[derive(Debug)]
struct Evaluation {
    /// `fkine(q)`, column-major.
    pose: [f64; 16],
    /// Jacobian rows times the mask, 6n column-major.
    jacobian: Vec<f64>,
    /// The error times the mask.
    error: [f64; 6],
    /// The error as measured.
    raw_error: [f64; 6],
}

impl Evaluation {
    fn new(n: usize) -> Evaluation {
        Evaluation {
            pose: [0.0; 16],
            jacobian: vec![0.0; 6 * n],
            error: [0.0; 6],
            raw_error: [0.0; 6],
        }
    }

    /// Becomes a copy of `other` (of the same size) without allocating.
    fn copy_from(&mut self, other: &Evaluation) {
        self.pose = other.pose;
        self.jacobian.copy_from_slice(&other.jacobian);
        self.error = other.error;
        self.raw_error = other.raw_error;
    }
}

/// One solve: the target, the buffers the iteration loops read and write (nothing is allocated
/// inside them), and the deadline they charge their work to.
struct Solver<'a> {
    robot: &'a Robot,
    n: usize,
    target_rotation: Matrix3<f64>,
    target_position: Vector3<f64>,
    mask: [f64; 6],
    /// 1 / joint weight.
    inverse_weights: Vec<f64>,
    tolerance: f64,
    limits: bool,
    /// The evaluation at the current iterate.
    now: Evaluation,
    /// The evaluation a rejected trial step goes back to.
    saved: Evaluation,
    /// `|error|^2 / 2` at the current iterate.
    cost: f64,
    /// The joint step `dq`.
    step: Vec<f64>,
    /// Joint axes (origin, direction) at q, 6n: the scratch of a CCD sweep (allocated by the
    /// first, empty for the other methods).
    axes: Vec<f64>,
    deadline: Deadline,
}

/// Work units (see [`crate::clock`]) of one joint's forward kinematics and Jacobian column.
const EVALUATION_UNITS_PER_JOINT: usize = 4;

impl<'a> Solver<'a> {
    fn new(
        robot: &'a Robot,
        target: &Matrix4<f64>,
        mask: [f64; 6],
        weights: Option<&[f64]>,
        tolerance: f64,
        limits: bool,
        deadline: Deadline,
    ) -> Solver<'a> {
        let n = robot.dof();
        let (target_rotation, target_position) = crate::transform::split(target);
        let inverse_weights = (0..n)
            .map(|i| weights.and_then(|w| w.get(i)).map_or(1.0, |w| 1.0 / w))
            .collect();
        Solver {
            robot,
            n,
            target_rotation,
            target_position,
            mask,
            inverse_weights,
            tolerance,
            limits,
            now: Evaluation::new(n),
            saved: Evaluation::new(n),
            cost: 0.0,
            step: vec![0.0; n],
            axes: Vec::new(),
            deadline,
        }
    }

    /// Pose, Jacobian and error at q; returns the cost `|e|^2 / 2`. One copy for every method:
    /// the call is nothing beside the forward kinematics it makes, and inlined into each of its
    /// seven call sites it was 1.3 KB of the lean package (with `lm` optimised for speed).
    #[inline(never)]
    fn evaluate(&mut self, q: &[f64]) -> f64 {
        self.deadline.charge(EVALUATION_UNITS_PER_JOINT * self.n);
        let now = &mut self.now;
        self.robot
            .fkine_jacob0_into(q, &mut now.pose, &mut now.jacobian);
        now.raw_error = pose_error(&now.pose, &self.target_rotation, &self.target_position);
        let mut cost = 0.0;
        for i in 0..6 {
            now.error[i] = now.raw_error[i] * self.mask[i];
            cost += now.error[i] * now.error[i];
        }
        if self.mask != [1.0; 6] {
            for c in now.jacobian.chunks_exact_mut(6) {
                for (x, m) in c.iter_mut().zip(&self.mask) {
                    *x *= m;
                }
            }
        }
        // a non-finite pose (absurd joint values) must not steer the solver: treat as infinitely bad
        self.cost = if cost.is_finite() {
            0.5 * cost
        } else {
            f64::INFINITY
        };
        self.cost
    }

    /// Keeps the current evaluation for [`Solver::restore`].
    fn save(&mut self) {
        self.saved.copy_from(&self.now);
    }

    /// Goes back to the saved evaluation, whose cost was `cost`.
    fn restore(&mut self, cost: f64) {
        self.now.copy_from(&self.saved);
        self.cost = cost;
    }

    /// Masked position and orientation errors both within tolerance.
    fn converged(&self) -> bool {
        let e = &self.now.raw_error;
        let part = |r: std::ops::Range<usize>| {
            r.filter(|&i| self.mask[i] != 0.0)
                .map(|i| e[i] * e[i])
                .sum::<f64>()
                .sqrt()
        };
        part(0..3) <= self.tolerance && part(3..6) <= self.tolerance
    }

    /// `J W^-1 J^T` (6x6, column-major, both triangles); rows dropped by the mask get a unit
    /// diagonal so that the system stays regular without affecting the step (their error and
    /// Jacobian rows are zero).
    #[inline(always)]
    fn jwjt(&self) -> [f64; 36] {
        // the upper triangle by plain loops, then mirrored: the package may be built for size
        // (opt-level "s"), where the generic outer product is not unrolled
        let mut u = [0.0; 36];
        for (c, iw) in self.now.jacobian.chunks_exact(6).zip(&self.inverse_weights) {
            for r in 0..6 {
                let x = c[r] * iw;
                for k in r..6 {
                    u[6 * k + r] += x * c[k];
                }
            }
        }
        for k in 0..6 {
            for r in k + 1..6 {
                u[6 * k + r] = u[6 * r + k];
            }
            if self.mask[k] == 0.0 {
                u[7 * k] = 1.0;
            }
        }
        u
    }

    /// `step = W^-1 J^T y`.
    #[inline(always)]
    fn set_step(&mut self, y: &[f64; 6]) {
        for ((d, c), iw) in self
            .step
            .iter_mut()
            .zip(self.now.jacobian.chunks_exact(6))
            .zip(&self.inverse_weights)
        {
            *d = iw
                * (c[0] * y[0]
                    + c[1] * y[1]
                    + c[2] * y[2]
                    + c[3] * y[3]
                    + c[4] * y[4]
                    + c[5] * y[5]);
        }
    }

    /// `trial = q + s step`, brought within limits.
    fn trial_point(&self, q: &[f64], s: f64, trial: &mut [f64]) {
        for ((t, qi), d) in trial.iter_mut().zip(q).zip(&self.step) {
            *t = qi + s * d;
        }
        if self.limits {
            keep_within_limits(self.robot, trial);
        }
    }
}

/// Brings each joint within its limits (see [`limit_joint`]).
pub(crate) fn keep_within_limits(robot: &Robot, q: &mut [f64]) {
    for (qi, l) in q.iter_mut().zip(&robot.links) {
        limit_joint(l, qi);
    }
}

/// A revolute joint outside its range moves by whole turns if one lands in range, otherwise it is
/// clamped; a prismatic joint is clamped; a joint without limits is untouched.
fn limit_joint(l: &Link, qi: &mut f64) {
    let Some([lo, hi]) = l.qlim else { return };
    if *qi >= lo && *qi <= hi {
        return;
    }
    if l.joint == Joint::Revolute {
        let kmin = rounding::ceil((lo - *qi) / TAU);
        let kmax = rounding::floor((hi - *qi) / TAU);
        if kmin <= kmax {
            *qi += (if kmin > 0.0 { kmin } else { kmax }) * TAU;
            return;
        }
    }
    *qi = qi.clamp(lo, hi);
}

/// The iteration cap of one attempt: `base` iterations, extended (up to four times) while the
/// error keeps falling at least tenfold every 5 iterations: an attempt creeping along a joint
/// limit towards the target is worth finishing rather than restarting.
struct IterationCap {
    base: usize,
    cap: usize,
    /// The cost at the last check of the fall.
    mark: f64,
    /// Whether a stalled attempt ends early (see [`IterationCap::stalled`]).
    stall: bool,
    /// The cost after [`STALL_FROM`] iterations.
    early: f64,
}

impl IterationCap {
    fn new(base: usize, extend: bool) -> IterationCap {
        IterationCap {
            base,
            cap: if extend { base.saturating_mul(4) } else { base },
            mark: f64::INFINITY,
            stall: false,
            early: f64::INFINITY,
        }
    }

    /// With the stall check (see [`STALL_AT`]): the attempt also ends after [`STALL_AT`]
    /// iterations if its cost is still above [`STALL_COST`] and above [`STALL_FALL`] times its
    /// cost after [`STALL_FROM`] iterations.
    fn stalled(mut self) -> IterationCap {
        self.stall = self.base > STALL_AT;
        self
    }

    /// Records the cost after `iterations`; past `base`, every 5 iterations, ends the extension
    /// unless the cost fell a hundredfold (the error tenfold) since the last check.
    fn observe(&mut self, iterations: usize, cost: f64) {
        if self.stall {
            if iterations == STALL_FROM {
                self.early = cost;
            } else if iterations == STALL_AT && cost > STALL_COST && cost > STALL_FALL * self.early
            {
                self.cap = iterations;
                return;
            }
        }
        let check = 5.min(self.base);
        if iterations + check == self.base {
            self.mark = cost;
        }
        if iterations >= self.base && iterations < self.cap && (iterations - self.base) % check == 0
        {
            // written so that a NaN cost ends the attempt
            if cost < 1e-2 * self.mark {
                self.mark = cost;
            } else {
                self.cap = iterations;
            }
        }
    }

    /// True while the attempt may take another iteration.
    fn allows(&self, iterations: usize) -> bool {
        iterations < self.cap
    }
}

/// The stall check of a Levenberg-Marquardt attempt with the default caps: after [`STALL_AT`]
/// iterations, an attempt whose cost `|e|^2 / 2` is still above [`STALL_COST`] (an error above
/// about 0.045 m or rad) and not below [`STALL_FALL`] times its cost after [`STALL_FROM`] iterations
/// has stalled (in a local minimum, or against a joint limit), and a fresh seed is the better bet.
/// Chosen by a sweep natively over 3000 random reachable targets of each of six arms and 1500
/// random 6-8 joint chains, checked on two other sets of targets: 0.89x the iterations in all,
/// p99 0.74-0.77x on the Panda and 0.63-0.74x on the IRB 140, the same medians and success.
const STALL_FROM: usize = 3;
const STALL_AT: usize = 6;
const STALL_FALL: f64 = 0.3;
const STALL_COST: f64 = 1e-3;

/// Solves `(A + lambda I) y = e` for a symmetric 6x6 `A` (column-major, both triangles given) by
/// the Cholesky factorisation `A + lambda I = L L^T`, then `L z = e` and `L^T y = z`; `None`
/// unless `A + lambda I` is positive definite (a pivot not above 0, or NaN). `L` overwrites the
/// lower triangle of `a` as it is computed (each entry is read once, just before). Plain loops
/// over arrays: the lean package is built for size, where nalgebra's generic Cholesky is not
/// inlined (its identity, views and axpy calls were about a fifth of a solve's instructions).
#[inline(always)]
fn damped_solve(mut a: [f64; 36], lambda: f64, e: &[f64; 6]) -> Option<[f64; 6]> {
    // after column j: a[6 c + r] = L(r, c) for c <= j, r >= c
    for j in 0..6 {
        let mut d = a[7 * j] + lambda;
        for k in 0..j {
            d -= a[6 * k + j] * a[6 * k + j];
        }
        // NaN is refused too
        if d.is_nan() || d <= 0.0 {
            return None;
        }
        let pivot = d.sqrt();
        a[7 * j] = pivot;
        for i in j + 1..6 {
            let mut x = a[6 * j + i];
            for k in 0..j {
                x -= a[6 * k + i] * a[6 * k + j];
            }
            a[6 * j + i] = x / pivot;
        }
    }
    let l = &a;
    let mut y = *e;
    for i in 0..6 {
        for k in 0..i {
            y[i] -= l[6 * k + i] * y[k];
        }
        y[i] /= l[7 * i];
    }
    for i in (0..6).rev() {
        for k in i + 1..6 {
            y[i] -= l[6 * i + k] * y[k];
        }
        y[i] /= l[7 * i];
    }
    Some(y)
}

/// The Levenberg-Marquardt damping's factors after an accepted and after a rejected step. Chosen by
/// a sweep over 5000 random reachable targets each of six arms and 1500 random chains of 6-8
/// joints (natively, all within limits): against the textbook 0.1 and 10, the median falls from
/// 10-17 iterations to 9-14 and the total by a tenth, at the same success (0.3 and 3, 0.5 and 2,
/// or Nielsen's gain-ratio rule took more iterations in total).
const LAMBDA_DOWN: f64 = 0.4;
const LAMBDA_UP: f64 = 3.0;

#[cfg_attr(armature_lean, optimize(speed))]
fn lm(s: &mut Solver, q: &mut [f64], trial: &mut [f64], mut cap: IterationCap) -> Attempt {
    let mut cost = s.evaluate(q);
    // the damping: at most 0.1 (J J^T is O(1) for metre-sized arms: cautious first steps from a
    // far seed) and at most the cost |e|^2 / 2, so that near the target the steps are
    // Gauss-Newton's and converge quadratically (a seed 1e-3 rad from the solution: 3-4
    // iterations instead of 9; a seed near a singular configuration no longer creeps along its
    // valley until the cap); times LAMBDA_DOWN after a step that lowers the cost, LAMBDA_UP after
    // one that does not
    let mut lambda = cost.clamp(1e-12, 1e-1);
    let mut a = Attempt::default();
    loop {
        cap.observe(a.iterations, cost);
        if !cap.allows(a.iterations) || s.deadline.expired() {
            break;
        }
        if s.converged() {
            a.converged = true;
            return a;
        }
        a.iterations += 1;
        s.deadline.charge(IkMethod::Lm.step_units(s.n));
        let Some(y) = damped_solve(s.jwjt(), lambda, &s.now.error) else {
            lambda *= 10.0;
            continue;
        };
        s.set_step(&y);
        s.trial_point(q, 1.0, trial);
        s.save();
        let new_cost = s.evaluate(trial);
        if new_cost < cost {
            q.copy_from_slice(trial);
            cost = new_cost;
            lambda = (lambda * LAMBDA_DOWN).min(new_cost).max(1e-12);
        } else {
            s.restore(cost);
            lambda *= LAMBDA_UP;
            if lambda > 1e8 {
                // a local minimum (or a limit in the way): a fresh seed is the better bet
                break;
            }
        }
    }
    a.converged = s.converged();
    a
}

fn nr(s: &mut Solver, q: &mut [f64], trial: &mut [f64], mut cap: IterationCap) -> Attempt {
    let mut cost = s.evaluate(q);
    let mut a = Attempt::default();
    loop {
        cap.observe(a.iterations, cost);
        if !cap.allows(a.iterations) || s.deadline.expired() {
            break;
        }
        if s.converged() {
            a.converged = true;
            return a;
        }
        a.iterations += 1;
        s.deadline.charge(IkMethod::Nr.step_units(s.n));
        let eig = Matrix6::from_column_slice(&s.jwjt()).symmetric_eigen();
        let top = eig.eigenvalues.iter().fold(0.0_f64, |m, v| m.max(*v));
        let e = Vector6::from(s.now.error);
        let mut y = Vector6::zeros();
        let mut dropped = false;
        for i in 0..6 {
            let l = eig.eigenvalues[i];
            // eigenvalues of J J^T are squared singular values: 1e-12 is sigma below 1e-6 sigma_max
            if l > 1e-12 * top && l > 1e-300 {
                let v = eig.eigenvectors.column(i);
                y += v * (v.dot(&e) / l);
            } else {
                dropped = true;
            }
        }
        s.set_step(&y.into());
        let longest = s.step.iter().fold(0.0_f64, |m, d| m.max(d.abs()));
        let length = if longest > 1.0 { 1.0 / longest } else { 1.0 };
        if dropped || longest > 1.0 {
            a.damped += 1;
        }
        match backtrack(s, q, trial, cost, length, 10) {
            Some(c) => cost = c,
            None => break,
        }
    }
    a.converged = s.converged();
    a
}

/// Takes the step `q + length step` (`step` in `s.step`), halving `length` up to `tries` times
/// until the cost falls below `cost`; returns the new cost, or `None` (q and `s` unchanged) if no
/// step lowered it or the time budget ran out first.
fn backtrack(
    s: &mut Solver,
    q: &mut [f64],
    trial: &mut [f64],
    cost: f64,
    mut length: f64,
    tries: usize,
) -> Option<f64> {
    s.save();
    for _ in 0..tries {
        s.trial_point(q, length, trial);
        let new_cost = s.evaluate(trial);
        if new_cost < cost {
            q.copy_from_slice(trial);
            return Some(new_cost);
        }
        s.restore(cost);
        if s.deadline.expired() {
            return None;
        }
        length *= 0.5;
    }
    None
}

fn jt(s: &mut Solver, q: &mut [f64], trial: &mut [f64], max_iterations: usize) -> Attempt {
    let mut cost = s.evaluate(q);
    let mut a = Attempt::default();
    while a.iterations < max_iterations && !s.deadline.expired() {
        if s.converged() {
            a.converged = true;
            return a;
        }
        a.iterations += 1;
        s.deadline.charge(IkMethod::Jt.step_units(s.n));
        let e = Vector6::from(s.now.error);
        let jje = Matrix6::from_column_slice(&s.jwjt()) * e;
        let den = jje.norm_squared();
        if den < 1e-300 {
            break;
        }
        s.set_step(&e.into());
        match backtrack(s, q, trial, cost, e.dot(&jje) / den, 6) {
            Some(c) => cost = c,
            None => break,
        }
    }
    a.converged = s.converged();
    a
}

fn ccd(s: &mut Solver, q: &mut [f64], max_iterations: usize) -> Attempt {
    let n = s.n;
    let mut a = Attempt::default();
    let position_weight = if s.mask[..3].iter().any(|m| *m != 0.0) {
        1.0
    } else {
        0.0
    };
    let orientation_weight = if s.mask[3..].iter().any(|m| *m != 0.0) {
        1.0
    } else {
        0.0
    };
    let mut previous = f64::INFINITY;
    while a.iterations < max_iterations {
        let cost = s.evaluate(q);
        if s.converged() {
            a.converged = true;
            return a;
        }
        // a sweep that did not lower the error (or a NaN) ends the attempt
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !(cost < previous) && a.iterations > 0 {
            break;
        }
        if s.deadline.expired() {
            break;
        }
        previous = cost;
        a.iterations += 1;
        s.deadline.charge(IkMethod::Ccd.step_units(n));
        // joint axes at q: origin and direction of each
        let mut m = affine_from(&s.robot.base);
        s.axes.resize(6 * n, 0.0);
        let axes = &mut s.axes;
        s.robot.chain_joints_into(
            q,
            n,
            &mut m,
            |i, f| {
                axes[6 * i..6 * i + 3].copy_from_slice(&f[9..12]);
                axes[6 * i + 3..6 * i + 6].copy_from_slice(&f[6..9]);
            },
            |_, _| {},
        );
        let t = &s.now.pose;
        let mut p = Vector3::new(t[12], t[13], t[14]);
        let mut r = Matrix3::new(t[0], t[4], t[8], t[1], t[5], t[9], t[2], t[6], t[10]);
        for i in (0..n).rev() {
            let o = Vector3::new(axes[6 * i], axes[6 * i + 1], axes[6 * i + 2]);
            let z = Vector3::new(axes[6 * i + 3], axes[6 * i + 4], axes[6 * i + 5]);
            let old = q[i];
            if s.robot.links[i].joint == Joint::Prismatic {
                q[i] += position_weight * z.dot(&(s.target_position - p));
                if s.limits {
                    limit_joint(&s.robot.links[i], &mut q[i]);
                }
                p += z * (q[i] - old);
                continue;
            }
            // maximise sum u.R(z, th) v over the aligned pairs: A cos th + B sin th
            let (mut ca, mut sb) = (0.0, 0.0);
            let mut add = |u: Vector3<f64>, v: Vector3<f64>, weight: f64| {
                let (uu, vv) = (u - z * z.dot(&u), v - z * z.dot(&v));
                ca += weight * uu.dot(&vv);
                sb += weight * z.dot(&vv.cross(&uu));
            };
            add(s.target_position - o, p - o, position_weight);
            for c in 0..3 {
                add(
                    s.target_rotation.column(c).into_owned(),
                    r.column(c).into_owned(),
                    orientation_weight,
                );
            }
            q[i] += sb.atan2(ca);
            if s.limits {
                limit_joint(&s.robot.links[i], &mut q[i]);
            }
            let turn = super::geometry::rot(&z, q[i] - old);
            p = o + turn * (p - o);
            r = turn * r;
        }
    }
    s.evaluate(q);
    a.converged = s.converged();
    a
}

/// SplitMix64: a small, well-mixed, seedable generator (restarts are reproducible).
pub(crate) struct SplitMix64(pub u64);

impl SplitMix64 {
    pub(crate) fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A random q within limits (unlimited revolute joints in [-pi, pi), unlimited sliders within 1
/// of the reference).
pub(crate) fn random_q(robot: &Robot, reference: &[f64], rng: &mut SplitMix64, q: &mut [f64]) {
    for ((qi, l), r) in q.iter_mut().zip(&robot.links).zip(reference) {
        let u = rng.next_f64();
        *qi = match (l.qlim, l.joint) {
            (Some([lo, hi]), _) => lo + u * (hi - lo),
            (None, Joint::Revolute) => -PI + u * TAU,
            (None, Joint::Prismatic) => r - 1.0 + 2.0 * u,
        };
    }
}

/// The free-joint values a 7-joint arm's [`rescue`] tries across the joint's range, besides those
/// near the best attempt's and the reference's.
const RESCUE_SWEEP: usize = 6;

/// A 7-joint arm's [`rescue`] tries the free joint at the best attempt's value `b` and at
/// `b +- RESCUE_STEP 2^j`, `j < RESCUE_STEPS` (radians: 0.001 to 0.512).
const RESCUE_STEP: f64 = 1e-3;
const RESCUE_STEPS: usize = 10;

/// What [`rescue`] starts from.
struct Rescue<'a> {
    /// The arm's closed form (6 joints or planar), if any.
    closed_form: Option<&'a ClosedForm>,
    /// q0, or the middle of the joint ranges, and its name in the reason.
    reference: &'a [f64],
    near: &'static str,
    /// The lowest-cost unconverged attempt's q (empty if none).
    best: &'a [f64],
    /// The task's components (1 or 0).
    mask: &'a [f64; 6],
}

/// When every attempt (and the final run) missed a target: the arm's closed-form solutions,
/// nearest the reference first, and the first of them within the joint limits that reaches the
/// tolerance (after steps of the method from it when the closed form's check, to
/// `CLOSED_FORM_TOLERANCE`, was not enough), with what [`Rescued`] holds; or, when the closed
/// form has solutions and every one has a joint beyond its limits, the nearest of them
/// ([`Rescued::BeyondLimits`]: the target is reachable, but not within the limits). For a
/// 6-joint or planar arm with a geometric closed form (not general 6R), for a task that it solves
/// (its mask); for a 7-joint arm with a free joint (see [`Robot::free_joint`]) whose held chain
/// has one, every component, with that joint at and near the best attempt's value, at the
/// reference's and at [`RESCUE_SWEEP`] values across its range. The rare reachable targets that
/// random seeds miss (the Panda's and the IRB 140's last few in 10,000) are solved so; a target
/// out of reach costs one closed-form solve more (a 7-joint arm's: up to 28; on four sets of
/// 20,000 Panda targets, 19 of the 21 rescued were found within 0.26 rad of the best attempt's
/// value, one at q0's and one by the sweep).
fn rescue(
    robot: &Robot,
    target: &Matrix4<f64>,
    opt: &IkOptions,
    from: &Rescue,
    s: &mut Solver,
    trial: &mut [f64],
) -> Option<Rescued> {
    let mut spent = 0;
    // the first solution beyond the limits (the nearest the reference in its set), and whether any
    // within them was seen
    let mut beyond: Option<Rescued> = None;
    let mut any_within = false;
    let mut first_within = |set: &SolutionSet, s: &mut Solver| {
        for i in 0..set.count() {
            if !set.within_limits(i) {
                if beyond.is_none() {
                    let q = set.q(i).to_vec();
                    beyond = Some(Rescued::BeyondLimits { q });
                }
                continue;
            }
            any_within = true;
            let mut q = set.q(i).to_vec();
            let mut res = residual_of(robot, &q, target, from.mask);
            if res.position > opt.tolerance || res.orientation > opt.tolerance {
                let cap = opt.method.default_iterations();
                let a = run(opt.method, s, &mut q, trial, cap, false);
                spent += a.iterations;
                if !(a.converged && settle_turns(robot, &mut q, from.reference)) {
                    continue;
                }
                res = residual_of(robot, &q, target, from.mask);
            }
            if res.position <= opt.tolerance && res.orientation <= opt.tolerance {
                return Some((q, res));
            }
        }
        None
    };
    let reached = |(q, residual): (Vec<f64>, Residual), spent: usize, held| Rescued::Reached {
        q,
        residual,
        iterations: spent,
        held,
    };
    if let Some(cf) = from.closed_form {
        // not general 6R: on a target out of reach its elimination may try all 12 rewritings of
        // the chain (~0.6 ms), or fall back to numerical solves where it degenerates
        if cf.task_mask() != *from.mask || cf.is_general() {
            return None;
        }
        let set = cf.solve_set(robot, target, Some(from.reference), opt.weights.as_deref());
        if let Some(found) = first_within(&set, s) {
            return Some(reached(found, spent, None));
        }
    } else {
        if robot.dof() != 7 || from.mask.contains(&0.0) {
            return None;
        }
        let k = robot.free_joint().ok()?;
        let home = super::geometry::Home::of(robot);
        // likewise not where holding the joint leaves a general 6R arm (any 7-joint chain in
        // the full build), which would be 28 such eliminations
        let held = ClosedForm::six(&super::reduced::with_joint_held(&home, k, 0.3)).ok()?;
        if held.is_general() {
            return None;
        }
        // the best attempt's value, then values ever further either side of it (its error is
        // lowest near where the target is reached: the Panda's hardest targets are reached only
        // within a hundredth of a radian of joint 7), q0's, and the sweep across the joint's
        // range
        let mut values = Vec::with_capacity(2 * RESCUE_STEPS + 2 + RESCUE_SWEEP);
        if let Some(&b) = from.best.get(k) {
            values.push(b);
            let mut d = RESCUE_STEP;
            for _ in 0..RESCUE_STEPS {
                values.extend([b - d, b + d]);
                d *= 2.0;
            }
        }
        values.push(from.reference[k]);
        let [lo, hi] = robot.links[k].qlim.unwrap_or([-PI, PI]);
        let (lo, step) = (
            lo.max(-PI),
            (hi.min(PI) - lo.max(-PI)) / RESCUE_SWEEP as f64,
        );
        values.extend((0..RESCUE_SWEEP).map(|j| lo + (j as f64 + 0.5) * step));
        for free in values {
            s.deadline.check_now();
            if s.deadline.expired() {
                return None;
            }
            let Ok(set) = robot.ikine_all_held_set(k, &home, target, free, Some(from.reference))
            else {
                continue;
            };
            if let Some(found) = first_within(&set, s) {
                return Some(reached(found, spent, Some((k, free))));
            }
        }
    }
    if any_within {
        None
    } else {
        beyond
    }
}

/// What [`rescue`] found.
enum Rescued {
    /// A solution within the limits: q, its residual, the iterations spent polishing, and for a
    /// 7-joint arm the joint held and its value.
    Reached {
        q: Vec<f64>,
        residual: Residual,
        iterations: usize,
        held: Option<(usize, f64)>,
    },
    /// Solutions that reach the target, each with some joint beyond its limits, and none within
    /// them (for a 7-joint arm, at the free joint's values tried): the nearest the reference.
    BeyondLimits { q: Vec<f64> },
}

fn run(
    method: IkMethod,
    s: &mut Solver,
    q: &mut [f64],
    trial: &mut [f64],
    max_iterations: usize,
    extend: bool,
) -> Attempt {
    match method {
        IkMethod::Lm => {
            let cap = IterationCap::new(max_iterations, extend);
            // with the default caps only: a cap given is kept as it is
            let cap = if extend { cap.stalled() } else { cap };
            lm(s, q, trial, cap)
        }
        IkMethod::Nr => nr(s, q, trial, IterationCap::new(max_iterations, extend)),
        IkMethod::Jt => jt(s, q, trial, max_iterations),
        IkMethod::Ccd => ccd(s, q, max_iterations),
    }
}

/// A few undamped Levenberg-Marquardt steps (no limits) to bring a nearly exact closed-form
/// solution to full accuracy.
/// `held`: a joint that keeps its value (its weight infinite, so its step is zero).
pub(crate) fn polish(
    robot: &Robot,
    q: &mut [f64],
    target: &Matrix4<f64>,
    mask: &[f64; 6],
    held: Option<usize>,
) {
    let weights: Option<Vec<f64>> = held.map(|k| {
        (0..robot.dof())
            .map(|i| if i == k { f64::INFINITY } else { 1.0 })
            .collect()
    });
    let mut s = Solver::new(
        robot,
        target,
        *mask,
        weights.as_deref(),
        1e-14,
        false,
        Deadline::start(None),
    );
    let mut trial = q.to_vec();
    lm(&mut s, q, &mut trial, IterationCap::new(24, false));
}

fn fmt_limit_violation(robot: &Robot, q: &[f64]) -> String {
    let bad: Vec<String> = q
        .iter()
        .zip(&robot.links)
        .enumerate()
        .filter(|(_, (qi, l))| !l.within_limits(**qi, LIMIT_TOLERANCE))
        .map(|(i, (qi, l))| {
            let [lo, hi] = l.qlim.unwrap_or([f64::NEG_INFINITY, f64::INFINITY]);
            format!(
                "joint {} at {qi:.4}, beyond its limits [{lo:.4}, {hi:.4}]",
                i + 1
            )
        })
        .collect();
    bad.join("; ")
}

/// `" with joint 7 at 2.5265"` for a 7-joint arm's free joint held at a value, else nothing.
fn held_words(held: Option<(usize, f64)>) -> String {
    match held {
        Some((k, v)) => format!(" with joint {} at {v:.4}", k + 1),
        None => String::new(),
    }
}

/// The final run from the best unconverged attempt, as a multiple of the longest attempt.
const FINAL_RUN: usize = 4;

/// The `reason` of a successful solve.
fn reached_reason(res: &Residual, damped: usize) -> String {
    let mut reason = format!(
        "reached the target: position error {:.1e}, orientation error {:.1e} rad",
        res.position, res.orientation
    );
    if damped > 0 {
        reason.push_str(&format!("; {damped} near-singular steps were damped"));
    }
    reason
}

/// The solver behind [`Robot::ikine`] (options already validated). `closed_form`, the arm's
/// closed form if it has one (`ClosedForm::new` of this robot), labels a solution's branch and,
/// when every attempt misses, supplies its solutions (see [`rescue`]); a 7-joint arm's free-joint
/// closed form is found here when needed. With `reached_words` false, a success without damped
/// steps leaves `reason` empty: the binding writes those words in JS from the residual
/// (`reachedReason` in binding/js/boundary.js), since formatting the two numbers in wasm and
/// decoding the string took about 4% of a solve.
pub(crate) fn solve(
    robot: &Robot,
    target: &Matrix4<f64>,
    opt: &IkOptions,
    reach: &Reach,
    closed_form: Option<&ClosedForm>,
    reached_words: bool,
) -> IkReport {
    let budget = opt
        .time_budget_ms
        .zip(opt.clock)
        .map(|(ms, clock)| TimeBudget { ms, clock });
    let deadline = Deadline::start(budget);
    let n = robot.dof();
    let binary_mask = opt.mask.map(|m| if m != 0.0 { 1.0 } else { 0.0 });
    let default;
    let reference: &[f64] = match &opt.q0 {
        Some(q0) => q0,
        None => {
            default = default_reference(robot);
            &default
        }
    };
    // `residual`: of q, over the masked components
    let report = |q: Vec<f64>,
                  residual: Residual,
                  status: IkStatus,
                  iterations: usize,
                  restarts: usize,
                  reason: String| {
        let success = status == IkStatus::Reached;
        let branch = if success {
            closed_form.map(|cf| cf.branch(&q))
        } else {
            None
        };
        IkReport {
            q,
            success,
            status,
            iterations,
            restarts,
            residual,
            reason,
            method: opt.method,
            branch,
        }
    };
    let target_position = Vector3::new(target[(0, 3)], target[(1, 3)], target[(2, 3)]);
    if opt.mask[..3].iter().all(|m| *m != 0.0) {
        let (dist, most) = (reach.distance(&target_position), reach.most());
        if dist > most * (1.0 + 1e-9) + opt.tolerance {
            return report(
                reference.to_vec(),
                residual_of(robot, reference, target, &binary_mask),
                IkStatus::Unreachable,
                0,
                0,
                format!(
                    "target is {dist:.3} m from {}; the links reach at most {most:.3} m from there, so it is out of reach",
                    if reach.slides() { "joint 1's sliding axis" } else { "the shoulder (joint 1's axis)" }
                ),
            );
        }
    }
    let max_iterations = opt
        .max_iterations
        .unwrap_or(opt.method.default_iterations());
    let mut s = Solver::new(
        robot,
        target,
        opt.mask,
        opt.weights.as_deref(),
        opt.tolerance,
        true,
        deadline,
    );
    let mut rng = SplitMix64(opt.seed);
    let mut q = vec![0.0; n];
    let mut trial = vec![0.0; n];
    // the best attempt that reached the pose but not within limits, and the lowest-cost one
    let mut out_of_limits: Option<Vec<f64>> = None;
    // (filled by the first attempt that does not converge: none, in most solves)
    let mut best: (f64, Vec<f64>) = (f64::INFINITY, Vec::new());
    let (mut iterations, mut damped, mut attempts) = (0, 0, 0);
    // The attempts stop at their cap; the best unconverged one (the lowest cost) is often still
    // converging, only slowly (near a joint limit or a singular configuration: the IRB 140's and
    // the Panda's last 0.1% of random targets). With the default caps (a cap given is a hard
    // one), after the last attempt a final run continues from it, FINAL_RUN times the longest
    // attempt, before the solve gives up.
    let final_pass = opt.max_restarts.saturating_add(1);
    for attempt in 0..=final_pass {
        let (cap, extend) = if attempt == final_pass {
            if !(best.0.is_finite() && opt.max_iterations.is_none()) {
                break;
            }
            q.copy_from_slice(&best.1);
            let longest = opt.method.iterations_per_attempt(opt.max_iterations);
            (FINAL_RUN * longest, false)
        } else {
            if attempt == 0 {
                q.copy_from_slice(reference);
                keep_within_limits(robot, &mut q);
            } else {
                random_q(robot, reference, &mut rng, &mut q);
            }
            attempts += 1;
            (max_iterations, opt.max_iterations.is_none())
        };
        let a = run(opt.method, &mut s, &mut q, &mut trial, cap, extend);
        iterations += a.iterations;
        damped += a.damped;
        if a.converged {
            let within = settle_turns(robot, &mut q, reference);
            let res = residual_of(robot, &q, target, &binary_mask);
            if within && res.position <= opt.tolerance && res.orientation <= opt.tolerance {
                let reason = if reached_words || damped > 0 {
                    reached_reason(&res, damped)
                } else {
                    String::new()
                };
                return report(q, res, IkStatus::Reached, iterations, attempts - 1, reason);
            }
            if out_of_limits.is_none() {
                out_of_limits = Some(q.clone());
            }
        } else if s.cost < best.0 {
            best.0 = s.cost;
            best.1.clear();
            best.1.extend_from_slice(&q);
        }
        s.deadline.check_now();
        if s.deadline.expired() {
            break;
        }
    }
    let restarts = attempts - 1;
    let mut by_closed_form = false;
    if opt.max_iterations.is_none() && !s.deadline.expired() {
        let from = Rescue {
            closed_form,
            reference,
            near: if opt.q0.is_some() {
                "q0"
            } else {
                "the middle of the joint ranges"
            },
            best: &best.1,
            mask: &binary_mask,
        };
        match rescue(robot, target, opt, &from, &mut s, &mut trial) {
            Some(Rescued::Reached {
                q,
                residual,
                iterations: polished,
                held,
            }) => {
                let reason = format!(
                    "{}; {attempts} numerical attempts missed it, so this is one of the arm's closed-form solutions{}, of those the nearest {} within the joint limits",
                    reached_reason(&residual, damped),
                    held_words(held),
                    from.near
                );
                let spent = iterations + polished;
                return report(q, residual, IkStatus::Reached, spent, restarts, reason);
            }
            // the pose is reachable, but each closed-form solution is beyond the limits: said
            // as for an attempt that reached it so (below)
            Some(Rescued::BeyondLimits { q }) if out_of_limits.is_none() => {
                out_of_limits = Some(q);
                by_closed_form = true;
            }
            _ => {}
        }
    }
    let timed_out = s.deadline.expired();
    let stopped = match s.deadline.budget_ms() {
        Some(ms) if timed_out => {
            format!(" (stopped by the time budget of {ms} ms after {iterations} iterations)")
        }
        _ => String::new(),
    };
    if let Some(q) = out_of_limits {
        let why = fmt_limit_violation(robot, &q);
        let status = if timed_out {
            IkStatus::TimeBudgetExhausted
        } else {
            IkStatus::OutsideLimits
        };
        let res = residual_of(robot, &q, target, &binary_mask);
        // (the closed form's answer: the one nearest q0, or the middle of the joint ranges)
        let found = if by_closed_form {
            "none of the arm's closed-form solutions is within them"
        } else {
            "no solution within limits was found"
        };
        return report(q, res, status, iterations, restarts, format!("the pose is reachable only beyond joint limits in {attempts} attempts{stopped}: {why}; {found}"));
    }
    let task = opt.mask.iter().filter(|m| **m != 0.0).count();
    // no attempt had a finite cost (or none ran): the reference q
    let best_q = if best.1.is_empty() {
        reference.to_vec()
    } else {
        best.1
    };
    let res = residual_of(robot, &best_q, target, &binary_mask);
    let mut reason = if timed_out {
        format!(
            "did not reach the target within tolerance {:.0e}: stopped by the time budget of {} ms after {attempts} attempts, {iterations} iterations (closest: position error {:.2e}, orientation error {:.2e} rad); a larger timeBudgetMs may reach it",
            opt.tolerance,
            s.deadline.budget_ms().unwrap_or(0.0),
            res.position,
            res.orientation
        )
    } else {
        format!(
            "did not reach the target within tolerance {:.0e} in {attempts} attempts, {iterations} iterations (closest: position error {:.2e}, orientation error {:.2e} rad); the target may be outside the workspace or need joints beyond their limits",
            opt.tolerance, res.position, res.orientation
        )
    };
    if n < task {
        // masks the arm can meet: no more components than joints
        let example = match n {
            1 => "[1, 0, 0, 0, 0, 0] for x",
            2 => "[1, 1, 0, 0, 0, 0] for x and y",
            _ => "[1, 1, 1, 0, 0, 0] for position only or [1, 1, 0, 0, 0, 1] for planar x, y, phi",
        };
        reason.push_str(&format!(
            "; the arm has {n} joints but the task has {task} components, so most such targets are out of reach: pass a mask of at most {n}, e.g. {example}"
        ));
    }
    let status = if timed_out {
        IkStatus::TimeBudgetExhausted
    } else {
        IkStatus::AttemptsExhausted
    };
    report(best_q, res, status, iterations, restarts, reason)
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::chain::presets::preset;
    use crate::chain::Convention;
    use crate::limits::MAX_JOINTS;
    use std::time::Instant;

    const METHODS: [IkMethod; 4] = [IkMethod::Lm, IkMethod::Nr, IkMethod::Jt, IkMethod::Ccd];

    /// A target inside the Puma's bounding sphere that it cannot reach: every attempt fails.
    fn puma_and_a_target_it_cannot_reach() -> (Robot, Matrix4<f64>) {
        let r = preset("puma560").unwrap();
        let mut t = r.fkine(&[0.0; 6]).unwrap();
        t[(0, 3)] = 0.95;
        t[(2, 3)] = 0.67;
        (r, t)
    }

    /// `fkine(q)` reaches `t` to `tol` entry by entry, and q is within every joint limit.
    fn reaches_within_limits(r: &Robot, q: &[f64], t: &Matrix4<f64>, tol: f64) -> bool {
        let m = r.fkine(q).unwrap();
        (m - t).abs().max() <= tol
            && q.iter()
                .zip(&r.links)
                .all(|(v, l)| l.within_limits(*v, LIMIT_TOLERANCE))
    }

    #[test]
    fn a_target_the_random_seeds_miss_is_solved_from_the_closed_form() {
        // the Panda target that failed in stops 13 and 14 (found by a helper among 20,000): few
        // seeds converge there, and none of the 101 random ones did
        let panda = preset("panda").unwrap();
        let q = [1.5156, -0.4986, 0.0297, -0.4631, -0.0091, 1.7089, 2.5328];
        let t = panda.fkine(&q).unwrap();
        let rep = panda.ikine(&t, &IkOptions::default()).unwrap();
        assert!(rep.success, "{}", rep.reason);
        assert!(
            rep.reason.contains("numerical attempts missed it"),
            "{}",
            rep.reason
        );
        assert!(rep.reason.contains("with joint 7 at"), "{}", rep.reason);
        assert!(
            reaches_within_limits(&panda, &rep.q, &t, 1e-9),
            "{:?}",
            rep.q
        );

        // a 6-joint arm: one attempt from a far q0 (max_restarts 0) often misses; each target it
        // misses is then solved by the closed-form solution nearest q0 within the limits
        let puma = preset("puma560").unwrap();
        let q0 = [2.5, -2.0, 2.5, -2.5, 1.5, -2.5];
        let mut rng = SplitMix64(11);
        let (mut rescued, mut q) = (0, vec![0.0; 6]);
        for _ in 0..300 {
            random_q(&puma, &[0.0; 6], &mut rng, &mut q);
            let t = puma.fkine(&q).unwrap();
            let options = IkOptions {
                q0: Some(q0.to_vec()),
                max_restarts: 0,
                ..IkOptions::default()
            };
            let rep = puma.ikine(&t, &options).unwrap();
            assert!(rep.success, "{}", rep.reason);
            assert!(reaches_within_limits(&puma, &rep.q, &t, 1e-9));
            if rep.reason.contains("numerical attempts missed it") {
                rescued += 1;
                let all = puma.ikine_all(&t, Some(&q0)).unwrap();
                let nearest = all.iter().find(|s| s.within_limits).unwrap();
                let gap = nearest.q.iter().zip(&rep.q).map(|(a, b)| (a - b).abs());
                assert!(
                    gap.fold(0.0, f64::max) < 1e-9,
                    "{:?} vs {:?}",
                    rep.q,
                    nearest.q
                );
                assert_eq!(rep.branch.as_deref(), Some(nearest.branch.as_str()));
            }
        }
        assert!(rescued > 0, "no target needed the closed form");
        eprintln!("{rescued} of 300 solved from the closed form");

        // a target out of reach is still a failure: the closed form has no solution there
        let (r, t) = puma_and_a_target_it_cannot_reach();
        let rep = r.ikine(&t, &IkOptions::default()).unwrap();
        assert!(!rep.success);
        assert_eq!(rep.status, IkStatus::AttemptsExhausted, "{}", rep.reason);
    }

    #[test]
    fn a_target_reachable_only_beyond_the_limits_says_so_and_names_the_joints() {
        // found by a walk through the page: a Puma pose behind and below the shoulder; every one
        // of its closed-form solutions has a joint beyond its limits, and the numerical attempts,
        // which stay within them, all miss it
        let puma = preset("puma560").unwrap();
        let deg = std::f64::consts::PI / 180.0;
        let q: Vec<f64> = [16.1, 188.2, -23.8, 16.6, 105.0, 4.4]
            .iter()
            .map(|v| v * deg)
            .collect();
        let t = puma.fkine(&q).unwrap();
        let beyond = |q: &[f64]| -> Vec<usize> {
            (0..6)
                .filter(|&i| {
                    let [lo, hi] = puma.links[i].qlim.unwrap();
                    q[i] < lo - 1e-12 || q[i] > hi + 1e-12
                })
                .collect()
        };
        // no solution within the limits exists: each of the eight, turned by whole turns any way,
        // stays beyond them (checked here against the limits, not by the solver's flag)
        let all = puma.ikine_all(&t, None).unwrap();
        assert_eq!(all.len(), 8);
        for s in &all {
            let within_some_turn = (0..6).all(|i| {
                let [lo, hi] = puma.links[i].qlim.unwrap();
                (-3..=3).any(|k| (lo..=hi).contains(&(s.q[i] + k as f64 * std::f64::consts::TAU)))
            });
            assert!(!within_some_turn, "{:?} fits the limits", s.q);
        }
        let rep = puma.ikine(&t, &IkOptions::default()).unwrap();
        assert!(!rep.success);
        assert_eq!(rep.status, IkStatus::OutsideLimits, "{}", rep.reason);
        // the q reported reaches the pose (by forward kinematics) with the joints it names beyond
        // their limits
        let err = (puma.fkine(&rep.q).unwrap() - t).abs().max();
        assert!(err < 1e-9, "misses by {err:e}");
        let named = beyond(&rep.q);
        assert!(!named.is_empty());
        for i in named {
            assert!(
                rep.reason.contains(&format!("joint {} at", i + 1)),
                "{}",
                rep.reason
            );
        }
        assert!(
            rep.reason.contains("reachable only beyond joint limits"),
            "{}",
            rep.reason
        );
    }

    /// The largest robot accepted: a 1000-joint snake, every iteration ~35-110 us.
    fn snake(n: usize) -> Robot {
        let links = (0..n)
            .map(|i| {
                Link::revolute(
                    1.0 / n as f64,
                    if i % 2 == 0 { 1.5 } else { -1.5 },
                    0.0,
                    0.0,
                )
                .with_qlim(-2.0, 2.0)
            })
            .collect();
        Robot::new(
            "snake",
            Convention::Standard,
            links,
            Matrix4::identity(),
            Matrix4::identity(),
        )
        .unwrap()
    }

    /// Solves with a 5 ms budget and iteration counts that would take hours; checks that the call
    /// returns within the budget (design target 5 ms more; 50 ms more asserted, for loaded test
    /// machines) and says why it stopped.
    fn stops_within_budget(r: &Robot, t: &Matrix4<f64>, method: IkMethod, tolerance: f64) {
        let o = IkOptions {
            method,
            max_iterations: Some(1 << 40),
            max_restarts: 1 << 40,
            time_budget_ms: Some(5.0),
            tolerance,
            ..Default::default()
        };
        let start = Instant::now();
        let rep = r.ikine(t, &o).unwrap();
        let ms = start.elapsed().as_secs_f64() * 1e3;
        assert!(
            ms < 55.0,
            "{method:?} on {} joints took {ms:.1} ms for a 5 ms budget",
            r.dof()
        );
        assert!(
            !rep.success && rep.status == IkStatus::TimeBudgetExhausted,
            "{method:?}: {:?} {}",
            rep.status,
            rep.reason
        );
        assert!(
            rep.reason
                .contains("stopped by the time budget of 5 ms after"),
            "{}",
            rep.reason
        );
        assert!(rep.q.iter().all(|v| v.is_finite()));
    }

    #[test]
    fn a_5_ms_budget_stops_every_method_on_a_6_joint_arm_within_the_budget() {
        let (r, t) = puma_and_a_target_it_cannot_reach();
        for m in METHODS {
            stops_within_budget(&r, &t, m, 1e-10);
        }
    }

    #[test]
    fn a_5_ms_budget_stops_every_method_inside_the_long_iterations_of_the_largest_robot() {
        let r = snake(MAX_JOINTS);
        let t = r.fkine(&vec![0.3; MAX_JOINTS]).unwrap();
        // a tolerance no iterate meets, so that only the budget ends the search
        for m in METHODS {
            stops_within_budget(&r, &t, m, 1e-300);
        }
    }

    thread_local! {
        static READINGS: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
    }

    /// A clock at 0 for its first reading (the start of the budget) and far later afterwards.
    fn expires_after_the_first_reading() -> f64 {
        READINGS.with(|r| {
            r.set(r.get() + 1);
            if r.get() == 1 {
                0.0
            } else {
                1e12
            }
        })
    }

    #[test]
    fn one_attempt_is_cut_short_inside_its_iterations_after_check_every_units_of_work() {
        // one attempt of jt (a first-order method, which creeps for thousands of iterations)
        // whose first reading after the start finds the budget spent: it must stop after about
        // CHECK_EVERY units of work, not at the end of its 100 000 iterations
        let r = snake(50);
        let t = r.fkine(&[0.3; 50]).unwrap();
        READINGS.with(|r| r.set(0));
        let o = IkOptions {
            method: IkMethod::Jt,
            max_iterations: Some(100_000),
            max_restarts: 0,
            time_budget_ms: Some(5.0),
            clock: Some(Clock::new(expires_after_the_first_reading)),
            tolerance: 1e-300,
            ..Default::default()
        };
        let rep = r.ikine(&t, &o).unwrap();
        let per_iteration = IkMethod::Jt.iteration_units(50) as usize;
        assert!(
            rep.iterations <= crate::clock::CHECK_EVERY / per_iteration + 1,
            "{} iterations",
            rep.iterations
        );
        assert_eq!(rep.status, IkStatus::TimeBudgetExhausted, "{}", rep.reason);
        let unbudgeted = r
            .ikine(
                &t,
                &IkOptions {
                    clock: None,
                    time_budget_ms: None,
                    ..o
                },
            )
            .unwrap();
        assert!(
            unbudgeted.iterations > 10 * rep.iterations,
            "{} iterations without a budget",
            unbudgeted.iterations
        );
        assert_eq!(unbudgeted.status, IkStatus::AttemptsExhausted);
    }

    #[test]
    fn a_budget_without_a_clock_is_refused_by_name() {
        let (r, t) = puma_and_a_target_it_cannot_reach();
        let e = r
            .ikine(
                &t,
                &IkOptions {
                    time_budget_ms: Some(5.0),
                    clock: None,
                    ..Default::default()
                },
            )
            .unwrap_err();
        assert_eq!(e.arg, "options.timeBudgetMs");
    }

    #[test]
    fn planned_work_beyond_the_limit_is_refused_unless_a_time_budget_bounds_it() {
        let (r, t) = puma_and_a_target_it_cannot_reach();
        // the defaults pass on every method
        for m in METHODS {
            assert!(
                IkOptions {
                    method: m,
                    ..Default::default()
                }
                .validate(&r)
                .is_ok(),
                "{m:?}"
            );
        }
        let huge = IkOptions {
            max_iterations: Some(usize::MAX),
            max_restarts: usize::MAX,
            ..Default::default()
        };
        let e = r.ikine(&t, &huge).unwrap_err();
        assert_eq!(e.arg, "options.maxIterations");
        assert!(
            e.message.contains("at most 5e7") && e.message.contains("timeBudgetMs"),
            "{e}"
        );
        let e = r
            .ikine(
                &t,
                &IkOptions {
                    max_restarts: 10_000_000,
                    ..Default::default()
                },
            )
            .unwrap_err();
        assert_eq!(e.arg, "options.maxRestarts", "{e}");
        // the defaults of jt on the largest robot plan seconds: refused, with the way out
        let big = snake(MAX_JOINTS);
        let e = IkOptions {
            method: IkMethod::Jt,
            ..Default::default()
        }
        .validate(&big)
        .unwrap_err();
        assert!(e.message.contains("the jt default"), "{e}");
        assert!(IkOptions {
            method: IkMethod::Jt,
            time_budget_ms: Some(100.0),
            ..Default::default()
        }
        .validate(&big)
        .is_ok());
        // the lm defaults pass on it, the nr ones up to ~550 joints
        assert!(IkOptions::default().validate(&big).is_ok());
        assert!(IkOptions {
            method: IkMethod::Nr,
            ..Default::default()
        }
        .validate(&snake(500))
        .is_ok());
    }

    #[test]
    fn the_status_names_how_each_solve_ended() {
        let (r, t) = puma_and_a_target_it_cannot_reach();
        let rep = r
            .ikine(
                &t,
                &IkOptions {
                    max_restarts: 3,
                    ..Default::default()
                },
            )
            .unwrap();
        assert_eq!(
            (rep.success, rep.status),
            (false, IkStatus::AttemptsExhausted)
        );
        let mut far = t;
        far[(0, 3)] = 5.0;
        assert_eq!(
            r.ikine(&far, &IkOptions::default()).unwrap().status,
            IkStatus::Unreachable
        );
        let good = r.fkine(&[0.1, 0.2, 0.3, 0.4, 0.5, 0.6]).unwrap();
        let rep = r.ikine(&good, &IkOptions::default()).unwrap();
        assert!(rep.success && rep.status == IkStatus::Reached);
        // a planar 2R elbow that may only bend one way, asked for the other branch's full pose
        let p = preset("planar2").unwrap();
        let p = Robot::new(
            "2R",
            p.convention,
            vec![
                p.links[0].clone().with_qlim(-PI, PI),
                p.links[1].clone().with_qlim(0.0, 2.5),
            ],
            p.base,
            p.tool,
        )
        .unwrap();
        let t = p.fkine(&[0.2, -0.9]).unwrap();
        let rep = p
            .ikine(
                &t,
                &IkOptions {
                    mask: [1.0, 1.0, 0.0, 0.0, 0.0, 1.0],
                    ..Default::default()
                },
            )
            .unwrap();
        assert!(
            !rep.success
                && matches!(
                    rep.status,
                    IkStatus::OutsideLimits | IkStatus::AttemptsExhausted
                ),
            "{:?}",
            rep.status
        );
        assert_eq!(IkStatus::OutsideLimits.as_str(), "outsideLimits");
    }

    #[test]
    fn the_iteration_cap_extends_only_while_the_error_falls_tenfold_per_5_iterations() {
        let mut cap = IterationCap::new(10, true);
        for i in 0..10 {
            cap.observe(i, 1.0);
            assert!(cap.allows(i));
        }
        // at 5 iterations the mark was 1.0; at 10 the cost must be below 1e-2
        cap.observe(10, 1e-3);
        assert!(cap.allows(10));
        cap.observe(15, 1e-4);
        assert!(
            !cap.allows(15),
            "fell only tenfold in cost, not a hundredfold"
        );
        let mut nan = IterationCap::new(10, true);
        nan.observe(5, 1.0);
        nan.observe(10, f64::NAN);
        assert!(!nan.allows(10));
        assert!(!IterationCap::new(10, false).allows(10));
    }

    #[test]
    fn a_stalled_attempt_ends_at_the_stall_check_and_a_falling_or_nearly_done_one_does_not() {
        // the cost at iteration 3, then at iteration 6
        let run = |at_3: f64, at_6: f64| {
            let mut cap = IterationCap::new(14, true).stalled();
            for i in 0..=STALL_AT {
                let cost = if i < STALL_AT { at_3 } else { at_6 };
                cap.observe(i, cost);
            }
            cap.allows(STALL_AT)
        };
        // a plateau well away from the target: a fresh seed is the better bet
        assert!(!run(0.2, 0.19));
        // falling more than threefold in three iterations: still converging
        assert!(run(0.2, 0.05));
        // near the target (an error below about 0.045) it is never cut, however slowly it falls
        assert!(run(5e-4, 5e-4));
        // the check is only for the default caps (the caller's cap is a hard one, kept as it is)
        let mut hard = IterationCap::new(14, false);
        for i in 0..=STALL_AT {
            hard.observe(i, 0.2);
        }
        assert!(hard.allows(STALL_AT));
    }

    #[test]
    fn levenberg_marquardt_converges_quadratically_from_a_seed_near_the_solution() {
        // the damping follows the cost down, so near the target the steps are Gauss-Newton's:
        // the error is squared each step (with a fixed schedule from 0.1 it took about 9 steps)
        let mut rng = SplitMix64(11);
        for name in ["puma560", "irb140", "ur5", "panda"] {
            let r = preset(name).unwrap();
            for _ in 0..50 {
                let mut q = vec![0.0; r.dof()];
                random_q(&r, &vec![0.0; r.dof()], &mut rng, &mut q);
                let t = r.fkine(&q).unwrap();
                let seed: Vec<f64> = q
                    .iter()
                    .map(|v| v + 1e-3 * (rng.next_f64() - 0.5))
                    .collect();
                let o = IkOptions {
                    q0: Some(seed),
                    max_restarts: 0,
                    ..IkOptions::default()
                };
                let rep = r.ikine(&t, &o).unwrap();
                // within limits the solution may be the seed's neighbour beyond a limit: skip those
                if rep.status == IkStatus::OutsideLimits {
                    continue;
                }
                assert!(rep.success, "{name}: {}", rep.reason);
                assert!(rep.iterations <= 5, "{name}: {} iterations", rep.iterations);
            }
        }
    }

    #[test]
    fn the_damped_solve_satisfies_its_system_and_refuses_what_is_not_positive_definite() {
        let mut rng = SplitMix64(5);
        for case in 0..200 {
            // A = B B^T: symmetric positive semi-definite; rank 6, or rank 3 from 3 columns
            let cols = if case % 2 == 0 { 6 } else { 3 };
            let b = Matrix6::from_fn(|_, c| if c < cols { rng.next_f64() - 0.5 } else { 0.0 });
            let a = b * b.transpose();
            let lambda = [1e-9, 1e-3, 0.1, 10.0][case % 4];
            let e = [0.3, -1.2, 0.7, 2.0, -0.4, 0.05];
            let y = damped_solve(a.as_slice().try_into().unwrap(), lambda, &e).unwrap();
            // the residual of (A + lambda I) y = e, by nalgebra's product
            let m = a + Matrix6::identity() * lambda;
            let r = m * Vector6::from(y) - Vector6::from(e);
            let scale = m.norm() * Vector6::from(y).norm();
            assert!(
                r.norm() <= 1e-12 * scale,
                "case {case}: residual {}",
                r.norm()
            );
        }
        let mut indefinite = [0.0; 36];
        for i in 0..6 {
            indefinite[7 * i] = if i == 4 { -1.0 } else { 1.0 };
        }
        assert!(damped_solve(indefinite, 0.5, &[1.0; 6]).is_none());
        assert!(damped_solve(indefinite, 1.5, &[1.0; 6]).is_some());
        assert!(damped_solve([f64::NAN; 36], 1.0, &[1.0; 6]).is_none());
    }
}
