import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type CreateSplineOptions, type Key, type Spline, createSpline } from '../../src/spline/index.ts';

// Issue 15's schemes through the whole Spline interface, over random keys and options.
const value = fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true });

/** 2..12 keys, strictly increasing times with gaps in [0.05, 10]. */
const keySet = fc
  .array(fc.tuple(fc.double({ min: 0.05, max: 10, noNaN: true }), value), { minLength: 2, maxLength: 12 })
  .map((steps) => {
    let t = -3;
    return steps.map(([gap, p]) => ({ t: (t += gap), p }));
  });

const closeLoop = (keys: Key[]): Key[] => keys.map((k, i) => (i === keys.length - 1 ? { t: k.t, p: keys[0]!.p } : k));

const extrapolation = fc.constantFrom('clamp' as const, 'extrapolate' as const, 'loop' as const, 'ping-pong' as const, 'cycle-offset' as const);
const schemeOptions: fc.Arbitrary<CreateSplineOptions> = fc.oneof(
  fc.record({ interpolation: fc.constant('natural' as const), ends: fc.constantFrom('natural' as const, 'not-a-knot' as const, 'periodic' as const), extrapolation }),
  fc.record({ interpolation: fc.constant('b-spline' as const), extrapolation }),
  fc.record({ interpolation: fc.constant('catmull-rom' as const), ends: fc.constant('closed' as const), tangents: fc.constantFrom('uniform' as const, 'time-scaled' as const), extrapolation }),
);

const build = (keys: Key[], options: CreateSplineOptions): { keys: Key[]; spline: Spline } => {
  const joined = options.ends === 'periodic' || options.ends === 'closed' ? closeLoop(keys) : keys;
  return { keys: joined, spline: createSpline(joined, options) };
};

const timesOf = (spline: Spline): number[] => {
  const span = spline.end - spline.start;
  return Array.from({ length: 31 }, (_, k) => spline.start - span + (3 * span * k) / 30 + span * 1e-3);
};

describe('every operation works for natural, B-spline and closed Catmull-Rom under every out-of-range rule', () => {
  it('withKey equals a fresh build, bit for bit', () => {
    fc.assert(
      fc.property(keySet, schemeOptions, fc.nat(), value, fc.double({ min: 0.01, max: 0.99, noNaN: true }), (raw, options, pick, p, f) => {
        const { keys, spline } = build(raw, options);
        const i = pick % keys.length;
        const joined = options.ends === 'periodic' || options.ends === 'closed';
        // A joined curve keeps p_n = p_0: move an inner key (or skip two-key loops).
        if (joined && (i === 0 || i === keys.length - 1)) return;
        // A new time a fraction f of the way between its neighbours (or up to 5 beyond an end key).
        const lo = i > 0 ? keys[i - 1]!.t : keys[i]!.t - 5;
        const hi = i < keys.length - 1 ? keys[i + 1]!.t : keys[i]!.t + 5;
        const moved = { t: lo + f * (hi - lo), p };
        const dragged = spline.withKey(i, moved);
        const fresh = createSpline(keys.map((k, j) => (j === i ? moved : k)), options);
        for (let s = 0; s < fresh.segmentCount; s++) expect(dragged.controls(s)).toEqual(fresh.controls(s));
        for (const t of timesOf(fresh)) {
          expect(dragged.evaluate(t)).toBe(fresh.evaluate(t));
          expect(dragged.derivative(t)).toBe(fresh.derivative(t));
        }
      }),
      { numRuns: 150 },
    );
  });

  it('lookup(t).p = evaluate(t) = sample, the exact lookup agrees, dp/dt matches a difference quotient', () => {
    fc.assert(
      fc.property(keySet, schemeOptions, (raw, options) => {
        const { keys, spline } = build(raw, options);
        const times = timesOf(spline);
        const sampled = spline.sample(times);
        const scale = Math.max(1, ...keys.map((k) => Math.abs(k.p)));
        times.forEach((t, k) => {
          const p = spline.evaluate(t);
          expect(sampled[k]).toBe(p);
          expect(spline.lookup(t).p).toBe(p);
          if (keys.length <= 6) expect(Math.abs(spline.lookupExact(t).p.toNumber() - p)).toBeLessThanOrEqual(1e-9 * scale);
        });
        // Central differences inside one segment, away from joins: the derivative is the curve's slope.
        const look = spline.lookup((spline.start + spline.end) / 2);
        const h = (look.t1 - look.t0) * 1e-5;
        const mid = (look.t0 + look.t1) / 2;
        const quotient = (spline.evaluate(mid + h) - spline.evaluate(mid - h)) / (2 * h);
        const slope = spline.derivative(mid);
        expect(Math.abs(quotient - slope)).toBeLessThanOrEqual(1e-4 * Math.max(1, Math.abs(slope)));
        expect(Number.isFinite(spline.secondDerivative(mid))).toBe(true);
      }),
      { numRuns: 150 },
    );
  });

  it('continuity(): C2 joins for natural and B-spline, C1 for closed time-scaled Catmull-Rom, and a seam under a cycle', () => {
    fc.assert(
      fc.property(keySet, schemeOptions, (raw, options) => {
        const { spline } = build(raw, options);
        const joins = spline.continuity();
        const inner = joins.filter((j) => !j.seam);
        // The lecture's uniform tangents are C1 in u, not in t, on uneven keys: no claim for them.
        const want = options.interpolation !== 'catmull-rom' ? ['C2'] : options.tangents === 'time-scaled' ? ['C1', 'C2'] : null;
        if (want) for (const join of inner) expect(want).toContain(join.order);
        const cyclic = options.extrapolation === 'loop' || options.extrapolation === 'ping-pong' || options.extrapolation === 'cycle-offset';
        expect(joins.length - inner.length).toBe(cyclic ? (options.extrapolation === 'ping-pong' ? 2 : 1) : 0);
      }),
      { numRuns: 150 },
    );
  });
});
