import { describe, expect, it } from 'vitest';
import { type CreateSplineOptions, type Cycle, type Key, createSpline } from '../../src/spline/index.ts';
import { errorOf } from '../support/error-of.ts';
import { WORKED_KEYS, q } from '../support/lecture';
import { prng } from '../support/prng.ts';

// The lecture keys ⟨0, 0⟩, ⟨2, 2⟩, ⟨5, −4⟩: T = 5, p_n − p_0 = −4.
const linear = (extrapolation: Cycle) => createSpline(WORKED_KEYS, { interpolation: 'linear', extrapolation });

function randomKeys(count: number, seed: number, closed = false): Key[] {
  const random = prng(seed);
  let t = -1;
  const keys = Array.from({ length: count }, () => ({ t: (t += 0.2 + 2 * random()), p: 20 * random() - 10 }));
  if (closed) keys[count - 1] = { t: keys[count - 1]!.t, p: keys[0]!.p };
  return keys;
}

const SCHEMES: CreateSplineOptions[] = [
  { interpolation: 'linear' },
  { interpolation: 'catmull-rom' },
  { interpolation: 'catmull-rom', tangents: 'time-scaled' },
  { interpolation: 'natural' },
  { interpolation: 'b-spline' },
];

describe('step 1 under a cycle, on the lecture keys (T = 5)', () => {
  it('loop at t = 8: k = 1, wrapped time 3, then the worked example (segment 1, u = 1/3, p = 0)', () => {
    const look = linear('loop').lookup(8);
    expect(look.cycle).toEqual({ rule: 'loop', k: 1, wrapped: 3, backward: false, offset: 0 });
    expect([look.region, look.segment, look.t0, look.t1, look.p]).toEqual(['after', 1, 2, 5, 0]);
    expect(look.u).toBeCloseTo(1 / 3, 15);
    const exact = linear('loop').lookupExact(8);
    expect([exact.cycle?.k, exact.cycle?.wrapped, exact.u, exact.p]).toEqual([1, q(3), q(1, 3), q(0)]);
    expect(exact.t).toEqual(q(8));
  });

  it('loop before the keys: t = −2 is k = −1, wrapped 3', () => {
    const exact = linear('loop').lookupExact(-2);
    expect([exact.region, exact.cycle?.k, exact.cycle?.wrapped, exact.p]).toEqual(['before', -1, q(3), q(0)]);
    expect(linear('loop').evaluate(-2)).toBe(0);
  });

  it('ping-pong at t = 8 plays cycle 1 backwards: wrapped 5 − 3 = 2, p = 2', () => {
    const look = linear('ping-pong').lookup(8);
    expect(look.cycle).toMatchObject({ k: 1, wrapped: 2, backward: true });
    expect(look.p).toBe(2);
    expect(linear('ping-pong').lookupExact(8).p).toEqual(q(2));
    // Cycle 2 is forwards again: t = 13 → wrapped 3.
    expect(linear('ping-pong').lookup(13).cycle).toMatchObject({ k: 2, wrapped: 3, backward: false });
  });

  it('cycle-offset at t = 8 adds 1·(p_n − p_0) = −4; at t = −2 it subtracts it', () => {
    expect(linear('cycle-offset').lookup(8)).toMatchObject({ p: -4, cycle: { k: 1, wrapped: 3, offset: -4 } });
    expect(linear('cycle-offset').lookupExact(-2).p).toEqual(q(4));
    expect(linear('cycle-offset').evaluate(13)).toBe(-8);
  });

  it('the key times themselves stay the keys', () => {
    for (const rule of ['loop', 'ping-pong', 'cycle-offset'] as const) {
      expect([linear(rule).evaluate(0), linear(rule).evaluate(5)]).toEqual([0, -4]);
    }
  });
});

describe('cycle properties over random keys, for every scheme', () => {
  const keys = randomKeys(9, 3);
  const T = keys[8]!.t - keys[0]!.t;
  const rise = keys[8]!.p - keys[0]!.p;
  const times = Array.from({ length: 60 }, (_, k) => keys[0]!.t - 2 * T + (k * 5 * T) / 59 + 1e-3);

  for (const options of SCHEMES) {
    const name = `${options.interpolation}${typeof options.tangents === 'string' ? ` (${options.tangents})` : ''}`;
    it(`${name}: loop is periodic, p(t + T) = p(t), and p′ too`, () => {
      const spline = createSpline(keys, { ...options, extrapolation: 'loop' });
      for (const t of times) {
        expect(spline.evaluate(t + T)).toBeCloseTo(spline.evaluate(t), 9);
        expect(spline.derivative(t + T)).toBeCloseTo(spline.derivative(t), 7);
        expect(spline.lookup(t).p).toBe(spline.evaluate(t));
      }
    });

    it(`${name}: ping-pong mirrors at both ends, p(t_n + s) = p(t_n − s) and p′ changes sign`, () => {
      const spline = createSpline(keys, { ...options, extrapolation: 'ping-pong' });
      const { start, end } = spline;
      for (let k = 1; k < 40; k++) {
        const s = (k * T) / 41;
        expect(spline.evaluate(end + s)).toBeCloseTo(spline.evaluate(end - s), 9);
        expect(spline.evaluate(start - s)).toBeCloseTo(spline.evaluate(start + s), 9);
        expect(spline.derivative(end + s)).toBeCloseTo(-spline.derivative(end - s), 7);
        expect(spline.secondDerivative(end + s)).toBeCloseTo(spline.secondDerivative(end - s), 6);
      }
    });

    it(`${name}: cycle-offset adds k·(p_n − p_0)`, () => {
      const spline = createSpline(keys, { ...options, extrapolation: 'cycle-offset' });
      const loop = createSpline(keys, { ...options, extrapolation: 'loop' });
      for (const t of times) {
        const k = Math.floor((t - keys[0]!.t) / T);
        expect(spline.evaluate(t)).toBeCloseTo(loop.evaluate(t) + (t > spline.end || t < spline.start ? k * rise : 0), 9);
        expect(spline.evaluate(t + T)).toBeCloseTo(spline.evaluate(t) + rise, 9);
      }
    });
  }
});

describe('the seam at t_n, reported by continuity()', () => {
  it('lecture keys, linear: loop jumps by p_0 − p_n = 4; cycle-offset is C0 with slope jump 1 − (−2) = 3', () => {
    const loop = linear('loop').continuity().at(-1);
    expect(loop).toMatchObject({ key: 2, t: 5, seam: 'end', order: 'none', valueJump: 4, slopeJump: 3 });
    const offset = linear('cycle-offset').continuity().at(-1);
    expect(offset).toMatchObject({ key: 2, t: 5, seam: 'end', order: 'C0', valueJump: 0, slopeJump: 3 });
  });

  it('ping-pong is C0 at both turns, its slope reversed: jumps 2·2 = 4 at t_n and 2·1 = 2 at t_0', () => {
    const joins = linear('ping-pong').continuity();
    expect(joins.map((j) => j.seam ?? 'inner')).toEqual(['inner', 'start', 'end']);
    expect(joins[1]).toMatchObject({ key: 0, t: 0, order: 'C0', valueJump: 0, slopeJump: 2 });
    expect(joins[2]).toMatchObject({ key: 2, t: 5, order: 'C0', valueJump: 0, slopeJump: 4 });
    expect(linear('ping-pong').derivative(5, 'right')).toBe(2);
    expect(linear('ping-pong').derivative(5, 'left')).toBe(-2);
  });

  it('Catmull-Rom on 0, 6, 12, 0: open ends make a corner (3 against −6); closed ends make the loop C1', () => {
    // Open: b1 = 0 + (6 − 0)/6 = 1, slope 3(b1 − b0) = 3; b2 = 0 − (0 − 12)/6 = 2, slope 3(0 − 2) = −6.
    // Closed: p_{−1} = p_2 = 12 and p_4 = p_1 = 6: b1 = 0 + (6 − 12)/6 = −1, b2 = 0 − (6 − 12)/6 = 1; both slopes −3.
    // Segment 2 keeps its inner b1 = 12 + (0 − 6)/6 = 11.
    const keys = { values: [0, 6, 12, 0] };
    const open = createSpline(keys, { extrapolation: 'loop' });
    const closed = createSpline(keys, { extrapolation: 'loop', ends: 'closed' });
    expect(open.controls(0)).toEqual([0, 1, expect.closeTo(4, 14), 6]);
    expect(closed.controls(0)).toEqual([0, -1, expect.closeTo(4, 14), 6]);
    expect(closed.controls(2)).toEqual([12, 11, 1, 0]);
    expect(open.continuity().at(-1)).toMatchObject({ seam: 'end', order: 'C0', slopeJump: 9 });
    const seam = closed.continuity().at(-1)!;
    expect(seam).toMatchObject({ seam: 'end', order: 'C1' });
    expect(seam.slopeJump).toBeCloseTo(0, 12);
    expect(closed.options).toEqual({ interpolation: 'catmull-rom', extrapolation: 'loop', tangents: 'uniform', ends: 'closed' });
  });

  it('a closed time-scaled Catmull-Rom on uneven keys is C1 at the seam too', () => {
    const spline = createSpline(randomKeys(7, 8, true), { tangents: 'time-scaled', ends: 'closed', extrapolation: 'loop' });
    expect(spline.continuity().map((j) => j.order)).toEqual(['C1', 'C1', 'C1', 'C1', 'C1', 'C1']);
  });

  it('a periodic natural spline with loop is C2 at the seam', () => {
    const spline = createSpline(randomKeys(7, 9, true), { interpolation: 'natural', ends: 'periodic', extrapolation: 'loop' });
    expect(spline.continuity().at(-1)).toMatchObject({ seam: 'end', order: 'C2' });
  });

  it('clamp and extrapolate report no seam', () => {
    expect(createSpline(WORKED_KEYS).continuity().some((j) => j.seam)).toBe(false);
  });
});

describe('closed Catmull-Rom', () => {
  it('needs p_n = p_0', () => {
    expect(errorOf(() => createSpline(WORKED_KEYS, { ends: 'closed' })).message).toBe(
      "ends 'closed' needs the last key's value to equal the first's (p_n = p_0): key 2 has p = -4, key 0 has p = 0",
    );
  });

  it('withKey equals a fresh build, wherever the key is (the neighbours of the seam move both ends)', () => {
    const keys = randomKeys(8, 12, true);
    const spline = createSpline(keys, { ends: 'closed', tangents: 'time-scaled' });
    for (const i of [1, 3, 6]) {
      const moved = { t: keys[i]!.t, p: keys[i]!.p + 2 };
      const dragged = spline.withKey(i, moved);
      const fresh = createSpline(keys.map((k, j) => (j === i ? moved : k)), { ends: 'closed', tangents: 'time-scaled' });
      for (let s = 0; s < spline.segmentCount; s++) expect(dragged.controls(s)).toEqual(fresh.controls(s));
    }
  });
});

describe('cycles on a single key', () => {
  it('are the constant', () => {
    const spline = createSpline([{ t: 1, p: 3 }], { extrapolation: 'cycle-offset' });
    expect([spline.evaluate(-5), spline.evaluate(9), spline.derivative(9)]).toEqual([3, 3, 0]);
  });
});
