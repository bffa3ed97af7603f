/*
 * A Bezier curve of degree n with control points b_0..b_n:
 *   p(u) = Σ_k C(n,k) u^k (1−u)^(n−k) b_k,   u ∈ [0, 1].
 * Its derivative is a Bezier of degree n−1 on the differences n·(b_{k+1} − b_k), so
 * p'(0) = n(b_1 − b_0) and p'(1) = n(b_n − b_{n−1}): the end control points set the end slopes.
 * Degree 1 is linear interpolation, p(u) = b0(1−u) + b1·u.
 */

/**
 * The time of control point b_k of a degree-n segment on [t0, t1]. t is linear in u, so b_k sits
 * at u = k/n: a cubic's b1 and b2 at a third and two thirds of the way. The ends are t0 and t1
 * themselves, not t0 + (t1 − t0), which can round off t1.
 */
export function controlTime(t0: number, t1: number, k: number, degree: number): number {
  if (k <= 0) return t0;
  if (k >= degree) return t1;
  return t0 + (k * (t1 - t0)) / degree;
}

function binomial(n: number, k: number): number {
  let c = 1;
  for (let j = 1; j <= k; j++) c = (c * (n - j + 1)) / j;
  return c;
}

/** The Bernstein weights C(n,k) u^k (1−u)^(n−k) for k = 0..n; they sum to 1. */
export function bernsteinWeights(degree: number, u: number): number[] {
  const s = 1 - u;
  const weights: number[] = [];
  for (let k = 0; k <= degree; k++) weights.push(binomial(degree, k) * u ** k * s ** (degree - k));
  return weights;
}

/** The point at u, in Bernstein form. */
export function bezier(controls: readonly number[], u: number): number {
  const weights = bernsteinWeights(controls.length - 1, u);
  let p = 0;
  for (let k = 0; k < weights.length; k++) p += (weights[k] as number) * (controls[k] as number);
  return p;
}

/** dp/du at u. */
export function bezierDerivative(controls: readonly number[], u: number): number {
  const n = controls.length - 1;
  if (n < 1) return 0;
  const differences: number[] = [];
  for (let k = 0; k < n; k++) differences.push(n * ((controls[k + 1] as number) - (controls[k] as number)));
  return bezier(differences, u);
}

/**
 * De Casteljau's construction at u: each level blends neighbours of the level above by
 * (1−u, u). Returns every level, from the control points down to the single point p(u).
 */
export function deCasteljau(controls: readonly number[], u: number): number[][] {
  const levels: number[][] = [controls.slice()];
  let level = levels[0] as number[];
  while (level.length > 1) {
    const next: number[] = [];
    for (let k = 0; k + 1 < level.length; k++) {
      next.push((1 - u) * (level[k] as number) + u * (level[k + 1] as number));
    }
    levels.push(next);
    level = next;
  }
  return levels;
}
