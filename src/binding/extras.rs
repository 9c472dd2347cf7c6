//! JS API of the "beyond the serial arm" modules: symbolic forward kinematics, frame trees and
//! the vehicle example, Delta and five-bar parallel manipulators, mechanism counts, tendon
//! transmissions, and workspace sampling. Thin wrappers: read the arguments through
//! [`super::input`], call the core, convert the result.
//!
//! As in the rest of the binding: parameter objects are serde structs read as JSON text (unknown
//! fields refused, errors naming `params.field`), results are serde structs whose numeric vectors
//! are `Float64Array`s (`Vector`), TypeScript comes from the same structs (tsify). Objects whose
//! state changes (`FrameTree`, `MobileManipulator`) keep it in a `RefCell` that is borrowed only
//! after every argument has been read and never while JS runs, so a getter that calls back into
//! the same object while its argument is read gets an answer, not a held borrow.

use super::input::{self, count, numbers_n, rigid, string, vector3};
use super::robot::{mechanism_space, JsRobot, Vector, MAX_MECHANISM_PARTS};
use super::{js_error, to_js};
use crate::error::{Error, Result};
use crate::frames::{FrameTree, MobileManipulator};
use crate::parallel::{
    Delta as CoreDelta, DeltaParams as CoreDeltaParams, FiveBar as CoreFiveBar,
    FiveBarParams as CoreFiveBarParams,
};
use crate::symbolic;
use crate::tendon::Routing;
use crate::transform::to_isometry;
use crate::workspace::{Grid2, Measure};
use js_sys::Float64Array;
use nalgebra::{Isometry3, Point3, Vector2, Vector3, Vector6};
use serde::{Deserialize, Serialize};
use std::cell::{Ref, RefCell, RefMut};
use tsify_next::Tsify;
use wasm_bindgen::prelude::*;

use crate::clock::{Clock, TimeBudget};
use crate::limits::{
    MAX_GRID_RESOLUTION, MAX_TENDONS, MAX_TENDON_JOINTS, MAX_WORKSPACE_JOINT_VALUES,
    MAX_WORKSPACE_SAMPLES,
};

/// The largest seed of the workspace samplers: whole numbers below 2^32 (as many distinct
/// sequences as a page needs, and the same range on every target).
pub const MAX_SEED: usize = u32::MAX as usize;

/// The error for an object whose state is borrowed by a call that has not returned. Borrows are
/// never held while JS runs, so this only turns an impossible case into an Error instead of a
/// panic (a panic in wasm is a trap).
fn busy(class: &str) -> JsError {
    js_error(Error::new(
        format!("this {class}"),
        "is being changed by another call that has not returned",
    ))
}

fn shared<'a, T>(cell: &'a RefCell<T>, class: &str) -> std::result::Result<Ref<'a, T>, JsError> {
    cell.try_borrow().map_err(|_| busy(class))
}

fn exclusive<'a, T>(
    cell: &'a RefCell<T>,
    class: &str,
) -> std::result::Result<RefMut<'a, T>, JsError> {
    cell.try_borrow_mut().map_err(|_| busy(class))
}

/// A fresh `Float64Array` of `values`.
fn fresh(values: &[f64]) -> std::result::Result<Float64Array, JsError> {
    input::result(values, &JsValue::UNDEFINED).map_err(js_error)
}

/// Points back to back in one vector (2 or 3 numbers each).
fn flat<const D: usize>(points: &[nalgebra::SVector<f64, D>]) -> Vector {
    let v: Vec<f64> = points.iter().flat_map(|p| p.iter().copied()).collect();
    Vector::new(&v)
}

/// A seed argument of the samplers.
fn seed(v: &JsValue) -> Result<u64> {
    count("seed", v, MAX_SEED).map(|s| s as u64)
}

// ---------------------------------------------------------------------------------------------
// Symbolic forward kinematics

/// One symbolic 4x4 matrix: `entries` are 4 rows of 4 LaTeX strings (`c_{1}` = cos theta_1,
/// `s_{23}` = sin(theta_2 + theta_3)); `latex` and `mathml` the whole matrix.
#[derive(Serialize, Tsify)]
pub struct SymbolicMatrix {
    /// `{}^{0}A_{1}` etc.
    name: String,
    latex: String,
    /// A `<math display="block">` element.
    mathml: String,
    /// Rows of LaTeX entries.
    entries: Vec<Vec<String>>,
    /// Rows of the entries in the lecture's factored form (`c_{1} \left(...\right) - s_{1} ...`), LaTeX.
    #[serde(rename = "factoredLatex")]
    factored_latex: Vec<Vec<String>>,
    /// The same as Presentation MathML (an `<mrow>` each).
    #[serde(rename = "factoredMathml")]
    factored_mathml: Vec<Vec<String>>,
}

/// A symbol of a symbolic result: a DH length's value, or a joint variable's constant offset.
#[derive(Serialize, Tsify)]
pub struct SymbolicSymbol {
    name: String,
    latex: String,
    value: f64,
    variable: bool,
}

/// `symbolicFkine`: A_1 ... A_n and 0T_n = A_1 ... A_n (no base, no tool).
#[derive(Serialize, Tsify)]
pub struct SymbolicFk {
    #[tsify(type = r#""standard" | "modified""#)]
    convention: &'static str,
    links: Vec<SymbolicMatrix>,
    total: SymbolicMatrix,
    symbols: Vec<SymbolicSymbol>,
}

fn matrix_out(name: &str, pre: usize, post: usize, m: &symbolic::SymbolicMatrix) -> SymbolicMatrix {
    SymbolicMatrix {
        name: format!("{{}}^{{{pre}}}{name}_{{{post}}}"),
        latex: symbolic::render::latex_matrix(name, pre, post, m),
        mathml: symbolic::render::mathml_matrix(name, pre, post, m),
        entries: m
            .iter()
            .map(|r| r.iter().map(symbolic::latex).collect())
            .collect(),
        factored_latex: m
            .iter()
            .map(|r| r.iter().map(symbolic::render::factored_latex).collect())
            .collect(),
        factored_mathml: m
            .iter()
            .map(|r| r.iter().map(symbolic::render::factored_mathml).collect())
            .collect(),
    }
}

fn symbolic_out(fk: &symbolic::SymbolicFk) -> std::result::Result<JsValue, JsError> {
    let n = fk.links.len();
    to_js(&SymbolicFk {
        convention: fk.convention().as_str(),
        links: fk
            .links
            .iter()
            .enumerate()
            .map(|(i, m)| matrix_out("A", i, i + 1, m))
            .collect(),
        total: matrix_out("T", 0, n, &fk.total),
        symbols: fk
            .symbols
            .iter()
            .map(|s| SymbolicSymbol {
                name: s.name.clone(),
                latex: s.latex.clone(),
                value: s.value,
                variable: s.variable,
            })
            .collect(),
    })
}

/// Closed-form forward kinematics of a robot description (the object `new Robot` takes):
/// `{ convention, links: [{ name, latex, mathml, entries }], total: {...}, symbols: [{ name,
/// latex, value, variable }] }`. `entries` are 4 rows of 4 LaTeX strings; `latex` and `mathml`
/// the whole matrix (`mathml` a `<math display="block">` element).
/// Notation: `c1 = cos(theta_1)`, `s23 = sin(theta_2 + theta_3)`, lengths `a_i`, `d_i` (modified DH:
/// `a_{i-1}`); `total` is `0T_n = A_1 ... A_n` without the robot's base and tool.
#[wasm_bindgen(js_name = symbolicFkine, unchecked_return_type = "SymbolicFk")]
pub fn symbolic_fkine(
    #[wasm_bindgen(unchecked_param_type = "RobotDescription")] description: JsValue,
) -> std::result::Result<JsValue, JsError> {
    if input::is_absent(&description) {
        return Err(js_error(Error::new(
            "description",
            "missing: pass a robot description object (or call robot.symbolicFkine())",
        )));
    }
    let v = input::json_value("description", &description).map_err(js_error)?;
    let robot = crate::chain::Robot::from_value(&v).map_err(js_error)?;
    symbolic_out(&symbolic::symbolic_fkine(&robot).map_err(js_error)?)
}

// ---------------------------------------------------------------------------------------------
// Workspaces (methods of Robot: a method gets the package's freed-object guard, a free function
// taking `robot: &Robot` would enter wasm with a freed robot's null pointer)

/// `robot.sampleWorkspace`: tool positions of random joint vectors and the manipulability at each.
#[derive(Serialize, Tsify)]
pub struct WorkspaceSamples {
    /// Tool positions, 3 numbers each.
    #[tsify(type = "Float64Array")]
    points: Vector,
    #[tsify(type = "Float64Array")]
    manipulability: Vector,
    #[tsify(type = r#""full" | "translational""#)]
    measure: &'static str,
    rank: usize,
    /// The joint vectors sampled, dof numbers each.
    #[tsify(type = "Float64Array")]
    q: Vector,
    /// False when the time budget ran out first (the samples are then the first ones drawn).
    complete: bool,
}

/// A 2D occupancy grid: `cells[iy * nx + ix]` is 0 (not reached), 1 (reached) or 2 (reached, on
/// the boundary); cell (ix, iy) starts at (xmin + ix cell, ymin + iy cell).
#[derive(Serialize, Tsify)]
pub struct WorkspaceGrid {
    xmin: f64,
    ymin: f64,
    cell: f64,
    nx: usize,
    ny: usize,
    #[tsify(type = "Float64Array")]
    cells: Vector,
    /// False when the time budget ran out first.
    complete: bool,
}

impl From<&Grid2> for WorkspaceGrid {
    fn from(g: &Grid2) -> WorkspaceGrid {
        let cells: Vec<f64> = g.cells.iter().map(|&c| f64::from(c)).collect();
        WorkspaceGrid {
            xmin: g.xmin,
            ymin: g.ymin,
            cell: g.cell,
            nx: g.nx,
            ny: g.ny,
            cells: Vector::new(&cells),
            complete: g.complete,
        }
    }
}

/// The optional `timeBudgetMs` of a sampler (milliseconds, measured by `Date.now`).
fn time_budget(v: &Option<JsValue>) -> Result<Option<TimeBudget>> {
    let ms = input::optional_number("timeBudgetMs", &v.clone().unwrap_or_default())?;
    ms.map(|ms| TimeBudget::new(ms, Clock::new(js_sys::Date::now)))
        .transpose()
}

/// A sample count in `0..=MAX_WORKSPACE_SAMPLES`.
fn samples(v: &JsValue) -> Result<usize> {
    count("count", v, MAX_WORKSPACE_SAMPLES)
}

/// Cells across a grid, `2..=MAX_GRID_RESOLUTION`.
fn resolution(v: &JsValue) -> Result<usize> {
    let r = count("resolution", v, MAX_GRID_RESOLUTION)?;
    if r < 2 {
        return Err(Error::new(
            "resolution",
            format!("is {r}; a grid needs at least 2 cells across"),
        ));
    }
    Ok(r)
}

#[wasm_bindgen(js_class = Robot)]
impl JsRobot {
    /// An S-R-S arm's arm angle at `q` (radians, in (-pi, pi]): the angle of the elbow about the
    /// shoulder-wrist line, 0 when it lies on the side joint 1's axis points to (the `armAngle`
    /// of `ikineAll`); `undefined` where it has none (the elbow on the shoulder-wrist line, or that
    /// line along joint 1's axis). Throws for an arm that is not S-R-S, or a bad q. In the full
    /// build only (the lean one's size budget has no room for it).
    #[wasm_bindgen(js_name = armAngle)]
    pub fn arm_angle(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
    ) -> std::result::Result<Option<f64>, JsError> {
        let q = self.read_q(&q)?;
        self.core().arm_angle(&q).map_err(js_error)
    }

    /// The closed-form forward kinematics of this robot; see the function `symbolicFkine`.
    #[wasm_bindgen(js_name = symbolicFkine, unchecked_return_type = "SymbolicFk")]
    pub fn symbolic_fkine_method(&self) -> std::result::Result<JsValue, JsError> {
        symbolic_out(&symbolic::symbolic_fkine(self.core()).map_err(js_error)?)
    }

    /// `count` random joint vectors within the limits (revolute joints without limits: [-pi, pi];
    /// reproducible by `seed`, a whole number below 2^32): `{ points: Float64Array(3k) tool
    /// positions, manipulability: Float64Array(k), measure: "full" | "translational", rank, q:
    /// Float64Array(k dof) }`. `full` is Yoshikawa's measure (6+ joints); arms with fewer joints
    /// get the product of the `rank` largest singular values of the translational Jacobian. Low
    /// values mark the singular surfaces. At most 200 000 samples and 2 * 10^6 joint values
    /// (`count * dof`) per call. With `timeBudgetMs` it stops when the budget runs out, returning
    /// the samples drawn so far with `complete: false`.
    #[wasm_bindgen(js_name = sampleWorkspace, unchecked_return_type = "WorkspaceSamples")]
    pub fn sample_workspace(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] count: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "number", js_name = "timeBudgetMs")]
        time_budget_ms: Option<JsValue>,
    ) -> std::result::Result<JsValue, JsError> {
        let k = samples(&count).map_err(js_error)?;
        let seed = self::seed(&seed).map_err(js_error)?;
        let budget = time_budget(&time_budget_ms).map_err(js_error)?;
        let dof = self.core().dof();
        if k.saturating_mul(dof) > MAX_WORKSPACE_JOINT_VALUES {
            return Err(js_error(Error::new("count", format!("{k} samples of a {dof}-joint arm are {} joint values; at most {MAX_WORKSPACE_JOINT_VALUES} per call", k * dof))));
        }
        let s = match budget {
            Some(b) => crate::workspace::sample_workspace_within(self.core(), k, seed, b),
            None => crate::workspace::sample_workspace(self.core(), k, seed),
        }
        .map_err(js_error)?;
        let (measure, rank) = match s.measure {
            Measure::Full => ("full", 6),
            Measure::Translational { rank } => ("translational", rank),
        };
        to_js(&WorkspaceSamples {
            points: flat(&s.points),
            manipulability: Vector::new(&s.manipulability),
            measure,
            rank,
            q: Vector::new(&s.q),
            complete: s.complete,
        })
    }

    /// A planar arm's workspace as a filled region: `count` samples (as `sampleWorkspace`, at
    /// most 200 000) marked on a grid about `resolution` cells across (2 to 1000): `{ xmin, ymin,
    /// cell, nx, ny, cells: Float64Array(nx ny) }`, cell (ix, iy) at `cells[iy * nx + ix]`: 0 not
    /// reached, 1 reached, 2 reached and on the boundary. Throws (`robot`) if the arm is not
    /// planar. With `timeBudgetMs` it stops when the budget runs out (`complete: false`).
    #[wasm_bindgen(js_name = planarWorkspace, unchecked_return_type = "WorkspaceGrid")]
    pub fn planar_workspace(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] count: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] resolution: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "number", js_name = "timeBudgetMs")]
        time_budget_ms: Option<JsValue>,
    ) -> std::result::Result<JsValue, JsError> {
        let k = samples(&count).map_err(js_error)?;
        let seed = self::seed(&seed).map_err(js_error)?;
        let r = self::resolution(&resolution).map_err(js_error)?;
        let g = match time_budget(&time_budget_ms).map_err(js_error)? {
            Some(b) => crate::workspace::planar_workspace_within(self.core(), k, seed, r, b),
            None => crate::workspace::planar_workspace(self.core(), k, seed, r),
        }
        .map_err(js_error)?;
        to_js(&WorkspaceGrid::from(&g))
    }
}

// ---------------------------------------------------------------------------------------------
// Frame trees

/// `[{ name, parent }]` of `FrameTree.frames()`.
#[derive(Serialize, Tsify)]
#[tsify(missing_as_null)]
pub struct FrameInfo {
    name: String,
    /// `null` for the world.
    parent: Option<String>,
}

fn frame_list(tree: &FrameTree) -> Vec<FrameInfo> {
    let fs = tree.frames();
    fs.iter()
        .map(|f| FrameInfo {
            name: f.name.clone(),
            parent: f.parent.map(|p| fs[p].name.clone()),
        })
        .collect()
}

fn world_transforms_of(tree: &FrameTree) -> Vec<f64> {
    tree.world_transforms()
        .iter()
        .flat_map(|t| t.to_homogeneous().as_slice().to_vec())
        .collect()
}

fn read_transform(arg: &str, t: &JsValue) -> Result<Isometry3<f64>> {
    Ok(to_isometry(&rigid(arg, t)?))
}

/// Named frames with parents, rooted at `"world"`. Each frame stores `parent_T_frame` (maps
/// coordinates in the frame into its parent; 4x4 column-major or nested rows). Numeric results
/// are fresh `Float64Array`s, or the caller's target `out` (the last argument), filled.
#[wasm_bindgen(js_name = FrameTree)]
pub struct JsFrameTree {
    inner: RefCell<FrameTree>,
}

impl JsFrameTree {
    fn from_core(tree: FrameTree) -> JsFrameTree {
        JsFrameTree {
            inner: RefCell::new(tree),
        }
    }

    fn tree(&self) -> std::result::Result<Ref<'_, FrameTree>, JsError> {
        shared(&self.inner, "FrameTree")
    }

    fn tree_mut(&self) -> std::result::Result<RefMut<'_, FrameTree>, JsError> {
        exclusive(&self.inner, "FrameTree")
    }
}

#[wasm_bindgen(js_class = FrameTree)]
impl JsFrameTree {
    /// A tree holding only `"world"`.
    #[wasm_bindgen(constructor)]
    pub fn new() -> JsFrameTree {
        JsFrameTree::from_core(FrameTree::new())
    }

    /// Adds frame `name` under `parent` with `parent_T_name = T` (a rigid 4x4).
    #[wasm_bindgen(js_name = addFrame)]
    pub fn add_frame(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
        #[wasm_bindgen(unchecked_param_type = "string")] parent: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Matrix4Like")] t: JsValue,
    ) -> std::result::Result<(), JsError> {
        let name = string("name", &name).map_err(js_error)?;
        let parent = string("parent", &parent).map_err(js_error)?;
        let t = read_transform("T", &t).map_err(js_error)?;
        self.tree_mut()?
            .add_frame(&name, &parent, t)
            .map_err(js_error)
    }

    /// Replaces `parent_T_name` (call it every tick for a time-varying frame).
    #[wasm_bindgen(js_name = setTransform)]
    pub fn set_transform(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Matrix4Like")] t: JsValue,
    ) -> std::result::Result<(), JsError> {
        let name = string("name", &name).map_err(js_error)?;
        let t = read_transform("T", &t).map_err(js_error)?;
        self.tree_mut()?.set_transform(&name, t).map_err(js_error)
    }

    /// Gives frame `name` a constant body twist `[vx, vy, vz, wx, wy, wz]` (own axes, per second).
    #[wasm_bindgen(js_name = setVelocity)]
    pub fn set_velocity(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] twist: JsValue,
    ) -> std::result::Result<(), JsError> {
        let name = string("name", &name).map_err(js_error)?;
        let x = numbers_n("twist", &twist, 6).map_err(js_error)?;
        self.tree_mut()?
            .set_velocity(&name, Vector6::from_column_slice(&x))
            .map_err(js_error)
    }

    /// Moves every frame that has a velocity on by `dt` seconds (`T <- T exp(dt twist)`).
    pub fn advance(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] dt: JsValue,
    ) -> std::result::Result<(), JsError> {
        let dt = input::number("dt", &dt).map_err(js_error)?;
        self.tree_mut()?.advance(dt).map_err(js_error)
    }

    /// `to_T_from` (16 numbers, column-major): maps coordinates written in `from` into `to`.
    pub fn transform(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] from: JsValue,
        #[wasm_bindgen(unchecked_param_type = "string")] to: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Float64Array")] out: JsValue,
    ) -> std::result::Result<Float64Array, JsError> {
        let from = string("from", &from).map_err(js_error)?;
        let to = string("to", &to).map_err(js_error)?;
        let t = self.tree()?.transform(&from, &to).map_err(js_error)?;
        input::result(t.to_homogeneous().as_slice(), &out).map_err(js_error)
    }

    /// Point `p` (3 numbers) written in `from`, re-expressed in `to`.
    #[wasm_bindgen(js_name = transformPoint)]
    pub fn transform_point(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] from: JsValue,
        #[wasm_bindgen(unchecked_param_type = "string")] to: JsValue,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] p: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Float64Array")] out: JsValue,
    ) -> std::result::Result<Float64Array, JsError> {
        let from = string("from", &from).map_err(js_error)?;
        let to = string("to", &to).map_err(js_error)?;
        let p = vector3("p", &p).map_err(js_error)?;
        let q = self
            .tree()?
            .transform_point(&from, &to, &Point3::from(p))
            .map_err(js_error)?;
        input::result(q.coords.as_slice(), &out).map_err(js_error)
    }

    /// Free vector `v` (3 numbers) written in `from`, re-expressed in `to` (rotation only).
    #[wasm_bindgen(js_name = transformVector)]
    pub fn transform_vector(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] from: JsValue,
        #[wasm_bindgen(unchecked_param_type = "string")] to: JsValue,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] v: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Float64Array")] out: JsValue,
    ) -> std::result::Result<Float64Array, JsError> {
        let from = string("from", &from).map_err(js_error)?;
        let to = string("to", &to).map_err(js_error)?;
        let v = vector3("v", &v).map_err(js_error)?;
        let w = self
            .tree()?
            .transform_vector(&from, &to, &v)
            .map_err(js_error)?;
        input::result(w.as_slice(), &out).map_err(js_error)
    }

    /// `[{ name, parent }]`, the world first (parent `null`), parents before children.
    #[wasm_bindgen(unchecked_return_type = "FrameInfo[]")]
    pub fn frames(&self) -> std::result::Result<JsValue, JsError> {
        let list = frame_list(&*self.tree()?);
        to_js(&list)
    }

    /// `world_T_frame` of every frame in `frames()` order, 16 numbers each.
    #[wasm_bindgen(js_name = worldTransforms)]
    pub fn world_transforms(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "Float64Array")] out: JsValue,
    ) -> std::result::Result<Float64Array, JsError> {
        let values = world_transforms_of(&*self.tree()?);
        input::result(&values, &out).map_err(js_error)
    }

    /// True if a frame of that name exists (`name` must be a string).
    pub fn has(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
    ) -> std::result::Result<bool, JsError> {
        let name = string("name", &name).map_err(js_error)?;
        Ok(self.tree()?.contains(&name))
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
    inner: RefCell<MobileManipulator>,
}

impl JsMobileManipulator {
    fn vehicle(&self) -> std::result::Result<Ref<'_, MobileManipulator>, JsError> {
        shared(&self.inner, "MobileManipulator")
    }

    fn vehicle_mut(&self) -> std::result::Result<RefMut<'_, MobileManipulator>, JsError> {
        exclusive(&self.inner, "MobileManipulator")
    }
}

#[wasm_bindgen(js_class = MobileManipulator)]
impl JsMobileManipulator {
    /// The example vehicle at the origin, heading 0, arm at q = 0.
    #[wasm_bindgen(constructor)]
    pub fn new() -> JsMobileManipulator {
        JsMobileManipulator {
            inner: RefCell::new(MobileManipulator::example()),
        }
    }

    /// Places the base at `(x, y)` with `heading` (radians about world z).
    #[wasm_bindgen(js_name = setBasePose)]
    pub fn set_base_pose(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] x: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] heading: JsValue,
    ) -> std::result::Result<(), JsError> {
        let x = input::number("x", &x).map_err(js_error)?;
        let y = input::number("y", &y).map_err(js_error)?;
        let heading = input::number("heading", &heading).map_err(js_error)?;
        self.vehicle_mut()?
            .set_base_pose(x, y, heading)
            .map_err(js_error)
    }

    /// Drives for `dt` seconds at speed `v` and turn rate `omega` (a unicycle, integrated exactly).
    pub fn drive(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] v: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] omega: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] dt: JsValue,
    ) -> std::result::Result<(), JsError> {
        let v = input::number("v", &v).map_err(js_error)?;
        let omega = input::number("omega", &omega).map_err(js_error)?;
        let dt = input::number("dt", &dt).map_err(js_error)?;
        self.vehicle_mut()?.drive(v, omega, dt).map_err(js_error)
    }

    /// `[x, y, heading]`.
    #[wasm_bindgen(js_name = basePose)]
    pub fn base_pose(&self) -> std::result::Result<Float64Array, JsError> {
        let pose = self.vehicle()?.base_pose();
        fresh(&pose)
    }

    /// Moves the arm to `q` (one number per arm joint, 6).
    #[wasm_bindgen(js_name = setJoints)]
    pub fn set_joints(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
    ) -> std::result::Result<(), JsError> {
        let n = self.vehicle()?.robot().dof();
        let q = numbers_n("q", &q, n).map_err(js_error)?;
        self.vehicle_mut()?.set_joints(&q).map_err(js_error)
    }

    /// The arm's joint vector.
    pub fn joints(&self) -> std::result::Result<Float64Array, JsError> {
        let q = self.vehicle()?.joints().to_vec();
        fresh(&q)
    }

    /// The arm as a `Robot` (its `fkine` is relative to `arm_mount`).
    pub fn robot(&self) -> std::result::Result<JsRobot, JsError> {
        Ok(JsRobot::from_core(self.vehicle()?.robot().clone()))
    }

    /// A snapshot of the frame tree (a `FrameTree`: `transform`, `transformPoint`,
    /// `transformVector`, `frames`, `worldTransforms`), e.g. `m.tree().transformPoint("lidar",
    /// "world", p)`. Take a new one after driving or moving the arm.
    pub fn tree(&self) -> std::result::Result<JsFrameTree, JsError> {
        Ok(JsFrameTree::from_core(self.vehicle()?.tree().clone()))
    }
}

impl Default for JsMobileManipulator {
    fn default() -> Self {
        JsMobileManipulator::new()
    }
}

// ---------------------------------------------------------------------------------------------
// Delta

/// The dimensions of `new Delta(params)` (the robot's length units; limits in radians); every
/// field optional, `undefined` or `null` meaning the default.
#[derive(Deserialize, Tsify, Default)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct DeltaParams {
    /// Base centre to each motor axis (R); default 0.2.
    #[tsify(optional)]
    base_radius: Option<f64>,
    /// Platform centre to each forearm attachment (r); default 0.05.
    #[tsify(optional)]
    effector_radius: Option<f64>,
    /// Upper arm, motor axis to elbow (L); default 0.3.
    #[tsify(optional)]
    upper_arm: Option<f64>,
    /// Forearm (parallelogram) length, elbow to platform (l); default 0.8.
    #[tsify(optional)]
    forearm: Option<f64>,
    /// Motor angle limits `[lo, hi]`, radians, the same for the three motors; default
    /// [-40 deg, 100 deg].
    #[tsify(type = "ArrayLike<number>", optional)]
    limits: Option<[f64; 2]>,
}

impl DeltaParams {
    fn into_core(self) -> CoreDeltaParams {
        let d = CoreDeltaParams::default();
        CoreDeltaParams {
            base_radius: self.base_radius.unwrap_or(d.base_radius),
            effector_radius: self.effector_radius.unwrap_or(d.effector_radius),
            upper_arm: self.upper_arm.unwrap_or(d.upper_arm),
            forearm: self.forearm.unwrap_or(d.forearm),
            limits: self.limits.unwrap_or(d.limits),
        }
    }
}

/// `delta.params()`: every field of [`DeltaParams`], filled in.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct DeltaParamsOut {
    base_radius: f64,
    effector_radius: f64,
    upper_arm: f64,
    forearm: f64,
    limits: Vector,
}

/// `delta.ikine`: motor angles (elbow-out branch) or why there are none.
#[derive(Serialize, Tsify)]
#[tsify(missing_as_null)]
pub struct DeltaIk {
    reachable: bool,
    #[tsify(type = "Float64Array | null")]
    angles: Option<Vector>,
    reason: Option<String>,
}

/// `delta.fkine`: `solutions` holds 0, 1 or 2 points (3 numbers each), lowest first; `chosen`
/// indexes the assembled one.
#[derive(Serialize, Tsify)]
#[tsify(missing_as_null)]
pub struct DeltaFk {
    #[tsify(type = "Float64Array")]
    solutions: Vector,
    chosen: Option<usize>,
    #[tsify(type = "Float64Array | null")]
    position: Option<Vector>,
    reason: Option<String>,
}

/// `delta.singularity`: measures in [0, 1], 0 = singular; `jacobian` dP/dtheta, column-major.
#[derive(Serialize, Tsify)]
#[tsify(missing_as_null)]
pub struct DeltaSingularity {
    #[tsify(type = "Float64Array")]
    inverse: Vector,
    direct: f64,
    singular: bool,
    #[tsify(type = "Float64Array | null")]
    jacobian: Option<Vector>,
}

/// `delta.workspace`: reachable platform positions (3 numbers each) and the smallest singularity
/// measure at each.
#[derive(Serialize, Tsify)]
pub struct DeltaWorkspace {
    #[tsify(type = "Float64Array")]
    points: Vector,
    #[tsify(type = "Float64Array")]
    measure: Vector,
    /// False when the time budget ran out first.
    complete: bool,
}

/// `delta.geometry`: points for drawing, 3 numbers each.
#[derive(Serialize, Tsify)]
#[tsify(missing_as_null)]
pub struct DeltaGeometry {
    #[tsify(type = "Float64Array")]
    motors: Vector,
    #[tsify(type = "Float64Array")]
    elbows: Vector,
    #[tsify(type = "Float64Array")]
    attachments: Vector,
    #[tsify(type = "Float64Array | null")]
    effector: Option<Vector>,
}

/// A symmetric Delta robot. Base frame z up, the platform below (z < 0); arm i at azimuth
/// 120 i degrees; motor angle 0 = upper arm horizontal outward, positive = elbow down (radians).
#[wasm_bindgen(js_name = Delta)]
pub struct JsDelta {
    inner: CoreDelta,
}

fn angles3(v: &JsValue) -> Result<[f64; 3]> {
    let mut a = [0.0; 3];
    input::read_into("angles", v, &mut a)?;
    Ok(a)
}

#[wasm_bindgen(js_class = Delta)]
impl JsDelta {
    /// `new Delta({ baseRadius, effectorRadius, upperArm, forearm, limits: [lo, hi] })`; every
    /// field optional (defaults: 0.2, 0.05, 0.3, 0.8, [-40 deg, 100 deg]). Throws naming the
    /// field (`params.forearm: ...`).
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_optional_param_type = "DeltaParams")] params: JsValue,
    ) -> std::result::Result<JsDelta, JsError> {
        let p = input::object::<DeltaParams>("params", &params).map_err(js_error)?;
        Ok(JsDelta {
            inner: CoreDelta::new(p.into_core()).map_err(|e| js_error(e.within("params")))?,
        })
    }

    /// The parameters `{ baseRadius, effectorRadius, upperArm, forearm, limits }`, every one.
    #[wasm_bindgen(unchecked_return_type = "Required<DeltaParams>")]
    pub fn params(&self) -> std::result::Result<JsValue, JsError> {
        let p = &self.inner.params;
        to_js(&DeltaParamsOut {
            base_radius: p.base_radius,
            effector_radius: p.effector_radius,
            upper_arm: p.upper_arm,
            forearm: p.forearm,
            limits: Vector::new(&p.limits),
        })
    }

    /// Motor angles for platform position `xyz`: `{ reachable, angles: Float64Array(3) | null,
    /// reason: string | null }` (elbow-out branch; unreachable is not an error).
    #[wasm_bindgen(unchecked_return_type = "DeltaIk")]
    pub fn ikine(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] xyz: JsValue,
    ) -> std::result::Result<JsValue, JsError> {
        let p = vector3("xyz", &xyz).map_err(js_error)?;
        let r = self.inner.ikine(&p).map_err(js_error)?;
        to_js(&DeltaIk {
            reachable: r.reachable,
            angles: r.angles.map(|a| Vector::new(&a)),
            reason: r.reason,
        })
    }

    /// Platform positions for motor `angles`: `{ solutions: Float64Array(3k) (k = 0, 1, 2, lowest
    /// first), chosen: index | null, position: Float64Array(3) | null, reason }`.
    #[wasm_bindgen(unchecked_return_type = "DeltaFk")]
    pub fn fkine(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] angles: JsValue,
    ) -> std::result::Result<JsValue, JsError> {
        let a = angles3(&angles).map_err(js_error)?;
        let r = self.inner.fkine(&a).map_err(js_error)?;
        to_js(&DeltaFk {
            solutions: flat(&r.solutions),
            chosen: r.chosen,
            position: r.chosen.map(|i| Vector::new(r.solutions[i].as_slice())),
            reason: r.reason,
        })
    }

    /// `{ inverse: Float64Array(3), direct, singular, jacobian: Float64Array(9) | null }` at a
    /// consistent (`xyz`, `angles`) pair; measures in [0, 1], 0 = singular; `jacobian` is
    /// dP/dtheta, column-major.
    #[wasm_bindgen(unchecked_return_type = "DeltaSingularity")]
    pub fn singularity(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] xyz: JsValue,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] angles: JsValue,
    ) -> std::result::Result<JsValue, JsError> {
        let p = vector3("xyz", &xyz).map_err(js_error)?;
        let a = angles3(&angles).map_err(js_error)?;
        let s = self.inner.singularity(&p, &a).map_err(js_error)?;
        to_js(&DeltaSingularity {
            inverse: Vector::new(&s.inverse),
            direct: s.direct,
            singular: s.singular,
            jacobian: s.jacobian.map(|j| Vector::new(j.as_slice())),
        })
    }

    /// `count` reachable platform positions (at most 200 000) from motor angles drawn within the
    /// limits (reproducible by `seed`, a whole number below 2^32): `{ points: Float64Array(3k),
    /// measure: Float64Array(k) }`, measure = the smallest singularity measure at each point
    /// (0 = singular). A robot that rarely assembles may return fewer points. With
    /// `timeBudgetMs` it stops when the budget runs out (`complete: false`).
    #[wasm_bindgen(unchecked_return_type = "DeltaWorkspace")]
    pub fn workspace(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] count: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "number", js_name = "timeBudgetMs")]
        time_budget_ms: Option<JsValue>,
    ) -> std::result::Result<JsValue, JsError> {
        let k = samples(&count).map_err(js_error)?;
        let seed = self::seed(&seed).map_err(js_error)?;
        let w = match time_budget(&time_budget_ms).map_err(js_error)? {
            Some(b) => self.inner.workspace_within(k, seed, b).map_err(js_error)?,
            None => {
                let (points, measure) = self.inner.workspace(k, seed).map_err(js_error)?;
                crate::parallel::DeltaWorkspace {
                    points,
                    measure,
                    complete: true,
                }
            }
        };
        to_js(&DeltaWorkspace {
            points: flat(&w.points),
            measure: Vector::new(&w.measure),
            complete: w.complete,
        })
    }

    /// Points for drawing at motor `angles`: `{ motors, elbows, attachments: Float64Array(9) each
    /// (3 points), effector: Float64Array(3) | null }`; `attachments` (the forearm ends on the
    /// platform) are only meaningful when `effector` is not null.
    #[wasm_bindgen(unchecked_return_type = "DeltaGeometry")]
    pub fn geometry(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] angles: JsValue,
    ) -> std::result::Result<JsValue, JsError> {
        let th = angles3(&angles).map_err(js_error)?;
        let d = &self.inner;
        let fk = d.fkine(&th).map_err(js_error)?;
        let p = fk.chosen.map(|i| fk.solutions[i]);
        let centre = p.unwrap_or_else(Vector3::zeros);
        to_js(&DeltaGeometry {
            motors: flat(&[0, 1, 2].map(|i| d.motor(i))),
            elbows: flat(&[0, 1, 2].map(|i| d.elbow(i, th[i]))),
            attachments: flat(&[0, 1, 2].map(|i| centre + d.attachment(i))),
            effector: p.map(|p| Vector::new(p.as_slice())),
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Five-bar

/// The dimensions and branch choices of `new FiveBar(params)` (lengths in the robot's units,
/// angles in radians); every field optional, `undefined` or `null` meaning the default.
#[derive(Deserialize, Tsify, Default)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct FiveBarParams {
    /// Distance between the motors, d; default 0.2.
    #[tsify(optional)]
    base: Option<f64>,
    /// Proximal link lengths `[a1, a2]`; default [0.2, 0.2].
    #[tsify(optional)]
    proximal: Option<[f64; 2]>,
    /// Distal link lengths `[b1, b2]`; default [0.3, 0.3].
    #[tsify(optional)]
    distal: Option<[f64; 2]>,
    /// Motor limits `[[lo1, hi1], [lo2, hi2]]`; default unlimited ([-pi, pi] each).
    #[tsify(optional)]
    limits: Option<[[f64; 2]; 2]>,
    /// `[s1, s2]`, each +1 or -1, picks the elbows; default [1, -1] (elbows out).
    #[tsify(optional)]
    working_mode: Option<[i8; 2]>,
    /// +1 or -1, picks the end point; default 1 (above the elbows).
    #[tsify(optional)]
    assembly_mode: Option<i8>,
}

impl FiveBarParams {
    fn into_core(self) -> CoreFiveBarParams {
        let d = CoreFiveBarParams::default();
        CoreFiveBarParams {
            base: self.base.unwrap_or(d.base),
            proximal: self.proximal.unwrap_or(d.proximal),
            distal: self.distal.unwrap_or(d.distal),
            limits: self.limits.unwrap_or(d.limits),
            working_mode: self.working_mode.unwrap_or(d.working_mode),
            assembly_mode: self.assembly_mode.unwrap_or(d.assembly_mode),
        }
    }
}

/// `fiveBar.ikine`: `solutions` holds every real [theta1, theta2] pair back to back.
#[derive(Serialize, Tsify)]
#[tsify(missing_as_null)]
pub struct FiveBarIk {
    reachable: bool,
    #[tsify(type = "Float64Array | null")]
    angles: Option<Vector>,
    #[tsify(type = "Float64Array")]
    solutions: Vector,
    reason: Option<String>,
}

/// `fiveBar.fkine`: end points (2 numbers each), the assembly mode's one at `chosen`.
#[derive(Serialize, Tsify)]
#[tsify(missing_as_null)]
pub struct FiveBarFk {
    #[tsify(type = "Float64Array")]
    solutions: Vector,
    chosen: Option<usize>,
    #[tsify(type = "Float64Array | null")]
    position: Option<Vector>,
    reason: Option<String>,
}

/// `fiveBar.singularity`: measures in [0, 1], 0 = singular.
#[derive(Serialize, Tsify)]
pub struct FiveBarSingularity {
    #[tsify(type = "Float64Array")]
    inverse: Vector,
    direct: f64,
    singular: bool,
}

/// `fiveBar.geometry`: points for drawing, 2 numbers each.
#[derive(Serialize, Tsify)]
#[tsify(missing_as_null)]
pub struct FiveBarGeometry {
    #[tsify(type = "Float64Array")]
    motors: Vector,
    #[tsify(type = "Float64Array")]
    elbows: Vector,
    #[tsify(type = "Float64Array | null")]
    end: Option<Vector>,
}

/// A planar five-bar: motors at (-base/2, 0) and (base/2, 0), angles from +x counter-clockwise
/// (radians). `workingMode` `[s1, s2]` picks the elbows (default `[1, -1]`, elbows out),
/// `assemblyMode` the end point (default 1, above the elbows).
#[wasm_bindgen(js_name = FiveBar)]
pub struct JsFiveBar {
    inner: CoreFiveBar,
}

fn point2(arg: &str, v: &JsValue) -> Result<Vector2<f64>> {
    let mut p = [0.0; 2];
    input::read_into(arg, v, &mut p)?;
    Ok(Vector2::from(p))
}

fn angles2(v: &JsValue) -> Result<[f64; 2]> {
    let mut a = [0.0; 2];
    input::read_into("angles", v, &mut a)?;
    Ok(a)
}

#[wasm_bindgen(js_class = FiveBar)]
impl JsFiveBar {
    /// `new FiveBar({ base, proximal: [a1, a2], distal: [b1, b2], limits: [[lo, hi], [lo, hi]],
    /// workingMode: [1, -1], assemblyMode: 1 })`, every field optional (defaults: 0.2, [0.2, 0.2],
    /// [0.3, 0.3], unlimited). Throws naming the field (`params.workingMode[1]: ...`).
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_optional_param_type = "FiveBarParams")] params: JsValue,
    ) -> std::result::Result<JsFiveBar, JsError> {
        let p = input::object::<FiveBarParams>("params", &params).map_err(js_error)?;
        Ok(JsFiveBar {
            inner: CoreFiveBar::new(p.into_core()).map_err(|e| js_error(e.within("params")))?,
        })
    }

    /// Motor angles for end point `xy`: `{ reachable, angles: Float64Array(2) | null, solutions:
    /// Float64Array(2k) (all k <= 4 real [t1, t2] pairs), reason }`.
    #[wasm_bindgen(unchecked_return_type = "FiveBarIk")]
    pub fn ikine(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] xy: JsValue,
    ) -> std::result::Result<JsValue, JsError> {
        let p = point2("xy", &xy).map_err(js_error)?;
        let r = self.inner.ikine(&p).map_err(js_error)?;
        to_js(&FiveBarIk {
            reachable: r.reachable,
            angles: r.angles.map(|a| Vector::new(&a)),
            solutions: Vector::new(&r.solutions.concat()),
            reason: r.reason,
        })
    }

    /// End points for motor `angles`: `{ solutions: Float64Array(2k), chosen, position:
    /// Float64Array(2) | null, reason }`.
    #[wasm_bindgen(unchecked_return_type = "FiveBarFk")]
    pub fn fkine(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] angles: JsValue,
    ) -> std::result::Result<JsValue, JsError> {
        let a = angles2(&angles).map_err(js_error)?;
        let r = self.inner.fkine(&a).map_err(js_error)?;
        to_js(&FiveBarFk {
            solutions: flat(&r.solutions),
            chosen: r.chosen,
            position: r.chosen.map(|i| Vector::new(r.solutions[i].as_slice())),
            reason: r.reason,
        })
    }

    /// `{ inverse: Float64Array(2), direct, singular }` at a consistent (`xy`, `angles`) pair.
    #[wasm_bindgen(unchecked_return_type = "FiveBarSingularity")]
    pub fn singularity(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] xy: JsValue,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] angles: JsValue,
    ) -> std::result::Result<JsValue, JsError> {
        let p = point2("xy", &xy).map_err(js_error)?;
        let a = angles2(&angles).map_err(js_error)?;
        let s = self.inner.singularity(&p, &a).map_err(js_error)?;
        to_js(&FiveBarSingularity {
            inverse: Vector::new(&s.inverse),
            direct: s.direct,
            singular: s.singular,
        })
    }

    /// The workspace of the working mode as a grid about `resolution` cells across (2 to 1000),
    /// each cell centre tested by inverse kinematics: see `robot.planarWorkspace` for the layout.
    /// With `timeBudgetMs` it stops when the budget runs out (untested cells 0, `complete: false`).
    #[wasm_bindgen(unchecked_return_type = "WorkspaceGrid")]
    pub fn workspace(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] resolution: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "number", js_name = "timeBudgetMs")]
        time_budget_ms: Option<JsValue>,
    ) -> std::result::Result<JsValue, JsError> {
        let r = self::resolution(&resolution).map_err(js_error)?;
        let g = match time_budget(&time_budget_ms).map_err(js_error)? {
            Some(b) => self.inner.workspace_within(r, b),
            None => self.inner.workspace(r),
        }
        .map_err(js_error)?;
        to_js(&WorkspaceGrid::from(&g))
    }

    /// Points for drawing: `{ motors: Float64Array(4), elbows: Float64Array(4), end:
    /// Float64Array(2) | null }`.
    #[wasm_bindgen(unchecked_return_type = "FiveBarGeometry")]
    pub fn geometry(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] angles: JsValue,
    ) -> std::result::Result<JsValue, JsError> {
        let a = angles2(&angles).map_err(js_error)?;
        let f = &self.inner;
        let fk = f.fkine(&a).map_err(js_error)?;
        to_js(&FiveBarGeometry {
            motors: flat(&[f.motor(0), f.motor(1)]),
            elbows: flat(&[f.elbow(0, a[0]), f.elbow(1, a[1])]),
            end: fk.chosen.map(|i| Vector::new(fk.solutions[i].as_slice())),
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Mechanism counts (`grueblerKutzbach` and `lectureDof` are in binding/robot.rs)

/// Loops `L = J - N + 1` (N counts the ground); for a symmetric parallel manipulator L = m - 1.
/// Counts are whole numbers up to 10^6.
#[wasm_bindgen(js_name = mechanismLoops)]
pub fn mechanism_loops(
    #[wasm_bindgen(unchecked_param_type = "number")] links: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] joints: JsValue,
) -> std::result::Result<f64, JsError> {
    let n = count("links", &links, MAX_MECHANISM_PARTS).map_err(js_error)?;
    let j = count("joints", &joints, MAX_MECHANISM_PARTS).map_err(js_error)?;
    Ok(crate::chain::loops(n, j) as f64)
}

/// The lecture's connectivity sum of a symmetric parallel manipulator: `(lambda + 1) F - lambda`,
/// `space` `"spatial"` (lambda = 6) or `"planar"` (lambda = 3), `dof` F a whole number up to 10^6.
#[wasm_bindgen(js_name = parallelConnectivitySum)]
pub fn parallel_connectivity_sum(
    #[wasm_bindgen(unchecked_param_type = r#""spatial" | "planar""#)] space: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] dof: JsValue,
) -> std::result::Result<f64, JsError> {
    let s = mechanism_space("space", &space)?;
    let f = count("dof", &dof, MAX_MECHANISM_PARTS).map_err(js_error)?;
    Ok(crate::chain::parallel_connectivity_sum(s, f as i64) as f64)
}

// ---------------------------------------------------------------------------------------------
// Tendons

/// One tendon: a pulley radius per joint (0 = the tendon does not pass that joint; the driving
/// pulley is on joint 1) and the side it runs on, +1 or -1, per joint.
#[derive(Deserialize, Tsify, Default)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Tendon {
    #[tsify(type = "ArrayLike<number>")]
    radii: Vec<f64>,
    #[tsify(type = "ArrayLike<number>")]
    signs: Vec<i8>,
}

/// A tendon routing: one entry per tendon, as an array or `{ tendons: [...] }` (declared to
/// TypeScript from here; `read_routing` reads the two forms).
#[derive(Tsify)]
#[serde(untagged)]
pub enum TendonRouting {
    List(Vec<Tendon>),
    Object { tendons: Vec<Tendon> },
}

/// `{ tendons: [...] }`.
#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct TendonObject {
    // each tendon is read by `list_from_copy`, which names `routing.tendons[i].field`
    #[allow(dead_code)]
    tendons: serde::de::IgnoredAny,
}

/// Reads `routing` (required) and checks it.
fn read_routing(v: &JsValue) -> Result<Routing> {
    if input::is_absent(v) {
        return Err(Error::new(
            "routing",
            "missing: pass [{ radii: [...], signs: [...] }, ...], one entry per tendon",
        ));
    }
    let copy = input::plain("routing", v)?.unwrap_or(JsValue::UNDEFINED);
    let tendons: Vec<Tendon> = if js_sys::Array::is_array(&copy) {
        input::list_from_copy("routing", &copy)?
    } else {
        // the object's own fields first, then each tendon as the array form reads it (so unknown
        // fields inside a tendon are refused there too)
        let _: TendonObject = input::from_copy("routing", &copy)?;
        let list = js_sys::Reflect::get(&copy, &JsValue::from_str("tendons"))
            .unwrap_or(JsValue::UNDEFINED);
        input::list_from_copy("routing.tendons", &list)?
    };
    if tendons.len() > MAX_TENDONS {
        return Err(Error::new(
            "routing",
            format!("has {} tendons; at most {MAX_TENDONS}", tendons.len()),
        ));
    }
    if let Some(k) = tendons
        .iter()
        .position(|t| t.radii.len() > MAX_TENDON_JOINTS)
    {
        return Err(Error::new(
            format!("routing[{k}].radii"),
            format!(
                "has {} joints; at most {MAX_TENDON_JOINTS}",
                tendons[k].radii.len()
            ),
        ));
    }
    let (radii, signs) = tendons.into_iter().map(|t| (t.radii, t.signs)).unzip();
    Routing::new(radii, signs)
}

/// `tendonMap`: tendon displacements and driving-pulley angles, one per tendon.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
pub struct TendonMap {
    #[tsify(type = "Float64Array")]
    displacements: Vector,
    #[tsify(type = "Float64Array")]
    pulley_angles: Vector,
}

/// `tendonValidate`: rank, solvability and (for n + 1 tendons) tension controllability.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
#[tsify(missing_as_null)]
pub struct TendonReport {
    tendons: usize,
    joints: usize,
    rank: usize,
    solvable: bool,
    tension_controllable: Option<bool>,
    #[tsify(type = "Float64Array | null")]
    tensions: Option<Vector>,
    reason: Option<String>,
}

/// Joint angles `q` (n numbers) to `{ displacements: Float64Array(m), pulleyAngles:
/// Float64Array(m) }` for `routing` = `[{ radii: [r_1..r_n], signs: [+1 | -1, ...] }, ...]` (one
/// entry per tendon, at most 100 tendons and 100 joints; radius 0 = the tendon does not pass that
/// joint; the driving pulley is on joint 1): `x_k = sum_i sign_ki r_ki q_i`, pulley angle
/// `x_k / r_k1`.
#[wasm_bindgen(js_name = tendonMap, unchecked_return_type = "TendonMap")]
pub fn tendon_map(
    #[wasm_bindgen(unchecked_param_type = "TendonRouting")] routing: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
) -> std::result::Result<JsValue, JsError> {
    let r = read_routing(&routing).map_err(js_error)?;
    let q = numbers_n("q", &q, r.joints()).map_err(js_error)?;
    let (x, a) = r.map(&q).map_err(js_error)?;
    to_js(&TendonMap {
        displacements: Vector::new(&x),
        pulley_angles: Vector::new(&a),
    })
}

/// The inverse of `tendonMap`: joint angles (Float64Array(n)) from driving-pulley angles (m
/// numbers). Throws if the routing cannot determine the joints, or the angles are inconsistent.
#[wasm_bindgen(js_name = tendonInverse)]
pub fn tendon_inverse(
    #[wasm_bindgen(unchecked_param_type = "TendonRouting")] routing: JsValue,
    #[wasm_bindgen(js_name = pulleyAngles, unchecked_param_type = "ArrayLike<number>")]
    pulley_angles: JsValue,
) -> std::result::Result<Float64Array, JsError> {
    let r = read_routing(&routing).map_err(js_error)?;
    let a = numbers_n("pulleyAngles", &pulley_angles, r.tendons()).map_err(js_error)?;
    fresh(&r.inverse(&a).map_err(js_error)?)
}

/// `{ tendons, joints, rank, solvable, tensionControllable: bool | null, tensions:
/// Float64Array | null, reason }` (throws only for malformed routings).
#[wasm_bindgen(js_name = tendonValidate, unchecked_return_type = "TendonReport")]
pub fn tendon_validate(
    #[wasm_bindgen(unchecked_param_type = "TendonRouting")] routing: JsValue,
) -> std::result::Result<JsValue, JsError> {
    let r = read_routing(&routing).map_err(js_error)?.validate();
    to_js(&TendonReport {
        tendons: r.tendons,
        joints: r.joints,
        rank: r.rank,
        solvable: r.solvable,
        tension_controllable: r.tension_controllable,
        tensions: r.tensions.map(|t| Vector::new(&t)),
        reason: r.reason,
    })
}

/// The structure matrix B (m x n, column-major, `B[k][i] = sign_ki r_ki`).
#[wasm_bindgen(js_name = tendonStructureMatrix)]
pub fn tendon_structure_matrix(
    #[wasm_bindgen(unchecked_param_type = "TendonRouting")] routing: JsValue,
) -> std::result::Result<Float64Array, JsError> {
    let b = read_routing(&routing).map_err(js_error)?.structure_matrix();
    fresh(b.as_slice())
}
