import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Rational } from '../../../src/spline/index.ts';
import { gradeAnswer, parseAnswer } from '../../../src/model/exercise/answer.ts';
import { q } from '../../support/lecture.ts';

const verdict = (text: string, expected: string) => gradeAnswer(text, q(expected)).verdict;

describe('reading an answer', () => {
  it.each([
    ['3', '3'],
    ['-4', '-4'],
    ['\u22124', '-4'],
    ['  1/3 ', '1/3'],
    ['-4/3', '-4/3'],
    ['\u2212 4 / 3', '-4/3'],
    ['4/-3', '-4/3'],
    ['2/6', '1/3'],
    ['0.5/1.5', '1/3'],
    ['.5', '1/2'],
    ['5.', '5'],
    ['1e3', '1000'],
    ['-2.5E-1', '-1/4'],
    ['-0', '0'],
  ])('%j is %s', (text, value) => {
    const parsed = parseAnswer(text);
    expect(parsed.ok && parsed.answer.value.toString()).toBe(value);
  });

  it('counts the digits a decimal gives', () => {
    expect(parseAnswer('0.3330')).toEqual({ ok: true, answer: { form: 'decimal', value: q(333, 1000), places: 4, significant: 4 } });
    expect(parseAnswer('-0.0333')).toMatchObject({ answer: { places: 4, significant: 3 } });
    expect(parseAnswer('1.00e2')).toMatchObject({ answer: { places: 0, significant: 3 } });
    expect(parseAnswer('12')).toMatchObject({ answer: { form: 'integer' } });
  });

  it.each([
    ['', 'an answer is missing (expected a number like 2, -0.25 or 1/3)'],
    ['abc', '"abc" is not a number (expected a number like 2, -0.25 or 1/3)'],
    ['0x10', '"0x10" is not a number (only decimal notation is allowed, not hex, octal or binary)'],
    ['1e', '"1e" is not a number (the exponent after "e" is missing)'],
    ['2,5', '"2,5" is not a number (expected a number like 2, -0.25 or 1/3)'],
    ['NaN', '"NaN" is not a number (only finite numbers are allowed)'],
    ['1/0', '"1/0" divides by 0'],
    ['1/2/3', '"1/2/3" has more than one "/" (a fraction is one number over another, like -4/3)'],
    ['/3', '"/3": the number before "/" is missing'],
    ['1e999999999', '"1e999999999" has an exponent beyond ±400'],
    ['1 2', '"1 2" is not a number (expected a number like 2, -0.25 or 1/3)'],
  ])('%j is invalid: %s', (text, message) => {
    expect(gradeAnswer(text, q('1/3'))).toEqual({ verdict: 'invalid', value: null, message });
  });
});

describe('grading against the exact value', () => {
  it('integers and fractions exactly', () => {
    expect(verdict('1/3', '1/3')).toBe('correct');
    expect(verdict('2/6', '1/3')).toBe('correct');
    expect(verdict('-4', '-4')).toBe('correct');
    expect(verdict('1/4', '1/3')).toBe('incorrect');
    expect(verdict('0', '1/3000')).toBe('incorrect');
  });
  it('a decimal with at least 3 significant digits that rounds right is correct', () => {
    expect(verdict('0.333', '1/3')).toBe('correct');
    expect(verdict('0.3333333', '1/3')).toBe('correct');
    expect(verdict('0.370', '10/27')).toBe('correct'); // 10/27 = 0.370370…
    expect(verdict('-1.33', '-4/3')).toBe('correct');
    expect(verdict('0.667', '2/3')).toBe('correct');
  });
  it('fewer significant digits that round right are close, with a message asking for more', () => {
    expect(verdict('0.33', '1/3')).toBe('close');
    expect(verdict('0.3', '1/3')).toBe('close');
    expect(verdict('0.37', '10/27')).toBe('close');
    expect(gradeAnswer('0.33', q('1/3')).message).toBe('"0.33" rounds right; give at least 3 significant digits, or the exact fraction');
  });
  it('a decimal that does not round to the exact value is incorrect: 0.334, 0.666 (truncated), 0.34', () => {
    expect(verdict('0.334', '1/3')).toBe('incorrect');
    expect(verdict('0.666', '2/3')).toBe('incorrect');
    expect(verdict('0.34', '1/3')).toBe('incorrect');
  });
  it('an exact decimal is correct whatever its digits: 0.5 for 1/2, 2.0 for 2, 0.125 for 1/8', () => {
    expect(verdict('0.5', '1/2')).toBe('correct');
    expect(verdict('2.0', '2')).toBe('correct');
    expect(verdict('0.125', '1/8')).toBe('correct');
  });
  it('at an exact tie (1/8 = 0.125 to two places) either neighbour rounds right', () => {
    expect(verdict('0.13', '1/8')).toBe('close');
    expect(verdict('0.12', '1/8')).toBe('close');
  });
});

describe('fuzz (10⁴ inputs each)', () => {
  const rational = fc
    .tuple(fc.bigInt({ min: -(10n ** 6n), max: 10n ** 6n }), fc.bigInt({ min: 1n, max: 10n ** 4n }))
    .map(([n, d]) => Rational.of(n, d));

  it('any text: never a throw, always one of the four verdicts, a message exactly when invalid or close', () => {
    const text = fc.oneof(fc.string({ maxLength: 40 }), fc.stringMatching(/^[\s+\-\u2212.\d/eE]{0,20}$/));
    fc.assert(
      fc.property(text, rational, (s, expected) => {
        const grade = gradeAnswer(s, expected);
        expect(['correct', 'close', 'incorrect', 'invalid']).toContain(grade.verdict);
        expect(grade.message !== null).toBe(grade.verdict === 'invalid' || grade.verdict === 'close');
      }),
      { numRuns: 10_000 },
    );
  });

  it('a right value, written any way a student would, is never incorrect (nor invalid)', () => {
    const spacing = fc.constantFrom('', ' ', '  ');
    const written = fc.tuple(rational, fc.integer({ min: 0, max: 12 }), fc.nat(4), spacing, fc.boolean(), fc.boolean()).map(
      ([value, places, scale, space, unicodeMinus, asFraction]) => {
        const minus = unicodeMinus ? '\u2212' : '-';
        let text: string;
        if (asFraction) {
          const k = BigInt(scale + 1); // an unreduced fraction, 2/6 for 1/3
          text = value.den === 1n && scale === 0 ? value.num.toString() : `${value.num * k}${space}/${space}${value.den * k}`;
        } else {
          // Rounded half away from zero to `places` digits; an integer claims to be exact, so keep the point.
          text = value.toDecimal(places);
          if (!value.isInteger() && !text.includes('.')) text += '.'; // "1." gives 0 places
        }
        return { value, text: space + text.replace('-', minus) + space };
      },
    );
    fc.assert(
      fc.property(written, ({ value, text }) => {
        expect(['correct', 'close']).toContain(gradeAnswer(text, value).verdict);
      }),
      { numRuns: 10_000 },
    );
  });
});
