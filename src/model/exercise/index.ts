/**
 * The exercise model (issue 13): everything the exercise page, the worksheet and the CLI need,
 * pure and exact. docs/architecture.md "The exercise model" describes the flow.
 */
export type { Exercise, ExactKey } from './exercise.ts';
export { exactKeys } from './exercise.ts';
export { exerciseOf, exerciseScopeProblem, stateOfExercise } from './from-state.ts';
export { answeredSteps, isDone } from './answered.ts';
export type { Answer, Grade, ParsedAnswer, Verdict } from './answer.ts';
export { gradeAnswer, MAX_ANSWER_LENGTH, parseAnswer, SIGNIFICANT_DIGITS } from './answer.ts';
export type { ChoiceField, ChoiceFieldName, ExerciseTrace, Field, FieldName, NumberField, NumberFieldName, TraceStep } from './trace.ts';
export { controlFieldNames, exerciseTrace, REGION_CHOICES, RULE_CHOICES, traceField } from './trace.ts';
export type { MistakeId, WrongValue } from './mistakes.ts';
export { diagnose, MISTAKE_IDS, wrongValues } from './mistakes.ts';
export type { HintLadder } from './hints.ts';
export { hintLadder, MISTAKE_WORDS } from './hints.ts';
export type { ExerciseKind, GeneratedExercise, Level } from './generate.ts';
export { DEFAULT_COUNT, generateExercises, LEVEL_KINDS, LEVELS, MAX_COUNT } from './generate.ts';
export type { DecodedProgress, ExerciseProgress, FieldProgress, Outcome, Progress, Score } from './progress.ts';
export { decodeProgress, emptyProgress, encodeProgress, outcomeOf, PROGRESS_VERSION, progressKey, recordAnswer, recordHint, scoreOf } from './progress.ts';
export type { AnswerDetail, CompleteDetail } from './events.ts';
export type { FixtureCase, Fixtures } from './fixtures.ts';
export { expectedOf, fixtures } from './fixtures.ts';
export { formatTestCase, TEST_TOLERANCE, testFileSource } from './test-file.ts';
