import { el } from '../kit/dom';
import { select } from 'd3-selection';
import { formatText, toNumber } from '../format';
import { lookupNumbers, type PlotModel } from '../model';
import { hookElement } from '../steps/content';
import { casteljauPoints } from './casteljau-points';
import { makeSvg, r2, type WhyView } from './common';
import { linearScale } from '../plot/scale';

/**
 * Inside step 4: de Casteljau's construction at u drawn on the main plot (each level blends
 * neighbours of the level above by (1 − u, u), down to p(u)), and the Bernstein basis on
 * u ∈ [0, 1] with the weights at u, the very numbers step 4 multiplies the control points by.
 */
export function createCasteljauView(mainPlot: SVGSVGElement): WhyView<PlotModel> {
  const overlay = select(mainPlot).append('g').attr('class', 'sl-casteljau').attr('data-layer', 'casteljau');
  const root = el('section', 'sl-why sl-casteljau-view');
  root.append(el('h3', 'sl-why-title', 'Inside step 4: de Casteljau and the Bernstein weights'));
  const figure = el('figure', 'sl-basis-figure');
  const { svg, desc } = makeSvg(figure, 'casteljau', 'The Bernstein basis on u from 0 to 1, with the weights at u');
  const words = el('p', 'sl-why-words');
  const weights = el('p', 'sl-why-numbers');
  figure.append(weights, words);
  root.append(figure);
  const W = 420;
  const H = 250;
  const m = { top: 20, right: 20, bottom: 40, left: 52 };
  const x = linearScale([0, 1], [m.left, W - m.right]);
  const y = linearScale([0, 1], [H - m.bottom, m.top]);
  svg.attr('viewBox', `0 0 ${W} ${H}`).attr('width', W).attr('height', H);
  const axes = svg.append('g').attr('class', 'sl-basis-axes');
  axes.append('path').attr('class', 'sl-basis-frame').attr('d', `M${x(0)},${y(1)}V${y(0)}H${x(1)}`);
  for (const [v, label] of [[0, '0'], [1, '1']] as const) {
    axes.append('text').attr('class', 'sl-basis-tick').attr('x', x(v)).attr('y', y(0) + 24).attr('text-anchor', 'middle').text(label);
    axes.append('text').attr('class', 'sl-basis-tick').attr('x', x(0) - 10).attr('y', y(v) + 6).attr('text-anchor', 'end').text(label);
  }
  axes.append('text').attr('class', 'sl-axis-name').attr('x', x(1)).attr('y', H - 4).attr('text-anchor', 'end').text('u');
  const curves = svg.append('g');
  const marks = svg.append('g');
  let degree = -1;

  function drawBasis(n: number): void {
    degree = n;
    // B_k is the Bezier whose control values are 1 at k and 0 elsewhere, at u = 0, 1/n, …, 1: exact C (or L).
    const paths = Array.from({ length: n + 1 }, (_, k) => {
      const pts = Array.from({ length: n + 1 }, (_, j) => `${r2(x(j / n))},${r2(y(j === k ? 1 : 0))}`);
      return n === 3 ? `M${pts[0]}C${pts[1]} ${pts[2]} ${pts[3]}` : `M${pts.join('L')}`;
    });
    // Each curve named where it peaks (B_k is largest at u = k/n), so colour is not the only key.
    curves.selectAll('text').data(paths).join('text').attr('class', (_, k) => `sl-basis-name is-b${k}`)
      .attr('x', (_, k) => x(k / n) + (k === 0 ? 8 : k === n ? -8 : 0)).attr('text-anchor', (_, k) => (k === 0 ? 'start' : k === n ? 'end' : 'middle'))
      .attr('y', (_, k) => y(n === 3 && k > 0 && k < 3 ? 4 / 9 : 1) - 8).text((_, k) => `B${k}`);
    curves.selectAll('path').data(paths).join('path').attr('class', (_, k) => `sl-basis-curve is-b${k}`).attr('d', (d) => d);
  }

  function render(model: PlotModel): void {
    renderLookup(model);
  }

  function renderLookup(model: PlotModel): void {
    const { lookup: l, frame } = model;
    const n = l.controls.length - 1;
    if (n !== degree) drawBasis(n);
    const nums = lookupNumbers(model);
    const u = toNumber(nums.u);
    // Weights: the same (exact where possible) numbers step 4 prints.
    const ws = nums.weights.map(toNumber);
    marks.selectAll('line').data([u]).join('line').attr('class', 'sl-tline').attr('x1', x(u)).attr('x2', x(u)).attr('y1', y(0)).attr('y2', y(1));
    marks.selectAll('circle').data(ws).join('circle').attr('class', (_, k) => `sl-basis-mark is-b${k}`).attr('cx', x(u)).attr('cy', (w) => y(w)).attr('r', 7);
    const order = ws.map((w, k) => ({ w, k })).sort((a, b) => b.w - a.w);
    const ys: number[] = [];
    for (const o of order) {
      let yy = y(o.w) + 6;
      while (ys.some((v) => Math.abs(v - yy) < 20)) yy += 20;
      ys[o.k] = yy;
    }
    const right = x(u) > W - 110;
    marks.selectAll('text').data(ws).join('text').attr('class', (_, k) => `sl-basis-label is-b${k}`)
      .attr('x', x(u) + (right ? -12 : 12)).attr('text-anchor', right ? 'end' : 'start').attr('y', (_, k) => Math.min(H - m.bottom - 2, ys[k]!))
      .text((_, k) => `B${k} = ${formatText(nums.weights[k]!)}`);
    weights.replaceChildren(
      `u = ${formatText(nums.u)}: weights `,
      ...nums.weights.flatMap((w, k) => {
        const el = hookElement('weight', String(toNumber(w)), formatText(w));
        el.dataset.index = String(k);
        return k === 0 ? [el] : [', ', el];
      }),
      ` (sum 1); p = ${formatText(nums.p)}`,
    );
    words.textContent = n === 3
      ? 'On the plot: the control polygon b0–b3 (short dashes), then the points that split each of its sides at u (level 1: hollow rings, long dashes), then the sides of those (level 2: filled dots, solid line), then p(u) itself (the big dot).'
      : 'Linear is the degree-1 case: one blend of the two keys, weights 1 − u and u.';
    desc.text(weights.textContent ?? '');
    drawOverlay(model, frame);
  }

  function drawOverlay(model: PlotModel, frame: PlotModel['frame']): void {
    const on = model.state.views.includes('casteljau') && model.lookup.region === 'inside';
    const levels = on ? casteljauPoints(model) : [];
    const lines = levels.filter((lv) => lv.length > 1);
    overlay
      .selectAll('path')
      .data(lines)
      .join('path')
      .attr('class', (_, j) => `sl-dc-line is-level${j}`)
      .attr('d', (lv) => 'M' + lv.map(([t, p]) => `${r2(frame.x(t))},${r2(frame.y(p))}`).join('L'));
    const pts = levels.slice(1).flatMap((lv, j) => lv.map(([t, p], k) => ({ t, p, level: j + 1, k })));
    overlay
      .selectAll('circle')
      .data(pts)
      .join('circle')
      .attr('class', (d) => `sl-dc-point is-level${d.level}`)
      .attr('cx', (d) => frame.x(d.t))
      .attr('cy', (d) => frame.y(d.p))
      .attr('r', (d) => (d.level === levels.length - 1 ? 9 : 6))
      .attr('data-trace', 'casteljau-point')
      .attr('data-level', (d) => d.level)
      .attr('data-index', (d) => d.k)
      .attr('data-value', (d) => String(d.p));
  }

  return { root, render, renderLookup };
}
