import { createSpline, Rational, type ExactLookup, type Extrapolation, type Step } from '../../spline/core.ts';
import type { Exercise } from './exercise.ts';

/** A field that takes a number: step 1's segment, step 2's u, step 3's control points, step 4's p. */
export type NumberFieldName = 'segment' | 'u' | 'b0' | 'b1' | 'b2' | 'b3' | 'p';
/** A field that takes one of a few words: outside the keys, step 1 also asks where t lies and which rule applies. */
export type ChoiceFieldName = 'region' | 'rule';
/** The answer fields, named as the page's `data-answer` hooks name them. */
export type FieldName = NumberFieldName | ChoiceFieldName;

export interface NumberField {
  readonly name: NumberFieldName;
  readonly kind: 'number';
  readonly expected: Rational;
}

export interface ChoiceField {
  readonly name: ChoiceFieldName;
  readonly kind: 'choice';
  readonly expected: string;
  /** Every answer the field takes, in the order a menu would list them. */
  readonly choices: readonly string[];
}

export type Field = NumberField | ChoiceField;

export interface TraceStep {
  readonly step: Step;
  /** In the order the page asks them. */
  readonly fields: readonly Field[];
}

/** An exercise's expected answers, step by step, all exact; `lookup` is the math's exact trace they come from. */
export interface ExerciseTrace {
  readonly exercise: Exercise;
  readonly lookup: ExactLookup;
  readonly steps: readonly [TraceStep, TraceStep, TraceStep, TraceStep];
}

export const REGION_CHOICES = ['before', 'after'] as const;
export const RULE_CHOICES: readonly Extrapolation[] = ['clamp', 'extrapolate'];

const number = (name: NumberFieldName, expected: Rational): NumberField => ({ name, kind: 'number', expected });

/** The control-point fields of step 3: `b0 b1` for linear (the lecture's p_i, p_{i+1}), `b0 … b3` for Catmull-Rom. */
export function controlFieldNames(count: number): NumberFieldName[] {
  return (['b0', 'b1', 'b2', 'b3'] as const).slice(0, count);
}

/**
 * The four steps' expected answers for an exercise, from the math's exact lookup:
 * step 1 the segment (and, outside the keys, the region and the rule), step 2 u (held at 0 or 1
 * outside the keys, as the lookup holds it), step 3 the control points, step 4 p.
 * Throws the math's SplineError for keys or options it refuses.
 */
/** The field of that name, or undefined when this exercise does not ask it (region outside the keys only, b2 b3 Catmull-Rom only). */
export function traceField(trace: ExerciseTrace, name: FieldName): Field | undefined {
  for (const step of trace.steps) for (const field of step.fields) if (field.name === name) return field;
  return undefined;
}

export function exerciseTrace(exercise: Exercise): ExerciseTrace {
  const lookup = createSpline(exercise.keys, exercise.options).lookupExact(exercise.t);
  const step1: Field[] = [number('segment', Rational.of(BigInt(lookup.segment)))];
  if (lookup.region !== 'inside') {
    step1.push({ name: 'region', kind: 'choice', expected: lookup.region, choices: REGION_CHOICES });
    step1.push({ name: 'rule', kind: 'choice', expected: exercise.options.extrapolation, choices: RULE_CHOICES });
  }
  const names = controlFieldNames(lookup.controls.length);
  return {
    exercise,
    lookup,
    steps: [
      { step: 1, fields: step1 },
      { step: 2, fields: [number('u', lookup.u)] },
      { step: 3, fields: lookup.controls.map((b, k) => number(names[k]!, b)) },
      { step: 4, fields: [number('p', lookup.p)] },
    ],
  };
}
