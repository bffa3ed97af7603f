import type { Arithmetic } from './arithmetic.ts';
import type { KeyAccess } from './catmull-rom.ts';
import type { CycledCurve } from './cycle-lookup.ts';
import type { ContinuityJoin } from './continuity.ts';
import type { ControlRule } from './control-rule.ts';
import { type CycleSpan, isCycle } from './cycles.ts';
import type { TangentUnit } from './handle-offset.ts';
import { type KeyFields, type KeyModes, hasOwnFields } from './key-modes.ts';
import type { KeyTable } from './keys.ts';
import type { SolvedU } from './solve-u.ts';
import type { Rational } from './rational.ts';
import type { SegmentTable } from './segments.ts';
import type { Spline } from './spline.ts';
import type { ResolvedTangentRule } from './tangent-rules.ts';
import type { Tridiagonal } from './tridiagonal.ts';
import type { Cycle, CycleWrap, Ends, Key, Lookup, Region, ResolvedOptions, Side, SplineOptions, UniformKeys } from './types.ts';

/*
 * The math beyond the lecture's schemes and rules (linear and Catmull-Rom with its two tangents,
 * clamp and extrapolate): the natural spline's solve, the B-spline, the other tangent rules, the
 * keys' own fields (interpolation, tcb, handles, their weights' solve) and the cycles. The library's entry (index.ts) registers them on import; the figure imports
 * core.ts, which does not, and loads schemes.ts when a state first asks for one of them, so a first
 * visit to the worked example does not download them.
 */
export interface Schemes {
  readonly createBSpline: (table: KeyTable, options: ResolvedOptions) => Spline;
  /** A B-spline segment's Bezier points in time: the de Boor conversion of the keys' times. */
  readonly bSplineTimes: (spline: Spline, segment: number) => number[];
  /** Step 3's rule of interpolation 'natural', over at least two keys. */
  readonly naturalRule: <T>(A: Arithmetic<T>, keys: KeyAccess<T>, ends: Ends) => ControlRule<T>;
  readonly fillNaturalSegments: (into: SegmentTable, table: KeyTable, slopes: Float64Array, first: number, last: number) => void;
  readonly denseMatrix: <T>(A: Arithmetic<T>, system: Tridiagonal<T>) => T[][];
  /** Key j's [in, out] tangents under a rule beyond the lecture's two, in their unit. */
  readonly ruleTangents: <T>(A: Arithmetic<T>, keys: KeyAccess<T>, rule: ResolvedTangentRule, j: number) => [T, T, TangentUnit];
  readonly kochanekBartelsTangents: <T>(A: Arithmetic<T>, keys: KeyAccess<T>, j: number, tcb: readonly [T, T, T]) => [T, T];
  /** The keys' own fields checked (key-mode-check.ts): every key's, and one key's replaced (withKey). */
  readonly keyModes: (keys: readonly KeyFields[]) => KeyModes;
  readonly replaceMode: (modes: KeyModes, index: number, key: KeyFields, count: number, explicit: boolean) => KeyModes;
  /** Weighted handles (handles.ts, solve-u.ts): time a cubic of u, and step 2 its solve. */
  readonly handleTimes: <T>(A: Arithmetic<T>, t0: T, t1: T, out: T | null, into: T | null) => [T, T, T, T];
  readonly timeDerivatives: (a: ArrayLike<number>, u: number) => [number, number];
  readonly solveU: (times: readonly [number, number, number, number], t: number) => SolvedU;
  readonly solveUValue: (a0: number, a1: number, a2: number, a3: number, t: number) => number;
  readonly floatCycle: (rule: Cycle, t: number, span: CycleSpan<number>, side?: Side) => CycleWrap<number>;
  readonly exactCycle: (rule: Cycle, t: Rational, keys: KeyAccess<Rational>) => CycleWrap<Rational>;
  readonly cycleSeams: (curve: CycledCurve, span: CycleSpan<number>, rule: Cycle, lastKey: number) => ContinuityJoin[];
  readonly cycledLookup: (rule: Cycle, t: number, region: Region, span: CycleSpan<number>, lookupAt: (t: number) => Lookup) => Lookup;
  readonly cycledDerivative: (
    rule: Cycle,
    order: 1 | 2,
    t: number,
    span: CycleSpan<number>,
    side: Side | undefined,
    inside: (order: 1 | 2, t: number, side: Side | undefined) => number,
  ) => number;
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

/** What in these options or keys needs the schemes (words for a message), or null for the lecture's own. */
export function schemesNeed(options: SplineOptions, keys?: readonly Key[] | UniformKeys): string | null {
  const { interpolation, extrapolation, tangents = 'uniform' } = options;
  if (interpolation === 'natural' || interpolation === 'b-spline') return `interpolation '${interpolation}'`;
  if (extrapolation !== undefined && isCycle(extrapolation)) return `extrapolation '${extrapolation}'`;
  const rule = typeof tangents === 'string' ? tangents : tangents.rule;
  if (rule !== 'uniform' && rule !== 'time-scaled') return `tangents '${rule}'`;
  const own = Array.isArray(keys) ? (keys as readonly Key[]).findIndex(hasOwnFields) : -1;
  if (own >= 0) return `key ${own}'s own fields`;
  return null;
}

/** The schemes, or SchemesNotLoaded when options or keys need them and they are not registered. */
export function requireSchemes(options: ResolvedOptions, keys: readonly Key[] | UniformKeys): void {
  if (registered !== null) return;
  const need = schemesNeed(options, keys);
  if (need !== null) throw new SchemesNotLoaded(need);
}

/** The registered schemes: for code that runs only on a spline requireSchemes let through. */
export function schemes(): Schemes {
  if (registered === null) throw new SchemesNotLoaded('this spline');
  return registered;
}
