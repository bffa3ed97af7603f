import type { Handle, HandleMode, Key, KeyInterpolation, Spline } from '../spline/core';
import { withField } from './key-fields';
import { keyFieldsProblem } from './key-fields-reader';
import { keyAt, keyCount, keysOf, splineOf, withKeys, type AppState } from './state';
import { toExplicit } from './state-changes';
import type { Tcb } from './tangents';

/*
 * The key table's mode and handle columns, and a key's own T, C, B: pure updates that answer
 * with what the math says is wrong (the state is then unchanged). Keys at uniform times carry no
 * modes, so they become explicit keys first.
 */

export interface Edited {
  readonly state: AppState;
  readonly problem: string | null;
}

/** Why `index` names no key of the state, or null. */
const noKey = (state: AppState, index: number): string | null =>
  Number.isInteger(index) && index >= 0 && index < keyCount(state) ? null : `there is no key ${index}`;

function replaceKey(state: AppState, index: number, change: (key: Key) => Key): Edited {
  const missing = noKey(state, index);
  if (missing) return { state, problem: missing };
  const explicit = toExplicit(state);
  const keys = keysOf(explicit);
  keys[index] = change(keys[index]!);
  const problem = keyFieldsProblem(keys);
  return problem ? { state, problem } : { state: withKeys(explicit, { kind: 'explicit', keys }), problem: null };
}

/** The segment starting at key i: held, straight, cubic, or (null) the spline's own interpolation. */
export function setKeyInterpolation(state: AppState, index: number, mode: KeyInterpolation | null): Edited {
  return replaceKey(state, index, (key) => withField(key, 'interpolation', mode ?? undefined));
}

/** Key i's slopes dp/dt as the spline has them now: [in, out] (an end key's missing side is its other one). */
function currentSlopes(state: AppState, index: number, spline: Spline = splineOf(state)): [number, number] {
  const n = spline.keys.length;
  if (n < 2) return [0, 0];
  const segment = Math.min(index, n - 2);
  const tangents = spline.lookup(spline.keys[segment]!.t).tangents;
  const own = tangents?.[index === segment ? 0 : 1];
  if (!own) {
    // A linear segment: its secant.
    const a = spline.keys[segment]!;
    const b = spline.keys[segment + 1]!;
    const s = (b.p - a.p) / (b.t - a.t);
    return [s, s];
  }
  const slopeIn = own.in?.slope ?? own.out!.slope;
  return [slopeIn, own.out?.slope ?? slopeIn];
}

/**
 * Key i's handles: 'auto' drops its slopes (the rule gives them); 'aligned' takes the slope it
 * leaves with now, on both sides; 'broken' takes both sides' slopes as they are now. So the
 * curve does not jump when the mode changes; a drag or a typed slope changes it afterwards.
 */
export function setKeyHandles(state: AppState, index: number, mode: HandleMode): Edited {
  const slopes: [number, number] = index >= 0 && index < keyCount(state) ? currentSlopes(state, index) : [0, 0];
  return replaceKey(state, index, (key) => {
    let next = withField(withField(withField(key, 'handles', mode === 'auto' ? undefined : mode), 'in', undefined), 'out', undefined);
    if (mode === 'auto') return next;
    next = withField(next, 'tcb', undefined);
    const last = index === keyCount(state) - 1;
    if (mode === 'aligned') return withField(next, last ? 'in' : 'out', { slope: last ? slopes[0] : slopes[1] });
    return withField(withField(next, 'in', { slope: slopes[0] }), 'out', { slope: slopes[1] });
  });
}

/** Key i's own Kochanek-Bartels T, C, B, or (null) the spline's rule again. */
export function setKeyTcb(state: AppState, index: number, tcb: Tcb | null): Edited {
  return replaceKey(state, index, (key) => withField(key, 'tcb', tcb ?? undefined));
}

/** A key's two handles: b2 of the segment before it ('in') and b1 of the segment after it ('out'). */
export type HandleSide = 'in' | 'out';

/** The weights a drag or a key press can give a handle: inside (0, 1), so time never runs backwards. */
export const WEIGHT_RANGE: readonly [number, number] = [0.05, 0.95];
const DEFAULT_WEIGHT = 1 / 3;

/** One side as the spline reads it now: slope dp/dt and weight (1/3 unless the key says). */
export interface SideHandle {
  readonly slope: number;
  readonly weight: number;
}

/** Key i's handles now: its mode, and each side's slope (from the rule for an auto key) and weight. */
export interface KeyHandleState {
  readonly mode: HandleMode;
  readonly in: SideHandle;
  readonly out: SideHandle;
}

/** A key's handles as the math reads them: slopes without a mode are aligned. */
export const handleModeOf = (key: Key): HandleMode => key.handles ?? (key.in || key.out ? 'aligned' : 'auto');

/** `spline` is the state's, when the caller has it built (the view's scene). */
export function keyHandleState(state: AppState, index: number, spline?: Spline): KeyHandleState {
  const key = keyAt(state, index);
  const [slopeIn, slopeOut] = currentSlopes(state, index, spline);
  return {
    mode: handleModeOf(key),
    in: { slope: slopeIn, weight: weightOf(key, 'in') },
    out: { slope: slopeOut, weight: weightOf(key, 'out') },
  };
}

/** A side's weight, from the key alone (no spline needed): 1/3 unless the key says. */
const weightOf = (key: Key, side: HandleSide): number => key[side]?.weight ?? DEFAULT_WEIGHT;

const handle = (slope: number, weight: number): { slope: number; weight?: number } =>
  weight === DEFAULT_WEIGHT ? { slope } : { slope, weight };

/**
 * Key i's `side` handle gets `slope` (dp/dt) and, if given, `weight`. The key's mode is
 * `change.mode`, else its own, with an auto key becoming aligned (a dragged handle is a choice).
 * Aligned: the other side takes the same slope (its weight stays); broken: the other side keeps
 * the slope it has now. A weight outside (0, 1) is refused in the math's words.
 */
export function setHandleSlope(
  state: AppState,
  index: number,
  side: HandleSide,
  slope: number,
  change: { readonly weight?: number; readonly mode?: 'aligned' | 'broken' } = {},
): Edited {
  const missing = noKey(state, index);
  if (missing) return { state, problem: missing };
  if (!Number.isFinite(slope)) return { state, problem: `key ${index}: ${side} slope must be a finite number (dp/dt), got ${slope}` };
  const now = keyHandleState(state, index);
  const mode = change.mode ?? (now.mode === 'auto' ? 'aligned' : now.mode);
  const other: HandleSide = side === 'in' ? 'out' : 'in';
  const mine = handle(slope, change.weight ?? now[side].weight);
  const theirs = handle(mode === 'aligned' ? slope : now[other].slope, now[other].weight);
  return replaceKey(state, index, (key) =>
    withField(withField(withField(withField(key, 'tcb', undefined), 'handles', mode), side, mine), other, theirs),
  );
}

/** The segment a key's handle lies in: [t_a, t_b], and the key's own time and value. */
function handleSegment(state: AppState, index: number, side: HandleSide): { h: number; key: Key } | null {
  const n = keyCount(state);
  const neighbour = side === 'out' ? index + 1 : index - 1;
  if (!(Number.isInteger(index) && index >= 0 && index < n) || neighbour < 0 || neighbour >= n) return null;
  const key = keyAt(state, index);
  return { h: Math.abs(keyAt(state, neighbour).t - key.t), key };
}

/** A weight kept inside WEIGHT_RANGE. */
export const clampWeight = (w: number): number => Math.min(WEIGHT_RANGE[1], Math.max(WEIGHT_RANGE[0], w));

/**
 * A handle dragged to the point (t, p): its square goes under the pointer. Without `weighted` the
 * handle keeps its time (its weight) and the pointer's value sets the slope, slope = (p − p_i)/(w·h)
 * for key i's out handle, (p_i − p)/(w·h) for its in handle; with `weighted` (Alt) the pointer's
 * time sets the weight too, w = (t − t_i)/h (out) or (t_i − t)/h (in), kept inside WEIGHT_RANGE,
 * and then slope = (p − p_i)/(t − t_i) exactly where the weight was not clamped.
 */
export function handleAtPoint(
  state: AppState,
  index: number,
  side: HandleSide,
  t: number,
  p: number,
  weighted: boolean,
): { slope: number; weight: number } | null {
  const at = handleSegment(state, index, side);
  if (!at || !(at.h > 0)) return null;
  const { h, key } = at;
  const sign = side === 'out' ? 1 : -1;
  // Only the weight is read here: a drag move need not build the spline for the slopes.
  const weight = weighted ? clampWeight((sign * (t - key.t)) / h) : weightOf(key, side);
  return { slope: (sign * (p - key.p)) / (weight * h), weight };
}

/** Break an aligned (or auto) key's handles, or align a broken key's to the slope it leaves with (the last key: arrives with). */
export function toggleBroken(state: AppState, index: number): Edited {
  const missing = noKey(state, index);
  if (missing) return { state, problem: missing };
  const now = keyHandleState(state, index);
  const side: HandleSide = index === keyCount(state) - 1 ? 'in' : 'out';
  return setHandleSlope(state, index, side, now[side].slope, { mode: now.mode === 'broken' ? 'aligned' : 'broken' });
}

/** Key i's two handles as typed (a missing weight is the default third); an auto key becomes aligned. */
export function setHandles(state: AppState, index: number, sides: { readonly in: Handle; readonly out: Handle }): Edited {
  const missing = noKey(state, index);
  if (missing) return { state, problem: missing };
  const mode = handleModeOf(keyAt(state, index));
  return replaceKey(state, index, (key) =>
    withField(withField(withField(withField(key, 'tcb', undefined), 'handles', mode === 'auto' ? 'aligned' : mode), 'in', sides.in), 'out', sides.out),
  );
}
