import type { Arithmetic } from './arithmetic.ts';

/**
 * A tangent's unit: 'u' is dp/du in the segment it belongs to (the lecture's per-segment slope),
 * 't' is dp/dt (time-scaled, monotone, auto-clamped, flat and explicit handles).
 */
export type TangentUnit = 'u' | 't';

/*
 * p'(0) = 3(b1 − b0) in u, so a tangent d per segment puts b1 at p_i + d/3. A slope m in time
 * units is d = m·h (h the segment's duration, as du/dt = 1/h), so b1 = p_i + (h/3)·m: the handle
 * a third of the duration along the slope. A weighted handle sits a fraction w of the duration
 * along it instead, b1 = p_i + (w·h)·m, at time t_i + w·h. b2 mirrors it from p_{i+1}.
 */

/** How far b1 lies above p_i (or p_{i+1} above b2) for this tangent. */
export function handleOffset<T>(A: Arithmetic<T>, tangent: T, unit: TangentUnit, h: T, weight: T | null): T {
  if (unit === 'u') return A.div(tangent, A.int(3));
  return A.mul(weight === null ? A.div(h, A.int(3)) : A.mul(weight, h), tangent);
}
