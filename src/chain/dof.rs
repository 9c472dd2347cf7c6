//! Degrees of freedom of mechanisms: the Gruebler-Kutzbach count, and the lecture's form.

/// The space a mechanism moves in: a body has `lambda` = 6 freedoms in space, 3 in the plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MechanismSpace {
    /// lambda = 6.
    Spatial,
    /// lambda = 3.
    Planar,
}

impl MechanismSpace {
    /// Freedoms of one free body.
    pub fn lambda(self) -> i64 {
        match self {
            MechanismSpace::Spatial => 6,
            MechanismSpace::Planar => 3,
        }
    }
}

/// Gruebler-Kutzbach mobility `lambda (N - 1 - J) + sum f_i`, where `links` counts the ground as a
/// link and `joint_freedoms` lists each joint's freedoms (1 for R or P, 3 for a ball joint, ...).
/// The count can be negative (an over-constrained structure) and ignores special geometry.
///
/// ```
/// use armature::chain::{gruebler_kutzbach, MechanismSpace};
/// // a planar four-bar: 4 links (ground included), 4 revolute joints -> 1 DOF
/// assert_eq!(gruebler_kutzbach(MechanismSpace::Planar, 4, &[1, 1, 1, 1]), 1);
/// // a 6R serial arm: 7 links with the ground, 6 joints -> 6 DOF
/// assert_eq!(gruebler_kutzbach(MechanismSpace::Spatial, 7, &[1; 6]), 6);
/// ```
pub fn gruebler_kutzbach(space: MechanismSpace, links: usize, joint_freedoms: &[u32]) -> i64 {
    let j = joint_freedoms.len() as i64;
    let f: i64 = joint_freedoms.iter().map(|&x| x as i64).sum();
    space.lambda() * (links as i64 - 1 - j) + f
}

/// The lecture's `DOF = 6N - 5M`, read correctly (ERRATA 7): N moving links (the ground not
/// counted) joined by M one-DOF joints. Each moving body brings 6 freedoms and each 1-DOF joint
/// removes 5. For a serial arm N = M, so DOF = N. It equals
/// `gruebler_kutzbach(Spatial, N + 1, &[1; M])`.
pub fn lecture_dof(moving_links: usize, one_dof_joints: usize) -> i64 {
    6 * moving_links as i64 - 5 * one_dof_joints as i64
}

/// Loops in a mechanism: `L = J - N + 1` with N counting the ground (for a symmetric parallel
/// manipulator of m limbs this is the lecture's `L = m - 1`).
pub fn loops(links: usize, joints: usize) -> i64 {
    joints as i64 - links as i64 + 1
}

/// The lecture's connectivity condition for a symmetric parallel manipulator with F freedoms in a
/// space of `lambda` freedoms: the limbs' connectivities sum to `(lambda + 1) F - lambda`.
pub fn parallel_connectivity_sum(space: MechanismSpace, dof: i64) -> i64 {
    (space.lambda() + 1) * dof - space.lambda()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lecture_count_matches_gruebler_with_the_ground_added() {
        for n in 1..8 {
            assert_eq!(lecture_dof(n, n), n as i64);
            assert_eq!(
                lecture_dof(n, n),
                gruebler_kutzbach(MechanismSpace::Spatial, n + 1, &vec![1; n])
            );
        }
    }

    #[test]
    fn classic_closed_chains() {
        // Stewart-Gough platform: 14 links, 6 UPS legs (U=2, P=1, S=3) -> 18 joints
        let mut f = vec![2u32; 6];
        f.extend(vec![1u32; 6]);
        f.extend(vec![3u32; 6]);
        assert_eq!(gruebler_kutzbach(MechanismSpace::Spatial, 14, &f), 6);
        // planar five-bar: 5 links, 5 R joints -> 2 DOF, 1 loop
        assert_eq!(gruebler_kutzbach(MechanismSpace::Planar, 5, &[1; 5]), 2);
        assert_eq!(loops(5, 5), 1);
        // a symmetric 6-limb spatial manipulator: connectivities sum to 7*6 - 6 = 36 (six 6-DOF limbs)
        assert_eq!(parallel_connectivity_sum(MechanismSpace::Spatial, 6), 36);
    }
}
