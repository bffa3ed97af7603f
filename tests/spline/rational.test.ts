import { describe, expect, it } from 'vitest';
import { Rational } from '../../src/spline/index.ts';

describe('Rational', () => {
  it('reads numbers as the decimals they print as', () => {
    expect(Rational.from(0.1).toString()).toBe('1/10');
    expect(Rational.from(-2.5).toString()).toBe('-5/2');
    expect(Rational.from(1e-7).toString()).toBe('1/10000000');
    expect(Rational.from(1.5e21).toString()).toBe('1500000000000000000000');
    expect(Rational.from('−4'.replace('−', '-')).toString()).toBe('-4');
  });

  it('adds, multiplies and divides exactly, in lowest terms', () => {
    const third = Rational.of(1n, 3n);
    expect(third.add(third).add(third).toString()).toBe('1');
    expect(Rational.from(0.1).add(Rational.from(0.2)).toString()).toBe('3/10');
    expect(Rational.of(2n, -4n).toString()).toBe('-1/2');
    expect(Rational.of(6n).div(Rational.of(4n)).toString()).toBe('3/2');
  });

  it('floors toward −∞ and formats decimals', () => {
    expect(Rational.of(-1n, 3n).floor()).toBe(-1n);
    expect(Rational.of(7n, 2n).floor()).toBe(3n);
    expect(Rational.of(1n, 3n).toDecimal(4)).toBe('0.3333');
    expect(Rational.of(-2n, 3n).toDecimal(3)).toBe('-0.667');
    expect(Rational.of(-1n, 3000n).toDecimal(2)).toBe('0');
    expect(Rational.of(1n, 3n).toNumber()).toBe(1 / 3);
    expect(Rational.of(1n, 8n).isFiniteDecimal()).toBe(true);
    expect(Rational.of(1n, 3n).isFiniteDecimal()).toBe(false);
  });

  it('refuses what is not a number', () => {
    expect(() => Rational.from(Number.NaN)).toThrow('NaN has no exact value');
    expect(() => Rational.from('1e')).toThrow('"1e" is not a decimal number');
    expect(() => Rational.of(1n, 0n)).toThrow(/division by zero/);
  });
});
