import { endsOf, optionValues, type Ends, type Key } from '../spline/core';
import { formatNumber, parseNumber, quote, type Parsed } from './number';
import type { Problem } from './problem';
import { COMPARE_ENTRIES, MAX_COMPARE, type CompareEntry } from './compare';
import { keysProblem, MAX_INPUT_LENGTH, MAX_KEYS, MAX_TIME, tProblem, uniformProblem } from './rules';
import { DEFAULT_STATE, endsProblem, keysOf, setEnds, setSlope, SLOPE_LINES, slopeOf, VIEWS, type AppState, type KeySource, type Step, type View } from './state';
import { ruleShape, tangentRule } from './tangents';
import { parseTcb, parseTension, tangentParams } from './tangent-params';
import { formatKeyFields, keyFieldsReader } from './key-fields';

export { MAX_INPUT_LENGTH, MAX_KEYS } from './rules';
export type { Parsed } from './number';

/** Every parameter name, in the order serializeState writes them. */
export const PARAMS = ['keys', 'values', 't0', 'dt', 'interpolation', 'extrapolation', 'tangents', 'tension', 'tcb', 'ends', 't', 'step', 'views', 'compare', 'slope-key', 'slope-line'] as const;
export type Param = (typeof PARAMS)[number];

export const ok = <T>(value: T): Parsed<T> => ({ ok: true, value });
export const fail = <T>(message: string): Parsed<T> => ({ ok: false, message });

function tooLong(text: string): string | null {
  return text.length > MAX_INPUT_LENGTH
    ? `the text is ${text.length} characters long (the limit is ${MAX_INPUT_LENGTH})`
    : null;
}

/** Split a comma list, naming empty items by position; items come back trimmed. */
function splitList(text: string, noun: string): Parsed<string[]> {
  const long = tooLong(text);
  if (long) return fail(long);
  if (text.trim() === '') return fail(`no ${noun}s given`);
  // Count commas before splitting so 10^5 items do not allocate 10^5 strings.
  let commas = 0;
  for (let i = text.indexOf(','); i !== -1 && commas < MAX_KEYS; i = text.indexOf(',', i + 1)) commas++;
  if (commas >= MAX_KEYS) return fail(`more than ${MAX_KEYS} ${noun}s (the limit is ${MAX_KEYS})`);
  const items = text.split(',').map((s) => s.trim());
  const last = items.length - 1;
  for (let i = 0; i <= last; i++) {
    if (items[i] !== '') continue;
    const hint = i === 0 ? 'a comma at the start?' : i === last ? 'a comma at the end?' : 'two commas in a row?';
    return fail(`${noun} ${i} is empty (${hint})`);
  }
  return ok(items);
}

/** "0:0,2:2,5:-4" → keys <0,0>, <2,2>, <5,−4>, checked as the math checks them (times strictly increasing). */
export function parseKeys(text: string): Parsed<Key[]> {
  const items = splitList(text, 'key');
  if (!items.ok) return items;
  const keys: Key[] = [];
  /** Some key has fields of its own (key-fields-reader.ts reads and checks them). */
  let own = false;
  for (const [i, item] of items.value.entries()) {
    const where = `key ${i} (${quote(item)})`;
    // A key's own modes follow its t:p after "~" (key-fields.ts).
    const [pair, ...modes] = item.split('~') as [string, ...string[]];
    const parts = pair.split(':');
    if (parts.length === 1) return fail(`${where}: expected time:value like 2:-4`);
    if (parts.length > 2) return fail(`${where}: expected one ":" between time and value, like 2:-4`);
    const [tText, pText] = parts as [string, string];
    if (tText.trim() === '') return fail(`${where}: the time before ":" is missing`);
    if (pText.trim() === '') return fail(`${where}: the value after ":" is missing`);
    const t = parseNumber(tText);
    if (!t.ok) return fail(`${where}: time ${t.message}`);
    const p = parseNumber(pText);
    if (!p.ok) return fail(`${where}: value ${p.message}`);
    if (modes.length === 0) {
      keys.push({ t: t.value, p: p.value });
      continue;
    }
    const fields = keyFieldsReader().parseKeyFields(modes);
    if (!fields.ok) return fail(`${where}: ${fields.message}`);
    keys.push({ t: t.value, p: p.value, ...fields.value });
    own = true;
  }
  const problem = keysProblem(keys) ?? (own ? keyFieldsReader().keyFieldsProblem(keys) : null);
  return problem ? fail(problem) : ok(keys);
}

/** "1,3,2" → values of keys at uniform times. */
export function parseValues(text: string): Parsed<number[]> {
  const items = splitList(text, 'value');
  if (!items.ok) return items;
  const values: number[] = [];
  for (const [i, item] of items.value.entries()) {
    const p = parseNumber(item);
    if (!p.ok) return fail(`value ${i}: ${p.message}`);
    values.push(p.value);
  }
  return ok(values);
}

export function parseLimitedNumber(text: string): Parsed<number> {
  const long = tooLong(text);
  return long ? fail(long) : parseNumber(text);
}

export function parseT0(text: string): Parsed<number> {
  const t0 = parseLimitedNumber(text);
  if (!t0.ok) return t0;
  if (Math.abs(t0.value) > MAX_TIME) return fail(`${formatNumber(t0.value)} is beyond the time limit ±${formatNumber(MAX_TIME)}`);
  return t0;
}

export function parseDt(text: string): Parsed<number> {
  const dt = parseLimitedNumber(text);
  if (!dt.ok) return dt;
  if (!(dt.value > 0)) return fail(`${formatNumber(dt.value)} must be greater than 0 (the time from one key to the next)`);
  return dt;
}

export function oneOf<T extends string>(allowed: readonly T[]): (text: string) => Parsed<T> {
  return (text) => {
    const s = text.trim().toLowerCase();
    if ((allowed as readonly string[]).includes(s)) return ok(s as T);
    return fail(`${quote(text.trim())} is not one of ${allowed.join(', ')}`);
  };
}

export const parseInterpolation = oneOf(optionValues('interpolation'));
export const parseExtrapolation = oneOf(optionValues('extrapolation'));
export const parseTangents = oneOf(optionValues('tangents'));
/** Every end condition some scheme takes (natural's three, Catmull-Rom's closed); which scheme takes which, the math checks. */
export const parseEnds = oneOf([...new Set(optionValues('interpolation').flatMap((s) => endsOf(s).allowed))] as Ends[]);

export function parseStep(text: string): Parsed<Step> {
  const n = parseLimitedNumber(text);
  if (!n.ok) return fail(`${n.message}; expected 1, 2, 3 or 4`);
  if (!Number.isInteger(n.value)) return fail(`${formatNumber(n.value)} is not a whole number (expected 1, 2, 3 or 4)`);
  if (n.value < 1 || n.value > 4) return fail(`${formatNumber(n.value)} is out of range (expected 1, 2, 3 or 4)`);
  return ok(n.value as Step);
}

/** A whole number from lo to hi, e.g. the slope view's key index or line. */
export function wholeIn(lo: number, hi: number, what: string): (text: string) => Parsed<number> {
  return (text) => {
    const n = parseLimitedNumber(text);
    const expected = `expected a whole number from ${lo} to ${hi} (${what})`;
    if (!n.ok) return fail(`${n.message}; ${expected}`);
    if (!Number.isInteger(n.value) || n.value < lo || n.value > hi) return fail(`${formatNumber(n.value)} is not allowed; ${expected}`);
    return ok(n.value);
  };
}

/** t, checked against the keys: within 100 key spans of them and |t| ≤ 1e15. */
export function parseT(text: string, keys: readonly Key[]): Parsed<number> {
  const t = parseLimitedNumber(text);
  if (!t.ok) return t;
  const problem = tProblem(t.value, keys);
  return problem ? fail(problem) : t;
}

/** "arm,derivative" → views in display order, duplicates and empty items dropped. */
export function parseViews(text: string): Parsed<View[]> {
  const long = tooLong(text);
  if (long) return fail(long);
  const names = text.split(',').map((s) => s.trim().toLowerCase()).filter((s) => s !== '');
  const unknown = [...new Set(names.filter((s) => !(VIEWS as readonly string[]).includes(s)))];
  if (unknown.length > 0) {
    const list = unknown.slice(0, 5).map((s) => quote(s)).join(', ') + (unknown.length > 5 ? ', …' : '');
    return fail(`unknown view${unknown.length > 1 ? 's' : ''} ${list} (known: ${VIEWS.join(', ')})`);
  }
  return ok(VIEWS.filter((v) => names.includes(v)));
}

/** "linear,natural,monotone" → the schemes and rules to compare, in the order given, duplicates dropped. */
export function parseCompare(text: string): Parsed<CompareEntry[]> {
  const long = tooLong(text);
  if (long) return fail(long);
  const names = [...new Set(text.split(',').map((s) => s.trim().toLowerCase()).filter((s) => s !== ''))];
  const unknown = names.filter((s) => !(COMPARE_ENTRIES as readonly string[]).includes(s));
  if (unknown.length > 0) {
    const list = unknown.slice(0, 5).map((s) => quote(s)).join(', ') + (unknown.length > 5 ? ', …' : '');
    return fail(`unknown scheme or rule ${list} (known: ${COMPARE_ENTRIES.join(', ')})`);
  }
  if (names.length > MAX_COMPARE) return fail(`${names.length} entries; at most ${MAX_COMPARE} can be told apart in one plot`);
  return ok(names as CompareEntry[]);
}

/** Why a state is not one parseState could return, or null. */
export function stateProblems(state: AppState): string[] {
  const problems: string[] = [];
  const k = state.keys;
  const keyProblem = k.kind === 'explicit' ? keysProblem(k.keys) : uniformProblem(k.values.length, k.start, k.dt);
  if (keyProblem) problems.push(`keys: ${keyProblem}`);
  if (k.kind === 'uniform' && !k.values.every(Number.isFinite)) problems.push('values: must be finite numbers');
  if (!keyProblem) {
    const tp = tProblem(state.t, keysOf(state));
    if (tp) problems.push(`t: ${tp}`);
  }
  if (!parseInterpolation(state.interpolation).ok) problems.push('interpolation: unknown');
  if (!parseExtrapolation(state.extrapolation).ok) problems.push('extrapolation: unknown');
  if (!parseTangents(typeof state.tangents === 'string' ? state.tangents : state.tangents.rule).ok) problems.push('tangents: unknown');
  else if (ruleShape(state.tangents)?.some((x) => !parseTension(String(x)).ok)) problems.push('tangents: a tension, continuity or bias outside −1 to 1');
  if (state.ends !== undefined && !endsOf(state.interpolation).allowed.includes(state.ends)) problems.push(`ends: ${state.interpolation} does not take '${state.ends}'`);
  if (![1, 2, 3, 4].includes(state.step)) problems.push('step: not 1..4');
  if (state.compare !== undefined) {
    const compare = parseCompare(state.compare.join(','));
    if (state.compare.length === 0 || !compare.ok || compare.value.join() !== state.compare.join()) problems.push('compare: unknown, repeated or empty');
  }
  const views = parseViews(state.views.join(','));
  if (!views.ok || views.value.join() !== state.views.join()) problems.push('views: unknown or out of order');
  if (state.slope) {
    const { key, line } = state.slope;
    const normal = setSlope(state, key, line).slope;
    if (!normal || normal.key !== key || normal.line !== line) problems.push('slope: key or line out of range, or the default stored');
  }
  return problems;
}

/**
 * Reads one parameter with its parser: undefined when it is missing, or when it is malformed, which
 * adds an error naming the parameter to `errors`.
 */
export function reader<P extends string>(get: (name: string) => string | null, errors: Problem<P>[]) {
  return <T>(param: P, parse: (text: string) => Parsed<T>): T | undefined => {
    const text = get(param);
    if (text === null || text === undefined) return undefined;
    const r = parse(text);
    if (r.ok) return r.value;
    errors.push({ param, message: `${param}: ${r.message}` });
    return undefined;
  };
}

/**
 * `tangents` and its parameters: `tension` for cardinal, `tcb` for Kochanek-Bartels (a missing one
 * is 0, the lecture's rule). A parameter the rule does not take is reported as ignored.
 */
function readTangents(get: (name: string) => string | null, read: ReturnType<typeof reader<Param>>, errors: Problem<Param>[]): AppState['tangents'] {
  const name = read('tangents', parseTangents);
  const tension = read('tension', parseTension);
  const tcb = read('tcb', parseTcb);
  for (const [param, rule] of [['tension', 'cardinal'], ['tcb', 'kochanek-bartels']] as const) {
    if (get(param) != null && name !== undefined && name !== rule) {
      errors.push({ param, message: `${param}: ignored, because tangents is ${name}, not ${rule} (tangents=${rule}&${param}=…)` });
    }
  }
  return name === undefined ? DEFAULT_STATE.tangents : tangentRule(name, { ...(tension === undefined ? {} : { tension }), ...(tcb === undefined ? {} : { tcb }) });
}

/**
 * Read a whole state from named parameters: URLSearchParams.get or element.getAttribute both fit.
 * A missing parameter takes its default silently; a malformed one takes its default and adds an error,
 * and the other parameters are kept. Given both keys and values, keys wins.
 */
export function parseState(get: (name: string) => string | null): { state: AppState; errors: Problem<Param>[] } {
  const errors: Problem<Param>[] = [];
  const read = reader(get, errors);

  let keys: KeySource = DEFAULT_STATE.keys;
  if (get('keys') !== null && get('keys') !== undefined) {
    const explicit = read('keys', parseKeys);
    if (explicit) keys = { kind: 'explicit', keys: explicit };
    for (const param of ['values', 't0', 'dt'] as const) {
      if (get(param) !== null && get(param) !== undefined) {
        errors.push({ param, message: `${param}: ignored, because keys is given (keys wins)` });
      }
    }
  } else {
    const values = read('values', parseValues);
    const t0 = read('t0', parseT0) ?? 0;
    const dt = read('dt', parseDt) ?? 1;
    if (values) {
      const problem = uniformProblem(values.length, t0, dt);
      if (problem) errors.push({ param: 'dt', message: `dt: ${problem}; using the default keys` });
      else keys = { kind: 'uniform', values, start: t0, dt };
    } else if (values === undefined && get('values') === null) {
      for (const param of ['t0', 'dt'] as const) {
        if (get(param) !== null && get(param) !== undefined) {
          errors.push({ param, message: `${param}: ignored, because there are no values to space out` });
        }
      }
    }
  }

  const base = { ...DEFAULT_STATE, keys };
  const materialised = keysOf(base);
  // The default t = 3 may not suit other keys; then t starts at the first key.
  const defaultT = tProblem(DEFAULT_STATE.t, materialised) === null ? DEFAULT_STATE.t : materialised[0]!.t;
  const parsed: AppState = {
    keys,
    interpolation: read('interpolation', parseInterpolation) ?? DEFAULT_STATE.interpolation,
    extrapolation: read('extrapolation', parseExtrapolation) ?? DEFAULT_STATE.extrapolation,
    tangents: readTangents(get, read, errors),
    t: read('t', (text) => parseT(text, materialised)) ?? defaultT,
    step: read('step', parseStep) ?? DEFAULT_STATE.step,
    views: read('views', parseViews) ?? DEFAULT_STATE.views,
  };
  const compare = read('compare', parseCompare);
  const state = withEnds(compare && compare.length > 0 ? { ...parsed, compare } : parsed, read('ends', parseEnds), errors);
  const last = materialised.length - 1;
  const slopeKey = read('slope-key', wholeIn(0, last, `the keys are 0 to ${last}`));
  const slopeLine = read('slope-line', wholeIn(1, SLOPE_LINES, 'the lines of the derivation'));
  if (slopeKey !== undefined || slopeLine !== undefined) {
    const fallback = slopeOf(state);
    return { state: setSlope(state, slopeKey ?? fallback.key, slopeLine ?? fallback.line), errors };
  }
  return { state, errors };
}

/** The state with the end condition given, or without it and an error in the math's words when the spline would not build. */
function withEnds(state: AppState, ends: Ends | undefined, errors: Problem<Param>[]): AppState {
  if (ends === undefined) return state;
  const next = setEnds(state, ends);
  const problem = endsProblem({ ...state, ends });
  if (problem === null) return next;
  errors.push({ param: 'ends', message: `ends: ${problem.replace(/^ends: /, '')}` });
  return state;
}

// ":" and "," (and a key mode's ";" and "@") are left readable: URLSearchParams reads them back unchanged.
const param = (name: Param, value: string) =>
  `${name}=${encodeURIComponent(value).replace(/%3A/g, ':').replace(/%2C/g, ',').replace(/%3B/g, ';').replace(/%40/g, '@')}`;

/**
 * The key parameters of a key source, encoded, kept per source object (states are immutable):
 * a t change writes the URL on every frame, and 10,000 keys should not be formatted each time.
 */
const keyParamsCache = new WeakMap<KeySource, string>();
function keyParams(k: KeySource): string {
  let text = keyParamsCache.get(k);
  if (text === undefined) {
    const f = formatNumber;
    const parts: [Param, string][] = k.kind === 'explicit'
      ? [['keys', k.keys.map((key) => `${f(key.t)}:${f(key.p)}${formatKeyFields(key)}`).join(',')]]
      : [['values', k.values.map(f).join(',')], ['t0', f(k.start)], ['dt', f(k.dt)]];
    text = parts.map(([name, value]) => param(name, value)).join('&');
    keyParamsCache.set(k, text);
  }
  return text;
}

/** The state as a query string without "?": parseState(new URLSearchParams(serializeState(s)).get) gives s back. */
export function serializeState(state: AppState): string {
  const f = formatNumber;
  const parts: [Param, string][] = [['interpolation', state.interpolation], ['extrapolation', state.extrapolation]];
  if (state.tangents !== 'uniform') parts.push(...tangentParams(state.tangents));
  if (state.ends !== undefined) parts.push(['ends', state.ends]);
  parts.push(['t', f(state.t)], ['step', String(state.step)]);
  if (state.views.length > 0) parts.push(['views', state.views.join(',')]);
  if (state.compare && state.compare.length > 0) parts.push(['compare', state.compare.join(',')]);
  if (state.slope) parts.push(['slope-key', String(state.slope.key)], ['slope-line', String(state.slope.line)]);
  return [keyParams(state.keys), ...parts.map(([name, value]) => param(name, value))].join('&');
}

export { EXERCISE_PARAMS, type ExerciseParam } from './exercise/param-names';
