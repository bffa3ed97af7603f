import { describe, expect, it } from 'vitest';
import { formatDecimal, formatText, shapeOf, spokenNumber } from '../../src/view/format';
import { hookValues } from '../../src/view/model';
import { createSpline } from '../../src/spline';
import { q, WORKED_KEYS } from '../support/lecture';

describe('numbers as the step panel shows them', () => {
  it('writes exact values as the lecture does: integers, short decimals, fractions, Unicode minus', () => {
    expect(formatText(q(1, 3))).toBe('1/3');
    expect(formatText(q(-4))).toBe('−4');
    expect(formatText(q(-4, 3))).toBe('−4/3');
    expect(formatText(q(5, 2))).toBe('2.5');
    expect(formatText(q(0))).toBe('0');
  });

  it('falls back to ~6 significant digits when the denominator is huge', () => {
    const r = q(1, 10_000_019);
    expect(shapeOf(r).kind).toBe('decimal');
    expect(formatText(r)).toBe('≈ 9.99998×10⁻⁸');
    // 1/10,000,019 = 10⁻⁷/(1 + 1.9·10⁻⁶) ≈ 9.99998·10⁻⁸; spoken with its power in words.
    expect(spokenNumber(r)).toBe('about 9.99998 times 10 to the power minus 8');
    expect(formatText(q(22, 7_000_001))).toMatch(/^≈ /);
  });

  it('shows a fraction only while it is short to read, else the decimal marked as rounded', () => {
    // t = 4.8620032 after a pause used to read 379844/78125 and u 223594/234375.
    expect(formatText(q(379_844, 78_125))).toBe('≈ 4.862');
    expect(spokenNumber(q(379_844, 78_125))).toBe('about 4.862');
    // 223594/234375 = 0.95400107 (234375 · 0.954 = 223593.75, and 0.25/234375 ≈ 1.07·10⁻⁶).
    expect(formatText(q(-223_594, 234_375))).toBe('≈ −0.954001');
    expect(spokenNumber(q(-223_594, 234_375))).toBe('about minus 0.954001');
    // The limits: denominators up to 1000, numerators up to six digits.
    expect(formatText(q(1, 999))).toBe('1/999');
    expect(formatText(q(999_999, 1000))).toBe('999.999');
    expect(formatText(q(999_998, 999))).toBe('999998/999');
    expect(formatText(q(1_000_001, 999))).toBe('≈ 1001');
    // 1/1001 = 0.000999000999…
    expect(formatText(q(1, 1001))).toBe('≈ 0.000999001');
  });

  it('keeps huge and tiny floats readable, never NaN', () => {
    // A power of ten as printed, in superscripts (the solve table's residuals read '×10^-8' before).
    expect(formatDecimal(1e300)).toBe('1×10³⁰⁰');
    expect(formatDecimal(-1e-300)).toBe('−1×10⁻³⁰⁰');
    expect(formatDecimal(1.5e6)).toBe('1.5×10⁶');
    expect(formatDecimal(2 / 3)).toBe('0.666667');
  });

  it('speaks numbers for the narration', () => {
    expect(spokenNumber(q(1, 3))).toBe('one third');
    expect(spokenNumber(q(2, 3))).toBe('two thirds');
    expect(spokenNumber(q(-4))).toBe('minus 4');
    expect(spokenNumber(q(10, 27))).toBe('10 over 27');
  });
});

describe('test hooks', () => {
  it('the worked example traces segment 1, u = 1/3, p = 0 as plain decimals', () => {
    const s = createSpline(WORKED_KEYS, { interpolation: 'linear' });
    const v = hookValues({ lookup: s.lookup(3), exact: s.lookupExact(3) });
    expect(v).toEqual({ segment: '1', t0: '2', t1: '5', u: '0.3333333333333333', p: '0', controls: '2,-4' });
  });

  it('Catmull-Rom segment 1 has the lecture’s control points 2, 4/3, −3, −4 and p(3) = 10/27', () => {
    const s = createSpline(WORKED_KEYS, { interpolation: 'catmull-rom' });
    const v = hookValues({ lookup: s.lookup(3), exact: s.lookupExact(3) });
    expect(v.controls).toBe(`2,${4 / 3},-3,-4`);
    expect(v.p).toBe(String(10 / 27));
  });
});
