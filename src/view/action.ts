import type { Intent } from '../model/intent';

/**
 * How a component asks for a change of state: it emits an intent, and the controller applies it.
 * The answer is what is wrong with the request (the state then stays), for a field to show.
 */
export type Emit = (intent: Intent) => string | null;

/**
 * What a user can ask of the figure that is not a change of state: history, the keymap, play,
 * and letting go of the selected key (escape: from anywhere in the figure; release: from the key).
 */
export type Action = 'undo' | 'redo' | 'help' | 'play' | 'escape' | 'release';
