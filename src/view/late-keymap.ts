import { latePart, useAfterPaint } from './kit/part';
import { el } from './kit/dom';
import type { KeymapView } from './keymap';

type Keymap = typeof import('./keymap');

const keymap = latePart<Keymap>('keyboard list', 'provideKeymap');

/** Where the "?" list's code comes from (see provideLateRows): a chunk (the demo) or the module, bundled (the element). */
export const provideKeymap = (from: Keymap | (() => Promise<Keymap>)) => keymap.provide(from);

/**
 * The "?" list (keymap.ts), out of the first load: hidden until asked for, it is built a task after
 * the first paint (its hidden place aria-busy until then, so a page's ready waits for it). A "?"
 * pressed before it is there opens it when it comes; a failed load says so where it would show.
 */
export function createLateKeymap(uid: string): KeymapView {
  const stand = el('section', 'sl-keymap');
  stand.hidden = true;
  stand.setAttribute('aria-busy', 'true');
  let real: KeymapView | null = null;
  /** What the last toggle asked for while the list was not there. */
  let wanted: boolean | undefined;
  let asked = false;

  function load(): void {
    useAfterPaint(
      keymap,
      stand,
      (m) => {
        real = m.createKeymapView(uid);
        stand.replaceWith(real.root);
        if (asked) real.toggle(wanted);
      },
      (why) => {
        stand.textContent = `The keyboard list could not be loaded (${why}).`;
        stand.hidden = !(asked && wanted !== false);
      },
    );
  }
  load();

  return {
    get root() {
      return real?.root ?? stand;
    },
    toggle(show) {
      if (real) return real.toggle(show);
      asked = true;
      wanted = show ?? !(wanted ?? false);
      // A list that failed to load: the press shows why, and tries again.
      if (!stand.hasAttribute('aria-busy')) {
        stand.hidden = !wanted;
        if (wanted) load();
      }
    },
    get open() {
      return real ? real.open : asked && wanted === true;
    },
  };
}
