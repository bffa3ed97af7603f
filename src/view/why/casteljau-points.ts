import { deCasteljau } from '../../spline/core';
import type { PlotModel } from '../model';

/**
 * The construction's points: level j has n − j + 1 points, each [t, p]. Apart from the view
 * (casteljau.ts), since the main plot's labels keep clear of them and the view loads later.
 */
export function casteljauPoints(model: PlotModel): [number, number][][] {
  const { lookup: l } = model;
  const n = l.controls.length - 1;
  const h = l.t1 - l.t0;
  // t is linear in u, so the control points sit at times t_i + k·h/n and blend the same way.
  const times = l.controls.map((_, k) => l.t0 + (k * h) / Math.max(1, n));
  const ts = deCasteljau(times, l.u);
  const ps = deCasteljau(l.controls, l.u);
  return ps.map((level, j) => level.map((p, k) => [ts[j]![k]!, p] as [number, number]));
}
