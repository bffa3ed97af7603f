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
