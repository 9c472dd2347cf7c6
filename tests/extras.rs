//! Integration tests of the "beyond the serial arm" modules: symbolic forward kinematics, frame
//! trees, Delta and five-bar parallel manipulators, tendon transmissions, workspace sampling.
//! Each compares against an independent computation (numeric fkine, explicit matrix products,
//! the constraint equations themselves), never against the module's own output.
#![cfg(feature = "extras")]

use armature::chain::{Convention, Link, Robot};
use armature::symbolic::{symbolic_fkine, Expr, Factor, Length};
use nalgebra::Matrix4;
use std::f64::consts::{FRAC_PI_2, PI};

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

// ---------------------------------------------------------------------------------------------
// Parallel manipulators: `reachable: true` must mean that the mechanism's own forward kinematics,
// recomputed here independently (circle and sphere intersections written out), gives the target
// back in the requested working and assembly mode; and every target that an independent inverse
// solution shows reachable in that mode must be answered reachable.

struct Lcg(u64);
impl Lcg {
    fn f(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn u(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.f()
    }
    fn sign(&mut self) -> i8 {
        if self.f() < 0.5 {
            -1
        } else {
            1
        }
    }
}

fn cross2(u: &Vector2<f64>, v: &Vector2<f64>) -> f64 {
    u.x * v.y - u.y * v.x
}

/// The two intersections of circles (c0, r0) and (c1, r1), `[left of c0 -> c1, right]`, if they
/// meet (the usual construction: the foot on the centre line, then the half chord).
fn circles(c0: Vector2<f64>, r0: f64, c1: Vector2<f64>, r1: f64) -> Option<[Vector2<f64>; 2]> {
    let d = (c1 - c0).norm();
    let x = (r0 * r0 - r1 * r1 + d * d) / (2.0 * d);
    let h2 = r0 * r0 - x * x;
    if h2.is_nan() || h2 < 0.0 {
        return None;
    }
    let u = (c1 - c0) / d;
    let n = Vector2::new(-u.y, u.x);
    let foot = c0 + u * x;
    Some([foot + n * h2.sqrt(), foot - n * h2.sqrt()])
}

#[test]
fn five_bar_reachable_answers_reproduce_the_target_in_their_working_and_assembly_modes() {
    let mut rng = Lcg(0x0f1e_2d3c_4b5a_6978);
    let (mut reachable, mut targets, mut expected, mut refused_margin) = (0, 0, 0, 0);
    let mut wrong = 0;
    for set in 0..40 {
        let limits = if set % 2 == 0 {
            [[-PI, PI]; 2]
        } else {
            let lo = [rng.u(-PI, 0.5), rng.u(-PI, 0.5)];
            [
                [lo[0], lo[0] + rng.u(1.0, 3.0)],
                [lo[1], lo[1] + rng.u(1.0, 3.0)],
            ]
        };
        let params = FiveBarParams {
            base: rng.u(0.05, 0.4),
            proximal: [rng.u(0.1, 0.4), rng.u(0.1, 0.4)],
            distal: [rng.u(0.1, 0.5), rng.u(0.1, 0.5)],
            limits,
            working_mode: [rng.sign(), rng.sign()],
            assembly_mode: rng.sign(),
        };
        let f = FiveBar::new(params).unwrap();
        let motors = [
            Vector2::new(-0.5 * params.base, 0.0),
            Vector2::new(0.5 * params.base, 0.0),
        ];
        let reach =
            (params.proximal[0] + params.distal[0]).max(params.proximal[1] + params.distal[1]);
        // targets: half uniform over the box around the linkage, half assembled from random motor
        // angles in either assembly mode (both intersections of the distal circles)
        let mut points = Vec::new();
        for _ in 0..250 {
            points.push(Vector2::new(
                rng.u(-reach - params.base, reach + params.base),
                rng.u(-reach, reach),
            ));
            let th = [rng.u(-PI, PI), rng.u(-PI, PI)];
            let e = [0, 1]
                .map(|i| motors[i] + params.proximal[i] * Vector2::new(th[i].cos(), th[i].sin()));
            if let Some(two) = circles(e[0], params.distal[0], e[1], params.distal[1]) {
                points.extend(two);
            }
        }
        for p in points {
            targets += 1;
            let ik = f.ikine(&p).unwrap();
            // the independent answer: per arm the elbow on the working mode's side of A_i -> P
            // (left when sigma_i = +1), within the limits, then P on the assembly mode's side of
            // E_1 -> E_2; `margin` says whether every sign and limit is decided by more than
            // rounding
            let mut theta = [0.0; 2];
            let mut elbows = [Vector2::zeros(); 2];
            let mut margin = true;
            let mut ok = true;
            for i in 0..2 {
                match circles(motors[i], params.proximal[i], p, params.distal[i]) {
                    Some(e) => {
                        let e = if params.working_mode[i] > 0 {
                            e[0]
                        } else {
                            e[1]
                        };
                        let d = e - motors[i];
                        theta[i] = d.y.atan2(d.x);
                        elbows[i] = e;
                        let [lo, hi] = params.limits[i];
                        ok &= theta[i] >= lo && theta[i] <= hi;
                        margin &= (theta[i] - lo).abs() > 1e-6 && (theta[i] - hi).abs() > 1e-6;
                        margin &= cross2(&(p - motors[i]), &d).abs() > 1e-6;
                    }
                    None => ok = false,
                }
            }
            if ok {
                let side = cross2(&(elbows[1] - elbows[0]), &(p - elbows[0]));
                ok &= side * f64::from(params.assembly_mode) > 0.0;
                margin &= side.abs() > 1e-6;
            }
            if let Some(th) = ik.angles {
                assert!(ik.reachable);
                reachable += 1;
                // forward kinematics from the returned angles: elbows, then the distal circles'
                // intersection that the assembly mode names, must be the target
                let e = [0, 1].map(|i| {
                    motors[i] + params.proximal[i] * Vector2::new(th[i].cos(), th[i].sin())
                });
                let ends = circles(e[0], params.distal[0], e[1], params.distal[1])
                    .unwrap_or_else(|| panic!("{p}: reachable, but the linkage does not assemble"));
                let end = if params.assembly_mode > 0 {
                    ends[0]
                } else {
                    ends[1]
                };
                if (end - p).norm() >= 1e-9 {
                    wrong += 1;
                    if wrong <= 5 {
                        eprintln!("{p}: {th:?} assemble at {end}");
                    }
                }
                for i in 0..2 {
                    let [lo, hi] = params.limits[i];
                    assert!(th[i] >= lo - 1e-12 && th[i] <= hi + 1e-12);
                    let s = cross2(&(p - motors[i]), &(e[i] - motors[i]));
                    assert!(
                        s * f64::from(params.working_mode[i]) >= -1e-12,
                        "{p}: arm {i} in the other working mode"
                    );
                }
            } else {
                assert!(!ik.reachable && ik.reason.is_some());
                if ok && margin {
                    refused_margin += 1;
                    eprintln!(
                        "{p}: reachable independently ({theta:?}) but refused: {:?}",
                        ik.reason
                    );
                }
            }
            expected += (ok && margin) as usize;
        }
    }
    eprintln!("five-bar: {reachable} of {targets} targets reachable, {expected} clearly reachable independently, {wrong} reachable answers that forward kinematics does not bring back");
    assert_eq!(wrong, 0);
    assert_eq!(refused_margin, 0);
    assert!(reachable > targets / 10, "{reachable} of {targets}");
}

#[test]
fn delta_reachable_answers_reproduce_the_target_in_the_assembled_mode() {
    let mut rng = Lcg(0x1234_fedc_ba98_7654);
    let (mut reachable, mut targets, mut refused_margin) = (0, 0, 0);
    let mut wrong = 0;
    for set in 0..20 {
        let params = if set == 0 {
            DeltaParams::default()
        } else {
            let lo = rng.u(-1.2, 0.0);
            DeltaParams {
                base_radius: rng.u(0.1, 0.3),
                effector_radius: rng.u(0.02, 0.1),
                upper_arm: rng.u(0.15, 0.4),
                forearm: rng.u(0.4, 1.0),
                limits: [lo, lo + rng.u(1.5, 3.0)],
            }
        };
        let d = Delta::new(params).unwrap();
        let rz = |i: usize| {
            nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), 2.0 * PI * i as f64 / 3.0)
        };
        let span = params.base_radius + params.upper_arm + params.forearm;
        // targets: half uniform over a box around the robot, half assembled from random motor
        // angles within the limits, in either assembly (both roots of forward kinematics)
        let mut points = Vec::new();
        for _ in 0..250 {
            points.push(Vector3::new(
                rng.u(-span, span),
                rng.u(-span, span),
                rng.u(-span, 0.3 * span),
            ));
            let [lo, hi] = params.limits;
            let th = [rng.u(lo, hi), rng.u(lo, hi), rng.u(lo, hi)];
            points.extend(d.fkine(&th).unwrap().solutions);
        }
        for p in points {
            targets += 1;
            let ik = d.ikine(&p).unwrap();
            // independently, per arm in its plane (x outward, z up): the elbow circle around the
            // motor (radius L) meets the forearm sphere around the attachment point cut by the
            // plane (radius sqrt(l^2 - y^2)); the elbow-out one is the one farther out (larger
            // cos theta), theta = atan2(-z, x - R)
            let mut ok = true;
            let mut margin = true;
            let mut theta = [0.0; 3];
            #[allow(clippy::needless_range_loop)] // i is the arm: its azimuth and its angle
            for i in 0..3 {
                let e =
                    rz(i).inverse() * (p + rz(i) * Vector3::new(params.effector_radius, 0.0, 0.0));
                let rr = params.forearm * params.forearm - e.y * e.y;
                let hit = (rr > 0.0)
                    .then(|| {
                        circles(
                            Vector2::new(params.base_radius, 0.0),
                            params.upper_arm,
                            Vector2::new(e.x, e.z),
                            rr.sqrt(),
                        )
                    })
                    .flatten();
                let Some(two) = hit else {
                    ok = false;
                    continue;
                };
                let t = two.map(|j| (-j.y).atan2(j.x - params.base_radius));
                theta[i] = if t[0].cos() >= t[1].cos() { t[0] } else { t[1] };
                margin &= (t[0] - t[1]).abs() > 1e-6;
                let [lo, hi] = params.limits;
                ok &= theta[i] >= lo && theta[i] <= hi;
                margin &= (theta[i] - lo).abs() > 1e-6 && (theta[i] - hi).abs() > 1e-6;
            }
            // independent forward kinematics: the points at distance l from the three sphere
            // centres J_i - r_i (trilateration), the lower one assembled
            let fk = |th: &[f64; 3]| {
                let c = [0, 1, 2].map(|i| {
                    rz(i)
                        * Vector3::new(
                            params.base_radius + params.upper_arm * th[i].cos()
                                - params.effector_radius,
                            0.0,
                            -params.upper_arm * th[i].sin(),
                        )
                });
                let ex = (c[1] - c[0]).normalize();
                let dd = (c[1] - c[0]).norm();
                let ii = ex.dot(&(c[2] - c[0]));
                let ey = (c[2] - c[0] - ex * ii).normalize();
                let jj = ey.dot(&(c[2] - c[0]));
                let x = dd / 2.0;
                let y = (ii * ii + jj * jj - 2.0 * ii * x) / (2.0 * jj);
                let z2 = params.forearm * params.forearm - x * x - y * y;
                let ez = ex.cross(&ey);
                let base = c[0] + ex * x + ey * y;
                (z2 >= 0.0).then(|| {
                    let (a, b) = (base + ez * z2.sqrt(), base - ez * z2.sqrt());
                    let low = if a.z < b.z { a } else { b };
                    (low, z2.sqrt())
                })
            };
            if ok {
                match fk(&theta) {
                    Some((low, h)) => {
                        ok &= (low - p).norm() < 1e-9;
                        margin &= h > 1e-6 && ((low - p).norm() < 1e-12 || (low - p).norm() > 1e-6);
                    }
                    None => ok = false,
                }
            }
            if let Some(th) = ik.angles {
                assert!(ik.reachable);
                reachable += 1;
                let (low, _) =
                    fk(&th).unwrap_or_else(|| panic!("{p}: reachable, but does not assemble"));
                if (low - p).norm() >= 1e-9 {
                    wrong += 1;
                    if wrong <= 5 {
                        eprintln!("{p}: {th:?} assemble at {low}");
                    }
                }
                for t in th {
                    assert!(t >= params.limits[0] - 1e-12 && t <= params.limits[1] + 1e-12);
                }
            } else {
                assert!(!ik.reachable && ik.reason.is_some());
                if ok && margin {
                    refused_margin += 1;
                    eprintln!(
                        "{p}: reachable independently ({theta:?}) but refused: {:?}",
                        ik.reason
                    );
                }
            }
        }
    }
    eprintln!("delta: {reachable} of {targets} targets reachable, {wrong} reachable answers that forward kinematics does not bring back");
    assert_eq!(wrong, 0);
    assert_eq!(refused_margin, 0);
    assert!(reachable > targets / 20, "{reachable} of {targets}");
}
