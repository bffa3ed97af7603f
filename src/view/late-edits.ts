import type { AppState } from '../model/state';
import type { Applied, Intent } from '../model/intent';
import { latePart } from './kit/part';

type Edits = typeof import('../model/intent');

const edits = latePart<Edits>('edits', 'provideEdits');

/** Where the edits' code (model/intent.ts) comes from (see provideLateRows): a chunk (the demo) or the module, bundled (the element). */
export const provideEdits = (from: Edits | (() => Promise<Edits>)) => edits.provide(from);

/** Thrown by applyIntent while the edits' code is still to come; the controller waits for it (loadEdits) and applies again. */
export class EditsNotLoaded extends Error {
  constructor() {
    super('the edits are not loaded yet');
    this.name = 'EditsNotLoaded';
  }
}

/** Load the edits (once; a failed load is tried again on the next call). */
export const loadEdits = (): Promise<unknown> => edits.load();

/**
 * The intent applied to the state (model/intent.ts), out of the first load: a first view draws a
 * state and changes nothing. The edits load with the keys' handles (late-interact.ts), so what is
 * pressed before they are in waits, in order, for them.
 */
export function applyIntent(state: AppState, intent: Intent): Applied {
  const m = edits.module;
  if (!m) throw new EditsNotLoaded();
  return m.applyIntent(state, intent);
}
