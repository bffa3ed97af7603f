import { describe, expect, it } from 'vitest';
import { bernsteinWeights, bezier, bezierDerivative, deCasteljau } from '../../src/spline/index.ts';

describe('Bezier helpers', () => {
  it('Bernstein weights of degree 3 at u = 1/2 are 1/8, 3/8, 3/8, 1/8', () => {
    expect(bernsteinWeights(3, 0.5)).toEqual([0.125, 0.375, 0.375, 0.125]);
    expect(bernsteinWeights(1, 0.25)).toEqual([0.75, 0.25]);
  });

  it('evaluates the cubic in Bernstein form and passes through its ends', () => {
    const b = [2, 4 / 3, -3, -4];
    expect(bezier(b, 0)).toBe(2);
    expect(bezier(b, 1)).toBe(-4);
    // (8·2 + 12·(4/3) + 6·(−3) + 1·(−4))/27 = 10/27
    expect(bezier(b, 1 / 3)).toBeCloseTo(10 / 27, 15);
  });

  it("p'(0) = 3(b1 − b0), p'(1) = 3(b3 − b2), and 3/2·(b2 + b3 − b0 − b1) in the middle", () => {
    const b = [0, 1, 4, 6];
    expect(bezierDerivative(b, 0)).toBe(3);
    expect(bezierDerivative(b, 1)).toBe(6);
    // p'(1/2) = 3/4 (b1 − b0) + 6/4 (b2 − b1) + 3/4 (b3 − b2) = 3/4 + 9/2 + 3/2 = 6.75
    expect(bezierDerivative(b, 0.5)).toBe(6.75);
  });

  it('de Casteljau returns every level down to the point', () => {
    const levels = deCasteljau([0, 1, 4, 6], 0.5);
    expect(levels).toEqual([[0, 1, 4, 6], [0.5, 2.5, 5], [1.5, 3.75], [2.625]]);
    expect(bezier([0, 1, 4, 6], 0.5)).toBe(2.625);
  });
});
