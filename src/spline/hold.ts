import type { ContinuityJoin } from './continuity.ts';
import type { Key } from './types.ts';

/*
 * "No continuity", the first rung of the lecture's ladder (§1): hold (stepped) keys. Segment i
 * is the degree-0 polynomial p(t) = p_i on [t_i, t_{i+1}): each segment its own polynomial, and
 * neighbouring pieces do not meet. At key i the value jumps from p_{i−1} (left) to p_i (right),
 * by p_i − p_{i−1}; both sides are flat, so the slope and second-derivative jumps are 0.
 * It is what animation tools call "constant" or "step" keys.
 */
export function holdContinuity(keys: readonly Key[]): ContinuityJoin[] {
  const joins: ContinuityJoin[] = [];
  for (let key = 1; key < keys.length - 1; key++) {
    const left = (keys[key - 1] as Key).p;
    const right = (keys[key] as Key).p;
    const valueJump = right - left;
    joins.push({ key, t: (keys[key] as Key).t, valueJump, slopeJump: 0, curvatureJump: 0, order: valueJump === 0 ? 'C2' : 'none' });
  }
  return joins;
}
