// Undo and redo for the page's edits: a list of the arm's states (description, q, preset, URDF) and the
// position in it. Every edit commits the state it produced; edits of one kind in a row (typing in
// one cell, dragging one slider, one IK drag) within `COALESCE_MS` merge into one step, so that
// undo goes back a whole edit, not a keystroke. Pure data, no DOM.

const COALESCE_MS = 1500;

/**
 * A state to store: what undo gives back (the view, units and panels are not edits). `urdf` is the
 * page's record of a URDF robot (urdf.js readUrdf: plain data, never changed once made), or null
 * for a DH robot: undoing a cell edit of a URDF robot brings that record back with its table.
 */
export function snapshotOf(app) {
  return { desc: descText(app.desc), q: Array.from(app.q), presetName: app.presetName ?? null, urdf: app.urdf ?? null };
}

// A slider drag commits a state every frame, always of the same description: its JSON is made
// once per description object (the page replaces app.desc on every edit, never changes it in place).
const descTexts = new WeakMap();
function descText(desc) {
  if (desc === null || typeof desc !== 'object') return JSON.stringify(desc);
  let text = descTexts.get(desc);
  if (text === undefined) { text = JSON.stringify(desc); descTexts.set(desc, text); }
  return text;
}

const sameState = (a, b) => a.desc === b.desc && a.presetName === b.presetName && (a.urdf ?? null) === (b.urdf ?? null) && a.q.length === b.q.length && a.q.every((x, i) => x === b.q[i]);

export function createHistory(limit = 200) {
  let entries = [];
  let index = -1;
  let last = { group: null, time: 0 };

  return {
    /** Starts over from `state` (no undo before it). */
    reset(state) {
      entries = [{ state, label: 'start' }];
      index = 0;
      last = { group: null, time: 0 };
    },
    /**
     * Records `state`, the result of an edit named `label`. `group` names edits that merge when
     * they follow each other (e.g. 'cell:2:a'); null for an edit that is always its own step.
     */
    commit(state, label, group = null, now = Date.now()) {
      if (index < 0) { this.reset(state); return; }
      if (sameState(entries[index].state, state)) return;
      const merge = group !== null && group === last.group && now - last.time < COALESCE_MS && index > 0;
      last = { group, time: now };
      if (merge) { entries[index] = { state, label }; entries.length = index + 1; return; }
      entries.length = index + 1;
      entries.push({ state, label });
      if (entries.length > limit) entries.shift();
      index = entries.length - 1;
    },
    /** The state before the current one (and moves there), or null. */
    undo() {
      if (index <= 0) return null;
      const undone = entries[index].label;
      index -= 1;
      last = { group: null, time: 0 };
      return { state: entries[index].state, label: undone };
    },
    /** The state after the current one (and moves there), or null. */
    redo() {
      if (index >= entries.length - 1) return null;
      index += 1;
      last = { group: null, time: 0 };
      return { state: entries[index].state, label: entries[index].label };
    },
    /** Labels of the step undo would take back and the one redo would do again (or null). */
    next() {
      return { undo: index > 0 ? entries[index].label : null, redo: index < entries.length - 1 ? entries[index + 1].label : null };
    },
  };
}
