import { createSpline, optionValues, type Interpolation, type Key, type PlainTangentRule, type Spline, type SplineOptions } from '../spline/core';

/*
 * compare=linear,catmull-rom,natural,b-spline,monotone: several schemes on the same keys, side by
 * side (issue 15's summary slide, issue 14's overshoot lab). An entry is a scheme, or a plain
 * tangent rule, which means Catmull-Rom with that rule. Each entry's measures at t come from its
 * own spline (compare-measures.ts).
 */

/** The tangent rules an entry may name (each a Catmull-Rom spline with that rule). */
export const COMPARE_RULES = ['time-scaled', 'monotone', 'auto-clamped', 'flat'] as const satisfies readonly PlainTangentRule[];

export type CompareEntry = Interpolation | (typeof COMPARE_RULES)[number];

/** Every name compare= takes, in the order a legend lists them. */
export const COMPARE_ENTRIES: readonly CompareEntry[] = [...optionValues('interpolation'), ...COMPARE_RULES];

/** At most this many curves in one plot: past that no colour or dash tells them apart. */
export const MAX_COMPARE = 6;

/** The legend's words for each entry. */
export const COMPARE_LABELS: Readonly<Record<CompareEntry, string>> = {
  linear: 'Linear',
  'catmull-rom': 'Catmull-Rom (lecture)',
  natural: 'Natural (C2)',
  'b-spline': 'B-spline',
  'time-scaled': 'Catmull-Rom, time-scaled',
  monotone: 'Monotone',
  'auto-clamped': 'Auto-clamped',
  flat: 'Flat tangents',
};

/** The entry's options: a scheme with the lecture's tangents, or Catmull-Rom with a rule; the figure's rule outside the keys. */
export function compareOptions(entry: CompareEntry, extrapolation: Spline['options']['extrapolation']): Required<SplineOptions> & { tangents: PlainTangentRule } {
  const rule = (COMPARE_RULES as readonly string[]).includes(entry);
  return {
    interpolation: rule ? 'catmull-rom' : (entry as Interpolation),
    tangents: rule ? (entry as PlainTangentRule) : 'uniform',
    extrapolation,
  };
}

/** The entry's spline on these keys, with the figure's rule outside them. */
export function compareSpline(entry: CompareEntry, keys: readonly Key[], extrapolation: Spline['options']['extrapolation']): Spline {
  return createSpline(keys.map((k) => ({ t: k.t, p: k.p })), compareOptions(entry, extrapolation));
}
