import type { KeyAccess } from './catmull-rom.ts';
import type { KeyInterpolation, KeyModes } from './key-modes.ts';
import type { KeyTangents } from './key-tangents.ts';
import type { KeyTable } from './keys.ts';
import type { ResolvedOptions } from './options.ts';
import { ONE, Rational, ZERO, rationals } from './rational.ts';
import { segmentBezier } from './segment-bezier.ts';
import type { SolveStep, SolvedU } from './solve-u.ts';
import type { Region } from './types.ts';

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
  /** Step 3 of a weighted segment: time's control points, exact. */
  times?: readonly Rational[];
  /**
   * True for a weighted segment: u solves a cubic and is irrational in general, so u is the float
   * solve's (read as the decimal it prints as) and p follows from it exactly; everything else is exact.
   */
  uFromSolve?: boolean;
  /** That solve's iterations (floats), as the float lookup records them. */
  solve?: readonly SolveStep[];
}

function exactKeys(table: KeyTable): KeyAccess<Rational> {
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

/**
 * `floatSegment` is step 1 as the float path found it, for explicit times: reading doubles as
 * their shortest decimals keeps their order, so it is the exact answer too. Uniform times are
 * found exactly here, since t0 + i·dt in floats can miss the decimal key time by an ulp.
 */
export function exactLookup(
  table: KeyTable,
  options: Readonly<ResolvedOptions>,
  time: number,
  region: Region,
  floatSegment: number | null,
  modes: KeyModes = null,
  solved: SolvedU | null = null,
): ExactLookup {
  const keys = exactKeys(table);
  const t = Rational.from(time);
  const lastSegment = Math.max(0, table.count - 2);
  let segment = 0;
  if (region === 'after') segment = lastSegment;
  else if (region === 'inside' && table.count > 1) {
    if (floatSegment !== null) segment = floatSegment;
    else {
      const q = t.sub(keys.t(0)).div(Rational.from(table.dt)).floor();
      segment = Math.min(Number(q), lastSegment);
    }
  }
  const t0 = keys.t(segment);
  const t1 = keys.t(Math.min(segment + 1, table.count - 1));
  let u = region === 'after' ? ONE : ZERO;
  if (region === 'inside' && table.count > 1) u = solved !== null ? Rational.from(solved.u) : t.sub(t0).div(t1.sub(t0));

  const step3 = segmentBezier(rationals, keys, modes, options.tangents, options.interpolation === 'linear', segment);
  const controls = step3.controls;
  const degree = controls.length - 1;
  const weights = exactBernsteinWeights(degree, u);
  let p = ZERO;
  weights.forEach((w, k) => {
    p = p.add(w.mul(controls[k] as Rational));
  });
  const lookup: ExactLookup = { t, region, segment, t0, t1, u, controls, weights, p, mode: step3.mode };
  if (step3.tangents) lookup.tangents = step3.tangents;
  if (step3.times) lookup.times = step3.times;
  if (solved !== null) {
    lookup.uFromSolve = true;
    lookup.solve = solved.steps;
  }
  if (region !== 'inside' && options.extrapolation === 'extrapolate') {
    // dt/du at the end: the duration, or 3(a1 − a0) (3(a3 − a2)) when time is a cubic of u.
    const times = step3.times;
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
