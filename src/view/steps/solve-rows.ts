import type { SolveStep } from '../../spline/core';
import { formatText, type Num } from '../format';
import { math, mi, mn, mo, mrow } from '../mathml';
import { h, type VChild } from '../vnode';
import type { Row } from './content';

/*
 * Step 2 where time is a cubic of u (a B-spline over uneven keys, a weighted handle): u is not
 * (t − t_i)/(t_{i+1} − t_i) but the root of t(u) = t, where t(u) is the Bezier of time's control
 * points a0 … a3. solveU starts from the linear guess and takes Newton steps, bisecting where
 * Newton would leave its bracket; the trace records each u_k and its residual t(u_k) − t.
 */

/** Residuals print to 3 significant digits; an exact hit as 0. */
const residualText = (r: number): string => (r === 0 ? '0' : formatText(Number(r.toPrecision(3))));
const uText = (u: number): string => formatText(Number(u.toPrecision(12)));

/** The solve's iterations as a small table: k, u_k, t(u_k) − t and the method that gave u_k. */
export function solveTable(steps: readonly SolveStep[]): VChild {
  const cell = (tag: 'th' | 'td', text: string, attrs: Record<string, string> = {}) => h(null, tag, attrs, [text]);
  const head = h(null, 'tr', {}, [cell('th', 'k', { scope: 'col' }), cell('th', 'uₖ', { scope: 'col' }), cell('th', 't(uₖ) − t', { scope: 'col' }), cell('th', 'by', { scope: 'col' })]);
  const rows = steps.map((s, k) =>
    h(null, 'tr', { 'data-solve-step': String(k), 'data-u': String(s.u), 'data-residual': String(s.residual) }, [
      cell('td', String(k)),
      cell('td', uText(s.u)),
      cell('td', residualText(s.residual)),
      cell('td', k === 0 ? 'linear guess' : s.method),
    ]));
  return h(null, 'table', { class: 'sl-solve-table', 'data-trace': 'solve' }, [
    h(null, 'caption', {}, ['Solving t(u) = t, step by step']),
    h(null, 'thead', {}, [head]),
    h(null, 'tbody', {}, rows),
  ]);
}

/** The rows of step 2 when u is solved for: what is solved, the table, and the u it lands on. */
export function solveRows(steps: readonly SolveStep[], t: Num, timeControls: readonly number[] | undefined): Row[] {
  const controls = timeControls ? ` (${timeControls.map((x) => formatText(Number(x.toPrecision(6)))).join(', ')})` : '';
  return [
    [
      `time is a cubic of u here: t(u) is the Bezier of time’s control points${controls}, so u solves `,
      math([mrow(mi('t'), mo('('), mi('u'), mo(')')), '=', mi('t'), '=', mn(formatText(t))]),
    ],
    // Its own row: after the formula, a line that began with ", from …" read as a stray comma.
    ['From the linear guess, by Newton’s method (bisection where Newton would leave the bracket):'],
    [solveTable(steps)],
  ];
}
