//! Ready-made robots with their sources and named configurations (as the Robotics Toolbox names
//! them: `qz` zero angles, `qr` ready, `qn` nominal, `qs` stretched, ...).

use crate::chain::link::{Convention, Joint, Link};
use crate::chain::robot::Robot;
use crate::error::{Error, Result};
use crate::transform::trans;
use nalgebra::Matrix4;
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;
const H: f64 = PI / 2.0;
const NONE: [f64; 2] = [f64::NEG_INFINITY, f64::INFINITY];

/// One DH row: joint, a, alpha, d, theta, limits (`NONE` for none). Plain data rather than JSON
/// literals: `serde_json::json!` tables cost 34 KB of wasm (serde_json is no longer in the wasm at
/// all: see `crate::value`).
type Row = (Joint, f64, f64, f64, f64, [f64; 2]);

const R: Joint = Joint::Revolute;
const P: Joint = Joint::Prismatic;

struct Preset {
    key: &'static str,
    name: &'static str,
    convention: Convention,
    source: &'static str,
    links: &'static [Row],
    configurations: &'static [(&'static str, &'static [f64])],
}

// The toolbox's qn has q3 = pi, outside its own joint-3 limits [-225, 45] deg; -pi is the same pose
// within them, so the page opens on qn without a limit warning.
const PUMA_CONFIGS: &[(&str, &[f64])] = &[
    ("qz", &[0.0; 6]),
    ("qr", &[0.0, H, -H, 0.0, 0.0, 0.0]),
    ("qs", &[0.0, 0.0, -H, 0.0, 0.0, 0.0]),
    ("qn", &[0.0, PI / 4.0, -PI, 0.0, PI / 4.0, 0.0]),
];

const PRESETS: &[Preset] = &[
    Preset {
        key: "puma560",
        name: "Puma 560",
        convention: Convention::Standard,
        source: "roboticstoolbox-python 1.5 models.DH.Puma560 (Corke), pedestal 0.672 m on link 1",
        links: &[
            (R, 0.0, H, 0.67183, 0.0, [-160.0 * DEG, 160.0 * DEG]),
            (R, 0.4318, 0.0, 0.0, 0.0, [-45.0 * DEG, 225.0 * DEG]),
            (R, 0.0203, -H, 0.15005, 0.0, [-225.0 * DEG, 45.0 * DEG]),
            (R, 0.0, H, 0.4318, 0.0, [-110.0 * DEG, 170.0 * DEG]),
            (R, 0.0, -H, 0.0, 0.0, [-100.0 * DEG, 100.0 * DEG]),
            (R, 0.0, 0.0, 0.0, 0.0, [-266.0 * DEG, 266.0 * DEG]),
        ],
        configurations: PUMA_CONFIGS,
    },
    Preset {
        key: "puma560_modified",
        name: "Puma 560 (modified DH)",
        convention: Convention::Modified,
        source: "Craig, Introduction to Robotics (3rd ed.) / Armstrong-Khatib-Burdick frames: the lecture's table read as a_{i-1}, alpha_{i-1} (ERRATA 6), with alpha_1 = +90 deg so that each joint turns the same way as in the standard-DH preset (Craig's -90 deg reverses joints 2 and 3); lengths of roboticstoolbox-python's Puma560, its 0.672 m pedestal in the base",
        links: &[
            (R, 0.0, 0.0, 0.0, 0.0, [-160.0 * DEG, 160.0 * DEG]),
            (R, 0.0, H, 0.0, 0.0, [-45.0 * DEG, 225.0 * DEG]),
            (R, 0.4318, 0.0, 0.15005, 0.0, [-225.0 * DEG, 45.0 * DEG]),
            (R, 0.0203, -H, 0.4318, 0.0, [-110.0 * DEG, 170.0 * DEG]),
            (R, 0.0, H, 0.0, 0.0, [-100.0 * DEG, 100.0 * DEG]),
            (R, 0.0, -H, 0.0, 0.0, [-266.0 * DEG, 266.0 * DEG]),
        ],
        configurations: PUMA_CONFIGS,
    },
    Preset {
        key: "panda",
        name: "Panda",
        convention: Convention::Modified,
        source: "roboticstoolbox-python 1.5 models.DH.Panda (Franka Emika datasheet), flange 0.107 m in link 7, gripper 0.103 m and -45 deg in the tool",
        links: &[
            (R, 0.0, 0.0, 0.333, 0.0, [-2.8973, 2.8973]),
            (R, 0.0, -H, 0.0, 0.0, [-1.7628, 1.7628]),
            (R, 0.0, H, 0.316, 0.0, [-2.8973, 2.8973]),
            (R, 0.0825, H, 0.0, 0.0, [-3.0718, -0.0698]),
            (R, -0.0825, -H, 0.384, 0.0, [-2.8973, 2.8973]),
            (R, 0.0, H, 0.0, 0.0, [-0.0175, 3.7525]),
            (R, 0.088, H, 0.107, 0.0, [-2.8973, 2.8973]),
        ],
        configurations: &[("qz", &[0.0; 7]), ("qr", &[0.0, -0.3, 0.0, -2.2, 0.0, 2.0, PI / 4.0])],
    },
    Preset {
        key: "iiwa14",
        name: "LBR iiwa 14",
        convention: Convention::Standard,
        source: "KUKA LBR iiwa 14 R820 datasheet: link lengths 0.36, 0.42, 0.40 m and the 0.126 m flange as standard DH with alternating 90 deg twists (an S-R-S arm: axes 1-3 meet at the shoulder, 5-7 at the wrist); limits +-170/120/170/120/170/120/175 deg",
        links: &[
            (R, 0.0, -H, 0.36, 0.0, [-2.9671, 2.9671]),
            (R, 0.0, H, 0.0, 0.0, [-2.0944, 2.0944]),
            (R, 0.0, H, 0.42, 0.0, [-2.9671, 2.9671]),
            (R, 0.0, -H, 0.0, 0.0, [-2.0944, 2.0944]),
            (R, 0.0, -H, 0.4, 0.0, [-2.9671, 2.9671]),
            (R, 0.0, H, 0.0, 0.0, [-2.0944, 2.0944]),
            (R, 0.0, 0.0, 0.126, 0.0, [-3.0543, 3.0543]),
        ],
        configurations: &[("qz", &[0.0; 7]), ("qr", &[0.0, 0.5, 0.0, -1.2, 0.0, 1.0, 0.0])],
    },
    Preset {
        key: "ur5",
        name: "UR5",
        convention: Convention::Standard,
        source: "roboticstoolbox-python 1.5 models.DH.UR5 (Universal Robots DH parameters); limits +-360 deg from the UR5 datasheet",
        links: &[
            (R, 0.0, H, 0.089459, 0.0, [-2.0 * PI, 2.0 * PI]),
            (R, -0.425, 0.0, 0.0, 0.0, [-2.0 * PI, 2.0 * PI]),
            (R, -0.39225, 0.0, 0.0, 0.0, [-2.0 * PI, 2.0 * PI]),
            (R, 0.0, H, 0.10915, 0.0, [-2.0 * PI, 2.0 * PI]),
            (R, 0.0, -H, 0.09465, 0.0, [-2.0 * PI, 2.0 * PI]),
            (R, 0.0, 0.0, 0.0823, 0.0, [-2.0 * PI, 2.0 * PI]),
        ],
        configurations: &[("qz", &[0.0; 6]), ("qr", &[PI, 0.0, 0.0, 0.0, H, 0.0])],
    },
    Preset {
        key: "irb140",
        name: "IRB 140",
        convention: Convention::Standard,
        source: "roboticstoolbox-python 1.5 models.DH.IRB140 (ABB IRB 140 data sheet, ARTE parameters)",
        links: &[
            (R, 0.070, -H, 0.352, 0.0, [-180.0 * DEG, 180.0 * DEG]),
            (R, 0.360, 0.0, 0.0, 0.0, [-100.0 * DEG, 100.0 * DEG]),
            (R, 0.0, -H, 0.0, 0.0, [-220.0 * DEG, 60.0 * DEG]),
            (R, 0.0, H, 0.380, 0.0, [-200.0 * DEG, 200.0 * DEG]),
            (R, 0.0, -H, 0.0, 0.0, [-120.0 * DEG, 120.0 * DEG]),
            (R, 0.0, 0.0, 0.065, 0.0, [-400.0 * DEG, 400.0 * DEG]),
        ],
        configurations: &[
            ("qz", &[0.0; 6]),
            ("qd", &[0.0, -90.0 * DEG, 180.0 * DEG, 0.0, 0.0, -90.0 * DEG]),
            ("qr", &[0.0, -90.0 * DEG, 90.0 * DEG, 0.0, 90.0 * DEG, -90.0 * DEG]),
        ],
    },
    Preset {
        key: "stanford",
        name: "Stanford arm",
        convention: Convention::Standard,
        source: "roboticstoolbox-python 1.5 models.DH.Stanford (Paul, Robot Manipulators, 1981); prismatic third joint",
        links: &[
            (R, 0.0, -H, 0.412, 0.0, [-170.0 * DEG, 170.0 * DEG]),
            (R, 0.0, H, 0.154, 0.0, [-170.0 * DEG, 170.0 * DEG]),
            (P, 0.0203, 0.0, 0.0, -H, [12.0 * 0.0254, 50.0 * 0.0254]),
            (R, 0.0, -H, 0.0, 0.0, [-170.0 * DEG, 170.0 * DEG]),
            (R, 0.0, H, 0.0, 0.0, [-90.0 * DEG, 90.0 * DEG]),
            (R, 0.0, 0.0, 0.0, 0.0, [-170.0 * DEG, 170.0 * DEG]),
        ],
        configurations: &[("qz", &[0.0; 6])],
    },
    Preset {
        key: "cobra600",
        name: "Cobra 600",
        convention: Convention::Standard,
        source: "roboticstoolbox-python 1.5 models.DH.Cobra600 (Adept Cobra s600 SCARA)",
        links: &[
            (R, 0.325, 0.0, 0.387, 0.0, [-50.0 * DEG, 50.0 * DEG]),
            (R, 0.275, PI, 0.0, 0.0, [-88.0 * DEG, 88.0 * DEG]),
            (P, 0.0, 0.0, 0.0, 0.0, [0.0, 0.210]),
            (R, 0.0, 0.0, 0.0, 0.0, NONE),
        ],
        configurations: &[("qz", &[0.0; 4])],
    },
    Preset {
        key: "planar2",
        name: "Planar 2R",
        convention: Convention::Standard,
        source: "two unit links in the xy plane (the lecture's planar arm with L3 = 0)",
        links: &[(R, 1.0, 0.0, 0.0, 0.0, NONE), (R, 1.0, 0.0, 0.0, 0.0, NONE)],
        configurations: &[("qz", &[0.0, 0.0]), ("qn", &[PI / 6.0, PI / 3.0])],
    },
    Preset {
        key: "planar3",
        name: "Planar 3R",
        convention: Convention::Standard,
        source: "the lecture's RRR example: a_i = L_i = 1, alpha = d = 0 (roboticstoolbox-python's Planar 3 link)",
        links: &[(R, 1.0, 0.0, 0.0, 0.0, NONE), (R, 1.0, 0.0, 0.0, 0.0, NONE), (R, 1.0, 0.0, 0.0, 0.0, NONE)],
        configurations: &[("qz", &[0.0, 0.0, 0.0]), ("qn", &[PI / 6.0, PI / 4.0, -PI / 3.0])],
    },
    Preset {
        key: "rrp",
        name: "RRP",
        convention: Convention::Standard,
        source: "the lecture's RRP example, corrected (ERRATA 5): two unit links in the plane, then a prismatic joint whose variable is d_3 (a vertical slider, as in a SCARA)",
        links: &[(R, 1.0, 0.0, 0.0, 0.0, NONE), (R, 1.0, 0.0, 0.0, 0.0, NONE), (P, 0.0, 0.0, 0.0, 0.0, [0.0, 0.5])],
        configurations: &[("qz", &[0.0, 0.0, 0.0]), ("qn", &[PI / 6.0, PI / 3.0, 0.25])],
    },
];

/// The preset names, in the order the page lists them.
pub fn preset_names() -> Vec<&'static str> {
    PRESETS.iter().map(|p| p.key).collect()
}

/// A preset by name (see [`preset_names`]); the error lists the names there are.
pub fn preset(name: &str) -> Result<Robot> {
    let p = PRESETS.iter().find(|p| p.key == name).ok_or_else(|| {
        Error::new(
            "name",
            format!(
                "unknown preset \"{name}\" (presets: {})",
                crate::error::join(&preset_names(), ", ")
            ),
        )
    })?;
    let links = p
        .links
        .iter()
        .map(|&(joint, a, alpha, d, theta, lim)| Link {
            joint,
            a,
            alpha,
            d,
            theta,
            qlim: lim[0].is_finite().then_some(lim),
        })
        .collect();
    let (base, tool) = match p.key {
        "puma560_modified" => (trans(0.0, 0.0, 0.67183), Matrix4::identity()),
        "panda" => (
            Matrix4::identity(),
            trans(0.0, 0.0, 0.103) * crate::transform::rot_z4(-PI / 4.0),
        ),
        _ => (Matrix4::identity(), Matrix4::identity()),
    };
    let mut robot = Robot::new(p.name, p.convention, links, base, tool)?;
    for (k, q) in p.configurations {
        robot = robot.with_configuration(k, q)?;
    }
    robot.source = Some(p.source.to_string());
    Ok(robot)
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
        assert!(r.within_limits(&qn, 0.0), "qn is within the joint limits");
        let qr = r.configuration("qr").unwrap().to_vec();
        assert_eq!(r.singularity(&qr).unwrap().rank, 5);
    }

    #[test]
    fn modified_puma_is_the_same_arm_as_the_standard_one() {
        let std = preset("puma560").unwrap();
        let m = preset("puma560_modified").unwrap();
        for k in 0..50 {
            let q: Vec<f64> = (0..6)
                .map(|i| ((k * 5 + i) as f64 * 0.61).sin() * 2.0)
                .collect();
            assert!((m.fkine(&q).unwrap() - std.fkine(&q).unwrap()).abs().max() < 1e-12);
        }
        assert_eq!(m.configurations, std.configurations);
    }
}
