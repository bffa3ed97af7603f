import { formatText, mathNumber as N, spokenNumber as say } from '../format';
import { math, mfrac, mi, mrow, sub } from '../mathml';
import { hookValues } from '../model';
import type { VElement } from '../vnode';
import { hook, type StepBuilder } from './content';
import { lateRows, waitingStep } from './late';

/** Step 2: the parameter u inside the segment. */
export const parameterStep: StepBuilder = (model, n) => {
  const { lookup: l } = model;
  const v = hookValues(model);
  const i = l.segment;
  const shown = formatText(n.u);
  const approx = shown.includes('/') ? ` ≈ ${Number(l.u.toPrecision(6))}` : '';
  const result = [shown.startsWith('≈') ? 'u ' : 'u = ', hook('u', v.u, shown), approx];
  // Under a cycle, steps 2–4 run at the wrapped time t′ (step 1).
  const wrapped = model.exact?.cycle?.wrapped ?? l.cycle?.wrapped;
  const at = wrapped ?? n.t;
  if (l.solve && l.solve.length > 1 && (l.region === 'inside' || wrapped !== undefined)) {
    // The solve's table is loaded when first needed (late.ts).
    const late = lateRows();
    if (!late) return waitingStep(2, result);
    return {
      rows: late.solveRows(l.solve, at, l.timeControls),
      result,
      spoken: `Step 2 of 4: time is a cubic of u here, so u solves t of u equals ${say(at)} in ${l.solve.length - 1} iterations from the linear guess: u equals ${say(n.u)}.`,
    };
  }
  if ((l.region === 'inside' || wrapped !== undefined) && l.t1 > l.t0) {
    const tName = wrapped !== undefined ? mi('t′') : mi('t');
    const minus = (a: VElement, b: VElement) => mrow(a, '−', b);
    // A B-spline segment runs between its first and last Bezier times a₀, a₃, which are not keys.
    // A fresh element at each place: the patcher keeps each element's DOM node, so one element
    // written twice into the tree is patched in one place only.
    const start = () => (l.deBoor ? sub('a', 0) : sub('t', i));
    const end = () => (l.deBoor ? sub('a', 3) : sub('t', i + 1));
    return {
      rows: [
        [
          math([mi('u'), '=', mfrac(minus(tName, start()), minus(end(), start()))]),
          math(['=', mfrac(minus(N(at), N(n.t0, true)), minus(N(n.t1), N(n.t0, true))), '=', N(n.u)]),
        ],
      ],
      result,
      spoken: `Step 2 of 4: u equals ${say(at)} minus ${say(n.t0)} over ${say(n.t1)} minus ${say(n.t0)}, which is ${say(n.u)}.`,
    };
  }
  const side = l.region === 'before' ? 'before the first key: u is held at the start, 0' : l.region === 'after' ? 'after the last key: u is held at the end, 1' : 'a single key: u is 0';
  return {
    rows: [[math([mi('u'), '=', N(n.u)])], [`t is ${side}`]],
    result,
    spoken: `Step 2 of 4: t is ${side}.`,
  };
};
