//! Serial chains described by Denavit-Hartenberg parameters, or joint by joint as URDF gives them
//! ([`general`]; their DH tables are derived by [`derive_dh`]).
//!
//! Conventions (CONVENTIONS.md):
//! - `Standard`: `A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)`.
//! - `Modified` (Craig): `A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)`; a link's `a` and
//!   `alpha` are then `a_{i-1}` and `alpha_{i-1}` (the lecture prints `Tx(d_i)` last: ERRATA 3).
//! - Revolute: `theta_i = theta + q_i`, `d` fixed. Prismatic: `d_i = d + q_i`, `theta` fixed.
//! - `fkine(q) = base A_1(q_1) ... A_n(q_n) tool`; Jacobian rows `[vx, vy, vz, wx, wy, wz]`.

pub mod convert;
pub mod derive_dh;
pub mod description;
pub mod dof;
pub mod general;
pub mod jacobian;
pub mod link;
pub mod presets;
pub mod robot;
pub mod sincos;
pub mod state;

pub use dof::*;
pub use general::{ChainJoint, ChainJointKind};
pub use jacobian::*;
pub use link::*;
pub use robot::*;
pub use state::*;
