import { createSpline, endsOf } from '../spline/core';
import { SchemesNotLoaded } from '../spline/parts';
import type { CreateSplineOptions, Ends, Extrapolation, Handle, Interpolation, Key, ResolvedTangentRule, Spline, Step, UniformKeys } from '../spline/core';
import type { CompareEntry } from './compare';
import { clampT, uniformTimes } from './rules';

/** The step the figure shows is the lookup's own; here too for readers of the state. */
export type { Step } from '../spline/core';

/** Optional extra panels, in the order they are shown (and serialised). */
export const VIEWS = ['derivative', 'second-derivative', 'continuity', 'slope', 'casteljau', 'arm', 'matrix'] as const;
export type View = (typeof VIEWS)[number];

/** Keys as the user gave them: explicit <t, p> pairs, or values at uniform times whose times are not stored. */
export type KeySource =
  | { readonly kind: 'explicit'; readonly keys: readonly Key[] }
  | { readonly kind: 'uniform'; readonly values: readonly number[]; readonly start: number; readonly dt: number };

export interface AppState {
  readonly keys: KeySource;
  readonly interpolation: Interpolation;
  readonly extrapolation: Extrapolation;
  /** Every rule the math has: a name, or a frozen { rule, … } with the cardinal or Kochanek-Bartels parameters. */
  readonly tangents: ResolvedTangentRule;
  /** The end condition, where the scheme has one to choose (natural, Catmull-Rom); absent: the scheme's default. */
  readonly ends?: Ends;
  readonly t: number;
  /** Which of the four lookup steps is shown. */
  readonly step: Step;
  readonly views: readonly View[];
  /** compare=: other schemes or tangent rules drawn on the same keys, with a table at t; absent: none. */
  readonly compare?: readonly CompareEntry[];
  /**
   * The slope view's key i and how many of its 7 derivation lines are shown (notes §6). Absent:
   * key 1 (or 0 for one key) and all 7 lines. Kept within the keys when keys come and go.
   */
  readonly slope?: { readonly key: number; readonly line: number };
}

/** The slope view's derivation has these many lines. */
export const SLOPE_LINES = 7;

/** The slope view's key and line for this state, defaults filled in and the key within the keys. */
export function slopeOf(state: AppState): { key: number; line: number } {
  const last = Math.max(0, keyCount(state) - 1);
  return { key: Math.min(state.slope?.key ?? 1, last), line: state.slope?.line ?? SLOPE_LINES };
}

/** The slope view at key i, its first `line` lines shown; the defaults (key 1, all lines) are stored as absent. */
export function setSlope(state: AppState, key: number, line: number): AppState {
  const last = Math.max(0, keyCount(state) - 1);
  const k = Math.min(Math.max(0, Math.round(key)), last);
  const l = Math.min(Math.max(1, Math.round(line)), SLOPE_LINES);
  if (!Number.isFinite(k) || !Number.isFinite(l)) return state;
  const { slope: _drop, ...rest } = state;
  return k === Math.min(1, last) && l === SLOPE_LINES ? rest : { ...rest, slope: { key: k, line: l } };
}

/** The lecture's worked example: linear through <0,0>, <2,2>, <5,−4>, value at t = 3 (which is 0). */
export const DEFAULT_STATE: AppState = Object.freeze({
  keys: Object.freeze({ kind: 'explicit', keys: Object.freeze([{ t: 0, p: 0 }, { t: 2, p: 2 }, { t: 5, p: -4 }]) }),
  interpolation: 'linear',
  extrapolation: 'clamp',
  tangents: 'uniform',
  t: 3,
  step: 1,
  views: Object.freeze([]),
} as AppState);

/** How many keys the state has. */
export function keyCount(state: AppState): number {
  const k = state.keys;
  return k.kind === 'explicit' ? k.keys.length : k.values.length;
}

/** Key i with its time, in O(1): a uniform key is at start + i·dt, as uniformTimes puts it. */
export function keyAt(state: AppState, i: number): Key {
  const k = state.keys;
  return k.kind === 'explicit' ? k.keys[i]! : { t: k.start + i * k.dt, p: k.values[i]! };
}

/** The first and last keys (what tRange and clampT read), without materialising the others: O(1). */
export function endKeys(state: AppState): Key[] {
  const n = keyCount(state);
  return n === 0 ? [] : [keyAt(state, 0), keyAt(state, n - 1)];
}

/** The keys with their times, materialising uniform ones at start + i·dt. */
export function keysOf(state: AppState): Key[] {
  const k = state.keys;
  if (k.kind === 'explicit') return k.keys.slice();
  const times = uniformTimes(k.values.length, k.start, k.dt);
  return k.values.map((p, i) => ({ t: times[i]!, p }));
}

/** The arguments for createSpline(keys, options). */
export function splineInput(state: AppState): { keys: Key[] | UniformKeys; options: CreateSplineOptions & Required<Omit<CreateSplineOptions, 'ends'>> } {
  const k = state.keys;
  // Natural and B-spline make their own slopes (the solve, the de Boor points). The state keeps a
  // tangent rule and the keys' own modes for when Catmull-Rom comes back (the menu is hidden
  // meanwhile); the spline is built without them.
  const shaped = state.interpolation === 'linear' || state.interpolation === 'catmull-rom';
  const tangents = shaped || state.tangents === 'time-scaled' ? state.tangents : 'uniform';
  const keys = k.kind === 'uniform' ? { values: k.values.slice(), start: k.start, dt: k.dt } : shaped ? k.keys.slice() : k.keys.map(({ t, p }) => ({ t, p }));
  return {
    keys,
    options: { interpolation: state.interpolation, extrapolation: state.extrapolation, tangents, ...(state.ends ? { ends: state.ends } : {}) },
  };
}

/** What the math says is wrong with the state's options and key modes together, in its words; null when it builds. */
export function buildProblem(state: AppState): string | null {
  try {
    splineOf(state);
    return null;
  } catch (e) {
    // Not the state's fault: the figure loads the schemes and checks again (model/schemes.ts).
    if (e instanceof SchemesNotLoaded) throw e;
    return e instanceof Error ? e.message : String(e);
  }
}

/**
 * What the math says is wrong with the state's end condition (periodic or closed ends without
 * p_n = p_0, an end condition the scheme does not take), in its own words; null when it builds.
 */
export function endsProblem(state: AppState): string | null {
  return state.ends === undefined ? null : buildProblem(state);
}

/** True when the state's ends join the last key to the first (periodic, closed): p_n = p_0 must hold. */
export const joinsEnds = (state: AppState): boolean => state.ends === 'periodic' || state.ends === 'closed';

export function splineOf(state: AppState): Spline {
  const { keys, options } = splineInput(state);
  return createSpline(keys, options);
}

const sameHandle = (a: Handle | undefined, b: Handle | undefined) => a === b || (a !== undefined && b !== undefined && a.slope === b.slope && a.weight === b.weight);

/** The same own fields (a key's t and p aside: interpolation, handles, tcb). */
function sameKeyFields(a: Key, b: Key): boolean {
  if (a === b) return true;
  return (
    a.interpolation === b.interpolation &&
    a.handles === b.handles &&
    (a.tcb === b.tcb || (a.tcb !== undefined && b.tcb !== undefined && a.tcb.every((x, k) => x === b.tcb![k]))) &&
    sameHandle(a.in, b.in) &&
    sameHandle(a.out, b.out)
  );
}

/**
 * The keys that differ between two key sources of the same shape (kind, count, uniform spacing),
 * in order; null when the shapes differ or more than `limit` keys differ. Numbers compare with
 * ===, so 0 equals -0. O(n), no allocation per key.
 */
export function differingKeys(a: KeySource, b: KeySource, limit = Infinity): number[] | null {
  const out: number[] = [];
  const differ = (i: number) => out.push(i) <= limit;
  if (a.kind === 'explicit' && b.kind === 'explicit') {
    if (a.keys.length !== b.keys.length) return null;
    for (let i = 0; i < a.keys.length; i++) {
      const x = a.keys[i]!;
      const y = b.keys[i]!;
      if (x !== y && (x.t !== y.t || x.p !== y.p || !sameKeyFields(x, y)) && !differ(i)) return null;
    }
  } else if (a.kind === 'uniform' && b.kind === 'uniform') {
    if (a.values.length !== b.values.length || a.start !== b.start || a.dt !== b.dt) return null;
    for (let i = 0; i < a.values.length; i++) if (a.values[i] !== b.values[i] && !differ(i)) return null;
  } else return null;
  return out;
}

/** The same tangent rule with the same parameters (rule objects compare by value). */
export function sameTangents(a: ResolvedTangentRule, b: ResolvedTangentRule): boolean {
  if (a === b) return true;
  if (typeof a === 'string' || typeof b === 'string') return false;
  if (a.rule === 'kochanek-bartels' && b.rule === 'kochanek-bartels') {
    return a.tension === b.tension && a.continuity === b.continuity && a.bias === b.bias;
  }
  return a.rule === b.rule && a.tension === b.tension;
}

const sameOptions = (a: AppState, b: AppState) =>
  a.interpolation === b.interpolation && a.extrapolation === b.extrapolation && sameTangents(a.tangents, b.tangents) && a.ends === b.ends;

/** The same key source object and options: the same spline, without comparing n keys (a t or step change). */
export const sameSplineInput = (a: AppState, b: AppState): boolean => a.keys === b.keys && sameOptions(a, b);

/** Past this many changed keys a redraw of everything is as cheap as a partial one. */
export const IN_PLACE_LIMIT = 8;

/**
 * The keys that moved in place from a to b (same count and options: a drag, a nudge, a typed
 * value), or null when anything else about the spline changed or more than IN_PLACE_LIMIT moved.
 */
export function keysMovedInPlace(a: AppState, b: AppState): number[] | null {
  return sameOptions(a, b) ? differingKeys(a.keys, b.keys, IN_PLACE_LIMIT) : null;
}

/** Structural equality; numbers compare with ===, so 0 equals -0. */
export function statesEqual(a: AppState, b: AppState): boolean {
  // The same key source (a t or step change): no need to compare n keys.
  const sameKeys = a.keys === b.keys || differingKeys(a.keys, b.keys, 0) !== null;
  return (
    sameKeys &&
    a.interpolation === b.interpolation &&
    a.extrapolation === b.extrapolation &&
    sameTangents(a.tangents, b.tangents) &&
    a.ends === b.ends &&
    a.t === b.t &&
    a.step === b.step &&
    a.views.length === b.views.length &&
    a.views.every((v, i) => v === b.views[i]) &&
    (a.compare ?? []).join() === (b.compare ?? []).join() &&
    slopeOf(a).key === slopeOf(b).key &&
    slopeOf(a).line === slopeOf(b).line
  );
}

/** Nearest multiple of grid, without float noise: snap(0.30000000000000004) is 0.3. */
export function snap(x: number, grid = 0.1): number {
  if (!Number.isFinite(x) || !(grid > 0) || !Number.isFinite(grid)) return x;
  const n = Math.round(x / grid);
  const inverse = 1 / grid;
  // n / 10 is the double nearest to the true n/10; n * 0.1 is not always.
  if (Number.isInteger(inverse)) return n / inverse + 0;
  const exp = /e-(\d+)$/.exec(String(grid));
  const decimals = exp ? Number(exp[1]) + (String(grid).split('e')[0]!.split('.')[1]?.length ?? 0) : (String(grid).split('.')[1]?.length ?? 0);
  return Number((n * grid).toFixed(Math.min(decimals, 100))) + 0;
}

// ---- pure updates: each returns a new state and never mutates its argument ----

/** t is clamped to the range the parser accepts, so the state stays valid. */
export function setT(state: AppState, t: number): AppState {
  if (!Number.isFinite(t)) return state;
  return { ...state, t: clampT(t, endKeys(state)) };
}

export function setStep(state: AppState, step: number): AppState {
  if (Number.isNaN(step)) return state;
  return { ...state, step: Math.min(4, Math.max(1, Math.round(step))) as Step };
}

/** The end condition; undefined (or the scheme's default) is stored as absent. */
export function setEnds(state: AppState, ends: Ends | undefined): AppState {
  const { ends: _drop, ...rest } = state;
  return ends === undefined || ends === endsOf(state.interpolation).default ? rest : { ...rest, ends };
}
/** New keys, with t pulled back into its allowed range if the keys moved away from it. */
export function withKeys(state: AppState, keys: KeySource): AppState {
  const next = { ...state, keys };
  const moved = { ...next, t: clampT(state.t, endKeys(next)) };
  // The slope view's key stays a key of the new list.
  return state.slope ? setSlope(moved, state.slope.key, state.slope.line) : moved;
}
