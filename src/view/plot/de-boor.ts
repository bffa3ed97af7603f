import { isNarrow } from '../kit/narrow';
import type { Layer } from './layer';

/** Past this many keys the polygon is one long path for little to see; the curve is drawn alone. */
const POLYGON_LIMIT = 5000;

/**
 * A B-spline's keys are de Boor points, not points on the curve: they are joined as its control
 * polygon, and a line on the plot says so. Any other scheme passes through its keys: nothing drawn.
 */
export const deBoorLayer: Layer = (g, { spline, state, frame }) => {
  const on = state.interpolation === 'b-spline' && spline.keys.length > 1;
  const { x, y, margin } = frame;
  const keys = on && spline.keys.length <= POLYGON_LIMIT ? spline.keys : [];
  g.selectAll<SVGPathElement, number>('path.sl-de-boor')
    .data(keys.length > 0 ? [0] : [])
    .join('path')
    .attr('class', 'sl-de-boor')
    .attr('d', () => keys.map((k, i) => `${i ? 'L' : 'M'}${Math.round(x(k.t) * 100) / 100},${Math.round(y(k.p) * 100) / 100}`).join(''));
  const narrow = isNarrow(frame.width);
  g.selectAll<SVGTextElement, string>('text.sl-de-boor-note')
    .data(on ? [narrow ? 'the curve misses the inner keys (dashed)' : 'dashed: the keys’ control polygon; the curve does not pass through the inner keys'] : [])
    .join('text')
    .attr('class', 'sl-de-boor-note')
    .attr('data-note', 'b-spline')
    // From the plot's left edge, so the line ends before the t axis's name.
    .attr('x', 4)
    .attr('y', frame.height - margin.bottom + 42)
    .text((d) => d);
};
