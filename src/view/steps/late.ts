import type { PlotModel } from '../model';
import type { KeyTangents } from '../../spline/core';
import type { Num } from '../format';
import type { StepContent } from './content';

/** late-rows.ts's builders. */
export type LateRows = typeof import('./late-rows');

let rows: LateRows | null = null;
let source: (() => Promise<LateRows>) | null = null;
let loading: Promise<LateRows> | null = null;
/** Why the last load failed (a lost network without the offline cache), until one succeeds. */
let failure: string | null = null;

/** The builders if they are here; null until the first loadLateRows() has finished. */
export const lateRows = (): LateRows | null => rows;

/**
 * Where the builders come from, as the page says, like FigureOptions.loadViews: a chunk loaded when
 * first needed (the demo: `() => import(…late-rows)`), or the module itself, bundled (the one-file
 * embed, where a dynamic import would cost the whole file lazy-initialising wrappers).
 */
export function provideLateRows(from: LateRows | (() => Promise<LateRows>)): void {
  if (typeof from === 'function') source = from;
  else rows = from;
}

/** Load the builders (once). */
export function loadLateRows(): Promise<LateRows> {
  if (rows) return Promise.resolve(rows);
  if (!source) return Promise.reject(new Error('the page gave no step rows (provideLateRows)'));
  loading ??= source().then(
    (m) => {
      failure = null;
      return (rows = m);
    },
    (e: unknown) => {
      loading = null;
      failure = e instanceof Error ? e.message : String(e);
      throw e;
    },
  );
  return loading;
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
 * its result line, whose numbers the lookup already has, under a line saying the rows are coming,
 * or why they did not come.
 */
export function waitingStep(step: number, result: StepContent['result']): StepContent {
  const rows = failure === null ? '…' : `This step's rows could not be loaded (${failure}); the next change tries again.`;
  return { rows: [[rows]], result, spoken: `Step ${step} of 4.`, waiting: true };
}
