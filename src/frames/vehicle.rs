//! The lecture's mobile platform: a vehicle base with an arm and sensors on it, as a frame tree.
//! Drive the base and every frame on it follows; move the arm and the wrist camera follows.
//!
//! Frames (parent -> child, `parent_T_child`):
//! - `world -> base`: the vehicle on the ground plane, `Trans(x, y, 0) Rz(heading)`; the base's x
//!   axis points forward, z up.
//! - `base -> imu` (inside the body), `base -> lidar` (on a mast, rear), fixed.
//! - `base -> arm_mount` (on the deck, front), fixed; `arm_mount -> arm_base` is the robot's own
//!   `base`; `arm_base -> link1 -> ... -> linkN` the DH link transforms `A_i(q_i)`;
//!   `linkN -> tool` the robot's `tool`; `tool -> camera` a wrist camera, fixed.

use super::tree::FrameTree;
use crate::chain::Robot;
use crate::error::{check_len, Error, Result};
use crate::transform::{rot_x4, rot_z4, to_isometry, trans};
use nalgebra::Isometry3;

/// A vehicle carrying an arm and sensors; see the module docs for the frames.
#[derive(Debug, Clone)]
pub struct MobileManipulator {
    tree: FrameTree,
    robot: Robot,
    pose: [f64; 3],
    q: Vec<f64>,
}

/// `Trans(x, y, 0) Rz(heading)`.
fn planar_pose(x: f64, y: f64, heading: f64) -> Isometry3<f64> {
    to_isometry(&(trans(x, y, 0.0) * rot_z4(heading)))
}

impl MobileManipulator {
    /// The fixed mounting of the arm on the deck: 0.25 m ahead of the base centre, 0.40 m up.
    pub fn arm_mount() -> Isometry3<f64> {
        to_isometry(&trans(0.25, 0.0, 0.40))
    }

    /// The wrist camera in the tool frame: 5 cm off the tool axis, looking along the tool z.
    pub fn camera_mount() -> Isometry3<f64> {
        to_isometry(&trans(0.0, 0.05, 0.0))
    }

    /// The lidar on its mast: 0.20 m behind the centre, 0.80 m up, x forward.
    pub fn lidar_mount() -> Isometry3<f64> {
        to_isometry(&trans(-0.20, 0.0, 0.80))
    }

    /// The IMU inside the body, mounted upside down (z down), as IMUs often are: one more reason
    /// to re-express its readings rather than use them as they are.
    pub fn imu_mount() -> Isometry3<f64> {
        to_isometry(&(trans(0.0, 0.0, 0.15) * rot_x4(std::f64::consts::PI)))
    }

    /// A vehicle with `robot` on its deck, at the origin with the arm at q = 0.
    pub fn new(robot: Robot) -> MobileManipulator {
        let mut tree = FrameTree::new();
        // the names below are fixed and distinct and each parent is added first: cannot fail
        let mut add = |name: &str, parent: &str, t: Isometry3<f64>| {
            tree.add_frame(name, parent, t)
                .expect("fixed example frames are valid");
        };
        add("base", "world", planar_pose(0.0, 0.0, 0.0));
        add("imu", "base", Self::imu_mount());
        add("lidar", "base", Self::lidar_mount());
        add("arm_mount", "base", Self::arm_mount());
        add("arm_base", "arm_mount", to_isometry(&robot.base));
        let n = robot.dof();
        for i in 0..n {
            let parent = if i == 0 {
                "arm_base".to_string()
            } else {
                format!("link{i}")
            };
            add(
                &format!("link{}", i + 1),
                &parent,
                to_isometry(&robot.link_transform(i, 0.0)),
            );
        }
        add("tool", &format!("link{n}"), to_isometry(&robot.tool));
        add("camera", "tool", Self::camera_mount());
        MobileManipulator {
            tree,
            robot,
            pose: [0.0; 3],
            q: vec![0.0; n],
        }
    }

    /// The example of the page: a UR5 (the `ur5` preset) on the vehicle.
    pub fn example() -> MobileManipulator {
        MobileManipulator::new(
            crate::chain::presets::preset("ur5").expect("the ur5 preset is valid"),
        )
    }

    /// The frame tree (read-only; change it through the methods below).
    pub fn tree(&self) -> &FrameTree {
        &self.tree
    }

    /// The arm.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// `[x, y, heading]` of the base in the world (length units, radians).
    pub fn base_pose(&self) -> [f64; 3] {
        self.pose
    }

    /// The arm's joint vector.
    pub fn joints(&self) -> &[f64] {
        &self.q
    }

    /// Places the base at `(x, y)` with `heading` (radians, about the world z axis).
    pub fn set_base_pose(&mut self, x: f64, y: f64, heading: f64) -> Result<()> {
        for (name, v) in [("x", x), ("y", y), ("heading", heading)] {
            if !v.is_finite() {
                return Err(Error::new(
                    name,
                    format!("is {v} (must be a finite number)"),
                ));
            }
        }
        self.pose = [x, y, heading];
        self.tree.set_transform("base", planar_pose(x, y, heading))
    }

    /// Drives the base like a unicycle (differential drive) for `dt` seconds at forward speed `v`
    /// and turn rate `omega` (radians per second), integrated exactly (an arc of a circle).
    pub fn drive(&mut self, v: f64, omega: f64, dt: f64) -> Result<()> {
        for (name, x) in [("v", v), ("omega", omega), ("dt", dt)] {
            if !x.is_finite() {
                return Err(Error::new(
                    name,
                    format!("is {x} (must be a finite number)"),
                ));
            }
        }
        let [x, y, h] = self.pose;
        let turn = omega * dt;
        // the straight-line limit of the arc, where v / omega would divide by ~0
        let (dx, dy) = if turn.abs() < 1e-9 {
            (v * dt * h.cos(), v * dt * h.sin())
        } else {
            let r = v / omega;
            (
                r * ((h + turn).sin() - h.sin()),
                -r * ((h + turn).cos() - h.cos()),
            )
        };
        let (nx, ny, nh) = (x + dx, y + dy, h + turn);
        if !(nx.is_finite() && ny.is_finite() && nh.is_finite()) {
            return Err(Error::new(
                "v",
                "the motion overflows (speed or time too large)",
            ));
        }
        self.set_base_pose(nx, ny, nh)
    }

    /// Moves the arm to `q` (one number per joint; limits are not enforced here).
    pub fn set_joints(&mut self, q: &[f64]) -> Result<()> {
        check_len("q", q, self.robot.dof())?;
        for (i, &qi) in q.iter().enumerate() {
            self.tree.set_transform(
                &format!("link{}", i + 1),
                to_isometry(&self.robot.link_transform(i, qi)),
            )?;
        }
        self.q = q.to_vec();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Point3, Vector3};

    #[test]
    fn camera_follows_base_and_arm_as_the_explicit_product() {
        let mut m = MobileManipulator::example();
        let q = [0.3, -1.0, 0.8, 0.2, 1.1, -0.5];
        m.set_joints(&q).unwrap();
        m.drive(0.5, 0.2, 3.0).unwrap();
        let [x, y, h] = m.base_pose();
        // world_T_camera = world_T_base base_T_mount fkine(q) tool_T_camera
        let want = trans(x, y, 0.0)
            * rot_z4(h)
            * MobileManipulator::arm_mount().to_homogeneous()
            * m.robot().fkine(&q).unwrap()
            * MobileManipulator::camera_mount().to_homogeneous();
        let got = m
            .tree()
            .transform("camera", "world")
            .unwrap()
            .to_homogeneous();
        assert!((got - want).abs().max() < 1e-12);
        // a lidar return 4 m ahead of the lidar lands 4 m ahead of the mast, in the world
        let p = m
            .tree()
            .transform_point("lidar", "world", &Point3::new(4.0, 0.0, 0.0))
            .unwrap();
        let mast = Vector3::new(x, y, 0.0)
            + nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), h)
                * Vector3::new(-0.2, 0.0, 0.8);
        assert!((p.coords - (mast + 4.0 * Vector3::new(h.cos(), h.sin(), 0.0))).norm() < 1e-12);
        // the upside-down IMU's "up" is the world's down
        let up = m
            .tree()
            .transform_vector("imu", "world", &Vector3::z())
            .unwrap();
        assert!((up + Vector3::z()).norm() < 1e-12);
    }

    #[test]
    fn driving_straight_and_on_an_arc() {
        let mut m = MobileManipulator::example();
        m.drive(2.0, 0.0, 1.5).unwrap();
        assert!((m.base_pose()[0] - 3.0).abs() < 1e-15);
        // a quarter circle of radius 1: v = 1, omega = 1, t = pi/2 ends at (1, 1) heading pi/2
        let mut m = MobileManipulator::example();
        m.drive(1.0, 1.0, std::f64::consts::FRAC_PI_2).unwrap();
        let [x, y, h] = m.base_pose();
        assert!(
            (x - 1.0).abs() < 1e-12
                && (y - 1.0).abs() < 1e-12
                && (h - std::f64::consts::FRAC_PI_2).abs() < 1e-15
        );
        assert!(m.drive(f64::NAN, 0.0, 1.0).is_err());
        assert_eq!(m.set_joints(&[0.0]).unwrap_err().arg, "q");
    }
}
