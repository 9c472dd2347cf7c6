//! Integration tests of the "beyond the serial arm" modules: symbolic forward kinematics, frame
//! trees, Delta and five-bar parallel manipulators, tendon transmissions, workspace sampling.
//! Each compares against an independent computation (numeric fkine, explicit matrix products,
//! the constraint equations themselves), never against the module's own output.
#![cfg(feature = "extras")]

use armature::chain::{Convention, Link, Robot};
use armature::symbolic::{symbolic_fkine, Expr, Factor, Length};
use nalgebra::Matrix4;
use std::f64::consts::FRAC_PI_2;

/// Craig's Puma 560 table exactly as the lecture prints it, read as modified DH (ERRATA 6):
/// rows (a_{i-1}, alpha_{i-1}, d_i): (0,0,0), (0,-pi/2,0), (a2,0,d3), (a3,-pi/2,d4), (0,pi/2,0),
/// (0,-pi/2,0).
fn lecture_puma() -> Robot {
    let (a2, a3, d3, d4) = (0.4318, 0.0203, 0.15005, 0.4318);
    let links = vec![
        Link::revolute(0.0, 0.0, 0.0, 0.0),
        Link::revolute(0.0, -FRAC_PI_2, 0.0, 0.0),
        Link::revolute(a2, 0.0, d3, 0.0),
        Link::revolute(a3, -FRAC_PI_2, d4, 0.0),
        Link::revolute(0.0, FRAC_PI_2, 0.0, 0.0),
        Link::revolute(0.0, -FRAC_PI_2, 0.0, 0.0),
    ];
    Robot::new(
        "Puma 560 (lecture / Craig)",
        Convention::Modified,
        links,
        Matrix4::identity(),
        Matrix4::identity(),
    )
    .unwrap()
}

fn random_q(seed: u64, n: usize) -> Vec<f64> {
    // splitmix64: reproducible without a crate
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0x1234_5678;
    (0..n)
        .map(|_| {
            s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = s;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            ((z >> 11) as f64 / (1u64 << 53) as f64) * 2.0 * std::f64::consts::PI
                - std::f64::consts::PI
        })
        .collect()
}

/// Craig's closed-form 0T6 for the Puma 560 (Introduction to Robotics, 3rd ed., eq. 3.14), typed
/// in by hand. Lengths in the modified-DH naming: a_2, a_3 (table rows 3 and 4), d_3, d_4.
fn craig_puma_0t6() -> [[Expr; 4]; 4] {
    let c = |j: &[u8]| Expr::c(j);
    let s = |j: &[u8]| Expr::s(j);
    let a = |label: u8| {
        Expr::factor(Factor::Param {
            kind: Length::A,
            label,
            link: label,
        })
    };
    let d = |label: u8| {
        Expr::factor(Factor::Param {
            kind: Length::D,
            label,
            link: label - 1,
        })
    };
    let m = |xs: &[&Expr]| xs.iter().fold(Expr::constant(1.0), |acc, x| acc.mul(x));
    let (c1, s1, c23, s23) = (c(&[1]), s(&[1]), c(&[2, 3]), s(&[2, 3]));
    let (c2, s2, c4, s4, c5, s5, c6, s6) = (
        c(&[2]),
        s(&[2]),
        c(&[4]),
        s(&[4]),
        c(&[5]),
        s(&[5]),
        c(&[6]),
        s(&[6]),
    );
    // n: c4c5c6 - s4s6 and s4c5c6 + c4s6 recur
    let u = m(&[&c4, &c5, &c6]).sub(&m(&[&s4, &s6]));
    let v = m(&[&s4, &c5, &c6]).add(&m(&[&c4, &s6]));
    let inner_n = m(&[&c23, &u]).sub(&m(&[&s23, &s5, &c6]));
    let nx = m(&[&c1, &inner_n]).add(&m(&[&s1, &v]));
    let ny = m(&[&s1, &inner_n]).sub(&m(&[&c1, &v]));
    let nz = m(&[&s23, &u]).scale(-1.0).sub(&m(&[&c23, &s5, &c6]));
    // s: -c4c5s6 - s4c6 and c4c6 - s4c5s6
    let w = m(&[&c4, &c5, &s6]).scale(-1.0).sub(&m(&[&s4, &c6]));
    let x = m(&[&c4, &c6]).sub(&m(&[&s4, &c5, &s6]));
    let inner_s = m(&[&c23, &w]).add(&m(&[&s23, &s5, &s6]));
    let sx = m(&[&c1, &inner_s]).add(&m(&[&s1, &x]));
    let sy = m(&[&s1, &inner_s]).sub(&m(&[&c1, &x]));
    let sz = m(&[&s23, &w]).scale(-1.0).add(&m(&[&c23, &s5, &s6]));
    // a
    let y = m(&[&c23, &c4, &s5]).add(&m(&[&s23, &c5]));
    let ax = m(&[&c1, &y]).scale(-1.0).sub(&m(&[&s1, &s4, &s5]));
    let ay = m(&[&s1, &y]).scale(-1.0).add(&m(&[&c1, &s4, &s5]));
    let az = m(&[&s23, &c4, &s5]).sub(&m(&[&c23, &c5]));
    // p: c1(a2c2 + a3c23 - d4s23) - d3s1, ...
    let r = m(&[&a(2), &c2])
        .add(&m(&[&a(3), &c23]))
        .sub(&m(&[&d(4), &s23]));
    let px = m(&[&c1, &r]).sub(&m(&[&d(3), &s1]));
    let py = m(&[&s1, &r]).add(&m(&[&d(3), &c1]));
    let pz = m(&[&a(3), &s23])
        .scale(-1.0)
        .sub(&m(&[&a(2), &s2]))
        .sub(&m(&[&d(4), &c23]));
    let (z, one) = (Expr::zero(), Expr::constant(1.0));
    [
        [nx, sx, ax, px],
        [ny, sy, ay, py],
        [nz, sz, az, pz],
        [z.clone(), z.clone(), z, one],
    ]
}

#[test]
fn craig_puma_expressions_themselves_match_numeric_fkine() {
    // Guards the hand transcription above: evaluated at random q it must be fkine.
    let robot = lecture_puma();
    let want = craig_puma_0t6();
    let fk = symbolic_fkine(&robot).unwrap();
    for seed in 0..25 {
        let q = random_q(seed, 6);
        let numeric = robot.fkine(&q).unwrap();
        let craig = fk.evaluate(&want, &q).unwrap();
        assert!(
            (craig - numeric).abs().max() < 1e-12,
            "seed {seed}: {craig} vs {numeric}"
        );
    }
}

#[test]
fn symbolic_puma_matches_craig_term_by_term() {
    let fk = symbolic_fkine(&lecture_puma()).unwrap();
    let want = craig_puma_0t6();
    let names = [
        ["n_x", "s_x", "a_x", "p_x"],
        ["n_y", "s_y", "a_y", "p_y"],
        ["n_z", "s_z", "a_z", "p_z"],
        ["0", "0", "0", "1"],
    ];
    for r in 0..4 {
        for c in 0..4 {
            assert_eq!(
                fk.total[r][c],
                want[r][c],
                "{}: got {} want {}",
                names[r][c],
                armature::symbolic::latex(&fk.total[r][c]),
                armature::symbolic::latex(&want[r][c])
            );
        }
    }
    // and the terms read as Craig writes them
    assert_eq!(
        armature::symbolic::latex(&fk.total[2][3]),
        "-a_{2} s_{2} - a_{3} s_{23} - d_{4} c_{23}"
    );
}

#[test]
fn symbolic_puma_evaluates_to_numeric_fkine_at_random_q() {
    let robot = lecture_puma();
    let fk = symbolic_fkine(&robot).unwrap();
    for seed in 100..150 {
        let q = random_q(seed, 6);
        let sym = fk.evaluate(&fk.total, &q).unwrap();
        assert!(
            (sym - robot.fkine(&q).unwrap()).abs().max() < 1e-12,
            "seed {seed}"
        );
    }
}

#[test]
fn symbolic_link_matrices_of_the_lecture_puma_have_the_table_structure() {
    // 1A2 of the table: Rx(-pi/2) Rz(theta_2): row 2 is [0, 0, 1, 0] (the lecture's printed 1A2
    // has a 1 in row 3 that belongs to row 2: ERRATA 6).
    let fk = symbolic_fkine(&lecture_puma()).unwrap();
    let a2 = &fk.links[1];
    let txt: Vec<String> = a2[1].iter().map(armature::symbolic::latex).collect();
    assert_eq!(txt, ["0", "0", "1", "0"]);
    let txt: Vec<String> = a2[2].iter().map(armature::symbolic::latex).collect();
    assert_eq!(txt, ["-s_{2}", "-c_{2}", "0", "0"]);
    // 3A4 carries a_3 and d_4
    assert_eq!(armature::symbolic::latex(&fk.links[3][0][3]), "a_{3}");
    assert_eq!(armature::symbolic::latex(&fk.links[3][1][3]), "d_{4}");
}

// ---------------------------------------------------------------------------------------------
// Parallel manipulators

use armature::parallel::{Delta, DeltaParams, FiveBar, FiveBarParams};
use nalgebra::{Vector2, Vector3};

#[test]
fn delta_fk_of_ik_is_the_identity_over_the_workspace() {
    let d = Delta::new(DeltaParams::default()).unwrap();
    let (points, measure) = d.workspace(400, 9).unwrap();
    assert!(
        points.len() > 300,
        "only {} of 400 samples assembled",
        points.len()
    );
    let mut checked = 0;
    for (p, m) in points.iter().zip(&measure) {
        let ik = d.ikine(p).unwrap();
        // workspace points come from motor angles within the limits, so the elbow-out branch may
        // still be outside them only where the sample was an elbow-in pose; both are honest
        let Some(th) = ik.angles else {
            assert!(ik.reason.is_some());
            continue;
        };
        // independent check 1: every forearm has its length (the loop-closure equations)
        #[allow(clippy::needless_range_loop)] // i is the arm: its angle, attachment and length
        for i in 0..3 {
            let attach = nalgebra::Rotation3::from_axis_angle(
                &Vector3::z_axis(),
                2.0 * std::f64::consts::PI * i as f64 / 3.0,
            ) * Vector3::new(d.params.effector_radius, 0.0, 0.0);
            assert!(((p + attach - d.elbow(i, th[i])).norm() - d.params.forearm).abs() < 1e-10);
        }
        // 2: forward kinematics of those angles gives the point back
        let fk = d.fkine(&th).unwrap();
        let back = fk.solutions[fk.chosen.unwrap()];
        assert!(
            (back - p).norm() < 1e-9 * (1.0 + 1.0 / m.max(1e-3)),
            "{p} -> {back}"
        );
        checked += 1;
    }
    assert!(checked > 200, "only {checked} points checked");
}

#[test]
fn delta_reports_unreachable_points_and_the_two_fk_roots() {
    let d = Delta::new(DeltaParams::default()).unwrap();
    let ik = d.ikine(&Vector3::new(0.0, 0.0, 0.5)).unwrap();
    assert!(!ik.reachable && ik.angles.is_none());
    let fk = d.fkine(&[0.3, 0.4, 0.5]).unwrap();
    assert_eq!(fk.solutions.len(), 2);
    assert!(fk.solutions[0].z < fk.solutions[1].z && fk.chosen == Some(0));
}

#[test]
fn five_bar_fk_of_ik_is_the_identity_over_its_workspace() {
    let f = FiveBar::new(FiveBarParams::default()).unwrap();
    let g = f.workspace(50).unwrap();
    let mut checked = 0;
    for iy in 0..g.ny {
        for ix in 0..g.nx {
            if g.cells[iy * g.nx + ix] == 0 {
                continue;
            }
            let (x, y) = g.centre(ix, iy);
            let p = Vector2::new(x, y);
            let th = f.ikine(&p).unwrap().angles.unwrap();
            // the loop closes: |P - E_i| = b_i
            #[allow(clippy::needless_range_loop)] // i is the arm: its angle, elbow and length
            for i in 0..2 {
                assert!(((p - f.elbow(i, th[i])).norm() - f.params.distal[i]).abs() < 1e-10);
            }
            let fk = f.fkine(&th).unwrap();
            // the assembly mode may pick the other root where the working mode put P below the
            // elbows; then FK(IK(x)) = x holds for the other root: both are listed
            assert!(fk.solutions.iter().any(|s| (s - p).norm() < 1e-9), "{p}");
            checked += 1;
        }
    }
    assert!(checked > 500, "{checked}");
}

#[test]
fn mechanism_counts_of_the_lecture() {
    use armature::parallel::{
        gruebler_kutzbach, loops, parallel_connectivity_sum, symmetric_loops, MechanismSpace,
    };
    // Delta: per limb R (motor) + parallelogram (4 R) + 2 universal-like joints; counted the
    // usual way as R-(4R loop)-... is special geometry; the lecture's symmetric count still holds:
    // 3 limbs for 3 DOF gives L = 2 loops and connectivities summing to 7 * 3 - 6 = 15
    assert_eq!(symmetric_loops(3), 2);
    assert_eq!(parallel_connectivity_sum(MechanismSpace::Spatial, 3), 15);
    // the five-bar by Gruebler-Kutzbach: 2 DOF, 1 loop
    assert_eq!(gruebler_kutzbach(MechanismSpace::Planar, 5, &[1; 5]), 2);
    assert_eq!(loops(5, 5), 1);
}

// ---------------------------------------------------------------------------------------------
// Frame trees, tendons, workspaces

use armature::frames::FrameTree;
use armature::tendon::Routing;
use armature::transform::{exp_se3, to_isometry};
use nalgebra::{Point3, Vector6};

fn random_twist(seed: u64) -> Vector6<f64> {
    Vector6::from_column_slice(&random_q(seed, 6))
}

#[test]
fn frame_tree_transforms_equal_explicit_products_for_every_pair() {
    // world -> a -> b -> c, world -> d -> e: parent_T_child = exp(twist)
    let edges = [
        ("a", "world"),
        ("b", "a"),
        ("c", "b"),
        ("d", "world"),
        ("e", "d"),
    ];
    let mut tree = FrameTree::new();
    let mut world_t: Vec<(&str, Matrix4<f64>)> = vec![("world", Matrix4::identity())];
    for (k, (name, parent)) in edges.iter().enumerate() {
        let t = exp_se3(&random_twist(300 + k as u64));
        tree.add_frame(name, parent, to_isometry(&t)).unwrap();
        let wp = world_t.iter().find(|(n, _)| n == parent).unwrap().1;
        world_t.push((name, wp * t));
    }
    let p = Point3::new(0.3, -1.2, 0.7);
    for (from, wf) in &world_t {
        for (to, wt) in &world_t {
            // to_T_from = (world_T_to)^-1 world_T_from, by explicit 4x4 products
            let want = wt.try_inverse().unwrap() * wf;
            let got = tree.transform(from, to).unwrap().to_homogeneous();
            assert!((got - want).abs().max() < 1e-11, "{from} -> {to}");
            let q = tree.transform_point(from, to, &p).unwrap();
            assert!((q.to_homogeneous() - want * p.to_homogeneous()).norm() < 1e-11);
        }
    }
}

#[test]
fn tendon_inverse_of_map_is_the_identity_for_random_solvable_routings() {
    let mut solvable = 0;
    for seed in 0..60u64 {
        let n = 1 + (seed % 4) as usize;
        let m = n + (seed % 2) as usize;
        let r = random_q(1000 + seed, m * n);
        let s = random_q(2000 + seed, m * n);
        let radii: Vec<Vec<f64>> = (0..m)
            .map(|k| (0..n).map(|i| 0.005 + r[k * n + i].abs() * 0.01).collect())
            .collect();
        let signs: Vec<Vec<i8>> = (0..m)
            .map(|k| {
                (0..n)
                    .map(|i| if s[k * n + i] >= 0.0 { 1 } else { -1 })
                    .collect()
            })
            .collect();
        let routing = Routing::new(radii.clone(), signs.clone()).unwrap();
        let q = random_q(3000 + seed, n);
        let (x, angles) = routing.map(&q).unwrap();
        // the circuit equation written out: x_k = sum_i sign r q_i, angle = x_k / r_k1
        for k in 0..m {
            let want: f64 = (0..n)
                .map(|i| signs[k][i] as f64 * radii[k][i] * q[i])
                .sum();
            assert!((x[k] - want).abs() < 1e-15 && (angles[k] - want / radii[k][0]).abs() < 1e-12);
        }
        if routing.validate().solvable {
            solvable += 1;
            let back = routing.inverse(&angles).unwrap();
            for i in 0..n {
                assert!(
                    (back[i] - q[i]).abs() < 1e-8,
                    "seed {seed}: {back:?} vs {q:?}"
                );
            }
        } else {
            assert_eq!(routing.inverse(&angles).unwrap_err().arg, "routing");
        }
    }
    assert!(solvable > 30, "{solvable}");
}

#[test]
fn planar_3r_workspace_is_the_disc_of_radius_three() {
    let r = armature::chain::presets::preset("planar3").unwrap();
    let s = armature::workspace::sample_workspace(&r, 2000, 5).unwrap();
    let far = s.points.iter().map(|p| p.norm()).fold(0.0, f64::max);
    assert!(far <= 3.0 + 1e-12 && far > 2.9, "{far}");
    // the filled region: the sampled cells cover the disc (its rim is sampled thinly: the arm is
    // stretched there, so allow a few per cent)
    let g = armature::workspace::planar_workspace(&r, 100_000, 6, 40).unwrap();
    let area = g.area();
    assert!(
        (area - 9.0 * std::f64::consts::PI).abs() < 0.06 * 9.0 * std::f64::consts::PI,
        "{area}"
    );
}
