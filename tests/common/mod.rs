//! What the integration tests (and the native benchmarks, `benches/ik.rs`) share: a small
//! deterministic generator of test configurations, and test arms.
#![allow(dead_code)] // each test file uses its own part of it

use armature::chain::{Convention, Link, Robot};
use nalgebra::{Matrix4, Vector3};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// Xorshift64: deterministic, so a failing case can be replayed from its seed.
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [0, 1).
    pub fn f(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + self.f() * (hi - lo)
    }

    /// A uniformly distributed unit vector.
    pub fn unit(&mut self) -> Vector3<f64> {
        loop {
            let v = Vector3::new(
                self.range(-1., 1.),
                self.range(-1., 1.),
                self.range(-1., 1.),
            );
            if v.norm() > 0.2 && v.norm() < 1.0 {
                return v.normalize();
            }
        }
    }

    /// A q within the joint limits (unlimited joints in [-pi, pi]).
    pub fn q(&mut self, r: &Robot) -> Vec<f64> {
        r.links
            .iter()
            .map(|l| {
                let [lo, hi] = l.qlim.unwrap_or([-PI, PI]);
                self.range(lo, hi)
            })
            .collect()
    }
}

/// The same joint angles, each difference taken modulo a whole turn.
pub fn same_angles(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| {
        let d = x - y;
        (d - TAU * (d / TAU).round()).abs() < tol
    })
}

/// A random chain of `joints` revolute joints: lengths in [0.05, 0.5], offsets in [-0.5, 0.5],
/// twists anywhere (so no two axes are parallel or meet, but for chance).
pub fn random_chain(rng: &mut Rng, joints: usize, convention: Convention) -> Robot {
    let links = (0..joints)
        .map(|_| {
            Link::revolute(
                rng.range(0.05, 0.5),
                rng.range(-PI, PI),
                rng.range(-0.5, 0.5),
                rng.range(-PI, PI),
            )
        })
        .collect();
    Robot::new(
        "random chain",
        convention,
        links,
        Matrix4::identity(),
        Matrix4::identity(),
    )
    .unwrap()
}

/// A random 6R arm with axes 2, 3 and 4 parallel and a wrist that is not UR-like (axes 5 and 6
/// a random distance apart at a random angle): standard DH twists alpha_2 = alpha_3 = 0 (axes 2-4
/// are z_1, z_2, z_3), modified DH alpha_3 = alpha_4 = 0 (axes 2-4 are z_2, z_3, z_4).
pub fn parallel_skew_arm(rng: &mut Rng, convention: Convention) -> Robot {
    let mut links = random_chain(rng, 6, convention).links;
    let parallel = match convention {
        Convention::Standard => [1, 2],
        Convention::Modified => [2, 3],
    };
    for i in parallel {
        links[i].alpha = if rng.range(0.0, 1.0) < 0.5 { 0.0 } else { PI };
    }
    Robot::new(
        "parallel axes, skew wrist",
        convention,
        links,
        Matrix4::identity(),
        Matrix4::identity(),
    )
    .unwrap()
}

pub fn standard_arm(name: &str, table: &[[f64; 4]]) -> Robot {
    let links = table
        .iter()
        .map(|&[a, alpha, d, theta]| Link::revolute(a, alpha, d, theta))
        .collect();
    Robot::new(
        name,
        Convention::Standard,
        links,
        Matrix4::identity(),
        Matrix4::identity(),
    )
    .unwrap()
}

/// The arms of special geometry that no dedicated family covers (rows `[a, alpha, d, theta]`,
/// standard DH): they make the elimination on joint 3 degenerate (`det M` vanishing for every
/// angle), so the solver rewrites the chain.
pub fn special_arms() -> Vec<Robot> {
    let h = FRAC_PI_2;
    // Kinova Jaco2 6-DOF curved wrist, from Kinova's DH lengths (wrist axes at 60 degrees, offset)
    let aa = PI / 6.0;
    let k = aa.sin() / (2.0 * aa).sin();
    let (d4b, d5b, d6b) = (
        0.2073 + 0.0743 * k,
        0.0743 * k + 0.0743 * k,
        0.0743 * k + 0.1687,
    );
    vec![
        // a Puma-like arm whose wrist axes do not meet (a5 = 0.05)
        standard_arm(
            "offset wrist",
            &[
                [0.0, h, 0.67, 0.0],
                [0.43, 0.0, 0.0, 0.0],
                [0.02, -h, 0.15, 0.0],
                [0.0, h, 0.43, 0.0],
                [0.05, -h, 0.0, 0.0],
                [0.0, 0.0, 0.1, 0.0],
            ],
        ),
        // axes 2, 3, 4 parallel (UR5 lengths), axes 5 and 6 skew: not UR-like
        standard_arm(
            "parallel 2-3-4, skew wrist",
            &[
                [0.0, h, 0.089, 0.0],
                [-0.425, 0.0, 0.0, 0.0],
                [-0.392, 0.0, 0.0, 0.0],
                [0.0, h, 0.109, 0.0],
                [0.05, -0.9, 0.095, 0.0],
                [0.0, 0.0, 0.082, 0.0],
            ],
        ),
        standard_arm(
            "Jaco2 curved wrist",
            &[
                [0.0, h, 0.2755, 0.0],
                [0.41, PI, 0.0, 0.0],
                [0.0, h, -0.0098, 0.0],
                [0.0, 2.0 * aa, -d4b, 0.0],
                [0.0, 2.0 * aa, -d5b, 0.0],
                [0.0, PI, -d6b, 0.0],
            ],
        ),
    ]
}
