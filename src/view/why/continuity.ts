import { el } from '../kit/dom';
import { holdContinuity, type ContinuityJoin, type Rational, type Key, type Spline } from '../../spline';
import { formatText } from '../format';
import type { PlotModel } from '../model';
import { curvePath } from '../plot/curve';
import { hookElement } from '../steps/content';
import { exactJumps, jumpText, jumpValue, makeSvg, negligible, r2, type Svg, type WhyView } from './common';
import { linearScale, padDomain, valueExtent } from '../plot/scale';

type Kind = 'hold' | 'linear' | 'catmull-rom';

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
function joinItem(kind: Kind, j: ContinuityJoin, spline: Spline | null, scales: { p: number; d: number; dd: number }): HTMLLIElement {
  const li = el('li', 'sl-join');
  li.dataset.key = String(j.key);
  const exact = spline ? exactJumps(spline, j) : null;
  const hook = (name: string, v: number, s: number, x: Rational | null) => {
    const el = hookElement(name, jumpValue(v, s), jumpText(v, s, x));
    el.dataset.key = String(j.key);
    return el;
  };
  li.append(`key ${j.key} (t = ${formatText(j.t)}): Δp = `, hook('value-jump', j.valueJump, scales.p, exact?.value ?? null));
  if (kind !== 'hold') li.append(', Δp′ = ', hook('slope-jump', j.slopeJump, scales.d, exact?.slope ?? null));
  if (kind === 'catmull-rom') li.append(', Δp″ = ', hook('curvature-jump', j.curvatureJump, scales.dd, exact?.curvature ?? null));
  const rung = kind === 'hold' ? (j.order === 'none' ? 'jump' : 'meets') : j.order === 'none' ? 'jump' : j.order;
  li.append(el('span', `sl-join-order is-${rung.toLowerCase()}`, rung === 'jump' ? ' ✗ no continuity' : ` ✓ ${rung}`));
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
    const tangents = model.state.tangents;
    const { linear, catmullRom: cubic } = model.compare;
    const drawn: Drawn[] = [];
    drawn.push({ kind: 'hold', joins: holdContinuity(keys), spline: null });
    drawn.push({ kind: 'linear', joins: linear.continuity(), spline: linear });
    drawn.push({ kind: 'catmull-rom', joins: cubic.continuity(), spline: cubic });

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
        .data(few && keys.length <= 12 ? d.joins : [])
        .join('text')
        .attr('class', 'sl-gallery-join')
        .attr('x', (j) => x(j.t))
        .attr('y', (j) => (y(keys[j.key]!.p) > height / 2 ? y(keys[j.key]!.p) - 12 : y(keys[j.key]!.p) + 24))
        .attr('text-anchor', 'middle')
        .text((j) => String(j.key));
      const items = d.joins.slice(0, 12).map((j) => joinItem(d.kind, j, d.spline, scales));
      if (d.joins.length === 0) items.push(el('li', 'sl-join', 'no interior key: nothing to join'));
      if (d.joins.length > 12) items.push(el('li', 'sl-join', `… and ${d.joins.length - 12} more joins`));
      panel.list.replaceChildren(...items);
      if (d.kind === 'catmull-rom') {
        const c1 = d.joins.every((j) => j.order === 'C1' || j.order === 'C2');
        const title = c1 ? 'C1: Catmull-Rom' : 'Catmull-Rom: C1 in u, not in t';
        // The image's name says what its heading says.
        panel.fig.querySelector('h4')!.textContent = title;
        panel.fig.querySelector('svg > title')!.textContent = title;
        panel.words.textContent = c1
          ? `Positions and slopes meet${tangents === 'time-scaled' ? ' (time-scaled tangents)' : ''}; the second derivative still jumps.`
          : 'The lecture’s tangents are slopes per segment; with uneven key times the slopes in t differ at the keys. Time-scaled tangents make it C1 in t.';
      }
    });
  }

  return { root, render, renderLookup: () => undefined };
}
