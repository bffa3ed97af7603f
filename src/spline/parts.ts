import type { createBSpline } from './b-spline-spline.ts';
import type { continuityReport } from './continuity.ts';
import type { cycleSeams, cycledDerivative, cycledLookup, exactCycle, floatCycle } from './cycle-lookup.ts';
import { isCycle } from './cycles.ts';
import type { handleTimes, timeDerivatives } from './handles.ts';
import type { keyModes, replaceMode } from './key-mode-check.ts';
import { hasOwnFields } from './key-modes.ts';
import type { kochanekBartelsTangents } from './kochanek-bartels.ts';
import type { fillNaturalSegments } from './natural-fill.ts';
import type { naturalRule } from './natural-rule.ts';
import type { ruleTangents } from './rule-tangents.ts';
import type { solveU, solveUValue } from './solve-u.ts';
import type { Spline } from './spline.ts';
import type { denseMatrix } from './tridiagonal.ts';
import type { Key, ResolvedOptions, SplineOptions, UniformKeys } from './types.ts';

/*
 * The math beyond the lecture's schemes and rules (linear and Catmull-Rom with its two tangents,
 * clamp and extrapolate): the natural spline's solve, the B-spline, the other tangent rules, the
 * keys' own fields (interpolation, tcb, handles, their weights' solve), the cycles, and the joins'
 * continuity report (spline.continuity(), which only the why views and compare read, and they load
 * with the schemes). The library's entry (index.ts) registers them on import; the figure imports
 * core.ts, which does not, and loads schemes.ts when a state first asks for one of them, so a first
 * visit to the worked example does not download them.
 */
export interface Schemes {
  readonly createBSpline: typeof createBSpline;
  /** A B-spline segment's Bezier points in time: the de Boor conversion of the keys' times. */
  readonly bSplineTimes: (spline: Spline, segment: number) => number[];
  /** Step 3's rule of interpolation 'natural', over at least two keys, and its table and system. */
  readonly naturalRule: typeof naturalRule;
  readonly fillNaturalSegments: typeof fillNaturalSegments;
  readonly denseMatrix: typeof denseMatrix;
  /** Key j's [in, out] tangents under a rule beyond the lecture's two, in their unit; a key's own tcb. */
  readonly ruleTangents: typeof ruleTangents;
  readonly kochanekBartelsTangents: typeof kochanekBartelsTangents;
  /** The keys' own fields checked: every key's, and one key's replaced (withKey). */
  readonly keyModes: typeof keyModes;
  readonly replaceMode: typeof replaceMode;
  /** Weighted handles: time a cubic of u, and step 2 its solve. */
  readonly handleTimes: typeof handleTimes;
  readonly timeDerivatives: typeof timeDerivatives;
  readonly solveU: typeof solveU;
  readonly solveUValue: typeof solveUValue;
  readonly floatCycle: typeof floatCycle;
  readonly exactCycle: typeof exactCycle;
  readonly cycleSeams: typeof cycleSeams;
  readonly cycledLookup: typeof cycledLookup;
  readonly cycledDerivative: typeof cycledDerivative;
  /** spline.continuity()'s joins, from each segment's polynomial. */
  readonly continuityReport: typeof continuityReport;
}

/**
 * Thrown by core.ts's createSpline for a spline that needs the schemes before they are registered.
 * Not a SplineError: nothing is wrong with the input, the code for it is still to come.
 */
export class SchemesNotLoaded extends Error {
  constructor(what: string) {
    super(`${what} needs the math's schemes, which are not loaded yet`);
    this.name = 'SchemesNotLoaded';
  }
}

let registered: Schemes | null = null;

export function registerSchemes(schemes: Schemes): void {
  registered = schemes;
}

export const schemesLoaded = (): boolean => registered !== null;

/** What in a spline needs the schemes: the option, or its keys, and words for a message. */
export interface SchemesNeed {
  readonly on: 'interpolation' | 'extrapolation' | 'tangents' | 'keys';
  readonly words: string;
}

/** What in these options or keys needs the schemes, or null for the lecture's own. */
export function schemesNeed(options: SplineOptions, keys?: readonly Key[] | UniformKeys): SchemesNeed | null {
  const { interpolation, extrapolation, tangents = 'uniform' } = options;
  if (interpolation === 'natural' || interpolation === 'b-spline') return { on: 'interpolation', words: `interpolation '${interpolation}'` };
  if (extrapolation !== undefined && isCycle(extrapolation)) return { on: 'extrapolation', words: `extrapolation '${extrapolation}'` };
  const rule = typeof tangents === 'string' ? tangents : tangents.rule;
  if (rule !== 'uniform' && rule !== 'time-scaled') return { on: 'tangents', words: `tangents '${rule}'` };
  const own = Array.isArray(keys) ? (keys as readonly Key[]).findIndex(hasOwnFields) : -1;
  if (own >= 0) return { on: 'keys', words: `key ${own}'s own fields` };
  return null;
}

/** The schemes, or SchemesNotLoaded when options or keys need them and they are not registered. */
export function requireSchemes(options: ResolvedOptions, keys: readonly Key[] | UniformKeys): void {
  if (registered !== null) return;
  const need = schemesNeed(options, keys);
  if (need !== null) throw new SchemesNotLoaded(need.words);
}

/** The registered schemes: for code that runs only on a spline requireSchemes let through. */
export function schemes(): Schemes {
  if (registered === null) throw new SchemesNotLoaded('this spline');
  return registered;
}
