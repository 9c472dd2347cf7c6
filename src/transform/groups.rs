//! The hierarchy of transformations of the plane (3x3) and of space (4x4) from the lecture's
//! tables (Hartley and Zisserman, pp. 44 and 78): projective > affine > similarity > Euclidean.

use crate::error::{Error, Result};
use nalgebra::DMatrix;

/// The four groups, from the most general.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TransformGroup {
    /// `[[A, t], [v^T, v]]`: maps lines to lines.
    Projective,
    /// `[[A, t], [0, 1]]`: keeps parallelism.
    Affine,
    /// `[[s R, t], [0, 1]]`: keeps angles and ratios of lengths.
    Similarity,
    /// `[[R, t], [0, 1]]`: keeps lengths (a rigid motion; a reflection is classed as a similarity).
    Euclidean,
}

/// What [`classify_transform`] found.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TransformClass {
    /// The smallest group containing the matrix.
    pub group: TransformGroup,
    /// 2 for a 3x3 (plane), 3 for a 4x4 (space).
    pub dimension: usize,
    /// Degrees of freedom of the group: plane 8/6/4/3, space 15/12/7/6.
    pub dof: usize,
    /// The uniform scale `s` of a similarity (1 for Euclidean), absent otherwise.
    pub scale: Option<f64>,
    /// True when the linear part reverses orientation (negative determinant).
    pub reflection: bool,
    /// Properties this transformation preserves: its group's and those of every larger group.
    pub invariants: Vec<&'static str>,
}

const PLANE_INVARIANTS: [&[&str]; 4] = [
    &[
        "concurrency",
        "collinearity",
        "order of contact (intersection, tangency, inflection)",
        "cross ratio",
    ],
    &[
        "parallelism",
        "ratio of areas",
        "ratio of lengths on collinear or parallel lines",
        "linear combinations of vectors (centroids)",
        "the line at infinity",
    ],
    &["ratio of lengths", "angle", "the circular points I, J"],
    &["length", "area"],
];

const SPACE_INVARIANTS: [&[&str]; 4] = [
    &[
        "intersection and tangency of surfaces in contact",
        "sign of Gaussian curvature",
    ],
    &[
        "parallelism of planes",
        "volume ratios",
        "centroids",
        "the plane at infinity",
    ],
    &["angles", "ratios of lengths", "the absolute conic"],
    &["volume", "length"],
];

/// Classifies a homogeneous 3x3 (plane) or 4x4 (space) matrix, given as a square `DMatrix`. The
/// matrix is taken up to scale (a projective matrix is); a singular one is not a transformation.
pub fn classify_transform(h: &DMatrix<f64>, tolerance: f64) -> Result<TransformClass> {
    let n = h.nrows();
    if h.ncols() != n || !(n == 3 || n == 4) {
        return Err(Error::new(
            "H",
            format!(
                "expected a 3x3 (plane) or 4x4 (space) matrix, got {}x{}",
                h.nrows(),
                h.ncols()
            ),
        ));
    }
    if h.iter().any(|v| !v.is_finite()) {
        return Err(Error::new("H", "contains a non-finite number"));
    }
    if h.determinant().abs() < 1e-12 * h.abs().max().powi(n as i32).max(1e-300) {
        return Err(Error::new(
            "H",
            "singular matrix: not an invertible transformation",
        ));
    }
    let d = n - 1;
    let (invariants_table, dofs) = if d == 2 {
        (PLANE_INVARIANTS, [8, 6, 4, 3])
    } else {
        (SPACE_INVARIANTS, [15, 12, 7, 6])
    };
    let last = h[(d, d)];
    let bottom_affine = (0..d).all(|j| h[(d, j)].abs() <= tolerance * last.abs().max(1e-300))
        && last.abs() > 1e-300;
    let mut level = 0;
    let mut scale = None;
    let mut reflection = false;
    if bottom_affine {
        level = 1;
        let a = h.view((0, 0), (d, d)) / last;
        let det = a.determinant();
        reflection = det < 0.0;
        let ata = DMatrix::from_fn(d, d, |i, j| a.column(i).dot(&a.column(j)));
        let s2 = ata.trace() / d as f64;
        let off = (&ata - DMatrix::<f64>::identity(d, d) * s2).abs().max();
        if off <= tolerance * s2 {
            level = 2;
            let s = s2.sqrt();
            scale = Some(s);
            if (s - 1.0).abs() <= tolerance && !reflection {
                level = 3;
            }
        }
    }
    let group = [
        TransformGroup::Projective,
        TransformGroup::Affine,
        TransformGroup::Similarity,
        TransformGroup::Euclidean,
    ][level];
    let invariants = invariants_table[..=level]
        .iter()
        .flat_map(|l| l.iter().copied())
        .collect();
    Ok(TransformClass {
        group,
        dimension: d,
        dof: dofs[level],
        scale,
        reflection,
        invariants,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m3(rows: [[f64; 3]; 3]) -> DMatrix<f64> {
        DMatrix::from_fn(3, 3, |i, j| rows[i][j])
    }

    #[test]
    fn plane_hierarchy_with_the_lecture_dof_counts() {
        let (c, s) = (0.6f64, 0.8f64);
        let euclid =
            classify_transform(&m3([[c, -s, 1.], [s, c, 2.], [0., 0., 1.]]), 1e-9).unwrap();
        assert_eq!((euclid.group, euclid.dof), (TransformGroup::Euclidean, 3));
        assert!(
            euclid.invariants.contains(&"length") && euclid.invariants.contains(&"collinearity")
        );
        let sim = classify_transform(
            &m3([[2. * c, -2. * s, 1.], [2. * s, 2. * c, 2.], [0., 0., 1.]]),
            1e-9,
        )
        .unwrap();
        assert_eq!(
            (
                sim.group,
                sim.dof,
                sim.scale.map(|x| (x * 1e9).round() / 1e9)
            ),
            (TransformGroup::Similarity, 4, Some(2.0))
        );
        assert!(!sim.invariants.contains(&"length"));
        let aff =
            classify_transform(&m3([[1., 0.5, 0.], [0., 1., 0.], [0., 0., 1.]]), 1e-9).unwrap();
        assert_eq!((aff.group, aff.dof), (TransformGroup::Affine, 6));
        let proj =
            classify_transform(&m3([[1., 0., 0.], [0., 1., 0.], [0.1, 0., 1.]]), 1e-9).unwrap();
        assert_eq!((proj.group, proj.dof), (TransformGroup::Projective, 8));
        // projective matrices are defined up to scale: 3 * Euclidean is still Euclidean
        let scaled =
            classify_transform(&(m3([[c, -s, 1.], [s, c, 2.], [0., 0., 1.]]) * 3.0), 1e-9).unwrap();
        assert_eq!(scaled.group, TransformGroup::Euclidean);
    }

    #[test]
    fn space_hierarchy_and_refusals() {
        let mut h = DMatrix::<f64>::identity(4, 4);
        assert_eq!(classify_transform(&h, 1e-9).unwrap().dof, 6);
        h[(0, 0)] = -1.0;
        let refl = classify_transform(&h, 1e-9).unwrap();
        assert_eq!(
            (refl.group, refl.reflection),
            (TransformGroup::Similarity, true)
        );
        h[(0, 0)] = 2.0;
        assert_eq!(classify_transform(&h, 1e-9).unwrap().dof, 12);
        h[(3, 1)] = 0.3;
        assert_eq!(classify_transform(&h, 1e-9).unwrap().dof, 15);
        assert!(classify_transform(&DMatrix::zeros(4, 4), 1e-9).is_err());
        assert!(classify_transform(&DMatrix::identity(2, 2), 1e-9).is_err());
    }
}
