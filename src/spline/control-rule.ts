import type { Arithmetic } from './arithmetic.ts';
import { type KeyAccess, catmullRomControls } from './catmull-rom.ts';
import { linearControls } from './linear.ts';
import { naturalControls, naturalSlopes, naturalSystem } from './natural.ts';
import type { Tridiagonal } from './tridiagonal.ts';
import type { ResolvedOptions } from './types.ts';

/**
 * Step 3 for the schemes whose segments are the key intervals (linear, Catmull-Rom, natural), in
 * one arithmetic (floats, or rationals for the exact lookup). Made once per spline: a natural
 * spline's control points all come from one solve.
 */
export interface ControlRule<T> {
  controls(i: number): T[];
  /** Natural splines: the system for the key slopes, and its solution m_0 … m_n. */
  readonly system: Tridiagonal<T> | null;
  readonly slopes: readonly T[] | null;
}

export function controlRule<T>(A: Arithmetic<T>, keys: KeyAccess<T>, options: ResolvedOptions): ControlRule<T> {
  const { interpolation, tangents, ends } = options;
  if (keys.count === 1) {
    const p = keys.p(0);
    const flat = interpolation === 'linear' ? [p, p] : [p, p, p, p];
    return { controls: () => flat.slice(), system: null, slopes: null };
  }
  if (interpolation === 'natural') {
    const system = naturalSystem(A, keys, ends ?? 'natural');
    const slopes = naturalSlopes(A, system, keys.count);
    return { controls: (i) => naturalControls(A, keys, slopes, i), system, slopes };
  }
  if (interpolation === 'linear') return { controls: (i) => linearControls(keys, i), system: null, slopes: null };
  const closed = ends === 'closed';
  return { controls: (i) => catmullRomControls(A, keys, i, tangents, closed), system: null, slopes: null };
}
