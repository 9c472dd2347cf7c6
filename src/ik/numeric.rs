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

use super::{branch_of, default_reference, pose_error, reach, residual_of, settle_turns, IkReport, LIMIT_TOLERANCE};
use crate::chain::robot::affine_from;
use crate::chain::{Joint, Link, Robot};
use crate::error::{check_len, Error, Result};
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
    /// `"lm"`, `"nr"`, `"jt"` or `"ccd"`.
    pub fn parse(s: &str) -> Result<IkMethod> {
        match s {
            "lm" => Ok(IkMethod::Lm),
            "nr" => Ok(IkMethod::Nr),
            "jt" => Ok(IkMethod::Jt),
            "ccd" => Ok(IkMethod::Ccd),
            other => Err(Error::new(
                "options.method",
                format!("unknown method {other:?} (methods: \"lm\" Levenberg-Marquardt, \"nr\" Newton-Raphson, \"jt\" Jacobian transpose, \"ccd\" cyclic coordinate descent)"),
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
            // measured on random reachable targets of the 6- and 7-joint presets: an attempt that
            // has not converged in 20 steps rarely does, and a fresh seed is then cheaper
            IkMethod::Lm => 20,
            IkMethod::Nr => 30,
            IkMethod::Jt => 2000,
            IkMethod::Ccd => 1000,
        }
    }
}

impl serde::Serialize for IkMethod {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

/// Options of [`Robot::ikine`]. Units: `tolerance` in length units for position and radians for
/// orientation (both must be met), `time_budget_ms` in milliseconds.
#[derive(Debug, Clone, PartialEq)]
pub struct IkOptions {
    /// Default `Lm`.
    pub method: IkMethod,
    /// The current q: the first attempt starts here and solutions are turned (by whole turns)
    /// to lie nearest it. Default: the middle of each joint's range (0 where unlimited).
    pub q0: Option<Vec<f64>>,
    /// Success threshold on the position and orientation error; default 1e-10.
    pub tolerance: f64,
    /// Iterations per attempt (a hard cap). Default per method: 20 for lm and 30 for nr, extended
    /// up to fourfold while the error still falls tenfold every 5 iterations; 2000 for jt; 1000
    /// ccd sweeps.
    pub max_iterations: Option<usize>,
    /// Attempts after the first, each from a random q within limits; default 100.
    pub max_restarts: usize,
    /// Stop starting new attempts after this many milliseconds; default none.
    pub time_budget_ms: Option<f64>,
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
        IkOptions { method: IkMethod::Lm, q0: None, tolerance: 1e-10, max_iterations: None, max_restarts: 100, time_budget_ms: None, seed: 1, mask: [1.0; 6], weights: None }
    }
}

impl IkOptions {
    /// Checks every field against `robot`; errors name `options.<field>`.
    pub fn validate(&self, robot: &Robot) -> Result<()> {
        let n = robot.dof();
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return Err(Error::new("options.tolerance", format!("is {} (must be a positive number)", self.tolerance)));
        }
        if let Some(q0) = &self.q0 {
            check_len("options.q0", q0, n).map_err(|e| Error::new("options.q0", format!("{} (the robot has {n} joints)", e.message)))?;
        }
        if self.max_iterations == Some(0) {
            return Err(Error::new("options.maxIterations", "must be at least 1"));
        }
        if let Some(t) = self.time_budget_ms {
            if !(t.is_finite() && t > 0.0) {
                return Err(Error::new("options.timeBudgetMs", format!("is {t} (must be a positive number of milliseconds)")));
            }
        }
        if let Some(i) = self.mask.iter().position(|m| !(m.is_finite() && *m >= 0.0)) {
            return Err(Error::new("options.mask", format!("element {i} is {} (weights must be finite and >= 0)", self.mask[i])));
        }
        if self.mask.iter().all(|m| *m == 0.0) {
            return Err(Error::new("options.mask", "all six weights are 0: nothing to solve for"));
        }
        if let Some(w) = &self.weights {
            check_len("options.weights", w, n).map_err(|e| Error::new("options.weights", format!("{} (one per joint)", e.message)))?;
            if let Some(i) = w.iter().position(|x| *x <= 0.0) {
                return Err(Error::new("options.weights", format!("element {i} is {} (joint weights must be positive)", w[i])));
            }
        }
        Ok(())
    }
}

/// What one attempt did.
#[derive(Debug, Clone, Copy, Default)]
struct Attempt {
    iterations: usize,
    converged: bool,
    damped: usize,
}

/// Buffers and the target of one solve; the iteration loops only read and write these.
struct Work<'a> {
    robot: &'a Robot,
    n: usize,
    rt: Matrix3<f64>,
    pt: Vector3<f64>,
    mask: [f64; 6],
    /// 1 / joint weight.
    inv_w: Vec<f64>,
    tol: f64,
    limits: bool,
    t: [f64; 16],
    /// Weighted Jacobian rows (mask applied), 6n column-major.
    j: Vec<f64>,
    /// Weighted error.
    e: [f64; 6],
    /// Unweighted error.
    raw: [f64; 6],
    cost: f64,
    saved_j: Vec<f64>,
    saved_e: [f64; 6],
    saved_raw: [f64; 6],
    saved_t: [f64; 16],
    dq: Vec<f64>,
}

impl<'a> Work<'a> {
    fn new(robot: &'a Robot, target: &Matrix4<f64>, mask: [f64; 6], weights: Option<&[f64]>, tol: f64, limits: bool) -> Work<'a> {
        let n = robot.dof();
        let (rt, pt) = crate::transform::split(target);
        let inv_w = (0..n).map(|i| weights.and_then(|w| w.get(i)).map_or(1.0, |w| 1.0 / w)).collect();
        Work {
            robot,
            n,
            rt,
            pt,
            mask,
            inv_w,
            tol,
            limits,
            t: [0.0; 16],
            j: vec![0.0; 6 * n],
            e: [0.0; 6],
            raw: [0.0; 6],
            cost: 0.0,
            saved_j: vec![0.0; 6 * n],
            saved_e: [0.0; 6],
            saved_raw: [0.0; 6],
            saved_t: [0.0; 16],
            dq: vec![0.0; n],
        }
    }

    /// Pose, Jacobian and error at q; returns the cost `|e|^2 / 2`.
    #[inline(always)]
    fn eval(&mut self, q: &[f64]) -> f64 {
        self.robot.fkine_jacob0_into(q, &mut self.t, &mut self.j);
        self.raw = pose_error(&self.t, &self.rt, &self.pt);
        let mut cost = 0.0;
        for i in 0..6 {
            self.e[i] = self.raw[i] * self.mask[i];
            cost += self.e[i] * self.e[i];
        }
        for c in self.j.chunks_exact_mut(6) {
            for (x, m) in c.iter_mut().zip(&self.mask) {
                *x *= m;
            }
        }
        // a non-finite pose (absurd joint values) must not steer the solver: treat as infinitely bad
        self.cost = if cost.is_finite() { 0.5 * cost } else { f64::INFINITY };
        self.cost
    }

    fn save(&mut self) {
        self.saved_j.copy_from_slice(&self.j);
        self.saved_e = self.e;
        self.saved_raw = self.raw;
        self.saved_t = self.t;
    }

    fn restore(&mut self, cost: f64) {
        self.j.copy_from_slice(&self.saved_j);
        self.e = self.saved_e;
        self.raw = self.saved_raw;
        self.t = self.saved_t;
        self.cost = cost;
    }

    /// Masked position and orientation errors both within tolerance.
    fn converged(&self) -> bool {
        let part = |r: std::ops::Range<usize>| r.filter(|&i| self.mask[i] != 0.0).map(|i| self.raw[i] * self.raw[i]).sum::<f64>().sqrt();
        part(0..3) <= self.tol && part(3..6) <= self.tol
    }

    /// `J W^-1 J^T` (6x6); rows dropped by the mask get a unit diagonal so that the system stays
    /// regular without affecting the step (their error and Jacobian rows are zero).
    #[inline(always)]
    fn jwjt(&self) -> Matrix6<f64> {
        // the upper triangle by plain loops, then mirrored: the package may be built for size
        // (opt-level "s"), where the generic outer product is not unrolled
        let mut u = [0.0; 36];
        for (c, iw) in self.j.chunks_exact(6).zip(&self.inv_w) {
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
        Matrix6::from_column_slice(&u)
    }

    /// `dq = W^-1 J^T y`.
    #[inline(always)]
    fn back(&mut self, y: &Vector6<f64>) {
        for ((d, c), iw) in self.dq.iter_mut().zip(self.j.chunks_exact(6)).zip(&self.inv_w) {
            *d = iw * (c[0] * y[0] + c[1] * y[1] + c[2] * y[2] + c[3] * y[3] + c[4] * y[4] + c[5] * y[5]);
        }
    }

    /// `trial = q + s dq`, brought within limits.
    fn step(&self, q: &[f64], s: f64, trial: &mut [f64]) {
        for ((t, qi), d) in trial.iter_mut().zip(q).zip(&self.dq) {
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
        let kmin = ((lo - *qi) / TAU).ceil();
        let kmax = ((hi - *qi) / TAU).floor();
        if kmin <= kmax {
            *qi += (if kmin > 0.0 { kmin } else { kmax }) * TAU;
            return;
        }
    }
    *qi = qi.clamp(lo, hi);
}

/// The iteration budget of one attempt: `base` iterations, extended (up to four times) while the
/// error keeps falling at least tenfold every 5 iterations: an attempt creeping along a joint
/// limit towards the target is worth finishing rather than restarting.
struct Budget {
    base: usize,
    cap: usize,
    mark: f64,
}

impl Budget {
    fn new(base: usize, extend: bool) -> Budget {
        Budget { base, cap: if extend { 4 * base } else { base }, mark: f64::INFINITY }
    }

    fn allows(&mut self, iterations: usize, cost: f64) -> bool {
        let check = 5.min(self.base);
        if iterations + check == self.base {
            self.mark = cost;
        }
        if iterations < self.base {
            return true;
        }
        if iterations >= self.cap {
            return false;
        }
        if (iterations - self.base) % check == 0 {
            // cost is a squared error: tenfold in the error is a hundredfold here (written so
            // that a NaN cost stops the attempt)
            #[allow(clippy::neg_cmp_op_on_partial_ord)]
            if !(cost < 1e-2 * self.mark) {
                return false;
            }
            self.mark = cost;
        }
        true
    }
}

fn lm(w: &mut Work, q: &mut [f64], trial: &mut [f64], mut budget: Budget) -> Attempt {
    let mut cost = w.eval(q);
    // starting damping (J J^T is O(1) for metre-sized arms): cautious first steps from a far seed
    let mut lambda = 1e-1;
    let mut a = Attempt::default();
    while budget.allows(a.iterations, cost) {
        if w.converged() {
            a.converged = true;
            return a;
        }
        a.iterations += 1;
        let m = w.jwjt() + Matrix6::identity() * lambda;
        let Some(ch) = m.cholesky() else {
            lambda *= 10.0;
            continue;
        };
        let y = ch.solve(&Vector6::from(w.e));
        w.back(&y);
        w.step(q, 1.0, trial);
        w.save();
        let new_cost = w.eval(trial);
        if new_cost < cost {
            q.copy_from_slice(trial);
            cost = new_cost;
            lambda = (lambda * 0.1).max(1e-12);
        } else {
            w.restore(cost);
            lambda *= 10.0;
            if lambda > 1e8 {
                // a local minimum (or a limit in the way): a fresh seed is the better bet
                break;
            }
        }
    }
    a.converged = w.converged();
    a
}

fn nr(w: &mut Work, q: &mut [f64], trial: &mut [f64], mut budget: Budget) -> Attempt {
    let mut cost = w.eval(q);
    let mut a = Attempt::default();
    while budget.allows(a.iterations, cost) {
        if w.converged() {
            a.converged = true;
            return a;
        }
        a.iterations += 1;
        let eig = w.jwjt().symmetric_eigen();
        let top = eig.eigenvalues.iter().fold(0.0_f64, |m, v| m.max(*v));
        let e = Vector6::from(w.e);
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
        w.back(&y);
        let longest = w.dq.iter().fold(0.0_f64, |m, d| m.max(d.abs()));
        let s = if longest > 1.0 { 1.0 / longest } else { 1.0 };
        if dropped || longest > 1.0 {
            a.damped += 1;
        }
        match backtrack(w, q, trial, cost, s, 10) {
            Some(c) => cost = c,
            None => break,
        }
    }
    a.converged = w.converged();
    a
}

/// Takes the step `q + s dq` (dq in `w.dq`), halving `s` up to `tries` times until the cost falls
/// below `cost`; returns the new cost, or `None` (q and `w` unchanged) if no step lowered it.
fn backtrack(w: &mut Work, q: &mut [f64], trial: &mut [f64], cost: f64, mut s: f64, tries: usize) -> Option<f64> {
    w.save();
    for _ in 0..tries {
        w.step(q, s, trial);
        let new_cost = w.eval(trial);
        if new_cost < cost {
            q.copy_from_slice(trial);
            return Some(new_cost);
        }
        w.restore(cost);
        s *= 0.5;
    }
    None
}

fn jt(w: &mut Work, q: &mut [f64], trial: &mut [f64], max_it: usize) -> Attempt {
    let mut cost = w.eval(q);
    let mut a = Attempt::default();
    while a.iterations < max_it {
        if w.converged() {
            a.converged = true;
            return a;
        }
        a.iterations += 1;
        let e = Vector6::from(w.e);
        let jje = w.jwjt() * e;
        let den = jje.norm_squared();
        if den < 1e-300 {
            break;
        }
        w.back(&e);
        match backtrack(w, q, trial, cost, e.dot(&jje) / den, 6) {
            Some(c) => cost = c,
            None => break,
        }
    }
    a.converged = w.converged();
    a
}

fn ccd(w: &mut Work, q: &mut [f64], _trial: &mut [f64], max_it: usize) -> Attempt {
    let n = w.n;
    let mut a = Attempt::default();
    let wp = if w.mask[..3].iter().any(|m| *m != 0.0) { 1.0 } else { 0.0 };
    let wo = if w.mask[3..].iter().any(|m| *m != 0.0) { 1.0 } else { 0.0 };
    let mut previous = f64::INFINITY;
    while a.iterations < max_it {
        let cost = w.eval(q);
        if w.converged() {
            a.converged = true;
            return a;
        }
        // a sweep that did not lower the error (or a NaN) ends the attempt
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !(cost < previous) && a.iterations > 0 {
            break;
        }
        previous = cost;
        a.iterations += 1;
        // joint axes at q: origin in dq-free scratch (saved_j), reusing the Jacobian buffer layout
        let mut m = affine_from(&w.robot.base);
        let axes = &mut w.saved_j;
        w.robot.chain_joints_into(
            q,
            n,
            &mut m,
            |i, f| {
                axes[6 * i..6 * i + 3].copy_from_slice(&f[9..12]);
                axes[6 * i + 3..6 * i + 6].copy_from_slice(&f[6..9]);
            },
            |_, _| {},
        );
        let mut p = Vector3::new(w.t[12], w.t[13], w.t[14]);
        let mut r = Matrix3::new(w.t[0], w.t[4], w.t[8], w.t[1], w.t[5], w.t[9], w.t[2], w.t[6], w.t[10]);
        for i in (0..n).rev() {
            let o = Vector3::new(axes[6 * i], axes[6 * i + 1], axes[6 * i + 2]);
            let z = Vector3::new(axes[6 * i + 3], axes[6 * i + 4], axes[6 * i + 5]);
            let old = q[i];
            if w.robot.links[i].joint == Joint::Prismatic {
                q[i] += wp * z.dot(&(w.pt - p));
                if w.limits {
                    limit_joint(&w.robot.links[i], &mut q[i]);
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
            add(w.pt - o, p - o, wp);
            for c in 0..3 {
                add(w.rt.column(c).into_owned(), r.column(c).into_owned(), wo);
            }
            q[i] += sb.atan2(ca);
            if w.limits {
                limit_joint(&w.robot.links[i], &mut q[i]);
            }
            let turn = super::geometry::rot(&z, q[i] - old);
            p = o + turn * (p - o);
            r = turn * r;
        }
    }
    w.eval(q);
    a.converged = w.converged();
    a
}

/// SplitMix64: a small, well-mixed, seedable generator (restarts are reproducible).
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_f64(&mut self) -> f64 {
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
fn random_q(robot: &Robot, reference: &[f64], rng: &mut SplitMix64, q: &mut [f64]) {
    for ((qi, l), r) in q.iter_mut().zip(&robot.links).zip(reference) {
        let u = rng.next_f64();
        *qi = match (l.qlim, l.joint) {
            (Some([lo, hi]), _) => lo + u * (hi - lo),
            (None, Joint::Revolute) => -PI + u * TAU,
            (None, Joint::Prismatic) => r - 1.0 + 2.0 * u,
        };
    }
}

/// Milliseconds since the solve began (`Instant` natively; it panics on wasm32, where
/// `Date.now()` serves).
struct Clock {
    #[cfg(not(target_arch = "wasm32"))]
    start: std::time::Instant,
    #[cfg(target_arch = "wasm32")]
    start: f64,
}

impl Clock {
    fn new() -> Clock {
        #[cfg(not(target_arch = "wasm32"))]
        return Clock { start: std::time::Instant::now() };
        #[cfg(target_arch = "wasm32")]
        return Clock { start: js_sys::Date::now() };
    }

    fn elapsed_ms(&self) -> f64 {
        #[cfg(not(target_arch = "wasm32"))]
        return self.start.elapsed().as_secs_f64() * 1e3;
        #[cfg(target_arch = "wasm32")]
        return js_sys::Date::now() - self.start;
    }
}

fn run(method: IkMethod, w: &mut Work, q: &mut [f64], trial: &mut [f64], max_it: usize, extend: bool) -> Attempt {
    match method {
        IkMethod::Lm => lm(w, q, trial, Budget::new(max_it, extend)),
        IkMethod::Nr => nr(w, q, trial, Budget::new(max_it, extend)),
        IkMethod::Jt => jt(w, q, trial, max_it),
        IkMethod::Ccd => ccd(w, q, trial, max_it),
    }
}

/// A few undamped Levenberg-Marquardt steps (no limits) to bring a nearly exact closed-form
/// solution to full accuracy.
pub(crate) fn polish(robot: &Robot, q: &mut [f64], target: &Matrix4<f64>, mask: &[f64; 6]) {
    let mut w = Work::new(robot, target, *mask, None, 1e-14, false);
    let mut trial = q.to_vec();
    lm(&mut w, q, &mut trial, Budget::new(8, false));
}

fn fmt_limit_violation(robot: &Robot, q: &[f64]) -> String {
    let bad: Vec<String> = q
        .iter()
        .zip(&robot.links)
        .enumerate()
        .filter(|(_, (qi, l))| !l.within_limits(**qi, LIMIT_TOLERANCE))
        .map(|(i, (qi, l))| {
            let [lo, hi] = l.qlim.unwrap_or([f64::NEG_INFINITY, f64::INFINITY]);
            format!("joint {} at {qi:.4}, beyond its limits [{lo:.4}, {hi:.4}]", i + 1)
        })
        .collect();
    bad.join("; ")
}

/// The solver behind [`Robot::ikine`] (options already validated).
pub(crate) fn solve(robot: &Robot, target: &Matrix4<f64>, opt: &IkOptions) -> IkReport {
    let n = robot.dof();
    let binary_mask = opt.mask.map(|m| if m != 0.0 { 1.0 } else { 0.0 });
    let reference = opt.q0.clone().unwrap_or_else(|| default_reference(robot));
    let report = |q: Vec<f64>, success: bool, iterations: usize, restarts: usize, reason: String| {
        let residual = residual_of(robot, &q, target, &binary_mask);
        let branch = if success { branch_of(robot, &q) } else { None };
        IkReport { q, success, iterations, restarts, residual, reason, method: opt.method, branch }
    };
    let pt = Vector3::new(target[(0, 3)], target[(1, 3)], target[(2, 3)]);
    if opt.mask[..3].iter().all(|m| *m != 0.0) {
        let (dist, most) = reach(robot, &pt);
        if dist > most * (1.0 + 1e-9) + opt.tolerance {
            return report(
                reference.clone(),
                false,
                0,
                0,
                format!("target is {dist:.3} m from the shoulder (joint 1's axis); the links reach at most {most:.3} m from there, so it is out of reach"),
            );
        }
    }
    let max_it = opt.max_iterations.unwrap_or(opt.method.default_iterations());
    let mut w = Work::new(robot, target, opt.mask, opt.weights.as_deref(), opt.tolerance, true);
    let clock = Clock::new();
    let mut rng = SplitMix64(opt.seed);
    let mut q = vec![0.0; n];
    let mut trial = vec![0.0; n];
    // the best attempt that reached the pose but not within limits, and the lowest-cost one
    let mut out_of_limits: Option<Vec<f64>> = None;
    let mut best: (f64, Vec<f64>) = (f64::INFINITY, reference.clone());
    let (mut iterations, mut damped, mut attempts) = (0, 0, 0);
    let mut timed_out = false;
    for attempt in 0..=opt.max_restarts {
        if attempt == 0 {
            q.copy_from_slice(&reference);
            keep_within_limits(robot, &mut q);
        } else {
            random_q(robot, &reference, &mut rng, &mut q);
        }
        attempts += 1;
        let a = run(opt.method, &mut w, &mut q, &mut trial, max_it, opt.max_iterations.is_none());
        iterations += a.iterations;
        damped += a.damped;
        if a.converged {
            let within = settle_turns(robot, &mut q, &reference);
            let res = residual_of(robot, &q, target, &binary_mask);
            if within && res.position <= opt.tolerance && res.orientation <= opt.tolerance {
                let mut reason = format!("reached the target: position error {:.1e}, orientation error {:.1e} rad", res.position, res.orientation);
                if damped > 0 {
                    reason.push_str(&format!("; {damped} near-singular steps were damped"));
                }
                return report(q, true, iterations, attempts - 1, reason);
            }
            if out_of_limits.is_none() {
                out_of_limits = Some(q.clone());
            }
        } else if w.cost < best.0 {
            best = (w.cost, q.clone());
        }
        if opt.time_budget_ms.is_some_and(|t| clock.elapsed_ms() > t) {
            timed_out = true;
            break;
        }
    }
    let restarts = attempts - 1;
    let budget = if timed_out { format!(" (stopped by the time budget of {} ms)", opt.time_budget_ms.unwrap_or(0.0)) } else { String::new() };
    if let Some(q) = out_of_limits {
        let why = fmt_limit_violation(robot, &q);
        return report(
            q,
            false,
            iterations,
            restarts,
            format!("the pose is reachable only beyond joint limits in {attempts} attempts{budget}: {why}; no solution within limits was found"),
        );
    }
    let task = opt.mask.iter().filter(|m| **m != 0.0).count();
    let res = residual_of(robot, &best.1, target, &binary_mask);
    let mut reason = format!(
        "did not reach the target within tolerance {:.0e} in {attempts} attempts, {iterations} iterations{budget} (closest: position error {:.2e}, orientation error {:.2e} rad); the target may be outside the workspace or need joints beyond their limits",
        opt.tolerance, res.position, res.orientation
    );
    if n < task {
        reason.push_str(&format!(
            "; the arm has {n} joints but the task has {task} components, so most such targets are out of reach: pass a mask, e.g. [1, 1, 1, 0, 0, 0] for position only or [1, 1, 0, 0, 0, 1] for planar x, y, phi"
        ));
    }
    report(best.1, false, iterations, restarts, reason)
}
