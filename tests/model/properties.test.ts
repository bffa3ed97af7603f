import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { PARAMS, parseState, serializeState, stateProblems } from '../../src/model/parse';
import { clampT, MAX_TIME, uniformProblem } from '../../src/model/rules';
import { DEFAULT_STATE, keysOf, splineOf, statesEqual, VIEWS, type AppState, type KeySource } from '../../src/model/state';

const fromQuery = (query: string) => {
  const search = new URLSearchParams(query);
  return (name: string) => search.get(name);
};
const roundTrip = (s: AppState) => parseState(fromQuery(serializeState(s)));

const awkward = fc.constantFrom(0.1 + 0.2, 1e-300, -0, 5e-324, -1e-7, 1 / 3, 2 ** 53 + 2, 1e15, -1e15);
const value = fc.oneof(awkward, fc.double({ noNaN: true, noDefaultInfinity: true }), fc.integer({ min: -10, max: 10 }));
const time = fc.oneof(awkward.filter((t) => Math.abs(t) <= MAX_TIME), fc.double({ min: -MAX_TIME, max: MAX_TIME, noNaN: true }), fc.integer({ min: -10, max: 10 }));

const explicitKeys: fc.Arbitrary<KeySource> = fc
  .uniqueArray(time, { minLength: 1, maxLength: 8, comparator: (a, b) => a === b })
  .chain((times) => fc.array(value, { minLength: times.length, maxLength: times.length }).map((ps) => ({ times, ps })))
  .map(({ times, ps }) => ({
    kind: 'explicit' as const,
    keys: [...times].sort((a, b) => a - b).map((t, i) => ({ t, p: ps[i]! })),
  }));

const uniformKeys: fc.Arbitrary<KeySource> = fc
  .record({
    values: fc.array(value, { minLength: 1, maxLength: 8 }),
    start: fc.oneof(awkward, fc.double({ min: -1e6, max: 1e6, noNaN: true })),
    dt: fc.oneof(fc.constantFrom(0.1, 1e-300, 1, 0.1 + 0.2), fc.double({ min: 1e-6, max: 1e6, noNaN: true })),
  })
  .filter(({ values, start, dt }) => uniformProblem(values.length, start, dt) === null)
  .map((k) => ({ kind: 'uniform' as const, ...k }));

const validState: fc.Arbitrary<AppState> = fc
  .record({
    keys: fc.oneof(explicitKeys, uniformKeys),
    interpolation: fc.constantFrom('linear', 'catmull-rom'),
    extrapolation: fc.constantFrom('clamp', 'extrapolate'),
    tangents: fc.constantFrom('uniform', 'time-scaled'),
    t: fc.oneof(awkward, fc.double({ noNaN: true, noDefaultInfinity: true })),
    step: fc.constantFrom(1, 2, 3, 4),
    views: fc.subarray([...VIEWS]),
  })
  .map((s) => {
    const state = s as AppState;
    return { ...state, t: clampT(state.t, keysOf(state)) };
  });

/** The state with every -0 written as 0, which is what serialising gives back. */
function canonical(s: AppState): AppState {
  const z = (x: number) => x + 0;
  const keys: KeySource =
    s.keys.kind === 'explicit'
      ? { kind: 'explicit', keys: s.keys.keys.map((k) => ({ t: z(k.t), p: z(k.p) })) }
      : { kind: 'uniform', values: s.keys.values.map(z), start: z(s.keys.start), dt: s.keys.dt };
  return { ...s, keys, t: z(s.t) };
}

describe('serializeState', () => {
  it('writes the worked example readably', () => {
    expect(serializeState(DEFAULT_STATE)).toBe('keys=0:0,2:2,5:-4&interpolation=linear&extrapolation=clamp&t=3&step=1');
  });

  it('writes uniform keys, tangents and views, and -0 as 0', () => {
    const s: AppState = {
      ...DEFAULT_STATE,
      keys: { kind: 'uniform', values: [1, -0, 1e300], start: -0, dt: 0.5 },
      tangents: 'time-scaled',
      t: -0,
      views: ['derivative', 'arm'],
    };
    expect(serializeState(s)).toBe(
      'values=1,0,1e%2B300&t0=0&dt=0.5&interpolation=linear&extrapolation=clamp&tangents=time-scaled&t=0&step=1&views=derivative,arm',
    );
  });

  it('round trips awkward doubles exactly', () => {
    const s: AppState = {
      ...DEFAULT_STATE,
      keys: { kind: 'explicit', keys: [{ t: 1e-300, p: 0.1 + 0.2 }, { t: 0.1 + 0.2, p: -1e-300 }, { t: 1e15, p: 5e-324 }] },
      t: 0.1 + 0.2,
    };
    const { state, errors } = roundTrip(s);
    expect(errors).toEqual([]);
    expect(state).toEqual(s);
    expect(keysOf(state)[0]!.p).toBe(0.30000000000000004);
  });

  it('round trips every valid state (property)', () => {
    fc.assert(
      fc.property(validState, (s) => {
        expect(stateProblems(s)).toEqual([]);
        // What the parser accepts the math module accepts too.
        expect(() => splineOf(s)).not.toThrow();
        const { state, errors } = roundTrip(s);
        expect(errors).toEqual([]);
        expect(state).toEqual(canonical(s));
        expect(statesEqual(state, s)).toBe(true);
      }),
      { numRuns: 2000 },
    );
  });
});

describe('parseState fuzz', () => {
  const known = new Set<string>(PARAMS);

  function check(get: (name: string) => string | null) {
    const { state, errors } = parseState(get);
    // Whatever comes in, the state is usable and every error names a known parameter.
    expect(stateProblems(state)).toEqual([]);
    for (const e of errors) {
      expect(known.has(e.param)).toBe(true);
      expect(e.message.startsWith(`${e.param}: `)).toBe(true);
      expect(e.message.length).toBeLessThan(400);
    }
    if (errors.length === 0) {
      expect(roundTrip(state).state).toEqual(state);
    }
  }

  const anyText = fc.oneof(fc.string({ maxLength: 40 }), fc.string({ unit: 'grapheme', maxLength: 20 }));
  const someParams = fc.dictionary(fc.constantFrom(...PARAMS), anyText, { maxKeys: PARAMS.length });

  it('never throws on arbitrary strings for every parameter', () => {
    fc.assert(
      fc.property(someParams, (given) => {
        check((name) => (Object.hasOwn(given, name) ? given[name]! : null));
      }),
      { numRuns: 10000 },
    );
  });

  // Near misses: real pair lists with junk spliced in.
  const junk = fc.constantFrom(',', ':', ' ', '−', '-', '+', '.', 'e', 'E', 'x', '_', '0', '9', 'NaN', 'Infinity', ',,', '::', '\u00a0', '٣', '%');
  const nearMiss = fc
    .tuple(
      fc.array(fc.tuple(fc.integer({ min: -20, max: 20 }), fc.double({ min: -100, max: 100, noNaN: true })), { minLength: 0, maxLength: 6 }),
      fc.array(fc.tuple(fc.nat(), junk), { maxLength: 3 }),
    )
    .map(([pairs, inserts]) => {
      let s = pairs.map(([t, p]) => `${t}:${p}`).join(',');
      for (const [at, j] of inserts) {
        const i = s.length === 0 ? 0 : at % (s.length + 1);
        s = s.slice(0, i) + j + s.slice(i);
      }
      return s;
    });

  it('never throws on near-miss key and value lists', () => {
    fc.assert(
      fc.property(nearMiss, fc.constantFrom('keys', 'values'), anyText, (text, param, t) => {
        check((name) => (name === param ? text : name === 't' ? t : null));
        check((name) => (name === param ? text.replace(/:[^,]*/g, '') : null));
      }),
      { numRuns: 5000 },
    );
  });
});
