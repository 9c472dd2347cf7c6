//! Armature's closed-form inverse kinematics side by side with rs-opw-kinematics and ik-geo, on
//! the same arms and the same targets (`scripts/bench-peers.sh`, or `cargo run --release` in
//! bench/peers).
//!
//! Each arm is given once, as the product of exponentials that ik-geo takes (joint axes `h_i` and
//! the offsets `p_i` between them at q = 0). From it come Armature's robot (a URDF chain with those
//! joints, so the same q means the same pose in all three), ik-geo's kinematics, and for arms with a
//! parallel base and a spherical wrist rs-opw-kinematics' OPW parameters (joint offsets 0, no sign
//! corrections), plus the same arm as a standard DH table, which Armature solves faster than a URDF
//! chain. Before timing anything the bench checks that all the models agree on forward kinematics.
//!
//! Then, on 2000 random targets per arm (q uniform in [-pi, pi]^6):
//! - every solution each library returns is checked independently by Armature's forward
//!   kinematics (position and rotation to 1e-9), and matched against Armature's solutions (the
//!   same angles up to whole turns);
//! - each library is timed on all the targets, fastest of 7 rounds, per target and all solutions:
//!   Armature's `ClosedForm::solve_set` (verified by forward kinematics, labelled, turned into the
//!   joint limits) and `solve` (owned solutions), rs-opw-kinematics' `inverse` (which checks its
//!   candidates by its own forward kinematics at 1e-6 rad), and ik-geo's `ik` without a check and
//!   with the same 1e-9 forward-kinematics check as ours after it.

use armature::chain::{Convention, Link, Robot};
use armature::ik::ClosedForm;
use ik_geo::inverse_kinematics::auxiliary::Kinematics;
use ik_geo::nalgebra as na32;
use ik_geo::robot::{IKSolver, Robot as GeoRobot};
use nalgebra::Matrix4;
use rs_opw_kinematics::glam::{DMat3, DQuat, DVec3};
use rs_opw_kinematics::kinematic_traits::Kinematics as _;
use rs_opw_kinematics::kinematics_impl::OPWKinematics;
use rs_opw_kinematics::parameters::opw_kinematics::Parameters;
use rs_opw_kinematics::pose::Pose;
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::hint::black_box;
use std::time::Instant;

const TARGETS: usize = 2000;
const ROUNDS: usize = 7;
/// The forward-kinematics check every returned solution must pass (metres, radians).
const TOLERANCE: f64 = 1e-9;

/// xorshift64: the same targets on every run.
struct Rng(u64);

impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// An arm as a product of exponentials: axes `h` and offsets `p` (p[0] from the base to axis 1,
/// p[6] from axis 6 to the tool), all at q = 0 and in the base frame; the tool's rotation at q = 0
/// is the identity.
struct Poe {
    h: [[f64; 3]; 6],
    p: [[f64; 3]; 7],
}

/// An arm of the bench, with the models each library solves.
struct Arm {
    name: &'static str,
    /// Armature's robot from the product of exponentials (a URDF chain).
    urdf: Robot,
    /// The same arm as a DH table, where there is one (the OPW arms).
    dh: Option<Robot>,
    opw: Option<OPWKinematics>,
    geo: GeoRobot,
    geo_kin: Kinematics<6, 7>,
}

/// The URDF chain of a product of exponentials: each joint at its offset from the last, its axis
/// the `h` given, no rotation between the joint frames.
fn urdf_of(name: &str, poe: &Poe) -> Robot {
    let v = |x: &[f64; 3]| format!("{:e} {:e} {:e}", x[0], x[1], x[2]);
    let mut text = format!("<robot name=\"{name}\"><link name=\"l0\"/>");
    for i in 0..6 {
        text += &format!(
            "<link name=\"l{}\"/><joint name=\"j{}\" type=\"continuous\"><parent link=\"l{i}\"/>\
             <child link=\"l{}\"/><origin xyz=\"{}\"/><axis xyz=\"{}\"/></joint>",
            i + 1,
            i + 1,
            i + 1,
            v(&poe.p[i]),
            v(&poe.h[i])
        );
    }
    text += &format!(
        "<link name=\"tool\"/><joint name=\"flange\" type=\"fixed\"><parent link=\"l6\"/>\
         <child link=\"tool\"/><origin xyz=\"{}\"/></joint></robot>",
        v(&poe.p[6])
    );
    armature::urdf::robot_from_urdf(&text, None, None).expect("the bench's URDF")
}

fn geo_kinematics(poe: &Poe) -> Kinematics<6, 7> {
    let mut k = Kinematics::<6, 7>::new();
    for i in 0..6 {
        k.h.set_column(i, &na32::Vector3::from(poe.h[i]));
    }
    for i in 0..7 {
        k.p.set_column(i, &na32::Vector3::from(poe.p[i]));
    }
    k
}

/// An OPW arm (rs-opw-kinematics' parameters, without its joint offsets and sign corrections) as a
/// product of exponentials: at q = 0 the arm points up, axis 1 along z, axes 2, 3 and 5 along y,
/// axes 4 and 6 along z (rs-opw-kinematics' `forward`).
fn opw_arm(name: &'static str, model: Parameters) -> Arm {
    let p = Parameters {
        offsets: [0.0; 6],
        sign_corrections: [1; 6],
        ..model
    };
    let (y, z) = ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
    let poe = Poe {
        h: [z, y, y, z, y, z],
        p: [
            [0.0, 0.0, p.c1],
            [p.a1, p.b, 0.0],
            [0.0, 0.0, p.c2],
            [p.a2, 0.0, p.c3],
            [0.0; 3],
            [0.0; 3],
            [0.0, 0.0, p.c4],
        ],
    };
    // standard DH rows [a, alpha, d, theta offset] of the same arm: the frames' z axes along the
    // joint axes, theta offsets making q = 0 the upright pose
    let dh = [
        [p.a1, -FRAC_PI_2, p.c1, 0.0],
        [p.c2, 0.0, p.b, -FRAC_PI_2],
        [p.a2, FRAC_PI_2, 0.0, FRAC_PI_2],
        [0.0, -FRAC_PI_2, p.c3, 0.0],
        [0.0, FRAC_PI_2, 0.0, 0.0],
        [0.0, 0.0, p.c4, 0.0],
    ];
    let links = dh
        .iter()
        .map(|&[a, alpha, d, theta]| Link::revolute(a, alpha, d, theta))
        .collect();
    let dh = Robot::new(
        name,
        Convention::Standard,
        links,
        Matrix4::identity(),
        Matrix4::identity(),
    )
    .expect("the bench's DH table");
    let geo_kin = geo_kinematics(&poe);
    Arm {
        name,
        urdf: urdf_of(name, &poe),
        dh: Some(dh),
        opw: Some(OPWKinematics::new(p)),
        geo: GeoRobot::spherical_two_parallel(geo_kinematics(&poe)),
        geo_kin,
    }
}

/// ik-geo's own UR5 (axes 2, 3 and 4 parallel), which rs-opw-kinematics does not cover.
fn ur5_arm() -> Arm {
    let k = ik_geo::inverse_kinematics::hardcoded::setups::Ur5::get_kin();
    let mut poe = Poe {
        h: [[0.0; 3]; 6],
        p: [[0.0; 3]; 7],
    };
    for i in 0..6 {
        poe.h[i] = [k.h[(0, i)], k.h[(1, i)], k.h[(2, i)]];
    }
    for i in 0..7 {
        poe.p[i] = [k.p[(0, i)], k.p[(1, i)], k.p[(2, i)]];
    }
    Arm {
        name: "UR5 (ik-geo's)",
        urdf: urdf_of("ur5", &poe),
        dh: None,
        opw: None,
        geo: ik_geo::robot::ur5(),
        geo_kin: k,
    }
}

fn to_pose(t: &Matrix4<f64>) -> Pose {
    let r = DMat3::from_cols_array(&[
        t[(0, 0)],
        t[(1, 0)],
        t[(2, 0)],
        t[(0, 1)],
        t[(1, 1)],
        t[(2, 1)],
        t[(0, 2)],
        t[(1, 2)],
        t[(2, 2)],
    ]);
    Pose::from_parts(
        DVec3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]),
        DQuat::from_mat3(&r),
    )
}

fn pose_of_opw(p: &Pose) -> Matrix4<f64> {
    let r = DMat3::from_quat(p.rotation).to_cols_array();
    let t = p.translation;
    Matrix4::new(
        r[0], r[3], r[6], t.x, r[1], r[4], r[7], t.y, r[2], r[5], r[8], t.z, 0.0, 0.0, 0.0, 1.0,
    )
}

fn pose_of_geo(k: &Kinematics<6, 7>, q: &[f64]) -> Matrix4<f64> {
    let (r, p) = k.forward_kinematics(&na32::Vector6::from_column_slice(q));
    Matrix4::new(
        r[(0, 0)],
        r[(0, 1)],
        r[(0, 2)],
        p[0],
        r[(1, 0)],
        r[(1, 1)],
        r[(1, 2)],
        p[1],
        r[(2, 0)],
        r[(2, 1)],
        r[(2, 2)],
        p[2],
        0.0,
        0.0,
        0.0,
        1.0,
    )
}

fn geo_target(t: &Matrix4<f64>) -> (na32::Matrix3<f64>, na32::Vector3<f64>) {
    (
        na32::Matrix3::from_fn(|i, j| t[(i, j)]),
        na32::Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]),
    )
}

/// The largest entry of `a - b` (rotation entries and position: both about 1 for these arms).
fn pose_difference(a: &Matrix4<f64>, b: &Matrix4<f64>) -> f64 {
    (a - b).abs().max()
}

/// Whether q reaches T by Armature's forward kinematics: the position within `TOLERANCE` and the
/// rotation matrix's entries within `TOLERANCE` (its angle error is at most about that).
fn reaches(robot: &Robot, q: &[f64], t: &Matrix4<f64>) -> bool {
    let mut f = [0.0; 16];
    robot.fkine_into(q, &mut f);
    let p =
        ((f[12] - t[(0, 3)]).powi(2) + (f[13] - t[(1, 3)]).powi(2) + (f[14] - t[(2, 3)]).powi(2))
            .sqrt();
    let r = (0..3)
        .flat_map(|j| (0..3).map(move |i| (i, j)))
        .fold(0.0_f64, |m, (i, j)| m.max((f[4 * j + i] - t[(i, j)]).abs()));
    p <= TOLERANCE && r <= TOLERANCE
}

fn same_angles(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| {
        let d = (x - y).rem_euclid(TAU);
        d.min(TAU - d) < 1e-7
    })
}

/// A library's call on one target: the number of solutions it returns.
type Solve<'a> = Box<dyn FnMut(&Matrix4<f64>) -> usize + 'a>;

/// Microseconds per target of each of `solvers` over all the targets, fastest of `ROUNDS` rounds;
/// in each round every solver runs once over the targets, in turn (so a slower spell of the
/// machine falls on all of them).
fn times_per_target(targets: &[Matrix4<f64>], solvers: &mut [Solve]) -> Vec<f64> {
    let mut best = vec![f64::INFINITY; solvers.len()];
    let mut sink = 0;
    for _ in 0..ROUNDS {
        for (f, b) in solvers.iter_mut().zip(&mut best) {
            let t0 = Instant::now();
            for t in targets {
                sink += f(black_box(t));
            }
            *b = b.min(t0.elapsed().as_secs_f64() * 1e6 / targets.len() as f64);
        }
    }
    black_box(sink);
    best
}

/// How the solutions of one library compare with Armature's on the targets.
#[derive(Default)]
struct Agreement {
    returned: usize,
    reaching: usize,
    among_ours: usize,
}

impl Agreement {
    fn line(&self, who: &str, ours: usize) -> String {
        format!(
            "{who}: {} solutions, {} reach T to 1e-9 by Armature's FK, {} of those among Armature's {}",
            self.returned, self.reaching, self.among_ours, ours
        )
    }
}

fn main() {
    let arms = vec![
        opw_arm("ABB IRB 2400/10", Parameters::irb2400_10()),
        opw_arm("KUKA KR 6 R700 sixx", Parameters::kuka_kr6_r700_sixx()),
        opw_arm("Staubli TX40", Parameters::staubli_tx40()),
        opw_arm("Fanuc R-2000iB/200R", Parameters::fanuc_r2000ib_200r()),
        ur5_arm(),
    ];
    let mut rng = Rng(0x2545_F491_4F6C_DD1D);
    println!("| arm | Armature `solve_set` | Armature `solve` | rs-opw-kinematics `inverse` | ik-geo `ik`, unchecked | ik-geo + FK check | mean solutions (Armature, rs-opw, ik-geo exact) |");
    println!("|---|---:|---:|---:|---:|---:|---|");
    let mut notes = Vec::new();
    for arm in &arms {
        let random_q = |rng: &mut Rng| -> Vec<f64> {
            (0..6).map(|_| (2.0 * rng.uniform() - 1.0) * PI).collect()
        };
        // the models agree on forward kinematics
        let mut worst = 0.0_f64;
        for _ in 0..200 {
            let q = random_q(&mut rng);
            let t = arm.urdf.fkine(&q).unwrap();
            if let Some(dh) = &arm.dh {
                worst = worst.max(pose_difference(&t, &dh.fkine(&q).unwrap()));
            }
            if let Some(opw) = &arm.opw {
                let qa: [f64; 6] = q.clone().try_into().unwrap();
                worst = worst.max(pose_difference(&t, &pose_of_opw(&opw.forward(&qa))));
            }
            worst = worst.max(pose_difference(&t, &pose_of_geo(&arm.geo_kin, &q)));
        }
        assert!(
            worst < 1e-12,
            "{}: the models disagree by {worst:e}",
            arm.name
        );

        let qs: Vec<Vec<f64>> = (0..TARGETS).map(|_| random_q(&mut rng)).collect();
        let targets: Vec<Matrix4<f64>> = qs.iter().map(|q| arm.urdf.fkine(q).unwrap()).collect();
        let ours = ClosedForm::new(&arm.urdf).expect("a closed form");
        assert!(
            !ours.is_general(),
            "{}: recognised only as a general 6R arm",
            arm.name
        );
        let fast = arm.dh.as_ref().unwrap_or(&arm.urdf);
        let fast_cf = ClosedForm::new(fast).unwrap();

        // the solutions, checked independently and against each other
        let (mut our_count, mut generating_found) = (0, 0);
        let (mut opw, mut geo) = (Agreement::default(), Agreement::default());
        for (q, t) in qs.iter().zip(&targets) {
            let set = ours.solve_set(&arm.urdf, t, None, None);
            let mine: Vec<&[f64]> = (0..set.count()).map(|i| set.q(i)).collect();
            our_count += mine.len();
            assert!(mine.iter().all(|s| reaches(&arm.urdf, s, t)));
            generating_found += mine.iter().any(|s| same_angles(s, q)) as usize;
            let tally = |a: &mut Agreement, s: &[f64]| {
                a.returned += 1;
                if reaches(&arm.urdf, s, t) {
                    a.reaching += 1;
                    a.among_ours += mine.iter().any(|m| same_angles(m, s)) as usize;
                }
            };
            if let Some(k) = &arm.opw {
                for s in k.inverse(&to_pose(t)) {
                    tally(&mut opw, &s);
                }
            }
            let (r, p) = geo_target(t);
            for (s, least_squares) in arm.geo.ik(r, p) {
                if !least_squares {
                    tally(&mut geo, s.as_slice());
                }
            }
        }

        // the timings
        let mut solvers: Vec<Solve> = vec![
            Box::new(|t| fast_cf.solve_set(fast, t, None, None).count()),
            Box::new(|t| fast_cf.solve(fast, t, None, None).len()),
            Box::new(|t| {
                let (r, p) = geo_target(t);
                arm.geo.ik(r, p).len()
            }),
            Box::new(|t| {
                let (r, p) = geo_target(t);
                arm.geo
                    .ik(r, p)
                    .iter()
                    .filter(|(s, ls)| !ls && reaches(&arm.urdf, s.as_slice(), t))
                    .count()
            }),
        ];
        if let Some(k) = &arm.opw {
            solvers.push(Box::new(move |t| k.inverse(&to_pose(t)).len()));
        }
        let times = times_per_target(&targets, &mut solvers);
        let (t_set, t_owned, t_geo, t_geo_checked) = (times[0], times[1], times[2], times[3]);
        let t_opw = times.get(4).copied();
        let n = TARGETS as f64;
        let ratio = |x: f64| format!("{x:.2} us ({:.2}x)", x / t_set);
        println!(
            "| {} | {:.2} us | {} | {} | {} | {} | {:.2}, {}, {:.2} |",
            arm.name,
            t_set,
            ratio(t_owned),
            t_opw.map_or("(not an OPW arm)".into(), ratio),
            ratio(t_geo),
            ratio(t_geo_checked),
            our_count as f64 / n,
            arm.opw
                .as_ref()
                .map_or("-".into(), |_| format!("{:.2}", opw.returned as f64 / n)),
            geo.reaching as f64 / n,
        );
        notes.push(format!(
            "{} ({}): the generating q among Armature's solutions on {generating_found} of {TARGETS} targets; {}; {}",
            arm.name,
            if arm.dh.is_some() { "timed on its DH table" } else { "timed on its URDF chain" },
            if arm.opw.is_some() { opw.line("rs-opw-kinematics", our_count) } else { "rs-opw-kinematics: -".into() },
            geo.line("ik-geo (exact ones)", our_count),
        ));
    }
    println!();
    for n in notes {
        println!("- {n}");
    }
}
