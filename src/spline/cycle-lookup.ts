import { floats } from './arithmetic.ts';
import type { KeyAccess } from './catmull-rom.ts';
import { type ContinuityJoin, type JoinSide, joinOf } from './continuity.ts';
import { type CycleSpan, wrapTime } from './cycles.ts';
import { type Rational, rationals } from './rational.ts';
import type { Cycle, CycleWrap, Side } from './types.ts';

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
