//! A tree of named frames: each frame has a parent and the transform `parent_T_frame` (which
//! maps coordinates written in the frame into its parent, the lecture's `A_B T` with A the
//! parent). The root is `"world"`. A transform may change over time: set it again
//! ([`FrameTree::set_transform`]), or give the frame a constant body twist and
//! [`FrameTree::advance`] the clock.

use crate::error::{Error, Result};
use crate::limits::MAX_FRAMES;
use crate::transform::exp_se3;
use nalgebra::{Isometry3, Point3, Vector3, Vector6};

/// The name of the root frame of every tree.
pub const WORLD: &str = "world";

/// One frame of a [`FrameTree`].
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// Unique name.
    pub name: String,
    /// Index of the parent frame (`None` only for the world).
    pub parent: Option<usize>,
    /// `parent_T_frame`.
    pub transform: Isometry3<f64>,
    /// Body twist `[vx, vy, vz, wx, wy, wz]` (frame axes, per second) applied by `advance`.
    pub velocity: Vector6<f64>,
}

/// Named frames with parents; transforms between any two of them.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameTree {
    frames: Vec<Frame>,
}

impl Default for FrameTree {
    fn default() -> Self {
        FrameTree::new()
    }
}

impl FrameTree {
    /// A tree holding only `"world"`.
    pub fn new() -> FrameTree {
        FrameTree {
            frames: vec![Frame {
                name: WORLD.into(),
                parent: None,
                transform: Isometry3::identity(),
                velocity: Vector6::zeros(),
            }],
        }
    }

    /// The frames, the world first, each after its parent (the order they were added).
    pub fn frames(&self) -> &[Frame] {
        &self.frames
    }

    /// The index of frame `name`; the error (about `arg`) lists the frames there are.
    pub fn index(&self, arg: &str, name: &str) -> Result<usize> {
        self.frames
            .iter()
            .position(|f| f.name == name)
            .ok_or_else(|| {
                let names: Vec<&str> = self.frames.iter().map(|f| f.name.as_str()).collect();
                Error::new(
                    arg,
                    format!("no frame named {name:?} (frames: {})", names.join(", ")),
                )
            })
    }

    /// True if a frame by that name exists.
    pub fn contains(&self, name: &str) -> bool {
        self.frames.iter().any(|f| f.name == name)
    }

    /// Adds frame `name` under `parent` with `parent_T_name = transform`. Names are unique and
    /// non-empty; the parent must exist (so the tree can never hold a cycle). A tree holds at
    /// most [`MAX_FRAMES`] frames, the world included.
    pub fn add_frame(&mut self, name: &str, parent: &str, transform: Isometry3<f64>) -> Result<()> {
        if self.frames.len() >= MAX_FRAMES {
            return Err(Error::new(
                "name",
                format!(
                    "cannot be added: the tree has {} frames; at most {MAX_FRAMES}",
                    self.frames.len()
                ),
            ));
        }
        if name.is_empty() {
            return Err(Error::new("name", "a frame needs a non-empty name"));
        }
        if self.contains(name) {
            return Err(Error::new(
                "name",
                format!("a frame named {name:?} already exists (names are unique)"),
            ));
        }
        let p = self.index("parent", parent)?;
        self.frames.push(Frame {
            name: name.into(),
            parent: Some(p),
            transform,
            velocity: Vector6::zeros(),
        });
        Ok(())
    }

    /// Replaces `parent_T_name`. The world frame is fixed.
    pub fn set_transform(&mut self, name: &str, transform: Isometry3<f64>) -> Result<()> {
        let i = self.movable("name", name)?;
        self.frames[i].transform = transform;
        Ok(())
    }

    /// Sets frame `name` moving with constant body twist `[v, w]` (in its own axes, per second).
    pub fn set_velocity(&mut self, name: &str, twist: Vector6<f64>) -> Result<()> {
        crate::error::check_finite("twist", twist.as_slice())?;
        let i = self.movable("name", name)?;
        self.frames[i].velocity = twist;
        Ok(())
    }

    /// Moves every frame with a velocity on by `dt` seconds: `T <- T exp(dt [v, w])` (a body
    /// twist, so the motion is expressed in the moving frame, like a vehicle's forward speed).
    pub fn advance(&mut self, dt: f64) -> Result<()> {
        if !dt.is_finite() {
            return Err(Error::new(
                "dt",
                format!("is {dt} (must be a finite number of seconds)"),
            ));
        }
        for f in &mut self.frames {
            if f.velocity != Vector6::zeros() {
                let step = crate::transform::to_isometry(&exp_se3(&(f.velocity * dt)));
                f.transform *= step;
            }
        }
        Ok(())
    }

    fn movable(&self, arg: &str, name: &str) -> Result<usize> {
        match self.index(arg, name)? {
            0 => Err(Error::new(
                arg,
                "the world frame is the fixed root; its transform cannot change",
            )),
            i => Ok(i),
        }
    }

    /// The parent of frame `name` (`None` for the world).
    pub fn parent(&self, name: &str) -> Result<Option<&str>> {
        let i = self.index("name", name)?;
        Ok(self.frames[i].parent.map(|p| self.frames[p].name.as_str()))
    }

    /// `world_T_frame` for frame index `i`: the product of the transforms from the root down.
    pub fn world_transform_of(&self, mut i: usize) -> Isometry3<f64> {
        let mut t = Isometry3::identity();
        while let Some(p) = self.frames[i].parent {
            t = self.frames[i].transform * t;
            i = p;
        }
        t
    }

    /// `world_T_frame` of every frame, in [`FrameTree::frames`] order.
    pub fn world_transforms(&self) -> Vec<Isometry3<f64>> {
        // parents come before children, so one pass suffices
        let mut out: Vec<Isometry3<f64>> = Vec::with_capacity(self.frames.len());
        for f in &self.frames {
            out.push(match f.parent {
                None => Isometry3::identity(),
                Some(p) => out[p] * f.transform,
            });
        }
        out
    }

    /// `to_T_from`: maps coordinates written in frame `from` into frame `to`
    /// (`transform("lidar", "world")` takes lidar readings into the world).
    pub fn transform(&self, from: &str, to: &str) -> Result<Isometry3<f64>> {
        let f = self.index("from", from)?;
        let t = self.index("to", to)?;
        let out = self.world_transform_of(t).inverse() * self.world_transform_of(f);
        // finite inputs can still overflow when huge translations are composed
        if !out
            .translation
            .vector
            .iter()
            .chain(out.rotation.coords.iter())
            .all(|v| v.is_finite())
        {
            return Err(Error::new("from", format!("the transform from {from:?} to {to:?} overflows (translations too large to compose)")));
        }
        Ok(out)
    }

    /// Point `p` written in `from`, re-expressed in `to` (rotation and translation act).
    pub fn transform_point(&self, from: &str, to: &str, p: &Point3<f64>) -> Result<Point3<f64>> {
        let q = self.transform(from, to)? * p;
        finite("p", q.coords.as_slice())?;
        Ok(q)
    }

    /// Free vector `v` (a direction, a velocity) written in `from`, re-expressed in `to`: only the
    /// rotation acts.
    pub fn transform_vector(&self, from: &str, to: &str, v: &Vector3<f64>) -> Result<Vector3<f64>> {
        let w = self.transform(from, to)? * v;
        finite("v", w.as_slice())?;
        Ok(w)
    }
}

/// An error about `arg` if a result overflowed.
fn finite(arg: &str, values: &[f64]) -> Result<()> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Error::new(
            arg,
            "is too large: the re-expressed value overflows",
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::transform::{rot_x4, rot_z4, to_isometry, trans};
    use nalgebra::Matrix4;

    fn iso(m: Matrix4<f64>) -> Isometry3<f64> {
        to_isometry(&m)
    }

    #[test]
    fn transforms_between_branches_equal_explicit_products() {
        let (wa, ab, wc) = (
            trans(1.0, 2.0, 0.0) * rot_z4(0.7),
            trans(0.0, 0.5, 0.2) * rot_x4(-0.4),
            trans(-1.0, 0.0, 3.0) * rot_x4(1.1),
        );
        let mut t = FrameTree::new();
        t.add_frame("a", "world", iso(wa)).unwrap();
        t.add_frame("b", "a", iso(ab)).unwrap();
        t.add_frame("c", "world", iso(wc)).unwrap();
        // c_T_b = (w_T_c)^-1 w_T_a a_T_b
        let want = wc.try_inverse().unwrap() * wa * ab;
        assert!(
            (t.transform("b", "c").unwrap().to_homogeneous() - want)
                .abs()
                .max()
                < 1e-14
        );
        let p = Point3::new(0.3, -0.2, 0.9);
        let wp = want * p.to_homogeneous();
        assert!((t.transform_point("b", "c", &p).unwrap().coords - wp.xyz()).norm() < 1e-14);
        let v = Vector3::new(1.0, 0.0, 0.0);
        assert!(
            (t.transform_vector("b", "c", &v).unwrap() - want.fixed_view::<3, 3>(0, 0) * v).norm()
                < 1e-14
        );
        assert!(
            (t.transform("a", "a").unwrap().to_homogeneous() - Matrix4::identity())
                .abs()
                .max()
                < 1e-15
        );
    }

    #[test]
    fn bad_names_are_refused() {
        let mut t = FrameTree::new();
        t.add_frame("a", "world", Isometry3::identity()).unwrap();
        assert_eq!(
            t.add_frame("a", "world", Isometry3::identity())
                .unwrap_err()
                .arg,
            "name"
        );
        assert!(t
            .add_frame("b", "nowhere", Isometry3::identity())
            .unwrap_err()
            .message
            .contains("frames: world, a"));
        assert!(t.add_frame("", "world", Isometry3::identity()).is_err());
        assert!(t.set_transform("world", Isometry3::identity()).is_err());
        assert_eq!(t.transform("a", "x").unwrap_err().arg, "to");
        assert!(t.advance(f64::NAN).is_err());
    }

    #[test]
    fn overflowing_results_are_errors_not_infinities() {
        let mut t = FrameTree::new();
        t.add_frame("a", "world", iso(rot_z4(0.7))).unwrap();
        let huge = Point3::new(1.7e308, 1.7e308, 1.7e308);
        assert_eq!(t.transform_point("a", "world", &huge).unwrap_err().arg, "p");
        assert_eq!(
            t.transform_vector("a", "world", &huge.coords)
                .unwrap_err()
                .arg,
            "v"
        );
    }

    #[test]
    fn constant_body_twist_integrates_exactly() {
        // forward at 1 m/s while turning at 0.5 rad/s: after t the pose is exp(t xi), also after
        // many small steps
        let mut t = FrameTree::new();
        t.add_frame("car", "world", Isometry3::identity()).unwrap();
        let xi = Vector6::new(1.0, 0.0, 0.0, 0.0, 0.0, 0.5);
        t.set_velocity("car", xi).unwrap();
        for _ in 0..100 {
            t.advance(0.02).unwrap();
        }
        // the circle of radius v / w = 2 about (0, 2): after 2 s the heading is 1 rad
        let p = t
            .transform_point("car", "world", &Point3::origin())
            .unwrap();
        assert!(
            (p.x - 2.0 * 1f64.sin()).abs() < 1e-12
                && (p.y - 2.0 * (1.0 - 1f64.cos())).abs() < 1e-12,
            "{p}"
        );
    }

    #[test]
    fn a_tree_holds_at_most_max_frames() {
        let mut t = FrameTree::new();
        for i in 1..crate::limits::MAX_FRAMES {
            t.add_frame(&format!("f{i}"), WORLD, Isometry3::identity())
                .unwrap();
        }
        let e = t
            .add_frame("one more", WORLD, Isometry3::identity())
            .unwrap_err();
        assert!(e.message.contains("at most 10000"), "{e}");
    }
}
