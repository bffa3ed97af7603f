import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Key, createSpline } from '../../src/spline/index.ts';
import { errorOf } from '../support/error-of.ts';

/** A cubic Bezier at u, written out here (not the module's). */
const cubicAt = ([a0, a1, a2, a3]: readonly number[], u: number) =>
  (1 - u) ** 3 * a0! + 3 * u * (1 - u) ** 2 * a1! + 3 * u * u * (1 - u) * a2! + u ** 3 * a3!;

/*
 * Keys 0:0 and 1:1; key 0's out handle has slope 2 and weight 1/2; key 1 keeps the lecture's rule,
 * d⁻ = (1 − 0)/2 so b2 = 1 − 1/6 = 5/6. Value controls 0, 2·(1/2)·1 = 1, 5/6, 1; time controls
 * 0, 1/2, 1 − 1/3 = 2/3, 1. So t(u) = (3/2)u − u² + u³/2 and t(1/2) = 3/4 − 1/4 + 1/16 = 9/16,
 * p(1/2) = (0 + 3 + 5/2 + 1)/8 = 13/16.
 */
const WEIGHTED: readonly Key[] = [
  { t: 0, p: 0, out: { slope: 2, weight: 0.5 } },
  { t: 1, p: 1 },
];

describe('a weighted handle: time is a cubic of u, and step 2 solves t(u) = t', () => {
  it('t = 9/16: u = 1/2 and p = 13/16, with the time control points 0, 1/2, 2/3, 1', () => {
    const s = createSpline(WEIGHTED);
    const l = s.lookup(9 / 16);
    expect(Math.abs(l.u - 0.5)).toBeLessThanOrEqual(1e-12);
    expect(l.p).toBeCloseTo(13 / 16, 12);
    expect(s.evaluate(9 / 16)).toBe(l.p);
    expect(l.controls[1]).toBe(1);
    expect(l.controls[2]).toBeCloseTo(5 / 6, 15);
    expect(l.timeControls![1]).toBe(0.5);
    expect(l.timeControls![2]).toBeCloseTo(2 / 3, 15);
    expect(l.tangents?.[0].out).toMatchObject({ slope: 2, weight: 0.5 });
  });

  it('the trace records the solve: the linear guess u₀ = 9/16 first, with its residual t(u₀) − t', () => {
    const { solve, timeControls: times } = createSpline(WEIGHTED).lookup(9 / 16);
    expect(solve![0]!.u).toBe(9 / 16);
    // t(9/16) = (3/2)(9/16) − (9/16)² + (9/16)³/2 = 0.637… : 0.075… past the target.
    const t0 = 1.5 * (9 / 16) - (9 / 16) ** 2 + (9 / 16) ** 3 / 2;
    expect(solve![0]!.residual).toBeCloseTo(t0 - 9 / 16, 14);
    expect(cubicAt(times!, solve!.at(-1)!.u)).toBeCloseTo(9 / 16, 14);
    expect(solve!.length).toBeGreaterThan(1);
  });

  it('dp/dt = p′(u)/t′(u) = (5/8)/(7/8) = 5/7 at u = 1/2; at the key it is the handle’s slope, 2, weight or not', () => {
    const s = createSpline(WEIGHTED, { extrapolation: 'extrapolate' });
    expect(s.derivative(9 / 16)).toBeCloseTo(5 / 7, 12);
    expect(s.derivative(0)).toBeCloseTo(2, 14);
    // Extrapolation continues along it: p(−1) = 0 + 2·(−1).
    expect(s.evaluate(-1)).toBeCloseTo(-2, 14);
    // At key 1: 3(b3 − b2)/(3(a3 − a2)) = (1/6)/(1/3) = 1/2, the lecture's d⁻ over the duration.
    expect(s.derivative(1)).toBeCloseTo(0.5, 14);
  });

  it('continuity through a weighted join, by hand: keys 0:0 (out slope 1, weight 0.6), 2:2 (in slope 0, weight 0.2), 5:−4', () => {
    const s = createSpline([{ t: 0, p: 0, out: { slope: 1, weight: 0.6 } }, { t: 2, p: 2, in: { slope: 0, weight: 0.2 } }, { t: 5, p: -4 }]);
    // Segment 0: p controls 0, 1.2, 2, 2 and t controls 0, 1.2, 1.6, 2. At u = 1: t′ = 3(2 − 1.6) = 1.2, p′ = 0,
    // p″ = 6(2 − 2·2 + 1.2) = −4.8, so d²p/dt² = p″/t′² = −10/3. Segment 1 (key 1 aligned, slope 0; the lecture's
    // rule at key 2): 2, 2, −3, −4, d²p/dt² = 6(2 − 4 − 3)/3² = −10/3 as well.
    expect(s.secondDerivative(2, 'left')).toBeCloseTo(-10 / 3, 12);
    expect(s.secondDerivative(2, 'right')).toBeCloseTo(-10 / 3, 12);
    // dp/du: (1.2, 0) against (3, 0): one direction, unequal lengths.
    expect(s.continuity()[0]).toMatchObject({ key: 1, order: 'C2', geometric: 'G1' });
  });

  it('the exact lookup: every control point exact, u from the float solve (flagged), p from that u', () => {
    const e = createSpline(WEIGHTED).lookupExact(9 / 16);
    expect(e.controls.map(String)).toEqual(['0', '1', '5/6', '1']);
    expect(e.timeControls?.map(String)).toEqual(['0', '1/2', '2/3', '1']);
    expect(e.uFromSolve).toBe(true);
    expect(e.solve?.[0]?.u).toBe(9 / 16);
    expect(Math.abs(e.p.toNumber() - 13 / 16)).toBeLessThanOrEqual(1e-12);
  });

  it('unweighted handles at thirds keep u = (t − t_i)/(t_{i+1} − t_i): no solve is recorded', () => {
    const l = createSpline([{ t: 0, p: 0, out: { slope: 2 } }, { t: 1, p: 1 }]).lookup(9 / 16);
    expect(l.u).toBe(9 / 16);
    expect(l.solve).toBeUndefined();
    expect(l.timeControls).toBeUndefined();
  });

  it('refuses a weight outside (0, 1), naming the key: time would run backwards', () => {
    const keys = (weight: number) => [{ t: 0, p: 0 }, { t: 2, p: 1, out: { slope: 1, weight } }, { t: 5, p: 0 }];
    const error = errorOf(() => createSpline(keys(1.5)));
    expect(error.key).toBe(1);
    expect(error.message).toBe(
      "key 1: out weight 1.5 must be between 0 and 1 (exclusive): the handle's time would be at or past the next key, and time would run backwards",
    );
    expect(errorOf(() => createSpline(keys(0))).message).toBe(
      "key 1: out weight 0 must be between 0 and 1 (exclusive): the handle's time would be at or before its own key, and time would run backwards",
    );
    expect(errorOf(() => createSpline(keys(1))).message).toMatch(/^key 1: out weight 1 must be between 0 and 1/);
    expect(errorOf(() => createSpline(keys(-0.2))).message).toMatch(/^key 1: out weight -0.2 must be between 0 and 1/);
    expect(errorOf(() => createSpline(keys(Number.NaN))).message).toBe('key 1: out weight must be a number between 0 and 1 (exclusive), got NaN');
    expect(errorOf(() => createSpline(WEIGHTED).withKey(1, { t: 1, p: 1, in: { slope: 0, weight: 1 } })).key).toBe(1);
  });

  it('withKey adds and removes weights: the same spline as built from scratch', () => {
    const plain = createSpline([{ t: 0, p: 0 }, { t: 1, p: 1 }, { t: 3, p: 0 }]);
    const weighted = plain.withKey(1, { t: 1, p: 1, in: { slope: 0, weight: 0.8 } });
    const fresh = createSpline([{ t: 0, p: 0 }, { t: 1, p: 1, in: { slope: 0, weight: 0.8 } }, { t: 3, p: 0 }]);
    for (const t of [0.2, 0.5, 0.9, 1.5, 2.7]) expect(weighted.evaluate(t)).toBe(fresh.evaluate(t));
    const back = weighted.withKey(1, { t: 1, p: 1 });
    for (const t of [0.2, 0.5, 0.9, 1.5, 2.7]) expect(back.evaluate(t)).toBe(plain.evaluate(t));
  });
});

describe('weighted segments, properties', () => {
  const weight = fc.double({ min: 0.01, max: 0.99, noNaN: true });
  const slope = fc.double({ min: -50, max: 50, noNaN: true });
  const setup = fc.record({
    gaps: fc.array(fc.double({ min: 0.05, max: 10, noNaN: true }), { minLength: 2, maxLength: 6 }),
    values: fc.array(fc.double({ min: -100, max: 100, noNaN: true }), { minLength: 7, maxLength: 7 }),
    handles: fc.array(fc.record({ slope, wIn: weight, wOut: weight }), { minLength: 7, maxLength: 7 }),
    at: fc.double({ min: 0, max: 1, noNaN: true }),
  });

  it("a weighted segment's solved u satisfies |t(u) − t| ≤ 1e-9·(t_{i+1} − t_i)", () => {
    fc.assert(
      fc.property(setup, ({ gaps, values, handles, at }) => {
        let t = 0;
        const keys: Key[] = [{ t: 0, p: values[0]! }, ...gaps.map((g, i) => ({ t: (t += g), p: values[i + 1]! }))].map((k, i) => ({
          ...k,
          out: { slope: handles[i]!.slope, weight: handles[i]!.wOut },
          in: { slope: handles[i]!.slope, weight: handles[i]!.wIn },
        }));
        const s = createSpline(keys);
        const time = s.start + at * (s.end - s.start);
        const l = s.lookup(time);
        if (time <= s.start || time >= s.end) return;
        expect(l.timeControls).toBeDefined();
        expect(Math.abs(cubicAt(l.timeControls!, l.u) - time)).toBeLessThanOrEqual(1e-9 * (l.t1 - l.t0));
        expect(l.p).toBeCloseTo(cubicAt(l.controls, l.u), 9);
      }),
      { numRuns: 500 },
    );
  });
});
