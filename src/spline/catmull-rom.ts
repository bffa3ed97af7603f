import type { Arithmetic } from './arithmetic.ts';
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
export function catmullRomControls<T>(
  A: Arithmetic<T>,
  keys: KeyAccess<T>,
  i: number,
  tangents: Tangents,
  closed = false,
): [T, T, T, T] {
  const last = keys.count - 1;
  if (closed) keys = wrappedKeys(A, keys);
  const p = (j: number): T => keys.p(closed ? j : Math.min(Math.max(j, 0), last));
  const b0 = p(i);
  const b3 = p(i + 1);
  if (tangents === 'uniform') {
    const six = A.int(6);
    return [b0, A.add(b0, A.div(A.sub(p(i + 1), p(i - 1)), six)), A.sub(b3, A.div(A.sub(p(i + 2), p(i)), six)), b3];
  }
  const t = (j: number): T => {
    if (closed) return keys.t(j);
    if (j < 0) return A.sub(A.mul(A.int(2), keys.t(0)), keys.t(1));
    if (j > last) return A.sub(A.mul(A.int(2), keys.t(last)), keys.t(last - 1));
    return keys.t(j);
  };
  const slope = (j: number): T => A.div(A.sub(p(j + 1), p(j - 1)), A.sub(t(j + 1), t(j - 1)));
  const third = A.div(A.sub(t(i + 1), t(i)), A.int(3));
  return [b0, A.add(b0, A.mul(third, slope(i))), A.sub(b3, A.mul(third, slope(i + 1))), b3];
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
