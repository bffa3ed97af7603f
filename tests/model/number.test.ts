import { describe, it, expect } from 'vitest';
import { formatNumber, parseNumber } from '../../src/model/number';

const value = (text: string) => {
  const r = parseNumber(text);
  if (!r.ok) throw new Error(`expected ${text} to parse: ${r.message}`);
  return r.value;
};
const message = (text: string) => {
  const r = parseNumber(text);
  if (r.ok) throw new Error(`expected ${text} to be rejected, got ${r.value}`);
  return r.message;
};

describe('parseNumber', () => {
  it('reads plain decimals and exponents', () => {
    expect(value('3')).toBe(3);
    expect(value('-4')).toBe(-4);
    expect(value('+2')).toBe(2);
    expect(value('0.5')).toBe(0.5);
    expect(value('.5')).toBe(0.5);
    expect(value('5.')).toBe(5);
    expect(value('1e3')).toBe(1000);
    expect(value('1.5E-7')).toBe(0.00000015);
    expect(value('1e300')).toBe(1e300);
    expect(value('1e-300')).toBe(1e-300);
  });

  it('accepts the Unicode minus and surrounding spaces', () => {
    expect(value('−4')).toBe(-4);
    expect(value('  2.5 ')).toBe(2.5);
    expect(value(' −0.25')).toBe(-0.25);
  });

  it('reads -0 as 0', () => {
    expect(Object.is(value('-0'), 0)).toBe(true);
  });

  it('rejects non-numbers with a message quoting the input', () => {
    expect(message('0x10')).toBe('"0x10" is not a number (only decimal notation is allowed, not hex, octal or binary)');
    expect(message('abc')).toBe('"abc" is not a number (expected a decimal like 2.5 or -4)');
    expect(message('1e')).toContain('the exponent after "e" is missing');
    expect(message('1_000')).toContain('without "_"');
    expect(message('NaN')).toContain('only finite numbers');
    expect(message('Infinity')).toContain('only finite numbers');
    expect(message('-Infinity')).toContain('only finite numbers');
    expect(message('--1')).toContain('at most one sign');
    expect(message('1.2.3')).toContain('at most one decimal point');
    expect(message('')).toContain('a number is missing');
    expect(message('   ')).toContain('a number is missing');
    for (const bad of ['1 2', '2,5', '1e3.5', '.', '-', 'e5', '1ee3', '٣']) expect(message(bad)).toContain('is not a number');
  });

  it('rejects numbers that overflow to ±Infinity', () => {
    expect(message('1e400')).toBe('"1e400" is too large (the limit is about ±1.8e308)');
    expect(message('-1e309')).toContain('too large');
  });

  it('quotes only the start of a long input', () => {
    expect(message('x'.repeat(1000)).length).toBeLessThan(100);
  });

  it('formats -0 as 0 and otherwise like String', () => {
    expect(formatNumber(-0)).toBe('0');
    expect(formatNumber(0.1 + 0.2)).toBe('0.30000000000000004');
    expect(formatNumber(-4)).toBe('-4');
  });
});
