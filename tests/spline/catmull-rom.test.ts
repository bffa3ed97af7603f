import { describe, expect, it } from 'vitest';
import { createSpline } from '../../src/spline/index.ts';

// Keys p = 0, 6, 12, 0, 6 at t = 0..4, worked by hand with the lecture's formulas.
const VALUES = [0, 6, 12, 0, 6];
const spline = createSpline({ values: VALUES });

describe('Catmull-Rom control points, worked by hand', () => {
  it('first segment uses b1 = b0 + (p1 − p0)/6', () => {
    // b1 = 0 + (6 − 0)/6 = 1; b2 = p1 − (p2 − p0)/6 = 6 − 12/6 = 4.
    expect(spline.controls(0)).toEqual([0, 1, 4, 6]);
  });

  it('interior segment uses the neighbours on both sides', () => {
    // segment 1: b1 = 6 + (12 − 0)/6 = 8; b2 = 12 − (0 − 6)/6 = 13.
    expect(spline.controls(1)).toEqual([6, 8, 13, 12]);
    // segment 2: b1 = 12 + (0 − 6)/6 = 11; b2 = 0 − (6 − 12)/6 = 1.
    expect(spline.controls(2)).toEqual([12, 11, 1, 0]);
  });

  it('last segment uses b2 = b3 − (p_n − p_{n−1})/6', () => {
    // segment 3: b1 = 0 + (6 − 12)/6 = −1; b2 = 6 − (6 − 0)/6 = 5.
    expect(spline.controls(3)).toEqual([0, -1, 5, 6]);
  });

  it('a two-key spline gets both end rules', () => {
    const two = createSpline([
      { t: 1, p: 3 },
      { t: 4, p: 9 },
    ]);
    // b1 = 3 + 6/6 = 4; b2 = 9 − 6/6 = 8.
    expect(two.controls(0)).toEqual([3, 4, 8, 9]);
    // Slope at the ends in time units: 3(b1 − b0)/(t1 − t0) = 3·1/3 = 1.
    expect(two.derivative(1)).toBeCloseTo(1, 14);
    expect(two.derivative(4)).toBeCloseTo(1, 14);
  });

  it('the middle of segment 1 is the Bernstein mix (6 + 3·8 + 3·13 + 12)/8 = 81/8', () => {
    expect(spline.evaluate(1.5)).toBeCloseTo(81 / 8, 13);
    expect(spline.lookupExact(1.5).p.toString()).toBe('81/8');
  });

  it('linear controls are the two keys', () => {
    const linear = createSpline({ values: VALUES }, { interpolation: 'linear' });
    expect(linear.controls(2)).toEqual([12, 0]);
  });

  it('rejects a segment that does not exist, naming the range', () => {
    expect(() => spline.controls(4)).toThrow('segment 4 does not exist: this spline has segments 0 to 3');
    expect(() => spline.controls(0.5)).toThrow(/segment 0.5 does not exist/);
  });
});

describe('time-scaled tangents', () => {
  it('on uneven keys use the slope in time units, a third of the duration along', () => {
    // keys <0,0>, <1,2>, <4,3>: slope at key 1 = (3 − 0)/(4 − 0) = 3/4.
    // segment 0: b1 = 0 + (1/3)·slope_0 with slope_0 = (2 − 0)/(2·1) = 1 → 1/3; b2 = 2 − (1/3)(3/4) = 7/4.
    // segment 1: b1 = 2 + (3/3)(3/4) = 11/4; slope_2 = (3 − 2)/(2·3) = 1/6; b2 = 3 − 1·(1/6) = 17/6.
    const s = createSpline(
      [
        { t: 0, p: 0 },
        { t: 1, p: 2 },
        { t: 4, p: 3 },
      ],
      { tangents: 'time-scaled' },
    );
    expect(s.lookupExact(0.5).controls.map(String)).toEqual(['0', '1/3', '7/4', '2']);
    expect(s.lookupExact(2).controls.map(String)).toEqual(['2', '11/4', '17/6', '3']);
    expect(s.derivative(1, 'left')).toBeCloseTo(0.75, 14);
    expect(s.derivative(1, 'right')).toBeCloseTo(0.75, 14);
  });
});
