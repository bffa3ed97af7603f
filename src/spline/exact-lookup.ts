import { type KeyAccess, catmullRomControls } from './catmull-rom.ts';
import type { KeyTable } from './keys.ts';
import { linearControls } from './linear.ts';
import { ONE, Rational, ZERO, rationals } from './rational.ts';
import type { Region, SplineOptions } from './types.ts';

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
  options: Readonly<Required<SplineOptions>>,
  time: number,
  region: Region,
  floatSegment: number | null,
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
  if (region === 'inside' && table.count > 1) u = t.sub(t0).div(t1.sub(t0));

  let controls: Rational[];
  if (table.count === 1) {
    const p = keys.p(0);
    controls = options.interpolation === 'linear' ? [p, p] : [p, p, p, p];
  } else {
    controls =
      options.interpolation === 'linear'
        ? linearControls(keys, segment)
        : catmullRomControls(rationals, keys, segment, options.tangents);
  }
  const degree = controls.length - 1;
  const weights = exactBernsteinWeights(degree, u);
  let p = ZERO;
  weights.forEach((w, k) => {
    p = p.add(w.mul(controls[k] as Rational));
  });
  const lookup: ExactLookup = { t, region, segment, t0, t1, u, controls, weights, p };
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
