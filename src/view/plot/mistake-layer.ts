import { controlTime } from '../../spline/core';
import { MINUS, toNumber } from '../format';
import type { PlotModel } from '../model';
import type { Layer } from './layer';
import { subscript } from './step-layers';

/*
 * Exercise mode: a diagnosed wrong answer drawn as the student's own, in the error colour: the
 * segment they named outlined, their u ticked on the segment, their control points and p hollow
 * where they put them. Only the student's values are drawn, so nothing here says the right answer;
 * each mark belongs to a step whose earlier steps are answered (the segment is shown by then).
 */

/** Where a mark's label starts, and the point it names (r: its marker's radius; 0 for the segment, named from inside it). */
export interface MistakeLabelAt {
  readonly x: number;
  readonly y: number;
  readonly r: number;
  readonly text: string;
}

interface MistakePoint extends MistakeLabelAt {
  readonly kind: 'u' | 'control' | 'p';
}

/** A value off the plot is pinned to its edge; the label points the way it went. */
function pin(v: number, lo: number, hi: number): { at: number; side: -1 | 0 | 1 } {
  return v < lo ? { at: lo, side: -1 } : v > hi ? { at: hi, side: 1 } : { at: v, side: 0 };
}

function pointsOf({ frame, lookup, mistake }: PlotModel): MistakePoint[] {
  if (!mistake) return [];
  const { x, y, margin, height, width } = frame;
  const left = margin.left;
  const right = width - margin.right;
  const top = margin.top;
  const bottom = height - margin.bottom;
  const out: MistakePoint[] = [];
  const at = (t: number, p: number | null, kind: MistakePoint['kind'], text: string) => {
    const px = pin(x(t), left, right);
    const py = p === null ? { at: bottom - 22, side: 0 } : pin(y(p), top, bottom);
    const arrow = px.side < 0 ? '◂ ' : '';
    const after = px.side > 0 ? ' ▸' : py.side < 0 ? ' ▾' : py.side > 0 ? ' ▴' : '';
    out.push({ kind, x: px.at, y: py.at, r: 10, text: `${arrow}${text}${after}` });
  };
  const { t0, t1 } = lookup;
  if (mistake.u) at(t0 + toNumber(mistake.u.value) * (t1 - t0), null, 'u', `your u = ${mistake.u.given.trim().replace(/-/g, MINUS)}`);
  const degree = lookup.controls.length - 1;
  for (const c of mistake.controls ?? []) at(controlTime(t0, t1, c.k, degree), toNumber(c.value), 'control', `your ${subscript('b', c.k)}`);
  if (mistake.p !== undefined) at(lookup.t, toNumber(mistake.p), 'p', 'your p');
  return out;
}

/** Under the curve: the segment the student named when it was a diagnosed neighbour of the right one. */
export const mistakeLayer: Layer = (g, { frame, spline, mistake }) => {
  const j = mistake?.segment;
  const data = j !== undefined && j >= 0 && j < spline.segmentCount ? [j] : [];
  const { x, margin, height } = frame;
  const a = (j: number) => x(spline.keys[j]!.t);
  const b = (j: number) => x(spline.keys[j + 1]!.t);
  g.selectAll<SVGRectElement, number>('rect.sl-mistake-segment')
    .data(data)
    .join('rect')
    .attr('class', 'sl-mistake-segment')
    .attr('x', a)
    .attr('width', (j) => Math.max(2, b(j) - a(j)))
    .attr('y', margin.top)
    .attr('height', height - margin.top - margin.bottom);
  const labels: MistakeLabelAt[] = data.map((j) => ({ x: (a(j) + b(j)) / 2, y: height - margin.bottom - 12, r: 0, text: `your segment ${j}` }));
  g.selectAll<SVGTextElement, MistakeLabelAt>('text.sl-mistake-label')
    .data(labels)
    .join('text')
    .attr('class', 'sl-mistake-label')
    .attr('x', (d) => d.x)
    .attr('y', (d) => d.y)
    .attr('text-anchor', 'middle')
    .text((d) => d.text);
};

/** Above the curve and the keys: the student's u (a tick on the segment), control points and p (hollow), each named. */
export const mistakeMarksLayer: Layer = (g, model) => {
  const points = pointsOf(model);
  const node = g
    .selectAll<SVGGElement, MistakePoint>('g.sl-mistake-mark')
    .data(points)
    .join((e) => e.append('g'))
    .attr('class', (d) => `sl-mistake-mark sl-mistake-${d.kind}`);
  node
    .selectAll<SVGLineElement, MistakePoint>('line.sl-mistake-tick')
    .data((d) => (d.kind === 'u' ? [d] : []))
    .join('line')
    .attr('class', 'sl-mistake-tick')
    .attr('x1', (d) => d.x)
    .attr('x2', (d) => d.x)
    .attr('y1', (d) => d.y - d.r)
    .attr('y2', (d) => d.y + d.r);
  node
    .selectAll<SVGCircleElement, MistakePoint>('circle.sl-mistake-point')
    .data((d) => (d.kind === 'u' ? [] : [d]))
    .join('circle')
    .attr('class', 'sl-mistake-point')
    .attr('cx', (d) => d.x)
    .attr('cy', (d) => d.y)
    .attr('r', (d) => d.r);
  node
    .selectAll<SVGTextElement, MistakePoint>('text.sl-mistake-label')
    .data((d) => [d])
    .join('text')
    .attr('class', 'sl-mistake-label')
    .attr('x', (d) => d.x + d.r + 6)
    .attr('y', (d) => d.y - d.r - 4)
    .attr('text-anchor', 'start')
    .text((d) => d.text);
};
