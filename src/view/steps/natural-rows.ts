import { Rational } from '../../spline/core';
import { formatText, mathNumber as N, spokenNumber as say, type Num } from '../format';
import { math, mfrac, mn, mrow, sub } from '../mathml';
import type { PlotModel } from '../model';
import { subscript } from '../plot/step-layers';
import { h, type VChild } from '../vnode';
import { dot, type Row, type StepContent } from './content';

/*
 * Step 3 of a natural spline is global: one tridiagonal system A·m = r for the slopes m_i = p′(t_i)
 * at every key (C2: p″ agrees at each inner key; the end rows are the end condition), solved once
 * per spline. Segment i's Bezier points then follow from its two slopes, a third of the segment
 * along each: b1 = p_i + h_i·m_i/3, b2 = p_{i+1} − h_i·m_{i+1}/3, h_i = t_{i+1} − t_i.
 */

const ENDS_WORDS: Record<string, string> = {
  natural: 'natural ends: p″ = 0 at the first and last key',
  'not-a-knot': 'not-a-knot ends: p‴ also agrees at the second and the second-to-last key',
  periodic: 'periodic ends: pₙ = p₀, and the slopes and curvatures wrap around',
};

const asNumber = (x: Num): number => (typeof x === 'number' ? x : x.toNumber());

/** The system as a table: A, then m, then r, one row per equation, with JSON hooks for tests. */
function systemTable(matrix: readonly (readonly Num[])[], rhs: readonly Num[]): VChild {
  const cell = (text: string, cls = '') => h(null, 'td', cls ? { class: cls } : {}, [text]);
  const unknowns = matrix[0]?.length ?? 0;
  const rows = matrix.map((row, r) =>
    h(null, 'tr', {}, [
      ...row.map((a) => cell(formatText(a), 'sl-system-a')),
      cell(r < unknowns ? subscript('m', r) : '', 'sl-system-m'),
      cell(r === Math.floor(matrix.length / 2) ? '=' : ''),
      cell(formatText(rhs[r]!), 'sl-system-r'),
    ]));
  return h(null, 'table', {
    class: 'sl-system',
    'data-trace': 'system',
    'data-system-matrix': JSON.stringify(matrix.map((row) => row.map(asNumber))),
    'data-system-rhs': JSON.stringify(rhs.map(asNumber)),
  }, [h(null, 'caption', {}, ['A · m = r']), h(null, 'tbody', {}, rows)]);
}

/** m₀ = 8/5, m₁ = −1/5, …, with the solved slopes as a hook. */
function slopesRow(slopes: readonly Num[]): Row {
  const items: VChild[] = slopes.map((m, k) => math([sub('m', k), '=', N(m)]));
  const spaced: VChild[] = items.flatMap((x, k) => (k === 0 ? [x] : [', ', x]));
  return [h(null, 'span', { 'data-trace': 'slopes', 'data-value': slopes.map(asNumber).join(',') }, ['solved: ']), ...spaced];
}

/** Segment i's b1 and b2 from its two slopes, with the numbers. */
function bezierRows(model: PlotModel, i: number, c: readonly Num[], mi0: Num, mi1: Num): Row[] {
  const keys = model.spline.keys;
  const exact = model.exact !== null;
  const t = (k: number): Num => (exact ? Rational.from(keys[k]!.t) : keys[k]!.t);
  const hOf = (): Num => {
    const a = t(i);
    const b = t(i + 1);
    return typeof a === 'number' || typeof b === 'number' ? asNumber(b) - asNumber(a) : b.sub(a);
  };
  const hi = hOf();
  const hName = mrow(sub('t', i + 1), '−', sub('t', i));
  return [
    [math([sub('b', 0), '=', sub('p', i), '=', N(c[0]!)])],
    [math([sub('b', 1), '=', sub('p', i), '+', mfrac(hName, mn('3')), dot, sub('m', i)]), math(['=', N(c[0]!), '+', mfrac(N(hi), mn('3')), dot, N(mi0, true)]), math(['=', N(c[1]!)])],
    [math([sub('b', 2), '=', sub('p', i + 1), '−', mfrac(hName, mn('3')), dot, sub('m', i + 1)]), math(['=', N(c[3]!), '−', mfrac(N(hi), mn('3')), dot, N(mi1, true)]), math(['=', N(c[2]!)])],
    [math([sub('b', 3), '=', sub('p', i + 1), '=', N(c[3]!)])],
  ];
}

/** Step 3 of a natural spline: the system (n ≤ 8 keys), its solved slopes, then b0 … b3 of the segment. */
export function naturalStep(model: PlotModel, c: readonly Num[], result: VChild[]): StepContent {
  const { exact, spline, lookup } = model;
  const i = lookup.segment;
  const ends = spline.options.ends ?? 'natural';
  const system = exact?.system;
  const rows: Row[] = [[`one system for the slopes mᵢ = p′(tᵢ) at every key, so that p″ agrees at each inner key; ${ENDS_WORDS[ends] ?? ends}`]];
  let m0: Num;
  let m1: Num;
  if (system) {
    rows.push([systemTable(system.matrix, system.rhs)], slopesRow(system.slopes));
    m0 = system.slopes[i]!;
    m1 = system.slopes[i + 1]!;
  } else {
    // Past 8 keys the system is not written out; the two slopes segment i needs are the spline's own.
    const keys = spline.keys;
    m0 = spline.derivative(keys[i]!.t, 'right');
    m1 = spline.derivative(keys[i + 1]!.t, 'left');
    rows.push([`(${keys.length} keys: the system is solved in O(n) but not written out beyond 8 keys)`], [math([sub('m', i), '=', N(m0)]), ', ', math([sub('m', i + 1), '=', N(m1)])]);
  }
  rows.push(...bezierRows(model, i, c, m0, m1));
  return {
    rows,
    result,
    spoken: `Step 3 of 4: the natural spline solves one system for every key's slope; segment ${i} uses m ${i} equals ${say(m0)} and m ${i + 1} equals ${say(m1)}, so its control points are ${c.map(say).join(', ')}.`,
  };
}
