import { SchemesNotLoaded, schemesLoaded, schemesNeed } from '../spline/parts';
import { compareOptions } from './compare';
import { splineInput, type AppState } from './state';
import type { Param } from './parse';

/**
 * What in the state needs the math's schemes beyond the lecture's (spline/parts.ts): its own spline
 * or a compare= entry. The attribute (or URL parameter) that asks for it, and words for a message;
 * null when the lecture's own math draws it.
 */
export function stateSchemesNeed(state: AppState): { readonly on: Param; readonly words: string } | null {
  const { keys, options } = splineInput(state);
  const own = schemesNeed(options, keys);
  if (own !== null) return own;
  const entry = (state.compare ?? []).find((e) => schemesNeed(compareOptions(e, state.extrapolation)) !== null);
  return entry === undefined ? null : { on: 'compare', words: `compare '${entry}'` };
}

/** SchemesNotLoaded when the state needs the schemes and they are not registered: the figure loads them, then applies it. */
export function requireStateSchemes(state: AppState): void {
  if (schemesLoaded()) return;
  const need = stateSchemesNeed(state);
  if (need !== null) throw new SchemesNotLoaded(need.words);
}
