//! Inverse kinematics, checked against forward kinematics of the returned q (an independent
//! recomputation), against the generating q, and against roboticstoolbox-python.

use armature::chain::presets::{preset, preset_names};
use armature::chain::{Convention, Joint, Link, Robot};
use armature::ik::{IkMethod, IkOptions};
use nalgebra::Matrix4;
use std::f64::consts::{PI, TAU};

/// A small deterministic generator for test configurations.
struct Rng(u64);
impl Rng {
    fn f(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    /// A q within limits (unlimited revolute joints in [-pi, pi]).
    fn q(&mut self, r: &Robot) -> Vec<f64> {
        r.links
            .iter()
            .map(|l| {
                let [lo, hi] = l.qlim.unwrap_or([-PI, PI]);
                lo + self.f() * (hi - lo)
            })
            .collect()
    }
}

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
        let cf = armature::ik::ClosedForm::new(&r).unwrap();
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
    let e = r.ikine_all(&r.fkine(&[0.0; 6]).unwrap(), None).unwrap_err();
    assert!(
        e.message.contains("axes 4 and 5 do not intersect") && e.message.contains("not parallel"),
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
}
