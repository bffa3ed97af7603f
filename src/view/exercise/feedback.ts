import {
  diagnose,
  gradeAnswer,
  hintLadder,
  MISTAKE_WORDS,
  type ExerciseTrace,
  type Field,
  type FieldProgress,
  type MistakeId,
  type Verdict,
} from '../../model/exercise/index.ts';
import type { Rational } from '../../spline/core';
import type { Feedback } from './cards';

/** A checked answer: its verdict, the mistakes diagnosed when it is wrong, and the grader's message. */
export interface Graded {
  readonly verdict: Verdict;
  readonly mistakes: readonly MistakeId[];
  readonly message: string | null;
  /** The number read (null for a choice or text that is not a number). */
  readonly value: Rational | null;
}

/** Grade one field's text: numbers exactly (gradeAnswer, then diagnose when wrong), choices by name. */
export function gradeField(trace: ExerciseTrace, field: Field, given: string): Graded {
  if (field.kind === 'choice') {
    if (given === '') return { verdict: 'invalid', mistakes: [], message: `choose one of ${field.choices.join(', ')}`, value: null };
    return { verdict: given === field.expected ? 'correct' : 'incorrect', mistakes: [], message: null, value: null };
  }
  const grade = gradeAnswer(given, field.expected);
  const mistakes = grade.verdict === 'incorrect' && grade.value ? diagnose(trace.exercise, field.name, grade.value, trace) : [];
  return { verdict: grade.verdict, mistakes, message: grade.message, value: grade.value };
}

/** The answer as the feedback writes it once it may be shown: `u = 1/3`, with the Unicode minus. */
const shown = (field: Field): string =>
  field.kind === 'choice' ? field.expected : `${field.name} = ${field.expected.toString().replace(/-/g, '−')}`;

/** After a right decimal, the exact value it stands for (`✓ Right, = 1/3`); nothing more after an exact one. */
function exactlyShown(field: Field, given: string): string {
  if (field.kind === 'choice' || !/[.eE]/.test(given)) return '';
  return `: ${shown(field)}`;
}

/**
 * What the feedback under a field says, from its record alone (so a reload says it again): nothing
 * before a check; the verdict in words, and for a wrong number the mistakes it matches. The answer
 * itself only once it is right or revealed.
 */
export function feedbackOf(trace: ExerciseTrace, field: Field, record: FieldProgress | undefined): Feedback | undefined {
  if (!record) return undefined;
  if (record.verdict === 'revealed') return { verdict: 'revealed', mistakes: [], text: `Shown: ${hintLadder(trace, field.name).reveal}.` };
  if (record.attempts === 0) return undefined;
  const graded = gradeField(trace, field, record.given);
  switch (graded.verdict) {
    case 'correct':
      return { verdict: 'correct', mistakes: [], text: `✓ Right${exactlyShown(field, record.given)}` };
    case 'close':
      return { verdict: 'close', mistakes: [], text: `≈ Close: ${graded.message ?? ''}.` };
    case 'invalid':
      return { verdict: 'invalid', mistakes: [], text: `⚠ Not a number I can read: ${graded.message ?? ''}.` };
    case 'incorrect': {
      const words = graded.mistakes.map((id) => MISTAKE_WORDS[id]).join(' ');
      return { verdict: 'incorrect', mistakes: graded.mistakes, text: `✗ Not right. ${words || 'Try again, or ask for a hint.'}` };
    }
  }
}

/** The hint rungs shown so far (the first, then the formula); the third, the answer, is the revealed feedback. */
export function hintsOf(trace: ExerciseTrace, field: Field, record: FieldProgress | undefined): string[] {
  const rungs = Math.min(record?.hints ?? 0, 2);
  if (rungs === 0) return [];
  const ladder = hintLadder(trace, field.name);
  return [ladder.first, ladder.formula].slice(0, rungs);
}
