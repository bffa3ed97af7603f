import { DEFAULT_STATE, keysOf, type AppState } from '../state.ts';
import type { Exercise } from './exercise.ts';
import { readExerciseParams, withinScope, type ExercisePage } from './params.ts';

/**
 * Why the figure's state cannot be an exercise, or null: the exercises teach the lecture's lookup
 * (linear and Catmull-Rom, the lecture's or time-scaled tangents, clamp or extrapolate), and
 * their hints and diagnosed mistakes are that lookup's. The other schemes, rules and cycles are
 * for exploring.
 */
export function exerciseScopeProblem(state: AppState): string | null {
  const beyond: string[] = [];
  if (state.interpolation !== 'linear' && state.interpolation !== 'catmull-rom') beyond.push(`interpolation ${state.interpolation}`);
  if (state.extrapolation !== 'clamp' && state.extrapolation !== 'extrapolate') beyond.push(`extrapolation ${state.extrapolation}`);
  if (state.interpolation === 'catmull-rom' && state.tangents !== 'uniform' && state.tangents !== 'time-scaled') {
    beyond.push(`tangents ${typeof state.tangents === 'string' ? state.tangents : state.tangents.rule}`);
  }
  if (state.ends !== undefined) beyond.push(`ends ${state.ends}`);
  if (state.keys.kind === 'explicit' && state.keys.keys.some((k) => k.interpolation !== undefined || k.tcb !== undefined || k.handles !== undefined || k.in !== undefined || k.out !== undefined)) {
    beyond.push('a key’s own mode');
  }
  if (beyond.length === 0) return null;
  return `exercises cover linear and Catmull-Rom with the lecture's or time-scaled tangents, clamped or extrapolated; ${beyond.join(', ')} is for exploring`;
}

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

/** The mode and the exercise set (readExerciseParams), and with the state, within the exercises' scope (withinScope). */
export function parseExerciseParams(get: (name: string) => string | null, state?: AppState): ExercisePage {
  const page = readExerciseParams(get);
  return state ? withinScope(page, get, state, exerciseScopeProblem) : page;
}
