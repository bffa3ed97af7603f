import { axisBottom, axisLeft } from 'd3-axis';
import { formatDecimal } from '../format';
import type { Layer } from './layer';

/** Axes with few, large ticks (readable from the back of a hall) and a light grid. */
export const axes: Layer = (g, { frame }) => {
  const { x, y, width, height, margin } = frame;
  const xTicks = Math.max(3, Math.floor((width - margin.left - margin.right) / 90));
  const yTicks = Math.max(3, Math.floor((height - margin.top - margin.bottom) / 60));
  const fmt = (d: unknown) => formatDecimal(Number(d));

  const grid = g.selectAll<SVGGElement, null>('g.sl-grid').data([null]).join('g').attr('class', 'sl-grid');
  grid
    .selectAll<SVGLineElement, number>('line.sl-grid-y')
    .data(y.ticks(yTicks))
    .join('line')
    .attr('class', (d) => (d === 0 ? 'sl-grid-y sl-zero' : 'sl-grid-y'))
    .attr('x1', margin.left)
    .attr('x2', width - margin.right)
    .attr('y1', (d) => y(d))
    .attr('y2', (d) => y(d));

  g.selectAll<SVGGElement, null>('g.sl-axis-x')
    .data([null])
    .join('g')
    .attr('class', 'sl-axis sl-axis-x')
    .attr('transform', `translate(0,${height - margin.bottom})`)
    .call(axisBottom(x).ticks(xTicks).tickFormat(fmt).tickSizeOuter(0));
  g.selectAll<SVGGElement, null>('g.sl-axis-y')
    .data([null])
    .join('g')
    .attr('class', 'sl-axis sl-axis-y')
    .attr('transform', `translate(${margin.left},0)`)
    .call(axisLeft(y).ticks(yTicks).tickFormat(fmt).tickSizeOuter(0));

  g.selectAll<SVGTextElement, string>('text.sl-axis-name')
    .data(['t', 'p'])
    .join('text')
    .attr('class', 'sl-axis-name')
    .attr('x', (d) => (d === 't' ? width - margin.right : margin.left - 14))
    .attr('y', (d) => (d === 't' ? height - 4 : margin.top - 12))
    .attr('text-anchor', 'end')
    .text((d) => d);
};
