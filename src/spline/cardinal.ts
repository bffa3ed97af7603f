import type { Arithmetic } from './arithmetic.ts';
import { type KeyAccess, clampedValue } from './catmull-rom.ts';

/*
 * Cardinal splines: the lecture's tangent scaled by (1 − c), c the tension,
 *   b1 = p_i + (1 − c)(p_{i+1} − p_{i−1})/6,   b2 = p_{i+1} − (1 − c)(p_{i+2} − p_i)/6,
 * so the tangent per segment is d_i = (1 − c)(p_{i+1} − p_{i−1})/2 on both sides of key i.
 * c = 0 is Catmull-Rom; c = 1 gives flat tangents; c = −1 doubles them. (d3-shape's
 * curveCardinal writes the same thing as k = (1 − tension)/6.)
 */
export function cardinalTangent<T>(A: Arithmetic<T>, keys: KeyAccess<T>, j: number, tension: T): T {
  const rise = A.sub(clampedValue(keys, j + 1), clampedValue(keys, j - 1));
  return A.div(A.mul(A.sub(A.int(1), tension), rise), A.int(2));
}
