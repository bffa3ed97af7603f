import { button, el, titledSection } from './kit/dom';

/** The figure's keyboard shortcuts, shown on "?" and in the README. */
export const KEYMAP: readonly [string, string][] = [
  ['← / →', 'previous / next step (when no key is selected)'],
  ['Home / End', 'first / last step'],
  ['Space', 'play / pause t'],
  ['[ / ]', 'move t by 0.1 (Shift: by 1)'],
  ['Tab', 'select the next key on the plot'],
  ['Tab, Enter (first in the figure)', 'skip to the plot’s keys'],
  ['Enter on a released key', 'select it again'],
  ['Arrow keys', 'move the selected key by 0.1 (Shift: by 1)'],
  ['Delete', 'remove the selected key'],
  ['Esc', 'release the selected key (it keeps focus) / close this list'],
  ['Ctrl+Z', 'undo'],
  ['Ctrl+Shift+Z, Ctrl+Y', 'redo'],
  ['Alt or Shift while dragging', 'move off the 0.1 grid'],
  ['Drag b₁ or b₂', 'set the key’s handle slope (an auto key becomes aligned: the other side follows)'],
  ['Shift while dragging b₁ or b₂', 'break an aligned key’s handles (or align a broken key’s) for this drag'],
  ['Alt while dragging b₁ or b₂', 'move the handle in time too: its weight, 0.05 to 0.95 of the segment'],
  ['↑ / ↓ on b₁ or b₂', 'move the handle up / down: its slope by 0.1 (Shift: by 1)'],
  ['Alt+← / Alt+→ on b₁ or b₂', 'move the handle earlier / later: its weight by 0.05'],
  ['B on b₁ or b₂', 'break or align the key’s handles'],
  ['A or Delete on b₁ or b₂', 'give the key’s handles back to the rule (auto)'],
  ['?', 'show / hide this list'],
];

export interface KeymapView {
  readonly root: HTMLElement;
  toggle(show?: boolean): void;
  readonly open: boolean;
}

export function createKeymapView(uid: string): KeymapView {
  const root = titledSection('sl-keymap', `${uid}-keymap-title`, 'Keyboard');
  root.hidden = true;
  const close = button('Close', '', () => toggle(false));
  const dl = el('dl');
  for (const [k, what] of KEYMAP) {
    const dt = el('dt');
    dt.append(el('kbd', '', k));
    dl.append(dt, el('dd', '', what));
  }
  root.append(dl, close);
  /** What had focus when the list opened: focus goes back there when it closes. */
  let opener: HTMLElement | SVGElement | null = null;
  function toggle(show?: boolean): void {
    const open = show ?? root.hidden;
    if (open === !root.hidden) return;
    const active = (root.getRootNode() as Document | ShadowRoot).activeElement as HTMLElement | SVGElement | null;
    root.hidden = !open;
    if (open) {
      opener = active;
      close.focus();
    } else if (opener?.isConnected && (!active || root.contains(active) || active === root.ownerDocument.body)) {
      opener.focus();
    }
  }
  return {
    root,
    toggle,
    get open() {
      return !root.hidden;
    },
  };
}
