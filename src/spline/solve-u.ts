/*
 * Step 2 when time is a cubic of u. With handles at thirds of a segment, t(u) = t_i + u·(t_{i+1} − t_i)
 * and u = (t − t_i)/(t_{i+1} − t_i) exactly. A weighted handle, or a B-spline over uneven keys,
 * puts the time control points elsewhere, t(u) is a cubic Bezier in u, and u must be solved for.
 *
 * Newton's method from the linear guess converges fast while t'(u) is well away from zero; near a
 * flat stretch of t(u) it can jump out of [0, 1]. Each step keeps a bracket [lo, hi] with
 * t(lo) ≤ t ≤ t(hi). A Newton step that would leave it, or that would go more than half as far as
 * the step before it (Newton not shrinking its steps, as at a triple root, where it is only
 * linear), is replaced by bisection: never much slower than halving, about 40 steps to 1e-12.
 */

/** One iteration: the u tried and how far its time is from the target, t(u_k) − t. */
export interface SolveStep {
  readonly u: number;
  readonly residual: number;
  readonly method: 'newton' | 'bisection';
}

export interface SolvedU {
  readonly u: number;
  /** Every u tried, the linear guess first. */
  readonly steps: readonly SolveStep[];
}

/** How close in u the solve goes. */
export const U_TOLERANCE = 1e-12;

const MAX_STEPS = 200;

function cubic(a0: number, a1: number, a2: number, a3: number, u: number): number {
  const s = 1 - u;
  return s * s * s * a0 + 3 * s * s * u * a1 + 3 * s * u * u * a2 + u * u * u * a3;
}

function cubicSlope(a0: number, a1: number, a2: number, a3: number, u: number): number {
  const s = 1 - u;
  return 3 * (s * s * (a1 - a0) + 2 * s * u * (a2 - a1) + u * u * (a3 - a2));
}

/**
 * u in [0, 1] with t(u) = t, where t(u) is the cubic Bezier on the time control points
 * `times` = [a0, a1, a2, a3], non-decreasing in u (a0 ≤ a1 ≤ a2 ≤ a3 is enough, and a0 < a3).
 * A t outside [a0, a3] gives the nearer end. The caller checks that time does not run backwards.
 */
export function solveU(times: readonly [number, number, number, number], t: number): SolvedU {
  const steps: SolveStep[] = [];
  const u = solve(times[0], times[1], times[2], times[3], t, steps);
  return { u, steps };
}

/** solveU's u alone, the same iterations with nothing recorded: step 2 of evaluate, where the trace is not read. */
export function solveUValue(a0: number, a1: number, a2: number, a3: number, t: number): number {
  return solve(a0, a1, a2, a3, t, null);
}

/** The solve, recording its steps into `steps` when given one. */
function solve(a0: number, a1: number, a2: number, a3: number, t: number, steps: SolveStep[] | null): number {
  if (!(t > a0)) {
    steps?.push({ u: 0, residual: a0 - t, method: 'newton' });
    return 0;
  }
  if (!(t < a3)) {
    steps?.push({ u: 1, residual: a3 - t, method: 'newton' });
    return 1;
  }
  let lo = 0;
  let hi = 1;
  let u = (t - a0) / (a3 - a0);
  let method: SolveStep['method'] = 'newton';
  let lastMove = 1;
  for (let k = 0; k < MAX_STEPS; k++) {
    const residual = cubic(a0, a1, a2, a3, u) - t;
    steps?.push({ u, residual, method });
    if (residual === 0) break;
    if (residual < 0) lo = u;
    else hi = u;
    const slope = cubicSlope(a0, a1, a2, a3, u);
    let next = u - residual / slope;
    method = 'newton';
    const inside = slope > 0 && next >= lo && next <= hi;
    // A Newton step this small is rounding: u is as good as doubles make it.
    const converged = inside && Math.abs(next - u) <= U_TOLERANCE;
    if (!inside || (!converged && Math.abs(2 * residual) > Math.abs(lastMove * slope))) {
      next = (lo + hi) / 2;
      method = 'bisection';
    }
    const moved = Math.abs(next - u);
    lastMove = moved;
    u = next;
    if (moved <= U_TOLERANCE || hi - lo <= U_TOLERANCE) {
      steps?.push({ u, residual: cubic(a0, a1, a2, a3, u) - t, method });
      break;
    }
  }
  return u;
}
