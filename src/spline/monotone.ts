import type { Arithmetic } from './arithmetic.ts';
import type { KeyAccess } from './catmull-rom.ts';

/*
 * Steffen's monotone cubic (1990), the rule of d3-shape's curveMonotoneX, on the keys as (t, p)
 * points, slopes in time units. At an interior key, with the secants s0 = (p_j − p_{j−1})/h0 and
 * s1 = (p_{j+1} − p_j)/h1 of the segments before and after it, and the parabola through the three
 * keys, whose slope at key j is q = (s0·h1 + s1·h0)/(h0 + h1):
 *   m_j = 0                                              if s0·s1 ≤ 0 (key j is an extremum),
 *   m_j = 2·sign(s0)·min(|s0|, |s1|, |q|/2)             otherwise.
 * Then |m_j| ≤ 2|s| on either side, which keeps each segment monotone: no overshoot. At an end,
 * d3-shape's one-sided slope: m_0 = (3 s_0 − m_1)/2 over the first segment (likewise at the last
 * key), and with two keys both slopes are the secant, a straight line. Every operation here is
 * rational, so the exact lookup gives exact values; the float one repeats d3-shape's operations
 * in its order, so the two agree to the last bit or so.
 */

function interiorSlope<T>(A: Arithmetic<T>, keys: KeyAccess<T>, j: number): T {
  const h0 = A.sub(keys.t(j), keys.t(j - 1));
  const h1 = A.sub(keys.t(j + 1), keys.t(j));
  const s0 = A.div(A.sub(keys.p(j), keys.p(j - 1)), h0);
  const s1 = A.div(A.sub(keys.p(j + 1), keys.p(j)), h1);
  const sign = A.sign(s0);
  if (sign * A.sign(s1) <= 0) return A.int(0);
  const q = A.div(A.add(A.mul(s0, h1), A.mul(s1, h0)), A.add(h0, h1));
  const abs = (x: T): T => (A.sign(x) < 0 ? A.sub(A.int(0), x) : x);
  let least = abs(s0);
  for (const x of [abs(s1), A.div(abs(q), A.int(2))]) if (A.sign(A.sub(x, least)) < 0) least = x;
  return A.mul(A.int(2 * sign), least);
}

/** The one-sided end slope (3·(p_b − p_a)/h − m)/2 over the end segment from a to b, m the slope at its inner key. */
function endSlope<T>(A: Arithmetic<T>, keys: KeyAccess<T>, a: number, b: number, inner: T): T {
  const h = A.sub(keys.t(b), keys.t(a));
  return A.div(A.sub(A.div(A.mul(A.int(3), A.sub(keys.p(b), keys.p(a))), h), inner), A.int(2));
}

/** The slope dp/dt at key j. */
export function monotoneSlope<T>(A: Arithmetic<T>, keys: KeyAccess<T>, j: number): T {
  const last = keys.count - 1;
  if (last === 1) return A.div(A.sub(keys.p(1), keys.p(0)), A.sub(keys.t(1), keys.t(0)));
  if (j === 0) return endSlope(A, keys, 0, 1, interiorSlope(A, keys, 1));
  if (j === last) return endSlope(A, keys, last - 1, last, interiorSlope(A, keys, last - 1));
  return interiorSlope(A, keys, j);
}
