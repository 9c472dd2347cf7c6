//! A serial robot: DH links, base and tool, named configurations; forward kinematics.

use crate::chain::general::GeneralChain;
use crate::chain::link::{Convention, Joint, Link};
use crate::error::{check_len, Error, Result};
#[cfg(doc)]
use crate::limits::MAX_JOINTS;
use crate::transform::check_rigid;
use nalgebra::Matrix4;

/// A serial manipulator: `fkine(q) = base A_1(q_1) ... A_n(q_n) tool`.
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    /// Display name.
    pub name: String,
    /// DH convention of `links`.
    pub convention: Convention,
    /// The DH table, base to tip.
    pub links: Vec<Link>,
    /// World-from-frame-0 transform.
    pub base: Matrix4<f64>,
    /// Frame-n-from-tool transform.
    pub tool: Matrix4<f64>,
    /// Named joint configurations (`qz`, `qr`, `qn`, ...), in the order given.
    pub configurations: Vec<(String, Vec<f64>)>,
    /// Where the model comes from (a citation), if known.
    pub source: Option<String>,
    /// Per-link constants of the fused product, derived from `links` (see [`Robot::fkine_into`]).
    fast: Vec<FastLink>,
    /// For a chain given joint by joint (URDF): its compiled joints, which then define the
    /// kinematics instead of `links` (see [`crate::chain::general`]).
    general: Option<GeneralChain>,
}

/// The constant part of a link: sines and cosines of alpha, and of theta for prismatic joints.
#[derive(Debug, Clone, Copy, PartialEq)]
struct FastLink {
    prismatic: bool,
    a: f64,
    d: f64,
    theta: f64,
    ca: f64,
    sa: f64,
    ct: f64,
    st: f64,
}

impl Robot {
    /// Builds a robot, checking every link, base and tool; errors name the field
    /// (`links[2].qlim`, `base`, ...). At most [`MAX_JOINTS`] links.
    pub fn new(
        name: &str,
        convention: Convention,
        links: Vec<Link>,
        base: Matrix4<f64>,
        tool: Matrix4<f64>,
    ) -> Result<Self> {
        if links.is_empty() {
            return Err(Error::new("links", "a robot needs at least one link"));
        }
        crate::limits::check_joints(links.len())?;
        for (i, l) in links.iter().enumerate() {
            l.validate().map_err(|e| e.within(&format!("links[{i}]")))?;
        }
        check_rigid("base", &base)?;
        check_rigid("tool", &tool)?;
        let fast = fast_links(&links);
        Ok(Robot {
            name: name.to_string(),
            convention,
            links,
            base,
            tool,
            configurations: Vec::new(),
            source: None,
            fast,
            general: None,
        })
    }

    /// The same robot with a named configuration added (checked for length and finiteness).
    pub fn with_configuration(mut self, name: &str, q: &[f64]) -> Result<Self> {
        check_len(&format!("configurations.{name}"), q, self.dof())?;
        self.configurations.push((name.to_string(), q.to_vec()));
        Ok(self)
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.links.len()
    }

    /// A named configuration's q, if the robot has one by that name.
    pub fn configuration(&self, name: &str) -> Option<&[f64]> {
        self.configurations
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, q)| q.as_slice())
    }

    /// Checks that `q` has one finite number per joint.
    pub fn check_q(&self, q: &[f64]) -> Result<()> {
        check_len("q", q, self.dof()).map_err(|e| {
            Error::new(
                "q",
                format!("{} (the robot has {} joints)", e.message, self.dof()),
            )
        })
    }

    /// True if every joint is within its limits (joints without limits always are).
    pub fn within_limits(&self, q: &[f64], tolerance: f64) -> bool {
        self.links
            .iter()
            .zip(q)
            .all(|(l, &qi)| l.within_limits(qi, tolerance))
    }

    /// `A_i(q_i)` for link `i` (0-based): frame i in frame i-1.
    pub fn link_transform(&self, i: usize, qi: f64) -> Matrix4<f64> {
        match &self.general {
            Some(g) => g.link_transform(i, qi),
            None => self.links[i].transform(self.convention, qi),
        }
    }

    /// True for a chain given joint by joint (URDF) rather than by its DH table.
    pub fn is_general(&self) -> bool {
        self.general.is_some()
    }

    pub(crate) fn general(&self) -> Option<&GeneralChain> {
        self.general.as_ref()
    }

    pub(crate) fn set_general(&mut self, g: GeneralChain) {
        self.general = Some(g);
    }

    /// Replaces the DH rows of a general chain by `links` (its derived table): they then describe
    /// it, while its kinematics stay the joints'.
    pub(crate) fn set_dh_links(&mut self, links: Vec<Link>) {
        self.fast = fast_links(&links);
        self.links = links;
    }

    /// `base A_1 ... A_n tool` for a checked `q`.
    pub fn fkine(&self, q: &[f64]) -> Result<Matrix4<f64>> {
        self.check_q(q)?;
        let mut out = [0.0; 16];
        self.fkine_into(q, &mut out);
        Ok(Matrix4::from_column_slice(&out))
    }

    /// The hot path of forward kinematics: writes `base A_1 ... A_n tool`, column-major, into `out`.
    /// `q` must have `dof()` entries (not checked here; use [`Robot::fkine`] for checked input).
    ///
    /// The product is kept as a 3x4 affine block and each link's structure is used: `Rz Tz` and
    /// `Tx Rx` touch only two columns each, so a link costs one sine-cosine pair and ~30 flops.
    #[inline]
    pub fn fkine_into(&self, q: &[f64], out: &mut [f64; 16]) {
        let mut m = affine_from(&self.base);
        match &self.general {
            Some(g) => g.fkine_into(q, &mut m),
            None => self.chain_into(q, self.fast.len(), &mut m, |_, _| {}),
        }
        let t = affine_from(&self.tool);
        let m = affine_mul(&m, &t);
        write_homogeneous(&m, out);
    }

    /// The frames `base, base A_1, ..., base A_1 ... A_n` (n + 1 of them; no tool).
    pub fn fkine_all(&self, q: &[f64]) -> Result<Vec<Matrix4<f64>>> {
        self.check_q(q)?;
        let mut frames = Vec::with_capacity(self.dof() + 1);
        frames.push(self.base);
        let mut m = affine_from(&self.base);
        self.chain_into(q, self.fast.len(), &mut m, |_, m| {
            let mut o = [0.0; 16];
            write_homogeneous(m, &mut o);
            frames.push(Matrix4::from_column_slice(&o));
        });
        Ok(frames)
    }

    /// Multiplies `m` (a 3x4 affine block, columns x, y, z, p) by `A_1 ... A_count` in place.
    /// `at_joint(i, m)` sees the frame in which joint i acts (its z axis is the joint axis; for
    /// standard DH that is frame i-1, for modified DH frame i); `after_link(i, m)` sees frame i.
    #[inline]
    pub(crate) fn chain_into(
        &self,
        q: &[f64],
        count: usize,
        m: &mut [f64; 12],
        mut after_link: impl FnMut(usize, &[f64; 12]),
    ) {
        self.chain_joints_into(q, count, m, |_, _| {}, &mut after_link);
    }

    /// [`Robot::chain_into`] with a hook at each joint axis as well.
    #[inline(always)]
    pub(crate) fn chain_joints_into(
        &self,
        q: &[f64],
        count: usize,
        m: &mut [f64; 12],
        mut at_joint: impl FnMut(usize, &[f64; 12]),
        mut after_link: impl FnMut(usize, &[f64; 12]),
    ) {
        if let Some(g) = &self.general {
            return g.chain_joints_into(q, count, m, &mut at_joint, &mut after_link);
        }
        for (i, l) in self.fast.iter().enumerate().take(count) {
            self.link_into(l, q[i], m, |m| at_joint(i, m));
            after_link(i, m);
        }
    }

    /// `m <- m A(q_i)` for one DH link; `at_joint(m)` sees the frame in which the joint acts.
    #[inline(always)]
    fn link_into(
        &self,
        l: &FastLink,
        qi: f64,
        m: &mut [f64; 12],
        at_joint: impl FnOnce(&[f64; 12]),
    ) {
        let (ct, st, d) = if l.prismatic {
            (l.ct, l.st, l.d + qi)
        } else {
            let (s, c) = crate::chain::sincos::sin_cos(l.theta + qi);
            (c, s, l.d)
        };
        match self.convention {
            Convention::Standard => {
                at_joint(m);
                rz_tz(m, ct, st, d);
                tx_rx(m, l.a, l.ca, l.sa);
            }
            Convention::Modified => {
                tx_rx(m, l.a, l.ca, l.sa);
                at_joint(m);
                rz_tz(m, ct, st, d);
            }
        }
    }

    /// [`Robot::fkine_into`] that keeps the frames of the previous call in `cache` and multiplies
    /// only the links from the first joint whose value differs (bit for bit) from the previous
    /// q. For checking many solutions of one target: the closed forms' candidates share their arm
    /// joints (the two wrists of an arm branch share joints 1-3, the two elbows of a shoulder
    /// solution joint 1), so checking a spherical-wrist arm's 8 candidates multiplies 34 links
    /// instead of 48. The result is the same as `fkine_into`'s, bit for bit. The lean package
    /// (without "extras") and chains of more than [`FkineCache::JOINTS`] joints call `fkine_into`.
    pub(crate) fn fkine_cached(&self, q: &[f64], cache: &mut FkineCache, out: &mut [f64; 16]) {
        let n = self.fast.len();
        // the lean package (no "extras") keeps one copy of the link loop: its size budget
        if cfg!(not(feature = "extras")) || self.general.is_some() || n > FkineCache::JOINTS {
            return self.fkine_into(q, out);
        }
        let same = q
            .iter()
            .zip(&cache.q[..cache.n])
            .take_while(|(a, b)| a.to_bits() == b.to_bits())
            .count();
        let mut m = match same {
            0 => affine_from(&self.base),
            k => cache.frames[k - 1],
        };
        for (i, (l, &qi)) in self.fast.iter().zip(q).enumerate().skip(same) {
            self.link_into(l, qi, &mut m, |_| {});
            cache.frames[i] = m;
            cache.q[i] = qi;
        }
        cache.n = n;
        let m = affine_mul(&m, &affine_from(&self.tool));
        write_homogeneous(&m, out);
    }
}

/// The frames `base A_1 ... A_i` of the last [`Robot::fkine_cached`] call and its q, for chains of
/// up to [`FkineCache::JOINTS`] joints (longer ones are not cached).
#[derive(Debug, Default)]
pub(crate) struct FkineCache {
    n: usize,
    q: [f64; FkineCache::JOINTS],
    frames: [[f64; 12]; FkineCache::JOINTS],
}

impl FkineCache {
    /// The longest chain cached: the closed forms solve 6 and 7 joints.
    const JOINTS: usize = 8;
}

fn fast_links(links: &[Link]) -> Vec<FastLink> {
    links
        .iter()
        .map(|l| FastLink {
            prismatic: l.joint == Joint::Prismatic,
            a: l.a,
            d: l.d,
            theta: l.theta,
            ca: l.alpha.cos(),
            sa: l.alpha.sin(),
            ct: l.theta.cos(),
            st: l.theta.sin(),
        })
        .collect()
}

/// `m <- m Rz(theta) Tz(d)`: new x = c x + s y, new y = -s x + c y, p += d z.
#[inline(always)]
fn rz_tz(m: &mut [f64; 12], c: f64, s: f64, d: f64) {
    for r in 0..3 {
        let (x, y) = (m[r], m[3 + r]);
        m[r] = c * x + s * y;
        m[3 + r] = c * y - s * x;
        m[9 + r] += d * m[6 + r];
    }
}

/// `m <- m Tx(a) Rx(alpha)`: p += a x, new y = c y + s z, new z = -s y + c z.
#[inline(always)]
fn tx_rx(m: &mut [f64; 12], a: f64, c: f64, s: f64) {
    for r in 0..3 {
        let (y, z) = (m[3 + r], m[6 + r]);
        m[9 + r] += a * m[r];
        m[3 + r] = c * y + s * z;
        m[6 + r] = c * z - s * y;
    }
}

/// The 3x4 affine block (column-major: x, y, z, p) of a rigid 4x4.
#[inline]
pub(crate) fn affine_from(t: &Matrix4<f64>) -> [f64; 12] {
    let s = t.as_slice();
    [
        s[0], s[1], s[2], s[4], s[5], s[6], s[8], s[9], s[10], s[12], s[13], s[14],
    ]
}

/// Product of two 3x4 affine blocks.
#[inline]
pub(crate) fn affine_mul(a: &[f64; 12], b: &[f64; 12]) -> [f64; 12] {
    let mut o = [0.0; 12];
    for c in 0..4 {
        for r in 0..3 {
            o[3 * c + r] = a[r] * b[3 * c] + a[3 + r] * b[3 * c + 1] + a[6 + r] * b[3 * c + 2];
        }
        if c == 3 {
            for r in 0..3 {
                o[9 + r] += a[9 + r];
            }
        }
    }
    o
}

/// Writes a 3x4 affine block as a column-major 4x4 with bottom row `[0, 0, 0, 1]`.
#[inline]
pub(crate) fn write_homogeneous(m: &[f64; 12], out: &mut [f64; 16]) {
    for c in 0..4 {
        out[4 * c..4 * c + 3].copy_from_slice(&m[3 * c..3 * c + 3]);
        out[4 * c + 3] = if c == 3 { 1.0 } else { 0.0 };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::transform::{rot_x4, trans};

    fn planar3() -> Robot {
        let links = (0..3).map(|_| Link::revolute(1.0, 0.0, 0.0, 0.0)).collect();
        Robot::new(
            "planar",
            Convention::Standard,
            links,
            Matrix4::identity(),
            Matrix4::identity(),
        )
        .unwrap()
    }

    #[test]
    fn planar_rrr_matches_the_lecture_formula() {
        let r = planar3();
        let q = [0.3, -0.9, 1.4];
        let t = r.fkine(&q).unwrap();
        let (t1, t12, t123) = (q[0], q[0] + q[1], q[0] + q[1] + q[2]);
        let x = t1.cos() + t12.cos() + t123.cos();
        let y = t1.sin() + t12.sin() + t123.sin();
        assert!((t[(0, 3)] - x).abs() < 1e-15 && (t[(1, 3)] - y).abs() < 1e-15);
        assert!((t[(0, 0)] - t123.cos()).abs() < 1e-15 && (t[(1, 0)] - t123.sin()).abs() < 1e-15);
    }

    #[test]
    fn fused_product_equals_the_elementary_product_in_both_conventions() {
        for conv in [Convention::Standard, Convention::Modified] {
            let links = vec![
                Link::revolute(0.3, 0.4, -0.2, 0.1),
                Link::prismatic(-0.1, 1.2, 0.5, -0.7),
                Link::revolute(0.25, -2.0, 0.05, 2.0),
            ];
            let base = trans(0.1, 0.2, 0.3) * rot_x4(0.4);
            let tool = trans(0.0, 0.0, 0.1) * rot_x4(-1.0);
            let r = Robot::new("t", conv, links, base, tool).unwrap();
            let q = [0.5, 0.2, -1.3];
            let want = base
                * r.link_transform(0, q[0])
                * r.link_transform(1, q[1])
                * r.link_transform(2, q[2])
                * tool;
            assert!((r.fkine(&q).unwrap() - want).abs().max() < 1e-14);
            let frames = r.fkine_all(&q).unwrap();
            assert_eq!(frames.len(), 4);
            assert!((frames[3] * tool - want).abs().max() < 1e-14);
        }
    }

    #[test]
    fn cached_forward_kinematics_equals_the_uncached_bit_for_bit() {
        // a sequence of q that share prefixes of every length (as closed-form candidates do),
        // on chains of 6 and 9 joints (the longer one is not cached), in both conventions
        let mut x = 0.37_f64;
        let mut next = || {
            x = (x * 997.0 + 0.123).fract();
            x * 6.0 - 3.0
        };
        for conv in [Convention::Standard, Convention::Modified] {
            for n in [6, 9] {
                let links: Vec<Link> = (0..n)
                    .map(|i| match i % 3 {
                        1 => Link::prismatic(0.1 * i as f64, 0.7, 0.3, 0.2),
                        _ => Link::revolute(0.2, 0.1 * i as f64, 0.3, -1.1 + i as f64),
                    })
                    .collect();
                let base = trans(0.1, -0.2, 0.3) * rot_x4(0.4);
                let tool = trans(0.0, 0.05, 0.1) * rot_x4(-1.0);
                let r = Robot::new("t", conv, links, base, tool).unwrap();
                let mut cache = FkineCache::default();
                let mut q: Vec<f64> = (0..n).map(|_| next()).collect();
                for step in 0..200 {
                    // change joints from a random index on (none on every 7th step)
                    if step % 7 != 0 {
                        let from = ((next() + 3.0) / 6.0 * n as f64) as usize % n;
                        for v in &mut q[from..] {
                            *v = next();
                        }
                    }
                    let (mut got, mut want) = ([0.0; 16], [0.0; 16]);
                    r.fkine_cached(&q, &mut cache, &mut got);
                    r.fkine_into(&q, &mut want);
                    assert_eq!(got.map(f64::to_bits), want.map(f64::to_bits), "step {step}");
                }
            }
        }
    }

    #[test]
    fn bad_q_and_bad_links_are_refused_with_their_names() {
        let r = planar3();
        assert!(r
            .fkine(&[0.0, 0.0])
            .unwrap_err()
            .message
            .contains("expected 3"));
        assert!(r
            .fkine(&[0.0, f64::INFINITY, 0.0])
            .unwrap_err()
            .message
            .contains("element 1"));
        let e = Robot::new(
            "x",
            Convention::Standard,
            vec![Link::revolute(0., 0., 0., 0.).with_qlim(2., 1.)],
            Matrix4::identity(),
            Matrix4::identity(),
        )
        .unwrap_err();
        assert_eq!(e.arg, "links[0].qlim");
        let mut bad = Matrix4::identity();
        bad[(0, 0)] = 3.0;
        assert_eq!(
            Robot::new(
                "x",
                Convention::Standard,
                vec![Link::revolute(0., 0., 0., 0.)],
                bad,
                Matrix4::identity()
            )
            .unwrap_err()
            .arg,
            "base"
        );
        assert!(Robot::new(
            "x",
            Convention::Standard,
            vec![],
            Matrix4::identity(),
            Matrix4::identity()
        )
        .is_err());
    }

    #[test]
    fn more_than_max_joints_links_are_refused_by_name() {
        let links = vec![Link::revolute(0.001, 0.0, 0.0, 0.0); crate::limits::MAX_JOINTS + 1];
        let e = Robot::new(
            "long",
            Convention::Standard,
            links,
            Matrix4::identity(),
            Matrix4::identity(),
        )
        .unwrap_err();
        assert_eq!(e.to_string(), "links: has 1001 links; at most 1000");
    }
}
