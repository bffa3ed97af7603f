import { formatText, mathNumber as N, spokenNumber as say, type Num } from '../format';
import { math, mfrac, mi, mn, mrow, msup, paren, sub } from '../mathml';
import { hookValues, otherRuleAt } from '../model';
import type { VElement } from '../vnode';
import { dot, hook, type Row, type StepBuilder } from './content';

const oneMinusU = () => paren(mn('1'), '−', mi('u'));

/** The Bernstein form of the cubic, with the weights' symbols, one term per piece so it wraps. */
function bernsteinSymbols(): VElement[] {
  return [
    math([mi('p'), '=', msup(oneMinusU(), mn('3')), sub('b', 0)]),
    math(['+', mn('3'), mi('u'), msup(oneMinusU(), mn('2')), sub('b', 1)]),
    math(['+', mn('3'), msup(mi('u'), mn('2')), oneMinusU(), sub('b', 2)]),
    math(['+', msup(mi('u'), mn('3')), sub('b', 3)]),
  ];
}

/** Outside the keys, the other rule's answer at the same t, as the plot shows it beside this one. */
function otherRow(model: Parameters<StepBuilder>[0]): Row[] {
  const other = otherRuleAt(model);
  return other ? [[`${other.rule === 'clamp' ? 'Clamp would hold' : 'Extrapolate would give'} `, math([mi('p'), '=', N(other.p)]), ' here']] : [];
}

/** Cycle with offset outside the keys: the value at t′ and the k·(p_n − p_0) added to it; null when nothing is added. */
function cycleOffset(model: Parameters<StepBuilder>[0]): { inner: Num; offset: Num; row: Row } | null {
  const { exact, lookup, spline } = model;
  const wrap = exact?.cycle ?? lookup.cycle;
  if (!wrap || wrap.rule !== 'cycle-offset' || wrap.k === 0) return null;
  const last = spline.keys.length - 1;
  const inner: Num = exact?.cycle ? exact.p.sub(exact.cycle.offset) : lookup.p - lookup.cycle!.offset;
  const p = exact ? exact.p : lookup.p;
  const row: Row = [
    math([mi('p'), '=', mrow(mi('p'), '(', mi('t′'), ')'), '+', mi('k'), dot, paren(sub('p', last), '−', sub('p', 0)), '=', N(inner), '+', N(wrap.offset, true), '=', N(p)]),
  ];
  return { inner, offset: wrap.offset, row };
}

/** Step 4: the interpolation with every number substituted, or the out-of-range rule. */
export const interpolateStep: StepBuilder = (model, n) => {
  const { lookup: l, spline, state } = model;
  const v = hookValues(model);
  const last = spline.keys.length - 1;
  const i = l.segment;
  const result = [`p(${formatText(n.t)}) = `, hook('p', v.p, formatText(n.p))];
  const c = n.controls;
  const w = n.weights;
  const spokenEnd = `which is ${say(n.p)}.`;

  if (l.region !== 'inside' && state.extrapolation === 'extrapolate' && last > 0 && n.slope !== undefined) {
    const before = l.region === 'before';
    const k = before ? 0 : last;
    const edgeT = before ? n.t0 : n.t1;
    const edgeP = before ? c[0]! : c[c.length - 1]!;
    const cubic = c.length === 4;
    const slope = before
      ? mfrac(cubic ? mrow(mn('3'), paren(sub('b', 1), '−', sub('b', 0))) : mrow(sub('p', 1), '−', sub('p', 0)), mrow(sub('t', 1), '−', sub('t', 0)))
      : mfrac(cubic ? mrow(mn('3'), paren(sub('b', 3), '−', sub('b', 2))) : mrow(sub('p', last), '−', sub('p', last - 1)), mrow(sub('t', last), '−', sub('t', last - 1)));
    return {
      rows: [
        [math([mi('m'), '=', slope, '=', N(n.slope)]), ' (the end slope)'],
        [
          math([mi('p'), '=', sub('p', k), '+', mi('m'), dot, paren(mi('t'), '−', sub('t', k))]),
          math(['=', N(edgeP), '+', N(n.slope, true), dot, paren(N(n.t), '−', N(edgeT, true)), '=', N(n.p)]),
        ],
        ...otherRow(model),
      ],
      result,
      spoken: `Step 4 of 4: extrapolate: p equals ${say(edgeP)} plus the slope ${say(n.slope)} times ${say(n.t)} minus ${say(edgeT)}, ${spokenEnd}`,
    };
  }
  if (l.region !== 'inside' && !l.cycle) {
    const k = l.region === 'before' ? 0 : last;
    return {
      rows: [[math([mi('p'), '=', sub('p', k), '=', N(n.p)]), ' (clamp: hold the end value)'], ...otherRow(model)],
      result,
      spoken: `Step 4 of 4: clamp: p holds the end value p ${k}, ${spokenEnd}`,
    };
  }
  if (c.length === 2) {
    return {
      rows: [
        [
          math([mi('p'), '=', sub('p', i), oneMinusU(), '+', sub('p', i + 1), dot, mi('u')]),
          math(['=', N(c[0]!, true), dot, N(w[0]!, true), '+', N(c[1]!, true), dot, N(w[1]!, true)]),
          math(['=', N(n.p)]),
        ],
      ],
      result,
      spoken: `Step 4 of 4: p equals ${say(c[0]!)} times ${say(w[0]!)} plus ${say(c[1]!)} times ${say(w[1]!)}, ${spokenEnd}`,
    };
  }
  const terms: Row = c.map((b, k) => math([k === 0 ? '=' : '+', N(w[k]!, true), dot, N(b, true)]));
  const offset = cycleOffset(model);
  if (offset) {
    return {
      rows: [bernsteinSymbols(), [...terms, math(['=', N(offset.inner)])], offset.row],
      result,
      spoken: `Step 4 of 4: at the wrapped time the Bernstein sum is ${say(offset.inner)}; the cycle adds ${say(offset.offset)}, ${spokenEnd}`,
    };
  }
  return {
    rows: [bernsteinSymbols(), [...terms, math(['=', N(n.p)])]],
    result,
    spoken: `Step 4 of 4: p is the sum of the Bernstein weights ${w.map(say).join(', ')} times the control points, ${spokenEnd}`,
  };
};
