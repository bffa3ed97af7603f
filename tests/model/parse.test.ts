import { describe, it, expect } from 'vitest';
import {
  MAX_INPUT_LENGTH,
  MAX_KEYS,
  parseDt,
  parseExtrapolation,
  parseInterpolation,
  parseKeys,
  parseState,
  parseStep,
  parseT,
  parseT0,
  parseTangents,
  parseValues,
  parseViews,
  serializeState,
} from '../../src/model/parse';
import type { Parsed } from '../../src/model/number';
import { WORKED_KEYS } from '../support/lecture';

function value<T>(r: Parsed<T>): T {
  if (!r.ok) throw new Error(`expected success, got: ${r.message}`);
  return r.value;
}
function message<T>(r: Parsed<T>): string {
  if (r.ok) throw new Error(`expected an error, got ${JSON.stringify(r.value)}`);
  return r.message;
}
const params = (query: string) => {
  const search = new URLSearchParams(query);
  return (name: string) => search.get(name);
};

describe('parseKeys', () => {
  it('reads the worked example', () => {
    expect(value(parseKeys('0:0,2:2,5:-4'))).toEqual(WORKED_KEYS);
  });

  it('allows spaces around tokens and the Unicode minus', () => {
    expect(value(parseKeys(' 0 : 0 , 2:2 , 5 : −4 '))).toEqual(WORKED_KEYS);
  });

  it('accepts a single key', () => {
    expect(value(parseKeys('7:1.5'))).toEqual([{ t: 7, p: 1.5 }]);
  });

  it('accepts huge and tiny values', () => {
    expect(value(parseKeys('0:1e300,1:1e-300'))).toEqual([{ t: 0, p: 1e300 }, { t: 1, p: 1e-300 }]);
  });

  it('names the pair and what is missing', () => {
    expect(message(parseKeys('0:0,2:'))).toBe('key 1 ("2:"): the value after ":" is missing');
    expect(message(parseKeys(':3'))).toBe('key 0 (":3"): the time before ":" is missing');
    expect(message(parseKeys('1,2,3'))).toBe('key 0 ("1"): expected time:value like 2:-4');
    expect(message(parseKeys('0:0,1:2:3'))).toBe('key 1 ("1:2:3"): expected one ":" between time and value, like 2:-4');
  });

  it('names the bad number inside a pair', () => {
    expect(message(parseKeys('0:0,1e:2'))).toBe('key 1 ("1e:2"): time "1e" is not a number (the exponent after "e" is missing)');
    expect(message(parseKeys('0:0x10'))).toBe(
      'key 0 ("0:0x10"): value "0x10" is not a number (only decimal notation is allowed, not hex, octal or binary)',
    );
    expect(message(parseKeys('0:NaN'))).toContain('key 0 ("0:NaN"): value "NaN" is not a number');
    expect(message(parseKeys('Infinity:1'))).toContain('key 0 ("Infinity:1"): time "Infinity" is not a number');
    expect(message(parseKeys('0:1e400'))).toContain('too large');
  });

  it('names empty items from stray commas', () => {
    expect(message(parseKeys('1,,2:3'))).toBe('key 1 is empty (two commas in a row?)');
    expect(message(parseKeys(',0:0'))).toBe('key 0 is empty (a comma at the start?)');
    expect(message(parseKeys('0:0,1:1,'))).toBe('key 2 is empty (a comma at the end?)');
  });

  it('rejects no keys', () => {
    expect(message(parseKeys(''))).toBe('no keys given');
    expect(message(parseKeys('   '))).toBe('no keys given');
  });

  it('rejects times out of order and repeated times', () => {
    expect(message(parseKeys('0:0,4:1,1:2'))).toBe('key 2: time 1 is not after key 1 (time 4)');
    expect(message(parseKeys('0:0,2:1,2:3'))).toBe('key 2: time 2 repeats key 1 (two keys at the same time)');
    expect(message(parseKeys('0:0,-0:1'))).toContain('key 1: time 0 repeats key 0');
  });

  it('rejects key times beyond ±1e15', () => {
    expect(message(parseKeys('0:0,1e16:1'))).toBe('key 1: time 10000000000000000 is beyond the limit ±1000000000000000');
  });

  it('allows MAX_KEYS keys and rejects one more', () => {
    const pairs = (n: number) => Array.from({ length: n }, (_, i) => `${i}:0`).join(',');
    expect(value(parseKeys(pairs(MAX_KEYS)))).toHaveLength(10000);
    expect(message(parseKeys(pairs(MAX_KEYS + 1)))).toBe('more than 10000 keys (the limit is 10000)');
  });

  it('rejects a 10^6-key string and a 1 MB string quickly, giving the limit', () => {
    const million = Array.from({ length: 1e6 }, (_, i) => `${i}:${i % 7}`).join(',');
    const junk = '1'.repeat(1 << 20);
    const start = performance.now();
    const a = parseKeys(million);
    const b = parseKeys(junk);
    const c = parseValues(junk);
    const elapsed = performance.now() - start;
    expect(message(a)).toBe(`the text is ${million.length} characters long (the limit is 200000)`);
    expect(message(b)).toBe('the text is 1048576 characters long (the limit is 200000)');
    expect(message(c)).toContain('(the limit is 200000)');
    expect(MAX_INPUT_LENGTH).toBe(200000);
    expect(elapsed).toBeLessThan(200);
  });

  it('rejects many commas within the length limit quickly', () => {
    const start = performance.now();
    expect(message(parseKeys(','.repeat(199999)))).toBe('more than 10000 keys (the limit is 10000)');
    expect(performance.now() - start).toBeLessThan(200);
  });
});

describe('parseValues, t0, dt', () => {
  it('reads values', () => {
    expect(value(parseValues('1, 3,2 ,−4,1e300,1e-300'))).toEqual([1, 3, 2, -4, 1e300, 1e-300]);
  });
  it('names the bad value', () => {
    expect(message(parseValues('1,x,3'))).toBe('value 1: "x" is not a number (expected a decimal like 2.5 or -4)');
    expect(message(parseValues('1,,3'))).toBe('value 1 is empty (two commas in a row?)');
    expect(message(parseValues(''))).toBe('no values given');
  });
  it('dt must be positive and finite', () => {
    expect(value(parseDt('0.5'))).toBe(0.5);
    expect(message(parseDt('0'))).toBe('0 must be greater than 0 (the time from one key to the next)');
    expect(message(parseDt('-1'))).toBe('-1 must be greater than 0 (the time from one key to the next)');
    expect(message(parseDt('Infinity'))).toContain('only finite numbers');
    expect(message(parseDt('1e999'))).toContain('too large');
  });
  it('t0 is a number within the time limit', () => {
    expect(value(parseT0('−2'))).toBe(-2);
    expect(message(parseT0('2e15'))).toContain('beyond the time limit');
  });
});

describe('enumerated parameters', () => {
  it('read the allowed values, case and spaces aside', () => {
    expect(value(parseInterpolation('catmull-rom'))).toBe('catmull-rom');
    expect(value(parseInterpolation(' Linear '))).toBe('linear');
    expect(value(parseExtrapolation('extrapolate'))).toBe('extrapolate');
    expect(value(parseTangents('time-scaled'))).toBe('time-scaled');
  });
  it('list the allowed values when rejecting', () => {
    expect(message(parseInterpolation('cubic'))).toBe('"cubic" is not one of linear, catmull-rom, natural, b-spline');
    expect(message(parseExtrapolation('hold'))).toBe('"hold" is not one of clamp, extrapolate, loop, ping-pong, cycle-offset');
    expect(message(parseTangents(''))).toBe('"" is not one of uniform, time-scaled, cardinal, kochanek-bartels, monotone, auto-clamped, flat');
  });
  it('step is a whole number 1..4', () => {
    expect(value(parseStep('4'))).toBe(4);
    expect(message(parseStep('5'))).toBe('5 is out of range (expected 1, 2, 3 or 4)');
    expect(message(parseStep('0'))).toBe('0 is out of range (expected 1, 2, 3 or 4)');
    expect(message(parseStep('1.5'))).toBe('1.5 is not a whole number (expected 1, 2, 3 or 4)');
    expect(message(parseStep('two'))).toContain('expected 1, 2, 3 or 4');
  });
  it('views are normalised to display order and unknown names are named', () => {
    expect(value(parseViews('arm,derivative'))).toEqual(['derivative', 'arm']);
    expect(value(parseViews('arm, arm ,'))).toEqual(['arm']);
    expect(value(parseViews(''))).toEqual([]);
    expect(message(parseViews('arm,wobble,zoom'))).toBe(
      'unknown views "wobble", "zoom" (known: derivative, second-derivative, continuity, slope, casteljau, arm, matrix)',
    );
  });
});

describe('parseT', () => {
  // Worked example keys span [0, 5], so t may go 100 · 5 = 500 beyond either end.
  it('accepts t up to 100 spans beyond the keys', () => {
    expect(value(parseT('3', WORKED_KEYS))).toBe(3);
    expect(value(parseT('505', WORKED_KEYS))).toBe(505);
    expect(value(parseT('-500', WORKED_KEYS))).toBe(-500);
  });
  it('says which side t is out of range', () => {
    expect(message(parseT('505.5', WORKED_KEYS))).toBe('505.5 is too far after the last key (allowed up to 505, 100 key spans after it)');
    expect(message(parseT('-501', WORKED_KEYS))).toBe('-501 is too far before the first key (allowed from -500, 100 key spans before it)');
    expect(message(parseT('1e16', WORKED_KEYS))).toBe('10000000000000000 is too large (|t| must be at most 1000000000000000)');
  });
  it('counts a single key as span 1', () => {
    const one = [{ t: 2, p: 1 }];
    expect(value(parseT('102', one))).toBe(102);
    expect(message(parseT('102.5', one))).toContain('too far after');
  });
});

describe('parseState', () => {
  it('gives the worked example when nothing is given', () => {
    const { state, errors } = parseState(() => null);
    expect(errors).toEqual([]);
    expect(state).toEqual({
      keys: { kind: 'explicit', keys: WORKED_KEYS },
      interpolation: 'linear',
      extrapolation: 'clamp',
      tangents: 'uniform',
      t: 3,
      step: 1,
      views: [],
    });
  });

  it('reads every parameter', () => {
    const { state, errors } = parseState(
      params('keys=0:1,1:3,4:2&interpolation=catmull-rom&extrapolation=extrapolate&tangents=time-scaled&t=-2&step=3&views=arm,slope'),
    );
    expect(errors).toEqual([]);
    expect(state).toEqual({
      keys: { kind: 'explicit', keys: [{ t: 0, p: 1 }, { t: 1, p: 3 }, { t: 4, p: 2 }] },
      interpolation: 'catmull-rom',
      extrapolation: 'extrapolate',
      tangents: 'time-scaled',
      t: -2,
      step: 3,
      views: ['slope', 'arm'],
    });
  });

  it('reads uniform keys', () => {
    const { state, errors } = parseState(params('values=1,3,2&t0=10&dt=0.5&t=10.75'));
    expect(errors).toEqual([]);
    expect(state.keys).toEqual({ kind: 'uniform', values: [1, 3, 2], start: 10, dt: 0.5 });
    expect(state.t).toBe(10.75);
  });

  it('keeps good keys when t is bad', () => {
    const { state, errors } = parseState(params('keys=0:0,1:1&t=banana&step=2'));
    expect(state.keys).toEqual({ kind: 'explicit', keys: [{ t: 0, p: 0 }, { t: 1, p: 1 }] });
    expect(state.t).toBe(3);
    expect(state.step).toBe(2);
    expect(errors).toEqual([{ param: 't', message: 't: "banana" is not a number (expected a decimal like 2.5 or -4)' }]);
  });

  it('falls back to the worked example keys when keys are bad, keeping the rest', () => {
    const { state, errors } = parseState(params('keys=0:0,2:&interpolation=catmull-rom&t=4'));
    expect(state.keys).toEqual({ kind: 'explicit', keys: WORKED_KEYS });
    expect(state.interpolation).toBe('catmull-rom');
    expect(state.t).toBe(4);
    expect(errors).toEqual([{ param: 'keys', message: 'keys: key 1 ("2:"): the value after ":" is missing' }]);
  });

  it('checks t against the final keys', () => {
    // keys span [0, 1]: t may reach 101, not 200.
    const { state, errors } = parseState(params('keys=0:0,1:1&t=200'));
    expect(state.t).toBe(3);
    expect(errors.map((e) => e.param)).toEqual(['t']);
    expect(errors[0]!.message).toBe('t: 200 is too far after the last key (allowed up to 101, 100 key spans after it)');
  });

  it('starts t at the first key when the default t = 3 does not fit the keys', () => {
    const { state, errors } = parseState(params('keys=1000:0,1000.01:1'));
    expect(errors).toEqual([]);
    expect(state.t).toBe(1000);
  });

  it('lets keys win over values and says so', () => {
    const { state, errors } = parseState(params('keys=0:0,1:1&values=4,5&dt=2'));
    expect(state.keys.kind).toBe('explicit');
    expect(errors.map((e) => e.param)).toEqual(['values', 'dt']);
    expect(errors[0]!.message).toBe('values: ignored, because keys is given (keys wins)');
  });

  it('rejects non-positive dt, keeping the values with dt = 1', () => {
    for (const dt of ['0', '-1']) {
      const { state, errors } = parseState(params(`values=1,2,3&dt=${dt}`));
      expect(state.keys).toEqual({ kind: 'uniform', values: [1, 2, 3], start: 0, dt: 1 });
      expect(errors).toEqual([{ param: 'dt', message: `dt: ${dt} must be greater than 0 (the time from one key to the next)` }]);
    }
  });

  it('rejects uniform times that collide and falls back to the default keys', () => {
    // Near 1e15 the spacing of doubles is 0.125, so t0 + 0.01 rounds back to t0.
    const { state, errors } = parseState(params('values=1,2&t0=1e15&dt=0.01'));
    expect(state.keys).toEqual({ kind: 'explicit', keys: WORKED_KEYS });
    expect(errors.map((e) => e.param)).toEqual(['dt']);
  });

  it('reports each bad parameter separately', () => {
    const { state, errors } = parseState(params('interpolation=cubic&extrapolation=mirror&step=5&views=zoom&tangents=x'));
    expect(state).toEqual(parseState(() => null).state);
    expect(errors.map((e) => e.param)).toEqual(['interpolation', 'extrapolation', 'tangents', 'step', 'views']);
    expect(errors.find((e) => e.param === 'step')!.message).toBe('step: 5 is out of range (expected 1, 2, 3 or 4)');
    for (const e of errors) expect(e.message.startsWith(`${e.param}: `)).toBe(true);
  });

  it('works with getAttribute-style lookups', () => {
    const attributes: Record<string, string> = { keys: '0:0, 1:2', step: '2' };
    const { state, errors } = parseState((name) => attributes[name] ?? null);
    expect(errors).toEqual([]);
    expect(state.step).toBe(2);
  });
});

describe('issue 15 in the URL: the schemes, the cycles and ends', () => {
  const parse = (query: string) => {
    const params = new URLSearchParams(query);
    return parseState((name) => params.get(name));
  };

  it('reads natural, b-spline and the three cycles, and writes them back', () => {
    for (const interpolation of ['natural', 'b-spline'] as const) {
      for (const extrapolation of ['loop', 'ping-pong', 'cycle-offset'] as const) {
        const { state, errors } = parse(`keys=0:0,1:2,3:1&interpolation=${interpolation}&extrapolation=${extrapolation}&t=7`);
        expect(errors).toEqual([]);
        expect([state.interpolation, state.extrapolation, state.t]).toEqual([interpolation, extrapolation, 7]);
        expect(serializeState(state)).toBe(`keys=0:0,1:2,3:1&interpolation=${interpolation}&extrapolation=${extrapolation}&t=7&step=1`);
      }
    }
  });

  it('reads ends for natural and Catmull-Rom, and leaves natural’s default out of the link', () => {
    const notAKnot = parse('keys=0:0,1:2,3:1,4:0&interpolation=natural&ends=not-a-knot');
    expect(notAKnot.errors).toEqual([]);
    expect(notAKnot.state.ends).toBe('not-a-knot');
    expect(serializeState(notAKnot.state)).toContain('&ends=not-a-knot&');
    const natural = parse('keys=0:0,1:2,3:1&interpolation=natural&ends=natural');
    expect(natural.state.ends).toBeUndefined();
    expect(serializeState(natural.state)).not.toContain('ends=');
    const closed = parse('keys=0:0,1:2,2:-1,3:0&interpolation=catmull-rom&ends=closed');
    expect(closed.errors).toEqual([]);
    expect(serializeState(closed.state)).toContain('&ends=closed&');
  });

  it('refuses periodic ends without p_n = p_0 in the math’s words, and keeps the rest', () => {
    const { state, errors } = parse('keys=0:0,1:2,3:1&interpolation=natural&ends=periodic&t=2');
    expect(errors).toEqual([{
      param: 'ends',
      message: "ends: ends 'periodic' needs the last key's value to equal the first's (p_n = p_0): key 2 has p = 1, key 0 has p = 0",
    }]);
    expect([state.interpolation, state.ends, state.t]).toEqual(['natural', undefined, 2]);
  });

  it('refuses an end condition the scheme does not take, and an unknown one', () => {
    expect(parse('interpolation=linear&ends=closed').errors.map((e) => e.message)).toEqual([
      'ends: linear has no end condition to choose (ends applies to natural and catmull-rom), got "closed"',
    ]);
    expect(parse('interpolation=natural&ends=closed').errors.map((e) => e.message)).toEqual([
      "ends: ends for natural must be 'natural' or 'not-a-knot' or 'periodic', got \"closed\"",
    ]);
    expect(parse('ends=open').errors.map((e) => e.message)).toEqual(['ends: "open" is not one of closed, natural, not-a-knot, periodic']);
  });
});
