//! `robot.state(q)` and `robot.singularity(q)`: result objects for the page, built with serde,
//! numeric vectors as `Float64Array`s.

use super::input::Scratch;
use super::robot::{JsRobot, Vector};
use super::{js_error, to_js};
use crate::chain::SingularityReport as CoreSingularityReport;
use tsify_next::Tsify;
use wasm_bindgen::prelude::*;

/// What the Jacobian says about q (`robot.singularity`): rank, singular values (largest first),
/// `condition` (null when infinite), Yoshikawa's manipulability, `det J` for 6 joints, the joint
/// motions that no longer move the tool, and the causes in words.
#[derive(serde::Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
pub struct SingularityReport<'a> {
    /// The Jacobian rows judged, e.g. "x, y, phi".
    rows: String,
    singular: bool,
    rank: usize,
    /// The full rank: min(rows, joints).
    full: usize,
    #[tsify(type = "Float64Array")]
    singular_values: Vector,
    #[tsify(type = "number | null")]
    condition: Option<f64>,
    manipulability: f64,
    #[tsify(type = "number | null")]
    determinant: Option<f64>,
    #[tsify(type = "Float64Array[]")]
    null_motions: Vec<Vector>,
    causes: &'a [String],
}

impl<'a> From<&'a CoreSingularityReport> for SingularityReport<'a> {
    fn from(r: &'a CoreSingularityReport) -> Self {
        SingularityReport {
            rows: r.rows.label(),
            singular: r.singular,
            rank: r.rank,
            full: r.full,
            singular_values: Vector::new(&r.singular_values),
            condition: r.condition.is_finite().then_some(r.condition),
            manipulability: r.manipulability,
            determinant: r.determinant,
            null_motions: r.null_motions.iter().map(|m| Vector::new(m)).collect(),
            causes: &r.causes,
        }
    }
}

/// The translational velocity ellipsoid: unit semi-axes as the columns of `axes` (9 numbers,
/// column-major), their `lengths`, largest first.
#[derive(serde::Serialize, Tsify)]
pub struct VelocityEllipsoid {
    #[tsify(type = "Float64Array")]
    axes: Vector,
    #[tsify(type = "Float64Array")]
    lengths: Vector,
}

/// Everything the page draws for one q (`robot.state`); matrices column-major.
#[derive(serde::Serialize, Tsify)]
pub struct RobotState<'a> {
    /// The tool pose (16).
    #[tsify(type = "Float64Array")]
    pose: Vector,
    /// The pose's rotation (9).
    #[tsify(type = "Float64Array")]
    rotation: Vector,
    /// The pose's position (3).
    #[tsify(type = "Float64Array")]
    position: Vector,
    /// base, base A1, ..., base A1 ... An (no tool): 16 (n + 1).
    #[tsify(type = "Float64Array")]
    frames: Vector,
    /// A1 ... An: 16 n.
    #[tsify(type = "Float64Array")]
    links: Vector,
    /// The world-frame Jacobian, 6 n.
    #[tsify(type = "Float64Array")]
    jacobian: Vector,
    singularity: SingularityReport<'a>,
    ellipsoid: VelocityEllipsoid,
    /// The tool orientation in every form (20; see `orientation_of`).
    #[tsify(type = "Float64Array")]
    orientation: Vector,
}

/// The tool orientation in each form the page prints (radians), 20 numbers: `[0..3]` roll, pitch,
/// yaw in order `"zyx"` (vehicle), `[3..6]` in `"xyz"` (arm), `[6..9]` in `"yxz"` (camera) (as
/// `matrixToRpy`), `[9..12]` ZYZ Euler angles (`matrixToEuler("ZYZ")`), `[12..16]` the unit
/// quaternion `[w, x, y, z]`, `w >= 0` (`matrixToQuaternion`), `[16..20]` axis and angle
/// `[x, y, z, theta]` (`matrixToAxisAngle`): so a viewer needs no other call per frame.
fn orientation_of(pose: &[f64]) -> [f64; 20] {
    use crate::orientation as o;
    let r = nalgebra::Rotation3::from_matrix_unchecked(nalgebra::Matrix3::new(
        pose[0], pose[4], pose[8], pose[1], pose[5], pose[9], pose[2], pose[6], pose[10],
    ));
    let mut out = [0.0; 20];
    for (k, order) in [o::RpyOrder::Zyx, o::RpyOrder::Xyz, o::RpyOrder::Yxz]
        .into_iter()
        .enumerate()
    {
        out[3 * k..3 * k + 3].copy_from_slice(&o::rotation_to_rpy(order, &r).angles);
    }
    let zyz = o::EulerSequence {
        axes: [2, 1, 2],
        intrinsic: true,
    };
    out[9..12].copy_from_slice(&o::rotation_to_euler(zyz, &r).angles);
    out[12..16].copy_from_slice(&o::quaternion_to_array(
        o::canonical(&o::rotation_to_quaternion(&r)).quaternion(),
    ));
    let (axis, angle) = o::rotation_to_axis_angle(&r);
    out[16..20].copy_from_slice(&[axis.x, axis.y, axis.z, angle]);
    out
}

#[wasm_bindgen(js_class = Robot)]
impl JsRobot {
    /// Everything the page draws for `q`, in one call: `{ pose (16), rotation (9, the pose's R),
    /// position (3), frames (16 (n + 1): base, base A1, ..., no tool), links (16 n: A1 ... An),
    /// jacobian (6 n, world frame), singularity (as robot.singularity), ellipsoid: { axes (9,
    /// unit semi-axes as columns), lengths (3, largest first) } }`, the translational velocity
    /// ellipsoid of the tool point, orientation (20) }`: the tool's orientation in every form,
    /// radians: roll, pitch, yaw in orders "zyx" [0..3], "xyz" [3..6], "yxz" [6..9] (as
    /// matrixToRpy), ZYZ Euler angles [9..12] (matrixToEuler("ZYZ")), the quaternion [w, x, y, z]
    /// [12..16] (matrixToQuaternion), axis and angle [x, y, z, theta] [16..20]
    /// (matrixToAxisAngle). All matrices column-major. The singularity report judges the
    /// robot's default rows (robot.singularity(q) without rows).
    #[wasm_bindgen(unchecked_return_type = "RobotState")]
    pub fn state(
        &self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue,
    ) -> Result<JsValue, JsError> {
        let q: Scratch = self.read_q(&q)?;
        let s = self.core().state(&q).map_err(js_error)?;
        let p = &s.pose;
        to_js(&RobotState {
            pose: Vector::new(p),
            rotation: Vector::new(&[p[0], p[1], p[2], p[4], p[5], p[6], p[8], p[9], p[10]]),
            position: Vector::new(&p[12..15]),
            frames: Vector::new(&s.frames),
            links: Vector::new(&s.links),
            jacobian: Vector::new(&s.jacobian),
            singularity: SingularityReport::from(&s.singularity),
            ellipsoid: VelocityEllipsoid {
                axes: Vector::new(s.ellipsoid.axes.as_slice()),
                lengths: Vector::new(s.ellipsoid.lengths.as_slice()),
            },
            orientation: Vector::new(&orientation_of(p)),
        })
    }

    /// The base transform (16 numbers, column-major).
    pub fn base(&self) -> js_sys::Float64Array {
        super::input::float64_array(self.core().base.as_slice())
    }

    /// The tool transform (16 numbers, column-major).
    pub fn tool(&self) -> js_sys::Float64Array {
        super::input::float64_array(self.core().tool.as_slice())
    }
}
