//! One DH link: joint type, the four parameters, and joint limits.

use crate::error::{Error, Result};
use nalgebra::Matrix4;

/// Which DH convention a chain's parameters follow (see the module docs of [`crate::chain`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Convention {
    /// `A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)`.
    Standard,
    /// Craig's: `A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)`.
    Modified,
}

impl Convention {
    /// `"standard"` or `"modified"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Convention::Standard => "standard",
            Convention::Modified => "modified",
        }
    }
}

/// Revolute (`"R"`: q adds to theta) or prismatic (`"P"`: q adds to d).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Joint {
    /// Rotation about the link's z axis; q in radians.
    Revolute,
    /// Translation along the link's z axis; q in length units.
    Prismatic,
}

impl Joint {
    /// `"R"` or `"P"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Joint::Revolute => "R",
            Joint::Prismatic => "P",
        }
    }
}

/// One row of a DH table. In a modified-DH chain `a` and `alpha` are `a_{i-1}`, `alpha_{i-1}`.
#[derive(Debug, Clone, PartialEq)]
pub struct Link {
    /// Joint type.
    pub joint: Joint,
    /// Link length (standard: along x_i; modified: a_{i-1} along x_{i-1}), length units.
    pub a: f64,
    /// Link twist, radians.
    pub alpha: f64,
    /// Link offset along z (the constant part for a prismatic joint), length units.
    pub d: f64,
    /// Joint angle offset (the constant part for a revolute joint), radians.
    pub theta: f64,
    /// Joint limits `[lo, hi]` in the joint's units, if any.
    pub qlim: Option<[f64; 2]>,
}

impl Link {
    /// A revolute link with no limits.
    pub fn revolute(a: f64, alpha: f64, d: f64, theta: f64) -> Self {
        Link {
            joint: Joint::Revolute,
            a,
            alpha,
            d,
            theta,
            qlim: None,
        }
    }

    /// A prismatic link with no limits.
    pub fn prismatic(a: f64, alpha: f64, d: f64, theta: f64) -> Self {
        Link {
            joint: Joint::Prismatic,
            a,
            alpha,
            d,
            theta,
            qlim: None,
        }
    }

    /// The same link with limits `[lo, hi]`.
    pub fn with_qlim(mut self, lo: f64, hi: f64) -> Self {
        self.qlim = Some([lo, hi]);
        self
    }

    /// Checks finiteness and `lo <= hi`; errors name the field (`a`, `qlim`, ...).
    pub fn validate(&self) -> Result<()> {
        for (name, v) in [
            ("a", self.a),
            ("alpha", self.alpha),
            ("d", self.d),
            ("theta", self.theta),
        ] {
            if !v.is_finite() {
                return Err(Error::new(
                    name,
                    format!("is {v} (must be a finite number)"),
                ));
            }
        }
        if let Some([lo, hi]) = self.qlim {
            if !lo.is_finite() || !hi.is_finite() {
                return Err(Error::new(
                    "qlim",
                    format!("[{lo}, {hi}] must be two finite numbers"),
                ));
            }
            if lo > hi {
                return Err(Error::new(
                    "qlim",
                    format!(
                        "lower limit {lo} is above upper limit {hi} (want [lo, hi] with lo <= hi)"
                    ),
                ));
            }
        }
        Ok(())
    }

    /// `(theta_i, d_i)` for joint value `q`.
    #[inline]
    pub fn joint_params(&self, q: f64) -> (f64, f64) {
        match self.joint {
            Joint::Revolute => (self.theta + q, self.d),
            Joint::Prismatic => (self.theta, self.d + q),
        }
    }

    /// The link transform `A_i(q)` as a 4x4, built from the elementary factors (the reference
    /// form; [`crate::chain::Robot::fkine`] uses a fused version of the same product).
    pub fn transform(&self, convention: Convention, q: f64) -> Matrix4<f64> {
        use crate::transform::{rot_x4, rot_z4, trans};
        let (theta, d) = self.joint_params(q);
        match convention {
            Convention::Standard => {
                rot_z4(theta) * trans(0.0, 0.0, d) * trans(self.a, 0.0, 0.0) * rot_x4(self.alpha)
            }
            Convention::Modified => {
                rot_x4(self.alpha) * trans(self.a, 0.0, 0.0) * rot_z4(theta) * trans(0.0, 0.0, d)
            }
        }
    }

    /// True if `q` is within this link's limits (always true without limits).
    pub fn within_limits(&self, q: f64, tolerance: f64) -> bool {
        self.qlim
            .map_or(true, |[lo, hi]| q >= lo - tolerance && q <= hi + tolerance)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn standard_link_matches_the_lecture_closed_form() {
        let l = Link::revolute(0.4, 0.7, 0.2, 0.1);
        let q = 0.5;
        let (t, al): (f64, f64) = (0.1 + q, 0.7);
        let (ct, st, ca, sa) = (t.cos(), t.sin(), al.cos(), al.sin());
        let want = Matrix4::new(
            ct,
            -st * ca,
            st * sa,
            0.4 * ct,
            st,
            ct * ca,
            -ct * sa,
            0.4 * st,
            0.,
            sa,
            ca,
            0.2,
            0.,
            0.,
            0.,
            1.,
        );
        assert!((l.transform(Convention::Standard, q) - want).abs().max() < 1e-15);
    }

    #[test]
    fn modified_link_ends_with_tz_not_tx() {
        let l = Link::prismatic(0.0, 0.0, 0.1, 0.0);
        let a = l.transform(Convention::Modified, 0.3);
        assert!((a[(2, 3)] - 0.4).abs() < 1e-15 && a[(0, 3)].abs() < 1e-15);
    }

    #[test]
    fn limits_are_validated() {
        assert!(Link::revolute(0., 0., 0., 0.)
            .with_qlim(1.0, -1.0)
            .validate()
            .unwrap_err()
            .message
            .contains("above"));
        assert!(Link::revolute(f64::NAN, 0., 0., 0.).validate().is_err());
        assert!(Link::revolute(0., 0., 0., 0.)
            .with_qlim(-1.0, 1.0)
            .within_limits(1.0, 0.0));
    }
}
