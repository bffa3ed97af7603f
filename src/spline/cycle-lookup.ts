import { type Arithmetic, floats } from './arithmetic.ts';
import type { KeyAccess } from './catmull-rom.ts';
import { type ContinuityJoin, type JoinSide, joinOf } from './continuity.ts';
import type { CycleSpan } from './cycles.ts';
import { type Rational, rationals } from './rational.ts';
import type { Cycle, CycleWrap, Lookup, Region, Side } from './types.ts';

/*
 * Cycles outside the keys. With T = t_n − t_0, k = ⌊(t − t_0)/T⌋ and r = (t − t_0) − k·T in [0, T):
 *   loop          p(t) = p(t_0 + r);
 *   ping-pong     p(t) = p(t_0 + r) for even k, p(t_n − r) for odd k (played backwards);
 *   cycle-offset  p(t) = p(t_0 + r) + k·(p_n − p_0), Blender's repeat with offset: a walk keeps walking.
 * Backwards, dp/dt changes sign and d²p/dt² does not.
 */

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

/** What a spline shows of itself to the cycles: its evaluation and its one-sided derivatives. */
export interface CycledCurve {
  evaluate(t: number): number;
  derivative(t: number, side?: Side): number;
  secondDerivative(t: number, side?: Side): number;
}

/** Step 1 under a cycle, in floats. */
export function floatCycle(rule: Cycle, t: number, span: CycleSpan<number>, side?: Side): CycleWrap<number> {
  return wrapTime(floats, Math.floor, rule, t, span, side);
}

/** Step 1 under a cycle, exactly: T, k and the wrapped time as fractions of the decimals typed. */
export function exactCycle(rule: Cycle, t: Rational, keys: KeyAccess<Rational>): CycleWrap<Rational> {
  const last = keys.count - 1;
  const span = { start: keys.t(0), end: keys.t(last), startValue: keys.p(0), endValue: keys.p(last) };
  return wrapTime(rationals, (x) => Number(x.floor()), rule, t, span);
}

/**
 * The seams of a cycled spline: at t_n, where one repetition meets the next (loop: p_n against
 * p_0, C0 only if they agree; cycle-offset: always C0; ping-pong: C0, and C1 only where p′(t_n) = 0),
 * and for ping-pong also at t_0, where it turns back to forwards.
 */
export function cycleSeams(curve: CycledCurve, span: CycleSpan<number>, rule: Cycle, lastKey: number): ContinuityJoin[] {
  const sideAt = (t: number, side: Side): JoinSide => {
    const wrap = floatCycle(rule, t, span, side);
    const inside = side === 'left' ? t <= span.end && t > span.start : t >= span.start && t < span.end;
    return {
      value: inside ? curve.evaluate(t) : curve.evaluate(wrap.wrapped) + wrap.offset,
      slope: curve.derivative(t, side),
      curvature: curve.secondDerivative(t, side),
    };
  };
  const join = (key: number, t: number, seam: 'start' | 'end'): ContinuityJoin => {
    const left = sideAt(t, 'left');
    const right = sideAt(t, 'right');
    return { ...joinOf(key, t, left, right, Math.max(Math.abs(left.value), Math.abs(right.value))), seam };
  };
  const seams = [join(lastKey, span.end, 'end')];
  if (rule === 'ping-pong') seams.unshift(join(0, span.start, 'start'));
  return seams;
}

/** The lookup at t outside the keys under a cycle: the four steps at the wrapped time, the offset added. */
export function cycledLookup(rule: Cycle, t: number, region: Region, span: CycleSpan<number>, lookupAt: (t: number) => Lookup): Lookup {
  const cycle = floatCycle(rule, t, span);
  const inner = lookupAt(cycle.wrapped);
  return { ...inner, t, region, p: inner.p + cycle.offset, cycle };
}

/**
 * dp/dt or d²p/dt² outside the keys under a cycle, from `inside` at the wrapped time. Backwards,
 * time runs the other way: d/dt changes sign, and a left limit is a right one inside.
 */
export function cycledDerivative(
  rule: Cycle,
  order: 1 | 2,
  t: number,
  span: CycleSpan<number>,
  side: Side | undefined,
  inside: (order: 1 | 2, t: number, side: Side | undefined) => number,
): number {
  const wrap = floatCycle(rule, t, span, side);
  const flipped = wrap.backward && side !== undefined ? (side === 'left' ? 'right' : 'left') : side;
  const d = inside(order, wrap.wrapped, flipped);
  return wrap.backward && order === 1 ? -d : d;
}
