//! Property tests over many random inputs (a fixed-seed generator, so failures reproduce):
//! round trips between representations, exp/log, inverses, and DH conversion.
#![cfg(not(target_arch = "wasm32"))]

use armature::chain::{Convention, Link, Robot};
use armature::orientation::*;
use armature::transform::*;
use nalgebra::{Matrix4, Quaternion, Vector3, Vector6};
use std::f64::consts::PI;

/// xorshift64*: small, deterministic, good enough to spread samples.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    fn unit_quaternion(&mut self) -> nalgebra::UnitQuaternion<f64> {
        let q = Quaternion::new(
            self.range(-1., 1.),
            self.range(-1., 1.),
            self.range(-1., 1.),
            self.range(-1., 1.),
        );
        nalgebra::UnitQuaternion::from_quaternion(q)
    }
}

#[test]
fn quaternion_matrix_round_trip_is_exact_up_to_sign() {
    let mut rng = Rng(1);
    for _ in 0..5000 {
        let q = rng.unit_quaternion();
        let r = quaternion_to_rotation(&q);
        let back = rotation_to_quaternion(&r);
        assert!(back.w >= 0.0);
        let d = (back.quaternion() - q.quaternion())
            .norm()
            .min((back.quaternion() + q.quaternion()).norm());
        assert!(d < 1e-14, "{q:?} -> {back:?}");
        // rotating a vector by q p q* agrees with the matrix
        let p = Vector3::new(rng.range(-2., 2.), rng.range(-2., 2.), rng.range(-2., 2.));
        assert!((quaternion_rotate(&q, &p) - r * p).norm() < 1e-14);
    }
}

#[test]
fn euler_round_trip_for_all_24_sequences_at_random_angles() {
    let mut rng = Rng(2);
    for s in all_sequences() {
        let seq = EulerSequence::parse(&s).unwrap();
        for _ in 0..500 {
            let mid = if seq.is_proper() {
                rng.range(0.01, PI - 0.01)
            } else {
                rng.range(-PI / 2.0 + 0.01, PI / 2.0 - 0.01)
            };
            let a = [rng.range(-PI, PI), mid, rng.range(-PI, PI)];
            let back = rotation_to_euler(seq, &euler_to_rotation(seq, a));
            for i in 0..3 {
                assert!(
                    (back.angles[i] - a[i]).abs() < 1e-9,
                    "{s} {a:?} -> {:?}",
                    back.angles
                );
            }
        }
    }
}

#[test]
fn axis_angle_and_so3_log_round_trip_including_near_pi() {
    let mut rng = Rng(3);
    for k in 0..3000 {
        let axis =
            Vector3::new(rng.range(-1., 1.), rng.range(-1., 1.), rng.range(-1., 1.)).normalize();
        let angle = match k % 3 {
            0 => rng.range(0.0, PI),
            1 => PI - rng.range(0.0, 1e-6),
            _ => rng.range(0.0, 1e-6),
        };
        let r = axis_angle_to_rotation(&axis, angle).unwrap();
        let (a2, t2) = rotation_to_axis_angle(&r);
        assert!((t2 - angle).abs() < 1e-9, "{angle} -> {t2}");
        assert!(
            (axis_angle_to_rotation(&a2, t2).unwrap().matrix() - r.matrix())
                .abs()
                .max()
                < 1e-14
        );
        assert!((exp_so3(&log_so3(&r)).matrix() - r.matrix()).abs().max() < 1e-14);
    }
}

#[test]
fn se3_exp_log_and_inverse() {
    let mut rng = Rng(4);
    for k in 0..3000 {
        let scale = [PI - 1e-9, 1e-8, 2.0][k % 3];
        let w = Vector3::new(rng.range(-1., 1.), rng.range(-1., 1.), rng.range(-1., 1.))
            .normalize()
            * rng.range(0.0, scale);
        let x = Vector6::new(
            rng.range(-2., 2.),
            rng.range(-2., 2.),
            rng.range(-2., 2.),
            w.x,
            w.y,
            w.z,
        );
        let t = exp_se3(&x);
        assert!(check_rigid("T", &t).is_ok());
        let back = log_se3(&t);
        assert!((back - x).norm() < 1e-8, "{x:?} -> {back:?}");
        assert!(
            (exp_se3(&back) - t).abs().max() < 1e-12,
            "{k} {x:?} {:e}",
            (exp_se3(&back) - t).abs().max()
        );
        assert!(
            (t * transform_inverse(&t) - Matrix4::identity())
                .abs()
                .max()
                < 1e-14
        );
        // the screw axis of exp(x) is the twist's axis
        if w.norm() > 1e-6 {
            let s = screw_from_transform(&t).unwrap();
            assert!((s.axis - w.normalize()).norm() < 1e-8);
            let q = transform_point(&t, &s.point);
            assert!((q - s.point - s.axis * s.translation).norm() < 1e-9);
        }
    }
}

fn random_chain(rng: &mut Rng, convention: Convention) -> Robot {
    let n = 2 + (rng.next() * 6.0) as usize;
    let links = (0..n)
        .map(|_| {
            let (a, alpha, d, theta) = (
                rng.range(-0.5, 0.5),
                rng.range(-PI, PI),
                rng.range(-0.5, 0.5),
                rng.range(-PI, PI),
            );
            if rng.next() < 0.25 {
                Link::prismatic(a, alpha, d, theta).with_qlim(0.0, 0.5)
            } else {
                Link::revolute(a, alpha, d, theta)
            }
        })
        .collect();
    let base = exp_se3(&Vector6::new(
        rng.range(-1., 1.),
        rng.range(-1., 1.),
        rng.range(-1., 1.),
        rng.range(-1., 1.),
        rng.range(-1., 1.),
        rng.range(-1., 1.),
    ));
    let tool = exp_se3(&Vector6::new(
        rng.range(-1., 1.),
        rng.range(-1., 1.),
        rng.range(-1., 1.),
        rng.range(-1., 1.),
        rng.range(-1., 1.),
        rng.range(-1., 1.),
    ));
    Robot::new("random", convention, links, base, tool).unwrap()
}

#[test]
fn dh_conversion_keeps_fkine_for_random_chains_and_q() {
    let mut rng = Rng(5);
    for k in 0..300 {
        let conv = if k % 2 == 0 {
            Convention::Standard
        } else {
            Convention::Modified
        };
        let r = random_chain(&mut rng, conv);
        let other = r.converted(if conv == Convention::Standard {
            Convention::Modified
        } else {
            Convention::Standard
        });
        for _ in 0..10 {
            let q: Vec<f64> = (0..r.dof()).map(|_| rng.range(-3.0, 3.0)).collect();
            assert!(
                (other.fkine(&q).unwrap() - r.fkine(&q).unwrap())
                    .abs()
                    .max()
                    < 1e-12
            );
        }
    }
}

#[test]
fn jacobian_matches_finite_differences_of_fkine() {
    // an independent check of the geometric Jacobian: d(position)/dq and the rotation's derivative
    let mut rng = Rng(6);
    for k in 0..200 {
        let r = random_chain(
            &mut rng,
            if k % 2 == 0 {
                Convention::Standard
            } else {
                Convention::Modified
            },
        );
        let q: Vec<f64> = (0..r.dof()).map(|_| rng.range(-2.0, 2.0)).collect();
        let j = r.jacob0(&q).unwrap();
        let t0 = r.fkine(&q).unwrap();
        let h = 1e-6;
        for i in 0..r.dof() {
            let mut qp = q.clone();
            let mut qm = q.clone();
            qp[i] += h;
            qm[i] -= h;
            let (tp, tm) = (r.fkine(&qp).unwrap(), r.fkine(&qm).unwrap());
            let dp = (tp.fixed_view::<3, 1>(0, 3) - tm.fixed_view::<3, 1>(0, 3)) / (2.0 * h);
            // angular velocity from dR/dq R^T (skew-symmetric)
            let dr = (tp.fixed_view::<3, 3>(0, 0) - tm.fixed_view::<3, 3>(0, 0)) / (2.0 * h);
            let w = unskew(&(dr * t0.fixed_view::<3, 3>(0, 0).transpose()));
            for row in 0..3 {
                assert!((j[(row, i)] - dp[row]).abs() < 1e-7, "v {k} {i}");
                assert!((j[(row + 3, i)] - w[row]).abs() < 1e-7, "w {k} {i}");
            }
        }
    }
}
