import type { BaseType, Selection } from 'd3-selection';
import type { Frame } from './frame';
import type { Group, Layer } from './layer';
import { currentHandlesShown, type Handle, HANDLE_LEGEND, handlesOf, handlesShown, hasWeightedHandles } from './tangents';

/*
 * The handles' layers (Catmull-Rom's faint b1, b2 of every segment, the current segment's strong
 * ones), which come with steps 2–4's cards (steps/late-cards.ts): the worked example is linear.
 */

const cubic = (h: Handle): boolean => h.pts.length === 4;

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

/** A handle's two lines (b0–b1, b2–b3) and its two squares, as path data. */
function handlePaths({ pts }: Handle, { x, y }: Frame): { lines: string; squares: string } {
  const [b0, b1, b2, b3] = pts.map(([t, p]) => [Math.round(x(t) * 100) / 100, Math.round(y(p) * 100) / 100]) as [number, number][];
  const square = ([px, py]: [number, number]) => `M${px - 6},${py - 6}h12v12h-12z`;
  return { lines: `M${b0![0]},${b0![1]}L${b1![0]},${b1![1]}M${b2![0]},${b2![1]}L${b3![0]},${b3![1]}`, squares: square(b1!) + square(b2!) };
}

/**
 * Catmull-Rom: every segment's b1, b2 and their handles to b0, b3, faint: two paths (the lines,
 * the squares), not four nodes per segment, so a first render of 100 keys makes 2 nodes here, not 400.
 */
export const tangents: Layer = (g, model) => {
  const { spline, frame } = model;
  // In exercise mode the handles are step 3's answer (and their neighbours' keys): drawn once it is answered.
  const on = handlesShown(model);
  // A key's own constant or linear segment has no handles (issue 14's per-key modes).
  const weighted = on && hasWeightedHandles(spline);
  const all = on ? Array.from({ length: spline.segmentCount }, (_, i) => handlesOf(spline, i, weighted)).filter(cubic).map((h) => handlePaths(h, frame)) : [];
  const group = g.selectAll<SVGGElement, null>('g.sl-tangent')
    .data(on ? [null] : [])
    .join((enter) => {
      const e = enter.append('g').attr('class', 'sl-tangent');
      e.append('path').attr('class', 'sl-handle-line');
      e.append('path').attr('class', 'sl-ctrl');
      return e;
    });
  group.select('path.sl-handle-line').attr('d', all.map((h) => h.lines).join(''));
  group.select('path.sl-ctrl').attr('d', all.map((h) => h.squares).join(''));
  legend(g, on);
};

/**
 * The legend of the faint squares: a square like theirs and its words. Its place is chosen
 * with the labels (labels.ts), clear of them; its origin is the words' baseline start.
 */
function legend(g: Group, on: boolean): void {
  g.selectAll<SVGGElement, null>('g.sl-legend')
    .data(on ? [null] : [])
    .join((enter) => {
      const e = enter.append('g').attr('class', 'sl-legend');
      e.append('rect').attr('class', 'sl-ctrl').attr('x', 0).attr('y', -12).attr('width', 12).attr('height', 12);
      e.append('text').attr('x', 20).attr('y', 0).text(HANDLE_LEGEND);
      return e;
    });
}

/** The same handles, strong, for the segment in use; redrawn on every t change (O(1)). */
export const currentTangent: Layer = (g, model) => {
  const { spline, frame, lookup } = model;
  const on = currentHandlesShown(model);
  // O(1) per t move: the lookup says whether its segment's time is weighted.
  draw(g, on ? [handlesOf(spline, lookup.segment, lookup.timeControls !== undefined)].filter(cubic) : [], frame, 'sl-tangent-current');
};
