import type { ExerciseSet } from '../../model/exercise/params';
import type { AppState } from '../../model/state';
import {
  answeredSteps,
  decodeProgress,
  emptyProgress,
  encodeProgress,
  exerciseOf,
  exerciseTrace,
  generateExercises,
  progressKey,
  recordAnswer,
  recordHint,
  scoreOf,
  stateOfExercise,
  type Exercise,
  type ExerciseTrace,
  type Field,
  type FieldName,
  type Progress,
  type Score,
} from '../../model/exercise/index.ts';
import type { AnswerDetail, CompleteDetail } from '../../model/exercise/events.ts';
import { mountFigure, type Figure } from '../figure';
import { button, el } from '../kit/dom';
import { createExerciseCards, type Feedback } from './cards';
import { feedbackOf, gradeField, hintsOf } from './feedback';
import { mistakeMarks } from './marks';
import { mistakeLayer, mistakeMarksLayer } from '../plot/mistake-layer';
import { statementOf } from './statement';

export type { AnswerDetail, CompleteDetail };
/** For the element, which reads its mode before this chunk is here (exercise/params.ts withinScope). */
export { exerciseScopeProblem } from '../../model/exercise/from-state.ts';

export interface ExerciseOptions {
  /** A generated set (kept in storage per seed and level), or null: the state's own exercise, not kept. */
  readonly set: ExerciseSet | null;
  readonly state: AppState;
  /** Where progress is kept; null where the browser gives none (a sandboxed frame). */
  readonly storage: Storage | null;
  readonly onAnswer?: (detail: AnswerDetail) => void;
  readonly onComplete?: (detail: CompleteDetail) => void;
  readonly height?: number;
  readonly deferDraw?: boolean;
}

export interface ExerciseView {
  readonly figure: Figure;
  destroy(): void;
}

/** The browser's localStorage, or null when reading it throws (storage disabled, a sandboxed frame). */
export function browserStorage(win: Window): Storage | null {
  try {
    return win.localStorage;
  } catch {
    return null;
  }
}


/**
 * Exercise mode: the figure shows the keys, the curve and t; the cards beside it ask the four steps
 * in turn, grade each answer exactly, name a known mistake, give hints, and open the next step once
 * one is right or revealed. The plot draws a step's answer only then. A generated set adds
 * previous/next, a score and progress kept in storage; "Start over" clears it.
 */
export function mountExercise(container: HTMLElement, options: ExerciseOptions): ExerciseView {
  const { set, storage } = options;
  const exercises: readonly Exercise[] = set ? generateExercises(set.seed, set.level, set.count) : [exerciseOf(options.state)];
  const key = set ? progressKey(set.seed, set.level) : null;
  const read = (): { progress: Progress; note: string | null } => {
    if (!set || !key) return { progress: emptyProgress(0, 1, 1), note: null };
    let stored: string | null = null;
    try {
      stored = storage?.getItem(key) ?? null;
    } catch {
      return { progress: emptyProgress(set.seed, set.level, set.count), note: 'Progress cannot be kept in this browser (storage is off).' };
    }
    return decodeProgress(stored, set.seed, set.level, set.count);
  };
  let { progress, note } = read();
  let trace: ExerciseTrace = exerciseTrace(exercises[progress.current]!);
  let completed = scoreOf(progress, exercises).done === exercises.length;

  const uid = `sl-ex${++sessions}`;
  const aside = el('section', 'sl-steps sl-exercise');
  aside.setAttribute('aria-labelledby', `${uid}-title`);
  const head = el('div', 'sl-steps-head');
  const title = el('h2', '', 'Your turn');
  title.id = `${uid}-title`;
  const nav = el('div', 'sl-steps-nav');
  const prev = button('◀ Previous', '', () => go(progress.current - 1), 'sl-button');
  prev.dataset.exerciseNav = 'previous';
  prev.setAttribute('aria-label', 'Previous exercise');
  const next = button('Next ▶', '', () => go(progress.current + 1), 'sl-button');
  next.dataset.exerciseNav = 'next';
  next.setAttribute('aria-label', 'Next exercise');
  if (set) nav.append(prev, next);
  head.append(title, nav);
  const statement = el('p', 'sl-ex-statement');
  statement.dataset.exerciseStatement = '';
  const noteLine = el('p', 'sl-ex-note');
  noteLine.setAttribute('role', 'status');
  noteLine.dataset.exerciseNote = '';
  const cards = createExerciseCards(uid, { check, hint });
  const foot = el('div', 'sl-ex-foot');
  const score = el('p', 'sl-ex-score');
  score.dataset.score = '';
  const startOver = button('Start over', 'Clear every answer of this set and begin again', () => restart(), 'sl-button');
  startOver.dataset.exerciseNav = 'start-over';
  foot.append(score, startOver);
  aside.append(head, statement, noteLine, cards.root, foot);

  const figure = mountFigure(container, stateOfExercise(exercises[progress.current]!), {
    panels: [],
    editable: false,
    exercise: { aside, marks: { under: mistakeLayer, over: mistakeMarksLayer } },
    height: options.height,
    deferDraw: options.deferDraw,
  });

  const record = () => progress.exercises[progress.current] ?? {};
  const fields = (): Field[] => trace.steps.flatMap((s) => s.fields);
  const fieldOf = (name: FieldName) => fields().find((f) => f.name === name)!;
  const stepOf = (name: FieldName) => trace.steps.find((s) => s.fields.some((f) => f.name === name))!.step;

  function save(): void {
    if (!key || !storage) return;
    try {
      storage.setItem(key, encodeProgress(progress));
    } catch {
      noteLine.textContent = 'Progress could not be saved in this browser (storage is full or off).';
    }
  }

  function describeExercise(): void {
    const where = set ? `Exercise ${progress.current + 1} of ${exercises.length} (level ${set.level}). ` : '';
    statement.textContent = `${where}${statementOf(trace.exercise)}`;
    prev.setAttribute('aria-disabled', String(progress.current <= 0));
    next.setAttribute('aria-disabled', String(progress.current >= exercises.length - 1));
  }

  function paintScore(): Score {
    const s = scoreOf(progress, exercises);
    score.textContent = `Right first time ${s.firstTime} · after hints ${s.afterHints} · shown ${s.revealed} · ${s.done} of ${s.total} done`;
    score.dataset.firstTime = String(s.firstTime);
    score.dataset.afterHints = String(s.afterHints);
    score.dataset.revealed = String(s.revealed);
    score.dataset.done = String(s.done);
    return s;
  }

  const feedbackMap = () => new Map(fields().map((f) => [f.name, feedbackOf(trace, f, record()[f.name])] as const).filter((x): x is [FieldName, Feedback] => x[1] !== undefined));
  const hintMap = () => new Map(fields().map((f) => [f.name, hintsOf(trace, f, record()[f.name])] as const));

  /** Everything for the exercise on screen: the statement, the cards, the plot's answered steps, the score. */
  function showExercise(): void {
    trace = exerciseTrace(exercises[progress.current]!);
    figure.setState(stateOfExercise(trace.exercise));
    describeExercise();
    noteLine.textContent = note ?? '';
    noteLine.hidden = !note;
    cards.build(trace, record(), feedbackMap(), hintMap());
    refresh();
  }

  /** After any change: which steps are open, what the plot may draw (with the diagnosed mistakes on record), the score; the first field to answer. */
  function refresh(): HTMLElement | null {
    const answered = answeredSteps(trace, record());
    figure.setAnswered(answered, mistakeMarks(trace, record()));
    const first = cards.open(answered, record());
    const s = paintScore();
    if (!completed && s.done === s.total) {
      completed = true;
      options.onComplete?.({ seed: set?.seed ?? null, level: set?.level ?? null, score: s.firstTime + s.afterHints, total: s.total, breakdown: { firstTime: s.firstTime, afterHints: s.afterHints, revealed: s.revealed } });
    }
    return first;
  }

  function paintField(name: FieldName): Feedback | undefined {
    const f = fieldOf(name);
    const r = record()[name];
    const fb = feedbackOf(trace, f, r);
    cards.update(name, record(), fb, hintsOf(trace, f, r));
    return fb;
  }

  const fieldWords = (name: FieldName) => (name === 'region' ? 'where t lies' : name === 'rule' ? 'the rule' : name);

  function check(step: number, given: readonly { name: FieldName; given: string }[]): void {
    const spoken: string[] = [];
    let focus: HTMLElement | null = null;
    for (const { name, given: text } of given) {
      const existing = record()[name];
      if (existing && (existing.verdict === 'correct' || existing.verdict === 'revealed')) continue;
      const graded = gradeField(trace, fieldOf(name), text);
      progress = recordAnswer(progress, progress.current, name, text, graded.verdict);
      const fb = paintField(name);
      spoken.push(`${fieldWords(name)}: ${fb?.text ?? ''}`);
      options.onAnswer?.({ exercise: progress.current, step, field: name, given: text, verdict: graded.verdict, mistake: graded.mistakes, attempt: record()[name]!.attempts });
      if (graded.verdict !== 'correct' && !focus) focus = cards.root.querySelector<HTMLElement>(`[data-answer="${name}"]`);
    }
    save();
    const first = refresh();
    if (spoken.length > 0) figure.say(spoken.join(' '));
    (focus ?? first ?? next)?.focus();
  }

  function hint(name: FieldName): void {
    progress = recordHint(progress, progress.current, name);
    const r = record()[name]!;
    const fb = paintField(name);
    save();
    if (r.verdict === 'revealed') {
      options.onAnswer?.({ exercise: progress.current, step: stepOf(name), field: name, given: r.given, verdict: 'revealed', mistake: [], attempt: r.attempts });
      figure.say(`${fieldWords(name)}: ${fb?.text ?? ''}`);
      const first = refresh();
      (first ?? next).focus();
      return;
    }
    const rungs = hintsOf(trace, fieldOf(name), r);
    figure.say(`Hint for ${fieldWords(name)}: ${rungs[rungs.length - 1] ?? ''}`);
    refresh();
    cards.root.querySelector<HTMLElement>(`[data-hint="${name}"]`)?.focus();
  }

  function go(index: number): void {
    if (index < 0 || index >= exercises.length || index === progress.current) return;
    progress = { ...progress, current: index };
    note = null;
    save();
    showExercise();
    figure.say(statement.textContent ?? '');
  }

  function restart(): void {
    try {
      if (key) storage?.removeItem(key);
    } catch {
      // Nothing kept to clear.
    }
    progress = set ? emptyProgress(set.seed, set.level, set.count) : emptyProgress(0, 1, 1);
    completed = false;
    note = null;
    showExercise();
    figure.say(`Started over. ${statement.textContent ?? ''}`);
    cards.root.querySelector<HTMLElement>('[data-answer]')?.focus();
  }

  showExercise();
  return { figure, destroy: () => figure.destroy() };
}

let sessions = 0;
