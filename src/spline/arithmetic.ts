/**
 * The few operations the control-point formulas need, so one kernel serves both the fast
 * float path and the exact rational lookup.
 */
export interface Arithmetic<T> {
  add(a: T, b: T): T;
  sub(a: T, b: T): T;
  mul(a: T, b: T): T;
  div(a: T, b: T): T;
  int(n: number): T;
  /** A parameter (a tension, a slope, a weight) in this arithmetic: exact rationals read it as the decimal it prints as. */
  num(x: number): T;
  /** −1, 0 or 1: the rules that compare (monotone's min, auto-clamped's limit) need an order. */
  sign(a: T): -1 | 0 | 1;
}

export const floats: Arithmetic<number> = {
  add: (a, b) => a + b,
  sub: (a, b) => a - b,
  mul: (a, b) => a * b,
  div: (a, b) => a / b,
  int: (n) => n,
  num: (x) => x,
  sign: (a) => (a < 0 ? -1 : a > 0 ? 1 : 0),
};
