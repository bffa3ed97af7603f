import { describe, expect, it } from 'vitest';
import { readState } from '../../src/embed/attributes';
import { applyIntent } from '../../src/model/intent';
import { parseState, serializeState, stateProblems } from '../../src/model/parse';
import { DEFAULT_STATE, sameTangents, splineOf, statesEqual, type AppState } from '../../src/model/state';
import { tangentRule } from '../../src/model/tangents';
import { parseTcb, parseTension } from '../../src/model/tangent-params';

const params = (query: string) => {
  const search = new URLSearchParams(query);
  return (name: string) => search.get(name);
};
const parse = (query: string) => parseState(params(query));
const roundTrip = (state: AppState) => parse(serializeState(state)).state;

const CR: AppState = { ...DEFAULT_STATE, interpolation: 'catmull-rom' };

describe('tangents in the URL: the rule, and tension or tcb beside it', () => {
  it('reads every rule of the menu by name', () => {
    for (const rule of ['uniform', 'time-scaled', 'monotone', 'auto-clamped', 'flat'] as const) {
      const { state, errors } = parse(`interpolation=catmull-rom&tangents=${rule}`);
      expect(errors).toEqual([]);
      expect(state.tangents).toBe(rule);
    }
  });

  it('reads cardinal with its tension and Kochanek-Bartels with tension, continuity, bias in that order', () => {
    expect(parse('tangents=cardinal&tension=0.5').state.tangents).toEqual({ rule: 'cardinal', tension: 0.5 });
    expect(parse('tangents=kochanek-bartels&tcb=0.5,0,-0.5').state.tangents).toEqual({ rule: 'kochanek-bartels', tension: 0.5, continuity: 0, bias: -0.5 });
    // The Unicode minus of typeset notes, and spaces, as everywhere in the parser.
    expect(parse('tangents=kochanek-bartels&tcb=' + encodeURIComponent(' −1 , 1 ,0')).state.tangents).toEqual({ rule: 'kochanek-bartels', tension: -1, continuity: 1, bias: 0 });
  });

  it('takes a missing parameter as 0, the lecture’s rule', () => {
    expect(parse('tangents=cardinal').state.tangents).toEqual({ rule: 'cardinal', tension: 0 });
    expect(parse('tangents=kochanek-bartels').state.tangents).toEqual({ rule: 'kochanek-bartels', tension: 0, continuity: 0, bias: 0 });
  });

  it('round-trips every rule through serializeState, writing only the parameters the rule has', () => {
    const rules = [
      'time-scaled', 'monotone', 'auto-clamped', 'flat',
      tangentRule('cardinal', { tension: -0.3 }),
      tangentRule('kochanek-bartels', { tcb: [0.5, -1, 0.1] }),
    ] as const;
    for (const tangents of rules) {
      const state = { ...CR, tangents };
      expect(statesEqual(roundTrip(state), state)).toBe(true);
      expect(stateProblems(state)).toEqual([]);
    }
    expect(serializeState({ ...CR, tangents: tangentRule('cardinal', { tension: 0.5 }) })).toContain('&tangents=cardinal&tension=0.5&t=');
    expect(serializeState({ ...CR, tangents: tangentRule('kochanek-bartels', { tcb: [0.5, 0, -0.5] }) })).toContain('&tangents=kochanek-bartels&tcb=0.5,0,-0.5&t=');
    expect(serializeState(CR)).not.toMatch(/tension|tcb|tangents/);
  });

  it('builds the spline the rule names: cardinal 0.5 halves the lecture’s offsets', () => {
    // Segment 0 of 0:0, 2:2, 5:−4: the lecture's b2 = p1 − (p2 − p0)/6 = 2 − (−4)/6 = 8/3;
    // with tension c, b2 = p1 − (1 − c)(p2 − p0)/6 = 2 + (1/2)(4/6) = 7/3.
    const spline = splineOf({ ...CR, tangents: parse('tangents=cardinal&tension=0.5').state.tangents });
    expect(spline.lookup(1).controls[2]).toBeCloseTo(7 / 3, 12);
  });
});

describe('bad tangent parameters, in the parser’s error style', () => {
  it('names the allowed range for a tension outside −1 to 1, and keeps the rule at tension 0', () => {
    const { state, errors } = parse('tangents=cardinal&tension=1.5');
    expect(errors).toEqual([{ param: 'tension', message: 'tension: 1.5 is out of range (expected a number from −1 to 1)' }]);
    expect(state.tangents).toEqual({ rule: 'cardinal', tension: 0 });
    expect(parseTension('-1.01')).toEqual({ ok: false, message: '-1.01 is out of range (expected a number from −1 to 1)' });
    expect(parseTension('lots')).toEqual({ ok: false, message: '"lots" is not a number (expected a decimal like 2.5 or -4); expected a number from −1 to 1' });
    expect(parseTension('−1')).toEqual({ ok: true, value: -1 });
  });

  it('says which part of a TCB is missing', () => {
    expect(parseTcb('0.5,0')).toEqual({ ok: false, message: 'the bias (part 3 of 3) is missing; expected tension,continuity,bias like 0.5,0,-0.5, each from −1 to 1' });
    expect(parseTcb('0.5,,0')).toEqual({ ok: false, message: 'the continuity (part 2 of 3) is missing; expected tension,continuity,bias like 0.5,0,-0.5, each from −1 to 1' });
    expect(parseTcb('1,2,3,4')).toEqual({ ok: false, message: '4 parts given; expected tension,continuity,bias like 0.5,0,-0.5, each from −1 to 1' });
    expect(parseTcb('0,0,2')).toEqual({ ok: false, message: 'bias: 2 is out of range (expected a number from −1 to 1)' });
    const { errors } = parse('tangents=kochanek-bartels&tcb=0.5,0');
    expect(errors.map((e) => e.message)).toEqual(['tcb: the bias (part 3 of 3) is missing; expected tension,continuity,bias like 0.5,0,-0.5, each from −1 to 1']);
  });

  it('lists the rules for an unknown one', () => {
    const { state, errors } = parse('tangents=bezier');
    expect(errors).toEqual([{ param: 'tangents', message: 'tangents: "bezier" is not one of uniform, time-scaled, cardinal, kochanek-bartels, monotone, auto-clamped, flat' }]);
    expect(state.tangents).toBe('uniform');
  });

  it('reports a parameter the rule does not take as ignored, and keeps the rule', () => {
    const { state, errors } = parse('tangents=monotone&tension=0.5&tcb=0,0,0');
    expect(state.tangents).toBe('monotone');
    expect(errors.map((e) => e.message)).toEqual([
      'tension: ignored, because tangents is monotone, not cardinal (tangents=cardinal&tension=…)',
      'tcb: ignored, because tangents is monotone, not kochanek-bartels (tangents=kochanek-bartels&tcb=…)',
    ]);
  });

  it('keeps the last good rule on an element whose new tension or tcb is bad', () => {
    const last: AppState = { ...CR, tangents: tangentRule('cardinal', { tension: 0.3 }) };
    const get = (attrs: Record<string, string>) => (name: string) => attrs[name] ?? null;
    const bad = readState(get({ keys: '0:0,2:2,5:-4', interpolation: 'catmull-rom', tangents: 'cardinal', tension: '7' }), last);
    expect(bad.state.tangents).toEqual({ rule: 'cardinal', tension: 0.3 });
    expect(bad.errors.map((e) => e.param)).toEqual(['tension']);
    const tcb = readState(get({ keys: '0:0,2:2,5:-4', interpolation: 'catmull-rom', tangents: 'kochanek-bartels', tcb: '1' }), last);
    expect(tcb.state.tangents).toEqual({ rule: 'cardinal', tension: 0.3 });
    // A rule without a tension and an ignored one: the rule asked for applies.
    const ignored = readState(get({ keys: '0:0,2:2,5:-4', interpolation: 'catmull-rom', tangents: 'flat', tension: '7' }), last);
    expect(ignored.state.tangents).toBe('flat');
  });

  it('finds a state holding a tension out of range', () => {
    expect(stateProblems({ ...CR, tangents: { rule: 'cardinal', tension: 2 } })).toEqual(['tangents: a tension, continuity or bias outside −1 to 1']);
  });
});

describe('the tangents intent and state equality', () => {
  it('compares rules by value, so the same tension is no new undo entry', () => {
    expect(sameTangents({ rule: 'cardinal', tension: 0.5 }, { rule: 'cardinal', tension: 0.5 })).toBe(true);
    expect(sameTangents({ rule: 'cardinal', tension: 0.5 }, { rule: 'cardinal', tension: 0.4 })).toBe(false);
    expect(sameTangents({ rule: 'cardinal', tension: 0 }, { rule: 'kochanek-bartels', tension: 0, continuity: 0, bias: 0 })).toBe(false);
    expect(sameTangents({ rule: 'kochanek-bartels', tension: 0, continuity: 0, bias: 1 }, { rule: 'kochanek-bartels', tension: 0, continuity: 0, bias: 0 })).toBe(false);
    expect(sameTangents('flat', 'flat')).toBe(true);
    expect(sameTangents('flat', { rule: 'cardinal', tension: 1 })).toBe(false);
  });

  it('keeps a rule’s parameters when the menu switches between cardinal and Kochanek-Bartels', () => {
    const kb = tangentRule('kochanek-bartels', { tcb: [0.5, 0.2, -0.1] });
    expect(tangentRule('cardinal', {}, kb)).toEqual({ rule: 'cardinal', tension: 0.5 });
    expect(tangentRule('kochanek-bartels', {}, tangentRule('cardinal', { tension: -0.4 }))).toEqual({ rule: 'kochanek-bartels', tension: -0.4, continuity: 0, bias: 0 });
    expect(tangentRule('kochanek-bartels', {}, 'monotone')).toEqual({ rule: 'kochanek-bartels', tension: 0, continuity: 0, bias: 0 });
    expect(applyIntent(CR, { kind: 'tangents', value: kb }).state.tangents).toBe(kb);
  });
});
