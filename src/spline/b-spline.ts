import type { Arithmetic } from './arithmetic.ts';
import type { KeyAccess } from './catmull-rom.ts';

/*
 * The uniform cubic B-spline with the keys as de Boor points P_i = (t_i, p_i), a curve in (t, p).
 * Each segment is a cubic Bezier on four consecutive de Boor points P_{i−1} … P_{i+2} (step 3):
 *   b0 = (P_{i−1} + 4P_i + P_{i+1})/6,   b1 = (2P_i + P_{i+1})/3,
 *   b2 = (P_i + 2P_{i+1})/3,             b3 = (P_i + 4P_{i+1} + P_{i+2})/6,
 * in t and in p alike. Each end key is tripled (as d3-shape's curveBasis does), so the curve starts
 * at P_0 and ends at P_n: n + 1 keys make n + 2 segments, the first and last straight pieces from
 * an end key to (5P_0 + P_1)/6 and from (P_{n−1} + 5P_n)/6. The curve is C2 but passes through
 * the inner keys only where they are collinear with their neighbours. Time is a cubic in u wherever
 * the four de Boor times are not evenly spaced (and on both end pieces), so step 2 solves t(u) = t.
 */

/** Segments for `count` keys: one flat one for a single key. */
export function bSplineSegmentCount(count: number): number {
  return count === 1 ? 1 : count + 1;
}

/** The keys that are segment j's de Boor points: j − 2 … j + 1, held at the end keys. */
export function deBoorIndices(j: number, count: number): [number, number, number, number] {
  const at = (i: number): number => Math.min(Math.max(i, 0), count - 1);
  return [at(j - 2), at(j - 1), at(j), at(j + 1)];
}

/** Step 3: the Bezier points of a segment from its four de Boor points (one coordinate). */
export function deBoorToBezier<T>(A: Arithmetic<T>, [p0, p1, p2, p3]: readonly [T, T, T, T]): [T, T, T, T] {
  const four = A.int(4);
  const two = A.int(2);
  const three = A.int(3);
  const six = A.int(6);
  return [
    A.div(A.add(A.add(p0, A.mul(four, p1)), p2), six),
    A.div(A.add(A.mul(two, p1), p2), three),
    A.div(A.add(p1, A.mul(two, p2)), three),
    A.div(A.add(A.add(p1, A.mul(four, p2)), p3), six),
  ];
}

/** Segment j's Bezier points in time and in value. */
export function bSplineSegment<T>(A: Arithmetic<T>, keys: KeyAccess<T>, j: number): { times: [T, T, T, T]; values: [T, T, T, T] } {
  const [a, b, c, d] = deBoorIndices(j, keys.count);
  return {
    times: deBoorToBezier(A, [keys.t(a), keys.t(b), keys.t(c), keys.t(d)]),
    values: deBoorToBezier(A, [keys.p(a), keys.p(b), keys.p(c), keys.p(d)]),
  };
}
