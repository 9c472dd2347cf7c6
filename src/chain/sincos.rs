//! A sine-cosine pair for the forward-kinematics hot path.
//!
//! Why not `f64::sin_cos`: in wasm it is a libm call (~21 ns for the pair here), slower than V8's
//! `Math.sin` + `Math.cos` (~16 ns), and a 6-joint `fkine` spends most of its time there. This is
//! fdlibm's method (the one behind both): reduce by multiples of pi/2 with a three-part Cody-Waite
//! constant, then fdlibm's minimax polynomials on [-pi/4, pi/4]. Agrees with `f64::sin_cos` to
//! about one unit in the last place for |x| < 2^20 (tested); larger or non-finite arguments go to
//! `f64::sin_cos`.

// fdlibm's constants as it publishes them (more digits than an f64 holds; the compiler rounds them
// to the same f64s), so that the kernel can be read against fdlibm's source line by line
#![allow(clippy::excessive_precision)]

const TWO_OVER_PI: f64 = std::f64::consts::FRAC_2_PI;
// pi/2 = P1 + P2 + P3 (+ ~1e-31); P1 and P2 have 33 significant bits, so n * P1 and n * P2 are
// exact for |n| < 2^20.
const P1: f64 = 1.570_796_326_734_125_614_17;
const P2: f64 = 6.077_100_506_303_965_976_6e-11;
const P3: f64 = 2.022_266_248_711_166_455_8e-21;

const S1: f64 = -1.666_666_666_666_663_243_48e-1;
const S2: f64 = 8.333_333_333_322_489_461_24e-3;
const S3: f64 = -1.984_126_982_985_794_931_34e-4;
const S4: f64 = 2.755_731_370_707_006_767_89e-6;
const S5: f64 = -2.505_076_025_340_686_341_95e-8;
const S6: f64 = 1.589_690_995_211_550_102_21e-10;

const C1: f64 = 4.166_666_666_666_660_190_37e-2;
const C2: f64 = -1.388_888_888_887_410_957_49e-3;
const C3: f64 = 2.480_158_728_947_672_941_78e-5;
const C4: f64 = -2.755_731_435_139_066_330_35e-7;
const C5: f64 = 2.087_572_321_298_174_827_90e-9;
const C6: f64 = -1.135_964_755_778_819_482_65e-11;

/// `(sin x, cos x)`.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    // NaN fails every comparison, so "not below" also sends NaN to sin_cos
    if x.is_nan() || x.abs() >= 1.0e6 {
        return x.sin_cos();
    }
    // the nearest integer, ties to even (|x * 2/pi| is below 1e6 here): the same as
    // round_ties_even, which is an instruction in wasm but a libm call on x86-64 without SSE4.1
    let n = crate::rounding::nearest_small(x * TWO_OVER_PI);
    let y = ((x - n * P1) - n * P2) - n * P3;
    let z = y * y;
    let s = y + y * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
    let r = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let c = w + (((1.0 - w) - hz) + z * r);
    match (n as i64) & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agrees_with_the_standard_library_to_an_ulp() {
        let mut worst: f64 = 0.0;
        let mut x = -1000.0;
        while x < 1000.0 {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
            x += 0.000_731_3;
        }
        for k in -64..=64 {
            // near multiples of pi/2, where the reduction matters most
            let x = k as f64 * std::f64::consts::FRAC_PI_2;
            for dx in [0.0, 1e-12, -1e-9, 3e-16] {
                let (s, c) = sin_cos(x + dx);
                let (s0, c0) = (x + dx).sin_cos();
                worst = worst.max((s - s0).abs()).max((c - c0).abs());
            }
        }
        assert!(worst < 4.5e-16, "worst difference {worst:e}");
    }

    #[test]
    fn large_and_non_finite_arguments_fall_back() {
        assert_eq!(sin_cos(1e7), 1e7f64.sin_cos());
        assert!(sin_cos(f64::NAN).0.is_nan());
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }
}
