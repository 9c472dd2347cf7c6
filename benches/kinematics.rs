//! Native benchmark of forward kinematics and the Jacobian (Puma 560, Panda).
//! `cargo bench --bench kinematics`; prints the median of 7 rounds in ns per call.

use armature::chain::presets::preset;
use std::hint::black_box;
use std::time::Instant;

fn median_ns(reps: usize, mut f: impl FnMut()) -> f64 {
    for _ in 0..reps / 8 {
        f();
    }
    let mut rounds: Vec<f64> = (0..7)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..reps {
                f();
            }
            t.elapsed().as_nanos() as f64 / reps as f64
        })
        .collect();
    rounds.sort_by(|a, b| a.partial_cmp(b).unwrap());
    rounds[3]
}

fn main() {
    println!("| robot | call | ns per call |");
    println!("|---|---|---:|");
    for name in ["puma560", "panda"] {
        let r = preset(name).unwrap();
        let n = r.dof();
        let qs: Vec<Vec<f64>> = (0..1000)
            .map(|k| {
                (0..n)
                    .map(|i| ((k * 7 + i * 3) as f64 * 0.37).sin() * 2.0)
                    .collect()
            })
            .collect();
        let mut out = [0.0; 16];
        let mut jac = vec![0.0; 6 * n];
        // cycle through 1000 configurations so that no result can be hoisted out of the loop
        let mut next = {
            let mut k = 0;
            move || {
                k = (k + 1) % 1000;
                k
            }
        };
        let t_fk = median_ns(200_000, || {
            r.fkine_into(black_box(&qs[next()]), &mut out);
            black_box(&out);
        });
        let t_fk_checked = median_ns(200_000, || {
            black_box(r.fkine(black_box(&qs[next()])).unwrap());
        });
        let t_jac = median_ns(200_000, || {
            r.fkine_jacob0_into(black_box(&qs[next()]), &mut out, &mut jac);
            black_box(&jac);
        });
        let t_manip = median_ns(50_000, || {
            black_box(r.manipulability(black_box(&qs[next()])).unwrap());
        });
        println!("| {name} | fkine_into (allocation-free kernel) | {t_fk:.0} |");
        println!("| {name} | fkine (checked, returns Matrix4) | {t_fk_checked:.0} |");
        println!("| {name} | fkine_jacob0_into (pose + 6xn Jacobian) | {t_jac:.0} |");
        println!("| {name} | manipulability | {t_manip:.0} |");
    }
    urdf_chains(&mut next_q());
}

fn next_q() -> impl FnMut(usize) -> Vec<f64> {
    let mut k = 0usize;
    move |n| {
        k += 1;
        (0..n)
            .map(|i| ((k * 7 + i * 3) as f64 * 0.37).sin() * 2.0)
            .collect()
    }
}

/// fkine of the URDF robots' chains (tests/data/urdf.json) against their own derived DH tables:
/// the same arm, the same q.
fn urdf_chains(q_of: &mut impl FnMut(usize) -> Vec<f64>) {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/urdf.json"))
            .expect("tests/data/urdf.json");
    let data: serde_json::Value = serde_json::from_str(&text).unwrap();
    for r in data["robots"].as_array().unwrap() {
        let urdf = armature::urdf::robot_from_urdf(
            r["urdf"].as_str().unwrap(),
            r["base"].as_str(),
            r["tip"].as_str(),
        )
        .unwrap();
        let dh = urdf
            .dh_description(armature::chain::Convention::Standard)
            .unwrap();
        let n = urdf.dof();
        let qs: Vec<Vec<f64>> = (0..1000).map(|_| q_of(n)).collect();
        let mut out = [0.0; 16];
        let mut k = 0;
        let mut time = |robot: &armature::chain::Robot| {
            median_ns(200_000, || {
                k = (k + 1) % 1000;
                robot.fkine_into(black_box(&qs[k]), &mut out);
                black_box(&out);
            })
        };
        let (t_urdf, t_dh) = (time(&urdf), time(&dh));
        let name = r["name"].as_str().unwrap();
        println!(
            "| {name} (URDF) | fkine_into of the URDF chain / of its derived DH table | {t_urdf:.0} / {t_dh:.0} ({:.2}x) |",
            t_urdf / t_dh
        );
        let t_parse = median_ns(2_000, || {
            black_box(
                armature::urdf::robot_from_urdf(
                    r["urdf"].as_str().unwrap(),
                    r["base"].as_str(),
                    r["tip"].as_str(),
                )
                .unwrap(),
            );
        });
        let t_derive = median_ns(20_000, || {
            black_box(
                urdf.dh_description(armature::chain::Convention::Modified)
                    .unwrap(),
            );
        });
        println!(
            "| {name} (URDF) | robot_from_urdf / dh_description | {t_parse:.0} / {t_derive:.0} |"
        );
    }
}
