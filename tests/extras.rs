//! Integration tests of the "beyond the serial arm" modules: symbolic forward kinematics, frame
//! trees, Delta and five-bar parallel manipulators, tendon transmissions, workspace sampling.
//! Each compares against an independent computation (numeric fkine, explicit matrix products,
//! the constraint equations themselves), never against the module's own output.

use armature::chain::{Convention, Link, Robot};
use armature::symbolic::{symbolic_fkine, Expr, Factor, Length};
use nalgebra::Matrix4;
use std::f64::consts::FRAC_PI_2;

/// Craig's Puma 560 table exactly as the lecture prints it, read as modified DH (ERRATA 6):
/// rows (a_{i-1}, alpha_{i-1}, d_i): (0,0,0), (0,-pi/2,0), (a2,0,d3), (a3,-pi/2,d4), (0,pi/2,0),
/// (0,-pi/2,0).
fn lecture_puma() -> Robot {
    let (a2, a3, d3, d4) = (0.4318, 0.0203, 0.15005, 0.4318);
    let links = vec![
        Link::revolute(0.0, 0.0, 0.0, 0.0),
        Link::revolute(0.0, -FRAC_PI_2, 0.0, 0.0),
        Link::revolute(a2, 0.0, d3, 0.0),
        Link::revolute(a3, -FRAC_PI_2, d4, 0.0),
        Link::revolute(0.0, FRAC_PI_2, 0.0, 0.0),
        Link::revolute(0.0, -FRAC_PI_2, 0.0, 0.0),
    ];
    Robot::new("Puma 560 (lecture / Craig)", Convention::Modified, links, Matrix4::identity(), Matrix4::identity()).unwrap()
}

fn random_q(seed: u64, n: usize) -> Vec<f64> {
    // splitmix64: reproducible without a crate
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0x1234_5678;
    (0..n)
        .map(|_| {
            s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = s;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            ((z >> 11) as f64 / (1u64 << 53) as f64) * 2.0 * std::f64::consts::PI - std::f64::consts::PI
        })
        .collect()
}

/// Craig's closed-form 0T6 for the Puma 560 (Introduction to Robotics, 3rd ed., eq. 3.14), typed
/// in by hand. Lengths in the modified-DH naming: a_2, a_3 (table rows 3 and 4), d_3, d_4.
fn craig_puma_0t6() -> [[Expr; 4]; 4] {
    let c = |j: &[u8]| Expr::c(j);
    let s = |j: &[u8]| Expr::s(j);
    let a = |label: u8| Expr::factor(Factor::Param { kind: Length::A, label, link: label });
    let d = |label: u8| Expr::factor(Factor::Param { kind: Length::D, label, link: label - 1 });
    let m = |xs: &[&Expr]| xs.iter().fold(Expr::constant(1.0), |acc, x| acc.mul(x));
    let (c1, s1, c23, s23) = (c(&[1]), s(&[1]), c(&[2, 3]), s(&[2, 3]));
    let (c2, s2, c4, s4, c5, s5, c6, s6) = (c(&[2]), s(&[2]), c(&[4]), s(&[4]), c(&[5]), s(&[5]), c(&[6]), s(&[6]));
    // n: c4c5c6 - s4s6 and s4c5c6 + c4s6 recur
    let u = m(&[&c4, &c5, &c6]).sub(&m(&[&s4, &s6]));
    let v = m(&[&s4, &c5, &c6]).add(&m(&[&c4, &s6]));
    let inner_n = m(&[&c23, &u]).sub(&m(&[&s23, &s5, &c6]));
    let nx = m(&[&c1, &inner_n]).add(&m(&[&s1, &v]));
    let ny = m(&[&s1, &inner_n]).sub(&m(&[&c1, &v]));
    let nz = m(&[&s23, &u]).scale(-1.0).sub(&m(&[&c23, &s5, &c6]));
    // s: -c4c5s6 - s4c6 and c4c6 - s4c5s6
    let w = m(&[&c4, &c5, &s6]).scale(-1.0).sub(&m(&[&s4, &c6]));
    let x = m(&[&c4, &c6]).sub(&m(&[&s4, &c5, &s6]));
    let inner_s = m(&[&c23, &w]).add(&m(&[&s23, &s5, &s6]));
    let sx = m(&[&c1, &inner_s]).add(&m(&[&s1, &x]));
    let sy = m(&[&s1, &inner_s]).sub(&m(&[&c1, &x]));
    let sz = m(&[&s23, &w]).scale(-1.0).add(&m(&[&c23, &s5, &s6]));
    // a
    let y = m(&[&c23, &c4, &s5]).add(&m(&[&s23, &c5]));
    let ax = m(&[&c1, &y]).scale(-1.0).sub(&m(&[&s1, &s4, &s5]));
    let ay = m(&[&s1, &y]).scale(-1.0).add(&m(&[&c1, &s4, &s5]));
    let az = m(&[&s23, &c4, &s5]).sub(&m(&[&c23, &c5]));
    // p: c1(a2c2 + a3c23 - d4s23) - d3s1, ...
    let r = m(&[&a(2), &c2]).add(&m(&[&a(3), &c23])).sub(&m(&[&d(4), &s23]));
    let px = m(&[&c1, &r]).sub(&m(&[&d(3), &s1]));
    let py = m(&[&s1, &r]).add(&m(&[&d(3), &c1]));
    let pz = m(&[&a(3), &s23]).scale(-1.0).sub(&m(&[&a(2), &s2])).sub(&m(&[&d(4), &c23]));
    let (z, one) = (Expr::zero(), Expr::constant(1.0));
    [[nx, sx, ax, px], [ny, sy, ay, py], [nz, sz, az, pz], [z.clone(), z.clone(), z, one]]
}

#[test]
fn craig_puma_expressions_themselves_match_numeric_fkine() {
    // Guards the hand transcription above: evaluated at random q it must be fkine.
    let robot = lecture_puma();
    let want = craig_puma_0t6();
    let fk = symbolic_fkine(&robot);
    for seed in 0..25 {
        let q = random_q(seed, 6);
        let numeric = robot.fkine(&q).unwrap();
        let craig = fk.evaluate(&want, &q).unwrap();
        assert!((craig - numeric).abs().max() < 1e-12, "seed {seed}: {craig} vs {numeric}");
    }
}

#[test]
fn symbolic_puma_matches_craig_term_by_term() {
    let fk = symbolic_fkine(&lecture_puma());
    let want = craig_puma_0t6();
    let names = [["n_x", "s_x", "a_x", "p_x"], ["n_y", "s_y", "a_y", "p_y"], ["n_z", "s_z", "a_z", "p_z"], ["0", "0", "0", "1"]];
    for r in 0..4 {
        for c in 0..4 {
            assert_eq!(
                fk.total[r][c],
                want[r][c],
                "{}: got {} want {}",
                names[r][c],
                armature::symbolic::latex(&fk.total[r][c]),
                armature::symbolic::latex(&want[r][c])
            );
        }
    }
    // and the terms read as Craig writes them
    assert_eq!(armature::symbolic::latex(&fk.total[2][3]), "-a_{2} s_{2} - a_{3} s_{23} - d_{4} c_{23}");
}

#[test]
fn symbolic_puma_evaluates_to_numeric_fkine_at_random_q() {
    let robot = lecture_puma();
    let fk = symbolic_fkine(&robot);
    for seed in 100..150 {
        let q = random_q(seed, 6);
        let sym = fk.evaluate(&fk.total, &q).unwrap();
        assert!((sym - robot.fkine(&q).unwrap()).abs().max() < 1e-12, "seed {seed}");
    }
}

#[test]
fn symbolic_link_matrices_of_the_lecture_puma_have_the_table_structure() {
    // 1A2 of the table: Rx(-pi/2) Rz(theta_2): row 2 is [0, 0, 1, 0] (the lecture's printed 1A2
    // has a 1 in row 3 that belongs to row 2: ERRATA 6).
    let fk = symbolic_fkine(&lecture_puma());
    let a2 = &fk.links[1];
    let txt: Vec<String> = a2[1].iter().map(armature::symbolic::latex).collect();
    assert_eq!(txt, ["0", "0", "1", "0"]);
    let txt: Vec<String> = a2[2].iter().map(armature::symbolic::latex).collect();
    assert_eq!(txt, ["-s_{2}", "-c_{2}", "0", "0"]);
    // 3A4 carries a_3 and d_4
    assert_eq!(armature::symbolic::latex(&fk.links[3][0][3]), "a_{3}");
    assert_eq!(armature::symbolic::latex(&fk.links[3][1][3]), "d_{4}");
}
