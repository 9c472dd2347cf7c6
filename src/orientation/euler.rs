//! Euler and fixed angles: all 24 sequences, roll-pitch-yaw by name, gimbal lock reported.
//!
//! A sequence is three letters from x/y/z with no letter twice in a row. UPPER CASE = intrinsic
//! (each rotation about an axis of the moving frame: "Euler angles"); lower case = extrinsic (about
//! the fixed frame: "fixed angles"). `angles[i]` is the angle about `seq[i]`, so
//! `euler_to_rotation("ZYX", [a, b, c]) = Rz(a) Ry(b) Rx(c) = euler_to_rotation("xyz", [c, b, a])`:
//! the lecture's "X-Y-Z fixed = Z-Y-X Euler".
//!
//! Extraction returns the first and third angle in (-pi, pi], the second in [-pi/2, pi/2]
//! (Tait-Bryan, three different letters) or [0, pi] (proper Euler, first = third letter). At gimbal
//! lock (second angle at the end of its range, within 1e-6 rad) only a sum or difference of the first
//! and third angles is defined: the third is set to 0, the result still reproduces the matrix, and
//! [`EulerAngles::gimbal_lock`] is true.

use crate::error::{Error, Result};
use crate::orientation::rotation_matrix::rot_axis;
use nalgebra::Rotation3;
use std::f64::consts::PI;

/// A parsed Euler sequence such as `"ZYX"` (intrinsic) or `"xyz"` (extrinsic).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EulerSequence {
    /// Axis indices (0 = x, 1 = y, 2 = z) in the order the angles are given.
    pub axes: [usize; 3],
    /// True for UPPER CASE (moving-frame axes), false for lower case (fixed-frame axes).
    pub intrinsic: bool,
}

impl EulerSequence {
    /// Parses a three-letter sequence; the error (about argument `seq`) says what is wrong.
    ///
    /// ```
    /// use armature::orientation::EulerSequence;
    /// assert!(EulerSequence::parse("ZYZ").unwrap().intrinsic);
    /// assert!(EulerSequence::parse("xxy").is_err());
    /// ```
    pub fn parse(seq: &str) -> Result<Self> {
        let err = |m: &str| {
            Error::new("seq", format!("{m} (got \"{seq}\"; want three letters from x/y/z, no letter twice in a row, UPPER = intrinsic, lower = extrinsic, e.g. \"ZYX\" or \"xyz\")"))
        };
        let chars: Vec<char> = seq.chars().collect();
        if chars.len() != 3 {
            return Err(err("an Euler sequence has exactly three letters"));
        }
        let upper = chars.iter().all(|c| c.is_ascii_uppercase());
        let lower = chars.iter().all(|c| c.is_ascii_lowercase());
        if !upper && !lower {
            return Err(err(
                "mixed case: all UPPER (intrinsic) or all lower (extrinsic)",
            ));
        }
        let mut axes = [0usize; 3];
        for (i, c) in chars.iter().enumerate() {
            axes[i] = match c.to_ascii_lowercase() {
                'x' => 0,
                'y' => 1,
                'z' => 2,
                other => return Err(err(&format!("unknown axis letter '{other}'"))),
            };
        }
        if axes[0] == axes[1] || axes[1] == axes[2] {
            return Err(err("the same axis twice in a row is one rotation, not two"));
        }
        Ok(EulerSequence {
            axes,
            intrinsic: upper,
        })
    }

    /// True for proper Euler sequences (first letter = third, e.g. ZYZ); false for Tait-Bryan.
    pub fn is_proper(&self) -> bool {
        self.axes[0] == self.axes[2]
    }
}

/// Angles extracted from a rotation, with the gimbal-lock flag.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EulerAngles {
    /// `angles[i]` is about `seq[i]`, radians.
    pub angles: [f64; 3],
    /// True when the second angle is at the end of its range, so that only a combination of the
    /// first and third is determined; the third was then set to 0.
    pub gimbal_lock: bool,
}

/// The rotation for `angles` in sequence `seq`: intrinsic `R(a0) R(a1) R(a2)`, extrinsic
/// `R(a2) R(a1) R(a0)`.
pub fn euler_to_rotation(seq: EulerSequence, angles: [f64; 3]) -> Rotation3<f64> {
    let r = [0, 1, 2].map(|i| rot_axis(seq.axes[i], angles[i]));
    if seq.intrinsic {
        r[0] * r[1] * r[2]
    } else {
        r[2] * r[1] * r[0]
    }
}

/// `e_p x e_q = s e_m` for two different coordinate axes p, q: returns `(m, s)`.
fn cross_axis(p: usize, q: usize) -> (usize, f64) {
    let m = 3 - p - q;
    let cyclic = (q + 3 - p) % 3 == 1;
    (m, if cyclic { 1.0 } else { -1.0 })
}

/// Angles of `r` in sequence `seq`, with the ranges and gimbal-lock tie-break documented at the top
/// of this module. (nalgebra's `euler_angles_ordered` asserts that the three axes are orthogonal,
/// so it panics on proper sequences such as ZYZ; this is the same closed form written for all 24.)
pub fn rotation_to_euler(seq: EulerSequence, r: &Rotation3<f64>) -> EulerAngles {
    // An extrinsic sequence is the intrinsic one read backwards: R_k(a2) R_j(a1) R_i(a0).
    let [i, j, l] = if seq.intrinsic {
        seq.axes
    } else {
        [seq.axes[2], seq.axes[1], seq.axes[0]]
    };
    let m = r.matrix();
    let (k, eps) = cross_axis(i, j); // the axis not in {i, j}, and the handedness of (i, j, k)
    let (a, b, c);
    if seq.is_proper() {
        // R = R_i(a) R_j(b) R_i(c); column i = (cb, sb sa, -eps sb ca) on (i, j, k).
        let sb = (m[(j, i)].powi(2) + m[(k, i)].powi(2)).sqrt();
        b = sb.atan2(m[(i, i)]);
        a = m[(j, i)].atan2(-eps * m[(k, i)]);
        c = m[(i, j)].atan2(eps * m[(i, k)]);
    } else {
        // R = R_i(a) R_j(b) R_k(c); column k gives a and b, row i gives c.
        let cb = (m[(i, i)].powi(2) + m[(i, j)].powi(2)).sqrt();
        b = (eps * m[(i, k)]).atan2(cb);
        a = (-eps * m[(j, k)]).atan2(m[(k, k)]);
        c = (-eps * m[(i, j)]).atan2(m[(i, i)]);
    }
    let mid_limit = if seq.is_proper() {
        [0.0, PI]
    } else {
        [-PI / 2.0, PI / 2.0]
    };
    let gimbal_lock = mid_limit
        .iter()
        .any(|lim| (b - lim).abs() < GIMBAL_LOCK_TOLERANCE);
    let mut angles = if !gimbal_lock {
        [a, b, c]
    } else if seq.intrinsic {
        // c = 0, so R = R_i(a) R_j(b) and column j is R_i(a) e_j = ca e_j + sa (e_i x e_j).
        let (n, s) = cross_axis(i, j);
        [(s * m[(n, j)]).atan2(m[(j, j)]), b, 0.0]
    } else {
        // The caller's third angle is this product's first: R = R_j(b) R_l(c), and row j of R is
        // row j of R_l(c) = cc e_j - sc (e_l x e_j).
        let (n, s) = cross_axis(l, j);
        [0.0, b, (-s * m[(j, n)]).atan2(m[(j, j)])]
    };
    if !seq.intrinsic {
        angles.reverse();
    }
    for x in angles.iter_mut() {
        if *x <= -PI {
            *x += 2.0 * PI;
        }
        if *x == 0.0 {
            *x = 0.0; // no -0
        }
    }
    EulerAngles {
        angles,
        gimbal_lock,
    }
}

/// Within this many radians of the end of its range, the middle angle is treated as gimbal lock.
pub const GIMBAL_LOCK_TOLERANCE: f64 = 1e-6;

/// The named roll-pitch-yaw orders of spatialmath (`rpy2r`), angles always given as
/// `[roll, pitch, yaw]`. The name says the order in which the matrices multiply, yaw first.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RpyOrder {
    /// `"zyx"`, the vehicle convention: `R = Rz(yaw) Ry(pitch) Rx(roll)`; roll about x (forward).
    Zyx,
    /// `"xyz"`, the arm convention: `R = Rx(yaw) Ry(pitch) Rz(roll)`; roll about the tool's z.
    Xyz,
    /// `"yxz"`, the camera convention: `R = Ry(yaw) Rx(pitch) Rz(roll)`; roll about the optical z.
    Yxz,
}

impl RpyOrder {
    /// Parses `"zyx"`, `"xyz"` or `"yxz"` (also the names `"vehicle"`, `"arm"`, `"camera"`).
    pub fn parse(order: &str) -> Result<Self> {
        match order {
            "zyx" | "vehicle" => Ok(RpyOrder::Zyx),
            "xyz" | "arm" => Ok(RpyOrder::Xyz),
            "yxz" | "camera" => Ok(RpyOrder::Yxz),
            _ => Err(Error::new("order", format!("unknown roll-pitch-yaw order \"{order}\" (want \"zyx\" (vehicle), \"xyz\" (arm) or \"yxz\" (camera))"))),
        }
    }

    /// The same rotation as an extrinsic Euler sequence taking `[roll, pitch, yaw]`.
    pub fn as_sequence(self) -> EulerSequence {
        let axes = match self {
            RpyOrder::Zyx => [0, 1, 2],
            RpyOrder::Xyz => [2, 1, 0],
            RpyOrder::Yxz => [2, 0, 1],
        };
        EulerSequence {
            axes,
            intrinsic: false,
        }
    }
}

/// Roll-pitch-yaw `[roll, pitch, yaw]` to a rotation, in the named order.
pub fn rpy_to_rotation(order: RpyOrder, rpy: [f64; 3]) -> Rotation3<f64> {
    euler_to_rotation(order.as_sequence(), rpy)
}

/// A rotation to `[roll, pitch, yaw]` in the named order (pitch in [-pi/2, pi/2]).
pub fn rotation_to_rpy(order: RpyOrder, r: &Rotation3<f64>) -> EulerAngles {
    rotation_to_euler(order.as_sequence(), r)
}

/// All 24 sequences, intrinsic first (for tests and for the page's menu).
pub fn all_sequences() -> Vec<String> {
    let mut out = Vec::new();
    for upper in [true, false] {
        for a in 0..3 {
            for b in 0..3 {
                for c in 0..3 {
                    if a != b && b != c {
                        let s: String = [a, b, c].iter().map(|&i| ['X', 'Y', 'Z'][i]).collect();
                        out.push(if upper { s } else { s.to_ascii_lowercase() });
                    }
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::orientation::{rot_x, rot_y, rot_z};

    fn seq(s: &str) -> EulerSequence {
        EulerSequence::parse(s).unwrap()
    }

    #[test]
    fn xyz_fixed_equals_zyx_euler_as_in_the_lecture() {
        let (a, b, c) = (0.3, -0.7, 1.9);
        let euler = euler_to_rotation(seq("ZYX"), [a, b, c]);
        let fixed = euler_to_rotation(seq("xyz"), [c, b, a]);
        let direct = rot_z(a) * rot_y(b) * rot_x(c);
        assert!((euler.matrix() - direct.matrix()).abs().max() < 1e-15);
        assert!((fixed.matrix() - direct.matrix()).abs().max() < 1e-15);
    }

    #[test]
    fn round_trip_all_24_sequences_away_from_gimbal_lock() {
        let mut checked = 0;
        for s in all_sequences() {
            let sq = seq(&s);
            for k in 0..50 {
                let t = k as f64;
                let mid = if sq.is_proper() {
                    0.2 + 2.7 * ((t * 0.37).sin() * 0.5 + 0.5)
                } else {
                    1.4 * (t * 0.53).sin()
                };
                let angles = [3.0 * (t * 0.91).sin(), mid, 3.0 * (t * 1.77).cos()];
                let r = euler_to_rotation(sq, angles);
                let back = rotation_to_euler(sq, &r);
                assert!(!back.gimbal_lock, "{s} {angles:?}");
                for i in 0..3 {
                    assert!(
                        (back.angles[i] - angles[i]).abs() < 1e-9,
                        "{s} {angles:?} -> {:?}",
                        back.angles
                    );
                }
                checked += 1;
            }
        }
        assert_eq!(checked, 24 * 50);
    }

    #[test]
    fn gimbal_lock_is_reported_with_third_angle_zero_and_reproduces_the_matrix() {
        for s in all_sequences() {
            let sq = seq(&s);
            let mid = if sq.is_proper() {
                0.0
            } else {
                std::f64::consts::FRAC_PI_2
            };
            let r = euler_to_rotation(sq, [0.4, mid, -0.9]);
            let back = rotation_to_euler(sq, &r);
            assert!(back.gimbal_lock, "{s}");
            assert_eq!(back.angles[2], 0.0, "{s}");
            let again = euler_to_rotation(sq, back.angles);
            assert!((again.matrix() - r.matrix()).abs().max() < 1e-12, "{s}");
        }
    }

    #[test]
    fn ranges_are_half_open_at_minus_pi() {
        let r = euler_to_rotation(seq("ZYX"), [PI, 0.2, PI]);
        let back = rotation_to_euler(seq("ZYX"), &r);
        assert!(back.angles.iter().all(|a| *a > -PI && *a <= PI));
    }

    #[test]
    fn rpy_orders_follow_spatialmath() {
        let (r, p, y) = (0.1, 0.2, 0.3);
        let zyx = rpy_to_rotation(RpyOrder::Zyx, [r, p, y]);
        assert!(
            (zyx.matrix() - (rot_z(y) * rot_y(p) * rot_x(r)).matrix())
                .abs()
                .max()
                < 1e-15
        );
        let xyz = rpy_to_rotation(RpyOrder::Xyz, [r, p, y]);
        assert!(
            (xyz.matrix() - (rot_x(y) * rot_y(p) * rot_z(r)).matrix())
                .abs()
                .max()
                < 1e-15
        );
        let yxz = rpy_to_rotation(RpyOrder::Yxz, [r, p, y]);
        assert!(
            (yxz.matrix() - (rot_y(y) * rot_x(p) * rot_z(r)).matrix())
                .abs()
                .max()
                < 1e-15
        );
        let back = rotation_to_rpy(RpyOrder::Yxz, &yxz);
        assert!((back.angles[0] - r).abs() < 1e-12 && (back.angles[2] - y).abs() < 1e-12);
    }

    #[test]
    fn bad_sequences_are_refused_with_a_reason() {
        for bad in ["", "XY", "XYZW", "XXY", "XyZ", "abc", "ZZY"] {
            let e = EulerSequence::parse(bad).unwrap_err();
            assert_eq!(e.arg, "seq");
        }
        assert_eq!(all_sequences().len(), 24);
    }
}
