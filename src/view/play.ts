import type { Spline } from '../spline/core';
import { xDomain } from './plot/frame';

export interface Player {
  readonly playing: boolean;
  toggle(spline: Spline, t: number): void;
  stop(): void;
}

/** The slider's step: 0.1, or finer on a plotted range under 20, so the slider has ~200 stops. */
export function sliderStep(spline: Spline, t: number): number {
  const [lo, hi] = xDomain(spline, t);
  return Math.min(0.1, Number(((hi - lo) / 200).toPrecision(1)));
}

/**
 * Where a paused t lands: the lecture's 0.1 grid, as a dragged t line does; only on a plotted
 * range too narrow for 20 such stops, the slider's own step.
 */
export function pauseGrid(spline: Spline, t: number): number {
  const [lo, hi] = xDomain(spline, t);
  return hi - lo >= 2 ? 0.1 : sliderStep(spline, t);
}
