import type { KeyAccess } from './catmull-rom.ts';
import type { ControlRule } from './control-rule.ts';
import type { KeyTable } from './keys.ts';
import { ONE, Rational, ZERO, rationals } from './rational.ts';
import type { SolveStep } from './solve-u.ts';
import { denseMatrix } from './tridiagonal.ts';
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
  /** Step 1 under a cycle: the wrap; steps 2–4 ran at cycle.wrapped, and p includes cycle.offset. */
  cycle?: CycleWrap<Rational>;
  /** Natural splines of up to TRACED_SYSTEM_KEYS keys: step 3's system and its solution. */
  system?: NaturalTrace;
  /** B-spline: the segment's time Bezier points, and step 2's solve of t(u) = t (empty where t is linear in u). */
  timeControls?: readonly Rational[];
  solve?: readonly SolveStep[];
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
 */
export function exactLookup(
  table: KeyTable,
  options: ResolvedOptions,
  t: Rational,
  region: Region,
  floatSegment: number | null,
  rule: ControlRule<Rational>,
  keys: KeyAccess<Rational> = exactKeys(table),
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
  let u = region === 'after' ? ONE : ZERO;
  if (region === 'inside' && table.count > 1) u = t.sub(t0).div(t1.sub(t0));

  const controls = rule.controls(segment);
  const degree = controls.length - 1;
  const weights = exactBernsteinWeights(degree, u);
  let p = ZERO;
  weights.forEach((w, k) => {
    p = p.add(w.mul(controls[k] as Rational));
  });
  const lookup: ExactLookup = { t, region, segment, t0, t1, u, controls, weights, p };
  if (rule.system && rule.slopes && table.count <= TRACED_SYSTEM_KEYS) {
    lookup.system = { matrix: denseMatrix(rationals, rule.system), rhs: rule.system.rhs, slopes: rule.slopes };
  }
  if (region !== 'inside' && options.extrapolation === 'extrapolate') {
    const slope =
      table.count === 1
        ? ZERO
        : region === 'before'
          ? (controls[1] as Rational).sub(controls[0] as Rational).mul(Rational.of(BigInt(degree))).div(t1.sub(t0))
          : (controls[degree] as Rational)
              .sub(controls[degree - 1] as Rational)
              .mul(Rational.of(BigInt(degree)))
              .div(t1.sub(t0));
    lookup.slope = slope;
    lookup.p = p.add(slope.mul(t.sub(region === 'before' ? t0 : t1)));
  }
  return lookup;
}
