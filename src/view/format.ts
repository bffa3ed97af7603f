import { Rational } from '../spline/core';
import { mfrac, mn, mo, mrow, paren } from './mathml';
import type { VElement } from './vnode';

/** Typeset numbers use the Unicode minus, as printed notes do. */
export const MINUS = '\u2212';

/** A number of the lookup: exact when the math module could give it, a float otherwise. */
export type Num = Rational | number;

/**
 * A fraction is read off a card or a projector at a glance only while it is short: 10/27 is, and
 * 379844/78125 is not. Beyond these the rounded decimal says more, and says it is rounded.
 */
const MAX_DEN = 1000n;
const MAX_NUM = 999_999n;
const MAX_DECIMALS = 4;

export type NumberShape =
  | { kind: 'integer'; negative: boolean; text: string }
  | { kind: 'decimal'; negative: boolean; text: string; approx: boolean }
  | { kind: 'fraction'; negative: boolean; num: string; den: string };

const SUPERSCRIPT: Record<string, string> = { '-': '⁻', '0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵', '6': '⁶', '7': '⁷', '8': '⁸', '9': '⁹' };
const FROM_SUPERSCRIPT = Object.fromEntries(Object.entries(SUPERSCRIPT).map(([plain, sup]) => [sup, plain === '-' ? 'minus ' : plain]));

/** ~6 significant digits, no exponent noise for ordinary sizes; a power of ten as printed: 1×10⁻⁸, not 1×10^-8. */
function shortDecimal(x: number): string {
  const a = Math.abs(x);
  if (a === 0) return '0';
  if (a >= 1e6 || a < 1e-4) {
    const [m, e] = a.toExponential(5).split('e') as [string, string];
    const exponent = [...e.replace('+', '')].map((c) => SUPERSCRIPT[c]).join('');
    return `${m.replace(/\.?0+$/, '')}×10${exponent}`;
  }
  return String(Number(a.toPrecision(6)));
}

/** "9.99998×10⁻⁸" read out: "9.99998 times 10 to the power minus 8". */
const spokenDecimal = (text: string): string =>
  text.replace(/×10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)/, (_, e: string) => ` times 10 to the power ${[...e].map((c) => FROM_SUPERSCRIPT[c]).join('')}`);

/**
 * How a number is shown: integers as they are, short decimals as decimals (what was typed),
 * other exact values as fractions while they stay short, else ~6 significant digits marked as rounded.
 */
export function shapeOf(x: Num): NumberShape {
  if (typeof x === 'number') {
    const negative = x < 0;
    if (Number.isInteger(x) && Math.abs(x) < 1e15) return { kind: 'integer', negative, text: String(Math.abs(x)) };
    const text = shortDecimal(x);
    return { kind: 'decimal', negative, text, approx: Number(text) !== Math.abs(x) };
  }
  const negative = x.sign() < 0;
  const abs = negative ? x.neg() : x;
  if (abs.isInteger() && abs.num < 10n ** 15n) return { kind: 'integer', negative, text: abs.num.toString() };
  if (abs.isFiniteDecimal()) {
    const d = abs.toDecimal(MAX_DECIMALS);
    if (Rational.from(d).equals(abs)) return { kind: 'decimal', negative, text: d, approx: false };
  }
  if (abs.den <= MAX_DEN && abs.num <= MAX_NUM) {
    return { kind: 'fraction', negative, num: abs.num.toString(), den: abs.den.toString() };
  }
  const value = abs.toNumber();
  return { kind: 'decimal', negative, text: shortDecimal(value), approx: true };
}

export function toNumber(x: Num): number {
  return typeof x === 'number' ? x : x.toNumber();
}

/** |x|, exact for a fraction. */
export const magnitude = (x: Num): Num => (typeof x === 'number' ? Math.abs(x) : x.sign() < 0 ? x.neg() : x);

/** Plain text: "1/3", "−4", "≈ 0.142857". */
export function formatText(x: Num): string {
  const s = shapeOf(x);
  const sign = s.negative ? MINUS : '';
  if (s.kind === 'fraction') return `${sign}${s.num}/${s.den}`;
  if (s.kind === 'decimal' && s.approx) return `≈ ${sign}${s.text}`;
  return sign + s.text;
}

/** A plain decimal for axis ticks and labels, Unicode minus, at most ~6 significant digits. */
export function formatDecimal(x: number): string {
  const s = shortDecimal(x);
  return (x < 0 ? MINUS : '') + s;
}

/** The number as MathML; `wrap` puts negatives in parentheses, for products like (−4)·(1/3). */
export function mathNumber(x: Num, wrap = false): VElement {
  const s = shapeOf(x);
  const body = s.kind === 'fraction' ? mfrac(mn(s.num), mn(s.den)) : mn(s.text);
  const approx = s.kind === 'decimal' && s.approx;
  let out: VElement = s.negative ? mrow(mo(MINUS), body) : body;
  if (approx) out = mrow(mo('≈'), out);
  return wrap && (s.negative || approx) ? paren(out) : out;
}

const SMALL = ['zero', 'one', 'two', 'three', 'four', 'five', 'six', 'seven', 'eight', 'nine', 'ten'];
const ORDINAL: Record<string, [string, string]> = {
  '2': ['half', 'halves'],
  '3': ['third', 'thirds'],
  '4': ['quarter', 'quarters'],
  '5': ['fifth', 'fifths'],
  '6': ['sixth', 'sixths'],
  '7': ['seventh', 'sevenths'],
  '8': ['eighth', 'eighths'],
  '9': ['ninth', 'ninths'],
  '10': ['tenth', 'tenths'],
};

/** Words for a screen reader: "one third", "minus 4", "2.5", "about 0.142857". */
export function spokenNumber(x: Num): string {
  const s = shapeOf(x);
  const sign = s.negative ? 'minus ' : '';
  if (s.kind === 'fraction') {
    const ord = ORDINAL[s.den];
    const n = Number(s.num);
    if (ord && n <= 10) return `${sign}${SMALL[n]} ${n === 1 ? ord[0] : ord[1]}`;
    return `${sign}${s.num} over ${s.den}`;
  }
  if (s.kind === 'decimal' && s.approx) return `about ${sign}${spokenDecimal(s.text)}`;
  return sign + spokenDecimal(s.text);
}
