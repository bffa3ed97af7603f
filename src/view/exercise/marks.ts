import type { ExerciseProgress, ExerciseTrace } from '../../model/exercise/index.ts';
import type { PlotMistake } from '../model';
import { gradeField } from './feedback';

/**
 * What the plot marks of the answers on record: every field whose last answer is wrong with a
 * diagnosis (its feedback names the method) is drawn as the student's own value; a field answered
 * right, revealed, or wrong in no known way is not. From the record alone, so a reload marks the
 * same. Undefined when nothing is to be marked.
 */
export function mistakeMarks(trace: ExerciseTrace, record: ExerciseProgress): PlotMistake | undefined {
  let segment: number | undefined;
  let u: PlotMistake['u'];
  let p: PlotMistake['p'];
  const controls: { k: number; value: NonNullable<PlotMistake['p']> }[] = [];
  for (const field of trace.steps.flatMap((s) => s.fields)) {
    const r = record[field.name];
    if (field.kind !== 'number' || r?.verdict !== 'incorrect') continue;
    const graded = gradeField(trace, field, r.given);
    if (graded.mistakes.length === 0 || !graded.value) continue;
    const value = graded.value;
    if (field.name === 'segment') segment = value.toNumber();
    else if (field.name === 'u') u = { value, given: r.given };
    else if (field.name === 'p') p = value;
    else controls.push({ k: Number(field.name.slice(1)), value });
  }
  if (segment === undefined && u === undefined && p === undefined && controls.length === 0) return undefined;
  return {
    ...(segment !== undefined ? { segment } : {}),
    ...(u !== undefined ? { u } : {}),
    ...(controls.length > 0 ? { controls } : {}),
    ...(p !== undefined ? { p } : {}),
  };
}
