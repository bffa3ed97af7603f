import { describe, expect, it } from 'vitest';
import { keyDerivation } from '../../src/model/key-derivation';
import { createSpline, type CreateSplineOptions, type Key } from '../../src/spline';

/*
 * The slope view's derivation at a key under each rule and scheme, every number worked by hand
 * (the rule's formula on the keys), never read back from the spline.
 */

const LECTURE: Key[] = [{ t: 0, p: 0 }, { t: 2, p: 2 }, { t: 5, p: -4 }];
const RISING: Key[] = [{ t: 0, p: 0 }, { t: 1, p: 1 }, { t: 3, p: 5 }];

const at = (keys: readonly Key[], i: number, options: CreateSplineOptions = {}) => {
  const d = keyDerivation(createSpline(keys, { interpolation: 'catmull-rom', ...options }), i);
  if (!d) throw new Error('no derivation');
  return d;
};
const s = (x: { toString(): string } | null | undefined) => (x == null ? null : x.toString());

describe('keyDerivation', () => {
  it('uniform, key 1 of 0:0, 2:2, 5:−4: secants 2 and −6, d = −2 both sides, b1 = 4/3, b2 = 8/3', () => {
    const d = at(LECTURE, 1);
    expect(d.detail.rule).toBe('uniform');
    expect([s(d.secantLeft), s(d.secantRight)]).toEqual(['2', '-6']);
    expect([s(d.in?.d), s(d.out?.d)]).toEqual(['-2', '-2']);
    expect([s(d.in?.control), s(d.out?.control)]).toEqual(['8/3', '4/3']);
    // b2 a third of [0, 2] before the key, b1 a third of [2, 5] after it.
    expect([s(d.in?.controlTime), s(d.out?.controlTime)]).toEqual(['4/3', '3']);
  });

  it('time-scaled: m = (−4 − 0)/(5 − 0) = −4/5; b1 = 2 − (4/5)(3/3) = 6/5, b2 = 2 + (4/5)(2/3) = 38/15', () => {
    const d = at(LECTURE, 1, { tangents: 'time-scaled' });
    expect(d.detail).toMatchObject({ rule: 'time-scaled' });
    if (d.detail.rule !== 'time-scaled') return;
    expect([s(d.detail.rise), s(d.detail.run)]).toEqual(['-4', '5']);
    expect([s(d.in?.slope), s(d.out?.slope)]).toEqual(['-4/5', '-4/5']);
    expect([s(d.in?.control), s(d.out?.control)]).toEqual(['38/15', '6/5']);
    // The end key 2: its missing neighbour lies at 2·5 − 2 = 8, so the run is 8 − 2 = 6 and the rise −4 − 2.
    const end = at(LECTURE, 2, { tangents: 'time-scaled' });
    if (end.detail.rule !== 'time-scaled') throw new Error(end.detail.rule);
    expect([s(end.detail.rise), s(end.detail.run), s(end.in?.slope)]).toEqual(['-6', '6', '-1']);
  });

  it('cardinal c = 0.5: d = (1 − 0.5)(−4 − 0)/2 = −1, b1 = 2 − 1/3 = 5/3, b2 = 2 + 1/3 = 7/3', () => {
    const d = at(LECTURE, 1, { tangents: { rule: 'cardinal', tension: 0.5 } });
    expect(d.detail.rule).toBe('cardinal');
    if (d.detail.rule === 'cardinal') expect(s(d.detail.tension)).toBe('1/2');
    expect([s(d.in?.d), s(d.out?.d)]).toEqual(['-1', '-1']);
    expect([s(d.in?.control), s(d.out?.control)]).toEqual(['7/3', '5/3']);
  });

  it('Kochanek-Bartels C = 0.5: d⁺ = (1.5/2)·2 + (0.5/2)·(−6) = 0, d⁻ = (0.5/2)·2 + (1.5/2)·(−6) = −4; b1 = 2, b2 = 10/3', () => {
    const d = at(LECTURE, 1, { tangents: { rule: 'kochanek-bartels', tension: 0, continuity: 0.5, bias: 0 } });
    expect(d.detail).toMatchObject({ rule: 'kochanek-bartels', own: false });
    expect([s(d.in?.d), s(d.out?.d)]).toEqual(['-4', '0']);
    expect([s(d.in?.control), s(d.out?.control)]).toEqual(['10/3', '2']);
  });

  it('a key’s own tcb wins over the rule: key 1 with T = 1 is flat, b1 = b2 = 2', () => {
    const keys: Key[] = [LECTURE[0]!, { t: 2, p: 2, tcb: [1, 0, 0] }, LECTURE[2]!];
    const d = at(keys, 1);
    expect(d.detail).toMatchObject({ rule: 'kochanek-bartels', own: true });
    expect([s(d.in?.d), s(d.out?.d), s(d.in?.control), s(d.out?.control)]).toEqual(['0', '0', '2', '2']);
  });

  it('monotone, 0:0, 1:1, 3:5: key 1 has s = 1 and 2, q = (1·2 + 2·1)/3 = 4/3, m = 2·min(1, 2, 2/3) = 4/3', () => {
    const d = at(RISING, 1, { tangents: 'monotone' });
    expect(d.detail).toMatchObject({ rule: 'monotone', case: 'interior' });
    if (d.detail.rule === 'monotone') expect(s(d.detail.q)).toBe('4/3');
    expect([s(d.slopeLeft), s(d.slopeRight)]).toEqual(['1', '2']);
    expect([s(d.in?.slope), s(d.out?.slope)]).toEqual(['4/3', '4/3']);
    // b1 = 1 + (4/3)(2/3) = 17/9, b2 = 1 − (4/3)(1/3) = 5/9.
    expect([s(d.in?.control), s(d.out?.control)]).toEqual(['5/9', '17/9']);
    // Key 0, d3-shape's end rule: (3·1 − 4/3)/2 = 5/6.
    const end = at(RISING, 0, { tangents: 'monotone' });
    expect(end.detail).toMatchObject({ rule: 'monotone', case: 'end' });
    if (end.detail.rule === 'monotone') expect(s(end.detail.inner)).toBe('4/3');
    expect(s(end.out?.slope)).toBe('5/6');
    // The lecture's key 1 is a peak (s = 1 then −2): 0.
    expect(at(LECTURE, 1, { tangents: 'monotone' }).detail).toMatchObject({ case: 'extremum' });
    expect(s(at(LECTURE, 1, { tangents: 'monotone' }).out?.slope)).toBe('0');
  });

  it('auto-clamped: the chord 5/3 on 0:0, 1:1, 3:5 is within 3|s| = 3, 6; on 0:0, 1:0.1, 2:10 it is limited to 3·0.1', () => {
    const d = at(RISING, 1, { tangents: 'auto-clamped' });
    expect(d.detail).toMatchObject({ rule: 'auto-clamped', case: 'chord' });
    if (d.detail.rule === 'auto-clamped') expect([s(d.detail.chord), ...d.detail.limits.map(s)]).toEqual(['5/3', '3', '6']);
    expect([s(d.in?.control), s(d.out?.control)]).toEqual(['4/9', '19/9']);
    const steep = at([{ t: 0, p: 0 }, { t: 1, p: 0.1 }, { t: 2, p: 10 }], 1, { tangents: 'auto-clamped' });
    expect(steep.detail).toMatchObject({ rule: 'auto-clamped', case: 'limited' });
    // m = 0.3: b1 = 0.1 + 0.3/3 = 0.2, b2 = 0.1 − 0.1 = 0.
    expect([s(steep.out?.slope), s(steep.out?.control), s(steep.in?.control)]).toEqual(['3/10', '1/5', '0']);
    expect(at(LECTURE, 1, { tangents: 'auto-clamped' }).detail).toMatchObject({ case: 'extremum' });
  });

  it('flat: slope 0, b1 = b2 = p_i', () => {
    const d = at(LECTURE, 1, { tangents: 'flat' });
    expect(d.detail.rule).toBe('flat');
    expect([s(d.in?.slope), s(d.out?.control), s(d.in?.control)]).toEqual(['0', '2', '2']);
  });

  it('broken handles in 1, out −1 at key 1: b1 = 2 − 1·3/3 = 1, b2 = 2 − 1·2/3 = 4/3; a weight moves the handle’s time', () => {
    const keys: Key[] = [LECTURE[0]!, { t: 2, p: 2, handles: 'broken', in: { slope: 1 }, out: { slope: -1, weight: 0.5 } }, LECTURE[2]!];
    const d = at(keys, 1);
    expect(d.detail).toEqual({ rule: 'handles', mode: 'broken' });
    expect([s(d.in?.slope), s(d.out?.slope)]).toEqual(['1', '-1']);
    // Out with weight 1/2: b1 = 2 − 1·(1/2)·3 = 1/2 at t = 2 + 3/2 = 7/2.
    expect([s(d.in?.control), s(d.out?.control), s(d.out?.controlTime), s(d.out?.weight)]).toEqual(['4/3', '1/2', '7/2', '1/2']);
  });

  it('natural: the solved slopes 8/5, −1/5, −29/10; at key 1 b1 = 2 − 1/5 = 9/5, b2 = 2 + (2/3)(1/5) = 32/15', () => {
    const d = at(LECTURE, 1, { interpolation: 'natural' });
    expect(d.detail).toEqual({ rule: 'natural', ends: 'natural', traced: true });
    expect([s(d.in?.slope), s(d.out?.slope)]).toEqual(['-1/5', '-1/5']);
    expect([s(d.in?.control), s(d.out?.control)]).toEqual(['32/15', '9/5']);
    expect(s(at(LECTURE, 0, { interpolation: 'natural' }).out?.slope)).toBe('8/5');
  });

  it('b-spline, 0:0, 1:3, 3:1, 4:4 at key 1: the point (7/6, 13/6), slope (1 − 0)/(3 − 0) = 1/3, b1 (5/3, 7/3), b2 (2/3, 2)', () => {
    const d = at([{ t: 0, p: 0 }, { t: 1, p: 3 }, { t: 3, p: 1 }, { t: 4, p: 4 }], 1, { interpolation: 'b-spline' });
    expect(d.detail.rule).toBe('b-spline');
    if (d.detail.rule === 'b-spline') expect([s(d.detail.point.t), s(d.detail.point.p)]).toEqual(['7/6', '13/6']);
    expect([s(d.out?.slope), s(d.out?.controlTime), s(d.out?.control), s(d.in?.controlTime), s(d.in?.control)]).toEqual(['1/3', '5/3', '7/3', '2/3', '2']);
  });

  it('linear: the two secants as slopes 1 and −2, no control points beside the key', () => {
    const d = at(LECTURE, 1, { interpolation: 'linear' });
    expect(d.detail.rule).toBe('linear');
    expect([s(d.slopeLeft), s(d.slopeRight), d.in, d.out]).toEqual(['1', '-2', null, null]);
  });

  it('ends: closed wraps the neighbours: key 0 of 0:0, 1:2, 2:−1, 3:0 takes p₂ = −1 before it: d = (2 + 1)/2 = 3/2, b1 = 1/2', () => {
    const d = at([{ t: 0, p: 0 }, { t: 1, p: 2 }, { t: 2, p: -1 }, { t: 3, p: 0 }], 0, { ends: 'closed', extrapolation: 'loop' });
    expect([d.before, d.after, s(d.secantLeft), s(d.out?.d), s(d.out?.control)]).toEqual([2, 1, '1', '3/2', '1/2']);
  });
});
