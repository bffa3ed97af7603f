import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Key, type SplineOptions, createSpline } from '../../src/spline/index.ts';
import { errorOf } from '../support/error-of.ts';
import { WORKED_KEYS } from '../support/lecture';

const value = fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true });
const options = fc.record({
  interpolation: fc.constantFrom('linear' as const, 'catmull-rom' as const),
  extrapolation: fc.constantFrom('clamp' as const, 'extrapolate' as const),
  tangents: fc.constantFrom('uniform' as const, 'time-scaled' as const),
});

/** 1..14 keys, strictly increasing times. */
const keySet = fc
  .array(fc.tuple(fc.double({ min: 0.05, max: 10, noNaN: true }), value), { minLength: 1, maxLength: 14 })
  .map((steps) => {
    let t = -3;
    return steps.map(([gap, p]) => ({ t: (t += gap), p }));
  });

/** A move of one key: its index, and a new time a fraction of the way between its neighbours. */
const moveOf = (keys: Key[]) =>
  fc.tuple(fc.nat({ max: keys.length - 1 }), fc.double({ min: 0.01, max: 0.99, noNaN: true }), value).map(([i, f, p]) => {
    const lo = i > 0 ? keys[i - 1]!.t : keys[i]!.t - 5;
    const hi = i < keys.length - 1 ? keys[i + 1]!.t : keys[i]!.t + 5;
    return { i, key: { t: lo + f * (hi - lo), p } };
  });

/** Everything a spline shows, compared bit for bit: the same kernel on the same numbers must give the same floats. */
function expectSame(a: ReturnType<typeof createSpline>, b: ReturnType<typeof createSpline>): void {
  expect(a.keys).toEqual(b.keys);
  expect([a.start, a.end, a.segmentCount]).toEqual([b.start, b.end, b.segmentCount]);
  for (let s = 0; s < a.segmentCount; s++) expect(a.controls(s)).toEqual(b.controls(s));
  const span = Math.max(1, b.end - b.start);
  for (let k = -20; k <= 120; k++) {
    const t = b.start + (span * k) / 100;
    expect(a.evaluate(t)).toBe(b.evaluate(t));
    expect(a.derivative(t)).toBe(b.derivative(t));
  }
}

describe('spline.withKey: one key replaced, the same spline as built from scratch', () => {
  it('by hand: keys 0, 1, 0, 1 (uniform); key 1 moved to p = 4 gives b1, b2 of segment 1 = 4, 1/2', () => {
    const s = createSpline({ values: [0, 1, 0, 1] });
    const moved = s.withKey(1, { t: 1, p: 4 });
    // Segment 1: b1 = p1 + (p2 − p0)/6 = 4 + 0; b2 = p2 − (p3 − p1)/6 = 0 − (1 − 4)/6 = 1/2.
    expect(moved.controls(1)).toEqual([4, 4, 0.5, 0]);
    // Segment 0: b1 = p0 + (p1 − p0)/6 = 4/6 (end rule); b2 = p1 − (p2 − p0)/6 = 4.
    expect(moved.controls(0)[1]).toBeCloseTo(2 / 3, 15);
    expect(moved.controls(0)[2]).toBe(4);
    // Segment 2: b1 = p2 + (p3 − p1)/6 = −1/2; b2 = p3 − (p3 − p2)/6 = 5/6 (end rule).
    expect(moved.controls(2)[1]).toBe(-0.5);
    expect(moved.controls(2)[2]).toBeCloseTo(5 / 6, 15);
    // The original is untouched: segment 1 is b1 = 1 + (0 − 0)/6 = 1, b2 = 0 − (1 − 1)/6 = 0.
    expect(s.controls(1)).toEqual([1, 1, 0, 0]);
    expect(s.evaluate(1)).toBe(1);
  });

  it('explicit keys, any options: withKey(i, k) equals createSpline of the changed keys (property)', () => {
    fc.assert(
      fc.property(keySet.chain((keys) => fc.tuple(fc.constant(keys), moveOf(keys), options)), ([keys, { i, key }, opts]) => {
        const changed = keys.slice();
        changed[i] = key;
        const base = createSpline(keys, opts);
        expect(base.keys).toHaveLength(keys.length); // a spline whose key list was already read copies it
        expectSame(base.withKey(i, key), createSpline(changed, opts));
        expectSame(createSpline(keys, opts).withKey(i, key), createSpline(changed, opts));
      }),
      { numRuns: 300 },
    );
  });

  it('a drag: twenty moves in a row equal the spline built from the final keys (property)', () => {
    fc.assert(
      fc.property(keySet.filter((k) => k.length >= 2), options, fc.array(fc.tuple(fc.nat(), fc.double({ min: 0.01, max: 0.99, noNaN: true }), value), { minLength: 20, maxLength: 20 }), (keys, opts: SplineOptions, moves) => {
        let spline = createSpline(keys, opts);
        const now = keys.slice();
        for (const [n, f, p] of moves) {
          const i = n % now.length;
          const lo = i > 0 ? now[i - 1]!.t : now[i]!.t - 1;
          const hi = i < now.length - 1 ? now[i + 1]!.t : now[i]!.t + 1;
          now[i] = { t: lo + f * (hi - lo), p };
          spline = spline.withKey(i, now[i]!);
        }
        expectSame(spline, createSpline(now, opts));
      }),
      { numRuns: 100 },
    );
  });

  it('uniform keys keep their times: only the value changes, as createSpline of the changed values', () => {
    fc.assert(
      fc.property(fc.array(value, { minLength: 1, maxLength: 14 }), fc.nat(), value, options, (values, n, p, opts) => {
        const i = n % values.length;
        const uniform = { values, start: 0.5, dt: 0.25 };
        const changed = values.slice();
        changed[i] = p;
        const moved = createSpline(uniform, opts).withKey(i, { t: 0.5 + i * 0.25, p });
        expect(moved.uniform).toEqual({ start: 0.5, dt: 0.25 });
        expectSame(moved, createSpline({ ...uniform, values: changed }, opts));
      }),
      { numRuns: 200 },
    );
  });

  it('refuses what createSpline refuses, naming the key; the spline stays as it was', () => {
    const s = createSpline(WORKED_KEYS);
    expect(errorOf(() => s.withKey(1, { t: 0, p: 1 })).message).toBe('key 1: time 0 is not after key 0 (time 0)');
    const late = errorOf(() => s.withKey(1, { t: 6, p: 1 }));
    expect(late.message).toBe('key 2: time 5 is not after key 1 (time 6)');
    expect(late.key).toBe(2);
    expect(errorOf(() => s.withKey(2, { t: 5, p: Number.NaN })).message).toBe('key 2: value NaN is not a finite number');
    expect(errorOf(() => s.withKey(0, { t: Infinity, p: 0 })).message).toBe('key 0: time Infinity is not a finite number');
    expect(errorOf(() => s.withKey(3, { t: 7, p: 0 })).message).toBe('withKey: index 3 is not a key of this spline (0 to 2)');
    expect(errorOf(() => s.withKey(0.5, { t: 1, p: 0 })).message).toBe('withKey: index 0.5 is not a key of this spline (0 to 2)');
    expect(errorOf(() => createSpline({ values: [1, 2], dt: 0.5 }).withKey(1, { t: 1, p: 0 })).message)
      .toBe('key 1: uniform keys keep their times: t must be 0.5, got 1');
    // The worked example still reads p(3) = 10/27 (lecture segment 1 = [2, 4/3, −3, −4]).
    expect(s.evaluate(3)).toBeCloseTo(10 / 27, 14);
  });
});
