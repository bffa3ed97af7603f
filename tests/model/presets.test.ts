import { describe, it, expect } from 'vitest';
import { parseState, serializeState, stateProblems } from '../../src/model/parse';
import { PRESETS, presetById } from '../../src/model/presets';
import { DEFAULT_STATE, keysOf, splineOf } from '../../src/model/state';

describe('PRESETS', () => {
  it('lists the presets in order with unique ids', () => {
    expect(PRESETS.map((p) => p.id)).toEqual(['worked-example', 'catmull-rom-uniform', 'angle', 'clamp-vs-extrapolate', 'uneven-times', 'summary-slide', 'overshoot-lab']);
  });

  it.each(PRESETS.map((p) => [p.id, p] as const))('%s is valid and survives serialize → parse', (_id, preset) => {
    expect(stateProblems(preset.state)).toEqual([]);
    const { state, errors } = parseState((name) => new URLSearchParams(serializeState(preset.state)).get(name));
    expect(errors).toEqual([]);
    expect(state).toEqual(preset.state);
    expect(() => splineOf(preset.state)).not.toThrow();
  });

  it('starts with the worked example: linear, clamp, t = 3, value 0', () => {
    const worked = presetById('worked-example')!;
    expect(worked.label).toBe('Worked example: t = 3');
    expect(worked.state).toBe(DEFAULT_STATE);
    expect(worked.state.interpolation).toBe('linear');
    expect(worked.state.extrapolation).toBe('clamp');
    expect(worked.state.t).toBe(3);
    expect(splineOf(worked.state).evaluate(3)).toBeCloseTo(0, 12);
  });

  it('has the Catmull-Rom uniform preset at t = 1.5 with its lecture control points', () => {
    const s = presetById('catmull-rom-uniform')!.state;
    expect(s.keys).toEqual({ kind: 'uniform', values: [1, 3, 2, 4, 3], start: 0, dt: 1 });
    expect(s.step).toBe(3);
    // segment 1: b1 = 3 + (2 − 1)/6 = 19/6, b2 = 2 − (4 − 3)/6 = 11/6
    const c = splineOf(s).controls(1);
    expect(c[0]).toBe(3);
    expect(c[1]).toBeCloseTo(19 / 6, 12);
    expect(c[2]).toBeCloseTo(11 / 6, 12);
    expect(c[3]).toBe(2);
    // at u = 1/2: (3 + 3·19/6 + 3·11/6 + 2)/8 = (5 + 15)/8 = 2.5
    expect(splineOf(s).evaluate(1.5)).toBeCloseTo(2.5, 12);
  });

  it('puts the clamp-vs-extrapolate t before the first key', () => {
    const s = presetById('clamp-vs-extrapolate')!.state;
    expect(s.t).toBeLessThan(keysOf(s)[0]!.t);
    expect(s.extrapolation).toBe('extrapolate');
    expect(s.interpolation).toBe('catmull-rom');
  });

  it('has the angle and uneven-times presets as described', () => {
    const angle = presetById('angle')!.state;
    expect(keysOf(angle).map((k) => k.p)).toEqual([0, 45, 90, 180, 200]);
    expect(angle.views).toEqual(['arm']);
    expect(angle.t).toBe(2.5);
    const uneven = presetById('uneven-times')!.state;
    expect(keysOf(uneven).map((k) => k.t)).toEqual([0, 1, 4, 5]);
    expect(uneven.views).toEqual(['derivative']);
  });
});
