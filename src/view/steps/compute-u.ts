import { formatText, mathNumber as N, spokenNumber as say } from '../format';
import { math, mfrac, mi, mrow, sub } from '../mathml';
import { hookValues } from '../model';
import type { VElement } from '../vnode';
import { hook, type StepBuilder } from './content';

/** Step 2: the parameter u inside the segment. */
export const parameterStep: StepBuilder = (model, n) => {
  const { lookup: l } = model;
  const v = hookValues(model);
  const i = l.segment;
  const shown = formatText(n.u);
  const approx = shown.includes('/') ? ` ≈ ${Number(l.u.toPrecision(6))}` : '';
  const result = ['u = ', hook('u', v.u, shown), approx];
  if (l.region === 'inside' && l.t1 > l.t0) {
    const minus = (a: VElement, b: VElement) => mrow(a, '−', b);
    return {
      rows: [
        [
          math([mi('u'), '=', mfrac(minus(mi('t'), sub('t', i)), minus(sub('t', i + 1), sub('t', i)))]),
          math(['=', mfrac(minus(N(n.t), N(n.t0, true)), minus(N(n.t1), N(n.t0, true))), '=', N(n.u)]),
        ],
      ],
      result,
      spoken: `Step 2 of 4: u equals ${say(n.t)} minus ${say(n.t0)} over ${say(n.t1)} minus ${say(n.t0)}, which is ${say(n.u)}.`,
    };
  }
  const side = l.region === 'before' ? 'before the first key: u is held at the start, 0' : l.region === 'after' ? 'after the last key: u is held at the end, 1' : 'a single key: u is 0';
  return {
    rows: [[math([mi('u'), '=', N(n.u)])], [`t is ${side}`]],
    result,
    spoken: `Step 2 of 4: t is ${side}.`,
  };
};
