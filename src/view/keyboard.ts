/** What the figure's keys do; the figure supplies the actions (see keymap.ts for the list). */
export interface KeyActions {
  step(delta: -1 | 1): void;
  goto(step: 1 | 4): void;
  play(): void;
  nudgeT(delta: number): void;
  undo(): void;
  redo(): void;
  help(): void;
  escape(): void;
}

const TYPING = new Set(['INPUT', 'TEXTAREA', 'SELECT']);

/** Handles a keydown that reached the figure root; true when it was used. */
export function figureKeydown(e: KeyboardEvent, a: KeyActions): boolean {
  const target = e.composedPath()[0] as HTMLElement | undefined;
  const tag = target?.tagName ?? '';
  const typing = TYPING.has(tag) || target?.isContentEditable === true;
  const mod = e.ctrlKey || e.metaKey;
  const k = e.key.toLowerCase();
  if (mod && !e.altKey && (k === 'z' || k === 'y')) {
    // In a text field the browser's own undo edits the text.
    if (typing) return false;
    if (k === 'y' || e.shiftKey) a.redo();
    else a.undo();
    return true;
  }
  if (e.key === 'Escape') {
    a.escape();
    return true;
  }
  if (typing || mod || e.altKey) return false;
  const onButton = tag === 'BUTTON' || target?.getAttribute('role') === 'button';
  switch (e.key) {
    case 'ArrowLeft':
      a.step(-1);
      return true;
    case 'ArrowRight':
      a.step(1);
      return true;
    case 'Home':
      a.goto(1);
      return true;
    case 'End':
      a.goto(4);
      return true;
    case ' ':
      if (onButton) return false;
      a.play();
      return true;
    case '[':
    case '{':
      a.nudgeT(e.shiftKey ? -1 : -0.1);
      return true;
    case ']':
    case '}':
      a.nudgeT(e.shiftKey ? 1 : 0.1);
      return true;
    case '?':
      a.help();
      return true;
    default:
      return false;
  }
}

/** Arrow keys on a selected key: [dt, dp] in grid steps, or null for other keys. */
export function keyNudge(e: KeyboardEvent): [number, number] | null {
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
