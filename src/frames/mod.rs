//! Frames on mobile platforms: a tree of named frames with (possibly time-varying) transforms,
//! the transform between any two of them, points and vectors re-expressed between them (the
//! lecture's "sensor frame into world frame"), and a vehicle carrying an arm and sensors.
//!
//! Transforms are `parent_T_child` (maps coordinates in the child into the parent), nalgebra
//! `Isometry3`; across the JS boundary they are 4x4 column-major like every other matrix.

pub mod tree;
pub mod vehicle;

pub use tree::{Frame, FrameTree, WORLD};
pub use vehicle::MobileManipulator;
