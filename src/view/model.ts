import type { Scene } from '../model/scene';
import type { Num } from './format';
import type { Frame } from './plot/frame';

/** Everything a view layer draws from: the scene (state, spline, lookup, comparisons), and where it is drawn. */
export interface PlotModel extends Scene {
  readonly frame: Frame;
  /** Index of the key selected with click or Tab, if any. */
  readonly selected: number | null;
  /**
   * Exercise mode: how many steps, from step 1 on, are answered (right or revealed), 0–4. Only
   * their answers are drawn: no segment, u, control point or p(t) before its step is answered.
   * Absent in explore mode, where the steps up to state.step are drawn.
   */
  readonly answered?: number;
  /** Exercise mode: the diagnosed wrong answers drawn on the plot as the student's (see PlotMistake), or absent. */
  readonly mistake?: PlotMistake;
}

/** What diagnosed wrong answers look like on the plot: only the student's own answers, never the right ones. */
export interface PlotMistake {
  /** The segment the student named (a neighbour of the right one), outlined. */
  readonly segment?: number;
  /** The student's u, ticked on the segment (answered by then), labelled with the text they typed. */
  readonly u?: { readonly value: Num; readonly given: string };
  /** The student's control points b_k, hollow at their places on the segment. */
  readonly controls?: readonly { readonly k: number; readonly value: Num }[];
  /** The student's p, hollow on the t line. */
  readonly p?: Num;
}

/** The last step whose layers and labels are drawn: the one shown, or in exercise mode the last one answered (0: none). */
export function drawnStep(model: Pick<PlotModel, 'state' | 'answered'>): number {
  return model.answered ?? model.state.step;
}

/** Whether step k's answer may be drawn (always in explore mode). */
export function stepAnswered(model: Pick<PlotModel, 'answered'>, step: number): boolean {
  return model.answered === undefined || model.answered >= step;
}

/** The traced numbers, exact where possible. */
export interface LookupNumbers {
  t: Num;
  t0: Num;
  t1: Num;
  u: Num;
  p: Num;
  controls: Num[];
  weights: Num[];
  slope: Num | undefined;
}

export function lookupNumbers(model: Pick<PlotModel, 'lookup' | 'exact'>): LookupNumbers {
  const { lookup: l, exact: e } = model;
  if (e) {
    return { t: e.t, t0: e.t0, t1: e.t1, u: e.u, p: e.p, controls: [...e.controls], weights: [...e.weights], slope: e.slope };
  }
  return { t: l.t, t0: l.t0, t1: l.t1, u: l.u, p: l.p, controls: [...l.controls], weights: [...l.weights], slope: l.slope };
}

/** The test hooks' values: the exact value's nearest double when exact, else the float lookup. */
export function hookValues(model: Pick<PlotModel, 'lookup' | 'exact'>): Record<'segment' | 't0' | 't1' | 'u' | 'p' | 'controls', string> {
  const { lookup: l, exact: e } = model;
  const n = (x: { toNumber(): number } | undefined, f: number) => String(x ? x.toNumber() : f);
  return {
    segment: String(l.segment),
    t0: n(e?.t0, l.t0),
    t1: n(e?.t1, l.t1),
    u: n(e?.u, l.u),
    p: n(e?.p, l.p),
    controls: (e ? e.controls.map((c) => c.toNumber()) : l.controls).map(String).join(','),
  };
}

/**
 * Outside the keys, what the other out-of-range rule gives at the same t (exact where the keys
 * allow): the lecture sets clamp and extrapolate side by side. Null inside the keys.
 */
export function otherRuleAt(model: Pick<PlotModel, 'lookup' | 'compare' | 'spline'>): { rule: string; p: Num } | null {
  const { lookup } = model;
  // A cycle has no other rule to set beside it: its repetitions are drawn instead.
  if (lookup.region === 'inside' || lookup.cycle || model.spline.keys.length < 2) return null;
  const other = model.compare.otherRule;
  let p: Num;
  try {
    p = other.lookupExact(lookup.t).p;
  } catch {
    p = other.evaluate(lookup.t);
  }
  return { rule: other.options.extrapolation, p };
}
