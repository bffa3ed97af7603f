import { formatDecimal } from '../format';
import type { Layer } from './layer';

/** The "angle over time" view: a small arm turned by p(t) degrees, drawn in the plot's corner. */
export const arm: Layer = (g, { state, frame, lookup }) => {
  const on = state.views.includes('arm');
  const r = 44;
  const cx = frame.width - frame.margin.right - r - 16;
  const cy = frame.height - frame.margin.bottom - r - 40;
  const dial = g
    .selectAll<SVGGElement, null>('g.sl-arm')
    .data(on ? [null] : [])
    .join((e) => {
      const d = e.append('g').attr('class', 'sl-arm');
      d.append('circle').attr('class', 'sl-arm-dial').attr('r', r);
      d.append('line').attr('class', 'sl-arm-zero').attr('x1', 0).attr('x2', r).attr('y1', 0).attr('y2', 0);
      d.append('line').attr('class', 'sl-arm-hand').attr('x1', 0).attr('y1', 0).attr('y2', 0);
      d.append('text').attr('class', 'sl-arm-label').attr('text-anchor', 'middle');
      return d;
    })
    .attr('transform', `translate(${cx},${cy})`);
  const a = (-lookup.p * Math.PI) / 180; // counter-clockwise on screen, as angles are drawn
  dial.select('.sl-arm-hand').attr('x2', r * Math.cos(a)).attr('y2', r * Math.sin(a));
  dial.select('.sl-arm-label').attr('y', r + 24).text(`angle ${formatDecimal(lookup.p)}°`);
};
