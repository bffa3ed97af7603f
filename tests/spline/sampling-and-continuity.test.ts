import { describe, expect, it } from 'vitest';
import { createSpline } from '../../src/spline/index.ts';
import { WORKED_KEYS } from '../support/lecture';

describe('bulk evaluation', () => {
  const spline = createSpline(WORKED_KEYS, { interpolation: 'linear' });

  it('sample fills a Float64Array with the values at the given times', () => {
    expect(Array.from(spline.sample([0, 1, 3, 4, 6]))).toEqual([0, 1, 0, -2, -4]);
    const out = new Float64Array(3);
    expect(spline.sample([2, 5, -1], out)).toBe(out);
    expect(Array.from(out)).toEqual([2, -4, 0]);
  });

  it('sampleRange takes count evenly spaced times, both ends included', () => {
    expect(Array.from(spline.sampleRange(-1, 5, 7))).toEqual([0, 0, 1, 2, 0, -2, -4]);
    expect(Array.from(spline.sampleRange(3, 3, 1))).toEqual([0]);
    expect(() => spline.sampleRange(0, 1, 0)).toThrow('count must be a positive integer, got 0');
    expect(() => spline.sample([1, 2], new Float64Array(1))).toThrow('out has room for 1 values, 2 needed');
  });
});

describe('continuity report, against jumps worked by hand', () => {
  it('linear keys <0,0>, <2,2>, <5,−4>: C0 at key 1, slope jump −2 − 1 = −3', () => {
    const [join] = createSpline(WORKED_KEYS, { interpolation: 'linear' }).continuity();
    expect(join).toMatchObject({ key: 1, t: 2, order: 'C0' });
    expect(join?.valueJump).toBe(0);
    expect(join?.slopeJump).toBe(-3);
    expect(join?.curvatureJump).toBe(0);
  });

  it('Catmull-Rom at uniform times 0, 6, 12, 0, 6: C1 everywhere, curvature jumps by hand', () => {
    // Segment 0 = [0, 1, 4, 6]: p'' at u = 1 is 6(b3 − 2b2 + b1) = 6(6 − 8 + 1) = −6.
    // Segment 1 = [6, 8, 13, 12]: p'' at u = 0 is 6(b2 − 2b1 + b0) = 6(13 − 16 + 6) = 18. Jump 24.
    const joins = createSpline({ values: [0, 6, 12, 0, 6] }).continuity();
    expect(joins.map((j) => j.order)).toEqual(['C1', 'C1', 'C1']);
    expect(joins[0]?.slopeJump).toBeCloseTo(0, 12);
    expect(joins[0]?.curvatureJump).toBeCloseTo(24, 12);
  });

  it('uniform tangents on uneven times keep C1 in u but not in t', () => {
    // keys <0,0>, <1,3>, <4,6>: slope in u at key 1 is (6 − 0)/2 = 3 for both segments;
    // in t that is 3/1 on the left and 3/3 = 1 on the right: a jump of −2.
    const [join] = createSpline([
      { t: 0, p: 0 },
      { t: 1, p: 3 },
      { t: 4, p: 6 },
    ]).continuity();
    expect(join?.order).toBe('C0');
    expect(join?.slopeJump).toBeCloseTo(-2, 12);
  });
});
