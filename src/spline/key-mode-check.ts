import { SplineError, shown } from './errors.ts';
import { type Handle, type HandleMode, type KeyFields, type KeyInterpolation, type KeyMode, type KeyModes, hasOwnFields } from './key-modes.ts';
import { shapeParameter } from './tangent-rules.ts';

/*
 * A key's own fields checked (key-modes.ts says what they mean). Among the schemes (parts.ts): the
 * figure's first view, the worked example, has keys with a time and a value only.
 */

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
  if (!hasOwnFields(key)) return null;
  const { interpolation, tcb, handles } = key;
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
