import type { Spline } from '../../spline';
import type { Frame } from './frame';
import { selectAll, type BaseType, type Selection } from 'd3-selection';
import type { PlotModel } from '../model';
import type { Group, Layer } from './layer';

/** Past this many segments the faint handles are left out: they would be a grey smear. */
const HANDLE_LIMIT = 400;

interface Handle {
  segment: number;
  /** [time, value] of b0, b1, b2, b3. */
  pts: [number, number][];
}

export function handlesOf(spline: Spline, segment: number): Handle {
  const keys = spline.keys;
  const t0 = keys[segment]!.t;
  const t1 = keys[Math.min(segment + 1, keys.length - 1)]!.t;
  const h = t1 - t0;
  const c = spline.controls(segment);
  return { segment, pts: [[t0, c[0]!], [t0 + h / 3, c[1]!], [t0 + (2 * h) / 3, c[2]!], [t1, c[3]!]] };
}

function paint<P extends BaseType, PD>(seg: Selection<SVGGElement, Handle, P, PD>, { x, y }: Frame): void {
  const X = (p: [number, number]) => x(p[0]);
  const Y = (p: [number, number]) => y(p[1]);
  seg.select('path').attr('d', (d) => {
    const [b0, b1, b2, b3] = d.pts as [[number, number], [number, number], [number, number], [number, number]];
    return `M${X(b0)},${Y(b0)}L${X(b1)},${Y(b1)}M${X(b2)},${Y(b2)}L${X(b3)},${Y(b3)}`;
  });
  seg.select('rect.sl-b1').attr('x', (d) => X(d.pts[1]!) - 6).attr('y', (d) => Y(d.pts[1]!) - 6);
  seg.select('rect.sl-b2').attr('x', (d) => X(d.pts[2]!) - 6).attr('y', (d) => Y(d.pts[2]!) - 6);
}

function draw(g: Group, handles: Handle[], frame: Frame, cls: string): void {
  const seg = g
    .selectAll<SVGGElement, Handle>(`g.${cls}`)
    .data(handles)
    .join((enter) => {
      const e = enter.append('g').attr('class', cls);
      e.append('path').attr('class', 'sl-handle-line');
      e.append('rect').attr('class', 'sl-ctrl sl-b1').attr('width', 12).attr('height', 12);
      e.append('rect').attr('class', 'sl-ctrl sl-b2').attr('width', 12).attr('height', 12);
      return e;
    });
  paint(seg, frame);
}

/** Catmull-Rom: every segment's b1, b2 and their handles to b0, b3, faint. */
export const tangents: Layer = (g, { spline, frame }) => {
  const list = drawn(spline) ? Array.from({ length: spline.segmentCount }, (_, i) => handlesOf(spline, i)) : [];
  draw(g, list, frame, 'sl-tangent');
};

const drawn = (spline: Spline) =>
  spline.options.interpolation === 'catmull-rom' && spline.keys.length > 1 && spline.segmentCount <= HANDLE_LIMIT;

/**
 * After keys at `indices` moved (same key count, same frame): only the segments whose control
 * points depend on them, i − 2 … i + 1 (Catmull-Rom's b1, b2 use the neighbours' keys; one more
 * on each side for end conditions), are redrawn; the other segments' handles are left as they are.
 */
export function updateTangents(g: Group, model: PlotModel, indices: readonly number[]): void {
  const { spline, frame } = model;
  const nodes = g.node()!.children;
  const count = drawn(spline) ? spline.segmentCount : 0;
  if (nodes.length !== count) return tangents(g, model);
  const touched = new Set<number>();
  for (const i of indices) for (let s = i - 3; s <= i + 2; s++) if (s >= 0 && s < count) touched.add(s);
  const at = [...touched];
  paint(selectAll<SVGGElement, Handle>(at.map((s) => nodes[s] as SVGGElement)).data(at.map((s) => handlesOf(spline, s))), frame);
}

/** The same handles, strong, for the segment in use; redrawn on every t change (O(1)). */
export const currentTangent: Layer = (g, { spline, frame, lookup }) => {
  const on = spline.options.interpolation === 'catmull-rom' && spline.keys.length > 1;
  draw(g, on ? [handlesOf(spline, lookup.segment)] : [], frame, 'sl-tangent-current');
};
