import { SplineError } from './errors.ts';
import type { KeyTable } from './keys.ts';
import type { Ends, ResolvedOptions, Scheme } from './types.ts';

/** The end conditions each scheme can take, its default first (none: the scheme has one end rule). */
const ENDS: Readonly<Record<Scheme, { readonly allowed: readonly Ends[]; readonly default?: Ends }>> = {
  linear: { allowed: [] },
  'catmull-rom': { allowed: ['closed'] },
  natural: { allowed: ['natural', 'not-a-knot', 'periodic'], default: 'natural' },
  'b-spline': { allowed: [] },
};

/** The end conditions `scheme` takes, its default first, and that default (undefined: none unless asked for). */
export function endsOf(scheme: Scheme): { readonly allowed: readonly Ends[]; readonly default?: Ends } {
  return ENDS[scheme];
}

/** The end condition for `scheme`: the given one if the scheme has it, its default, or a SplineError. */
export function resolveEnds(scheme: Scheme, ends: unknown): Ends | undefined {
  const { allowed, default: fallback } = ENDS[scheme];
  if (ends === undefined) return fallback;
  if (allowed.includes(ends as Ends)) return ends as Ends;
  const names = allowed.map((a) => `'${a}'`).join(' or ');
  const got = JSON.stringify(ends) ?? typeof ends;
  if (allowed.length === 0) {
    throw new SplineError(`ends: ${scheme} has no end condition to choose (ends applies to natural and catmull-rom), got ${got}`);
  }
  throw new SplineError(`ends for ${scheme} must be ${names}, got ${got}`);
}

/** True when the ends join the last key to the first, so the curve is one closed loop. */
export function joinsEnds(options: ResolvedOptions): boolean {
  return options.ends === 'periodic' || options.ends === 'closed';
}

/** Periodic and closed ends need two keys at least and p_n = p_0; a SplineError names the key otherwise. */
export function checkEnds(table: KeyTable, options: ResolvedOptions): void {
  if (!joinsEnds(options)) return;
  const ends = String(options.ends);
  const last = table.count - 1;
  if (table.count < 2) {
    throw new SplineError(`ends '${ends}' needs at least two keys, the last joined to the first (p_n = p_0); this spline has one key`, 0);
  }
  const first = table.values[0] as number;
  const end = table.values[last] as number;
  if (first !== end) {
    throw new SplineError(
      `ends '${ends}' needs the last key's value to equal the first's (p_n = p_0): key ${last} has p = ${end}, key 0 has p = ${first}`,
      last,
    );
  }
}
