import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Key, type SplineOptions, createSpline } from '../../src/spline/index.ts';
import { errorOf } from '../support/error-of.ts';
import { WORKED_KEYS } from '../support/lecture.ts';

// Issue 14's tangent rules, key modes and handles together with issue 15's schemes, cycles and ends.

describe('what does not go together is a SplineError that names both', () => {
  it('a tangent rule beyond the lecture\'s two with natural or b-spline: their slopes come from the solve, the de Boor points', () => {
    expect(errorOf(() => createSpline(WORKED_KEYS, { interpolation: 'natural', tangents: 'monotone' })).message).toBe(
      "tangents 'monotone' shapes the tangents of linear and catmull-rom splines; interpolation 'natural' takes its slopes from the tridiagonal solve (tangents may be 'uniform' or 'time-scaled' there)",
    );
    expect(errorOf(() => createSpline(WORKED_KEYS, { interpolation: 'b-spline', tangents: { rule: 'cardinal', tension: 0.5 } })).message).toBe(
      "tangents 'cardinal' shapes the tangents of linear and catmull-rom splines; interpolation 'b-spline' takes its slopes from the de Boor points (tangents may be 'uniform' or 'time-scaled' there)",
    );
    // The two the figure offers stay accepted (and change nothing), as before the merge.
    expect(createSpline(WORKED_KEYS, { interpolation: 'natural', tangents: 'time-scaled' }).evaluate(3)).toBe(
      createSpline(WORKED_KEYS, { interpolation: 'natural' }).evaluate(3),
    );
  });

  it("a tangent rule beyond the lecture's two with ends 'closed'", () => {
    const loop = [{ t: 0, p: 0 }, { t: 1, p: 2 }, { t: 3, p: 0 }];
    expect(errorOf(() => createSpline(loop, { ends: 'closed', tangents: 'auto-clamped' })).message).toBe(
      "tangents 'auto-clamped' with ends 'closed': a closed curve wraps the lecture's tangents, 'uniform' or 'time-scaled', across the seam",
    );
  });

  it("a key's own fields with natural or b-spline, named by key, at createSpline and at withKey", () => {
    const keys: Key[] = [{ t: 0, p: 0 }, { t: 2, p: 2, interpolation: 'constant' }, { t: 5, p: -4 }];
    const natural = errorOf(() => createSpline(keys, { interpolation: 'natural' }));
    expect(natural.key).toBe(1);
    expect(natural.message).toBe(
      "key 1: interpolation on a key shape a linear or catmull-rom spline's segments; interpolation 'natural' takes its slopes from the tridiagonal solve, so its keys carry only t and p",
    );
    const handle: Key = { t: 2, p: 2, handles: 'broken', out: { slope: 1, weight: 0.5 } };
    const bSpline = errorOf(() => createSpline(WORKED_KEYS, { interpolation: 'b-spline' }).withKey(1, handle));
    expect(bSpline.key).toBe(1);
    expect(bSpline.message).toMatch(/^key 1: handles, out on a key shape .* interpolation 'b-spline' takes its slopes from the de Boor points/);
    expect(errorOf(() => createSpline(WORKED_KEYS, { interpolation: 'natural' }).withKey(2, { t: 5, p: -4, tcb: [0, 0, 0] })).key).toBe(2);
  });

  it("a key's tcb at the seam of a closed curve; inside it, fine", () => {
    const loop: Key[] = [{ t: 0, p: 0, tcb: [0.5, 0, 0] }, { t: 1, p: 2 }, { t: 3, p: 0 }];
    const error = errorOf(() => createSpline(loop, { ends: 'closed' }));
    expect(error.key).toBe(0);
    expect(error.message).toMatch(/^key 0: tcb at the seam of ends 'closed'/);
    expect(() => createSpline([{ t: 0, p: 0 }, { t: 1, p: 2, tcb: [0.5, 0, 0] }, { t: 3, p: 0 }], { ends: 'closed' })).not.toThrow();
  });
});

describe("closed Catmull-Rom's wrapped tangents through the key modes and handles", () => {
  /*
   * Keys 0:0, 1:2, 2:−1, 3:0 closed (T = 3): key −1 is key 2 a period early (t = −1, p = −1),
   * key 4 is key 1 a period late (t = 4, p = 2). Time-scaled: m_0 = (2 − (−1))/(1 − (−1)) = 3/2,
   * m_3 = (2 − (−1))/(4 − 2) = 3/2, so segment 0's b1 = 0 + (1/3)(3/2) = 1/2 and segment 2's
   * b2 = 0 − 1/2. Key 1's aligned handle, slope 0, puts segment 0's b2 and segment 1's b1 at 2.
   */
  const keys: Key[] = [{ t: 0, p: 0 }, { t: 1, p: 2, out: { slope: 0 } }, { t: 2, p: -1 }, { t: 3, p: 0 }];
  const spline = createSpline(keys, { ends: 'closed', tangents: 'time-scaled' });

  it('the seam keys keep the wrapped slopes beside a key with its own handle', () => {
    expect(spline.controls(0)).toEqual([0, 0.5, 2, 2]);
    expect(spline.controls(1)[1]).toBe(2);
    expect(spline.controls(2)[2]).toBe(-0.5);
    const look = spline.lookup(0.5);
    expect(look.tangents?.[0].out?.slope).toBe(1.5);
    expect(look.tangents?.[1].source).toBe('handles');
    expect(String(spline.lookupExact(2.5).tangents?.[1].in?.slope)).toBe('3/2');
  });

  it('a key mode that changes nothing gives the kernel\'s numbers: the wrapped lecture rule on both paths', () => {
    const plain = createSpline(keys.map(({ t, p }) => ({ t, p })), { ends: 'closed' });
    const moded = createSpline(keys.map(({ t, p }) => ({ t, p, interpolation: 'cubic' as const })), { ends: 'closed' });
    // Uniform: b1 of segment 0 = 0 + (2 − (−1))/6 = 1/2, b2 of segment 2 = 0 − (2 − (−1))/6.
    expect(plain.controls(0)[1]).toBe(0.5);
    for (let i = 0; i < 3; i++) expect(moded.controls(i)).toEqual(plain.controls(i));
  });
});

describe('cycles wrap t before the lookup, for every rule and mode', () => {
  /*
   * Monotone on the worked example's keys 0:0, 2:2, 5:−4: key 1 is a peak (secants 1 and −2), m_1 = 0;
   * the end slope m_0 = (3·1 − 0)/2 = 3/2. Segment 0 (h = 2): b = 0, (2/3)(3/2) = 1, 2, 2, so
   * p(1) = (0 + 3·1 + 3·2 + 2)/8 = 11/8. T = 5: t = 6 is t = 1 one cycle on.
   */
  it('monotone under loop and cycle-offset: p(6) = p(1) = 11/8, and 11/8 + (−4 − 0)', () => {
    const loop = createSpline(WORKED_KEYS, { tangents: 'monotone', extrapolation: 'loop' });
    expect(loop.evaluate(1)).toBe(11 / 8);
    expect(loop.evaluate(6)).toBe(11 / 8);
    const look = loop.lookup(6);
    expect(look.cycle).toMatchObject({ k: 1, wrapped: 1 });
    expect(look.tangents?.[0].rule).toBe('monotone');
    const exact = loop.lookupExact(6);
    expect(String(exact.p)).toBe('11/8');
    expect(exact.cycle?.k).toBe(1);
    expect(createSpline(WORKED_KEYS, { tangents: 'monotone', extrapolation: 'cycle-offset' }).evaluate(6)).toBe(11 / 8 - 4);
  });

  /*
   * The weighted segment of weighted-handles.test.ts: keys 0:0 (out slope 2, weight 1/2) and 1:1,
   * t(u) = (3/2)u − u² + u³/2, so t(1/2) = 9/16 and p(1/2) = 13/16. T = 1.
   */
  const WEIGHTED: readonly Key[] = [{ t: 0, p: 0, out: { slope: 2, weight: 0.5 } }, { t: 1, p: 1 }];

  it('a weighted segment under loop: step 2 still solves at the wrapped time, float and exact', () => {
    const loop = createSpline(WEIGHTED, { extrapolation: 'loop' });
    expect(loop.evaluate(1 + 9 / 16)).toBeCloseTo(13 / 16, 12);
    const look = loop.lookup(1 + 9 / 16);
    expect(look.cycle?.k).toBe(1);
    expect(Math.abs(look.u - 0.5)).toBeLessThanOrEqual(1e-12);
    expect(look.solve!.length).toBeGreaterThan(1);
    const exact = loop.lookupExact(1 + 9 / 16);
    expect(exact.uFromSolve).toBe(true);
    expect(Math.abs(exact.p.toNumber() - 13 / 16)).toBeLessThanOrEqual(1e-12);
  });

  it('a weighted segment under ping-pong plays backwards: p(1 + r) = p(1 − r), the slope negated', () => {
    const pingPong = createSpline(WEIGHTED, { extrapolation: 'ping-pong' });
    const inside = createSpline(WEIGHTED);
    expect(pingPong.evaluate(1 + 9 / 16)).toBe(inside.evaluate(7 / 16));
    expect(pingPong.derivative(1 + 9 / 16)).toBeCloseTo(-inside.derivative(7 / 16), 12);
  });

  it('a held (constant) key under cycle-offset: the step repeats, one rise higher each cycle', () => {
    const keys: Key[] = [{ t: 0, p: 0, interpolation: 'constant' }, { t: 2, p: 2 }, { t: 5, p: -4 }];
    const spline = createSpline(keys, { interpolation: 'linear', extrapolation: 'cycle-offset' });
    // Segment 0 holds 0; segment 1 is the line from 2 to −4, at t = 3 a third along: 2 − 6/3 = 0.
    expect(spline.evaluate(1)).toBe(0);
    expect(spline.evaluate(5 + 1)).toBe(-4);
    expect(spline.evaluate(-5 + 3)).toBeCloseTo(0 + 4, 12);
    expect(spline.lookup(6).mode).toBe('constant');
  });
});

describe('properties over random keys: the two issues\' features together', () => {
  const value = fc.double({ min: -50, max: 50, noNaN: true, noDefaultInfinity: true });
  /** 4..9 keys at gaps in [0.2, 4], the last value equal to the first (so a closed curve may take them). */
  const loopKeys = fc.array(fc.tuple(fc.double({ min: 0.2, max: 4, noNaN: true }), value), { minLength: 4, maxLength: 9 }).map((steps) => {
    let t = 0;
    const keys: Key[] = steps.map(([gap, p]) => ({ t: (t += gap), p }));
    return keys.map((k, i) => (i === keys.length - 1 ? { t: k.t, p: keys[0]!.p } : k));
  });
  const cycle = fc.constantFrom('loop' as const, 'ping-pong' as const, 'cycle-offset' as const);
  const rule = fc.constantFrom<NonNullable<SplineOptions['tangents']>>(
    'uniform',
    'time-scaled',
    'monotone',
    'auto-clamped',
    'flat',
    { rule: 'cardinal', tension: 0.4 },
    { rule: 'kochanek-bartels', tension: -0.2, continuity: 0.3, bias: 0.5 },
  );

  it('closed Catmull-Rom with an inner key\'s handle: withKey equals a fresh build, bit for bit', () => {
    fc.assert(
      fc.property(loopKeys, fc.constantFrom('uniform' as const, 'time-scaled' as const), fc.nat(), value, value, (keys, tangents, pick, slope, p) => {
        const inner = 1 + (pick % (keys.length - 2));
        const withHandle = keys.map((k, j) => (j === inner ? { ...k, out: { slope, weight: 0.4 } } : k));
        const options = { ends: 'closed' as const, tangents, extrapolation: 'loop' as const };
        const spline = createSpline(withHandle, options);
        const target = 1 + ((pick + 1) % (keys.length - 2));
        const moved = { t: (keys[target - 1]!.t + keys[target + 1]!.t) / 2, p };
        const fresh = createSpline(withHandle.map((k, j) => (j === target ? moved : k)), options);
        const dragged = spline.withKey(target, moved);
        for (let s = 0; s < fresh.segmentCount; s++) expect(dragged.controls(s)).toEqual(fresh.controls(s));
        const span = fresh.end - fresh.start;
        for (let k = 0; k <= 20; k++) {
          const t = fresh.start - span + (3 * span * k) / 20 + 1e-3;
          expect(dragged.evaluate(t)).toBe(fresh.evaluate(t));
        }
      }),
      { numRuns: 100 },
    );
  });

  it('every tangent rule under every cycle: p(t) is the keys\' curve at the wrapped time, plus k·(p_n − p_0) for cycle-offset', () => {
    fc.assert(
      fc.property(loopKeys, rule, cycle, fc.double({ min: -2, max: 3, noNaN: true }), (raw, tangents, extrapolation, x) => {
        // Open keys (the last value moved), so cycle-offset has a rise to add.
        const keys = raw.map((k, i) => (i === raw.length - 1 ? { t: k.t, p: k.p + 7 } : k));
        const inside = createSpline(keys, { tangents });
        const cycled = createSpline(keys, { tangents, extrapolation });
        const t0 = keys[0]!.t;
        const T = keys.at(-1)!.t - t0;
        const t = t0 + x * T;
        const k = Math.floor((t - t0) / T);
        const r = t - t0 - k * T;
        const backward = extrapolation === 'ping-pong' && Math.abs(k % 2) === 1;
        const wrapped = backward ? t0 + T - r : t0 + r;
        const offset = extrapolation === 'cycle-offset' ? k * (keys.at(-1)!.p - keys[0]!.p) : 0;
        expect(cycled.evaluate(t)).toBeCloseTo(inside.evaluate(wrapped) + offset, 8);
        expect(cycled.lookup(t).p).toBe(cycled.evaluate(t));
      }),
      { numRuns: 200 },
    );
  });
});
