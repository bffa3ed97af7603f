import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { floats } from '../../src/spline/arithmetic.ts';
import { controlRule } from '../../src/spline/control-rule.ts';
import { createSpline, type Key } from '../../src/spline/index.ts';
import { keyTable } from '../../src/spline/keys.ts';
import { naturalFloatSlopes } from '../../src/spline/natural-fill.ts';
import { naturalControls, naturalSlopes, naturalSystem } from '../../src/spline/natural.ts';
import { resolveOptions } from '../../src/spline/options.ts';
import { floatKeys, powerCoefficients } from '../../src/spline/segments.ts';
import { explicitKeys, keyValue as value, uniformKeys } from '../support/key-arbitraries.ts';

type NaturalEnds = 'natural' | 'not-a-knot' | 'periodic';

/** The power form of Bezier control points, worked out here: c0 = b0, c1 = 3(b1 − b0), c2 = 3(b0 − 2b1 + b2), c3 = b3 − b0 + 3(b1 − b2). */
function powerForm([b0, b1, b2, b3]: readonly number[]): number[] {
  return [b0!, 3 * (b1! - b0!), 3 * (b0! - 2 * b1! + b2!), b3! - b0! + 3 * (b1! - b2!)];
}

/** The generic path through the Arithmetic kernel: naturalSystem, naturalSlopes, naturalControls in `floats`. */
function generic(keys: readonly Key[] | { values: number[]; start: number; dt: number }, ends: NaturalEnds) {
  const table = keyTable(keys);
  const access = floatKeys(table);
  const slopes = naturalSlopes(floats, naturalSystem(floats, access, ends), table.count);
  const records: number[] = [];
  for (let i = 0; i < table.count - 1; i++) {
    if (table.times) records.push(table.times[i]!);
    records.push(...powerForm(naturalControls(floats, access, slopes, i)));
  }
  return { slopes, records };
}

const ends = fc.constantFrom<NaturalEnds>('natural', 'not-a-knot', 'periodic');

/** Periodic ends need p_n = p_0. */
function closedUp<K extends readonly Key[] | { values: number[]; start: number; dt: number }>(keys: K, end: NaturalEnds): K {
  if (end !== 'periodic') return keys;
  if (Array.isArray(keys)) return [...keys.slice(0, -1), { t: keys.at(-1)!.t, p: keys[0]!.p }] as unknown as K;
  const { values } = keys as { values: number[] };
  return { ...keys, values: [...values.slice(0, -1), values[0]!] };
}

describe('natural-fill: the natural spline’s slopes and table in floats, without the Arithmetic kernel', () => {
  it('by hand: keys (0, 0), (1, 1), (2, 0) with natural ends: m = 3/2, 0, −3/2, segment 0 is p(u) = 3u/2 − u³/2', () => {
    // 2m0 + m1 = 3δ0 = 3; m0 + 4m1 + m2 = 3(δ0 + δ1) = 0; m1 + 2m2 = 3δ1 = −3: m1 = 0 by symmetry.
    const keys = [{ t: 0, p: 0 }, { t: 1, p: 1 }, { t: 2, p: 0 }];
    const slopes = Array.from(naturalFloatSlopes(floatKeys(keyTable(keys)), 'natural'));
    expect(slopes.map((m) => m + 0)).toEqual([1.5, 0, -1.5].map((m) => expect.closeTo(m, 15)));
    // b = [0, 0 + 1.5/3, 1 − 0/3, 1] = [0, 1/2, 1, 1]: c = [0, 3/2, 0, −1/2].
    // Record 0 is [t_0, c0..c3], and segment 1's record starts with t_1 = 1, segment 0's end.
    const data = powerCoefficients(keyTable(keys), controlRule(floats, floatKeys(keyTable(keys)), resolveOptions({ interpolation: 'natural' }))).data;
    const record = Array.from(data.subarray(0, 6));
    expect([record[0], record[5]]).toEqual([0, 1]);
    record.slice(1, 5).forEach((c, k) => expect(c).toBeCloseTo([0, 1.5, 0, -0.5][k]!, 14));
    expect(createSpline(keys, { interpolation: 'natural' }).evaluate(0.5)).toBeCloseTo(0.75 - 0.0625, 14);
  });

  it('explicit times, every end condition: slopes and records bit for bit the generic path’s (property)', () => {
    fc.assert(
      fc.property(explicitKeys, ends, (raw, end) => {
        const keys = closedUp(raw, end);
        const table = keyTable(keys);
        const want = generic(keys, end);
        expect(Array.from(naturalFloatSlopes(floatKeys(table), end))).toEqual(want.slopes);
        const rule = controlRule(floats, floatKeys(table), resolveOptions({ interpolation: 'natural', ends: end }));
        expect(rule.floatSlopes).toBeInstanceOf(Float64Array);
        expect(Array.from(powerCoefficients(table, rule).data)).toEqual([...want.records, keys[keys.length - 1]!.t, ...Array<number>(5).fill(Infinity)]);
      }),
      { numRuns: 300 },
    );
  });

  it('uniform times, every end condition: the same (property)', () => {
    fc.assert(
      fc.property(uniformKeys, ends, (raw, end) => {
        const keys = closedUp(raw, end);
        const table = keyTable(keys);
        const rule = controlRule(floats, floatKeys(table), resolveOptions({ interpolation: 'natural', ends: end }));
        expect(Array.from(powerCoefficients(table, rule).data)).toEqual(generic(keys, end).records);
      }),
      { numRuns: 300 },
    );
  });

  it('withKey refills from the new solve: the same records as a spline built from the moved keys', () => {
    fc.assert(
      fc.property(explicitKeys, fc.nat(), value, (keys, at, p) => {
        const k = at % keys.length;
        const moved = keys.map((key, i) => (i === k ? { t: key.t, p } : key));
        const a = createSpline(keys, { interpolation: 'natural' }).withKey(k, { t: keys[k]!.t, p });
        const b = createSpline(moved, { interpolation: 'natural' });
        for (let i = 0; i < keys.length - 1; i++) expect(a.controls(i)).toEqual(b.controls(i));
        const mid = (keys[0]!.t + keys.at(-1)!.t) / 2;
        expect(a.evaluate(mid)).toBe(b.evaluate(mid));
      }),
      { numRuns: 100 },
    );
  });
});
