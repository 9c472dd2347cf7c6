//! The `Robot` class: a handle to a Rust [`crate::chain::Robot`].

use super::input::{self, count, is_absent, numbers, result, string, whole, Scratch};
use super::{js_error, to_js};
use crate::chain::{presets, Convention, Robot as CoreRobot, TaskRows};
use crate::error::Error;
use crate::limits::MAX_BATCH_POSES;
use js_sys::Float64Array;
use wasm_bindgen::prelude::*;

/// Poses per chunk of `fkineBatch`: joint values and poses cross the boundary this many at a time,
/// so a batch of any size holds at most this much in wasm memory.
const BATCH_CHUNK: usize = 256;

/// A serial robot from a DH description. `fkine(q) = base A1(q1) ... An(qn) tool`.
/// Matrices come back as `Float64Array`, column-major; Jacobians are 6 x n column-major with rows
/// `[vx, vy, vz, wx, wy, wz]`. Angles in radians, lengths in the description's units.
///
/// Every numeric result is a fresh `Float64Array` that owns its buffer, or, given a target `out`
/// as the last argument (a `Float64Array` of the result's length), that target, filled and
/// returned (three.js style: `robot.fkine(q, pose)` allocates nothing).
#[wasm_bindgen(js_name = Robot)]
pub struct JsRobot {
    inner: CoreRobot,
    /// The closed form recognised from the arm's axes, on the first `ikineAll` (the robot does not
    /// change, and recognising it costs more than solving a Puma's eight branches).
    closed_form: std::cell::OnceCell<crate::error::Result<crate::ik::ClosedForm>>,
    /// The arm's reach, on the first `ikine` (for the same reason).
    reach: std::cell::OnceCell<crate::ik::Reach>,
}

impl JsRobot {
    pub(crate) fn from_core(inner: CoreRobot) -> JsRobot {
        JsRobot {
            inner,
            closed_form: std::cell::OnceCell::new(),
            reach: std::cell::OnceCell::new(),
        }
    }

    pub(crate) fn core(&self) -> &CoreRobot {
        &self.inner
    }

    /// The arm's closed form (recognised once), or why it has none.
    pub(crate) fn closed_form(&self) -> crate::error::Result<&crate::ik::ClosedForm> {
        self.closed_form
            .get_or_init(|| crate::ik::ClosedForm::new(&self.inner))
            .as_ref()
            .map_err(Clone::clone)
    }

    /// What every `ikine` on this robot shares: its closed form (if any) and its reach.
    pub(crate) fn ik_prepared(&self) -> crate::ik::IkPrepared<'_> {
        crate::ik::IkPrepared {
            closed_form: self.closed_form().ok(),
            reach: self.reach.get_or_init(|| crate::ik::Reach::of(&self.inner)),
        }
    }

    /// Reads `q` (one finite number per joint).
    pub(crate) fn read_q(&self, q: &JsValue) -> Result<Scratch, JsError> {
        let mut s: Scratch = Scratch::zeros(self.inner.dof());
        input::read_into("q", q, &mut s).map_err(js_error)?;
        Ok(s)
    }
}

#[wasm_bindgen(js_class = Robot)]
impl JsRobot {
    /// Builds a robot from a description `{ name, convention: "standard" | "modified", links:
    /// [{ joint: "R" | "P", a, alpha, d, theta, qlim: [lo, hi] }], base, tool, configurations }`
    /// of at most 1000 links. Throws an Error naming the bad field (e.g. `links[2].qlim: lower
    /// limit ... above upper`, `links: has 1000001 links; at most 1000`).
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "RobotDescription")] description: JsValue,
    ) -> Result<JsRobot, JsError> {
        if is_absent(&description) {
            return Err(js_error(Error::new(
                "description",
                "missing: pass an object with convention and links",
            )));
        }
        let v = input::json_value("description", &description).map_err(js_error)?;
        Ok(JsRobot::from_core(
            CoreRobot::from_value(&v).map_err(js_error)?,
        ))
    }

    /// A ready-made robot: see `Robot.presets()` for the names.
    pub fn preset(
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
    ) -> Result<JsRobot, JsError> {
        let name = string("name", &name).map_err(js_error)?;
        Ok(JsRobot::from_core(
            presets::preset(&name).map_err(js_error)?,
        ))
    }

    /// The preset names (`"puma560"`, `"puma560_modified"`, `"panda"`, `"ur5"`, ...).
    pub fn presets() -> Vec<String> {
        presets::preset_names()
            .iter()
            .map(|s| s.to_string())
            .collect()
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

    /// A robot from the text of a URDF file: the chain from link `options.base` (default: the
    /// root link) to link `options.tip` (default: the only leaf; when the tree has several, the
    /// Error lists them). `q` holds its revolute, continuous and prismatic joints from base to tip
    /// (`jointNames()`), limits come from `<limit lower upper>`, and `fkine(q)` is the tip link's
    /// pose in the base link's frame. Meshes and `<visual>` are ignored. Bad files throw an Error
    /// naming the line, the element and what is wrong.
    #[wasm_bindgen(js_name = fromUrdf)]
    pub fn from_urdf(
        #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "UrdfOptions")] options: Option<JsValue>,
    ) -> Result<JsRobot, JsError> {
        let text = input::text("urdf", &text, crate::limits::MAX_URDF_LENGTH).map_err(js_error)?;
        let o: UrdfOptions =
            input::object("options", &options.unwrap_or_default()).map_err(js_error)?;
        Ok(JsRobot::from_core(
            crate::urdf::robot_from_urdf(&text, o.base.as_deref(), o.tip.as_deref())
                .map_err(js_error)?,
        ))
    }

    /// The names of the joints in q order: the URDF joint names for a robot from URDF, `"q1"`,
    /// `"q2"`, ... for a DH robot.
    #[wasm_bindgen(js_name = jointNames)]
    pub fn joint_names(&self) -> Vec<String> {
        self.inner.joint_names()
    }

    /// A DH description (`"standard"` or `"modified"`, with base and tool) of this robot whose
    /// `fkine(q)` equals this robot's for every q, with the same q: z along each joint axis in its
    /// own direction, x along the common normals, offsets in theta or d (README, "URDF"). For a
    /// DH robot in its own convention, its description.
    #[wasm_bindgen(js_name = dhDescription, unchecked_return_type = "RobotDescription")]
    pub fn dh_description(
        &self,
        #[wasm_bindgen(unchecked_param_type = r#""standard" | "modified""#)] convention: JsValue,
    ) -> Result<JsValue, JsError> {
        let c = convention_named(&convention)?;
        to_js(&self.dh_robot(c)?.to_value())
    }

    /// `"standard"` or `"modified"` (for a robot from URDF, that of the derived table its
    /// `description()` gives).
    #[wasm_bindgen(getter)]
    pub fn convention(&self) -> String {
        self.inner.convention.as_str().to_string()
    }

    /// The description object; `new Robot(r.description())` is the same robot. It is JSON data
    /// (base and tool as nested rows), so `JSON.stringify` exports it.
    #[wasm_bindgen(unchecked_return_type = "RobotDescription")]
    pub fn description(&self) -> Result<JsValue, JsError> {
        to_js(&self.dh_robot(self.inner.convention)?.to_value())
    }

    /// `base A1 ... An tool` (16 numbers, column-major), into `out` if given.
    pub fn fkine(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Float64Array")] out: Option<JsValue>,
    ) -> Result<Float64Array, JsError> {
        let out = out.unwrap_or_default();
        let q = self.read_q(&q)?;
        let mut pose = [0.0; 16];
        self.inner.fkine_into(&q, &mut pose);
        result(&pose, &out).map_err(js_error)
    }

    /// Many poses in one call: `qs` holds k configurations back to back (k * dof numbers), the
    /// result k poses (16 k numbers, column-major each), into `out` if given. At most
    /// 1 000 000 poses and 10^7 joint values per call.
    #[wasm_bindgen(js_name = fkineBatch)]
    pub fn fkine_batch(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] qs: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Float64Array")] out: Option<JsValue>,
    ) -> Result<Float64Array, JsError> {
        let out = out.unwrap_or_default();
        let n = self.inner.dof();
        let len = input::length("qs", &qs).map_err(js_error)?;
        if len % n != 0 {
            return Err(js_error(Error::new(
                "qs",
                format!("length {len} is not a multiple of dof = {n}"),
            )));
        }
        let k = len / n;
        if k > MAX_BATCH_POSES {
            return Err(js_error(Error::new(
                "qs",
                format!("holds {k} poses; at most {MAX_BATCH_POSES} per call"),
            )));
        }
        let target: JsValue = if is_absent(&out) {
            Float64Array::new_with_length((16 * k) as u32).into()
        } else {
            let have = input::target_length(&out).map_err(js_error)?;
            if have != 16 * k {
                return Err(js_error(Error::new(
                    "out",
                    format!(
                        "has {have} numbers; the result (16 per pose, {k} poses) is {} numbers",
                        16 * k
                    ),
                )));
            }
            out
        };
        let mut q = vec![0.0; n * BATCH_CHUNK.min(k.max(1))];
        let mut poses = vec![0.0; 16 * BATCH_CHUNK.min(k.max(1))];
        let mut pose = [0.0; 16];
        let mut done = 0;
        while done < k {
            let m = BATCH_CHUNK.min(k - done);
            input::read_chunk("qs", &qs, done * n, &mut q[..m * n]).map_err(js_error)?;
            for i in 0..m {
                self.inner.fkine_into(&q[i * n..(i + 1) * n], &mut pose);
                poses[16 * i..16 * i + 16].copy_from_slice(&pose);
            }
            input::write_at(&target, 16 * done, &poses[..16 * m]).map_err(js_error)?;
            done += m;
        }
        Ok(target.unchecked_into())
    }

    /// The n + 1 frames `base, base A1, ..., base A1 ... An` (no tool), 16 (n + 1) numbers.
    #[wasm_bindgen(js_name = fkineAll)]
    pub fn fkine_all(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Float64Array")] out: Option<JsValue>,
    ) -> Result<Float64Array, JsError> {
        let out = out.unwrap_or_default();
        let q = self.read_q(&q)?;
        let frames = self.inner.fkine_all(&q).map_err(js_error)?;
        let flat: Vec<f64> = frames
            .iter()
            .flat_map(|m| m.as_slice().iter().copied())
            .collect();
        result(&flat, &out).map_err(js_error)
    }

    /// The link transforms `A1(q1), ..., An(qn)` back to back (16 n numbers).
    #[wasm_bindgen(js_name = linkTransforms)]
    pub fn link_transforms(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Float64Array")] out: Option<JsValue>,
    ) -> Result<Float64Array, JsError> {
        let out = out.unwrap_or_default();
        let q = self.read_q(&q)?;
        let flat: Vec<f64> = (0..self.inner.dof())
            .flat_map(|i| self.inner.link_transform(i, q[i]).as_slice().to_vec())
            .collect();
        result(&flat, &out).map_err(js_error)
    }

    /// Geometric Jacobian of the tool point in the world frame: 6n numbers, column j = joint j,
    /// rows `[vx, vy, vz, wx, wy, wz]`.
    pub fn jacob0(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Float64Array")] out: Option<JsValue>,
    ) -> Result<Float64Array, JsError> {
        let out = out.unwrap_or_default();
        let q = self.read_q(&q)?;
        let mut pose = [0.0; 16];
        let mut j: Scratch = Scratch::zeros(6 * self.inner.dof());
        self.inner.fkine_jacob0_into(&q, &mut pose, &mut j);
        result(&j, &out).map_err(js_error)
    }

    /// The same Jacobian in the tool frame.
    pub fn jacobe(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Float64Array")] out: Option<JsValue>,
    ) -> Result<Float64Array, JsError> {
        let out = out.unwrap_or_default();
        let q = self.read_q(&q)?;
        result(self.inner.jacobe(&q).map_err(js_error)?.as_slice(), &out).map_err(js_error)
    }

    /// Yoshikawa's manipulability `sqrt(det(J J^T))`, by default over all six rows of the
    /// Jacobian (the contract's value: 0 for fewer than six joints); with `rows` (see
    /// `read_rows`) over those task rows, e.g. `"planar"` for x, y, phi. `robot.singularity(q)`
    /// judges an arm on its own task rows by default and says which.
    pub fn manipulability(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
        #[wasm_bindgen(
            unchecked_optional_param_type = "\"planar\" | \"position\" | \"all\" | ArrayLike<number>"
        )]
        rows: Option<JsValue>,
    ) -> Result<f64, JsError> {
        let rows = read_rows(rows)?;
        let q = self.read_q(&q)?;
        let rows = rows.unwrap_or(crate::chain::TaskRows::ALL);
        self.inner
            .manipulability_in(&q, Some(rows))
            .map_err(js_error)
    }

    /// `{ rows, singular, rank, full, singularValues, condition, manipulability, determinant,
    /// nullMotions, causes }` judged on the Jacobian rows `rows` (as for manipulability; the
    /// report's `rows` names them, e.g. "x, y, phi"; `full` = min(rows, joints)): causes in
    /// words, e.g. "joints 4 and 6 axes are collinear (wrist singularity)". `condition` is `null`
    /// when infinite.
    #[wasm_bindgen(unchecked_return_type = "SingularityReport")]
    pub fn singularity(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
        #[wasm_bindgen(
            unchecked_optional_param_type = "\"planar\" | \"position\" | \"all\" | ArrayLike<number>"
        )]
        rows: Option<JsValue>,
    ) -> Result<JsValue, JsError> {
        let rows = read_rows(rows)?;
        let q = self.read_q(&q)?;
        let r = self.inner.singularity_in(&q, rows).map_err(js_error)?;
        to_js(&super::robot_state::SingularityReport::from(&r))
    }

    /// True if every joint of `q` is within its limits.
    #[wasm_bindgen(js_name = withinLimits)]
    pub fn within_limits(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
    ) -> Result<bool, JsError> {
        let q = self.read_q(&q)?;
        Ok(self.inner.within_limits(&q, 0.0))
    }

    /// Joint limits as 2n numbers `[lo1, hi1, lo2, hi2, ...]` (`-Infinity, Infinity` where none).
    pub fn qlim(&self) -> Float64Array {
        let flat: Vec<f64> = self
            .inner
            .links
            .iter()
            .flat_map(|l| l.qlim.unwrap_or([f64::NEG_INFINITY, f64::INFINITY]))
            .collect();
        input::float64_array(&flat)
    }

    /// The named configurations as `{ qz: Float64Array, qr: Float64Array, ... }`.
    #[wasm_bindgen(unchecked_return_type = "Record<string, Float64Array>")]
    pub fn configurations(&self) -> Result<JsValue, JsError> {
        struct Named<'a>(&'a [(String, Vec<f64>)]);
        impl serde::Serialize for Named<'_> {
            fn serialize<S: serde::Serializer>(
                &self,
                s: S,
            ) -> std::result::Result<S::Ok, S::Error> {
                s.collect_map(self.0.iter().map(|(k, q)| (k, Vector::new(q))))
            }
        }
        to_js(&Named(&self.inner.configurations))
    }

    /// The same arm in the other DH convention (`"standard"` or `"modified"`): fkine agrees for
    /// every q; the leftover factors move into base or tool.
    pub fn converted(
        &self,
        #[wasm_bindgen(unchecked_param_type = r#""standard" | "modified""#)] convention: JsValue,
    ) -> Result<JsRobot, JsError> {
        let c = convention_named(&convention)?;
        if self.inner.is_general() {
            return Ok(JsRobot::from_core(self.dh_robot(c)?));
        }
        Ok(JsRobot::from_core(self.inner.converted(c)))
    }
}

impl JsRobot {
    /// This robot as a DH robot in `c`: itself, converted, or derived from its URDF joints.
    fn dh_robot(&self, c: Convention) -> Result<CoreRobot, JsError> {
        if self.inner.is_general() {
            self.inner.dh_description(c).map_err(js_error)
        } else {
            Ok(self.inner.converted(c))
        }
    }
}

fn convention_named(v: &JsValue) -> Result<Convention, JsError> {
    match string("convention", v).map_err(js_error)?.as_str() {
        "standard" => Ok(Convention::Standard),
        "modified" => Ok(Convention::Modified),
        other => Err(js_error(Error::new(
            "convention",
            format!(
                "must be \"standard\" or \"modified\", got \"{}\"",
                clip(other)
            ),
        ))),
    }
}

/// At most 80 characters of a caller's string, for messages.
fn clip(s: &str) -> String {
    let mut c: String = s.chars().take(80).collect();
    if c.len() < s.len() {
        c.push('…');
    }
    c
}

/// Options of `Robot.fromUrdf`.
#[derive(serde::Deserialize, tsify_next::Tsify, Default)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct UrdfOptions {
    /// The link the chain starts from (its frame is the base frame); default: the root link.
    #[tsify(optional)]
    base: Option<String>,
    /// The link the chain ends at (fkine is its pose); default: the only leaf below `base`.
    #[tsify(optional)]
    tip: Option<String>,
}

/// A numeric vector inside a result object: serialised as a `Float64Array` (one type for numeric
/// vectors everywhere).
#[derive(serde::Serialize)]
#[serde(transparent)]
pub(crate) struct Vector(#[serde(with = "serde_wasm_bindgen::preserve")] JsValue);

impl Vector {
    pub(crate) fn new(values: &[f64]) -> Vector {
        Vector(input::float64_array(values).into())
    }
}

/// `"spatial"` or `"planar"`, the space a mechanism moves in.
pub(crate) fn mechanism_space(
    arg: &str,
    v: &JsValue,
) -> Result<crate::chain::MechanismSpace, JsError> {
    match string(arg, v).map_err(js_error)?.as_str() {
        "spatial" => Ok(crate::chain::MechanismSpace::Spatial),
        "planar" => Ok(crate::chain::MechanismSpace::Planar),
        other => Err(js_error(Error::new(
            arg,
            format!("must be \"spatial\" or \"planar\", got \"{other}\""),
        ))),
    }
}

/// The largest link or joint count the mobility formulas take.
pub(crate) const MAX_MECHANISM_PARTS: usize = 1_000_000;

/// Gruebler-Kutzbach mobility `lambda (N - 1 - J) + sum f_i` of a mechanism: `space` is
/// `"spatial"` (lambda = 6) or `"planar"` (lambda = 3), `links` counts the ground as a link,
/// `jointFreedoms` lists each joint's freedoms (1 for R or P, 3 for a ball joint).
#[wasm_bindgen(js_name = grueblerKutzbach)]
pub fn gruebler_kutzbach(
    #[wasm_bindgen(unchecked_param_type = r#""spatial" | "planar""#)] space: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] links: JsValue,
    #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>", js_name = "jointFreedoms")]
    joint_freedoms: JsValue,
) -> Result<f64, JsError> {
    let sp = mechanism_space("space", &space)?;
    let n = count("links", &links, MAX_MECHANISM_PARTS).map_err(js_error)?;
    let f = numbers("jointFreedoms", &joint_freedoms).map_err(js_error)?;
    if f.len() > MAX_MECHANISM_PARTS {
        return Err(js_error(Error::new(
            "jointFreedoms",
            format!("has {} joints; at most {MAX_MECHANISM_PARTS}", f.len()),
        )));
    }
    let f = f
        .iter()
        .enumerate()
        .map(|(i, &x)| whole(&format!("jointFreedoms[{i}]"), x, 6).map(|v| v as u32))
        .collect::<Result<Vec<_>, _>>()
        .map_err(js_error)?;
    Ok(crate::chain::gruebler_kutzbach(sp, n, &f) as f64)
}

/// The lecture's `DOF = 6N - 5M`: N moving links (ground not counted), M one-DOF joints
/// (ERRATA 7; equal to `grueblerKutzbach("spatial", N + 1, M ones)`).
#[wasm_bindgen(js_name = lectureDof)]
pub fn lecture_dof(
    #[wasm_bindgen(unchecked_param_type = "number", js_name = "movingLinks")] moving_links: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number", js_name = "oneDofJoints")]
    one_dof_joints: JsValue,
) -> Result<f64, JsError> {
    let n = count("movingLinks", &moving_links, MAX_MECHANISM_PARTS).map_err(js_error)?;
    let m = count("oneDofJoints", &one_dof_joints, MAX_MECHANISM_PARTS).map_err(js_error)?;
    Ok(crate::chain::lecture_dof(n, m) as f64)
}

/// The optional `rows` of manipulability and singularity: `"planar"` (x, y, phi: rows vx, vy, wz),
/// `"position"` (vx, vy, vz), `"all"`, or row indices 0..5 of `[vx, vy, vz, wx, wy, wz]`;
/// absent: the robot's default (`Robot::task_rows` in the core).
fn read_rows(v: Option<JsValue>) -> Result<Option<TaskRows>, JsError> {
    use input::NameOrNumbers::*;
    let rows = match input::optional_name_or_numbers("rows", &v.unwrap_or_default()) {
        Ok(None) => return Ok(None),
        Ok(Some(Name(s))) => TaskRows::try_from_name(&s),
        Ok(Some(Numbers(x))) => TaskRows::try_from_indices(&x),
        Err(e) => Err(e),
    };
    rows.map(Some).map_err(js_error)
}
