//! Rounding to whole numbers on the IK hot paths (whole turns of a revolute joint).
//!
//! Why not `f64::round_ties_even`, `floor` and `ceil`: on x86-64 without SSE4.1 (the baseline
//! target) each is a call into the compiler's libm, ~40 instructions, and the closed forms'
//! check rounds up to three numbers per joint of every candidate. In wasm they are single
//! instructions, so there the standard library's are used as they are.

/// Below this magnitude adding and subtracting 1.5 * 2^52 rounds to an integer, ties to even.
#[cfg(not(target_arch = "wasm32"))]
const EXACT_BELOW: f64 = 2_251_799_813_685_248.0; // 2^51

/// `x` rounded to the nearest integer, ties to even, for `|x| < 2^51` (not checked): adding and
/// subtracting 1.5 * 2^52 leaves no fraction bits. A zero comes out as +0. For hot paths whose
/// argument is known to be small, in wasm too (`chain::sincos`).
#[inline(always)]
pub(crate) fn nearest_small(x: f64) -> f64 {
    const ROUND: f64 = 6_755_399_441_055_744.0; // 1.5 * 2^52
    (x + ROUND) - ROUND
}

/// `x` rounded to the nearest integer, ties to even (as `f64::round_ties_even`).
#[inline]
pub(crate) fn nearest(x: f64) -> f64 {
    #[cfg(not(target_arch = "wasm32"))]
    if x.abs() < EXACT_BELOW {
        // the sign of a zero kept as the standard library keeps it
        return nearest_small(x).copysign(x);
    }
    x.round_ties_even()
}

/// The largest integer not above `x` (as `f64::floor`).
#[inline]
pub(crate) fn floor(x: f64) -> f64 {
    #[cfg(not(target_arch = "wasm32"))]
    if x.abs() < EXACT_BELOW {
        let n = nearest(x);
        return if n > x { n - 1.0 } else { n };
    }
    x.floor()
}

/// The smallest integer not below `x` (as `f64::ceil`).
#[inline]
pub(crate) fn ceil(x: f64) -> f64 {
    #[cfg(not(target_arch = "wasm32"))]
    if x.abs() < EXACT_BELOW {
        let n = nearest(x);
        // the sign keeps a zero's: ceil(-0.7) is -0
        return if n < x { (n + 1.0).copysign(x) } else { n };
    }
    x.ceil()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agrees_with_the_standard_library_bit_for_bit() {
        let mut cases = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.5,
            2.5,
            -2.5,
            0.49999999999999994,
            -0.49999999999999994,
            1e-300,
            -1e-300,
            4503599627370495.5,
            -4503599627370495.5,
            2251799813685247.5,
            9e15,
            1e300,
            -1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        // integers and half-integers, and their neighbours one unit in the last place away
        for k in -2000..=2000 {
            let x = k as f64 * 0.5;
            cases.extend([
                x,
                f64::from_bits(x.to_bits() + 1),
                f64::from_bits(x.to_bits().wrapping_sub(1)),
            ]);
        }
        // the quotients settle_turns rounds: gaps of up to a few hundred turns
        let mut x = -1e3_f64;
        while x < 1e3 {
            cases.push(x / std::f64::consts::TAU);
            x += 0.0137;
        }
        for x in cases {
            assert_eq!(
                nearest(x).to_bits(),
                x.round_ties_even().to_bits(),
                "nearest({x:e})"
            );
            assert_eq!(floor(x).to_bits(), x.floor().to_bits(), "floor({x:e})");
            assert_eq!(ceil(x).to_bits(), x.ceil().to_bits(), "ceil({x:e})");
        }
        assert!(nearest(f64::NAN).is_nan() && floor(f64::NAN).is_nan() && ceil(f64::NAN).is_nan());
    }
}
