import { Rational, type Key } from '../../src/spline/index.ts';

/**
 * The lecture's worked example (notes §4), linear, t = 3: t lies in segment 1, [t₁, t₂] = [2, 5];
 * u = (3 − 2)/(5 − 2) = 1/3; the control points are p₁ = 2, p₂ = −4; p = 2·(2/3) + (−4)·(1/3) = 0.
 * Key 0 is illegible in the notes; ⟨0, 0⟩ is the product's choice.
 */
export const WORKED_KEYS: readonly Key[] = [
  { t: 0, p: 0 },
  { t: 2, p: 2 },
  { t: 5, p: -4 },
];

/** The worked example as the demo's URL parameters, which are also the element's attributes. */
export const WORKED_PARAMS: Readonly<Record<'keys' | 'interpolation' | 't', string>> = {
  keys: WORKED_KEYS.map((k) => `${k.t}:${k.p}`).join(','),
  interpolation: 'linear',
  t: '3',
};

/** The same as a query, written readably: keys=0:0,2:2,5:-4&interpolation=linear&t=3. */
export const WORKED_QUERY = Object.entries(WORKED_PARAMS).map(([name, value]) => `${name}=${value}`).join('&');

/** An exact fraction, written as the lecture writes it: q('1/3'), q('-4'), or q(1, 3). */
export function q(fraction: string | number, denominator = 1): Rational {
  if (typeof fraction === 'number') return Rational.of(BigInt(fraction), BigInt(denominator));
  const [num, den = '1'] = fraction.split('/');
  return Rational.of(BigInt(num!), BigInt(den));
}
