//! Ready-made robots with their sources and named configurations (as the Robotics Toolbox names
//! them: `qz` zero angles, `qr` ready, `qn` nominal, `qs` stretched, ...).

use crate::chain::robot::Robot;
use crate::error::{Error, Result};
use serde_json::{json, Value};
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;

/// The preset names, in the order the page lists them.
pub fn preset_names() -> &'static [&'static str] {
    &["puma560", "puma560_modified", "panda", "ur5", "irb140", "stanford", "cobra600", "planar2", "planar3", "rrp"]
}

fn description(name: &str) -> Option<Value> {
    let r = |a: f64, alpha: f64, d: f64, theta: f64, lo: f64, hi: f64| json!({"joint": "R", "a": a, "alpha": alpha, "d": d, "theta": theta, "qlim": [lo, hi]});
    let p = |a: f64, alpha: f64, d: f64, theta: f64, lo: f64, hi: f64| json!({"joint": "P", "a": a, "alpha": alpha, "d": d, "theta": theta, "qlim": [lo, hi]});
    let h = PI / 2.0;
    Some(match name {
        "puma560" => json!({
            "name": "Puma 560", "convention": "standard",
            "source": "roboticstoolbox-python 1.5 models.DH.Puma560 (Corke), pedestal 0.672 m on link 1",
            "links": [
                r(0.0, h, 0.67183, 0.0, -160.0 * DEG, 160.0 * DEG),
                r(0.4318, 0.0, 0.0, 0.0, -45.0 * DEG, 225.0 * DEG),
                r(0.0203, -h, 0.15005, 0.0, -225.0 * DEG, 45.0 * DEG),
                r(0.0, h, 0.4318, 0.0, -110.0 * DEG, 170.0 * DEG),
                r(0.0, -h, 0.0, 0.0, -100.0 * DEG, 100.0 * DEG),
                r(0.0, 0.0, 0.0, 0.0, -266.0 * DEG, 266.0 * DEG),
            ],
            "configurations": {"qz": vec![0.0; 6], "qr": [0.0, h, -h, 0.0, 0.0, 0.0], "qs": [0.0, 0.0, -h, 0.0, 0.0, 0.0], "qn": [0.0, PI / 4.0, PI, 0.0, PI / 4.0, 0.0]}
        }),
        "puma560_modified" => json!({
            "name": "Puma 560 (modified DH)", "convention": "modified",
            "source": "Craig, Introduction to Robotics (3rd ed.) / Armstrong-Khatib-Burdick frames: the lecture's table read as a_{i-1}, alpha_{i-1} (ERRATA 6), with alpha_1 = +90 deg so that each joint turns the same way as in the standard-DH preset (Craig's -90 deg reverses joints 2 and 3); lengths of roboticstoolbox-python's Puma560, its 0.672 m pedestal in the base",
            "links": [
                r(0.0, 0.0, 0.0, 0.0, -160.0 * DEG, 160.0 * DEG),
                r(0.0, h, 0.0, 0.0, -45.0 * DEG, 225.0 * DEG),
                r(0.4318, 0.0, 0.15005, 0.0, -225.0 * DEG, 45.0 * DEG),
                r(0.0203, -h, 0.4318, 0.0, -110.0 * DEG, 170.0 * DEG),
                r(0.0, h, 0.0, 0.0, -100.0 * DEG, 100.0 * DEG),
                r(0.0, -h, 0.0, 0.0, -266.0 * DEG, 266.0 * DEG),
            ],
            "base": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.67183], [0, 0, 0, 1]],
            "configurations": {"qz": vec![0.0; 6], "qr": [0.0, h, -h, 0.0, 0.0, 0.0], "qs": [0.0, 0.0, -h, 0.0, 0.0, 0.0], "qn": [0.0, PI / 4.0, PI, 0.0, PI / 4.0, 0.0]}
        }),
        "panda" => json!({
            "name": "Panda", "convention": "modified",
            "source": "roboticstoolbox-python 1.5 models.DH.Panda (Franka Emika datasheet), flange tool 0.107 m + gripper 0.103 m",
            "links": [
                r(0.0, 0.0, 0.333, 0.0, -2.8973, 2.8973),
                r(0.0, -h, 0.0, 0.0, -1.7628, 1.7628),
                r(0.0, h, 0.316, 0.0, -2.8973, 2.8973),
                r(0.0825, h, 0.0, 0.0, -3.0718, -0.0698),
                r(-0.0825, -h, 0.384, 0.0, -2.8973, 2.8973),
                r(0.0, h, 0.0, 0.0, -0.0175, 3.7525),
                r(0.088, h, 0.107, 0.0, -2.8973, 2.8973),
            ],
            "tool": [[0.7071067811865476, 0.7071067811865475, 0.0, 0.0], [-0.7071067811865475, 0.7071067811865476, 0.0, 0.0], [0.0, 0.0, 1.0, 0.103], [0.0, 0.0, 0.0, 1.0]],
            "configurations": {"qz": vec![0.0; 7], "qr": [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, PI / 4.0]}
        }),
        "ur5" => json!({
            "name": "UR5", "convention": "standard",
            "source": "roboticstoolbox-python 1.5 models.DH.UR5 (Universal Robots DH parameters); limits +-360 deg from the UR5 datasheet",
            "links": [
                r(0.0, h, 0.089459, 0.0, -2.0 * PI, 2.0 * PI),
                r(-0.425, 0.0, 0.0, 0.0, -2.0 * PI, 2.0 * PI),
                r(-0.39225, 0.0, 0.0, 0.0, -2.0 * PI, 2.0 * PI),
                r(0.0, h, 0.10915, 0.0, -2.0 * PI, 2.0 * PI),
                r(0.0, -h, 0.09465, 0.0, -2.0 * PI, 2.0 * PI),
                r(0.0, 0.0, 0.0823, 0.0, -2.0 * PI, 2.0 * PI),
            ],
            "configurations": {"qz": vec![0.0; 6], "qr": [PI, 0.0, 0.0, 0.0, h, 0.0]}
        }),
        "irb140" => json!({
            "name": "IRB 140", "convention": "standard",
            "source": "roboticstoolbox-python 1.5 models.DH.IRB140 (ABB IRB 140 data sheet, ARTE parameters)",
            "links": [
                r(0.070, -h, 0.352, 0.0, -180.0 * DEG, 180.0 * DEG),
                r(0.360, 0.0, 0.0, 0.0, -100.0 * DEG, 100.0 * DEG),
                r(0.0, -h, 0.0, 0.0, -220.0 * DEG, 60.0 * DEG),
                r(0.0, h, 0.380, 0.0, -200.0 * DEG, 200.0 * DEG),
                r(0.0, -h, 0.0, 0.0, -120.0 * DEG, 120.0 * DEG),
                r(0.0, 0.0, 0.065, 0.0, -400.0 * DEG, 400.0 * DEG),
            ],
            "configurations": {"qz": vec![0.0; 6], "qd": [0.0, -90.0 * DEG, 180.0 * DEG, 0.0, 0.0, -90.0 * DEG], "qr": [0.0, -90.0 * DEG, 90.0 * DEG, 0.0, 90.0 * DEG, -90.0 * DEG]}
        }),
        "stanford" => json!({
            "name": "Stanford arm", "convention": "standard",
            "source": "roboticstoolbox-python 1.5 models.DH.Stanford (Paul, Robot Manipulators, 1981); prismatic third joint",
            "links": [
                r(0.0, -h, 0.412, 0.0, -170.0 * DEG, 170.0 * DEG),
                r(0.0, h, 0.154, 0.0, -170.0 * DEG, 170.0 * DEG),
                p(0.0203, 0.0, 0.0, -h, 12.0 * 0.0254, 50.0 * 0.0254),
                r(0.0, -h, 0.0, 0.0, -170.0 * DEG, 170.0 * DEG),
                r(0.0, h, 0.0, 0.0, -90.0 * DEG, 90.0 * DEG),
                r(0.0, 0.0, 0.0, 0.0, -170.0 * DEG, 170.0 * DEG),
            ],
            "configurations": {"qz": vec![0.0; 6]}
        }),
        "cobra600" => json!({
            "name": "Cobra 600", "convention": "standard",
            "source": "roboticstoolbox-python 1.5 models.DH.Cobra600 (Adept Cobra s600 SCARA)",
            "links": [
                r(0.325, 0.0, 0.387, 0.0, -50.0 * DEG, 50.0 * DEG),
                r(0.275, PI, 0.0, 0.0, -88.0 * DEG, 88.0 * DEG),
                p(0.0, 0.0, 0.0, 0.0, 0.0, 0.210),
                json!({"joint": "R", "a": 0.0, "alpha": 0.0, "d": 0.0, "theta": 0.0}),
            ],
            "configurations": {"qz": vec![0.0; 4]}
        }),
        "planar2" => json!({
            "name": "Planar 2R", "convention": "standard",
            "source": "two unit links in the xy plane (the lecture's planar arm with L3 = 0)",
            "links": [json!({"joint": "R", "a": 1.0}), json!({"joint": "R", "a": 1.0})],
            "configurations": {"qz": [0.0, 0.0], "qn": [PI / 6.0, PI / 3.0]}
        }),
        "planar3" => json!({
            "name": "Planar 3R", "convention": "standard",
            "source": "the lecture's RRR example: a_i = L_i = 1, alpha = d = 0 (roboticstoolbox-python's Planar 3 link)",
            "links": [json!({"joint": "R", "a": 1.0}), json!({"joint": "R", "a": 1.0}), json!({"joint": "R", "a": 1.0})],
            "configurations": {"qz": [0.0, 0.0, 0.0], "qn": [PI / 6.0, PI / 4.0, -PI / 3.0]}
        }),
        "rrp" => json!({
            "name": "RRP", "convention": "standard",
            "source": "the lecture's RRP example, corrected (ERRATA 5): two unit links in the plane, then a prismatic joint whose variable is d_3 (a vertical slider, as in a SCARA)",
            "links": [json!({"joint": "R", "a": 1.0}), json!({"joint": "R", "a": 1.0}), p(0.0, 0.0, 0.0, 0.0, 0.0, 0.5)],
            "configurations": {"qz": [0.0, 0.0, 0.0], "qn": [PI / 6.0, PI / 3.0, 0.25]}
        }),
        _ => return None,
    })
}

/// A preset by name (see [`preset_names`]); the error lists the names there are.
pub fn preset(name: &str) -> Result<Robot> {
    match description(name) {
        Some(v) => Robot::from_value(&v),
        None => Err(Error::new("name", format!("unknown preset {name:?} (presets: {})", preset_names().join(", ")))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_builds_and_its_configurations_fit() {
        for name in preset_names() {
            let r = preset(name).unwrap();
            assert!(r.source.is_some(), "{name}");
            assert!(r.configuration("qz").is_some(), "{name}");
        }
        assert!(preset("puma").unwrap_err().message.contains("puma560"));
    }

    #[test]
    fn puma560_golden_values_from_the_toolbox() {
        let r = preset("puma560").unwrap();
        let qn = r.configuration("qn").unwrap().to_vec();
        let t = r.fkine(&qn).unwrap();
        let want = [0.5963, -0.15005, 0.65748];
        for i in 0..3 {
            assert!((t[(i, 3)] - want[i]).abs() < 5e-5, "{i}: {}", t[(i, 3)]);
        }
        assert!((r.manipulability(&qn).unwrap() - 0.0786).abs() < 5e-5);
        let qr = r.configuration("qr").unwrap().to_vec();
        assert_eq!(r.singularity(&qr).unwrap().rank, 5);
    }

    #[test]
    fn modified_puma_is_the_same_arm_as_the_standard_one() {
        let std = preset("puma560").unwrap();
        let m = preset("puma560_modified").unwrap();
        for k in 0..50 {
            let q: Vec<f64> = (0..6).map(|i| ((k * 5 + i) as f64 * 0.61).sin() * 2.0).collect();
            assert!((m.fkine(&q).unwrap() - std.fkine(&q).unwrap()).abs().max() < 1e-12);
        }
        assert_eq!(m.configurations, std.configurations);
    }
}
