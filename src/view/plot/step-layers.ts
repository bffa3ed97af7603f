import { isNarrow } from '../kit/narrow';
import { formatDecimal } from '../format';
import { stepAnswered } from '../model';
import type { Group, Layer } from './layer';

const SUB = '₀₁₂₃₄₅₆₇₈₉';
/** "b₁", "p₁₂": indices as Unicode subscripts, for SVG text where MathML is not available. */
export const subscript = (name: string, i: number): string =>
  name + String(i).replace(/\d/g, (d) => SUB[Number(d)]!).replace('-', '₋');

/** The layer's single `tag.cls` element, made the first time: a t change looks it up, no data join. */
export function one<E extends SVGElement>(g: Group, tag: string, cls: string) {
  const found = g.select<E>(`${tag}.${cls}`);
  return found.empty() ? g.append<E>(tag).attr('class', cls) : found;
}

/** Step 1: the interval that contains t (or the outside region and its rule). */
export const intervalLayer: Layer = (g, model) => {
  const { frame, lookup, spline, state } = model;
  const { x, margin, height } = frame;
  const [lo, hi] = x.domain() as [number, number];
  let a = lookup.t0;
  let b = lookup.t1;
  let label = `segment ${lookup.segment}: [${subscript('t', lookup.segment)}, ${subscript('t', lookup.segment + 1)}]`;
  // A B-spline's piece runs between its Bezier times, not between two keys (step 1's card says so).
  if (state.interpolation === 'b-spline') label = `piece ${lookup.segment}: [${formatDecimal(Number(lookup.t0.toPrecision(4)))}, ${formatDecimal(Number(lookup.t1.toPrecision(4)))}]`;
  if (lookup.cycle) label = `cycle k = ${lookup.cycle.k}: t wraps to ${formatDecimal(Number(lookup.cycle.wrapped.toPrecision(6)))}, segment ${lookup.segment}`;
  else if (lookup.region === 'before') [a, b, label] = [Math.max(lo, Math.min(lookup.t, spline.start)), spline.start, `before the keys: ${state.extrapolation}`];
  else if (lookup.region === 'after') [a, b, label] = [spline.end, Math.min(hi, Math.max(lookup.t, spline.end)), `after the keys: ${state.extrapolation}`];
  if (b - a <= 0) b = a + (hi - lo) * 0.002;
  one<SVGRectElement>(g, 'rect', 'sl-interval')
    .attr('x', x(a))
    .attr('width', Math.max(2, x(b) - x(a)))
    .attr('y', margin.top)
    .attr('height', height - margin.top - margin.bottom);
  // On a narrow plot the symbols go; the step card still has them.
  if (isNarrow(frame.width) && (lookup.region === 'inside' || lookup.cycle)) label = `${state.interpolation === 'b-spline' ? 'piece' : 'segment'} ${lookup.segment}`;
  const half = label.length * 4.8;
  const px = x(lookup.t);
  const w = frame.width;
  let lx = Math.min(Math.max((x(a) + x(b)) / 2, margin.left + half), w - margin.right - half);
  let anchor = 'middle';
  if (Math.abs(lx - px) < half + 10) {
    // Beside the t line, on the side with more room.
    const right = w - margin.right - px > px - margin.left;
    lx = px + (right ? 12 : -12);
    anchor = right ? 'start' : 'end';
  }
  const left = anchor === 'start' ? lx : anchor === 'end' ? lx - 2 * half : lx - half;
  one<SVGTextElement>(g, 'text', 'sl-interval-label')
    .attr('x', lx)
    .attr('y', labelRow(model, left, left + 2 * half))
    .attr('text-anchor', anchor)
    .text(label);
};

/**
 * The interval label goes near the top of the plot, unless a key (and its ⟨t, p⟩ label) sits
 * there under it; then just above the u ruler, where keys are rarer.
 */
function labelRow({ frame, spline, lookup }: Parameters<Layer>[1], left: number, right: number): number {
  const { x, y, margin, height } = frame;
  const rows = [margin.top + 22, height - margin.bottom - 70];
  // Only keys near the segment in use can sit under its label: O(1) per t change.
  const near = spline.keys.slice(Math.max(0, lookup.segment - 3), lookup.segment + 5);
  const clear = (row: number) =>
    !near.some((k) => {
      const kx = x(k.t);
      const ky = y(k.p);
      // A key's ⟨t, p⟩ label sits up to ~40 px above or below its point.
      return kx > left - 45 && kx < right + 45 && Math.abs(ky - row) < 58;
    });
  return rows.find(clear) ?? (rows[0] as number);
}

/** The time line (dashed) with its label; the point p(t) sits on it. */
export const timeLayer: Layer = (g, model) => {
  const { frame, lookup } = model;
  const { x, y, margin, height, width } = frame;
  const px = x(lookup.t);
  one<SVGLineElement>(g, 'line', 'sl-tline').attr('x1', px).attr('x2', px).attr('y1', margin.top).attr('y2', height - margin.bottom);
  one<SVGTextElement>(g, 'text', 'sl-tline-label')
    .attr('x', px + (px > width - margin.right - 80 ? -8 : 8))
    .attr('y', margin.top - 10)
    .attr('text-anchor', px > width - margin.right - 80 ? 'end' : 'start')
    .text(`t = ${formatDecimal(lookup.t)}`);
  // In exercise mode the point on the curve is step 4's answer.
  const point = stepAnswered(model, 4);
  one<SVGCircleElement>(g, 'circle', 'sl-point').attr('cx', px).attr('cy', point ? y(lookup.p) : 0).attr('r', 8).attr('display', point ? null : 'none');
};
