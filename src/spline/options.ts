import { checkOptionCombination } from './combinations.ts';
import { resolveEnds } from './ends.ts';
import { SplineError } from './errors.ts';
import { resolveTangents, type ResolvedTangentRule, type TangentRuleName } from './tangent-rules.ts';
import type { CreateSplineOptions, Extrapolation, Interpolation, ResolvedOptions } from './types.ts';

/**
 * The options as the figure offers them (its menus, the URL parser, the element's attributes).
 * createSpline accepts the same, and `ends` (a menu of its own); BEYOND_FIGURE is where a value
 * waits while the figure cannot show it (none today). The figure's tangents are every rule, in
 * normal form (a cardinal or Kochanek-Bartels rule carries its parameters).
 */
export interface FigureOptions {
  interpolation: Interpolation;
  extrapolation: Extrapolation;
  tangents: ResolvedTangentRule;
}

export type OptionName = keyof FigureOptions;
/** A value a menu lists: the option's own value, or for `tangents` the rule's name. */
export type OptionValue<K extends OptionName> = K extends 'tangents' ? TangentRuleName : FigureOptions[K];

/** One option: each value with its label, in the order a menu lists them; the math's default. */
export interface OptionChoices<V extends string> {
  readonly labels: Readonly<Record<V, string>>;
  readonly default: V;
}

/**
 * Every option of createSpline, the one list the math, the parser and the toolbar read (for
 * `tangents`, the menu's rules; the math also takes the others, see resolveTangents). A value
 * without a label, or a label for no value, does not compile.
 */
export const OPTIONS: { readonly [K in OptionName]: OptionChoices<OptionValue<K>> } = {
  interpolation: { labels: { linear: 'Linear', 'catmull-rom': 'Catmull-Rom', natural: 'Natural (C2)', 'b-spline': 'B-spline' }, default: 'catmull-rom' },
  extrapolation: { labels: { clamp: 'Clamp', extrapolate: 'Extrapolate', loop: 'Loop', 'ping-pong': 'Ping-pong', 'cycle-offset': 'Cycle with offset' }, default: 'clamp' },
  tangents: {
    labels: {
      uniform: 'Lecture (uniform)',
      'time-scaled': 'Time-scaled',
      cardinal: 'Cardinal',
      'kochanek-bartels': 'Kochanek-Bartels',
      monotone: 'Monotone',
      'auto-clamped': 'Auto clamped',
      flat: 'Flat',
    },
    default: 'uniform',
  },
};

/**
 * Values createSpline also accepts, which the figure does not draw yet: kept out of OPTIONS so that
 * its menus, parser and attributes stay as they are. Empty since issue 15's figure side.
 */
export const BEYOND_FIGURE: { readonly [K in OptionName]: readonly Exclude<Required<CreateSplineOptions>[K] & string, OptionValue<K>>[] } = {
  interpolation: [],
  extrapolation: [],
  tangents: [],
};

/** An option's values in menu order (an object keeps the order its string keys were written in). */
export function optionValues<K extends OptionName>(name: K): readonly OptionValue<K>[] {
  return Object.keys(OPTIONS[name].labels) as OptionValue<K>[];
}

/** The options with their defaults filled in, or a SplineError that lists the default first. */
export function resolveOptions(options: CreateSplineOptions | undefined): ResolvedOptions {
  if (options !== undefined && (options === null || typeof options !== 'object')) {
    throw new SplineError(`options must be an object, got ${String(options)}`);
  }
  // Every value is a string but a parameterised tangent rule, a frozen object.
  const resolved: Record<string, string> = {};
  for (const name of Object.keys(OPTIONS) as OptionName[]) {
    const fallback = OPTIONS[name].default;
    const allowed: readonly string[] = [fallback, ...optionValues(name).filter((v) => v !== fallback), ...BEYOND_FIGURE[name]];
    const value: unknown = options?.[name];
    // The menu's 'cardinal' and 'kochanek-bartels' are names, not rules: resolveTangents wants their parameters.
    if (name === 'tangents' && value !== undefined) {
      resolved[name] = resolveTangents(value) as string;
    } else if (value === undefined) {
      resolved[name] = fallback;
    } else if (allowed.includes(value as string)) {
      resolved[name] = value as string;
    } else {
      // eslint-disable-next-line @typescript-eslint/no-base-to-string -- String() only meets what JSON cannot write (a function, a symbol), never a plain object
      throw new SplineError(`${name} must be ${allowed.map((a) => `'${a}'`).join(' or ')}, got ${JSON.stringify(value) ?? String(value)}`);
    }
  }
  const ends = resolveEnds(resolved.interpolation as ResolvedOptions['interpolation'], options?.ends);
  if (ends !== undefined) resolved.ends = ends;
  const checked = Object.freeze(resolved) as unknown as ResolvedOptions;
  checkOptionCombination(checked);
  return checked;
}
