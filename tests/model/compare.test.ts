import { describe, expect, it } from 'vitest';
import { compareSpline } from '../../src/model/compare';
import { compareRow, continuityOrder, interpolatesKeys, overshoot, segmentsMoved } from '../../src/model/compare-measures';
import { parseCompare, parseState, serializeState } from '../../src/model/parse';
import { buildScene } from '../../src/model/scene';
import { presetById } from '../../src/model/presets';

const keys = (pairs: [number, number][]) => pairs.map(([t, p]) => ({ t, p }));
const LAB = keys([[0, 0], [1, 0], [2, 10], [3, 10]]);
const SIX = keys([[0, 0], [1, 2], [2, 1], [3, 3], [4, 0], [5, 1]]);

describe('compare=: the measures of each scheme', () => {
  it('overshoot on the lab keys: the lecture’s Catmull-Rom dips to −20/27, monotone and auto-clamped not at all', () => {
    // Segment 0: b = 0, 0, 0 − (10 − 0)/6 = −5/3, 0, so p(u) = 3u²(1 − u)·(−5/3) = −5u²(1 − u), least at
    // u = 2/3: −20/27. Sampled 64 times per segment, the nearest sample (u = 43/64) is within 1e-3.
    const cr = overshoot(compareSpline('catmull-rom', LAB, 'clamp'));
    expect(cr.amount).toBeCloseTo(20 / 27, 3);
    expect(cr.amount).toBeLessThanOrEqual(20 / 27);
    expect(cr.p).toBeCloseTo(-20 / 27, 3);
    expect(overshoot(compareSpline('monotone', LAB, 'clamp')).amount).toBe(0);
    expect(overshoot(compareSpline('auto-clamped', LAB, 'clamp')).amount).toBe(0);
  });

  it('continuity, interpolation and locality on six uniform keys, as the lecture and issue 15 say', () => {
    const of = (entry: Parameters<typeof compareSpline>[0]) => compareSpline(entry, SIX, 'clamp');
    expect(['linear', 'catmull-rom', 'natural', 'b-spline', 'monotone'].map((e) => continuityOrder(of(e as never)))).toEqual(['C0', 'C1', 'C2', 'C2', 'C1']);
    expect(['linear', 'catmull-rom', 'natural', 'b-spline'].map((e) => interpolatesKeys(of(e as never)))).toEqual([true, true, true, false]);
    // Key 3 moves: linear its two segments, Catmull-Rom segments 1–4 (i − 2 … i + 1), natural all five.
    expect(segmentsMoved(of('linear'))).toEqual({ moved: 2, of: 5 });
    expect(segmentsMoved(of('catmull-rom'))).toEqual({ moved: 4, of: 5 });
    expect(segmentsMoved(of('natural'))).toEqual({ moved: 5, of: 5 });
  });

  it('a row holds p and the derivatives at t, from the entry’s own spline', () => {
    // Linear on segment 1 of SIX (from 2 to 1): p(1.5) = 1.5, dp/dt = −1, d²p/dt² = 0.
    const row = compareRow('linear', compareSpline('linear', SIX, 'clamp'), 1.5);
    expect([row.p, row.dp, row.d2p]).toEqual([1.5, -1, 0]);
  });
});

describe('compare= in the URL and the scene', () => {
  it('reads entries in order, drops repeats, and names unknown ones and the limit', () => {
    expect(parseCompare('linear, natural,linear,monotone')).toEqual({ ok: true, value: ['linear', 'natural', 'monotone'] });
    expect(parseCompare('linear,cubic')).toEqual({ ok: false, message: 'unknown scheme or rule "cubic" (known: linear, catmull-rom, natural, b-spline, time-scaled, monotone, auto-clamped, flat)' });
    expect(parseCompare('linear,catmull-rom,natural,b-spline,time-scaled,monotone,flat')).toEqual({ ok: false, message: '7 entries; at most 6 can be told apart in one plot' });
  });

  it('the presets survive serialize → parse, and the scene builds one spline per entry', () => {
    for (const id of ['summary-slide', 'overshoot-lab']) {
      const preset = presetById(id)!.state;
      const query = serializeState(preset);
      expect(query).toContain(`compare=${preset.compare!.join(',')}`);
      const { state, errors } = parseState((name) => new URLSearchParams(query).get(name));
      expect(errors).toEqual([]);
      expect(state).toEqual(preset);
      const scene = buildScene(state);
      expect(scene.compare.schemes.map((s) => s.entry)).toEqual(preset.compare);
      expect(scene.compare.schemes.map((s) => s.spline.options.interpolation)).toEqual(preset.compare!.map((e) => (['monotone', 'auto-clamped'].includes(e) ? 'catmull-rom' : e)));
    }
  });
});
