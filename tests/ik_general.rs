//! Every solution of general 6R arms (Raghavan & Roth's elimination, `src/ik/general_6r.rs`):
//! random arms in both DH conventions with no special geometry. Each solution is checked by
//! forward kinematics of the returned q (an independent recomputation), the generating q must be
//! among them, and on a subset the count is compared with a dense numerical multi-start.
//! The solver is in the full build ("extras"; the lean package's size budget).
#![cfg(feature = "extras")]

use armature::chain::{Convention, Link, Robot};
use armature::ik::{ClosedForm, IkOptions};
use nalgebra::Matrix4;
use std::f64::consts::PI;

mod common;
use common::{parallel_skew_arm, random_chain, same_angles, special_arms, Rng};

/// Both conventions in every test: standard DH for even-numbered arms, modified for odd.
fn convention(arm: usize) -> Convention {
    if arm % 2 == 0 {
        Convention::Standard
    } else {
        Convention::Modified
    }
}

/// A random 6R arm (see [`random_chain`]).
fn random_arm(rng: &mut Rng, convention: Convention) -> Robot {
    random_chain(rng, 6, convention)
}

/// Checks the solutions of `T = fkine(q)`: at most 16, each reproducing T to 1e-9 by forward
/// kinematics of the returned q. True if the generating q is among them.
fn check(robot: &Robot, q: &[f64], sols: &[armature::ik::IkSolution]) -> bool {
    let t = robot.fkine(q).unwrap();
    assert!(sols.len() <= 16, "{} solutions", sols.len());
    for s in sols {
        let err = (robot.fkine(&s.q).unwrap() - t).abs().max();
        assert!(err < 1e-9, "a solution misses the target by {err:e}");
    }
    sols.iter().any(|s| same_angles(&s.q, q, 1e-7))
}

/// Every solution of `fkine(q)` by `ikine_all` (from q), checked by [`check`], and whether the
/// generating q is among them.
fn solve_at(robot: &Robot, q: &[f64]) -> (Vec<armature::ik::IkSolution>, bool) {
    let sols = robot.ikine_all(&robot.fkine(q).unwrap(), Some(q)).unwrap();
    let generating = check(robot, q, &sols);
    (sols, generating)
}

/// The generating q must be found on at least 99% of the targets.
fn assert_rate(found: usize, total: usize) {
    assert!(
        found * 100 >= total * 99,
        "generating q found on {found} of {total}"
    );
}

/// `arms` random arms from `make` (both conventions, drawn from `Rng(seed)`), each first given
/// to `arm_check` with its index, then 10 random targets each solved by [`solve_at`], whose
/// solutions go to `solutions_check`; the generating q must be found on 99% of the targets.
fn random_arms_get_every_solution(
    seed: u64,
    arms: usize,
    make: fn(&mut Rng, Convention) -> Robot,
    arm_check: impl Fn(usize, &Robot),
    solutions_check: impl Fn(&[armature::ik::IkSolution]),
) {
    let mut rng = Rng(seed);
    let (mut found, mut total) = (0, 0);
    let mut counts = [0usize; 17];
    for arm in 0..arms {
        let robot = make(&mut rng, convention(arm));
        arm_check(arm, &robot);
        for _ in 0..10 {
            let q: Vec<f64> = (0..6).map(|_| rng.range(-PI, PI)).collect();
            let (sols, generating) = solve_at(&robot, &q);
            counts[sols.len()] += 1;
            total += 1;
            found += usize::from(generating);
            solutions_check(&sols);
        }
    }
    eprintln!("found {found} of {total}; solutions per target {counts:?}");
    assert_rate(found, total);
}

#[test]
fn random_general_arms_get_every_solution_and_the_generating_one() {
    random_arms_get_every_solution(
        6,
        120,
        random_arm,
        |_, robot| {
            assert!(matches!(
                ClosedForm::new(robot).unwrap(),
                ClosedForm::General(_)
            ))
        },
        |_| {},
    );
}

#[test]
fn arms_of_special_geometry_without_a_family_get_every_solution() {
    let mut rng = Rng(3);
    for robot in special_arms() {
        // the one with axes 2-4 parallel has a closed form of its own (the others: general 6R)
        let cf = ClosedForm::new(&robot).unwrap();
        if robot.name.starts_with("parallel 2-3-4") {
            assert!(matches!(cf, ClosedForm::ParallelSkewWrist(_)));
        } else {
            assert!(matches!(cf, ClosedForm::General(_)), "{}", robot.name);
        }
        let (mut found, total) = (0, 300);
        for _ in 0..total {
            let q: Vec<f64> = (0..6).map(|_| rng.range(-PI, PI)).collect();
            found += usize::from(solve_at(&robot, &q).1);
        }
        eprintln!("{}: generating q found on {found} of {total}", robot.name);
        assert_rate(found, total);
    }
}

/// Distinct solutions found by the numerical solver from many random seeds.
fn multi_start(robot: &Robot, t: &Matrix4<f64>, seeds: usize, rng: &mut Rng) -> Vec<Vec<f64>> {
    let mut found: Vec<Vec<f64>> = Vec::new();
    for _ in 0..seeds {
        let options = IkOptions {
            q0: Some((0..6).map(|_| rng.range(-PI, PI)).collect()),
            max_restarts: 0,
            tolerance: 1e-12,
            ..IkOptions::default()
        };
        let report = robot.ikine(t, &options).unwrap();
        if report.success && !found.iter().any(|f| same_angles(f, &report.q, 1e-6)) {
            found.push(report.q);
        }
    }
    found
}

/// On 16 targets of 8 arms from `arm` (both conventions), a dense numerical multi-start (300 LM
/// seeds per target) finds no solution outside `ikine_all`'s, and finds at least 90% of them.
fn multi_start_finds_nothing_more(arm_of: fn(&mut Rng, Convention) -> Robot, seed: u64) {
    let mut rng = Rng(seed);
    let (mut numeric_total, mut closed_total) = (0, 0);
    for arm in 0..8 {
        let robot = arm_of(&mut rng, convention(arm));
        for _ in 0..2 {
            let q: Vec<f64> = (0..6).map(|_| rng.range(-PI, PI)).collect();
            let t = robot.fkine(&q).unwrap();
            let sols = robot.ikine_all(&t, None).unwrap();
            let numeric = multi_start(&robot, &t, 300, &mut rng);
            for n in &numeric {
                assert!(
                    sols.iter().any(|s| same_angles(&s.q, n, 1e-6)),
                    "arm {arm}: the multi-start found {n:?}, not among the {} solutions",
                    sols.len()
                );
            }
            numeric_total += numeric.len();
            closed_total += sols.len();
        }
    }
    eprintln!("multi-start: {numeric_total} distinct solutions; closed form: {closed_total}");
    // the multi-start, an independent search, finds nearly all of them too
    assert!(
        numeric_total * 10 >= closed_total * 9,
        "multi-start {numeric_total}, closed form {closed_total}"
    );
}

#[test]
fn a_dense_numerical_multi_start_finds_no_solution_the_elimination_misses() {
    multi_start_finds_nothing_more(random_arm, 60);
}

#[test]
fn arms_with_axes_2_to_4_parallel_and_a_skew_wrist_get_every_solution_from_their_own_closed_form() {
    random_arms_get_every_solution(
        234,
        100,
        parallel_skew_arm,
        |arm, robot| {
            assert!(
                matches!(
                    ClosedForm::new(robot).unwrap(),
                    ClosedForm::ParallelSkewWrist(_)
                ),
                "arm {arm}"
            );
            // a numerical solution is labelled by the family (its closed-form ones are numbered)
            let mut other = Rng(arm as u64 + 1);
            let q: Vec<f64> = (0..6).map(|_| other.range(-PI, PI)).collect();
            let report = robot
                .ikine(&robot.fkine(&q).unwrap(), &IkOptions::default())
                .unwrap();
            assert!(report.success, "arm {arm}: {}", report.reason);
            assert_eq!(report.branch.as_deref(), Some("axes 2-4 parallel"));
        },
        |sols| {
            for s in sols {
                assert!(
                    s.branch.starts_with("axes 2-4 parallel, ")
                        && s.branch.ends_with(&format!(" of {}", sols.len())),
                    "{}",
                    s.branch
                );
            }
        },
    );
}

#[test]
fn the_parallel_axes_closed_form_loses_nothing_at_special_joint_values() {
    // joints 5 and 6 at 0, +-pi and within 1e-9 to 1e-6 of them; joint 1 at +-pi; the elbow
    // stretched (q3 = 0) and folded (q3 = pi)
    let mut rng = Rng(2340);
    let special = [0.0, 1e-9, -1e-8, 1e-7, -1e-6, PI, -PI + 1e-9];
    let (mut found, mut total) = (0, 0);
    for arm in 0..40 {
        let robot = parallel_skew_arm(&mut rng, convention(arm));
        for k in 0..special.len() * 4 {
            let mut q: Vec<f64> = (0..6).map(|_| rng.range(-PI, PI)).collect();
            let v = special[k % special.len()];
            match k / special.len() {
                0 => q[4] = v,
                1 => q[5] = v,
                2 => q[0] = PI - v.abs(),
                _ => q[2] = if v.abs() < 1.0 { v } else { PI },
            }
            total += 1;
            found += usize::from(solve_at(&robot, &q).1);
        }
    }
    eprintln!("found {found} of {total}");
    assert_rate(found, total);
}

#[test]
fn the_parallel_axes_closed_form_finds_every_solution_of_the_general_elimination() {
    let mut rng = Rng(2341);
    let (mut targets, mut solutions, mut eliminated, mut fewer) = (0, 0, 0, 0);
    for arm in 0..40 {
        let robot = parallel_skew_arm(&mut rng, convention(arm));
        let own = ClosedForm::new(&robot).unwrap();
        let general = ClosedForm::general_6r(&robot).unwrap();
        for _ in 0..5 {
            let q: Vec<f64> = (0..6).map(|_| rng.range(-PI, PI)).collect();
            let t = robot.fkine(&q).unwrap();
            let a = own.solve(&robot, &t, None, None);
            let b = general.solve(&robot, &t, None, None);
            // every solution of the elimination is one of the closed form's
            for g in &b {
                assert!(a.iter().any(|s| same_angles(&g.q, &s.q, 1e-7)), "arm {arm}");
            }
            targets += 1;
            solutions += a.len();
            eliminated += b.len();
            fewer += usize::from(b.len() < a.len());
        }
    }
    // the elimination degenerates on these arms (det M vanishes in joint 3) and its rewritten
    // chains lose solutions on some targets; the closed form's extra ones are verified by forward
    // kinematics, and the multi-start test below finds no solution outside them
    eprintln!(
        "{targets} targets: closed form {solutions} solutions, general elimination {eliminated} ({fewer} targets with fewer)"
    );
}

#[test]
fn a_dense_numerical_multi_start_finds_no_solution_the_parallel_axes_closed_form_misses() {
    multi_start_finds_nothing_more(parallel_skew_arm, 432);
}

#[test]
fn prismatic_joints_get_a_clear_error() {
    let mut rng = Rng(8);
    let mut links: Vec<Link> = (0..6)
        .map(|_| {
            Link::revolute(
                rng.range(0.1, 0.4),
                rng.range(-PI, PI),
                rng.range(-0.3, 0.3),
                0.0,
            )
        })
        .collect();
    links[2] = Link::prismatic(0.2, 0.7, 0.0, 0.3);
    let robot = Robot::new(
        "rrprrr",
        Convention::Standard,
        links,
        Matrix4::identity(),
        Matrix4::identity(),
    )
    .unwrap();
    let t = robot.fkine(&[0.1, 0.2, 0.3, 0.4, 0.5, 0.6]).unwrap();
    let e = robot.ikine_all(&t, None).unwrap_err();
    assert!(e.message.contains("joint 3 is prismatic"), "{e}");
}

#[test]
fn any_seven_joint_arm_with_q7_given_gets_every_solution() {
    // a random 7R arm with joint 7 held is a general 6R arm: ikine_all_free solves it
    let mut rng = Rng(77);
    let (mut found, mut total) = (0, 0);
    for arm in 0..20 {
        let robot = random_chain(&mut rng, 7, convention(arm));
        assert_eq!(robot.free_joint().unwrap(), 6);
        for _ in 0..10 {
            let q: Vec<f64> = (0..7).map(|_| rng.range(-PI, PI)).collect();
            let sols = robot
                .ikine_all_free(&robot.fkine(&q).unwrap(), q[6], Some(&q))
                .unwrap();
            for s in &sols {
                assert!(
                    same_angles(&s.q[6..], &q[6..], 1e-12),
                    "q7 is the free value"
                );
            }
            total += 1;
            if check(&robot, &q, &sols) {
                found += 1;
            }
        }
    }
    assert_rate(found, total);
}

#[test]
fn joint_angles_at_plus_or_minus_pi_lose_nothing() {
    // q3 = pi is where a tan(q3/2) elimination has its leading matrix; q4, q5 = +-pi are where the
    // half-angle tangents of the null vector are infinite
    let mut rng = Rng(31);
    let (mut found, mut total) = (0, 0);
    for arm in 0..30 {
        let robot = random_arm(&mut rng, convention(arm));
        for pattern in [[2usize, 3], [3, 4], [2, 4]] {
            let mut q: Vec<f64> = (0..6).map(|_| rng.range(-PI, PI)).collect();
            for &j in &pattern {
                q[j] = if rng.f() < 0.5 { PI } else { -PI };
            }
            total += 1;
            found += usize::from(solve_at(&robot, &q).1);
        }
    }
    assert_rate(found, total);
}

#[test]
fn an_arm_whose_elimination_always_degenerates_gets_numerical_solutions_said_to_be_so() {
    // six parallel axes: a planar 6R arm, whose solutions for a planar pose are not isolated;
    // every rewriting of the chain makes det M vanish
    let links = (0..6)
        .map(|i| Link::revolute(0.3 - 0.03 * i as f64, 0.0, 0.0, 0.0))
        .collect();
    let robot = Robot::new(
        "planar 6R",
        Convention::Standard,
        links,
        Matrix4::identity(),
        Matrix4::identity(),
    )
    .unwrap();
    assert!(matches!(
        ClosedForm::new(&robot).unwrap(),
        ClosedForm::General(_)
    ));
    let q = [0.3, -0.5, 0.8, 0.2, -0.4, 0.6];
    let t = robot.fkine(&q).unwrap();
    let sols = robot.ikine_all(&t, Some(&q)).unwrap();
    assert!(!sols.is_empty(), "a reachable target gets solutions");
    for s in &sols {
        assert!((robot.fkine(&s.q).unwrap() - t).abs().max() < 1e-9);
        assert!(s.branch.contains("numerical"), "{}", s.branch);
    }
    // out of reach (the links sum to 1.35): nothing, and no false solution
    let mut far = t;
    far[(0, 3)] = 3.0;
    assert!(robot.ikine_all(&far, None).unwrap().is_empty());
}
