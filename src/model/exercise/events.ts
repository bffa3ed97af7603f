import type { Verdict } from './answer.ts';
import type { Level } from './generate.ts';
import type { MistakeId } from './mistakes.ts';
import type { Score } from './progress.ts';
import type { FieldName } from './trace.ts';

/*
 * What the exercise page tells a course page (<spline-lookup>'s `spline-answer` and
 * `spline-exercise-complete`). Types only, here with the model so the package's declarations
 * carry them without the view.
 */

/** One checked (or revealed) field. `exercise` is 0-based in the set. */
export interface AnswerDetail {
  readonly exercise: number;
  readonly step: number;
  readonly field: FieldName;
  readonly given: string;
  readonly verdict: Verdict | 'revealed';
  /** The diagnosed mistakes, in MISTAKE_IDS order (empty when none matched, or the answer was not wrong). */
  readonly mistake: readonly MistakeId[];
  /** How many times this field has been checked, this one included. */
  readonly attempt: number;
}

/**
 * Once every exercise of the set is right or revealed: `score` the exercises answered without a
 * reveal (first time or after hints), of `total`, and the three counts. `seed` and `level` are
 * null for the figure's own exercise.
 */
export interface CompleteDetail {
  readonly seed: number | null;
  readonly level: Level | null;
  readonly score: number;
  readonly total: number;
  readonly breakdown: Pick<Score, 'firstTime' | 'afterHints' | 'revealed'>;
}
