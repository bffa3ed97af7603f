import type { Arithmetic } from './arithmetic.ts';
import type { Cycle, CycleWrap, Extrapolation, Side } from './types.ts';

/*
 * Cycles outside the keys. With T = t_n − t_0, k = ⌊(t − t_0)/T⌋ and r = (t − t_0) − k·T in [0, T):
 *   loop          p(t) = p(t_0 + r);
 *   ping-pong     p(t) = p(t_0 + r) for even k, p(t_n − r) for odd k (played backwards);
 *   cycle-offset  p(t) = p(t_0 + r) + k·(p_n − p_0), Blender's repeat with offset: a walk keeps walking.
 * Backwards, dp/dt changes sign and d²p/dt² does not.
 */

const CYCLES: readonly string[] = ['loop', 'ping-pong', 'cycle-offset'] satisfies Cycle[];

export function isCycle(rule: Extrapolation | Cycle): rule is Cycle {
  return CYCLES.includes(rule);
}

/** What wrapTime reads of the keys, in the arithmetic of the lookup. */
export interface CycleSpan<T> {
  readonly start: T;
  readonly end: T;
  readonly startValue: T;
  readonly endValue: T;
}

/**
 * Step 1 under a cycle: the repetition k and the time in the keys. `floor` is ⌊x⌋ in that
 * arithmetic. At a seam (r = 0), side 'left' asks for the end of the cycle before, so that
 * one-sided derivatives see both sides of the join.
 */
export function wrapTime<T>(
  A: Arithmetic<T>,
  floor: (x: T) => number,
  rule: Cycle,
  t: T,
  span: CycleSpan<T>,
  side?: Side,
): CycleWrap<T> {
  const period = A.sub(span.end, span.start);
  const since = A.sub(t, span.start);
  let k = floor(A.div(since, period));
  let r = A.sub(since, A.mul(A.int(k), period));
  const zero = A.int(0);
  // Floats: the remainder can round just outside [0, T].
  if (lessThan(A, r, zero)) r = zero;
  if (lessThan(A, period, r)) r = period;
  if (side === 'left' && isZero(A, r)) {
    k -= 1;
    r = period;
  }
  const backward = rule === 'ping-pong' && Math.abs(k % 2) === 1;
  let wrapped = backward ? A.sub(span.end, r) : A.add(span.start, r);
  if (lessThan(A, span.end, wrapped)) wrapped = span.end;
  if (lessThan(A, wrapped, span.start)) wrapped = span.start;
  const offset = rule === 'cycle-offset' ? A.mul(A.int(k), A.sub(span.endValue, span.startValue)) : zero;
  return { rule, k, wrapped, backward, offset };
}

function isZero<T>(A: Arithmetic<T>, x: T): boolean {
  return A.sign(x) === 0;
}

function lessThan<T>(A: Arithmetic<T>, a: T, b: T): boolean {
  return A.sign(A.sub(b, a)) > 0;
}
