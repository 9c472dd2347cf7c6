//! Closed forms reached by rewriting the chain: reversed (a 6R arm whose first three axes meet
//! is solved as the inverse chain, which has a spherical wrist at its end), and one joint held
//! (a 7-joint arm with one joint's value given is a 6-joint arm).
//!
//! Both work on the product of exponentials [`Home`]: `fkine(q) = E_1(q_1) ... E_n(q_n) M`.
//! - Reversed: `fkine(q)^-1 = E'_1(q_n) ... E'_n(q_1) M^-1`, where `E'_k` turns about axis n+1-k
//!   carried by `M^-1` with its direction flipped (a turn by -q about d is a turn by q about -d).
//! - Joint k held at v: `E_1 ... E_k(v) ... E_n M = E_1 ... E_{k-1} E''_{k+1} ... E''_n E_k(v) M`,
//!   where `E''_i` turns about axis i carried by `E_k(v)`.

use super::geometry::{move_point, Home, HomeAxis};
use nalgebra::{Matrix4, Vector3};

/// A rigid transform applied to a point.
fn apply(t: &Matrix4<f64>, p: &Vector3<f64>) -> Vector3<f64> {
    t.fixed_view::<3, 3>(0, 0) * p + t.fixed_view::<3, 1>(0, 3)
}

/// The home of the inverse chain (joints in reverse order); its target is `T^-1`.
pub(crate) fn reversed(home: &Home) -> Home {
    let inv = crate::transform::transform_inverse(&home.tool);
    let r = inv.fixed_view::<3, 3>(0, 0).into_owned();
    Home {
        axes: home
            .axes
            .iter()
            .rev()
            .map(|a| HomeAxis {
                point: apply(&inv, &a.point),
                dir: -(r * a.dir),
                prismatic: a.prismatic,
            })
            .collect(),
        tool: inv,
    }
}

/// The home of the chain with joint `k` (0-based) held at `v`: one axis fewer.
pub(crate) fn with_joint_held(home: &Home, k: usize, v: f64) -> Home {
    let held = home.axes[k];
    // E_k(v) as a transform: a point p goes to move_point(held, v, p), a direction d to the
    // difference of two moved points
    let moved_dir = |d: &Vector3<f64>| {
        move_point(&held, v, &(held.point + d)) - move_point(&held, v, &held.point)
    };
    let mut e = Matrix4::identity();
    for c in 0..3 {
        let col = moved_dir(&Vector3::ith(c, 1.0));
        e.fixed_view_mut::<3, 1>(0, c).copy_from(&col);
    }
    e.fixed_view_mut::<3, 1>(0, 3)
        .copy_from(&move_point(&held, v, &Vector3::zeros()));
    let mut axes = Vec::with_capacity(home.axes.len() - 1);
    for (i, a) in home.axes.iter().enumerate() {
        match i.cmp(&k) {
            std::cmp::Ordering::Less => axes.push(*a),
            std::cmp::Ordering::Equal => {}
            std::cmp::Ordering::Greater => axes.push(HomeAxis {
                point: apply(&e, &a.point),
                dir: moved_dir(&a.dir),
                prismatic: a.prismatic,
            }),
        }
    }
    Home {
        axes,
        tool: e * home.tool,
    }
}
