import type { HandleMode, Key, KeyInterpolation } from '../spline';
import { keyFieldsProblem, withField } from './key-fields';
import { keyCount, keysOf, splineOf, toExplicit, withKeys, type AppState } from './state';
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

function replaceKey(state: AppState, index: number, change: (key: Key) => Key): Edited {
  if (!(Number.isInteger(index) && index >= 0 && index < keyCount(state))) return { state, problem: `there is no key ${index}` };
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
function currentSlopes(state: AppState, index: number): [number, number] {
  const spline = splineOf(state);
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
