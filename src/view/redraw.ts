import type { Scene } from '../model/scene';
import { sameSplineInput, type AppState } from '../model/state';
import type { Spline } from '../spline/core';
import { fitsFrame, makeFrame, type Frame } from './plot/frame';

/** A plot size in plot units, and the screen px per unit (see Frame). */
export interface Size {
  readonly width: number;
  readonly height: number;
  readonly scale: number;
}

export interface RedrawInput {
  /** The state last drawn, and the state to draw. */
  readonly prev: AppState;
  readonly next: AppState;
  /** The frame last drawn in; null before the first drawing. */
  readonly frame: Frame | null;
  /** The scene for `next`, built on the previous one (so its `moved` names the keys a drag or nudge moved). */
  readonly scene: Scene;
  /** The plot's size. A layout read: called only when everything is redrawn. */
  readonly size: () => Size;
  /** A key is being dragged: the scales stay put while the keys and t are inside them. */
  readonly dragging: boolean;
  /** Redraw everything: a resize, a state from outside, the end of a key drag. */
  readonly force: boolean;
}

/**
 * What to draw: everything (axes, curve, every key, the table); only the keys that moved in
 * place, their segments, their table rows and the curve path; or only what t and the step
 * change, with the why-views whole when the slope view's key or line changed, else their traces.
 */
export type Redraw =
  | { readonly kind: 'all'; readonly frame: Frame }
  | { readonly kind: 'keys'; readonly frame: Frame; readonly moved: readonly number[] }
  | { readonly kind: 'lookup'; readonly frame: Frame; readonly whyViews: 'all' | 'lookup' };

/** The keys and t lie inside the frame's time range (it may be wider than a fresh frame's). */
function insideFrame(frame: Frame, spline: Spline, t: number): boolean {
  const [lo, hi] = frame.x.domain() as [number, number];
  return lo <= Math.min(spline.start, t) && Math.max(spline.end, t) <= hi;
}

/** Same size and scales: what was drawn in one is where it would be drawn in the other. */
function sameFrame(a: Frame, b: Frame): boolean {
  const same = (u: number[], v: number[]) => u.length === v.length && u.every((x, i) => x === v[i]);
  return a.width === b.width && a.height === b.height && a.scale === b.scale && same(a.x.domain(), b.x.domain()) && same(a.y.domain(), b.y.domain());
}

/**
 * Everything is redrawn when the frame or the key count changes; when some keys moved in place
 * and the scales stay, only those keys; else (t, step) only the lookup. A t move stays O(1):
 * it never reads the size, and makes a frame only when t leaves the one drawn.
 */
export function planRedraw({ prev, next, frame, scene, size, dragging, force }: RedrawInput): Redraw {
  const { spline } = scene;
  const sameSpline = sameSplineInput(prev, next);
  let all = force || frame === null || prev.views !== next.views;
  const moved = all || sameSpline ? null : scene.moved;
  if (!sameSpline && moved === null) all = true;
  // The size only changes with the layout (a resize forces a full redraw).
  const { width, height, scale } = all || !frame ? size() : frame;
  const fits = frame && (dragging && !all ? insideFrame(frame, spline, next.t) : fitsFrame(frame, spline, next.t));
  if (!frame || frame.width !== width || frame.height !== height || frame.scale !== scale || !fits || (all && !dragging)) {
    return { kind: 'all', frame: makeFrame(width, height, spline, next.t, scale) };
  }
  if (moved && !dragging) {
    // A nudge or a typed value: the scales follow the keys, as on a full redraw, unless they come out the same.
    const fresh = makeFrame(width, height, spline, next.t, scale);
    if (!sameFrame(fresh, frame)) return { kind: 'all', frame: fresh };
  }
  if (all) return { kind: 'all', frame };
  if (moved) return { kind: 'keys', frame, moved };
  // The slope view's key or line (a click in it) redraws the views; t and the step only their traces.
  return { kind: 'lookup', frame, whyViews: prev.slope !== next.slope ? 'all' : 'lookup' };
}
