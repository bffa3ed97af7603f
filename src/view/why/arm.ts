import { el } from '../kit/dom';
import { OPTIONS, type Interpolation, type Spline } from '../../spline/core';
import type { Comparisons } from '../../model/scene';
import { formatDecimal } from '../format';
import type { PlotModel } from '../model';
import { makeSvg, type WhyView } from './common';

const DIALS: { interpolation: Interpolation; name: string; spline: (c: Comparisons) => Spline }[] = [
  { interpolation: 'linear', name: OPTIONS.interpolation.labels.linear, spline: (c) => c.linear },
  { interpolation: 'catmull-rom', name: OPTIONS.interpolation.labels['catmull-rom'], spline: (c) => c.catmullRom },
];

/** Where the dial's angles are, counter-clockwise from the dashed zero line (SVG's y points down). */
const DIAL_LABELS = [
  { text: '0°', x: 1, y: 0 },
  { text: '90°', x: 0, y: -1 },
  { text: '180°', x: -1, y: 0 },
  { text: '270°', x: 0, y: 1 },
];

/**
 * The notes' first example: an arm whose angle (degrees, counter-clockwise) is the spline value,
 * for linear and Catmull-Rom side by side at the same t, so as t plays the linear arm's sudden
 * change of speed at each key is felt beside the smooth one. The turning rate is printed too.
 */
export function createArmView(): WhyView<PlotModel> {
  const root = el('section', 'sl-why sl-arm-view');
  root.append(el('h3', 'sl-why-title', 'Angle over time: the value turns an arm'));
  const { svg, desc } = makeSvg(root, 'arm', 'Two arms turned by p(t) degrees: linear and Catmull-Rom');
  svg.classed('sl-arm', true);
  const W = 520;
  const H = 272;
  const R = 80;
  // The dial's own labels sit just outside it; the name and the value go below the 270° label.
  const LABEL_R = R + 8;
  const below = R + 22;
  svg.attr('viewBox', `0 0 ${W} ${H}`);
  const dials = DIALS.map((d, k) => {
    const g = svg.append('g').attr('class', `sl-dial is-${d.interpolation}`).attr('transform', `translate(${W / 4 + (k * W) / 2},${R + 22})`);
    g.append('circle').attr('class', 'sl-arm-dial').attr('r', R);
    g.append('line').attr('class', 'sl-arm-zero').attr('x2', R);
    g.append('g').attr('class', 'sl-arm-ticks').selectAll('text').data(DIAL_LABELS).join('text')
      .attr('class', 'sl-arm-tick')
      .attr('x', (l) => LABEL_R * l.x)
      .attr('y', (l) => LABEL_R * l.y)
      .attr('text-anchor', (l) => (l.x > 0 ? 'start' : l.x < 0 ? 'end' : 'middle'))
      .attr('dominant-baseline', (l) => (l.y < 0 ? 'auto' : l.y > 0 ? 'hanging' : 'middle'))
      .text((l) => l.text);
    const ticks = g.append('g').attr('class', 'sl-arm-keys');
    g.append('line').attr('class', `sl-arm-hand is-${d.interpolation}`);
    g.append('circle').attr('class', 'sl-arm-hub').attr('r', 6);
    g.append('text').attr('class', 'sl-arm-name').attr('y', below + 30).attr('text-anchor', 'middle').text(d.name);
    const value = g.append('text').attr('class', 'sl-arm-label').attr('y', below + 56).attr('text-anchor', 'middle');
    return { ...d, g, ticks, value };
  });

  function render(model: PlotModel): void {
    const { spline } = model;
    // A tick at each key's angle: where the linear arm changes speed.
    const angles = spline.keys.length <= 60 ? spline.keys.map((k) => (-k.p * Math.PI) / 180) : [];
    for (const d of dials) {
      d.ticks
        .selectAll('line')
        .data(angles)
        .join('line')
        .attr('x1', (a) => (R - 10) * Math.cos(a))
        .attr('y1', (a) => (R - 10) * Math.sin(a))
        .attr('x2', (a) => R * Math.cos(a))
        .attr('y2', (a) => R * Math.sin(a));
    }
    renderLookup(model);
  }

  function renderLookup(model: PlotModel): void {
    const t = model.lookup.t;
    const parts: string[] = [];
    for (const d of dials) {
      const s = d.spline(model.compare);
      const p = s.evaluate(t);
      const rate = s.derivative(t);
      const a = (-p * Math.PI) / 180;
      d.g.select('.sl-arm-hand').attr('x2', (R - 4) * Math.cos(a)).attr('y2', (R - 4) * Math.sin(a));
      d.value.attr('data-trace', `angle-${d.interpolation}`).attr('data-value', String(p)).text(`${formatDecimal(Number(p.toPrecision(4)))}°, turning ${formatDecimal(Number(rate.toPrecision(3)))}°/s`);
      parts.push(`${d.name}: ${formatDecimal(Number(p.toPrecision(4)))} degrees`);
    }
    desc.text(`At t = ${formatDecimal(t)}: ${parts.join('; ')}.`);
  }

  return { root, render, renderLookup };
}
