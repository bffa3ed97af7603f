import type { KeyFields, KeyInterpolation } from './key-modes.ts';
import type { KeyTangents } from './key-tangents.ts';
import type { SolveStep } from './solve-u.ts';
import type { TangentRule } from './tangent-rules.ts';

/** How a segment between two neighbouring keys is filled in. */
export type Interpolation = 'linear' | 'catmull-rom';

/** What happens before the first key and after the last one. */
export type Extrapolation = 'clamp' | 'extrapolate';

/**
 * How Catmull-Rom picks the slope at each key.
 * 'uniform' is the lecture's formula (slopes per segment, in u);
 * 'time-scaled' uses the slope in time units, so the curve is C1 in t for uneven key times.
 */
export type Tangents = 'uniform' | 'time-scaled';

/**
 * One keyframe: the value p at time t. Explicit keys may also carry a mode for the segment that
 * starts at them, their own tcb, and handles (key-modes.ts).
 */
export interface Key extends KeyFields {
  readonly t: number;
  readonly p: number;
}

/** Keys at uniform times that are not stored: the time of key i is start + i·dt. */
export interface UniformKeys {
  readonly values: readonly number[];
  readonly start?: number;
  readonly dt?: number;
}

export interface SplineOptions {
  interpolation?: Interpolation;
  extrapolation?: Extrapolation;
  /** A rule for b1 and b2: 'uniform' (the lecture's), 'time-scaled', cardinal, Kochanek-Bartels, 'monotone', 'auto-clamped', 'flat'. */
  tangents?: TangentRule;
}

/** Where a time lies relative to the keys. */
export type Region = 'before' | 'inside' | 'after';

/** Which side of a key a one-sided derivative is taken from. */
export type Side = 'left' | 'right';

/** One of the lookup's four steps: 1 find the interval, 2 compute u, 3 get the control points, 4 interpolate. */
export type Step = 1 | 2 | 3 | 4;

/** The four-step lookup, recorded in order. */
export interface Lookup {
  t: number;
  region: Region;
  /** Step 1: index i of the segment used. */
  segment: number;
  /** Step 1: the interval [t_i, t_{i+1}]. */
  t0: number;
  t1: number;
  /** Step 2: u = (t − t_i)/(t_{i+1} − t_i), held at 0 or 1 outside the keys. */
  u: number;
  /** Step 3: linear [p_i, p_{i+1}]; Catmull-Rom [b0, b1, b2, b3]. */
  controls: readonly number[];
  /** Step 4: the Bernstein weights at u, one per control point. */
  weights: readonly number[];
  /** Step 4: the value, equal to evaluate(t). */
  p: number;
  /** For extrapolation: the end slope used (dp/dt). */
  slope?: number;
  /** Which interpolation filled in this segment: its first key's own mode, or the spline's. */
  mode: KeyInterpolation;
  /** Step 3 of a cubic segment: the tangent rule and keys i and i + 1's d⁻/d⁺ that made b1 and b2. */
  tangents?: readonly [KeyTangents<number>, KeyTangents<number>];
  /** Step 3 of a weighted segment: time's control points [t_i, a1, a2, t_{i+1}]. */
  times?: readonly number[];
  /** Step 2 of a weighted segment: the iterations that solved t(u) = t, the linear guess first. */
  solve?: readonly SolveStep[];
}
