import { el } from '../kit/dom';
import { holdContinuity, type ContinuityJoin, type Rational, type Key, type Spline } from '../../spline/core';
import { formatText } from '../format';
import type { PlotModel } from '../model';
import { curvePath } from '../plot/curve';
import { hookElement } from '../steps/content';
import { exactJumps, jumpText, jumpValue, makeSvg, negligible, r2, type Svg, type WhyView } from './common';
import { linearScale, padDomain, valueExtent } from '../plot/scale';
import { cubicPanel, g1Keys } from './continuity-words';

type Kind = 'hold' | 'linear' | 'catmull-rom' | 'natural' | 'b-spline';

const PANELS: { kind: Kind; title: string; words: string }[] = [
  {
    kind: 'hold',
    title: 'No continuity: hold',
    words: 'Each segment its own polynomial: p = pᵢ (degree 0), held until the next key. The pieces do not meet: the value jumps at every key, the last one included.',
  },
  { kind: 'linear', title: 'C0: linear', words: 'Positions meet, slopes do not: a corner at each key.' },
  { kind: 'catmull-rom', title: 'C1: Catmull-Rom', words: 'Positions and slopes meet; the second derivative still jumps.' },
];

interface Drawn {
  kind: Kind;
  joins: ContinuityJoin[];
  spline: Spline | null;
}

/** One join in words, with the hooks: "key 1, t = 2: Δp = 0, Δp′ = −3". */
function joinItem(kind: Kind, j: ContinuityJoin, spline: Spline | null, scales: { p: number; d: number; dd: number }, g1: readonly number[] = []): HTMLLIElement {
  const li = el('li', 'sl-join');
  li.dataset.key = String(j.key);
  if (j.seam) li.dataset.seam = j.seam;
  if (j.geometric) li.dataset.geometric = j.geometric;
  const exact = spline ? exactJumps(spline, j) : null;
  const hook = (name: string, v: number, s: number, x: Rational | null) => {
    const el = hookElement(name, jumpValue(v, s), jumpText(v, s, x));
    el.dataset.key = String(j.key);
    return el;
  };
  // A B-spline's joins lie between the keys: `key` numbers the join (segment key − 1 meets segment key).
  const where = j.seam ? `seam (t = ${formatText(j.t)})` : kind === 'b-spline' ? `join ${j.key} (t = ${formatText(Number(j.t.toPrecision(6)))})` : `key ${j.key} (t = ${formatText(j.t)})`;
  li.append(`${where}: Δp = `, hook('value-jump', j.valueJump, scales.p, exact?.value ?? null));
  if (kind !== 'hold') li.append(', Δp′ = ', hook('slope-jump', j.slopeJump, scales.d, exact?.slope ?? null));
  if (kind !== 'hold' && kind !== 'linear') li.append(', Δp″ = ', hook('curvature-jump', j.curvatureJump, scales.dd, exact?.curvature ?? null));
  const rung = kind === 'hold' ? (j.order === 'none' ? 'jump' : 'meets') : j.order === 'none' ? 'jump' : j.order;
  li.append(el('span', `sl-join-order is-${rung.toLowerCase()}`, rung === 'jump' ? ' ✗ no continuity' : ` ✓ ${rung}`));
  if (g1.includes(j.key)) li.append(el('span', 'sl-join-order is-g1', ' (G1: the handles differ in length)'));
  return li;
}

/**
 * The lecture's ladder (§1) on the current keys: hold (no continuity), linear (C0) and
 * Catmull-Rom (C1, with the figure's tangent rule), side by side on the same scales, each join
 * marked and its jumps, right minus left, printed from the math module's continuity reports.
 */
export function createContinuityGallery(): WhyView<PlotModel> {
  const root = el('section', 'sl-why sl-continuity');
  root.dataset.plot = 'continuity';
  root.append(el('h3', 'sl-why-title', 'Continuity of curves: the same keys three ways'));
  const row = el('div', 'sl-gallery');
  root.append(row);
  const panels = PANELS.map((p) => {
    const fig = el('figure', 'sl-gallery-panel');
    fig.dataset.kind = p.kind;
    fig.append(el('h4', 'sl-gallery-title', p.title));
    const { svg } = makeSvg(fig, `continuity-${p.kind}`, p.title);
    const words = el('p', 'sl-why-words', p.words);
    const list = el('ul', 'sl-joins');
    fig.append(words, list);
    row.append(fig);
    return { ...p, fig, svg, words, list };
  });

  function render(model: PlotModel): void {
    const keys: readonly Key[] = model.spline.keys;
    const { linear, cubic } = model.compare;
    const cubicJoins = cubic.continuity();
    const handles = cubic.keys.flatMap((k, i) => (k.handles && k.handles !== 'auto' ? [i] : []));
    const third = cubicPanel(cubic.options, cubicJoins, handles);
    const g1 = g1Keys(cubicJoins, handles);
    const drawn: Drawn[] = [];
    drawn.push({ kind: 'hold', joins: holdContinuity(keys), spline: null });
    drawn.push({ kind: 'linear', joins: linear.continuity(), spline: linear });
    drawn.push({ kind: third.kind, joins: cubicJoins, spline: cubic });

    // Shared scales: the Bezier stays inside its control points, so they bound all three.
    const ps = keys.map((k) => k.p);
    for (let i = 0; i < cubic.segmentCount && i < 2000; i++) ps.push(...cubic.controls(i));
    const [lo, hi] = valueExtent(ps);
    const slopes = drawn.flatMap((d) => d.joins.map((j) => Math.abs(j.slopeJump)));
    const scales = { p: Math.max(Math.abs(lo), Math.abs(hi)), d: Math.max(1, ...slopes), dd: Math.max(1, ...drawn.flatMap((d) => d.joins.map((j) => Math.abs(j.curvatureJump)))) };
    const start = keys[0]!.t;
    const end = keys[keys.length - 1]!.t;
    const width = Math.max(200, Math.min(420, Math.floor((row.clientWidth || 900) / (row.clientWidth > 620 ? 3 : 1)) - 12));
    const height = 190;
    const m = { top: 16, right: 14, bottom: 16, left: 14 };
    const x = linearScale(padDomain([start, end], 0.04), [m.left, width - m.right]);
    const y = linearScale(padDomain([lo, hi], 0.1), [height - m.bottom, m.top]);

    panels.forEach((panel, k) => {
      const d = drawn[k]!;
      const svg: Svg = panel.svg;
      svg.attr('width', width).attr('height', height).attr('viewBox', `0 0 ${width} ${height}`);
      const path =
        d.kind === 'hold'
          ? keys.slice(0, -1).map((key, i) => `M${r2(x(key.t))},${r2(y(key.p))}H${r2(x(keys[i + 1]!.t))}`).join('') +
            (keys.length > 1 ? '' : `M${r2(x(start))},${r2(y(keys[0]!.p))}h1`)
          : curvePath(d.spline!, { x, y });
      svg.selectAll('path.sl-gallery-curve').data([null]).join('path').attr('class', `sl-gallery-curve is-${d.kind}`).attr('d', path);
      // The join marks: for hold a dashed gap from the left piece's end (open ring) to the key.
      const few = keys.length <= 60;
      // The hold jumps at the last key too (its piece ends there at p_{n−1}), though no segment follows.
      const lastJump = keys.length > 1 ? [{ key: keys.length - 1, t: end, valueJump: keys[keys.length - 1]!.p - keys[keys.length - 2]!.p }] : [];
      const gaps = d.kind === 'hold' && few ? [...d.joins, ...lastJump].filter((j) => !negligible(j.valueJump, scales.p)) : [];
      svg
        .selectAll('line.sl-gallery-gap')
        .data(gaps)
        .join('line')
        .attr('class', 'sl-gallery-gap')
        .attr('x1', (j) => x(j.t))
        .attr('x2', (j) => x(j.t))
        .attr('y1', (j) => y(keys[j.key - 1]!.p))
        .attr('y2', (j) => y(keys[j.key]!.p));
      svg
        .selectAll('circle.sl-gallery-open')
        .data(gaps)
        .join('circle')
        .attr('class', 'sl-gallery-open')
        .attr('cx', (j) => x(j.t))
        .attr('cy', (j) => y(keys[j.key - 1]!.p))
        .attr('r', 5);
      svg
        .selectAll('circle.sl-gallery-key')
        .data(few ? keys : [])
        .join('circle')
        .attr('class', 'sl-gallery-key')
        .attr('cx', (key) => x(key.t))
        .attr('cy', (key) => y(key.p))
        .attr('r', 5.5);
      // Each interior join marked by its number, so the list below can be matched to it.
      svg
        .selectAll('text.sl-gallery-join')
        .data(few && keys.length <= 12 ? d.joins.filter((j) => !j.seam) : [])
        .join('text')
        .attr('class', 'sl-gallery-join')
        .attr('x', (j) => x(j.t))
        .attr('y', (j) => {
          const at = y(joinValue(d, j, keys));
          return at > height / 2 ? at - 12 : at + 24;
        })
        .attr('text-anchor', 'middle')
        .text((j) => String(j.key));
      const items = d.joins.slice(0, 12).map((j) => joinItem(d.kind, j, d.spline, scales, k === 2 ? g1 : []));
      if (d.joins.length === 0) items.push(el('li', 'sl-join', 'no interior key: nothing to join'));
      if (d.joins.length > 12) items.push(el('li', 'sl-join', `… and ${d.joins.length - 12} more joins`));
      panel.list.replaceChildren(...items);
      if (k === 2) {
        panel.fig.dataset.kind = third.kind;
        panel.fig.dataset.order = third.order ?? '';
        // The image's name says what its heading says.
        panel.fig.querySelector('h4')!.textContent = third.title;
        panel.fig.querySelector('svg > title')!.textContent = third.title;
        panel.words.textContent = third.words;
      }
    });
  }

  return { root, render, renderLookup: () => undefined };
}

/** Where a join's number goes: at its key, or for a B-spline (joins between the keys) on the curve. */
function joinValue(d: Drawn, j: ContinuityJoin, keys: readonly Key[]): number {
  return d.kind === 'b-spline' && d.spline ? d.spline.evaluate(j.t) : keys[j.key]?.p ?? 0;
}
