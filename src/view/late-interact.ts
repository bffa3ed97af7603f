import { latePart, useAfterPaint } from './kit/part';
import type { Interaction, InteractHandlers } from './interact';
import { loadEdits } from './late-edits';

type Interact = typeof import('./interact');

const interact = latePart<Interact>('pointer and keyboard handles', 'provideInteraction');

/** Where the interaction layer's code comes from (see provideLateRows): a chunk (the demo) or the module, bundled (the element). */
export const provideInteraction = (from: Interact | (() => Promise<Interact>)) => interact.provide(from);

/** The handles with the edits they emit (late-edits.ts): the layer is there when a drag can change the state. */
const withEdits = { load: () => Promise.all([interact.load(), loadEdits()]).then(([m]) => m) };

/**
 * The layer's code, once it is here, for what comes with it: how a key handle's key presses are read
 * (key-handle-keys.ts), a drag's shading (plot/changed.ts) and Play's loop (player.ts).
 */
export const loadedInteraction = (): Interact | null => interact.module;

/** Thrown by what needs the layer's code (Play) while it is still to come; the controller waits for it (loadInteraction) and runs again. */
export class InteractionNotLoaded extends Error {
  constructor() {
    super('the pointer and keyboard handles are not loaded yet');
    this.name = 'InteractionNotLoaded';
  }
}

/** The layer's code, loaded (once; a failed load is tried again by the next call). */
export const loadInteraction = (): Promise<Interact> => interact.load();

export interface LateInteraction extends Omit<Interaction, 'svg'> {
  /**
   * Load the layer (its download starts now) and build it a task after the next paint, `place`
   * aria-busy until then; `then` runs once it is built (a failed load is said in the figure's alert,
   * and the next change tries again).
   */
  build(place: Element, then: () => void): void;
}

/**
 * The keys' pointer and keyboard handles and the t line's drag (interact.ts, with d3-drag), out of
 * the first load: the first view is a drawing, and the figure drew its handles a task after the
 * first paint anyway. Nothing can be pressed or dragged before they are there, so nothing is lost;
 * a failed load says so in the figure's alert, and the next change tries again.
 */
export function createLateInteraction(
  container: HTMLElement,
  handlers: InteractHandlers,
  editable: boolean,
  movableT: boolean,
  /** Why the layer is not there; none once it is. */
  problems: (messages: readonly string[]) => void,
): LateInteraction {
  let real: Interaction | null = null;
  let retry: { place: Element; then: () => void } | null = null;

  function build(place: Element, then: () => void): void {
    retry = null;
    useAfterPaint(
      withEdits,
      place,
      (m) => {
        real = m.createInteraction(container, handlers, editable, movableT);
        problems([]);
        then();
      },
      (why) => {
        retry = { place, then };
        problems([`The keys’ drag and keyboard handles could not be loaded (${why}); the next change tries again.`]);
      },
    );
  }

  /** A change while the layer is not there: after a failed load, another try (`then` draws the latest). */
  const wait = () => {
    if (retry) build(retry.place, retry.then);
  };

  return {
    build,
    render: (model) => (real ? real.render(model) : wait()),
    renderLookup: (model) => (real ? real.renderLookup(model) : wait()),
    renderKeys: (model, indices) => (real ? real.renderKeys(model, indices) : wait()),
    focusKey: (index) => real?.focusKey(index),
  };
}
