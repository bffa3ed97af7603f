import { describe, expect, it } from 'vitest';
import { applyIntent, place, type Intent } from '../../src/model/intent';
import { DEFAULT_STATE, keysOf, splineOf, type AppState } from '../../src/model/state';
import { addKey, editKey, removeKey } from '../../src/model/state-changes';

/** The lecture's worked example: linear through <0,0>, <2,2>, <5,−4>, t = 3. */
const WORKED = DEFAULT_STATE;
const uniform = (values: number[]): AppState => ({ ...WORKED, keys: { kind: 'uniform', values, start: 0, dt: 1 } });
const pairs = (s: AppState) => keysOf(s).map((k) => [k.t, k.p]);
const apply = (intent: Intent, state = WORKED) => applyIntent(state, intent);

describe('place', () => {
  it('puts a number on the 0.1 grid, at 6 significant digits, or leaves it', () => {
    expect(place(3.04, 'grid')).toBe(3);
    expect(place(0.1 + 0.2, 'grid')).toBe(0.3);
    expect(place(3.0412345678, 'free')).toBe(3.04123);
    expect(place(3.0412345678, 'exact')).toBe(3.0412345678);
  });
});

describe('applyIntent: t', () => {
  it('set-t lands t on the grid, free or exact, within 100 key spans', () => {
    expect(apply({ kind: 'set-t', t: 3.04, place: 'grid' }).state.t).toBe(3);
    expect(apply({ kind: 'set-t', t: 3.0412345678, place: 'free' }).state.t).toBe(3.04123);
    expect(apply({ kind: 'set-t', t: 3.0412345678, place: 'exact' }).state.t).toBe(3.0412345678);
    // the keys span 5, so t stops at 5 + 100·5 = 505
    expect(apply({ kind: 'set-t', t: 1000, place: 'exact' })).toEqual({ state: { ...WORKED, t: 505 }, problem: null });
  });

  it('type-t "3" sets t = 3; "−1" (the typeset minus) t = −1', () => {
    expect(apply({ kind: 'type-t', text: '3' }, { ...WORKED, t: 1 })).toEqual({ state: WORKED, problem: null });
    expect(apply({ kind: 'type-t', text: '\u22121' }).state.t).toBe(-1);
  });

  it('type-t refuses text that is not a number, or a t too far away, naming t, and keeps the state', () => {
    const bad = apply({ kind: 'type-t', text: 'x' });
    expect(bad.state).toBe(WORKED);
    expect(bad.problem).toBe('t: "x" is not a number (expected a decimal like 2.5 or -4)');
    const far = apply({ kind: 'type-t', text: '1e9' });
    expect(far.state).toBe(WORKED);
    expect(far.problem).toBe('t: 1000000000 is too far after the last key (allowed up to 505, 100 key spans after it)');
  });

  it('nudge-t moves t = 3 by 0.1 to 3.1 and by −1 to 2, on the grid', () => {
    expect(apply({ kind: 'nudge-t', by: 0.1 }).state.t).toBe(3.1);
    expect(apply({ kind: 'nudge-t', by: -1 }).state.t).toBe(2);
    expect(apply({ kind: 'nudge-t', by: 0.1 }, { ...WORKED, t: 0.2 }).state.t).toBe(0.3);
  });
});

describe('applyIntent: keys', () => {
  it('move-key puts key 1 at <3.04, 1.96> on the grid as <3, 2>, free as <3.04, 1.96>', () => {
    expect(pairs(apply({ kind: 'move-key', index: 1, t: 3.04, p: 1.96, place: 'grid' }).state)[1]).toEqual([3, 2]);
    expect(pairs(apply({ kind: 'move-key', index: 1, t: 3.0412345, p: 1.96, place: 'free' }).state)[1]).toEqual([3.04123, 1.96]);
  });

  it('move-key keeps key 1 0.01 inside its neighbours: t = 10 lands at 4.99', () => {
    expect(pairs(apply({ kind: 'move-key', index: 1, t: 10, p: 2, place: 'grid' }).state)[1]).toEqual([4.99, 2]);
  });

  it('nudge-key moves key 1 up by 0.1 to p = 2.1, left by 0.1 to t = 1.9', () => {
    expect(pairs(apply({ kind: 'nudge-key', index: 1, dt: 0, dp: 0.1 }).state)).toEqual([[0, 0], [2, 2.1], [5, -4]]);
    expect(pairs(apply({ kind: 'nudge-key', index: 1, dt: -0.1, dp: 0 }).state)[1]).toEqual([1.9, 2]);
  });

  it('nudge-key changes only the value of a uniform key, and ignores a key that is not there', () => {
    expect(apply({ kind: 'nudge-key', index: 1, dt: 1, dp: 1 }, uniform([1, 3, 2])).state.keys).toEqual({ kind: 'uniform', values: [1, 4, 2], start: 0, dt: 1 });
    expect(apply({ kind: 'nudge-key', index: 3, dt: 0, dp: 1 }).state).toBe(WORKED);
    expect(apply({ kind: 'nudge-key', index: -1, dt: 0, dp: 1 }).state).toBe(WORKED);
  });

  it('add-key adds <3.5, −1>, the midpoint of segment 1 where t = 3 is, as addKey does', () => {
    const added = apply({ kind: 'add-key' });
    expect(pairs(added.state)).toEqual([[0, 0], [2, 2], [3.5, -1], [5, -4]]);
    expect(added.state).toEqual(addKey(WORKED));
  });

  it('remove-key 1 leaves <0,0>, <5,−4>, as removeKey does', () => {
    const removed = apply({ kind: 'remove-key', index: 1 });
    expect(pairs(removed.state)).toEqual([[0, 0], [5, -4]]);
    expect(removed.state).toEqual(removeKey(WORKED, 1));
  });

  it('edit-key "9" as key 1’s time is refused with editKey’s message, and the state stays', () => {
    const r = apply({ kind: 'edit-key', index: 1, field: 't', text: '9' });
    expect(r.state).toBe(WORKED);
    expect(r.problem).toBe('key 2: time 5 is not after key 1 (time 9)');
    expect(r.problem).toBe(editKey(WORKED, 1, 't', '9').error);
  });

  it('edit-key "2.5" as key 1’s value sets p₁ = 2.5', () => {
    const r = apply({ kind: 'edit-key', index: 1, field: 'p', text: '2.5' });
    expect(r.problem).toBeNull();
    expect(pairs(r.state)[1]).toEqual([2, 2.5]);
  });
});

describe('applyIntent: steps, options, views, slope', () => {
  it('steps go 1 → 2, stop at 1 going back, and go to 4', () => {
    expect(apply({ kind: 'step', by: 1 }).state.step).toBe(2);
    expect(apply({ kind: 'step', by: -1 }).state.step).toBe(1);
    expect(apply({ kind: 'goto-step', step: 4 }).state.step).toBe(4);
  });

  it('sets interpolation, the rule outside the keys and the tangents', () => {
    expect(apply({ kind: 'interpolation', value: 'catmull-rom' }).state.interpolation).toBe('catmull-rom');
    expect(apply({ kind: 'extrapolation', value: 'extrapolate' }).state.extrapolation).toBe('extrapolate');
    expect(apply({ kind: 'tangents', value: 'time-scaled' }).state.tangents).toBe('time-scaled');
  });

  it('toggles a view on and off', () => {
    const on = apply({ kind: 'toggle-view', view: 'derivative' }).state;
    expect(on.views).toEqual(['derivative']);
    expect(apply({ kind: 'toggle-view', view: 'derivative' }, on).state.views).toEqual([]);
  });

  it('chooses the slope view’s key 2 and line 3; key 1 with all 7 lines is the default, stored as absent', () => {
    const chosen = apply({ kind: 'slope', key: 2, line: 3 }).state;
    expect(chosen.slope).toEqual({ key: 2, line: 3 });
    expect(apply({ kind: 'slope', key: 1, line: 7 }, chosen).state.slope).toBeUndefined();
  });

  it('never mutates the state it is given', () => {
    const before = JSON.stringify(WORKED);
    apply({ kind: 'add-key' });
    apply({ kind: 'nudge-key', index: 1, dt: 0.1, dp: 0.1 });
    apply({ kind: 'edit-key', index: 0, field: 'p', text: '7' });
    expect(JSON.stringify(WORKED)).toBe(before);
  });
});

describe('applyIntent: ends (issue 15)', () => {
  const natural: AppState = { ...WORKED, keys: { kind: 'explicit', keys: [{ t: 0, p: 1 }, { t: 1, p: 3 }, { t: 2, p: 1 }] }, interpolation: 'natural' };

  it('sets periodic ends where p_n = p_0, and refuses them otherwise with the math’s message', () => {
    expect(apply({ kind: 'ends', value: 'periodic' }, natural)).toEqual({ state: { ...natural, ends: 'periodic' }, problem: null });
    expect(apply({ kind: 'ends', value: 'periodic' }, { ...natural, keys: WORKED.keys })).toEqual({
      state: { ...natural, keys: WORKED.keys },
      problem: "ends: ends 'periodic' needs the last key's value to equal the first's (p_n = p_0): key 2 has p = -4, key 0 has p = 0",
    });
  });

  it('moves the other end key’s value with a dragged end key, so the loop stays joined', () => {
    const periodic: AppState = { ...natural, ends: 'periodic' };
    const moved = apply({ kind: 'move-key', index: 2, t: 2, p: 1.5, place: 'grid' }, periodic).state;
    expect(pairs(moved)).toEqual([[0, 1.5], [1, 3], [2, 1.5]]);
    // An inner key moves alone; without joined ends an end key moves alone too.
    expect(pairs(apply({ kind: 'move-key', index: 1, t: 1, p: 0, place: 'grid' }, periodic).state)).toEqual([[0, 1], [1, 0], [2, 1]]);
    expect(pairs(apply({ kind: 'move-key', index: 0, t: 0, p: 2, place: 'grid' }, natural).state)).toEqual([[0, 2], [1, 3], [2, 1]]);
  });

  it('drops an end condition the new scheme does not take', () => {
    const closed: AppState = { ...natural, interpolation: 'catmull-rom', ends: 'closed' };
    expect(apply({ kind: 'interpolation', value: 'linear' }, closed).state.ends).toBeUndefined();
    expect(apply({ kind: 'interpolation', value: 'natural' }, { ...natural, ends: 'periodic' }).state.ends).toBe('periodic');
    expect(apply({ kind: 'interpolation', value: 'natural' }, closed).state.ends).toBeUndefined();
  });
});

describe('applyIntent: options that must go together (issues 14 and 15 side by side)', () => {
  const monotone: AppState = { ...WORKED, interpolation: 'catmull-rom', tangents: 'monotone' };

  it('natural keeps the tangent rule for Catmull-Rom, and is built without it', () => {
    const natural = apply({ kind: 'interpolation', value: 'natural' }, monotone);
    expect(natural.problem).toBeNull();
    expect(natural.state.tangents).toBe('monotone');
    // The natural spline through ⟨0,0⟩ ⟨2,2⟩ ⟨5,−4⟩: slopes 8/5, −1/5, −29/10 from the system
    // [[2,1,0],[3,10,2],[0,1,2]]·m = [3,−3,−6]; on [2, 5] at u = 1/3 the Bezier of
    // 2, 2 − 1/5, −4 + 29/10, −4 is (8·2 + 12·9/5 + 6·(−11/10) − 4)/27 = 1.
    expect(splineOf(natural.state).evaluate(3)).toBeCloseTo(1, 12);
    // Back to Catmull-Rom: monotone again. Secants 1 and −2, so key 1 (an extremum) is flat and the
    // end slopes are (3·1 − 0)/2 and (3·(−2) − 0)/2: b = 2, 2, −4 + 3, −4 → p(3) = (16 + 24 − 6 − 4)/27 = 10/9.
    const back = apply({ kind: 'interpolation', value: 'catmull-rom' }, natural.state);
    expect(splineOf(back.state).evaluate(3)).toBeCloseTo(10 / 9, 12);
  });

  it('a key’s own mode stays on the key under natural, which is built from t and p alone', () => {
    const held: AppState = { ...WORKED, keys: { kind: 'explicit', keys: [{ t: 0, p: 0 }, { t: 2, p: 2, interpolation: 'constant' }, { t: 5, p: -4 }] } };
    expect(splineOf(held).evaluate(3)).toBe(2);
    const natural = apply({ kind: 'interpolation', value: 'natural' }, held);
    expect(natural.problem).toBeNull();
    expect(keysOf(natural.state)[1]!.interpolation).toBe('constant');
    expect(splineOf(natural.state).evaluate(3)).toBeCloseTo(1, 12);
  });

  it('refuses a rule that closed ends cannot wrap, in the math’s words, and keeps the state', () => {
    const closed: AppState = { ...WORKED, keys: { kind: 'explicit', keys: [{ t: 0, p: 1 }, { t: 1, p: 3 }, { t: 2, p: 1 }] }, interpolation: 'catmull-rom', ends: 'closed' };
    const refused = apply({ kind: 'tangents', value: 'flat' }, closed);
    expect(refused.state).toBe(closed);
    expect(refused.problem).toMatch(/tangents 'flat' with ends 'closed'/);
    expect(apply({ kind: 'tangents', value: 'time-scaled' }, closed)).toEqual({ state: { ...closed, tangents: 'time-scaled' }, problem: null });
  });
});
