import type { KeyAccess } from './catmull-rom.ts';
import type { ControlRule } from './control-rule.ts';
import type { KeyInterpolation } from './key-modes.ts';
import type { KeyTangents } from './key-tangents.ts';
import type { KeyTable } from './keys.ts';
import { schemes } from './parts.ts';
import { ONE, Rational, ZERO, rationals } from './rational.ts';
import type { SolveStep, SolvedU } from './solve-u.ts';
import type { CycleWrap, Region, ResolvedOptions } from './types.ts';

/** The four-step lookup in exact fractions: what the lecture writes on the board. */
export interface ExactLookup {
  t: Rational;
  region: Region;
  segment: number;
  t0: Rational;
  t1: Rational;
  u: Rational;
  controls: readonly Rational[];
  weights: readonly Rational[];
  p: Rational;
  slope?: Rational;
  /** Which interpolation filled in this segment: its first key's own mode, or the spline's. */
  mode: KeyInterpolation;
  /** Step 3 of a cubic segment: the rule and keys i and i + 1's d⁻/d⁺, exact. */
  tangents?: readonly [KeyTangents<Rational>, KeyTangents<Rational>];
  /**
   * Where time is a cubic of u: time's control points, exact (a weighted segment's [t_i, a1, a2, t_{i+1}],
   * a B-spline segment's time Bezier points).
   */
  timeControls?: readonly Rational[];
  /**
   * True for a weighted segment: u solves a cubic and is irrational in general, so u is the float
   * solve's (read as the decimal it prints as) and p follows from it exactly; everything else is exact.
   */
  uFromSolve?: boolean;
  /** That solve's iterations (floats), as the float lookup records them (a B-spline's: empty where t is linear in u). */
  solve?: readonly SolveStep[];
  /** Step 1 under a cycle: the wrap; steps 2–4 ran at cycle.wrapped, and p includes cycle.offset. */
  cycle?: CycleWrap<Rational>;
  /** Natural splines of up to TRACED_SYSTEM_KEYS keys: step 3's system and its solution. */
  system?: NaturalTrace;
}

export function exactKeys(table: KeyTable): KeyAccess<Rational> {
  const start = Rational.from(table.start);
  const dt = table.times ? ZERO : Rational.from(table.dt);
  return {
    count: table.count,
    p: (i) => Rational.from(table.values[i] as number),
    t: (i) => (table.times ? Rational.from(table.times[i] as number) : start.add(dt.mul(Rational.of(BigInt(i))))),
  };
}

function binomial(n: number, k: number): bigint {
  let c = 1n;
  for (let j = 1; j <= k; j++) c = (c * BigInt(n - j + 1)) / BigInt(j);
  return c;
}

export function exactBernsteinWeights(degree: number, u: Rational): Rational[] {
  const s = ONE.sub(u);
  const weights: Rational[] = [];
  for (let k = 0; k <= degree; k++) {
    let w = Rational.of(binomial(degree, k));
    for (let j = 0; j < k; j++) w = w.mul(u);
    for (let j = k; j < degree; j++) w = w.mul(s);
    weights.push(w);
  }
  return weights;
}

/** A natural spline's step 3 as the board shows it (n ≤ 8 keys): the system, then its solution. */
export interface NaturalTrace {
  /** The matrix row by row; with periodic ends over m_0 … m_{n−1}. */
  matrix: readonly (readonly Rational[])[];
  rhs: readonly Rational[];
  /** The solved slopes m_0 … m_n, dp/dt at each key; b1 and b2 follow from them (the controls). */
  slopes: readonly Rational[];
}

/** The most keys for which the exact lookup writes out a natural spline's system. */
export const TRACED_SYSTEM_KEYS = 8;

/** The segment i with t_i ≤ t < t_{i+1} (the last one at t_n), by bisection in exact times. */
function exactSegment(keys: KeyAccess<Rational>, t: Rational): number {
  let lo = 0;
  let hi = keys.count - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (keys.t(mid).compare(t) <= 0) lo = mid;
    else hi = mid;
  }
  return lo;
}

/**
 * `floatSegment` is step 1 as the float path found it, for explicit times: reading doubles as
 * their shortest decimals keeps their order, so it is the exact answer too. Uniform times are
 * found exactly here, since t0 + i·dt in floats can miss the decimal key time by an ulp; so are
 * times with no float answer (null), as a cycle's wrapped time. `rule` is step 3 in rationals.
 * `solveAt` solves t(u) = t in floats where segment i's time is a cubic of u (weighted handles),
 * else gives null.
 */
export function exactLookup(
  table: KeyTable,
  options: ResolvedOptions,
  t: Rational,
  region: Region,
  floatSegment: number | null,
  rule: ControlRule<Rational>,
  keys: KeyAccess<Rational> = exactKeys(table),
  solveAt: (segment: number, t: Rational) => SolvedU | null = () => null,
): ExactLookup {
  const lastSegment = Math.max(0, table.count - 2);
  let segment = 0;
  if (region === 'after') segment = lastSegment;
  else if (region === 'inside' && table.count > 1) {
    if (floatSegment !== null) segment = floatSegment;
    else if (table.times) segment = Math.min(exactSegment(keys, t), lastSegment);
    else {
      const q = t.sub(keys.t(0)).div(Rational.from(table.dt)).floor();
      segment = Math.min(Number(q), lastSegment);
    }
  }
  const t0 = keys.t(segment);
  const t1 = keys.t(Math.min(segment + 1, table.count - 1));
  const solved = region === 'inside' && table.count > 1 ? solveAt(segment, t) : null;
  let u = region === 'after' ? ONE : ZERO;
  if (region === 'inside' && table.count > 1) u = solved !== null ? Rational.from(solved.u) : t.sub(t0).div(t1.sub(t0));

  const step3 = rule.step3(segment);
  const controls = step3.controls;
  const degree = controls.length - 1;
  const weights = exactBernsteinWeights(degree, u);
  let p = ZERO;
  weights.forEach((w, k) => {
    p = p.add(w.mul(controls[k] as Rational));
  });
  const lookup: ExactLookup = { t, region, segment, t0, t1, u, controls, weights, p, mode: step3.mode };
  if (step3.tangents) lookup.tangents = step3.tangents;
  if (step3.timeControls) lookup.timeControls = step3.timeControls;
  if (solved !== null) {
    lookup.uFromSolve = true;
    lookup.solve = solved.steps;
  }
  if (rule.system && rule.slopes && table.count <= TRACED_SYSTEM_KEYS) {
    lookup.system = { matrix: schemes().denseMatrix(rationals, rule.system), rhs: rule.system.rhs, slopes: rule.slopes };
  }
  if (region !== 'inside' && options.extrapolation === 'extrapolate') {
    // dt/du at the end: the duration, or 3(a1 − a0) (3(a3 − a2)) when time is a cubic of u.
    const times = step3.timeControls;
    const run = (a: number, b: number): Rational => (times ? (times[b] as Rational).sub(times[a] as Rational).mul(Rational.of(3n)) : t1.sub(t0));
    const slope =
      table.count === 1 || degree === 0
        ? ZERO
        : region === 'before'
          ? (controls[1] as Rational).sub(controls[0] as Rational).mul(Rational.of(BigInt(degree))).div(run(0, 1))
          : (controls[degree] as Rational)
              .sub(controls[degree - 1] as Rational)
              .mul(Rational.of(BigInt(degree)))
              .div(run(2, 3));
    lookup.slope = slope;
    lookup.p = p.add(slope.mul(t.sub(region === 'before' ? t0 : t1)));
  }
  return lookup;
}
