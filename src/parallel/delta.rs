//! The Delta robot (Clavel): three rotary motors on a fixed base, each driving an upper arm whose
//! elbow carries a parallelogram forearm down to a moving platform; the parallelograms keep the
//! platform parallel to the base, so its pose is a position only.
//!
//! Geometry and conventions:
//! - Base frame: origin at the centre of the base triangle, z up; the platform hangs below (z < 0).
//! - Arm i (0, 1, 2) lies in the vertical plane at azimuth `phi_i = 2 pi i / 3` from the x axis.
//!   Its motor axis is horizontal, tangent to the circle of radius `base_radius` at that azimuth.
//! - Motor angle `theta_i` (radians): 0 with the upper arm horizontal pointing outward, positive
//!   turning the elbow *down*. Elbow `J_i = Rz(phi_i) [R + L cos theta_i, 0, -L sin theta_i]`.
//! - The forearm of length `l` joins `J_i` to the platform point `P + Rz(phi_i) [r, 0, 0]`.
//! - Lengths in the robot's units (metres for the example).
//!
//! Inverse kinematics is closed form per arm (`A cos theta + B sin theta = K`), forward
//! kinematics the intersection of three spheres of radius `l` (0, 1 or 2 real points, mirror
//! images in the plane of the sphere centres; the lower one is the assembled robot, hanging below
//! its elbows).

use crate::clock::{Deadline, TimeBudget};
use crate::error::{Error, Result};
#[cfg(doc)]
use crate::limits::MAX_WORKSPACE_SAMPLES;
use nalgebra::{Matrix3, Rotation3, Vector3};
use std::f64::consts::PI;

/// Tolerance of the singularity measures (they are normalised to [0, 1]).
pub const SINGULAR_TOLERANCE: f64 = 1e-6;

/// The dimensions of a symmetric Delta robot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeltaParams {
    /// Base centre to each motor axis (R).
    pub base_radius: f64,
    /// Platform centre to each forearm attachment (r).
    pub effector_radius: f64,
    /// Upper arm, motor axis to elbow (L).
    pub upper_arm: f64,
    /// Forearm (parallelogram) length, elbow to platform (l).
    pub forearm: f64,
    /// Motor angle limits `[lo, hi]`, radians, the same for the three motors.
    pub limits: [f64; 2],
}

impl Default for DeltaParams {
    /// An illustrative desktop-sized Delta (not a commercial model): R = 0.20, r = 0.05, L = 0.30,
    /// l = 0.80, motors within [-40 deg, 100 deg].
    fn default() -> Self {
        DeltaParams {
            base_radius: 0.20,
            effector_radius: 0.05,
            upper_arm: 0.30,
            forearm: 0.80,
            limits: [-40.0 * PI / 180.0, 100.0 * PI / 180.0],
        }
    }
}

/// The result of [`Delta::ikine`]: either three motor angles, or the reason there are none.
#[derive(Debug, Clone, PartialEq)]
pub struct DeltaIk {
    /// Motor angles (radians), the elbow-out branch, when `reachable`.
    pub angles: Option<[f64; 3]>,
    /// True if the point is reachable within the motor limits.
    pub reachable: bool,
    /// Why not, in words (`None` when reachable).
    pub reason: Option<String>,
}

/// The result of [`Delta::fkine`].
#[derive(Debug, Clone, PartialEq)]
pub struct DeltaFk {
    /// Every real platform position (0, 1 or 2 of them), lowest first.
    pub solutions: Vec<Vector3<f64>>,
    /// Index into `solutions` of the assembled robot (the lower root), if any.
    pub chosen: Option<usize>,
    /// Why there is no solution, or why it is special (tangent spheres).
    pub reason: Option<String>,
}

/// Singularity measures at a configuration, each normalised to [0, 1] (0 = singular).
#[derive(Debug, Clone, PartialEq)]
pub struct DeltaSingularity {
    /// Per arm, `|u_i . dJ_i/dtheta_i| / (|u_i| L)`: 0 when the forearm is perpendicular to the
    /// elbow's motion (the arm is stretched or folded: an inverse-kinematics, "type 1", singularity;
    /// the platform loses a direction of motion).
    pub inverse: [f64; 3],
    /// `|det [u_1 u_2 u_3]| / (|u_1| |u_2| |u_3|)`: 0 when the three forearms are coplanar (a
    /// direct-kinematics, "type 2", singularity: the platform gains a motion with motors locked).
    pub direct: f64,
    /// True if any measure is below [`SINGULAR_TOLERANCE`].
    pub singular: bool,
    /// The velocity Jacobian `dP/dtheta` (3x3, columns = motors), when not direct-singular.
    pub jacobian: Option<Matrix3<f64>>,
}

/// A symmetric Delta robot.
#[derive(Debug, Clone, PartialEq)]
pub struct Delta {
    /// Its dimensions.
    pub params: DeltaParams,
}

fn azimuth(i: usize) -> Rotation3<f64> {
    Rotation3::from_axis_angle(&Vector3::z_axis(), 2.0 * PI * i as f64 / 3.0)
}

/// `x` wrapped into (-pi, pi].
fn wrap(x: f64) -> f64 {
    let y = (x + PI).rem_euclid(2.0 * PI) - PI;
    if y <= -PI {
        y + 2.0 * PI
    } else {
        y
    }
}

impl Delta {
    /// A Delta with the given dimensions; every length must be positive and finite, the limits
    /// ordered. Errors name the field (`baseRadius`, `limits`, ...).
    pub fn new(params: DeltaParams) -> Result<Delta> {
        let p = params;
        for (name, v) in [
            ("baseRadius", p.base_radius),
            ("effectorRadius", p.effector_radius),
            ("upperArm", p.upper_arm),
            ("forearm", p.forearm),
        ] {
            if !v.is_finite() || v <= 0.0 {
                return Err(Error::new(
                    name,
                    format!("is {v} (must be a positive length)"),
                ));
            }
        }
        let [lo, hi] = p.limits;
        if !lo.is_finite() || !hi.is_finite() || lo > hi || !(hi - lo).is_finite() {
            return Err(Error::new(
                "limits",
                format!("[{lo}, {hi}] must be two finite angles with lo <= hi"),
            ));
        }
        Ok(Delta { params })
    }

    /// Elbow `J_i` in the base frame.
    pub fn elbow(&self, i: usize, theta: f64) -> Vector3<f64> {
        let p = &self.params;
        azimuth(i)
            * Vector3::new(
                p.base_radius + p.upper_arm * theta.cos(),
                0.0,
                -p.upper_arm * theta.sin(),
            )
    }

    /// Motor i's position (where its axis meets the arm's plane), `Rz(phi_i) [R, 0, 0]`.
    pub fn motor(&self, i: usize) -> Vector3<f64> {
        azimuth(i) * Vector3::new(self.params.base_radius, 0.0, 0.0)
    }

    /// The platform's attachment offset of arm i from the platform centre, `Rz(phi_i) [r, 0, 0]`.
    pub fn attachment(&self, i: usize) -> Vector3<f64> {
        azimuth(i) * Vector3::new(self.params.effector_radius, 0.0, 0.0)
    }

    /// `(A, B, K)` of arm i's loop closure `A cos theta + B sin theta = K` for platform point `p`
    /// (from `|J_i(theta) - E_i|^2 = l^2`, in the arm's plane coordinates, x outward, z up).
    fn arm_equation(&self, i: usize, p: &Vector3<f64>) -> (f64, f64, f64) {
        let pr = &self.params;
        let e = azimuth(i).inverse() * (p + self.attachment(i));
        let dx = e.x - pr.base_radius;
        let k =
            pr.forearm * pr.forearm - pr.upper_arm * pr.upper_arm - dx * dx - e.y * e.y - e.z * e.z;
        (-2.0 * pr.upper_arm * dx, 2.0 * pr.upper_arm * e.z, k)
    }

    /// Every real motor angle of arm i (0, 1 or 2, in (-pi, pi]) reaching platform point `p`,
    /// ignoring limits. One root means the arm is at an inverse-kinematics singularity.
    pub fn arm_angles(&self, i: usize, p: &Vector3<f64>) -> Vec<f64> {
        let (a, b, k) = self.arm_equation(i, p);
        let rho = a.hypot(b);
        // a NaN from overflowing input also counts as out of reach
        if rho == 0.0 || rho.is_nan() || k.is_nan() || k.abs() > rho * (1.0 + 1e-12) {
            return Vec::new();
        }
        // a cos + b sin = rho cos(theta - gamma)
        let gamma = b.atan2(a);
        let delta = (k / rho).clamp(-1.0, 1.0).acos();
        if delta == 0.0 {
            return vec![wrap(gamma)];
        }
        vec![wrap(gamma + delta), wrap(gamma - delta)]
    }

    fn arm_miss(&self, i: usize, p: &Vector3<f64>) -> &'static str {
        let (a, b, k) = self.arm_equation(i, p);
        if a.hypot(b) == 0.0 {
            "lies on its motor axis"
        } else if k > 0.0 {
            "is too close to its motor"
        } else {
            "is out of its reach"
        }
    }

    /// Motor angles putting the platform centre at `p`: per arm the elbow-out solution of
    /// `A cos theta + B sin theta = K`. Unreachable points, points outside the motor limits and
    /// points where those angles assemble the robot with the platform elsewhere (the mirror
    /// assembly) are an honest `reachable: false` with the reason: `reachable` means that
    /// [`Delta::fkine`] of `angles` gives `p` back, to 1e-9 in the robot's units (1e-12 of its
    /// size if that is larger).
    pub fn ikine(&self, p: &Vector3<f64>) -> Result<DeltaIk> {
        crate::error::check_finite("p", p.as_slice())?;
        let pr = &self.params;
        let mut angles = [0.0; 3];
        for (i, angle) in angles.iter_mut().enumerate() {
            let roots = self.arm_angles(i, p);
            // elbow out: the root whose elbow is farther from the centre axis
            *angle = match roots.as_slice() {
                [] => {
                    let why = self.arm_miss(i, p);
                    return Ok(DeltaIk { angles: None, reachable: false, reason: Some(format!("arm {}: the platform point {why} (upper arm + forearm cannot close the loop)", i + 1)) });
                }
                [t] => *t,
                [t1, t2, ..] => {
                    if t1.cos() >= t2.cos() {
                        *t1
                    } else {
                        *t2
                    }
                }
            };
            let [lo, hi] = pr.limits;
            if *angle < lo - 1e-12 || *angle > hi + 1e-12 {
                return Ok(DeltaIk {
                    angles: None,
                    reachable: false,
                    reason: Some(format!(
                        "arm {}: motor angle {:.4} rad is outside the limits [{lo:.4}, {hi:.4}]",
                        i + 1,
                        angle
                    )),
                });
            }
        }
        // the loops also close with the platform in the mirror assembly (the upper root, above
        // the plane of the elbows), which forward kinematics does not choose: refuse it here too,
        // so that FK(IK(x)) = x whenever IK succeeds
        let fk = self.fkine(&angles)?;
        let size = pr.base_radius + pr.upper_arm + pr.forearm;
        match fk.chosen {
            Some(k) if (fk.solutions[k] - p).norm() <= super::reach_tolerance(size) => {}
            Some(_) => return Ok(DeltaIk { angles: None, reachable: false, reason: Some("the platform would be in the mirror assembly (above the plane of the elbows), not the robot's".into()) }),
            None => return Ok(DeltaIk { angles: None, reachable: false, reason: fk.reason }),
        }
        Ok(DeltaIk {
            angles: Some(angles),
            reachable: true,
            reason: None,
        })
    }

    /// Platform positions for motor angles `theta`: the points at distance `forearm` from the three
    /// sphere centres `J_i - Rz(phi_i) [r, 0, 0]`. They lie on the line through the centres'
    /// circumcentre normal to their plane; the assembled robot is the lower one.
    pub fn fkine(&self, theta: &[f64; 3]) -> Result<DeltaFk> {
        crate::error::check_finite("angles", theta)?;
        let c: Vec<Vector3<f64>> = (0..3)
            .map(|i| self.elbow(i, theta[i]) - self.attachment(i))
            .collect();
        let (a, b) = (c[0] - c[2], c[1] - c[2]);
        let n = a.cross(&b);
        let n2 = n.norm_squared();
        let scale = a.norm_squared().max(b.norm_squared()).max(1e-300);
        if n2 <= 1e-18 * scale * scale {
            return Ok(DeltaFk { solutions: Vec::new(), chosen: None, reason: Some("degenerate: the three elbows' sphere centres are collinear or coincide (the platform is not determined)".into()) });
        }
        let centre = c[2] + (b * a.norm_squared() - a * b.norm_squared()).cross(&n) / (2.0 * n2);
        let unit = n / n2.sqrt();
        let h2 = self.params.forearm.powi(2) - (c[0] - centre).norm_squared();
        let tol = 1e-12 * self.params.forearm.powi(2);
        if h2 < -tol {
            return Ok(DeltaFk {
                solutions: Vec::new(),
                chosen: None,
                reason: Some(
                    "cannot assemble: the forearms are too short to meet for these motor angles"
                        .into(),
                ),
            });
        }
        let mut solutions = if h2 <= tol {
            vec![centre]
        } else {
            let h = h2.sqrt();
            vec![centre - unit * h, centre + unit * h]
        };
        if solutions.len() == 2 && solutions[1].z < solutions[0].z {
            solutions.swap(0, 1);
        }
        // the assembled robot hangs below its elbows: the lower root (the upper one is its mirror
        // image in the plane of the sphere centres)
        let reason = (solutions.len() == 1).then(|| "the forearms meet in a single point (spheres tangent: a direct-kinematics singularity)".to_string());
        Ok(DeltaFk {
            solutions,
            chosen: Some(0),
            reason,
        })
    }

    /// Singularity measures and the velocity Jacobian at platform position `p` with motor angles
    /// `theta` (a consistent pair, e.g. from `ikine`). From differentiating
    /// `|P + r_i - J_i(theta_i)|^2 = l^2`: `A dP = B dtheta` with rows `A_i = u_i^T`,
    /// `B = diag(u_i . dJ_i/dtheta_i)`, `u_i = P + r_i - J_i`.
    pub fn singularity(&self, p: &Vector3<f64>, theta: &[f64; 3]) -> Result<DeltaSingularity> {
        crate::error::check_finite("p", p.as_slice())?;
        crate::error::check_finite("angles", theta)?;
        let la = self.params.upper_arm;
        let mut a = Matrix3::zeros();
        let mut b = Matrix3::zeros();
        let mut inverse = [0.0; 3];
        let mut norms = 1.0;
        for i in 0..3 {
            let u = p + self.attachment(i) - self.elbow(i, theta[i]);
            let dj = azimuth(i) * Vector3::new(-la * theta[i].sin(), 0.0, -la * theta[i].cos());
            a.set_row(i, &u.transpose());
            b[(i, i)] = u.dot(&dj);
            let un = u.norm().max(1e-300);
            inverse[i] = (b[(i, i)] / (un * la)).abs();
            norms *= un;
        }
        let direct = (a.determinant() / norms).abs();
        if !direct.is_finite() || inverse.iter().any(|m| !m.is_finite()) {
            return Err(Error::new(
                "p",
                "is too far from the robot: the singularity measures overflow",
            ));
        }
        let singular =
            direct < SINGULAR_TOLERANCE || inverse.iter().any(|&m| m < SINGULAR_TOLERANCE);
        let jacobian = if direct < SINGULAR_TOLERANCE {
            None
        } else {
            a.try_inverse().map(|ai| ai * b)
        };
        Ok(DeltaSingularity {
            inverse,
            direct,
            singular,
            jacobian,
        })
    }

    /// `count` reachable platform positions: motor angles drawn uniformly within the limits
    /// (reproducible from `seed`), kept where the robot assembles. Returns the points and, per
    /// point, the smallest singularity measure (0 = singular; for colouring). At most
    /// [`MAX_WORKSPACE_SAMPLES`] points.
    pub fn workspace(&self, count: usize, seed: u64) -> Result<(Vec<Vector3<f64>>, Vec<f64>)> {
        let w = self.sample(count, seed, Deadline::start(None))?;
        Ok((w.points, w.measure))
    }

    /// [`Delta::workspace`] that stops when `budget` runs out, returning the points found so far
    /// with `complete: false`.
    pub fn workspace_within(
        &self,
        count: usize,
        seed: u64,
        budget: TimeBudget,
    ) -> Result<DeltaWorkspace> {
        self.sample(count, seed, Deadline::start(Some(budget)))
    }

    fn sample(&self, count: usize, seed: u64, mut deadline: Deadline) -> Result<DeltaWorkspace> {
        crate::workspace::check_sample_count(count, 3)?;
        let mut rng = crate::workspace::Rng::new(seed);
        let [lo, hi] = self.params.limits;
        let mut w = DeltaWorkspace {
            points: Vec::with_capacity(count),
            measure: Vec::with_capacity(count),
            complete: true,
        };
        // a cap on attempts so that a robot that rarely assembles still returns
        for _ in 0..count.saturating_mul(4) {
            if w.points.len() == count {
                break;
            }
            if deadline.expired() {
                w.complete = false;
                break;
            }
            let theta = [
                rng.uniform(lo, hi),
                rng.uniform(lo, hi),
                rng.uniform(lo, hi),
            ];
            let fk = self.fkine(&theta)?;
            if let Some(k) = fk.chosen {
                let p = fk.solutions[k];
                let s = self.singularity(&p, &theta)?;
                w.points.push(p);
                w.measure
                    .push(s.inverse.iter().copied().fold(s.direct, f64::min));
            }
            deadline.charge(SAMPLE_UNITS);
        }
        Ok(w)
    }
}

/// Work units (see [`crate::clock`]) of one workspace sample: ~0.3 us natively.
const SAMPLE_UNITS: usize = 30;

/// The result of [`Delta::workspace_within`].
#[derive(Debug, Clone, PartialEq)]
pub struct DeltaWorkspace {
    /// Platform positions.
    pub points: Vec<Vector3<f64>>,
    /// The smallest singularity measure at each (0 = singular).
    pub measure: Vec<f64>,
    /// False when the time budget ran out before `count` points were found.
    pub complete: bool,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn delta() -> Delta {
        Delta::new(DeltaParams::default()).unwrap()
    }

    /// The loop-closure equations themselves: every forearm has its length.
    fn closes(d: &Delta, p: &Vector3<f64>, theta: &[f64; 3]) -> f64 {
        (0..3)
            .map(|i| ((p + d.attachment(i) - d.elbow(i, theta[i])).norm() - d.params.forearm).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn ikine_closes_the_loops_and_fkine_returns_the_point() {
        let d = delta();
        let p = Vector3::new(0.05, -0.08, -0.75);
        let ik = d.ikine(&p).unwrap();
        let th = ik.angles.unwrap();
        assert!(closes(&d, &p, &th) < 1e-12);
        let fk = d.fkine(&th).unwrap();
        assert_eq!(fk.solutions.len(), 2);
        let got = fk.solutions[fk.chosen.unwrap()];
        assert!((got - p).norm() < 1e-12, "{got}");
        // the other root is the mirror image above, and closes the loops too
        assert!(closes(&d, &fk.solutions[1], &th) < 1e-12 && fk.solutions[1].z > got.z);
    }

    #[test]
    fn symmetric_home_position_is_on_the_axis() {
        let d = delta();
        let fk = d.fkine(&[0.5, 0.5, 0.5]).unwrap();
        let p = fk.solutions[fk.chosen.unwrap()];
        assert!(p.x.abs() < 1e-12 && p.y.abs() < 1e-12 && p.z < 0.0);
        // by hand: centre offset R + L cos t - r, depth L sin t + sqrt(l^2 - offset^2)
        let (pr, t) = (d.params, 0.5f64);
        let off = pr.base_radius + pr.upper_arm * t.cos() - pr.effector_radius;
        assert!(
            (p.z + pr.upper_arm * t.sin() + (pr.forearm * pr.forearm - off * off).sqrt()).abs()
                < 1e-12
        );
    }

    #[test]
    fn unreachable_and_limited_points_are_honest_statuses() {
        let d = delta();
        let far = d.ikine(&Vector3::new(0.0, 0.0, -5.0)).unwrap();
        assert!(
            !far.reachable
                && far.angles.is_none()
                && far.reason.unwrap().contains("out of its reach")
        );
        let p = Vector3::new(0.0, 0.0, -0.75);
        let t = d.ikine(&p).unwrap().angles.unwrap()[0];
        let limited = Delta::new(DeltaParams {
            limits: [t + 0.1, t + 0.2],
            ..DeltaParams::default()
        })
        .unwrap();
        assert!(limited
            .ikine(&p)
            .unwrap()
            .reason
            .unwrap()
            .contains("outside the limits"));
        assert!(d
            .ikine(&Vector3::new(0.0, 0.0, -0.3))
            .unwrap()
            .reason
            .unwrap()
            .contains("too close"));
        assert!(d.ikine(&Vector3::new(f64::NAN, 0.0, 0.0)).is_err());
        // huge but finite input: statuses and errors, never NaN
        assert!(
            !d.ikine(&Vector3::new(1e300, -1e300, 1e300))
                .unwrap()
                .reachable
        );
        assert_eq!(
            d.singularity(&Vector3::new(1e300, 1e300, 1e300), &[0.0; 3])
                .unwrap_err()
                .arg,
            "p"
        );
        assert_eq!(
            Delta::new(DeltaParams {
                forearm: -1.0,
                ..DeltaParams::default()
            })
            .unwrap_err()
            .arg,
            "forearm"
        );
        // forearms too short to reach each other: no real solution
        let short = Delta::new(DeltaParams {
            forearm: 0.05,
            ..DeltaParams::default()
        })
        .unwrap();
        assert!(short.fkine(&[0.0, 0.0, 0.0]).unwrap().chosen.is_none());
    }

    #[test]
    fn singularities_are_reported() {
        let d = delta();
        // arm 1 at an inverse-kinematics singularity: sweep its motor with the others fixed and
        // bisect on the sign of u_1 . dJ_1/dtheta_1 (the derivative of its loop equation)
        let signed = |t0: f64| {
            let th = [t0, 0.5, 0.5];
            let fk = d.fkine(&th).unwrap();
            let p = fk.solutions[fk.chosen.unwrap()];
            let u = p + d.attachment(0) - d.elbow(0, t0);
            let la = d.params.upper_arm;
            (u.dot(&Vector3::new(-la * t0.sin(), 0.0, -la * t0.cos())), p)
        };
        // swinging the upper arm up and back over the base (theta_1 near -2.2 rad) folds it onto
        // its forearm's line
        let (mut lo, mut hi) = (-2.6, -1.5);
        assert!(
            signed(lo).0.signum() != signed(hi).0.signum(),
            "the sweep must cross the singularity"
        );
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if signed(mid).0.signum() == signed(lo).0.signum() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let (_, p) = signed(lo);
        let s = d.singularity(&p, &[lo, 0.5, 0.5]).unwrap();
        assert!(s.inverse[0] < 1e-6 && s.singular, "{s:?}");
        // independently: there the two IK roots of arm 1 merge into one
        let roots = d.arm_angles(0, &p);
        assert!(
            roots.len() == 1 || (roots[0] - roots[1]).abs() < 1e-5,
            "{roots:?}"
        );
        // a regular point: no singularity, and the Jacobian matches finite differences of fkine
        let th = [0.4, 0.6, 0.2];
        let fk = d.fkine(&th).unwrap();
        let p = fk.solutions[fk.chosen.unwrap()];
        let s = d.singularity(&p, &th).unwrap();
        assert!(!s.singular);
        let jac = s.jacobian.unwrap();
        let h = 1e-6;
        for k in 0..3 {
            let (mut a, mut b) = (th, th);
            a[k] += h;
            b[k] -= h;
            let (fa, fb) = (d.fkine(&a).unwrap(), d.fkine(&b).unwrap());
            let fd =
                (fa.solutions[fa.chosen.unwrap()] - fb.solutions[fb.chosen.unwrap()]) / (2.0 * h);
            assert!((fd - jac.column(k)).norm() < 1e-6, "{k}");
        }
    }

    #[cfg(not(target_arch = "wasm32"))]
    #[test]
    fn a_5_ms_budget_stops_the_workspace_sampler_within_the_budget() {
        let d = Delta::new(DeltaParams::default()).unwrap();
        let budget = TimeBudget::new(5.0, crate::clock::Clock::system().unwrap()).unwrap();
        let start = std::time::Instant::now();
        let w = d
            .workspace_within(crate::limits::MAX_WORKSPACE_SAMPLES, 1, budget)
            .unwrap();
        let ms = start.elapsed().as_secs_f64() * 1e3;
        assert!(
            ms < 55.0 && !w.complete && !w.points.is_empty(),
            "{ms:.1} ms"
        );
        assert_eq!(d.workspace(10, 1).unwrap().0, w.points[..10].to_vec());
        assert_eq!(
            d.workspace(crate::limits::MAX_WORKSPACE_SAMPLES + 1, 1)
                .unwrap_err()
                .arg,
            "count"
        );
    }
}
