//! What the integration tests share: a small deterministic generator of test configurations.
#![allow(dead_code)] // each test file uses its own part of it

use armature::chain::Robot;
use nalgebra::Vector3;
use std::f64::consts::{PI, TAU};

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
