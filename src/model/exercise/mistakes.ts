import { exactBernsteinWeights, Rational, type Tangents } from '../../spline/core.ts';
import { type ExactKey, type Exercise, exactKeys } from './exercise.ts';
import { controlFieldNames, exerciseTrace, type ExerciseTrace, type NumberFieldName } from './trace.ts';

/**
 * The known wrong methods, by id. The first thirteen are issue 13's table; the last four are
 * further slips the lecture's material invites: u not held outside the keys (§3's clamp and
 * extrapolate hold u at the end), the other tangent rule (§7, uneven times), and the right
 * formula on a neighbouring segment.
 */
export const MISTAKE_IDS = [
  'segment-ends-here',
  'segment-off-by-one',
  'u-from-end',
  'u-not-normalised',
  'u-whole-range',
  'u-wrong-segment',
  'controls-third',
  'controls-half',
  'controls-sign',
  'controls-end-reflected',
  'p-weights-swapped',
  'p-linear-for-cubic',
  'p-wrong-rule',
  'u-not-held',
  'controls-wrong-tangents',
  'controls-wrong-segment',
] as const;
export type MistakeId = (typeof MISTAKE_IDS)[number];

/** What one wrong method gives for one field of one exercise. */
export interface WrongValue {
  readonly mistake: MistakeId;
  readonly field: NumberFieldName;
  readonly value: Rational;
}

const int = (n: number | bigint): Rational => Rational.of(BigInt(n));
const ONE = int(1);

/** The keys around segment i, with the lecture's stand-in for a missing neighbour (the end key), or its reflection. */
interface Neighbours {
  p(j: number): Rational;
  t(j: number): Rational;
}

function neighbours(keys: readonly ExactKey[], ends: 'end-key' | 'reflected'): Neighbours {
  const last = keys.length - 1;
  const key = (j: number) => keys[Math.min(Math.max(j, 0), last)]!;
  // Beyond an end the stand-in key lies one segment's duration further out.
  const outside = (j: number) => (j < 0 ? { end: 0, next: 1 } : j > last ? { end: last, next: last - 1 } : null);
  return {
    p(j) {
      const o = outside(j);
      if (!o || ends === 'end-key') return key(j).p;
      return int(2).mul(key(o.end).p).sub(key(o.next).p);
    },
    t(j) {
      const o = outside(j);
      return o ? int(2).mul(key(o.end).t).sub(key(o.next).t) : key(j).t;
    },
  };
}

/**
 * The Catmull-Rom offsets of segment i: d1 = b1 − b0 and d2 = b3 − b2, as the lecture's
 * formulas (§5) or the time-scaled ones (§7) give them, written out here again on purpose: the
 * wrong methods change one piece of them, so each is computed from the keys, not from the math.
 */
function offsets(keys: readonly ExactKey[], i: number, tangents: Tangents, ends: 'end-key' | 'reflected'): [Rational, Rational] {
  const k = neighbours(keys, ends);
  if (tangents === 'uniform') {
    return [k.p(i + 1).sub(k.p(i - 1)).div(int(6)), k.p(i + 2).sub(k.p(i)).div(int(6))];
  }
  const third = k.t(i + 1).sub(k.t(i)).div(int(3));
  const slope = (j: number) => k.p(j + 1).sub(k.p(j - 1)).div(k.t(j + 1).sub(k.t(j - 1)));
  return [third.mul(slope(i)), third.mul(slope(i + 1))];
}

function bezierAt(controls: readonly Rational[], u: Rational): Rational {
  const weights = exactBernsteinWeights(controls.length - 1, u);
  return weights.reduce((sum, w, k) => sum.add(w.mul(controls[k]!)), int(0));
}

/** Where t lies: the right segment i by the lecture's step 1, from the exact keys. */
function segmentOf(keys: readonly ExactKey[], t: Rational): number {
  const n = keys.length - 1;
  if (n < 1 || t.compare(keys[0]!.t) < 0) return 0;
  let i = 0;
  while (i < n - 1 && keys[i + 1]!.t.compare(t) <= 0) i++;
  return i;
}

function segmentMistakes(keys: readonly ExactKey[], t: Rational, i: number): WrongValue[] {
  const n = keys.length - 1;
  const onInteriorKey = i > 0 && i < n && t.equals(keys[i]!.t);
  const out: WrongValue[] = [];
  if (onInteriorKey) out.push({ mistake: 'segment-ends-here', field: 'segment', value: int(i - 1) });
  else out.push({ mistake: 'segment-off-by-one', field: 'segment', value: int(i - 1) });
  out.push({ mistake: 'segment-off-by-one', field: 'segment', value: int(i + 1) });
  return out;
}

function uMistakes(keys: readonly ExactKey[], t: Rational, i: number, u: Rational, inside: boolean): WrongValue[] {
  const n = keys.length - 1;
  const uOn = (j: number) => t.sub(keys[j]!.t).div(keys[j + 1]!.t.sub(keys[j]!.t));
  const out: WrongValue[] = [
    { mistake: 'u-from-end', field: 'u', value: ONE.sub(u) },
    { mistake: 'u-not-normalised', field: 'u', value: t.sub(keys[i]!.t) },
    { mistake: 'u-whole-range', field: 'u', value: t.sub(keys[0]!.t).div(keys[n]!.t.sub(keys[0]!.t)) },
  ];
  if (i >= 1) out.push({ mistake: 'u-wrong-segment', field: 'u', value: uOn(i - 1) });
  if (i + 2 <= n) out.push({ mistake: 'u-wrong-segment', field: 'u', value: uOn(i + 1) });
  if (!inside) out.push({ mistake: 'u-not-held', field: 'u', value: uOn(i) });
  return out;
}

function controlMistakes(exercise: Exercise, keys: readonly ExactKey[], i: number): WrongValue[] {
  const n = keys.length - 1;
  const names = controlFieldNames(exercise.options.interpolation === 'linear' ? 2 : 4);
  const out: WrongValue[] = [];
  // The wrong methods known here are the lecture's two rules'; exercises use no other.
  const rule = exercise.options.tangents;
  const tangents = rule === 'uniform' || rule === 'time-scaled' ? rule : null;
  if (exercise.options.interpolation !== 'linear' && tangents === null) return out;
  // The right control points of the neighbouring segments, field by field.
  for (const j of [i - 1, i + 1]) {
    if (j < 0 || j > n - 1) continue;
    const theirs =
      exercise.options.interpolation === 'linear' ? [keys[j]!.p, keys[j + 1]!.p] : cubicControls(keys, j, tangents!, 'end-key');
    theirs.forEach((value, k) => out.push({ mistake: 'controls-wrong-segment', field: names[k]!, value }));
  }
  if (exercise.options.interpolation === 'linear') return out;

  const b0 = keys[i]!.p;
  const b3 = keys[i + 1]!.p;
  const [d1, d2] = offsets(keys, i, tangents!, 'end-key');
  const scaled = (mistake: MistakeId, factor: Rational) => {
    out.push({ mistake, field: 'b1', value: b0.add(d1.mul(factor)) }, { mistake, field: 'b2', value: b3.sub(d2.mul(factor)) });
  };
  scaled('controls-third', int(2)); // 1/3 where the lecture has 1/6
  scaled('controls-half', int(3)); // 1/2: the whole slope, not a third of it
  scaled('controls-sign', int(-1));
  const [r1, r2] = offsets(keys, i, tangents!, 'reflected');
  if (i === 0) out.push({ mistake: 'controls-end-reflected', field: 'b1', value: b0.add(r1) });
  if (i === n - 1) out.push({ mistake: 'controls-end-reflected', field: 'b2', value: b3.sub(r2) });
  const other = tangents === 'uniform' ? 'time-scaled' : 'uniform';
  const [o1, o2] = offsets(keys, i, other, 'end-key');
  out.push({ mistake: 'controls-wrong-tangents', field: 'b1', value: b0.add(o1) }, { mistake: 'controls-wrong-tangents', field: 'b2', value: b3.sub(o2) });
  return out;
}

function cubicControls(keys: readonly ExactKey[], i: number, tangents: Tangents, ends: 'end-key' | 'reflected'): Rational[] {
  const [d1, d2] = offsets(keys, i, tangents, ends);
  return [keys[i]!.p, keys[i]!.p.add(d1), keys[i + 1]!.p.sub(d2), keys[i + 1]!.p];
}

function pMistakes(trace: ExerciseTrace, keys: readonly ExactKey[]): WrongValue[] {
  const { lookup, exercise } = trace;
  const { controls, u, region } = lookup;
  const degree = controls.length - 1;
  const t = lookup.t;
  const extrapolating = region !== 'inside' && exercise.options.extrapolation === 'extrapolate';
  // Outside the keys: the end key, and the line along the curve's end slope in time units (§7).
  const endTime = region === 'before' ? lookup.t0 : lookup.t1;
  const endSlope =
    region === 'before'
      ? controls[1]!.sub(controls[0]!).mul(int(degree)).div(lookup.t1.sub(lookup.t0))
      : controls[degree]!.sub(controls[degree - 1]!).mul(int(degree)).div(lookup.t1.sub(lookup.t0));
  const beyond = (slope: Rational) => (extrapolating ? slope.mul(t.sub(endTime)) : int(0));
  const out: WrongValue[] = [{ mistake: 'p-weights-swapped', field: 'p', value: bezierAt(controls, ONE.sub(u)).add(beyond(endSlope)) }];
  if (degree === 3) {
    const chord = controls[3]!.sub(controls[0]!);
    const linear = controls[0]!.add(u.mul(chord));
    out.push({ mistake: 'p-linear-for-cubic', field: 'p', value: linear.add(beyond(chord.div(lookup.t1.sub(lookup.t0)))) });
  }
  if (region !== 'inside' && keys.length > 1) {
    const endValue = region === 'before' ? controls[0]! : controls[degree]!;
    const value = extrapolating ? endValue : endValue.add(endSlope.mul(t.sub(endTime)));
    out.push({ mistake: 'p-wrong-rule', field: 'p', value });
  }
  return out;
}

/**
 * Every known wrong method's value for each number field of the exercise, computed from the
 * keys. Values equal to the right answer are left out (that method would give the right
 * answer here, so it is no diagnosis); the same value may appear under several ids.
 */
export function wrongValues(exercise: Exercise, trace: ExerciseTrace = exerciseTrace(exercise)): WrongValue[] {
  const keys = exactKeys(exercise);
  if (keys.length < 2) return [];
  const t = trace.lookup.t;
  const i = segmentOf(keys, t);
  const all = [
    ...segmentMistakes(keys, t, i),
    ...uMistakes(keys, t, i, trace.lookup.u, trace.lookup.region === 'inside'),
    ...controlMistakes(exercise, keys, i),
    ...pMistakes(trace, keys),
  ];
  const expected = new Map<string, Rational>();
  for (const step of trace.steps) for (const f of step.fields) if (f.kind === 'number') expected.set(f.name, f.expected);
  return all.filter((w) => {
    const right = expected.get(w.field);
    return right !== undefined && !right.equals(w.value);
  });
}

/**
 * The ids of every known wrong method that gives `given` for `field`, in {@link MISTAKE_IDS}
 * order, each once; empty when none does (or when `given` is right).
 */
export function diagnose(exercise: Exercise, field: NumberFieldName, given: Rational, trace?: ExerciseTrace): MistakeId[] {
  const found = new Set(
    wrongValues(exercise, trace)
      .filter((w) => w.field === field && w.value.equals(given))
      .map((w) => w.mistake),
  );
  return MISTAKE_IDS.filter((id) => found.has(id));
}
