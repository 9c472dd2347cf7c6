//! # Armature: robot-arm kinematics for the browser
//!
//! The layers, each a module: [`orientation`] (SO(3): matrices, Euler and fixed angles,
//! roll-pitch-yaw, quaternions, direction cosines, axis-angle) -> [`transform`] (SE(3),
//! homogeneous coordinates, twists and screws, the transformation groups) -> [`chain`] (DH links
//! and robots, forward kinematics, Jacobians, presets) -> [`ik`] (closed-form and numerical inverse
//! kinematics) -> [`binding`] (the JS API; it only converts). The renderer is the page's JavaScript
//! (`www/js/camera.js`, `www/js/draw.js`): a 2D canvas is driven call by call, so drawing from Rust
//! through web-sys would cross the boundary for every call, while the numbers it draws come from
//! the core in a handful of calls per frame. Beyond the serial arm: [`parallel`] (Delta, five-bar),
//! [`frames`] (frame trees on mobile platforms), [`tendon`] (pulley transmissions), [`symbolic`]
//! (closed-form forward kinematics as expressions), [`workspace`] (reachable-set sampling).
//!
//! Conventions, stated once (CONVENTIONS.md is the contract):
//! - Angles in radians, lengths in the robot's own units (metres for the presets).
//! - Matrices cross the JS boundary column-major; in Rust they are nalgebra types.
//! - Quaternions `[w, x, y, z]`, Hamilton product, returned with `w >= 0`.
//! - Euler sequences: UPPER = intrinsic (moving axes), lower = extrinsic (fixed axes),
//!   `angles[i]` about `seq[i]`.
//! - Twists and Jacobian rows `[vx, vy, vz, wx, wy, wz]` (linear first).
//! - DH: standard `Rz(theta) Tz(d) Tx(a) Rx(alpha)`, modified `Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta) Tz(d)`.
//!
//! No function panics on bad input: errors are [`error::Error`] values naming the argument.
//! Sizes are bounded up front ([`limits`]: at most 1000 joints, 500 000 workspace samples, ...),
//! and the iterative solvers and samplers take time budgets measured by a clock the caller hands
//! in ([`clock`]): the core uses neither `js_sys` nor `wasm_bindgen`, only [`binding`] does.

// The lean package is built on nightly for size (scripts/build.sh) with `--cfg armature_lean`: its
// two hottest kernels are then optimised for speed (`optimize(speed)`), the rest for size.
#![cfg_attr(armature_lean, feature(optimize_attribute))]
pub mod binding;
pub mod chain;
pub mod clock;
pub mod error;
#[cfg(feature = "extras")]
pub mod frames;
pub mod ik;
pub mod limits;
#[cfg(feature = "extras")]
pub mod motion;
pub mod orientation;
#[cfg(feature = "extras")]
pub mod parallel;
mod rounding;
pub mod scratch;
mod svd;
#[cfg(feature = "extras")]
pub mod symbolic;
#[cfg(feature = "extras")]
pub mod tendon;
#[cfg(test)]
mod test_rng;
pub mod transform;
pub mod urdf;
pub mod value;
#[cfg(feature = "extras")]
pub mod workspace;
