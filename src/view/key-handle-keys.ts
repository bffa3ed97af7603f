import type { Command } from './keyboard';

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
 * key remains, Esc lets it go; null for other keys, which go on to figureCommand (keyboard.ts).
 * With the handles (interact.ts): only a key's handle is pressed on.
 */
export function keyCommand(e: KeyboardEvent, index: number, count: number): Command | null {
  const nudge = keyNudge(e);
  if (nudge && index >= 0 && index < count) return { intent: { kind: 'nudge-key', index, dt: nudge[0], dp: nudge[1] } };
  if ((e.key === 'Delete' || e.key === 'Backspace') && count > 1) return { intent: { kind: 'remove-key', index }, release: true };
  if (e.key === 'Escape') return { action: 'release' };
  return null;
}
