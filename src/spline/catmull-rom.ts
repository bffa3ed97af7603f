import type { Arithmetic } from './arithmetic.ts';
import { handleOffset } from './handle-offset.ts';
import type { Tangents } from './types.ts';

/** Read access to the keys in some arithmetic (floats, or exact rationals for the exact lookup). */
export interface KeyAccess<T> {
  readonly count: number;
  p(i: number): T;
  t(i: number): T;
}

/*
 * Catmull-Rom as cubic Bezier segments (lecture §5–6). The slope at key i is the average of the
 * differences on either side, (p_{i+1} − p_{i−1})/2 per segment, and p'(0) = 3(b1 − b0), so
 *   b1 = p_i     + (p_{i+1} − p_{i−1})/6,
 *   b2 = p_{i+1} − (p_{i+2} − p_i)/6.
 * A neighbour missing at either end is the end key itself (value p_0 or p_n, one segment's
 * duration beyond it), which gives the lecture's end rules b1 = b0 + (p_1 − p_0)/6 and
 * b2 = b3 − (p_n − p_{n−1})/6.
 * 'time-scaled' takes the slope in time units, (p_{i+1} − p_{i−1})/(t_{i+1} − t_{i−1}), and puts
 * b1, b2 a third of the segment's duration along it: C1 in t for any spacing, and the same
 * points as the lecture's formula when the spacing is uniform.
 */

/** Key j's value, a missing neighbour being the end key itself. */
export function clampedValue<T>(keys: KeyAccess<T>, j: number): T {
  return keys.p(Math.min(Math.max(j, 0), keys.count - 1));
}

/** Key j's time; a missing neighbour lies one segment's duration beyond the end key. */
export function extendedTime<T>(A: Arithmetic<T>, keys: KeyAccess<T>, j: number): T {
  const last = keys.count - 1;
  if (j < 0) return A.sub(A.mul(A.int(2), keys.t(0)), keys.t(1));
  if (j > last) return A.sub(A.mul(A.int(2), keys.t(last)), keys.t(last - 1));
  return keys.t(j);
}

/** The tangent at key j: per segment for 'uniform' (dp/du), in time units for 'time-scaled' (dp/dt). */
export function catmullRomTangent<T>(A: Arithmetic<T>, keys: KeyAccess<T>, j: number, tangents: Tangents): T {
  const rise = A.sub(clampedValue(keys, j + 1), clampedValue(keys, j - 1));
  if (tangents === 'uniform') return A.div(rise, A.int(2));
  return A.div(rise, A.sub(extendedTime(A, keys, j + 1), extendedTime(A, keys, j - 1)));
}

export function catmullRomControls<T>(
  A: Arithmetic<T>,
  keys: KeyAccess<T>,
  i: number,
  tangents: Tangents,
): [T, T, T, T] {
  const b0 = clampedValue(keys, i);
  const b3 = clampedValue(keys, i + 1);
  const unit = tangents === 'uniform' ? 'u' : 't';
  const h = A.sub(extendedTime(A, keys, i + 1), keys.t(i));
  const out = handleOffset(A, catmullRomTangent(A, keys, i, tangents), unit, h, null);
  const into = handleOffset(A, catmullRomTangent(A, keys, i + 1, tangents), unit, h, null);
  return [b0, A.add(b0, out), A.sub(b3, into), b3];
}
