import { mathNumber as N, spokenNumber as say } from '../format';
import { math, mfrac, mi, mrow, sub } from '../mathml';
import { hookValues } from '../model';
import type { VElement } from '../vnode';
import { hook, type StepBuilder } from './content';
import { formatText } from '../format';

/** Step 1: which interval contains t, or which side of the keys and the rule that applies. */
export const findStep: StepBuilder = (model, n) => {
  const { lookup: l, state } = model;
  const v = hookValues(model);
  const i = l.segment;
  const result = [
    'segment ', hook('segment', v.segment, String(i)),
    ' on [', hook('t0', v.t0, formatText(n.t0)), ', ', hook('t1', v.t1, formatText(n.t1)), ']',
  ];
  if (l.region === 'inside') {
    return {
      rows: [
        [math([mi('t'), '=', N(n.t)]), ' lies in ', math([mrow('[', sub('t', i), ',', sub('t', i + 1), ']'), '=', mrow('[', N(n.t0), ',', N(n.t1), ']')])],
      ],
      result,
      spoken: `Step 1 of 4: t equals ${say(n.t)} lies in the interval from ${say(n.t0)} to ${say(n.t1)}, which is segment ${i}.`,
    };
  }
  const before = l.region === 'before';
  const k = before ? 0 : model.spline.keys.length - 1;
  const rule = state.extrapolation;
  const edge = before ? n.t0 : n.t1;
  const what = rule === 'clamp' ? 'clamp: hold the end value' : 'extrapolate: continue along the end slope';
  return {
    rows: [
      [math([mi('t'), '=', N(n.t), before ? '<' : '>', sub('t', k), '=', N(edge)])],
      [before ? 'before the first key, so ' : 'after the last key, so ', what],
    ],
    result: [...result, ` · ${before ? 'before' : 'after'} the keys: ${rule}`],
    spoken: `Step 1 of 4: t equals ${say(n.t)} is ${before ? 'before the first' : 'after the last'} key, at ${say(edge)}; the rule is ${rule}.`,
  };
};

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
