import type { PlotModel } from '../model';
import type { KeyTangents } from '../../spline';
import type { Num } from '../format';
import type { StepContent } from './content';

/** late-rows.ts's builders, once loaded. */
export type LateRows = typeof import('./late-rows');

let rows: LateRows | null = null;
let loading: Promise<LateRows> | null = null;

/** The builders if they are here; null until the first loadLateRows() has finished (or provideLateRows). */
export const lateRows = (): LateRows | null => rows;

/** Load the builders (once): the demo's chunk. The one-file embed hands them in with provideLateRows. */
export function loadLateRows(): Promise<LateRows> {
  loading ??= import('./late-rows').then(
    (m) => (rows = m),
    (e: unknown) => {
      loading = null;
      throw e;
    },
  );
  return loading;
}

/** A page that bundles the builders gives them here, so no card ever waits for them. */
export function provideLateRows(m: LateRows): void {
  rows = m;
}

/** Does segment i need tangent-rows.ts: a rule or a key's own tangents beyond the lecture's two rules, or a constant segment? */
export function ownRule(model: PlotModel, tangents: readonly KeyTangents<Num>[] | undefined): boolean {
  const rule = model.spline.options.tangents;
  if (model.lookup.mode === 'constant') return true;
  if (!tangents || model.lookup.mode !== 'cubic') return false;
  return !(rule === 'uniform' || rule === 'time-scaled') || tangents.some((k) => k.source !== 'rule');
}

/**
 * What a card shows while its rows load (a few milliseconds; the step list is aria-busy meanwhile):
 * its result line, whose numbers the lookup already has, under a line saying the rows are coming.
 */
export function waitingStep(step: number, result: StepContent['result']): StepContent {
  return { rows: [['…']], result, spoken: `Step ${step} of 4.`, waiting: true };
}
