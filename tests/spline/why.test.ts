import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createSpline, deCasteljau, holdContinuity, keySlope, Rational } from '../../src/spline/index.ts';
import { q, WORKED_KEYS } from '../support/lecture';

describe('hold keys: the "no continuity" rung', () => {
  it('the lecture keys jump by 2 − 0 = 2 at key 1; slopes are flat on both sides', () => {
    expect(holdContinuity(WORKED_KEYS)).toEqual([{ key: 1, t: 2, valueJump: 2, slopeJump: 0, curvatureJump: 0, order: 'none' }]);
  });

  it('keys 1, 3, 2, 4, 3 at t = 0..4: jumps 2, −1, 2 at keys 1..3', () => {
    const keys = [1, 3, 2, 4, 3].map((p, t) => ({ t, p }));
    expect(holdContinuity(keys).map((j) => j.valueJump)).toEqual([2, -1, 2]);
  });

  it('equal neighbours meet (no jump), and two keys have no interior join', () => {
    expect(holdContinuity([{ t: 0, p: 1 }, { t: 1, p: 1 }, { t: 2, p: 5 }])[0]).toMatchObject({ valueJump: 0, order: 'C2' });
    expect(holdContinuity([{ t: 0, p: 1 }, { t: 1, p: 2 }])).toEqual([]);
  });
});

describe('the slope at key i (notes §6), exact', () => {
  it('lecture keys at key 1: secants 2 and −6, tangent (−4 − 0)/2 = −2, b1 = 2 + (−4 − 0)/6 = 4/3, b2 = 2 − (−4)/6 = 8/3', () => {
    const s = keySlope(WORKED_KEYS, 1);
    expect(s.secantLeft.toString()).toBe('2');
    expect(s.secantRight.toString()).toBe('-6');
    expect(s.tangent.toString()).toBe('-2');
    expect(s.b1?.equals(q('4/3'))).toBe(true);
    expect(s.b2?.equals(q('8/3'))).toBe(true);
  });

  it('at the ends the missing neighbour is the end key: key 0 has secants 0 and 2, tangent 1, b1 = 1/3 and no b2', () => {
    const s = keySlope(WORKED_KEYS, 0);
    expect([s.secantLeft, s.secantRight, s.tangent].map(String)).toEqual(['0', '2', '1']);
    expect(s.b1?.equals(q('1/3'))).toBe(true);
    expect(s.b2).toBeNull();
    // Key 2: secants −6 and 0, tangent −3, b2 = −4 + 3/3 = −3, no b1.
    const e = keySlope(WORKED_KEYS, 2);
    expect([e.secantLeft, e.secantRight, e.tangent].map(String)).toEqual(['-6', '0', '-3']);
    expect(e.b2?.toString()).toBe('-3');
    expect(e.b1).toBeNull();
  });

  it('decimals stay exact: keys 0.1, 0.2, 0.4 at key 1 give tangent 3/20 and b1 = 1/5 + 1/20 = 1/4', () => {
    const s = keySlope([0.1, 0.2, 0.4].map((p, t) => ({ t, p })), 1);
    expect(s.tangent.equals(q('3/20'))).toBe(true);
    expect(s.b1?.equals(q('1/4'))).toBe(true);
  });

  it('names the key that does not exist', () => {
    expect(() => keySlope(WORKED_KEYS, 3)).toThrow('key 3 does not exist: there are keys 0 to 2');
  });

  it('b1 and b2 are the control points the (uniform-tangent) Catmull-Rom spline draws, on random keys', () => {
    const keysArb = fc
      .array(fc.tuple(fc.integer({ min: 1, max: 50 }), fc.integer({ min: -100, max: 100 })), { minLength: 2, maxLength: 8 })
      .map((steps) => {
        let t = 0;
        return steps.map(([dt, p]) => ({ t: (t += dt / 10), p: p / 4 }));
      });
    fc.assert(
      fc.property(keysArb, fc.nat(), (keys, pick) => {
        const i = pick % keys.length;
        const s = keySlope(keys, i);
        const spline = createSpline(keys, { interpolation: 'catmull-rom' });
        if (s.b1) expect(s.b1.toNumber()).toBeCloseTo(spline.controls(i)[1]!, 9);
        if (s.b2) expect(s.b2.toNumber()).toBeCloseTo(spline.controls(i - 1)[2]!, 9);
        // The shared slope is the average of the two secants, and 3(b1 − p_i) equals it.
        expect(s.tangent.equals(s.secantLeft.add(s.secantRight).div(q(2)))).toBe(true);
        if (s.b1) expect(s.b1.sub(Rational.from(keys[i]!.p)).mul(q(3)).equals(s.tangent)).toBe(true);
      }),
    );
  });
});

describe('more continuity joins worked by hand', () => {
  it('Catmull-Rom on the lecture keys (uneven times 0, 2, 5): the slope in t jumps at key 1', () => {
    // Slope per segment at key 1 is (−4 − 0)/2 = −2; in t: −2/2 = −1 on the left, −2/3 on the right.
    // Jump = −2/3 − (−1) = 1/3.
    const [join] = createSpline(WORKED_KEYS).continuity();
    expect(join?.order).toBe('C0');
    expect(join?.slopeJump).toBeCloseTo(1 / 3, 12);
  });

  it('the same keys with time-scaled tangents are C1 in t', () => {
    const [join] = createSpline(WORKED_KEYS, { tangents: 'time-scaled' }).continuity();
    expect(join?.order).toBe('C1');
    expect(join?.slopeJump).toBeCloseTo(0, 12);
  });

  it('the uneven-times preset <0,0>,<1,2>,<4,3>,<5,0>: lecture tangents jump by −1 and +1, time-scaled by 0', () => {
    // Key 1: slope per segment (3 − 0)/2 = 3/2 → 3/2 in t on the left (h = 1), 1/2 on the right (h = 3): −1.
    // Key 2: (0 − 2)/2 = −1 → −1/3 on the left (h = 3), −1 on the right (h = 1): −2/3.
    const keys = [[0, 0], [1, 2], [4, 3], [5, 0]].map(([t, p]) => ({ t: t!, p: p! }));
    const lecture = createSpline(keys).continuity();
    expect(lecture[0]?.slopeJump).toBeCloseTo(-1, 12);
    expect(lecture[1]?.slopeJump).toBeCloseTo(-2 / 3, 12);
    for (const j of createSpline(keys, { tangents: 'time-scaled' }).continuity()) expect(j.slopeJump).toBeCloseTo(0, 12);
  });

  it('linear keys 1, 3, 2, 4, 3 at t = 0..4: slope jumps −3, 3, −3', () => {
    // Slopes per segment 2, −1, 2, −1: jumps −1 − 2 = −3, 2 − (−1) = 3, −1 − 2 = −3.
    const joins = createSpline({ values: [1, 3, 2, 4, 3] }, { interpolation: 'linear' }).continuity();
    expect(joins.map((j) => j.slopeJump)).toEqual([-3, 3, -3]);
    expect(joins.every((j) => j.order === 'C0')).toBe(true);
  });
});

describe('de Casteljau at u = 1/3 on segment 1 of the uniform preset', () => {
  it('levels by hand: [3, 19/6, 11/6, 2] → [55/18, 49/18, 17/9] → [53/18, 22/9] → 25/9 = p(4/3)', () => {
    // Keys 1, 3, 2, 4, 3: segment 1 has b = [3, 3 + (2 − 1)/6, 2 − (4 − 3)/6, 2] = [3, 19/6, 11/6, 2].
    const spline = createSpline({ values: [1, 3, 2, 4, 3] });
    const b = spline.controls(1);
    expect(b).toEqual([3, 19 / 6, 11 / 6, 2].map((x, k) => (k === 0 || k === 3 ? x : expect.closeTo(x, 12))));
    const levels = deCasteljau(b, 1 / 3);
    // Level 1: (2/3)·3 + (1/3)·19/6 = 55/18; (2/3)·19/6 + (1/3)·11/6 = 49/18; (2/3)·11/6 + (1/3)·2 = 17/9.
    expect(levels[1]![0]).toBeCloseTo(55 / 18, 12);
    expect(levels[1]![1]).toBeCloseTo(49 / 18, 12);
    expect(levels[1]![2]).toBeCloseTo(17 / 9, 12);
    // Level 2: (2/3)·55/18 + (1/3)·49/18 = 159/54 = 53/18; (2/3)·49/18 + (1/3)·34/18 = 132/54 = 22/9.
    expect(levels[2]![0]).toBeCloseTo(53 / 18, 12);
    expect(levels[2]![1]).toBeCloseTo(22 / 9, 12);
    // Level 3 is the point itself: (2/3)·53/18 + (1/3)·22/9 = 106/54 + 44/54 = 150/54 = 25/9 = p(1 + 1/3).
    expect(levels[3]![0]).toBeCloseTo(25 / 9, 12);
    expect(spline.evaluate(4 / 3)).toBeCloseTo(25 / 9, 12);
  });
});
