//! `robot.state(q)` and `robot.singularity(q)`: result objects for the page, built with serde,
//! numeric vectors as `Float64Array`s.

use super::input::Scratch;
use super::robot::{JsRobot, Vector};
use super::{js_error, to_js};
use crate::chain::SingularityReport;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const STATE_TYPES: &'static str = r#"
/** What the Jacobian says about q (robot.singularity). `condition` is null when infinite. */
export interface SingularityReport { singular: boolean; rank: number; singularValues: Float64Array; condition: number | null; manipulability: number; determinant: number | null; nullMotions: Float64Array[]; causes: string[]; }
/** The translational velocity ellipsoid: unit semi-axes as the columns of `axes` (9 numbers, column-major), their `lengths`, largest first. */
export interface VelocityEllipsoid { axes: Float64Array; lengths: Float64Array; }
/** Everything the page draws for one q (robot.state). Matrices column-major. */
export interface RobotState { pose: Float64Array; rotation: Float64Array; position: Float64Array; frames: Float64Array; links: Float64Array; jacobian: Float64Array; singularity: SingularityReport; ellipsoid: VelocityEllipsoid; }
"#;

/// [`SingularityReport`] as JS sees it.
#[derive(serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub(crate) struct SingularityOut<'a> {
    singular: bool,
    rank: usize,
    singular_values: Vector,
    condition: Option<f64>,
    manipulability: f64,
    determinant: Option<f64>,
    null_motions: Vec<Vector>,
    causes: &'a [String],
}

impl<'a> From<&'a SingularityReport> for SingularityOut<'a> {
    fn from(r: &'a SingularityReport) -> Self {
        SingularityOut {
            singular: r.singular,
            rank: r.rank,
            singular_values: Vector::new(&r.singular_values),
            condition: r.condition.is_finite().then_some(r.condition),
            manipulability: r.manipulability,
            determinant: r.determinant,
            null_motions: r.null_motions.iter().map(|m| Vector::new(m)).collect(),
            causes: &r.causes,
        }
    }
}

#[derive(serde::Serialize)]
struct EllipsoidOut {
    axes: Vector,
    lengths: Vector,
}

#[derive(serde::Serialize)]
struct StateOut<'a> {
    pose: Vector,
    rotation: Vector,
    position: Vector,
    frames: Vector,
    links: Vector,
    jacobian: Vector,
    singularity: SingularityOut<'a>,
    ellipsoid: EllipsoidOut,
}

#[wasm_bindgen(js_class = Robot)]
impl JsRobot {
    /// Everything the page draws for `q`, in one call: `{ pose (16), rotation (9, the pose's R),
    /// position (3), frames (16 (n + 1): base, base A1, ..., no tool), links (16 n: A1 ... An),
    /// jacobian (6 n, world frame), singularity (as robot.singularity), ellipsoid: { axes (9,
    /// unit semi-axes as columns), lengths (3, largest first) } }`, the translational velocity
    /// ellipsoid of the tool point. All matrices column-major.
    #[wasm_bindgen(unchecked_return_type = "RobotState")]
    pub fn state(&self, #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: JsValue) -> Result<JsValue, JsError> {
        let q: Scratch = self.read_q(&q)?;
        let s = self.core().state(&q).map_err(js_error)?;
        let p = &s.pose;
        to_js(&StateOut {
            pose: Vector::new(p),
            rotation: Vector::new(&[p[0], p[1], p[2], p[4], p[5], p[6], p[8], p[9], p[10]]),
            position: Vector::new(&p[12..15]),
            frames: Vector::new(&s.frames),
            links: Vector::new(&s.links),
            jacobian: Vector::new(&s.jacobian),
            singularity: SingularityOut::from(&s.singularity),
            ellipsoid: EllipsoidOut { axes: Vector::new(s.ellipsoid.axes.as_slice()), lengths: Vector::new(s.ellipsoid.lengths.as_slice()) },
        })
    }

    /// The base transform (16 numbers, column-major).
    pub fn base(&self) -> js_sys::Float64Array {
        super::input::float64_array(self.core().base.as_slice()).into()
    }

    /// The tool transform (16 numbers, column-major).
    pub fn tool(&self) -> js_sys::Float64Array {
        super::input::float64_array(self.core().tool.as_slice()).into()
    }
}
