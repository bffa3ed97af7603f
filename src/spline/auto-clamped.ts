import type { Arithmetic } from './arithmetic.ts';
import { type KeyAccess, catmullRomTangent, clampedValue } from './catmull-rom.ts';

/*
 * Auto-clamped tangents, as Blender's "Auto Clamped" handles, in this project's terms (handles a
 * third of the segment's duration long):
 * 1. Start from the time-scaled Catmull-Rom slope m_j = (p_{j+1} − p_{j−1})/(t_{j+1} − t_{j−1}).
 * 2. A key that is a local extremum or on a plateau, (p_j − p_{j−1})(p_{j+1} − p_j) ≤ 0, gets m_j = 0.
 *    The end keys are such keys by the lecture's end convention (the missing neighbour is the
 *    end key itself, a zero difference), so the ends are flat, as Blender's are.
 * 3. Otherwise limit |m_j| to 3|s0| and 3|s1|, s0 and s1 the secants of the segments before and
 *    after the key. That is Blender's clamp — a handle may not pass the value of the neighbouring
 *    key — for handles at thirds: b2 = p_j − m_j·h0/3 stays within [p_{j−1}, p_j] exactly when
 *    |m_j|·h0/3 ≤ |p_j − p_{j−1}|. One slope for both sides keeps the key C1 (Blender realigns the
 *    other handle the same way).
 * Every control point of a segment then lies within its two keys' values, so by the convex hull
 * property the segment never leaves that range: no overshoot anywhere, monotone keys or not.
 */
export function autoClampedSlope<T>(A: Arithmetic<T>, keys: KeyAccess<T>, j: number): T {
  const before = A.sub(clampedValue(keys, j), clampedValue(keys, j - 1));
  const after = A.sub(clampedValue(keys, j + 1), clampedValue(keys, j));
  const sign = A.sign(before);
  if (sign * A.sign(after) <= 0) return A.int(0);
  // Interior from here on: both neighbours exist.
  const three = A.int(3);
  const abs = (x: T): T => (A.sign(x) < 0 ? A.sub(A.int(0), x) : x);
  let limit = abs(catmullRomTangent(A, keys, j, 'time-scaled'));
  const bounds = [
    A.div(A.mul(three, abs(before)), A.sub(keys.t(j), keys.t(j - 1))),
    A.div(A.mul(three, abs(after)), A.sub(keys.t(j + 1), keys.t(j))),
  ];
  for (const bound of bounds) if (A.sign(A.sub(bound, limit)) < 0) limit = bound;
  return sign < 0 ? A.sub(A.int(0), limit) : limit;
}
