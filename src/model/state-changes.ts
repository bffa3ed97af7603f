import { endsOf, type Extrapolation, type Interpolation, type ResolvedTangentRule } from '../spline/core';
import type { CompareEntry } from './compare';
import { keysProblem, MAX_KEYS, MAX_TIME } from './rules';
import { parseNumber } from './number';
import { keyCount, keysOf, setStep, splineOf, VIEWS, withKeys, type AppState, type KeySource, type View } from './state';

/*
 * The state changed as a user changes it: the step stepped, a scheme, rule or view chosen; the keys
 * dragged, added, removed, typed into the table. Only the edits (intent.ts) and a key's own edits
 * (key-edits.ts) use them, so they come in those chunks, not in a figure's first load, which only
 * reads a state and sets what an address or an attribute gives (state.ts).
 */

/** Steps stop at 4 and at 1 rather than wrapping. */
export const nextStep = (state: AppState): AppState => setStep(state, state.step + 1);
export const prevStep = (state: AppState): AppState => setStep(state, state.step - 1);

/** A new scheme; an end condition the new scheme does not take is dropped (natural's 'periodic' means nothing to linear). */
export function setInterpolation(state: AppState, interpolation: Interpolation): AppState {
  const { ends, ...rest } = state;
  return ends !== undefined && endsOf(interpolation).allowed.includes(ends) ? { ...rest, ends, interpolation } : { ...rest, interpolation };
}
export const setExtrapolation = (state: AppState, extrapolation: Extrapolation): AppState => ({ ...state, extrapolation });
export const setTangents = (state: AppState, tangents: ResolvedTangentRule): AppState => ({ ...state, tangents });

export function setViews(state: AppState, views: readonly string[]): AppState {
  return { ...state, views: VIEWS.filter((v) => views.includes(v)) };
}

/** compare= set to these entries (an empty list turns comparing off). */
export function setCompare(state: AppState, entries: readonly CompareEntry[]): AppState {
  const { compare: _drop, ...rest } = state;
  return entries.length > 0 ? { ...rest, compare: [...entries] } : rest;
}

export function toggleView(state: AppState, view: View): AppState {
  const on = state.views.includes(view);
  return setViews(state, on ? state.views.filter((v) => v !== view) : [...state.views, view]);
}

/** Uniform keys given as explicit keys, so their times can be edited. */
export function toExplicit(state: AppState): AppState {
  return state.keys.kind === 'explicit' ? state : withKeys(state, { kind: 'explicit', keys: keysOf(state) });
}

/** A dragged key stays at least this far from its neighbours (or as close as it already is, if closer). */
export const MIN_GAP = 0.01;

/**
 * Move key i to <t, p>. The time is clamped so key i stays strictly between its neighbours:
 * at least MIN_GAP away from each (or no closer than it already is), and within ±MAX_TIME.
 * Uniform keys have no stored times, so only the value changes.
 * A bad index or a non-finite value leaves the state as it is.
 */
export function moveKey(state: AppState, index: number, t: number, p: number): AppState {
  const k = state.keys;
  if (!Number.isFinite(p)) return state;
  if (k.kind === 'uniform') {
    if (!(index >= 0 && index < k.values.length) || !Number.isInteger(index)) return state;
    const values = k.values.slice();
    values[index] = p + 0;
    return withKeys(state, { ...k, values });
  }
  const keys = k.keys;
  const key = keys[index];
  if (!key || !Number.isInteger(index)) return state;
  let time = key.t;
  if (Number.isFinite(t)) {
    const prev = keys[index - 1]?.t;
    const next = keys[index + 1]?.t;
    const lo = prev === undefined ? -MAX_TIME : prev + Math.min(MIN_GAP, key.t - prev);
    const hi = next === undefined ? MAX_TIME : next - Math.min(MIN_GAP, next - key.t);
    const clamped = Math.min(hi, Math.max(lo, t)) + 0;
    // Near ±1e15 adding MIN_GAP can round back onto the neighbour; then the time stays put.
    if ((prev === undefined || clamped > prev) && (next === undefined || clamped < next)) time = clamped;
  }
  const moved = keys.slice();
  // The key keeps its own mode, tcb and handles.
  moved[index] = { ...key, t: time, p: p + 0 };
  return withKeys(state, { kind: 'explicit', keys: moved });
}

/** 12 significant digits, so an inserted key reads 0.666666666667 in the URL, not 0.6666666666666666. */
const tidy = (x: number): number => Number(x.toPrecision(12)) + 0;

/**
 * Add one key where the lecturer is looking: at the midpoint of the segment that contains t,
 * with the value the spline has there (so a linear curve does not change shape).
 * If t is before the first key or at/after the last one, the key goes one interval beyond that end.
 * Uniform keys keep their spacing: the new value is appended at start + n·dt.
 * Beyond MAX_KEYS, or if no distinct time fits, the state is returned unchanged.
 */
export function addKey(state: AppState): AppState {
  const keys = keysOf(state);
  if (keys.length >= MAX_KEYS) return state;
  const spline = splineOf(state);
  const k = state.keys;
  if (k.kind === 'uniform') {
    const values = [...k.values, tidy(spline.evaluate(k.start + k.values.length * k.dt))];
    return checked(state, { ...k, values });
  }
  const n = keys.length;
  const first = keys[0]!.t;
  const last = keys[n - 1]!.t;
  let at: number;
  let where: number; // index the new key will have
  if (n === 1) {
    at = last + 1;
    where = 1;
  } else if (state.t < first) {
    at = first - (keys[1]!.t - first);
    where = 0;
  } else if (state.t >= last) {
    at = last + (last - keys[n - 2]!.t);
    where = n;
  } else {
    let i = 0;
    while (keys[i + 1]!.t <= state.t) i++;
    const a = keys[i]!.t;
    const b = keys[i + 1]!.t;
    at = tidy(a + (b - a) / 2);
    if (!(at > a && at < b)) at = a + (b - a) / 2;
    where = i + 1;
  }
  const p = tidy(spline.evaluate(at));
  const added = [...keys.slice(0, where), { t: at + 0, p }, ...keys.slice(where)];
  return checked(state, { kind: 'explicit', keys: added });
}

function checked(state: AppState, keys: KeySource): AppState {
  const next = withKeys(state, keys);
  return keysProblem(keysOf(next)) === null ? next : state;
}

/**
 * Remove key i. One key must remain (a one-key spline is a constant, which the math supports).
 * For uniform keys, removing key 0 moves the start on by dt so the other keys keep their times;
 * removing a later key shifts the keys after it one dt earlier, since their times follow from the index.
 */
export function removeKey(state: AppState, index: number): AppState {
  const k = state.keys;
  const n = keyCount(state);
  if (n <= 1 || !Number.isInteger(index) || index < 0 || index >= n) return state;
  if (k.kind === 'explicit') return withKeys(state, { kind: 'explicit', keys: k.keys.filter((_, i) => i !== index) });
  const values = k.values.filter((_, i) => i !== index);
  return checked(state, { ...k, values, start: index === 0 ? k.start + k.dt : k.start });
}

/**
 * Set one cell of the key table from text: field 't' (time) or 'p' (value) of key i.
 * Unlike moveKey nothing is clamped: a time out of order is an error the table shows.
 */
export function editKey(state: AppState, index: number, field: 't' | 'p', text: string): { state: AppState; error: string | null } {
  const keys = keysOf(state);
  if (!keys[index]) return { state, error: `there is no key ${index}` };
  const parsed = parseNumber(text);
  if (!parsed.ok) return { state, error: `key ${index}: ${field === 't' ? 'time' : 'value'} ${parsed.message}` };
  const k = state.keys;
  if (field === 'p') {
    if (k.kind === 'uniform') {
      const values = k.values.slice();
      values[index] = parsed.value;
      return { state: withKeys(state, { ...k, values }), error: null };
    }
    keys[index] = { ...keys[index]!, p: parsed.value };
    return { state: withKeys(state, { kind: 'explicit', keys }), error: null };
  }
  if (k.kind === 'uniform') return { state, error: `key ${index}: uniform key times follow from t0 and dt; change those instead` };
  keys[index] = { ...keys[index]!, t: parsed.value };
  const problem = keysProblem(keys);
  if (problem) return { state, error: problem };
  return { state: withKeys(state, { kind: 'explicit', keys }), error: null };
}
