import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { U_TOLERANCE, solveU, solveUValue } from '../../src/spline/solve-u.ts';

/** t(u) on the time control points, in Bernstein form written out here, not the solver's. */
const timeAt = ([a0, a1, a2, a3]: readonly number[], u: number) =>
  (a0 as number) * (1 - u) ** 3 + 3 * (a1 as number) * u * (1 - u) ** 2 + 3 * (a2 as number) * u * u * (1 - u) + (a3 as number) * u ** 3;

describe('solveU: u with t(u) = t when time is a cubic of u', () => {
  it('handles at thirds: the linear guess is the answer, u = (3 − 2)/(5 − 2) = 1/3', () => {
    const { u, steps } = solveU([2, 3, 4, 5], 3);
    expect(u).toBeCloseTo(1 / 3, 15);
    expect(steps[0]!.u).toBeCloseTo(1 / 3, 15);
    expect(steps.length).toBeLessThanOrEqual(2);
  });

  it('t(u) = u³ (controls 0, 0, 0, 1): t = 1/8 gives u = 1/2, though Newton from 1/8 overshoots to 2.75', () => {
    const { u, steps } = solveU([0, 0, 0, 1], 0.125);
    expect(Math.abs(u - 0.5)).toBeLessThanOrEqual(U_TOLERANCE);
    expect(steps[0]).toMatchObject({ u: 0.125, method: 'newton' });
    // u − (t(u) − t)/t'(u) = 1/8 − (1/512 − 1/8)/(3/64) = 2.75 leaves [0, 1]: the second try bisects.
    expect(steps[1]!.method).toBe('bisection');
  });

  it("t(u) = 4(u − 1/2)³ + 1/2 (controls 0, 1, 0, 1), flat at u = 1/2: t = 1/2 + 4·10⁻⁹ gives u = 1/2 + 10⁻³", () => {
    const { u } = solveU([0, 1, 0, 1], 0.5 + 4e-9);
    expect(Math.abs(u - 0.501)).toBeLessThanOrEqual(1e-9);
    expect(solveU([0, 1, 0, 1], 0.5).u).toBe(0.5);
  });

  it('a t at or past an end gives that end', () => {
    expect(solveU([1, 2, 2, 4], 1).u).toBe(0);
    expect(solveU([1, 2, 2, 4], 0).u).toBe(0);
    expect(solveU([1, 2, 2, 4], 4).u).toBe(1);
    expect(solveU([1, 2, 2, 4], 9).u).toBe(1);
  });

  it('for any non-decreasing time controls and t between the ends: |t(u) − t| ≤ 1e-9·span, within 60 steps (about 40 halvings at worst, a triple root) (property)', () => {
    const time = fc.double({ min: -1e3, max: 1e3, noNaN: true });
    fc.assert(
      fc.property(fc.array(time, { minLength: 4, maxLength: 4 }), fc.double({ min: 0, max: 1, noNaN: true }), (raw, f) => {
        const a = [...raw].sort((x, y) => x - y) as [number, number, number, number];
        fc.pre(a[3] - a[0] > 1e-6);
        const t = a[0] + f * (a[3] - a[0]);
        const { u, steps } = solveU(a, t);
        expect(u).toBeGreaterThanOrEqual(0);
        expect(u).toBeLessThanOrEqual(1);
        expect(Math.abs(timeAt(a, u) - t)).toBeLessThanOrEqual(1e-9 * (a[3] - a[0]));
        expect(steps.length).toBeLessThanOrEqual(60);
      }),
      { numRuns: 2000 },
    );
  });

  it('solveUValue (evaluate’s solve, no record) lands on the u of the step solveU records last, for t inside, at and beyond the ends (property)', () => {
    const time = fc.double({ min: -1e3, max: 1e3, noNaN: true });
    fc.assert(
      fc.property(fc.array(time, { minLength: 4, maxLength: 4 }), fc.double({ min: -0.5, max: 1.5, noNaN: true }), (raw, f) => {
        const a = [...raw].sort((x, y) => x - y) as [number, number, number, number];
        fc.pre(a[3] - a[0] > 1e-6);
        const t = a[0] + f * (a[3] - a[0]);
        const { u, steps } = solveU(a, t);
        expect(steps.at(-1)?.u).toBe(u);
        expect(solveUValue(a[0], a[1], a[2], a[3], t)).toBe(u);
      }),
      { numRuns: 2000 },
    );
  });
});
