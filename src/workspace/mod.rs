//! Reachable workspaces: random joint samples within the limits, their tool positions and a
//! manipulability measure for colouring (low values mark the singular surfaces); for planar arms a
//! 2D occupancy grid with its boundary (a filled region).
//!
//! Sampling is reproducible: the same `seed` gives the same points (splitmix64, no crate). Sizes
//! are bounded ([`MAX_WORKSPACE_SAMPLES`] samples, [`MAX_WORKSPACE_JOINT_VALUES`] samples x joints,
//! [`MAX_GRID_RESOLUTION`] cells across a grid) and refused before any work; the `_within`
//! variants also stop at a [`TimeBudget`], returning what they have with `complete: false`.

use crate::chain::{Joint, Robot};
use crate::clock::{Deadline, TimeBudget};
use crate::error::{Error, Result};
use crate::limits::{MAX_GRID_RESOLUTION, MAX_WORKSPACE_JOINT_VALUES, MAX_WORKSPACE_SAMPLES};
use nalgebra::{DMatrix, Vector3};
use std::f64::consts::PI;

/// Work units (see [`crate::clock`]) of one sample: ~0.6 us plus ~65 ns per joint natively.
fn sample_units(joints: usize) -> usize {
    60 + 7 * joints
}

/// Refuses more than [`MAX_WORKSPACE_SAMPLES`] samples, or more than
/// [`MAX_WORKSPACE_JOINT_VALUES`] joint values (`count x joints`); the error names `count`.
pub fn check_sample_count(count: usize, joints: usize) -> Result<()> {
    if count > MAX_WORKSPACE_SAMPLES {
        return Err(Error::new(
            "count",
            format!("is {count} samples; at most {MAX_WORKSPACE_SAMPLES}"),
        ));
    }
    // in u64: on wasm32 the usize product of two plausible counts can overflow
    let values = (count as u64).saturating_mul(joints as u64);
    if values > MAX_WORKSPACE_JOINT_VALUES as u64 {
        return Err(Error::new(
            "count",
            format!("is {count} samples of {joints} joints, {values} joint values; at most {MAX_WORKSPACE_JOINT_VALUES} (so at most {} samples of this robot)", MAX_WORKSPACE_JOINT_VALUES / joints.max(1)),
        ));
    }
    Ok(())
}

/// Refuses a grid resolution outside `2..=`[`MAX_GRID_RESOLUTION`] (the error names `resolution`).
pub fn check_resolution(resolution: usize) -> Result<()> {
    if !(2..=MAX_GRID_RESOLUTION).contains(&resolution) {
        return Err(Error::new(
            "resolution",
            format!("{resolution} must be between 2 and {MAX_GRID_RESOLUTION}"),
        ));
    }
    Ok(())
}

/// A small reproducible generator (splitmix64).
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    /// A generator started from `seed`.
    pub fn new(seed: u64) -> Rng {
        Rng(seed ^ 0x5DEE_CE66_D1CE_4E5B)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let u = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
}

/// Which manipulability a [`WorkspaceSamples`] holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Measure {
    /// Yoshikawa's `sqrt(det(J J^T))` over all six rows (arms with 6 or more joints), as
    /// `Robot::manipulability`.
    Full,
    /// The product of the `rank` largest singular values of the translational Jacobian (arms
    /// with fewer than 6 joints, whose full measure is 0 everywhere): the volume (rank 3) or area
    /// (rank 2, planar) swept by unit joint velocities.
    Translational {
        /// The generic rank of the translational Jacobian.
        rank: usize,
    },
}

/// Sampled tool positions and the manipulability at each.
#[derive(Debug, Clone, PartialEq)]
pub struct WorkspaceSamples {
    /// Tool positions in the world frame, length units.
    pub points: Vec<Vector3<f64>>,
    /// Manipulability at each point (see `measure`).
    pub manipulability: Vec<f64>,
    /// What `manipulability` measures.
    pub measure: Measure,
    /// The joint vectors sampled, `dof` numbers each, back to back.
    pub q: Vec<f64>,
    /// False when a time budget ran out before all the samples asked for were drawn (the ones
    /// drawn are all here).
    pub complete: bool,
}

/// The sampling interval of each joint: its limits, or `[-pi, pi]` for a revolute joint without
/// them. A prismatic joint without limits has no natural range, so it is an error.
pub fn sampling_limits(robot: &Robot) -> Result<Vec<[f64; 2]>> {
    robot
        .links
        .iter()
        .enumerate()
        .map(|(i, l)| match (l.qlim, l.joint) {
            // a span that overflows would make the samples infinite or NaN
            (Some([lo, hi]), _) if !(hi - lo).is_finite() => Err(Error::new(
                format!("links[{i}].qlim"),
                format!("[{lo}, {hi}] is too wide to sample"),
            )),
            (Some(q), _) => Ok(q),
            (None, Joint::Revolute) => Ok([-PI, PI]),
            (None, Joint::Prismatic) => Err(Error::new(
                format!("links[{i}].qlim"),
                "a prismatic joint needs limits to sample its workspace",
            )),
        })
        .collect()
}

/// Singular values of the translational (first three) rows of the Jacobian at `q`, largest first.
fn translational_singular_values(robot: &Robot, q: &[f64]) -> Result<Vec<f64>> {
    let j = robot.jacob0(q)?;
    let jv: DMatrix<f64> = j.rows(0, 3).into_owned();
    Ok(crate::svd::singular_values(&jv))
}

/// The product of the `k` largest of `sv` (picked by selection: there are at most three).
fn top_product(mut sv: Vec<f64>, k: usize) -> f64 {
    let mut p = 1.0;
    for _ in 0..k.min(sv.len()) {
        let (i, &m) = sv
            .iter()
            .enumerate()
            .fold((0, &f64::NEG_INFINITY), |best, (i, s)| {
                if *s > *best.1 {
                    (i, s)
                } else {
                    best
                }
            });
        p *= m;
        sv.swap_remove(i);
    }
    p
}

fn rank_of(sv: &[f64]) -> usize {
    let top = sv.iter().copied().fold(0.0, f64::max);
    sv.iter().filter(|&&s| s > 1e-9 * top.max(1e-300)).count()
}

/// `count` random joint vectors within the limits (see [`sampling_limits`]), reproducible from
/// `seed`, with the tool position and manipulability of each. At most [`MAX_WORKSPACE_SAMPLES`]
/// samples and [`MAX_WORKSPACE_JOINT_VALUES`] joint values (see [`check_sample_count`]).
pub fn sample_workspace(robot: &Robot, count: usize, seed: u64) -> Result<WorkspaceSamples> {
    sample(robot, count, seed, Deadline::start(None))
}

/// [`sample_workspace`] that stops when `budget` runs out (checked about every 0.1 ms of work),
/// returning the samples drawn so far with `complete: false`; they are the first samples of the
/// unbudgeted call.
///
/// ```
/// # #[cfg(not(target_arch = "wasm32"))] {
/// use armature::{chain::presets::preset, clock::{Clock, TimeBudget}, workspace};
/// let budget = TimeBudget::new(1000.0, Clock::system().unwrap()).unwrap();
/// let s = workspace::sample_workspace_within(&preset("puma560").unwrap(), 100, 1, budget).unwrap();
/// assert!(s.complete && s.points.len() == 100);
/// # }
/// ```
pub fn sample_workspace_within(
    robot: &Robot,
    count: usize,
    seed: u64,
    budget: TimeBudget,
) -> Result<WorkspaceSamples> {
    sample(robot, count, seed, Deadline::start(Some(budget)))
}

fn sample(
    robot: &Robot,
    count: usize,
    seed: u64,
    mut deadline: Deadline,
) -> Result<WorkspaceSamples> {
    let n = robot.dof();
    check_sample_count(count, n)?;
    let limits = sampling_limits(robot)?;
    let mut rng = Rng::new(seed);
    let draw = |rng: &mut Rng| {
        limits
            .iter()
            .map(|&[lo, hi]| rng.uniform(lo, hi))
            .collect::<Vec<f64>>()
    };
    let measure = if n >= 6 {
        Measure::Full
    } else {
        // the generic rank: the largest rank seen at a few random configurations (a singular one
        // is a measure-zero accident)
        let mut probe = Rng::new(seed ^ 0xA5A5_A5A5);
        let mut rank = 0;
        for _ in 0..8 {
            rank = rank.max(rank_of(&translational_singular_values(
                robot,
                &draw(&mut probe),
            )?));
        }
        Measure::Translational { rank }
    };
    let mut out = WorkspaceSamples {
        points: Vec::with_capacity(count),
        manipulability: Vec::with_capacity(count),
        measure,
        q: Vec::with_capacity(count * n),
        complete: true,
    };
    for _ in 0..count {
        if deadline.expired() {
            out.complete = false;
            break;
        }
        let q = draw(&mut rng);
        let t = robot.fkine(&q)?;
        out.points
            .push(Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]));
        out.manipulability.push(match measure {
            Measure::Full => robot.manipulability(&q)?,
            Measure::Translational { rank } => {
                top_product(translational_singular_values(robot, &q)?, rank)
            }
        });
        out.q.extend_from_slice(&q);
        deadline.charge(sample_units(n));
    }
    Ok(out)
}

/// A 2D occupancy grid: cell `(ix, iy)` covers `[xmin + ix cell, xmin + (ix + 1) cell) x [ymin +
/// iy cell, ...)`; `cells[iy * nx + ix]` is 0 (not reached), 1 (reached, interior) or 2 (reached,
/// on the boundary: a 4-neighbour is not reached or off the grid).
#[derive(Debug, Clone, PartialEq)]
pub struct Grid2 {
    /// Lower-left corner x.
    pub xmin: f64,
    /// Lower-left corner y.
    pub ymin: f64,
    /// Cell side, length units.
    pub cell: f64,
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
    /// Row-major (y rows, x columns), values 0, 1, 2.
    pub cells: Vec<u8>,
    /// False when a time budget ran out before every sample or cell was processed: the grid
    /// then covers only part of the workspace.
    pub complete: bool,
}

impl Grid2 {
    /// An empty grid over `[xmin, xmax] x [ymin, ymax]` with about `resolution` cells along the
    /// longer side.
    pub fn covering(
        xmin: f64,
        xmax: f64,
        ymin: f64,
        ymax: f64,
        resolution: usize,
    ) -> Result<Grid2> {
        check_resolution(resolution)?;
        if ![xmin, xmax, ymin, ymax].iter().all(|v| v.is_finite()) || xmax < xmin || ymax < ymin {
            return Err(Error::new(
                "bounds",
                format!("[{xmin}, {xmax}] x [{ymin}, {ymax}] is not a finite box"),
            ));
        }
        let span = (xmax - xmin).max(ymax - ymin).max(1e-12);
        let cell = span / resolution as f64;
        let nx = (((xmax - xmin) / cell).ceil() as usize).clamp(1, resolution + 1);
        let ny = (((ymax - ymin) / cell).ceil() as usize).clamp(1, resolution + 1);
        Ok(Grid2 {
            xmin,
            ymin,
            cell,
            nx,
            ny,
            cells: vec![0; nx * ny],
            complete: true,
        })
    }

    /// The cell holding `(x, y)`, if on the grid.
    pub fn index(&self, x: f64, y: f64) -> Option<usize> {
        let fx = ((x - self.xmin) / self.cell).floor();
        let fy = ((y - self.ymin) / self.cell).floor();
        if fx < 0.0 || fy < 0.0 || fx >= self.nx as f64 || fy >= self.ny as f64 {
            return None;
        }
        Some(fy as usize * self.nx + fx as usize)
    }

    /// The centre of cell `(ix, iy)`.
    pub fn centre(&self, ix: usize, iy: usize) -> (f64, f64) {
        (
            self.xmin + (ix as f64 + 0.5) * self.cell,
            self.ymin + (iy as f64 + 0.5) * self.cell,
        )
    }

    /// Marks reached cells on the boundary with 2 (see the type docs).
    pub fn mark_boundary(&mut self) {
        self.mark_boundary_rows(0..self.ny);
    }

    /// [`Grid2::mark_boundary`] where every reached cell lies in `rows` (a grid of up to 4
    /// million cells whose budget ran out early is then not scanned whole).
    pub(crate) fn mark_boundary_rows(&mut self, rows: std::ops::Range<usize>) {
        let nx = self.nx;
        for i in rows.flat_map(|iy| iy * nx..(iy + 1) * nx) {
            self.mark_if_boundary(i);
        }
    }

    /// Marks cell `i` with 2 if it is reached and a 4-neighbour is not (or is off the grid). In
    /// place: a cell marked 2 still counts as reached for its neighbours, so the order of the
    /// cells visited does not matter.
    #[inline]
    fn mark_if_boundary(&mut self, i: usize) {
        let (nx, ny, c) = (self.nx, self.ny, &mut self.cells);
        if c[i] == 0 {
            return;
        }
        let (ix, iy) = (i % nx, i / nx);
        if ix == 0
            || iy == 0
            || ix + 1 == nx
            || iy + 1 == ny
            || c[i - 1] == 0
            || c[i + 1] == 0
            || c[i - nx] == 0
            || c[i + nx] == 0
        {
            c[i] = 2;
        }
    }

    /// The area of the reached cells.
    pub fn area(&self) -> f64 {
        self.cells.iter().filter(|&&c| c != 0).count() as f64 * self.cell * self.cell
    }
}

/// The workspace of a planar arm (every tool position at the same height) as a filled region:
/// `count` random samples within the limits marked on a grid of about `resolution` cells across.
/// A region sampled too sparsely has holes; ask for several samples per cell.
pub fn planar_workspace(
    robot: &Robot,
    count: usize,
    seed: u64,
    resolution: usize,
) -> Result<Grid2> {
    planar(robot, count, seed, resolution, Deadline::start(None))
}

/// [`planar_workspace`] that stops sampling when `budget` runs out: the grid then holds the
/// samples drawn so far and has `complete: false`.
pub fn planar_workspace_within(
    robot: &Robot,
    count: usize,
    seed: u64,
    resolution: usize,
    budget: TimeBudget,
) -> Result<Grid2> {
    planar(
        robot,
        count,
        seed,
        resolution,
        Deadline::start(Some(budget)),
    )
}

fn planar(
    robot: &Robot,
    count: usize,
    seed: u64,
    resolution: usize,
    deadline: Deadline,
) -> Result<Grid2> {
    // refused before the sampling, which may take a while
    check_resolution(resolution)?;
    let s = sample(robot, count, seed, deadline)?;
    if s.points.is_empty() {
        if !s.complete {
            return Err(Error::new(
                "timeBudgetMs",
                "ran out before the first sample",
            ));
        }
        return Err(Error::new("count", "at least one sample is needed"));
    }
    let (mut lo, mut hi) = (s.points[0], s.points[0]);
    for p in &s.points {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    let span = (hi - lo).xy().norm().max(1e-12);
    if hi.z - lo.z > 1e-9 * span {
        return Err(Error::new("robot", format!("is not planar: the tool height varies by {:.3e} over the samples (use sampleWorkspace for a point cloud)", hi.z - lo.z)));
    }
    let mut g = Grid2::covering(lo.x, hi.x, lo.y, hi.y, resolution)?;
    for p in &s.points {
        if let Some(i) = g.index(p.x, p.y) {
            g.cells[i] = 1;
        }
    }
    // the reached cells are the samples' cells: visiting those instead of the whole grid (up
    // to 4 million cells) keeps a budgeted call with few samples within its budget
    for p in &s.points {
        if let Some(i) = g.index(p.x, p.y) {
            g.mark_if_boundary(i);
        }
    }
    g.complete = s.complete;
    Ok(g)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::presets::preset;

    #[test]
    fn samples_respect_limits_and_are_the_fkine_of_their_q() {
        let r = preset("puma560").unwrap();
        let s = sample_workspace(&r, 200, 7).unwrap();
        assert_eq!(s.points.len(), 200);
        assert_eq!(s.measure, Measure::Full);
        for (k, p) in s.points.iter().enumerate() {
            let q = &s.q[6 * k..6 * k + 6];
            assert!(r.within_limits(q, 0.0));
            let t = r.fkine(q).unwrap();
            assert!((Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]) - p).norm() < 1e-15);
            assert!((s.manipulability[k] - r.manipulability(q).unwrap()).abs() < 1e-15);
        }
        // reproducible
        assert_eq!(
            sample_workspace(&r, 20, 7).unwrap().points,
            s.points[..20].to_vec()
        );
    }

    #[test]
    fn planar_2r_region_is_the_annulus() {
        // two unit links, no limits: the disc of radius 2 (inner radius 0)
        let r = preset("planar2").unwrap();
        let s = sample_workspace(&r, 500, 1).unwrap();
        assert_eq!(s.measure, Measure::Translational { rank: 2 });
        for (k, m) in s.manipulability.iter().enumerate() {
            // for a 2R arm the area measure is |a1 a2 sin q2|
            assert!((m - s.q[2 * k + 1].sin().abs()).abs() < 1e-12);
        }
        let g = planar_workspace(&r, 200_000, 3, 60).unwrap();
        let area = g.area();
        assert!((area - 4.0 * PI).abs() < 0.06 * 4.0 * PI, "area {area}");
        assert!(g.cells.contains(&2));
        // a Puma is not planar
        assert_eq!(
            planar_workspace(&preset("puma560").unwrap(), 100, 1, 20)
                .unwrap_err()
                .arg,
            "robot"
        );
        assert!(sample_workspace(&r, MAX_WORKSPACE_SAMPLES + 1, 1).is_err());
        let wide = Robot::new(
            "w",
            crate::chain::Convention::Standard,
            vec![crate::chain::Link::revolute(1.0, 0.0, 0.0, 0.0).with_qlim(-1e308, 1e308)],
            nalgebra::Matrix4::identity(),
            nalgebra::Matrix4::identity(),
        )
        .unwrap();
        assert_eq!(
            sample_workspace(&wide, 10, 1).unwrap_err().arg,
            "links[0].qlim"
        );
    }

    #[cfg(not(target_arch = "wasm32"))]
    fn five_ms() -> TimeBudget {
        TimeBudget::new(5.0, crate::clock::Clock::system().unwrap()).unwrap()
    }

    #[cfg(not(target_arch = "wasm32"))]
    #[test]
    fn a_5_ms_budget_stops_the_samplers_within_the_budget_with_the_first_samples() {
        use std::time::Instant;
        let r = preset("puma560").unwrap();
        let start = Instant::now();
        let s = sample_workspace_within(&r, MAX_WORKSPACE_SAMPLES, 7, five_ms()).unwrap();
        let ms = start.elapsed().as_secs_f64() * 1e3;
        // design target: within 5 ms of the budget; 50 asserted for loaded test machines
        assert!(ms < 55.0, "{ms:.1} ms");
        assert!(!s.complete && !s.points.is_empty() && s.points.len() < MAX_WORKSPACE_SAMPLES);
        assert_eq!(s.q.len(), 6 * s.points.len());
        assert_eq!(
            sample_workspace(&r, 20, 7).unwrap().points,
            s.points[..20].to_vec()
        );
        let start = Instant::now();
        let g = planar_workspace_within(
            &preset("planar2").unwrap(),
            MAX_WORKSPACE_SAMPLES,
            3,
            100,
            five_ms(),
        )
        .unwrap();
        let ms = start.elapsed().as_secs_f64() * 1e3;
        assert!(ms < 55.0 && !g.complete, "{ms:.1} ms");
        assert!(
            planar_workspace(&preset("planar2").unwrap(), 100, 3, 20)
                .unwrap()
                .complete
        );
    }

    #[test]
    fn sample_counts_and_resolutions_beyond_the_limits_are_refused_before_any_sampling() {
        let r = preset("puma560").unwrap();
        let e = sample_workspace(&r, MAX_WORKSPACE_SAMPLES + 1, 1).unwrap_err();
        assert_eq!(e.arg, "count");
        assert!(
            e.message
                .contains(&format!("at most {MAX_WORKSPACE_SAMPLES}")),
            "{e}"
        );
        assert_eq!(
            sample_workspace(&r, usize::MAX, 1).unwrap_err().arg,
            "count"
        );
        // 1000 joints x 200 000 samples would be 1.6 GB of q: refused by the joint-value limit
        let big = Robot::new(
            "big",
            crate::chain::Convention::Standard,
            vec![crate::chain::Link::revolute(0.001, 0.0, 0.0, 0.0); 1000],
            nalgebra::Matrix4::identity(),
            nalgebra::Matrix4::identity(),
        )
        .unwrap();
        let e = sample_workspace(&big, MAX_WORKSPACE_SAMPLES, 1).unwrap_err();
        assert_eq!(e.arg, "count");
        assert!(
            e.message.contains("at most 2000 samples of this robot"),
            "{e}"
        );
        assert_eq!(sample_workspace(&big, 2000, 1).unwrap().points.len(), 2000);
        // the resolution is checked before the (long) sampling
        assert_eq!(
            planar_workspace(
                &preset("planar2").unwrap(),
                MAX_WORKSPACE_SAMPLES,
                1,
                MAX_GRID_RESOLUTION + 1
            )
            .unwrap_err()
            .arg,
            "resolution"
        );
        assert_eq!(
            planar_workspace(&preset("planar2").unwrap(), 10, 1, usize::MAX)
                .unwrap_err()
                .arg,
            "resolution"
        );
    }
}
