// Joint controls: per joint a labelled range slider within its limits plus a number field, and
// the robot's named configurations (qz, qr, qn, ...) as buttons.

import { DEG, readCell, subscript, markInvalid, markNote } from './format.js';

/** The longest joint name (characters) that the label column beside the sliders shows whole. */
export const LONG_NAME = 13;

/** Slider bounds of a joint in radians or metres (a joint without limits gets ±180° / ±1 m). */
export function sliderBounds(link) {
  if (link.qlim && Number.isFinite(link.qlim[0]) && Number.isFinite(link.qlim[1])) return link.qlim;
  return link.joint === 'P' ? [-1, 1] : [-Math.PI, Math.PI];
}

/**
 * Joint values as the page shows them: a revolute joint with limits turned by whole turns into
 * them where that is possible (else to the turn nearest them), one without limits wrapped into (-pi, pi], so that its slider
 * (±180°) can show it; prismatic joints as they are. The same pose (a revolute joint is periodic).
 */
export function wrapToRange(q, links) {
  const turn = 2 * Math.PI;
  return Float64Array.from(q, (x, i) => {
    const link = links[i];
    if (!link || link.joint !== 'R' || !Number.isFinite(x)) return x;
    if (!link.qlim) return x - turn * Math.ceil((x - Math.PI) / turn);
    const [lo, hi] = link.qlim;
    if (x >= lo && x <= hi) return x;
    // the whole turn that lands inside [lo, hi], if there is one; otherwise the turn nearest
    // the range (a Panda solution's q4 beyond its limits read -281.9° where 78.1° is nearer)
    const y = x + turn * Math.ceil((lo - x) / turn);
    if (y <= hi) return y;
    return lo - (y - turn) < y - hi ? y - turn : y;
  });
}

/**
 * Lays out the URDF joint names of `panel` (a joints panel, its rows `.joint` with a `label`):
 * beside their sliders while each shows whole there, else each on a line of its own above its
 * slider (class `joints-long`). `named`: whether the labels are URDF names (q₁, q₂, ... always fit);
 * `long`: whether a name is too long to try beside (over LONG_NAME characters). Checked again
 * whenever the panel's width changes: a 720 px embed's column cut the Panda's seven names to
 * "panda_…" alike.
 */
export function layOutNames(panel, named, long) {
  panel.namesLayout = { named, long };
  const check = () => {
    const { named, long } = panel.namesLayout;
    panel.classList.remove('joints-long');
    const cut = named && (long || [...panel.querySelectorAll('.joint label')].some((l) => l.scrollWidth > l.clientWidth + 1));
    panel.classList.toggle('joints-long', cut);
  };
  check();
  if (!panel.namesObserver && typeof ResizeObserver === 'function') {
    let width = panel.clientWidth;
    panel.namesObserver = new ResizeObserver(() => {
      if (panel.clientWidth === width) return; // (its own height changes when the names move)
      width = panel.clientWidth;
      check();
    });
    panel.namesObserver.observe(panel);
  }
}

export function createJoints(els, app) {
  let rows = [];

  const display = (x, link) => (link.joint === 'R' && app.units === 'deg' ? x / DEG : x);
  const internal = (x, link) => (link.joint === 'R' && app.units === 'deg' ? x * DEG : x);
  const decimals = (link) => (link.joint === 'R' && app.units === 'deg' ? 2 : 4);
  const unit = (link) => (link.joint === 'P' ? 'm' : app.units === 'deg' ? '°' : 'rad');

  // the URDF's joint names, for a robot read from a URDF (else null: q₁, q₂, ...)
  const names = () => app.urdf?.jointNames ?? null;

  function render() {
    const desc = app.desc;
    els.joints.textContent = '';
    els.joints.classList.toggle('joints-named', Boolean(names()));
    rows = desc.links.map((link, i) => {
      const [lo, hi] = sliderBounds(link);
      const div = document.createElement('div');
      div.className = 'joint';
      const id = `q-range-${i}`;
      const label = document.createElement('label');
      label.htmlFor = id;
      const kind = link.joint === 'R' ? 'revolute' : 'prismatic';
      const name = names()?.[i];
      label.textContent = name ?? `q${subscript(i + 1)} ${link.joint}`;
      label.title = name ? `${name}: q${subscript(i + 1)}, ${kind} joint (its URDF name)` : `${kind} joint`;
      const range = document.createElement('input');
      range.type = 'range';
      range.id = id;
      // the slider's steps count down from the upper limit, so that its end (End, or a drag all
      // the way) is that limit exactly (from the lower one, a Puma joint's +-1.570796325 rad ended
      // at 89.9°); its first step, at or just below the lower limit, is held at it (input below)
      const step = link.joint === 'R' && app.units === 'deg' ? 0.1 : 0.001;
      const top = display(hi, link);
      range.min = String(top - step * Math.ceil((top - display(lo, link)) / step - 1e-9));
      range.max = String(top + step * 1e-6); // (a hair above: the browser counts the steps in floating point)
      range.step = String(step);
      range.setAttribute('aria-label', `Joint ${i + 1}${name ? ` ${name}` : ''} (${kind}) in ${link.joint === 'P' ? 'metres' : app.units === 'deg' ? 'degrees' : 'radians'}`);
      const num = document.createElement('input');
      num.type = 'text';
      num.inputMode = 'decimal';
      num.setAttribute('aria-label', `Joint ${i + 1}${name ? ` ${name}` : ''} value in ${link.joint === 'P' ? 'metres' : app.units === 'deg' ? 'degrees' : 'radians'}`);
      const msg = document.createElement('span');
      msg.className = 'cell-msg';
      msg.hidden = true;
      msg.id = `q-msg-${i}`;
      num.setAttribute('aria-describedby', msg.id);
      const numWrap = document.createElement('span');
      numWrap.className = 'num';
      numWrap.append(num, msg);
      const ends = document.createElement('div');
      ends.className = 'range-ends';
      ends.innerHTML = `<span>${(+display(lo, link).toFixed(decimals(link))).toString()} ${unit(link)}</span><span>${(+display(hi, link).toFixed(decimals(link))).toString()} ${unit(link)}</span>`;
      // row.rangeText, row.numText: what each control shows, as update() would write it (null:
      // not known, the user typed), so that update() compares strings it keeps, not the DOM's
      const row = { range, num, msg, link, rangeText: null, numText: null };
      range.addEventListener('input', () => {
        const q = Float64Array.from(app.q);
        const v = Number(range.value);
        q[i] = v > top - step / 2 ? hi : Math.min(Math.max(internal(v, link), lo), hi);
        // the slider stands at q[i] now (its own rounding of the same value)
        row.rangeText = String(display(q[i], link));
        app.setQ(q, { edit: { label: `joint ${i + 1}`, group: `q${i}` } });
      });
      num.addEventListener('input', () => {
        row.numText = null;
        const r = readCell(num.value, link.joint === 'R', app.units);
        if (r.error) { markInvalid(num, msg, r.error); return; }
        markNote(num, msg, r.note);
        const q = Float64Array.from(app.q);
        q[i] = r.value;
        app.setQ(q, { edit: { label: `joint ${i + 1}`, group: `q${i}` } });
      });
      num.addEventListener('change', () => { if (!num.hasAttribute('aria-invalid')) update(); });
      div.append(label, range, numWrap, ends);
      els.joints.appendChild(div);
      return row;
    });
    // names the label column cannot show whole get a line of their own above their slider
    layOutNames(els.joints, Boolean(names()), Boolean(names()?.some((n) => n.length > LONG_NAME)));
    renderConfigs();
  }

  function renderConfigs() {
    els.configs.textContent = '';
    const configs = app.robot.configurations();
    const names = Object.keys(configs);
    if (!names.length) return;
    const span = document.createElement('span');
    span.className = 'muted';
    span.textContent = 'Named configurations:';
    els.configs.appendChild(span);
    for (const name of names) {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = name;
      b.dataset.config = name;
      b.title = `q = [${Array.from(configs[name], (x) => +x.toFixed(4)).join(', ')}] (rad / m)`;
      b.addEventListener('click', () => app.setQ(Float64Array.from(configs[name]), { fitIfOutside: true, edit: { label: `configuration ${name}` } }));
      els.configs.appendChild(b);
    }
  }

  let limitsText = '';

  /**
   * Brings the sliders and fields to app.q (leaving a field alone while the user types in it).
   * Runs every frame: it writes a control only when its text changes, and compares against the
   * text it wrote last (a range input's value getter rounds to its step, so comparing with the
   * DOM rewrote every slider every frame).
   */
  function update() {
    // the focused control of the tree the joints live in (the document, or a custom element's
    // shadow root, where document.activeElement is only the host)
    const active = els.joints.getRootNode().activeElement;
    let outside = false;
    for (let i = 0; i < rows.length; i++) {
      const r = rows[i];
      const x = app.q[i];
      const v = display(x, r.link);
      const rv = String(v);
      if (r.rangeText !== rv && active !== r.range) { r.range.value = rv; r.rangeText = rv; }
      if (active !== r.num) {
        const text = (+v.toFixed(decimals(r.link))).toString();
        if (r.numText !== text) {
          if (r.num.value !== text) r.num.value = text;
          r.numText = text;
          // a message or note left by what the user typed goes with the text it was about
          if (!r.msg.hidden || r.num.hasAttribute('aria-invalid')) markInvalid(r.num, r.msg, null);
        }
      }
      if (r.link.qlim && (x < r.link.qlim[0] - 1e-12 || x > r.link.qlim[1] + 1e-12)) outside = true;
    }
    const text = outside ? limitsSentence() : '';
    if (text !== limitsText) {
      limitsText = text;
      els.limits.hidden = !outside;
      els.limits.textContent = text;
    }
  }

  /** The note under the sliders naming the joints outside their limits. */
  function limitsSentence() {
    const outside = rows.map((r, i) => [r, i]).filter(([r, i]) => r.link.qlim && (app.q[i] < r.link.qlim[0] - 1e-12 || app.q[i] > r.link.qlim[1] + 1e-12));
    const show = (x, link) => `${(+display(x, link).toFixed(decimals(link))).toString()}${link.joint === 'P' ? ' m' : app.units === 'deg' ? '°' : ' rad'}`;
    return `Outside the joint limits (the slider stops at the limit): ${outside.map(([r, i]) => `${names()?.[i] ? `${names()[i]} (q${subscript(i + 1)})` : `q${subscript(i + 1)}`} = ${show(app.q[i], r.link)}, limits [${show(r.link.qlim[0], r.link)}, ${show(r.link.qlim[1], r.link)}]`).join('; ')}.`;
  }

  return { render, update };
}
