import { describe, expect, it } from 'vitest';
import type { FigureOptions, Key } from '../../../src/spline/index.ts';
import type { Exercise } from '../../../src/model/exercise/exercise.ts';
import { diagnose, wrongValues, type MistakeId } from '../../../src/model/exercise/mistakes.ts';
import type { NumberFieldName } from '../../../src/model/exercise/trace.ts';
import { q, WORKED_KEYS } from '../../support/lecture.ts';

function exercise(keys: readonly Key[], t: number, options: Partial<FigureOptions> = {}): Exercise {
  return { keys, t, options: { interpolation: 'catmull-rom', extrapolation: 'clamp', tangents: 'uniform', ...options } };
}
const linear = (t: number, extrapolation: 'clamp' | 'extrapolate' = 'clamp') => exercise(WORKED_KEYS, t, { interpolation: 'linear', extrapolation });
const cubic = (t: number, options: Partial<FigureOptions> = {}) => exercise(WORKED_KEYS, t, options);

/** Each id's values for one field, as strings, sorted. */
function valuesOf(ex: Exercise, mistake: MistakeId, field: NumberFieldName): string[] {
  return wrongValues(ex).filter((w) => w.mistake === mistake && w.field === field).map((w) => w.value.toString()).sort();
}

describe('diagnosis on the worked example, linear, t = 3 (segment 1, u = 1/3, p = 0)', () => {
  it('segment-off-by-one: segments 0 and 2', () => {
    expect(valuesOf(linear(3), 'segment-off-by-one', 'segment')).toEqual(['0', '2']);
    expect(diagnose(linear(3), 'segment', q('2'))).toEqual(['segment-off-by-one']);
  });
  it('u-from-end: 1 − 1/3 = 2/3', () => expect(diagnose(linear(3), 'u', q('2/3'))).toEqual(['u-from-end']));
  it('u-not-normalised: t − t₁ = 3 − 2 = 1', () => expect(diagnose(linear(3), 'u', q('1'))).toEqual(['u-not-normalised']));
  it('u-whole-range: (3 − 0)/(5 − 0) = 3/5', () => expect(diagnose(linear(3), 'u', q('3/5'))).toEqual(['u-whole-range']));
  it('u-wrong-segment: on segment 0, (3 − 0)/(2 − 0) = 3/2; there is no segment 2', () => {
    expect(valuesOf(linear(3), 'u-wrong-segment', 'u')).toEqual(['3/2']);
  });
  it('controls-wrong-segment: segment 0 has p₀ = 0, p₁ = 2', () => {
    expect(diagnose(linear(3), 'b0', q('0'))).toEqual(['controls-wrong-segment']);
    expect(diagnose(linear(3), 'b1', q('2'))).toEqual(['controls-wrong-segment']);
  });
  it('p-weights-swapped: 2·(1/3) + (−4)·(2/3) = −2', () => expect(diagnose(linear(3), 'p', q('-2'))).toEqual(['p-weights-swapped']));
  it('no Catmull-Rom mistakes and no p-linear-for-cubic for a linear segment', () => {
    const ids = new Set(wrongValues(linear(3)).map((w) => w.mistake));
    for (const id of ['controls-third', 'controls-half', 'controls-sign', 'controls-end-reflected', 'p-linear-for-cubic', 'p-wrong-rule'] as const) {
      expect(ids.has(id)).toBe(false);
    }
  });
  it('a right answer and an unknown wrong one are no diagnosis', () => {
    expect(diagnose(linear(3), 'u', q('1/3'))).toEqual([]);
    expect(diagnose(linear(3), 'u', q('7/11'))).toEqual([]);
  });
});

describe('diagnosis on the worked keys under Catmull-Rom', () => {
  // t = 3, segment 1 (the last): b0 = 2, b1 = 2 + (−4 − 0)/6 = 4/3, b2 = −4 − (−4 − 2)/6 = −3, b3 = −4; p = 10/27.
  it('controls-third: b1 = 2 + (−4)/3 = 2/3; b2 = −4 + 6/3 = −2, which is also the reflected end rule', () => {
    expect(diagnose(cubic(3), 'b1', q('2/3'))).toEqual(['controls-third']);
    expect(diagnose(cubic(3), 'b2', q('-2'))).toEqual(['controls-third', 'controls-end-reflected']);
  });
  it('controls-half: b1 = 2 + (−4)/2 = 0; b2 = −4 + 6/2 = −1', () => {
    expect(diagnose(cubic(3), 'b1', q('0'))).toEqual(['controls-half']);
    expect(diagnose(cubic(3), 'b2', q('-1'))).toEqual(['controls-half']);
  });
  it('controls-sign: b1 = 2 − (−4)/6 = 8/3; b2 = −4 + (−6)/6 = −5', () => {
    expect(diagnose(cubic(3), 'b1', q('8/3'))).toEqual(['controls-sign']);
    expect(diagnose(cubic(3), 'b2', q('-5'))).toEqual(['controls-sign']);
  });
  it('controls-end-reflected at the first segment (t = 1): p₋₁ = 2·0 − 2 = −2, b1 = 0 + (2 + 2)/6 = 2/3, with controls-third', () => {
    // b0 = 0, b1 = 0 + (2 − 0)/6 = 1/3, so 1/3 in place of 1/6 also gives 2/3.
    expect(diagnose(cubic(1), 'b1', q('2/3'))).toEqual(['controls-third', 'controls-end-reflected']);
    expect(valuesOf(cubic(1), 'controls-end-reflected', 'b2')).toEqual([]);
  });
  it('controls-wrong-tangents: time-scaled b1 = 2 + (5 − 2)/3·(−4 − 0)/(5 − 0) = 6/5; b2 is −3 both ways, so no diagnosis', () => {
    expect(diagnose(cubic(3), 'b1', q('6/5'))).toEqual(['controls-wrong-tangents']);
    expect(valuesOf(cubic(3), 'controls-wrong-tangents', 'b2')).toEqual([]);
  });
  it('controls-wrong-segment: segment 0 is 0, 1/3, 2 + 4/6 = 8/3, 2', () => {
    expect(['b0', 'b1', 'b2', 'b3'].map((f) => valuesOf(cubic(3), 'controls-wrong-segment', f as NumberFieldName))).toEqual([['0'], ['1/3'], ['8/3'], ['2']]);
  });
  it('p-linear-for-cubic: 2 + (1/3)(−4 − 2) = 0, the linear answer', () => expect(diagnose(cubic(3), 'p', q('0'))).toEqual(['p-linear-for-cubic']));
  it('p-weights-swapped: at u = 2/3, (2 + 8 − 36 − 32)/27 = −58/27', () => expect(diagnose(cubic(3), 'p', q('-58/27'))).toEqual(['p-weights-swapped']));
  it('under time-scaled tangents the 1/3 rule doubles the offset: b1 = 2 + 2·(−4/5) = 2/5, b2 = −2 (and reflected)', () => {
    const scaled = cubic(3, { tangents: 'time-scaled' });
    expect(diagnose(scaled, 'b1', q('2/5'))).toEqual(['controls-third']);
    expect(diagnose(scaled, 'b2', q('-2'))).toEqual(['controls-third', 'controls-end-reflected']);
    expect(diagnose(scaled, 'b1', q('4/3'))).toEqual(['controls-wrong-tangents']);
  });
});

describe('step 1 at a key, u on the neighbouring segments, outside the keys', () => {
  it('segment-ends-here: t = 2 is key 1, which starts segment 1; segment 0 ends there', () => {
    expect(diagnose(linear(2), 'segment', q('0'))).toEqual(['segment-ends-here']);
    expect(diagnose(linear(2), 'segment', q('2'))).toEqual(['segment-off-by-one']);
  });
  it('at the last key (t = 5, segment 1, u = 1) segment 0 is off by one, not ends-here', () => {
    expect(diagnose(linear(5), 'segment', q('0'))).toEqual(['segment-off-by-one']);
  });
  it('u-wrong-segment both ways: keys at 0, 1, 3, 6 and t = 2 (segment 1, u = 1/2): 2/1 = 2 and (2 − 3)/3 = −1/3', () => {
    const ex = exercise([{ t: 0, p: 0 }, { t: 1, p: 1 }, { t: 3, p: 2 }, { t: 6, p: 0 }], 2, { interpolation: 'linear' });
    expect(valuesOf(ex, 'u-wrong-segment', 'u')).toEqual(['-1/3', '2']);
  });
  it('u-not-held: before the keys (t = −1) u is held at 0; (−1 − 0)/(2 − 0) = −1/2 is the formula unheld', () => {
    expect(diagnose(linear(-1, 'extrapolate'), 'u', q('-1/2'))).toEqual(['u-not-held']);
    expect(diagnose(linear(-1, 'extrapolate'), 'u', q('1'))).toEqual(['u-from-end']);
  });
  it('p-wrong-rule, linear, t = 6: clamp holds −4; extrapolating along (−4 − 2)/3 = −2 gives −6', () => {
    expect(diagnose(linear(6, 'clamp'), 'p', q('-6'))).toEqual(['p-wrong-rule']);
    expect(diagnose(linear(6, 'extrapolate'), 'p', q('-4'))).toEqual(['p-wrong-rule']);
  });
  it('p-wrong-rule, Catmull-Rom, t = 6: the end slope 3(b3 − b2)/3 = 3(−4 + 3)/3 = −1 gives −5; clamping gives −4', () => {
    expect(diagnose(cubic(6, { extrapolation: 'extrapolate' }), 'p', q('-4'))).toEqual(['p-wrong-rule']);
    expect(diagnose(cubic(6), 'p', q('-5'))).toEqual(['p-wrong-rule']);
  });
  it('p-linear-for-cubic outside: along the chord (−4 − 2)/3 = −2 per unit, −4 − 2 = −6', () => {
    expect(diagnose(cubic(6, { extrapolation: 'extrapolate' }), 'p', q('-6'))).toEqual(['p-linear-for-cubic']);
  });
  it('a single key has no wrong methods', () => {
    expect(wrongValues(exercise([{ t: 0, p: 1 }], 0))).toEqual([]);
  });
});
