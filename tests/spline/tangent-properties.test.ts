import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Key, type Spline, type TangentRule, createSpline } from '../../src/spline/index.ts';

/** 2..10 keys at uneven times; values with two decimals, so the exact lookups stay quick. */
const keySet = fc
  .record({
    gaps: fc.array(fc.integer({ min: 1, max: 500 }), { minLength: 1, maxLength: 9 }),
    values: fc.array(fc.integer({ min: -10000, max: 10000 }), { minLength: 10, maxLength: 10 }),
  })
  .map(({ gaps, values }) => {
    let t = 0;
    return [{ t: 0, p: values[0]! / 100 }, ...gaps.map((g, i) => ({ t: (t += g / 100), p: values[i + 1]! / 100 }))];
  });

/** Keys whose values never decrease (or, flipped, never increase), with plateaus now and then. */
const monotoneKeys = fc
  .record({
    gaps: fc.array(fc.double({ min: 0.05, max: 10, noNaN: true }), { minLength: 1, maxLength: 11 }),
    rises: fc.array(fc.oneof(fc.constant(0), fc.double({ min: 0, max: 50, noNaN: true })), { minLength: 11, maxLength: 11 }),
    down: fc.boolean(),
  })
  .map(({ gaps, rises, down }) => {
    let t = 0;
    let p = 0;
    return [{ t, p }, ...gaps.map((g, i) => ({ t: (t += g), p: (p += (down ? -1 : 1) * rises[i]!) }))];
  });

const shape = fc.double({ min: -1, max: 1, noNaN: true });
const RULES: readonly TangentRule[] = ['uniform', 'time-scaled', 'monotone', 'auto-clamped', 'flat', { rule: 'cardinal', tension: 0.3 }, { rule: 'kochanek-bartels', tension: 0.2, continuity: -0.4, bias: 0.6 }];

/** The value control points of every segment, exact, as strings. */
const exactControls = (s: Spline) =>
  Array.from({ length: s.segmentCount }, (_, i) => s.lookupExact((s.keys[i]!.t + s.keys[i + 1]!.t) / 2).controls.map(String));

/** The formulas, in the test: p with a missing neighbour being the end key. */
const valueAt = (keys: readonly Key[], j: number) => keys[Math.min(Math.max(j, 0), keys.length - 1)]!.p;

describe('tension 0 and TCB 0, 0, 0 are the lecture’s rule (property, exact)', () => {
  it('cardinal with tension 0, Kochanek-Bartels with T = C = B = 0, and keys with tcb [0, 0, 0]', () => {
    fc.assert(
      fc.property(keySet.filter((k) => k.length > 1), (keys) => {
        const lecture = exactControls(createSpline(keys));
        expect(exactControls(createSpline(keys, { tangents: { rule: 'cardinal', tension: 0 } }))).toEqual(lecture);
        expect(exactControls(createSpline(keys, { tangents: { rule: 'kochanek-bartels', tension: 0, continuity: 0, bias: 0 } }))).toEqual(lecture);
        expect(exactControls(createSpline(keys.map((k) => ({ ...k, tcb: [0, 0, 0] as const }))))).toEqual(lecture);
      }),
      { numRuns: 150 },
    );
  });
});

describe('cardinal and TCB against the issue’s formulas, computed here', () => {
  it('cardinal: b1 = p_i + (1 − c)(p_{i+1} − p_{i−1})/6, b2 = p_{i+1} − (1 − c)(p_{i+2} − p_i)/6', () => {
    fc.assert(
      fc.property(keySet.filter((k) => k.length > 1), shape, (keys, c) => {
        const s = createSpline(keys, { tangents: { rule: 'cardinal', tension: c } });
        for (let i = 0; i < s.segmentCount; i++) {
          const [, b1, b2] = s.controls(i) as number[];
          expect(b1).toBeCloseTo(valueAt(keys, i) + ((1 - c) * (valueAt(keys, i + 1) - valueAt(keys, i - 1))) / 6, 9);
          expect(b2).toBeCloseTo(valueAt(keys, i + 1) - ((1 - c) * (valueAt(keys, i + 2) - valueAt(keys, i))) / 6, 9);
        }
      }),
    );
  });

  it('Kochanek-Bartels: b1 = p_i + d⁺_i/3 and b2 = p_{i+1} − d⁻_{i+1}/3 with the issue’s d⁺ and d⁻', () => {
    fc.assert(
      fc.property(keySet.filter((k) => k.length > 1), shape, shape, shape, (keys, T, C, B) => {
        const s = createSpline(keys, { tangents: { rule: 'kochanek-bartels', tension: T, continuity: C, bias: B } });
        const dOut = (i: number) =>
          (((1 - T) * (1 + B) * (1 + C)) / 2) * (valueAt(keys, i) - valueAt(keys, i - 1)) +
          (((1 - T) * (1 - B) * (1 - C)) / 2) * (valueAt(keys, i + 1) - valueAt(keys, i));
        const dIn = (i: number) =>
          (((1 - T) * (1 + B) * (1 - C)) / 2) * (valueAt(keys, i) - valueAt(keys, i - 1)) +
          (((1 - T) * (1 - B) * (1 + C)) / 2) * (valueAt(keys, i + 1) - valueAt(keys, i));
        for (let i = 0; i < s.segmentCount; i++) {
          const [, b1, b2] = s.controls(i) as number[];
          expect(b1).toBeCloseTo(valueAt(keys, i) + dOut(i) / 3, 9);
          expect(b2).toBeCloseTo(valueAt(keys, i + 1) - dIn(i + 1) / 3, 9);
        }
      }),
    );
  });
});

describe('no overshoot', () => {
  /** How far segment i, sampled, leaves the range of its two keys. */
  const overshoot = (s: Spline, i: number) => {
    const [a, b] = [s.keys[i]!, s.keys[i + 1]!];
    const [lo, hi] = [Math.min(a.p, b.p), Math.max(a.p, b.p)];
    let worst = 0;
    for (let k = 1; k < 64; k++) {
      const p = s.evaluate(a.t + ((b.t - a.t) * k) / 64);
      worst = Math.max(worst, lo - p, p - hi);
    }
    return worst;
  };
  const tolerance = (s: Spline) => 1e-9 * Math.max(1, ...s.keys.map((k) => Math.abs(k.p)));

  it('monotone and auto-clamped stay within each segment’s keys on monotone keys, and stay monotone', () => {
    fc.assert(
      fc.property(monotoneKeys, (keys) => {
        for (const tangents of ['monotone', 'auto-clamped'] as const) {
          const s = createSpline(keys, { tangents });
          for (let i = 0; i < s.segmentCount; i++) expect(overshoot(s, i)).toBeLessThanOrEqual(tolerance(s));
          const up = keys.at(-1)!.p >= keys[0]!.p;
          for (const k of keys.slice(1, -1)) expect(up ? s.derivative(k.t) >= -tolerance(s) : s.derivative(k.t) <= tolerance(s)).toBe(true);
        }
      }),
    );
  });

  it('auto-clamped never leaves a segment’s two keys, on any keys (every control point lies between them)', () => {
    fc.assert(
      fc.property(keySet.filter((k) => k.length > 1), (keys) => {
        const s = createSpline(keys, { tangents: 'auto-clamped' });
        for (let i = 0; i < s.segmentCount; i++) expect(overshoot(s, i)).toBeLessThanOrEqual(tolerance(s));
      }),
    );
  });

  it('the lecture’s rule does overshoot the issue’s keys 0:0, 1:0, 2:10, 3:10; monotone and auto-clamped do not', () => {
    const keys = [{ t: 0, p: 0 }, { t: 1, p: 0 }, { t: 2, p: 10 }, { t: 3, p: 10 }];
    // Segment 0: b = 0, 0, 0 − 10/6, 0: below 0 in the middle.
    expect(createSpline(keys).evaluate(0.5)).toBeCloseTo(-5 / 8, 12);
    for (const tangents of ['monotone', 'auto-clamped'] as const) {
      const s = createSpline(keys, { tangents });
      expect(s.evaluate(0.5)).toBe(0);
      expect(s.evaluate(2.5)).toBe(10);
    }
  });
});

describe('handles', () => {
  it('aligned handles are C1: one slope dp/dt on both sides of the key, whatever the weights (property)', () => {
    const weight = fc.option(fc.double({ min: 0.05, max: 0.95, noNaN: true }), { nil: undefined });
    fc.assert(
      fc.property(
        keySet.filter((k) => k.length > 2),
        fc.array(fc.record({ slope: fc.double({ min: -20, max: 20, noNaN: true }), wIn: weight, wOut: weight }), { minLength: 10, maxLength: 10 }),
        (keys, handles) => {
          const withHandles: Key[] = keys.map((k, i) => ({
            ...k,
            handles: 'aligned' as const,
            in: { slope: handles[i]!.slope, ...(handles[i]!.wIn === undefined ? {} : { weight: handles[i]!.wIn }) },
            out: { slope: handles[i]!.slope, ...(handles[i]!.wOut === undefined ? {} : { weight: handles[i]!.wOut }) },
          }));
          const s = createSpline(withHandles);
          for (const join of s.continuity()) expect(['C1', 'C2']).toContain(join.order);
          for (let i = 1; i < keys.length - 1; i++) {
            expect(s.derivative(keys[i]!.t, 'left')).toBeCloseTo(handles[i]!.slope, 8);
            expect(s.derivative(keys[i]!.t, 'right')).toBeCloseTo(handles[i]!.slope, 8);
          }
        },
      ),
    );
  });
});

describe('withKey for every rule and per-key mode (property)', () => {
  const mode = fc.constantFrom<Partial<Key>>(
    {},
    { interpolation: 'constant' },
    { interpolation: 'linear' },
    { tcb: [0.5, -0.25, 0.75] },
    { out: { slope: 1.5 } },
    { handles: 'broken', in: { slope: -1 }, out: { slope: 2, weight: 0.6 } },
  );

  it('withKey(i, k), k moved in time and value with new fields, equals createSpline of the changed keys, bit for bit', () => {
    fc.assert(
      fc.property(
        keySet,
        fc.constantFrom(...RULES),
        fc.array(mode, { minLength: 10, maxLength: 10 }),
        fc.nat(),
        fc.integer({ min: -5000, max: 5000 }),
        mode,
        fc.double({ min: 0.01, max: 0.99, noNaN: true }),
        (keys, tangents, modes, at, p, newMode, f) => {
          const withModes = keys.map((k, i) => ({ ...k, ...modes[i] }));
          const i = at % keys.length;
          // The new key brings its own fields, as withKey takes them (none of the old key's).
          const lo = i > 0 ? keys[i - 1]!.t : keys[i]!.t - 1;
          const hi = i < keys.length - 1 ? keys[i + 1]!.t : keys[i]!.t + 1;
          const moved = { ...newMode, t: lo + f * (hi - lo), p: p / 100 };
          const changed = withModes.map((k, j) => (j === i ? moved : k));
          const a = createSpline(withModes, { tangents }).withKey(i, moved);
          const b = createSpline(changed, { tangents });
          expect(a.keys).toEqual(b.keys);
          for (let s = 0; s < b.segmentCount; s++) expect(a.controls(s)).toEqual(b.controls(s));
          const span = Math.max(1, b.end - b.start);
          for (let k = -10; k <= 110; k += 3) {
            const t = b.start + (span * k) / 100;
            expect(a.evaluate(t)).toBe(b.evaluate(t));
            expect(a.derivative(t)).toBe(b.derivative(t));
          }
        },
      ),
      { numRuns: 300 },
    );
  });
});
