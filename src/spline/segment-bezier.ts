import type { Arithmetic } from './arithmetic.ts';
import type { KeyAccess } from './catmull-rom.ts';
import { type KeyInterpolation, type KeyModes, segmentMode } from './key-modes.ts';
import { type KeyTangents, keyTangents } from './key-tangents.ts';
import { schemes } from './parts.ts';
import type { ResolvedTangentRule } from './tangent-rules.ts';

/** Step 3 for one segment, with where its numbers come from. */
export interface SegmentBezier<T> {
  /** The interpolation mode that applied: the segment's first key's own, or the spline's. */
  readonly mode: KeyInterpolation;
  /** Constant [p_i] (one control point: the value held), linear [p_i, p_{i+1}], cubic [b0, b1, b2, b3]. */
  readonly controls: T[];
  /** When a handle is weighted, time's control points [t_i, a1, a2, t_{i+1}]: t is then a cubic of u. */
  readonly timeControls: [T, T, T, T] | null;
  /** A cubic segment's tangents at its two keys: b1 = p_i + d⁺_i/3, b2 = p_{i+1} − d⁻_{i+1}/3. */
  readonly tangents: readonly [KeyTangents<T>, KeyTangents<T>] | null;
}

/**
 * Segment i's control points under the per-key modes and the tangent rule. `linear` is the
 * spline's interpolation for keys that do not say; `closed`, Catmull-Rom's closed ends. A one-key
 * spline has one flat segment.
 */
export function segmentBezier<T>(
  A: Arithmetic<T>,
  keys: KeyAccess<T>,
  modes: KeyModes,
  rule: ResolvedTangentRule,
  linear: boolean,
  i: number,
  closed = false,
): SegmentBezier<T> {
  const mode = segmentMode(modes, i, linear);
  const last = keys.count - 1;
  const b0 = keys.p(i);
  if (mode === 'constant') return { mode, controls: [b0], timeControls: null, tangents: null };
  const b3 = keys.p(Math.min(i + 1, last));
  if (mode === 'linear') return { mode, controls: [b0, b3], timeControls: null, tangents: null };
  if (last === 0) return { mode, controls: [b0, b0, b0, b0], timeControls: null, tangents: null };
  const start = keyTangents(A, keys, modes, rule, i, closed);
  const end = keyTangents(A, keys, modes, rule, i + 1, closed);
  const out = start.out!;
  const into = end.in!;
  const controls = [b0, A.add(b0, out.offset), A.sub(b3, into.offset), b3];
  const weighted = out.weight !== null || into.weight !== null;
  const timeControls = weighted ? schemes().handleTimes(A, keys.t(i), keys.t(i + 1), out.weight, into.weight) : null;
  return { mode, controls, timeControls, tangents: [start, end] };
}
