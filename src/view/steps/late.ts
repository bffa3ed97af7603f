import type { PlotModel } from '../model';
import type { KeyTangents } from '../../spline/core';
import type { Num } from '../format';
import type { StepContent } from './content';
import { latePart, type LatePart } from '../kit/part';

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

/** late-cards.ts's builders: the cards of steps 2–4. */
export type LateCards = typeof import('./late-cards');

const cards = latePart<LateCards>('step cards', 'provideLateCards');

/** The builders of steps 2–4 if they are here; null until the first loadLateCards() has finished. */
export const lateCards = (): LateCards | null => cards.module;

/** Where the builders of steps 2–4 come from (see provideLateRows). */
export const provideLateCards = (from: LateCards | (() => Promise<LateCards>)): void => cards.provide(from);

/** Load the builders of steps 2–4 (once; a failed load is tried again by the next call). */
export const loadLateCards = (): Promise<LateCards> => cards.load();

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
export function waitingStep(step: number, result: StepContent['result'], part: LatePart<unknown> = rows): StepContent {
  const failure = part.failure;
  const line = failure === null ? '…' : `This step's rows could not be loaded (${failure}); the next change tries again.`;
  return { rows: [[line]], result, spoken: `Step ${step} of 4.`, waiting: part.load };
}

/** A card of steps 2–4 before its builder is here: the waiting line alone (its result line is the builder's too). */
export const waitingCard = (step: number): StepContent => waitingStep(step, [], cards);
