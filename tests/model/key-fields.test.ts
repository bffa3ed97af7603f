import { describe, expect, it } from 'vitest';
import { applyIntent } from '../../src/model/intent';
import { parseKeys, parseState, serializeState } from '../../src/model/parse';
import { DEFAULT_STATE, keysOf, splineOf, statesEqual, type AppState } from '../../src/model/state';
import { moveKey } from '../../src/model/state-changes';

const params = (query: string) => {
  const search = new URLSearchParams(query);
  return (name: string) => search.get(name);
};
const keysOfText = (text: string) => {
  const r = parseKeys(text);
  if (!r.ok) throw new Error(r.message);
  return r.value;
};
const CR: AppState = { ...DEFAULT_STATE, interpolation: 'catmull-rom' };
const withKeysText = (text: string): AppState => ({ ...CR, keys: { kind: 'explicit', keys: keysOfText(text) } });

describe('a key’s own modes in the keys syntax: t:p~part~part', () => {
  it('reads a segment mode, a tcb, handles and slopes with weights', () => {
    expect(keysOfText('0:0,2:2~constant,5:-4')[1]).toEqual({ t: 2, p: 2, interpolation: 'constant' });
    expect(keysOfText('0:0,2:2~tcb(0.5;0;-0.5),5:-4')[1]).toEqual({ t: 2, p: 2, tcb: [0.5, 0, -0.5] });
    expect(keysOfText('0:0,2:2~broken~in(1)~out(-2@0.25),5:-4')[1]).toEqual({ t: 2, p: 2, handles: 'broken', in: { slope: 1 }, out: { slope: -2, weight: 0.25 } });
  });

  it('makes the spline the modes say: a constant segment 1 holds p1 = 2 at t = 3', () => {
    expect(splineOf(withKeysText('0:0,2:2~constant,5:-4')).lookup(3).p).toBe(2);
  });

  it('round-trips the modes through the address, ; and @ left readable', () => {
    const state = withKeysText('0:0~linear,2:2~aligned~out(1.5@0.4),5:-4~tcb(1;-1;0)');
    const query = serializeState(state);
    expect(query).toContain('keys=0:0~linear,2:2~aligned~out(1.5@0.4),5:-4~tcb(1;-1;0)&');
    const back = parseState(params(query));
    expect(back.errors).toEqual([]);
    expect(statesEqual(back.state, state)).toBe(true);
  });

  it('gives the parser’s errors: an unknown part, a weight outside (0, 1) (time would run backwards), a TCB part missing', () => {
    expect(parseKeys('0:0,2:2~smooth,5:-4')).toEqual({ ok: false, message: 'key 1 ("2:2~smooth"): "smooth" is not a key mode (expected constant, linear, cubic, auto, aligned, broken, tcb(T;C;B), in(slope), out(slope@weight))' });
    expect(parseKeys('0:0,2:2~out(1@1.5),5:-4')).toEqual({
      ok: false,
      message: "key 1: out weight 1.5 must be between 0 and 1 (exclusive): the handle's time would be at or past the next key, and time would run backwards",
    });
    expect(parseKeys('0:0,2:2~in(1@0),5:-4')).toEqual({
      ok: false,
      message: "key 1: in weight 0 must be between 0 and 1 (exclusive): the handle's time would be at or after its own key, and time would run backwards",
    });
    expect(parseKeys('0:0,2:2~tcb(0.5;0),5:-4')).toEqual({ ok: false, message: 'key 1 ("2:2~tcb(0.5;0)"): tcb the bias (part 3 of 3) is missing; expected tension;continuity;bias like 0.5;0;-0.5; each from −1 to 1' });
    const { state, errors } = parseState(params('keys=0:0,2:2~out(1@1.5),5:-4'));
    expect(errors.map((e) => e.param)).toEqual(['keys']);
    expect(state.keys).toEqual(DEFAULT_STATE.keys);
  });

  it('keeps a key’s modes when it is dragged, and counts a mode change as a change', () => {
    const state = withKeysText('0:0,2:2~constant,5:-4');
    expect(keysOf(moveKey(state, 1, 2.5, 1))[1]).toEqual({ t: 2.5, p: 1, interpolation: 'constant' });
    expect(statesEqual(state, withKeysText('0:0,2:2,5:-4'))).toBe(false);
  });
});

describe('the key table’s mode and handle intents', () => {
  // Worked example, Catmull-Rom, lecture tangents: key 1's d = (p2 − p0)/2 = −2 per segment, so its
  // slope is −2/2 = −1 arriving (segment 0, 2 long) and −2/3 leaving (segment 1, 3 long).
  it('broken handles take both slopes as they are: the curve does not change', () => {
    const { state, problem } = applyIntent(CR, { kind: 'key-handles', index: 1, mode: 'broken' });
    expect(problem).toBeNull();
    const key = keysOf(state)[1]!;
    expect(key.handles).toBe('broken');
    expect(key.in!.slope).toBeCloseTo(-1, 14);
    expect(key.out!.slope).toBeCloseTo(-2 / 3, 14);
    // b2 of segment 0 = p1 − m⁻·2/3 = 2 + 2/3 = 8/3, as the lecture's; b1 of segment 1 = 2 − (2/3)·3/3 = 4/3.
    expect(splineOf(state).lookup(1).controls[2]).toBeCloseTo(8 / 3, 12);
    expect(splineOf(state).lookup(3).controls[1]).toBeCloseTo(4 / 3, 12);
  });

  it('aligned handles take the leaving slope on both sides: segment 0’s b2 = 2 + (2/3)·2/3 = 22/9', () => {
    const { state } = applyIntent(CR, { kind: 'key-handles', index: 1, mode: 'aligned' });
    expect(splineOf(state).lookup(1).controls[2]).toBeCloseTo(22 / 9, 12);
    expect(splineOf(state).lookup(3).controls[1]).toBeCloseTo(4 / 3, 12);
    const back = applyIntent(state, { kind: 'key-handles', index: 1, mode: 'auto' }).state;
    expect(keysOf(back)[1]).toEqual({ t: 2, p: 2 });
  });

  it('sets a segment’s mode, and a key’s own tcb, refusing a tcb beside explicit handles with the math’s message', () => {
    const constant = applyIntent(CR, { kind: 'key-interpolation', index: 1, mode: 'constant' }).state;
    expect(splineOf(constant).lookup(3).p).toBe(2);
    expect(keysOf(applyIntent(constant, { kind: 'key-interpolation', index: 1, mode: null }).state)[1]).toEqual({ t: 2, p: 2 });
    const broken = applyIntent(CR, { kind: 'key-handles', index: 1, mode: 'broken' }).state;
    const refused = applyIntent(broken, { kind: 'key-tcb', index: 1, tcb: [0.5, 0, 0] });
    expect(refused.state).toBe(broken);
    expect(refused.problem).toBe("key 1: tcb shapes the rule's tangents, but handles 'broken' give the slopes: drop one");
  });

  it('turns uniform keys into explicit ones to give one a mode', () => {
    const uniform: AppState = { ...CR, keys: { kind: 'uniform', values: [0, 1, 0], start: 0, dt: 1 } };
    const { state } = applyIntent(uniform, { kind: 'key-interpolation', index: 0, mode: 'linear' });
    expect(state.keys).toEqual({ kind: 'explicit', keys: [{ t: 0, p: 0, interpolation: 'linear' }, { t: 1, p: 1 }, { t: 2, p: 0 }] });
  });
});
