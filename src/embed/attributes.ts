import { parseState, PARAMS, serializeState, stateProblems, type Param } from '../model/parse';
import { DEFAULT_STATE, endsProblem, setEnds, setSlope, setT, slopeOf, withKeys, type AppState } from '../model/state';
import { formatNumber, parseNumber } from '../model/number';
import type { Problem } from '../model/problem';

/**
 * How <spline-lookup> attributes become figure state. Pure, so the rules can be read (and
 * tested) without a browser: the element only calls these and mounts the figure.
 */

/** The attributes that describe the spline: exactly the demo's URL parameters. */
export const STATE_ATTRIBUTES: readonly Param[] = PARAMS;
/** The attributes that describe the figure around it. */
export const LAYOUT_ATTRIBUTES = ['editable', 'controls', 'height', 'loading'] as const;
export type LayoutAttribute = (typeof LAYOUT_ATTRIBUTES)[number];

/** The plot is at least this tall and at most this tall, in CSS pixels. */
export const MIN_HEIGHT = 120;
export const MAX_HEIGHT = 2000;

type Get = (name: string) => string | null;

/**
 * Parse the state attributes. A bad attribute is reported and, once a figure has been shown,
 * keeps the value it had in the last good state (rather than the demo default), so the figure
 * a course author saw does not jump to another curve because of one typo.
 */
export function readState(get: Get, lastGood: AppState | null): { state: AppState; errors: Problem<Param>[] } {
  const { state: parsed, errors } = parseState(get);
  if (!lastGood || errors.length === 0) return { state: parsed, errors };
  const bad = new Set<string>(errors.map((e) => e.param));
  // With keys given, errors on values/t0/dt only say "ignored": the keys themselves are fine.
  const keysBad = get('keys') !== null ? bad.has('keys') : bad.has('values') || bad.has('t0') || bad.has('dt');
  let state: AppState = parsed;
  if (keysBad) state = withKeys(state, lastGood.keys);
  if (bad.has('interpolation')) state = { ...state, interpolation: lastGood.interpolation };
  if (bad.has('extrapolation')) state = { ...state, extrapolation: lastGood.extrapolation };
  // A bad tension or tcb of the rule asked for keeps the whole rule the figure had, not that rule at 0
  // (an ignored one, beside a rule without it, changes nothing).
  const rule = typeof parsed.tangents === 'string' ? parsed.tangents : parsed.tangents.rule;
  if (bad.has('tangents') || (bad.has('tension') && rule === 'cardinal') || (bad.has('tcb') && rule === 'kochanek-bartels')) {
    state = { ...state, tangents: lastGood.tangents };
  }
  if (bad.has('ends')) {
    // The last good end condition where it still fits the scheme and the keys, else the scheme's default.
    const kept = setEnds(state, lastGood.ends);
    state = endsProblem(kept) === null ? kept : setEnds(state, undefined);
  }
  if (bad.has('step')) state = { ...state, step: lastGood.step };
  if (bad.has('views')) state = { ...state, views: lastGood.views };
  if (bad.has('compare')) {
    const { compare: _drop, ...rest } = state;
    state = lastGood.compare ? { ...rest, compare: lastGood.compare } : rest;
  }
  if (bad.has('slope-key') || bad.has('slope-line')) {
    const good = slopeOf(lastGood);
    const now = slopeOf(state);
    state = setSlope(state, bad.has('slope-key') ? good.key : now.key, bad.has('slope-line') ? good.line : now.line);
  }
  // t is checked against the keys, so after swapping keys it may need pulling back into range.
  state = setT(state, bad.has('t') || (keysBad && get('t') === null) ? lastGood.t : state.t);
  return { state: stateProblems(state).length === 0 ? state : lastGood, errors };
}

export interface Layout<P extends string> {
  panels: readonly P[];
  editable: boolean;
  height: number | undefined;
  /** loading="lazy": drawn once it comes near the view, not at once. */
  lazy: boolean;
}

/**
 * The layout attributes: `controls` is a comma list of panels (unknown names are reported and
 * skipped), `editable` is a boolean attribute (present = on, as in HTML), `height` a number of
 * CSS pixels for the plot, `loading` eager (the default) or lazy, as an image's. Without `controls`, an
 * editable figure also shows the key table.
 */
export function readLayout<P extends string>(
  get: Get,
  known: readonly P[],
  defaults: readonly P[],
): { layout: Layout<P>; errors: Problem<LayoutAttribute>[] } {
  const errors: Problem<LayoutAttribute>[] = [];
  const editable = get('editable') !== null;
  let panels: readonly P[] = editable && known.includes('table' as P) ? [...new Set([...defaults, 'table' as P])] : defaults;
  const controls = get('controls');
  if (controls !== null) {
    const names = controls.split(',').map((s) => s.trim().toLowerCase()).filter((s) => s !== '');
    const unknown = names.filter((s) => !(known as readonly string[]).includes(s));
    if (unknown.length > 0) {
      const list = unknown.slice(0, 5).map((s) => JSON.stringify(s.slice(0, 30))).join(', ');
      errors.push({ param: 'controls', message: `controls: unknown panel ${list} (known: ${known.join(', ')}, or none)` });
    }
    const wanted = names.includes('none') ? [] : names;
    panels = known.filter((p) => wanted.includes(p));
  }
  let height: number | undefined;
  const text = get('height');
  if (text !== null) {
    const n = parseNumber(text.replace(/px$/i, '').slice(0, 100));
    if (!n.ok) errors.push({ param: 'height', message: `height: ${n.message}` });
    else if (n.value < MIN_HEIGHT || n.value > MAX_HEIGHT) {
      errors.push({ param: 'height', message: `height: ${formatNumber(n.value)} is out of range (expected ${MIN_HEIGHT} to ${MAX_HEIGHT} pixels)` });
    } else height = n.value;
  }
  // As HTML's enumerated attributes: any case.
  const loading = get('loading');
  const kind = loading?.toLowerCase();
  const lazy = kind === 'lazy';
  if (loading !== null && !lazy && kind !== 'eager') {
    errors.push({ param: 'loading', message: `loading: ${JSON.stringify(loading.slice(0, 30))} is not eager or lazy` });
  }
  return { layout: { panels, editable, height, lazy }, errors };
}

export function layoutsEqual<P extends string>(a: Layout<P>, b: Layout<P>): boolean {
  return a.editable === b.editable && a.height === b.height && a.panels.join() === b.panels.join();
}

const DEFAULT_PARAMS = new URLSearchParams(serializeState(DEFAULT_STATE));

/**
 * The attribute values that describe `state`, for writing back after a user change: the keys
 * (as keys, or as values/t0/dt) always; the others when the element already has them or they
 * differ from the default. null means "remove the attribute".
 */
export function attributesFor(state: AppState, has: (name: string) => boolean): Map<Param, string | null> {
  const params = new URLSearchParams(serializeState(state));
  const out = new Map<Param, string | null>();
  for (const name of STATE_ATTRIBUTES) {
    const value = params.get(name);
    const keyish = name === 'keys' || name === 'values' || name === 't0' || name === 'dt';
    if (value === null) out.set(name, null);
    else if (keyish || has(name) || value !== DEFAULT_PARAMS.get(name)) out.set(name, value);
  }
  return out;
}
