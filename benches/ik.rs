//! Inverse-kinematics benchmarks, native. `cargo bench --bench ik`.
//! The machine is shared, so times are load-robust: closed form, the fastest of 20 batches of 200
//! calls; numerical, each target solved 3 times (the solver is deterministic) keeping the fastest.
//! A fkine call is timed the same way, as a yardstick for comparing machines.
//! Closed form: all solutions per call (recognition included, and with the solver recognised once).
//! Numerical: Levenberg-Marquardt on random reachable targets within limits (median, mean,
//! success rate, iterations).

use armature::chain::presets::preset;
use armature::chain::{Convention, Robot};
use armature::ik::{ClosedForm, IkOptions};
use nalgebra::Matrix4;
use std::hint::black_box;
use std::time::Instant;

// the integration tests' generator and arms (the same xorshift sequence the benchmark always used)
#[path = "../tests/common/mod.rs"]
mod common;
use common::Rng;

fn stats(mut us: Vec<f64>) -> (f64, f64, f64) {
    us.sort_by(f64::total_cmp);
    let mean = us.iter().sum::<f64>() / us.len() as f64;
    (us[us.len() / 2], mean, us[us.len() * 99 / 100])
}

/// This thread's CPU time in nanoseconds (Linux `/proc/thread-self/schedstat`), which other
/// processes' load does not inflate; `None` elsewhere. Updated at scheduler ticks, so only
/// meaningful over a long run.
fn cpu_ns() -> Option<u64> {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()?
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

/// Microseconds per call of `f` over `items`: the fastest of 20 batches of 200 calls (wall time;
/// the kernel's CPU-time counter advances only at scheduler ticks, too coarse for a batch).
fn fastest_batch<T>(items: &[T], mut f: impl FnMut(&T) -> usize) -> f64 {
    let mut wall = f64::INFINITY;
    let mut sink = 0;
    for b in 0..20 {
        let start = Instant::now();
        for k in 0..200 {
            sink += f(&items[(b * 200 + k) % items.len()]);
        }
        wall = wall.min(start.elapsed().as_secs_f64() * 1e6 / 200.0);
    }
    black_box(sink);
    wall
}

/// The closed form recognised once, then timed on `targets` (microseconds per call, fastest
/// batch), and its mean number of solutions.
fn closed_form_timing(r: &Robot, targets: &[Matrix4<f64>]) -> (f64, f64) {
    timing_of(&ClosedForm::new(r).unwrap(), r, targets)
}

/// [`closed_form_timing`] of a given solver.
fn timing_of(cf: &ClosedForm, r: &Robot, targets: &[Matrix4<f64>]) -> (f64, f64) {
    let count: usize = targets
        .iter()
        .map(|t| cf.solve(r, t, None, None).len())
        .sum();
    let us = fastest_batch(targets, |t| {
        black_box(cf.solve(r, black_box(t), None, None)).len()
    });
    (us, count as f64 / targets.len() as f64)
}

/// [`timing_of`] the general 6R elimination (full build only; the bench then prints no comparison).
#[cfg(feature = "extras")]
fn general_timing(r: &Robot, targets: &[Matrix4<f64>]) -> Option<(f64, f64)> {
    Some(timing_of(&ClosedForm::general_6r(r).ok()?, r, targets))
}

#[cfg(not(feature = "extras"))]
fn general_timing(_: &Robot, _: &[Matrix4<f64>]) -> Option<(f64, f64)> {
    None
}

fn both(wall: f64) -> String {
    format!("{wall:6.2} us")
}

fn main() {
    let mut rng = Rng(0x5eed_0000_1234_5678);
    {
        let r = preset("puma560").unwrap();
        let qs: Vec<Vec<f64>> = (0..2000).map(|_| rng.q(&r)).collect();
        let mut out = [0.0; 16];
        let us = fastest_batch(&qs, |q| {
            r.fkine_into(black_box(q), &mut out);
            black_box(&out);
            1
        });
        println!("yardstick: puma560 fkine_into {} per call", both(us));
    }
    println!("closed form, all solutions (us per call, fastest batch)");
    for name in ["puma560", "puma560_modified", "ur5", "irb140", "stanford"] {
        let r = preset(name).unwrap();
        let targets: Vec<_> = (0..2000).map(|_| r.fkine(&rng.q(&r)).unwrap()).collect();
        let (pre, mean) = closed_form_timing(&r, &targets);
        let full = fastest_batch(&targets, |t| {
            black_box(r.ikine_all(black_box(t), None).unwrap()).len()
        });
        let cf = ClosedForm::new(&r).unwrap();
        let set = fastest_batch(&targets, |t| {
            black_box(cf.solve_set(&r, black_box(t), None, None)).count()
        });
        println!(
            "  {name:18} ikine_all {}   solver recognised once {}   as a SolutionSet {}   mean solutions {:.2}",
            both(full),
            both(pre),
            both(set),
            mean
        );
    }
    println!(
        "general 6R (Raghavan & Roth elimination), all solutions (us per call, fastest batch)"
    );
    for (name, r) in general_arms(&mut rng) {
        let targets: Vec<_> = (0..400).map(|_| r.fkine(&rng.q(&r)).unwrap()).collect();
        let cf = ClosedForm::new(&r).unwrap();
        let (pre, mean) = timing_of(&cf, &r, &targets);
        if cf.is_general() {
            println!("  {name:28} {}   mean solutions {mean:.2}", both(pre));
        } else if let Some((g, g_mean)) = general_timing(&r, &targets) {
            // a family of its own: its closed form, and the general elimination beside it
            println!(
                "  {name:28} {} (its own closed form, mean solutions {mean:.2})   general elimination {} (mean solutions {g_mean:.2})",
                both(pre),
                both(g)
            );
        }
    }
    println!("axes 2-4 parallel, skew wrist: random arms, own closed form vs general elimination");
    for arm in 0..4 {
        let r = common::parallel_skew_arm(
            &mut rng,
            if arm % 2 == 0 {
                Convention::Standard
            } else {
                Convention::Modified
            },
        );
        let targets: Vec<_> = (0..400).map(|_| r.fkine(&rng.q(&r)).unwrap()).collect();
        let (own, mean) = timing_of(&ClosedForm::new(&r).unwrap(), &r, &targets);
        let Some((g, g_mean)) = general_timing(&r, &targets) else {
            continue;
        };
        println!(
            "  random arm {} {}   mean solutions {mean:.2}   general elimination {}   mean solutions {g_mean:.2}",
            arm + 1,
            both(own),
            both(g)
        );
    }
    println!("numerical, Levenberg-Marquardt, random reachable targets within limits (per target: fastest of 3 runs)");
    for name in ["puma560", "ur5", "panda", "irb140", "stanford"] {
        let r = preset(name).unwrap();
        let count = 3000;
        let targets: Vec<_> = (0..count).map(|_| r.fkine(&rng.q(&r)).unwrap()).collect();
        let o = IkOptions::default();
        let mut times = Vec::with_capacity(count);
        let (mut ok, mut iters, mut restarts) = (0, 0, 0);
        let c0 = cpu_ns();
        for t in &targets {
            let mut best = f64::INFINITY;
            let mut rep = None;
            for _ in 0..3 {
                let start = Instant::now();
                rep = Some(black_box(r.ikine(black_box(t), &o).unwrap()));
                best = best.min(start.elapsed().as_secs_f64() * 1e6);
            }
            times.push(best);
            let Some(rep) = rep else { continue };
            // success is recomputed independently of the solver's own flag
            let back = r.fkine(&rep.q).unwrap();
            if rep.success && (back - t).abs().max() < 1e-9 && r.within_limits(&rep.q, 1e-12) {
                ok += 1;
            }
            iters += rep.iterations;
            restarts += rep.restarts;
        }
        // the CPU-time mean includes the fkine check after each solve (one fkine, see the yardstick)
        let cpu_mean = match (c0, cpu_ns()) {
            (Some(a), Some(z)) => format!(
                " (cpu {:6.2} us)",
                (z - a) as f64 / 1e3 / (3 * count) as f64
            ),
            _ => String::new(),
        };
        let (median, mean, p99) = stats(times);
        println!(
            "  {name:10} median {median:6.2} us  mean {mean:6.2} us{cpu_mean}  p99 {p99:7.2} us  success {:.2}%  mean iterations {:.1}  mean restarts {:.2}",
            100.0 * ok as f64 / count as f64,
            iters as f64 / count as f64,
            restarts as f64 / count as f64
        );
    }
}

/// Arms for the general 6R solver: random ones (both conventions) and the special geometry of
/// tests/ik_general.rs.
fn general_arms(rng: &mut Rng) -> Vec<(String, Robot)> {
    let mut arms: Vec<(String, Robot)> = [
        Convention::Standard,
        Convention::Modified,
        Convention::Standard,
    ]
    .into_iter()
    .enumerate()
    .map(|(i, convention)| {
        (
            format!("random arm {} ({convention:?})", i + 1),
            common::random_chain(rng, 6, convention),
        )
    })
    .collect();
    arms.extend(
        common::special_arms()
            .into_iter()
            .map(|r| (r.name.clone(), r)),
    );
    arms
}
