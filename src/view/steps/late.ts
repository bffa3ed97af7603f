import type { PlotModel } from '../model';
import type { KeyTangents } from '../../spline/core';
import type { Num } from '../format';
import type { StepContent } from './content';
import { latePart } from '../kit/part';

/** late-rows.ts's builders. */
export type LateRows = typeof import('./late-rows');

const rows = latePart<LateRows>('step rows', 'provideLateRows');

/** The builders if they are here; null until the first loadLateRows() has finished. */
export const lateRows = (): LateRows | null => rows.module;

/**
 * Where the builders come from, as the page says, like FigureOptions.loadViews: a chunk loaded when
 * first needed (the demo: `() => import(…late-rows)`), or the module itself, bundled (the one-file
 * embed, where a dynamic import would cost the whole file lazy-initialising wrappers).
 */
export const provideLateRows = (from: LateRows | (() => Promise<LateRows>)): void => rows.provide(from);

/** Load the builders (once; a failed load is tried again by the next call). */
export const loadLateRows = (): Promise<LateRows> => rows.load();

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
  const failure = rows.failure;
  const line = failure === null ? '…' : `This step's rows could not be loaded (${failure}); the next change tries again.`;
  return { rows: [[line]], result, spoken: `Step ${step} of 4.`, waiting: true };
}
