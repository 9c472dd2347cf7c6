//! The planar five-bar linkage: two motors on the ground at `A_1 = (-d/2, 0)` and `A_2 = (d/2, 0)`
//! drive proximal links to elbows `E_i = A_i + a_i [cos theta_i, sin theta_i]`; distal links of
//! lengths `b_1`, `b_2` meet at the end point `P`. Five links (ground included), five revolute
//! joints, one loop, two degrees of freedom (see [`crate::chain::gruebler_kutzbach`]).
//!
//! Conventions: angles in radians from the +x axis, counter-clockwise; lengths in the robot's
//! units. Branches are chosen by signs of 2D cross products `cross(u, v) = u_x v_y - u_y v_x`:
//! - working mode (inverse kinematics) `sigma_i = sign cross(P - A_i, E_i - A_i)`, default `[+1, -1]`:
//!   with P above the base both elbows point outward;
//! - assembly mode (forward kinematics) `sign cross(E_2 - E_1, P - E_1)`, default `+1`: P on the left
//!   of E_1 -> E_2, i.e. above the elbows in the usual pose.

use crate::clock::{Deadline, TimeBudget};
use crate::error::{Error, Result};
use crate::workspace::Grid2;
use nalgebra::Vector2;

/// Tolerance of the normalised singularity measures.
pub const SINGULAR_TOLERANCE: f64 = 1e-6;

fn cross(u: &Vector2<f64>, v: &Vector2<f64>) -> f64 {
    u.x * v.y - u.y * v.x
}

/// The intersections of circle (`c0`, `r0`) and circle (`c1`, `r1`): the one on the left of
/// `c0 -> c1` first. Empty when they do not meet (or are concentric), one point when tangent.
pub fn circle_intersections(
    c0: &Vector2<f64>,
    r0: f64,
    c1: &Vector2<f64>,
    r1: f64,
) -> Vec<Vector2<f64>> {
    let v = c1 - c0;
    let d = v.norm();
    let scale = r0.max(r1).max(d);
    if d <= 1e-15 * scale {
        return Vec::new();
    }
    let along = (r0 * r0 - r1 * r1 + d * d) / (2.0 * d);
    let h2 = r0 * r0 - along * along;
    let tol = 1e-12 * scale * scale;
    if h2 < -tol {
        return Vec::new();
    }
    let u = v / d;
    let base = c0 + u * along;
    let left = Vector2::new(-u.y, u.x);
    if h2 <= tol {
        return vec![base];
    }
    let h = h2.sqrt();
    vec![base + left * h, base - left * h]
}

/// The dimensions and branch choices of a five-bar.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FiveBarParams {
    /// Distance between the motors, d.
    pub base: f64,
    /// Proximal link lengths `[a_1, a_2]`.
    pub proximal: [f64; 2],
    /// Distal link lengths `[b_1, b_2]`.
    pub distal: [f64; 2],
    /// Motor limits `[lo, hi]` per motor, radians.
    pub limits: [[f64; 2]; 2],
    /// Working mode `[sigma_1, sigma_2]`, each +1 or -1 (see the module docs).
    pub working_mode: [i8; 2],
    /// Assembly mode, +1 or -1.
    pub assembly_mode: i8,
}

impl Default for FiveBarParams {
    /// A symmetric five-bar: d = 0.2, a = 0.2, b = 0.3, motors unlimited, elbows out, P above.
    fn default() -> Self {
        let pi = std::f64::consts::PI;
        FiveBarParams {
            base: 0.2,
            proximal: [0.2, 0.2],
            distal: [0.3, 0.3],
            limits: [[-pi, pi], [-pi, pi]],
            working_mode: [1, -1],
            assembly_mode: 1,
        }
    }
}

/// The result of [`FiveBar::ikine`].
#[derive(Debug, Clone, PartialEq)]
pub struct FiveBarIk {
    /// Motor angles of the working mode, when reachable.
    pub angles: Option<[f64; 2]>,
    /// All real solutions (up to four: two elbows per arm), as `[theta_1, theta_2]`.
    pub solutions: Vec<[f64; 2]>,
    /// True if the chosen working mode reaches P within the limits.
    pub reachable: bool,
    /// Why not, in words.
    pub reason: Option<String>,
}

/// The result of [`FiveBar::fkine`].
#[derive(Debug, Clone, PartialEq)]
pub struct FiveBarFk {
    /// Every real end point (0, 1 or 2), the one left of `E_1 -> E_2` first.
    pub solutions: Vec<Vector2<f64>>,
    /// Index of the assembly mode's solution, if it exists.
    pub chosen: Option<usize>,
    /// Why there is none, or why it is special.
    pub reason: Option<String>,
}

/// Normalised singularity measures (0 = singular).
#[derive(Debug, Clone, PartialEq)]
pub struct FiveBarSingularity {
    /// Per arm `|cross(E_i - A_i, P - E_i)| / (a_i b_i)`: 0 when the arm is stretched or folded
    /// (inverse-kinematics, "type 1": P cannot move along that arm).
    pub inverse: [f64; 2],
    /// `|cross(P - E_1, P - E_2)| / (b_1 b_2)`: 0 when the distal links are aligned (direct, "type 2":
    /// P can move with the motors locked).
    pub direct: f64,
    /// True if any measure is below [`SINGULAR_TOLERANCE`].
    pub singular: bool,
}

/// A planar five-bar linkage.
#[derive(Debug, Clone, PartialEq)]
pub struct FiveBar {
    /// Its dimensions and modes.
    pub params: FiveBarParams,
}

impl FiveBar {
    /// Checks the lengths (positive, finite), limits (ordered) and modes (+1 or -1).
    pub fn new(params: FiveBarParams) -> Result<FiveBar> {
        let p = params;
        let lengths = [
            ("base", p.base),
            ("proximal[0]", p.proximal[0]),
            ("proximal[1]", p.proximal[1]),
            ("distal[0]", p.distal[0]),
            ("distal[1]", p.distal[1]),
        ];
        for (name, v) in lengths {
            if !v.is_finite() || v <= 0.0 {
                return Err(Error::new(
                    name,
                    format!("is {v} (must be a positive length)"),
                ));
            }
        }
        for (i, [lo, hi]) in p.limits.iter().enumerate() {
            if !lo.is_finite() || !hi.is_finite() || lo > hi {
                return Err(Error::new(
                    format!("limits[{i}]"),
                    format!("[{lo}, {hi}] must be two finite angles with lo <= hi"),
                ));
            }
        }
        for (name, m) in [
            ("workingMode[0]", p.working_mode[0]),
            ("workingMode[1]", p.working_mode[1]),
            ("assemblyMode", p.assembly_mode),
        ] {
            if m != 1 && m != -1 {
                return Err(Error::new(name, format!("is {m} (must be +1 or -1)")));
            }
        }
        Ok(FiveBar { params })
    }

    /// Motor position `A_i`.
    pub fn motor(&self, i: usize) -> Vector2<f64> {
        Vector2::new(if i == 0 { -0.5 } else { 0.5 } * self.params.base, 0.0)
    }

    /// Elbow `E_i` for motor angle `theta`.
    pub fn elbow(&self, i: usize, theta: f64) -> Vector2<f64> {
        self.motor(i) + self.params.proximal[i] * Vector2::new(theta.cos(), theta.sin())
    }

    fn within(&self, i: usize, theta: f64) -> bool {
        let [lo, hi] = self.params.limits[i];
        theta >= lo - 1e-12 && theta <= hi + 1e-12
    }

    /// Motor angles putting the end point at `p`: per arm the elbow of the working mode. All real
    /// solutions are listed too; out of reach, outside the limits, or assembling the linkage with
    /// the end point elsewhere (the other assembly mode) is `reachable: false`: `reachable` means
    /// that [`FiveBar::fkine`] of `angles` gives `p` back, to 1e-9 in the robot's units (1e-12 of
    /// its size if that is larger).
    pub fn ikine(&self, p: &Vector2<f64>) -> Result<FiveBarIk> {
        crate::error::check_finite("p", p.as_slice())?;
        let pr = &self.params;
        // per arm: [elbow left of A_i -> P, elbow right of it], as motor angles
        let mut arms: [Vec<(i8, f64)>; 2] = [Vec::new(), Vec::new()];
        // i indexes the arm's motor, lengths and solutions together
        #[allow(clippy::needless_range_loop)]
        for i in 0..2 {
            let a = self.motor(i);
            let elbows = circle_intersections(&a, pr.proximal[i], p, pr.distal[i]);
            if elbows.is_empty() {
                return Ok(FiveBarIk {
                    angles: None,
                    solutions: Vec::new(),
                    reachable: false,
                    reason: Some(format!(
                        "arm {}: the point is out of its reach (|P - A| outside [|a - b|, a + b])",
                        i + 1
                    )),
                });
            }
            for (k, e) in elbows.iter().enumerate() {
                let d = e - a;
                // tangent circles give one elbow, which serves both modes
                let sign = if elbows.len() == 1 {
                    0
                } else if k == 0 {
                    1
                } else {
                    -1
                };
                arms[i].push((sign, d.y.atan2(d.x)));
            }
        }
        let mut solutions = Vec::new();
        for &(_, t1) in &arms[0] {
            for &(_, t2) in &arms[1] {
                solutions.push([t1, t2]);
            }
        }
        let pick = |i: usize| {
            arms[i]
                .iter()
                .find(|(s, _)| *s == pr.working_mode[i] || *s == 0)
                .map(|&(_, t)| t)
        };
        let (t1, t2) = (pick(0), pick(1));
        let (Some(t1), Some(t2)) = (t1, t2) else {
            return Ok(FiveBarIk {
                angles: None,
                solutions,
                reachable: false,
                reason: Some("the working mode has no solution".into()),
            });
        };
        for (i, t) in [t1, t2].iter().enumerate() {
            if !self.within(i, *t) {
                let [lo, hi] = pr.limits[i];
                return Ok(FiveBarIk {
                    angles: None,
                    solutions,
                    reachable: false,
                    reason: Some(format!(
                        "arm {}: motor angle {t:.4} rad is outside the limits [{lo:.4}, {hi:.4}]",
                        i + 1
                    )),
                });
            }
        }
        // the loops also close with P in the other assembly mode, which forward kinematics does
        // not choose: check it, so that FK(IK(x)) = x whenever IK says reachable
        let fk = self.fkine(&[t1, t2])?;
        let size = pr.base + pr.proximal[0] + pr.proximal[1] + pr.distal[0] + pr.distal[1];
        let tol = super::reach_tolerance(size);
        if !fk
            .chosen
            .is_some_and(|k| (fk.solutions[k] - p).norm() <= tol)
        {
            let reason = match fk.chosen {
                None => fk.reason,
                Some(_) => Some(format!("the working mode's motor angles put the end point in the other assembly mode (assemblyMode {} picks the other intersection of the distal links)", pr.assembly_mode)),
            };
            return Ok(FiveBarIk {
                angles: None,
                solutions,
                reachable: false,
                reason,
            });
        }
        Ok(FiveBarIk {
            angles: Some([t1, t2]),
            solutions,
            reachable: true,
            reason: None,
        })
    }

    /// End points for motor angles `theta`: the intersections of the distal circles around the
    /// elbows; the assembly mode picks one.
    pub fn fkine(&self, theta: &[f64; 2]) -> Result<FiveBarFk> {
        crate::error::check_finite("angles", theta)?;
        let (e1, e2) = (self.elbow(0, theta[0]), self.elbow(1, theta[1]));
        let solutions =
            circle_intersections(&e1, self.params.distal[0], &e2, self.params.distal[1]);
        let (chosen, reason) = match solutions.len() {
            0 => (None, Some("cannot assemble: the distal links cannot reach each other for these motor angles".to_string())),
            1 => (Some(0), Some("the distal links are aligned (a direct-kinematics singularity)".to_string())),
            _ => (Some(if self.params.assembly_mode > 0 { 0 } else { 1 }), None),
        };
        Ok(FiveBarFk {
            solutions,
            chosen,
            reason,
        })
    }

    /// Singularity measures at end point `p` with motor angles `theta` (a consistent pair).
    pub fn singularity(&self, p: &Vector2<f64>, theta: &[f64; 2]) -> Result<FiveBarSingularity> {
        crate::error::check_finite("p", p.as_slice())?;
        crate::error::check_finite("angles", theta)?;
        let pr = &self.params;
        let e = [self.elbow(0, theta[0]), self.elbow(1, theta[1])];
        let inverse = [0, 1].map(|i| {
            (cross(&(e[i] - self.motor(i)), &(p - e[i])) / (pr.proximal[i] * pr.distal[i])).abs()
        });
        let direct = (cross(&(p - e[0]), &(p - e[1])) / (pr.distal[0] * pr.distal[1])).abs();
        if !direct.is_finite() || inverse.iter().any(|m| !m.is_finite()) {
            return Err(Error::new(
                "p",
                "is too far from the robot: the singularity measures overflow",
            ));
        }
        let singular =
            direct < SINGULAR_TOLERANCE || inverse.iter().any(|&m| m < SINGULAR_TOLERANCE);
        Ok(FiveBarSingularity {
            inverse,
            direct,
            singular,
        })
    }

    /// The workspace of the working mode within the limits, as a filled grid: each cell centre is
    /// tested with `ikine` (exact, no sampling holes). About `resolution` cells across.
    pub fn workspace(&self, resolution: usize) -> Result<Grid2> {
        self.grid(resolution, Deadline::start(None))
    }

    /// [`FiveBar::workspace`] that stops when `budget` runs out: the cells not yet tested stay 0
    /// and the grid has `complete: false`.
    pub fn workspace_within(&self, resolution: usize, budget: TimeBudget) -> Result<Grid2> {
        self.grid(resolution, Deadline::start(Some(budget)))
    }

    fn grid(&self, resolution: usize, mut deadline: Deadline) -> Result<Grid2> {
        let pr = &self.params;
        let reach = (pr.proximal[0] + pr.distal[0]).max(pr.proximal[1] + pr.distal[1]);
        let half = pr.base / 2.0 + reach;
        let mut g = Grid2::covering(-half, half, -reach, reach, resolution)?;
        let mut rows = 0;
        'rows: for iy in 0..g.ny {
            rows = iy + 1;
            for ix in 0..g.nx {
                if deadline.expired() {
                    g.complete = false;
                    break 'rows;
                }
                let (x, y) = g.centre(ix, iy);
                if self.ikine(&Vector2::new(x, y))?.reachable {
                    g.cells[iy * g.nx + ix] = 1;
                }
                deadline.charge(CELL_UNITS);
            }
        }
        // only the rows tested can hold reached cells
        g.mark_boundary_rows(0..rows);
        Ok(g)
    }
}

/// Work units (see [`crate::clock`]) of testing one grid cell: ~0.2 us natively.
const CELL_UNITS: usize = 20;

#[cfg(test)]
mod tests {
    use super::*;

    fn closes(f: &FiveBar, p: &Vector2<f64>, th: &[f64; 2]) -> f64 {
        (0..2)
            .map(|i| ((p - f.elbow(i, th[i])).norm() - f.params.distal[i]).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn fk_of_ik_is_the_point_and_the_loops_close() {
        let f = FiveBar::new(FiveBarParams::default()).unwrap();
        let p = Vector2::new(0.03, 0.35);
        let ik = f.ikine(&p).unwrap();
        assert_eq!(ik.solutions.len(), 4);
        for s in &ik.solutions {
            assert!(closes(&f, &p, s) < 1e-12);
        }
        let th = ik.angles.unwrap();
        let fk = f.fkine(&th).unwrap();
        assert!((fk.solutions[fk.chosen.unwrap()] - p).norm() < 1e-12);
        // elbows out: the left elbow is left of motor 1, the right one right of motor 2
        assert!(f.elbow(0, th[0]).x < -0.1 && f.elbow(1, th[1]).x > 0.1);
    }

    #[test]
    fn unreachable_and_singular() {
        let f = FiveBar::new(FiveBarParams::default()).unwrap();
        assert!(!f.ikine(&Vector2::new(0.0, 2.0)).unwrap().reachable);
        // arm 1 stretched: P at distance a + b from A_1 along a ray
        let p = f.motor(0) + Vector2::new(0.3f64.cos(), 0.3f64.sin()) * 0.5;
        let ik = f.ikine(&p).unwrap();
        let th = ik.angles.expect("stretched point is reachable");
        assert!(f.singularity(&p, &th).unwrap().inverse[0] < 1e-6);
        // distal links in line (E_1 = (-0.3, 0), E_2 = (0.3, 0), b_1 + b_2 = 0.6): direct singularity
        let fk = f.fkine(&[std::f64::consts::PI, 0.0]).unwrap();
        assert_eq!(fk.solutions.len(), 1);
        let s = f
            .singularity(&fk.solutions[0], &[std::f64::consts::PI, 0.0])
            .unwrap();
        assert!(s.direct < 1e-6 && s.singular);
        assert!(FiveBar::new(FiveBarParams {
            working_mode: [2, 1],
            ..FiveBarParams::default()
        })
        .is_err());
        assert_eq!(
            FiveBar::new(FiveBarParams {
                distal: [0.3, 0.0],
                ..FiveBarParams::default()
            })
            .unwrap_err()
            .arg,
            "distal[1]"
        );
    }

    #[test]
    fn workspace_grid_cells_are_exactly_the_reachable_ones() {
        let f = FiveBar::new(FiveBarParams::default()).unwrap();
        let g = f.workspace(40).unwrap();
        let mut reached = 0;
        for iy in 0..g.ny {
            for ix in 0..g.nx {
                let (x, y) = g.centre(ix, iy);
                let p = Vector2::new(x, y);
                // independent test: both distances within [|a - b|, a + b], and the elbows of
                // the working mode (law of cosines: E = A + a [cos(phi + s g), sin(phi + s g)],
                // phi the direction of P - A, cos g = (a^2 + r^2 - b^2) / (2 a r)) put P on
                // the assembly mode's side of E_1 -> E_2
                let pr = &f.params;
                let mut elbows = [Vector2::zeros(); 2];
                let ok = (0..2).all(|i| {
                    let d = p - f.motor(i);
                    let (r, a, b) = (d.norm(), pr.proximal[i], pr.distal[i]);
                    let g = ((a * a + r * r - b * b) / (2.0 * a * r))
                        .clamp(-1.0, 1.0)
                        .acos();
                    let t = d.y.atan2(d.x) + f64::from(pr.working_mode[i]) * g;
                    elbows[i] = f.motor(i) + a * Vector2::new(t.cos(), t.sin());
                    r >= (a - b).abs() && r <= a + b
                }) && cross(&(elbows[1] - elbows[0]), &(p - elbows[0]))
                    * f64::from(pr.assembly_mode)
                    > 0.0;
                assert_eq!(g.cells[iy * g.nx + ix] != 0, ok, "cell {ix} {iy}");
                reached += ok as usize;
            }
        }
        assert!(reached > 100);
    }

    #[cfg(not(target_arch = "wasm32"))]
    #[test]
    fn a_5_ms_budget_stops_the_largest_grid_within_the_budget() {
        let f = FiveBar::new(FiveBarParams::default()).unwrap();
        let budget = TimeBudget::new(5.0, crate::clock::Clock::system().unwrap()).unwrap();
        let start = std::time::Instant::now();
        let g = f
            .workspace_within(crate::limits::MAX_GRID_RESOLUTION, budget)
            .unwrap();
        let ms = start.elapsed().as_secs_f64() * 1e3;
        // the full grid takes ~0.65 s; design target within 5 ms of the budget, 50 asserted
        assert!(ms < 55.0 && !g.complete, "{ms:.1} ms");
        assert!(f.workspace(20).unwrap().complete);
        assert_eq!(
            f.workspace(crate::limits::MAX_GRID_RESOLUTION + 1)
                .unwrap_err()
                .arg,
            "resolution"
        );
    }
}
