import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { type Ends, type Key, createSpline } from '../../src/spline/index.ts';
import { errorOf } from '../support/error-of.ts';
import { WORKED_KEYS, q } from '../support/lecture';
import { prng } from '../support/prng.ts';

interface ScipyCase {
  name: string;
  keys: Key[];
  ends: Ends;
  slopes: number[];
  times: number[];
  p: number[];
  dp: number[];
  d2p: number[];
}

// Generated once by tests/fixtures/natural/generate.py (SciPy's CubicSpline); see its header.
const fixture = JSON.parse(readFileSync(new URL('../fixtures/natural/scipy.json', import.meta.url), 'utf8')) as {
  source: string;
  cases: ScipyCase[];
};

const close = (actual: number, expected: number, scale: number): void => {
  expect(Math.abs(actual - expected)).toBeLessThanOrEqual(1e-12 * Math.max(1, scale));
};

const natural = (keys: readonly Key[], ends?: Ends) => createSpline(keys, { interpolation: 'natural', ends });

/** Uneven random keys: gaps in [0.1, 3), values in [−50, 50). */
function randomKeys(count: number, seed: number): Key[] {
  const random = prng(seed);
  let t = -2;
  return Array.from({ length: count }, () => ({ t: (t += 0.1 + 2.9 * random()), p: 100 * random() - 50 }));
}

describe('natural spline, worked by hand on the lecture keys ⟨0, 0⟩, ⟨2, 2⟩, ⟨5, −4⟩', () => {
  // h = 2, 3; δ = 1, −2. Rows: 2m0 + m1 = 3δ0 = 3; 3m0 + 10m1 + 2m2 = 3(3·1 + 2·(−2)) = −3;
  // m1 + 2m2 = 3δ1 = −6. So m0 + 3m1 = 1 with m1 = 3 − 2m0: m0 = 8/5, m1 = −1/5, m2 = −29/10.
  // Segment 1 (h = 3): b1 = 2 + 1·(−1/5) = 9/5, b2 = −4 − 1·(−29/10) = −11/10.
  // t = 3: u = 1/3, p = (8·2 + 12·9/5 + 6·(−11/10) + 1·(−4))/27 = 27/27 = 1.
  const spline = natural(WORKED_KEYS);

  it('step 3 shows the system, its solution, then b1 and b2', () => {
    const look = spline.lookupExact(3);
    expect(look.system?.matrix.map((row) => row.map(String))).toEqual([
      ['2', '1', '0'],
      ['3', '10', '2'],
      ['0', '1', '2'],
    ]);
    expect(look.system?.rhs.map(String)).toEqual(['3', '-3', '-6']);
    expect(look.system?.slopes).toEqual([q(8, 5), q(-1, 5), q(-29, 10)]);
    expect(look.segment).toBe(1);
    expect(look.u).toEqual(q(1, 3));
    expect(look.controls).toEqual([q(2), q(9, 5), q(-11, 10), q(-4)]);
    expect(look.p).toEqual(q(1));
  });

  it('the float path gives the same numbers', () => {
    expect(spline.evaluate(3)).toBeCloseTo(1, 14);
    expect(spline.controls(0)).toEqual([0, expect.closeTo(16 / 15, 14), expect.closeTo(32 / 15, 14), 2]);
    expect(spline.derivative(0)).toBeCloseTo(8 / 5, 14);
    expect(spline.derivative(5)).toBeCloseTo(-29 / 10, 14);
    expect(spline.options).toEqual({ interpolation: 'natural', extrapolation: 'clamp', tangents: 'uniform', ends: 'natural' });
  });

  it('writes the system out for up to 8 keys only', () => {
    expect(natural(randomKeys(8, 1)).lookupExact(1).system?.matrix).toHaveLength(8);
    expect(natural(randomKeys(9, 1)).lookupExact(1).system).toBeUndefined();
    expect(createSpline(WORKED_KEYS).lookupExact(3).system).toBeUndefined();
  });
});

describe(`natural, not-a-knot and periodic against SciPy (${fixture.source})`, () => {
  for (const c of fixture.cases) {
    it(c.name, () => {
      const spline = natural(c.keys, c.ends);
      const scale = Math.max(...c.p.map(Math.abs), ...c.dp.map(Math.abs), ...c.d2p.map(Math.abs));
      c.times.forEach((t, k) => {
        close(spline.evaluate(t), c.p[k]!, scale);
        close(spline.derivative(t), c.dp[k]!, scale);
        close(spline.secondDerivative(t), c.d2p[k]!, scale);
      });
      // The exact solve's slopes are SciPy's float ones.
      const slopes = spline.lookupExact(c.keys[0]!.t).system?.slopes.map((m) => m.toNumber());
      slopes?.forEach((m, i) => close(m, c.slopes[i]!, scale));
      expect(slopes).toHaveLength(c.keys.length);
    });
  }
});

describe('what makes it natural', () => {
  for (const ends of ['natural', 'not-a-knot', 'periodic'] as const) {
    it(`${ends}: C2 at every key, |Δp″| ≤ 1e-9·scale (40 uneven keys)`, () => {
      const keys = randomKeys(40, 7);
      if (ends === 'periodic') keys[39] = { t: keys[39]!.t, p: keys[0]!.p };
      const spline = natural(keys, ends);
      const joins = spline.continuity();
      expect(joins).toHaveLength(38);
      for (const join of joins) {
        expect(join.order).toBe('C2');
        const scale = Math.max(1, Math.abs(spline.secondDerivative(join.t, 'left')));
        expect(Math.abs(join.curvatureJump)).toBeLessThanOrEqual(1e-9 * scale);
      }
    });
  }

  it('p″ = 0 at both ends with natural ends', () => {
    const keys = randomKeys(25, 3);
    const spline = natural(keys);
    expect(Math.abs(spline.secondDerivative(spline.start, 'right'))).toBeLessThanOrEqual(1e-9 * 50);
    expect(Math.abs(spline.secondDerivative(spline.end, 'left'))).toBeLessThanOrEqual(1e-9 * 50);
    // Not-a-knot has no such rule: on these keys its end curvature is far from 0.
    expect(Math.abs(natural(keys, 'not-a-knot').secondDerivative(spline.start, 'right'))).toBeGreaterThan(1);
  });

  it('periodic: p′ and p″ at t_n equal those at t_0', () => {
    const keys = randomKeys(12, 5);
    keys[11] = { t: keys[11]!.t, p: keys[0]!.p };
    const spline = natural(keys, 'periodic');
    close(spline.derivative(spline.end, 'left'), spline.derivative(spline.start, 'right'), 100);
    close(spline.secondDerivative(spline.end, 'left'), spline.secondDerivative(spline.start, 'right'), 100);
  });

  it('the exact lookup agrees with the float one', () => {
    const keys = randomKeys(8, 11);
    for (const ends of ['natural', 'not-a-knot'] as const) {
      const spline = natural(keys, ends);
      for (let k = 0; k <= 20; k++) {
        const t = keys[0]!.t + ((keys[7]!.t - keys[0]!.t) * k) / 20;
        close(spline.lookupExact(t).p.toNumber(), spline.evaluate(t), 100);
      }
    }
  });

  it('100,000 keys: built in one O(n) pass, C2 everywhere', () => {
    const keys = randomKeys(100_000, 2);
    const spline = natural(keys);
    const worst = Math.max(...spline.continuity().map((j) => Math.abs(j.curvatureJump)));
    expect(worst).toBeLessThanOrEqual(1e-9 * 100);
  });
});

describe('withKey on a natural spline', () => {
  it('moves every segment (the price of C2) and equals a fresh build', () => {
    const keys = randomKeys(10, 4);
    const spline = natural(keys);
    const moved = { t: keys[1]!.t, p: keys[1]!.p + 5 };
    const dragged = spline.withKey(1, moved);
    const fresh = natural(keys.map((k, i) => (i === 1 ? moved : k)));
    for (let s = 0; s < spline.segmentCount; s++) {
      expect(dragged.controls(s)).toEqual(fresh.controls(s));
      // Even the last segment, eight keys away, changed.
      expect(dragged.controls(s)).not.toEqual(spline.controls(s));
    }
  });

  it('periodic keeps p_n = p_0, or refuses the move', () => {
    const keys = [{ t: 0, p: 1 }, { t: 1, p: 3 }, { t: 3, p: 1 }];
    const spline = natural(keys, 'periodic');
    expect(errorOf(() => spline.withKey(2, { t: 3, p: 2 })).message).toBe(
      "ends 'periodic' needs the last key's value to equal the first's (p_n = p_0): key 2 has p = 2, key 0 has p = 1",
    );
  });
});

describe('bad combinations', () => {
  it('periodic without p_n = p_0, and with one key', () => {
    const error = errorOf(() => natural(WORKED_KEYS, 'periodic'));
    expect(error.message).toBe("ends 'periodic' needs the last key's value to equal the first's (p_n = p_0): key 2 has p = -4, key 0 has p = 0");
    expect(error.key).toBe(2);
    expect(errorOf(() => natural([{ t: 0, p: 1 }], 'periodic')).message).toBe(
      "ends 'periodic' needs at least two keys, the last joined to the first (p_n = p_0); this spline has one key",
    );
  });

  it('an end condition the scheme does not have', () => {
    // @ts-expect-error: testing a value outside the type
    expect(errorOf(() => natural(WORKED_KEYS, 'clamped')).message).toBe("ends for natural must be 'natural' or 'not-a-knot' or 'periodic', got \"clamped\"");
    expect(errorOf(() => natural(WORKED_KEYS, 'closed')).message).toBe("ends for natural must be 'natural' or 'not-a-knot' or 'periodic', got \"closed\"");
    expect(errorOf(() => createSpline(WORKED_KEYS, { interpolation: 'catmull-rom', ends: 'periodic' })).message).toBe(
      "ends for catmull-rom must be 'closed', got \"periodic\"",
    );
    expect(errorOf(() => createSpline(WORKED_KEYS, { interpolation: 'linear', ends: 'natural' })).message).toBe(
      'ends: linear has no end condition to choose (ends applies to natural and catmull-rom), got "natural"',
    );
  });

  it('a single key is one flat segment', () => {
    const spline = natural([{ t: 2, p: 5 }]);
    expect([spline.evaluate(0), spline.evaluate(2), spline.derivative(3)]).toEqual([5, 5, 0]);
    expect(spline.lookupExact(2).p).toEqual(q(5));
  });
});
