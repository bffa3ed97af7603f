import { describe, expect, it } from 'vitest';
import { buildScene } from '../../src/model/scene';
import { DEFAULT_STATE, keysOf, setT, withKeys, type AppState } from '../../src/model/state';
import { setInterpolation, setTangents } from '../../src/model/state-changes';
import { moveKey } from '../../src/model/state-changes';

/** The lecture's worked example: keys <0,0>, <2,2>, <5,−4>, linear, t = 3. */
const WORKED = DEFAULT_STATE;
const explicit = (state: AppState, pairs: [number, number][]): AppState =>
  withKeys(state, { kind: 'explicit', keys: pairs.map(([t, p]) => ({ t, p })) });
const pairs = (keys: readonly { t: number; p: number }[]) => keys.map((k) => [k.t, k.p]);

describe("the scene of the lecture's worked example", () => {
  const scene = buildScene(WORKED);

  it('looks up t = 3 in segment 1 ([2, 5]) at u = 1/3, where p = 0', () => {
    expect(scene.lookup.segment).toBe(1);
    expect([scene.lookup.t0, scene.lookup.t1]).toEqual([2, 5]);
    expect(scene.lookup.u).toBeCloseTo(1 / 3, 15);
    expect(scene.lookup.p).toBe(0);
    expect(scene.exact?.u.toString()).toBe('1/3');
    expect(scene.exact?.p.toString()).toBe('0');
  });

  it('compares with the lecture Catmull-Rom: segment 1 has controls 2, 4/3, −3, −4', () => {
    // Segment 1 runs from key 1 to key 2; the rule is
    //   b0 = p1 = 2,  b1 = p1 + (p2 − p0)/6 = 2 + (−4 − 0)/6 = 4/3,
    //   b2 = p2 − (p3 − p1)/6, and p3 is missing: the end key p2 = −4 stands in,
    //      so b2 = −4 − (−4 − 2)/6 = −4 + 1 = −3,  b3 = p2 = −4.
    const lecture = scene.compare.lecture;
    expect(lecture.options).toEqual({ interpolation: 'catmull-rom', extrapolation: 'clamp', tangents: 'uniform' });
    const [b0, b1, b2, b3] = lecture.controls(1);
    expect(b0).toBe(2);
    expect(b1).toBeCloseTo(4 / 3, 15);
    expect(b2).toBe(-3);
    expect(b3).toBe(-4);
  });

  it('gives the figure its own spline as compare.linear when the figure is linear', () => {
    expect(scene.compare.linear).toBe(scene.spline);
  });

  it('gives the figure its own spline as compare.catmullRom and compare.lecture when the figure is the lecture Catmull-Rom', () => {
    const cubic = buildScene(setInterpolation(WORKED, 'catmull-rom'));
    expect(cubic.compare.catmullRom).toBe(cubic.spline);
    expect(cubic.compare.lecture).toBe(cubic.spline);
    expect(cubic.compare.linear).not.toBe(cubic.spline);
  });

  it('keeps the figure’s tangents in compare.catmullRom but the uniform ones in compare.lecture', () => {
    const timeScaled = buildScene(setTangents(setInterpolation(WORKED, 'catmull-rom'), 'time-scaled'));
    expect(timeScaled.compare.catmullRom).toBe(timeScaled.spline);
    expect(timeScaled.compare.lecture.options.tangents).toBe('uniform');
    expect(timeScaled.compare.lecture.controls(1)[1]).toBeCloseTo(4 / 3, 15);
  });

  it('builds each comparison once: a second read gives the same object', () => {
    const again = buildScene(WORKED);
    expect(again.compare.catmullRom).toBe(again.compare.catmullRom);
    expect(again.compare.lecture).toBe(again.compare.lecture);
  });
});

describe('the scene after a change', () => {
  const scene = buildScene(WORKED);

  it('reuses the spline object when only t changes, and reports no moved keys', () => {
    const next = buildScene(setT(WORKED, 4), scene);
    expect(next.spline).toBe(scene.spline);
    expect(next.moved).toBeNull();
    // t = 4 in [2, 5]: u = 2/3, p = 2 + (−4 − 2)·2/3 = −2.
    expect(next.exact?.u.toString()).toBe('2/3');
    expect(next.lookup.p).toBe(-2);
  });

  it('reports moved = [1] for a nudge of key 1, and draws the nudged key', () => {
    const next = buildScene(moveKey(WORKED, 1, 2, 2.5), scene);
    expect(next.moved).toEqual([1]);
    expect(pairs(next.spline.keys)).toEqual([[0, 0], [2, 2.5], [5, -4]]);
  });

  it('keeps the previous spline when the math rejects the keys', () => {
    // Key 2's time 2 is not after key 1's.
    const bad = explicit(WORKED, [[0, 0], [2, 2], [2, -4]]);
    const next = buildScene(bad, scene);
    expect(next.spline).toBe(scene.spline);
    expect(next.moved).toBeNull();
    expect(() => buildScene(bad)).toThrow(/key 2/);
  });

  it('after rejected keys, builds the next good keys as they are, not from the rejected ones', () => {
    // Keys 1 and 2 move together onto t = 1 (rejected); then key 2 alone moves on to t = 6.
    const bad = explicit(WORKED, [[0, 0], [1, 2], [1, -4]]);
    const good = explicit(WORKED, [[0, 0], [1, 2], [6, -4]]);
    const next = buildScene(good, buildScene(bad, scene));
    expect(pairs(next.spline.keys)).toEqual(pairs(keysOf(good)));
  });
});
