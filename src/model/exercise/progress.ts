import type { Verdict } from './answer.ts';
import { MAX_ANSWER_LENGTH } from './answer.ts';
import type { Exercise } from './exercise.ts';
import { LEVELS, MAX_COUNT, type Level } from './generate.ts';
import { exerciseTrace, type FieldName } from './trace.ts';

/**
 * Progress through one exercise set, as the page keeps it in the browser's storage (one entry per seed
 * and level, under {@link progressKey}). Versioned: a stored shape of another version is set
 * aside with a note, never read as this one.
 */
export const PROGRESS_VERSION = 1;

/** A field's last answer: the text as typed, its verdict (or `revealed`), how many checks and hints it took. */
export interface FieldProgress {
  readonly given: string;
  readonly verdict: Verdict | 'revealed';
  /** How many times the answer was checked. */
  readonly attempts: number;
  /** How many rungs of the hint ladder were shown (0–3; the third is the reveal). */
  readonly hints: number;
}

export type ExerciseProgress = Readonly<Partial<Record<FieldName, FieldProgress>>>;

export interface Progress {
  readonly version: typeof PROGRESS_VERSION;
  readonly seed: number;
  readonly level: Level;
  readonly count: number;
  /** The exercise on screen, 0-based. */
  readonly current: number;
  /** One record per exercise of the set, `count` of them. */
  readonly exercises: readonly ExerciseProgress[];
}

/**
 * How an exercise ended: every field right without a hint or a wrong answer (`first-time`),
 * right in the end after a hint or a wrong answer (`after-hints`), or any field revealed.
 */
export type Outcome = 'first-time' | 'after-hints' | 'revealed';

export interface Score {
  readonly firstTime: number;
  readonly afterHints: number;
  readonly revealed: number;
  /** Exercises finished (the three above) and in the set. */
  readonly done: number;
  readonly total: number;
}

/** The storage key of a set's progress. */
export function progressKey(seed: number, level: Level): string {
  return `spline-lookup:exercise:${seed}:${level}`;
}

export function emptyProgress(seed: number, level: Level, count: number): Progress {
  return { version: PROGRESS_VERSION, seed, level, count, current: 0, exercises: Array.from({ length: count }, () => ({})) };
}

export function encodeProgress(progress: Progress): string {
  return JSON.stringify(progress);
}

const VERDICTS: readonly string[] = ['correct', 'close', 'incorrect', 'invalid', 'revealed'];
const FIELDS: readonly string[] = ['segment', 'region', 'rule', 'u', 'b0', 'b1', 'b2', 'b3', 'p'];
const isObject = (x: unknown): x is Record<string, unknown> => typeof x === 'object' && x !== null && !Array.isArray(x);
const isCount = (x: unknown, max: number): x is number => Number.isInteger(x) && (x as number) >= 0 && (x as number) <= max;

function fieldProblem(name: string, value: unknown): string | null {
  if (!FIELDS.includes(name)) return `an unknown field "${name.slice(0, 20)}"`;
  if (!isObject(value)) return `field ${name} is not a record`;
  if (typeof value.given !== 'string' || value.given.length > MAX_ANSWER_LENGTH) return `field ${name}: the answer is not a short text`;
  if (typeof value.verdict !== 'string' || !VERDICTS.includes(value.verdict)) return `field ${name}: an unknown verdict`;
  if (!isCount(value.attempts, 1e6) || !isCount(value.hints, 3)) return `field ${name}: attempts or hints are not small whole numbers`;
  return null;
}

/** Why a stored value is not a version-1 progress record, or null when it is one. */
function progressProblem(value: unknown): string | null {
  if (!isObject(value)) return 'it is not a record';
  if (value.version !== PROGRESS_VERSION) {
    return typeof value.version === 'number' ? `it is from version ${value.version} (this page reads version ${PROGRESS_VERSION})` : 'it has no version';
  }
  if (!Number.isSafeInteger(value.seed) || !LEVELS.includes(value.level as Level)) return 'its seed or level is not valid';
  if (!isCount(value.count, MAX_COUNT) || value.count < 1 || !Array.isArray(value.exercises) || value.exercises.length !== value.count) {
    return 'its exercise list does not match its count';
  }
  if (!isCount(value.current, value.count - 1)) return 'its current exercise is out of range';
  for (const [k, exercise] of (value.exercises as unknown[]).entries()) {
    if (!isObject(exercise)) return `exercise ${k} is not a record`;
    for (const [name, field] of Object.entries(exercise)) {
      const problem = fieldProblem(name, field);
      if (problem) return `exercise ${k}: ${problem}`;
    }
  }
  return null;
}

/** A decoded progress record, and a note for the student when the stored one was set aside (else null). */
export interface DecodedProgress {
  readonly progress: Progress;
  readonly note: string | null;
}

/**
 * Read a set's stored progress (`stored` as the storage's getItem gave it). Never throws: missing
 * data gives a fresh record; corrupt data, another version's or another set's gives a fresh
 * record and a note saying why. A stored set of another count keeps the exercises both share.
 */
export function decodeProgress(stored: string | null, seed: number, level: Level, count: number): DecodedProgress {
  const fresh = emptyProgress(seed, level, count);
  if (stored === null) return { progress: fresh, note: null };
  const setAside = (why: string) => ({ progress: fresh, note: `Saved progress was set aside because ${why}; starting afresh.` });
  let value: unknown;
  try {
    value = JSON.parse(stored);
  } catch {
    return setAside('it could not be read (not JSON)');
  }
  const problem = progressProblem(value);
  if (problem) return setAside(problem);
  const progress = value as Progress;
  if (progress.seed !== seed || progress.level !== level) return setAside(`it belongs to exercise ${progress.seed} at level ${progress.level}`);
  if (progress.count === count) return { progress, note: null };
  const exercises = fresh.exercises.map((empty, k) => progress.exercises[k] ?? empty);
  return { progress: { ...fresh, exercises, current: Math.min(progress.current, count - 1) }, note: null };
}

function updateField(progress: Progress, index: number, field: FieldName, change: (old: FieldProgress) => FieldProgress): Progress {
  const exercise = progress.exercises[index];
  if (!exercise) throw new RangeError(`exercise ${index} is not in this set (0 to ${progress.count - 1})`);
  const old = exercise[field] ?? { given: '', verdict: 'invalid', attempts: 0, hints: 0 };
  const exercises = progress.exercises.slice();
  exercises[index] = { ...exercise, [field]: change(old) };
  return { ...progress, exercises };
}

/** The progress with one checked answer recorded (the page grades it with gradeAnswer first). */
export function recordAnswer(progress: Progress, index: number, field: FieldName, given: string, verdict: Verdict): Progress {
  return updateField(progress, index, field, (old) => ({ ...old, given, verdict, attempts: old.attempts + 1 }));
}

/** The progress with one more hint shown for a field; the third rung is the reveal. */
export function recordHint(progress: Progress, index: number, field: FieldName): Progress {
  return updateField(progress, index, field, (old) => {
    const hints = Math.min(old.hints + 1, 3);
    return { ...old, hints, verdict: hints === 3 ? 'revealed' : old.verdict };
  });
}

/** How an exercise ended, given the fields its trace asks; null while a field is not yet right or revealed. */
export function outcomeOf(exercise: ExerciseProgress, fields: readonly FieldName[]): Outcome | null {
  const records = fields.map((name) => exercise[name]);
  if (records.some((r) => !r || (r.verdict !== 'correct' && r.verdict !== 'revealed'))) return null;
  if (records.some((r) => r!.verdict === 'revealed')) return 'revealed';
  return records.every((r) => r!.attempts === 1 && r!.hints === 0) ? 'first-time' : 'after-hints';
}

/** The set's score: each exercise's outcome, counted; `exercises` are the set's, in order. */
export function scoreOf(progress: Progress, exercises: readonly Exercise[]): Score {
  const counts = { 'first-time': 0, 'after-hints': 0, revealed: 0 };
  exercises.forEach((exercise, k) => {
    const fields = exerciseTrace(exercise).steps.flatMap((s) => s.fields.map((f) => f.name));
    const outcome = outcomeOf(progress.exercises[k] ?? {}, fields);
    if (outcome) counts[outcome]++;
  });
  const done = counts['first-time'] + counts['after-hints'] + counts.revealed;
  return { firstTime: counts['first-time'], afterHints: counts['after-hints'], revealed: counts.revealed, done, total: exercises.length };
}
