//! Trajectories and inverse kinematics along a path: `jtraj`, `ctraj`, `trinterp` and
//! `robot.ikinePath`. Only conversion lives here; the mathematics is in [`crate::motion`].

use super::input::{self, is_absent};
use super::robot::{JsRobot, Vector};
use super::{js_error, to_js};
use crate::error::{Error, Result};
use crate::motion::{self, Samples, MAX_PATH_POSES, MAX_TRAJECTORY_SAMPLES};
use js_sys::Float64Array;
use nalgebra::Matrix4;
use serde::Serialize;
use tsify_next::Tsify;
use wasm_bindgen::prelude::*;

/// `t`: a number is a count of samples, anything else an array-like of times.
fn samples(v: &JsValue) -> Result<Samples> {
    if v.as_f64().is_some() {
        return Ok(Samples::Count(input::count(
            "t",
            v,
            MAX_TRAJECTORY_SAMPLES,
        )?));
    }
    let n = input::length("t", v)?;
    crate::limits::check_count("t", "times", n, MAX_TRAJECTORY_SAMPLES)?;
    let mut t = vec![0.0; n];
    input::read_chunk("t", v, 0, &mut t)?;
    Ok(Samples::Times(t))
}

/// Joint values `arg` of exactly `n` numbers, or `None` when absent.
fn optional_joints(arg: &str, v: &JsValue, n: usize) -> Result<Option<Vec<f64>>> {
    if is_absent(v) {
        return Ok(None);
    }
    input::numbers_n(arg, v, n).map(Some)
}

/// Poses back to back as a result: a fresh `Float64Array`, or `out` filled.
fn poses_out(poses: &[Matrix4<f64>], out: &JsValue) -> Result<Float64Array> {
    let flat: Vec<f64> = poses.iter().flat_map(|m| m.as_slice().to_vec()).collect();
    input::result(&flat, out)
}

/// The result of `jtraj`: `k` samples, each array row-major per sample (joint `j` of sample `i`
/// at `i * n + j`).
#[derive(Serialize, Tsify)]
pub struct JointTrajectory {
    /// Sample times: `i / (k - 1)` for a count, else the times given.
    #[tsify(type = "Float64Array")]
    t: Vector,
    #[tsify(type = "Float64Array")]
    q: Vector,
    #[tsify(type = "Float64Array")]
    qd: Vector,
    #[tsify(type = "Float64Array")]
    qdd: Vector,
}

/// A quintic joint-space trajectory from `q0` to `q1` (roboticstoolbox-python's `jtraj`): zero
/// acceleration at both ends, velocity `qd0` at the start and `qd1` at the end (default zero).
/// `t` is a count `k` (2 to 100 000 samples over normalised time `[0, 1]`, velocities per unit
/// of it) or an array of times in seconds (finite, non-negative, non-decreasing, the last
/// positive; velocities per second). Returns `{ t, q, qd, qdd }`, Float64Arrays of `k` and
/// `k * n` numbers, row-major per sample: joint `j` of sample `i` at `i * n + j`. At most 1000
/// joints and 2 000 000 values per array.
#[wasm_bindgen(unchecked_return_type = "JointTrajectory")]
pub fn jtraj(
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q0: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q1: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] t: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "ArrayLike<number>")] qd0: Option<JsValue>,
    #[wasm_bindgen(unchecked_optional_param_type = "ArrayLike<number>")] qd1: Option<JsValue>,
) -> std::result::Result<JsValue, JsError> {
    let read = || -> Result<motion::JointTrajectory> {
        let n = input::length("q0", &q0)?;
        crate::limits::check_count("q0", "joints", n, crate::limits::MAX_JOINTS)?;
        let a = input::numbers_n("q0", &q0, n)?;
        let b = input::numbers_n("q1", &q1, n)?;
        let s = samples(&t)?;
        let v0 = optional_joints("qd0", &qd0.unwrap_or_default(), n)?;
        let v1 = optional_joints("qd1", &qd1.unwrap_or_default(), n)?;
        motion::jtraj(&a, &b, &s, v0.as_deref(), v1.as_deref())
    };
    let r = read().map_err(js_error)?;
    to_js(&JointTrajectory {
        t: Vector::new(&r.t),
        q: Vector::new(&r.q),
        qd: Vector::new(&r.qd),
        qdd: Vector::new(&r.qdd),
    })
}

/// A straight-line Cartesian path from pose `T0` to `T1` (roboticstoolbox-python's `ctraj`):
/// `t` a count `k` (2 to 100 000) or times (as `jtraj`); the path fraction follows rtb's
/// trapezoidal profile (`s = 9/4 tau^2` for the first third of the time, speed 1.5 in the middle
/// third, braking in the last), each pose `trinterp(T0, T1, s)`. Returns `k` poses back to back
/// (16 k numbers, each column-major), into `out` if given.
#[wasm_bindgen]
pub fn ctraj(
    #[wasm_bindgen(js_name = T0, unchecked_param_type = "Matrix4Like")] t0: JsValue,
    #[wasm_bindgen(js_name = T1, unchecked_param_type = "Matrix4Like")] t1: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] t: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "Float64Array")] out: Option<JsValue>,
) -> std::result::Result<Float64Array, JsError> {
    let run = || -> Result<Float64Array> {
        let a = input::rigid("T0", &t0)?;
        let b = input::rigid("T1", &t1)?;
        let poses = motion::ctraj(&a, &b, &samples(&t)?)?;
        poses_out(&poses, &out.unwrap_or_default())
    };
    run().map_err(js_error)
}

/// The result of `robot.ikinePath`: one entry per pose (q: dof per pose, row-major).
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
pub struct IkPath {
    #[tsify(type = "Float64Array")]
    q: Vector,
    success: Vec<bool>,
    /// How many poses were reached.
    reached: usize,
    jump: Vec<bool>,
    #[tsify(type = "Float64Array")]
    step: Vector,
    within_limits: Vec<bool>,
    #[tsify(type = "Float64Array")]
    manipulability: Vector,
    singular: Vec<bool>,
    #[tsify(type = r#""closed form" | "lm""#)]
    solver: &'static str,
}

#[wasm_bindgen(js_class = Robot)]
impl JsRobot {
    /// Inverse kinematics along a path of poses (16 numbers each, column-major, back to back, as
    /// `ctraj` gives; at most 10 000 poses), each solved from the previous sample's q (the first
    /// from `q0`, default the middle of the joint ranges): with a closed form the solution nearest
    /// the previous q (one within limits preferred; where that would jump, as at a singularity, a
    /// numerical step from the previous q if it moves less), else Levenberg-Marquardt seeded at the
    /// previous q, without restarts, on the robot's task components (the whole pose for six or more
    /// joints, x, y, phi for a planar arm, else the position). `jumpThreshold` (default 0.5).
    ///
    /// Returns `{ q, success, reached, jump, step, withinLimits, manipulability, singular, solver
    /// }`: `q` (poses x dof, row-major; a pose with no solution keeps the previous q,
    /// one a closed form reaches only outside the limits takes it), and per pose:
    /// `success` (reached within 1e-9 and within limits), `jump` (some joint moved more than the
    /// threshold from the previous sample), `step` (the largest joint change), `withinLimits`,
    /// `manipulability` and `singular` (on the robot's task rows, as `singularity`). `solver` is
    /// `"closed form"` or `"lm"`. Throws only for bad arguments (naming `poses[i]`, `q0` or
    /// `jumpThreshold`).
    #[wasm_bindgen(js_name = ikinePath, unchecked_return_type = "IkPath")]
    pub fn ikine_path(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] poses: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "ArrayLike<number>")] q0: Option<JsValue>,
        #[wasm_bindgen(js_name = jumpThreshold, unchecked_optional_param_type = "number")]
        jump_threshold: Option<JsValue>,
    ) -> std::result::Result<JsValue, JsError> {
        let robot = self.core();
        let run = || -> Result<motion::PathReport> {
            let len = input::length("poses", &poses)?;
            if len % 16 != 0 {
                return Err(Error::new(
                    "poses",
                    format!("has {len} numbers, not a multiple of 16 (one 4x4 per pose)"),
                ));
            }
            crate::limits::check_count("poses", "poses", len / 16, MAX_PATH_POSES)?;
            let mut flat = vec![0.0; len];
            input::read_chunk("poses", &poses, 0, &mut flat)?;
            let list: Vec<Matrix4<f64>> = flat.chunks(16).map(Matrix4::from_column_slice).collect();
            let start = optional_joints("q0", &q0.unwrap_or_default(), robot.dof())?;
            let jump =
                input::optional_number("jumpThreshold", &jump_threshold.unwrap_or_default())?;
            motion::ikine_path(
                robot,
                &list,
                start.as_deref(),
                jump.unwrap_or(motion::DEFAULT_JUMP_THRESHOLD),
            )
        };
        let r = run().map_err(js_error)?;
        to_js(&IkPath {
            q: Vector::new(&r.q),
            reached: r.success.iter().filter(|&&s| s).count(),
            success: r.success,
            jump: r.jump,
            step: Vector::new(&r.step),
            within_limits: r.within_limits,
            manipulability: Vector::new(&r.manipulability),
            singular: r.singular,
            solver: if r.closed_form { "closed form" } else { "lm" },
        })
    }
}
