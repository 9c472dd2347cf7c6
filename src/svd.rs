//! Singular values and vectors of the small matrices of kinematics (Jacobians of up to a dozen
//! joints, 3 x 3 matrices near a rotation), by one-sided Jacobi rotations (Hestenes 1958).
//!
//! Pairs of columns of `A` are turned by plane rotations until every pair is orthogonal (to
//! [`ORTHOGONAL`] times the product of their norms); the same rotations applied to the identity give
//! `V`, the column norms are the singular values and the normalised columns `U`: `A V = U S`.
//! Each singular value comes out with high relative accuracy, the small ones included (Demmel &
//! Veselić 1992), and `V` is complete and orthogonal whatever the rank, so its columns for zero
//! singular values span the null space: what the singularity report's null motions need.
//!
//! Why not nalgebra's `SVD`: its bidiagonalisation and implicit-shift QR, with the `hypot` and
//! software `fma` they bring, were about 7.8 KB of the lean package's gzipped wasm; this file is
//! about 1.2 KB. The price: natively about 1.3x the instructions of nalgebra's on a
//! 6 x 6 Jacobian (about six sweeps, a few microseconds); from JS in the lean package
//! `singularity(q)` takes 1.03-1.18x and `state(q)` the same time.

use nalgebra::DMatrix;

/// A pair of columns counts as orthogonal when `|a_p . a_q| <= ORTHOGONAL |a_p| |a_q|` times the
/// number of rows (the rounding of a dot product of that length).
const ORTHOGONAL: f64 = f64::EPSILON;

/// Sweeps over all pairs of columns at most. The presets' 6 x 6 and 6 x 7 Jacobians take about
/// six, the last of which only confirms (the convergence is quadratic once the columns are nearly
/// orthogonal), so this bound is there for inputs that are not finite.
const MAX_SWEEPS: usize = 40;

/// The decomposition `A V = U S` of an m x n matrix `A` (see [`svd`]).
#[derive(Debug, Clone)]
pub struct Svd {
    /// One singular value per column of `A`, largest first (`n` of them: when `A` has fewer rows
    /// than columns, the last `n - m` are zero up to rounding).
    pub singular_values: Vec<f64>,
    /// The right singular vectors as the columns of an n x n orthogonal matrix, in the order of
    /// the singular values.
    pub v: DMatrix<f64>,
    /// The left singular vectors as the columns of an m x n matrix, in the same order: column `j`
    /// is `A v_j / s_j`, and zero where `s_j` is zero.
    pub u: DMatrix<f64>,
}

/// The singular value decomposition of `a` (finite entries) by one-sided Jacobi rotations on its
/// columns.
pub fn svd(a: &DMatrix<f64>) -> Svd {
    let (m, n) = a.shape();
    // scaled so that the largest entry is 1: the squared norms below neither overflow nor
    // underflow, whatever the robot's units
    let scale = a.iter().fold(0.0_f64, |s, x| s.max(x.abs()));
    let mut w: Vec<f64> = if scale > 0.0 {
        a.iter().map(|x| x / scale).collect()
    } else {
        a.as_slice().to_vec()
    };
    let mut v = vec![0.0; n * n];
    for i in 0..n {
        v[i * n + i] = 1.0;
    }
    let tolerance = ORTHOGONAL * m.max(1) as f64;
    // a column this short is zero up to rounding (rotations keep the sum of squares): it is left
    // as it is, which ends the sweeps of a wide or rank-deficient matrix (its null columns would
    // otherwise be turned by rounding noise for ever)
    let negligible = (tolerance * tolerance) * w.iter().map(|x| x * x).sum::<f64>();
    let squared_norm =
        |w: &[f64], j: usize| w[j * m..(j + 1) * m].iter().map(|x| x * x).sum::<f64>();
    for _ in 0..MAX_SWEEPS {
        // the columns' squared norms, exact at the start of each sweep and updated by each
        // rotation within it (they only choose the rotations; the values are taken from the
        // columns themselves at the end)
        let mut norm2: Vec<f64> = (0..n).map(|j| squared_norm(&w, j)).collect();
        let mut rotated = false;
        for p in 0..n {
            for q in p + 1..n {
                let (alpha, beta) = (norm2[p], norm2[q]);
                if alpha.min(beta) <= negligible {
                    continue;
                }
                let gamma: f64 = w[p * m..(p + 1) * m]
                    .iter()
                    .zip(&w[q * m..(q + 1) * m])
                    .map(|(x, y)| x * y)
                    .sum();
                if gamma.abs() <= tolerance * (alpha * beta).sqrt() {
                    continue;
                }
                rotated = true;
                // the rotation that makes the pair orthogonal, by its smaller angle: tan t solves
                // t^2 + 2 zeta t - 1 = 0
                let zeta = (beta - alpha) / (2.0 * gamma);
                let t = if zeta.abs() > 1e150 {
                    0.5 / zeta
                } else {
                    zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt())
                };
                let c = 1.0 / (1.0 + t * t).sqrt();
                let s = c * t;
                rotate(&mut w, m, p, q, c, s);
                rotate(&mut v, n, p, q, c, s);
                norm2[p] = alpha - t * gamma;
                norm2[q] = beta + t * gamma;
            }
        }
        if !rotated {
            break;
        }
    }
    let norms: Vec<f64> = (0..n).map(|j| squared_norm(&w, j).sqrt()).collect();
    // largest first: an insertion sort of the column indices (at most a dozen; the standard
    // library's sort costs KBs of wasm)
    let mut order: Vec<usize> = (0..n).collect();
    for i in 1..n {
        let mut k = i;
        while k > 0 && norms[order[k - 1]] < norms[order[k]] {
            order.swap(k - 1, k);
            k -= 1;
        }
    }
    let singular_values = order.iter().map(|&j| norms[j] * scale).collect();
    let v = DMatrix::from_fn(n, n, |r, c| v[order[c] * n + r]);
    let u = DMatrix::from_fn(m, n, |r, c| {
        let j = order[c];
        if norms[j] > 0.0 {
            w[j * m + r] / norms[j]
        } else {
            0.0
        }
    });
    Svd {
        singular_values,
        v,
        u,
    }
}

/// The `min(m, n)` singular values of `a` (finite entries), largest first: [`svd`] of `a` or of
/// its transpose, whichever has fewer columns.
pub fn singular_values(a: &DMatrix<f64>) -> Vec<f64> {
    if a.nrows() < a.ncols() {
        svd(&a.transpose()).singular_values
    } else {
        svd(a).singular_values
    }
}

/// Columns `p < q` of the column-major `rows`-row matrix `x` turned by `(c, s)`:
/// `x_p <- c x_p - s x_q`, `x_q <- s x_p + c x_q`.
fn rotate(x: &mut [f64], rows: usize, p: usize, q: usize, c: f64, s: f64) {
    let (left, right) = x.split_at_mut(q * rows);
    let xp = &mut left[p * rows..(p + 1) * rows];
    for (a, b) in xp.iter_mut().zip(&mut right[..rows]) {
        let (u, v) = (*a, *b);
        *a = c * u - s * v;
        *b = s * u + c * v;
    }
}

/// nalgebra's singular values of `a` (bidiagonalisation and implicit-shift QR: the method this
/// file replaces, as an independent reference for the tests), largest first.
#[cfg(test)]
pub(crate) fn reference_singular_values(a: &DMatrix<f64>) -> Vec<f64> {
    let mut s: Vec<f64> = a
        .clone()
        .svd(false, false)
        .singular_values
        .iter()
        .copied()
        .collect();
    s.sort_by(|x, y| y.total_cmp(x));
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_rng::Rng;

    /// An m x n matrix with singular values `s`: `U diag(s) V^T` for random orthogonal U (m x m)
    /// and V (n x n), the Q factors of random matrices.
    fn with_singular_values(rng: &mut Rng, m: usize, n: usize, s: &[f64]) -> DMatrix<f64> {
        let u = rng.matrix(m, m).qr().q();
        let v = rng.matrix(n, n).qr().q();
        let mut d = DMatrix::zeros(m, n);
        for (i, &x) in s.iter().enumerate() {
            d[(i, i)] = x;
        }
        u * d * v.transpose()
    }

    /// Checks the decomposition's own identities: V orthogonal, A V = U S, U's nonzero columns
    /// orthonormal, the values sorted; returns the largest defect relative to the largest value.
    fn defect(a: &DMatrix<f64>, d: &Svd) -> f64 {
        let (m, n) = a.shape();
        let smax = d.singular_values[0].max(1e-300);
        let vtv = d.v.transpose() * &d.v - DMatrix::identity(n, n);
        let mut worst = vtv.amax();
        let us = DMatrix::from_fn(m, n, |r, c| d.u[(r, c)] * d.singular_values[c]);
        worst = worst.max((a * &d.v - us).amax() / smax);
        for i in 1..n {
            assert!(d.singular_values[i - 1] >= d.singular_values[i], "sorted");
        }
        for i in 0..n {
            for j in 0..n {
                if d.singular_values[i] > 1e-8 * smax && d.singular_values[j] > 1e-8 * smax {
                    let dot = d.u.column(i).dot(&d.u.column(j));
                    worst = worst.max((dot - if i == j { 1.0 } else { 0.0 }).abs());
                }
            }
        }
        worst
    }

    #[test]
    fn random_jacobian_shapes_decompose_to_rounding() {
        let mut rng = Rng(0x5eed_1234_abcd_0001);
        for (m, n) in [
            (6, 6),
            (6, 7),
            (6, 8),
            (6, 3),
            (3, 7),
            (3, 3),
            (2, 5),
            (6, 12),
            (1, 4),
        ] {
            for _ in 0..200 {
                let a = rng.matrix(m, n);
                let d = svd(&a);
                assert!(defect(&a, &d) < 1e-13, "{m} x {n}: {}", defect(&a, &d));
                // the same values as nalgebra's SVD (an independent method)
                let want = reference_singular_values(&a);
                for (i, w) in want.iter().enumerate() {
                    assert!(
                        (d.singular_values[i] - w).abs() < 1e-13 * want[0],
                        "{m} x {n} value {i}"
                    );
                }
                // a wide matrix's other values are zero up to rounding
                for s in &d.singular_values[want.len()..] {
                    assert!(*s < 1e-13 * want[0], "{m} x {n}: {s}");
                }
                assert_eq!(singular_values(&a).len(), m.min(n));
            }
        }
    }

    #[test]
    fn small_singular_values_keep_their_relative_accuracy_and_their_null_vectors() {
        let mut rng = Rng(0x5eed_1234_abcd_0002);
        for (m, n) in [(6, 6), (6, 7), (3, 3), (3, 6)] {
            for small in [1e-4, 1e-8, 1e-12, 0.0] {
                let mut s: Vec<f64> = (0..m.min(n)).map(|i| 1.0 + i as f64).collect();
                s[0] = small;
                let a = with_singular_values(&mut rng, m, n, &s);
                let d = svd(&a);
                assert!(defect(&a, &d) < 1e-13, "{m} x {n}, {small}");
                let k = m.min(n) - 1; // the smallest of the min(m, n) values
                let got = d.singular_values[k];
                assert!(
                    (got - small).abs() <= 1e-14 * 4.0 + 1e-3 * small,
                    "{m} x {n}: {got} for {small}"
                );
                // its right vector (and every vector past min(m, n)) moves A by that much only
                for c in k..n {
                    let moved = (&a * d.v.column(c)).norm();
                    assert!(moved < 1e-13 + 2.0 * small, "{m} x {n} column {c}: {moved}");
                }
            }
        }
    }

    #[test]
    fn scale_zero_and_rank_one_matrices() {
        let mut rng = Rng(0x5eed_1234_abcd_0003);
        for scale in [1e-200, 1e-5, 1.0, 1e5, 1e200] {
            let a = rng.matrix(6, 7) * scale;
            let d = svd(&a);
            let want = svd(&(&a / scale));
            for (x, y) in d.singular_values.iter().zip(&want.singular_values) {
                assert!(
                    (x / scale - y).abs() < 1e-13 * want.singular_values[0],
                    "{scale}"
                );
            }
        }
        let zero = svd(&DMatrix::zeros(3, 4));
        assert!(zero.singular_values.iter().all(|s| *s == 0.0));
        assert_eq!(zero.v, DMatrix::identity(4, 4));
        assert!(zero.u.iter().all(|x| *x == 0.0));
        let x = rng.matrix(6, 1);
        let y = rng.matrix(1, 5);
        let rank_one = &x * &y;
        let d = svd(&rank_one);
        assert!((d.singular_values[0] - x.norm() * y.norm()).abs() < 1e-14 * d.singular_values[0]);
        assert!(d.singular_values[1..]
            .iter()
            .all(|s| *s < 1e-14 * d.singular_values[0]));
        assert!(defect(&rank_one, &d) < 1e-13);
    }
}
