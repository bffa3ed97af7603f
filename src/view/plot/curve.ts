import { controlTime, type Spline } from '../../spline/core';
import { schemes } from '../../spline/parts';
import type { Frame } from './frame';
import { stepAnswered, type PlotModel } from '../model';
import type { Group, Layer } from './layer';

/**
 * Pixels to 2 decimals, clamped to ±1e7 px: a curve drawn into a zoomed-in frame (the slope view
 * draws the whole spline around one key) can map far keys to 1e21 px and beyond, which Chromium
 * rejects in a path ("Expected number"); that far off the plot the clamp changes nothing visible.
 */
const LIMIT = 1e7;
const r = (v: number) => Math.round(Math.min(LIMIT, Math.max(-LIMIT, v)) * 100) / 100;

/**
 * The scale's mapping without a call through the scale (the same formula as scale.ts, so the
 * same numbers): the curve maps 3n + 1 points per redraw.
 */
export function linearMap(scale: Frame['x']): (v: number) => number {
  const [a, b] = scale.domain();
  const [r0, r1] = scale.range();
  const span = b - a;
  if (!(span > 0)) return (v) => scale(v);
  return (v) => {
    const t = (v - a) / span;
    return r0 * (1 - t) + r1 * t;
  };
}

/** A B-spline segment's Bezier points in time (its segments are not the key intervals): the schemes have it, loaded with the B-spline. */
const bSplineTimes = (spline: Spline, i: number): number[] => schemes().bSplineTimes(spline, i);

/** One segment's path command: `L` for linear, the exact cubic `C` for the cubic schemes. */
function segmentCommand(spline: Spline, i: number, X: (v: number) => number, Y: (v: number) => number): string {
  const c = spline.controls(i);
  if (spline.options.interpolation === 'b-spline' && c.length === 4) {
    const ts = bSplineTimes(spline, i);
    return `C${r(X(ts[1]!))},${r(Y(c[1]!))} ${r(X(ts[2]!))},${r(Y(c[2]!))} ${r(X(ts[3]!))},${r(Y(c[3]!))}`;
  }
  const keys = spline.keys;
  const t0 = keys[i]!.t;
  const t1 = keys[i + 1]!.t;
  // A key's own constant segment: p_i held until t_{i+1}, then the jump (a gap, not a line) to p_{i+1}.
  if (c.length === 1) return `H${r(X(t1))}M${r(X(t1))},${r(Y(keys[i + 1]!.p))}`;
  if (c.length === 2) return `L${r(X(t1))},${r(Y(c[c.length - 1]!))}`;
  // Weighted handles put b1 and b2 at other times than the thirds: the lookup's time controls say where.
  const weighted = keys[i]!.out?.weight !== undefined || keys[i + 1]!.in?.weight !== undefined;
  const times = weighted ? spline.lookup((t0 + t1) / 2).timeControls : undefined;
  const [a1, a2] = times ? [times[1]!, times[2]!] : [controlTime(t0, t1, 1, 3), controlTime(t0, t1, 2, 3)];
  return `C${r(X(a1))},${r(Y(c[1]!))} ${r(X(a2))},${r(Y(c[2]!))} ${r(X(t1))},${r(Y(c[3]!))}`;
}

/** Path data of segments from … to − 1: the `M` to segment `from`'s start, then one command per segment. */
function segmentsPath(spline: Spline, from: number, to: number, X: (v: number) => number, Y: (v: number) => number): string {
  const keys = spline.keys;
  const first = spline.options.interpolation === 'b-spline' && keys.length > 1
    ? { t: bSplineTimes(spline, from)[0]!, p: spline.controls(from)[0]! }
    : keys[from]!;
  const start = `M${r(X(first.t))},${r(Y(first.p))}`;
  if (keys.length === 1) return `${start}H${r(X(first.t) + 0.01)}`;
  const parts = [start];
  for (let i = from; i < to; i++) parts.push(segmentCommand(spline, i, X, Y));
  return parts.join('');
}

/**
 * The curve inside the keys as an exact SVG path, O(n) long: a linear segment is one `L`; a
 * Catmull-Rom segment is one cubic `C`, because p(t) on [t_i, t_i + h] is the Bezier with
 * control points b0..b3 at times t_i, t_i + h/3, t_i + 2h/3, t_i + h (t is linear in u).
 */
export function curvePath(spline: Spline, { x, y }: Pick<Frame, 'x' | 'y'>): string {
  return segmentsPath(spline, 0, spline.segmentCount, linearMap(x), linearMap(y));
}

/**
 * The curve is drawn as paths of CHUNK segments each (round caps join them seamlessly): a drag
 * rewrites the one or two paths around the moved key, O(CHUNK) characters for Chromium to parse,
 * where one path of 10,000 segments would be 400 KB of path data parsed on every pointer move.
 */
export const CHUNK = 128;

/** Path data of chunk c: segments c·CHUNK … (c + 1)·CHUNK − 1. */
const chunkPath = (spline: Spline, c: number, X: (v: number) => number, Y: (v: number) => number) =>
  segmentsPath(spline, c * CHUNK, Math.min(spline.segmentCount, (c + 1) * CHUNK), X, Y);

const chunkCount = (spline: Spline) => Math.ceil(spline.segmentCount / CHUNK);

/** What the curve layer last drew, so a drag redraws only the chunks of the segments it moved. */
const drawn = new WeakMap<Element, { frame: Frame; interpolation: string; chunks: number }>();

/** The spline between its first and last key. */
export const curve: Layer = (g, { spline, frame }) => {
  const X = linearMap(frame.x);
  const Y = linearMap(frame.y);
  const chunks = Array.from({ length: chunkCount(spline) }, (_, c) => c);
  g.selectAll<SVGPathElement, number>('path.sl-curve')
    .data(chunks)
    .join('path')
    .attr('class', 'sl-curve')
    .attr('d', (c) => chunkPath(spline, c, X, Y));
  drawn.set(g.node()!, { frame, interpolation: spline.options.interpolation, chunks: chunks.length });
};

/**
 * After the keys at `indices` moved (same count, same frame): the chunks holding the segments
 * that depend on them (i − 3 … i + 2, as for the handles) are drawn again, the others stay.
 */
export function updateCurve(g: Group, model: PlotModel, indices: readonly number[]): void {
  const { spline, frame } = model;
  const last = drawn.get(g.node()!);
  const paths = g.node()!.querySelectorAll<SVGPathElement>('path.sl-curve');
  if (!last || last.frame !== frame || last.interpolation !== spline.options.interpolation ||
      spline.keys.length < 2 || last.chunks !== chunkCount(spline) || paths.length !== last.chunks) return curve(g, model);
  const X = linearMap(frame.x);
  const Y = linearMap(frame.y);
  const touched = new Set<number>();
  for (const i of indices) {
    for (let s = Math.max(0, i - 3); s <= Math.min(spline.segmentCount - 1, i + 2); s++) touched.add(Math.floor(s / CHUNK));
  }
  for (const c of touched) paths[c]!.setAttribute('d', chunkPath(spline, c, X, Y));
}

/**
 * Before the first and after the last key: a shaded band, a dashed line (flat for clamp, along
 * the end slope for extrapolate) and the rule's name, so the two policies differ without colour.
 */
export const outside: Layer = (g, model) => {
  const { spline, frame, state } = model;
  const { x, y, margin, height } = frame;
  // In exercise mode the rule's name is step 1's answer outside the keys; the dashed line stays (it is the curve).
  const named = stepAnswered(model, 1);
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
    .attr('d', (d) => (cycled(model) ? repeatedPath(model, d.from, d.to) : `M${r(x(d.from))},${r(y(spline.evaluate(d.from)))}L${r(x(d.to))},${r(y(spline.evaluate(d.to)))}`));
  band
    .select('text')
    .attr('x', (d) => (x(d.from) + x(d.to)) / 2)
    .attr('y', margin.top + 22)
    .attr('text-anchor', 'middle')
    .text((d) => (named && x(d.to) - x(d.from) > 70 ? rule : ''));
};

/** True when the spline repeats outside its keys (loop, ping-pong, cycle-offset). */
const cycled = ({ spline }: PlotModel): boolean => !['clamp', 'extrapolate'].includes(spline.options.extrapolation) && spline.keys.length > 1;

/**
 * A cycle's repetitions from `from` to `to`, sampled from the spline itself (the cycle wraps t, so
 * the curve there is the keys' curve again): about one point per two pixels, at most 2,000.
 */
function repeatedPath({ spline, frame }: PlotModel, from: number, to: number): string {
  const { x, y } = frame;
  const count = Math.min(2000, Math.max(2, Math.ceil((x(to) - x(from)) / 2)));
  const values = spline.sampleRange(from, to, count);
  let d = '';
  for (let k = 0; k < count; k++) {
    const t = from + ((to - from) * k) / (count - 1);
    d += `${k ? 'L' : 'M'}${r(x(t))},${r(y(values[k]!))}`;
  }
  return d;
}
