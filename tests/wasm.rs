//! The core through the real wasm boundary, under `wasm-pack test --node`: the reference vectors
//! through the JS-facing functions, and a broad set of bad inputs that must each throw an Error
//! naming the argument, after which the same instance must still answer correctly.
#![cfg(target_arch = "wasm32")]

use armature::binding::orientation as o;
use armature::binding::robot::JsRobot;
use armature::binding::transform as t;
use js_sys::{Float64Array, JSON};
use wasm_bindgen::{JsError, JsValue};
use wasm_bindgen_test::*;

const ROTATIONS: &str = include_str!("data/rotations.json");
const SE3: &str = include_str!("data/se3.json");
const ROBOTS: &str = include_str!("data/robots.json");

fn js(text: &str) -> JsValue {
    JSON::parse(text).expect("test input is valid JSON")
}

fn get(v: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(v, &JsValue::from_str(key)).unwrap()
}

/// Nested rows (as in the vector files) to column-major numbers.
fn cm(rows: &JsValue) -> Vec<f64> {
    let r: Vec<Vec<f64>> = js_sys::Array::from(rows)
        .iter()
        .map(|row| {
            js_sys::Array::from(&row)
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        })
        .collect();
    let (n, m) = (r.len(), r[0].len());
    (0..m)
        .flat_map(|j| (0..n).map(move |i| (i, j)))
        .map(|(i, j)| r[i][j])
        .collect()
}

fn maxdiff(a: &Float64Array, b: &[f64]) -> f64 {
    let a = a.to_vec();
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn message(e: JsError) -> String {
    let v: JsValue = e.into();
    js_sys::Error::from(v).message().into()
}

fn expect_err<T>(r: Result<T, JsError>, arg: &str, what: &str) {
    match r {
        Ok(_) => panic!("{what}: expected an Error naming {arg:?}, got a value"),
        Err(e) => {
            let m = message(e);
            assert!(
                m.starts_with(&format!("{arg}:"))
                    || m.starts_with(&format!("{arg}["))
                    || m.starts_with(&format!("{arg}.")),
                "{what}: message {m:?} does not name {arg:?}"
            );
        }
    }
}

#[wasm_bindgen_test]
fn rotation_vectors_through_the_binding() {
    let v = js(ROTATIONS);
    let euler = js_sys::Array::from(&get(&v, "euler"));
    for c in euler.iter() {
        let seq = get(&c, "seq").as_string().unwrap();
        let r = cm(&get(&c, "R"));
        assert!(
            maxdiff(
                &o::euler_to_matrix(JsValue::from_str(&seq), get(&c, "angles")).unwrap(),
                &r
            ) < 1e-9,
            "{seq}"
        );
        let back =
            o::matrix_to_euler(JsValue::from_str(&seq), Float64Array::from(&r[..]).into()).unwrap();
        assert!(
            maxdiff(
                &o::euler_to_matrix(JsValue::from_str(&seq), back.into()).unwrap(),
                &r
            ) < 1e-9,
            "{seq}"
        );
    }
    for c in js_sys::Array::from(&get(&v, "quaternion")).iter() {
        let r = cm(&get(&c, "R"));
        assert!(maxdiff(&o::quaternion_to_matrix(get(&c, "q")).unwrap(), &r) < 1e-9);
    }
    for c in js_sys::Array::from(&get(&v, "axis_angle")).iter() {
        let r = cm(&get(&c, "R"));
        assert!(
            maxdiff(
                &o::axis_angle_to_matrix(get(&c, "axis"), get(&c, "angle")).unwrap(),
                &r
            ) < 1e-9
        );
    }
    assert_eq!(euler.length(), 336);
}

#[wasm_bindgen_test]
fn se3_and_robot_vectors_through_the_binding() {
    for c in js_sys::Array::from(&get(&js(SE3), "exp")).iter() {
        let tw: Vec<f64> = js_sys::Array::from(&get(&c, "v"))
            .concat(&js_sys::Array::from(&get(&c, "omega")))
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        let want = cm(&get(&c, "T"));
        assert!(
            maxdiff(
                &t::exp_se3(Float64Array::from(&tw[..]).into()).unwrap(),
                &want
            ) < 1e-9
        );
        assert!(
            maxdiff(
                &t::transform_inverse(get(&c, "T")).unwrap(),
                &cm(&get(&c, "T_inv"))
            ) < 1e-9
        );
    }
    let mut n = 0;
    for entry in js_sys::Array::from(&js(ROBOTS)).iter() {
        let r = JsRobot::new(get(&entry, "robot")).unwrap();
        for c in js_sys::Array::from(&get(&entry, "cases")).iter() {
            assert!(maxdiff(&r.fkine(get(&c, "q"), None).unwrap(), &cm(&get(&c, "T"))) < 1e-9);
            assert!(
                maxdiff(
                    &r.jacob0(get(&c, "q"), None).unwrap(),
                    &cm(&get(&c, "jacob0"))
                ) < 1e-9
            );
            assert!(
                // over all six rows, the toolbox's measure (0 below 6 joints); by default the same
                // for 6+ joints (arms with fewer are judged on their task rows)
                (r.manipulability(get(&c, "q"), Some(JsValue::from_str("all")))
                    .unwrap()
                    - get(&c, "manipulability").as_f64().unwrap())
                .abs()
                    < 1e-8
            );
            n += 1;
        }
    }
    assert_eq!(n, 196);
}

#[wasm_bindgen_test]
fn bad_input_throws_errors_naming_the_argument_and_the_instance_survives() {
    let rot = || js("[[1,0,0],[0,1,0],[0,0,1]]");
    // orientation
    expect_err(
        o::euler_to_matrix(JsValue::from_str("XXY"), js("[1,2,3]")),
        "seq",
        "repeated axis",
    );
    expect_err(
        o::euler_to_matrix(JsValue::from_str("ZYQ"), js("[1,2,3]")),
        "seq",
        "unknown letter",
    );
    expect_err(
        o::euler_to_matrix(JsValue::from_str("ZyX"), js("[1,2,3]")),
        "seq",
        "mixed case",
    );
    expect_err(
        o::euler_to_matrix(JsValue::from_str("ZYX"), js("[1,2]")),
        "angles",
        "short angles",
    );
    expect_err(
        o::euler_to_matrix(JsValue::from_str("ZYX"), js("[1,\"a\",2]")),
        "angles",
        "string angle",
    );
    expect_err(
        o::euler_to_matrix(JsValue::from_str("ZYX"), JsValue::from_f64(f64::NAN)),
        "angles",
        "number for array",
    );
    expect_err(
        o::euler_to_matrix(JsValue::from_str("ZYX"), JsValue::UNDEFINED),
        "angles",
        "undefined angles",
    );
    expect_err(
        o::euler_to_matrix(
            JsValue::from_str("ZYX"),
            Float64Array::from(&[1.0, f64::NAN, 0.0][..]).into(),
        ),
        "angles",
        "NaN in typed array",
    );
    expect_err(
        o::matrix_to_euler(JsValue::from_str("ZYX"), js("[[2,0,0],[0,1,0],[0,0,1]]")),
        "R",
        "scaled matrix",
    );
    expect_err(
        o::matrix_to_euler(JsValue::from_str("ZYX"), js("[[-1,0,0],[0,1,0],[0,0,1]]")),
        "R",
        "reflection",
    );
    expect_err(
        o::matrix_to_euler(JsValue::from_str("ZYX"), js("[1,0,0,0,1,0,0,0]")),
        "R",
        "8 numbers",
    );
    expect_err(
        o::matrix_to_euler(JsValue::from_str("ZYX"), js("[[1,0],[0,1],[0,0]]")),
        "R",
        "short rows",
    );
    expect_err(o::matrix_to_quaternion(js("{\"a\":1}")), "R", "object");
    expect_err(
        o::quaternion_to_matrix(js("[0,0,0,0]")),
        "q",
        "zero quaternion",
    );
    expect_err(o::quaternion_to_matrix(js("[2,0,0,0]")), "q", "not unit");
    expect_err(o::quaternion_to_matrix(js("[1,0,0]")), "q", "3 numbers");
    expect_err(
        o::quaternion_multiply(js("[1,0,0,0]"), js("[1,0,0]")),
        "b",
        "short b",
    );
    expect_err(o::quaternion_inverse(js("[0,0,0,0]")), "q", "zero inverse");
    expect_err(
        o::axis_angle_to_matrix(js("[0,0,0]"), JsValue::from_f64(1.0)),
        "axis",
        "zero axis",
    );
    expect_err(
        o::axis_angle_to_matrix(js("[1,0,0]"), JsValue::from_f64(f64::INFINITY)),
        "angle",
        "infinite angle",
    );
    expect_err(
        o::matrix_to_axis_angle(js("[[1,1,0],[0,1,0],[0,0,1]]")),
        "R",
        "sheared",
    );
    expect_err(
        o::rpy_to_matrix(js("[0,0,0]"), Some(JsValue::from_str("zxz"))),
        "order",
        "unknown rpy order",
    );
    expect_err(
        o::direction_cosine_matrix(rot(), js("[[1,0,0],[0,1,0],[0,0,-1]]")),
        "bAxes",
        "left-handed axes",
    );
    // transforms
    expect_err(t::exp_se3(js("[1,2,3]")), "twist", "short twist");
    expect_err(
        t::log_se3(js("[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0.5,0,1]]")),
        "T",
        "bad bottom row",
    );
    expect_err(
        t::transform_inverse(js("[[1,0,0,0],[0,2,0,0],[0,0,1,0],[0,0,0,1]]")),
        "T",
        "scaled rotation block",
    );
    expect_err(
        t::transform_point(
            js("[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]"),
            js("[1,2,3,0]"),
        ),
        "p",
        "point at infinity",
    );
    expect_err(
        t::classify_transform(js("[[0,0,0],[0,0,0],[0,0,0]]"), None),
        "H",
        "singular",
    );
    // robots
    expect_err(
        JsRobot::new(JsValue::UNDEFINED),
        "description",
        "undefined description",
    );
    expect_err(JsRobot::new(js("{}")), "convention", "empty description");
    expect_err(
        JsRobot::new(js("{\"convention\":\"standard\",\"links\":[]}")),
        "links",
        "no links",
    );
    expect_err(
        JsRobot::new(js(
            "{\"convention\":\"standard\",\"links\":[{\"joint\":\"X\"}]}",
        )),
        "links[0].joint",
        "unknown joint type",
    );
    expect_err(
        JsRobot::new(js(
            "{\"convention\":\"standard\",\"links\":[{},{\"qlim\":[1,-1]}]}",
        )),
        "links[1].qlim",
        "reversed limits",
    );
    expect_err(
        JsRobot::new(js(
            "{\"convention\":\"standard\",\"links\":[{\"a\":\"long\"}]}",
        )),
        "links[0].a",
        "string parameter",
    );
    expect_err(
        JsRobot::new(js("{\"convention\":\"dh\",\"links\":[{}]}")),
        "convention",
        "unknown convention",
    );
    expect_err(JsRobot::new(js("{\"convention\":\"standard\",\"links\":[{}],\"tool\":[[1,0,0,0],[0,1,0,0],[0,0,3,0],[0,0,0,1]]}")), "tool", "non-rigid tool");
    expect_err(
        JsRobot::new(js("{\"convention\":\"standard\",\"links\":\"RRR\"}")),
        "links",
        "links as string",
    );
    expect_err(
        JsRobot::preset(JsValue::from_str("puma")),
        "name",
        "unknown preset",
    );

    let puma = JsRobot::preset(JsValue::from_str("puma560")).unwrap();
    expect_err(puma.fkine(js("[0,0,0]"), None), "q", "short q");
    expect_err(puma.fkine(js("[0,0,0,0,0,null]"), None), "q", "null in q");
    expect_err(
        puma.fkine(JsValue::from_str("000000"), None),
        "q",
        "string q",
    );
    expect_err(puma.fkine(JsValue::UNDEFINED, None), "q", "undefined q");
    expect_err(
        puma.jacob0(
            Float64Array::from(&[0.0, 0.0, 0.0, 0.0, 0.0, f64::NAN][..]).into(),
            None,
        ),
        "q",
        "NaN q",
    );
    expect_err(puma.fkine_all(js("[0,0,0,0,0,0,0]"), None), "q", "long q");
    expect_err(
        puma.converted(JsValue::from_str("craig")),
        "convention",
        "unknown conversion target",
    );
    let out = || JsValue::from(Float64Array::new_with_length(16));
    let qs = |n: usize| JsValue::from(Float64Array::new_with_length(n as u32));
    expect_err(
        puma.fkine_batch(qs(5), Some(out())),
        "qs",
        "batch not a multiple of dof",
    );
    expect_err(
        puma.fkine_batch(qs(12), Some(out())),
        "out",
        "batch output too short",
    );
    expect_err(
        puma.fkine(qs(6), Some(js("[0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0]"))),
        "out",
        "plain Array as out",
    );

    // the same instance still answers, and answers right (roboticstoolbox-python's value at q = 0)
    let entry = js_sys::Array::from(&js(ROBOTS)).get(0);
    let case0 = js_sys::Array::from(&get(&entry, "cases")).get(0);
    assert!(
        maxdiff(
            &puma.fkine(get(&case0, "q"), None).unwrap(),
            &cm(&get(&case0, "T"))
        ) < 1e-9
    );
    assert!(
        maxdiff(
            &o::euler_to_matrix(JsValue::from_str("ZYX"), js("[0,0,0]")).unwrap(),
            &cm(&rot())
        ) < 1e-15
    );
}
