//! Parallel manipulators: the Delta robot and the planar five-bar linkage (closed-form inverse
//! and forward kinematics with every real solution, singularities, workspaces), and the
//! lecture's counts for symmetric parallel manipulators.
//!
//! A symmetric parallel manipulator (the lecture): m limbs = F degrees of freedom, identical
//! limbs with the same actuated joints; loops `L = m - 1`; the limbs' connectivities sum to
//! `(lambda + 1) F - lambda` (lambda = 6 in space, 3 in the plane). The counts live in
//! [`crate::chain::dof`] and are re-exported here.

pub mod delta;
pub mod five_bar;

pub use crate::chain::dof::{gruebler_kutzbach, loops, parallel_connectivity_sum, MechanismSpace};
pub use delta::{Delta, DeltaFk, DeltaIk, DeltaParams, DeltaSingularity, DeltaWorkspace};
pub use five_bar::{FiveBar, FiveBarFk, FiveBarIk, FiveBarParams, FiveBarSingularity};

/// How closely forward kinematics of an inverse-kinematics answer must give the target back for
/// it to count as reachable: 1e-9 in the robot's units, or 1e-12 of `size` (its overall
/// dimension) if that is larger.
pub(crate) fn reach_tolerance(size: f64) -> f64 {
    1e-9 * (size * 1e-3).max(1.0)
}

/// Loops of a symmetric parallel manipulator of `limbs` limbs: `L = m - 1` (the lecture). It is
/// [`loops`] for the whole mechanism when each limb is a serial chain from the ground to the
/// moving platform.
pub fn symmetric_loops(limbs: usize) -> i64 {
    limbs as i64 - 1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symmetric_counts_agree_with_the_general_ones() {
        // a 3-RRR planar parallel manipulator: ground + platform + 2 links per limb = 8 links,
        // 9 revolute joints: F = 3, L = 2 = m - 1, connectivities 3 + 3 + 3 = 4 * 3 - 3
        assert_eq!(gruebler_kutzbach(MechanismSpace::Planar, 8, &[1; 9]), 3);
        assert_eq!(loops(8, 9), symmetric_loops(3));
        assert_eq!(parallel_connectivity_sum(MechanismSpace::Planar, 3), 3 * 3);
        // the Stewart-Gough platform: 6 limbs of connectivity 6: sum 36 = 7 * 6 - 6; 14 links and
        // 18 joints give L = 5 = m - 1
        assert_eq!(parallel_connectivity_sum(MechanismSpace::Spatial, 6), 36);
        assert_eq!(loops(14, 18), symmetric_loops(6));
        // the five-bar: 5 links, 5 R joints: 2 DOF, 1 loop (two limbs)
        assert_eq!(gruebler_kutzbach(MechanismSpace::Planar, 5, &[1; 5]), 2);
        assert_eq!(loops(5, 5), symmetric_loops(2));
    }
}
