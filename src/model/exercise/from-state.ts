import { DEFAULT_STATE, keysOf, type AppState } from '../state.ts';
import type { Exercise } from './exercise.ts';

/** The figure's state as an exercise: its keys written out, its options and its t (the step shown plays no part). */
export function exerciseOf(state: AppState): Exercise {
  return {
    keys: keysOf(state),
    options: { interpolation: state.interpolation, extrapolation: state.extrapolation, tangents: state.tangents },
    t: state.t,
  };
}

/** The figure's state that shows an exercise: its keys, options and t, at step 1 with no extra views. */
export function stateOfExercise(exercise: Exercise): AppState {
  return { ...DEFAULT_STATE, keys: { kind: 'explicit', keys: exercise.keys.slice() }, ...exercise.options, t: exercise.t, step: 1, views: [] };
}
