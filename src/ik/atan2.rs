//! `atan2` for the closed forms' hot path.
//!
//! Why not `f64::atan2`: on x86-64 it is glibc's correctly rounded version (~120 instructions a
//! call here, an eighth of a spherical-wrist solve, which takes ~27 of them). This is fdlibm's
//! `atan` (the method behind musl and Rust's libm, which wasm uses): the ratio of the smaller to
//! the larger of |y| and |x|, in [0, 1], is reduced to |t| < 7/16 by `atan(1/2)` or `atan(1)`
//! (each held as a high and a low part), then fdlibm's degree-22 odd minimax polynomial. The
//! octant is restored with `pi/2` and `pi` in two parts each. Agrees with `f64::atan2` to two
//! units in the last place (tested); zeros, infinities and NaN go to `f64::atan2`. The lean
//! package (without "extras") uses `f64::atan2` throughout: in wasm that is Rust's libm, the same
//! method, and a second copy would not fit its size budget.

// fdlibm's constants as it publishes them (more digits than an f64 holds; the compiler rounds them
// to the same f64s), so that the kernel can be read against fdlibm's s_atan.c line by line
#![allow(clippy::excessive_precision)]

// the high parts of atan(1), pi/2 and pi are the f64s nearest them (std's constants); the low
// parts hold the remainders
const ATAN_HALF_HI: f64 = 4.636_476_090_008_060_935_15e-1;
const ATAN_HALF_LO: f64 = 2.269_877_745_296_168_709_24e-17;
const ATAN_ONE_HI: f64 = std::f64::consts::FRAC_PI_4;
const ATAN_ONE_LO: f64 = 3.061_616_997_868_383_017_93e-17;
const PI_2_HI: f64 = std::f64::consts::FRAC_PI_2;
const PI_2_LO: f64 = 6.123_233_995_736_766_035_87e-17;
const PI_HI: f64 = std::f64::consts::PI;
const PI_LO: f64 = 1.224_646_799_147_353_207_17e-16;

const AT: [f64; 11] = [
    3.333_333_333_333_293_180_27e-1,
    -1.999_999_999_987_648_324_76e-1,
    1.428_571_427_250_346_637_11e-1,
    -1.111_111_040_546_235_578_80e-1,
    9.090_887_133_436_506_561_96e-2,
    -7.691_876_205_044_829_994_95e-2,
    6.661_073_137_387_531_206_69e-2,
    -5.833_570_133_790_573_486_45e-2,
    4.976_877_994_615_932_360_17e-2,
    -3.653_157_274_421_691_552_70e-2,
    1.628_582_011_536_578_236_23e-2,
];

/// `atan(t)` for `0 <= t <= 1`.
#[inline(always)]
fn atan_unit(t: f64) -> f64 {
    // reduce: atan(t) = atan(c) + atan((t - c) / (1 + c t)) for c = 1/2 or 1
    let (x, hi, lo) = if t < 0.4375 {
        (t, 0.0, 0.0)
    } else if t < 0.6875 {
        ((2.0 * t - 1.0) / (2.0 + t), ATAN_HALF_HI, ATAN_HALF_LO)
    } else {
        ((t - 1.0) / (t + 1.0), ATAN_ONE_HI, ATAN_ONE_LO)
    };
    let z = x * x;
    let w = z * z;
    let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    if hi == 0.0 {
        x - x * (s1 + s2)
    } else {
        hi - ((x * (s1 + s2) - lo) - x)
    }
}

/// `atan2(y, x)`: the angle of `(x, y)` in `[-pi, pi]`, as `f64::atan2`.
#[inline]
pub(crate) fn atan2(y: f64, x: f64) -> f64 {
    if cfg!(not(feature = "extras")) {
        // the lean package keeps only libm's copy (the same fdlibm method in wasm): its size budget
        return y.atan2(x);
    }
    let (ax, ay) = (x.abs(), y.abs());
    // zeros, infinities and NaN (which fails both comparisons) keep the standard library's rules
    if !(ax > 0.0 && ay > 0.0 && ax < f64::INFINITY && ay < f64::INFINITY) {
        return y.atan2(x);
    }
    // the angle of (|x|, |y|) in [0, pi/2], from the ratio of the smaller to the larger
    let first = if ay <= ax {
        atan_unit(ay / ax)
    } else {
        PI_2_HI - (atan_unit(ax / ay) - PI_2_LO)
    };
    let angle = if x < 0.0 {
        PI_HI - (first - PI_LO)
    } else {
        first
    };
    if y < 0.0 {
        -angle
    } else {
        angle
    }
}

// the kernel exists only in the full build
#[cfg(all(test, feature = "extras"))]
mod tests {
    use super::*;

    /// Distance in units in the last place (of the larger magnitude).
    fn ulps(a: f64, b: f64) -> f64 {
        let scale = a.abs().max(b.abs()).max(f64::MIN_POSITIVE);
        (a - b).abs() / (scale * f64::EPSILON)
    }

    #[test]
    fn atan2_agrees_with_the_standard_library_to_two_ulps() {
        let mut s = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut worst = 0.0_f64;
        for k in 0..400_000 {
            // magnitudes over 1e-12 to 1e12, both signs; every octant and reduction interval
            let mag = |u: f64| 10f64.powf(u * 24.0 - 12.0);
            let (y, x) = match k % 4 {
                0 => (next() * 2.0 - 1.0, next() * 2.0 - 1.0),
                1 => (
                    mag(next()) * (next() - 0.5).signum(),
                    mag(next()) * (next() - 0.5).signum(),
                ),
                // near the diagonals and axes, where the reduction switches
                2 => {
                    let x = next() * 2.0 - 1.0;
                    (x * (0.4375 + (next() - 0.5) * 1e-6), x)
                }
                _ => {
                    let x = next() * 2.0 - 1.0;
                    (
                        x * (1.0 + (next() - 0.5) * 1e-9) * (next() - 0.5).signum(),
                        x,
                    )
                }
            };
            let (got, want) = (atan2(y, x), y.atan2(x));
            worst = worst.max(ulps(got, want));
            assert!(
                ulps(got, want) <= 2.0,
                "atan2({y:e}, {x:e}) = {got:e}, std {want:e}"
            );
        }
        assert!(worst > 0.0, "the comparison ran");
    }

    #[test]
    fn atan2_keeps_the_special_values() {
        let values = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::MIN_POSITIVE,
            -5e-324,
            1e308,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        for &y in &values {
            for &x in &values {
                let (got, want) = (atan2(y, x), y.atan2(x));
                assert!(
                    got.to_bits() == want.to_bits()
                        || (got.is_nan() && want.is_nan())
                        || ulps(got, want) <= 2.0,
                    "atan2({y:e}, {x:e}) = {got:e}, std {want:e}"
                );
            }
        }
        // the axes exactly, signed
        assert_eq!(atan2(1.0, 0.0), std::f64::consts::FRAC_PI_2);
        assert_eq!(atan2(-0.0, -1.0), -std::f64::consts::PI);
        assert_eq!(atan2(0.0, -1.0), std::f64::consts::PI);
    }
}
