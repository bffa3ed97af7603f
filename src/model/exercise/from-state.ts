import { keysOf, type AppState } from '../state.ts';
import type { Exercise } from './exercise.ts';

/** The figure's state as an exercise: its keys written out, its options and its t (the step shown plays no part). */
export function exerciseOf(state: AppState): Exercise {
  return {
    keys: keysOf(state),
    options: { interpolation: state.interpolation, extrapolation: state.extrapolation, tangents: state.tangents },
    t: state.t,
  };
}
