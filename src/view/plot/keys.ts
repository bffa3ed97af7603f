import type { Key } from '../../spline';
import { formatDecimal } from '../format';
import type { Layer } from './layer';

/** Labels above a key that is higher than its neighbours on average, below otherwise. */
function above(keys: readonly Key[], i: number): boolean {
  const k = keys[i]!;
  const prev = keys[i - 1]?.p ?? keys[i + 1]?.p ?? k.p;
  const next = keys[i + 1]?.p ?? prev;
  return k.p >= (prev + next) / 2;
}

/** Past this many keys only the selected key is labelled: labels would overlap. */
const LABEL_LIMIT = 14;

/** The keys as points labelled ⟨t_i, p_i⟩. */
export const keys: Layer = (g, { spline, frame, selected }) => {
  const { x, y, width, margin } = frame;
  const list = spline.keys;
  const labelled = list.length <= LABEL_LIMIT;
  const items = list.map((k, i) => ({ k, i }));
  const node = g
    .selectAll<SVGGElement, (typeof items)[number]>('g.sl-key')
    .data(items)
    .join((enter) => {
      const e = enter.append('g');
      e.append('circle').attr('r', 8);
      e.append('text');
      return e;
    })
    .attr('class', (d) => (d.i === selected ? 'sl-key is-selected' : 'sl-key'))
    .attr('transform', (d) => `translate(${x(d.k.t)},${y(d.k.p)})`);
  node
    .select('text')
    .attr('text-anchor', (d) => {
      const px = x(d.k.t);
      return px < margin.left + 60 ? 'start' : px > width - margin.right - 60 ? 'end' : 'middle';
    })
    .attr('x', (d) => {
      const px = x(d.k.t);
      return px < margin.left + 60 ? -6 : px > width - margin.right - 60 ? 6 : 0;
    })
    .attr('y', (d) => {
      const up = above(list, d.i);
      const py = y(d.k.p);
      // Keep labels inside the plot near its top and bottom edges.
      if (up && py < margin.top + 36) return 34;
      if (!up && py > frame.height - margin.bottom - 40) return -18;
      return up ? -18 : 34;
    })
    .text((d) => (labelled || d.i === selected ? `⟨${formatDecimal(d.k.t)}, ${formatDecimal(d.k.p)}⟩` : ''));
};
