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

/** One keyframe: the value p at time t. */
export interface Key {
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
  tangents?: Tangents;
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
}
