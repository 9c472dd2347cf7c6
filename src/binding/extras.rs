//! JS API of the "beyond the serial arm" modules: symbolic forward kinematics, frame trees and
//! the vehicle example, Delta and five-bar parallel manipulators, tendon transmissions, and
//! workspace sampling. Thin wrappers: read and check the arguments, call the core, convert.

use super::input::{numbers, numbers_n, rigid, string, vector3};
use super::robot::JsRobot;
use super::{f64_array, js_error, to_js};
use crate::error::Error;
use crate::frames::{FrameTree, MobileManipulator};
use crate::symbolic::{self, SymbolicFk, SymbolicMatrix};
use crate::transform::to_isometry;
use js_sys::Float64Array;
use nalgebra::{Isometry3, Point3, Vector6};
use serde::Serialize;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const EXTRAS_TYPES: &str = r#"
/** One symbolic 4x4 matrix: `entries` are 4 rows of 4 LaTeX strings (c_{1} = cos theta_1, s_{23} = sin(theta_2 + theta_3)). */
export interface SymbolicMatrix { name: string; latex: string; mathml: string; entries: string[][]; }
/** A symbol of a symbolic result: a DH length's value, or a joint variable's constant offset. */
export interface SymbolicSymbol { name: string; latex: string; value: number; variable: boolean; }
/** symbolicFkine: A_1..A_n and 0T_n = A_1...A_n (no base, no tool). */
export interface SymbolicFk { convention: "standard" | "modified"; links: SymbolicMatrix[]; total: SymbolicMatrix; symbols: SymbolicSymbol[]; }
export interface FrameInfo { name: string; parent: string | null; }
/** Delta dimensions (robot's length units; limits in radians). */
export interface DeltaParams { baseRadius?: number; effectorRadius?: number; upperArm?: number; forearm?: number; limits?: ArrayLike<number>; }
export interface DeltaIk { reachable: boolean; angles: Float64Array | null; reason: string | null; }
/** `solutions` holds 0, 1 or 2 points (3 numbers each), lowest first. */
export interface DeltaFk { solutions: Float64Array; chosen: number | null; position: Float64Array | null; reason: string | null; }
export interface DeltaSingularity { inverse: Float64Array; direct: number; singular: boolean; jacobian: Float64Array | null; }
export interface DeltaWorkspace { points: Float64Array; measure: Float64Array; }
export interface DeltaGeometry { motors: Float64Array; elbows: Float64Array; attachments: Float64Array; effector: Float64Array | null; }
export interface FiveBarParams { base?: number; proximal?: [number, number]; distal?: [number, number]; limits?: [[number, number], [number, number]]; workingMode?: [number, number]; assemblyMode?: number; }
/** `solutions` holds every real [theta1, theta2] pair back to back. */
export interface FiveBarIk { reachable: boolean; angles: Float64Array | null; solutions: Float64Array; reason: string | null; }
export interface FiveBarFk { solutions: Float64Array; chosen: number | null; position: Float64Array | null; reason: string | null; }
export interface FiveBarSingularity { inverse: Float64Array; direct: number; singular: boolean; }
export interface FiveBarGeometry { motors: Float64Array; elbows: Float64Array; end: Float64Array | null; }
/** cells[iy * nx + ix]: 0 not reached, 1 reached, 2 reached on the boundary; cell (ix, iy) starts at (xmin + ix cell, ymin + iy cell). */
export interface WorkspaceGrid { xmin: number; ymin: number; cell: number; nx: number; ny: number; cells: Uint8Array; }
/** One tendon: a radius per joint (0 = not passing) and the side, +1 or -1. */
export interface Tendon { radii: number[]; signs: number[]; }
export type TendonRouting = Tendon[] | { tendons: Tendon[] };
export interface TendonMap { displacements: Float64Array; pulleyAngles: Float64Array; }
export interface TendonReport { tendons: number; joints: number; rank: number; solvable: boolean; tensionControllable: boolean | null; tensions: Float64Array | null; reason: string | null; }
export interface WorkspaceSamples { points: Float64Array; manipulability: Float64Array; measure: "full" | "translational"; rank: number; q: Float64Array; }
"#;

// ---------------------------------------------------------------------------------------------
// Symbolic forward kinematics

#[derive(Serialize)]
struct SymbolicMatrixOut {
    /// `{}^{0}A_{1}` etc.
    name: String,
    latex: String,
    mathml: String,
    /// Rows of LaTeX entries.
    entries: Vec<Vec<String>>,
}

#[derive(Serialize)]
struct SymbolOut {
    name: String,
    latex: String,
    value: f64,
    variable: bool,
}

#[derive(Serialize)]
struct SymbolicOut {
    convention: &'static str,
    links: Vec<SymbolicMatrixOut>,
    total: SymbolicMatrixOut,
    symbols: Vec<SymbolOut>,
}

fn matrix_out(name: &str, pre: usize, post: usize, m: &SymbolicMatrix) -> SymbolicMatrixOut {
    SymbolicMatrixOut {
        name: format!("{{}}^{{{pre}}}{name}_{{{post}}}"),
        latex: symbolic::render::latex_matrix(name, pre, post, m),
        mathml: symbolic::render::mathml_matrix(name, pre, post, m),
        entries: m.iter().map(|r| r.iter().map(symbolic::latex).collect()).collect(),
    }
}

fn symbolic_out(fk: &SymbolicFk) -> Result<JsValue, JsError> {
    let n = fk.links.len();
    to_js(&SymbolicOut {
        convention: fk.convention().as_str(),
        links: fk.links.iter().enumerate().map(|(i, m)| matrix_out("A", i, i + 1, m)).collect(),
        total: matrix_out("T", 0, n, &fk.total),
        symbols: fk.symbols.iter().map(|s| SymbolOut { name: s.name.clone(), latex: s.latex.clone(), value: s.value, variable: s.variable }).collect(),
    })
}

/// Closed-form forward kinematics of a robot description (the object `new Robot` takes):
/// `{ convention, links: [{ name, latex, mathml, entries }], total: {...}, symbols: [{ name,
/// latex, value, variable }] }`. `entries` are 4 rows of 4 LaTeX strings; `latex` and `mathml`
/// the whole matrix (`mathml` a `<math display="block">` element).
/// Notation: `c1 = cos(theta_1)`, `s23 = sin(theta_2 + theta_3)`, lengths `a_i`, `d_i` (modified DH:
/// `a_{i-1}`); `total` is `0T_n = A_1 ... A_n` without the robot's base and tool.
#[wasm_bindgen(js_name = symbolicFkine, unchecked_return_type = "SymbolicFk")]
pub fn symbolic_fkine(#[wasm_bindgen(unchecked_param_type = r#"RobotDescription"#)] description: JsValue) -> Result<JsValue, JsError> {
    if description.is_undefined() || description.is_null() {
        return Err(js_error(Error::new("description", "missing: pass a robot description object (or call robot.symbolicFkine())")));
    }
    super::robot::check_links_length(&description)?;
    let v = super::json_value("description", &description).map_err(js_error)?;
    let robot = crate::chain::Robot::from_value(&v).map_err(js_error)?;
    symbolic_out(&symbolic::symbolic_fkine(&robot).map_err(js_error)?)
}

#[wasm_bindgen(js_class = Robot)]
impl JsRobot {
    /// The closed-form forward kinematics of this robot; see the free function `symbolicFkine`.
    #[wasm_bindgen(js_name = symbolicFkine, unchecked_return_type = "SymbolicFk")]
    pub fn symbolic_fkine_method(&self) -> Result<JsValue, JsError> {
        symbolic_out(&symbolic::symbolic_fkine(self.core()).map_err(js_error)?)
    }
}

// ---------------------------------------------------------------------------------------------
// Frame trees

fn read_transform(arg: &str, t: &JsValue) -> Result<Isometry3<f64>, JsError> {
    Ok(to_isometry(&rigid(arg, t).map_err(js_error)?))
}

/// A string argument (JS strings only: `undefined` or a number is an error naming `arg`).
fn text(arg: &str, v: &JsValue) -> Result<String, JsError> {
    string(arg, v).map_err(js_error)
}

fn iso_out(t: &Isometry3<f64>) -> Float64Array {
    f64_array(t.to_homogeneous().as_slice())
}

#[derive(Serialize)]
struct FrameOut<'a> {
    name: &'a str,
    parent: Option<&'a str>,
}

fn frames_out(tree: &FrameTree) -> Result<JsValue, JsError> {
    let fs = tree.frames();
    let out: Vec<FrameOut> = fs.iter().map(|f| FrameOut { name: &f.name, parent: f.parent.map(|p| fs[p].name.as_str()) }).collect();
    to_js(&out)
}

fn world_transforms_out(tree: &FrameTree) -> Float64Array {
    let flat: Vec<f64> = tree.world_transforms().iter().flat_map(|t| t.to_homogeneous().as_slice().to_vec()).collect();
    f64_array(&flat)
}

fn transform_point_out(tree: &FrameTree, from: &str, to: &str, p: &JsValue) -> Result<Float64Array, JsError> {
    let p = vector3("p", p).map_err(js_error)?;
    let q = tree.transform_point(from, to, &Point3::from(p)).map_err(js_error)?;
    Ok(f64_array(q.coords.as_slice()))
}

fn transform_vector_out(tree: &FrameTree, from: &str, to: &str, v: &JsValue) -> Result<Float64Array, JsError> {
    let v = vector3("v", v).map_err(js_error)?;
    Ok(f64_array(tree.transform_vector(from, to, &v).map_err(js_error)?.as_slice()))
}

/// Named frames with parents, rooted at `"world"`. Each frame stores `parent_T_frame` (maps
/// coordinates in the frame into its parent; 4x4 column-major or nested rows).
#[wasm_bindgen(js_name = FrameTree)]
pub struct JsFrameTree {
    inner: FrameTree,
}

#[wasm_bindgen(js_class = FrameTree)]
impl JsFrameTree {
    /// A tree holding only `"world"`.
    #[wasm_bindgen(constructor)]
    pub fn new() -> JsFrameTree {
        JsFrameTree { inner: FrameTree::new() }
    }

    /// Adds frame `name` under `parent` with `parent_T_name = T` (a rigid 4x4).
    #[wasm_bindgen(js_name = addFrame)]
    pub fn add_frame(&mut self, #[wasm_bindgen(unchecked_param_type = r#"string"#)] name: JsValue, #[wasm_bindgen(unchecked_param_type = r#"string"#)] parent: JsValue, #[wasm_bindgen(unchecked_param_type = r#"Matrix4Like"#)] t: JsValue) -> Result<(), JsError> {
        let (name, parent) = (text("name", &name)?, text("parent", &parent)?);
        let t = read_transform("T", &t)?;
        self.inner.add_frame(&name, &parent, t).map_err(js_error)
    }

    /// Replaces `parent_T_name` (call it every tick for a time-varying frame).
    #[wasm_bindgen(js_name = setTransform)]
    pub fn set_transform(&mut self, #[wasm_bindgen(unchecked_param_type = r#"string"#)] name: JsValue, #[wasm_bindgen(unchecked_param_type = r#"Matrix4Like"#)] t: JsValue) -> Result<(), JsError> {
        let name = text("name", &name)?;
        let t = read_transform("T", &t)?;
        self.inner.set_transform(&name, t).map_err(js_error)
    }

    /// Gives frame `name` a constant body twist `[vx, vy, vz, wx, wy, wz]` (own axes, per second).
    #[wasm_bindgen(js_name = setVelocity)]
    pub fn set_velocity(&mut self, #[wasm_bindgen(unchecked_param_type = r#"string"#)] name: JsValue, #[wasm_bindgen(unchecked_param_type = r#"ArrayLike<number>"#)] twist: JsValue) -> Result<(), JsError> {
        let name = text("name", &name)?;
        let x = numbers_n("twist", &twist, 6).map_err(js_error)?;
        self.inner.set_velocity(&name, Vector6::from_column_slice(&x)).map_err(js_error)
    }

    /// Moves every frame that has a velocity on by `dt` seconds (`T <- T exp(dt twist)`).
    pub fn advance(&mut self, dt: f64) -> Result<(), JsError> {
        self.inner.advance(dt).map_err(js_error)
    }

    /// `to_T_from` (16 numbers): maps coordinates written in `from` into `to`.
    pub fn transform(&self, #[wasm_bindgen(unchecked_param_type = r#"string"#)] from: JsValue, #[wasm_bindgen(unchecked_param_type = r#"string"#)] to: JsValue) -> Result<Float64Array, JsError> {
        let (from, to) = (text("from", &from)?, text("to", &to)?);
        Ok(iso_out(&self.inner.transform(&from, &to).map_err(js_error)?))
    }

    /// Point `p` (3 numbers) written in `from`, re-expressed in `to`.
    #[wasm_bindgen(js_name = transformPoint)]
    pub fn transform_point(&self, #[wasm_bindgen(unchecked_param_type = r#"string"#)] from: JsValue, #[wasm_bindgen(unchecked_param_type = r#"string"#)] to: JsValue, #[wasm_bindgen(unchecked_param_type = r#"ArrayLike<number>"#)] p: JsValue) -> Result<Float64Array, JsError> {
        let (from, to) = (text("from", &from)?, text("to", &to)?);
        transform_point_out(&self.inner, &from, &to, &p)
    }

    /// Free vector `v` (3 numbers) written in `from`, re-expressed in `to` (rotation only).
    #[wasm_bindgen(js_name = transformVector)]
    pub fn transform_vector(&self, #[wasm_bindgen(unchecked_param_type = r#"string"#)] from: JsValue, #[wasm_bindgen(unchecked_param_type = r#"string"#)] to: JsValue, #[wasm_bindgen(unchecked_param_type = r#"ArrayLike<number>"#)] v: JsValue) -> Result<Float64Array, JsError> {
        let (from, to) = (text("from", &from)?, text("to", &to)?);
        transform_vector_out(&self.inner, &from, &to, &v)
    }

    /// `[{ name, parent }]`, the world first (parent `null`), parents before children.
    #[wasm_bindgen(unchecked_return_type = "FrameInfo[]")]
    pub fn frames(&self) -> Result<JsValue, JsError> {
        frames_out(&self.inner)
    }

    /// `world_T_frame` of every frame in `frames()` order, 16 numbers each.
    #[wasm_bindgen(js_name = worldTransforms)]
    pub fn world_transforms(&self) -> Float64Array {
        world_transforms_out(&self.inner)
    }

    /// True if a frame of that name exists.
    pub fn has(&self, #[wasm_bindgen(unchecked_param_type = r#"string"#)] name: JsValue) -> bool {
        name.as_string().is_some_and(|n| self.inner.contains(&n))
    }
}

impl Default for JsFrameTree {
    fn default() -> Self {
        JsFrameTree::new()
    }
}

/// The page's mobile-platform example: a vehicle base (`base`, driven on the ground plane) with
/// an `imu`, a `lidar` and a UR5 arm (`arm_mount`, `arm_base`, `link1`..`link6`, `tool`) carrying a
/// wrist `camera`. Frames as in `FrameTree`.
#[wasm_bindgen(js_name = MobileManipulator)]
pub struct JsMobileManipulator {
    inner: MobileManipulator,
}

#[wasm_bindgen(js_class = MobileManipulator)]
impl JsMobileManipulator {
    /// The example vehicle at the origin, heading 0, arm at q = 0.
    #[wasm_bindgen(constructor)]
    pub fn new() -> JsMobileManipulator {
        JsMobileManipulator { inner: MobileManipulator::example() }
    }

    /// Places the base at `(x, y)` with `heading` (radians about world z).
    #[wasm_bindgen(js_name = setBasePose)]
    pub fn set_base_pose(&mut self, x: f64, y: f64, heading: f64) -> Result<(), JsError> {
        self.inner.set_base_pose(x, y, heading).map_err(js_error)
    }

    /// Drives for `dt` seconds at speed `v` and turn rate `omega` (a unicycle, integrated exactly).
    pub fn drive(&mut self, v: f64, omega: f64, dt: f64) -> Result<(), JsError> {
        self.inner.drive(v, omega, dt).map_err(js_error)
    }

    /// `[x, y, heading]`.
    #[wasm_bindgen(js_name = basePose)]
    pub fn base_pose(&self) -> Float64Array {
        f64_array(&self.inner.base_pose())
    }

    /// Moves the arm to `q` (6 numbers).
    #[wasm_bindgen(js_name = setJoints)]
    pub fn set_joints(&mut self, #[wasm_bindgen(unchecked_param_type = r#"ArrayLike<number>"#)] q: JsValue) -> Result<(), JsError> {
        let q = numbers("q", &q).map_err(js_error)?;
        self.inner.set_joints(&q).map_err(js_error)
    }

    /// The arm's joint vector.
    pub fn joints(&self) -> Float64Array {
        f64_array(self.inner.joints())
    }

    /// The arm as a `Robot` (its `fkine` is relative to `arm_mount`).
    pub fn robot(&self) -> JsRobot {
        JsRobot::from_core(self.inner.robot().clone())
    }

    /// A snapshot of the frame tree (a `FrameTree`: `transform`, `transformPoint`,
    /// `transformVector`, `frames`, `worldTransforms`), e.g. `m.tree().transformPoint("lidar",
    /// "world", p)`. Take a new one after driving or moving the arm.
    pub fn tree(&self) -> JsFrameTree {
        JsFrameTree { inner: self.inner.tree().clone() }
    }
}

impl Default for JsMobileManipulator {
    fn default() -> Self {
        JsMobileManipulator::new()
    }
}

// ---------------------------------------------------------------------------------------------
// Shared helpers for the rest

/// A plain JS object from `(key, value)` pairs (typed arrays stay typed arrays, which serde
/// would turn into plain arrays).
fn object(entries: &[(&str, JsValue)]) -> JsValue {
    let o = js_sys::Object::new();
    for (k, v) in entries {
        // setting a data property on a fresh plain object cannot fail
        let _ = js_sys::Reflect::set(&o, &JsValue::from_str(k), v);
    }
    o.into()
}

fn opt_str(s: &Option<String>) -> JsValue {
    s.as_deref().map_or(JsValue::NULL, JsValue::from_str)
}

fn opt_index(i: Option<usize>) -> JsValue {
    i.map_or(JsValue::NULL, |i| JsValue::from_f64(i as f64))
}

/// 3D points back to back in one `Float64Array` (3 numbers each).
fn points3(points: &[Vector3<f64>]) -> Float64Array {
    let mut v = Vec::with_capacity(3 * points.len());
    for p in points {
        v.extend_from_slice(p.as_slice());
    }
    f64_array(&v)
}

/// 2D points back to back (2 numbers each).
fn points2(points: &[Vector2<f64>]) -> Float64Array {
    let mut v = Vec::with_capacity(2 * points.len());
    for p in points {
        v.extend_from_slice(p.as_slice());
    }
    f64_array(&v)
}

/// Reads an optional parameters object into a JSON value (`undefined` / `null` -> `{}`), checking
/// that only `allowed` keys appear.
fn params_value(arg: &str, v: JsValue, allowed: &[&str]) -> Result<serde_json::Value, JsError> {
    if v.is_undefined() || v.is_null() {
        return Ok(serde_json::Value::Object(Default::default()));
    }
    let value = super::json_value(arg, &v).map_err(js_error)?;
    let o = value.as_object().ok_or_else(|| js_error(Error::new(arg, "must be an object")))?;
    if let Some(k) = o.keys().find(|k| !allowed.contains(&k.as_str())) {
        return Err(js_error(Error::new(k.as_str(), format!("unknown parameter (want {})", allowed.join(", ")))));
    }
    Ok(value)
}

/// A number field of a parameters object, or `default` when absent.
fn field(v: &serde_json::Value, key: &str, default: f64) -> Result<f64, JsError> {
    match v.get(key) {
        None | Some(serde_json::Value::Null) => Ok(default),
        Some(x) => x.as_f64().filter(|x| x.is_finite()).ok_or_else(|| js_error(Error::new(key, "must be a finite number"))),
    }
}

/// `N` finite numbers from a JSON array; errors name `arg`.
fn json_numbers<const N: usize>(x: &serde_json::Value, arg: &str) -> Result<[f64; N], JsError> {
    let a = x.as_array().filter(|a| a.len() == N).ok_or_else(|| js_error(Error::new(arg, format!("must be an array of {N} numbers"))))?;
    let mut out = [0.0; N];
    for (i, e) in a.iter().enumerate() {
        out[i] = e.as_f64().filter(|x| x.is_finite()).ok_or_else(|| js_error(Error::new(format!("{arg}[{i}]"), "must be a finite number")))?;
    }
    Ok(out)
}

/// A field of `N` numbers, or `default` when absent.
fn field_n<const N: usize>(v: &serde_json::Value, key: &str, default: [f64; N]) -> Result<[f64; N], JsError> {
    match v.get(key) {
        None | Some(serde_json::Value::Null) => Ok(default),
        Some(x) => json_numbers(x, key),
    }
}

/// A count or seed: a finite, non-negative whole number.
fn whole(arg: &str, x: f64) -> Result<u64, JsError> {
    if x.is_finite() && x >= 0.0 && x.fract() == 0.0 && x < 9.007_199_254_740_992e15 {
        Ok(x as u64)
    } else {
        Err(js_error(Error::new(arg, format!("is {x} (must be a whole number >= 0)"))))
    }
}

// ---------------------------------------------------------------------------------------------
// Delta

use crate::parallel::{Delta as CoreDelta, DeltaParams, FiveBar as CoreFiveBar, FiveBarParams};
use nalgebra::{Vector2, Vector3};

/// A symmetric Delta robot. Base frame z up, the platform below (z < 0); arm i at azimuth
/// 120 i degrees; motor angle 0 = upper arm horizontal outward, positive = elbow down (radians).
#[wasm_bindgen(js_name = Delta)]
pub struct JsDelta {
    inner: CoreDelta,
}

#[wasm_bindgen(js_class = Delta)]
impl JsDelta {
    /// `new Delta({ baseRadius, effectorRadius, upperArm, forearm, limits: [lo, hi] })`; every
    /// field optional (defaults: 0.2, 0.05, 0.3, 0.8, [-40 deg, 100 deg]). Throws naming the field.
    #[wasm_bindgen(constructor)]
    pub fn new(#[wasm_bindgen(unchecked_param_type = "DeltaParams | undefined")] params: JsValue) -> Result<JsDelta, JsError> {
        let v = params_value("params", params, &["baseRadius", "effectorRadius", "upperArm", "forearm", "limits"])?;
        let d = DeltaParams::default();
        let p = DeltaParams {
            base_radius: field(&v, "baseRadius", d.base_radius)?,
            effector_radius: field(&v, "effectorRadius", d.effector_radius)?,
            upper_arm: field(&v, "upperArm", d.upper_arm)?,
            forearm: field(&v, "forearm", d.forearm)?,
            limits: field_n(&v, "limits", d.limits)?,
        };
        Ok(JsDelta { inner: CoreDelta::new(p).map_err(js_error)? })
    }

    /// The parameters `{ baseRadius, effectorRadius, upperArm, forearm, limits }`.
    #[wasm_bindgen(unchecked_return_type = "DeltaParams")]
    pub fn params(&self) -> JsValue {
        let p = &self.inner.params;
        object(&[
            ("baseRadius", p.base_radius.into()),
            ("effectorRadius", p.effector_radius.into()),
            ("upperArm", p.upper_arm.into()),
            ("forearm", p.forearm.into()),
            ("limits", f64_array(&p.limits).into()),
        ])
    }

    /// Motor angles for platform position `xyz`: `{ reachable, angles: Float64Array(3) | null,
    /// reason: string | null }` (elbow-out branch; unreachable is not an error).
    #[wasm_bindgen(unchecked_return_type = "DeltaIk")]
    pub fn ikine(&self, #[wasm_bindgen(unchecked_param_type = r#"ArrayLike<number>"#)] xyz: JsValue) -> Result<JsValue, JsError> {
        let p = vector3("xyz", &xyz).map_err(js_error)?;
        let r = self.inner.ikine(&p).map_err(js_error)?;
        Ok(object(&[
            ("reachable", r.reachable.into()),
            ("angles", r.angles.map_or(JsValue::NULL, |a| f64_array(&a).into())),
            ("reason", opt_str(&r.reason)),
        ]))
    }

    /// Platform positions for motor `angles`: `{ solutions: Float64Array(3k) (k = 0, 1, 2, lowest
    /// first), chosen: index | null, position: Float64Array(3) | null, reason }`.
    #[wasm_bindgen(unchecked_return_type = "DeltaFk")]
    pub fn fkine(&self, #[wasm_bindgen(unchecked_param_type = r#"ArrayLike<number>"#)] angles: JsValue) -> Result<JsValue, JsError> {
        let a = numbers_n("angles", &angles, 3).map_err(js_error)?;
        let r = self.inner.fkine(&[a[0], a[1], a[2]]).map_err(js_error)?;
        Ok(object(&[
            ("solutions", points3(&r.solutions).into()),
            ("chosen", opt_index(r.chosen)),
            ("position", r.chosen.map_or(JsValue::NULL, |i| f64_array(r.solutions[i].as_slice()).into())),
            ("reason", opt_str(&r.reason)),
        ]))
    }

    /// `{ inverse: Float64Array(3), direct, singular, jacobian: Float64Array(9) | null }` at a
    /// consistent (`xyz`, `angles`) pair; measures in [0, 1], 0 = singular; `jacobian` is
    /// dP/dtheta, column-major.
    #[wasm_bindgen(unchecked_return_type = "DeltaSingularity")]
    pub fn singularity(&self, #[wasm_bindgen(unchecked_param_type = r#"ArrayLike<number>"#)] xyz: JsValue, #[wasm_bindgen(unchecked_param_type = r#"ArrayLike<number>"#)] angles: JsValue) -> Result<JsValue, JsError> {
        let p = vector3("xyz", &xyz).map_err(js_error)?;
        let a = numbers_n("angles", &angles, 3).map_err(js_error)?;
        let s = self.inner.singularity(&p, &[a[0], a[1], a[2]]).map_err(js_error)?;
        Ok(object(&[
            ("inverse", f64_array(&s.inverse).into()),
            ("direct", s.direct.into()),
            ("singular", s.singular.into()),
            ("jacobian", s.jacobian.map_or(JsValue::NULL, |j| f64_array(j.as_slice()).into())),
        ]))
    }

    /// `count` reachable platform positions from motor angles drawn within the limits
    /// (reproducible by `seed`): `{ points: Float64Array(3k), measure: Float64Array(k) }`, measure =
    /// the smallest singularity measure at each point (0 = singular).
    #[wasm_bindgen(unchecked_return_type = "DeltaWorkspace")]
    pub fn workspace(&self, count: f64, seed: f64) -> Result<JsValue, JsError> {
        let (count, seed) = (whole("count", count)?, whole("seed", seed)?);
        let (pts, m) = self.inner.workspace(count as usize, seed).map_err(js_error)?;
        Ok(object(&[("points", points3(&pts).into()), ("measure", f64_array(&m).into())]))
    }

    /// Points for drawing at motor `angles`: `{ motors, elbows, attachments: Float64Array(9) each
    /// (3 points), effector: Float64Array(3) | null }`; `attachments` (the forearm ends on the
    /// platform) are only meaningful when `effector` is not null.
    #[wasm_bindgen(unchecked_return_type = "DeltaGeometry")]
    pub fn geometry(&self, #[wasm_bindgen(unchecked_param_type = r#"ArrayLike<number>"#)] angles: JsValue) -> Result<JsValue, JsError> {
        let a = numbers_n("angles", &angles, 3).map_err(js_error)?;
        let th = [a[0], a[1], a[2]];
        let d = &self.inner;
        let fk = d.fkine(&th).map_err(js_error)?;
        let p = fk.chosen.map(|i| fk.solutions[i]);
        let centre = p.unwrap_or_else(Vector3::zeros);
        let motors = [d.motor(0), d.motor(1), d.motor(2)];
        let elbows = [d.elbow(0, th[0]), d.elbow(1, th[1]), d.elbow(2, th[2])];
        let attachments = [centre + d.attachment(0), centre + d.attachment(1), centre + d.attachment(2)];
        Ok(object(&[
            ("motors", points3(&motors).into()),
            ("elbows", points3(&elbows).into()),
            ("attachments", points3(&attachments).into()),
            ("effector", p.map_or(JsValue::NULL, |p| f64_array(p.as_slice()).into())),
        ]))
    }
}

// ---------------------------------------------------------------------------------------------
// Five-bar

/// A planar five-bar: motors at (-base/2, 0) and (base/2, 0), angles from +x counter-clockwise
/// (radians). `workingMode` `[s1, s2]` picks the elbows (default `[1, -1]`, elbows out),
/// `assemblyMode` the end point (default 1, above the elbows).
#[wasm_bindgen(js_name = FiveBar)]
pub struct JsFiveBar {
    inner: CoreFiveBar,
}

#[wasm_bindgen(js_class = FiveBar)]
impl JsFiveBar {
    /// `new FiveBar({ base, proximal: [a1, a2], distal: [b1, b2], limits: [[lo, hi], [lo, hi]],
    /// workingMode: [1, -1], assemblyMode: 1 })`, every field optional (defaults: 0.2, [0.2, 0.2],
    /// [0.3, 0.3], unlimited). Throws naming the field.
    #[wasm_bindgen(constructor)]
    pub fn new(#[wasm_bindgen(unchecked_param_type = "FiveBarParams | undefined")] params: JsValue) -> Result<JsFiveBar, JsError> {
        let v = params_value("params", params, &["base", "proximal", "distal", "limits", "workingMode", "assemblyMode"])?;
        let d = FiveBarParams::default();
        let limits = match v.get("limits") {
            None | Some(serde_json::Value::Null) => d.limits,
            Some(l) => {
                let rows = l.as_array().filter(|a| a.len() == 2).ok_or_else(|| js_error(Error::new("limits", "must be [[lo1, hi1], [lo2, hi2]]")))?;
                [json_numbers(&rows[0], "limits[0]")?, json_numbers(&rows[1], "limits[1]")?]
            }
        };
        let mode = |m: f64, name: &str| -> Result<i8, JsError> {
            if m == 1.0 || m == -1.0 {
                Ok(m as i8)
            } else {
                Err(js_error(Error::new(name, format!("is {m} (must be +1 or -1)"))))
            }
        };
        let wm = field_n(&v, "workingMode", [1.0, -1.0])?;
        let p = FiveBarParams {
            base: field(&v, "base", d.base)?,
            proximal: field_n(&v, "proximal", d.proximal)?,
            distal: field_n(&v, "distal", d.distal)?,
            limits,
            working_mode: [mode(wm[0], "workingMode[0]")?, mode(wm[1], "workingMode[1]")?],
            assembly_mode: mode(field(&v, "assemblyMode", 1.0)?, "assemblyMode")?,
        };
        Ok(JsFiveBar { inner: CoreFiveBar::new(p).map_err(js_error)? })
    }

    /// Motor angles for end point `xy`: `{ reachable, angles: Float64Array(2) | null, solutions:
    /// Float64Array(2k) (all k <= 4 real [t1, t2] pairs), reason }`.
    #[wasm_bindgen(unchecked_return_type = "FiveBarIk")]
    pub fn ikine(&self, #[wasm_bindgen(unchecked_param_type = r#"ArrayLike<number>"#)] xy: JsValue) -> Result<JsValue, JsError> {
        let p = numbers_n("xy", &xy, 2).map_err(js_error)?;
        let r = self.inner.ikine(&Vector2::new(p[0], p[1])).map_err(js_error)?;
        Ok(object(&[
            ("reachable", r.reachable.into()),
            ("angles", r.angles.map_or(JsValue::NULL, |a| f64_array(&a).into())),
            ("solutions", f64_array(&r.solutions.concat()).into()),
            ("reason", opt_str(&r.reason)),
        ]))
    }

    /// End points for motor `angles`: `{ solutions: Float64Array(2k), chosen, position:
    /// Float64Array(2) | null, reason }`.
    #[wasm_bindgen(unchecked_return_type = "FiveBarFk")]
    pub fn fkine(&self, #[wasm_bindgen(unchecked_param_type = r#"ArrayLike<number>"#)] angles: JsValue) -> Result<JsValue, JsError> {
        let a = numbers_n("angles", &angles, 2).map_err(js_error)?;
        let r = self.inner.fkine(&[a[0], a[1]]).map_err(js_error)?;
        Ok(object(&[
            ("solutions", points2(&r.solutions).into()),
            ("chosen", opt_index(r.chosen)),
            ("position", r.chosen.map_or(JsValue::NULL, |i| f64_array(r.solutions[i].as_slice()).into())),
            ("reason", opt_str(&r.reason)),
        ]))
    }

    /// `{ inverse: Float64Array(2), direct, singular }` at a consistent (`xy`, `angles`) pair.
    #[wasm_bindgen(unchecked_return_type = "FiveBarSingularity")]
    pub fn singularity(&self, #[wasm_bindgen(unchecked_param_type = r#"ArrayLike<number>"#)] xy: JsValue, #[wasm_bindgen(unchecked_param_type = r#"ArrayLike<number>"#)] angles: JsValue) -> Result<JsValue, JsError> {
        let p = numbers_n("xy", &xy, 2).map_err(js_error)?;
        let a = numbers_n("angles", &angles, 2).map_err(js_error)?;
        let s = self.inner.singularity(&Vector2::new(p[0], p[1]), &[a[0], a[1]]).map_err(js_error)?;
        Ok(object(&[("inverse", f64_array(&s.inverse).into()), ("direct", s.direct.into()), ("singular", s.singular.into())]))
    }

    /// The workspace of the working mode as a grid: see `planarWorkspace` for the layout.
    #[wasm_bindgen(unchecked_return_type = "WorkspaceGrid")]
    pub fn workspace(&self, resolution: f64) -> Result<JsValue, JsError> {
        let r = whole("resolution", resolution)?;
        Ok(grid_out(&self.inner.workspace(r.min(1 << 20) as usize).map_err(js_error)?))
    }

    /// Points for drawing: `{ motors: Float64Array(4), elbows: Float64Array(4), end:
    /// Float64Array(2) | null }`.
    #[wasm_bindgen(unchecked_return_type = "FiveBarGeometry")]
    pub fn geometry(&self, #[wasm_bindgen(unchecked_param_type = r#"ArrayLike<number>"#)] angles: JsValue) -> Result<JsValue, JsError> {
        let a = numbers_n("angles", &angles, 2).map_err(js_error)?;
        let f = &self.inner;
        let fk = f.fkine(&[a[0], a[1]]).map_err(js_error)?;
        Ok(object(&[
            ("motors", points2(&[f.motor(0), f.motor(1)]).into()),
            ("elbows", points2(&[f.elbow(0, a[0]), f.elbow(1, a[1])]).into()),
            ("end", fk.chosen.map_or(JsValue::NULL, |i| f64_array(fk.solutions[i].as_slice()).into())),
        ]))
    }
}

fn grid_out(g: &crate::workspace::Grid2) -> JsValue {
    object(&[
        ("xmin", g.xmin.into()),
        ("ymin", g.ymin.into()),
        ("cell", g.cell.into()),
        ("nx", (g.nx as f64).into()),
        ("ny", (g.ny as f64).into()),
        ("cells", js_sys::Uint8Array::from(g.cells.as_slice()).into()),
    ])
}

// ---------------------------------------------------------------------------------------------
// Mechanism counts (`grueblerKutzbach` and `lectureDof` are in binding/robot.rs)

fn read_space(v: &JsValue) -> Result<crate::chain::MechanismSpace, JsError> {
    match text("space", v)?.as_str() {
        "spatial" => Ok(crate::chain::MechanismSpace::Spatial),
        "planar" => Ok(crate::chain::MechanismSpace::Planar),
        other => Err(js_error(Error::new("space", format!("{other:?} is not \"spatial\" (lambda = 6) or \"planar\" (lambda = 3)")))),
    }
}

/// Loops `L = J - N + 1` (N counts the ground); for a symmetric parallel manipulator L = m - 1.
#[wasm_bindgen(js_name = mechanismLoops)]
pub fn mechanism_loops(links: f64, joints: f64) -> Result<f64, JsError> {
    Ok(crate::chain::loops(whole("links", links)?.min(1 << 30) as usize, whole("joints", joints)?.min(1 << 30) as usize) as f64)
}

/// The lecture's connectivity sum of a symmetric parallel manipulator: `(lambda + 1) F - lambda`.
#[wasm_bindgen(js_name = parallelConnectivitySum)]
pub fn parallel_connectivity_sum(#[wasm_bindgen(unchecked_param_type = r#""spatial" | "planar""#)] space: JsValue, dof: f64) -> Result<f64, JsError> {
    let s = read_space(&space)?;
    Ok(crate::chain::parallel_connectivity_sum(s, whole("dof", dof)?.min(1 << 30) as i64) as f64)
}

// ---------------------------------------------------------------------------------------------
// Tendons

use crate::tendon::Routing;

fn read_routing(v: JsValue) -> Result<Routing, JsError> {
    if v.is_undefined() || v.is_null() {
        return Err(js_error(Error::new("routing", "missing: pass [{ radii: [...], signs: [...] }, ...], one entry per tendon")));
    }
    let value = super::json_value("routing", &v).map_err(js_error)?;
    Routing::from_value(&value).map_err(js_error)
}

/// Joint angles `q` (n numbers) to `{ displacements: Float64Array(m), pulleyAngles:
/// Float64Array(m) }` for `routing` = `[{ radii: [r_1..r_n], signs: [+1 | -1, ...] }, ...]` (one
/// entry per tendon; radius 0 = the tendon does not pass that joint; the driving pulley is on
/// joint 1): `x_k = sum_i sign_ki r_ki q_i`, pulley angle `x_k / r_k1`.
#[wasm_bindgen(js_name = tendonMap, unchecked_return_type = "TendonMap")]
pub fn tendon_map(#[wasm_bindgen(unchecked_param_type = r#"TendonRouting"#)] routing: JsValue, #[wasm_bindgen(unchecked_param_type = r#"ArrayLike<number>"#)] q: JsValue) -> Result<JsValue, JsError> {
    let r = read_routing(routing)?;
    let q = numbers("q", &q).map_err(js_error)?;
    let (x, a) = r.map(&q).map_err(js_error)?;
    Ok(object(&[("displacements", f64_array(&x).into()), ("pulleyAngles", f64_array(&a).into())]))
}

/// The inverse of `tendonMap`: joint angles (Float64Array(n)) from driving-pulley angles (m
/// numbers). Throws if the routing cannot determine the joints, or the angles are inconsistent.
#[wasm_bindgen(js_name = tendonInverse)]
pub fn tendon_inverse(#[wasm_bindgen(unchecked_param_type = r#"TendonRouting"#)] routing: JsValue, #[wasm_bindgen(unchecked_param_type = r#"ArrayLike<number>"#)] pulley_angles: JsValue) -> Result<Float64Array, JsError> {
    let r = read_routing(routing)?;
    let a = numbers("pulleyAngles", &pulley_angles).map_err(js_error)?;
    Ok(f64_array(&r.inverse(&a).map_err(js_error)?))
}

/// `{ tendons, joints, rank, solvable, tensionControllable: bool | null, tensions:
/// Float64Array | null, reason }` (throws only for malformed routings).
#[wasm_bindgen(js_name = tendonValidate, unchecked_return_type = "TendonReport")]
pub fn tendon_validate(#[wasm_bindgen(unchecked_param_type = r#"TendonRouting"#)] routing: JsValue) -> Result<JsValue, JsError> {
    let r = read_routing(routing)?.validate();
    Ok(object(&[
        ("tendons", (r.tendons as f64).into()),
        ("joints", (r.joints as f64).into()),
        ("rank", (r.rank as f64).into()),
        ("solvable", r.solvable.into()),
        ("tensionControllable", r.tension_controllable.map_or(JsValue::NULL, JsValue::from_bool)),
        ("tensions", r.tensions.map_or(JsValue::NULL, |t| f64_array(&t).into())),
        ("reason", opt_str(&r.reason)),
    ]))
}

/// The structure matrix B (m x n, column-major, `B[k][i] = sign_ki r_ki`).
#[wasm_bindgen(js_name = tendonStructureMatrix)]
pub fn tendon_structure_matrix(#[wasm_bindgen(unchecked_param_type = r#"TendonRouting"#)] routing: JsValue) -> Result<Float64Array, JsError> {
    Ok(f64_array(read_routing(routing)?.structure_matrix().as_slice()))
}

// ---------------------------------------------------------------------------------------------
// Workspaces

/// `count` random joint vectors within the limits (revolute joints without limits: [-pi, pi];
/// reproducible by `seed`): `{ points: Float64Array(3k) tool positions, manipulability:
/// Float64Array(k), measure: "full" | "translational", rank, q: Float64Array(k dof) }`. `full` is
/// Yoshikawa's measure (6+ joints); arms with fewer joints get the product of the `rank` largest
/// singular values of the translational Jacobian. Low values mark the singular surfaces.
#[wasm_bindgen(js_name = sampleWorkspace, unchecked_return_type = "WorkspaceSamples")]
pub fn sample_workspace(robot: &JsRobot, count: f64, seed: f64) -> Result<JsValue, JsError> {
    let (count, seed) = (whole("count", count)?, whole("seed", seed)?);
    let s = crate::workspace::sample_workspace(robot.core(), count.min(usize::MAX as u64) as usize, seed).map_err(js_error)?;
    let (measure, rank) = match s.measure {
        crate::workspace::Measure::Full => ("full", 6),
        crate::workspace::Measure::Translational { rank } => ("translational", rank),
    };
    Ok(object(&[
        ("points", points3(&s.points).into()),
        ("manipulability", f64_array(&s.manipulability).into()),
        ("measure", JsValue::from_str(measure)),
        ("rank", (rank as f64).into()),
        ("q", f64_array(&s.q).into()),
    ]))
}

/// A planar arm's workspace as a filled region: `count` samples marked on a grid about
/// `resolution` cells across: `{ xmin, ymin, cell, nx, ny, cells: Uint8Array(nx ny) }`, cell
/// (ix, iy) at `cells[iy * nx + ix]`: 0 not reached, 1 reached, 2 reached and on the boundary.
/// Throws (`robot`) if the arm is not planar.
#[wasm_bindgen(js_name = planarWorkspace, unchecked_return_type = "WorkspaceGrid")]
pub fn planar_workspace(robot: &JsRobot, count: f64, seed: f64, resolution: f64) -> Result<JsValue, JsError> {
    let (count, seed, res) = (whole("count", count)?, whole("seed", seed)?, whole("resolution", resolution)?);
    let g = crate::workspace::planar_workspace(robot.core(), count.min(usize::MAX as u64) as usize, seed, res.min(1 << 20) as usize).map_err(js_error)?;
    Ok(grid_out(&g))
}
