import { formatNumber, type Parsed } from '../number.ts';
import type { Problem } from '../problem.ts';
import { fail, ok, oneOf, parseLimitedNumber, reader, wholeIn, type ExerciseParam } from '../parse.ts';
import type { AppState } from '../state.ts';
import { DEFAULT_COUNT, MAX_COUNT, type Level } from './limits.ts';

/*
 * The page's mode and generated exercise set (mode=, exercise=, level=, count=), read and written
 * as parse.ts reads the state. A file of its own: the demo loads it only for an address that names
 * one of them (a first visit explores, from-state.ts's parseExerciseParams), the element with its
 * attributes (whether the state is one to ask about comes with the exercise's chunk).
 */

/**
 * What the page is for: `explore` (the figure as it is, the default), `exercise` (ask each step,
 * then show it) or `worksheet` (the exercises as a print layout with the answer key after them).
 */
export const MODES = ['explore', 'exercise', 'worksheet'] as const;
export type Mode = (typeof MODES)[number];
/** A generated set (`exercise=<seed>&level=…&count=…`), as generateExercises takes it. */
export interface ExerciseSet {
  readonly seed: number;
  readonly level: Level;
  readonly count: number;
}

export const parseMode = oneOf(MODES);

/** The seed: a whole number, as generateExercises takes it. */
export function parseSeed(text: string): Parsed<number> {
  const n = parseLimitedNumber(text);
  const expected = `expected a whole number like 7 (the seed of an exercise set)`;
  if (!n.ok) return fail(`${n.message}; ${expected}`);
  if (!Number.isSafeInteger(n.value)) return fail(`${formatNumber(n.value)} is not allowed; ${expected}`);
  return ok(n.value);
}

export const parseLevel = (text: string): Parsed<Level> => {
  const n = wholeIn(1, 3, 'the exercise level')(text);
  return n.ok ? ok(n.value as Level) : n;
};
export const parseCount = wholeIn(1, MAX_COUNT, 'how many exercises');

/** What the mode and set parameters ask for. */
export interface ExercisePage {
  mode: Mode;
  set: ExerciseSet | null;
  errors: Problem<ExerciseParam>[];
}

/**
 * The mode and the exercise set, read as parseState reads the state: a missing parameter takes its
 * default (explore; level 1; count 5), a malformed one its default and an error. Without `exercise`
 * there is no set (the exercise is the state's own, which must be one the exercises teach:
 * withinScope), and level and count are reported as ignored.
 */
export function readExerciseParams(get: (name: string) => string | null): ExercisePage {
  const errors: Problem<ExerciseParam>[] = [];
  const read = reader(get, errors);
  const mode = read('mode', parseMode) ?? 'explore';
  const seed = read('exercise', parseSeed);
  const level = read('level', parseLevel) ?? 1;
  const count = read('count', parseCount) ?? DEFAULT_COUNT;
  if (seed === undefined && get('exercise') == null) {
    for (const param of ['level', 'count'] as const) {
      if (get(param) != null) errors.push({ param, message: `${param}: ignored, because there is no exercise=<seed> to generate a set from` });
    }
  }
  return { mode, set: seed === undefined ? null : { seed, level, count }, errors };
}

/**
 * Without a seed the exercise is the figure's own state: one the exercises teach (`scope`:
 * from-state.ts, which parseExerciseParams there passes and the element takes from the exercise's
 * chunk), else the page explores it and says why, first.
 */
export function withinScope(page: ExercisePage, get: (name: string) => string | null, state: AppState, scope: (state: AppState) => string | null): ExercisePage {
  const problem = page.mode !== 'explore' && get('exercise') == null ? scope(state) : null;
  if (!problem) return page;
  return { ...page, mode: 'explore', errors: [{ param: 'mode', message: `mode: ${problem}: showing the figure` }, ...page.errors] };
}

/** The mode and set as query parameters (without "?"); explore without a set writes nothing. */
export function serializeExerciseParams(mode: Mode, set: ExerciseSet | null): string {
  const parts: string[] = [];
  if (mode !== 'explore') parts.push(`mode=${mode}`);
  if (set) parts.push(`exercise=${set.seed}`, `level=${set.level}`, `count=${set.count}`);
  return parts.join('&');
}
