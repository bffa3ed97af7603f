import { describe, expect, it } from 'vitest';
import { createSpline } from '../../src/spline/index.ts';
import { WORKED_KEYS } from '../support/lecture';

describe('clamp', () => {
  const spline = createSpline(WORKED_KEYS, { interpolation: 'linear' });

  it('holds the first value before the keys, at u = 0 of segment 0', () => {
    const trace = spline.lookup(-3);
    expect(trace).toMatchObject({ region: 'before', segment: 0, t0: 0, t1: 2, u: 0, p: 0 });
    expect(trace.slope).toBeUndefined();
    expect(spline.derivative(-3)).toBe(0);
  });

  it('holds the last value after the keys, at u = 1 of the last segment', () => {
    expect(spline.lookup(9)).toMatchObject({ region: 'after', segment: 1, t0: 2, t1: 5, u: 1, p: -4 });
  });

  it('evaluates to the end values just past the keys (a sweep’s last point an ulp past the end) and far past them', () => {
    const after = 5 + 2 ** -50;
    expect([spline.evaluate(-1e-300), spline.evaluate(-1e300), spline.evaluate(after), spline.evaluate(1e300)]).toEqual([0, 0, -4, -4]);
  });

  it('takes the last segment with u = 1 at the last key', () => {
    expect(spline.lookup(5)).toMatchObject({ region: 'inside', segment: 1, u: 1, p: -4 });
  });

  it('takes the segment that starts at a shared key time', () => {
    expect(spline.lookup(2)).toMatchObject({ segment: 1, u: 0, p: 2 });
  });
});

describe('extrapolate', () => {
  it('continues linear along (p1 − p0)/(t1 − t0) and (p_n − p_{n−1})/(t_n − t_{n−1})', () => {
    const spline = createSpline(WORKED_KEYS, { interpolation: 'linear', extrapolation: 'extrapolate' });
    // before: slope (2 − 0)/2 = 1, so p(−3) = 0 + 1·(−3) = −3.
    expect(spline.lookup(-3)).toMatchObject({ region: 'before', slope: 1, p: -3 });
    // after: slope (−4 − 2)/3 = −2, so p(7) = −4 − 2·2 = −8.
    expect(spline.lookup(7)).toMatchObject({ region: 'after', slope: -2, p: -8 });
    expect(spline.lookupExact(7).p.toString()).toBe('-8');
    expect(spline.derivative(7)).toBe(-2);
  });

  it('continues Catmull-Rom along 3(b1 − b0)/(t1 − t0) and 3(b3 − b2)/(t_n − t_{n−1})', () => {
    const spline = createSpline(WORKED_KEYS, { extrapolation: 'extrapolate' });
    // segment 0: b1 = 0 + (2 − 0)/6 = 1/3, slope 3·(1/3)/2 = 1/2.
    // segment 1: b2 = −3, slope 3·(−4 + 3)/3 = −1.
    const before = spline.lookupExact(-2);
    expect(before.slope?.toString()).toBe('1/2');
    expect(before.p.toString()).toBe('-1');
    const after = spline.lookupExact(6);
    expect(after.slope?.toString()).toBe('-1');
    expect(after.p.toString()).toBe('-5');
    expect(spline.evaluate(-2)).toBeCloseTo(-1, 14);
    expect(spline.evaluate(6)).toBeCloseTo(-5, 14);
  });

  it('keeps the end slope when a neighbouring key is huge (found by the soak test)', () => {
    // Keys ⟨0, −6e298⟩, ⟨1, 0⟩, ⟨2, 5⟩. Last segment: b2 = 5 − (5 − 0)/6 = 25/6 (p₃ missing, p₂
    // stands in), b3 = 5, so the slope is 3·(5 − 25/6)/1 = 5/2 and p(3) = 5 + 5/2 = 7.5. Its b1 is
    // 0 + (5 + 6e298)/6 ≈ 1e298: the power form's c1 + 2c2 + 3c3 loses the 5/2 under terms of 1e298.
    const spline = createSpline([{ t: 0, p: -6e298 }, { t: 1, p: 0 }, { t: 2, p: 5 }], { extrapolation: 'extrapolate' });
    expect(spline.lookup(3).slope).toBeCloseTo(2.5, 12);
    expect(spline.evaluate(3)).toBeCloseTo(7.5, 12);
    expect(spline.derivative(3)).toBeCloseTo(2.5, 12);
    expect(spline.lookup(3).p).toBeCloseTo(spline.lookupExact(3).p.toNumber(), 12);
  });
});

describe('one key', () => {
  it('is a constant everywhere, under either rule', () => {
    for (const extrapolation of ['clamp', 'extrapolate'] as const) {
      const spline = createSpline([{ t: 1, p: 7 }], { extrapolation });
      expect([spline.evaluate(-5), spline.evaluate(1), spline.evaluate(99)]).toEqual([7, 7, 7]);
      expect(spline.derivative(3)).toBe(0);
      expect(spline.lookup(1)).toMatchObject({ region: 'inside', segment: 0, u: 0, p: 7 });
      expect(spline.lookup(0).region).toBe('before');
      expect(spline.segmentCount).toBe(1);
    }
  });
});
