//! Tendon-driven transmissions: the lecture's pulley-circuit model.
//!
//! Links are numbered 0 (the ground) to n; joint i joins link i-1 to link i and turns by
//! `theta_i = theta_{i,i-1}`. Tendon k runs over a pulley of radius `r_{k,i}` on each joint axis it
//! passes (radius 0: it does not pass joint i, e.g. it is anchored before it), on the side given by
//! `sigma_{k,i} = +1 or -1` (open or crossed routing). Turning joint i winds `sigma_{k,i} r_{k,i}
//! theta_i` of tendon k onto its pulley, so the tendon's displacement is
//!
//! `x_k = sum_i sigma_{k,i} r_{k,i} theta_i`  (the structure matrix `B`, `x = B theta`),
//!
//! and its driving pulley, the one on joint 1 (the lecture's pulley j, radius `r_{k,1}`), turns by
//!
//! `theta_{k,0} = x_k / r_{k,1} = theta_1 +- (r_{k,2} / r_{k,1}) theta_2 +- ...`,
//!
//! the lecture's circuit equation (with `sigma_{k,1} = +1`). Angles in radians, radii and
//! displacements in length units.
//!
//! Going back from pulley angles to joint angles needs `rank B = n`. With more tendons than
//! joints (n + 1 tendons, as tendons can only pull) the pulley angles must also be consistent,
//! and the routing can hold every joint in tension only if some all-positive tension vector `f`
//! gives zero joint torque `B^T f = 0` (Tsai's condition).

use crate::error::{Error, Result};
use crate::limits::{check_count, MAX_TENDONS, MAX_TENDON_JOINTS};
use crate::value::Value;
use nalgebra::DMatrix;

/// Tolerance for ranks and consistency (relative to the largest radius).
pub const TOLERANCE: f64 = 1e-9;

/// A tendon routing: `radii[k][i]` and `signs[k][i]` for tendon k at joint i.
#[derive(Debug, Clone, PartialEq)]
pub struct Routing {
    /// Pulley radii, tendon by tendon, one per joint (>= 0; 0 = not passing).
    pub radii: Vec<Vec<f64>>,
    /// Routing signs (+1 or -1) where the radius is positive; ignored where it is 0.
    pub signs: Vec<Vec<i8>>,
}

/// What [`Routing::validate`] finds.
#[derive(Debug, Clone, PartialEq)]
pub struct RoutingReport {
    /// Number of tendons m.
    pub tendons: usize,
    /// Number of joints n.
    pub joints: usize,
    /// Rank of the structure matrix B.
    pub rank: usize,
    /// True if joint angles can be recovered from pulley angles (rank B = n).
    pub solvable: bool,
    /// For m = n + 1: whether a positive tension vector with zero torque exists (all joints can be
    /// held by pulling tendons only). `None` when not checked (m != n + 1).
    pub tension_controllable: Option<bool>,
    /// That tension vector (normalised, all positive) when it exists.
    pub tensions: Option<Vec<f64>>,
    /// What is wrong, in words, or `None`.
    pub reason: Option<String>,
}

fn number(v: &Value, arg: &str) -> Result<f64> {
    v.as_f64()
        .filter(|x| x.is_finite())
        .ok_or_else(|| Error::new(arg, "must be a finite number"))
}

impl Routing {
    /// Checks shapes, radii (finite, >= 0, the driving pulley on joint 1 positive) and signs
    /// (+1 or -1 where a tendon passes). Errors name the entry: `routing[1].radii[0]`. At most
    /// [`MAX_TENDONS`] tendons over [`MAX_TENDON_JOINTS`] joints.
    pub fn new(radii: Vec<Vec<f64>>, signs: Vec<Vec<i8>>) -> Result<Routing> {
        if radii.is_empty() {
            return Err(Error::new("routing", "needs at least one tendon"));
        }
        check_count("routing", "tendons", radii.len(), MAX_TENDONS)?;
        let n = radii[0].len();
        if n == 0 {
            return Err(Error::new(
                "routing[0].radii",
                "needs one radius per joint (at least one joint)",
            ));
        }
        check_count("routing[0].radii", "radii (joints)", n, MAX_TENDON_JOINTS)?;
        if signs.len() != radii.len() {
            return Err(Error::new(
                "routing",
                format!(
                    "{} tendons have radii but {} have signs",
                    radii.len(),
                    signs.len()
                ),
            ));
        }
        for (k, (r, s)) in radii.iter().zip(&signs).enumerate() {
            if r.len() != n {
                return Err(Error::new(
                    format!("routing[{k}].radii"),
                    format!("has {} radii, tendon 0 has {n} (one per joint)", r.len()),
                ));
            }
            if s.len() != n {
                return Err(Error::new(
                    format!("routing[{k}].signs"),
                    format!("has {} signs, want {n} (one per joint)", s.len()),
                ));
            }
            for i in 0..n {
                if !r[i].is_finite() || r[i] < 0.0 {
                    return Err(Error::new(format!("routing[{k}].radii[{i}]"), format!("is {} (a radius is a finite number >= 0; 0 = the tendon does not pass this joint)", r[i])));
                }
                if r[i] > 0.0 && s[i] != 1 && s[i] != -1 {
                    return Err(Error::new(
                        format!("routing[{k}].signs[{i}]"),
                        format!("is {} (must be +1 or -1 where the tendon passes)", s[i]),
                    ));
                }
            }
            if r[0] <= 0.0 {
                return Err(Error::new(
                    format!("routing[{k}].radii[0]"),
                    "the driving pulley is on joint 1, so its radius must be positive",
                ));
            }
        }
        Ok(Routing { radii, signs })
    }

    /// Reads `[{ radii: [...], signs: [...] }, ...]` (or `{ tendons: [...] }`).
    pub fn from_value(v: &Value) -> Result<Routing> {
        let list = match v {
            Value::Array(a) => a,
            Value::Object(o) => o.get("tendons").and_then(|t| t.as_array()).ok_or_else(|| {
                Error::new(
                    "routing",
                    "must be an array of tendons [{ radii, signs }] or { tendons: [...] }",
                )
            })?,
            _ => return Err(Error::new(
                "routing",
                "must be an array of tendons [{ radii: [r1, ..., rn], signs: [+1 or -1, ...] }]",
            )),
        };
        // sizes before any entry is read
        check_count("routing", "tendons", list.len(), MAX_TENDONS)?;
        let (mut radii, mut signs) = (Vec::new(), Vec::new());
        for (k, t) in list.iter().enumerate() {
            let get = |key: &str| {
                let a = t.get(key).and_then(|x| x.as_array()).ok_or_else(|| {
                    Error::new(
                        format!("routing[{k}].{key}"),
                        "missing: an array with one number per joint",
                    )
                })?;
                check_count(
                    &format!("routing[{k}].{key}"),
                    &format!("{key} (joints)"),
                    a.len(),
                    MAX_TENDON_JOINTS,
                )?;
                Ok::<_, Error>(a)
            };
            let r = get("radii")?
                .iter()
                .enumerate()
                .map(|(i, x)| number(x, &format!("routing[{k}].radii[{i}]")))
                .collect::<Result<Vec<_>>>()?;
            let s = get("signs")?
                .iter()
                .enumerate()
                .map(|(i, x)| {
                    number(x, &format!("routing[{k}].signs[{i}]")).map(|x| {
                        if x == 1.0 {
                            1
                        } else if x == -1.0 {
                            -1
                        } else if x == 0.0 {
                            0
                        } else {
                            2
                        }
                    })
                })
                .collect::<Result<Vec<i8>>>()?;
            radii.push(r);
            signs.push(s);
        }
        Routing::new(radii, signs)
    }

    /// Number of tendons.
    pub fn tendons(&self) -> usize {
        self.radii.len()
    }

    /// Number of joints.
    pub fn joints(&self) -> usize {
        self.radii[0].len()
    }

    /// The structure matrix `B` (m x n): `B[k][i] = sigma_{k,i} r_{k,i}`.
    pub fn structure_matrix(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.tendons(), self.joints(), |k, i| {
            if self.radii[k][i] > 0.0 {
                self.signs[k][i] as f64 * self.radii[k][i]
            } else {
                0.0
            }
        })
    }

    fn scale(&self) -> f64 {
        self.radii.iter().flatten().fold(0.0, |m: f64, &r| m.max(r))
    }

    /// `B theta` (m numbers) for `theta` of length n (by loops: B is tiny, and a general
    /// matrix product would pull a whole GEMM kernel into the wasm).
    fn apply(&self, theta: &[f64]) -> Vec<f64> {
        let b = self.structure_matrix();
        (0..self.tendons())
            .map(|k| (0..self.joints()).map(|i| b[(k, i)] * theta[i]).sum())
            .collect()
    }

    /// Tendon displacements `x = B theta` and driving-pulley angles `x_k / r_{k,1}` for joint
    /// angles `theta`.
    pub fn map(&self, theta: &[f64]) -> Result<(Vec<f64>, Vec<f64>)> {
        crate::error::check_len("q", theta, self.joints())?;
        let x = self.apply(theta);
        let angles: Vec<f64> = x
            .iter()
            .enumerate()
            .map(|(k, xk)| xk / self.radii[k][0])
            .collect();
        if !angles.iter().chain(&x).all(|v| v.is_finite()) {
            return Err(Error::new(
                "q",
                "is too large: the tendon displacements overflow",
            ));
        }
        Ok((x, angles))
    }

    /// Rank, solvability and (for n + 1 tendons) tension controllability.
    pub fn validate(&self) -> RoutingReport {
        let (m, n) = (self.tendons(), self.joints());
        let b = self.rows();
        let mut echelon = b.clone();
        let rank = row_reduce(&mut echelon, n, TOLERANCE * self.scale()).len();
        let solvable = rank == n;
        let mut report = RoutingReport {
            tendons: m,
            joints: n,
            rank,
            solvable,
            tension_controllable: None,
            tensions: None,
            reason: None,
        };
        if !solvable {
            report.reason = Some(if m < n {
                format!("not solvable: {m} tendons cannot determine {n} joint angles (need at least {n})")
            } else {
                format!("not solvable: the structure matrix has rank {rank} < {n} joints (some joint motions leave every tendon unchanged)")
            });
            return report;
        }
        if m == n + 1 {
            // B^T f = 0 has a one-dimensional solution space (rank n, m = n + 1 unknowns): in
            // reduced row-echelon form of B^T one column is free; set that tension to 1
            let mut bt: Vec<Vec<f64>> = (0..n).map(|i| (0..m).map(|k| b[k][i]).collect()).collect();
            let pivots = row_reduce(&mut bt, m, TOLERANCE * self.scale());
            let free = (0..m).find(|c| !pivots.contains(c)).unwrap_or(m - 1);
            let mut f = vec![0.0; m];
            f[free] = 1.0;
            for (r, &c) in pivots.iter().enumerate() {
                f[c] = -bt[r][free];
            }
            let norm = f.iter().map(|x| x * x).sum::<f64>().sqrt();
            let sign = if f.iter().sum::<f64>() < 0.0 {
                -1.0
            } else {
                1.0
            };
            f.iter_mut().for_each(|x| *x *= sign / norm);
            let positive = f.iter().all(|&x| x > TOLERANCE);
            report.tension_controllable = Some(positive);
            if positive {
                report.tensions = Some(f);
            } else {
                report.reason = Some("not tension-controllable: no all-positive tendon tensions give zero joint torque, so some joint cannot be held by pulling alone".into());
            }
        }
        report
    }

    /// Joint angles from driving-pulley angles (the inverse of [`Routing::map`]): Gaussian
    /// elimination on `[B | x]`. An unsolvable routing, or pulley angles no joint angles produce
    /// (possible with more tendons than joints), is an error that says so.
    pub fn inverse(&self, pulley_angles: &[f64]) -> Result<Vec<f64>> {
        crate::error::check_len("pulleyAngles", pulley_angles, self.tendons())?;
        let report = self.validate();
        if !report.solvable {
            return Err(Error::new("routing", report.reason.unwrap_or_default()));
        }
        let n = self.joints();
        let mut aug = self.rows();
        for (k, row) in aug.iter_mut().enumerate() {
            row.push(pulley_angles[k] * self.radii[k][0]);
        }
        let pivots = row_reduce(&mut aug, n + 1, TOLERANCE * self.scale());
        // rank B = n, so the first n pivots are the joints; a pivot in the x column means the
        // tendon displacements contradict each other
        if pivots.len() > n {
            return Err(Error::new("pulleyAngles", "are inconsistent with the routing: no joint angles produce them (with more tendons than joints the pulleys are coupled)"));
        }
        let theta: Vec<f64> = (0..n).map(|r| aug[r][n]).collect();
        if !theta.iter().all(|v| v.is_finite()) {
            return Err(Error::new(
                "pulleyAngles",
                "are too large: the joint angles overflow",
            ));
        }
        Ok(theta)
    }

    /// B as rows.
    fn rows(&self) -> Vec<Vec<f64>> {
        let b = self.structure_matrix();
        (0..self.tendons())
            .map(|k| (0..self.joints()).map(|i| b[(k, i)]).collect())
            .collect()
    }
}

/// Reduced row-echelon form of the first `cols` columns of `a` (rows of equal length), in place,
/// with partial pivoting; entries below `tol` count as zero. Returns the pivot columns, by row.
/// (The matrices here are a few tendons by a few joints: elimination is exact enough and far
/// smaller in wasm than a general decomposition.)
fn row_reduce(a: &mut [Vec<f64>], cols: usize, tol: f64) -> Vec<usize> {
    let mut pivots = Vec::new();
    let mut r = 0;
    for c in 0..cols {
        if r == a.len() {
            break;
        }
        let best = (r..a.len()).fold(r, |b, i| if a[i][c].abs() > a[b][c].abs() { i } else { b });
        if a[best][c].abs() <= tol {
            continue;
        }
        a.swap(r, best);
        let p = a[r][c];
        a[r].iter_mut().for_each(|x| *x /= p);
        let pivot_row = a[r].clone();
        for (i, row) in a.iter_mut().enumerate() {
            if i != r && row[c] != 0.0 {
                let k = row[c];
                row.iter_mut()
                    .zip(&pivot_row)
                    .for_each(|(x, y)| *x -= k * y);
            }
        }
        pivots.push(c);
        r += 1;
    }
    pivots
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A two-joint finger with three tendons (n + 1): tendon 1 over both joints on one side,
    /// tendon 2 crossed at joint 2, tendon 3 anchored to link 1 on the other side.
    fn finger() -> Routing {
        Routing::new(
            vec![vec![0.01, 0.008], vec![0.01, 0.008], vec![0.012, 0.0]],
            vec![vec![1, 1], vec![1, -1], vec![-1, 0]],
        )
        .unwrap()
    }

    #[test]
    fn map_is_the_lecture_circuit_equation() {
        let r = finger();
        let th = [0.4, -0.7];
        let (x, a) = r.map(&th).unwrap();
        // theta_{j,0} = theta_1 +- (r_{j+1} / r_j) theta_2
        assert!((a[0] - (0.4 + 0.8 * -0.7)).abs() < 1e-15);
        assert!((a[1] - (0.4 - 0.8 * -0.7)).abs() < 1e-15);
        assert!((a[2] + 0.4).abs() < 1e-15);
        assert!((x[0] - 0.01 * a[0]).abs() < 1e-15);
    }

    #[test]
    fn inverse_recovers_joint_angles_and_refuses_inconsistent_pulleys() {
        let r = finger();
        let th = [0.4, -0.7];
        let (_, a) = r.map(&th).unwrap();
        let back = r.inverse(&a).unwrap();
        assert!((back[0] - th[0]).abs() < 1e-12 && (back[1] - th[1]).abs() < 1e-12);
        let mut bad = a.clone();
        bad[2] += 0.1;
        assert_eq!(r.inverse(&bad).unwrap_err().arg, "pulleyAngles");
    }

    #[test]
    fn validation_finds_rank_and_tension_controllability() {
        let rep = finger().validate();
        assert!(rep.solvable && rep.rank == 2 && rep.tension_controllable == Some(true));
        // B^T f = 0 for the reported tensions (independent: the torque balance itself)
        let f = rep.tensions.unwrap();
        let b = finger().structure_matrix();
        for i in 0..2 {
            assert!((0..3).map(|k| b[(k, i)] * f[k]).sum::<f64>().abs() < 1e-12);
        }
        // two tendons on the same side of both joints: rank 1, not solvable
        let same = Routing::new(
            vec![vec![0.01, 0.01], vec![0.02, 0.02]],
            vec![vec![1, 1], vec![1, 1]],
        )
        .unwrap();
        let rep = same.validate();
        assert!(!rep.solvable && rep.rank == 1);
        assert_eq!(same.inverse(&[0.0, 0.0]).unwrap_err().arg, "routing");
        // three tendons all pulling the same way at joint 1: solvable, not tension-controllable
        let one_way = Routing::new(
            vec![vec![0.01, 0.01], vec![0.01, 0.01], vec![0.01, 0.0]],
            vec![vec![1, 1], vec![1, -1], vec![1, 0]],
        )
        .unwrap();
        assert_eq!(one_way.validate().tension_controllable, Some(false));
    }

    #[test]
    fn malformed_routings_name_the_entry() {
        assert_eq!(
            Routing::new(vec![vec![0.01, -1.0]], vec![vec![1, 1]])
                .unwrap_err()
                .arg,
            "routing[0].radii[1]"
        );
        assert_eq!(
            Routing::new(vec![vec![0.0, 0.01]], vec![vec![1, 1]])
                .unwrap_err()
                .arg,
            "routing[0].radii[0]"
        );
        assert_eq!(
            Routing::new(vec![vec![0.01, 0.01]], vec![vec![1, 3]])
                .unwrap_err()
                .arg,
            "routing[0].signs[1]"
        );
        assert_eq!(
            Routing::new(
                vec![vec![0.01], vec![0.01, 0.01]],
                vec![vec![1], vec![1, 1]]
            )
            .unwrap_err()
            .arg,
            "routing[1].radii"
        );
        let v: Value =
            serde_json::from_str(r#"[{"radii": [0.01, "x"], "signs": [1, 1]}]"#).unwrap();
        assert_eq!(
            Routing::from_value(&v).unwrap_err().arg,
            "routing[0].radii[1]"
        );
        assert!(finger().map(&[1.0]).is_err());
        assert_eq!(finger().map(&[1e308, 1e308]).unwrap_err().arg, "q");
    }

    #[test]
    fn routings_beyond_the_size_limits_are_refused_by_name() {
        use crate::limits::{MAX_TENDONS, MAX_TENDON_JOINTS};
        let json = |v: serde_json::Value| -> Value { serde_json::from_value(v).unwrap() };
        let tendon =
            |n: usize| json(serde_json::json!({"radii": vec![1.0; n], "signs": vec![1; n]}));
        let many: Vec<Value> = (0..=MAX_TENDONS).map(|_| tendon(1)).collect();
        assert_eq!(
            Routing::from_value(&Value::Array(many)).unwrap_err().arg,
            "routing"
        );
        let wide =
            Routing::from_value(&Value::Array(vec![tendon(MAX_TENDON_JOINTS + 1)])).unwrap_err();
        assert_eq!(wide.arg, "routing[0].radii");
        assert!(wide.message.contains("at most 256"), "{wide}");
        assert_eq!(
            Routing::new(
                vec![vec![1.0; MAX_TENDON_JOINTS + 1]],
                vec![vec![1; MAX_TENDON_JOINTS + 1]]
            )
            .unwrap_err()
            .arg,
            "routing[0].radii"
        );
    }
}
