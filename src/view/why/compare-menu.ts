import { el } from '../kit/dom';
import { COMPARE_ENTRIES, COMPARE_LABELS, MAX_COMPARE, type CompareEntry } from '../../model/compare';
import type { AppState } from '../../model/state';

/*
 * compare= from the Views group: a toggle that turns comparing on (with the schemes last chosen,
 * at first the summary slide's five) and off, and a disclosure with one checkbox per scheme or
 * rule. Each change is one intent, so Undo takes it back like any other option.
 */

/** The summary slide's schemes (issue 15): C0 to C2, through the keys or not, local or global. */
export const DEFAULT_COMPARE: readonly CompareEntry[] = ['linear', 'catmull-rom', 'natural', 'b-spline', 'monotone'];

export interface CompareMenu {
  readonly root: HTMLElement;
  render(state: AppState): void;
}

let menus = 0;

/** The entries after checking (on) or unchecking one: the order kept, a new one last. */
export function compareToggled(current: readonly CompareEntry[], entry: CompareEntry, on: boolean): CompareEntry[] {
  const rest = current.filter((e) => e !== entry);
  return on ? [...rest, entry].slice(0, MAX_COMPARE) : rest;
}

export function createCompareMenu(choose: (entries: readonly CompareEntry[]) => void): CompareMenu {
  const root = el('div', 'sl-compare-menu');
  const toggle = el('button', 'sl-button sl-toggle', 'Compare');
  toggle.type = 'button';
  toggle.dataset.control = 'compare';
  toggle.setAttribute('aria-label', 'Compare schemes on the same keys');
  const open = el('button', 'sl-button sl-compare-open', '▾');
  open.type = 'button';
  open.dataset.control = 'compare-pick';
  open.setAttribute('aria-label', 'Schemes to compare');
  open.setAttribute('aria-expanded', 'false');
  const pick = el('fieldset', 'sl-compare-pick');
  pick.id = `sl-compare-pick${++menus}`;
  open.setAttribute('aria-controls', pick.id);
  pick.hidden = true;
  pick.append(el('legend', '', `Compare (at most ${MAX_COMPARE})`));
  let current: readonly CompareEntry[] = [];
  let last: readonly CompareEntry[] = DEFAULT_COMPARE;
  const boxes = COMPARE_ENTRIES.map((entry) => {
    const label = el('label', 'sl-compare-entry');
    const box = el('input');
    box.type = 'checkbox';
    box.value = entry;
    box.dataset.control = `compare-${entry}`;
    box.addEventListener('change', () => choose(compareToggled(current, entry, box.checked)));
    label.append(box, ` ${COMPARE_LABELS[entry]}`);
    pick.append(label);
    return { entry, box };
  });
  toggle.addEventListener('click', () => choose(current.length > 0 ? [] : last));
  // A press outside the menu closes the picker, as a menu's would (composedPath: inside <spline-lookup>'s shadow root too).
  const outside = (e: Event) => {
    if (!e.composedPath().includes(root)) show(false);
  };
  const show = (on: boolean) => {
    pick.hidden = !on;
    open.setAttribute('aria-expanded', String(on));
    if (on) root.ownerDocument.addEventListener('pointerdown', outside, true);
    else root.ownerDocument.removeEventListener('pointerdown', outside, true);
  };
  open.addEventListener('click', () => show(open.getAttribute('aria-expanded') !== 'true'));
  pick.addEventListener('keydown', (e) => {
    if (e.key !== 'Escape') return;
    e.stopPropagation();
    show(false);
    open.focus();
  });
  root.append(toggle, open, pick);
  return {
    root,
    render(state) {
      current = state.compare ?? [];
      if (current.length > 0) last = current;
      toggle.setAttribute('aria-pressed', String(current.length > 0));
      const full = current.length >= MAX_COMPARE;
      for (const { entry, box } of boxes) {
        box.checked = current.includes(entry);
        box.disabled = full && !box.checked;
      }
    },
  };
}
