#![cfg(not(target_arch = "wasm32"))]
//! The reference vectors (scipy, roboticstoolbox-python, modern_robotics), natively.
//! Read from `tests/data/` (see its README for where they come from).

use armature::chain::{Robot, TaskRows};
use armature::orientation::*;
use armature::transform::*;
use nalgebra::{Matrix3, Matrix4, Vector3, Vector6};
use serde_json::Value;
use std::path::PathBuf;

fn load(name: &str) -> Value {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name);
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    serde_json::from_str(&text).unwrap()
}

fn nums(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn rows3(v: &Value) -> Matrix3<f64> {
    let r: Vec<Vec<f64>> = v.as_array().unwrap().iter().map(nums).collect();
    Matrix3::from_fn(|i, j| r[i][j])
}

fn rows(v: &Value) -> nalgebra::DMatrix<f64> {
    let r: Vec<Vec<f64>> = v.as_array().unwrap().iter().map(nums).collect();
    nalgebra::DMatrix::from_fn(r.len(), r[0].len(), |i, j| r[i][j])
}

fn rows4(v: &Value) -> Matrix4<f64> {
    let m = rows(v);
    Matrix4::from_fn(|i, j| m[(i, j)])
}

fn wrap(x: f64) -> f64 {
    x.sin().atan2(x.cos())
}

#[test]
fn euler_vectors_from_scipy_all_24_sequences() {
    let v = load("rotations.json");
    let mut n = 0;
    for c in v["euler"].as_array().unwrap() {
        let seq = EulerSequence::parse(c["seq"].as_str().unwrap()).unwrap();
        let a = nums(&c["angles"]);
        let r = rows3(&c["R"]);
        let got = euler_to_rotation(seq, [a[0], a[1], a[2]]);
        assert!((got.matrix() - r).abs().max() < 1e-12, "{c}");
        let back = rotation_to_euler(seq, &nalgebra::Rotation3::from_matrix_unchecked(r));
        let again = euler_to_rotation(seq, back.angles);
        assert!((again.matrix() - r).abs().max() < 1e-10, "{c}");
        if c["degenerate"].as_bool() == Some(true) {
            assert!(back.gimbal_lock, "gimbal lock not reported: {c}");
        } else {
            for (got, want) in back.angles.iter().zip(&a) {
                assert!(wrap(got - want).abs() < 1e-9, "{c} got {:?}", back.angles);
            }
        }
        n += 1;
    }
    assert_eq!(n, 336);
}

#[test]
fn quaternion_and_axis_angle_vectors() {
    let v = load("rotations.json");
    for c in v["quaternion"].as_array().unwrap() {
        let q = nums(&c["q"]);
        let r = rows3(&c["R"]);
        let u = unit_quaternion(
            "q",
            &nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]),
            true,
        )
        .unwrap();
        assert!((quaternion_to_rotation(&u).matrix() - r).abs().max() < 1e-12);
        let back = quaternion_to_array(
            rotation_to_quaternion(&nalgebra::Rotation3::from_matrix_unchecked(r)).quaternion(),
        );
        let d = (0..4).map(|i| (back[i] - q[i]).abs()).fold(0.0, f64::max);
        let dn = (0..4).map(|i| (back[i] + q[i]).abs()).fold(0.0, f64::max);
        assert!(
            d < 1e-9 || (q[0].abs() < 1e-9 && dn < 1e-9),
            "{c}: {back:?}"
        );
    }
    for c in v["axis_angle"].as_array().unwrap() {
        let ax = nums(&c["axis"]);
        let angle = c["angle"].as_f64().unwrap();
        let r = rows3(&c["R"]);
        let got = axis_angle_to_rotation(&Vector3::new(ax[0], ax[1], ax[2]), angle).unwrap();
        assert!((got.matrix() - r).abs().max() < 1e-12);
        let (a2, t2) = rotation_to_axis_angle(&nalgebra::Rotation3::from_matrix_unchecked(r));
        assert!((t2 - angle).abs() < 1e-9);
        if angle > 1e-6 {
            let want = Vector3::new(ax[0], ax[1], ax[2]);
            assert!(
                (a2 - want).norm() < 1e-7
                    || (std::f64::consts::PI - angle < 1e-6 && (a2 + want).norm() < 1e-7)
            );
        }
    }
    for c in v["quaternion_product"].as_array().unwrap() {
        let (a, b, ab) = (nums(&c["a"]), nums(&c["b"]), nums(&c["ab"]));
        let p = quaternion_multiply(
            &nalgebra::Quaternion::new(a[0], a[1], a[2], a[3]),
            &nalgebra::Quaternion::new(b[0], b[1], b[2], b[3]),
        );
        let p = quaternion_to_array(&p);
        // scipy returns the product with w >= 0; q and -q are the same rotation
        let same = (0..4).all(|i| (p[i] - ab[i]).abs() < 1e-12)
            || (0..4).all(|i| (p[i] + ab[i]).abs() < 1e-12);
        assert!(same, "{c}: {p:?}");
    }
}

#[test]
fn se3_vectors_from_modern_robotics() {
    let v = load("se3.json");
    for c in v["exp"].as_array().unwrap() {
        let (w, vl) = (nums(&c["omega"]), nums(&c["v"]));
        let t = rows4(&c["T"]);
        let got = exp_se3(&Vector6::new(vl[0], vl[1], vl[2], w[0], w[1], w[2]));
        assert!((got - t).abs().max() < 1e-10);
        assert!((exp_se3(&log_se3(&t)) - t).abs().max() < 1e-10);
        assert!((transform_inverse(&t) - rows4(&c["T_inv"])).abs().max() < 1e-10);
    }
}

#[test]
fn robot_vectors_from_the_robotics_toolbox() {
    let v = load("robots.json");
    let mut cases = 0;
    for entry in v.as_array().unwrap() {
        let description: armature::value::Value =
            serde_json::from_value(entry["robot"].clone()).unwrap();
        let r = Robot::from_value(&description).unwrap();
        for c in entry["cases"].as_array().unwrap() {
            let q = nums(&c["q"]);
            let name = &r.name;
            assert!(
                (r.fkine(&q).unwrap() - rows4(&c["T"])).abs().max() < 1e-10,
                "{name} fkine"
            );
            let frames = r.fkine_all(&q).unwrap();
            for (f, want) in frames.iter().zip(c["frames"].as_array().unwrap()) {
                assert!((f - rows4(want)).abs().max() < 1e-10, "{name} fkineAll");
            }
            assert!(
                (r.jacob0(&q).unwrap() - rows(&c["jacob0"])).abs().max() < 1e-10,
                "{name} jacob0"
            );
            assert!(
                (r.jacobe(&q).unwrap() - rows(&c["jacobe"])).abs().max() < 1e-10,
                "{name} jacobe"
            );
            // the toolbox judges all six rows (0 below 6 joints); by default the same for 6+
            // joints, while arms with fewer are judged on their task rows (Robot::task_rows)
            let want = c["manipulability"].as_f64().unwrap();
            let all = r.manipulability_in(&q, Some(TaskRows::ALL)).unwrap();
            assert!((all - want).abs() < 1e-9, "{name} manipulability");
            if r.dof() >= 6 {
                assert!(
                    (r.manipulability(&q).unwrap() - want).abs() < 1e-9,
                    "{name} default rows"
                );
            }
            cases += 1;
        }
    }
    assert_eq!(cases, 196);
}

#[test]
fn presets_match_the_toolbox_models_in_the_vectors() {
    let v = load("robots.json");
    let pairs = [
        ("Puma 560", "puma560"),
        ("Puma 560", "puma560_modified"),
        ("Panda", "panda"),
        ("Stanford arm", "stanford"),
        ("Planar 3 link", "planar3"),
        ("Cobra600", "cobra600"),
    ];
    for (vector_name, preset_name) in pairs {
        let entry = v
            .as_array()
            .unwrap()
            .iter()
            .find(|e| e["robot"]["name"] == vector_name)
            .unwrap();
        let r = armature::chain::presets::preset(preset_name).unwrap();
        for c in entry["cases"].as_array().unwrap() {
            let q = nums(&c["q"]);
            assert!(
                (r.fkine(&q).unwrap() - rows4(&c["T"])).abs().max() < 1e-10,
                "{preset_name}"
            );
            assert!(
                (r.jacob0(&q).unwrap() - rows(&c["jacob0"])).abs().max() < 1e-10,
                "{preset_name}"
            );
        }
    }
}
