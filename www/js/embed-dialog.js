// The Embed dialog: which panels, the iframe's size (presets or typed), whether the robot is
// locked (no chooser in the embed), a live preview (an iframe of the embed address at that size,
// scaled down when the dialog is narrower) and the snippet to copy into a course page.

import { PANELS, EMBED_SIZES, embedUrl, embedSnippet, encodeState } from './url-state.js';
import { markInvalid, robotName } from './format.js';

const PANEL_LABELS = { view: 'view (the drawing)', joints: 'joints (sliders)', table: 'DH table', pose: 'tool pose', jacobian: 'Jacobian', ik: 'inverse kinematics', transforms: 'transforms' };
const MIN_SIZE = 200, MAX_SIZE = 2000;

export function createEmbedDialog(app) {
  const $ = (id) => document.getElementById(id);
  const dialog = $('embed-dialog');
  const panelBox = $('embed-panels'), sizeBox = $('embed-sizes');
  const width = $('embed-width'), height = $('embed-height'), sizeMsg = $('embed-size-msg');
  const lock = $('embed-lock'), snippet = $('embed-snippet'), preview = $('embed-preview'), copyMsg = $('embed-copy-msg');
  let previewTimer = 0;

  for (const name of PANELS) {
    const label = document.createElement('label');
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.name = 'embed-panel';
    box.value = name;
    box.checked = name === 'view' || name === 'joints';
    label.append(box, ` ${PANEL_LABELS[name]}`);
    panelBox.appendChild(label);
  }
  for (const size of [...EMBED_SIZES, { name: 'custom', label: 'custom (type the size below)' }]) {
    const label = document.createElement('label');
    const radio = document.createElement('input');
    radio.type = 'radio';
    radio.name = 'embed-size';
    radio.value = size.name;
    radio.checked = size.name === 'column';
    label.append(radio, ` ${size.label}`);
    sizeBox.appendChild(label);
  }

  /** The chosen size { width, height }, or { error } for a typed size out of range. */
  function chosenSize() {
    const name = dialog.querySelector('input[name=embed-size]:checked').value;
    const preset = EMBED_SIZES.find((s) => s.name === name);
    if (preset) return { width: preset.width, height: preset.height };
    const w = Number(width.value.trim()), h = Number(height.value.trim());
    for (const [v, field] of [[w, 'width'], [h, 'height']]) {
      if (!Number.isInteger(v) || v < MIN_SIZE || v > MAX_SIZE) return { error: `${field}: a whole number of pixels from ${MIN_SIZE} to ${MAX_SIZE}`, field };
    }
    return { width: w, height: h };
  }

  function chosenPanels() {
    return [...panelBox.querySelectorAll('input:checked')].map((b) => b.value);
  }

  /** Rewrites the snippet (at once) and the preview (after a short pause, it loads a page). */
  function update() {
    const size = chosenSize();
    const custom = dialog.querySelector('input[name=embed-size]:checked').value === 'custom';
    width.disabled = height.disabled = !custom;
    if (size.error) {
      // the message written only when it changes: a checkbox ticked meanwhile is no new alert
      const bad = size.field === 'width' ? width : height;
      (bad === width ? height : width).removeAttribute('aria-invalid');
      markInvalid(bad, sizeMsg, size.error);
      return; // the last good snippet and preview stay
    }
    markInvalid(width, sizeMsg, null);
    height.removeAttribute('aria-invalid');
    if (!custom) { width.value = String(size.width); height.value = String(size.height); }
    let panels = chosenPanels();
    if (!panels.length) panels = ['view'];
    const src = embedUrl(`${location.origin}${location.pathname}`, encodeState(app), { panels, lock: lock.checked });
    snippet.value = embedSnippet(src, size.width, size.height, `Armature: ${robotName(app.desc.name).replace(/[<>&"]/g, '')}`);
    copyMsg.textContent = '';
    clearTimeout(previewTimer);
    previewTimer = setTimeout(() => showPreview(src, size), 250);
  }

  function showPreview(src, size) {
    const box = $('embed-preview-box');
    const room = Math.max(120, box.parentElement.clientWidth - 2);
    const scale = Math.min(1, room / size.width);
    preview.style.width = `${size.width}px`;
    preview.style.height = `${size.height}px`;
    preview.style.transform = scale < 1 ? `scale(${scale})` : '';
    box.style.width = `${Math.round(size.width * scale) + 2}px`;
    box.style.height = `${Math.round(size.height * scale) + 2}px`;
    $('embed-preview-note').textContent = `Preview at ${size.width} × ${size.height} px${scale < 1 ? `, drawn at ${Math.round(scale * 100)}% to fit here` : ' (actual size)'}.`;
    if (preview.dataset.src !== src) { preview.dataset.src = src; preview.src = src; }
  }

  dialog.addEventListener('input', (e) => { if (e.target !== snippet) update(); });
  dialog.addEventListener('change', (e) => { if (e.target !== snippet) update(); });
  $('embed-copy').addEventListener('click', async () => {
    snippet.select();
    try { await navigator.clipboard.writeText(snippet.value); copyMsg.textContent = 'Copied: paste it into the course page.'; } catch { copyMsg.textContent = 'Selected: press Ctrl+C (⌘C) to copy.'; }
  });
  dialog.addEventListener('close', () => { clearTimeout(previewTimer); preview.removeAttribute('src'); delete preview.dataset.src; });

  return {
    open() {
      // a dropped or pasted URDF too big to travel in the embed's address: it gets the derived table
      $('embed-urdf-note').hidden = !app.urdf || Boolean(app.urdf.address);
      dialog.showModal();
      update();
    },
    update,
  };
}
