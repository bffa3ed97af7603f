import type { FigureOptions, Key, Region } from '../../spline/core.ts';
import type { Exercise } from './exercise.ts';
import { generateExercises, LEVELS, type ExerciseKind, type Level } from './generate.ts';
import { exerciseTrace } from './trace.ts';

/**
 * One test case for a student's own spline code: the exercise and its exact expected lookup.
 * Every expected value is an exact fraction string ("1/3", "-4", "10/27"); the segment is an
 * index, so a plain integer. docs/fixtures.schema.json describes the shape.
 */
export interface FixtureCase {
  readonly name: string;
  readonly level: Level;
  readonly kind: ExerciseKind;
  readonly keys: readonly Key[];
  readonly options: Readonly<FigureOptions>;
  readonly t: number;
  readonly expected: {
    readonly region: Region;
    readonly segment: number;
    readonly u: string;
    readonly controls: readonly string[];
    readonly p: string;
  };
}

export interface Fixtures {
  readonly generator: 'spline-lookup';
  readonly version: 1;
  readonly seed: number;
  /** The level asked for, or null for all three in turn. */
  readonly level: Level | null;
  readonly cases: readonly FixtureCase[];
}

/** An exercise's exact lookup, as a fixture's `expected`. */
export function expectedOf(exercise: Exercise): FixtureCase['expected'] {
  const { lookup } = exerciseTrace(exercise);
  return {
    region: lookup.region,
    segment: lookup.segment,
    u: lookup.u.toString(),
    controls: lookup.controls.map((b) => b.toString()),
    p: lookup.p.toString(),
  };
}

/**
 * `count` cases from the seeded generator: all of one level, or without a level the three in
 * turn (case k from level k mod 3 + 1), so `--count 50` covers every kind of every level.
 */
export function fixtures(seed: number, count: number, level: Level | null = null): Fixtures {
  const levels = level === null ? LEVELS : [level];
  const sets = levels.map((l) => generateExercises(seed, l, Math.ceil(count / levels.length)));
  const cases = Array.from({ length: count }, (_, k): FixtureCase => {
    const at = k % levels.length;
    const exercise = sets[at]![Math.floor(k / levels.length)]!;
    const { kind, keys, options, t } = exercise;
    return { name: `case ${k + 1} (level ${levels[at]!}, ${kind})`, level: levels[at]!, kind, keys, options, t, expected: expectedOf(exercise) };
  });
  return { generator: 'spline-lookup', version: 1, seed, level, cases };
}
