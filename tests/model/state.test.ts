import { describe, it, expect } from 'vitest';
import { createSpline } from '../../src/spline';
import { DEFAULT_STATE, keysOf, setStep, setT, snap, splineInput, statesEqual, type AppState } from '../../src/model/state';
import { nextStep, prevStep, setExtrapolation, setInterpolation, setViews, toggleView } from '../../src/model/state-changes';
import { addKey, editKey, moveKey, removeKey, toExplicit } from '../../src/model/state-changes';

const uniform = (values: number[], t0 = 0, dt = 1): AppState => ({ ...DEFAULT_STATE, keys: { kind: 'uniform', values, start: t0, dt } });
const pairs = (s: AppState) => keysOf(s).map((k) => [k.t, k.p]);

describe('DEFAULT_STATE', () => {
  it('is the worked example, whose value at t = 3 is 0', () => {
    expect(pairs(DEFAULT_STATE)).toEqual([[0, 0], [2, 2], [5, -4]]);
    expect(DEFAULT_STATE.t).toBe(3);
    const { keys, options } = splineInput(DEFAULT_STATE);
    expect(options).toEqual({ interpolation: 'linear', extrapolation: 'clamp', tangents: 'uniform' });
    // p = 2·(1 − 1/3) + (−4)·(1/3) = 0
    expect(createSpline(keys, options).evaluate(3)).toBeCloseTo(0, 12);
  });
});

describe('keysOf and splineInput', () => {
  it('materialise uniform keys at t0 + i·dt', () => {
    const s = uniform([1, 3, 2], 10, 0.5);
    expect(pairs(s)).toEqual([[10, 1], [10.5, 3], [11, 2]]);
    expect(splineInput(s).keys).toEqual({ values: [1, 3, 2], start: 10, dt: 0.5 });
  });
});

describe('setT and steps', () => {
  it('clamps t to 100 key spans beyond the keys', () => {
    expect(setT(DEFAULT_STATE, 4.5).t).toBe(4.5);
    expect(setT(DEFAULT_STATE, 1000).t).toBe(505);
    expect(setT(DEFAULT_STATE, -1e9).t).toBe(-500);
    expect(setT(DEFAULT_STATE, NaN)).toBe(DEFAULT_STATE);
  });
  it('clamps, rounds and stops the step at 1 and 4', () => {
    expect(setStep(DEFAULT_STATE, 9).step).toBe(4);
    expect(setStep(DEFAULT_STATE, -2).step).toBe(1);
    expect(setStep(DEFAULT_STATE, 2.4).step).toBe(2);
    expect(nextStep(DEFAULT_STATE).step).toBe(2);
    expect(prevStep(DEFAULT_STATE).step).toBe(1);
    expect(nextStep(setStep(DEFAULT_STATE, 4)).step).toBe(4);
  });
  it('never mutates', () => {
    const before = JSON.stringify(DEFAULT_STATE);
    setInterpolation(DEFAULT_STATE, 'catmull-rom');
    setExtrapolation(DEFAULT_STATE, 'extrapolate');
    moveKey(DEFAULT_STATE, 1, 3, 3);
    addKey(DEFAULT_STATE);
    removeKey(DEFAULT_STATE, 0);
    expect(JSON.stringify(DEFAULT_STATE)).toBe(before);
    expect(setInterpolation(DEFAULT_STATE, 'catmull-rom').interpolation).toBe('catmull-rom');
  });
});

describe('views', () => {
  it('keep display order', () => {
    expect(setViews(DEFAULT_STATE, ['arm', 'derivative', 'nonsense']).views).toEqual(['derivative', 'arm']);
    const on = toggleView(toggleView(DEFAULT_STATE, 'arm'), 'slope');
    expect(on.views).toEqual(['slope', 'arm']);
    expect(toggleView(on, 'arm').views).toEqual(['slope']);
  });
});

describe('moveKey', () => {
  it('moves a key freely between its neighbours', () => {
    expect(pairs(moveKey(DEFAULT_STATE, 1, 3, 1))).toEqual([[0, 0], [3, 1], [5, -4]]);
  });
  it('clamps the time to 0.01 inside the neighbours', () => {
    expect(pairs(moveKey(DEFAULT_STATE, 1, 10, 2))[1]).toEqual([4.99, 2]);
    expect(pairs(moveKey(DEFAULT_STATE, 1, -5, 2))[1]).toEqual([0.01, 2]);
    expect(pairs(moveKey(DEFAULT_STATE, 0, -3, 1))[0]).toEqual([-3, 1]);
    expect(pairs(moveKey(DEFAULT_STATE, 2, 9, 0))[2]).toEqual([9, 0]);
  });
  it('does not pull a key that is already closer than the gap any closer', () => {
    const close: AppState = { ...DEFAULT_STATE, keys: { kind: 'explicit', keys: [{ t: 0, p: 0 }, { t: 0.004, p: 1 }] } };
    expect(pairs(moveKey(close, 1, -1, 1))[1]).toEqual([0.004, 1]);
  });
  it('changes only the value of a uniform key', () => {
    const s = moveKey(uniform([1, 3, 2]), 1, 7, 5);
    expect(s.keys).toEqual({ kind: 'uniform', values: [1, 5, 2], start: 0, dt: 1 });
  });
  it('ignores bad indices and non-finite values', () => {
    expect(moveKey(DEFAULT_STATE, 3, 1, 1)).toBe(DEFAULT_STATE);
    expect(moveKey(DEFAULT_STATE, -1, 1, 1)).toBe(DEFAULT_STATE);
    expect(moveKey(DEFAULT_STATE, 1, 1, NaN)).toBe(DEFAULT_STATE);
  });
  it('pulls t back into range when the keys shrink', () => {
    // keys [0, 0.02] allow t up to 0.02 + 100·0.02 = 2.02 (up to float rounding)
    const two: AppState = { ...DEFAULT_STATE, keys: { kind: 'explicit', keys: [{ t: 0, p: 0 }, { t: 1, p: 1 }] }, t: 50 };
    const s = moveKey(two, 1, 0.02, 1);
    expect(s.t).toBeCloseTo(2.02, 12);
  });
});

describe('addKey', () => {
  it('adds the midpoint of the segment containing t, on the curve', () => {
    // t = 3 is in [2, 5]; midpoint 3.5; p = 2 + (−4 − 2)·(1.5/3) = −1
    expect(pairs(addKey(DEFAULT_STATE))).toEqual([[0, 0], [2, 2], [3.5, -1], [5, -4]]);
    expect(pairs(addKey(setT(DEFAULT_STATE, 0)))).toEqual([[0, 0], [1, 1], [2, 2], [5, -4]]);
  });
  it('adds one interval beyond the end t is past, with the clamped or extrapolated value', () => {
    expect(pairs(addKey(setT(DEFAULT_STATE, 6)))[3]).toEqual([8, -4]);
    // slope (−4 − 2)/3 = −2, so p(8) = −4 − 2·3 = −10
    const ex = setExtrapolation(setT(DEFAULT_STATE, 5), 'extrapolate');
    expect(pairs(addKey(ex))[3]).toEqual([8, -10]);
    // slope (2 − 0)/2 = 1 at the start, so p(−2) = −2
    expect(pairs(addKey(setExtrapolation(setT(DEFAULT_STATE, -1), 'extrapolate')))[0]).toEqual([-2, -2]);
  });
  it('appends to uniform keys, keeping their spacing', () => {
    expect(addKey(uniform([1, 3, 2, 4, 3])).keys).toEqual({ kind: 'uniform', values: [1, 3, 2, 4, 3, 3], start: 0, dt: 1 });
  });
  it('writes the value to 12 significant digits', () => {
    // linear [0,0]–[3,2], midpoint 1.5 → p = 1 exactly; [0,0]-[3,1] → 0.5; [0,0]-[1,2/3] → 1/3 → 0.333333333333
    const s: AppState = { ...DEFAULT_STATE, keys: { kind: 'explicit', keys: [{ t: 0, p: 0 }, { t: 1, p: 2 / 3 }] }, t: 0.5 };
    expect(pairs(addKey(s))[1]).toEqual([0.5, 0.333333333333]);
  });
});

describe('removeKey', () => {
  it('removes key i down to one key', () => {
    const one = removeKey(removeKey(DEFAULT_STATE, 1), 0);
    expect(pairs(removeKey(DEFAULT_STATE, 1))).toEqual([[0, 0], [5, -4]]);
    expect(pairs(one)).toEqual([[5, -4]]);
    expect(removeKey(one, 0)).toBe(one);
    expect(removeKey(DEFAULT_STATE, 7)).toBe(DEFAULT_STATE);
  });
  it('keeps the other uniform keys in place when key 0 goes', () => {
    expect(removeKey(uniform([1, 3, 2], 0, 2), 0).keys).toEqual({ kind: 'uniform', values: [3, 2], start: 2, dt: 2 });
    expect(removeKey(uniform([1, 3, 2], 0, 2), 1).keys).toEqual({ kind: 'uniform', values: [1, 2], start: 0, dt: 2 });
  });
});

describe('editKey and toExplicit', () => {
  it('sets a time or value from text', () => {
    expect(pairs(editKey(DEFAULT_STATE, 0, 't', '−1.5e0').state)[0]).toEqual([-1.5, 0]);
    expect(editKey(DEFAULT_STATE, 0, 't', '−1.5e0').error).toBeNull();
    expect(pairs(editKey(DEFAULT_STATE, 2, 'p', '7').state)[2]).toEqual([5, 7]);
  });
  it('reports a time out of order or a bad number without changing the state', () => {
    const r = editKey(DEFAULT_STATE, 1, 't', '6');
    expect(r.state).toBe(DEFAULT_STATE);
    expect(r.error).toBe('key 2: time 5 is not after key 1 (time 6)');
    expect(editKey(DEFAULT_STATE, 0, 'p', 'x').error).toBe('key 0: value "x" is not a number (expected a decimal like 2.5 or -4)');
    expect(editKey(uniform([1, 2]), 0, 't', '3').error).toContain('follow from t0 and dt');
  });
  it('toExplicit gives uniform keys their times', () => {
    expect(toExplicit(uniform([1, 3], 2, 0.5)).keys).toEqual({ kind: 'explicit', keys: [{ t: 2, p: 1 }, { t: 2.5, p: 3 }] });
  });
});

describe('snap', () => {
  it('returns the nearest multiple without float noise', () => {
    expect(snap(0.1 + 0.2)).toBe(0.3);
    expect(snap(0.26)).toBe(0.3);
    expect(snap(-1.04)).toBe(-1);
    expect(snap(2.449, 0.25)).toBe(2.5);
    // 3 · 0.3 is 0.8999999999999999 in doubles
    expect(snap(0.95, 0.3)).toBe(0.9);
    expect(snap(123.456, 1e-2)).toBe(123.46);
    expect(snap(7, 5)).toBe(5);
    expect(Object.is(snap(-0.04), 0)).toBe(true);
  });
});

describe('statesEqual', () => {
  it('compares structure, with 0 equal to -0', () => {
    expect(statesEqual(DEFAULT_STATE, { ...DEFAULT_STATE, views: [] })).toBe(true);
    expect(statesEqual(DEFAULT_STATE, { ...DEFAULT_STATE, t: -0 + 3 })).toBe(true);
    expect(statesEqual(setT(DEFAULT_STATE, 0), setT(DEFAULT_STATE, -0))).toBe(true);
    expect(statesEqual(DEFAULT_STATE, moveKey(DEFAULT_STATE, 0, 0, 1))).toBe(false);
    expect(statesEqual(uniform([0, 2]), { ...DEFAULT_STATE, keys: { kind: 'explicit', keys: [{ t: 0, p: 0 }, { t: 1, p: 2 }] } })).toBe(false);
  });
});
