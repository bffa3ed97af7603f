import type { FigureOptions, Key } from '../../spline/core.ts';
import type { Exercise } from './exercise.ts';
import { pick, prng, randomInt } from './prng.ts';

import { DEFAULT_COUNT, LEVELS, MAX_COUNT, type Level } from './limits.ts';

export { DEFAULT_COUNT, LEVELS, MAX_COUNT, type Level } from './limits.ts';

/**
 * What an exercise practises, by level:
 * 1 `linear-inside`; 2 `interior` (Catmull-Rom, an interior segment) and `clamp` (t outside,
 * clamped); 3 `end-segment`, `extrapolate`, `on-key` (t on a key) and `time-scaled` (uneven times).
 */
export type ExerciseKind = 'linear-inside' | 'interior' | 'clamp' | 'end-segment' | 'extrapolate' | 'on-key' | 'time-scaled';

export const LEVEL_KINDS: Readonly<Record<Level, readonly ExerciseKind[]>> = {
  1: ['linear-inside'],
  2: ['interior', 'interior', 'clamp'],
  3: ['end-segment', 'extrapolate', 'on-key', 'time-scaled'],
};

export interface GeneratedExercise extends Exercise {
  readonly kind: ExerciseKind;
}

type Next = () => number;

/** u = a/d in lowest terms, 0 < u < 1. */
function fraction(next: Next, denominators: readonly number[]): [number, number] {
  const d = pick(next, denominators);
  const tops = Array.from({ length: d - 1 }, (_, k) => k + 1).filter((a) => gcd(a, d) === 1);
  return [pick(next, tops), d];
}

function gcd(a: number, b: number): number {
  return b === 0 ? a : gcd(b, a % b);
}

/** Small integer values, not all the same (a flat spline teaches nothing). */
function values(next: Next, count: number): number[] {
  for (;;) {
    const ps = Array.from({ length: count }, () => randomInt(next, -6, 6));
    if (new Set(ps).size > 1) return ps;
  }
}

/** Integer key times from a small start with the given spans. */
function keysWith(next: Next, spans: readonly number[]): Key[] {
  const ps = values(next, spans.length + 1);
  let t = randomInt(next, 0, 2);
  return ps.map((p, i) => {
    const key = { t, p };
    t += spans[i] ?? 0;
    return key;
  });
}

/**
 * t at u = a/d on segment i whose span suits d (a multiple of 3 for thirds and sixths), so that t
 * is a short decimal and u the fraction chosen.
 */
function insideSegment(next: Next, denominators: readonly number[], spanCount: number, i: number, uneven: boolean): { spans: number[]; t: (keys: Key[]) => number } {
  const [a, d] = fraction(next, denominators);
  const spans = Array.from({ length: spanCount }, () => (uneven ? randomInt(next, 1, 3) : 0));
  const unit = d % 3 === 0 ? 3 : 1;
  const span = unit * randomInt(next, 1, uneven ? 2 : 1);
  if (uneven) {
    spans[i] = span;
    if (new Set(spans).size === 1) spans[(i + 1) % spanCount] = span + 1;
  } else spans.fill(span);
  return { spans, t: (keys) => keys[i]!.t + (a * span) / d };
}

const catmullRom = (extrapolation: FigureOptions['extrapolation'] = 'clamp', tangents: FigureOptions['tangents'] = 'uniform') =>
  ({ interpolation: 'catmull-rom', extrapolation, tangents }) as const;

function make(next: Next, kind: ExerciseKind): GeneratedExercise {
  switch (kind) {
    case 'linear-inside': {
      const spanCount = randomInt(next, 2, 3);
      const where = insideSegment(next, [2, 3, 4, 5, 6], spanCount, randomInt(next, 0, spanCount - 1), true);
      const keys = keysWith(next, where.spans);
      return { kind, keys, t: round(where.t(keys)), options: { interpolation: 'linear', extrapolation: 'clamp', tangents: 'uniform' } };
    }
    case 'interior': {
      const spanCount = randomInt(next, 3, 4);
      const where = insideSegment(next, [2, 3], spanCount, randomInt(next, 1, spanCount - 2), false);
      const keys = keysWith(next, where.spans);
      return { kind, keys, t: round(where.t(keys)), options: catmullRom() };
    }
    case 'end-segment': {
      const spanCount = randomInt(next, 2, 3);
      const where = insideSegment(next, [2, 3], spanCount, pick(next, [0, spanCount - 1]), false);
      const keys = keysWith(next, where.spans);
      return { kind, keys, t: round(where.t(keys)), options: catmullRom() };
    }
    case 'time-scaled': {
      const spanCount = randomInt(next, 2, 3);
      const where = insideSegment(next, [2, 3], spanCount, randomInt(next, 0, spanCount - 1), true);
      const keys = keysWith(next, where.spans);
      return { kind, keys, t: round(where.t(keys)), options: catmullRom('clamp', 'time-scaled') };
    }
    case 'clamp':
    case 'extrapolate': {
      const spanCount = randomInt(next, kind === 'clamp' ? 3 : 2, 3);
      const span = randomInt(next, 1, 2);
      const keys = keysWith(next, Array.from({ length: spanCount }, () => span));
      const distance = pick(next, [0.5, 1, 1.5, 2]);
      const t = next() < 0.5 ? keys[0]!.t - distance : keys[keys.length - 1]!.t + distance;
      return { kind, keys, t, options: catmullRom(kind === 'clamp' ? 'clamp' : 'extrapolate') };
    }
    case 'on-key': {
      const spanCount = randomInt(next, 2, 3);
      const span = randomInt(next, 1, 2);
      const keys = keysWith(next, Array.from({ length: spanCount }, () => span));
      return { kind, keys, t: keys[randomInt(next, 1, spanCount)]!.t, options: catmullRom() };
    }
  }
}

/** t as the short decimal it is meant to be (a/d·span with d ≤ 6 has at most two decimals). */
function round(t: number): number {
  return Math.round(t * 100) / 100;
}

/**
 * A reproducible set of exercises: the same seed, level and count give the same set in Node
 * and in every browser (integer PRNG steps, small integers, and one division per t rounded to
 * two decimals). The kinds of a level come round in turn from a seeded start, so any
 * `LEVEL_KINDS[level].length` exercises in a row practise every kind of that level.
 * Throws a RangeError for a seed that is not a safe integer, a level not 1–3 or a count not 1–MAX_COUNT.
 */
export function generateExercises(seed: number, level: Level, count: number = DEFAULT_COUNT): GeneratedExercise[] {
  if (!Number.isSafeInteger(seed)) throw new RangeError(`exercise: the seed ${String(seed)} is not a whole number`);
  if (!LEVELS.includes(level)) throw new RangeError(`level: ${String(level)} is not 1, 2 or 3`);
  if (!Number.isInteger(count) || count < 1 || count > MAX_COUNT) throw new RangeError(`count: ${String(count)} is not a whole number from 1 to ${MAX_COUNT}`);
  // Mix the level into the seed so that seed 7 at level 1 and at level 2 do not share their keys.
  const next = prng(Math.imul(seed >>> 0, 0x9e3779b1) ^ level);
  const kinds = LEVEL_KINDS[level];
  const first = randomInt(next, 0, kinds.length - 1);
  return Array.from({ length: count }, (_, k) => make(next, kinds[(first + k) % kinds.length]!));
}
