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
  /** −1, 0 or 1: comparisons, for the rules that branch on the numbers (cycles' wrap). */
  sign(a: T): number;
}

export const floats: Arithmetic<number> = {
  add: (a, b) => a + b,
  sub: (a, b) => a - b,
  mul: (a, b) => a * b,
  div: (a, b) => a / b,
  int: (n) => n,
  sign: (a) => Math.sign(a),
};
