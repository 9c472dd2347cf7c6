//! Robots from URDF (the Unified Robot Description Format of ROS).
//!
//! A URDF file is a tree: `<link>` elements joined by `<joint>` elements, each joint with a parent
//! and a child link, an `<origin xyz rpy>` (the child's joint frame in the parent link's frame:
//! translation `xyz`, then rotation `Rz(yaw) Ry(pitch) Rx(roll)` for `rpy = "roll pitch yaw"`), an
//! `<axis xyz>` (unit, in the joint frame; default `1 0 0`) and, for revolute and prismatic joints,
//! `<limit lower upper>` (radians or metres). The child link's frame is
//! `parent * origin * motion(q)`, the motion a rotation by q about the axis (revolute, continuous)
//! or a translation by q along it (prismatic), or nothing (fixed).
//!
//! [`robot_from_urdf`] reads the chain from one link (`base`, default the root) to another (`tip`,
//! default the only leaf below `base`) into a [`Robot`] whose `fkine(q)` is the tip link's pose in
//! the base link's frame, with `q` the movable joints from base to tip. `<visual>`, `<collision>`,
//! `<inertial>`, `<transmission>`, materials and meshes are ignored. Joints that a serial chain of
//! independent joints cannot express (`mimic`, `floating`, `planar`) are refused by name when they
//! lie on the chain, and allowed elsewhere in the tree (a gripper's fingers, say).

pub mod xml;

use crate::chain::{ChainJoint, ChainJointKind, Robot};
use crate::error::{Error, Result};
use crate::limits::MAX_URDF_LENGTH;
use crate::orientation::euler::{rpy_to_rotation, RpyOrder};
use nalgebra::{Matrix4, Vector3};
use xml::Element;

/// How many names an error lists before it says "and N more".
const LISTED_NAMES: usize = 8;

/// One `<joint>` of the file, read and checked.
struct UrdfJoint<'a> {
    element: &'a Element,
    name: &'a str,
    /// The parent and child links, as indices into the file's links (in document order).
    parent: usize,
    child: usize,
}

/// Reads `text` and returns the chain from link `base` to link `tip` as a robot. Errors name the
/// argument (`urdf`, `options.base`, `options.tip`), the element and what is wrong with it.
pub fn robot_from_urdf(text: &str, base: Option<&str>, tip: Option<&str>) -> Result<Robot> {
    if text.len() > MAX_URDF_LENGTH {
        return Err(Error::new(
            "urdf",
            format!(
                "is {} characters long; at most {MAX_URDF_LENGTH} (a URDF with meshes by reference is far smaller)",
                text.len()
            ),
        ));
    }
    if text.trim().is_empty() {
        return Err(Error::new("urdf", "is empty: pass the text of a URDF file"));
    }
    let root = xml::parse("urdf", text)?;
    if root.name != "robot" {
        return Err(Error::new(
            "urdf",
            format!(
                "the root element is <{}>, not <robot>: this is not a URDF file",
                root.name
            ),
        ));
    }
    let links: Vec<&str> = root
        .children_named("link")
        .map(|l| required(l, "name"))
        .collect::<Result<_>>()?;
    let link_index = match Names::new(&links) {
        Ok(index) => index,
        Err(twice) => {
            return Err(at(
                root.children_named("link").nth(twice).unwrap_or(&root),
                format!("link \"{}\" is defined twice", links[twice]),
            ))
        }
    };
    if links.is_empty() {
        return Err(Error::new("urdf", "<robot> has no <link> elements"));
    }
    let joints: Vec<UrdfJoint> = root
        .children_named("joint")
        .map(|j| read_joint(j, &link_index))
        .collect::<Result<_>>()?;
    // The tree by link index: each link's parent joint, and whether it has a child. Names are
    // found through a hash table and every walk up the tree stops where an earlier one did, so
    // that the work grows with the file, not faster: a crafted file may hold 60,000 links within
    // the length cap, and searching the lists at every step took 2.8 s for 1,000 links in one
    // chain (growing as the cube).
    let mut joint_names = Vec::with_capacity(joints.len());
    for j in &joints {
        joint_names.push(j.name);
    }
    if let Err(twice) = Names::new(&joint_names) {
        let j = &joints[twice];
        return Err(at(
            j.element,
            format!("joint \"{}\" is defined twice", j.name),
        ));
    }
    // each link's parent joint, as its index + 1 (0: none, a root), and whether it has a child
    let mut parent_joint = vec![0_usize; links.len()];
    let mut has_child = vec![false; links.len()];
    for (i, j) in joints.iter().enumerate() {
        if let Some(k) = parent_joint[j.child].checked_sub(1) {
            return Err(at(
                j.element,
                format!(
                    "link \"{}\" is the child of joint \"{}\" and of joint \"{}\": in a tree each link has one parent",
                    links[j.child], joints[k].name, j.name
                ),
            ));
        }
        parent_joint[j.child] = i + 1;
        has_child[j.parent] = true;
    }
    let mut roots = Vec::new();
    let mut root_link = 0;
    for (l, &p) in parent_joint.iter().enumerate() {
        if p == 0 {
            root_link = l;
            roots.push(links[l]);
        }
    }
    match roots.len() {
        1 => {}
        0 => return Err(Error::new(
            "urdf",
            "the joints form a cycle: every link is some joint's child, so there is no root link",
        )),
        several => {
            return Err(Error::new(
                "urdf",
                format!(
                    "{several} root links ({}): a URDF tree has one; join them with a fixed joint",
                    list(&roots)
                ),
            ));
        }
    }
    // every link must hang from the root: one that does not sits on a cycle
    if let Some(l) = hanging_below(&parent_joint, &joints, root_link)
        .iter()
        .position(|&b| b != BELOW)
    {
        return Err(Error::new(
            "urdf",
            format!("the joints form a cycle through link \"{}\"", links[l]),
        ));
    }
    let base = match base {
        None => root_link,
        Some(b) => link_named("options.base", b, &links, &link_index)?,
    };
    let below = hanging_below(&parent_joint, &joints, base);
    let tip = match tip {
        Some(t) => {
            let t = link_named("options.tip", t, &links, &link_index)?;
            if below[t] != BELOW {
                return Err(Error::new(
                    "options.tip",
                    format!("link \"{}\" is not below the base link \"{}\": the chain runs from base down to tip", links[t], links[base]),
                ));
            }
            t
        }
        None => {
            let mut leaves = Vec::new();
            let mut leaf = 0;
            for l in 0..links.len() {
                if l != base && !has_child[l] && below[l] == BELOW {
                    leaf = l;
                    leaves.push(links[l]);
                }
            }
            match leaves.len() {
                1 => leaf,
                0 => {
                    return Err(Error::new(
                        "urdf",
                        format!(
                            "no link hangs below the base link \"{}\": no chain to read",
                            links[base]
                        ),
                    ))
                }
                several => {
                    return Err(Error::new(
                        "options.tip",
                        format!(
                            "missing: the tree below \"{}\" has {several} leaves ({}); say which one ends the chain, e.g. {{ tip: \"{}\" }}",
                            links[base],
                            list(&leaves),
                            leaves[0]
                        ),
                    ));
                }
            }
        }
    };
    // the joints from base to tip, in order
    let mut path = Vec::new();
    let mut at_link = tip;
    while at_link != base {
        let Some(k) = parent_joint[at_link].checked_sub(1) else {
            break;
        };
        path.push(&joints[k]);
        at_link = joints[k].parent;
    }
    path.reverse();
    let (base, tip) = (links[base], links[tip]);
    let chain: Vec<ChainJoint> = path.iter().map(|j| chain_joint(j)).collect::<Result<_>>()?;
    if !chain.iter().any(|j| j.kind != ChainJointKind::Fixed) {
        return Err(Error::new(
            "urdf",
            format!("the chain from \"{base}\" to \"{tip}\" has no movable joint"),
        ));
    }
    let name = root.attribute("name").unwrap_or("robot");
    let mut robot = Robot::from_joints(name, chain, Matrix4::identity(), Matrix4::identity())
        .map_err(|e| Error::new("urdf", e.to_string()))?;
    robot.source = Some(format!(
        "URDF robot \"{name}\", chain from link \"{base}\" to link \"{tip}\""
    ));
    Ok(robot)
}

/// An error about element `e`, naming its line.
fn at(e: &Element, what: impl std::fmt::Display) -> Error {
    let name = e
        .attribute("name")
        .map(|n| format!(" name=\"{n}\""))
        .unwrap_or_default();
    Error::new(
        "urdf",
        format!("line {}: <{}{name}>: {what}", e.line, e.name),
    )
}

/// A non-empty attribute (an empty link name would be a link that no joint can name).
fn required<'a>(e: &'a Element, attribute: &str) -> Result<&'a str> {
    e.attribute(attribute)
        .filter(|v| !v.is_empty())
        .ok_or_else(|| at(e, format!("needs a {attribute}=\"...\" attribute")))
}

/// The first few of `names`, quoted, with a count of the rest.
fn list(names: &[&str]) -> String {
    let mut s = String::new();
    for name in names.iter().take(LISTED_NAMES) {
        if !s.is_empty() {
            s.push_str(", ");
        }
        s.push('"');
        s.push_str(name);
        s.push('"');
    }
    if names.len() > LISTED_NAMES {
        s += &format!(", and {} more", names.len() - LISTED_NAMES);
    }
    s
}

/// The index of the link called `name` among `links`, or an error naming `arg`.
fn link_named(arg: &str, name: &str, links: &[&str], index: &Names) -> Result<usize> {
    index.get(name).ok_or_else(|| {
        let shown: String = name.chars().take(80).collect();
        Error::new(
            arg,
            format!(
                "\"{shown}\" is not a link of this URDF (its links: {})",
                list(links)
            ),
        )
    })
}

/// Names (of links, or of joints) to their index in the file's list: an open-addressing hash
/// table on FNV-1a, at most half full. Lookups take constant time however many names a file has.
struct Names<'a> {
    names: &'a [&'a str],
    /// Index + 1 of the name in each slot; 0 for an empty slot. The length is a power of two.
    slots: Vec<usize>,
}

impl<'a> Names<'a> {
    /// The table of `names`, or the index of the first name (in the list's order) that repeats an
    /// earlier one.
    fn new(names: &'a [&'a str]) -> std::result::Result<Names<'a>, usize> {
        let mut index = Names {
            names,
            slots: vec![0; (2 * names.len()).next_power_of_two().max(2)],
        };
        for (i, name) in names.iter().enumerate() {
            let k = index.slot(name);
            if index.slots[k] != 0 {
                return Err(i);
            }
            index.slots[k] = i + 1;
        }
        Ok(index)
    }

    /// The index of `name`, if it is in the list.
    fn get(&self, name: &str) -> Option<usize> {
        self.slots[self.slot(name)].checked_sub(1)
    }

    /// The slot that holds `name`, or the empty one where it would go.
    fn slot(&self, name: &str) -> usize {
        let mask = self.slots.len() - 1;
        let mut hash: u32 = 0x811c_9dc5;
        for b in name.bytes() {
            hash = (hash ^ u32::from(b)).wrapping_mul(0x0100_0193);
        }
        let mut k = hash as usize & mask;
        while self.slots[k] != 0 && self.names[self.slots[k] - 1] != name {
            k = (k + 1) & mask;
        }
        k
    }
}

/// What [`hanging_below`] says of a link that is `top` or hangs below it.
const BELOW: u8 = 3;

/// For each link, [`BELOW`] if it is `top` or hangs below it (`parent_joint`: each link's parent
/// joint among `joints`, as its index + 1, or 0),
/// in time that grows with the number of links: a walk up from a link stops at the first link
/// already answered, then walks again to answer every link it passed. A walk that comes back to itself (a
/// cycle) or ends at another root answers no.
fn hanging_below(parent_joint: &[usize], joints: &[UrdfJoint], top: usize) -> Vec<u8> {
    const UNKNOWN: u8 = 0;
    const WALKING: u8 = 1;
    const NO: u8 = 2;
    const YES: u8 = BELOW;
    let mut state = vec![UNKNOWN; parent_joint.len()];
    state[top] = YES;
    for l in 0..parent_joint.len() {
        let mut at_link = l;
        while state[at_link] == UNKNOWN {
            state[at_link] = WALKING;
            match parent_joint[at_link].checked_sub(1) {
                Some(k) => at_link = joints[k].parent,
                None => break,
            }
        }
        let answer = if state[at_link] == YES { YES } else { NO };
        // the same walk again, answering the links it marked
        let mut at_link = l;
        while state[at_link] == WALKING {
            state[at_link] = answer;
            match parent_joint[at_link].checked_sub(1) {
                Some(k) => at_link = joints[k].parent,
                None => break,
            }
        }
    }
    state
}

fn read_joint<'a>(j: &'a Element, links: &Names) -> Result<UrdfJoint<'a>> {
    let name = required(j, "name")?;
    let kind = required(j, "type")?;
    if !matches!(
        kind,
        "revolute" | "continuous" | "prismatic" | "fixed" | "floating" | "planar"
    ) {
        return Err(at(
            j,
            format!("unknown joint type \"{kind}\" (URDF has revolute, continuous, prismatic, fixed, floating and planar)"),
        ));
    }
    let link_of = |tag: &str| -> Result<usize> {
        let e = j
            .child(tag)
            .ok_or_else(|| at(j, format!("has no <{tag} link=\"...\"/>")))?;
        let l = required(e, "link")?;
        links.get(l).ok_or_else(|| {
            at(
                j,
                format!("its {tag} link \"{l}\" is not a <link> of this URDF"),
            )
        })
    };
    let parent = link_of("parent")?;
    let child = link_of("child")?;
    if parent == child {
        return Err(at(
            j,
            format!("joins link \"{}\" to itself", links.names[parent]),
        ));
    }
    Ok(UrdfJoint {
        element: j,
        name,
        parent,
        child,
    })
}

/// Three finite numbers from attribute `attribute` of `e` (absent: `default`).
fn triple(e: &Element, attribute: &str, default: [f64; 3], joint: &Element) -> Result<[f64; 3]> {
    let Some(text) = e.attribute(attribute) else {
        return Ok(default);
    };
    let mut out = [0.0; 3];
    let mut words = text.split_ascii_whitespace();
    for slot in out.iter_mut() {
        let w = words.next().ok_or_else(|| {
            at(
                joint,
                format!("<{} {attribute}=\"{text}\">: needs three numbers", e.name),
            )
        })?;
        *slot = finite(w).ok_or_else(|| {
            let shown: String = w.chars().take(40).collect();
            at(
                joint,
                format!(
                    "<{} {attribute}>: \"{shown}\" is not a finite number",
                    e.name
                ),
            )
        })?;
    }
    if words.next().is_some() {
        return Err(at(
            joint,
            format!(
                "<{} {attribute}=\"{text}\">: needs exactly three numbers",
                e.name
            ),
        ));
    }
    Ok(out)
}

/// `m 10^e` in two steps, so that no power of ten under- or overflows before `m` is applied
/// (within a few units in the last place).
fn scaled(m: u64, e: i64) -> f64 {
    let e = e.clamp(-800, 800) as i32;
    m as f64 * 10f64.powi(e / 2) * 10f64.powi(e - e / 2)
}

/// A finite decimal number (`-0.25`, `1e-3`, `.5`; no `inf`, `nan` or hex), or `None`.
///
/// Read here rather than by `str::parse::<f64>`, whose correctly rounded algorithm brings ~15 KB of
/// tables into the wasm: up to 19 significant digits are kept exactly and scaled by a power of
/// ten in 128-bit integers, so the result is correctly rounded when the power is 10^-19 to 10^19
/// (which covers what URDF files hold: `0.027150932643082104`, `1.9373154697137058`, `1e-3`),
/// and within a few units in the last place beyond that.
pub(crate) fn finite(w: &str) -> Option<f64> {
    let b = w.as_bytes();
    let mut i = 0;
    let negative = matches!(b.first(), Some(b'-'));
    if matches!(b.first(), Some(b'-' | b'+')) {
        i = 1;
    }
    let (mut mantissa, mut exponent, mut digits, mut kept) = (0u64, 0i64, 0usize, 0usize);
    let mut point = false;
    while i < b.len() {
        match b[i] {
            c @ b'0'..=b'9' => {
                digits += 1;
                if kept < 19 {
                    if mantissa > 0 || c != b'0' {
                        kept += 1;
                    }
                    mantissa = mantissa * 10 + u64::from(c - b'0');
                    if point {
                        exponent -= 1;
                    }
                } else if !point {
                    exponent += 1;
                }
            }
            b'.' if !point => point = true,
            _ => break,
        }
        i += 1;
    }
    if digits == 0 {
        return None;
    }
    if i < b.len() {
        if !matches!(b[i], b'e' | b'E') {
            return None;
        }
        i += 1;
        let sign = match b.get(i) {
            Some(b'-') => {
                i += 1;
                -1
            }
            Some(b'+') => {
                i += 1;
                1
            }
            _ => 1,
        };
        let start = i;
        let mut e = 0i64;
        while let Some(c @ b'0'..=b'9') = b.get(i) {
            e = (e * 10 + i64::from(c - b'0')).min(100_000);
            i += 1;
        }
        if i == start || i < b.len() {
            return None;
        }
        exponent += sign * e;
    }
    let x = if mantissa == 0 {
        0.0
    } else if (0..=19).contains(&exponent) {
        // an integer below 2^128: u128 to f64 rounds correctly
        let p = 10u128.pow(exponent as u32);
        match u128::from(mantissa).checked_mul(p) {
            Some(n) => n as f64,
            None => scaled(mantissa, exponent),
        }
    } else if (-19..0).contains(&exponent) {
        // m / 10^k with m normalised to 64 bits: the quotient has at least 64 significant bits,
        // and a nonzero remainder sets a sticky bit below the rounding bit
        let shift = mantissa.leading_zeros();
        let numerator = u128::from(mantissa << shift) << 64;
        let p = 10u128.pow((-exponent) as u32);
        let (quotient, remainder) = (numerator / p, numerator % p);
        let sticky = quotient | u128::from(remainder != 0);
        sticky as f64 * 2f64.powi(-(64 + shift as i32))
    } else {
        scaled(mantissa, exponent)
    };
    let x = if negative { -x } else { x };
    x.is_finite().then_some(x)
}

fn chain_joint(j: &UrdfJoint) -> Result<ChainJoint> {
    let e = j.element;
    let kind = match e.attribute("type").unwrap_or("") {
        "revolute" => ChainJointKind::Revolute,
        "continuous" => ChainJointKind::Continuous,
        "prismatic" => ChainJointKind::Prismatic,
        "fixed" => ChainJointKind::Fixed,
        other => {
            return Err(at(
                e,
                format!("a {other} joint is on the chain, and a serial chain of single-axis joints cannot express it"),
            ))
        }
    };
    if let Some(m) = e.child("mimic") {
        return Err(at(
            e,
            format!(
                "mimics joint \"{}\": a joint that follows another is not an independent joint, and mimic joints on the chain are not supported",
                m.attribute("joint").unwrap_or("?")
            ),
        ));
    }
    let (xyz, rpy) = match e.child("origin") {
        Some(o) => (
            triple(o, "xyz", [0.0; 3], e)?,
            triple(o, "rpy", [0.0; 3], e)?,
        ),
        None => ([0.0; 3], [0.0; 3]),
    };
    let mut origin = rpy_to_rotation(RpyOrder::Zyx, rpy).to_homogeneous();
    origin[(0, 3)] = xyz[0];
    origin[(1, 3)] = xyz[1];
    origin[(2, 3)] = xyz[2];
    let axis = match e.child("axis") {
        Some(a) if kind != ChainJointKind::Fixed => {
            let v = Vector3::from(triple(a, "xyz", [1.0, 0.0, 0.0], e)?);
            let n = v.norm();
            if n <= 1e-9 {
                return Err(at(
                    e,
                    "<axis xyz>: the axis is zero; give a unit direction such as \"0 0 1\"",
                ));
            }
            v / n
        }
        _ => Vector3::x(),
    };
    let qlim = match (kind, e.child("limit")) {
        (ChainJointKind::Revolute | ChainJointKind::Prismatic, Some(l)) => {
            let read = |attribute: &str| match l.attribute(attribute) {
                None => Ok(0.0), // the URDF specification's default
                Some(w) => finite(w).ok_or_else(|| {
                    let shown: String = w.chars().take(40).collect();
                    at(
                        e,
                        format!("<limit {attribute}>: \"{shown}\" is not a finite number"),
                    )
                }),
            };
            let (lo, hi) = (read("lower")?, read("upper")?);
            if lo > hi {
                return Err(at(e, format!("<limit>: lower {lo} is above upper {hi}")));
            }
            Some([lo, hi])
        }
        _ => None,
    };
    Ok(ChainJoint {
        name: j.name.to_string(),
        kind,
        origin,
        axis,
        qlim,
    })
}

#[cfg(test)]
mod tests {
    use super::{finite, Names};

    #[test]
    fn names_find_every_name_and_the_first_repeat() {
        let owned: Vec<String> = (0..10_000).map(|i| format!("link_{i}")).collect();
        let names: Vec<&str> = owned.iter().map(String::as_str).collect();
        let index = Names::new(&names).unwrap();
        for (i, name) in names.iter().enumerate() {
            assert_eq!(index.get(name), Some(i));
        }
        assert_eq!(index.get("link_10000"), None);
        assert_eq!(index.get(""), None);
        let mut repeated = names.clone();
        repeated.extend(["x", "link_7", "link_3"]);
        assert_eq!(Names::new(&repeated).err(), Some(10_001));
        assert!(Names::new(&[]).is_ok());
    }

    #[test]
    fn decimal_numbers_read_as_the_standard_parser_reads_them() {
        let words = [
            "0",
            "-0",
            "1",
            "-1.5",
            "+2",
            ".5",
            "5.",
            "0.333",
            "1.9373154697137058",
            "-3.141592653589793",
            "0.43180000063142665",
            "1e-3",
            "2.5E+2",
            "6.02214076e23",
            "1e-310",
            "123456789012345678901234",
            "0.000000000000000000000000000123",
            "9007199254740993",
            "1.5e300",
        ];
        for w in words {
            let want: f64 = w.parse().unwrap();
            let got = finite(w).unwrap_or_else(|| panic!("{w} refused"));
            let ulps = (got - want).abs() / (want.abs() * f64::EPSILON).max(f64::MIN_POSITIVE);
            assert!(ulps <= 4.0, "{w}: {got:e} vs {want:e}");
        }
        // what URDF files hold is read exactly
        let mut seed = 7u64;
        for _ in 0..100_000 {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let x = ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 4.0;
            for w in [format!("{x}"), format!("{x:.6}"), format!("{x:.4e}")] {
                let (got, want) = (finite(&w).unwrap(), w.parse::<f64>().unwrap());
                if x.abs() >= 0.01 {
                    // 17 digits from 10^-2 up: at most 10^-19 scaling, correctly rounded
                    assert_eq!(got, want, "{w}");
                } else {
                    assert!((got - want).abs() <= 2.0 * f64::EPSILON * want.abs(), "{w}");
                }
            }
        }
        for bad in [
            "", "-", ".", "e5", "1e", "1e+", "NaN", "inf", "Infinity", "0x10", "1.2.3", "1e999",
            "--1", "1 2", "1e5x",
        ] {
            assert_eq!(finite(bad), None, "{bad}");
        }
    }
}
