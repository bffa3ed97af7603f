import type { Arithmetic } from './arithmetic.ts';
import { SplineError } from './errors.ts';

function gcd(a: bigint, b: bigint): bigint {
  let x = a < 0n ? -a : a;
  let y = b < 0n ? -b : b;
  while (y !== 0n) {
    const r = x % y;
    x = y;
    y = r;
  }
  return x;
}

/** An exact fraction num/den in lowest terms, den > 0. */
export class Rational {
  readonly num: bigint;
  readonly den: bigint;

  private constructor(num: bigint, den: bigint) {
    this.num = num;
    this.den = den;
  }

  static of(num: bigint, den: bigint = 1n): Rational {
    if (den === 0n) throw new SplineError('division by zero in an exact computation');
    if (den < 0n) {
      num = -num;
      den = -den;
    }
    const g = gcd(num, den);
    return g > 1n ? new Rational(num / g, den / g) : new Rational(num, den);
  }

  /**
   * A number is read as the decimal it prints as (0.1 is 1/10, not the nearest double's
   * binary fraction): that is what a user typed, and what the lecture computes with.
   */
  static from(x: number | bigint | string): Rational {
    if (typeof x === 'bigint') return Rational.of(x);
    if (typeof x === 'number') {
      if (!Number.isFinite(x)) throw new SplineError(`${String(x)} has no exact value`);
      return Rational.parse(String(x));
    }
    return Rational.parse(x);
  }

  private static parse(text: string): Rational {
    const match = /^([+-]?)(\d*)(?:\.(\d*))?(?:e([+-]?\d+))?$/i.exec(text.trim());
    if (!match || (match[2] === '' && (match[3] ?? '') === '')) {
      throw new SplineError(`"${text}" is not a decimal number`);
    }
    const [, sign, whole = '', fraction = '', exponentText] = match;
    const exponent = Number(exponentText ?? 0) - fraction.length;
    let num = BigInt((whole + fraction) || '0');
    let den = 1n;
    if (exponent >= 0) num *= 10n ** BigInt(exponent);
    else den = 10n ** BigInt(-exponent);
    return Rational.of(sign === '-' ? -num : num, den);
  }

  add(o: Rational): Rational {
    return Rational.of(this.num * o.den + o.num * this.den, this.den * o.den);
  }
  sub(o: Rational): Rational {
    return Rational.of(this.num * o.den - o.num * this.den, this.den * o.den);
  }
  mul(o: Rational): Rational {
    return Rational.of(this.num * o.num, this.den * o.den);
  }
  div(o: Rational): Rational {
    return Rational.of(this.num * o.den, this.den * o.num);
  }
  neg(): Rational {
    return Rational.of(-this.num, this.den);
  }
  sign(): -1 | 0 | 1 {
    return this.num < 0n ? -1 : this.num > 0n ? 1 : 0;
  }
  isZero(): boolean {
    return this.num === 0n;
  }
  isInteger(): boolean {
    return this.den === 1n;
  }
  compare(o: Rational): -1 | 0 | 1 {
    return this.sub(o).sign();
  }
  equals(o: Rational): boolean {
    return this.num === o.num && this.den === o.den;
  }
  /** The largest integer not above this value. */
  floor(): bigint {
    const q = this.num / this.den;
    return this.num < 0n && q * this.den !== this.num ? q - 1n : q;
  }

  /** The nearest double (correctly rounded for ordinary sizes). */
  toNumber(): number {
    if (this.den === 1n) return Number(this.num);
    const n = Number(this.num);
    const d = Number(this.den);
    if (Number.isFinite(n) && Number.isFinite(d) && Math.abs(n) < 2 ** 53 && d < 2 ** 53) return n / d;
    return Number(this.toDecimal(20));
  }

  /** "1/3", "-4", "0". */
  toString(): string {
    return this.den === 1n ? this.num.toString() : `${this.num}/${this.den}`;
  }

  /** True when the decimal expansion ends (den has no prime factors but 2 and 5). */
  isFiniteDecimal(): boolean {
    let d = this.den;
    while (d % 2n === 0n) d /= 2n;
    while (d % 5n === 0n) d /= 5n;
    return d === 1n;
  }

  /** Decimal with at most `digits` digits after the point, rounded half away from zero, trailing zeros dropped. */
  toDecimal(digits = 6): string {
    const scale = 10n ** BigInt(digits);
    const negative = this.num < 0n;
    const abs = negative ? -this.num : this.num;
    let scaled = (abs * scale * 2n + this.den) / (this.den * 2n);
    const whole = scaled / scale;
    scaled %= scale;
    const fraction = digits > 0 ? scaled.toString().padStart(digits, '0').replace(/0+$/, '') : '';
    const body = fraction ? `${whole}.${fraction}` : whole.toString();
    return negative && /[1-9]/.test(body) ? `-${body}` : body;
  }
}

export const ZERO = Rational.of(0n);
export const ONE = Rational.of(1n);

export const rationals: Arithmetic<Rational> = {
  add: (a, b) => a.add(b),
  sub: (a, b) => a.sub(b),
  mul: (a, b) => a.mul(b),
  div: (a, b) => a.div(b),
  int: (n) => Rational.of(BigInt(n)),
  num: (x) => Rational.from(x),
  sign: (a) => a.sign(),
};
