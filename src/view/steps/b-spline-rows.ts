import { Rational } from '../../spline/core';
import { formatText, mathNumber as N, spokenNumber as say, type Num } from '../format';
import { math, mfrac, mn, mrow, paren, sub } from '../mathml';
import type { PlotModel } from '../model';
import { subscript } from '../plot/step-layers';
import type { VChild } from '../vnode';
import { dot, type Row, type StepContent } from './content';

/*
 * Step 3 of a B-spline: the segment's four de Boor points P_a … P_d (keys, the end keys repeated)
 * become its Bezier points, in t and in p alike:
 *   b0 = (P_a + 4P_b + P_c)/6, b1 = (2P_b + P_c)/3, b2 = (P_b + 2P_c)/3, b3 = (P_b + 4P_c + P_d)/6.
 * b0 and b3 are not keys: the curve passes near the inner keys, not through them.
 */

/** Step 3 of a B-spline segment: the de Boor → Bezier conversion with the numbers, in p and in t. */
export function bSplineStep(model: PlotModel, c: readonly Num[], result: VChild[]): StepContent | null {
  const { lookup, exact, spline } = model;
  const indices = lookup.deBoor;
  if (!indices || c.length !== 4) return null;
  const [a, b, d0, d] = indices as [number, number, number, number];
  const keys = spline.keys;
  const p = (k: number): Num => (exact ? Rational.from(keys[k]!.p) : keys[k]!.p);
  const P = (k: number) => sub('p', k);
  const six = mn('6');
  const three = mn('3');
  const four = mn('4');
  const two = mn('2');
  const rows: Row[] = [
    [`de Boor points: keys ${a}, ${b}, ${d0}, ${d}${a === b || d0 === d ? ' (an end key repeated, so the curve starts or ends on it)' : ''}`],
    // Each in pieces that wrap on a narrow card: the rule, the numbers, the value.
    [math([sub('b', 0), '=', mfrac(mrow(P(a), '+', four, P(b), '+', P(d0)), six)]), math(['=', mfrac(mrow(N(p(a), true), '+', four, dot, N(p(b), true), '+', N(p(d0), true)), six)]), math(['=', N(c[0]!)])],
    [math([sub('b', 1), '=', mfrac(mrow(two, P(b), '+', P(d0)), three)]), math(['=', mfrac(mrow(two, dot, N(p(b), true), '+', N(p(d0), true)), three)]), math(['=', N(c[1]!)])],
    [math([sub('b', 2), '=', mfrac(mrow(P(b), '+', two, P(d0)), three)]), math(['=', mfrac(mrow(N(p(b), true), '+', two, dot, N(p(d0), true)), three)]), math(['=', N(c[2]!)])],
    [math([sub('b', 3), '=', mfrac(mrow(P(b), '+', four, P(d0), '+', P(d)), six)]), math(['=', mfrac(mrow(N(p(b), true), '+', four, dot, N(p(d0), true), '+', N(p(d), true)), six)]), math(['=', N(c[3]!)])],
  ];
  const times = exact?.timeControls ?? lookup.timeControls;
  if (times) {
    rows.push([
      'the same rule on the keys’ times puts them at ',
      math([paren(...times.flatMap((x, k) => (k === 0 ? [N(x)] : [',', N(x)])))]),
      lookup.solve && lookup.solve.length > 1 ? ' (not evenly spaced: step 2 solved for u)' : '',
    ]);
  }
  rows.push([`The curve does not pass through the inner keys: b₀ = ${formatText(c[0]!)} is not ${subscript('p', b)} = ${formatText(p(b))}.`]);
  return {
    rows,
    result,
    spoken: `Step 3 of 4: the B-spline turns de Boor points ${a} to ${d} into the control points ${c.map(say).join(', ')}; the curve does not pass through the inner keys.`,
  };
}
