//! Serial chains given joint by joint, as URDF gives them, rather than as a DH table.
//!
//! Each joint has a fixed `origin` (the joint frame in the previous link's frame) and then a
//! motion by `q` about (revolute, continuous) or along (prismatic) a unit `axis` given in the joint
//! frame; a fixed joint has no motion. The link after joint i has the frame
//! `L_i = L_{i-1} origin_i motion_i(q_i)`, and `fkine(q) = base L_n tool` as for DH chains.
//!
//! Fixed joints between movable ones are folded into the next movable joint's constant transform,
//! and those after the last movable joint into the robot's `tool`, so `q` has one entry per
//! movable joint and `fkineAll` gives `base` and the frame of each movable joint's child link.
//!
//! For the hot loop each movable joint is compiled to `pre_i = Q_{i-1}^T F_i origin_i Q_i`,
//! where `F_i` is the product of the fixed joints' origins before it and `Q_i` a constant rotation
//! whose z column is the joint's axis: the running frame `m` then has its z column along joint i's
//! axis, as a DH chain's does, and the motion is `Rz(q)` or `Tz(q)`, touching two columns or one.
//! The link frame itself is `m Q_i^T`.

use crate::chain::link::{Joint, Link};
use crate::chain::robot::{affine_from, affine_mul, Robot};
use crate::error::{Error, Result};
use nalgebra::{Matrix3, Matrix4, Vector3};

/// How a [`ChainJoint`] moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChainJointKind {
    /// Rotation about the axis by q radians, within limits.
    Revolute,
    /// Rotation about the axis by q radians, no limits.
    Continuous,
    /// Translation along the axis by q length units.
    Prismatic,
    /// No motion (takes no q).
    Fixed,
}

/// One joint of a general chain.
#[derive(Debug, Clone, PartialEq)]
pub struct ChainJoint {
    /// The joint's name (URDF `<joint name>`).
    pub name: String,
    /// How it moves.
    pub kind: ChainJointKind,
    /// The joint frame in the previous link's frame (a rigid transform).
    pub origin: Matrix4<f64>,
    /// Unit direction of the motion, in the joint frame.
    pub axis: Vector3<f64>,
    /// Limits `[lo, hi]` in radians or length units, if any.
    pub qlim: Option<[f64; 2]>,
}

/// A movable joint compiled for the hot loop (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct GeneralLink {
    pub prismatic: bool,
    /// `Q_{i-1}^T F_i origin_i Q_i`, a 3x4 affine block (columns x, y, z, p).
    pub pre: [f64; 12],
    /// `Q_i^T`, column-major, taking the running frame to the link frame; `None` when `Q_i = I`.
    pub post: Option<[f64; 9]>,
}

/// The compiled joints of a general chain and their names.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct GeneralChain {
    pub links: Vec<GeneralLink>,
    pub names: Vec<String>,
}

/// A rotation whose third column is the unit vector `z` (exact permutations for the coordinate
/// axes, which most URDF joints use).
fn frame_with_z(z: &Vector3<f64>) -> Matrix3<f64> {
    let e = |i: usize| Vector3::ith(i, 1.0);
    for i in 0..3 {
        if *z == e(i) {
            let (x, y) = (e((i + 1) % 3), e((i + 2) % 3));
            return Matrix3::from_columns(&[x, y, *z]);
        }
        if *z == -e(i) {
            let (x, y) = (e((i + 2) % 3), e((i + 1) % 3));
            return Matrix3::from_columns(&[x, y, *z]);
        }
    }
    let x = crate::ik::geometry::any_perpendicular(z);
    Matrix3::from_columns(&[x, z.cross(&x), *z])
}

fn affine(r: &Matrix3<f64>, p: &Vector3<f64>) -> [f64; 12] {
    let s = r.as_slice();
    [
        s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], s[8], p.x, p.y, p.z,
    ]
}

impl Robot {
    /// Builds a robot from a chain of joints (URDF's form; see the module docs): `q` has one entry
    /// per revolute, continuous or prismatic joint, in order. Fixed joints after the last movable
    /// joint become part of `tool` (applied after the given `tool`'s parent link, i.e. `tool` is
    /// the tip link in the frame of the last movable joint's child link, then `tool`).
    ///
    /// The robot's `links` are its derived standard DH table (see [`Robot::dh_description`]),
    /// which carry the joint types and limits; `fkine` and the Jacobians use the joints as given.
    pub fn from_joints(
        name: &str,
        joints: Vec<ChainJoint>,
        base: Matrix4<f64>,
        tool: Matrix4<f64>,
    ) -> Result<Self> {
        let movable = joints
            .iter()
            .filter(|j| j.kind != ChainJointKind::Fixed)
            .count();
        if movable == 0 {
            return Err(Error::new(
                "joints",
                "a robot needs at least one movable joint",
            ));
        }
        crate::limits::check_joints(movable)?;
        let mut links = Vec::with_capacity(movable);
        let mut compiled = Vec::with_capacity(movable);
        let mut names = Vec::with_capacity(movable);
        let mut fixed = Matrix4::identity();
        let mut q_prev_t = Matrix3::identity();
        for (i, j) in joints.iter().enumerate() {
            let arg = format!("joints[{i}] ({})", j.name);
            crate::transform::check_rigid(&arg, &j.origin)?;
            fixed *= j.origin;
            if j.kind == ChainJointKind::Fixed {
                continue;
            }
            let n = j.axis.norm();
            if !n.is_finite() || (n - 1.0).abs() >= 1e-9 {
                return Err(Error::new(arg, "the axis must be a unit vector"));
            }
            let q = frame_with_z(&j.axis);
            let r = q_prev_t * fixed.fixed_view::<3, 3>(0, 0) * q;
            let p = q_prev_t * Vector3::new(fixed[(0, 3)], fixed[(1, 3)], fixed[(2, 3)]);
            compiled.push(GeneralLink {
                prismatic: j.kind == ChainJointKind::Prismatic,
                pre: affine(&r, &p),
                post: (q != Matrix3::identity()).then(|| {
                    let t = q.transpose();
                    let mut o = [0.0; 9];
                    o.copy_from_slice(t.as_slice());
                    o
                }),
            });
            let joint = if j.kind == ChainJointKind::Prismatic {
                Joint::Prismatic
            } else {
                Joint::Revolute
            };
            let mut link = Link {
                joint,
                a: 0.0,
                alpha: 0.0,
                d: 0.0,
                theta: 0.0,
                qlim: None,
            };
            if let Some([lo, hi]) = j.qlim {
                link = link.with_qlim(lo, hi);
            }
            link.validate().map_err(|e| e.within(&arg))?;
            links.push(link);
            names.push(j.name.clone());
            q_prev_t = q.transpose();
            fixed = Matrix4::identity();
        }
        let mut robot = Robot::new(
            name,
            crate::chain::Convention::Standard,
            links,
            base,
            fixed * tool,
        )?;
        robot.set_general(GeneralChain {
            links: compiled,
            names,
        });
        // the links now carry the derived standard table (joint types and limits kept)
        let dh = robot.dh_description(crate::chain::Convention::Standard)?;
        robot.set_dh_links(dh.links);
        Ok(robot)
    }

    /// The names of the movable joints in q order: the URDF names for a robot read from URDF,
    /// `q1`, `q2`, ... for a DH robot.
    pub fn joint_names(&self) -> Vec<String> {
        match self.general() {
            Some(g) => g.names.clone(),
            None => (1..=self.dof()).map(|i| format!("q{i}")).collect(),
        }
    }
}

impl GeneralChain {
    /// `m <- m pre_i motion_i(q_i)` for each joint, with the hooks of
    /// [`Robot::chain_joints_into`]: `at_joint` sees the running frame (z along the joint axis,
    /// origin on it), `after_link` the link frame `m Q_i^T`. Leaves `m` at link `count`'s frame.
    /// The hooks are `dyn` so that this loop is compiled once, not at every caller (the lean
    /// package's size budget); [`GeneralChain::fkine_into`] is the hook-free fast path.
    pub(crate) fn chain_joints_into(
        &self,
        q: &[f64],
        count: usize,
        m: &mut [f64; 12],
        at_joint: &mut dyn FnMut(usize, &[f64; 12]),
        after_link: &mut dyn FnMut(usize, &[f64; 12]),
    ) {
        for (i, l) in self.links.iter().enumerate().take(count) {
            *m = affine_mul(m, &l.pre);
            at_joint(i, m);
            move_joint(m, l.prismatic, q[i]);
            after_link(i, &link_frame(m, &l.post));
        }
        if let Some(l) = count.checked_sub(1).and_then(|i| self.links.get(i)) {
            *m = link_frame(m, &l.post);
        }
    }

    /// `m <- m pre_1 motion_1(q_1) ... pre_n motion_n(q_n) Q_n^T`: the product of forward
    /// kinematics without hooks.
    pub(crate) fn fkine_into(&self, q: &[f64], m: &mut [f64; 12]) {
        for (l, &qi) in self.links.iter().zip(q) {
            *m = affine_mul(m, &l.pre);
            move_joint(m, l.prismatic, qi);
        }
        if let Some(l) = self.links.last() {
            *m = link_frame(m, &l.post);
        }
    }

    /// `A_i(q_i)`: link i's frame in link i-1's frame.
    pub(crate) fn link_transform(&self, i: usize, qi: f64) -> Matrix4<f64> {
        let mut m = match i.checked_sub(1).and_then(|p| self.links[p].post) {
            // Q_{i-1} = (Q_{i-1}^T)^T as the running frame's start
            Some(t) => {
                let r = Matrix3::from_column_slice(&t).transpose();
                affine(&r, &Vector3::zeros())
            }
            None => affine_from(&Matrix4::identity()),
        };
        let one = GeneralChain {
            links: vec![self.links[i].clone()],
            names: Vec::new(),
        };
        one.fkine_into(&[qi], &mut m);
        let mut o = [0.0; 16];
        crate::chain::robot::write_homogeneous(&m, &mut o);
        Matrix4::from_column_slice(&o)
    }
}

/// `m <- m Tz(q)` (prismatic) or `m <- m Rz(q)` (revolute).
#[inline(always)]
fn move_joint(m: &mut [f64; 12], prismatic: bool, q: f64) {
    if prismatic {
        for r in 0..3 {
            m[9 + r] += q * m[6 + r];
        }
    } else {
        let (s, c) = crate::chain::sincos::sin_cos(q);
        for r in 0..3 {
            let (x, y) = (m[r], m[3 + r]);
            m[r] = c * x + s * y;
            m[3 + r] = c * y - s * x;
        }
    }
}

/// `m Q^T` (the link frame) from the running frame `m`; `m` itself when `Q = I`.
#[inline(always)]
fn link_frame(m: &[f64; 12], post: &Option<[f64; 9]>) -> [f64; 12] {
    match post {
        None => *m,
        Some(t) => {
            let mut o = *m;
            for c in 0..3 {
                for r in 0..3 {
                    o[3 * c + r] =
                        m[r] * t[3 * c] + m[3 + r] * t[3 * c + 1] + m[6 + r] * t[3 * c + 2];
                }
            }
            o
        }
    }
}
