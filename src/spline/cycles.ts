import type { Cycle, Extrapolation } from './types.ts';

/** The cycles outside the keys (their lookup: cycle-lookup.ts, among the schemes). */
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
