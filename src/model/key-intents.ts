import { registerKeyIntents, type KeyIntent } from './intent';
import { setKeyHandles, setKeyInterpolation, setKeyTcb, toggleBroken, type Edited } from './key-edits';
import { dragHandle, nudgeHandle, typeHandles } from './handle-intents';
import type { AppState } from './state';

/** A key's own mode, handles or T, C, B, edited as its intent asks (applyIntent checks that the options still build). */
export function applyKeyIntent(state: AppState, intent: KeyIntent): Edited {
  switch (intent.kind) {
    case 'key-interpolation':
      return setKeyInterpolation(state, intent.index, intent.mode);
    case 'key-handles':
      return setKeyHandles(state, intent.index, intent.mode);
    case 'drag-handle':
      return dragHandle(state, intent);
    case 'nudge-handle':
      return nudgeHandle(state, intent);
    case 'toggle-handles':
      return toggleBroken(state, intent.index);
    case 'type-handles':
      return typeHandles(state, intent.index, intent.text);
    case 'key-tcb':
      return setKeyTcb(state, intent.index, intent.tcb);
  }
}

// Imported by each module that emits these intents, so applyIntent has them before the first one.
registerKeyIntents(applyKeyIntent);
