import type { Spline } from '../../spline/core';
import { formatDecimal } from '../format';
import type { PlotModel } from '../model';
import { isNarrow } from '../kit/narrow';
import type { Group } from './layer';

/*
 * The price of C2: a natural spline solves for every slope at once, so moving one key moves every
 * segment. After a key moves, the segments whose control points changed are shaded, and the one
 * farthest from the moved key says how far its curve went (the largest |Δp| over 17 samples of it).
 */

/** Past this many segments the comparison costs more per pointer move than it shows. */
const SHADE_LIMIT = 2000;

export interface SegmentChange {
  /** The segments whose control points changed, in order. */
  readonly segments: readonly number[];
  /** The changed segment farthest (in segments) from the moved keys, and its largest move in p. */
  readonly farthest: { readonly segment: number; readonly by: number } | null;
}

const sameShape = (a: Spline, b: Spline): boolean =>
  a.keys.length === b.keys.length && a.segmentCount === b.segmentCount && a.options.interpolation === b.options.interpolation &&
  a.options.extrapolation === b.options.extrapolation && a.options.ends === b.options.ends && a.segmentCount === a.keys.length - 1;

/** What moved between `before` and `after` (the same keys but some values or times): null when they are not comparable. */
export function segmentChange(before: Spline, after: Spline, moved: readonly number[]): SegmentChange | null {
  if (before === after || !sameShape(before, after) || after.segmentCount > SHADE_LIMIT) return null;
  const scale = Math.max(1, ...after.keys.map((k) => Math.abs(k.p)));
  const segments: number[] = [];
  for (let i = 0; i < after.segmentCount; i++) {
    const a = before.controls(i);
    const b = after.controls(i);
    const ta = before.keys;
    const tb = after.keys;
    const timesMoved = ta[i]!.t !== tb[i]!.t || ta[i + 1]!.t !== tb[i + 1]!.t;
    if (timesMoved || a.length !== b.length || a.some((x, k) => Math.abs(x - b[k]!) > 1e-12 * scale)) segments.push(i);
  }
  if (segments.length === 0) return { segments, farthest: null };
  const distance = (i: number) => Math.min(...moved.map((k) => (i < k ? k - 1 - i : i - k)));
  const far = segments.reduce((best, i) => (distance(i) > distance(best) ? i : best), segments[0]!);
  const t0 = after.keys[far]!.t;
  const t1 = after.keys[far + 1]!.t;
  let by = 0;
  for (let s = 0; s <= 16; s++) {
    const t = t0 + ((t1 - t0) * s) / 16;
    by = Math.max(by, Math.abs(after.evaluate(t) - before.evaluate(t)));
  }
  return { segments, farthest: { segment: far, by } };
}

/** The shading and its sentence; nothing when `change` is null. */
export function changedLayer(g: Group, model: PlotModel, change: SegmentChange | null, moved: readonly number[]): void {
  const { frame, spline } = model;
  const { x, margin, height } = frame;
  const segments = change?.segments ?? [];
  g.attr('data-changed-segments', change ? segments.join(',') : null)
    .attr('data-farthest-move', change?.farthest ? String(change.farthest.by) : null);
  g.selectAll<SVGRectElement, number>('rect.sl-changed')
    .data(segments)
    .join('rect')
    .attr('class', 'sl-changed')
    .attr('x', (i) => x(spline.keys[i]!.t))
    .attr('width', (i) => Math.max(1, x(spline.keys[i + 1]!.t) - x(spline.keys[i]!.t)))
    .attr('y', margin.top)
    .attr('height', height - margin.top - margin.bottom);
  const far = change?.farthest;
  const by = far ? formatDecimal(Number(far.by.toPrecision(3))) : '';
  const words = !far ? '' : isNarrow(frame.width)
    ? `${segments.length} of ${spline.segmentCount} segments moved; the farthest by ${by}`
    : `key ${moved.join(', ')} moved ${segments.length} of ${spline.segmentCount} segments; the farthest (segment ${far.segment}) by up to ${by}`;
  g.selectAll<SVGTextElement, string>('text.sl-changed-note')
    .data(words ? [words] : [])
    .join('text')
    .attr('class', 'sl-changed-note')
    .attr('data-note', 'changed')
    .attr('x', margin.left + 6)
    .attr('y', height - margin.bottom + 42)
    .text((d) => d);
}
