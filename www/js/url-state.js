// The page state in the URL fragment, so that a link reproduces the exact arm and view:
//   #robot=puma560&q=0,0.785,3.14,0,0.785,0&units=deg&view=3d&cam=yaw,pitch,dist,x,y,z&frames=ends&sel=-1&ell=1&rpy=zyx
// `show=1,3` adds the triads of chosen frames. `robot=` names an unmodified preset; an edited arm travels whole as `desc=<JSON description>`.
// A URDF robot loaded from a URL travels as `urdf=<url>` (relative to the page, or any URL the page
// may fetch), with `base=` and `tip=` (the chain's ends, when given or chosen) and `dh=standard|modified`
// (the convention its derived table is shown in); one from a file or pasted text travels as
// `urdf=data:application/xml;name=<file>;base64,...`, the file cut down to its links and joints
// (urdf.js kinematicUrdf), or, when that would be too long, as its derived DH table in `desc=`.
// Numbers are written with String(x), which reads back to the same double.
// The query string chooses embed mode: ?embed&panels=view,joints (for an <iframe>); `&lock` leaves
// out the robot chooser.

import { clip } from './format.js';

export const PANELS = ['view', 'joints', 'table', 'pose', 'jacobian', 'ik', 'transforms'];

/** The fragment text for `s` = { presetName, desc, q, units, cam, frames, selected, ellipsoid, rpyOrder }. */
export function encodeState(s) {
  const p = new URLSearchParams();
  if (s.presetName) p.set('robot', s.presetName);
  else if (s.urdf?.address) {
    p.set('urdf', s.urdf.address);
    if (s.urdf.base) p.set('base', s.urdf.base);
    if (s.urdf.tip && (s.urdf.tipChosen || s.urdf.leaves.length > 1)) p.set('tip', s.urdf.tip);
    p.set('dh', s.desc.convention);
  } else p.set('desc', JSON.stringify(s.desc));
  p.set('q', Array.from(s.q, String).join(','));
  p.set('units', s.units);
  p.set('view', s.cam.mode);
  p.set('cam', [s.cam.yaw, s.cam.pitch, s.cam.dist, ...s.cam.target].map((x) => String(+x.toPrecision(6))).join(','));
  p.set('frames', s.frames);
  p.set('sel', String(s.selected));
  p.set('ell', s.ellipsoid ? '1' : '0');
  p.set('rpy', s.rpyOrder);
  if (s.shownFrames && s.shownFrames.size) p.set('show', [...s.shownFrames].sort((a, b) => a - b).join(','));
  return p.toString();
}

function numberList(text, name) {
  const parts = text.split(',');
  const v = parts.map(Number);
  if (text.trim() === '' || v.some((x) => !Number.isFinite(x))) throw new Error(`${name}: not a comma-separated list of numbers ("${text.slice(0, 40)}")`);
  return v;
}

/**
 * Reads a fragment (without '#'). Returns null for an empty fragment, otherwise the parts it holds
 * ({ presetName | desc | urdf: { url, base, tip, convention }, q, units, cam, frames, selected, ellipsoid, rpyOrder }, each optional
 * except the robot). Throws an Error naming the bad part; the robot itself is checked by the core.
 */
export function decodeState(fragment) {
  if (!fragment) return null;
  const p = new URLSearchParams(fragment);
  const out = {};
  if (p.has('robot')) out.presetName = p.get('robot');
  else if (p.has('desc')) {
    try { out.desc = JSON.parse(p.get('desc')); } catch (e) { throw new Error(`desc: not valid JSON (${clip(e.message)})`); }
  } else if (p.has('urdf')) {
    // a data: address's base64 has no spaces: a space there is a '+' that a mail or chat program
    // decoded (a copied link's %2B written back as '+')
    const url = p.get('urdf');
    out.urdf = { url: /^data:/i.test(url) ? url.replace(/ /g, '+') : url, base: p.get('base') || undefined, tip: p.get('tip') || undefined };
    if (out.urdf.url.trim() === '') throw new Error('urdf: an empty URL');
    if (p.has('dh')) {
      out.urdf.convention = p.get('dh');
      if (!['standard', 'modified'].includes(out.urdf.convention)) throw new Error(`dh: "${clip(out.urdf.convention)}" (want standard or modified)`);
    }
  } else throw new Error('the link names no robot (robot=..., desc=... or urdf=...)');
  if (p.has('q')) out.q = numberList(p.get('q'), 'q');
  if (p.has('units')) {
    out.units = p.get('units');
    if (!['deg', 'rad'].includes(out.units)) throw new Error(`units: "${clip(out.units)}" (want deg or rad)`);
  }
  const mode = p.get('view') ?? undefined;
  if (mode !== undefined && !['3d', 'xy', 'xz', 'yz'].includes(mode)) throw new Error(`view: "${clip(mode)}" (want 3d, xy, xz or yz)`);
  if (p.has('cam')) {
    const c = numberList(p.get('cam'), 'cam');
    if (c.length !== 6 || c[2] <= 0) throw new Error('cam: want yaw,pitch,distance,x,y,z with distance > 0');
    out.cam = { mode: mode ?? '3d', yaw: c[0], pitch: c[1], dist: c[2], target: c.slice(3) };
  } else out.mode = mode;
  if (p.has('frames')) {
    out.frames = p.get('frames');
    if (!['none', 'ends', 'all'].includes(out.frames)) throw new Error(`frames: "${clip(out.frames)}" (want none, ends or all)`);
  }
  if (p.has('sel')) out.selected = Math.trunc(Number(p.get('sel'))) || -1;
  if (p.has('ell')) out.ellipsoid = p.get('ell') !== '0';
  if (p.has('rpy')) {
    out.rpyOrder = p.get('rpy');
    if (!['zyx', 'xyz', 'yxz'].includes(out.rpyOrder)) throw new Error(`rpy: "${clip(out.rpyOrder)}" (want zyx, xyz or yxz)`);
  }
  if (p.has('show')) {
    out.shown = numberList(p.get('show'), 'show');
    if (out.shown.some((k) => !Number.isInteger(k) || k < 0)) throw new Error('show: want frame numbers like 1,3');
  }
  return out;
}

/** Embed mode from the query string: { embed: bool, panels: Set of panel names, lock: bool }. */
export function embedOptions(search) {
  const p = new URLSearchParams(search);
  const embed = p.has('embed');
  const requested = (p.get('panels') ?? 'view,joints').split(',').map((s) => s.trim()).filter((s) => PANELS.includes(s));
  return { embed, panels: new Set(embed ? (requested.length ? requested : ['view', 'joints']) : PANELS), lock: embed && p.has('lock') };
}

/** The embed sizes the Embed dialog offers (CSS pixels of the iframe). */
export const EMBED_SIZES = [
  { name: 'column', width: 720, height: 620, label: '720 × 620 (a page column)' },
  { name: 'phone', width: 360, height: 620, label: '360 × 620 (a phone)' },
];

/** The embed address for page `pageUrl` (origin and path), fragment `fragment`, { panels: [...], lock }. */
export function embedUrl(pageUrl, fragment, { panels, lock }) {
  const chosen = PANELS.filter((p) => panels.includes(p));
  return `${pageUrl}?embed&panels=${chosen.join(',')}${lock ? '&lock' : ''}#${fragment}`;
}

const attr = (text) => String(text).replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** The <iframe> snippet for a course page: embed address `src`, `width` x `height` px, a title for screen readers. */
export function embedSnippet(src, width, height, title) {
  return `<iframe src="${attr(src)}" width="${width}" height="${height}" style="border:0; max-width:100%" title="${attr(title)}" loading="lazy"></iframe>`;
}
