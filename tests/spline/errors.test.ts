import { describe, expect, it } from 'vitest';
import { createSpline } from '../../src/spline/index.ts';
import { errorOf } from '../support/error-of.ts';


describe('documented errors name the key and what is wrong', () => {
  it('zero keys', () => {
    expect(errorOf(() => createSpline([])).message).toBe('no keys: a spline needs at least one key');
    expect(errorOf(() => createSpline({ values: [] })).message).toMatch(/no keys/);
  });

  it('times not strictly increasing', () => {
    const e = errorOf(() =>
      createSpline([
        { t: 0, p: 0 },
        { t: 4, p: 1 },
        { t: 1, p: 2 },
      ]),
    );
    expect(e.message).toBe('key 2: time 1 is not after key 1 (time 4)');
    expect(e.key).toBe(2);
  });

  it('duplicate times', () => {
    const e = errorOf(() =>
      createSpline([
        { t: 0, p: 0 },
        { t: 0, p: 1 },
      ]),
    );
    expect(e.message).toBe('key 1: time 0 is not after key 0 (time 0)');
  });

  it('a non-finite time or value', () => {
    expect(errorOf(() => createSpline([{ t: Number.NaN, p: 0 }])).message).toBe('key 0: time NaN is not a finite number');
    const e = errorOf(() =>
      createSpline([
        { t: 0, p: 0 },
        { t: 1, p: Number.POSITIVE_INFINITY },
      ]),
    );
    expect(e.message).toBe('key 1: value Infinity is not a finite number');
    expect(e.key).toBe(1);
    expect(errorOf(() => createSpline({ values: [1, Number.NaN] })).message).toBe('key 1: value NaN is not a finite number');
  });

  it('a non-positive or non-finite dt, a non-finite t0', () => {
    expect(errorOf(() => createSpline({ values: [1, 2], dt: 0 })).message).toBe('dt must be a positive finite number, got 0');
    expect(errorOf(() => createSpline({ values: [1, 2], dt: -1 })).message).toMatch(/dt must be a positive finite number, got -1/);
    expect(errorOf(() => createSpline({ values: [1, 2], dt: Number.POSITIVE_INFINITY })).message).toMatch(/got Infinity/);
    expect(errorOf(() => createSpline({ values: [1, 2], start: Number.NaN })).message).toBe('start must be a finite number, got NaN');
  });

  it('a non-finite t in evaluate, derivative and lookup', () => {
    const spline = createSpline({ values: [1, 2] });
    // Explicit times too: under clamp, evaluate answers any finite t past the keys without a call, ±∞ not.
    const explicit = createSpline([{ t: 0, p: 1 }, { t: 2, p: 3 }]);
    for (const t of [Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY]) {
      expect(errorOf(() => spline.evaluate(t)).message).toBe(`t must be a finite number, got ${t}`);
      expect(errorOf(() => explicit.evaluate(t)).message).toBe(`t must be a finite number, got ${t}`);
      expect(errorOf(() => spline.derivative(t)).message).toMatch(/^t must be a finite number/);
      expect(errorOf(() => spline.secondDerivative(t)).message).toMatch(/^t must be a finite number/);
      expect(errorOf(() => spline.lookup(t)).message).toMatch(/^t must be a finite number/);
      expect(errorOf(() => spline.lookupExact(t)).message).toMatch(/^t must be a finite number/);
    }
  });

  it('unknown options', () => {
    // @ts-expect-error: testing a value outside the type
    expect(errorOf(() => createSpline({ values: [1] }, { interpolation: 'cubic' })).message).toBe(
      "interpolation must be 'catmull-rom' or 'linear' or 'natural' or 'b-spline', got \"cubic\"",
    );
    // @ts-expect-error: testing a value outside the type
    expect(errorOf(() => createSpline({ values: [1] }, { extrapolation: 'wrap' })).message).toMatch(/^extrapolation must be/);
  });

  it('malformed keys', () => {
    // @ts-expect-error: testing a value outside the type
    expect(errorOf(() => createSpline([{ t: 0, p: 0 }, null])).message).toBe('key 1: expected an object { t, p }, got null');
    // @ts-expect-error: testing a value outside the type
    expect(errorOf(() => createSpline([{ t: '1', p: 0 }])).message).toBe('key 0: time 1 is not a finite number');
  });
});
