import { describe, expect, it } from 'vitest';
import { type Key, type TangentRule, createSpline } from '../../src/spline/index.ts';
import { errorOf } from '../support/error-of.ts';
import { WORKED_KEYS } from '../support/lecture.ts';

/** Uneven keys worked by hand below: gaps 1, 3, 2; secants s0 = 2, s1 = 1/3, s2 = −3/2. */
const UNEVEN: readonly Key[] = [
  { t: 0, p: 0 },
  { t: 1, p: 2 },
  { t: 4, p: 3 },
  { t: 6, p: 0 },
];

const exactControls = (keys: readonly Key[], tangents: TangentRule, t: number) =>
  createSpline(keys, { tangents }).lookupExact(t).controls.map(String);

describe('every tangent rule on the worked example (keys 0:0, 2:2, 5:−4), segment 1 at t = 3, u = 1/3', () => {
  // p(1/3) = (8·b0 + 12·b1 + 6·b2 + b3)/27.
  it("'uniform', the lecture's: b1 = 2 + (−4 − 0)/6 = 4/3, b2 = −4 − (−4 − 2)/6 = −3, p = 10/27", () => {
    const e = createSpline(WORKED_KEYS).lookupExact(3);
    expect(e.controls.map(String)).toEqual(['2', '4/3', '-3', '-4']);
    expect(e.p.toString()).toBe('10/27');
    expect(e.tangents?.[0]).toMatchObject({ key: 1, rule: 'uniform', source: 'rule', handles: 'auto' });
    // d = (p2 − p0)/2 = −2 on both sides of key 1; at key 2, d⁻ = (p2 − p1)/2 = −3 (the end key is its own neighbour).
    expect([e.tangents?.[0].in?.d, e.tangents?.[0].out?.d, e.tangents?.[1].in?.d].map(String)).toEqual(['-2', '-2', '-3']);
    expect(e.tangents?.[1].out).toBeNull();
  });

  it('cardinal, tension 1/2: b1 = 2 + (1/2)(−4)/6 = 5/3, b2 = −4 − (1/2)(−6)/6 = −7/2, p = 11/27', () => {
    const e = createSpline(WORKED_KEYS, { tangents: { rule: 'cardinal', tension: 0.5 } }).lookupExact(3);
    expect(e.controls.map(String)).toEqual(['2', '5/3', '-7/2', '-4']);
    expect(e.p.toString()).toBe('11/27');
    expect(e.tangents?.[0].rule).toBe('cardinal');
  });

  it('cardinal, tension 1: flat tangents, b1 = p1 and b2 = p2', () => {
    expect(exactControls(WORKED_KEYS, { rule: 'cardinal', tension: 1 }, 3)).toEqual(['2', '2', '-4', '-4']);
  });

  it('Kochanek-Bartels, continuity 1/2: d⁺₁ = (3/4)·2 + (1/4)(−6) = 0, d⁻₂ = (1/4)(−6) = −3/2, p = 5/9', () => {
    const e = createSpline(WORKED_KEYS, { tangents: { rule: 'kochanek-bartels', tension: 0, continuity: 0.5, bias: 0 } }).lookupExact(3);
    expect(e.controls.map(String)).toEqual(['2', '2', '-7/2', '-4']);
    expect(e.p.toString()).toBe('5/9');
    // d⁻₁ = (1/4)·2 + (3/4)(−6) = −4 ≠ d⁺₁: continuity ≠ 0 puts a corner at the key.
    expect(e.tangents?.[0].in?.d.toString()).toBe('-4');
    expect(e.tangents?.[0].in?.slope.toString()).toBe('-2');
  });

  it('Kochanek-Bartels T = 1/2, C = −1/2, B = 1/2 at key 1: d⁺ = (3/16)·2 + (3/16)(−6) = −3/4, d⁻ = (9/16)·2 + (1/16)(−6) = 3/4', () => {
    const rule = { rule: 'kochanek-bartels', tension: 0.5, continuity: -0.5, bias: 0.5 } as const;
    // Segment 1: b1 = 2 + (−3/4)/3 = 7/4. Segment 0: b2 = 2 − (3/4)/3 = 7/4.
    expect(exactControls(WORKED_KEYS, rule, 3)[1]).toBe('7/4');
    expect(exactControls(WORKED_KEYS, rule, 1)[2]).toBe('7/4');
  });

  it("'monotone': key 1 is a peak, slope 0; key 2's end slope (3·(−2) − 0)/2 = −3, b2 = −4 − (3/3)(−3) = −1, p = 10/9", () => {
    const e = createSpline(WORKED_KEYS, { tangents: 'monotone' }).lookupExact(3);
    expect(e.controls.map(String)).toEqual(['2', '2', '-1', '-4']);
    expect(e.p.toString()).toBe('10/9');
    expect(e.tangents?.[1].in?.slope.toString()).toBe('-3');
  });

  it("'auto-clamped' and 'flat': key 1 a peak and key 2 an end, both flat: b1 = 2, b2 = −4, p = 4/9", () => {
    for (const tangents of ['auto-clamped', 'flat'] as const) {
      const e = createSpline(WORKED_KEYS, { tangents }).lookupExact(3);
      expect(e.controls.map(String)).toEqual(['2', '2', '-4', '-4']);
      expect(e.p.toString()).toBe('4/9');
    }
  });

  it("'time-scaled' as before: slope at key 1 = −4/5, b1 = 2 + (3/3)(−4/5) = 6/5; key 2's neighbour at t = 8: slope −1, b2 = −3", () => {
    const e = createSpline(WORKED_KEYS, { tangents: 'time-scaled' }).lookupExact(3);
    expect(e.controls.map(String)).toEqual(['2', '6/5', '-3', '-4']);
    expect(e.p.toString()).toBe('14/45');
    expect(e.tangents?.[0].out?.slope.toString()).toBe('-4/5');
    // d⁺ in segment 1's units: slope · duration = −4/5 · 3.
    expect(e.tangents?.[0].out?.d.toString()).toBe('-12/5');
  });

  it('the float lookup reports the same step 3 as the exact one', () => {
    const s = createSpline(WORKED_KEYS, { tangents: { rule: 'kochanek-bartels', tension: 0, continuity: 0.5, bias: 0 } });
    const l = s.lookup(3);
    expect(l.controls).toEqual([2, 2, -3.5, -4]);
    expect(l.mode).toBe('cubic');
    expect(l.tangents?.[0].in?.d).toBe(-4);
    expect(l.tangents?.[0].out?.d).toBe(0);
    expect(l.p).toBeCloseTo(5 / 9, 14);
  });
});

describe('the rules on uneven keys 0:0, 1:2, 4:3, 6:0', () => {
  it('monotone: m1 = 2·min(2, 1/3, (19/12)/2) = 2/3, m2 = 0 (a peak), ends m0 = (6 − 2/3)/2 = 8/3, m3 = (−9/2)/2 = −9/4', () => {
    // Segment 0 (h = 1): b1 = 0 + (1/3)(8/3) = 8/9, b2 = 2 − (1/3)(2/3) = 16/9.
    expect(exactControls(UNEVEN, 'monotone', 0.5)).toEqual(['0', '8/9', '16/9', '2']);
    // Segment 1 (h = 3): b1 = 2 + 2/3 = 8/3, b2 = 3. At t = 2.5, u = 1/2: (2 + 8 + 9 + 3)/8 = 11/4.
    const s = createSpline(UNEVEN, { tangents: 'monotone' });
    expect(s.lookupExact(2.5).controls.map(String)).toEqual(['2', '8/3', '3', '3']);
    expect(s.lookupExact(2.5).p.toString()).toBe('11/4');
    // Segment 2 (h = 2): b1 = 3, b2 = 0 − (2/3)(−9/4) = 3/2.
    expect(exactControls(UNEVEN, 'monotone', 5)).toEqual(['3', '3', '3/2', '0']);
  });

  it('auto-clamped: key 1 keeps the time-scaled slope (3 − 0)/(4 − 0) = 3/4 (below 3·2 and 3·(1/3)); key 2, a peak, and the ends are flat', () => {
    expect(exactControls(UNEVEN, 'auto-clamped', 0.5)).toEqual(['0', '0', '7/4', '2']);
    expect(exactControls(UNEVEN, 'auto-clamped', 2)).toEqual(['2', '11/4', '3', '3']);
    expect(exactControls(UNEVEN, 'auto-clamped', 5)).toEqual(['3', '3', '0', '0']);
  });

  it('auto-clamped clamps: keys 0:0, 1:9, 2:10, slope at key 1 = 10/2 = 5 limited to 3·(10 − 9)/1 = 3, so b1 of segment 1 reaches p2 = 10', () => {
    const keys = [{ t: 0, p: 0 }, { t: 1, p: 9 }, { t: 2, p: 10 }];
    expect(exactControls(keys, 'auto-clamped', 1.5)).toEqual(['9', '10', '10', '10']);
    expect(exactControls(keys, 'auto-clamped', 0.5)).toEqual(['0', '0', '8', '9']);
    // The lecture's time-scaled rule overshoots there: b1 = 9 + 5/3 > 10.
    expect(exactControls(keys, 'time-scaled', 1.5)[1]).toBe('32/3');
  });

  it('cardinal, tension −1 doubles the tangent: segment 1 b1 = 2 + (3 − 0)/3 = 3, b2 = 3 − (0 − 2)/3 = 11/3', () => {
    expect(exactControls(UNEVEN, { rule: 'cardinal', tension: -1 }, 2)).toEqual(['2', '3', '11/3', '3']);
  });

  it('flat: every handle level with its key', () => {
    expect(exactControls(UNEVEN, 'flat', 2)).toEqual(['2', '2', '3', '3']);
    expect(createSpline(UNEVEN, { tangents: 'flat' }).derivative(4)).toBe(0);
  });

  it('Kochanek-Bartels bias 1 takes the tangent from the left only: d = ((1 − 0)(1 + 1)(1)/2)·Δ⁻ = Δ⁻', () => {
    // Key 1: Δ⁻ = 2 → d = 2 on both sides (C = 0); segment 1: b1 = 2 + 2/3 = 8/3. Key 2: Δ⁻ = 1 → b2 = 3 − 1/3 = 8/3.
    expect(exactControls(UNEVEN, { rule: 'kochanek-bartels', tension: 0, continuity: 0, bias: 1 }, 2)).toEqual(['2', '8/3', '8/3', '3']);
  });
});

describe('a key with its own tcb', () => {
  it('overrides the rule at that key only: key 1 tcb [1/2, −1/2, 1/2] under the lecture’s rule', () => {
    const keys = [WORKED_KEYS[0]!, { ...WORKED_KEYS[1]!, tcb: [0.5, -0.5, 0.5] as const }, WORKED_KEYS[2]!];
    const s = createSpline(keys);
    const e = s.lookupExact(3);
    // b1 = 2 + (−3/4)/3 = 7/4 from key 1's TCB; b2 = −3 from the lecture's rule at key 2.
    expect(e.controls.map(String)).toEqual(['2', '7/4', '-3', '-4']);
    expect(e.tangents?.[0]).toMatchObject({ source: 'tcb', rule: 'uniform' });
    expect(e.tangents?.[0].tcb?.map(String)).toEqual(['1/2', '-1/2', '1/2']);
    expect(e.tangents?.[1].source).toBe('rule');
    expect(s.keys[1]).toEqual({ t: 2, p: 2, tcb: [0.5, -0.5, 0.5] });
  });
});

describe('bad tangent options are refused with the reason', () => {
  it('a tension outside [−1, 1], naming the range', () => {
    expect(errorOf(() => createSpline(WORKED_KEYS, { tangents: { rule: 'cardinal', tension: 1.5 } })).message).toBe(
      'tangents cardinal: tension must be a number from −1 to 1, got 1.5',
    );
    expect(errorOf(() => createSpline(WORKED_KEYS, { tangents: { rule: 'kochanek-bartels', tension: 0, continuity: -2, bias: 0 } })).message).toBe(
      'tangents kochanek-bartels: continuity must be a number from −1 to 1, got -2',
    );
  });

  it('a TCB with a missing part, on the option or on a key', () => {
    // @ts-expect-error: bias missing
    expect(errorOf(() => createSpline(WORKED_KEYS, { tangents: { rule: 'kochanek-bartels', tension: 0, continuity: 0 } })).message).toBe(
      'tangents kochanek-bartels: bias is missing (tension, continuity and bias are all needed, each from −1 to 1)',
    );
    // @ts-expect-error: a tcb of two parts
    const error = errorOf(() => createSpline([WORKED_KEYS[0]!, { t: 2, p: 2, tcb: [0.5, 0] }, WORKED_KEYS[2]!]));
    expect(error.message).toBe('key 1 tcb: bias is missing (tension, continuity and bias are all needed, each from −1 to 1)');
    expect(error.key).toBe(1);
    // @ts-expect-error: a tcb of four parts
    expect(errorOf(() => createSpline([{ t: 0, p: 0, tcb: [0, 0, 0, 0] }, { t: 1, p: 1 }])).message).toBe(
      'key 0: tcb has 4 parts, expected 3: [tension, continuity, bias]',
    );
  });

  it('an unknown rule, listing the rules', () => {
    const rules = "'uniform', 'time-scaled', 'monotone', 'auto-clamped', 'flat', { rule: 'cardinal', tension } or { rule: 'kochanek-bartels', tension, continuity, bias }";
    // @ts-expect-error: not a rule
    expect(errorOf(() => createSpline(WORKED_KEYS, { tangents: 'bezier' })).message).toBe(`tangents must be ${rules}, got "bezier"`);
    // @ts-expect-error: not a rule
    expect(errorOf(() => createSpline(WORKED_KEYS, { tangents: { rule: 'hermite' } })).message).toBe(`tangents: unknown rule "hermite": the rules are ${rules}`);
  });

  it('names a plain rule as an object too, and keeps a rule with parameters as a frozen object', () => {
    expect(createSpline(WORKED_KEYS, { tangents: { rule: 'monotone' } }).options.tangents).toBe('monotone');
    const options = createSpline(WORKED_KEYS, { tangents: { rule: 'cardinal', tension: 0.25 } }).options;
    expect(options.tangents).toEqual({ rule: 'cardinal', tension: 0.25 });
    expect(Object.isFrozen(options.tangents)).toBe(true);
  });
});
