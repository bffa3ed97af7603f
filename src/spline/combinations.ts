import { SplineError } from './errors.ts';
import type { KeyModes } from './key-modes.ts';
import { ruleName } from './tangent-rules.ts';
import type { ResolvedOptions } from './types.ts';

/*
 * What goes with what. The tangent rules, the keys' own modes and their handles shape the b1, b2
 * of the schemes built from key tangents, 'linear' (for keys that ask for a cubic) and
 * 'catmull-rom'. A natural spline's slopes come from its solve and a B-spline's Bezier points from
 * its de Boor points, so there only the two rules the figure offers are accepted (and change
 * nothing), and a key may carry no fields. Catmull-Rom's closed ends wrap the neighbours of the
 * lecture's two rules; the other rules, and a key's own tcb at the seam, read the end key instead,
 * so they are refused there rather than quietly breaking the loop. Cycles wrap t before the
 * lookup: they go with every scheme and rule.
 */

const LECTURE_RULES: readonly string[] = ['uniform', 'time-scaled'];

/** The options together, or a SplineError naming the pair that does not go. */
export function checkOptionCombination(options: ResolvedOptions): void {
  const rule = ruleName(options.tangents);
  if (LECTURE_RULES.includes(rule)) return;
  const { interpolation } = options;
  if (interpolation === 'natural' || interpolation === 'b-spline') {
    const from = interpolation === 'natural' ? 'the tridiagonal solve' : 'the de Boor points';
    throw new SplineError(
      `tangents '${rule}' shapes the tangents of linear and catmull-rom splines; interpolation '${interpolation}' takes its slopes from ${from} (tangents may be 'uniform' or 'time-scaled' there)`,
    );
  }
  if (options.ends === 'closed') {
    throw new SplineError(
      `tangents '${rule}' with ends 'closed': a closed curve wraps the lecture's tangents, 'uniform' or 'time-scaled', across the seam`,
    );
  }
}

/** The keys' own fields with the options, or a SplineError naming the key and the field. */
export function checkKeyModes(options: ResolvedOptions, modes: KeyModes): void {
  if (modes === null) return;
  const { interpolation } = options;
  const last = modes.length - 1;
  for (let i = 0; i <= last; i++) {
    const mode = modes[i];
    if (!mode) continue;
    if (interpolation === 'natural' || interpolation === 'b-spline') {
      const fields = Object.keys(mode.fields).join(', ');
      const from = interpolation === 'natural' ? 'the tridiagonal solve' : 'the de Boor points';
      throw new SplineError(
        `key ${i}: ${fields} on a key shape a linear or catmull-rom spline's segments; interpolation '${interpolation}' takes its slopes from ${from}, so its keys carry only t and p`,
        i,
      );
    }
    if (options.ends === 'closed' && mode.tcb && (i === 0 || i === last)) {
      throw new SplineError(
        `key ${i}: tcb at the seam of ends 'closed' reads the end key for its missing neighbour; the closed curve wraps it (drop the key's tcb, or give it handles)`,
        i,
      );
    }
  }
}
