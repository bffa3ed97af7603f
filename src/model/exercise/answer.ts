import { Rational } from '../../spline/core.ts';
import { parseNumber, quote } from '../number.ts';

/**
 * How a typed answer compares with the exact value:
 * - `correct`: equal to it, or a decimal of at least {@link SIGNIFICANT_DIGITS} significant digits
 *   that is the exact value rounded to the digits given;
 * - `close`: a decimal with fewer significant digits that rounds right (ask for more);
 * - `incorrect`: a number that is neither;
 * - `invalid`: not a number at all (the text is kept; {@link Grade.message} says why).
 */
export type Verdict = 'correct' | 'close' | 'incorrect' | 'invalid';

/** A decimal must have this many significant digits to count as `correct` when it is not exact. */
export const SIGNIFICANT_DIGITS = 3;
/** Longer answers are `invalid` at once: no answer a student types by hand is this long. */
export const MAX_ANSWER_LENGTH = 100;
/** Exponents beyond this are refused: 10^exponent is built exactly, so 1e999999999 must not be tried. */
export const MAX_EXPONENT = 400;

/**
 * A typed number read exactly. Integers and fractions are `exact`; a decimal carries how many
 * digits it gives (`places` after the point, negative for 1e3; `significant` from the first
 * non-zero digit on), since `0.33` claims less than `0.333`.
 */
export type Answer =
  | { readonly form: 'integer' | 'fraction'; readonly value: Rational }
  | { readonly form: 'decimal'; readonly value: Rational; readonly places: number; readonly significant: number };

export type ParsedAnswer = { ok: true; answer: Answer } | { ok: false; message: string };

/** The result of grading one answer; `message` is set for `close` and `invalid`. */
export interface Grade {
  readonly verdict: Verdict;
  /** The number read, or null when the text is not one. */
  readonly value: Rational | null;
  readonly message: string | null;
}

const EXPECTED = '(expected a number like 2, -0.25 or 1/3)';
const DECIMAL = /^([+-]?)(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?$/;

function invalid(message: string): ParsedAnswer {
  return { ok: false, message };
}

/** A decimal's exact value and digits, or why it is not one (the number parser's reasons). */
function readDecimal(text: string): ParsedAnswer {
  const match = DECIMAL.exec(text);
  const [, sign = '', whole = '', fraction = '', exponentText] = match ?? [];
  if (!match || (whole === '' && fraction === '')) {
    const parsed = parseNumber(text);
    const message = parsed.ok ? `${quote(text)} is not a number ${EXPECTED}` : parsed.message;
    return invalid(message.replace(/\(expected a decimal like 2\.5 or -4\)$/, EXPECTED));
  }
  const exponent = Number(exponentText ?? '0');
  if (Math.abs(exponent) > MAX_EXPONENT) return invalid(`${quote(text)} has an exponent beyond ±${MAX_EXPONENT}`);
  const shift = exponent - fraction.length;
  let num = BigInt(whole + fraction);
  let den = 1n;
  if (shift >= 0) num *= 10n ** BigInt(shift);
  else den = 10n ** BigInt(-shift);
  const value = Rational.of(sign === '-' ? -num : num, den);
  if (match[3] === undefined && exponentText === undefined) return { ok: true, answer: { form: 'integer', value } };
  const significant = (whole + fraction).replace(/^0+/, '').length;
  return { ok: true, answer: { form: 'decimal', value, places: fraction.length - exponent, significant } };
}

/**
 * Read an answer as typed: an integer (`-4`), a decimal (`0.333`, `.5`, `1e-3`) or a fraction
 * (`1/3`, `-4/3`, `4 / -3`, `0.5/1.5`). The Unicode minus `−` counts as `-`; spaces around the
 * text, around `/` and after a sign are ignored. Never throws.
 */
export function parseAnswer(text: string): ParsedAnswer {
  if (text.length > MAX_ANSWER_LENGTH) return invalid(`the answer is ${text.length} characters long (the limit is ${MAX_ANSWER_LENGTH})`);
  const s = text
    .replace(/\u2212/g, '-')
    .trim()
    .replace(/\s*\/\s*/g, '/')
    .replace(/(^|\/)([+-])\s+/g, '$1$2');
  if (s === '') return invalid(`an answer is missing ${EXPECTED}`);
  const parts = s.split('/');
  if (parts.length > 2) return invalid(`${quote(s)} has more than one "/" (a fraction is one number over another, like -4/3)`);
  if (parts.length === 1) return readDecimal(s);
  const [top = '', bottom = ''] = parts;
  if (top === '' || bottom === '') return invalid(`${quote(s)}: the number ${top === '' ? 'before' : 'after'} "/" is missing`);
  const numerator = readDecimal(top);
  if (!numerator.ok) return numerator;
  const denominator = readDecimal(bottom);
  if (!denominator.ok) return denominator;
  if (denominator.answer.value.isZero()) return invalid(`${quote(s)} divides by 0`);
  return { ok: true, answer: { form: 'fraction', value: numerator.answer.value.div(denominator.answer.value) } };
}

/** Whether a decimal lies within half a unit of its last digit of the exact value (a tie either way counts). */
function roundsTo(answer: Answer & { form: 'decimal' }, expected: Rational): boolean {
  const error = answer.value.sub(expected);
  const halfUnit =
    answer.places >= 0 ? Rational.of(1n, 2n * 10n ** BigInt(answer.places)) : Rational.of(10n ** BigInt(-answer.places), 2n);
  const size = error.sign() < 0 ? error.neg() : error;
  return size.compare(halfUnit) <= 0;
}

/** Grade a typed answer against the exact value. Never throws; see {@link Verdict}. */
export function gradeAnswer(text: string, expected: Rational): Grade {
  const parsed = parseAnswer(text);
  if (!parsed.ok) return { verdict: 'invalid', value: null, message: parsed.message };
  const { answer } = parsed;
  if (answer.value.equals(expected)) return { verdict: 'correct', value: answer.value, message: null };
  if (answer.form !== 'decimal' || !roundsTo(answer, expected)) return { verdict: 'incorrect', value: answer.value, message: null };
  if (answer.significant >= SIGNIFICANT_DIGITS) return { verdict: 'correct', value: answer.value, message: null };
  return {
    verdict: 'close',
    value: answer.value,
    message: `${quote(text.trim())} rounds right; give at least ${SIGNIFICANT_DIGITS} significant digits, or the exact fraction`,
  };
}
