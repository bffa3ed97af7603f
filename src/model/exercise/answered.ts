import type { ExerciseProgress } from './progress.ts';
import type { ExerciseTrace } from './trace.ts';

/** A field is done when it was answered right or revealed: its answer may be shown from then on. */
export const isDone = (record: ExerciseProgress[keyof ExerciseProgress]): boolean =>
  record !== undefined && (record.verdict === 'correct' || record.verdict === 'revealed');

/**
 * How many steps, from step 1 on, have every field done (0–4). Step k + 1 opens for answers once
 * this is k, and the plot and the page may show the answers of the first this-many steps only.
 */
export function answeredSteps(trace: ExerciseTrace, progress: ExerciseProgress): number {
  let n = 0;
  for (const step of trace.steps) {
    if (!step.fields.every((f) => isDone(progress[f.name]))) break;
    n++;
  }
  return n;
}
