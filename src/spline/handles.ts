import type { Arithmetic } from './arithmetic.ts';

/*
 * Weighted handles make time a cubic Bezier in u as well: on segment i, of duration h, with the
 * handle weights w⁺ (key i's out) and w⁻ (key i + 1's in),
 *   t(u) = Bezier(t_i, t_i + w⁺h, t_{i+1} − w⁻h, t_{i+1}; u).
 * With both weights 1/3 the time control points are evenly spaced, t(u) = t_i + u·h exactly (a
 * cubic Bezier on equally spaced points is the straight line, at its own speed), so step 2's
 * u = (t − t_i)/h is exact: that is why handles at thirds need no solve. Any other weight makes
 * t(u) a true cubic, and step 2 solves t(u) = t (solve-u.ts).
 *
 * Time runs forward: t'(u)/(3h) = w⁺(1−u)² + 2(1 − w⁺ − w⁻)u(1−u) + w⁻u², a quadratic in Bernstein
 * form whose end coefficients are positive. It is positive on [0, 1] unless the middle one is at
 * or below −√(w⁺w⁻), i.e. w⁺ + w⁻ − 1 ≥ √(w⁺w⁻). For weights in (0, 1), s = w⁺ + w⁻ − 1 is below
 * both weights, so s² < w⁺w⁻ and time always runs forward: the weight range, checked on each key
 * (key-modes.ts), is the whole condition. At 0 or 1 and beyond, a handle reaches its own key or
 * the next one, and time can turn back.
 */

/** The time control points [a0, a1, a2, a3] of a segment from t0 to t1 with the handles' weights (null: a third). */
export function handleTimes<T>(A: Arithmetic<T>, t0: T, t1: T, out: T | null, into: T | null): [T, T, T, T] {
  const h = A.sub(t1, t0);
  const third = A.div(h, A.int(3));
  const a1 = A.add(t0, out === null ? third : A.mul(out, h));
  const a2 = A.sub(t1, into === null ? third : A.mul(into, h));
  return [t0, a1, a2, t1];
}

/** t'(u) and t''(u) of a segment whose time is the cubic Bezier a0..a3, for the chain rule dp/dt = p'(u)/t'(u). */
export function timeDerivatives(a: ArrayLike<number>, u: number): [number, number] {
  const [a0, a1, a2, a3] = [a[0] as number, a[1] as number, a[2] as number, a[3] as number];
  const s = 1 - u;
  return [3 * (s * s * (a1 - a0) + 2 * s * u * (a2 - a1) + u * u * (a3 - a2)), 6 * (s * (a2 - 2 * a1 + a0) + u * (a3 - 2 * a2 + a1))];
}
