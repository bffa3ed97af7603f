import { controlTime, type Spline } from '../../spline/core';
import { stepAnswered, type PlotModel } from '../model';

/** Past this many segments the faint handles are left out: they would be a grey smear. */
const HANDLE_LIMIT = 400;

export interface Handle {
  segment: number;
  /** [time, value] of b0, b1, b2, b3. */
  pts: [number, number][];
}

export function handlesOf(spline: Spline, segment: number, weighted = hasWeightedHandles(spline)): Handle {
  const keys = spline.keys;
  const t0 = keys[segment]!.t;
  const t1 = keys[Math.min(segment + 1, keys.length - 1)]!.t;
  const c = spline.controls(segment);
  // A weighted handle sits at its own time, t_i + w·h, not at a third (the lookup has time's control points).
  const times = weighted && c.length === 4 && t1 > t0 ? spline.lookup((t0 + t1) / 2).timeControls : undefined;
  return { segment, pts: c.map((v, k) => [times?.[k] ?? controlTime(t0, t1, k, 3), v] as [number, number]) };
}

/** Some key has a handle weight other than a third. */
export const hasWeightedHandles = (spline: Spline): boolean => spline.keys.some((k) => k.in?.weight !== undefined || k.out?.weight !== undefined);

/** True when the faint handles of every segment are drawn (and so need their legend). */
export const hasHandles = (spline: Spline): boolean =>
  spline.options.interpolation === 'catmull-rom' && spline.keys.length > 1 && spline.segmentCount <= HANDLE_LIMIT;

/** What the faint squares are, in the plot's legend and in its description for a screen reader. */
export const HANDLE_LEGEND = 'other segments’ b₁, b₂';

/** The faint handles of every segment are drawn (tangent-layers.ts); in exercise mode, once step 3 (their answer) is. */
export const handlesShown = (model: PlotModel): boolean => hasHandles(model.spline) && stepAnswered(model, 3);

/** The strong handles of the segment in use are drawn (tangent-layers.ts). */
export const currentHandlesShown = (model: PlotModel): boolean =>
  model.spline.options.interpolation === 'catmull-rom' && model.spline.keys.length > 1 && stepAnswered(model, 3);
