import { bezier, controlTime } from '../../spline/core';
import { isNarrow } from '../kit/narrow';
import { formatDecimal, formatText } from '../format';
import { lookupNumbers, otherRuleAt, type PlotModel } from '../model';
import type { Group, Layer } from './layer';
import { one, subscript } from './step-layers';

/*
 * The plot's layers of steps 2–4, which come with those steps' cards (steps/late-cards.ts): the
 * worked example's first view is step 1, drawn without them (plot.ts draws these once they are in).
 */

/** "= 1/3", or "≈ 0.209622" for a number that is only approximate (a solved u): never "= ≈". */
const approxOrEquals = (text: string): string => (text.startsWith('≈') ? text : `= ${text}`);

/** Step 2: a 0..1 ruler inside the interval with u marked on it. */
export const rulerLayer: Layer = (g, model) => {
  const { frame, lookup } = model;
  const { x, height, margin } = frame;
  const y0 = height - margin.bottom - 22;
  const a = x(lookup.t0);
  const b = x(lookup.t1);
  // Where time is a cubic of u (a B-spline, a weighted handle), u = ½ is not halfway in time: the ruler follows t(u).
  const tc = lookup.timeControls;
  const along = (u: number) => (tc ? x(bezier(tc, u)) : a + (b - a) * u);
  const at = along(lookup.u);
  const ticks = b - a > 8 ? [0, 0.25, 0.5, 0.75, 1] : [];
  one<SVGLineElement>(g, 'line', 'sl-ruler').attr('x1', a).attr('x2', b).attr('y1', y0).attr('y2', y0);
  g.selectAll<SVGLineElement, number>('line.sl-ruler-tick')
    .data(ticks)
    .join('line')
    .attr('class', 'sl-ruler-tick')
    .attr('x1', (d) => along(d))
    .attr('x2', (d) => along(d))
    .attr('y1', (d) => y0 - (d === 0 || d === 1 ? 10 : 5))
    .attr('y2', y0 + (0));
  const ends = b - a > 60 ? [{ u: 0, x: a, s: 'u = 0' }, { u: 1, x: b, s: '1' }] : [];
  g.selectAll<SVGTextElement, (typeof ends)[number]>('text.sl-ruler-end')
    .data(ends)
    .join('text')
    .attr('class', 'sl-ruler-end')
    .attr('x', (d) => d.x)
    .attr('y', y0 + 18)
    .attr('text-anchor', (d) => (d.u === 0 ? 'start' : 'end'))
    .text((d) => d.s);
  one<SVGPathElement>(g, 'path', 'sl-ruler-mark').attr('d', `M${at},${y0}l-8,-14h16z`);
  one<SVGTextElement>(g, 'text', 'sl-ruler-label')
    .attr('x', at)
    .attr('y', y0 - 20)
    .attr('text-anchor', 'middle')
    .text(`u ${approxOrEquals(formatText(lookupNumbers(model).u))}`);
};

/** Step 3: the control points of the segment in use, named as in the lecture. */
export const controlsLayer: Layer = (g, { frame, lookup, spline }) => {
  const { x, y } = frame;
  const c = lookup.controls;
  const linear = c.length === 2;
  const i = lookup.segment;
  // On a narrow plot b0 and b3 go unnamed: they sit on keys i and i + 1, whose ⟨t, p⟩ labels are
  // already there, and four names crowd a phone's segment (the step 3 card names all four).
  const narrow = isNarrow(frame.width);
  const pts = c.map((v, k) => ({
    t: lookup.timeControls?.[k] ?? controlTime(lookup.t0, lookup.t1, k, c.length - 1),
    v,
    name: linear ? subscript('p', i + k) : narrow && (k === 0 || k === 3) ? '' : subscript('b', k),
  }));
  if (spline.keys.length === 1) pts.length = 1;
  one<SVGPathElement>(g, 'path', 'sl-polygon').attr('d', pts.map((p, k) => `${k ? 'L' : 'M'}${x(p.t)},${y(p.v)}`).join(''));
  const node = g
    .selectAll<SVGGElement, (typeof pts)[number]>('g.sl-control')
    .data(pts)
    .join((e) => {
      const n = e.append('g').attr('class', 'sl-control');
      n.append('circle').attr('r', 13);
      n.append('text').attr('x', 17).attr('y', 7);
      return n;
    })
    .attr('transform', (d) => `translate(${x(d.t)},${y(d.v)})`);
  node.select('text').text((d) => d.name);
};

/** Step 4: the result, read off on the p axis. */
export const resultLayer: Layer = (g, model) => {
  const { frame, lookup } = model;
  const { x, y, margin, width } = frame;
  const px = x(lookup.t);
  const py = y(lookup.p);
  one<SVGLineElement>(g, 'line', 'sl-result-guide').attr('x1', margin.left).attr('x2', px).attr('y1', py).attr('y2', py);
  one<SVGCircleElement>(g, 'circle', 'sl-result-ring').attr('cx', px).attr('cy', py).attr('r', 16);
  const right = px < width - margin.right - 170;
  one<SVGTextElement>(g, 'text', 'sl-result-label')
    .attr('x', px + (right ? 22 : -22))
    .attr('y', py + (py < margin.top + 40 ? 34 : -16))
    .attr('text-anchor', right ? 'start' : 'end')
    .text(`p(${formatDecimal(lookup.t)}) = ${formatText(lookupNumbers(model).p)}`);
  otherRuleLayer(one<SVGGElement>(g, 'g', 'sl-other-rule'), model);
};

/**
 * Outside the keys, the other rule beside this one: its line from the end key to t, faint, and
 * its value at t, hollow, named ("clamp gives 1"), so both policies are read off one plot.
 */
function otherRuleLayer(g: Group, model: PlotModel): void {
  const other = otherRuleAt(model);
  g.attr('display', other ? null : 'none');
  const label = one<SVGTextElement>(g, 'text', 'sl-other-label');
  if (!other) {
    label.text('');
    return;
  }
  const { frame, lookup, spline } = model;
  const { x, y } = frame;
  const end = lookup.region === 'before' ? spline.keys[0]! : spline.keys[spline.keys.length - 1]!;
  const px = x(lookup.t);
  const py = y(typeof other.p === 'number' ? other.p : other.p.toNumber());
  one<SVGLineElement>(g, 'line', 'sl-other-line').attr('x1', x(end.t)).attr('y1', y(end.p)).attr('x2', px).attr('y2', py);
  one<SVGCircleElement>(g, 'circle', 'sl-other-point').attr('cx', px).attr('cy', py).attr('r', 8);
  label.attr('x', px + 14).attr('y', py + 6).attr('text-anchor', 'start').text(`${other.rule} gives ${formatText(other.p)}`);
}
