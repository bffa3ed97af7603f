import { floats } from './arithmetic.ts';
import { type KeyAccess, catmullRomControls } from './catmull-rom.ts';
import { type KeyTable, timeOf } from './keys.ts';
import { linearControls } from './linear.ts';
import type { Interpolation, Tangents } from './types.ts';

export function floatKeys(table: KeyTable): KeyAccess<number> {
  return { count: table.count, p: (i) => table.values[i] as number, t: (i) => timeOf(table, i) };
}

/** Step 3: the control points of segment i. A one-key spline has one flat segment. */
export function segmentControls(
  table: KeyTable,
  interpolation: Interpolation,
  tangents: Tangents,
  i: number,
  keys: KeyAccess<number> = floatKeys(table),
): number[] {
  if (table.count === 1) {
    const p = table.values[0] as number;
    return interpolation === 'linear' ? [p, p] : [p, p, p, p];
  }
  return interpolation === 'linear' ? linearControls(keys, i) : catmullRomControls(floats, keys, i, tangents);
}

/*
 * Each segment in power form p(u) = c0 + u(c1 + u(c2 + u·c3)), for Horner evaluation:
 *   c0 = b0, c1 = 3(b1 − b0), c2 = 3(b0 − 2b1 + b2), c3 = b3 − b0 + 3(b1 − b2).
 * Linear is the degree-1 case: c1 = b1 − b0, c2 = c3 = 0.
 * Explicit times are packed beside the coefficients, [t_i, t_{i+1}, c0, c1, c2, c3] per segment,
 * so a lookup that lands in the guessed segment reads one cache line, not two arrays.
 */
export interface SegmentTable {
  readonly data: Float64Array;
  /** Numbers per segment (4, or 6 with the times packed in). */
  readonly stride: number;
  /** Where c0 sits in a segment's record. */
  readonly offset: number;
}

export function powerCoefficients(
  table: KeyTable,
  interpolation: Interpolation,
  tangents: Tangents,
): SegmentTable {
  const segments = Math.max(1, table.count - 1);
  const times = table.times;
  const stride = times ? 6 : 4;
  const offset = times ? 2 : 0;
  const c = new Float64Array(stride * segments);
  const keys = floatKeys(table);
  for (let i = 0; i < segments; i++) {
    const b = segmentControls(table, interpolation, tangents, i, keys);
    const r = stride * i;
    if (times) {
      c[r] = times[i] as number;
      c[r + 1] = times[Math.min(i + 1, table.count - 1)] as number;
    }
    const j = r + offset;
    const b0 = b[0] as number;
    if (b.length === 2) {
      c[j] = b0;
      c[j + 1] = (b[1] as number) - b0;
    } else {
      const b1 = b[1] as number;
      const b2 = b[2] as number;
      const b3 = b[3] as number;
      c[j] = b0;
      c[j + 1] = 3 * (b1 - b0);
      c[j + 2] = 3 * (b0 - 2 * b1 + b2);
      c[j + 3] = b3 - b0 + 3 * (b1 - b2);
    }
  }
  return { data: c, stride, offset };
}
