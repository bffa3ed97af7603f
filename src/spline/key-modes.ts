import { SplineError, shown } from './errors.ts';
import { shapeParameter } from './tangent-rules.ts';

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

const INTERPOLATIONS: readonly KeyInterpolation[] = ['constant', 'linear', 'cubic'];
const HANDLE_MODES: readonly HandleMode[] = ['auto', 'aligned', 'broken'];


function checkHandle(i: number, side: 'in' | 'out', value: unknown): Handle | null {
  if (value === undefined) return null;
  if (value === null || typeof value !== 'object') {
    throw new SplineError(`key ${i}: ${side} must be { slope, weight? }, got ${shown(value)}`, i);
  }
  const { slope, weight } = value as { slope?: unknown; weight?: unknown };
  if (typeof slope !== 'number' || !Number.isFinite(slope)) {
    throw new SplineError(`key ${i}: ${side} slope must be a finite number (dp/dt), got ${shown(slope)}`, i);
  }
  if (weight === undefined || weight === 1 / 3) return Object.freeze({ slope });
  if (typeof weight !== 'number' || Number.isNaN(weight)) {
    throw new SplineError(`key ${i}: ${side} weight must be a number between 0 and 1 (exclusive), got ${shown(weight)}`, i);
  }
  // Weights in (0, 1) on both ends of a segment keep its time t(u) strictly increasing (see handles.ts);
  // outside, a handle sits at or behind its own key, or at or past the next one.
  if (weight <= 0 || weight >= 1) {
    const past = weight <= 0 ? `at ${side === 'out' ? 'or before' : 'or after'} its own key` : `at or past the ${side === 'out' ? 'next' : 'previous'} key`;
    throw new SplineError(
      `key ${i}: ${side} weight ${shown(weight)} must be between 0 and 1 (exclusive): the handle's time would be ${past}, and time would run backwards`,
      i,
    );
  }
  return Object.freeze({ slope, weight });
}

function checkTcb(i: number, value: unknown): readonly [number, number, number] | null {
  if (value === undefined) return null;
  if (!Array.isArray(value)) throw new SplineError(`key ${i}: tcb must be [tension, continuity, bias], got ${shown(value)}`, i);
  if (value.length > 3) throw new SplineError(`key ${i}: tcb has ${value.length} parts, expected 3: [tension, continuity, bias]`, i);
  const list = value as unknown[];
  const where = `key ${i} tcb`;
  return Object.freeze([
    shapeParameter(where, 'tension', list[0], i),
    shapeParameter(where, 'continuity', list[1], i),
    shapeParameter(where, 'bias', list[2], i),
  ] as const);
}

/** Key i's optional fields checked, or null when it has none. */
export function keyMode(i: number, key: KeyFields): KeyMode | null {
  const { interpolation, tcb, handles } = key;
  if (interpolation === undefined && tcb === undefined && handles === undefined && key.in === undefined && key.out === undefined) {
    return null;
  }
  if (interpolation !== undefined && !INTERPOLATIONS.includes(interpolation)) {
    throw new SplineError(`key ${i}: interpolation must be 'constant', 'linear' or 'cubic', got ${shown(interpolation)}`, i);
  }
  if (handles !== undefined && !HANDLE_MODES.includes(handles)) {
    throw new SplineError(`key ${i}: handles must be 'auto', 'aligned' or 'broken', got ${shown(handles)}`, i);
  }
  const given = { in: checkHandle(i, 'in', key.in), out: checkHandle(i, 'out', key.out) };
  const explicit = given.in !== null || given.out !== null;
  // Slopes without a mode are aligned: one slope, the key stays C1.
  const mode: HandleMode = handles ?? (explicit ? 'aligned' : 'auto');
  if (mode === 'auto' && explicit) {
    throw new SplineError(`key ${i}: handles 'auto' take their slopes from the rule; for in/out slopes say handles: 'aligned' or 'broken'`, i);
  }
  if (mode !== 'auto' && !explicit) throw new SplineError(`key ${i}: handles '${mode}' need an in or an out slope`, i);
  if (mode !== 'auto' && tcb !== undefined) {
    throw new SplineError(`key ${i}: tcb shapes the rule's tangents, but handles '${mode}' give the slopes: drop one`, i);
  }
  let sides = given;
  if (mode === 'aligned') {
    if (given.in && given.out && given.in.slope !== given.out.slope) {
      throw new SplineError(
        `key ${i}: aligned handles share one slope, got in ${given.in.slope} and out ${given.out.slope} (handles: 'broken' allows a corner)`,
        i,
      );
    }
    const slope = (given.out ?? given.in)!.slope;
    const side = (h: Handle | null): Handle => Object.freeze(h?.weight === undefined ? { slope } : { slope, weight: h.weight });
    sides = { in: side(given.in), out: side(given.out) };
  }
  const checkedTcb = checkTcb(i, tcb);
  const fields: { -readonly [K in keyof KeyFields]: KeyFields[K] } = {};
  if (interpolation !== undefined) fields.interpolation = interpolation;
  if (checkedTcb) fields.tcb = checkedTcb;
  if (handles !== undefined) fields.handles = handles;
  if (key.in !== undefined) fields.in = given.in!;
  if (key.out !== undefined) fields.out = given.out!;
  return Object.freeze({
    interpolation: interpolation ?? null,
    tcb: checkedTcb,
    handles: mode,
    in: sides.in,
    out: sides.out,
    fields: Object.freeze(fields),
  });
}

/** Every key's mode, or null when no key carries one (the common case: nothing more to read). */
export function keyModes(keys: readonly KeyFields[]): KeyModes {
  let modes: (KeyMode | null)[] | null = null;
  for (let i = 0; i < keys.length; i++) {
    const mode = keyMode(i, keys[i] as KeyFields);
    if (mode === null) continue;
    modes ??= new Array<KeyMode | null>(keys.length).fill(null);
    modes[i] = mode;
  }
  return modes;
}

/** A segment's mode: the key's own, else the spline's (linear, or cubic for every other interpolation). */
export function segmentMode(modes: KeyModes, i: number, linear: boolean): KeyInterpolation {
  return modes?.[i]?.interpolation ?? (linear ? 'linear' : 'cubic');
}

/** True when some key has a weighted handle: time is then a cubic of u on its segments. */
export function hasWeights(modes: KeyModes): boolean {
  return modes !== null && modes.some((m) => m !== null && (m.in?.weight !== undefined || m.out?.weight !== undefined));
}

/** The modes after key `index` is replaced by `key` (withKey). Uniform keys carry none. */
export function replaceMode(modes: KeyModes, index: number, key: KeyFields, count: number, explicit: boolean): KeyModes {
  const mode = keyMode(index, key);
  if (mode !== null && !explicit) {
    throw new SplineError(`key ${index}: keys at uniform times carry no interpolation, tcb or handles; give explicit { t, p } keys`, index);
  }
  if (modes === null && mode === null) return null;
  const next = modes ? modes.slice() : new Array<KeyMode | null>(count).fill(null);
  next[index] = mode;
  return next.every((m) => m === null) ? null : next;
}
