import fc from 'fast-check';
import type { Key } from '../../src/spline/index.ts';

/*
 * Random keys for the fill tests' properties (plain-fill, natural-fill): values in ±10⁶, 2 to 30 keys,
 * explicit times with gaps in [10⁻³, 100] from t = −7, or uniform times with any start and dt.
 */
export const keyValue = fc.double({ min: -1e6, max: 1e6, noNaN: true });

export const explicitKeys = fc
  .array(fc.tuple(fc.double({ min: 1e-3, max: 100, noNaN: true }), keyValue), { minLength: 2, maxLength: 30 })
  .map((steps) => {
    let t = -7;
    return steps.map(([gap, p]) => ({ t: (t += gap), p }));
  })
  .filter((keys) => keys.every((k, i) => i === 0 || k.t > (keys[i - 1] as Key).t));

export const uniformKeys = fc.record({
  values: fc.array(keyValue, { minLength: 2, maxLength: 30 }),
  start: fc.double({ min: -100, max: 100, noNaN: true }),
  dt: fc.double({ min: 1e-3, max: 10, noNaN: true }),
});
