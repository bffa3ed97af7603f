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
 * `closed` (for p_n = p_0) wraps the neighbours instead: p_{−1} = p_{n−1} and p_{n+1} = p_1, a period
 * T = t_n − t_0 before or after, so the slope at the seam is the same from both sides and a loop is C1.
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

/**
 * The tangent at key j: per segment for 'uniform' (dp/du), in time units for 'time-scaled' (dp/dt).
 * `closed`: the neighbours wrap across the seam (see wrappedKeys).
 */
export function catmullRomTangent<T>(A: Arithmetic<T>, keys: KeyAccess<T>, j: number, tangents: Tangents, closed = false): T {
  if (closed) {
    const wrapped = wrappedKeys(A, keys);
    const rise = A.sub(wrapped.p(j + 1), wrapped.p(j - 1));
    if (tangents === 'uniform') return A.div(rise, A.int(2));
    return A.div(rise, A.sub(wrapped.t(j + 1), wrapped.t(j - 1)));
  }
  const rise = A.sub(clampedValue(keys, j + 1), clampedValue(keys, j - 1));
  if (tangents === 'uniform') return A.div(rise, A.int(2));
  return A.div(rise, A.sub(extendedTime(A, keys, j + 1), extendedTime(A, keys, j - 1)));
}

export function catmullRomControls<T>(
  A: Arithmetic<T>,
  keys: KeyAccess<T>,
  i: number,
  tangents: Tangents,
  closed = false,
): [T, T, T, T] {
  const b0 = clampedValue(keys, i);
  const b3 = clampedValue(keys, i + 1);
  const unit = tangents === 'uniform' ? 'u' : 't';
  const h = A.sub(extendedTime(A, keys, i + 1), keys.t(i));
  const out = handleOffset(A, catmullRomTangent(A, keys, i, tangents, closed), unit, h, null);
  const into = handleOffset(A, catmullRomTangent(A, keys, i + 1, tangents, closed), unit, h, null);
  return [b0, A.add(b0, out), A.sub(b3, into), b3];
}

/** Keys −1 and n + 1 of a closed curve (p_n = p_0): key n − 1 a period earlier, key 1 a period later. */
function wrappedKeys<T>(A: Arithmetic<T>, keys: KeyAccess<T>): KeyAccess<T> {
  const last = keys.count - 1;
  const period = A.sub(keys.t(last), keys.t(0));
  return {
    count: keys.count,
    p: (j) => keys.p(j < 0 ? j + last : j > last ? j - last : j),
    t: (j) => (j < 0 ? A.sub(keys.t(j + last), period) : j > last ? A.add(keys.t(j - last), period) : keys.t(j)),
  };
}
