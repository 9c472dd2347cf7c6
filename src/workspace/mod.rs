//! Reachable workspaces: random joint samples within the limits, their tool positions and a
//! manipulability measure for colouring (low values mark the singular surfaces); for planar arms a
//! 2D occupancy grid with its boundary (a filled region).
//!
//! Sampling is reproducible: the same `seed` gives the same points (splitmix64, no crate).

use crate::chain::{Joint, Robot};
use crate::error::{Error, Result};
use nalgebra::{DMatrix, Vector3};
use std::f64::consts::PI;

/// The most samples one call may ask for (keeps a page from freezing itself by a typo).
pub const MAX_SAMPLES: usize = 500_000;

/// The most cells across a 2D workspace grid (so at most about 2000^2 cells).
pub const MAX_RESOLUTION: usize = 2000;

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
            (Some([lo, hi]), _) if !(hi - lo).is_finite() => Err(Error::new(format!("links[{i}].qlim"), format!("[{lo}, {hi}] is too wide to sample"))),
            (Some(q), _) => Ok(q),
            (None, Joint::Revolute) => Ok([-PI, PI]),
            (None, Joint::Prismatic) => Err(Error::new(format!("links[{i}].qlim"), "a prismatic joint needs limits to sample its workspace")),
        })
        .collect()
}

/// Singular values of the translational (first three) rows of the Jacobian at `q`, unordered.
fn translational_singular_values(robot: &Robot, q: &[f64]) -> Result<Vec<f64>> {
    let j = robot.jacob0(q)?;
    let jv: DMatrix<f64> = j.rows(0, 3).into_owned();
    Ok(jv.svd(false, false).singular_values.iter().copied().collect())
}

/// The product of the `k` largest of `sv` (picked by selection: there are at most three).
fn top_product(mut sv: Vec<f64>, k: usize) -> f64 {
    let mut p = 1.0;
    for _ in 0..k.min(sv.len()) {
        let (i, &m) = sv.iter().enumerate().fold((0, &f64::NEG_INFINITY), |best, (i, s)| if *s > *best.1 { (i, s) } else { best });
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
/// `seed`, with the tool position and manipulability of each.
pub fn sample_workspace(robot: &Robot, count: usize, seed: u64) -> Result<WorkspaceSamples> {
    if count > MAX_SAMPLES {
        return Err(Error::new("count", format!("{count} is more than the {MAX_SAMPLES} samples allowed")));
    }
    let limits = sampling_limits(robot)?;
    let n = robot.dof();
    let mut rng = Rng::new(seed);
    let draw = |rng: &mut Rng| limits.iter().map(|&[lo, hi]| rng.uniform(lo, hi)).collect::<Vec<f64>>();
    let measure = if n >= 6 {
        Measure::Full
    } else {
        // the generic rank: the largest rank seen at a few random configurations (a singular one
        // is a measure-zero accident)
        let mut probe = Rng::new(seed ^ 0xA5A5_A5A5);
        let mut rank = 0;
        for _ in 0..8 {
            rank = rank.max(rank_of(&translational_singular_values(robot, &draw(&mut probe))?));
        }
        Measure::Translational { rank }
    };
    let mut out = WorkspaceSamples { points: Vec::with_capacity(count), manipulability: Vec::with_capacity(count), measure, q: Vec::with_capacity(count * n) };
    for _ in 0..count {
        let q = draw(&mut rng);
        let t = robot.fkine(&q)?;
        out.points.push(Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]));
        out.manipulability.push(match measure {
            Measure::Full => robot.manipulability(&q)?,
            Measure::Translational { rank } => top_product(translational_singular_values(robot, &q)?, rank),
        });
        out.q.extend_from_slice(&q);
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
}

impl Grid2 {
    /// An empty grid over `[xmin, xmax] x [ymin, ymax]` with about `resolution` cells along the
    /// longer side.
    pub fn covering(xmin: f64, xmax: f64, ymin: f64, ymax: f64, resolution: usize) -> Result<Grid2> {
        if !(2..=MAX_RESOLUTION).contains(&resolution) {
            return Err(Error::new("resolution", format!("{resolution} must be between 2 and {MAX_RESOLUTION}")));
        }
        if ![xmin, xmax, ymin, ymax].iter().all(|v| v.is_finite()) || xmax < xmin || ymax < ymin {
            return Err(Error::new("bounds", format!("[{xmin}, {xmax}] x [{ymin}, {ymax}] is not a finite box")));
        }
        let span = (xmax - xmin).max(ymax - ymin).max(1e-12);
        let cell = span / resolution as f64;
        let nx = (((xmax - xmin) / cell).ceil() as usize).clamp(1, resolution + 1);
        let ny = (((ymax - ymin) / cell).ceil() as usize).clamp(1, resolution + 1);
        Ok(Grid2 { xmin, ymin, cell, nx, ny, cells: vec![0; nx * ny] })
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
        (self.xmin + (ix as f64 + 0.5) * self.cell, self.ymin + (iy as f64 + 0.5) * self.cell)
    }

    /// Marks reached cells on the boundary with 2 (see the type docs).
    pub fn mark_boundary(&mut self) {
        let (nx, ny) = (self.nx, self.ny);
        let reached = |c: &[u8], ix: isize, iy: isize| ix >= 0 && iy >= 0 && (ix as usize) < nx && (iy as usize) < ny && c[iy as usize * nx + ix as usize] != 0;
        let before = self.cells.clone();
        for iy in 0..ny as isize {
            for ix in 0..nx as isize {
                let i = iy as usize * nx + ix as usize;
                if before[i] != 0 && [(1, 0), (-1, 0), (0, 1), (0, -1)].iter().any(|(dx, dy)| !reached(&before, ix + dx, iy + dy)) {
                    self.cells[i] = 2;
                }
            }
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
pub fn planar_workspace(robot: &Robot, count: usize, seed: u64, resolution: usize) -> Result<Grid2> {
    let s = sample_workspace(robot, count, seed)?;
    if s.points.is_empty() {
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
    g.mark_boundary();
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
        assert_eq!(sample_workspace(&r, 20, 7).unwrap().points, s.points[..20].to_vec());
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
        assert_eq!(planar_workspace(&preset("puma560").unwrap(), 100, 1, 20).unwrap_err().arg, "robot");
        assert!(sample_workspace(&r, MAX_SAMPLES + 1, 1).is_err());
        let wide = Robot::new("w", crate::chain::Convention::Standard, vec![crate::chain::Link::revolute(1.0, 0.0, 0.0, 0.0).with_qlim(-1e308, 1e308)], nalgebra::Matrix4::identity(), nalgebra::Matrix4::identity()).unwrap();
        assert_eq!(sample_workspace(&wide, 10, 1).unwrap_err().arg, "links[0].qlim");
    }
}
