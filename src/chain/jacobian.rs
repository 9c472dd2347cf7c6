//! The geometric Jacobian, manipulability, conditioning, and singularity diagnosis.
//!
//! Rows are `[vx, vy, vz, wx, wy, wz]` (linear velocity of the tool point first, then angular
//! velocity; the Robotics Toolbox's order, Modern Robotics uses the opposite). Column j is joint j:
//! revolute `[z_j x (p - o_j); z_j]`, prismatic `[z_j; 0]`, with `z_j`, `o_j` the joint's axis and a
//! point on it, and `p` the tool point, all in the world frame.

use crate::chain::robot::{affine_from, affine_mul, Robot};
use crate::chain::Joint;
use crate::error::{Error, Result};
use nalgebra::{DMatrix, Matrix4, Vector3};

/// A joint axis as a line in the world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointAxis {
    /// A point on the axis (the joint frame's origin).
    pub origin: Vector3<f64>,
    /// Unit direction.
    pub direction: Vector3<f64>,
}

impl Robot {
    /// The world-frame axis of every joint at `q` and the tool pose (as a 3x4 affine block).
    pub fn joint_axes(&self, q: &[f64]) -> Result<(Vec<JointAxis>, Matrix4<f64>)> {
        self.check_q(q)?;
        let mut axes = Vec::with_capacity(self.dof());
        let mut m = affine_from(&self.base);
        self.chain_joints_into(
            q,
            self.dof(),
            &mut m,
            |_, f| axes.push(axis_of(f)),
            |_, _| {},
        );
        Ok((axes, self.finish(&m)))
    }

    fn finish(&self, m: &[f64; 12]) -> Matrix4<f64> {
        let t = affine_mul(m, &affine_from(&self.tool));
        let mut o = [0.0; 16];
        crate::chain::robot::write_homogeneous(&t, &mut o);
        Matrix4::from_column_slice(&o)
    }

    /// Writes the tool pose (column-major 4x4) and the world-frame Jacobian (6n, column-major) for
    /// an unchecked `q` of length `dof()`: the allocation-free kernel of `jacob0` and of IK.
    #[cfg_attr(armature_lean, optimize(speed))]
    pub fn fkine_jacob0_into(&self, q: &[f64], t_out: &mut [f64; 16], j_out: &mut [f64]) {
        let n = self.dof();
        let mut m = affine_from(&self.base);
        // first pass stores axis and origin in the Jacobian's columns, second fills them in
        self.chain_joints_into(
            q,
            n,
            &mut m,
            |i, f| {
                j_out[6 * i..6 * i + 3].copy_from_slice(&f[9..12]);
                j_out[6 * i + 3..6 * i + 6].copy_from_slice(&f[6..9]);
            },
            |_, _| {},
        );
        let t = affine_mul(&m, &affine_from(&self.tool));
        crate::chain::robot::write_homogeneous(&t, t_out);
        let p = [t[9], t[10], t[11]];
        for (i, l) in self.links.iter().enumerate() {
            let c = &mut j_out[6 * i..6 * i + 6];
            let (o, z) = ([c[0], c[1], c[2]], [c[3], c[4], c[5]]);
            match l.joint {
                Joint::Revolute => {
                    let r = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
                    c[0] = z[1] * r[2] - z[2] * r[1];
                    c[1] = z[2] * r[0] - z[0] * r[2];
                    c[2] = z[0] * r[1] - z[1] * r[0];
                }
                Joint::Prismatic => {
                    c[0..3].copy_from_slice(&z);
                    c[3..6].fill(0.0);
                }
            }
        }
    }

    /// Geometric Jacobian of the tool point in the world frame, 6 x n.
    pub fn jacob0(&self, q: &[f64]) -> Result<DMatrix<f64>> {
        self.check_q(q)?;
        let mut t = [0.0; 16];
        let mut j = vec![0.0; 6 * self.dof()];
        self.fkine_jacob0_into(q, &mut t, &mut j);
        Ok(DMatrix::from_vec(6, self.dof(), j))
    }

    /// The same Jacobian expressed in the tool frame: both halves rotated by `R_tool^T`.
    pub fn jacobe(&self, q: &[f64]) -> Result<DMatrix<f64>> {
        self.check_q(q)?;
        let mut t = [0.0; 16];
        let mut j = vec![0.0; 6 * self.dof()];
        self.fkine_jacob0_into(q, &mut t, &mut j);
        let r = Matrix4::from_column_slice(&t)
            .fixed_view::<3, 3>(0, 0)
            .transpose();
        let mut je = DMatrix::from_vec(6, self.dof(), j);
        for mut col in je.column_iter_mut() {
            let v = r * Vector3::new(col[0], col[1], col[2]);
            let w = r * Vector3::new(col[3], col[4], col[5]);
            col.copy_from_slice(&[v.x, v.y, v.z, w.x, w.y, w.z]);
        }
        Ok(je)
    }

    /// Yoshikawa's manipulability `sqrt(det(J J^T))` over all six rows of the Jacobian, the
    /// contract's (CONVENTIONS.md) and the toolbox's value: 0 for fewer than six joints, as then
    /// `J J^T` is singular by construction. [`Robot::manipulability_in`] judges chosen task rows.
    ///
    /// ```
    /// # use armature::chain::presets::preset;
    /// # use armature::chain::TaskRows;
    /// let r = preset("planar2").unwrap(); // l1 = l2 = 1
    /// assert_eq!(r.manipulability(&[0.3, 0.5]).unwrap(), 0.0);
    /// // on its task rows x, y: |det J| = l1 l2 |sin q2|
    /// assert!((r.manipulability_in(&[0.3, 0.5], None).unwrap() - 0.5f64.sin()).abs() < 1e-12);
    /// ```
    pub fn manipulability(&self, q: &[f64]) -> Result<f64> {
        self.manipulability_in(q, Some(TaskRows::ALL))
    }

    /// Yoshikawa's manipulability `sqrt(det(J_r J_r^T))` over the rows `J_r` of the Jacobian given
    /// by `rows` (`None`: the robot's [`Robot::task_rows`], e.g. x, y, phi for a planar arm): 0
    /// when there are more rows than joints.
    pub fn manipulability_in(&self, q: &[f64], rows: Option<TaskRows>) -> Result<f64> {
        let j = self.jacob0(q)?;
        let rows = match rows {
            Some(r) => r,
            None => self.task_rows(&self.joint_axes(q)?.0),
        };
        Ok(manipulability_rows(&j, rows))
    }

    /// What the Jacobian says about `q`, judged on the robot's [`Robot::task_rows`]: singular
    /// values, rank, condition number, manipulability, and in words which joint axes have lost
    /// independence.
    pub fn singularity(&self, q: &[f64]) -> Result<SingularityReport> {
        self.singularity_in(q, None)
    }

    /// [`Robot::singularity`] judged on the rows `rows` (`None`: [`Robot::task_rows`]).
    pub fn singularity_in(&self, q: &[f64], rows: Option<TaskRows>) -> Result<SingularityReport> {
        let j = self.jacob0(q)?;
        let (axes, t) = self.joint_axes(q)?;
        let rows = rows.unwrap_or_else(|| self.task_rows(&axes));
        Ok(diagnose(self, &j, rows, &axes, &t))
    }

    /// The Jacobian rows an arm is judged on when none are named. An arm that moves in the world
    /// x-y plane (every revolute axis parallel to z, every prismatic axis perpendicular to it, at
    /// `axes`), with any number of joints: [`TaskRows::PLANAR`] (x, y, phi), or x, y for one or two
    /// joints (a 2R places its tip, it cannot also choose phi). Any other arm: all six rows with
    /// six or more joints, [`TaskRows::POSITION`] (x, y, z) with fewer. Judged on all six rows, a
    /// planar arm or one with fewer than six joints would be singular everywhere.
    pub fn task_rows(&self, axes: &[JointAxis]) -> TaskRows {
        let n = axes.len();
        let planar = self.links.iter().zip(axes).all(|(l, a)| {
            let d = a.direction;
            match l.joint {
                Joint::Revolute => d.x.abs() < 1e-9 && d.y.abs() < 1e-9,
                Joint::Prismatic => d.z.abs() < 1e-9,
            }
        });
        match (planar, n) {
            (true, 3..) => TaskRows::PLANAR,
            (true, _) => TaskRows(0b11),
            (false, 6..) => TaskRows::ALL,
            _ => TaskRows::POSITION,
        }
    }
}

/// A set of rows of the 6 x n Jacobian `[vx, vy, vz, wx, wy, wz]` (indices 0..5): the task-space
/// directions that manipulability, condition number, rank, `det J` and the singular flag judge.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TaskRows(u8);

impl TaskRows {
    /// All six rows.
    pub const ALL: TaskRows = TaskRows(0b11_1111);
    /// The linear velocity: vx, vy, vz.
    pub const POSITION: TaskRows = TaskRows(0b111);
    /// Motion in the x-y plane: vx, vy and the rotation about z, wz (named x, y, phi).
    pub const PLANAR: TaskRows = TaskRows(0b10_0011);

    /// `"all"`, `"position"` or `"planar"`.
    pub fn try_from_name(name: &str) -> Result<TaskRows> {
        match name {
            "all" => Ok(TaskRows::ALL),
            "position" => Ok(TaskRows::POSITION),
            "planar" => Ok(TaskRows::PLANAR),
            _ => Err(Error::new(
                "rows",
                "want \"planar\", \"position\", \"all\" or row indices 0..5",
            )),
        }
    }

    /// Row indices 0..5 (0 = vx ... 5 = wz; whole numbers, as JS gives them), each at most once,
    /// at least one.
    pub fn try_from_indices(rows: &[f64]) -> Result<TaskRows> {
        let mut bits = 0u8;
        for &x in rows {
            let r = x as u32; // saturating: NaN -> 0, caught by the check below
            if x != r as f64 || r > 5 || bits & (1 << r) != 0 {
                return Err(Error::new(
                    "rows",
                    "row indices must be 0..5, each at most once",
                ));
            }
            bits |= 1 << r;
        }
        if bits == 0 {
            return Err(Error::new("rows", "name at least one row"));
        }
        Ok(TaskRows(bits))
    }

    /// The row indices, in order.
    pub fn indices(self) -> Vec<usize> {
        (0..6).filter(|r| self.0 & (1 << r) != 0).collect()
    }

    /// The rows in words: "x, y, phi" for [`TaskRows::PLANAR`], else "x, y, z, wx, wy, wz" or part.
    pub fn label(self) -> String {
        if self == TaskRows::PLANAR {
            return "x, y, phi".into();
        }
        let mut out = String::new();
        for r in self.indices() {
            if !out.is_empty() {
                out.push_str(", ");
            }
            out.push_str(["x", "y", "z", "wx", "wy", "wz"][r]);
        }
        out
    }

    /// The chosen rows of `j`.
    pub fn select(self, j: &DMatrix<f64>) -> DMatrix<f64> {
        let rows = self.indices();
        DMatrix::from_fn(rows.len(), j.ncols(), |r, c| j[(rows[r], c)])
    }
}

/// Manipulability of `j` over `rows` (see [`Robot::manipulability`]).
pub fn manipulability_rows(j: &DMatrix<f64>, rows: TaskRows) -> f64 {
    if rows == TaskRows::ALL {
        return manipulability_of(j);
    }
    let jr = rows.select(j);
    if jr.nrows() > jr.ncols() {
        return 0.0; // J_r J_r^T is singular by construction
    }
    // k <= n: the product of the k singular values is sqrt(det(J_r J_r^T))
    crate::svd::singular_values(&jr).iter().product()
}

/// `sqrt(det(J J^T))` for a 6 x n Jacobian (0 when n < 6).
pub fn manipulability_of(j: &DMatrix<f64>) -> f64 {
    if j.ncols() < j.nrows() || j.nrows() != 6 {
        return 0.0;
    }
    // J J^T as a sum of outer products of the columns: fixed-size, no general matrix product
    let mut jjt = nalgebra::Matrix6::<f64>::zeros();
    for c in j.column_iter() {
        let v = nalgebra::Vector6::from_iterator(c.iter().copied());
        jjt += v * v.transpose();
    }
    jjt.determinant().max(0.0).sqrt()
}

fn axis_of(f: &[f64; 12]) -> JointAxis {
    JointAxis {
        origin: Vector3::new(f[9], f[10], f[11]),
        direction: Vector3::new(f[6], f[7], f[8]),
    }
}

/// Relative threshold on singular values (times the largest) below which a direction is lost.
pub const RANK_TOLERANCE: f64 = 1e-8;

/// The result of [`Robot::singularity`].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SingularityReport {
    /// The Jacobian rows judged (k of them; see [`Robot::task_rows`]).
    #[serde(skip)]
    pub rows: TaskRows,
    /// The full rank, `min(k, n)`.
    pub full: usize,
    /// True when the judged rows have rank below `min(k, n)`.
    pub singular: bool,
    /// Numerical rank (singular values above `RANK_TOLERANCE` times the largest).
    pub rank: usize,
    /// Singular values, largest first.
    pub singular_values: Vec<f64>,
    /// `sigma_max / sigma_min` over the `min(k, n)` largest; infinite at a singularity.
    pub condition: f64,
    /// Yoshikawa's measure over the judged rows ([`Robot::manipulability`]).
    pub manipulability: f64,
    /// `det J_r` when the judged rows are square (k = n).
    pub determinant: Option<f64>,
    /// Joint-space motions that move the tool not at all (unit vectors, one per lost direction
    /// for square or wide Jacobians), with the joints that take part in each.
    pub null_motions: Vec<Vec<f64>>,
    /// Human-readable causes, e.g. "joints 4 and 6 axes are collinear (wrist singularity)".
    pub causes: Vec<String>,
}

fn diagnose(
    robot: &Robot,
    j: &DMatrix<f64>,
    rows: TaskRows,
    axes: &[JointAxis],
    tool: &Matrix4<f64>,
) -> SingularityReport {
    let jr = rows.select(j);
    let (k, n) = jr.shape();
    let full = n.min(k);
    // one value per joint, largest first, and V complete (see crate::svd); a wide Jacobian's
    // values past min(k, n) are zero by construction and are not reported
    let svd = crate::svd::svd(&jr);
    let sv: Vec<f64> = svd.singular_values[..full].to_vec();
    let smax = sv.first().copied().unwrap_or(0.0);
    let rank = sv
        .iter()
        .filter(|s| **s > RANK_TOLERANCE * smax.max(1e-300))
        .count();
    let smin = sv.get(full - 1).copied().unwrap_or(0.0);
    let condition = if smin > RANK_TOLERANCE * smax {
        smax / smin
    } else {
        f64::INFINITY
    };
    let singular = rank < full;
    let mut null_motions = Vec::new();
    let mut causes = Vec::new();
    // the right singular vectors of the directions lost among the first min(k, n)
    for c in rank..full {
        let v: Vec<f64> = svd.v.column(c).iter().copied().collect();
        let joints: Vec<usize> = (0..n)
            .filter(|&i| v[i].abs() > 0.05)
            .map(|i| i + 1)
            .collect();
        causes.push(lost_direction(&joints));
        null_motions.push(v);
    }
    if singular {
        causes.splice(0..0, geometric_causes(robot, axes, tool));
    }
    let determinant = if n == k { Some(jr.determinant()) } else { None };
    // Yoshikawa's sqrt(det(J_r J_r^T)): the product of the values when k <= n (what
    // manipulability_rows computes by a second decomposition), 0 for a tall J_r
    let manipulability = if k <= n { sv.iter().product() } else { 0.0 };
    SingularityReport {
        rows,
        full,
        singular,
        rank,
        singular_values: sv,
        condition,
        manipulability,
        determinant,
        null_motions,
        causes,
    }
}

/// The cause of a lost direction whose null motion moves `joints` (1-based): "joint 2 moves
/// without moving the tool", "joints 1, 2 and 4 can move together without moving the tool".
fn lost_direction(joints: &[usize]) -> String {
    // pushed piece by piece: each format! costs the lean wasm about 50 B
    let one = joints.len() == 1;
    let mut s = String::from(if one { "joint " } else { "joints " });
    for (k, j) in joints.iter().enumerate() {
        if k > 0 {
            s.push_str(if k + 1 == joints.len() { " and " } else { ", " });
        }
        s.push_str(&j.to_string());
    }
    s.push_str(if one { " moves" } else { " can move together" });
    s.push_str(" without moving the tool (a lost direction)");
    s
}

fn lines_collinear(a: &JointAxis, b: &JointAxis) -> bool {
    let parallel = a.direction.cross(&b.direction).norm() < 1e-6;
    let offset = (b.origin - a.origin).cross(&a.direction).norm();
    parallel && offset < 1e-6
}

/// The point where the last three revolute axes meet, if they do (a spherical wrist).
pub fn wrist_centre(axes: &[JointAxis]) -> Option<Vector3<f64>> {
    let n = axes.len();
    if n < 6 {
        return None;
    }
    let (a, b, c) = (&axes[n - 3], &axes[n - 2], &axes[n - 1]);
    let p = closest_point(a, b)?;
    let on = |l: &JointAxis| (p - l.origin).cross(&l.direction).norm() < 1e-6;
    (on(a) && on(b) && on(c)).then_some(p)
}

fn closest_point(a: &JointAxis, b: &JointAxis) -> Option<Vector3<f64>> {
    let w = a.origin - b.origin;
    let (d1, d2) = (a.direction, b.direction);
    let (bb, d, e) = (d1.dot(&d2), d1.dot(&w), d2.dot(&w));
    let den = 1.0 - bb * bb;
    if den < 1e-12 {
        return None;
    }
    let s = (bb * e - d) / den;
    Some(a.origin + d1 * s)
}

fn geometric_causes(robot: &Robot, axes: &[JointAxis], tool: &Matrix4<f64>) -> Vec<String> {
    let mut out = Vec::new();
    let revolute: Vec<usize> = (0..axes.len())
        .filter(|&i| robot.links[i].joint == Joint::Revolute)
        .collect();
    for (ai, &i) in revolute.iter().enumerate() {
        for &k in &revolute[ai + 1..] {
            if lines_collinear(&axes[i], &axes[k]) {
                let kind = if i + 3 >= axes.len() {
                    " (wrist singularity)"
                } else {
                    ""
                };
                out.push(format!("joints {} and {} axes are collinear{kind}: they turn the tool about the same line", i + 1, k + 1));
            }
        }
    }
    let point = wrist_centre(axes)
        .unwrap_or_else(|| Vector3::new(tool[(0, 3)], tool[(1, 3)], tool[(2, 3)]));
    let label = if wrist_centre(axes).is_some() {
        "wrist centre"
    } else {
        "tool point"
    };
    // elbow: two consecutive parallel revolute axes (the arm's plane) with the point in their plane
    for w in 0..axes.len().saturating_sub(1).min(3) {
        let (a, b) = (&axes[w], &axes[w + 1]);
        if robot.links[w].joint != Joint::Revolute || robot.links[w + 1].joint != Joint::Revolute {
            continue;
        }
        if a.direction.cross(&b.direction).norm() < 1e-6 {
            let normal = a.direction.cross(&(b.origin - a.origin));
            // what the pair positions: the wrist centre if there is one, else the next joint's axis
            // (a UR elbow, a planar arm's third joint), else the tool point
            let p = match (wrist_centre(axes), axes.get(w + 2)) {
                (Some(c), _) => c,
                (None, Some(next)) => next.origin,
                (None, None) => point,
            };
            if normal.norm() > 1e-9 && (p - a.origin).dot(&normal.normalize()).abs() < 1e-6 {
                let what = if wrist_centre(axes).is_some() || w + 2 >= axes.len() {
                    label.to_string()
                } else {
                    format!("axis of joint {}", w + 3)
                };
                out.push(format!("elbow singularity: the {what} lies in the plane of the parallel axes of joints {} and {} (arm fully stretched or folded)", w + 1, w + 2));
            }
        }
    }
    // shoulder: the point lies in the plane through joint 1's axis spanned by joints 1 and 2 axes
    if axes.len() >= 3 && robot.links[0].joint == Joint::Revolute {
        let (a, b) = (&axes[0], &axes[1]);
        let normal = a.direction.cross(&b.direction);
        if normal.norm() > 1e-6 && (point - a.origin).dot(&normal.normalize()).abs() < 1e-6 {
            out.push(format!("shoulder singularity: the {label} lies in the plane of joint 1's axis and joint 2's axis, so joint 1 cannot move it sideways"));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::presets::preset;
    use crate::chain::Link;

    /// Bisects det J along joint `k` (others fixed) for a sign change in `[lo, hi]`.
    fn det_root(r: &Robot, mut q: Vec<f64>, k: usize, mut lo: f64, mut hi: f64) -> Vec<f64> {
        let det = |q: &Vec<f64>| r.jacob0(q).unwrap().determinant();
        q[k] = lo;
        let dlo = det(&q);
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            q[k] = mid;
            if (det(&q) > 0.0) == (dlo > 0.0) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        q[k] = 0.5 * (lo + hi);
        q
    }

    /// The report's singular values and null motions against nalgebra's SVD of the same rows (an
    /// independent method: bidiagonalisation and implicit-shift QR), on every preset at random
    /// joint values and with joint 5 (or 3) at 0, where wrists and elbows lose a direction.
    #[test]
    fn singular_values_and_null_motions_agree_with_an_independent_svd() {
        let mut rng = crate::test_rng::Rng(0x2545_f491);
        let mut lost = 0;
        for name in crate::chain::presets::preset_names() {
            let r = preset(name).unwrap();
            let n = r.dof();
            for trial in 0..40 {
                let mut q: Vec<f64> = (0..n).map(|_| 3.0 * rng.signed()).collect();
                if trial % 2 == 1 && n >= 5 {
                    q[4] = 0.0;
                }
                if trial % 4 == 3 && n >= 3 {
                    q[2] = 0.0;
                }
                let rep = r.singularity(&q).unwrap();
                let jr = rep.rows.select(&r.jacob0(&q).unwrap());
                let want = crate::svd::reference_singular_values(&jr);
                assert_eq!(rep.singular_values.len(), want.len(), "{name}");
                let smax = want[0];
                for (got, w) in rep.singular_values.iter().zip(&want) {
                    assert!((got - w).abs() < 1e-12 * smax, "{name} {q:?}: {got} vs {w}");
                }
                // each null motion: a unit vector the rows do not move
                for v in &rep.null_motions {
                    let v = nalgebra::DVector::from_column_slice(v);
                    assert!((v.norm() - 1.0).abs() < 1e-12, "{name}");
                    assert!(
                        (&jr * &v).norm() < 1e-7 * smax,
                        "{name} {q:?}: moved {}",
                        (&jr * &v).norm()
                    );
                    lost += 1;
                }
                assert_eq!(rep.null_motions.len(), rep.full - rep.rank, "{name}");
                // Yoshikawa's measure sqrt(det(J_r J_r^T)), the product of the reference values
                // (0 for a tall J_r), against the report's product of its own values
                let k = jr.nrows();
                let w = if k > jr.ncols() {
                    0.0
                } else {
                    want.iter().product()
                };
                assert!(
                    (rep.manipulability - w).abs() <= 1e-12 * smax.powi(k as i32).max(1e-300),
                    "{name} {q:?}: manipulability {} vs {w}",
                    rep.manipulability
                );
            }
        }
        assert!(
            lost > 20,
            "only {lost} lost directions met: the test did not reach singular poses"
        );
    }

    #[test]
    fn puma_wrist_singularity_names_joints_4_and_6() {
        let r = preset("puma560").unwrap();
        let rep = r.singularity(&[0.3, 0.6, -0.4, 0.7, 0.0, -0.2]).unwrap();
        assert!(rep.singular && rep.rank == 5);
        assert!(
            rep.causes
                .iter()
                .any(|c| c.contains("joints 4 and 6") && c.contains("wrist")),
            "{:?}",
            rep.causes
        );
        assert!(rep.condition.is_infinite() && rep.determinant.unwrap().abs() < 1e-12);
        // the lost motion turns joints 4 and 6 against each other
        let v = &rep.null_motions[0];
        assert!((v[3] + v[5]).abs() < 1e-8 && v[3].abs() > 0.5);
        assert!(
            rep.causes.iter().any(|c| c
                == "joints 4 and 6 can move together without moving the tool (a lost direction)"),
            "{:?}",
            rep.causes
        );
    }

    #[test]
    fn a_lost_direction_of_one_joint_is_said_in_the_singular() {
        // a leg whose tool point lies on its knee's axis (as a URDF tip link's origin does):
        // turning the knee does not move the point
        let i = Matrix4::identity();
        let links = vec![
            Link::revolute(0.2, 0.0, 0.0, 0.0),
            Link::revolute(0.0, 0.0, 0.0, 0.0),
        ];
        let r = Robot::new("leg", crate::chain::Convention::Standard, links, i, i).unwrap();
        let rep = r.singularity(&[0.3, -0.4]).unwrap();
        assert!(rep.singular && rep.rank == 1, "{rep:?}");
        assert!(
            rep.causes
                .iter()
                .any(|c| c == "joint 2 moves without moving the tool (a lost direction)"),
            "{:?}",
            rep.causes
        );
        assert_eq!(
            lost_direction(&[1, 2, 4]),
            "joints 1, 2 and 4 can move together without moving the tool (a lost direction)"
        );
    }

    #[test]
    fn puma_elbow_and_shoulder_singularities_are_found_where_det_j_vanishes() {
        let r = preset("puma560").unwrap();
        // elbow: sweep joint 3 through the stretched arm (det J changes sign there)
        let q = det_root(&r, vec![0.2, 0.5, 0.0, 0.4, 0.7, 0.1], 2, -2.5, 0.5);
        let rep = r.singularity(&q).unwrap();
        assert!(rep.singular, "{:?}", rep.singular_values);
        assert!(
            rep.causes.iter().any(|c| c.starts_with("elbow")),
            "{:?}",
            rep.causes
        );
        // shoulder: sweep joint 2 until the wrist centre passes over joint 1's axis plane
        let q = det_root(&r, vec![0.2, 0.0, -2.0, 0.4, 0.7, 0.1], 1, 0.0, 3.0);
        let rep = r.singularity(&q).unwrap();
        assert!(rep.singular, "{:?}", rep.singular_values);
        assert!(
            rep.causes.iter().any(|c| c.starts_with("shoulder")),
            "{:?}",
            rep.causes
        );
    }

    #[test]
    fn stretched_ur5_and_planar_arms_are_elbow_singular() {
        let ur5 = preset("ur5").unwrap();
        let rep = ur5.singularity(&[0.3, -0.7, 0.0, 0.4, 1.1, 0.2]).unwrap();
        assert!(rep.singular);
        assert!(
            rep.causes
                .iter()
                .any(|c| c.starts_with("elbow") && c.contains("joints 2 and 3")),
            "{:?}",
            rep.causes
        );
        let planar = preset("planar3").unwrap();
        let rep = planar.singularity(&[0.4, 0.0, 0.9]).unwrap();
        assert!(
            rep.singular
                && rep
                    .causes
                    .iter()
                    .any(|c| c.starts_with("elbow") && c.contains("joints 1 and 2")),
            "{:?}",
            rep.causes
        );
    }

    fn planar_2r(l1: f64, l2: f64) -> Robot {
        let links = vec![
            Link::revolute(l1, 0.0, 0.0, 0.0),
            Link::revolute(l2, 0.0, 0.0, 0.0),
        ];
        let i = Matrix4::identity();
        Robot::new("2R", crate::chain::Convention::Standard, links, i, i).unwrap()
    }

    #[test]
    fn a_planar_2r_is_judged_on_x_y_with_det_j_l1_l2_sin_q2() {
        let r = planar_2r(0.7, 0.4);
        for q in [[0.3, 0.9], [-1.2, -2.1], [2.0, 0.4]] {
            let rep = r.singularity(&q).unwrap();
            let want = 0.7 * 0.4 * q[1].sin();
            assert_eq!((rep.rows, rep.full, rep.rank), (TaskRows(0b11), 2, 2));
            assert!((rep.determinant.unwrap() - want).abs() < 1e-15, "{rep:?}");
            assert!((rep.manipulability - want.abs()).abs() < 1e-15);
            assert!((r.manipulability_in(&q, None).unwrap() - want.abs()).abs() < 1e-15);
            // without rows, manipulability is the contract's, over all six rows: 0 for two joints
            assert_eq!(r.manipulability(&q).unwrap(), 0.0);
            assert!(!rep.singular && rep.condition.is_finite());
        }
        let rep = r.singularity(&[0.4, 0.0]).unwrap();
        assert!(rep.singular && rep.rank == 1 && rep.condition.is_infinite());
        assert!(rep.determinant.unwrap().abs() < 1e-15 && rep.manipulability < 1e-15);
        assert_eq!(rep.rows.label(), "x, y");
    }

    #[test]
    fn a_20_link_planar_arm_is_judged_on_x_y_phi_by_default_and_is_regular_when_bent() {
        let links = (0..20)
            .map(|_| Link::revolute(0.1, 0.0, 0.0, 0.0))
            .collect();
        let i = Matrix4::identity();
        let r = Robot::new("20R", crate::chain::Convention::Standard, links, i, i).unwrap();
        let q: Vec<f64> = (0..20).map(|k| 0.1 + 0.01 * k as f64).collect();
        let rep = r.singularity(&q).unwrap();
        assert_eq!(rep, r.singularity_in(&q, Some(TaskRows::PLANAR)).unwrap());
        assert!(r.singularity_in(&q, Some(TaskRows::ALL)).unwrap().singular);
        assert!(!rep.singular && rep.rank == 3 && rep.full == 3 && rep.manipulability > 0.0);
        assert_eq!(rep.rows.label(), "x, y, phi");
        let stretched = r.singularity(&[0.0; 20]).unwrap();
        assert!(stretched.singular && stretched.rank == 2);
    }

    #[test]
    fn default_rows_planar_position_or_all() {
        let rows = |name: &str| {
            let r = preset(name).unwrap();
            let q = vec![0.2; r.dof()];
            r.singularity(&q).unwrap().rows
        };
        assert_eq!(rows("planar3"), TaskRows::PLANAR);
        assert_eq!(rows("rrp"), TaskRows::POSITION); // its slider moves along z
        assert_eq!(rows("puma560"), TaskRows::ALL);
        assert_eq!(rows("panda"), TaskRows::ALL);
        // the rrp's x, y, z Jacobian is square: det = l1 l2 sin q2 times the slider's 1 (sign aside)
        let r = preset("rrp").unwrap();
        let d = r
            .singularity(&[0.3, 0.8, 0.1])
            .unwrap()
            .determinant
            .unwrap();
        assert!((d.abs() - 0.8f64.sin()).abs() < 1e-14);
    }

    #[test]
    fn rows_by_name_and_index_and_bad_rows_are_refused() {
        assert_eq!(TaskRows::try_from_name("planar").unwrap(), TaskRows::PLANAR);
        assert_eq!(
            TaskRows::try_from_indices(&[5.0, 0.0, 1.0]).unwrap(),
            TaskRows::PLANAR
        );
        assert_eq!(
            TaskRows::try_from_indices(&[0.0, 1.0, 2.0]).unwrap(),
            TaskRows::POSITION
        );
        assert!(TaskRows::try_from_name("xy").is_err());
        assert!(TaskRows::try_from_indices(&[0.0, 0.0]).is_err());
        assert!(TaskRows::try_from_indices(&[6.0]).is_err());
        assert!(TaskRows::try_from_indices(&[]).is_err());
        assert!(
            TaskRows::try_from_indices(&[1.5]).is_err()
                && TaskRows::try_from_indices(&[-1.0]).is_err()
        );
        assert_eq!(
            TaskRows::try_from_indices(&[3.0, 4.0]).unwrap().label(),
            "wx, wy"
        );
        // all six rows and 6 joints: unchanged, the toolbox's sqrt(det(J J^T))
        let r = preset("puma560").unwrap();
        let qn = r.configuration("qn").unwrap().to_vec();
        let all = r.manipulability_in(&qn, Some(TaskRows::ALL)).unwrap();
        assert_eq!(all, manipulability_of(&r.jacob0(&qn).unwrap()));
        assert_eq!(all, r.manipulability(&qn).unwrap());
    }

    #[test]
    fn a_regular_pose_is_not_singular() {
        let r = preset("puma560").unwrap();
        let qn = r.configuration("qn").unwrap().to_vec();
        let rep = r.singularity(&qn).unwrap();
        assert!(!rep.singular && rep.rank == 6 && rep.causes.is_empty());
        assert!(rep.condition.is_finite() && rep.condition > 1.0);
        assert!((rep.manipulability - r.manipulability(&qn).unwrap()).abs() < 1e-15);
    }
}
