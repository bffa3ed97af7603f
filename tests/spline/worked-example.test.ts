import { describe, expect, it } from 'vitest';
import { createSpline } from '../../src/spline/index.ts';
import { WORKED_KEYS } from '../support/lecture';

describe("the lecture's worked example: keys <0,0>, <2,2>, <5,−4>, linear, t = 3", () => {
  const spline = createSpline(WORKED_KEYS, { interpolation: 'linear' });

  it('finds segment 1, the interval [2, 5], u = 1/3, controls [2, −4], p = 0', () => {
    const lookup = spline.lookup(3);
    expect(lookup.region).toBe('inside');
    expect(lookup.segment).toBe(1);
    expect([lookup.t0, lookup.t1]).toEqual([2, 5]);
    expect(lookup.u).toBeCloseTo(1 / 3, 15);
    expect(lookup.controls).toEqual([2, -4]);
    expect(lookup.weights[0]).toBeCloseTo(2 / 3, 15);
    expect(lookup.weights[1]).toBeCloseTo(1 / 3, 15);
    expect(lookup.p).toBe(0);
    expect(spline.evaluate(3)).toBe(0);
  });

  it('gives the same lookup exactly: u is 1/3 and p is 0', () => {
    const exact = spline.lookupExact(3);
    expect(exact.segment).toBe(1);
    expect(exact.u.toString()).toBe('1/3');
    expect(exact.weights.map(String)).toEqual(['2/3', '1/3']);
    expect(exact.controls.map(String)).toEqual(['2', '-4']);
    expect(exact.p.toString()).toBe('0');
  });

  it('has slope (−4 − 2)/(5 − 2) = −2 on segment 1 and 1 on segment 0', () => {
    expect(spline.derivative(3)).toBe(-2);
    expect(spline.derivative(1)).toBe(1);
    expect(spline.derivative(2, 'left')).toBe(1);
    expect(spline.derivative(2, 'right')).toBe(-2);
  });
});

describe('the same keys under Catmull-Rom', () => {
  const spline = createSpline(WORKED_KEYS);

  it('segment 1 has controls [2, 4/3, −3, −4] and p(3) = 10/27', () => {
    // b1 = p1 + (p2 − p0)/6 = 2 + (−4 − 0)/6 = 4/3; b2 = p2 − (p2 − p1)/6 = −4 + 1 = −3 (end rule).
    // p(1/3) = (8/27)·2 + (12/27)·(4/3) + (6/27)·(−3) + (1/27)·(−4) = (16 + 16 − 18 − 4)/27 = 10/27.
    const exact = spline.lookupExact(3);
    expect(exact.controls.map(String)).toEqual(['2', '4/3', '-3', '-4']);
    expect(exact.weights.map(String)).toEqual(['8/27', '4/9', '2/9', '1/27']);
    expect(exact.p.toString()).toBe('10/27');
    expect(spline.evaluate(3)).toBeCloseTo(10 / 27, 14);
  });
});
