//! Inverse kinematics on the `Robot` class: `ikine` (numerical) and `ikineAll` (closed form).
//! Only conversion lives here; the solvers are in [`crate::ik`].

use super::input::{self, is_absent, rigid, Scratch};
use super::robot::{JsRobot, Vector};
use super::{js_error, to_js};
use crate::error::{Error, Result};
use crate::ik::{IkMethod, IkOptions};
use serde::{Deserialize, Serialize};
use tsify_next::Tsify;
use wasm_bindgen::prelude::*;

/// Options of `robot.ikine`; all optional, `undefined` (or a missing field) means the default.
/// Units: radians, the robot's length units, milliseconds.
#[derive(Deserialize, Tsify, Default)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct IkineOptions {
    /// `"lm"` (Levenberg-Marquardt, default) | `"nr"` | `"jt"` | `"ccd"`.
    #[tsify(type = r#""lm" | "nr" | "jt" | "ccd""#, optional)]
    method: Option<String>,
    /// The current q: the first seed; solutions are turned by whole turns to lie nearest it.
    #[tsify(type = "ArrayLike<number>", optional)]
    q0: Option<Vec<f64>>,
    /// Position (length units) and orientation (radians) threshold; default 1e-10.
    #[tsify(optional)]
    tolerance: Option<f64>,
    /// Iterations per attempt.
    #[tsify(optional)]
    max_iterations: Option<usize>,
    /// Random restarts within limits; default 100.
    #[tsify(optional)]
    max_restarts: Option<usize>,
    /// Wall-clock budget in milliseconds.
    #[tsify(optional)]
    time_budget_ms: Option<f64>,
    /// Seed of the restart generator; default 1 (the same call gives the same answer).
    #[tsify(optional)]
    seed: Option<u64>,
    /// Six weights of `[x, y, z, rx, ry, rz]` in world axes; 0 drops a component.
    #[tsify(type = "ArrayLike<number>", optional)]
    mask: Option<[f64; 6]>,
    /// One positive weight per joint (heavier joints move less).
    #[tsify(type = "ArrayLike<number>", optional)]
    weights: Option<Vec<f64>>,
}

/// Reads a JS options object as the serde struct `T`: unknown fields refused, errors naming
/// `arg.field` (e.g. `options.q0[2]`).
pub(crate) fn read_options<T: for<'de> Deserialize<'de> + Default>(arg: &str, v: &JsValue) -> Result<T> {
    if is_absent(v) {
        return Ok(T::default());
    }
    let text = input::json(arg, v)?.unwrap_or_default();
    let de = &mut serde_json::Deserializer::from_str(&text);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let words = e.inner().to_string();
        // serde_json appends " at line 1 column 42": a position in text the caller never wrote
        let words = words.split(" at line ").next().unwrap_or(&words).to_string();
        if path == "." {
            Error::new(arg, words)
        } else {
            // `within` joins a path that starts with an index without a dot: `routing[0].radii`
            Error::new(path, words).within(arg)
        }
    })
}

impl IkineOptions {
    fn into_core(self) -> Result<IkOptions> {
        let mut o = IkOptions::default();
        if let Some(m) = self.method {
            o.method = IkMethod::parse(&m)?;
        }
        o.q0 = self.q0;
        if let Some(t) = self.tolerance {
            o.tolerance = t;
        }
        o.max_iterations = self.max_iterations;
        if let Some(r) = self.max_restarts {
            o.max_restarts = r;
        }
        o.time_budget_ms = self.time_budget_ms;
        if let Some(s) = self.seed {
            o.seed = s;
        }
        if let Some(m) = self.mask {
            o.mask = m;
        }
        o.weights = self.weights;
        Ok(o)
    }
}

#[wasm_bindgen(typescript_custom_section)]
const IK_TYPES: &str = r#"
/** The result of robot.ikine: success only if fkine(q) reaches T within tolerance and limits. */
export interface IkReport { q: Float64Array; success: boolean; iterations: number; restarts: number; residual: { position: number; orientation: number }; reason: string; method: "lm" | "nr" | "jt" | "ccd"; branch: string | null; }
/** One closed-form solution of robot.ikineAll. */
export interface IkSolution { q: Float64Array; branch: string; withinLimits: boolean; }
"#;

#[derive(Serialize)]
struct ResidualOut {
    position: f64,
    orientation: f64,
}

#[derive(Serialize)]
struct IkReportOut<'a> {
    q: Vector,
    success: bool,
    iterations: usize,
    restarts: usize,
    residual: ResidualOut,
    reason: &'a str,
    method: &'a str,
    branch: Option<&'a str>,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct IkSolutionOut<'a> {
    q: Vector,
    branch: &'a str,
    within_limits: bool,
}

/// The optional current joint values `q` (one per joint).
fn current_q(robot: &JsRobot, q: &JsValue) -> std::result::Result<Option<Scratch>, JsError> {
    if is_absent(q) {
        Ok(None)
    } else {
        robot.read_q(q).map(Some)
    }
}

#[wasm_bindgen(js_class = Robot)]
impl JsRobot {
    /// Numerical inverse kinematics of the tool pose `T` (16 numbers column-major, or 4 nested
    /// rows; a rigid transform, world frame, base and tool included).
    ///
    /// `options` (all optional): `method` `"lm"` (Levenberg-Marquardt, default) | `"nr"`
    /// (Newton-Raphson, pseudo-inverse) | `"jt"` (Jacobian transpose) | `"ccd"` (cyclic coordinate
    /// descent); `q0` the current q (first seed; solutions are turned by whole turns to lie nearest
    /// it); `tolerance` (default 1e-10, length units for position and radians for orientation,
    /// both must be met); `maxIterations` per attempt; `maxRestarts` (default 100) random restarts
    /// within limits; `timeBudgetMs`; `seed` (default 1: the same call gives the same answer);
    /// `mask` six weights of `[x, y, z, rx, ry, rz]` in world axes, 0 drops a component
    /// (`[1,1,1,0,0,0]` position only, `[1,1,0,0,0,1]` planar x, y, phi); `weights` one positive
    /// weight per joint (heavier joints move less).
    ///
    /// Returns `{ q, success, iterations, restarts, residual: { position, orientation }, reason,
    /// method, branch }`. `success` is true only if `fkine(q)` reaches `T` within tolerance on the
    /// masked components and q is within the joint limits; otherwise `reason` says why, e.g.
    /// `"target is 3.200 m from the shoulder ...; the links reach at most 1.015 m"`. `branch` is the
    /// closed-form branch of q (e.g. `"right arm, elbow up, no flip"`) when the arm has one, else
    /// null. Throws only for bad arguments (naming `T` or `options.<field>`).
    #[wasm_bindgen(unchecked_return_type = "IkReport")]
    pub fn ikine(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Matrix4Like")] t: JsValue,
        #[wasm_bindgen(unchecked_param_type = "IkineOptions | undefined")] options: JsValue,
    ) -> std::result::Result<JsValue, JsError> {
        let target = rigid("T", &t).map_err(js_error)?;
        let o = read_options::<IkineOptions>("options", &options).and_then(IkineOptions::into_core).map_err(js_error)?;
        let r = self.core().ikine(&target, &o).map_err(js_error)?;
        to_js(&IkReportOut {
            q: Vector::new(&r.q),
            success: r.success,
            iterations: r.iterations,
            restarts: r.restarts,
            residual: ResidualOut { position: r.residual.position, orientation: r.residual.orientation },
            reason: &r.reason,
            method: r.method.as_str(),
            branch: r.branch.as_deref(),
        })
    }

    /// Every closed-form solution of the tool pose `T` (16 numbers column-major, or nested rows) as
    /// `[{ q: Float64Array, branch, withinLimits }]`, sorted by distance to `q` when given (the current joint
    /// values, one per joint). Revolute joints are turned by whole turns into their limits where
    /// possible and nearest `q`; `withinLimits` says whether the solution respects every limit.
    /// `branch` is e.g. `"left arm, elbow up, no flip"` (planar arms: `"elbow up"`). Each solution
    /// reproduces `T` within 1e-9 (checked by forward kinematics); a 2R planar arm (or RRP) solves
    /// for position only. An unreachable target gives `[]`. Throws an Error for an arm with no closed
    /// form, saying which condition failed (e.g. `"axes 4 and 5 do not intersect ..."`).
    #[wasm_bindgen(js_name = ikineAll, unchecked_return_type = "IkSolution[]")]
    pub fn ikine_all(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Matrix4Like")] t: JsValue,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number> | undefined")] q: JsValue,
    ) -> std::result::Result<JsValue, JsError> {
        let target = rigid("T", &t).map_err(js_error)?;
        let current = current_q(self, &q)?;
        let sols = self.core().ikine_all(&target, current.as_deref()).map_err(js_error)?;
        let out: Vec<IkSolutionOut> = sols.iter().map(|s| IkSolutionOut { q: Vector::new(&s.q), branch: &s.branch, within_limits: s.within_limits }).collect();
        to_js(&out)
    }

    /// The allocation-light path of `ikineAll` for many poses: every closed-form solution's q back
    /// to back (dof numbers each, in the order `ikineAll` gives), so the count is `length / dof`.
    /// `T` is the tool pose (16 numbers column-major, or nested rows), `q` the current joint
    /// values (optional). Given `out` (a `Float64Array` with room for every solution: 16 dof
    /// numbers always suffice), the solutions are written into it and a view of its first
    /// `count * dof` numbers is returned; else a fresh `Float64Array`. Branch labels and limit
    /// flags are not written: ask `ikineAll` for those.
    #[wasm_bindgen(js_name = ikineAllInto)]
    pub fn ikine_all_into(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Matrix4Like")] t: JsValue,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number> | undefined")] q: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Float64Array | undefined")] out: JsValue,
    ) -> std::result::Result<js_sys::Float64Array, JsError> {
        let target = rigid("T", &t).map_err(js_error)?;
        let current = current_q(self, &q)?;
        let room = if is_absent(&out) { None } else { Some(input::target_length(&out).map_err(js_error)?) };
        let robot = self.core();
        let n = robot.dof();
        let sols = robot.ikine_all(&target, current.as_deref()).map_err(js_error)?;
        let flat: Vec<f64> = sols.iter().flat_map(|s| s.q.iter().copied()).collect();
        match room {
            None => Ok(input::float64_array(&flat).unchecked_into()),
            Some(have) if have < flat.len() => Err(js_error(Error::new("out", format!("has {have} numbers; {} solutions of {n} joints need {}", sols.len(), flat.len())))),
            Some(_) => {
                input::write_at(&out, 0, &flat).map_err(js_error)?;
                let out: js_sys::Float64Array = out.unchecked_into();
                Ok(out.subarray(0, flat.len() as u32))
            }
        }
    }
}
