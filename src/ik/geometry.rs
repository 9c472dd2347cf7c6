//! The joint axes of a chain as lines in the world frame at `q = 0`, and the Paden-Kahan
//! subproblems that the closed-form solvers are built from.
//!
//! Any DH chain, standard or modified, is a product of exponentials:
//! `fkine(q) = E_1(q_1) ... E_n(q_n) M`, with `M = fkine(0)` and `E_i` a rotation by `q_i` about
//! joint i's axis at `q = 0` (right-hand rule about the axis direction, the joint frame's z), or a
//! translation by `q_i` along it. Working with these world-frame lines makes the closed forms
//! independent of the DH convention and of where the frames sit: only the axes matter.
//!
//! Whether two consecutive axes intersect or are parallel does not depend on q (joint i moves
//! axis i + 1 rigidly about or along axis i), so recognising a structure at `q = 0` holds for all q.

use super::atan2::atan2;
use crate::chain::{Joint, Robot};
use nalgebra::{Matrix3, Matrix4, Unit, Vector3};

/// Two directions closer than this (sine of the angle) count as parallel; two lines closer than
/// this many length units count as intersecting. Loose enough for tables given to 4 decimals,
/// tight enough that a solver built on the assumption still meets 1e-9 (solutions are verified).
pub(crate) const GEOMETRY_TOLERANCE: f64 = 1e-9;

/// One joint axis at `q = 0`, world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct HomeAxis {
    /// A point on the axis (the joint frame's origin).
    pub point: Vector3<f64>,
    /// Unit direction; positive q turns about it by the right-hand rule (or slides along it).
    pub dir: Vector3<f64>,
    /// Prismatic joint.
    pub prismatic: bool,
}

/// The chain at `q = 0`: axes and the tool pose `M`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Home {
    pub axes: Vec<HomeAxis>,
    pub tool: Matrix4<f64>,
}

impl Home {
    pub fn of(robot: &Robot) -> Home {
        let zeros = vec![0.0; robot.dof()];
        // joint_axes only fails on a bad q, and zeros of the right length are fine
        match robot.joint_axes(&zeros) {
            Ok((axes, tool)) => Home {
                axes: axes
                    .iter()
                    .zip(&robot.links)
                    .map(|(a, l)| HomeAxis {
                        point: a.origin,
                        dir: a.direction,
                        prismatic: l.joint == Joint::Prismatic,
                    })
                    .collect(),
                tool,
            },
            Err(_) => Home {
                axes: Vec::new(),
                tool: Matrix4::identity(),
            },
        }
    }
}

/// `E(q) x`: point `x` moved by joint value `q` about (or along) the home axis `a`.
#[inline]
pub(crate) fn move_point(a: &HomeAxis, q: f64, x: &Vector3<f64>) -> Vector3<f64> {
    if a.prismatic {
        x + a.dir * q
    } else {
        let (s, c) = q.sin_cos();
        a.point + rotv(&a.dir, c, s, &(x - a.point))
    }
}

/// `R(k, theta)` for a unit axis `k` (Rodrigues).
#[inline]
pub(crate) fn rot(k: &Vector3<f64>, theta: f64) -> Matrix3<f64> {
    *nalgebra::Rotation3::from_axis_angle(&Unit::new_unchecked(*k), theta).matrix()
}

/// `R(k, theta) v = v c + (k x v) s + k (k . v)(1 - c)` from `c = cos(theta)`, `s = sin(theta)`,
/// without building the matrix. Written out by components, as is [`perp`]: the closed forms call
/// both dozens of times per solve, and a size build does not inline nalgebra's vector operators.
#[inline]
pub(crate) fn rotv(k: &Vector3<f64>, c: f64, s: f64, v: &Vector3<f64>) -> Vector3<f64> {
    let along = (k.x * v.x + k.y * v.y + k.z * v.z) * (1.0 - c);
    Vector3::new(
        v.x * c + (k.y * v.z - k.z * v.y) * s + k.x * along,
        v.y * c + (k.z * v.x - k.x * v.z) * s + k.y * along,
        v.z * c + (k.x * v.y - k.y * v.x) * s + k.z * along,
    )
}

/// The component of `v` perpendicular to unit `k`: `v - k (k . v)`.
#[inline]
pub(crate) fn perp(v: &Vector3<f64>, k: &Vector3<f64>) -> Vector3<f64> {
    let along = k.x * v.x + k.y * v.y + k.z * v.z;
    Vector3::new(v.x - k.x * along, v.y - k.y * along, v.z - k.z * along)
}

/// A unit vector perpendicular to unit `k`.
pub(crate) fn any_perpendicular(k: &Vector3<f64>) -> Vector3<f64> {
    let trial = if k.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    perp(&trial, k).normalize()
}

/// True if unit directions `a` and `b` are parallel or antiparallel.
pub(crate) fn parallel(a: &Vector3<f64>, b: &Vector3<f64>) -> bool {
    a.cross(b).norm() < GEOMETRY_TOLERANCE
}

/// Distance between two lines (infinite for parallel ones that are apart: then it is the
/// distance between them too).
pub(crate) fn line_distance(a: &HomeAxis, b: &HomeAxis) -> f64 {
    let n = a.dir.cross(&b.dir);
    let w = b.point - a.point;
    if n.norm() < GEOMETRY_TOLERANCE {
        perp(&w, &a.dir).norm()
    } else {
        w.dot(&n).abs() / n.norm()
    }
}

/// The point where two non-parallel lines meet (the midpoint of their common perpendicular).
pub(crate) fn intersection(a: &HomeAxis, b: &HomeAxis) -> Option<Vector3<f64>> {
    let w = a.point - b.point;
    let k = a.dir.dot(&b.dir);
    let den = 1.0 - k * k;
    if den < GEOMETRY_TOLERANCE * GEOMETRY_TOLERANCE {
        return None;
    }
    let (d, e) = (a.dir.dot(&w), b.dir.dot(&w));
    let s = (k * e - d) / den;
    let t = (e - k * d) / den;
    Some(((a.point + a.dir * s) + (b.point + b.dir * t)) * 0.5)
}

/// Subproblem 1: the angle `theta` turning `p` onto `q` about unit `k`, `R(k, theta) p = q`
/// (least squares on the parts perpendicular to k; 0 if either part vanishes).
#[inline]
pub(crate) fn sp1(k: &Vector3<f64>, p: &Vector3<f64>, q: &Vector3<f64>) -> f64 {
    let (pp, qp) = (perp(p, k), perp(q, k));
    atan2(k.dot(&pp.cross(&qp)), pp.dot(&qp))
}

/// [`sp1`] with the cosine and sine of the angle as well (from the same vectors, so no
/// trigonometric call beyond the one `atan2`).
#[inline]
pub(crate) fn sp1_cs(k: &Vector3<f64>, p: &Vector3<f64>, q: &Vector3<f64>) -> Angle {
    let (pp, qp) = (perp(p, k), perp(q, k));
    let (x, y) = (pp.dot(&qp), k.dot(&pp.cross(&qp)));
    let r = (x * x + y * y).sqrt();
    if r < 1e-300 {
        (0.0, 1.0, 0.0)
    } else {
        (atan2(y, x), x / r, y / r)
    }
}

/// How far past 1 `|C| / sqrt(A^2 + B^2)` may be in [`cos_sin_eq`] and still give the double
/// root (about the square root of the rounding error: a double root is that sensitive).
const KAPPA_MARGIN: f64 = 1e-7;

/// An angle with its cosine and sine: `(angle, cos, sin)`.
pub(crate) type Angle = (f64, f64, f64);

/// Up to two angles with their cosines and sines, a fixed-capacity list (no heap).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Two {
    pub v: [f64; 2],
    pub cs: [(f64, f64); 2],
    pub n: usize,
}

impl Default for Two {
    fn default() -> Two {
        Two {
            v: [0.0; 2],
            cs: [(1.0, 0.0); 2],
            n: 0,
        }
    }
}

impl Two {
    pub fn iter(&self) -> impl Iterator<Item = f64> + '_ {
        self.v.iter().take(self.n).copied()
    }
    /// `(angle, cos, sin)` of each root.
    pub fn iter_cs(&self) -> impl Iterator<Item = Angle> + '_ {
        self.v
            .iter()
            .zip(&self.cs)
            .take(self.n)
            .map(|(&a, &(c, s))| (a, c, s))
    }
    /// The same roots shifted by an angle `theta0` given with its cosine and sine.
    fn shifted(self, theta0: f64, c0: f64, s0: f64) -> Two {
        let mut out = self;
        for i in 0..self.n {
            let (c, s) = self.cs[i];
            out.v[i] = theta0 + self.v[i];
            out.cs[i] = (c0 * c - s0 * s, s0 * c + c0 * s);
        }
        out
    }
}

/// Solves `A cos(theta) + B sin(theta) = C`: two roots `atan2(B, A) +- acos(C / sqrt(A^2 + B^2))`,
/// none if `|C| > sqrt(A^2 + B^2)` beyond a rounding margin (then the target is out of reach).
/// When `A = B = 0` every angle solves it if `C = 0` (a singular configuration, where the joint
/// is part of a self-motion): then `free` and `free + pi` are returned, the limits of the two
/// roots nearby when `C = 0` (they are `atan2(B, A) +- pi/2`), so a caller passing its reference
/// angle gets the member of the self-motion nearest it.
pub(crate) fn cos_sin_eq(a: f64, b: f64, c: f64, free: f64) -> Two {
    // not hypot: in wasm that is libm's, built on a software fma (a tenth of a closed-form solve
    // from JS); A and B are products of lengths, far from overflow
    let r = (a * a + b * b).sqrt();
    // below 1e-12 the angle atan2(B, A) is rounding noise (and any angle misses the equation by
    // at most about r): a self-motion
    if r < 1e-12 {
        if c.abs() >= 1e-12 {
            return Two::default();
        }
        let (s, c) = free.sin_cos();
        return Two {
            v: [free, free + std::f64::consts::PI],
            cs: [(c, s), (-c, -s)],
            n: 2,
        };
    }
    // a root a little past tangency is kept as the double root: near a second singularity the
    // coefficients carry the first one's rounding (the caller's forward-kinematics check and
    // polish then decide whether it reaches the target)
    let kappa = c / r;
    if kappa.abs() > 1.0 + KAPPA_MARGIN {
        return Two::default();
    }
    let kappa = kappa.clamp(-1.0, 1.0);
    let off = kappa.acos();
    let so = (1.0 - kappa * kappa).max(0.0).sqrt();
    let roots = Two {
        v: [off, -off],
        cs: [(kappa, so), (kappa, -so)],
        n: if off < 1e-12 { 1 } else { 2 },
    };
    roots.shifted(atan2(b, a), a / r, b / r)
}

/// Subproblem 3 in the plane perpendicular to unit `k`: angles with
/// `|perp(R(k, theta) p - q)| = delta`, p and q relative to a point on the axis. This is the
/// lecture's `cos(theta_2) = kappa` for a planar 2R arm.
pub(crate) fn sp3_planar(k: &Vector3<f64>, p: &Vector3<f64>, q: &Vector3<f64>, delta: f64) -> Two {
    let (pp, qp) = (perp(p, k), perp(q, k));
    let (a, b) = (pp.norm(), qp.norm());
    if a * b < 1e-300 {
        return Two::default();
    }
    // |R pp - qp|^2 = a^2 + b^2 - 2 a b cos(theta - theta0), theta0 the angle from pp to qp
    let (theta0, c0, s0) = sp1_cs(k, &pp, &qp);
    let kappa = (a * a + b * b - delta * delta) / (2.0 * a * b);
    cos_sin_eq(1.0, 0.0, kappa, 0.0).shifted(theta0, c0, s0)
}

/// Subproblem 3 in space: angles with `|R(k, theta) p - q| = delta`.
pub(crate) fn sp3(k: &Vector3<f64>, p: &Vector3<f64>, q: &Vector3<f64>, delta: f64) -> Two {
    let axial = k.dot(&(p - q));
    let d2 = delta * delta - axial * axial;
    if d2 < -1e-12 * (1.0 + delta * delta) {
        return Two::default();
    }
    sp3_planar(k, p, q, d2.max(0.0).sqrt())
}

/// Subproblem 4: angles with `h . R(k, theta) p = d`. When every angle solves it (`p` along `k`,
/// or `h` along `k`, and `d` met), `free` and `free + pi` (see [`cos_sin_eq`]).
///
/// Numerically stable near that degenerate case: the coefficients are dot products with the
/// part of `p` perpendicular to `k`, accurate in absolute terms however small it is, so the
/// roots stay accurate to the pose wherever they are defined (no `acos` of a difference near 1).
pub(crate) fn sp4(h: &Vector3<f64>, k: &Vector3<f64>, p: &Vector3<f64>, d: f64, free: f64) -> Two {
    let kp = k.dot(p);
    let a = h.dot(&(p - k * kp));
    let b = h.dot(&k.cross(p));
    cos_sin_eq(a, b, d - kp * h.dot(k), free)
}

/// `theta` wrapped to `(-pi, pi]`.
pub(crate) fn wrap(theta: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let mut t = theta.rem_euclid(TAU);
    if t > PI {
        t -= TAU;
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64, z: f64) -> Vector3<f64> {
        Vector3::new(x, y, z)
    }

    #[test]
    fn rotv_and_perp_agree_with_the_rotation_matrix_and_the_projection() {
        let k = v(0.6, -0.3, 0.9).normalize();
        for (i, theta) in [0.0_f64, 1e-9, 0.4, -2.2, 3.1].into_iter().enumerate() {
            let p = v(1.0 - i as f64, 0.4, -0.7 * i as f64);
            let (s, c) = theta.sin_cos();
            // nalgebra's axis-angle rotation matrix, and the projection written with its operators
            assert!((rotv(&k, c, s, &p) - rot(&k, theta) * p).norm() < 1e-15 * (1.0 + p.norm()));
            let want = p - k * k.dot(&p);
            assert!((perp(&p, &k) - want).norm() < 1e-15 * (1.0 + p.norm()));
            assert!(perp(&p, &k).dot(&k).abs() < 1e-15 * (1.0 + p.norm()));
        }
    }

    #[test]
    fn subproblem_1_recovers_a_known_angle() {
        let k = v(1.0, 2.0, -0.5).normalize();
        let p = v(0.3, -1.0, 0.7);
        let q = rot(&k, 2.3) * p;
        assert!((sp1(&k, &p, &q) - 2.3).abs() < 1e-13);
    }

    #[test]
    fn subproblems_3_and_4_meet_their_equations() {
        let k = v(0.2, -0.4, 1.0).normalize();
        let (p, q) = (v(1.0, 0.3, -0.2), v(-0.5, 0.8, 0.4));
        let want = (rot(&k, 0.9) * p - q).norm();
        let t = sp3(&k, &p, &q, want);
        assert_eq!(t.n, 2);
        for (th, c, s) in t.iter_cs() {
            assert!((th.cos() - c).abs() < 1e-14 && (th.sin() - s).abs() < 1e-14);
            assert!(((rot(&k, th) * p - q).norm() - want).abs() < 1e-12);
        }
        assert!(t.iter().any(|th| wrap(th - 0.9).abs() < 1e-12));
        let h = v(0.0, 1.0, 0.0);
        let d = h.dot(&(rot(&k, -1.2) * p));
        let t = sp4(&h, &k, &p, d, 0.0);
        assert!(t.iter().any(|th| wrap(th + 1.2).abs() < 1e-12));
        for th in t.iter() {
            assert!((h.dot(&(rot(&k, th) * p)) - d).abs() < 1e-12);
        }
        // out of reach: no roots, no NaN
        assert_eq!(sp3(&k, &p, &q, 100.0).n, 0);
        assert_eq!(sp4(&h, &k, &p, 100.0, 0.0).n, 0);
    }
}
