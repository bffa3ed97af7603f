import type { Num } from '../format';
import { formatText } from '../format';
import type { PlotModel } from '../model';
import type { TraceNumbers } from '../model';

/** One line of a card: <math> chunks and words; chunks wrap between each other on narrow screens. */
export type Row = (Element | string)[];

/** What a step card shows: formula rows, a plain result line with the test hooks, and words to narrate. */
export interface StepContent {
  rows: Row[];
  result: (Node | string)[];
  spoken: string;
}

export type StepBuilder = (model: PlotModel, n: TraceNumbers) => StepContent;

/** A traced quantity: its shown text, and its value as a plain decimal in data-value (test hook). */
export function trace(name: string, value: string, text: string): HTMLElement {
  const el = document.createElement('span');
  el.className = 'sl-trace';
  el.dataset.trace = name;
  el.dataset.value = value;
  el.textContent = text;
  return el;
}

export function strong(text: string): HTMLElement {
  const el = document.createElement('strong');
  el.textContent = text;
  return el;
}

/** "2, 4/3, −3, −4" */
export const listText = (xs: readonly Num[]): string => xs.map(formatText).join(', ');
