import type { KeyFields, KeyInterpolation } from './key-modes.ts';
import type { KeyTangents } from './key-tangents.ts';
import type { SolveStep } from './solve-u.ts';
import type { ResolvedTangentRule, TangentRule } from './tangent-rules.ts';

/**
 * How the curve is filled in between the keys: the lecture's linear and Catmull-Rom, and issue 15's
 * C2 schemes: 'natural' is the C2 interpolating cubic (one tridiagonal solve); 'b-spline' the
 * uniform cubic B-spline with the keys as de Boor points, which passes through the end keys only.
 */
export type Interpolation = 'linear' | 'catmull-rom' | 'natural' | 'b-spline';

/** Every scheme createSpline builds (the figure offers them all). */
export type Scheme = Interpolation;

/** What happens before the first key and after the last one: hold, follow the end slope, or a cycle. */
export type Extrapolation = 'clamp' | 'extrapolate' | Cycle;

/**
 * Repeating the keys outside them, with T = t_n − t_0 and k = ⌊(t − t_0)/T⌋: 'loop' repeats,
 * 'ping-pong' plays the odd cycles backwards, 'cycle-offset' adds k·(p_n − p_0) (Blender's
 * repeat with offset).
 */
export type Cycle = 'loop' | 'ping-pong' | 'cycle-offset';

/**
 * End conditions. A natural spline's: 'natural' (p″ = 0 at both ends, its default), 'not-a-knot'
 * or 'periodic' (needs p_n = p_0), as SciPy's CubicSpline names them. Catmull-Rom's: 'closed'
 * wraps the neighbours (p_{−1} = p_{n−1}, p_{n+1} = p_1; needs p_n = p_0); without it a missing
 * neighbour is the end key itself, the lecture's rule.
 */
export type Ends = 'natural' | 'not-a-knot' | 'periodic' | 'closed';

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
  interpolation?: Scheme;
  extrapolation?: Extrapolation;
  /**
   * A rule for b1 and b2 of 'linear' and 'catmull-rom' splines: 'uniform' (the lecture's),
   * 'time-scaled', cardinal, Kochanek-Bartels, 'monotone', 'auto-clamped', 'flat'. 'natural' and
   * 'b-spline' take their slopes from the solve and the de Boor points: only the first two there.
   */
  tangents?: TangentRule;
}

/** Everything createSpline takes: the options every scheme has, and the end condition of those that have one. */
export interface CreateSplineOptions extends SplineOptions {
  ends?: Ends;
}

/**
 * The options a spline was built with, defaults filled in. `ends` is set where the scheme has an
 * end condition to choose: always for 'natural' ('natural' by default), for Catmull-Rom when closed.
 */
export type ResolvedOptions = Readonly<Omit<Required<SplineOptions>, 'tangents'>> & {
  /** The tangent rule in its normal form: a plain rule's name, or a frozen object with every parameter. */
  readonly tangents: ResolvedTangentRule;
  readonly ends?: Ends;
};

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
  /**
   * Step 3 where time is a cubic of u (a weighted segment, a B-spline's): time's control points,
   * [t_i, a1, a2, t_{i+1}] for weighted handles, the de Boor times' Bezier points for a B-spline.
   */
  timeControls?: readonly number[];
  /** Step 2 where time is a cubic of u: solveU's iterations of t(u) = t, the linear guess first. */
  solve?: readonly SolveStep[];
  /** Step 1 under a cycle (loop, ping-pong, cycle-offset): the wrap; the other steps are at `cycle.wrapped`. */
  cycle?: CycleWrap<number>;
  /** B-spline, step 3: the indices of the four de Boor points (keys, repeated at the ends) the segment uses. */
  deBoor?: readonly number[];
}

/** Step 1 of a lookup outside the keys under a cycle, in floats or exact fractions. */
export interface CycleWrap<T> {
  readonly rule: Cycle;
  /** k = ⌊(t − t_0)/T⌋: which repetition t is in (0 is the keys themselves). */
  readonly k: number;
  /** The time inside [t_0, t_n] the four steps run at. */
  readonly wrapped: T;
  /** Ping-pong's odd cycles run backwards: wrapped = t_n − (t − t_0) mod T. */
  readonly backward: boolean;
  /** What is added to the wrapped value: k·(p_n − p_0) for cycle-offset, else 0. */
  readonly offset: T;
}

