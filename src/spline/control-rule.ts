import type { Arithmetic } from './arithmetic.ts';
import { type KeyAccess, catmullRomControls } from './catmull-rom.ts';
import type { KeyModes } from './key-modes.ts';
import { linearControls } from './linear.ts';
import { schemes } from './parts.ts';
import type { PlainRule } from './plain-fill.ts';
import { type SegmentBezier, segmentBezier } from './segment-bezier.ts';
import type { Tridiagonal } from './tridiagonal.ts';
import type { ResolvedOptions } from './types.ts';

/**
 * Step 3 for the schemes whose segments are the key intervals (linear, Catmull-Rom, natural), in
 * one arithmetic (floats, or rationals for the exact lookup). Made once per spline: a natural
 * spline's control points all come from one solve. Linear and Catmull-Rom take theirs from the
 * tangent rule, the keys' own modes and handles (segment-bezier.ts).
 */
export interface ControlRule<T> {
  controls(i: number): T[];
  /** Step 3 with its sources: the segment's mode, its keys' tangents, time's control points where a handle is weighted. */
  step3(i: number): SegmentBezier<T>;
  /** Natural splines: the system for the key slopes, and its solution m_0 … m_n. */
  readonly system: Tridiagonal<T> | null;
  readonly slopes: readonly T[] | null;
  /** Set for the lecture's rules: fillSegments writes their coefficient table without control-point arrays (plain-fill.ts). */
  readonly plain: PlainRule | null;
  /** A natural spline in floats: its slopes m_0 … m_n, from which fillSegments writes the table directly (natural-fill.ts). */
  readonly floatSlopes?: Float64Array | null;
}

export function controlRule<T>(A: Arithmetic<T>, keys: KeyAccess<T>, options: ResolvedOptions, modes: KeyModes = null): ControlRule<T> {
  const { interpolation, tangents, ends } = options;
  // The natural rule is one of the schemes (natural-rule.ts), registered before such a spline is built.
  if (interpolation === 'natural') return schemes().naturalRule(A, keys, ends ?? 'natural');
  const linear = interpolation === 'linear';
  const closed = ends === 'closed';
  const step3 = (i: number): SegmentBezier<T> => segmentBezier(A, keys, modes, tangents, linear, i, closed);
  // The lecture's two rules with no key of its own say: the kernels directly, without the sources.
  const lecture = modes === null && (tangents === 'uniform' || tangents === 'time-scaled') && keys.count > 1;
  if (!lecture) return { controls: (i) => step3(i).controls, step3, system: null, slopes: null, plain: null };
  const controls = linear ? (i: number) => linearControls(keys, i) : (i: number) => catmullRomControls(A, keys, i, tangents, closed);
  const plain = linear ? 'linear' : closed ? null : tangents;
  return { controls, step3, system: null, slopes: null, plain };
}
