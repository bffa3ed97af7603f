import { Rational } from '../../spline/core.ts';
import { formatNumber } from '../number.ts';
import type { MistakeId } from './mistakes.ts';
import type { ExerciseTrace, FieldName } from './trace.ts';

/** What the student did, in one sentence each, in the lecture's symbols (i the right segment). */
export const MISTAKE_WORDS: Readonly<Record<MistakeId, string>> = {
  'segment-ends-here': 'That is segment i − 1, which ends at key i: on a key the lookup takes the segment that starts there, segment i.',
  'segment-off-by-one': 'That is a neighbouring segment: segment i runs from key i to key i + 1, counting from 0.',
  'u-from-end': 'That is 1 − u: u is measured from the start of the segment, t_i, not from its end.',
  'u-not-normalised': 'That is t − t_i: divide by the segment’s duration t_{i+1} − t_i so that u runs from 0 to 1.',
  'u-whole-range': 'That is (t − t_0)/(t_n − t_0), u over all the keys: u belongs to the one segment t is in.',
  'u-wrong-segment': 'That is u worked out on a neighbouring segment: use the times of the segment t is in.',
  'u-not-held': 'Outside the keys u is held at the end, 0 before the first key and 1 after the last; the rule does the rest.',
  'controls-third': 'That uses 1/3 where the lecture has 1/6: a third of the slope (p_{i+1} − p_{i−1})/2 is (p_{i+1} − p_{i−1})/6.',
  'controls-half': 'That adds half the difference, the whole slope (p_{i+1} − p_{i−1})/2: b1 is only a third of the slope along, (p_{i+1} − p_{i−1})/6.',
  'controls-sign': 'The sign is flipped: b1 = p_i + (p_{i+1} − p_{i−1})/6 and b2 = p_{i+1} − (p_{i+2} − p_i)/6.',
  'controls-end-reflected': 'That is the reflected end rule (three.js’s), b1 = p_0 + (p_1 − p_0)/3: the lecture lets the end key stand in, b1 = p_0 + (p_1 − p_0)/6.',
  'controls-wrong-tangents': 'That is the other tangent rule: check whether this exercise uses the lecture’s uniform formula or the time-scaled one.',
  'controls-wrong-segment': 'That control point belongs to a neighbouring segment: use the keys of the segment t is in.',
  'p-weights-swapped': 'The weights are swapped: that is the curve at 1 − u. The weight of b0 is (1 − u)ⁿ, largest at the start.',
  'p-linear-for-cubic': 'That is the straight line b0 + u·(b3 − b0): a Catmull-Rom segment is the cubic Bezier through all four control points.',
  'p-wrong-rule': 'That is the other rule outside the keys: clamp holds the end value, extrapolate goes on along the end slope.',
};

/**
 * The three rungs for one field, plain text (Unicode subscripts and minus signs, no markup):
 * a first hint in words, the formula with this exercise's numbers substituted (no result), and
 * the reveal (the answer with its working). Showing the third counts as revealed.
 */
export interface HintLadder {
  readonly first: string;
  readonly formula: string;
  readonly reveal: string;
}

const SUB = '₀₁₂₃₄₅₆₇₈₉';
const sub = (i: number): string => (i < 0 ? '₋' + sub(-i) : String(i).replace(/\d/g, (d) => SUB[Number(d)]!));
const minus = (text: string) => text.replace(/-/g, '−');
/** A number as the formula writes it; negative ones and fractions in parentheses when they are factors or terms. */
const num = (r: Rational) => minus(r.toString());
const term = (r: Rational) => (r.sign() < 0 || !r.isInteger() ? `(${num(r)})` : num(r));

function segmentLadder(trace: ExerciseTrace): HintLadder {
  const { lookup } = trace;
  const i = lookup.segment;
  const t = num(lookup.t);
  let formula = `t${sub(i)} = ${num(lookup.t0)} ≤ t = ${t} ≤ t${sub(i + 1)} = ${num(lookup.t1)}`;
  if (lookup.region === 'before') formula = `t = ${t} < t₀ = ${num(lookup.t0)}: before the first key, the first segment's rule applies`;
  if (lookup.region === 'after') formula = `t = ${t} > t${sub(i + 1)} = ${num(lookup.t1)}: after the last key, the last segment's rule applies`;
  return {
    first: 'Find the two neighbouring keys whose times enclose t; segment i runs from key i to key i + 1, counting from 0. On a key, take the segment that starts there.',
    formula,
    reveal: `segment ${i}`,
  };
}

function uLadder(trace: ExerciseTrace): HintLadder {
  const { lookup } = trace;
  const i = lookup.segment;
  if (lookup.region !== 'inside') {
    const held = lookup.region === 'before' ? '0 (before the first key)' : '1 (after the last key)';
    return { first: 'Outside the keys u is not worked out by the formula: it is held at the end of the segment.', formula: `u is held at ${held}`, reveal: `u = ${num(lookup.u)}` };
  }
  return {
    first: `u says how far t is along segment ${i}: 0 at its start, 1 at its end.`,
    formula: `u = (t − t${sub(i)})/(t${sub(i + 1)} − t${sub(i)}) = (${num(lookup.t)} − ${term(lookup.t0)})/(${num(lookup.t1)} − ${term(lookup.t0)})`,
    reveal: `u = ${num(lookup.u)}`,
  };
}

function controlLadder(trace: ExerciseTrace, k: number): HintLadder {
  const { lookup, exercise } = trace;
  const i = lookup.segment;
  const b = `b${sub(k)}`;
  const reveal = `${b} = ${num(lookup.controls[k]!)}`;
  const keys = exercise.keys;
  const last = keys.length - 1;
  const j = (n: number) => Math.min(Math.max(n, 0), last);
  const p = (n: number) => term(lookupValue(trace, j(n)));
  if (lookup.controls.length === 2 || k === 0 || k === 3) {
    const key = k === 0 ? i : i + 1;
    return { first: `${b} is a key: the segment starts at p${sub(i)} and ends at p${sub(i + 1)}.`, formula: `${b} = p${sub(key)} = ${num(lookupValue(trace, key))}`, reveal };
  }
  const endNote = (n: number) => (n < 0 || n > last ? ` (p${sub(n)} is missing: the end key p${sub(j(n))} stands in)` : '');
  if (exercise.options.tangents === 'time-scaled') {
    const t = (n: number) => formatNumber(keys[j(n)]!.t);
    if (k === 1) {
      return {
        first: 'Time-scaled tangents: the slope at key i in time units, (p_{i+1} − p_{i−1})/(t_{i+1} − t_{i−1}), times a third of the segment’s duration.',
        formula: `b₁ = p${sub(i)} + (t${sub(i + 1)} − t${sub(i)})/3 · (p${sub(i + 1)} − p${sub(i - 1)})/(t${sub(i + 1)} − t${sub(i - 1)}) = ${p(i)} + (${t(i + 1)} − ${t(i)})/3 · (${p(i + 1)} − ${p(i - 1)})/(t${sub(i + 1)} − t${sub(i - 1)})${endNote(i - 1)}`,
        reveal,
      };
    }
    return {
      first: 'Time-scaled tangents: the slope at key i + 1 in time units, times a third of the segment’s duration, back from p_{i+1}.',
      formula: `b₂ = p${sub(i + 1)} − (t${sub(i + 1)} − t${sub(i)})/3 · (p${sub(i + 2)} − p${sub(i)})/(t${sub(i + 2)} − t${sub(i)}) = ${p(i + 1)} − (${t(i + 1)} − ${t(i)})/3 · (${p(i + 2)} − ${p(i)})/(t${sub(i + 2)} − t${sub(i)})${endNote(i + 2)}`,
      reveal,
    };
  }
  if (k === 1) {
    return {
      first: 'b1 sets the slope where the segment starts: p′(0) = 3(b1 − b0) should be the slope at key i, (p_{i+1} − p_{i−1})/2.',
      formula: `b₁ = p${sub(i)} + (p${sub(i + 1)} − p${sub(i - 1)})/6 = ${p(i)} + (${p(i + 1)} − ${p(i - 1)})/6${endNote(i - 1)}`,
      reveal,
    };
  }
  return {
    first: 'b2 sets the slope where the segment ends: p′(1) = 3(b3 − b2) should be the slope at key i + 1, (p_{i+2} − p_i)/2.',
    formula: `b₂ = p${sub(i + 1)} − (p${sub(i + 2)} − p${sub(i)})/6 = ${p(i + 1)} − (${p(i + 2)} − ${p(i)})/6${endNote(i + 2)}`,
    reveal,
  };
}

function lookupValue(trace: ExerciseTrace, key: number): Rational {
  const { lookup } = trace;
  // The keys of the segment are its end control points; any other key is read from the exercise.
  if (key === lookup.segment) return lookup.controls[0]!;
  if (key === lookup.segment + 1) return lookup.controls[lookup.controls.length - 1]!;
  return Rational.from(trace.exercise.keys[key]!.p);
}

function pLadder(trace: ExerciseTrace): HintLadder {
  const { lookup, exercise } = trace;
  const c = lookup.controls;
  const u = term(lookup.u);
  const s = `(1 − ${num(lookup.u)})`;
  const reveal = `p = ${num(lookup.p)}`;
  const bezier =
    c.length === 2
      ? `p = b₀(1 − u) + b₁·u = ${term(c[0]!)}·${s} + ${term(c[1]!)}·${u}`
      : `p = (1 − u)³b₀ + 3u(1 − u)²b₁ + 3u²(1 − u)b₂ + u³b₃ = ${s}³·${term(c[0]!)} + 3·${u}·${s}²·${term(c[1]!)} + 3·${u}²·${s}·${term(c[2]!)} + ${u}³·${term(c[3]!)}`;
  if (lookup.region !== 'inside') {
    const end = lookup.region === 'before' ? 'first' : 'last';
    if (exercise.options.extrapolation === 'clamp') {
      return { first: `Clamp holds the ${end} key's value.`, formula: `p = ${bezier.slice(4)} (the ${end} key, u = ${num(lookup.u)})`, reveal };
    }
    const endTime = lookup.region === 'before' ? lookup.t0 : lookup.t1;
    return {
      first: `Extrapolate goes on from the ${end} key along the curve's own slope there, in time units.`,
      formula: `p = p_end + slope·(t − t_end), slope = ${num(lookup.slope!)}: p = ${term(c[lookup.region === 'before' ? 0 : c.length - 1]!)} + ${term(lookup.slope!)}·(${num(lookup.t)} − ${term(endTime)})`,
      reveal,
    };
  }
  return {
    first: c.length === 2 ? 'Weight the two control points by 1 − u and u and add them.' : 'Weight the four control points by the cubic Bernstein weights at u and add them.',
    formula: bezier,
    reveal,
  };
}

/** The hint ladder for one field of an exercise (see {@link HintLadder}). */
export function hintLadder(trace: ExerciseTrace, field: FieldName): HintLadder {
  switch (field) {
    case 'segment':
      return segmentLadder(trace);
    case 'region':
      return {
        first: 'Compare t with the first and the last key’s times.',
        formula: `t = ${num(trace.lookup.t)}; the keys run from t₀ = ${formatNumber(trace.exercise.keys[0]!.t)} to t${sub(trace.exercise.keys.length - 1)} = ${formatNumber(trace.exercise.keys[trace.exercise.keys.length - 1]!.t)}`,
        reveal: trace.lookup.region,
      };
    case 'rule':
      return {
        first: 'Outside the keys the spline follows its option: clamp holds the end value, extrapolate goes on along the end slope.',
        formula: 'clamp: p = the end key’s value; extrapolate: p = p_end + slope·(t − t_end)',
        reveal: trace.exercise.options.extrapolation,
      };
    case 'u':
      return uLadder(trace);
    case 'p':
      return pLadder(trace);
    default:
      return controlLadder(trace, Number(field.slice(1)));
  }
}
