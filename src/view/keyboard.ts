import type { Intent } from '../model/intent';
import type { Action } from './action';

/** A key press, read: a change of state to ask for, or something for the figure to do (see keymap.ts for the list). */
export type Command =
  /** `release`: the selected key is let go first, because it is being removed. */
  | { readonly intent: Intent; readonly release?: boolean }
  | { readonly action: Action };

const TYPING = new Set(['INPUT', 'TEXTAREA', 'SELECT']);

/** A keydown that reached the figure root, as a command; null when the figure leaves it to the page. */
export function figureCommand(e: KeyboardEvent): Command | null {
  const target = e.composedPath()[0] as HTMLElement | undefined;
  const tag = target?.tagName ?? '';
  const typing = TYPING.has(tag) || target?.isContentEditable === true;
  const mod = e.ctrlKey || e.metaKey;
  const k = e.key.toLowerCase();
  if (mod && !e.altKey && (k === 'z' || k === 'y')) {
    // In a text field the browser's own undo edits the text.
    if (typing) return null;
    return { action: k === 'y' || e.shiftKey ? 'redo' : 'undo' };
  }
  if (e.key === 'Escape') return { action: 'escape' };
  if (typing || mod || e.altKey) return null;
  const onButton = tag === 'BUTTON' || target?.getAttribute('role') === 'button';
  switch (e.key) {
    case 'ArrowLeft':
      return { intent: { kind: 'step', by: -1 } };
    case 'ArrowRight':
      return { intent: { kind: 'step', by: 1 } };
    case 'Home':
      return { intent: { kind: 'goto-step', step: 1 } };
    case 'End':
      return { intent: { kind: 'goto-step', step: 4 } };
    case ' ':
      return onButton ? null : { action: 'play' };
    case '[':
    case '{':
      return { intent: { kind: 'nudge-t', by: e.shiftKey ? -1 : -0.1 } };
    case ']':
    case '}':
      return { intent: { kind: 'nudge-t', by: e.shiftKey ? 1 : 0.1 } };
    case '?':
      return { action: 'help' };
    default:
      return null;
  }
}

/** Arrow keys on a selected key: [dt, dp] in grid steps, or null for other keys. */
function keyNudge(e: KeyboardEvent): [number, number] | null {
  const s = e.shiftKey ? 1 : 0.1;
  switch (e.key) {
    case 'ArrowLeft':
      return [-s, 0];
    case 'ArrowRight':
      return [s, 0];
    case 'ArrowUp':
      return [0, s];
    case 'ArrowDown':
      return [0, -s];
    default:
      return null;
  }
}

/**
 * A keydown on key i's handle (of `count` keys): arrows move it, Delete removes it while another
 * key remains, Esc lets it go; null for other keys, which go on to figureCommand.
 */
export function keyCommand(e: KeyboardEvent, index: number, count: number): Command | null {
  const nudge = keyNudge(e);
  if (nudge && index >= 0 && index < count) return { intent: { kind: 'nudge-key', index, dt: nudge[0], dp: nudge[1] } };
  if ((e.key === 'Delete' || e.key === 'Backspace') && count > 1) return { intent: { kind: 'remove-key', index }, release: true };
  if (e.key === 'Escape') return { action: 'release' };
  return null;
}
