//! Orientation: SO(3) and its representations.
//!
//! Conventions (the same words as CONVENTIONS.md):
//! - angles in radians; a rotation matrix `A_B R` has as columns the axes of {B} written in {A}.
//! - Euler sequences are three letters from x/y/z, no letter twice in a row (24 in all).
//!   UPPER CASE = intrinsic (about the moving frame's axes: "Euler angles"), lower case = extrinsic
//!   (about the fixed frame's axes: "fixed angles"); `angles[i]` is the angle about `seq[i]`.
//! - quaternions are `[w, x, y, z]` (scalar first), Hamilton product, returned with `w >= 0`.
//! - axis-angle is `[x, y, z, angle]` with angle in `[0, pi]`.

pub mod axis_angle;
pub mod direction_cosines;
pub mod euler;
pub mod quaternion;
pub mod rotation_matrix;

pub use axis_angle::*;
pub use direction_cosines::*;
pub use euler::*;
pub use quaternion::*;
pub use rotation_matrix::*;
