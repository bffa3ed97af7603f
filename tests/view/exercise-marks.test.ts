import { describe, expect, it } from 'vitest';
import { Rational } from '../../src/spline/index.ts';
import { exerciseTrace, type ExerciseProgress, type FieldProgress } from '../../src/model/exercise/index.ts';
import { mistakeMarks } from '../../src/view/exercise/marks';

/*
 * Which answers on record the plot marks. The keys of tests/engines/exercise.browser.test.ts's slips,
 * worked there: ⟨0, 0⟩ ⟨1, 6⟩ ⟨3, 12⟩ ⟨4, 0⟩ ⟨6, 6⟩, Catmull-Rom, uniform, t = 1.5: segment 1, u = 1/4,
 * b1 = 8 (12 is controls-half), b2 = 13, p = 507/64 (753/64 is p-weights-swapped).
 */
const trace = exerciseTrace({
  keys: [{ t: 0, p: 0 }, { t: 1, p: 6 }, { t: 3, p: 12 }, { t: 4, p: 0 }, { t: 6, p: 6 }],
  t: 1.5,
  options: { interpolation: 'catmull-rom', extrapolation: 'clamp', tangents: 'uniform' },
});
const wrong = (given: string): FieldProgress => ({ given, verdict: 'incorrect', attempts: 1, hints: 0 });
const right = (given: string): FieldProgress => ({ given, verdict: 'correct', attempts: 1, hints: 0 });
const marks = (record: ExerciseProgress) => {
  const m = mistakeMarks(trace, record);
  // Fractions as "3/4", for reading.
  return m && JSON.parse(JSON.stringify(m, (_k, v: unknown) => (v instanceof Rational ? v.toString() : v)));
};

describe('mistakeMarks: the diagnosed wrong answers on record, as the student gave them', () => {
  it('nothing on record, or only right answers: nothing marked', () => {
    expect(mistakeMarks(trace, {})).toBeUndefined();
    expect(mistakeMarks(trace, { segment: right('1'), u: right('1/4') })).toBeUndefined();
  });
  it('a wrong segment, u, control point and p, each diagnosed: each marked with the value given', () => {
    expect(marks({ segment: wrong('2') })).toEqual({ segment: 2 });
    expect(marks({ segment: right('1'), u: wrong(' 3/4') })).toEqual({ u: { value: '3/4', given: ' 3/4' } });
    expect(marks({ b0: right('6'), b1: wrong('12'), b2: wrong('11') })).toEqual({ controls: [{ k: 1, value: '12' }, { k: 2, value: '11' }] });
    expect(marks({ p: wrong('753/64') })).toEqual({ p: '753/64' });
  });
  it('a wrong answer no known method gives, a revealed field, or text that is not a number: not marked', () => {
    expect(mistakeMarks(trace, { u: wrong('7/11') })).toBeUndefined();
    expect(mistakeMarks(trace, { u: { given: '3/4', verdict: 'revealed', attempts: 1, hints: 3 } })).toBeUndefined();
    expect(mistakeMarks(trace, { u: { given: 'x', verdict: 'invalid', attempts: 1, hints: 0 } })).toBeUndefined();
  });
});
