import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { floats } from '../../src/spline/arithmetic.ts';
import { catmullRomControls } from '../../src/spline/catmull-rom.ts';
import { controlRule } from '../../src/spline/control-rule.ts';
import type { Key } from '../../src/spline/index.ts';
import { keyTable } from '../../src/spline/keys.ts';
import { linearControls } from '../../src/spline/linear.ts';
import { resolveOptions } from '../../src/spline/options.ts';
import { type PlainRule, fillPlainSegments } from '../../src/spline/plain-fill.ts';
import { floatKeys, powerCoefficients } from '../../src/spline/segments.ts';
import { explicitKeys, uniformKeys } from '../support/key-arbitraries.ts';

/** The power form of Bezier control points, worked out here: c0 = b0, c1 = 3(b1 − b0), c2 = 3(b0 − 2b1 + b2), c3 = b3 − b0 + 3(b1 − b2). */
function powerForm(b: readonly number[]): number[] {
  const [b0, b1, b2, b3] = b as [number, number, number, number];
  if (b.length === 2) return [b0, b1 - b0, 0, 0];
  return [b0, 3 * (b1 - b0), 3 * (b0 - 2 * b1 + b2), b3 - b0 + 3 * (b1 - b2)];
}

/** Every record as the generic kernels (catmullRomControls, linearControls through `floats`) give it. */
function recordsByKernel(keys: readonly Key[] | { values: number[]; start: number; dt: number }, rule: PlainRule): number[] {
  const table = keyTable(keys);
  const access = floatKeys(table);
  const out: number[] = [];
  for (let i = 0; i < table.count - 1; i++) {
    const b = rule === 'linear' ? linearControls(access, i) : catmullRomControls(floats, access, i, rule);
    if (table.times) out.push(table.times[i] as number);
    out.push(...powerForm(b));
  }
  return out;
}

const optionsOf = (rule: PlainRule) =>
  resolveOptions(rule === 'linear' ? { interpolation: 'linear' } : { interpolation: 'catmull-rom', tangents: rule });

const plainRule = fc.constantFrom<PlainRule>('linear', 'uniform', 'time-scaled');

describe('plain-fill: the lecture rules’ coefficient table without control-point arrays', () => {
  it('by hand: uniform keys 0, 1, 0, 1: segment 1 is b = [1, 1, 0, 0], so p(u) = 1 − 3u² + 2u³', () => {
    const table = keyTable({ values: [0, 1, 0, 1] });
    const rule = controlRule(floats, floatKeys(table), optionsOf('uniform'));
    expect(rule.plain).toBe('uniform');
    const segments = powerCoefficients(table, rule);
    expect(Array.from(segments.data.subarray(4, 8))).toEqual([1, 0, -3, 2]);
    // Segment 0 by the end rule: b1 = 0 + (1 − 0)/6, b2 = 1 − (0 − 0)/6 = 1: c = [0, 1/2, 3(0 − 1/3 + 1), 1 − 0 + 3(1/6 − 1)].
    const c = Array.from(segments.data.subarray(0, 4));
    expect(c[0]).toBe(0);
    expect(c[1]).toBeCloseTo(0.5, 15);
    expect(c[2]).toBeCloseTo(2, 15);
    expect(c[3]).toBeCloseTo(-1.5, 15);
  });

  it('is set for the lecture rules on open ends and keys without modes only', () => {
    const table = keyTable([{ t: 0, p: 1 }, { t: 1, p: 2 }, { t: 3, p: 1 }]);
    const keys = floatKeys(table);
    expect(controlRule(floats, keys, optionsOf('linear')).plain).toBe('linear');
    expect(controlRule(floats, keys, optionsOf('time-scaled')).plain).toBe('time-scaled');
    expect(controlRule(floats, keys, resolveOptions({ tangents: 'monotone' })).plain).toBeNull();
    expect(controlRule(floats, keys, resolveOptions({ interpolation: 'natural' })).plain).toBeNull();
    const closed = keyTable([{ t: 0, p: 1 }, { t: 1, p: 2 }, { t: 3, p: 1 }]);
    expect(controlRule(floats, floatKeys(closed), resolveOptions({ ends: 'closed' })).plain).toBeNull();
  });

  it('explicit times: every record bit for bit the generic kernels’ (property)', () => {
    fc.assert(
      fc.property(explicitKeys, plainRule, (keys, rule) => {
        const table = keyTable(keys);
        const segments = powerCoefficients(table, controlRule(floats, floatKeys(table), optionsOf(rule)));
        // Then the end record: the last key's time (the last segment's t_{i+1}) and the ∞ that step 1's sweep test reads past it.
        const last = keys[keys.length - 1]!.t;
        expect(Array.from(segments.data)).toEqual([...recordsByKernel(keys, rule), last, Infinity, Infinity, Infinity, Infinity, Infinity]);
      }),
      { numRuns: 300 },
    );
  });

  it('uniform times: every record bit for bit the generic kernels’ (property)', () => {
    fc.assert(
      fc.property(uniformKeys, plainRule, (keys, rule) => {
        const table = keyTable(keys);
        const segments = powerCoefficients(table, controlRule(floats, floatKeys(table), optionsOf(rule)));
        expect(Array.from(segments.data)).toEqual(recordsByKernel(keys, rule));
      }),
      { numRuns: 300 },
    );
  });

  it('a range first..last rewrites those records and no other (withKey’s refill)', () => {
    fc.assert(
      fc.property(explicitKeys, plainRule, fc.nat(), fc.nat(), (keys, rule, x, y) => {
        const table = keyTable(keys);
        const segments = table.count - 1;
        const [first, last] = [x % segments, y % segments].sort((a, b) => a - b) as [number, number];
        const data = new Float64Array(5 * segments).fill(Number.NaN);
        fillPlainSegments({ data, stride: 5, offset: 1 }, table, rule, first, last);
        const expected = recordsByKernel(keys, rule);
        Array.from(data).forEach((c, k) => {
          const segment = Math.floor(k / 5);
          if (segment >= first && segment <= last) expect(c).toBe(expected[k]);
          else expect(c).toBeNaN();
        });
      }),
      { numRuns: 200 },
    );
  });
});
