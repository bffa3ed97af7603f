import { el } from '../kit/dom';
import { isNarrow } from '../kit/narrow';
import { axisBottom, axisLeft } from 'd3-axis';
import type { ContinuityJoin, Spline } from '../../spline/core';
import { jumpReason } from './continuity-words';
import { hookElement } from '../steps/content';
import { formatDecimal, formatText } from '../format';
import type { PlotModel } from '../model';
import { exactJumps, jumpText, jumpValue, makeSvg, negligible, r2, type WhyView } from './common';
import { linearScale, niceDomain, padDomain, valueExtent, type LinearScale } from '../plot/scale';

type Order = 1 | 2;

/** One piece of dp/dt (or d²p/dt²) over a segment, in (t, value): a quadratic Q or a line. */
interface Piece {
  t0: number;
  t1: number;
  /** Value at the start, the Q control value (quadratics only), value at the end. */
  v0: number;
  vc: number | null;
  v1: number;
}

const NAMES = { 1: 'dp/dt', 2: 'd²p/dt²' } as const;

const at = (spline: Spline, order: Order, t: number, side?: 'left' | 'right') =>
  order === 1 ? spline.derivative(t, side) : spline.secondDerivative(t, side);

/**
 * Segment i of dp/dt is a quadratic in u, and t = t_i + u·h is linear in u, so in (t, dp/dt) it
 * is exactly the quadratic Bezier through its end values whose control value is
 * 2·q(½) − (q(0) + q(1))/2 (since q(½) = (q0 + 2q1 + q2)/4). The ends are the math module's
 * one-sided limits, so the drawn steps at keys are exactly the jumps it reports.
 * d²p/dt² of a cubic is linear in u: a straight line per segment. Linear has flat pieces.
 */
export function piecesOf(spline: Spline, order: Order): Piece[] {
  const keys = spline.keys;
  const pieces: Piece[] = [];
  const { interpolation } = spline.options;
  // A B-spline's pieces are not the key intervals and its time is a cubic of u: its derivatives are
  // drawn as quadratics through three of the math's values on eighths of each interval.
  const bSpline = interpolation === 'b-spline';
  const quadratic = bSpline || (order === 1 && (interpolation === 'catmull-rom' || interpolation === 'natural'));
  const parts = bSpline ? 8 : 1;
  for (let i = 0; i + 1 < keys.length; i++) {
    for (let k = 0; k < parts; k++) {
      const t0 = keys[i]!.t + ((keys[i + 1]!.t - keys[i]!.t) * k) / parts;
      const t1 = k + 1 === parts ? keys[i + 1]!.t : keys[i]!.t + ((keys[i + 1]!.t - keys[i]!.t) * (k + 1)) / parts;
      const v0 = at(spline, order, t0, 'right');
      const v1 = at(spline, order, t1, 'left');
      const vc = quadratic ? 2 * at(spline, order, t0 + (t1 - t0) / 2) - (v0 + v1) / 2 : null;
      pieces.push({ t0, t1, v0, vc, v1 });
    }
  }
  return pieces;
}

function pathOf(pieces: readonly Piece[], x: LinearScale, y: LinearScale): string {
  return pieces
    .map((s) =>
      s.vc === null
        ? `M${r2(x(s.t0))},${r2(y(s.v0))}L${r2(x(s.t1))},${r2(y(s.v1))}`
        : `M${r2(x(s.t0))},${r2(y(s.v0))}Q${r2(x((s.t0 + s.t1) / 2))},${r2(y(s.vc))} ${r2(x(s.t1))},${r2(y(s.v1))}`,
    )
    .join('');
}

const jumpOf = (j: ContinuityJoin, order: Order) => (order === 1 ? j.slopeJump : j.curvatureJump);
const exactJumpOf = (spline: Spline, j: ContinuityJoin, order: Order) => {
  const x = exactJumps(spline, j);
  return x ? (order === 1 ? x.slope : x.curvature) : null;
};

/** The words under the plot: where the derivative jumps, or that it does not. */
function sentence(spline: Spline, order: Order, joins: readonly ContinuityJoin[], scale: number): (Node | string)[] {
  const name = NAMES[order];
  const jumps = joins.filter((j) => !negligible(jumpOf(j, order), scale));
  const hooks = joins.map((j) => {
    const v = jumpOf(j, order);
    const el = hookElement(order === 1 ? 'slope-jump' : 'curvature-jump', jumpValue(v, scale), jumpText(v, scale, exactJumpOf(spline, j, order)));
    el.dataset.key = String(j.key);
    return el;
  });
  // A B-spline's pieces join between keys (at its knots), every other scheme's at the keys.
  const at = spline.options.interpolation === 'b-spline' ? 'join' : 'key';
  if (joins.length === 0) return [`${name}: there is no interior ${at}, so nothing can jump.`];
  if (jumps.length === 0) {
    const rung = order === 1 ? 'C1: the slopes meet' : 'C2: the second derivatives meet too';
    const hidden = el('span', 'sl-visually-hidden');
    hidden.append(...hooks);
    return [`${name} is continuous at every ${at} (${rung}).`, hidden];
  }
  const out: (Node | string)[] = [];
  const shown = new Set(jumps.slice(0, 6).map((j) => j.key));
  joins.forEach((j, k) => {
    if (!shown.has(j.key)) return;
    out.push(out.length === 0 ? `${name} jumps by ` : ', by ', hooks[k]!, ` at t = ${formatText(j.t)}`);
  });
  if (jumps.length > 6) out.push(`, and at ${jumps.length - 6} more ${at}s`);
  const rest = el('span', 'sl-visually-hidden');
  rest.append(...hooks.filter((_, k) => !shown.has(joins[k]!.key)));
  out.push(rest);
  const handles = spline.keys.flatMap((k, i) => (k.handles && k.handles !== 'auto' ? [i] : []));
  const why = jumpReason(spline.options, order, joins, jumps, handles);
  out.push(`${why}`);
  return out;
}

/**
 * dp/dt (order 1) or d²p/dt² (order 2) under the main plot, on its x scale and margins, so each
 * key lines up with the key above it. Jumps at keys are drawn as a closed dot (the value at the
 * key, from the segment that starts there) and an open ring (the limit from the left).
 */
export function createDerivativePlot(order: Order): WhyView<PlotModel> {
  const root = el('figure', `sl-why sl-derivative sl-derivative-${order}`);
  const plot = order === 1 ? 'derivative' : 'second-derivative';
  const { svg, desc } = makeSvg(root, plot, `${NAMES[order]} over time t`);
  const caption = el('figcaption', 'sl-why-caption');
  root.append(caption);
  const gGrid = svg.append('g').attr('class', 'sl-grid');
  const gKeys = svg.append('g').attr('class', 'sl-d-keys');
  const gAxes = svg.append('g').attr('class', 'sl-d-axes');
  const gCurve = svg.append('g').attr('class', 'sl-d-curve');
  const gTime = svg.append('g').attr('class', 'sl-d-time');
  let y = linearScale([0, 1], [0, 1]);
  let height = 0;
  let scale = 1;

  function render(model: PlotModel): void {
    const { spline, frame } = model;
    const { x, width, margin } = frame;
    const narrow = isNarrow(width);
    height = narrow ? 190 : 220;
    const top = 36;
    const bottom = 40;
    const pieces = spline.keys.length > 1 ? piecesOf(spline, order) : [];
    const [lo, hi] = x.domain() as [number, number];
    const before = at(spline, order, lo);
    const after = at(spline, order, hi);
    const values = [0, before, after, ...pieces.flatMap((s) => [s.v0, s.v1, ...(s.vc === null ? [] : [s.vc])])].filter(Number.isFinite);
    const [min, max] = valueExtent(values);
    y = linearScale(niceDomain(padDomain([min, max], 0.15)), [height - bottom, top]);
    scale = Math.max(Math.abs(min), Math.abs(max));
    svg.attr('width', width).attr('height', height);

    const yTicks = y.ticks(4);
    gGrid
      .selectAll('line')
      .data(yTicks)
      .join('line')
      .attr('class', (d) => (d === 0 ? 'sl-zero' : null))
      .attr('x1', margin.left)
      .attr('x2', width - margin.right)
      .attr('y1', (d) => y(d))
      .attr('y2', (d) => y(d));
    const fmt = (d: unknown) => formatDecimal(Number(d));
    const xTicks = Math.max(3, Math.floor((width - margin.left - margin.right) / 90));
    gAxes
      .selectAll<SVGGElement, null>('g.sl-axis-x')
      .data([null])
      .join('g')
      .attr('class', 'sl-axis sl-axis-x')
      .attr('transform', `translate(0,${height - bottom})`)
      .call(axisBottom(x).ticks(xTicks).tickFormat(fmt).tickSizeOuter(0));
    gAxes
      .selectAll<SVGGElement, null>('g.sl-axis-y')
      .data([null])
      .join('g')
      .attr('class', 'sl-axis sl-axis-y')
      .attr('transform', `translate(${margin.left},0)`)
      .call(axisLeft(y).ticks(4).tickFormat(fmt).tickSizeOuter(0));
    gAxes
      .selectAll('text.sl-axis-name')
      .data([NAMES[order]])
      .join('text')
      .attr('class', 'sl-axis-name')
      .attr('x', margin.left - 10)
      .attr('y', top - 14)
      .attr('text-anchor', 'end')
      .text((d) => d);

    // Keys: a dotted guide at each key time, as in the plot above.
    gKeys
      .selectAll('line')
      .data(spline.keys.length <= 200 ? spline.keys : [])
      .join('line')
      .attr('x1', (k) => x(k.t))
      .attr('x2', (k) => x(k.t))
      .attr('y1', top)
      .attr('y2', height - bottom);

    // Outside the keys: the rule's derivative (0 for clamp, the end slope for extrapolate), dashed.
    const outside = [
      { from: lo, to: spline.start, v: before },
      { from: spline.end, to: hi, v: after },
    ].filter((s) => s.to > s.from);
    gCurve
      .selectAll('path.sl-d-outside')
      .data(outside)
      .join('path')
      .attr('class', 'sl-d-outside')
      .attr('d', (s) => `M${r2(x(s.from))},${r2(y(s.v))}H${r2(x(s.to))}`);
    gCurve.selectAll('path.sl-d-line').data([null]).join('path').attr('class', 'sl-d-line').attr('d', pathOf(pieces, x, y));

    // Jumps: closed dot = the value at the key (segment step 1 picks), open ring = the left limit.
    const joins = spline.keys.length <= 2000 ? spline.continuity() : [];
    const jumps = joins.filter((j) => !negligible(jumpOf(j, order), scale) && negligible(j.valueJump, 1));
    const marks = jumps.flatMap((j) => [
      { t: j.t, v: at(spline, order, j.t, 'left'), open: true },
      { t: j.t, v: at(spline, order, j.t, 'right'), open: false },
    ]);
    gCurve
      .selectAll('circle')
      .data(marks)
      .join('circle')
      .attr('class', (m) => (m.open ? 'sl-d-open' : 'sl-d-closed'))
      .attr('cx', (m) => x(m.t))
      .attr('cy', (m) => y(m.v))
      .attr('r', 6.5);
    // Labels only where they have room; the caption below always names every jump.
    const roomy = jumps.every((j, k) => k === 0 || x(j.t) - x(jumps[k - 1]!.t) >= 150);
    const labels = jumps.length <= 12 && roomy ? jumps : [];
    gCurve
      .selectAll('text.sl-d-jump')
      .data(labels)
      .join('text')
      .attr('class', 'sl-d-jump')
      .attr('x', (j) => (x(j.t) > width - 150 ? x(j.t) - 10 : x(j.t) + 10))
      .attr('text-anchor', (j) => (x(j.t) > width - 150 ? 'end' : 'start'))
      .attr('y', (j) => {
        const a = y(at(spline, order, j.t, 'left'));
        const b = y(at(spline, order, j.t, 'right'));
        return Math.max(top + 16, Math.min(a, b) - 12);
      })
      .text((j) => `jump ${jumpText(jumpOf(j, order), scale, exactJumpOf(spline, j, order))}`);
    caption.replaceChildren(...sentence(spline, order, joins, scale));
    desc.text(caption.textContent ?? '');
    renderLookup(model);
  }

  function renderLookup(model: PlotModel): void {
    const { spline, frame, lookup } = model;
    const t = lookup.t;
    const v = at(spline, order, t);
    const tx = frame.x(t);
    gTime.selectAll('line').data([null]).join('line').attr('class', 'sl-tline').attr('x1', tx).attr('x2', tx).attr('y1', 36).attr('y2', height - 40);
    gTime.selectAll('circle').data([null]).join('circle').attr('class', 'sl-point').attr('cx', tx).attr('cy', y(v)).attr('r', 7);
    // The current value above the plot, beside the t line (the jump labels live inside it).
    const right = tx > frame.width - 200;
    gTime
      .selectAll('text')
      .data([null])
      .join('text')
      .attr('class', 'sl-tline-label')
      .attr('x', tx + (right ? -10 : 10))
      .attr('text-anchor', right ? 'end' : 'start')
      .attr('y', 22)
      .attr('data-trace', order === 1 ? 'dpdt' : 'd2pdt2')
      .attr('data-value', String(v))
      .text(`${NAMES[order]} ${jumpText(v, scale).startsWith('≈') ? '' : '= '}${jumpText(v, scale)}`);
  }

  return { root, render, renderLookup };
}
