import type { ExerciseSet } from '../../model/exercise/params';
import type { AppState } from '../../model/state';
import { exerciseOf, exerciseTrace, generateExercises, hintLadder, stateOfExercise, type Exercise } from '../../model/exercise/index.ts';
import { mountFigure, type Figure } from '../figure';
import { el } from '../kit/dom';
import { statementOf } from './statement';

const STEP_TITLES = ['Find the interval', 'Compute u', 'Get the control points', 'Interpolate'];

/** Empty boxes to write the four steps' answers in, named as the lecture names them. */
function answerBoxes(exercise: Exercise): HTMLElement {
  const boxes = el('ol', 'sl-ws-boxes');
  boxes.setAttribute('aria-label', 'The four steps, to write in');
  exerciseTrace(exercise).steps.forEach(({ step, fields }) => {
    const li = el('li', 'sl-ws-box');
    li.append(el('p', 'sl-ws-step', `${step}. ${STEP_TITLES[step - 1]!}`));
    for (const f of fields) li.append(el('p', 'sl-ws-line', `${f.name === 'region' ? 't lies (before / after)' : f.name === 'rule' ? 'rule (clamp / extrapolate)' : f.name} =`));
    boxes.append(li);
  });
  return boxes;
}

/** The answer key: each exercise's exact answers with their working, the formula with the numbers in, then the value. */
function answerKey(exercises: readonly Exercise[]): HTMLElement {
  const key = el('section', 'sl-ws-key');
  key.dataset.answerKey = '';
  key.append(el('h2', '', 'Answer key'));
  exercises.forEach((exercise, k) => {
    const trace = exerciseTrace(exercise);
    const block = el('div', 'sl-ws-key-exercise');
    block.append(el('h3', '', `Exercise ${k + 1}`));
    const list = el('ul', '');
    for (const step of trace.steps) {
      for (const f of step.fields) {
        const ladder = hintLadder(trace, f.name);
        list.append(el('li', '', `${ladder.reveal}   (${ladder.formula})`));
      }
    }
    block.append(list);
    key.append(block);
  });
  return key;
}

/**
 * `mode=worksheet`: the set (or the state's own exercise) as a print layout: each exercise with its
 * plot (keys and curve, no answers) and boxes for the four steps, then the answer key on a page of
 * its own (print CSS: `.sl-ws-key` breaks before it).
 */
export function mountWorksheet(container: HTMLElement, set: ExerciseSet | null, state: AppState): Figure[] {
  const exercises: readonly Exercise[] = set ? generateExercises(set.seed, set.level, set.count) : [exerciseOf(state)];
  const sheet = el('div', 'sl-worksheet');
  container.append(sheet);
  const figures = exercises.map((exercise, k) => {
    const section = el('section', 'sl-ws-exercise');
    section.dataset.worksheetExercise = String(k + 1);
    section.append(el('h2', '', `Exercise ${k + 1}`), el('p', 'sl-ws-statement', statementOf(exercise)));
    const plot = el('div', 'sl-ws-plot');
    section.append(plot);
    sheet.append(section);
    return mountFigure(plot, stateOfExercise(exercise), { panels: [], editable: false, height: 260, exercise: { aside: answerBoxes(exercise) } });
  });
  sheet.append(answerKey(exercises));
  return figures;
}
