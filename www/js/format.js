// Numbers in and out of the page's fields: formatting with fixed decimals (values that would print
// as zero shown as "0", never "-0.0000"; units beside the number), parsing what a student types
// ("pi/2", always radians), and marking a field whose text does not parse.

export const DEG = Math.PI / 180;

/** `x` with `decimals` fixed decimals; anything that would round to zero prints as "0". */
export function fmt(x, decimals = 4) {
  if (x === null || x === undefined || Number.isNaN(x)) return '—';
  if (x === Infinity) return '∞';
  if (x === -Infinity) return '−∞';
  if (Math.abs(x) < 0.5 * 10 ** -decimals) return '0';
  return x.toFixed(decimals).replace('-', '−');
}

/** An angle (radians in) in the page's display unit. */
export function fmtAngle(rad, units, decimals) {
  return units === 'deg' ? `${fmt(rad / DEG, decimals ?? 2)}°` : `${fmt(rad, decimals ?? 4)} rad`;
}

/** A number in scientific notation when it is very large or very small (condition numbers, det). */
export function fmtSci(x, digits = 3) {
  if (x === null || x === undefined || Number.isNaN(x)) return '—';
  if (!Number.isFinite(x)) return '∞';
  if (x === 0) return '0';
  const a = Math.abs(x);
  if (a >= 1e-3 && a < 1e5) return fmt(x, digits + 1);
  // every minus sign, the mantissa's and the exponent's, as the typographic one
  return x.toExponential(digits - 1).replace(/-/g, '−');
}

/** A robot's name as the page and the element show it: at most 60 characters (a link may carry any). */
export function robotName(name) {
  return clip(name, 60);
}

/** At most `max` characters of `text` (a value echoed back in a message), "…" marking a cut. */
export function clip(text, max = 200) {
  const t = String(text);
  return t.length > max ? `${t.slice(0, max)}…` : t;
}

/** `text` ended as a sentence: a full stop added unless it already ends in one, or in ? ! or …. */
export function sentence(text) {
  return /[.?!…]$/.test(text) ? text : `${text}.`;
}

/** A number as the text of an editable cell: short, exact enough to read back (6 decimals). */
export function cellText(x) {
  if (!Number.isFinite(x)) return String(x);
  const s = String(+x.toFixed(6));
  return s === '-0' ? '0' : s;
}

/**
 * Reads the text of a numeric cell. Accepts numbers and simple arithmetic with `pi`
 * ("pi/2", "-3*pi/4", "0.4318", "1e-3"). Returns { value } or { error } (never throws).
 */
export function parseNumber(text) {
  const src = String(text).trim().toLowerCase().replace(/π/g, 'pi').replace(/−/g, '-');
  if (src === '') return { error: 'empty: type a number' };
  // "--1" or "+-1" is a typo far more often than a double negation: say so instead of guessing
  if (/[-+]\s*[-+]/.test(src)) return { error: `two signs in a row in "${clip(String(text).trim(), 40)}": keep one` };
  let i = 0, depth = 0;
  const peek = () => src[i];
  const skip = () => { while (src[i] === ' ') i++; };
  const fail = (msg) => { throw new Error(msg); };
  function atom() {
    skip();
    if (peek() === '(') {
      // (a page of "(((…" had overflowed the call stack: "Maximum call stack size exceeded")
      if (++depth > MAX_PARENTHESES) fail(`more than ${MAX_PARENTHESES} parentheses inside one another`);
      i++; const v = sum(); skip(); if (peek() !== ')') fail('missing ")"'); i++; depth--; return v;
    }
    if (peek() === '-') { i++; return -atom(); }
    if (peek() === '+') { i++; return atom(); }
    if (src.startsWith('pi', i)) { i += 2; return Math.PI; }
    const m = /^(\d+\.?\d*|\.\d+)(e[-+]?\d+)?/.exec(src.slice(i));
    if (!m) fail(`not a number: "${clip(String(text).trim(), 40)}"`);
    i += m[0].length;
    return Number(m[0]);
  }
  function product() {
    let v = atom();
    for (;;) {
      skip();
      if (peek() === '*') { i++; v *= atom(); } else if (peek() === '/') {
        i++;
        const d = atom();
        if (d === 0) fail('division by zero');
        v /= d;
      } else if (src.startsWith('pi', i)) { v *= atom(); } else return v;
    }
  }
  function sum() {
    let v = product();
    for (;;) {
      skip();
      if (peek() === '+') { i++; v += product(); } else if (peek() === '-') { i++; v -= product(); } else return v;
    }
  }
  try {
    const v = sum();
    skip();
    if (i < src.length) fail(`not a number: "${clip(String(text).trim(), 40)}"`);
    if (!Number.isFinite(v)) fail(Number.isNaN(v) ? 'not a number (the expression has no value)' : 'too large: beyond the largest number (about 1.8e308)');
    return { value: v };
  } catch (e) {
    // "0,5": a decimal comma, as many locales write it
    if (/^[-+]?\d*,\d+$/.test(src)) return { error: `not a number: "${clip(String(text).trim(), 40)}": write decimals with a point (${src.replace(',', '.')})` };
    return { error: e.message };
  }
}

/** The most parentheses inside one another that a cell's expression may have. */
const MAX_PARENTHESES = 50;

/** The largest angle a cell takes, in radians: ten turns (beyond, it is surely a typo). */
export const MAX_CELL_ANGLE = 20 * Math.PI;
/** The largest length a cell takes: 10 km in metres, 10 m in millimetres. */
export const MAX_CELL_LENGTH = 1e4;

/**
 * Reads a cell holding an angle (`angle` true) or a length, to radians / metres. `pi` always means
 * radians: an angle cell whose text contains pi is read in radians whatever the display unit, and
 * comes back with a `note` giving its value in that unit ("= 90°"); any other angle is read in
 * `units` ('deg' or 'rad'). An angle beyond ten turns or a length beyond 10 000 is refused: a
 * finite but absurd number, such as "1e4" or "1e40" on the way to typing "1e400", would otherwise
 * move the arm there as it is typed. Returns { value, note? } or { error } (never throws).
 */
export function readCell(text, angle, units) {
  const r = parseNumber(text);
  if (r.error) return r;
  if (!angle) {
    if (Math.abs(r.value) > MAX_CELL_LENGTH) return { error: `too large: at most ${MAX_CELL_LENGTH} (the robot's length unit, metres or millimetres)` };
    // pi in a length is the number 3.14159…: said, as an angle cell says its degrees
    return /pi|π/i.test(String(text)) ? { value: r.value, note: `= ${cellText(r.value)} (a length)` } : r;
  }
  const pi = /pi|π/i.test(String(text));
  const value = pi || units !== 'deg' ? r.value : r.value * DEG;
  if (Math.abs(value) > MAX_CELL_ANGLE) {
    const most = units === 'deg' ? `${cellText(MAX_CELL_ANGLE / DEG)}°` : `${cellText(MAX_CELL_ANGLE)} rad`;
    return { error: `too large: at most ±${most} (ten turns)` };
  }
  if (!pi) return { value };
  return { value, note: units === 'deg' ? `= ${cellText(value / DEG)}°` : `= ${cellText(value)} rad` };
}

/**
 * Writes `value` (radians for an angle) into a form field `f` ({ input, msg, angle }) at 6
 * decimals in `units`, clearing its mark, and remembers the exact value for readField.
 */
export function writeField(f, value, units) {
  f.input.value = String(+(f.angle && units === 'deg' ? value / DEG : value).toFixed(6));
  f.written = { text: f.input.value, value };
  markInvalid(f.input, f.msg, null);
}

/**
 * A form field's value as readCell reads its text in `units`; while the text is what writeField
 * wrote, the exact value written (a units switch back and forth through 6 decimals had drifted 45°
 * to 44.999991°).
 */
export function readField(f, units) {
  return f.written && f.written.text === f.input.value ? { value: f.written.value } : readCell(f.input.value, f.angle, units);
}

/** Shows `note` (a reading of the cell, not an error) in `msg` beside `input`, or clears it. */
export function markNote(input, msg, note) {
  if (!note) return markInvalid(input, msg, null);
  input.removeAttribute('aria-invalid');
  msg.classList.add('note');
  // a note ("= 90°") is read out politely, after what the reader is saying; the same words
  // again (each keystroke in a pi cell, every base and tool field redrawn) are not read again
  msg.setAttribute('role', 'status');
  if (msg.textContent !== note) msg.textContent = note;
  msg.hidden = false;
}

/** Element (row i, column j) of a column-major 4x4 at `offset` in `m`. */
export function at4(m, i, j, offset = 0) {
  return m[offset + 4 * j + i];
}

const SUB = '₀₁₂₃₄₅₆₇₈₉';
/** A whole number in Unicode subscript digits (q₁, A₁₂). */
export const subscript = (n) => String(n).split('').map((c) => SUB[+c] ?? c).join('');

/** Marks `input` invalid with `message` shown in the element `msg`, or clears both (message null). */
export function markInvalid(input, msg, message) {
  msg.classList.remove('note');
  if (message) {
    input.setAttribute('aria-invalid', 'true');
    // read out as it appears (aria-describedby alone is read only when the field gains focus)
    msg.setAttribute('role', 'alert');
    // the same words again (a table redrawn around a pending cell) are not a new alert
    if (msg.textContent !== message) msg.textContent = message;
    msg.hidden = false;
  } else {
    input.removeAttribute('aria-invalid');
    msg.textContent = '';
    msg.hidden = true;
  }
}

/** The link transform of each DH convention, as the DH tables print it above themselves. */
export const FORMULA = {
  standard: 'Standard DH: Aᵢ = Rz(θᵢ) · Tz(dᵢ) · Tx(aᵢ) · Rx(αᵢ)',
  modified: 'Modified DH (Craig): Aᵢ = Rx(αᵢ₋₁) · Tx(aᵢ₋₁) · Rz(θᵢ) · Tz(dᵢ)',
};

/** A small positive number for a sentence: fixed digits down to 0.001, then powers of ten. */
const tiny = (x) => (x === 0 || x >= 1e-3 ? fmt(x, 4) : x.toExponential(1).replace('-', '−'));

/**
 * One plain sentence for an IK solve that did not reach its target, by the core's status and its
 * closest `residual` ({ position, orientation } in metres and radians): when the solver came
 * within a millimetre and a milliradian (an arm that cannot hold this orientation here, as a lift
 * axis a few microradians off vertical), how near, rather than "no way".
 */
export function unreachedSentence(status, residual) {
  if (status === 'unreachable') return 'Out of reach: the arm cannot get the tool to this target.';
  if (status === 'outsideLimits') return 'Out of reach within the joint limits.';
  const { position, orientation } = residual ?? {};
  if (position < 1e-3 && orientation < 1e-3) {
    return `Not reached exactly: the closest pose the solver found is ${tiny(position * 1000)} mm and ${tiny(orientation / DEG)}° away.`;
  }
  return 'Not reached: the solver found no way to this target.';
}

/**
 * A description as JSON text that reads like the table: one link per line, one matrix row per
 * line (JSON.stringify with indentation puts every number on its own line).
 */
export function descriptionJson(desc) {
  const one = (v) => {
    if (Array.isArray(v)) return `[${v.map(one).join(', ')}]`;
    if (v && typeof v === 'object') return `{ ${Object.entries(v).map(([k, x]) => `${JSON.stringify(k)}: ${one(x)}`).join(', ')} }`;
    return JSON.stringify(v);
  };
  const lines = Object.entries(desc).map(([key, value]) => {
    const name = JSON.stringify(key);
    if (Array.isArray(value) && value.length && typeof value[0] === 'object') {
      return `  ${name}: [\n${value.map((v) => `    ${one(v)}`).join(',\n')}\n  ]`;
    }
    if (value && typeof value === 'object' && !Array.isArray(value)) {
      const inner = Object.entries(value).map(([k, v]) => `    ${JSON.stringify(k)}: ${one(v)}`);
      return `  ${name}: {\n${inner.join(',\n')}\n  }`;
    }
    return `  ${name}: ${one(value)}`;
  });
  return `{\n${lines.join(',\n')}\n}\n`;
}
