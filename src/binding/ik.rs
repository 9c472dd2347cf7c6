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
    let mut o = IkOptions::default();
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
export interface IkReport { q: number[]; success: boolean; iterations: number; restarts: number; residual: { position: number; orientation: number }; reason: string; method: "lm" | "nr" | "jt" | "ccd"; branch: string | null; }
/** One closed-form solution of robot.ikineAll. */
export interface IkSolution { q: Float64Array; branch: string; withinLimits: boolean; }
"#;

/// Sets `obj[key] = value`. Building result objects field by field is several times cheaper than
/// a generic serialiser here (the result is returned on every solve), and it cannot fail for a
/// plain fresh object, so the `Result` of `Reflect.set` carries nothing.
fn set(obj: &js_sys::Object, key: &JsValue, value: &JsValue) {
    let _ = js_sys::Reflect::set(obj, key, value);
}

fn key(name: &str) -> JsValue {
    JsValue::from_str(name)
}

/// `number[]` holding `values`.
fn number_array(values: &[f64]) -> JsValue {
    js_sys::Array::from(&js_sys::Float64Array::from(values)).into()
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
        #[wasm_bindgen(unchecked_param_type = "IkOptions | undefined")] options: JsValue,
    ) -> std::result::Result<JsValue, JsError> {
        let target = rigid("T", &t).map_err(js_error)?;
        let o = read_options(&options).map_err(js_error)?;
        let r = self.core().ikine(&target, &o).map_err(js_error)?;
        let out = js_sys::Object::new();
        let residual = js_sys::Object::new();
        set(&residual, &key("position"), &JsValue::from_f64(r.residual.position));
        set(&residual, &key("orientation"), &JsValue::from_f64(r.residual.orientation));
        set(&out, &key("q"), &number_array(&r.q));
        set(&out, &key("success"), &JsValue::from_bool(r.success));
        set(&out, &key("iterations"), &JsValue::from_f64(r.iterations as f64));
        set(&out, &key("restarts"), &JsValue::from_f64(r.restarts as f64));
        set(&out, &key("residual"), &residual);
        set(&out, &key("reason"), &JsValue::from_str(&r.reason));
        set(&out, &key("method"), &JsValue::from_str(r.method.as_str()));
        set(&out, &key("branch"), &r.branch.as_deref().map_or(JsValue::NULL, JsValue::from_str));
        Ok(out.into())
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
        let (kq, kb, kw) = (key("q"), key("branch"), key("withinLimits"));
        let out = js_sys::Array::new_with_length(sols.len() as u32);
        for (i, s) in sols.iter().enumerate() {
            let o = js_sys::Object::new();
            set(&o, &kq, &js_sys::Float64Array::from(&s.q[..]));
            set(&o, &kb, &JsValue::from_str(&s.branch));
            set(&o, &kw, &JsValue::from_bool(s.within_limits));
            out.set(i as u32, o.into());
        }
        Ok(out.into())
    }
}
