//! The largest inputs the library accepts, in one place.
//!
//! Each limit is chosen so that one call stays under about a second in the browser and its
//! memory stays bounded (a wasm instance that runs out of memory traps and is unusable
//! afterwards), with room to spare for every real arm. Inputs beyond a limit are refused before
//! anything is allocated for them, with an error that names the argument and the limit, e.g.
//! `links: has 1000001 links; at most 1000`. Size products are computed without overflow.
//!
//! Times quoted below were measured natively (x86-64, the test profile, opt-level 2); the lean
//! browser package (opt-level "s") is about twice as slow.

use crate::error::{Error, Result};

/// The most joints (DH links) a robot may have.
///
/// Real arms have 6 or 7, hyper-redundant snakes in textbooks tens. At 1000 joints forward
/// kinematics takes ~16 us and reading a description ~1 ms, but `singularity` tests every pair of
/// axes for collinearity: with 1000 collinear axes it takes ~0.26 s and lists ~500 000 causes
/// (10 000 joints would take ~30 s and gigabytes).
pub const MAX_JOINTS: usize = 1000;

/// The longest robot description read from JSON text, bytes (4 MiB).
///
/// Parsed JSON takes 10 to 20 times its text in memory; a 1000-link description with a few
/// named configurations is ~200 KB.
pub const MAX_DESCRIPTION_BYTES: usize = 4 << 20;

/// The longest URDF text read, characters (8 Mi; in JS the check is on the string's length before
/// it is copied into wasm).
///
/// A URDF refers to its meshes by file name, so even a large robot's file is tens to hundreds of
/// kilobytes (the Franka Panda's is 11 KB); reading one costs ~10 bytes of memory per byte of text.
pub const MAX_URDF_LENGTH: usize = 8 << 20;

/// The most samples one workspace call may ask for.
///
/// A sample is one forward kinematics and one manipulability: ~0.9 us natively for a 6-joint arm,
/// about twice that in node; 200 000 samples took 0.3-0.6 s through the full package in node
/// (Puma 560 0.4 s, a planar 2R arm's SVDs 0.5 s, a Delta 0.3 s), so a call stays under a second.
pub const MAX_WORKSPACE_SAMPLES: usize = 200_000;

/// The most joint values (samples x joints) one workspace call may ask for.
///
/// The sampled q are returned (8 bytes each: 16 MB at this limit) and each sampled joint costs
/// ~65 ns natively (20 000 samples of a 100-joint arm: 0.3 s in node); e.g. at most 2000 samples
/// of a 1000-joint robot.
pub const MAX_WORKSPACE_JOINT_VALUES: usize = 2_000_000;

/// The most cells across a 2D workspace grid (so at most 1000 x 1000 cells, 8 MB as the
/// `Float64Array` the binding returns; the five-bar's exact grid at this resolution takes 0.35 s
/// in node).
pub const MAX_GRID_RESOLUTION: usize = 1000;

/// The most work a numerical inverse kinematics call may plan without a time budget, in work
/// units of ~10 ns (see [`crate::clock`]): 0.5 s natively, about a second in the browser.
///
/// The planned work is `(maxRestarts + 1) x iterations per attempt x` the cost of one iteration
/// on the robot ([`crate::ik::IkMethod::iteration_units`], measured per method). The defaults pass
/// for every arm up to [`MAX_JOINTS`] with `lm`, up to ~550 joints with `nr`, ~60 with `jt` and ~40
/// with `ccd` (whose defaults are 2000 and 1000 iterations per attempt); beyond, lower
/// `maxIterations` or `maxRestarts`, or set `timeBudgetMs`, which bounds the call by time instead.
pub const MAX_IK_WORK: u64 = 50_000_000;

/// The most joint values (poses x joints) one batch of forward kinematics may hold: 80 MB of
/// input, ~0.2 s at ~16 ns per joint. (For the binding's `fkineBatch`.)
pub const MAX_BATCH_JOINT_VALUES: usize = 10_000_000;

/// The most poses one batch of forward kinematics may return: 16 numbers each, 128 MB at this
/// limit. (For the binding's `fkineBatch`, whose output buffer is copied into wasm memory.)
pub const MAX_BATCH_POSES: usize = 1_000_000;

/// The most tendons of a routing. Checking a routing row-reduces its tendons x joints structure
/// matrix (cubic: ~20 ms at 256 x 256).
pub const MAX_TENDONS: usize = 256;

/// The most joints a tendon routing may span (see [`MAX_TENDONS`]).
pub const MAX_TENDON_JOINTS: usize = 256;

/// The most frames of a frame tree (each new name is compared with every existing one).
pub const MAX_FRAMES: usize = 10_000;

/// The most joints of symbolic forward kinematics: joint angles are fixed-size arrays of this
/// length, so that factors are `Copy` and cheap to compare.
pub const MAX_SYMBOLIC_JOINTS: usize = 16;

/// The most terms one entry of an intermediate symbolic `0T_k` may have (simplification is
/// quadratic in the terms of an entry; twists that are not multiples of 90 degrees make the
/// expansion grow geometrically).
pub const MAX_SYMBOLIC_TERMS: usize = 100;

/// Refuses more than `max` items: the error names `arg` and reads "has {count} {what}; at most
/// {max}".
///
/// ```
/// use armature::limits::{check_count, MAX_JOINTS};
/// assert!(check_count("links", "links", 7, MAX_JOINTS).is_ok());
/// let e = check_count("links", "links", 1_000_001, MAX_JOINTS).unwrap_err();
/// assert_eq!(e.to_string(), "links: has 1000001 links; at most 1000");
/// ```
pub fn check_count(arg: &str, what: &str, count: usize, max: usize) -> Result<()> {
    if count > max {
        return Err(Error::new(
            arg,
            format!("has {count} {what}; at most {max}"),
        ));
    }
    Ok(())
}

/// Refuses a robot of more than [`MAX_JOINTS`] links (the error names `links`); for callers that
/// know the length of a description's `links` before reading them.
pub fn check_joints(count: usize) -> Result<()> {
    check_count("links", "links", count, MAX_JOINTS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_joint_limit_names_links() {
        assert!(check_joints(MAX_JOINTS).is_ok());
        let e = check_joints(MAX_JOINTS + 1).unwrap_err();
        assert_eq!(e.arg, "links");
        assert!(e.message.contains("at most 1000"), "{e}");
    }
}
