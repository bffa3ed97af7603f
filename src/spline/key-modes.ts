/*
 * What a key may say about itself, as the keys of a curve editor do (Blender's F-curve keys,
 * Unity's AnimationCurve keys): how the segment that starts at it is filled in, its own
 * Kochanek-Bartels parameters, and explicit handles.
 */

/** The segment that starts at a key: held (a step), a straight line, or a cubic from the tangent rule. */
export type KeyInterpolation = 'constant' | 'linear' | 'cubic';

/**
 * 'auto': the tangents come from the rule; 'aligned': one slope on both sides (in = out), so the
 * key stays C1; 'broken': in and out independent, a corner (a side not given comes from the rule).
 */
export type HandleMode = 'auto' | 'aligned' | 'broken';

/**
 * A handle: its slope dp/dt, and its time offset as a fraction of the segment's duration
 * (`weight`, in (0, 1), default 1/3: b1 = p_i + slope·(t_{i+1} − t_i)/3).
 */
export interface Handle {
  readonly slope: number;
  readonly weight?: number;
}

/** The optional fields of a key (see Key). */
export interface KeyFields {
  readonly interpolation?: KeyInterpolation;
  /** Kochanek-Bartels tension, continuity, bias for this key's tangents, each in [−1, 1]. */
  readonly tcb?: readonly [number, number, number];
  readonly handles?: HandleMode;
  readonly in?: Handle;
  readonly out?: Handle;
}

/** A key's fields, checked. A handle's weight is left out when it is the default 1/3. */
export interface KeyMode {
  readonly interpolation: KeyInterpolation | null;
  readonly tcb: readonly [number, number, number] | null;
  readonly handles: HandleMode;
  /** The explicit slopes (aligned: both sides, the same slope); null for a side the rule gives. */
  readonly in: Handle | null;
  readonly out: Handle | null;
  /** The fields as the key gave them (checked), for spline.keys to give back. */
  readonly fields: KeyFields;
}

/** Per key, its mode, or null for a key that says nothing; null for the whole when no key says anything. */
export type KeyModes = readonly (KeyMode | null)[] | null;

/** True when a key says something of its own (interpolation, tcb, handles): its checks are among the schemes (key-mode-check.ts). */
export function hasOwnFields(key: KeyFields): boolean {
  return key.interpolation !== undefined || key.tcb !== undefined || key.handles !== undefined || key.in !== undefined || key.out !== undefined;
}

/** A segment's mode: the key's own, else the spline's (linear, or cubic for every other interpolation). */
export function segmentMode(modes: KeyModes, i: number, linear: boolean): KeyInterpolation {
  return modes?.[i]?.interpolation ?? (linear ? 'linear' : 'cubic');
}

/** True when some key has a weighted handle: time is then a cubic of u on its segments. */
export function hasWeights(modes: KeyModes): boolean {
  return modes !== null && modes.some((m) => m !== null && (m.in?.weight !== undefined || m.out?.weight !== undefined));
}
