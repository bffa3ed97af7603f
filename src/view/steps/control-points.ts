import { formatText, mathNumber as N, spokenNumber as say, type Num } from '../format';
import { math, mfrac, mn, mrow, paren, sub } from '../mathml';
import { subscript } from '../plot/step-layers';
import { hookValues } from '../model';
import type { VElement } from '../vnode';
import { dot, hook, type Row, type StepBuilder } from './content';
import { lateRows, ownRule, waitingStep } from './late';

/** "2, 4/3, −3, −4" */
const listText = (xs: readonly Num[]): string => xs.map(formatText).join(', ');

/** Rows b_k = formula = value for Catmull-Rom, the end rules where a neighbour is missing. */
function catmullRomRows(i: number, last: number, timeScaled: boolean, c: readonly Num[]): Row[] {
  const p = (j: number) => sub('p', Math.min(Math.max(j, 0), last));
  const t = (j: number): VElement => {
    if (j < 0) return paren(mn('2'), sub('t', 0), '−', sub('t', 1));
    if (j > last) return paren(mn('2'), sub('t', last), '−', sub('t', last - 1));
    return sub('t', j);
  };
  const start = i === 0;
  const end = i + 1 === last;
  const slopeTerm = (a: number, b: number) =>
    timeScaled
      ? mrow(mfrac(mrow(sub('t', i + 1), '−', sub('t', i)), mn('3')), dot, mfrac(mrow(p(a), '−', p(b)), mrow(t(a), '−', t(b))))
      : mfrac(mrow(p(a), '−', p(b)), mn('6'));
  // The formula above already shows the stand-in (p₀ for p₋₁): the note says why it is there.
  const note = (on: boolean, missing: string, stand: string): string[] =>
    on ? [` (end rule: ${missing} does not exist; the end key ${stand} stands in)`] : [];
  return [
    [math([sub('b', 0), '=', sub('p', i), '=', N(c[0]!)])],
    [math([sub('b', 1), '=', sub('p', i), '+', slopeTerm(i + 1, i - 1), '=', N(c[1]!)]), ...note(start, subscript('p', -1), subscript('p', 0))],
    [math([sub('b', 2), '=', sub('p', i + 1), '−', slopeTerm(i + 2, i), '=', N(c[2]!)]), ...note(end, subscript('p', last + 1), subscript('p', last))],
    [math([sub('b', 3), '=', sub('p', i + 1), '=', N(c[3]!)])],
  ];
}

/** Step 3: the control points of segment i, each with the formula that made it. */
export const controlsStep: StepBuilder = (model, n) => {
  const { lookup: l, spline, state } = model;
  const v = hookValues(model);
  const i = l.segment;
  const last = spline.keys.length - 1;
  const c = n.controls;
  const result = ['control points ', hook('controls', v.controls, listText(c))];
  // Issue 14's rules, a key's own tangents or mode, and issue 15's schemes (the system, the de Boor
  // points) have rows of their own, loaded when first needed (late.ts).
  const late = lateRows();
  const ruled = last > 0 && ownRule(model, model.exact?.tangents ?? l.tangents);
  const scheme = last > 0 && (state.interpolation === 'natural' || state.interpolation === 'b-spline');
  if ((ruled || scheme) && !late) return waitingStep(3, result);
  const own = ruled ? late!.tangentRuleStep(model, n) : null;
  if (own) return own;
  if (state.interpolation === 'natural' && last > 0) return late!.naturalStep(model, c, result);
  if (state.interpolation === 'b-spline' && last > 0) return late!.bSplineStep(model, c, result) ?? { rows: [], result, spoken: '' };
  if (state.interpolation === 'linear' || last === 0) {
    const single = last === 0;
    return {
      rows: [
        [
          math([sub('p', i), '=', N(c[0]!)]),
          ', ',
          math([sub('p', single ? i : i + 1), '=', N(c[c.length - 1]!)]),
        ],
        [single ? 'one key: the curve is constant' : 'linear: just the two keys’ values'],
      ],
      result,
      spoken: `Step 3 of 4: for linear interpolation the control points of segment ${i} are the values p ${i} equals ${say(c[0]!)} and p ${i + 1} equals ${say(c[c.length - 1]!)}.`,
    };
  }
  const timeScaled = state.tangents === 'time-scaled';
  return {
    rows: catmullRomRows(i, last, timeScaled, c),
    result,
    spoken: `Step 3 of 4: the Catmull-Rom control points of segment ${i} are ${c.map((x, k) => `b ${k} equals ${say(x)}`).join(', ')}.`,
  };
};
