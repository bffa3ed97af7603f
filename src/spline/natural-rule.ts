import { type Arithmetic, floats } from './arithmetic.ts';
import type { KeyAccess } from './catmull-rom.ts';
import type { ControlRule } from './control-rule.ts';
import { naturalControls, naturalSlopes, naturalSystem } from './natural.ts';
import { naturalFloatSlopes } from './natural-fill.ts';
import type { Tridiagonal } from './tridiagonal.ts';
import type { Ends } from './types.ts';

/** Step 3 of interpolation 'natural': every segment's control points from one solve of the key slopes. */
export function naturalRule<T>(A: Arithmetic<T>, keys: KeyAccess<T>, ends: Ends): ControlRule<T> {
  const p = keys.p(0);
  if (keys.count === 1) return cubicRule(() => [p, p, p, p], null, null);
  if (A === (floats as Arithmetic<unknown>)) return naturalFloatRule(keys as KeyAccess<unknown> as KeyAccess<number>, ends) as ControlRule<unknown> as ControlRule<T>;
  const system = naturalSystem(A, keys, ends);
  const slopes = naturalSlopes(A, system, keys.count);
  return cubicRule((i) => naturalControls(A, keys, slopes, i), system, slopes);
}

/** A rule whose every segment is a cubic from its own solve (natural): no tangent rule or key modes to report. */
function cubicRule<T>(controls: (i: number) => T[], system: Tridiagonal<T> | null, slopes: readonly T[] | null): ControlRule<T> {
  return { controls, step3: (i) => ({ mode: 'cubic', controls: controls(i), timeControls: null, tangents: null }), system, slopes, plain: null };
}

/**
 * The natural rule in floats: the slopes from natural-fill.ts (the same numbers as the generic
 * solve, without a call and a boxed number per operation); the system and its solution are
 * shown from the exact lookup's rule only, so none here.
 */
function naturalFloatRule(keys: KeyAccess<number>, ends: Ends): ControlRule<number> {
  const slopes = naturalFloatSlopes(keys, ends);
  return { ...cubicRule((i) => naturalControls(floats, keys, slopes, i), null, null), floatSlopes: slopes };
}
