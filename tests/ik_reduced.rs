//! Closed forms by rewriting the chain: 6R arms whose first three axes meet (solved as their
//! inverse chain) and 7-joint arms with one joint's value given (the Franka Panda, a KUKA iiwa).
//! Every solution is checked by forward kinematics of the returned q (an independent
//! recomputation), and the generating q must be among them.

use armature::chain::presets::preset;
use armature::chain::{Convention, Link, Robot};
use armature::ik::IkSolution;
use nalgebra::Matrix4;
use std::f64::consts::{FRAC_PI_2, PI};

mod common;
use common::{same_angles, Rng};

fn iiwa() -> Robot {
    preset("iiwa14").unwrap()
}

fn check_free(robot: &Robot, targets: usize, seed: u64) -> (usize, usize) {
    let mut rng = Rng(seed);
    let (mut found, mut total) = (0, 0);
    let k = robot.free_joint().unwrap();
    assert_eq!(k, 6, "the free joint is q7");
    for _ in 0..targets {
        let q = rng.q(robot);
        let t = robot.fkine(&q).unwrap();
        let sols = robot.ikine_all_free(&t, q[6], Some(&q)).unwrap();
        assert!(
            !sols.is_empty() && sols.len() <= 8,
            "{} solutions",
            sols.len()
        );
        for s in &sols {
            let err = (robot.fkine(&s.q).unwrap() - t).abs().max();
            assert!(err < 1e-9, "a solution misses the target by {err:e}");
            assert!(
                same_angles(&s.q[6..], &q[6..], 1e-12),
                "q7 is the free value"
            );
        }
        // each solution has its own label (the elbow's bend tells apart the two roots of joint
        // 4, which "above the shoulder-wrist line" did not on these chains)
        let mut labels: Vec<&str> = sols.iter().map(|s| s.branch.as_str()).collect();
        labels.sort();
        labels.dedup();
        assert_eq!(labels.len(), sols.len(), "repeated labels at q {q:?}");
        total += 1;
        if sols.iter().any(|s| same_angles(&s.q, &q, 1e-7)) {
            found += 1;
        }
    }
    (found, total)
}

#[test]
fn panda_with_q7_given_gets_every_solution_and_the_generating_one() {
    let (found, total) = check_free(&preset("panda").unwrap(), 300, 11);
    assert!(
        found * 100 >= total * 99,
        "generating q found on {found} of {total}"
    );
}

#[test]
fn an_srs_arm_with_q7_given_gets_every_solution_and_the_generating_one() {
    let (found, total) = check_free(&iiwa(), 300, 12);
    assert!(
        found * 100 >= total * 99,
        "generating q found on {found} of {total}"
    );
}

/// The labels of an arm solved as its inverse chain say what they are in the arm's own terms: two
/// solutions whose labels differ in the shoulder part only are the spherical shoulder's double
/// cover, (q1 + pi, -q2, q3 + pi) with the other joints the same, read here from the joint values
/// (the page had called the Panda's q1 = 0 and q1 = 180 degrees both "left arm").
#[test]
fn a_spherical_shoulders_double_cover_is_labelled_shoulder_flip() {
    let wrap = |x: f64| (x + PI).rem_euclid(2.0 * PI) - PI;
    for robot in [preset("panda").unwrap(), iiwa()] {
        let mut rng = Rng(31);
        let mut pairs = 0;
        for _ in 0..100 {
            let q = rng.q(&robot);
            let t = robot.fkine(&q).unwrap();
            let sols = robot.ikine_all_free(&t, q[6], Some(&q)).unwrap();
            for a in &sols {
                let parts: Vec<&str> = a.branch.split(", ").collect();
                assert_eq!(parts.len(), 3, "label {}", a.branch);
                assert!(
                    parts[0].starts_with("wrist ")
                        && parts[1].starts_with("elbow ")
                        && parts[2].ends_with("shoulder flip"),
                    "label {}",
                    a.branch
                );
                let other = if parts[2] == "shoulder flip" {
                    "no shoulder flip"
                } else {
                    "shoulder flip"
                };
                let twin = format!("{}, {}, {other}", parts[0], parts[1]);
                let Some(b) = sols.iter().find(|s| s.branch == twin) else {
                    continue;
                };
                pairs += 1;
                assert!(
                    wrap(a.q[0] - b.q[0] - PI).abs() < 1e-6,
                    "{} / {}: q1 {} and {}",
                    a.branch,
                    b.branch,
                    a.q[0],
                    b.q[0]
                );
                assert!(
                    wrap(a.q[1] + b.q[1]).abs() < 1e-6,
                    "q2 {} and {}",
                    a.q[1],
                    b.q[1]
                );
                assert!(
                    wrap(a.q[2] - b.q[2] - PI).abs() < 1e-6,
                    "q3 {} and {}",
                    a.q[2],
                    b.q[2]
                );
                assert!(
                    same_angles(&a.q[3..], &b.q[3..], 1e-6),
                    "joints 4-7 {:?} and {:?}",
                    &a.q[3..],
                    &b.q[3..]
                );
            }
        }
        assert!(pairs > 200, "{}: {pairs} labelled pairs", robot.name);
    }
}

#[test]
fn sweeping_the_free_value_traces_a_continuous_self_motion() {
    for robot in [preset("panda").unwrap(), iiwa()] {
        let q0 = vec![0.3, -0.4, 0.2, -1.6, 0.5, 1.4, 0.2];
        sweep(&robot, &q0, |t, i, previous| {
            let free = q0[6] + 0.4 * i as f64 / 200.0;
            robot.ikine_all_free(t, free, Some(previous)).unwrap()
        });
    }
}

/// Sweeps the self-motion of the pose of `q0` in 200 steps, `solve(T, step, previous q)` giving
/// the solutions at each: the nearest (first) reaches T to 1e-9 and no joint jumps by 0.05 rad
/// or more from the previous step.
fn sweep(
    robot: &Robot,
    q0: &[f64],
    mut solve: impl FnMut(&Matrix4<f64>, usize, &[f64]) -> Vec<IkSolution>,
) {
    let t = robot.fkine(q0).unwrap();
    let mut previous = q0.to_vec();
    for i in 1..=200 {
        let sols = solve(&t, i, &previous);
        // nearest first: the branch that continues the previous configuration
        let s = &sols[0];
        assert!((robot.fkine(&s.q).unwrap() - t).abs().max() < 1e-9);
        let jump =
            s.q.iter()
                .zip(&previous)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
        assert!(jump < 0.05, "{}: step {i} jumps by {jump}", robot.name);
        previous = s.q.clone();
    }
}

#[test]
fn seven_joint_arms_without_a_free_value_are_told_to_give_one() {
    let panda = preset("panda").unwrap();
    let t = panda.fkine(&[0.1; 7]).unwrap();
    let e = panda.ikine_all(&t, None).unwrap_err();
    assert!(e.message.contains("{ free:"), "{e}");
    let e = preset("puma560").unwrap().free_joint().unwrap_err();
    assert_eq!(e.arg, "free");
}

/// A random 6R arm whose first three axes meet in a point (a spherical shoulder) and whose axes
/// 5 and 6 meet: neither a spherical wrist nor three parallel axes, but its inverse chain is.
fn shoulder_arm(rng: &mut Rng) -> Robot {
    let mut r = |lo, hi| rng.range(lo, hi);
    let angle = |x: f64| if x < 0.5 { -FRAC_PI_2 } else { FRAC_PI_2 };
    let links = vec![
        Link::revolute(0.0, angle(r(0., 1.)), r(0.2, 0.5), r(-1., 1.)),
        Link::revolute(0.0, angle(r(0., 1.)), 0.0, r(-1., 1.)),
        Link::revolute(r(0.05, 0.2), r(-2.5, 2.5), r(0.2, 0.5), r(-1., 1.)),
        Link::revolute(r(0.05, 0.2), r(-2.5, 2.5), r(-0.2, 0.2), r(-1., 1.)),
        Link::revolute(0.0, r(-2.5, 2.5), r(0.1, 0.3), r(-1., 1.)),
        Link::revolute(r(0.0, 0.1), r(-1., 1.), r(0.05, 0.2), r(-1., 1.)),
    ];
    Robot::new(
        "shoulder",
        Convention::Standard,
        links,
        Matrix4::identity(),
        Matrix4::identity(),
    )
    .unwrap()
}

#[test]
fn six_r_arms_with_a_spherical_shoulder_are_solved_as_their_inverse_chain() {
    let mut rng = Rng(99);
    let (mut found, mut total) = (0, 0);
    for _ in 0..60 {
        let robot = shoulder_arm(&mut rng);
        assert!(matches!(
            armature::ik::ClosedForm::new(&robot).unwrap(),
            armature::ik::ClosedForm::Reversed(_)
        ));
        for _ in 0..10 {
            let q: Vec<f64> = (0..6).map(|_| rng.range(-PI, PI)).collect();
            let t = robot.fkine(&q).unwrap();
            let sols = robot.ikine_all(&t, Some(&q)).unwrap();
            assert!(sols.len() <= 8);
            for s in &sols {
                assert!((robot.fkine(&s.q).unwrap() - t).abs().max() < 1e-9);
            }
            total += 1;
            if sols.iter().any(|s| same_angles(&s.q, &q, 1e-7)) {
                found += 1;
            }
        }
    }
    assert!(
        found * 100 >= total * 99,
        "generating q found on {found} of {total}"
    );
}

/// The iiwa's arm angle computed here from its frames (S = frame 1's origin, E = frame 3's, W =
/// frame 5's, by its DH table), independently of the solver's geometry: the angle about S->W from
/// the plane of S->W and joint 1's axis (z) to the plane of S->W and the elbow.
fn iiwa_arm_angle(robot: &Robot, q: &[f64]) -> f64 {
    let f = robot.fkine_all(q).unwrap();
    let o = |i: usize| nalgebra::Vector3::new(f[i][(0, 3)], f[i][(1, 3)], f[i][(2, 3)]);
    let (s, e, w) = (o(1), o(3), o(5));
    let u = (w - s).normalize();
    let perp = |v: nalgebra::Vector3<f64>| (v - u * u.dot(&v)).normalize();
    let (r, el) = (perp(nalgebra::Vector3::z()), perp(e - s));
    u.dot(&r.cross(&el)).atan2(r.dot(&el))
}

#[test]
fn an_srs_arm_by_arm_angle_gets_every_solution_and_the_generating_one() {
    let robot = iiwa();
    let mut rng = Rng(2024);
    let (mut found, mut total, mut counts) = (0, 0, 0);
    for _ in 0..400 {
        let q = rng.q(&robot);
        let t = robot.fkine(&q).unwrap();
        let Some(psi) = robot.arm_angle(&q).unwrap() else {
            continue;
        };
        assert!(same_angles(&[psi], &[iiwa_arm_angle(&robot, &q)], 1e-9));
        let sols = robot.ikine_all_arm_angle(&t, psi, Some(&q)).unwrap();
        assert!(sols.len() <= 8);
        for s in &sols {
            assert!((robot.fkine(&s.q).unwrap() - t).abs().max() < 1e-9);
            // every solution has the arm angle asked for
            let a = iiwa_arm_angle(&robot, &s.q);
            assert!(same_angles(&[a], &[psi], 1e-9), "arm angle {a} for {psi}");
        }
        counts += sols.len();
        // each solution has its own label (the elbow's bend tells apart the two roots of joint
        // 4, which "above the shoulder-wrist line" did not on these chains)
        let mut labels: Vec<&str> = sols.iter().map(|s| s.branch.as_str()).collect();
        labels.sort();
        labels.dedup();
        assert_eq!(labels.len(), sols.len(), "repeated labels at q {q:?}");
        total += 1;
        if sols.iter().any(|s| same_angles(&s.q, &q, 1e-7)) {
            found += 1;
        }
    }
    assert!(total > 350);
    assert!(
        found * 100 >= total * 99,
        "generating q found on {found} of {total}"
    );
    assert!(
        counts >= 7 * total,
        "{counts} solutions for {total} targets"
    );
}

#[test]
fn sweeping_the_arm_angle_swings_the_elbow_with_the_tool_kept() {
    let robot = iiwa();
    let q0 = vec![0.3, 0.6, 0.2, -1.2, 0.4, 0.9, 0.2];
    let psi0 = robot.arm_angle(&q0).unwrap().unwrap();
    sweep(&robot, &q0, |t, i, previous| {
        let psi = psi0 + 1.0 * i as f64 / 200.0;
        robot.ikine_all_arm_angle(t, psi, Some(previous)).unwrap()
    });
    // the Panda is not an S-R-S arm: said so
    let e = preset("panda")
        .unwrap()
        .ikine_all_arm_angle(&robot.fkine(&q0).unwrap(), 0.1, None)
        .unwrap_err();
    assert!(e.message.contains("not an S-R-S arm"), "{e}");
}
