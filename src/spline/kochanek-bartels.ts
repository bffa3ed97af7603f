import type { Arithmetic } from './arithmetic.ts';
import { type KeyAccess, clampedValue } from './catmull-rom.ts';

/*
 * Kochanek & Bartels (1984), in the lecture's per-segment (u) units. With the differences
 * before and after key i, Δ⁻ = p_i − p_{i−1} and Δ⁺ = p_{i+1} − p_i (a missing neighbour is the
 * end key, so Δ = 0 there), tension T, continuity C and bias B:
 *   d⁺_i = ((1−T)(1+B)(1+C)/2)·Δ⁻ + ((1−T)(1−B)(1−C)/2)·Δ⁺   (leaving key i, segment i)
 *   d⁻_i = ((1−T)(1+B)(1−C)/2)·Δ⁻ + ((1−T)(1−B)(1+C)/2)·Δ⁺   (arriving, segment i − 1)
 * and b1 = p_i + d⁺_i/3, b2 = p_{i+1} − d⁻_{i+1}/3. T, C, B = 0 gives (Δ⁻ + Δ⁺)/2, the lecture's
 * tangent. T → 1 shortens both tangents; C ≠ 0 makes d⁻ ≠ d⁺, a corner; B tilts toward one side.
 */

/** Key j's [d⁻, d⁺] for tension, continuity, bias [T, C, B]. */
export function kochanekBartelsTangents<T>(A: Arithmetic<T>, keys: KeyAccess<T>, j: number, tcb: readonly [T, T, T]): [T, T] {
  const [tension, continuity, bias] = tcb;
  const one = A.int(1);
  const two = A.int(2);
  const before = A.sub(clampedValue(keys, j), clampedValue(keys, j - 1));
  const after = A.sub(clampedValue(keys, j + 1), clampedValue(keys, j));
  const t = A.sub(one, tension);
  const plusB = A.mul(t, A.add(one, bias));
  const minusB = A.mul(t, A.sub(one, bias));
  const plusC = A.add(one, continuity);
  const minusC = A.sub(one, continuity);
  const term = (factor: T, difference: T): T => A.mul(A.div(factor, two), difference);
  const dOut = A.add(term(A.mul(plusB, plusC), before), term(A.mul(minusB, minusC), after));
  const dIn = A.add(term(A.mul(plusB, minusC), before), term(A.mul(minusB, plusC), after));
  return [dIn, dOut];
}
