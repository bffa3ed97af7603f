import { describe, expect, it } from 'vitest';
import { handlesText } from '../../src/model/handle-intents';
import { applyIntent } from '../../src/model/intent';
import { handleAtPoint, keyHandleState, setHandleSlope, toggleBroken } from '../../src/model/key-edits';
import { parseState } from '../../src/model/parse';
import { keyAt, splineOf, type AppState } from '../../src/model/state';

/*
 * The lecture's worked example 0:0, 2:2, 5:−4 under Catmull-Rom. Key 1's rule tangent is
 * d = (p₂ − p₀)/2 = −2 per unit of u: a slope of −2/2 = −1 in segment 0 (h = 2) and −2/3 in
 * segment 1 (h = 3). So b1 of segment 1 is 2 − 2/3 = 4/3 and b2 of segment 0 is 2 + 2/3 = 8/3.
 */
const WORKED: AppState = parseState((name) => ({ keys: '0:0,2:2,5:-4', interpolation: 'catmull-rom', t: '3' } as Record<string, string>)[name] ?? null).state;
const controls = (state: AppState, segment: number) => splineOf(state).controls(segment);
const edited = (r: { state: AppState; problem: string | null }) => {
  expect(r.problem).toBeNull();
  return r.state;
};

describe('a key’s handles as the spline reads them', () => {
  it('an auto key reports the rule’s slopes per side and the default weight', () => {
    const h = keyHandleState(WORKED, 1);
    expect(h.mode).toBe('auto');
    expect(h.in.slope).toBeCloseTo(-1, 12);
    expect(h.out.slope).toBeCloseTo(-2 / 3, 12);
    expect(h.in.weight).toBe(1 / 3);
    expect(controls(WORKED, 1)[1]).toBeCloseTo(4 / 3, 12);
  });
});

describe('handleAtPoint: a handle dragged to (t, p)', () => {
  it('with Alt, key 1’s out handle (b1 of segment 1) takes weight (t − t₁)/(t₂ − t₁) and slope (p − p₁)/(t − t₁)', () => {
    const at = handleAtPoint(WORKED, 1, 'out', 3.5, 1, true)!;
    expect(at.weight).toBeCloseTo((3.5 - 2) / (5 - 2), 12);
    expect(at.slope).toBeCloseTo((1 - 2) / (3.5 - 2), 12);
  });

  it('without Alt the handle keeps its time (a third): slope = (p − p₁)/(h/3)', () => {
    const at = handleAtPoint(WORKED, 1, 'out', 3.5, 1, false)!;
    expect(at.weight).toBe(1 / 3);
    expect(at.slope).toBeCloseTo((1 - 2) / (3 / 3), 12);
  });

  it('key 1’s in handle (b2 of segment 0) measures back from the key: w = (t₁ − t)/h, slope = (p₁ − p)/(t₁ − t)', () => {
    const at = handleAtPoint(WORKED, 1, 'in', 1.5, 3, true)!;
    expect(at.weight).toBeCloseTo(0.5 / 2, 12);
    expect(at.slope).toBeCloseTo((2 - 3) / (2 - 1.5), 12);
  });

  it('a pointer behind its own key clamps the weight to 0.05: time never runs backwards', () => {
    const at = handleAtPoint(WORKED, 1, 'out', 1, 0, true)!;
    expect(at.weight).toBe(0.05);
    expect(at.slope).toBeCloseTo((0 - 2) / (0.05 * 3), 12);
    expect(handleAtPoint(WORKED, 1, 'out', 99, 0, true)!.weight).toBe(0.95);
  });

  it('the first key has no in handle and the last no out handle', () => {
    expect(handleAtPoint(WORKED, 0, 'in', 0, 0, false)).toBeNull();
    expect(handleAtPoint(WORKED, 2, 'out', 6, 0, false)).toBeNull();
  });
});

describe('setHandleSlope', () => {
  it('an auto key becomes aligned: both sides take the slope, so b2 of segment 0 moves too', () => {
    const next = edited(setHandleSlope(WORKED, 1, 'out', -2));
    expect(keyAt(next, 1).handles).toBe('aligned');
    // b1 = p₁ + s·h/3 = 2 − 2·3/3 = 0; b2 of segment 0 = p₁ − s·h/3 = 2 + 2·2/3 = 10/3.
    expect(controls(next, 1)[1]).toBeCloseTo(0, 12);
    expect(controls(next, 0)[2]).toBeCloseTo(10 / 3, 12);
    expect(keyHandleState(next, 1).in.slope).toBe(-2);
  });

  it('broken: only this side moves, the other keeps its slope (a corner)', () => {
    const aligned = edited(setHandleSlope(WORKED, 1, 'out', -2));
    const next = edited(setHandleSlope(aligned, 1, 'out', 1, { mode: 'broken' }));
    expect(keyAt(next, 1).handles).toBe('broken');
    expect(controls(next, 1)[1]).toBeCloseTo(2 + 1, 12);
    expect(controls(next, 0)[2]).toBeCloseTo(10 / 3, 12);
  });

  it('a weight moves the handle in time: b1 = p₁ + s·w·h, a1 = t₁ + w·h, and step 2 solves t(u) = t', () => {
    const next = edited(setHandleSlope(WORKED, 1, 'out', -2 / 3, { weight: 0.5 }));
    expect(controls(next, 1)[1]).toBeCloseTo(2 - (2 / 3) * 0.5 * 3, 12);
    const lookup = splineOf(next).lookup(3);
    // Key 2's in handle stays at a third: a2 = 5 − 3/3 = 4.
    expect(lookup.timeControls).toEqual([2, 3.5, 4, 5]);
    const [a0, a1, a2, a3] = [2, 3.5, 4, 5];
    const u = lookup.u;
    const s = 1 - u;
    expect(Math.abs(s ** 3 * a0 + 3 * s * s * u * a1 + 3 * s * u * u * a2 + u ** 3 * a3 - 3)).toBeLessThan(1e-9);
    expect(lookup.solve!.length).toBeGreaterThan(1);
  });

  it('a weight outside (0, 1) is refused in the math’s words and the state stays', () => {
    const r = setHandleSlope(WORKED, 1, 'out', 1, { weight: 1 });
    expect(r.state).toBe(WORKED);
    expect(r.problem).toMatch(/key 1: out weight 1 must be between 0 and 1/);
  });
});

describe('toggleBroken', () => {
  it('breaks an auto key with the rule’s slopes as they are, so the curve does not move', () => {
    const next = edited(toggleBroken(WORKED, 1));
    expect(keyAt(next, 1).handles).toBe('broken');
    expect(controls(next, 0)[2]).toBeCloseTo(8 / 3, 12);
    expect(controls(next, 1)[1]).toBeCloseTo(4 / 3, 12);
  });

  it('aligns a broken key to the slope it leaves with, keeping each side’s weight', () => {
    const broken = edited(setHandleSlope(edited(toggleBroken(WORKED, 1)), 1, 'in', 3, { weight: 0.25 }));
    const next = edited(toggleBroken(broken, 1));
    const h = keyHandleState(next, 1);
    expect(h.mode).toBe('aligned');
    expect(h.in.slope).toBeCloseTo(-2 / 3, 12);
    expect(h.in.weight).toBe(0.25);
  });
});

describe('the handle intents', () => {
  it('drag-handle with Alt lands slope and weight on the 0.01 grid', () => {
    const { state, problem } = applyIntent(WORKED, { kind: 'drag-handle', index: 1, side: 'out', t: 3.5, p: 1, weighted: true, mode: null });
    expect(problem).toBeNull();
    expect(keyAt(state, 1).out).toEqual({ slope: -0.67, weight: 0.5 });
    expect(keyAt(state, 1).in).toEqual({ slope: -0.67 });
  });

  it('drag-handle with a mode (Shift) breaks the key for that drag', () => {
    const { state } = applyIntent(WORKED, { kind: 'drag-handle', index: 1, side: 'out', t: 3, p: 3, weighted: false, mode: 'broken' });
    expect(keyAt(state, 1).handles).toBe('broken');
    expect(keyAt(state, 1).out).toEqual({ slope: 1 });
    expect(keyAt(state, 1).in!.slope).toBeCloseTo(-1, 12);
  });

  it('nudge-handle: ↑ adds 0.1 to the slope (onto the 0.01 grid), Alt+→ 0.05 to the weight', () => {
    const up = applyIntent(WORKED, { kind: 'nudge-handle', index: 1, side: 'out', dSlope: 0.1, dWeight: 0 }).state;
    expect(keyAt(up, 1).out).toEqual({ slope: -0.57 });
    const right = applyIntent(up, { kind: 'nudge-handle', index: 1, side: 'out', dSlope: 0, dWeight: 0.05 }).state;
    expect(keyAt(right, 1).out).toEqual({ slope: -0.57, weight: 0.38 });
  });

  it('type-handles: one slope sets both sides; two for a broken key; bad text names the key and keeps the state', () => {
    const one = applyIntent(WORKED, { kind: 'type-handles', index: 1, text: '1.5' });
    expect(one.problem).toBeNull();
    expect(handlesText(one.state, 1)).toBe('1.5; 1.5');
    const broken = edited(toggleBroken(WORKED, 1));
    const two = applyIntent(broken, { kind: 'type-handles', index: 1, text: '1; −2@0.25' });
    expect(two.problem).toBeNull();
    expect(controls(two.state, 1)[1]).toBeCloseTo(2 - 2 * 0.25 * 3, 12);
    expect(handlesText(two.state, 1)).toBe('1; -2@0.25');
    const bad = applyIntent(WORKED, { kind: 'type-handles', index: 1, text: '1; x' });
    expect(bad.state).toBe(WORKED);
    expect(bad.problem).toMatch(/^key 1 handles: out slope/);
    const differ = applyIntent(WORKED, { kind: 'type-handles', index: 1, text: '1; 2' });
    expect(differ.state).toBe(WORKED);
    expect(differ.problem).toMatch(/aligned handles share one slope/);
  });
});
