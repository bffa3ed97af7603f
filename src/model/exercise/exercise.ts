import { Rational, type FigureOptions, type Key } from '../../spline/core.ts';

/** One exercise: the keys, the spline's options and the time t whose value the student looks up. */
export interface Exercise {
  /** Explicit `<t, p>` keys, strictly increasing in t (uniform keys are written out as explicit ones). */
  readonly keys: readonly Key[];
  /** The figure's options: an exercise asks about what the figure can show. */
  readonly options: Readonly<FigureOptions>;
  readonly t: number;
}

/** A key read exactly: the decimals it prints as (0.1 is 1/10), as the math's exact lookup reads it. */
export interface ExactKey {
  readonly t: Rational;
  readonly p: Rational;
}

/** The exercise's keys as exact fractions. */
export function exactKeys(exercise: Exercise): ExactKey[] {
  return exercise.keys.map((k) => ({ t: Rational.from(k.t), p: Rational.from(k.p) }));
}
