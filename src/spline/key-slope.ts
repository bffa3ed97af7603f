import { type KeyAccess, catmullRomControls } from './catmull-rom.ts';
import { SplineError } from './errors.ts';
import { Rational, rationals } from './rational.ts';
import type { Key } from './types.ts';

/** The lecture's slope at key i (§6), every number exact, reading each input as the decimal it prints as. */
export interface KeySlope {
  key: number;
  /** f'_{i−1} = p_i − p_{i−1}: the change over the segment before key i (0 at the first key). */
  secantLeft: Rational;
  /** f'_i = p_{i+1} − p_i: the change over the segment after key i (0 at the last key). */
  secantRight: Rational;
  /** Their average (p_{i+1} − p_{i−1})/2, the slope per segment that b1 and b2 share. */
  tangent: Rational;
  /** b1 of segment i = p_i + tangent/3, or null at the last key (no segment starts there). */
  b1: Rational | null;
  /** b2 of segment i − 1 = p_i − tangent/3, or null at the first key. */
  b2: Rational | null;
}

/*
 * p'(0) = 3(b1 − b0), so asking the curve to leave key i with slope (p_{i+1} − p_{i−1})/2 per
 * segment gives b1 = p_i + (p_{i+1} − p_{i−1})/6; arriving with it gives b2 = p_i − the same.
 * A missing neighbour at an end is the end key itself (the lecture's end rule), so there one
 * secant is 0 and the tangent is half the other. b1/b2 come from the kernel that builds the
 * curve (catmull-rom.ts, uniform tangents), so they are the very control points drawn.
 */
export function keySlope(keys: readonly Key[], i: number): KeySlope {
  if (!Number.isInteger(i) || i < 0 || i >= keys.length) {
    throw new SplineError(`key ${String(i)} does not exist: there are keys 0 to ${keys.length - 1}`);
  }
  const last = keys.length - 1;
  const access: KeyAccess<Rational> = {
    count: keys.length,
    p: (j) => Rational.from((keys[j] as Key).p),
    t: (j) => Rational.from((keys[j] as Key).t),
  };
  const p = (j: number) => access.p(Math.min(Math.max(j, 0), last));
  const secantLeft = p(i).sub(p(i - 1));
  const secantRight = p(i + 1).sub(p(i));
  const tangent = secantLeft.add(secantRight).div(Rational.of(2n));
  const b1 = i < last ? (catmullRomControls(rationals, access, i, 'uniform')[1] as Rational) : null;
  const b2 = i > 0 ? (catmullRomControls(rationals, access, i - 1, 'uniform')[2] as Rational) : null;
  return { key: i, secantLeft, secantRight, tangent, b1, b2 };
}
