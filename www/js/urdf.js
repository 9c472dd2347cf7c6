// URDF robots on the page. The library does the parsing and the kinematics (Robot.fromUrdf,
// jointNames, dhDescription); this file only turns a URDF text into what the page keeps: the
// derived DH tables in both conventions (the page draws and edits those, and their fkine equals
// the URDF chain's for every q), the joint names, where its joint origins are in those tables'
// frames (the view draws the links through them), and, from a small DOMParser pass over the XML,
// the robot's name and the links a user can choose as the chain's tip.

import { skeletonOf } from './draw.js';

/** The most bytes the page reads from a file (the library itself takes at most 8 388 608 characters). */
export const MAX_URDF_FILE_BYTES = 32 * 1024 * 1024;

/**
 * The longest address a link or embed gives a dropped or pasted URDF (`data:`, see
 * linkAddressOf); a robot whose joints need more travels as its derived DH table instead.
 */
export const MAX_LINK_URDF_CHARS = 64 * 1024;

/** The link names of sensors' frames (cameras, IMUs, lidars, ...), which a default chain passes by. */
const SENSOR_NAME = /camera|optical|depth|rgb|imu|lidar|laser|scan|sonar|sensor|_cam\b|_cam_|ft_frame|marker/i;

/** The browser's XML document of `text`, or null when it does not parse. */
function parseXml(text) {
  const doc = new DOMParser().parseFromString(text, 'application/xml');
  return doc.getElementsByTagName('parsererror').length ? null : doc;
}

/** `text` with an xmlns declaration on its <robot> for each element or attribute prefix it uses undeclared. */
function declarePrefixes(text) {
  const declared = new Set([...text.matchAll(/xmlns:([\w.-]+)\s*=/g)].map((m) => m[1]));
  const used = [...text.matchAll(/<\/?([A-Za-z_][\w.-]*):[\w.-]/g), ...text.matchAll(/\s([A-Za-z_][\w.-]*):[\w.-]+\s*=/g)].map((m) => m[1]);
  const missing = [...new Set(used)].filter((p) => p !== 'xml' && p !== 'xmlns' && !declared.has(p));
  return text.replace(/<robot\b/, (tag) => `${tag}${missing.map((p) => ` xmlns:${p}="urn:undeclared:${p}"`).join('')}`);
}

/** The browser's XML document of a URDF text, or null: as urdfOutline reads it (see there). */
function parseUrdfXml(text) {
  // without its XML declaration: the browser's parser refuses one it does not know (pybullet's
  // quadrupeds say version="0.0"), which the library reads past; the outline needs none of it
  const body = String(text).replace(/^\uFEFF?\s*<\?xml[^>]*\?>/, '');
  // prefixes used without a declaration (Drake's `drake:acceleration`, `<drake:member>`), which
  // the browser's parser refuses and the library reads as plain names: declared on <robot>
  return parseXml(body) ?? parseXml(declarePrefixes(body));
}

/** The elements of a <joint> the library reads (the rest, such as <dynamics> and <safety_controller>, it skips). */
const JOINT_PARTS = ['parent', 'child', 'origin', 'axis', 'limit', 'mimic'];

/**
 * `text` cut down to what the library reads of a URDF: the robot's name, each <link>'s name, and
 * each <joint> with its attributes and its parent, child, origin, axis, limit and mimic elements
 * (their attributes as written in the file: the same numbers). No meshes, inertia, collision
 * shapes, transmissions or comments. Null when the XML does not parse. `doc`: its XML document
 * (parseUrdfXml), when the caller has it already.
 */
export function kinematicUrdf(text, doc = parseUrdfXml(text)) {
  if (!doc) return null;
  const robot = doc.documentElement;
  const out = document.implementation.createDocument(null, 'robot', null);
  const copy = (from, tag) => {
    const e = out.createElement(tag);
    // attributes without a namespace prefix: the library reads name, type, link, xyz, rpy, ...
    for (const a of from.attributes) if (!a.name.includes(':')) e.setAttribute(a.name, a.value);
    return e;
  };
  const top = out.documentElement;
  if (robot.hasAttribute('name')) top.setAttribute('name', robot.getAttribute('name'));
  for (const child of robot.children) {
    if (child.tagName === 'link') {
      const link = out.createElement('link');
      if (child.hasAttribute('name')) link.setAttribute('name', child.getAttribute('name'));
      top.appendChild(link);
    } else if (child.tagName === 'joint') {
      const joint = copy(child, 'joint');
      for (const part of child.children) if (JOINT_PARTS.includes(part.tagName)) joint.appendChild(copy(part, part.tagName));
      top.appendChild(joint);
    }
  }
  return new XMLSerializer().serializeToString(out);
}

/** Whether `url` is a `data:` address (a URDF that travels in its link: urdfDataUrl). */
export const isDataAddress = (url) => /^\s*data:/i.test(String(url));

/** A `data:` URL of `text` (UTF-8, base64) named `fileName`: fileNameOf reads the name back. */
export function urdfDataUrl(text, fileName) {
  const bytes = new TextEncoder().encode(text);
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return `data:application/xml;name=${encodeURIComponent(fileName)};base64,${btoa(binary)}`;
}

/**
 * The address a link or embed gives the URDF robot read from `text` with `options` ({ base, tip },
 * as Robot.fromUrdf takes them) as `robot`: its URL when it was loaded from one; for a dropped or
 * pasted file, a `data:` URL of its kinematicUrdf, when that is at most MAX_LINK_URDF_CHARS long
 * and the library reads from it the same joints and the same tool pose (checked here at q = 0 and
 * at two other q, to 1e-12); else null (the link then carries the derived DH table). `doc`: the
 * text's XML document (parseUrdfXml).
 */
function linkAddressOf(core, text, source, options, robot, doc) {
  if (source.url) return source.url;
  const joints = kinematicUrdf(text, doc);
  if (joints === null) return null;
  const address = urdfDataUrl(joints, source.fileName);
  if (address.length > MAX_LINK_URDF_CHARS) return null;
  let again;
  try { again = core.Robot.fromUrdf(joints, options); } catch { return null; }
  try {
    if (JSON.stringify(again.jointNames()) !== JSON.stringify(robot.jointNames())) return null;
    const n = robot.dof;
    for (const q of [new Float64Array(n), Float64Array.from({ length: n }, (_, i) => 0.3 + 0.2 * i), Float64Array.from({ length: n }, (_, i) => -0.7 + 0.1 * i)]) {
      const a = robot.fkine(q), b = again.fkine(q);
      if (a.some((x, k) => !(Math.abs(x - b[k]) <= 1e-12))) return null;
    }
    return address;
  } finally {
    again.free();
  }
}

/**
 * What the page's controls need from the XML: { name, root, leaves: [{ name, movable, refused }], links }
 * (`links`: every link below the root, depth first, as { name, movable }; `movable`: the movable
 * joints on the way from the root to that link), or null when the XML does not parse. Only for the UI: the library
 * reads the file for real, with line numbers in its errors. `doc`: the text's XML document
 * (parseUrdfXml), when the caller has it already.
 */
export function urdfOutline(text, base, doc = parseUrdfXml(text)) {
  if (!doc) return null;
  const robot = doc.documentElement;
  const elements = (tag) => [...robot.children].filter((e) => e.tagName === tag);
  const linkNames = elements('link').map((l) => l.getAttribute('name'));
  const childLinks = new Set();
  const children = new Map();
  for (const j of elements('joint')) {
    const parent = j.querySelector(':scope > parent')?.getAttribute('link');
    const child = j.querySelector(':scope > child')?.getAttribute('link');
    if (!parent || !child) continue;
    childLinks.add(child);
    if (!children.has(parent)) children.set(parent, []);
    const type = j.getAttribute('type');
    // the library refuses a chain through a mimic, floating or planar joint (a gripper's second
    // finger, a mobile base's planar joint): such a leaf is no default tip
    const refused = type === 'floating' || type === 'planar' || j.querySelector(':scope > mimic') !== null;
    children.get(parent).push({ child, movable: type !== 'fixed', refused });
  }
  const root = base ?? linkNames.find((l) => !childLinks.has(l));
  const leaves = [], links = [];
  const seen = new Set([root]);
  // per link below the root: its parent, and whether its joint moves
  const parent = new Map(), moves = new Map();
  // depth first, children in the file's order (the order the library lists leaves in)
  const stack = [{ link: root, movable: 0, refused: false }];
  while (stack.length) {
    const { link, movable, refused } = stack.pop();
    if (link !== root) links.push({ name: link, movable });
    const kids = (children.get(link) ?? []).filter((k) => !seen.has(k.child));
    if (!kids.length && link !== root) leaves.push({ name: link, movable, refused });
    for (const k of kids) { seen.add(k.child); parent.set(k.child, link); moves.set(k.child, k.movable); }
    for (let i = kids.length - 1; i >= 0; i--) stack.push({ link: kids[i].child, movable: movable + (kids[i].movable ? 1 : 0), refused: refused || kids[i].refused });
  }
  // a hand: a link from which two or more branches move (fingers), not just fixed frames hang
  // (sensors, markers, skin); children come after their parents in `links`, so backwards each
  // link is done before its parent
  // (a link counted there has motion below it)
  const movingBranches = new Map();
  for (let i = links.length - 1; i >= 0; i--) {
    const { name } = links[i];
    if (!moves.get(name) && !movingBranches.has(name)) continue;
    const up = parent.get(name);
    movingBranches.set(up, (movingBranches.get(up) ?? 0) + 1);
  }
  // for each leaf: the nearest such link above it, below the root
  const movableOf = new Map(links.map((l) => [l.name, l.movable]));
  for (const leaf of leaves) {
    let up = parent.get(leaf.name);
    while (up !== undefined && up !== root && (movingBranches.get(up) ?? 0) < 2) up = parent.get(up);
    if (up !== undefined && up !== root) leaf.hand = { name: up, movable: movableOf.get(up) };
  }
  // whether a link's joint or any joint below it moves (children come after their parents in
  // `links`, so backwards each link is done before its parent)
  const motion = new Map();
  for (let i = links.length - 1; i >= 0; i--) {
    const { name } = links[i];
    if (moves.get(name) || motion.get(name)) motion.set(parent.get(name), true);
  }
  // a sensor's frame: fixed, nothing moving below it, named as cameras, IMUs, lidars are
  const sensor = (k) => !k.movable && !motion.get(k.child) && SENSOR_NAME.test(k.child);
  // where the tree first branches, walking down from the root through only children (a sensor's
  // frame beside the arm's next link is no branch: a wrist camera on the Panda's link 6 had ended
  // the chain there, at 6 joints): a hand that carries fingers, the link before a gripper
  let branch = root;
  const walked = new Set([root]);
  for (;;) {
    const kids = (children.get(branch) ?? []).filter((k) => !walked.has(k.child) && !sensor(k));
    if (kids.length !== 1) break;
    branch = kids[0].child;
    walked.add(branch);
  }
  const branchMovable = links.find((l) => l.name === branch)?.movable ?? 0;
  return { name: robot.getAttribute('name') || '', root, leaves, links, branch: { name: branch, movable: branchMovable } };
}

/**
 * The tip the page picks when the tree has several leaves, as { name, rule }: the link where the
 * tree first branches (rule "branch": the Panda's hand, which carries its fingers; the PincherX's
 * ee_arm_link, before its gripper), so the arm ends where its end effector is mounted; when it
 * branches at the base (or before any movable joint), the longest chain (most movable joints) that
 * the library can read (none through a mimic, floating or planar joint), the first such leaf (rule
 * "longest"). When that leaf is a fingertip, or a fixed frame on a hand whose fingers the library
 * cannot read (a mobile manipulator's arm ending in a hand, as the TIAGo's; Baxter's gripper; the
 * PR2's, whose fingers mimic each other), the chain ends at the hand instead (rule "hand"): the
 * nearest link above the leaf from which two or more branches move, when fewer movable joints lie
 * between them (the finger, or none) than above it (the arm).
 */
export function defaultTip(outline) {
  if (outline.branch && outline.branch.name !== outline.root && outline.branch.movable > 0) return { name: outline.branch.name, rule: 'branch' };
  // a chain the library would refuse (through a mimic, floating or planar joint) only when every
  // chain is one (then its error says why)
  const readable = outline.leaves.filter((l) => !l.refused);
  const leaves = readable.length ? readable : outline.leaves;
  let best = leaves[0];
  for (const l of leaves) if (l.movable > best.movable) best = l;
  if (best.hand && best.movable - best.hand.movable < best.hand.movable) return { name: best.hand.name, rule: 'hand' };
  return { name: best.name, rule: 'longest' };
}

/**
 * Builds the page's record of a URDF robot from `text`. `source`: { url } (loaded from a URL, as
 * written in the link) or { fileName } (a file dropped, picked or pasted); `base`, `tip`: the
 * chain's ends (optional). When the tree has several leaves and no tip is given, the chain to the
 * link where the tree branches is taken (defaultTip) (and the leaves are offered for a choice). Throws the library's Error (it names the line
 * and the element of a bad URDF). The record is plain data, kept by the undo history:
 * { text, source, address (the URL a link or embed loads it from: linkAddressOf), fileName, robotName, base, tip, tipChosen, tipRule (defaultTip's rule, or null), root, leaves, links, jointNames,
 *   derived: { standard, modified }, skeleton: { standard, modified } (skeletonsOf) or null,
 *   start: where it starts (startOf) }.
 */
export function readUrdf(core, text, { source, base, tip } = {}) {
  if (typeof core.Robot.fromUrdf !== 'function') throw new Error('this build of the library has no Robot.fromUrdf');
  const options = {};
  if (base) options.base = base;
  if (tip) options.tip = tip;
  let robot, outline = null, tipChosen = Boolean(tip), tipRule = null;
  // the browser's reading of the XML, made once for the outline and the link's address
  let xml;
  const docOf = () => (xml === undefined ? (xml = parseUrdfXml(text)) : xml);
  try {
    robot = core.Robot.fromUrdf(text, options);
  } catch (e) {
    // several leaves and no tip: take the link where the tree branches, and let the user choose another
    if (tip || !/^options\.tip: missing/.test(e.message)) throw e;
    outline = urdfOutline(text, base, docOf());
    if (!outline || !outline.leaves.length) throw e;
    ({ name: options.tip, rule: tipRule } = defaultTip(outline));
    robot = core.Robot.fromUrdf(text, options);
  }
  try {
    const jointNames = robot.jointNames();
    outline ??= urdfOutline(text, base, docOf());
    const fileName = source.fileName ?? fileNameOf(source.url);
    const robotName = outline?.name || fileName;
    const name = `${robotName} (from ${fileName})`;
    const derived = {};
    for (const convention of ['standard', 'modified']) derived[convention] = { ...robot.dhDescription(convention), name };
    const start = startOf(robot, derived.standard);
    // (should it fail, the view draws the DH path instead)
    let skeleton = null;
    try { skeleton = skeletonsOf(core, robot, derived); } catch { skeleton = null; }
    const leaves = outline?.leaves ?? [];
    return {
      text, source, address: linkAddressOf(core, text, source, options, robot, docOf()), fileName, robotName, base: base ?? null, tip: options.tip ?? (leaves.length === 1 ? leaves[0].name : null), tipChosen, tipRule,
      root: outline?.root ?? base ?? null, leaves, links: outline?.links ?? [], jointNames, derived, skeleton, start,
    };
  } finally {
    robot.free();
  }
}

/**
 * The URDF `robot`'s joint origins in the frames of each of its derived DH tables (`derived`:
 * { standard, modified }), for drawing it through them (draw.js skeletonOf): { standard, modified }.
 */
export function skeletonsOf(core, robot, derived) {
  const q0 = new Float64Array(robot.dof);
  const urdfFrames = robot.fkineAll(q0), tip = robot.fkine(q0).subarray(12, 15);
  const out = {};
  for (const [convention, desc] of Object.entries(derived)) {
    const dh = new core.Robot(desc);
    try { out[convention] = skeletonOf(urdfFrames, dh.fkineAll(q0), tip); } finally { dh.free(); }
  }
  return out;
}

/**
 * The last part of a URL's path ("robots/panda.urdf" -> "panda.urdf"); for a `data:` URL
 * (urdfDataUrl) the name it carries.
 */
export function fileNameOf(url) {
  const data = /^\s*data:[^,]*?;name=([^;,]*)/i.exec(String(url));
  if (data) { try { return decodeURIComponent(data[1]); } catch { return data[1]; } }
  if (isDataAddress(url)) return 'URDF text';
  const path = String(url).split(/[?#]/)[0];
  const last = path.split('/').filter(Boolean).pop() ?? path;
  try { return decodeURIComponent(last) || String(url); } catch { return last || String(url); }
}

/**
 * Joint values to start a URDF robot at: 0, or the middle of a joint's range where 0 is outside it
 * (the Panda's joint 4, [-176°, -4°]: at its limit the arm was nearly stretched, and a joint at a
 * limit can turn one way only).
 */
export function startingQ(desc) {
  return desc.links.map((l) => (excludesZero(l) ? (l.qlim[0] + l.qlim[1]) / 2 : 0));
}

/** True when a link's joint range does not hold 0. */
const excludesZero = (l) => Boolean(l.qlim) && (l.qlim[0] > 0 || l.qlim[1] < 0);

/** The most a revolute joint starts past the middle of its range (rule "offset" of startOf), radians. */
const START_OFFSET = Math.PI / 6;

/**
 * Where a URDF robot starts, as { q, rule, cause, outside }: at startingQ (rule "zero"), unless
 * the arm is singular there, as the Puma is (its wrist: joints 4 and 6 in line), so that the view
 * would open on a singularity warning and a flat velocity ellipsoid, and IK near it swings joints
 * far. Then at the first pose that is not singular of: each joint at the middle of its range (rule
 * "middle"), or every joint past the middle by an eighth of its range, a revolute joint by at most
 * 30°, or every joint before it by as much, the one with the tool higher first (rule "offset": the
 * Puma's ranges are symmetric, so their middle is q = 0 again; a UR5's are ±360°, an eighth of
 * which hung the arm below its base, and 30° past the middle still does). A joint without a range
 * stays at 0.
 * When all three are singular (an arm singular everywhere, as the Stretch's telescoping lift),
 * rule "singular" at startingQ. `cause`: the first cause of the singularity at startingQ, unless
 * the rule is "zero"; `outside`: the joints (0-based) whose range does not hold 0.
 */
export function startOf(robot, desc) {
  const zero = startingQ(desc);
  const outside = desc.links.flatMap((l, i) => (excludesZero(l) ? [i] : []));
  const atZero = robot.singularity(zero);
  if (!atZero.singular) return { q: zero, rule: 'zero', cause: null, outside };
  const ranged = (f) => desc.links.map((l, i) => (l.qlim && l.qlim[0] < l.qlim[1] ? f(l.qlim[0], l.qlim[1], l) : zero[i]));
  const offset = (sign) => ranged((lo, hi, l) => (lo + hi) / 2 + sign * Math.min((hi - lo) / 8, l.joint === 'R' ? START_OFFSET : Infinity));
  // past the middle or before it: whichever puts the tool higher (an arm stands on its base)
  const height = (q) => robot.fkine(q)[14];
  const [plus, minus] = [offset(1), offset(-1)];
  const poses = [
    ['middle', ranged((lo, hi) => (lo + hi) / 2)],
    ...(height(minus) > height(plus) ? [['offset', minus], ['offset', plus]] : [['offset', plus], ['offset', minus]]),
  ];
  const [rule, q] = poses.find(([, q]) => !robot.singularity(q).singular) ?? ['singular', zero];
  return { q, rule, cause: atZero.causes[0] ?? null, outside };
}
