//! Robots from URDF: forward kinematics and Jacobians against roboticstoolbox-python
//! (tests/data/urdf.json), derived DH tables in both conventions against the URDF chain, random
//! URDF chains against an independent product of their origins and axes, closed-form IK on the
//! URDF Puma, and bad URDFs refused by name.

use armature::chain::{Convention, Joint, Robot};
use armature::urdf::robot_from_urdf;
use nalgebra::{DMatrix, Matrix4, Rotation3, Unit, Vector3};
use serde_json::Value;
use std::f64::consts::PI;

mod common;
use common::Rng;

fn data() -> Value {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/urdf.json"))
            .expect("tests/data/urdf.json");
    serde_json::from_str(&text).unwrap()
}

fn rows(v: &Value) -> DMatrix<f64> {
    let r: Vec<Vec<f64>> = serde_json::from_value(v.clone()).unwrap();
    DMatrix::from_fn(r.len(), r[0].len(), |i, j| r[i][j])
}

fn max_diff(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    assert_eq!(a.shape(), b.shape());
    (a - b).abs().max()
}

fn load(r: &Value) -> Robot {
    robot_from_urdf(
        r["urdf"].as_str().unwrap(),
        Some(r["base"].as_str().unwrap()),
        Some(r["tip"].as_str().unwrap()),
    )
    .unwrap()
}

#[test]
fn fkine_and_jacob0_match_roboticstoolbox_on_the_three_urdf_robots() {
    let d = data();
    for r in d["robots"].as_array().unwrap() {
        let robot = load(r);
        let names: Vec<String> = serde_json::from_value(r["joints"].clone()).unwrap();
        assert_eq!(robot.joint_names(), names, "{}", r["name"]);
        let qlim: Vec<[f64; 2]> = serde_json::from_value(r["qlim"].clone()).unwrap();
        for (l, want) in robot.links.iter().zip(&qlim) {
            let got = l.qlim.unwrap();
            assert!((got[0] - want[0]).abs() < 1e-12 && (got[1] - want[1]).abs() < 1e-12);
        }
        let samples = r["samples"].as_array().unwrap();
        assert!(samples.len() >= 10);
        for s in samples {
            let q: Vec<f64> = serde_json::from_value(s["q"].clone()).unwrap();
            let t = robot.fkine(&q).unwrap();
            let t = DMatrix::from_column_slice(4, 4, t.as_slice());
            assert!(
                max_diff(&t, &rows(&s["T"])) < 1e-9,
                "{} fkine at {q:?}",
                r["name"]
            );
            let j = robot.jacob0(&q).unwrap();
            assert!(
                max_diff(&j, &rows(&s["J"])) < 1e-9,
                "{} jacob0 at {q:?}",
                r["name"]
            );
        }
    }
}

#[test]
fn the_default_tip_is_the_only_leaf_and_several_leaves_are_listed() {
    let d = data();
    let panda = &d["robots"][0];
    let text = panda["urdf"].as_str().unwrap();
    let e = robot_from_urdf(text, None, None).unwrap_err();
    assert_eq!(e.arg, "options.tip");
    assert!(
        e.message.contains("leaves") && e.message.contains("panda_leftfinger"),
        "{e}"
    );
    // the chain to link8 is 7 revolute joints; a finger is 7 + its prismatic joint
    let finger = robot_from_urdf(text, None, Some("panda_leftfinger")).unwrap();
    assert_eq!(finger.dof(), 8);
    assert_eq!(finger.links[7].joint, Joint::Prismatic);
}

/// Derived tables reproduce the chain: the same q gives the same pose, at 100 random q.
fn assert_dh_reproduces(robot: &Robot, rng: &mut Rng, what: &str) {
    for convention in [Convention::Standard, Convention::Modified] {
        let dh = robot.dh_description(convention).unwrap();
        assert!(!dh.is_general());
        assert_eq!(dh.convention, convention);
        // the description round-trips as an ordinary DH robot
        let again = Robot::from_value(&dh.to_value()).unwrap();
        for _ in 0..100 {
            let q = rng.q(robot);
            let want = robot.fkine(&q).unwrap();
            for other in [&dh, &again] {
                let got = other.fkine(&q).unwrap();
                assert!(
                    (got - want).abs().max() < 1e-9,
                    "{what} {convention:?} at {q:?}: {}",
                    (got - want).abs().max()
                );
            }
            let (j, jd) = (robot.jacob0(&q).unwrap(), dh.jacob0(&q).unwrap());
            assert!((j - jd).abs().max() < 1e-9, "{what} jacob0");
        }
    }
}

#[test]
fn derived_dh_tables_reproduce_the_three_urdf_robots() {
    let d = data();
    let mut rng = Rng(0x5eed_1234_abcd);
    for r in d["robots"].as_array().unwrap() {
        assert_dh_reproduces(&load(r), &mut rng, r["name"].as_str().unwrap());
    }
}

#[test]
fn the_urdf_puma_gets_its_eight_closed_form_solutions() {
    let d = data();
    let puma = load(&d["robots"][1]);
    let mut rng = Rng(77);
    for robot in [
        puma.clone(),
        puma.dh_description(Convention::Standard).unwrap(),
        puma.dh_description(Convention::Modified).unwrap(),
    ] {
        for _ in 0..50 {
            let mut q: Vec<f64> = (0..6).map(|_| rng.range(-1.4, 1.4)).collect();
            // away from the wrist singularity q5 = 0 (that neighbourhood is tests/ik.rs's)
            q[4] = q[4].signum() * (0.2 + 0.8 * q[4].abs());
            let t = robot.fkine(&q).unwrap();
            let sols = robot.ikine_all(&t, Some(&q)).unwrap();
            assert_eq!(sols.len(), 8, "at {q:?}");
            for s in &sols {
                assert!((puma.fkine(&s.q).unwrap() - t).abs().max() < 1e-9);
            }
            // the URDF's numbers (0.43180000063142665, ...) make the wrist spherical only to about
            // 1e-9 m, so the closed form's q is that close to the generating q
            assert!(
                sols[0].q.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-7),
                "{q:?} {:?}",
                sols.iter().map(|s| s.q.clone()).collect::<Vec<_>>()
            );
        }
    }
}

/// One joint of a generated URDF.
struct Gen {
    kind: &'static str,
    xyz: [f64; 3],
    rpy: [f64; 3],
    axis: [f64; 3],
}

fn urdf_text(joints: &[Gen]) -> String {
    let mut s = String::from("<?xml version=\"1.0\"?>\n<robot name=\"generated\">\n");
    for i in 0..=joints.len() {
        s += &format!("  <link name=\"l{i}\"/>\n");
    }
    for (i, j) in joints.iter().enumerate() {
        let f = |v: [f64; 3]| format!("{:e} {:e} {:e}", v[0], v[1], v[2]);
        s += &format!(
            "  <joint name=\"j{i}\" type=\"{}\">\n    <parent link=\"l{i}\"/>\n    <child link=\"l{}\"/>\n    <origin xyz=\"{}\" rpy=\"{}\"/>\n    <axis xyz=\"{}\"/>\n    <limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/>\n  </joint>\n",
            j.kind, i + 1, f(j.xyz), f(j.rpy), f(j.axis)
        );
    }
    s + "</robot>\n"
}

/// The tip pose by the URDF rule, computed here from the generated numbers: for each joint
/// `T <- T Trans(xyz) Rz(y) Ry(p) Rx(r) Motion(axis, q)`.
fn independent_fkine(joints: &[Gen], q: &[f64]) -> Matrix4<f64> {
    let mut t = Matrix4::identity();
    let mut k = 0;
    for j in joints {
        let origin = Matrix4::new_translation(&Vector3::from(j.xyz))
            * Rotation3::from_euler_angles(j.rpy[0], j.rpy[1], j.rpy[2]).to_homogeneous();
        t *= origin;
        let axis = Vector3::from(j.axis).normalize();
        match j.kind {
            "fixed" => {}
            "prismatic" => {
                t *= Matrix4::new_translation(&(axis * q[k]));
                k += 1;
            }
            _ => {
                t *= Rotation3::from_axis_angle(&Unit::new_normalize(axis), q[k]).to_homogeneous();
                k += 1;
            }
        }
    }
    t
}

/// Random chains of each geometry: axes in general position, parallel, intersecting and
/// coincident, prismatic joints, fixed joints between, axes along the coordinate axes and not.
fn generated(rng: &mut Rng, style: usize, n: usize) -> Vec<Gen> {
    let mut joints = Vec::new();
    for i in 0..n {
        let mut g = Gen {
            kind: if rng.f() < 0.2 {
                "prismatic"
            } else {
                "revolute"
            },
            xyz: [
                rng.range(-0.5, 0.5),
                rng.range(-0.5, 0.5),
                rng.range(-0.5, 0.5),
            ],
            rpy: [rng.range(-PI, PI), rng.range(-1.5, 1.5), rng.range(-PI, PI)],
            axis: rng.unit().into(),
        };
        match style {
            0 => {} // general position
            1 => {
                // parallel: no rotation between joints, one axis direction for all
                g.rpy = [0.0; 3];
                g.axis = [0.0, 0.0, 1.0];
            }
            2 => {
                // intersecting: every origin on the previous axis (a unit z), turning about x/y
                g.xyz = [0.0, 0.0, rng.range(-0.5, 0.5)];
                g.axis = [0.0, 0.0, 1.0];
                g.rpy = [rng.range(-PI, PI), 0.0, 0.0];
            }
            3 => {
                // coincident: all axes on one line
                g.xyz = [0.0, 0.0, rng.range(-0.5, 0.5)];
                g.rpy = [0.0, 0.0, rng.range(-PI, PI)];
                g.axis = [0.0, 0.0, 1.0];
            }
            _ => {
                // URDF-style: coordinate axes, quarter turns, some negative axes
                let quarter =
                    |rng: &mut Rng| (rng.range(0.0, 4.0).floor() - 1.5).round() * PI / 2.0;
                g.rpy = [quarter(rng), 0.0, quarter(rng)];
                let k = (rng.range(0.0, 3.0) as usize).min(2);
                let mut a = [0.0; 3];
                a[k] = if rng.f() < 0.3 { -1.0 } else { 1.0 };
                g.axis = a;
            }
        }
        joints.push(g);
        if i % 3 == 1 {
            // a fixed joint between movable ones
            joints.push(Gen {
                kind: "fixed",
                xyz: [rng.range(-0.3, 0.3), 0.0, rng.range(-0.3, 0.3)],
                rpy: if style == 0 || style == 4 {
                    [rng.range(-1.0, 1.0), 0.0, 0.0]
                } else {
                    [0.0; 3]
                },
                axis: [1.0, 0.0, 0.0],
            });
        }
    }
    joints
}

#[test]
fn random_urdf_chains_match_an_independent_product_and_their_derived_dh_tables() {
    let mut rng = Rng(0x0123_4567_89ab);
    for style in 0..5 {
        for trial in 0..20 {
            let n = 1 + (trial % 8);
            let joints = generated(&mut rng, style, n);
            let text = urdf_text(&joints);
            let tip = format!("l{}", joints.len());
            let robot = robot_from_urdf(&text, None, None).unwrap();
            assert_eq!(robot.dof(), n);
            let _ = tip;
            for _ in 0..20 {
                let q = rng.q(&robot);
                let want = independent_fkine(&joints, &q);
                let got = robot.fkine(&q).unwrap();
                assert!((got - want).abs().max() < 1e-12, "style {style}: fkine");
                // fkineAll's frames multiplied by the link transforms agree with each other
                let frames = robot.fkine_all(&q).unwrap();
                for i in 0..n {
                    let a = frames[i] * robot.link_transform(i, q[i]);
                    assert!((a - frames[i + 1]).abs().max() < 1e-12);
                }
                assert!((frames[n] * robot.tool - got).abs().max() < 1e-12);
            }
            assert_dh_reproduces(&robot, &mut rng, &format!("style {style}, {n} joints"));
        }
    }
}

#[test]
fn nearly_parallel_axes_far_apart_get_a_dh_table_that_reproduces_them() {
    // as on the minitaur's legs (pybullet_data) and Dexmate Vega's head and grippers: consecutive
    // axes a little off parallel or antiparallel (the minitaur's by 4.6e-5 rad, 0.12 m apart), so
    // the common normal meets them far away (2.5 km along the minitaur's). Its feet from
    // 1 - (u . v)^2, which keeps few correct digits there, put the derived table 2e-8 to 4e-7 off
    // the chain, and the import refused all 198 such chains of 13 real files
    let mut rng = Rng(0x5eed_a7a7);
    for (k, angle) in [4.6e-5_f64, -4.6e-5, 1e-6, -1e-6, 1e-7]
        .into_iter()
        .enumerate()
    {
        let flip = if k % 2 == 0 { 1.0 } else { -1.0 };
        let joints = [
            Gen {
                kind: "revolute",
                xyz: [0.0, 0.0, 0.9],
                rpy: [0.0, 0.0, 0.0],
                axis: [0.0, 1.0, 0.0],
            },
            Gen {
                kind: "revolute",
                xyz: [0.0, 0.0, 0.0],
                rpy: [0.0, 0.0, 0.0],
                axis: [1.0, 0.0, 0.0],
            },
            // the knee: 0.41 m below, its axis `angle` off the hip's x (antiparallel for odd k)
            Gen {
                kind: "revolute",
                xyz: [-4.7e-5, 0.0, -0.41],
                rpy: [0.0, 0.0, 0.0],
                axis: [flip, 0.0, angle],
            },
            Gen {
                kind: "revolute",
                xyz: [0.0, 0.0, -0.41],
                rpy: [0.0, 0.0, 0.0],
                axis: [1.0, 0.0, 0.0],
            },
            Gen {
                kind: "fixed",
                xyz: [0.05, 0.0, -0.08],
                rpy: [0.0, 0.0, 0.0],
                axis: [1.0, 0.0, 0.0],
            },
        ];
        let robot = robot_from_urdf(&urdf_text(&joints), None, None)
            .unwrap_or_else(|e| panic!("angle {angle:e}: {e}"));
        for _ in 0..20 {
            let q = rng.q(&robot);
            let got = robot.fkine(&q).unwrap();
            let want = independent_fkine(&joints, &q);
            assert!((got - want).abs().max() < 1e-12, "angle {angle:e}");
        }
        // the derived tables: their frames sit where the common normal meets the axes, up to
        // 0.41 m / angle away (4,000 km at 1e-7 rad), so a pose carries a rounding error of about
        // 1e-16 times that distance: 1e-8 is above that for every angle here
        // (the import derives the standard table; the modified one may be refused where its
        // check at four q finds it beyond 1e-9 times the arm's size, as at 3e-8 rad here)
        for convention in [Convention::Standard, Convention::Modified] {
            let dh = match robot.dh_description(convention) {
                Ok(dh) => dh,
                Err(e) if convention == Convention::Modified => {
                    assert!(e.message.contains("does not reproduce"), "{e}");
                    continue;
                }
                Err(e) => panic!("angle {angle:e}: {e}"),
            };
            let mut worst = 0.0_f64;
            for _ in 0..200 {
                let q = rng.q(&robot);
                worst = worst.max(
                    (dh.fkine(&q).unwrap() - independent_fkine(&joints, &q))
                        .abs()
                        .max(),
                );
            }
            assert!(worst < 1e-8, "angle {angle:e} {convention:?}: {worst:e}");
        }
    }
}

#[test]
fn the_jacobian_of_a_urdf_chain_is_the_derivative_of_its_fkine() {
    let d = data();
    let robot = load(&d["robots"][0]);
    let q = [0.3, -0.5, 0.2, -1.9, 0.4, 1.7, -0.6];
    let j = robot.jacob0(&q).unwrap();
    let h = 1e-6;
    for i in 0..7 {
        let (mut a, mut b) = (q, q);
        a[i] += h;
        b[i] -= h;
        let (ta, tb) = (robot.fkine(&a).unwrap(), robot.fkine(&b).unwrap());
        for r in 0..3 {
            let dp = (ta[(r, 3)] - tb[(r, 3)]) / (2.0 * h);
            assert!((dp - j[(r, i)]).abs() < 1e-8);
        }
    }
}

#[test]
fn bad_urdfs_are_refused_by_name() {
    let joint = |body: &str| {
        format!("<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>{body}</joint></robot>")
    };
    let cases: Vec<(String, &str, &str)> = vec![
        ("".into(), "urdf", "empty"),
        ("hello".into(), "urdf", "text outside the root element: 'h'"),
        // a NUL after </robot> (as pybullet's humanoid.urdf has), which no editor shows
        (format!("{}\u{0}", joint("")), "urdf", "text outside the root element: an invisible character (code 0)"),
        // a second file's byte order mark, pasted after the first
        (format!("{}\u{feff}{}", joint(""), joint("")), "urdf", "text outside the root element: an invisible character (code 65279)"),
        (joint("")[..60].to_string(), "urdf", "cut off"),
        ("<robot><link name=\"a\"/><joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"zz\"/></joint></robot>".into(), "urdf", "child link \"zz\" is not a <link>"),
        ("<robot><link name=\"a\"/><link name=\"b\"/><joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint><joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint></robot>".into(), "urdf", "cycle"),
        ("<robot><link name=\"a\"/><link name=\"b\"/></robot>".into(), "urdf", "2 root links (\"a\", \"b\")"),
        (joint("<origin xyz=\"NaN 0 0\"/>"), "urdf", "<origin xyz>: \"NaN\" is not a finite number"),
        (joint("<origin xyz=\"0 1e999 0\"/>"), "urdf", "\"1e999\" is not a finite number"),
        (joint("<origin rpy=\"0 0\"/>"), "urdf", "needs three numbers"),
        (joint("<axis xyz=\"0 0 0\"/>"), "urdf", "the axis is zero"),
        (joint("<limit lower=\"1\" upper=\"-1\"/>"), "urdf", "lower 1 is above upper -1"),
        (joint("<mimic joint=\"k\"/>"), "urdf", "mimics joint \"k\""),
        (joint("").replace("revolute", "floating"), "urdf", "a floating joint is on the chain"),
        (joint("").replace("revolute", "planar"), "urdf", "a planar joint is on the chain"),
        (joint("").replace("revolute", "hinge"), "urdf", "unknown joint type \"hinge\""),
        ("<sdf/>".into(), "urdf", "not <robot>"),
        ("<robot><link name=\"a\"/><link name=\"a\"/></robot>".into(), "urdf", "defined twice"),
        // an empty name (no joint could name the link) and an empty type
        ("<robot><link name=\"\"/></robot>".into(), "urdf", "<link name=\"\">: needs a name=\"...\" attribute"),
        (joint("").replace("revolute", ""), "urdf", "needs a type=\"...\" attribute"),
        // one element with 200,000 attributes: refused at the 65th (each is compared with the
        // earlier ones, which took 70 s natively at this size)
        (joint(&format!("<axis {}/>", (0..200_000).map(|i| format!("a{i}=\"\" ")).collect::<String>())), "urdf", "more than 64 attributes"),
        // the same joint name twice; a link with two parents; a cycle below a root; a joint to itself
        (joint("").replace("</robot>", "<link name=\"c\"/><joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"c\"/></joint></robot>"), "urdf", "joint \"j\" is defined twice"),
        (joint("").replace("</robot>", "<link name=\"c\"/><joint name=\"k\" type=\"fixed\"><parent link=\"c\"/><child link=\"b\"/></joint></robot>"), "urdf", "link \"b\" is the child of joint \"j\" and of joint \"k\""),
        (joint("").replace("</robot>", "<link name=\"c\"/><link name=\"d\"/><joint name=\"k\" type=\"fixed\"><parent link=\"c\"/><child link=\"d\"/></joint><joint name=\"m\" type=\"fixed\"><parent link=\"d\"/><child link=\"c\"/></joint></robot>"), "urdf", "the joints form a cycle through link \"c\""),
        ("<robot><link name=\"a\"/><joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"a\"/></joint></robot>".into(), "urdf", "joins link \"a\" to itself"),
        (joint("").replace("revolute", "fixed"), "urdf", "no movable joint"),
    ];
    // a second root at the very end is not "cut off"
    let e = robot_from_urdf(&format!("{}<robot/>", joint("")), None, None).unwrap_err();
    assert!(
        e.message.contains("a second root element") && !e.message.contains("cut off"),
        "{e}"
    );
    for (text, arg, want) in &cases {
        let e = robot_from_urdf(text, None, None).unwrap_err();
        assert_eq!(&e.arg, arg, "{text}");
        assert!(e.message.contains(want), "{text}\n  gave: {}", e.message);
    }
    let ok = joint("");
    let e = robot_from_urdf(&ok, None, Some("nowhere")).unwrap_err();
    assert_eq!(e.arg, "options.tip");
    assert!(e.message.contains("\"nowhere\" is not a link") && e.message.contains("\"a\", \"b\""));
    let e = robot_from_urdf(&ok, Some("b"), Some("a")).unwrap_err();
    assert!(e.message.contains("not below the base link"), "{e}");
    let huge = " ".repeat(armature::limits::MAX_URDF_LENGTH + 1);
    let e = robot_from_urdf(&huge, None, None).unwrap_err();
    assert!(e.message.contains("at most"), "{e}");
    // and a good one still reads after all that
    assert_eq!(robot_from_urdf(&ok, None, None).unwrap().dof(), 1);
}

/// A file of 20,000 links: a revolute joint, then a chain of 20,000 fixed joints 1 mm apart along
/// x, and 20,000 more links hung off the base (a gripper's worth of branches, many times over).
/// It reads, and the tip's pose is the independent sum of the offsets. (Searching the joints by
/// name at every step of every walk up the tree made this take minutes; the hash table and the
/// walks that stop where earlier ones did make it a fraction of a second.)
#[test]
fn a_file_of_tens_of_thousands_of_links_reads_and_its_deep_chain_is_right() {
    let n = 20_000;
    let mut t = String::from("<robot name=\"deep\"><link name=\"base\"/><link name=\"l0\"/><joint name=\"q\" type=\"revolute\"><parent link=\"base\"/><child link=\"l0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\"/></joint>\n");
    for i in 1..=n {
        t += &format!("<link name=\"l{i}\"/><joint name=\"f{i}\" type=\"fixed\"><parent link=\"l{}\"/><child link=\"l{i}\"/><origin xyz=\"0.001 0 0\"/></joint>\n", i - 1);
        t += &format!("<link name=\"side{i}\"/><joint name=\"s{i}\" type=\"fixed\"><parent link=\"base\"/><child link=\"side{i}\"/></joint>\n");
    }
    t += "</robot>";
    let tip = format!("l{n}");
    let robot = robot_from_urdf(&t, None, Some(&tip)).unwrap();
    assert_eq!(robot.dof(), 1);
    let q = 0.7_f64;
    let pose = robot.fkine(&[q]).unwrap();
    // the chain turns about z by q at l0, then runs n mm along the turned x
    let reach = n as f64 * 0.001;
    assert!(
        (pose[(0, 3)] - reach * q.cos()).abs() < 1e-9
            && (pose[(1, 3)] - reach * q.sin()).abs() < 1e-9,
        "{pose}"
    );
    // without a tip the 20,001 leaves are counted and the first few listed
    let e = robot_from_urdf(&t, None, None).unwrap_err();
    assert!(
        e.message.contains("has 20001 leaves") && e.message.contains("and 19993 more"),
        "{e}"
    );
}
