import { isNarrow } from '../kit/narrow';
import { linearScale, niceDomain, padDomain, type LinearScale } from './scale';
import type { Spline } from '../../spline/core';

export interface Frame {
  /** The plot's own units: what its labels, margins and markers are laid out in. */
  readonly width: number;
  readonly height: number;
  /** Screen px per plot unit: 1, or more in Present mode, where the whole plot (text too) is drawn bigger. */
  readonly scale: number;
  readonly margin: { readonly top: number; readonly right: number; readonly bottom: number; readonly left: number };
  readonly x: LinearScale;
  readonly y: LinearScale;
}

/** Room beyond the keys on each side, as a fraction of their span, so clamp/extrapolate show. */
const OUTSIDE = 0.18;

export function xDomain(spline: Spline, t: number): [number, number] {
  let [lo, hi] = padDomain([spline.start, spline.end], OUTSIDE);
  if (t < lo) lo = t - 0.05 * (hi - t);
  if (t > hi) hi = t + 0.05 * (t - lo);
  return [lo, hi];
}

function yDomain(spline: Spline, [lo, hi]: [number, number]): [number, number] {
  let min = Infinity;
  let max = -Infinity;
  const take = (v: number) => {
    if (Number.isFinite(v)) {
      if (v < min) min = v;
      if (v > max) max = v;
    }
  };
  take(spline.evaluate(lo));
  take(spline.evaluate(hi));
  for (const k of spline.keys) take(k.p);
  // The Bezier curve stays inside its control points' hull, so they bound it exactly.
  if (spline.options.interpolation !== 'linear' && spline.segmentCount <= 5000) {
    for (let i = 0; i < spline.segmentCount; i++) spline.controls(i).forEach(take);
  }
  if (!(max > min)) {
    const c = Number.isFinite(min) ? min : 0;
    const r = Math.max(1, Math.abs(c) * 0.1);
    return [c - r, c + r];
  }
  // More room above, where the point's label goes, than below.
  return padDomain([min, max], 0.12, 1.5, 2.4);
}

/** Scales for a plot of this size; margins leave room for readable tick labels. */
export function makeFrame(width: number, height: number, spline: Spline, t: number, scale = 1): Frame {
  const narrow = isNarrow(width);
  const margin = { top: 34, right: narrow ? 16 : 28, bottom: 48, left: narrow ? 58 : 72 };
  const x = linearScale(xDomain(spline, t), [margin.left, width - margin.right]);
  const y = linearScale(niceDomain(yDomain(spline, x.domain())), [height - margin.bottom, margin.top]);
  return { width, height, scale, margin, x, y };
}

/** True when t can be drawn in this frame without rescaling. */
export function fitsFrame(frame: Frame, spline: Spline, t: number): boolean {
  const [lo, hi] = frame.x.domain() as [number, number];
  const [a, b] = xDomain(spline, t);
  return a === lo && b === hi;
}

/**
 * An SVG drawn in the frame's units, shown `scale` times bigger: the labels are placed in plot
 * units, so text, markers and strokes all grow together and nothing placed clear comes to overlap.
 */
export function sizeSvg(svg: SVGSVGElement, { width, height, scale }: Frame): void {
  svg.setAttribute('width', String(width * scale));
  svg.setAttribute('height', String(height * scale));
  svg.setAttribute('viewBox', `0 0 ${width} ${height}`);
}
