import { createSpline, optionValues, type ExactLookup, type Lookup, type Spline, type SplineOptions } from '../spline/core';
import { SchemesNotLoaded } from '../spline/parts';
import { compareSpline, type CompareEntry } from './compare';
import { keyAt, keysMovedInPlace, sameSplineInput, splineOf, type AppState } from './state';

/**
 * Everything the figure draws from, for one state: the spline, its lookup at t (in floats and,
 * where the inputs allow, exact), and what the why-views set beside it: the same keys linear
 * and Catmull-Rom, the lecture's Catmull-Rom, the other out-of-range rule, the compared schemes.
 * Views read these; none builds a spline of its own.
 */
export interface Scene {
  readonly state: AppState;
  readonly spline: Spline;
  /**
   * The keys that moved in place since the previous scene's spline (a drag or a nudge: same
   * count and options), or null when the spline changed otherwise or was built afresh.
   */
  readonly moved: readonly number[] | null;
  readonly lookup: Lookup;
  /** The exact lookup; null when the inputs have no exact form the math module accepts. */
  readonly exact: ExactLookup | null;
  /** What the why-views set beside the spline, each made the first time it is read. */
  readonly compare: Comparisons;
}

/** The spline's companions in the why-views, each built on first read (a getter) and then kept. */
export interface Comparisons {
  /** The keys with linear segments (C0), the figure's rule outside them. */
  readonly linear: Spline;
  /** The keys as Catmull-Rom with the figure's tangents and rule outside them. */
  readonly catmullRom: Spline;
  /** The lecture's Catmull-Rom: its uniform tangents, the figure's rule outside the keys. */
  readonly lecture: Spline;
  /**
   * The figure's cubic, for the slope view and the continuity gallery: the figure's spline, or
   * where its segments are linear, catmullRom (the lecture's own by default: the cubic the notes derive).
   */
  readonly cubic: Spline;
  /** The same spline under the other out-of-range rule: what clamp gives where the figure extrapolates, and back. */
  readonly otherRule: Spline;
  /** compare=: each entry's spline on the same keys, the figure's rule outside them (entries the math refuses are left out). */
  readonly schemes: readonly { readonly entry: CompareEntry; readonly spline: Spline }[];
}

/** A drag moves a key or two: past this many, recomputing every segment is as cheap. */
const WITH_KEY_LIMIT = 2;

/**
 * The state each spline was built for. A scene whose keys the math rejected holds an older
 * spline; the next scene must compare its keys with that spline's state, not the rejected one.
 */
const builtFor = new WeakMap<Spline, AppState>();

/** Comparison splines, built on first use and kept per spline: most figures show no why-view. */
const comparisons = new WeakMap<Spline, Map<string, Spline>>();

function variant(spline: Spline, options: Required<SplineOptions>): Spline {
  const o = spline.options;
  if (o.interpolation === options.interpolation && o.extrapolation === options.extrapolation &&
      (o.tangents === options.tangents || options.interpolation === 'linear')) return spline;
  let cache = comparisons.get(spline);
  if (!cache) comparisons.set(spline, (cache = new Map()));
  const id = `${options.interpolation} ${options.extrapolation} ${JSON.stringify(options.tangents)}`;
  let made = cache.get(id);
  if (!made) cache.set(id, (made = createSpline(spline.keys, options)));
  return made;
}

/** An entry's spline, made once per figure spline; null when the math refuses it (a one-key periodic, say). */
function compared(spline: Spline, entry: CompareEntry): Spline | null {
  let cache = comparisons.get(spline);
  if (!cache) comparisons.set(spline, (cache = new Map()));
  const id = `compare ${entry}`;
  if (!cache.has(id)) {
    try {
      cache.set(id, compareSpline(entry, spline.keys, spline.options.extrapolation));
    } catch {
      return null;
    }
  }
  return cache.get(id) ?? null;
}

function lookupAt(spline: Spline, t: number): { lookup: Lookup; exact: ExactLookup | null } {
  const lookup = spline.lookup(t);
  let exact: ExactLookup | null = null;
  try {
    exact = spline.lookupExact(t);
  } catch {
    exact = null;
  }
  return { lookup, exact };
}

/**
 * The scene for `state`. Given the previous scene, its spline is kept when the keys and options
 * are the same (a t or step change), and when a key or two moved in place only their segments
 * are recomputed (Spline.withKey). Keys the math rejects keep the previous spline: the last good
 * curve stays drawn.
 */
export function buildScene(state: AppState, previous: Scene | null = null): Scene {
  let spline: Spline;
  let moved: readonly number[] | null = null;
  const before = previous ? (builtFor.get(previous.spline) ?? previous.state) : null;
  if (previous && before && sameSplineInput(before, state)) {
    spline = previous.spline;
  } else {
    const inPlace = before ? keysMovedInPlace(before, state) : null;
    try {
      spline = previous && inPlace && inPlace.length <= WITH_KEY_LIMIT
        ? inPlace.reduce((s, i) => s.withKey(i, keyAt(state, i)), previous.spline)
        : splineOf(state);
      builtFor.set(spline, state);
      moved = inPlace;
    } catch (e) {
      // Schemes still to load are not bad keys: the figure loads them and builds this state again.
      if (!previous || e instanceof SchemesNotLoaded) throw e;
      spline = previous.spline;
    }
  }
  const { lookup, exact } = lookupAt(spline, state.t);
  const { extrapolation, tangents } = spline.options;
  return {
    state,
    spline,
    moved,
    lookup,
    exact,
    compare: {
      get linear() {
        return variant(spline, { interpolation: 'linear', extrapolation, tangents });
      },
      get catmullRom() {
        return variant(spline, { interpolation: 'catmull-rom', extrapolation, tangents });
      },
      get lecture() {
        return variant(spline, { interpolation: 'catmull-rom', extrapolation, tangents: 'uniform' });
      },
      get otherRule() {
        const other = optionValues('extrapolation').find((v) => v !== extrapolation)!;
        return variant(spline, { interpolation: spline.options.interpolation, extrapolation: other, tangents });
      },
      get schemes() {
        return (state.compare ?? []).flatMap((entry) => {
          const made = compared(spline, entry);
          return made ? [{ entry, spline: made }] : [];
        });
      },
      get cubic() {
        return spline.options.interpolation === 'linear' ? this.catmullRom : spline;
      },
    },
  };
}
