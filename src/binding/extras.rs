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
    /// Rows of plain-text entries (`c1*c23 - s1*s4`).
    plain: Vec<Vec<String>>,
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
        plain: m.iter().map(|r| r.iter().map(symbolic::plain).collect()).collect(),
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
/// `{ convention, links: [{ name, latex, mathml, entries, plain }], total: {...}, symbols:
/// [{ name, latex, value, variable }] }`. `entries` and `plain` are 4 rows of 4 strings (LaTeX and
/// plain text); `latex` and `mathml` the whole matrix (`mathml` a `<math display="block">`).
/// Notation: `c1 = cos(theta_1)`, `s23 = sin(theta_2 + theta_3)`, lengths `a_i`, `d_i` (modified DH:
/// `a_{i-1}`); `total` is `0T_n = A_1 ... A_n` without the robot's base and tool.
#[wasm_bindgen(js_name = symbolicFkine)]
pub fn symbolic_fkine(description: JsValue) -> Result<JsValue, JsError> {
    if description.is_undefined() || description.is_null() {
        return Err(js_error(Error::new("description", "missing: pass a robot description object (or call robot.symbolicFkine())")));
    }
    let v: serde_json::Value = serde_wasm_bindgen::from_value(description).map_err(|e| js_error(Error::new("description", format!("is not a plain JSON-like object: {e}"))))?;
    let robot = crate::chain::Robot::from_value(&v).map_err(js_error)?;
    symbolic_out(&symbolic::symbolic_fkine(&robot))
}

#[wasm_bindgen(js_class = Robot)]
impl JsRobot {
    /// The closed-form forward kinematics of this robot; see the free function `symbolicFkine`.
    #[wasm_bindgen(js_name = symbolicFkine)]
    pub fn symbolic_fkine_method(&self) -> Result<JsValue, JsError> {
        symbolic_out(&symbolic::symbolic_fkine(self.core()))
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
    Ok(f64_array(tree.transform_vector(&from, &to, &v).map_err(js_error)?.as_slice()))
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
    pub fn add_frame(&mut self, name: JsValue, parent: JsValue, t: JsValue) -> Result<(), JsError> {
        let (name, parent) = (text("name", &name)?, text("parent", &parent)?);
        let t = read_transform("T", &t)?;
        self.inner.add_frame(&name, &parent, t).map_err(js_error)
    }

    /// Replaces `parent_T_name` (call it every tick for a time-varying frame).
    #[wasm_bindgen(js_name = setTransform)]
    pub fn set_transform(&mut self, name: JsValue, t: JsValue) -> Result<(), JsError> {
        let name = text("name", &name)?;
        let t = read_transform("T", &t)?;
        self.inner.set_transform(&name, t).map_err(js_error)
    }

    /// Gives frame `name` a constant body twist `[vx, vy, vz, wx, wy, wz]` (own axes, per second).
    #[wasm_bindgen(js_name = setVelocity)]
    pub fn set_velocity(&mut self, name: JsValue, twist: JsValue) -> Result<(), JsError> {
        let name = text("name", &name)?;
        let x = numbers_n("twist", &twist, 6).map_err(js_error)?;
        self.inner.set_velocity(&name, Vector6::from_column_slice(&x)).map_err(js_error)
    }

    /// Moves every frame that has a velocity on by `dt` seconds (`T <- T exp(dt twist)`).
    pub fn advance(&mut self, dt: f64) -> Result<(), JsError> {
        self.inner.advance(dt).map_err(js_error)
    }

    /// `to_T_from` (16 numbers): maps coordinates written in `from` into `to`.
    pub fn transform(&self, from: JsValue, to: JsValue) -> Result<Float64Array, JsError> {
        let (from, to) = (text("from", &from)?, text("to", &to)?);
        Ok(iso_out(&self.inner.transform(&from, &to).map_err(js_error)?))
    }

    /// Point `p` (3 numbers) written in `from`, re-expressed in `to`.
    #[wasm_bindgen(js_name = transformPoint)]
    pub fn transform_point(&self, from: JsValue, to: JsValue, p: JsValue) -> Result<Float64Array, JsError> {
        let (from, to) = (text("from", &from)?, text("to", &to)?);
        transform_point_out(&self.inner, &from, &to, &p)
    }

    /// Free vector `v` (3 numbers) written in `from`, re-expressed in `to` (rotation only).
    #[wasm_bindgen(js_name = transformVector)]
    pub fn transform_vector(&self, from: JsValue, to: JsValue, v: JsValue) -> Result<Float64Array, JsError> {
        let (from, to) = (text("from", &from)?, text("to", &to)?);
        transform_vector_out(&self.inner, &from, &to, &v)
    }

    /// `[{ name, parent }]`, the world first (parent `null`), parents before children.
    pub fn frames(&self) -> Result<JsValue, JsError> {
        frames_out(&self.inner)
    }

    /// `world_T_frame` of every frame in `frames()` order, 16 numbers each.
    #[wasm_bindgen(js_name = worldTransforms)]
    pub fn world_transforms(&self) -> Float64Array {
        world_transforms_out(&self.inner)
    }

    /// True if a frame of that name exists.
    pub fn has(&self, name: JsValue) -> bool {
        name.as_string().map_or(false, |n| self.inner.contains(&n))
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
    pub fn set_joints(&mut self, q: JsValue) -> Result<(), JsError> {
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

    /// `to_T_from` (16 numbers).
    pub fn transform(&self, from: JsValue, to: JsValue) -> Result<Float64Array, JsError> {
        let (from, to) = (text("from", &from)?, text("to", &to)?);
        Ok(iso_out(&self.inner.tree().transform(&from, &to).map_err(js_error)?))
    }

    /// Point `p` written in `from`, re-expressed in `to`, e.g. a lidar return into the world.
    #[wasm_bindgen(js_name = transformPoint)]
    pub fn transform_point(&self, from: JsValue, to: JsValue, p: JsValue) -> Result<Float64Array, JsError> {
        let (from, to) = (text("from", &from)?, text("to", &to)?);
        transform_point_out(self.inner.tree(), &from, &to, &p)
    }

    /// Free vector `v` written in `from`, re-expressed in `to`.
    #[wasm_bindgen(js_name = transformVector)]
    pub fn transform_vector(&self, from: JsValue, to: JsValue, v: JsValue) -> Result<Float64Array, JsError> {
        let (from, to) = (text("from", &from)?, text("to", &to)?);
        transform_vector_out(self.inner.tree(), &from, &to, &v)
    }

    /// `[{ name, parent }]`.
    pub fn frames(&self) -> Result<JsValue, JsError> {
        frames_out(self.inner.tree())
    }

    /// `world_T_frame` of every frame in `frames()` order, 16 numbers each.
    #[wasm_bindgen(js_name = worldTransforms)]
    pub fn world_transforms(&self) -> Float64Array {
        world_transforms_out(self.inner.tree())
    }
}

impl Default for JsMobileManipulator {
    fn default() -> Self {
        JsMobileManipulator::new()
    }
}
