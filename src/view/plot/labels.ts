import { select } from 'd3-selection';
import type { Key } from '../../spline/core';
import { drawnStep, stepAnswered, type PlotModel } from '../model';
import { casteljauPoints } from '../why/casteljau-points';
import type { Group } from './layer';
import { around, placeLabels, spotsAround, textBox, textWidth, type Box, type LabelSpec, type Spot } from './place-labels';
import { handlesOf } from './tangents';
import type { MistakeLabelAt } from './mistake-layer';

/*
 * Once per redraw, after the layers drew their labels where each would like them: every label
 * on the plot is placed again against the others and the markers, the current step's labels
 * first, then the earlier steps', the keys', the outside rule's and the legend. Positions are
 * written onto the same <text> elements, so the SVG/PNG export carries the placed ones.
 */

/** Font sizes (px) of the plot's labels: figure.css fixes them; the estimate must know them. */
const SIZE = { key: 17, control: 19, result: 21, ruler: 18, interval: 17, tline: 18, outside: 16, rulerEnd: 15, legend: 15, other: 17, mistake: 17, overshoot: 15 };

interface Item extends LabelSpec {
  node: SVGElement;
  /** The point the label names (for a leader line), and the offset of the node's own coordinates. */
  point: [number, number] | null;
  origin: [number, number];
  /** A group moved as a whole (the legend), not a <text>. */
  group?: boolean;
}

const spotOf = (t: SVGTextElement, dx = 0, dy = 0): Spot => ({
  x: Number(t.getAttribute('x') ?? 0) + dx,
  y: Number(t.getAttribute('y') ?? 0) + dy,
  anchor: (t.getAttribute('text-anchor') ?? 'start') as Spot['anchor'],
});

const text = (t: Element | null | undefined): t is SVGTextElement => !!t && (t.textContent ?? '') !== '';

/** The other out-of-range rule's point at t (step 4, outside the keys), where it is drawn. */
function otherPoint(svg: SVGSVGElement): [number, number] | null {
  const c = svg.querySelector<SVGCircleElement>('g.sl-other-rule:not([display="none"]) circle.sl-other-point');
  return c ? [Number(c.getAttribute('cx')), Number(c.getAttribute('cy'))] : null;
}

/** The compare overlay's overshoot marks: where each is (its data-x, data-y), and its group. */
function overshootMarks(svg: SVGSVGElement): [number, number, SVGGElement][] {
  return [...svg.querySelectorAll<SVGGElement>('g.sl-compare-overlay g.sl-overshoot')].map((g) => [Number(g.dataset.x), Number(g.dataset.y), g]);
}

/** The markers labels must leave free: key dots, the current point, control points, handle squares, de Casteljau's points, the lines outside the keys. */
function markersOf(svg: SVGSVGElement, model: PlotModel): Box[] {
  const { frame, lookup, spline, state } = model;
  const { x, y } = frame;
  const step = drawnStep(model);
  const out: Box[] = [];
  for (const n of svg.querySelectorAll<SVGGElement>('g.sl-key')) {
    const d = select<SVGGElement, { k: Key }>(n).datum();
    out.push(around(x(d.k.t), y(d.k.p), 9));
  }
  const px = x(lookup.t);
  const py = y(lookup.p);
  if (stepAnswered(model, 4)) out.push(around(px, py, step === 4 ? 17 : 9));
  const other = step === 4 ? otherPoint(svg) : null;
  if (other) out.push(around(other[0], other[1], 9));
  if (step >= 3) {
    for (const n of svg.querySelectorAll<SVGGElement>('g.sl-control')) {
      const d = select<SVGGElement, { t: number; v: number }>(n).datum();
      out.push(around(x(d.t), y(d.v), 15));
    }
  }
  if (step >= 2) {
    const a = x(lookup.t0);
    const at = a + (x(lookup.t1) - a) * lookup.u;
    const y0 = frame.height - frame.margin.bottom - 22;
    out.push({ x0: at - 8, y0: y0 - 14, x1: at + 8, y1: y0 });
  }
  if (svg.querySelector('g.sl-tangent') && spline.segmentCount <= 60) {
    for (let i = 0; i < spline.segmentCount; i++) {
      for (const [t, p] of handlesOf(spline, i).pts.slice(1, 3)) out.push(around(x(t), y(p), 7));
    }
  }
  for (const n of svg.querySelectorAll<SVGGElement>('g.sl-mistake-mark')) {
    const d = select<SVGGElement, MistakeLabelAt>(n).datum();
    out.push(around(d.x, d.y, d.r + 2));
  }
  if (state.views.includes('casteljau') && lookup.region === 'inside') {
    const levels = casteljauPoints(model);
    levels.slice(1).forEach((lv, j) => lv.forEach(([t, p]) => out.push(around(x(t), y(p), j + 2 === levels.length ? 10 : 7))));
  }
  for (const [mx, my] of overshootMarks(svg)) out.push(around(mx, my, 9));
  for (const [x0, y0, x1, y1] of outsideLines(svg)) {
    const steps = Math.ceil(Math.hypot(x1 - x0, y1 - y0) / 8);
    for (let k = 0; k <= steps; k++) out.push(around(x0 + ((x1 - x0) * k) / steps, y0 + ((y1 - y0) * k) / steps, 4));
  }
  return out;
}

/**
 * The straight dashed lines outside the keys (clamp's flat one, extrapolate's along the end slope):
 * a label on one reads as "p₂ = = =". A cycle's repeated curve is left to the labels, as the curve is.
 */
function outsideLines(svg: SVGSVGElement): [number, number, number, number][] {
  const lines: [number, number, number, number][] = [];
  for (const path of svg.querySelectorAll('g.sl-outside path.sl-outside-line')) {
    const m = /^M(-?[\d.]+),(-?[\d.]+)L(-?[\d.]+),(-?[\d.]+)$/.exec(path.getAttribute('d') ?? '');
    if (m) lines.push([Number(m[1]), Number(m[2]), Number(m[3]), Number(m[4])]);
  }
  return lines;
}

function fixed(node: SVGTextElement, size: number, bold: boolean): Item {
  return { node, width: textWidth(node.textContent!, size, bold), size, spots: [spotOf(node)], point: null, origin: [0, 0] };
}

/** The labels in priority order, each with its spots in order of preference. */
function itemsOf(svg: SVGSVGElement, model: PlotModel): Item[] {
  const { frame, lookup } = model;
  const { x, y, margin, height, width } = frame;
  const step = drawnStep(model);
  const items: Item[] = [];
  const tline = svg.querySelector<SVGTextElement>('text.sl-tline-label');
  if (text(tline)) items.push(fixed(tline, SIZE.tline, true));
  const layer = (n: number) => svg.querySelector(`g[data-layer-step="${n}"]`);
  // The ruler's end labels (u = 0, 1) repeat its ends: on a crowded plot they give way to a marker.
  if (step >= 2) for (const t of layer(2)!.querySelectorAll<SVGTextElement>('text.sl-ruler-end')) items.push({ ...fixed(t, SIZE.rulerEnd, false), optional: true });
  // A diagnosed mistake is what the student looks at now: its labels come before the steps'.
  for (const t of svg.querySelectorAll<SVGTextElement>('text.sl-mistake-label')) items.push(mistakeItem(t, model));
  const byStep: Record<number, () => void> = {
    1: () => {
      const t = layer(1)!.querySelector<SVGTextElement>('text.sl-interval-label');
      if (!text(t)) return;
      const px = x(lookup.t);
      const rows = [margin.top + 22, margin.top + 44, height - margin.bottom - 70, height - margin.bottom - 92, margin.top + 66];
      const spots = [spotOf(t)];
      for (const row of rows) spots.push({ ...spotOf(t), y: row }, { x: px + 12, y: row, anchor: 'start' }, { x: px - 12, y: row, anchor: 'end' });
      // A narrow plot may have none of those clear: then the clear spot nearest the interval's top.
      const near: [number, number] = [(x(lookup.t0) + x(lookup.t1)) / 2, margin.top + 22];
      items.push({ node: t, width: textWidth(t.textContent!, SIZE.interval), size: SIZE.interval, spots, point: null, near, origin: [0, 0] });
    },
    2: () => {
      const t = layer(2)!.querySelector<SVGTextElement>('text.sl-ruler-label');
      if (!text(t)) return;
      const s = spotOf(t);
      const y0 = height - margin.bottom - 22;
      items.push({ node: t, width: textWidth(t.textContent!, SIZE.ruler), size: SIZE.ruler, spots: spotsAround(s.x, y0 - 7, 9, SIZE.ruler, [s]), point: [s.x, y0 - 7], origin: [0, 0] });
    },
    3: () => {
      for (const n of layer(3)!.querySelectorAll<SVGGElement>('g.sl-control')) {
        const t = n.querySelector('text');
        if (!text(t)) continue;
        const d = select<SVGGElement, { t: number; v: number }>(n).datum();
        const cx = x(d.t);
        const cy = y(d.v);
        items.push({ node: t, width: textWidth(t.textContent!, SIZE.control), size: SIZE.control, spots: spotsAround(cx, cy, 13, SIZE.control, [spotOf(t, cx, cy)]), point: [cx, cy], near: [cx, cy], origin: [cx, cy] });
      }
    },
    4: () => {
      const t = layer(4)!.querySelector<SVGTextElement>('text.sl-result-label');
      if (!text(t)) return;
      const px = x(lookup.t);
      const py = y(lookup.p);
      items.push({ node: t, width: textWidth(t.textContent!, SIZE.result), size: SIZE.result, spots: spotsAround(px, py, 16, SIZE.result, [spotOf(t)]), point: [px, py], near: [px, py], origin: [0, 0] });
      const o = layer(4)!.querySelector<SVGTextElement>('text.sl-other-label');
      const at = otherPoint(svg);
      if (text(o) && at) {
        items.push({ node: o, width: textWidth(o.textContent!, SIZE.other), size: SIZE.other, spots: spotsAround(at[0], at[1], 8, SIZE.other, [spotOf(o)]), point: at, near: at, origin: [0, 0] });
      }
    },
  };
  // The current step's labels first, then the story so far backwards.
  for (let n = step; n >= 1; n--) byStep[n]!();
  for (const n of svg.querySelectorAll<SVGGElement>('g.sl-key')) {
    const t = n.querySelector('text');
    if (!text(t)) continue;
    const d = select<SVGGElement, { k: Key }>(n).datum();
    const kx = x(d.k.t);
    const ky = y(d.k.p);
    items.push({ node: t, width: textWidth(t.textContent!, SIZE.key), size: SIZE.key, spots: spotsAround(kx, ky, 8, SIZE.key, [spotOf(t, kx, ky)]), point: [kx, ky], near: [kx, ky], origin: [kx, ky] });
  }
  for (const t of svg.querySelectorAll<SVGTextElement>('text.sl-outside-label')) {
    if (!text(t)) continue;
    const s = spotOf(t);
    const spots = [s, { ...s, y: s.y + 22 }, { ...s, y: s.y + 44 }, { ...s, y: height - margin.bottom - 70 }];
    items.push({ node: t, width: textWidth(t.textContent!, SIZE.outside, false), size: SIZE.outside, spots, point: null, origin: [0, 0], optional: true });
  }
  const legend = svg.querySelector<SVGGElement>('g.sl-legend');
  if (legend) {
    // The legend's origin is its text's baseline start, with the square to the left of it.
    const w = textWidth(legend.textContent ?? '', SIZE.legend, false) + 20;
    const left = margin.left + 12;
    const right = width - margin.right - w - 8;
    const spots: Spot[] = [];
    for (const row of [height - margin.bottom - 46, margin.top + 20, margin.top + 44, height - margin.bottom - 92]) {
      spots.push({ x: right, y: row, anchor: 'start' }, { x: left, y: row, anchor: 'start' });
    }
    items.push({ node: legend, width: w, size: SIZE.legend, spots, point: null, origin: [0, 0], optional: true, group: true });
  }
  // compare='s overshoot marks (why/compare.ts), last and optional: the compare table has the amounts.
  for (const [mx, my, g] of overshootMarks(svg)) {
    const t = g.querySelector<SVGTextElement>('text');
    if (!text(t)) continue;
    const size = SIZE.overshoot;
    items.push({ node: t, width: textWidth(t.textContent!, size, false), size, spots: spotsAround(mx, my, 7, size), point: [mx, my], near: [mx, my], origin: [mx, my], optional: true });
  }
  return items;
}

/** A mark's label beside the point it names; the segment's along the bottom or the top of the plot, inside it. */
function mistakeItem(t: SVGTextElement, { frame }: PlotModel): Item {
  const d = select<SVGTextElement, MistakeLabelAt>(t).datum();
  const width = textWidth(t.textContent ?? '', SIZE.mistake);
  const size = SIZE.mistake;
  if (d.r > 0) return { node: t, width, size, spots: spotsAround(d.x, d.y, d.r, size, [spotOf(t)]), point: [d.x, d.y], near: [d.x, d.y], origin: [0, 0] };
  const { margin, height } = frame;
  const rows = [d.y, d.y - 22, margin.top + 22, margin.top + 44];
  const spots = rows.map((row): Spot => ({ x: d.x, y: row, anchor: 'middle' }));
  return { node: t, width, size, spots, point: null, near: [d.x, height - margin.bottom - 12], origin: [0, 0] };
}

/** Only a changed value is written: a t move leaves the keys' labels (and their layer) untouched. */
function set(node: Element, name: string, value: string): void {
  if (node.getAttribute(name) !== value) node.setAttribute(name, value);
}

/** Place every label on the plot; labels moved away from their point get a leader line in `leaders`. */
export function arrangeLabels(svg: SVGSVGElement, model: PlotModel, leaders: Group): void {
  const { frame } = model;
  const bounds = { x0: frame.margin.left + 2, y0: 2, x1: frame.width - 2, y1: frame.height - frame.margin.bottom };
  const items = itemsOf(svg, model);
  const spots = placeLabels(items, markersOf(svg, model), bounds);
  const lines: [number, number, number, number][] = [];
  items.forEach((item, k) => {
    const spot = spots[k];
    item.node.classList.toggle('sl-label-crowded', spot === null);
    if (!spot) return;
    const [ox, oy] = item.origin;
    if (item.group) set(item.node, 'transform', `translate(${spot.x},${spot.y})`);
    else {
      set(item.node, 'x', String(spot.x - ox));
      set(item.node, 'y', String(spot.y - oy));
      set(item.node, 'text-anchor', spot.anchor);
    }
    if (spot.leader && item.point) {
      // From the point to the nearest point of the label's box.
      const b = textBox(spot, item.width, item.size);
      const [px, py] = item.point;
      lines.push([px, py, Math.min(Math.max(px, b.x0), b.x1), Math.min(Math.max(py, b.y0), b.y1)]);
    }
  });
  leaders
    .selectAll('line')
    .data(lines)
    .join('line')
    .attr('class', 'sl-leader')
    .attr('x1', (d) => d[0])
    .attr('y1', (d) => d[1])
    .attr('x2', (d) => d[2])
    .attr('y2', (d) => d[3]);
}
