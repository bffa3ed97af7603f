import { formatText, mathNumber as N, spokenNumber as say } from '../format';
import { math, mi, mrow, sub } from '../mathml';
import { hookValues } from '../model';
import { hook, type StepBuilder } from './content';
import { lateRows, waitingStep } from './late';

/** Step 1: which interval contains t, or which side of the keys and the rule that applies. */
export const findStep: StepBuilder = (model, n) => {
  const { lookup: l, state } = model;
  const v = hookValues(model);
  const i = l.segment;
  const result = [
    'segment ', hook('segment', v.segment, String(i)),
    ' on [', hook('t0', v.t0, formatText(n.t0)), ', ', hook('t1', v.t1, formatText(n.t1)), ']',
  ];
  if (l.region === 'inside' && l.deBoor) {
    // A B-spline's pieces run between their first and last Bezier times, not between keys.
    return {
      rows: [
        [math([mi('t'), '=', N(n.t)]), ` lies in piece ${i} of the B-spline, from `, math([sub('a', 0), '=', N(n.t0)]), ' to ', math([sub('a', 3), '=', N(n.t1)])],
        ['(its pieces are not the key intervals: each blends four neighbouring keys)'],
      ],
      result,
      spoken: `Step 1 of 4: t equals ${say(n.t)} lies in piece ${i} of the B-spline, from ${say(n.t0)} to ${say(n.t1)}.`,
    };
  }
  if (l.region === 'inside') {
    return {
      rows: [
        [math([mi('t'), '=', N(n.t)]), ' lies in ', math([mrow('[', sub('t', i), ',', sub('t', i + 1), ']'), '=', mrow('[', N(n.t0), ',', N(n.t1), ']')])],
      ],
      result,
      spoken: `Step 1 of 4: t equals ${say(n.t)} lies in the interval from ${say(n.t0)} to ${say(n.t1)}, which is segment ${i}.`,
    };
  }
  // A cycle's wrap has rows of its own, loaded when first needed (late.ts).
  if (l.cycle && !lateRows()) return waitingStep(1, result);
  const cycled = l.cycle ? lateRows()!.cycleStep(model, n) : null;
  if (cycled) return cycled;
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
