import type { Spline } from '../../spline';
import type { Frame } from './frame';
import type { Layer } from './layer';

const r = (v: number) => Math.round(v * 100) / 100;

/**
 * The curve inside the keys as an exact SVG path, O(n) long: a linear segment is one `L`; a
 * Catmull-Rom segment is one cubic `C`, because p(t) on [t_i, t_i + h] is the Bezier with
 * control points b0..b3 at times t_i, t_i + h/3, t_i + 2h/3, t_i + h (t is linear in u).
 */
export function curvePath(spline: Spline, { x, y }: Pick<Frame, 'x' | 'y'>): string {
  const keys = spline.keys;
  const first = keys[0]!;
  const parts = [`M${r(x(first.t))},${r(y(first.p))}`];
  if (keys.length === 1) return parts[0] + `H${r(x(first.t) + 0.01)}`;
  const cubic = spline.options.interpolation === 'catmull-rom';
  for (let i = 0; i < spline.segmentCount; i++) {
    const t0 = keys[i]!.t;
    const t1 = keys[i + 1]!.t;
    const c = spline.controls(i);
    if (!cubic) {
      parts.push(`L${r(x(t1))},${r(y(c[1]!))}`);
      continue;
    }
    const h = t1 - t0;
    parts.push(`C${r(x(t0 + h / 3))},${r(y(c[1]!))} ${r(x(t0 + (2 * h) / 3))},${r(y(c[2]!))} ${r(x(t1))},${r(y(c[3]!))}`);
  }
  return parts.join('');
}

/** The spline between its first and last key. */
export const curve: Layer = (g, { spline, frame }) => {
  g.selectAll<SVGPathElement, null>('path.sl-curve')
    .data([null])
    .join('path')
    .attr('class', 'sl-curve')
    .attr('d', curvePath(spline, frame));
};

/**
 * Before the first and after the last key: a shaded band, a dashed line (flat for clamp, along
 * the end slope for extrapolate) and the rule's name, so the two policies differ without colour.
 */
export const outside: Layer = (g, { spline, frame, state }) => {
  const { x, y, margin, height } = frame;
  const [lo, hi] = x.domain() as [number, number];
  const rule = state.extrapolation;
  const sides = [
    { side: 'before', from: lo, to: spline.start },
    { side: 'after', from: spline.end, to: hi },
  ].filter((s) => s.to > s.from);
  const band = g
    .selectAll<SVGGElement, (typeof sides)[number]>('g.sl-outside')
    .data(sides, (d) => d.side)
    .join((enter) => {
      const e = enter.append('g');
      e.append('rect').attr('class', 'sl-outside-band');
      e.append('path').attr('class', 'sl-outside-line');
      e.append('text').attr('class', 'sl-outside-label');
      return e;
    })
    .attr('class', `sl-outside sl-${rule}`);
  band
    .select('rect')
    .attr('x', (d) => x(d.from))
    .attr('width', (d) => Math.max(0, x(d.to) - x(d.from)))
    .attr('y', margin.top)
    .attr('height', height - margin.top - margin.bottom);
  band
    .select('path')
    .attr('d', (d) => `M${r(x(d.from))},${r(y(spline.evaluate(d.from)))}L${r(x(d.to))},${r(y(spline.evaluate(d.to)))}`);
  band
    .select('text')
    .attr('x', (d) => (x(d.from) + x(d.to)) / 2)
    .attr('y', margin.top + 22)
    .attr('text-anchor', 'middle')
    .text((d) => (x(d.to) - x(d.from) > 70 ? rule : ''));
};
