//! The `Robot` class: a handle to a Rust [`crate::chain::Robot`].

use super::input::{numbers, string};
use super::{f64_array, js_error, to_js};
use crate::chain::{presets, Convention, Robot as CoreRobot};
use crate::error::Error;
use js_sys::Float64Array;
use wasm_bindgen::prelude::*;

/// A serial robot from a DH description. `fkine(q) = base A1(q1) ... An(qn) tool`.
/// Matrices come back as `Float64Array`, column-major; Jacobians are 6 x n column-major with rows
/// `[vx, vy, vz, wx, wy, wz]`. Angles in radians, lengths in the description's units.
#[wasm_bindgen(js_name = Robot)]
pub struct JsRobot {
    inner: CoreRobot,
    q: Vec<f64>,
    jacobian: Vec<f64>,
}

/// Refuses a description whose `links` array is longer than [`crate::limits::MAX_JOINTS`] before
/// the description is copied into wasm memory (10^8 links would fill it and trap).
pub(crate) fn check_links_length(description: &JsValue) -> Result<(), JsError> {
    let links = js_sys::Reflect::get(description, &JsValue::from_str("links")).unwrap_or(JsValue::UNDEFINED);
    match links.dyn_ref::<js_sys::Array>() {
        Some(a) => crate::limits::check_joints(a.length() as usize).map_err(js_error),
        None => Ok(()),
    }
}

impl JsRobot {
    pub(crate) fn from_core(inner: CoreRobot) -> JsRobot {
        let n = inner.dof();
        JsRobot { inner, q: vec![0.0; n], jacobian: vec![0.0; 6 * n] }
    }

    #[allow(dead_code)]
    pub(crate) fn core(&self) -> &CoreRobot {
        &self.inner
    }

    /// Reads `q` (one finite number per joint) into the scratch buffer.
    pub(crate) fn read_q(&mut self, q: &JsValue) -> Result<(), JsError> {
        if super::read_numbers_into(q, &mut self.q) {
            return crate::error::check_finite("q", &self.q).map_err(js_error);
        }
        // the slow path only to word the error
        let v = numbers("q", q).map_err(js_error)?;
        self.inner.check_q(&v).map_err(js_error)?;
        Err(js_error(Error::new("q", "could not be read")))
    }
}

#[wasm_bindgen(js_class = Robot)]
impl JsRobot {
    /// Builds a robot from a description `{ name, convention: "standard" | "modified", links:
    /// [{ joint: "R" | "P", a, alpha, d, theta, qlim: [lo, hi] }], base, tool, configurations }`
    /// of at most 1000 links. Throws an Error naming the bad field (e.g. `links[2].qlim: lower
    /// limit ... above upper`, `links: has 1000001 links; at most 1000`).
    #[wasm_bindgen(constructor)]
    pub fn new(#[wasm_bindgen(unchecked_param_type = "RobotDescription")] description: JsValue) -> Result<JsRobot, JsError> {
        if description.is_undefined() || description.is_null() {
            return Err(js_error(Error::new("description", "missing: pass an object with convention and links")));
        }
        check_links_length(&description)?;
        let v = super::json_value("description", &description).map_err(js_error)?;
        Ok(JsRobot::from_core(CoreRobot::from_value(&v).map_err(js_error)?))
    }

    /// A ready-made robot: see `Robot.presets()` for the names.
    pub fn preset(#[wasm_bindgen(unchecked_param_type = "string")] name: JsValue) -> Result<JsRobot, JsError> {
        let name = string("name", &name).map_err(js_error)?;
        Ok(JsRobot::from_core(presets::preset(&name).map_err(js_error)?))
    }

    /// The preset names (`"puma560"`, `"puma560_modified"`, `"panda"`, `"ur5"`, ...).
    pub fn presets() -> Vec<String> {
        presets::preset_names().iter().map(|s| s.to_string()).collect()
    }

    /// Number of joints.
    #[wasm_bindgen(getter)]
    pub fn dof(&self) -> usize {
        self.inner.dof()
    }

    /// The robot's name.
    #[wasm_bindgen(getter)]
    pub fn name(&self) -> String {
        self.inner.name.clone()
    }

    /// `"standard"` or `"modified"`.
    #[wasm_bindgen(getter)]
    pub fn convention(&self) -> String {
        self.inner.convention.as_str().to_string()
    }

    /// The description object; `new Robot(r.description())` is the same robot.
    pub fn description(&self) -> Result<JsValue, JsError> {
        to_js(&self.inner.to_value())
    }

    /// `base A1 ... An tool` (16 numbers, column-major).
    pub fn fkine(&mut self, #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue) -> Result<Float64Array, JsError> {
        self.read_q(&q)?;
        let mut out = [0.0; 16];
        self.inner.fkine_into(&self.q, &mut out);
        Ok(f64_array(&out))
    }

    /// The fastest path for many poses: `qs` holds k configurations back to back (k * dof
    /// numbers), `out` receives k poses (16 k numbers, column-major each). Nothing is allocated.
    #[wasm_bindgen(js_name = fkineBatch)]
    pub fn fkine_batch(&self, qs: &[f64], out: &mut [f64]) -> Result<(), JsError> {
        let n = self.inner.dof();
        if qs.len() % n != 0 {
            return Err(js_error(Error::new("qs", format!("length {} is not a multiple of dof = {n}", qs.len()))));
        }
        let k = qs.len() / n;
        if out.len() < 16 * k {
            return Err(js_error(Error::new("out", format!("needs {} numbers for {k} poses, has {}", 16 * k, out.len()))));
        }
        crate::error::check_finite("qs", qs).map_err(js_error)?;
        let mut pose = [0.0; 16];
        for i in 0..k {
            self.inner.fkine_into(&qs[i * n..(i + 1) * n], &mut pose);
            out[16 * i..16 * i + 16].copy_from_slice(&pose);
        }
        Ok(())
    }

    /// The n + 1 frames `base, base A1, ..., base A1 ... An` (no tool), 16 (n + 1) numbers.
    #[wasm_bindgen(js_name = fkineAll)]
    pub fn fkine_all(&mut self, #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue) -> Result<Float64Array, JsError> {
        self.read_q(&q)?;
        let frames = self.inner.fkine_all(&self.q).map_err(js_error)?;
        let flat: Vec<f64> = frames.iter().flat_map(|m| m.as_slice().iter().copied()).collect();
        Ok(f64_array(&flat))
    }

    /// The link transforms `A1(q1), ..., An(qn)` back to back (16 n numbers).
    #[wasm_bindgen(js_name = linkTransforms)]
    pub fn link_transforms(&mut self, #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue) -> Result<Float64Array, JsError> {
        self.read_q(&q)?;
        let flat: Vec<f64> = (0..self.inner.dof()).flat_map(|i| self.inner.link_transform(i, self.q[i]).as_slice().to_vec()).collect();
        Ok(f64_array(&flat))
    }

    /// Geometric Jacobian of the tool point in the world frame: 6n numbers, column j = joint j,
    /// rows `[vx, vy, vz, wx, wy, wz]`.
    pub fn jacob0(&mut self, #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue) -> Result<Float64Array, JsError> {
        self.read_q(&q)?;
        let mut pose = [0.0; 16];
        self.inner.fkine_jacob0_into(&self.q, &mut pose, &mut self.jacobian);
        Ok(f64_array(&self.jacobian))
    }

    /// The same Jacobian in the tool frame.
    pub fn jacobe(&mut self, #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue) -> Result<Float64Array, JsError> {
        self.read_q(&q)?;
        Ok(f64_array(self.inner.jacobe(&self.q).map_err(js_error)?.as_slice()))
    }

    /// Yoshikawa's manipulability `sqrt(det(J J^T))` (0 for fewer than 6 joints).
    pub fn manipulability(&mut self, #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue) -> Result<f64, JsError> {
        self.read_q(&q)?;
        self.inner.manipulability(&self.q).map_err(js_error)
    }

    /// `{ singular, rank, singularValues, condition, manipulability, determinant, nullMotions,
    /// causes }`: causes in words, e.g. "joints 4 and 6 axes are collinear (wrist singularity)".
    /// `condition` is `null` when infinite.
    pub fn singularity(&mut self, #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue) -> Result<JsValue, JsError> {
        self.read_q(&q)?;
        let r = self.inner.singularity(&self.q).map_err(js_error)?;
        #[derive(serde::Serialize)]
        #[serde(rename_all = "camelCase")]
        struct Out<'a> {
            singular: bool,
            rank: usize,
            singular_values: &'a [f64],
            condition: Option<f64>,
            manipulability: f64,
            determinant: Option<f64>,
            null_motions: &'a [Vec<f64>],
            causes: &'a [String],
        }
        to_js(&Out {
            singular: r.singular,
            rank: r.rank,
            singular_values: &r.singular_values,
            condition: r.condition.is_finite().then_some(r.condition),
            manipulability: r.manipulability,
            determinant: r.determinant,
            null_motions: &r.null_motions,
            causes: &r.causes,
        })
    }

    /// True if every joint of `q` is within its limits.
    #[wasm_bindgen(js_name = withinLimits)]
    pub fn within_limits(&mut self, #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue) -> Result<bool, JsError> {
        self.read_q(&q)?;
        Ok(self.inner.within_limits(&self.q, 0.0))
    }

    /// Joint limits as 2n numbers `[lo1, hi1, lo2, hi2, ...]` (`-Infinity, Infinity` where none).
    pub fn qlim(&self) -> Float64Array {
        let flat: Vec<f64> = self.inner.links.iter().flat_map(|l| l.qlim.unwrap_or([f64::NEG_INFINITY, f64::INFINITY])).collect();
        f64_array(&flat)
    }

    /// The named configurations as `{ qz: [...], qr: [...], ... }`.
    pub fn configurations(&self) -> Result<JsValue, JsError> {
        let m: serde_json::Map<String, serde_json::Value> = self.inner.configurations.iter().map(|(k, q)| (k.clone(), serde_json::json!(q))).collect();
        to_js(&m)
    }

    /// The same arm in the other DH convention (`"standard"` or `"modified"`): fkine agrees for
    /// every q; the leftover factors move into base or tool.
    pub fn converted(&self, #[wasm_bindgen(unchecked_param_type = r#""standard" | "modified""#)] convention: JsValue) -> Result<JsRobot, JsError> {
        let convention = string("convention", &convention).map_err(js_error)?;
        let c = match convention.as_str() {
            "standard" => Convention::Standard,
            "modified" => Convention::Modified,
            other => return Err(js_error(Error::new("convention", format!("must be \"standard\" or \"modified\", got {other:?}")))),
        };
        Ok(JsRobot::from_core(self.inner.converted(c)))
    }
}

/// Gruebler-Kutzbach mobility `lambda (N - 1 - J) + sum f_i` of a mechanism: `space` is
/// `"spatial"` (lambda = 6) or `"planar"` (lambda = 3), `links` counts the ground as a link,
/// `jointFreedoms` lists each joint's freedoms (1 for R or P, 3 for a ball joint).
#[wasm_bindgen(js_name = grueblerKutzbach)]
pub fn gruebler_kutzbach(#[wasm_bindgen(unchecked_param_type = r#""spatial" | "planar""#)] space: JsValue, links: f64, #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] joint_freedoms: JsValue) -> Result<f64, JsError> {
    let sp = match string("space", &space).map_err(js_error)?.as_str() {
        "spatial" => crate::chain::MechanismSpace::Spatial,
        "planar" => crate::chain::MechanismSpace::Planar,
        other => return Err(js_error(Error::new("space", format!("must be \"spatial\" or \"planar\", got {other:?}")))),
    };
    let n = count("links", links)?;
    let f = numbers("jointFreedoms", &joint_freedoms).map_err(js_error)?;
    let f = f.iter().enumerate().map(|(i, &x)| count(&format!("jointFreedoms[{i}]"), x).map(|v| v as u32)).collect::<Result<Vec<_>, _>>()?;
    Ok(crate::chain::gruebler_kutzbach(sp, n, &f) as f64)
}

/// The lecture's `DOF = 6N - 5M`: N moving links (ground not counted), M one-DOF joints
/// (ERRATA 7; equal to `grueblerKutzbach("spatial", N + 1, M ones)`).
#[wasm_bindgen(js_name = lectureDof)]
pub fn lecture_dof(moving_links: f64, one_dof_joints: f64) -> Result<f64, JsError> {
    Ok(crate::chain::lecture_dof(count("movingLinks", moving_links)?, count("oneDofJoints", one_dof_joints)?) as f64)
}

fn count(arg: &str, x: f64) -> Result<usize, JsError> {
    if x.is_finite() && x >= 0.0 && x.fract() == 0.0 && x < 1e6 {
        Ok(x as usize)
    } else {
        Err(js_error(Error::new(arg, format!("must be a whole number >= 0, got {x}"))))
    }
}
