import type { Arithmetic } from './arithmetic.ts';
import { autoClampedSlope } from './auto-clamped.ts';
import { cardinalTangent } from './cardinal.ts';
import type { KeyAccess } from './catmull-rom.ts';
import type { TangentUnit } from './handle-offset.ts';
import { kochanekBartelsTangents } from './kochanek-bartels.ts';
import { monotoneSlope } from './monotone.ts';
import type { ResolvedTangentRule } from './tangent-rules.ts';

/**
 * Key j's [in, out] tangents under the rules beyond the lecture's two (key-tangents.ts has those),
 * over at least two keys: cardinal and Kochanek-Bartels per segment (dp/du), the others in time (dp/dt).
 */
export function ruleTangents<T>(A: Arithmetic<T>, keys: KeyAccess<T>, rule: ResolvedTangentRule, j: number): [T, T, TangentUnit] {
  if (typeof rule !== 'string') {
    if (rule.rule === 'cardinal') {
      const d = cardinalTangent(A, keys, j, A.num(rule.tension));
      return [d, d, 'u'];
    }
    const [dIn, dOut] = kochanekBartelsTangents(A, keys, j, [A.num(rule.tension), A.num(rule.continuity), A.num(rule.bias)]);
    return [dIn, dOut, 'u'];
  }
  const m = rule === 'monotone' ? monotoneSlope(A, keys, j) : rule === 'auto-clamped' ? autoClampedSlope(A, keys, j) : A.int(0);
  return [m, m, 't'];
}
