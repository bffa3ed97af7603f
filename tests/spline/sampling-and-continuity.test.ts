import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Key, bezier, createSpline } from '../../src/spline/index.ts';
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

  /** Gaps spread 10^−3 … 10^3 apart, so a sorted walk both stays in segments and skips dense runs of them. */
  const keySet = fc
    .record({
      gaps: fc.array(fc.double({ min: -3, max: 3, noNaN: true }).map((e) => 10 ** e), { minLength: 1, maxLength: 30 }),
      values: fc.array(fc.double({ min: -100, max: 100, noNaN: true }), { minLength: 31, maxLength: 31 }),
    })
    .map(({ gaps, values }) => {
      const keys: Key[] = [{ t: 0, p: values[0] as number }];
      gaps.forEach((g, i) => keys.push({ t: (keys[i] as Key).t + g, p: values[i + 1] as number }));
      return keys;
    });

  it('sample and sampleRange on explicit times (a walk from the last segment) give evaluate’s values bit for bit, sorted or not, outside the keys too (property)', () => {
    fc.assert(
      fc.property(
        keySet,
        fc.constantFrom('clamp' as const, 'extrapolate' as const, 'loop' as const),
        fc.array(fc.double({ min: -0.2, max: 1.2, noNaN: true }), { minLength: 1, maxLength: 40 }),
        fc.integer({ min: 1, max: 300 }),
        (keys, extrapolation, fractions, count) => {
          const a = (keys[0] as Key).t;
          const b = (keys[keys.length - 1] as Key).t;
          const keyTimes = keys.flatMap((k) => [k.t, k.t - Math.abs(k.t) * 2 ** -52 - Number.MIN_VALUE]);
          const sorted = [...fractions.map((f) => a + f * (b - a)), ...keyTimes].sort((x, y) => x - y);
          // Sorted, then back to front, then a jump into the middle and on.
          const times = [...sorted, ...sorted.slice().reverse(), ...sorted.slice(sorted.length >> 1)];
          const walked = createSpline(keys, { extrapolation });
          // A second spline for the reference values, so no state of the first one's walk is shared.
          const single = createSpline(keys, { extrapolation });
          const sampled = walked.sample(times);
          times.forEach((t, k) => expect(sampled[k]).toBe(single.evaluate(t)));
          // sampleRange's times: tStart + k·(tEnd − tStart)/(count − 1), the last one tEnd itself.
          const tStart = a - 0.1 * (b - a);
          const ranged = walked.sampleRange(tStart, b, count);
          const step = count > 1 ? (b - tStart) / (count - 1) : 0;
          for (let k = 0; k < count; k++) {
            const t = k === count - 1 ? (count > 1 ? b : tStart) : tStart + k * step;
            expect(ranged[k]).toBe(single.evaluate(t));
          }
        },
      ),
      { numRuns: 200 },
    );
  });

  it('sample on explicit times matches each segment’s Bezier at u = (t − t_i)/(t_{i+1} − t_i), a sweep through keys 0, 1, 3, 3.5, 10', () => {
    const keys: Key[] = [
      { t: 0, p: 0 },
      { t: 1, p: 2 },
      { t: 3, p: -1 },
      { t: 3.5, p: 4 },
      { t: 10, p: 1 },
    ];
    const spline = createSpline(keys);
    const times = Array.from({ length: 101 }, (_, k) => k / 10);
    const sampled = spline.sample(times);
    times.forEach((t, k) => {
      const i = t >= 3.5 ? 3 : t >= 3 ? 2 : t >= 1 ? 1 : 0;
      const t0 = (keys[i] as Key).t;
      const t1 = (keys[i + 1] as Key).t;
      const expected = i === 3 && t === 10 ? 1 : bezier(spline.controls(i), (t - t0) / (t1 - t0));
      expect(sampled[k]).toBeCloseTo(expected, 12);
    });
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
