import type { PlotModel } from '../model';
import type { LookupNumbers } from '../model';
import { h, toNode, type VChild } from '../vnode';

/** One line of a card: <math> chunks and words; chunks wrap between each other on narrow screens. */
export type Row = VChild[];

/** What a step card shows: formula rows, a plain result line with the test hooks, and words to narrate. */
export interface StepContent {
  rows: Row[];
  result: VChild[];
  spoken: string;
  /** The card's own rows are still loading (late.ts): shown for now, drawn again when this load has finished. */
  waiting?: () => Promise<unknown>;
}

export type StepBuilder = (model: PlotModel, n: LookupNumbers) => StepContent;

/** A traced quantity: its shown text, and its value as a plain decimal in data-value (test hook). */
export const hook = (name: string, value: string, text: string) =>
  h(null, 'span', { class: 'sl-hook', 'data-trace': name, 'data-value': value }, [text]);

/** The same, as a DOM element, for views drawn once per change rather than patched. */
export const hookElement = (name: string, value: string, text: string): HTMLElement => toNode(hook(name, value, text)) as HTMLElement;

/** The multiplication sign of the cards' formulas (steps 3 and 4). */
export const dot = '·';
