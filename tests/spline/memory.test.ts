import { describe, expect, it } from 'vitest';
import { type Key, type Spline, createSpline } from '../../src/spline/index.ts';

/*
 * Issue 16: at most 10 Float64 per key, any index included. Counted without knowing the spline's
 * fields: every typed array reachable from the spline object (fields, and the objects they hold),
 * each buffer once, so a new table or index anywhere in the spline shows up here.
 */
function typedArrayBytes(root: object): number {
  const buffers = new Set<ArrayBufferLike>();
  const seen = new Set<object>();
  const visit = (value: unknown): void => {
    if (value === null || typeof value !== 'object' || seen.has(value)) return;
    seen.add(value);
    if (ArrayBuffer.isView(value)) {
      buffers.add(value.buffer);
      return;
    }
    for (const field of Object.values(value)) visit(field);
  };
  visit(root);
  let bytes = 0;
  for (const buffer of buffers) bytes += buffer.byteLength;
  return bytes;
}

const float64PerKey = (spline: Spline, n: number): number => typedArrayBytes(spline) / 8 / n;

const n = 1000;
const values = Array.from({ length: n }, (_, i) => Math.sin(i));
// Gaps growing 10× along the span: the even guess is right almost nowhere, so the model goes first, with the full grid.
let time = 0;
const explicitKeys: Key[] = values.map((p, i) => ({ t: i === 0 ? 0 : (time += 10 ** ((i - 1) / (n - 2))), p }));

describe('memory per key (issue 16: ≤ 10 Float64, any index included)', () => {
  it('explicit times: 8n + 1 + ⌈(n − 1)/32⌉ + 2 Float64 = 8.035 per key at n = 1000', () => {
    // n values + n times (the key table) + 5 per segment [t_i, c0..c3] and the end record
    // [t_n, ∞, ∞, ∞, ∞, ∞] (the last segment's end, and past it what the sweep test reads) + the grid's
    // 2(n − 1) + 2 Int32 (two buckets a segment, and two past the end) = half as many Float64,
    // + the time model's knots (time-guess.ts): one per 32 segments, and two more.
    const expected = n + n + 5 * (n - 1) + 6 + (2 * (n - 1) + 2) / 2 + Math.ceil((n - 1) / 32) + 2;
    expect(expected).toBe(8 * n + 1 + 34);
    const spline = createSpline(explicitKeys);
    expect(typedArrayBytes(spline)).toBe(8 * expected);
    expect(float64PerKey(spline, n)).toBeLessThanOrEqual(10);
  });

  it('near-even times (the even-spacing guess goes first): a grid of one bucket per 32 segments, 7n + 52 Float64, also after withKey', () => {
    const nearEven = values.map((p, i) => ({ t: i + (i % 3 === 0 ? 0.05 : -0.05), p }));
    nearEven[0] = { t: 0, p: values[0] as number };
    // The key table, the records and their end, the knots as above; the grid ⌈(n − 1)/32⌉ + 2 = 34 Int32.
    const expected = n + n + 5 * (n - 1) + 6 + (Math.ceil((n - 1) / 32) + 2) / 2 + Math.ceil((n - 1) / 32) + 2;
    expect(expected).toBe(7 * n + 52);
    const spline = createSpline(nearEven);
    expect(typedArrayBytes(spline)).toBe(8 * expected);
    expect(typedArrayBytes(spline.withKey(500, { t: 500.02, p: 3 }))).toBe(8 * expected);
    // Times i ± 40 %: the even guess is right for 0.75 of the span, within a tenth of the model, and goes first too.
    const jitter = values.map((p, i) => ({ t: i + 0.4 * Math.sin(7 * i), p }));
    expect(typedArrayBytes(createSpline(jitter))).toBe(8 * expected);
  });

  it('uniform times: n values + 4 coefficients per segment = 5n − 4 Float64, no index', () => {
    const spline = createSpline({ values, start: 0, dt: 0.5 });
    expect(typedArrayBytes(spline)).toBe(8 * (5 * n - 4));
    expect(float64PerKey(spline, n)).toBeLessThanOrEqual(10);
  });

  it('weighted handles add 1 byte and 4 time control points per segment: 12n − 3 + 34 Float64 and n − 1 bytes', () => {
    const weighted = explicitKeys.map((k) => ({ ...k, out: { slope: 0, weight: 0.5 } }));
    const spline = createSpline(weighted);
    expect(typedArrayBytes(spline)).toBe(8 * (8 * n + 1 + 34 + 4 * (n - 1)) + (n - 1));
  });

  it('a natural spline keeps its key slopes beside the lookup’s tables: one Float64 per key more, 9n + 35', () => {
    // The lookup's 8n + 1 + 34 (as above) + a slope per key (natural-fill.ts), which spline.controls(i) reads.
    const spline = createSpline(explicitKeys, { interpolation: 'natural' });
    expect(typedArrayBytes(spline)).toBe(8 * (8 * n + 1 + 34 + n));
    expect(typedArrayBytes(spline.withKey(500, { t: (explicitKeys[500] as Key).t + 0.02, p: 3 }))).toBe(8 * (9 * n + 35));
  });

  it('a B-spline keeps its own records (n + 1 segments of 13) and segment starts: 17n + 17 Float64, above the lookup’s 10', () => {
    // n values + n times + 13(n + 1) records + (n + 2) starts + n + 1 bytes (linear flags) + the grid
    // over n + 1 segments: 2(n + 1) + 2 Int32 = n + 2 Float64.
    const spline = createSpline(explicitKeys, { interpolation: 'b-spline' });
    const float64 = n + n + 13 * (n + 1) + (n + 2) + (n + 2);
    expect(float64).toBe(17 * n + 17);
    expect(typedArrayBytes(spline)).toBe(8 * float64 + (n + 1));
  });
});
