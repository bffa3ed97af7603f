import type { HandleSide } from '../model/key-edits';
import type { Intent } from '../model/intent';

/** ↑/↓ move a handle by this much slope (dp/dt), Shift ten times as much; Alt+←/→ its weight by WEIGHT_STEP. */
export const SLOPE_STEP = 0.1;
export const WEIGHT_STEP = 0.05;

/**
 * A key press on key i's `side` handle. The keys move the square the way the arrow points:
 * ↑ raises it (the out handle's slope grows, the in handle's falls, as b2 = p_i − slope·w·h),
 * Alt+→ moves it later in time (the out handle's weight grows, the in handle's falls).
 * B breaks or aligns the key's handles; A, Delete or Backspace give them back to the rule.
 * Null for other keys: they go on to the figure (← → steps, Ctrl+Z undo).
 */
export function handleCommand(e: KeyboardEvent, index: number, side: HandleSide): Intent | null {
  if (e.ctrlKey || e.metaKey) return null;
  const toward = side === 'out' ? 1 : -1;
  const up = (by: number): Intent => ({ kind: 'nudge-handle', index, side, dSlope: toward * by * (e.shiftKey ? 10 : 1) * SLOPE_STEP, dWeight: 0 });
  const later = (by: number): Intent => ({ kind: 'nudge-handle', index, side, dSlope: 0, dWeight: toward * by * WEIGHT_STEP });
  switch (e.key) {
    case 'ArrowUp':
      return e.altKey ? null : up(1);
    case 'ArrowDown':
      return e.altKey ? null : up(-1);
    case 'ArrowLeft':
      return e.altKey ? later(-1) : null;
    case 'ArrowRight':
      return e.altKey ? later(1) : null;
    case 'b':
    case 'B':
      return e.altKey ? null : { kind: 'toggle-handles', index };
    case 'a':
    case 'A':
    case 'Delete':
    case 'Backspace':
      return e.altKey ? null : { kind: 'key-handles', index, mode: 'auto' };
    default:
      return null;
  }
}
