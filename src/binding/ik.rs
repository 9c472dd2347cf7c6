//! Inverse kinematics on the `Robot` class: `ikine` (numerical) and `ikineAll` (closed form).
//! Only conversion lives here; the solvers are in [`crate::ik`].

use super::input::{numbers, rigid};
use super::robot::JsRobot;
use super::js_error;
use crate::error::{Error, Result};
use crate::ik::{IkMethod, IkOptions};
use wasm_bindgen::prelude::*;

/// The option names `ikine` accepts (camelCase), for the unknown-option error.
const OPTION_NAMES: &str = "method, q0, tolerance, maxIterations, maxRestarts, timeBudgetMs, seed, mask, weights";

fn describe(v: &JsValue) -> String {
    if let Some(s) = v.as_string() {
        format!("the string {s:?}")
    } else if let Some(n) = v.as_f64() {
        format!("the number {n}")
    } else if v.as_bool().is_some() {
        "a boolean".into()
    } else if js_sys::Array::is_array(v) {
        "an array".into()
    } else {
        "an object".into()
    }
}

fn field_number(name: &str, v: &JsValue) -> Result<f64> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        _ => Err(Error::new(format!("options.{name}"), format!("must be a finite number, got {}", describe(v)))),
    }
}

fn field_count(name: &str, v: &JsValue) -> Result<u64> {
    let x = field_number(name, v)?;
    if x < 0.0 || x.fract() != 0.0 || x > 9.007_199_254_740_991e15 {
        return Err(Error::new(format!("options.{name}"), format!("must be a whole number >= 0, got {x}")));
    }
    Ok(x as u64)
}

/// Reads the options object: camelCase fields, unknown fields refused, `undefined` (or a missing
/// or null field) means the default. Read field by field (not with a serde derive) so that every
/// error names `options.<field>` and arrays may be typed arrays.
fn read_options(options: &JsValue) -> Result<IkOptions> {
    // the core has no clock of its own on wasm32: time budgets are measured by Date.now
    let mut o = IkOptions { clock: Some(crate::clock::Clock::new(js_sys::Date::now)), ..IkOptions::default() };
    if options.is_undefined() || options.is_null() {
        return Ok(o);
    }
    if !options.is_object() || js_sys::Array::is_array(options) {
        return Err(Error::new("options", format!("must be an object such as {{ method: \"lm\", tolerance: 1e-10 }}, got {}", describe(options))));
    }
    let obj: &js_sys::Object = options.unchecked_ref();
    for key in js_sys::Object::keys(obj).iter() {
        let name = key.as_string().unwrap_or_default();
        let val = js_sys::Reflect::get(obj, &key).unwrap_or(JsValue::UNDEFINED);
        if val.is_undefined() || val.is_null() {
            continue;
        }
        let arg = format!("options.{name}");
        match name.as_str() {
            "method" => o.method = IkMethod::parse(&val.as_string().ok_or_else(|| Error::new("options.method", format!("must be a string, got {}", describe(&val))))?)?,
            "q0" => o.q0 = Some(numbers(&arg, &val)?),
            "tolerance" => o.tolerance = field_number(&name, &val)?,
            "maxIterations" => o.max_iterations = Some(field_count(&name, &val)? as usize),
            "maxRestarts" => o.max_restarts = field_count(&name, &val)? as usize,
            "timeBudgetMs" => o.time_budget_ms = Some(field_number(&name, &val)?),
            "seed" => o.seed = field_count(&name, &val)?,
            "mask" => {
                let m = numbers(&arg, &val)?;
                o.mask = m.as_slice().try_into().map_err(|_| Error::new(&arg, format!("must have 6 numbers [x, y, z, rx, ry, rz], got {}", m.len())))?;
            }
            "weights" => o.weights = Some(numbers(&arg, &val)?),
            _ => return Err(Error::new(arg, format!("unknown option (options: {OPTION_NAMES})"))),
        }
    }
    Ok(o)
}

#[wasm_bindgen(typescript_custom_section)]
const IK_TYPES: &str = r#"
/** Options of robot.ikine; all optional. Units: radians, the robot's length units, milliseconds. */
export interface IkOptions { method?: "lm" | "nr" | "jt" | "ccd"; q0?: ArrayLike<number>; tolerance?: number; maxIterations?: number; maxRestarts?: number; timeBudgetMs?: number; seed?: number; mask?: ArrayLike<number>; weights?: ArrayLike<number>; }
/** The result of robot.ikine: success only if fkine(q) reaches T within tolerance and limits. */
export interface IkReport { q: number[]; success: boolean; status: "reached" | "unreachable" | "outsideLimits" | "timeBudgetExhausted" | "attemptsExhausted"; iterations: number; restarts: number; residual: { position: number; orientation: number }; reason: string; method: "lm" | "nr" | "jt" | "ccd"; branch: string | null; }
/** One closed-form solution of robot.ikineAll. */
export interface IkSolution { q: Float64Array; branch: string; withinLimits: boolean; }
"#;

// The result objects are assembled on the JS side in one call: building them field by field
// from Rust costs a boundary crossing per field (about 0.7 us per solution in node), a generic
// serialiser more; a plain JS function given the numbers and one string is several times cheaper.
#[wasm_bindgen(inline_js = r#"
export function ikReport(q, success, status, iterations, restarts, position, orientation, reason, method, branch) {
  return { q: Array.from(q), success, status, iterations, restarts, residual: { position, orientation }, reason, method, branch: branch === '' ? null : branch };
}
export function ikSolutions(q, n, count, labels, within) {
  const names = count > 0 ? labels.split('|') : [];
  const out = new Array(count);
  for (let i = 0; i < count; i++) out[i] = { q: q.slice(i * n, (i + 1) * n), branch: names[i], withinLimits: within[i] === 1 };
  return out;
}
"#)]
extern "C" {
    #[wasm_bindgen(js_name = ikReport)]
    #[allow(clippy::too_many_arguments)]
    fn ik_report(q: &[f64], success: bool, status: &str, iterations: f64, restarts: f64, position: f64, orientation: f64, reason: &str, method: &str, branch: &str) -> JsValue;
    #[wasm_bindgen(js_name = ikSolutions)]
    fn ik_solutions(q: &[f64], n: usize, count: usize, labels: &str, within: &[u8]) -> JsValue;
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
    /// within limits; `timeBudgetMs` (checked inside the iterations: the call returns within about a
    /// millisecond of it); `seed` (default 1: the same call gives the same answer);
    /// `mask` six weights of `[x, y, z, rx, ry, rz]` in world axes, 0 drops a component
    /// (`[1,1,1,0,0,0]` position only, `[1,1,0,0,0,1]` planar x, y, phi); `weights` one positive
    /// weight per joint (heavier joints move less). Without `timeBudgetMs`, options that plan more
    /// than about half a second of work (`maxRestarts + 1` attempts of `maxIterations` on this arm)
    /// throw, naming `options.maxIterations` or `options.maxRestarts`.
    ///
    /// Returns `{ q, success, status, iterations, restarts, residual: { position, orientation },
    /// reason, method, branch }`. `success` is true only if `fkine(q)` reaches `T` within tolerance
    /// on the masked components and q is within the joint limits; `status` says how the solve
    /// ended (`"reached"`, `"unreachable"`, `"outsideLimits"`, `"timeBudgetExhausted"`,
    /// `"attemptsExhausted"`) and `reason` the same in words, e.g.
    /// `"target is 3.200 m from the shoulder ...; the links reach at most 1.015 m"`. `branch` is the
    /// closed-form branch of q (e.g. `"right arm, elbow up, no flip"`) when the arm has one, else
    /// null. Throws only for bad arguments (naming `T` or `options.<field>`).
    #[wasm_bindgen(unchecked_return_type = "IkReport")]
    pub fn ikine(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Matrix4Like")] t: JsValue,
        #[wasm_bindgen(unchecked_param_type = "IkOptions | undefined")] options: JsValue,
    ) -> std::result::Result<JsValue, JsError> {
        let target = rigid("T", &t).map_err(js_error)?;
        let o = read_options(&options).map_err(js_error)?;
        let r = self.core().ikine(&target, &o).map_err(js_error)?;
        Ok(ik_report(
            &r.q,
            r.success,
            r.status.as_str(),
            r.iterations as f64,
            r.restarts as f64,
            r.residual.position,
            r.residual.orientation,
            &r.reason,
            r.method.as_str(),
            r.branch.as_deref().unwrap_or(""),
        ))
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
        let current = if q.is_undefined() || q.is_null() { None } else { Some(numbers("q", &q).map_err(js_error)?) };
        let sols = self.core().ikine_all(&target, current.as_deref()).map_err(js_error)?;
        let flat: Vec<f64> = sols.iter().flat_map(|s| s.q.iter().copied()).collect();
        let labels = sols.iter().map(|s| s.branch.as_str()).collect::<Vec<_>>().join("|");
        let within: Vec<u8> = sols.iter().map(|s| u8::from(s.within_limits)).collect();
        Ok(ik_solutions(&flat, self.core().dof(), sols.len(), &labels, &within))
    }

    /// The allocation-light path of `ikineAll` for many poses: `t` is the tool pose as 16 numbers
    /// column-major (a `Float64Array`), `q` the current joint values or an empty array; every
    /// closed-form solution's q is written into `out` back to back (dof numbers each, in the order
    /// `ikineAll` gives; at most 8 solutions, so `out` needs 8 dof numbers) and the count is
    /// returned. Branch labels and limit flags are not written: ask `ikineAll` for those.
    #[wasm_bindgen(js_name = ikineAllInto)]
    pub fn ikine_all_into(&self, t: &[f64], q: &[f64], out: &mut [f64]) -> std::result::Result<usize, JsError> {
        let robot = self.core();
        let n = robot.dof();
        if t.len() != 16 {
            return Err(js_error(Error::new("T", format!("a 4x4 matrix is 16 numbers column-major; got {}", t.len()))));
        }
        let target = crate::transform::check_rigid("T", &nalgebra::Matrix4::from_column_slice(t)).map_err(js_error)?;
        let current = if q.is_empty() { None } else { Some(q) };
        let sols = robot.ikine_all(&target, current).map_err(js_error)?;
        if out.len() < sols.len() * n {
            return Err(js_error(Error::new("out", format!("needs {} numbers for {} solutions, has {}", sols.len() * n, sols.len(), out.len()))));
        }
        for (i, s) in sols.iter().enumerate() {
            out[i * n..(i + 1) * n].copy_from_slice(&s.q);
        }
        Ok(sols.len())
    }
}
