//! Rigid transforms SE(3), homogeneous coordinates, twists and screws, and the hierarchy of
//! projective / affine / similarity / Euclidean transformations.
//!
//! A homogeneous transform `A_B T = [[R, p], [0, 0, 0, 1]]` maps points written in {B} to {A}.
//! Matrices cross the JS boundary column-major (16 numbers); in Rust they are nalgebra's
//! `Matrix4` / `Isometry3`. Twists are `[vx, vy, vz, wx, wy, wz]`: linear part first, as the
//! Robotics Toolbox for Python orders them (Modern Robotics puts the angular part first).

pub mod groups;
pub mod rigid;
pub mod twist;

pub use groups::*;
pub use rigid::*;
pub use twist::*;
