//! Inverse kinematics, checked against forward kinematics of the returned q (an independent
//! recomputation), against the generating q, and against roboticstoolbox-python.

use armature::chain::presets::{preset, preset_names};
use armature::chain::{Convention, Joint, Link, Robot};
use armature::ik::{ClosedForm, IkMethod, IkOptions, IkPrepared, Reach};
use nalgebra::Matrix4;
use std::f64::consts::{PI, TAU};

mod common;
use common::Rng;

fn pose_diff(a: &Matrix4<f64>, b: &Matrix4<f64>) -> f64 {
    (a - b).abs().max()
}

/// Same joint values, revolute ones modulo 2 pi.
fn same_q(r: &Robot, a: &[f64], b: &[f64], tol: f64) -> bool {
    a.iter().zip(b).zip(&r.links).all(|((x, y), l)| {
        let d = x - y;
        match l.joint {
            Joint::Revolute => (d - TAU * (d / TAU).round()).abs() < tol,
            Joint::Prismatic => d.abs() < tol,
        }
    })
}

/// The KUKA KR5 as roboticstoolbox-python 1.5 models it (models.DH.KR5), standard DH.
fn kr5() -> Robot {
    let d = PI / 180.0;
    let h = PI / 2.0;
    let links = vec![
        Link::revolute(0.18, -h, 0.4, 0.0).with_qlim(-155.0 * d, 155.0 * d),
        Link::revolute(0.6, 0.0, 0.0, 0.0).with_qlim(-180.0 * d, 65.0 * d),
        Link::revolute(0.12, h, 0.0, 0.0).with_qlim(-15.0 * d, 158.0 * d),
        Link::revolute(0.0, -h, -0.62, 0.0).with_qlim(-350.0 * d, 350.0 * d),
        Link::revolute(0.0, h, 0.0, 0.0).with_qlim(-130.0 * d, 130.0 * d),
        Link::revolute(0.0, PI, -0.115, 0.0).with_qlim(-350.0 * d, 350.0 * d),
    ];
    Robot::new(
        "KR5",
        Convention::Standard,
        links,
        Matrix4::identity(),
        Matrix4::identity(),
    )
    .unwrap()
}

/// A Puma with a base and a tool, to check that both are accounted for.
fn puma_with_base_and_tool() -> Robot {
    use armature::transform::{rot_x4, rot_z4, trans};
    let p = preset("puma560").unwrap();
    Robot::new(
        "puma+",
        p.convention,
        p.links.clone(),
        trans(0.3, -0.2, 0.1) * rot_z4(0.7),
        trans(0.0, 0.02, 0.15) * rot_x4(0.3),
    )
    .unwrap()
}

fn closed_form_robots() -> Vec<Robot> {
    let mut v: Vec<Robot> = [
        "puma560",
        "puma560_modified",
        "ur5",
        "irb140",
        "stanford",
        "cobra600",
        "planar2",
        "planar3",
        "rrp",
    ]
    .iter()
    .map(|n| preset(n).unwrap())
    .collect();
    v.push(kr5());
    v.push(puma_with_base_and_tool());
    // the same arms re-expressed in the other DH convention are recognised as well
    v.push(preset("ur5").unwrap().converted(Convention::Modified));
    v.push(preset("irb140").unwrap().converted(Convention::Modified));
    v.push(preset("stanford").unwrap().converted(Convention::Modified));
    v
}

#[test]
fn a_solution_set_holds_what_solve_gives_in_the_same_order() {
    // the allocation-light form (ClosedForm::solve_set, what ikineAll reads from JS) against the
    // owned solutions, with and without the current q (sorted by distance to it), and each of
    // its q checked by forward kinematics
    let mut rng = Rng(0x0005_e70f_5017);
    let mut robots = closed_form_robots();
    robots.truncate(5);
    for r in robots {
        let cf = ClosedForm::new(&r).unwrap();
        for k in 0..50 {
            let t = r.fkine(&rng.q(&r)).unwrap();
            let current = rng.q(&r);
            let current = (k % 2 == 0).then_some(current.as_slice());
            let sols = cf.solve(&r, &t, current, None);
            let set = cf.solve_set(&r, &t, current, None);
            assert_eq!(set.count(), sols.len(), "{}", r.name);
            assert_eq!(set.all_q().len(), sols.len() * r.dof());
            for (i, s) in sols.iter().enumerate() {
                assert_eq!(set.q(i), &s.q[..], "{}", r.name);
                assert_eq!(set.branch(i), s.branch);
                assert_eq!(set.within_limits(i), s.within_limits);
                assert_eq!(set.residual(i), s.residual);
                assert!(
                    pose_diff(&r.fkine(set.q(i)).unwrap(), &t) < 1e-9,
                    "{}",
                    r.name
                );
            }
        }
    }
}

#[test]
fn closed_form_every_solution_reaches_the_target_and_the_generating_q_is_among_them() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    for r in closed_form_robots() {
        let mut counts = [0usize; 9];
        for _ in 0..300 {
            let q = rng.q(&r);
            let t = r.fkine(&q).unwrap();
            let sols = r
                .ikine_all(&t, None)
                .unwrap_or_else(|e| panic!("{}: {e}", r.name));
            counts[sols.len().min(8)] += 1;
            for s in &sols {
                let back = r.fkine(&s.q).unwrap();
                if r.links
                    .iter()
                    .filter(|l| l.joint == Joint::Revolute)
                    .count()
                    == 2
                    && r.dof() < 4
                {
                    // a 2R arm (and the RRP arm) controls position only: its orientation follows
                    assert!(
                        (back.fixed_view::<3, 1>(0, 3) - t.fixed_view::<3, 1>(0, 3))
                            .abs()
                            .max()
                            < 1e-9,
                        "{}",
                        r.name
                    );
                } else {
                    assert!(
                        pose_diff(&back, &t) < 1e-9,
                        "{}: {:?} -> {}",
                        r.name,
                        s.q,
                        pose_diff(&back, &t)
                    );
                }
                assert_eq!(s.within_limits, r.within_limits(&s.q, 1e-12), "{}", r.name);
                assert!(!s.branch.is_empty());
            }
            assert!(
                sols.iter().any(|s| same_q(&r, &s.q, &q, 1e-7)),
                "{}: generating q {q:?} not among {:?}",
                r.name,
                sols.iter().map(|s| &s.q).collect::<Vec<_>>()
            );
        }
        let expected_max = if r.dof() == 6 { 8 } else { 2 };
        assert!(
            counts[expected_max] > 0,
            "{}: never found {expected_max} solutions: {counts:?}",
            r.name
        );
    }
}

#[test]
fn the_branch_of_a_configuration_is_the_label_of_its_closed_form_solution() {
    // the numerical solver labels its q by geometry; the closed form labels by construction
    let mut rng = Rng(0x0dd_ba11);
    for r in closed_form_robots() {
        let cf = ClosedForm::new(&r).unwrap();
        for _ in 0..200 {
            let q = rng.q(&r);
            let t = r.fkine(&q).unwrap();
            for s in r.ikine_all(&t, None).unwrap() {
                assert_eq!(cf.branch(&s.q), s.branch, "{} at {:?}", r.name, s.q);
            }
        }
    }
}

#[test]
fn six_joint_arms_give_eight_distinct_labelled_solutions_for_a_generic_pose() {
    for r in [
        preset("puma560").unwrap(),
        preset("ur5").unwrap(),
        kr5(),
        preset("irb140").unwrap(),
    ] {
        let q = [0.3, -0.4, 0.5, 0.6, 0.7, -0.8];
        let t = r.fkine(&q).unwrap();
        let sols = r.ikine_all(&t, Some(&q)).unwrap();
        assert_eq!(sols.len(), 8, "{}", r.name);
        let mut labels: Vec<&str> = sols.iter().map(|s| s.branch.as_str()).collect();
        labels.sort();
        labels.dedup();
        assert_eq!(labels.len(), 8, "{}: {labels:?}", r.name);
        // sorted by distance to q: the generating q comes first
        assert!(same_q(&r, &sols[0].q, &q, 1e-9), "{}", r.name);
    }
}

#[test]
fn puma_solution_of_roboticstoolbox_ikine_a_lun_is_among_ours() {
    // roboticstoolbox-python: Puma560().ikine_a(fkine([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]), "lun")
    let want = [2.1012, 1.1163, 0.3, 0.9528, -1.6505, -0.9860];
    for name in ["puma560", "puma560_modified"] {
        let r = preset(name).unwrap();
        let t = r.fkine(&[0.1, 0.2, 0.3, 0.4, 0.5, 0.6]).unwrap();
        let sols = r.ikine_all(&t, None).unwrap();
        let hit = sols.iter().find(|s| same_q(&r, &s.q, &want, 1e-4));
        let hit = hit.unwrap_or_else(|| panic!("{name}: not found among {sols:?}"));
        assert!(
            hit.branch.starts_with("left arm, elbow up"),
            "{name}: {}",
            hit.branch
        );
    }
}

#[test]
fn arms_without_a_closed_form_are_told_which_condition_failed() {
    let panda = preset("panda").unwrap();
    let e = panda
        .ikine_all(
            &panda.fkine(&[0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.7]).unwrap(),
            None,
        )
        .unwrap_err();
    assert!(e.message.contains("7-joint"), "{e}");
    // a 6R arm with an offset wrist and no parallel axes
    let links = (0..6)
        .map(|i| Link::revolute(0.1 + 0.05 * i as f64, 0.5 + 0.2 * i as f64, 0.1, 0.0))
        .collect();
    let r = Robot::new(
        "skew",
        Convention::Standard,
        links,
        Matrix4::identity(),
        Matrix4::identity(),
    )
    .unwrap();
    // fits no family, so the general 6R elimination solves it (tests/ik_general.rs); the lean
    // build leaves that out and says so
    if cfg!(feature = "extras") {
        let sols = r.ikine_all(&r.fkine(&[0.0; 6]).unwrap(), None).unwrap();
        // q = 0 is a singular configuration of this arm (two solutions meet there, a double
        // root), where the pose fixes q only to about the square root of the rounding error
        assert!(sols.iter().any(|s| s.q.iter().all(|v| v.abs() < 1e-7)));
    } else {
        let e = r.ikine_all(&r.fkine(&[0.0; 6]).unwrap(), None).unwrap_err();
        assert!(e.message.contains("in the full build"), "{e}");
    }
    // with a slider in the middle it fits nothing: the error names each family's failed condition
    let mut links: Vec<Link> = (0..6)
        .map(|i| Link::revolute(0.1 + 0.05 * i as f64, 0.5 + 0.2 * i as f64, 0.1, 0.0))
        .collect();
    links[2] = Link::prismatic(0.2, 0.7, 0.0, 0.3);
    let r = Robot::new(
        "skew with a slider",
        Convention::Standard,
        links,
        Matrix4::identity(),
        Matrix4::identity(),
    )
    .unwrap();
    let e = r.ikine_all(&r.fkine(&[0.0; 6]).unwrap(), None).unwrap_err();
    assert!(
        e.message.contains("axes 4 and 5 do not intersect")
            && e.message.contains("general 6R: joint 3 is prismatic"),
        "{e}"
    );
}

#[test]
fn closed_form_at_singular_configurations_still_reproduces_the_target() {
    // qz: the Puma's wrist is singular (q5 = 0, axes 4 and 6 in line); qr: also the elbow
    let r = preset("puma560").unwrap();
    for name in ["qz", "qr", "qn", "qs"] {
        let q = r.configuration(name).unwrap().to_vec();
        let t = r.fkine(&q).unwrap();
        let sols = r.ikine_all(&t, Some(&q)).unwrap();
        assert!(!sols.is_empty(), "{name}");
        for s in &sols {
            assert!(s.q.iter().all(|v| v.is_finite()));
            assert!(
                pose_diff(&r.fkine(&s.q).unwrap(), &t) < 1e-9,
                "{name}: {:?}",
                s.q
            );
        }
    }
    let ur = preset("ur5").unwrap();
    let t = ur.fkine(&[0.0; 6]).unwrap();
    for s in ur.ikine_all(&t, None).unwrap() {
        assert!(pose_diff(&ur.fkine(&s.q).unwrap(), &t) < 1e-9);
    }
}

#[test]
fn closed_form_out_of_reach_is_empty_not_an_error() {
    let r = preset("puma560").unwrap();
    let mut t = r.fkine(&[0.0; 6]).unwrap();
    t[(0, 3)] = 3.0;
    assert!(r.ikine_all(&t, None).unwrap().is_empty());
    let p2 = preset("planar2").unwrap();
    let mut t = p2.fkine(&[0.0, 0.0]).unwrap();
    t[(0, 3)] = 2.5; // |kappa| > 1
    assert!(p2.ikine_all(&t, None).unwrap().is_empty());
}

#[test]
fn closed_form_keeps_revolute_ranges_wider_than_a_turn() {
    // UR5 joints range over +-2 pi: a solution is turned to lie nearest the given current q
    let r = preset("ur5").unwrap();
    let q = [4.0, -1.0, 1.2, -5.0, 1.1, 5.5];
    let t = r.fkine(&q).unwrap();
    let sols = r.ikine_all(&t, Some(&q)).unwrap();
    assert!(
        sols[0].q.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9),
        "{:?}",
        sols[0].q
    );
}

fn success_rate(r: &Robot, method: IkMethod, count: usize, seed: u64) -> (usize, usize) {
    let mut rng = Rng(seed);
    let mut solved = 0;
    for _ in 0..count {
        let q = rng.q(r);
        let t = r.fkine(&q).unwrap();
        let rep = r
            .ikine(
                &t,
                &IkOptions {
                    method,
                    ..Default::default()
                },
            )
            .unwrap();
        let back = r.fkine(&rep.q).unwrap();
        let err = pose_diff(&back, &t);
        let within = r.within_limits(&rep.q, 1e-12);
        assert!(
            rep.q.iter().all(|v| v.is_finite())
                && rep.residual.position.is_finite()
                && rep.residual.orientation.is_finite()
        );
        if rep.success {
            // no false success: independently recomputed
            assert!(
                err < 1e-9 && within,
                "{} {:?}: claimed success with error {err}, within {within}",
                r.name,
                method
            );
            solved += 1;
        } else {
            assert!(!rep.reason.is_empty());
        }
    }
    (solved, count)
}

#[test]
fn levenberg_marquardt_solves_at_least_995_per_mille_of_random_reachable_targets_on_every_6_and_7_joint_preset(
) {
    for name in preset_names() {
        let r = preset(name).unwrap();
        if r.dof() < 6 {
            continue;
        }
        let (solved, count) = success_rate(&r, IkMethod::Lm, 1000, 0xfeed_beef_0000_0001);
        assert!(solved * 1000 >= 995 * count, "{name}: {solved}/{count}");
        eprintln!("lm {name}: {solved}/{count}");
    }
}

#[test]
fn the_final_run_from_the_best_attempt_reaches_targets_that_every_attempt_stopped_short_of() {
    // random targets within limits (found among 20 000 per arm, with the damping factors of
    // numeric.rs): every one of the 101 attempts stopped at its cap still short of the target, so
    // the solve used to give up; the final run continues the best of them
    let cases = [
        (
            "irb140",
            vec![
                -0.8669225612853109,
                0.6420339833226822,
                0.5839817841854069,
                -1.340486294570803,
                0.4681067660590834,
                -2.833302229361494,
            ],
        ),
        (
            "panda",
            vec![
                0.2882836376413853,
                -0.9476261230407841,
                -0.014671236697164414,
                -0.48436615867567845,
                -0.21117696137837472,
                2.532424551875471,
                0.48137516112930134,
            ],
        ),
    ];
    for (name, q) in cases {
        let r = preset(name).unwrap();
        let t = r.fkine(&q).unwrap();
        let rep = r.ikine(&t, &IkOptions::default()).unwrap();
        // success after all 100 restarts: the final run found it (checked independently)
        assert!(rep.success, "{name}: {}", rep.reason);
        assert_eq!(rep.restarts, 100, "{name}");
        assert!(pose_diff(&r.fkine(&rep.q).unwrap(), &t) < 1e-9, "{name}");
        assert!(r.within_limits(&rep.q, 1e-12), "{name}");
        // a cap given is a hard one: no final run, as before
        let capped = r
            .ikine(
                &t,
                &IkOptions {
                    max_iterations: Some(14),
                    ..IkOptions::default()
                },
            )
            .unwrap();
        assert!(
            capped.iterations <= 101 * 14,
            "{name}: {}",
            capped.iterations
        );
    }
}

#[test]
fn newton_raphson_solves_random_targets_and_never_claims_false_success() {
    for name in ["puma560", "ur5", "panda"] {
        let r = preset(name).unwrap();
        let (solved, count) = success_rate(&r, IkMethod::Nr, 300, 7);
        assert!(solved * 1000 >= 995 * count, "{name}: {solved}/{count}");
        eprintln!("nr {name}: {solved}/{count}");
    }
}

#[test]
fn first_order_methods_never_claim_false_success() {
    for name in ["puma560", "planar3"] {
        let r = preset(name).unwrap();
        for m in [IkMethod::Jt, IkMethod::Ccd] {
            let (solved, count) = success_rate(&r, m, 20, 11);
            eprintln!("{m:?} {name}: {solved}/{count}");
        }
    }
    // ccd on a planar arm, x, y, phi: it converges linearly, so ask for 1e-7
    let r = preset("planar3").unwrap();
    let t = r.fkine(&[0.3, 0.5, -0.4]).unwrap();
    let rep = r
        .ikine(
            &t,
            &IkOptions {
                method: IkMethod::Ccd,
                mask: [1.0, 1.0, 0.0, 0.0, 0.0, 1.0],
                tolerance: 1e-7,
                ..Default::default()
            },
        )
        .unwrap();
    assert!(rep.success, "{}", rep.reason);
    assert!(pose_diff(&r.fkine(&rep.q).unwrap(), &t) < 1e-6);
}

#[test]
fn unreachable_target_fails_with_a_reason_that_gives_the_distances() {
    let r = preset("puma560").unwrap();
    let mut t = r.fkine(&[0.0; 6]).unwrap();
    t[(0, 3)] = 3.2;
    let rep = r.ikine(&t, &IkOptions::default()).unwrap();
    assert!(!rep.success);
    assert!(
        rep.reason.contains("from the shoulder") && rep.reason.contains("reach"),
        "{}",
        rep.reason
    );
    // a torso lift as joint 1 (as the TIAGo's and the PR2's): the distance is across its axis,
    // and the reason does not call it a shoulder
    let lift = Robot::new(
        "lift and arm",
        Convention::Standard,
        vec![
            Link::prismatic(0.0, 0.0, 0.0, 0.0).with_qlim(0.0, 0.35),
            Link::revolute(0.4, 0.0, 0.0, 0.0).with_qlim(-2.0, 2.0),
            Link::revolute(0.3, 0.0, 0.0, 0.0).with_qlim(-2.0, 2.0),
        ],
        Matrix4::identity(),
        Matrix4::identity(),
    )
    .unwrap();
    let mut far = lift.fkine(&[0.1, 0.2, 0.3]).unwrap();
    far[(0, 3)] = 2.0;
    let rep = lift
        .ikine(
            &far,
            &IkOptions {
                mask: [1.0, 1.0, 1.0, 0.0, 0.0, 0.0],
                ..Default::default()
            },
        )
        .unwrap();
    assert!(
        !rep.success
            && rep.reason.contains("from joint 1's sliding axis")
            && !rep.reason.contains("shoulder"),
        "{}",
        rep.reason
    );
    // inside the bounding sphere but still out of reach: an honest failure after the search
    let mut t = r.fkine(&[0.0; 6]).unwrap();
    t[(0, 3)] = 0.95;
    t[(2, 3)] = 0.67;
    let rep = r
        .ikine(
            &t,
            &IkOptions {
                max_restarts: 10,
                ..Default::default()
            },
        )
        .unwrap();
    assert!(!rep.success && rep.restarts == 10, "{}", rep.reason);
    assert!(rep.residual.position > 1e-3);
}

#[test]
fn the_time_budget_stops_new_attempts() {
    // a target inside the bounding sphere that the arm cannot reach: every attempt fails
    let r = preset("puma560").unwrap();
    let mut t = r.fkine(&[0.0; 6]).unwrap();
    t[(0, 3)] = 0.95;
    t[(2, 3)] = 0.67;
    let rep = r
        .ikine(
            &t,
            &IkOptions {
                time_budget_ms: Some(1e-6),
                ..Default::default()
            },
        )
        .unwrap();
    assert!(!rep.success && rep.restarts == 0, "{}", rep.reason);
    assert!(rep.reason.contains("time budget"), "{}", rep.reason);
    let rep = r
        .ikine(
            &t,
            &IkOptions {
                max_iterations: Some(3),
                max_restarts: 2,
                ..Default::default()
            },
        )
        .unwrap();
    assert!(
        rep.iterations <= 9 && rep.restarts == 2,
        "{} iterations",
        rep.iterations
    );
}

#[test]
fn target_needing_a_joint_beyond_its_limit_fails_honestly() {
    // a planar 2R arm whose elbow may only bend one way: the elbow-down target needs the other
    let mut r = preset("planar2").unwrap();
    r = Robot::new(
        "2R limited",
        r.convention,
        vec![
            r.links[0].clone().with_qlim(-PI, PI),
            r.links[1].clone().with_qlim(0.0, 2.5),
        ],
        r.base,
        r.tool,
    )
    .unwrap();
    let t = r.fkine(&[0.2, -0.9]).unwrap(); // elbow at -0.9 is outside [0, 2.5]
    let rep = r
        .ikine(
            &t,
            &IkOptions {
                mask: [1.0, 1.0, 0.0, 0.0, 0.0, 1.0],
                ..Default::default()
            },
        )
        .unwrap();
    assert!(!rep.success, "{:?}", rep);
    assert!(
        rep.reason.contains("beyond") || rep.reason.contains("did not reach"),
        "{}",
        rep.reason
    );
    // position only, the other elbow branch is within limits and is found
    let rep = r
        .ikine(
            &t,
            &IkOptions {
                mask: [1.0, 1.0, 0.0, 0.0, 0.0, 0.0],
                ..Default::default()
            },
        )
        .unwrap();
    assert!(rep.success && rep.q[1] >= 0.0, "{}", rep.reason);
}

#[test]
fn singular_seeds_are_damped_never_nan() {
    let r = preset("puma560").unwrap();
    let t = r.fkine(&[0.1, 0.2, 0.3, 0.4, 0.5, 0.6]).unwrap();
    for seed in ["qr", "qz"] {
        let q0 = r.configuration(seed).unwrap().to_vec();
        for m in [IkMethod::Lm, IkMethod::Nr, IkMethod::Jt, IkMethod::Ccd] {
            let rep = r
                .ikine(
                    &t,
                    &IkOptions {
                        method: m,
                        q0: Some(q0.clone()),
                        max_restarts: 5,
                        ..Default::default()
                    },
                )
                .unwrap();
            assert!(rep.q.iter().all(|v| v.is_finite()), "{seed} {m:?}");
            if rep.success {
                assert!(pose_diff(&r.fkine(&rep.q).unwrap(), &t) < 1e-9);
            }
            if m == IkMethod::Lm || m == IkMethod::Nr {
                assert!(rep.success, "{seed} {m:?}: {}", rep.reason);
            }
        }
        // the target is the singular pose itself
        let ts = r.fkine(&q0).unwrap();
        let rep = r
            .ikine(
                &ts,
                &IkOptions {
                    q0: Some(q0.clone()),
                    ..Default::default()
                },
            )
            .unwrap();
        assert!(rep.success && pose_diff(&r.fkine(&rep.q).unwrap(), &ts) < 1e-9);
    }
}

#[test]
fn fewer_than_six_joints_with_a_full_pose_target_fail_unless_masked() {
    let r = preset("planar3").unwrap();
    let mut t = r.fkine(&[0.3, 0.5, -0.4]).unwrap();
    // tilt the target out of the arm's plane
    t *= armature::transform::rot_x4(0.3);
    let rep = r
        .ikine(
            &t,
            &IkOptions {
                max_restarts: 3,
                ..Default::default()
            },
        )
        .unwrap();
    assert!(!rep.success);
    assert!(rep.reason.contains("mask"), "{}", rep.reason);
    // a two-joint arm asked for a position (3 components) out of its plane: the advice names a
    // mask it can meet (two components), not the position-only one it was given
    let two = preset("planar2").unwrap();
    let mut p = two.fkine(&[0.4, 0.9]).unwrap();
    p[(2, 3)] += 0.1;
    let rep = two
        .ikine(
            &p,
            &IkOptions {
                mask: [1.0, 1.0, 1.0, 0.0, 0.0, 0.0],
                max_restarts: 3,
                ..Default::default()
            },
        )
        .unwrap();
    assert!(!rep.success);
    assert!(
        rep.reason.contains("at most 2, e.g. [1, 1, 0, 0, 0, 0]")
            && !rep.reason.contains("[1, 1, 1"),
        "{}",
        rep.reason
    );
    let rep = r
        .ikine(
            &t,
            &IkOptions {
                mask: [1.0, 1.0, 0.0, 0.0, 0.0, 1.0],
                ..Default::default()
            },
        )
        .unwrap();
    assert!(rep.success, "{}", rep.reason);
    let back = r.fkine(&rep.q).unwrap();
    assert!((back[(0, 3)] - t[(0, 3)]).abs() < 1e-9 && (back[(1, 3)] - t[(1, 3)]).abs() < 1e-9);
    // planar 3R full pose in closed form: two elbow branches
    let t = r.fkine(&[0.3, 0.5, -0.4]).unwrap();
    let sols = r.ikine_all(&t, None).unwrap();
    assert_eq!(sols.len(), 2);
    assert!(
        sols.iter().any(|s| s.branch == "elbow up")
            && sols.iter().any(|s| s.branch == "elbow down")
    );
}

#[test]
fn prismatic_and_wide_range_joints_keep_their_true_values() {
    // Stanford's slider ranges over [0.30, 1.27] m and must never be wrapped
    let r = preset("stanford").unwrap();
    let q = [0.2, -0.5, 1.1, 0.3, 0.4, -0.2];
    let t = r.fkine(&q).unwrap();
    let rep = r
        .ikine(
            &t,
            &IkOptions {
                q0: Some(vec![0.0, 0.0, 0.8, 0.0, 0.1, 0.0]),
                ..Default::default()
            },
        )
        .unwrap();
    assert!(rep.success, "{}", rep.reason);
    assert!(rep.q[2] > 0.3 && pose_diff(&r.fkine(&rep.q).unwrap(), &t) < 1e-9);
    // an unlimited revolute joint started near 10 rad stays near 10 rad
    let links = vec![
        Link::revolute(1.0, 0.0, 0.0, 0.0),
        Link::revolute(1.0, 0.0, 0.0, 0.0),
    ];
    let r = Robot::new(
        "free 2R",
        Convention::Standard,
        links,
        Matrix4::identity(),
        Matrix4::identity(),
    )
    .unwrap();
    let q = [10.0, 0.7];
    let t = r.fkine(&q).unwrap();
    let rep = r
        .ikine(
            &t,
            &IkOptions {
                q0: Some(vec![10.1, 0.6]),
                mask: [1.0, 1.0, 0.0, 0.0, 0.0, 0.0],
                ..Default::default()
            },
        )
        .unwrap();
    assert!(rep.success && (rep.q[0] - 10.0).abs() < 1e-6, "{:?}", rep.q);
}

#[test]
fn a_heavily_weighted_joint_moves_less_on_a_redundant_arm() {
    let r = preset("panda").unwrap();
    let q0 = vec![0.1, -0.3, 0.2, -2.2, 0.1, 2.0, 0.7];
    let mut q1 = q0.clone();
    q1[0] += 0.15;
    q1[3] += 0.1;
    let t = r.fkine(&q1).unwrap();
    let free = r
        .ikine(
            &t,
            &IkOptions {
                q0: Some(q0.clone()),
                ..Default::default()
            },
        )
        .unwrap();
    let held = r
        .ikine(
            &t,
            &IkOptions {
                q0: Some(q0.clone()),
                weights: Some(vec![100.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]),
                ..Default::default()
            },
        )
        .unwrap();
    assert!(free.success && held.success && held.restarts == 0);
    assert!(pose_diff(&r.fkine(&held.q).unwrap(), &t) < 1e-9);
    assert!(
        (held.q[0] - q0[0]).abs() < (free.q[0] - q0[0]).abs(),
        "joint 1 moved {} weighted, {} unweighted",
        held.q[0] - q0[0],
        free.q[0] - q0[0]
    );
}

#[test]
fn options_are_validated_with_their_names() {
    let r = preset("puma560").unwrap();
    let t = r.fkine(&[0.0; 6]).unwrap();
    let bad = |o: IkOptions| r.ikine(&t, &o).unwrap_err().arg;
    assert_eq!(
        bad(IkOptions {
            tolerance: -1.0,
            ..Default::default()
        }),
        "options.tolerance"
    );
    assert_eq!(
        bad(IkOptions {
            q0: Some(vec![0.0; 5]),
            ..Default::default()
        }),
        "options.q0"
    );
    assert_eq!(
        bad(IkOptions {
            mask: [0.0; 6],
            ..Default::default()
        }),
        "options.mask"
    );
    assert_eq!(
        bad(IkOptions {
            weights: Some(vec![1.0, 1.0, 1.0, 1.0, 1.0, 0.0]),
            ..Default::default()
        }),
        "options.weights"
    );
    assert_eq!(
        bad(IkOptions {
            time_budget_ms: Some(f64::NAN),
            ..Default::default()
        }),
        "options.timeBudgetMs"
    );
    assert_eq!(IkMethod::parse("bfgs").unwrap_err().arg, "options.method");
    let mut nan = t;
    nan[(0, 3)] = f64::NAN;
    assert_eq!(r.ikine(&nan, &IkOptions::default()).unwrap_err().arg, "T");
}

#[test]
fn seeded_restarts_are_reproducible_and_the_branch_is_reported() {
    let r = preset("puma560").unwrap();
    let t = r.fkine(&[0.4, 0.9, -2.0, 0.3, 1.0, 0.2]).unwrap();
    let o = IkOptions {
        seed: 42,
        ..Default::default()
    };
    let a = r.ikine(&t, &o).unwrap();
    let b = r.ikine(&t, &o).unwrap();
    assert_eq!(a, b);
    assert!(a.success);
    let branch = a.branch.clone().expect("puma has a closed form");
    let sols = r.ikine_all(&t, Some(&a.q)).unwrap();
    assert!(same_q(&r, &sols[0].q, &a.q, 1e-7) && sols[0].branch == branch);
    // with the closed form recognised beforehand (as the JS Robot keeps it), the same report;
    // without one, no branch
    let cf = ClosedForm::new(&r).unwrap();
    let reach = Reach::of(&r);
    let prepared = IkPrepared {
        closed_form: Some(&cf),
        reach: &reach,
    };
    assert_eq!(r.ikine_by(&prepared, &t, &o).unwrap(), a);
    let unlabelled = r
        .ikine_by(
            &IkPrepared {
                closed_form: None,
                ..prepared
            },
            &t,
            &o,
        )
        .unwrap();
    assert_eq!(unlabelled.branch, None);
    assert_eq!(unlabelled.q, a.q);
}

// ---------------------------------------------------------------------------------------------
// Closed forms at and near singular configurations: wrist (q5 -> 0), elbow stretched, shoulder
// over the base axis. Targets are made by forward kinematics from a generating q; every returned
// solution is checked by forward kinematics, the generating q must be among them (modulo the
// self-motion at an exact singularity), the count must be the generic one, and the numerical
// solver, started from many random seeds, must find nothing the closed form does not list.

/// Which closed-form family an arm belongs to (decides which joints a singular self-motion
/// leaves fixed).
#[derive(Clone, Copy, PartialEq, Debug)]
enum Family {
    /// Spherical wrist, axes 2 and 3 parallel (Puma 560, IRB 140, KR5): at q5 = 0 the arm
    /// joints 1-3 stay fixed and q4, q6 turn against each other.
    Wrist,
    /// Axes 2, 3, 4 parallel (UR): at q5 = 0 joint 1 stays fixed, the rest move together.
    Ur,
}

/// A joint axis in the world at q: a point and a unit direction. Read from the frames of a
/// standard-DH chain (joint i turns about z of frame i - 1), independently of the solver.
fn axis_at(r: &Robot, q: &[f64], i: usize) -> (nalgebra::Vector3<f64>, nalgebra::Vector3<f64>) {
    assert_eq!(r.convention, Convention::Standard);
    let f = r.fkine_all(q).unwrap()[i];
    (
        nalgebra::Vector3::new(f[(0, 3)], f[(1, 3)], f[(2, 3)]),
        nalgebra::Vector3::new(f[(0, 2)], f[(1, 2)], f[(2, 2)]),
    )
}

/// The point of line (p, u) nearest line (r, w) (the lines are not parallel).
fn nearest_point(
    (p, u): (nalgebra::Vector3<f64>, nalgebra::Vector3<f64>),
    (r, w): (nalgebra::Vector3<f64>, nalgebra::Vector3<f64>),
) -> nalgebra::Vector3<f64> {
    let d = p - r;
    let (a, b, c) = (u.dot(&w), u.dot(&d), w.dot(&d));
    let s = (a * c - b) / (1.0 - a * a);
    p + u * s
}

/// The wrist point whose position the arm joints set: the wrist centre (axes 4 and 5 meet) of a
/// spherical wrist, the point where axes 5 and 6 meet on a UR arm.
fn wrist_point(r: &Robot, fam: Family, q: &[f64]) -> nalgebra::Vector3<f64> {
    match fam {
        Family::Wrist => nearest_point(axis_at(r, q, 3), axis_at(r, q, 4)),
        Family::Ur => nearest_point(axis_at(r, q, 4), axis_at(r, q, 5)),
    }
}

/// A root of `f` in [lo, hi] by bisection (f changes sign there), to full precision.
fn bisect(mut lo: f64, mut hi: f64, f: impl Fn(f64) -> f64) -> f64 {
    let flo = f(lo).signum();
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f(mid).signum() == flo {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Roots of `f` over [-pi, pi], by a sign scan and bisection.
fn roots(f: impl Fn(f64) -> f64) -> Vec<f64> {
    let n = 96;
    let x = |k: usize| -PI + TAU * k as f64 / n as f64;
    (0..n)
        .filter(|&k| f(x(k)).signum() != f(x(k + 1)).signum())
        .map(|k| bisect(x(k), x(k + 1), &f))
        .collect()
}

/// q with joint 3 at the stretched elbow: the wrist point, the elbow (axis 3) and axis 2 in line,
/// found as the root of the wrist point's velocity under joint 3 along the line from axis 2 (the
/// in-plane distance from axis 2 is stationary there) with the larger distance.
fn stretch_elbow(r: &Robot, fam: Family, q: &[f64]) -> Vec<f64> {
    let at = |q3: f64| {
        let mut x = q.to_vec();
        x[2] = q3;
        x
    };
    let g = |q3: f64| {
        let x = at(q3);
        let (r2, _) = axis_at(r, &x, 1);
        let (r3, w3) = axis_at(r, &x, 2);
        let p = match fam {
            Family::Wrist => wrist_point(r, fam, &x),
            Family::Ur => axis_at(r, &x, 3).0,
        };
        (p - r2).dot(&w3.cross(&(p - r3)))
    };
    let dist = |q3: f64| {
        let x = at(q3);
        let (r2, w2) = axis_at(r, &x, 1);
        let p = match fam {
            Family::Wrist => wrist_point(r, fam, &x),
            Family::Ur => axis_at(r, &x, 3).0,
        };
        let v = p - r2;
        (v - w2 * w2.dot(&v)).norm()
    };
    let best = roots(g)
        .into_iter()
        .max_by(|a, b| dist(*a).total_cmp(&dist(*b)))
        .expect("the elbow stretches somewhere");
    at(best)
}

/// q with joint 2 turned so that the wrist point lies in the plane of joint 1's axis and joint
/// 2's axis direction (over the base axis when the arm has no offset along axis 2; otherwise
/// where the two shoulder solutions merge), if some q2 does that.
fn shoulder_over_base(r: &Robot, fam: Family, q: &[f64]) -> Option<Vec<f64>> {
    let at = |q2: f64| {
        let mut x = q.to_vec();
        x[1] = q2;
        x
    };
    let s = |q2: f64| {
        let x = at(q2);
        let (r1, w1) = axis_at(r, &x, 0);
        let (_, w2) = axis_at(r, &x, 1);
        (wrist_point(r, fam, &x) - r1).dot(&w1.cross(&w2))
    };
    roots(s).first().map(|&q2| at(q2))
}

/// The distance of the wrist point from joint 1's axis at q.
fn wrist_from_base_axis(r: &Robot, fam: Family, q: &[f64]) -> f64 {
    let (r1, w1) = axis_at(r, q, 0);
    let v = wrist_point(r, fam, q) - r1;
    (v - w1 * w1.dot(&v)).norm()
}

/// Difference of two angles modulo 2 pi, in [0, pi].
fn angle_gap(a: f64, b: f64) -> f64 {
    let d = a - b;
    (d - TAU * (d / TAU).round()).abs()
}

/// True if `b` is the same solution branch as `a` (two solutions of the same pose). Joints that
/// the pose fixes well (the arm joints: 1-3 with a spherical wrist, 1 on a UR arm, and q5) must
/// agree within `tol`; the joints that a wrist self-motion moves (q4, q6 with a spherical wrist;
/// q2, q3, q4, q6 on a UR arm, where axis 6 then lies along axes 2-4) are fixed by the pose only to
/// about `arm / |sin q5|`, `arm` being how well the pose fixes the arm joints (rounding, or the
/// square root of it at a double root), so they must agree within `tol + arm / |sin q5|`: exactly
/// away from the wrist singularity, not at all in it. With the wrist point on joint 1's axis
/// (`free_q1`) joint 1 turns freely and the wrist follows: only joints 2 and 3 are compared.
fn same_branch(fam: Family, a: &[f64], b: &[f64], tol: f64, arm: f64, free_q1: bool) -> bool {
    let split = tol + arm / a[4].sin().abs().max(b[4].sin().abs());
    let fixed: &[usize] = match (free_q1, fam) {
        (true, _) => &[1, 2],
        (false, Family::Wrist) => &[0, 1, 2, 4],
        (false, Family::Ur) => &[0, 4],
    };
    (0..6).all(|j| {
        let gap = angle_gap(a[j], b[j]);
        if fixed.contains(&j) {
            gap < tol
        } else {
            free_q1 || gap < split
        }
    })
}

/// UR10 as roboticstoolbox-python 1.5 models it (models.DH.UR10), standard DH.
fn ur10() -> Robot {
    let h = PI / 2.0;
    let links = vec![
        Link::revolute(0.0, h, 0.1273, 0.0),
        Link::revolute(-0.612, 0.0, 0.0, 0.0),
        Link::revolute(-0.5723, 0.0, 0.0, 0.0),
        Link::revolute(0.0, h, 0.163941, 0.0),
        Link::revolute(0.0, -h, 0.1157, 0.0),
        Link::revolute(0.0, 0.0, 0.0922, 0.0),
    ];
    Robot::new(
        "UR10",
        Convention::Standard,
        links,
        Matrix4::identity(),
        Matrix4::identity(),
    )
    .unwrap()
}

/// A random arm of a family, standard DH, singular at q5 = 0 by construction (alpha_4 and
/// alpha_5 are each +-pi/2, so at q5 = 0 axis 6 is in line with axis 4), with random offsets,
/// joint offsets (theta, except joint 5's) and a random tool.
fn random_arm(rng: &mut Rng, fam: Family, k: usize) -> Robot {
    use armature::transform::{rot_x4, rot_y4, rot_z4, trans};
    let h = PI / 2.0;
    let mut u = |lo: f64, hi: f64| lo + (hi - lo) * rng.f();
    let sign = |x: f64| if x < 0.5 { -1.0 } else { 1.0 };
    let links = match fam {
        Family::Wrist => vec![
            Link::revolute(u(0.0, 0.15), sign(u(0.0, 1.0)) * h, u(0.2, 0.7), u(-PI, PI)),
            Link::revolute(u(0.25, 0.6), 0.0, u(-0.2, 0.2), u(-PI, PI)),
            Link::revolute(
                u(-0.1, 0.1),
                sign(u(0.0, 1.0)) * h,
                u(-0.2, 0.2),
                u(-PI, PI),
            ),
            Link::revolute(0.0, sign(u(0.0, 1.0)) * h, u(0.25, 0.6), u(-PI, PI)),
            Link::revolute(0.0, sign(u(0.0, 1.0)) * h, 0.0, 0.0),
            Link::revolute(0.0, 0.0, u(0.0, 0.15), u(-PI, PI)),
        ],
        Family::Ur => {
            let s4 = sign(u(0.0, 1.0));
            vec![
                Link::revolute(0.0, sign(u(0.0, 1.0)) * h, u(0.08, 0.2), u(-PI, PI)),
                Link::revolute(-u(0.3, 0.7), 0.0, u(-0.1, 0.1), u(-PI, PI)),
                Link::revolute(-u(0.3, 0.6), 0.0, u(-0.1, 0.1), u(-PI, PI)),
                Link::revolute(0.0, s4 * h, u(0.08, 0.2), u(-PI, PI)),
                Link::revolute(0.0, -s4 * h, u(0.08, 0.15), 0.0),
                Link::revolute(0.0, 0.0, u(0.05, 0.15), u(-PI, PI)),
            ]
        }
    };
    let tool = trans(u(-0.05, 0.05), u(-0.05, 0.05), u(0.0, 0.1))
        * rot_z4(u(-PI, PI))
        * rot_y4(u(-1.0, 1.0))
        * rot_x4(u(-1.0, 1.0));
    Robot::new(
        &format!("random {fam:?} arm {k}"),
        Convention::Standard,
        links,
        Matrix4::identity(),
        tool,
    )
    .unwrap()
}

/// A generating configuration and what is special about it.
struct SingularTarget {
    q: Vec<f64>,
    kind: String,
    /// q5 was set to this (the wrist singularity at 0, or near it) on an arm away from its
    /// elbow and shoulder singularities: then the count must be the generic one.
    q5: Option<f64>,
    /// How well the pose fixes the arm joints (see [`same_branch`]): 1e-13 rad in general, 1e-6
    /// at an elbow or shoulder double root (a few times the square root of the rounding).
    arm: f64,
}

/// Targets at and near the wrist, elbow and shoulder singularities of an arm, from `count`
/// random configurations (every joint in [-pi, pi]).
fn singular_targets(r: &Robot, fam: Family, rng: &mut Rng, count: usize) -> Vec<SingularTarget> {
    let wrist_values = [0.0, 1e-9, -1e-9, 1e-8, -1e-8, 1e-7, -1e-7, 1e-6, -1e-6];
    let mut out = Vec::new();
    let with_q5 = |q: &[f64], v: f64| {
        let mut x = q.to_vec();
        x[4] = v;
        x
    };
    for _ in 0..count {
        let q: Vec<f64> = (0..6).map(|_| -PI + TAU * rng.f()).collect();
        for &v in &wrist_values {
            out.push(SingularTarget {
                q: with_q5(&q, v),
                kind: format!("q5 = {v:e}"),
                q5: Some(v),
                arm: 1e-13,
            });
        }
        let e = stretch_elbow(r, fam, &q);
        for d in [0.0, 1e-8, -1e-8, 1e-6] {
            let mut x = e.clone();
            x[2] += d;
            out.push(SingularTarget {
                q: x,
                kind: format!("elbow stretched {d:e}"),
                q5: None,
                arm: 1e-6,
            });
        }
        for v in [0.0, 1e-8] {
            out.push(SingularTarget {
                q: with_q5(&e, v),
                kind: format!("elbow stretched, q5 = {v:e}"),
                q5: None,
                arm: 1e-6,
            });
        }
        if let Some(s) = shoulder_over_base(r, fam, &q) {
            for d in [0.0, 1e-8] {
                let mut x = s.clone();
                x[1] += d;
                out.push(SingularTarget {
                    q: x,
                    kind: format!("shoulder {d:e}"),
                    q5: None,
                    arm: 1e-6,
                });
            }
            for v in [0.0, 1e-8] {
                out.push(SingularTarget {
                    q: with_q5(&s, v),
                    kind: format!("shoulder, q5 = {v:e}"),
                    q5: None,
                    arm: 1e-6,
                });
            }
        }
    }
    out
}

/// Tallies of the singular-target check, per arm.
#[derive(Default, Debug)]
struct Tally {
    targets: usize,
    bad_pose: usize,
    generating_missing: usize,
    count_short: usize,
    /// At q5 = 0 with the generating q as the reference, the generating q (split included) is
    /// not among the solutions.
    split_not_reference: usize,
    empty: usize,
    /// Targets with no solution when no reference q is given.
    empty_without_reference: usize,
    numeric_unlisted: usize,
    numeric_solved: usize,
    /// Numerical answers where the Jacobian is too near singular for them to fix a branch.
    numeric_undecided: usize,
}

fn check_singular_targets(
    r: &Robot,
    fam: Family,
    rng: &mut Rng,
    count: usize,
    by_kind: &mut std::collections::BTreeMap<String, Tally>,
) -> Tally {
    let mut t = Tally::default();
    let variants = [r.clone(), r.converted(Convention::Modified)];
    for st in singular_targets(r, fam, rng, count) {
        let target = r.fkine(&st.q).unwrap();
        let free_q1 = st.kind.starts_with("shoulder")
            && !st.kind.starts_with("shoulder 1")
            && wrist_from_base_axis(r, fam, &st.q) < 1e-9;
        for (vi, rv) in variants.iter().enumerate() {
            let before = (t.generating_missing, t.count_short, t.empty, t.bad_pose);
            t.targets += 1;
            let sols = rv.ikine_all(&target, Some(&st.q)).unwrap();
            if sols.is_empty() {
                t.empty += 1;
            }
            for s in &sols {
                let e = pose_diff(&r.fkine(&s.q).unwrap(), &target);
                if e.is_nan() || e >= 1e-9 {
                    t.bad_pose += 1;
                    eprintln!(
                        "{} [{}] {}: returned {:?} misses by {e:e}",
                        r.name, vi, st.kind, s.q
                    );
                }
            }
            if !sols
                .iter()
                .any(|s| same_branch(fam, &s.q, &st.q, 1e-6, st.arm, free_q1))
            {
                t.generating_missing += 1;
                if t.generating_missing <= 5 {
                    eprintln!(
                        "{} [{}] {}: generating {:?} not among {:?}",
                        r.name,
                        vi,
                        st.kind,
                        st.q,
                        sols.iter().map(|s| &s.q).collect::<Vec<_>>()
                    );
                }
            }
            // exactly singular: the member of the self-motion picked by the reference (here the
            // generating q) is listed, so it is the generating q itself, in every joint
            if st.q5 == Some(0.0)
                && !sols
                    .iter()
                    .any(|s| (0..6).all(|j| angle_gap(s.q[j], st.q[j]) < 1e-6))
            {
                t.split_not_reference += 1;
                eprintln!(
                    "{} [{}] {}: generating {:?} not among {:?}",
                    r.name,
                    vi,
                    st.kind,
                    st.q,
                    sols.iter().map(|s| &s.q).collect::<Vec<_>>()
                );
            }
            // the generic count: the same arm with q5 moved to a regular 1e-3 (the same wrist
            // point for a spherical wrist, so the same arm solutions with two wrists each)
            if let Some(v) = st.q5.filter(|v| *v != 0.0) {
                let mut g = st.q.clone();
                g[4] = 1e-3_f64.copysign(v);
                let generic = rv.ikine_all(&r.fkine(&g).unwrap(), Some(&g)).unwrap().len();
                if sols.len() < generic {
                    t.count_short += 1;
                    if t.count_short <= 5 {
                        eprintln!(
                            "{} [{}] {}: {} solutions, {generic} at q5 = +-1e-3",
                            r.name,
                            vi,
                            st.kind,
                            sols.len()
                        );
                    }
                }
            }
            let k = by_kind.entry(st.kind.clone()).or_default();
            k.targets += 1;
            k.generating_missing += (t.generating_missing > before.0) as usize;
            k.count_short += (t.count_short > before.1) as usize;
            k.empty += (t.empty > before.2) as usize;
            k.bad_pose += (t.bad_pose > before.3) as usize;
            // without a reference q (the middle of the joint ranges picks the members of a
            // self-motion) the target must still get valid solutions
            let plain = rv.ikine_all(&target, None).unwrap();
            if plain.is_empty() {
                t.empty_without_reference += 1;
                k.empty_without_reference += 1;
            }
            for s in &plain {
                let e = pose_diff(&r.fkine(&s.q).unwrap(), &target);
                if e.is_nan() || e >= 1e-9 {
                    t.bad_pose += 1;
                }
            }
            if vi > 0 {
                continue;
            }
            // the numerical solver from random seeds: whatever it reaches must be listed
            for _ in 0..16 {
                let q0: Vec<f64> = (0..6).map(|_| -PI + TAU * rng.f()).collect();
                let rep = rv
                    .ikine(
                        &target,
                        &IkOptions {
                            q0: Some(q0),
                            max_restarts: 0,
                            ..Default::default()
                        },
                    )
                    .unwrap();
                if !rep.success {
                    continue;
                }
                t.numeric_solved += 1;
                assert!(pose_diff(&r.fkine(&rep.q).unwrap(), &target) < 1e-9);
                // its answer is within its tolerance (1e-10) of the pose, so it pins the joints
                // only to about 1e-10 / sigma_min of the Jacobian there, and less than that near
                // two singularities at once (the residual is then of higher order): within about
                // 1e-4 of a singular configuration that says nothing (a self-motion), elsewhere
                // the branch it found must be listed
                let sigma = rv
                    .jacob0(&rep.q)
                    .unwrap()
                    .singular_values()
                    .iter()
                    .copied()
                    .fold(f64::INFINITY, f64::min);
                if !sols.is_empty() && sigma < 1e-4 {
                    t.numeric_undecided += 1;
                    continue;
                }
                let tol = 1e-6 + 1e-9 / sigma;
                if !sols
                    .iter()
                    .any(|s| (0..6).all(|j| angle_gap(s.q[j], rep.q[j]) < tol))
                {
                    t.numeric_unlisted += 1;
                    if t.numeric_unlisted <= 5 {
                        eprintln!(
                            "{} {}: numerical {:?} (residual {:?}, sigma_min {sigma:e}, generating {:?}) not among {:?}",
                            r.name,
                            st.kind,
                            rep.q,
                            rep.residual,
                            st.q,
                            sols.iter().map(|s| &s.q).collect::<Vec<_>>()
                        );
                    }
                }
            }
        }
    }
    t
}

#[test]
fn closed_forms_lose_no_branch_at_or_near_wrist_elbow_and_shoulder_singularities() {
    let mut rng = Rng(0x5106_0a11_2026_0001);
    let mut arms: Vec<(Robot, Family)> = vec![
        (preset("puma560").unwrap(), Family::Wrist),
        (preset("irb140").unwrap(), Family::Wrist),
        (kr5(), Family::Wrist),
        (preset("ur5").unwrap(), Family::Ur),
        (ur10(), Family::Ur),
    ];
    for k in 0..3 {
        arms.push((random_arm(&mut rng, Family::Wrist, k), Family::Wrist));
        arms.push((random_arm(&mut rng, Family::Ur, k), Family::Ur));
    }
    let mut failures = Vec::new();
    let mut by_kind = std::collections::BTreeMap::new();
    for (r, fam) in &arms {
        let t = check_singular_targets(r, *fam, &mut rng, 12, &mut by_kind);
        eprintln!("{}: {t:?}", r.name);
        if t.bad_pose
            + t.generating_missing
            + t.count_short
            + t.split_not_reference
            + t.empty
            + t.empty_without_reference
            + t.numeric_unlisted
            > 0
        {
            failures.push(format!("{}: {t:?}", r.name));
        }
        assert!(t.numeric_solved > t.targets / 4, "{}: {t:?}", r.name);
    }
    for (kind, t) in &by_kind {
        eprintln!(
            "{kind:>28}: {} targets, generating q missing {:.1}%, fewer than generic {:.1}%, none {:.1}% (without a reference q {:.1}%)",
            t.targets,
            100.0 * t.generating_missing as f64 / t.targets as f64,
            100.0 * t.count_short as f64 / t.targets as f64,
            100.0 * t.empty as f64 / t.targets as f64,
            100.0 * t.empty_without_reference as f64 / t.targets as f64
        );
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
