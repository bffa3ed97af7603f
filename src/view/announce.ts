import { el } from './kit/dom';

export interface Alert {
  readonly root: HTMLElement;
  /** Replace the messages from one source: the page (URL, attributes, export), the key table's cells, or a part's code that did not load (a scheme's, the b1/b2 controls', the keys' handles'). */
  show(source: 'page' | 'table' | 'schemes' | 'handles' | 'interaction', messages: readonly string[]): void;
}

/** The figure's role="alert" list: the page's messages first, then a load's, then the table's. */
export function createAlert(): Alert {
  const root = el('div', 'sl-alert');
  root.setAttribute('role', 'alert');
  const shown = { page: [] as readonly string[], table: [] as readonly string[], schemes: [] as readonly string[], handles: [] as readonly string[], interaction: [] as readonly string[] };
  return {
    root,
    show(source, messages) {
      shown[source] = messages;
      root.replaceChildren(...[...shown.page, ...shown.schemes, ...shown.interaction, ...shown.handles, ...shown.table].map((m) => el('p', '', m)));
    },
  };
}

export interface Narration {
  readonly root: HTMLElement;
  /** Speak the current step, once the figure has been still for a moment. */
  say(text: string): void;
  destroy(): void;
}

/** The aria-live region: a drag or a playing t would otherwise be read out at every frame. */
export function createNarration(win: Window): Narration {
  const root = el('div', 'sl-visually-hidden sl-live');
  root.setAttribute('aria-live', 'polite');
  let timer = 0;
  return {
    root,
    say(text) {
      win.clearTimeout(timer);
      timer = win.setTimeout(() => (root.textContent = text), 350);
    },
    destroy: () => win.clearTimeout(timer),
  };
}
