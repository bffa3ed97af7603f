import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Key, createSpline } from '../../src/spline/index.ts';

const value = fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true });
const gap = fc.double({ min: 0.05, max: 10, noNaN: true, noDefaultInfinity: true });
const interpolation = fc.constantFrom('linear' as const, 'catmull-rom' as const);
const extrapolation = fc.constantFrom('clamp' as const, 'extrapolate' as const);

/** 2..12 keys with strictly increasing times and random gaps. */
const keySet = fc
  .record({ start: fc.double({ min: -50, max: 50, noNaN: true }), gaps: fc.array(gap, { minLength: 1, maxLength: 11 }), values: fc.array(value, { minLength: 12, maxLength: 12 }) })
  .map(({ start, gaps, values }) => {
    const keys: Key[] = [{ t: start, p: values[0] as number }];
    let t = start;
    gaps.forEach((g, i) => {
      t += g;
      keys.push({ t, p: values[i + 1] as number });
    });
    return keys;
  });

/** A time in and around the keys' range. */
const timeIn = (keys: Key[]) => {
  const a = (keys[0] as Key).t;
  const b = (keys[keys.length - 1] as Key).t;
  const span = b - a;
  return fc.double({ min: a - span, max: b + span, noNaN: true });
};

const close = (a: number, b: number, scale = 1) => Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(scale));

describe('properties over random key sets', () => {
  it('passes through every key', () => {
    fc.assert(
      fc.property(keySet, interpolation, (keys, interp) => {
        const s = createSpline(keys, { interpolation: interp });
        // === rather than Object.is: a key stored as −0 may come back as +0.
        for (const k of keys) expect(s.evaluate(k.t) === k.p).toBe(true);
      }),
    );
  });

  it('lookup: the interval contains t, u ∈ [0, 1], p equals evaluate(t)', () => {
    fc.assert(
      fc.property(
        keySet.chain((keys) => fc.tuple(fc.constant(keys), timeIn(keys), interpolation, extrapolation)),
        ([keys, t, interp, extra]) => {
          const s = createSpline(keys, { interpolation: interp, extrapolation: extra });
          const lookup = s.lookup(t);
          expect(lookup.u).toBeGreaterThanOrEqual(0);
          expect(lookup.u).toBeLessThanOrEqual(1);
          if (lookup.region === 'inside') {
            expect(lookup.t0).toBeLessThanOrEqual(t);
            expect(t).toBeLessThanOrEqual(lookup.t1);
            expect(lookup.t0).toBe(keys[lookup.segment]?.t);
            expect(lookup.t1).toBe(keys[lookup.segment + 1]?.t);
          } else {
            expect(lookup.region).toBe(t < (keys[0] as Key).t ? 'before' : 'after');
          }
          expect(lookup.p).toBe(s.evaluate(t));
          // Step 4 is the Bernstein mix of step 3's controls (plus the end slope outside).
          const mix = lookup.controls.reduce((sum, b, k) => sum + b * (lookup.weights[k] as number), 0);
          const end = lookup.region === 'before' ? lookup.t0 : lookup.t1;
          const expected = mix + (lookup.slope ?? 0) * (lookup.region === 'inside' ? 0 : t - end);
          expect(close(lookup.p, expected, 100 + Math.abs(t) * 100)).toBe(true);
        },
      ),
    );
  });

  it('Catmull-Rom with uniform times is C1 at interior keys', () => {
    fc.assert(
      fc.property(fc.array(value, { minLength: 3, maxLength: 12 }), gap, (values, dt) => {
        const s = createSpline({ values, dt });
        for (let i = 1; i < values.length - 1; i++) {
          const left = s.derivative(i * dt, 'left');
          const right = s.derivative(i * dt, 'right');
          expect(close(left, right, 1000 / dt)).toBe(true);
        }
      }),
    );
  });

  it('linear is C0 with a derivative jump equal to the difference of the neighbouring slopes', () => {
    fc.assert(
      fc.property(keySet, (keys) => {
        const s = createSpline(keys, { interpolation: 'linear' });
        for (let i = 1; i < keys.length - 1; i++) {
          const [a, b, c] = [keys[i - 1] as Key, keys[i] as Key, keys[i + 1] as Key];
          const jump = (c.p - b.p) / (c.t - b.t) - (b.p - a.p) / (b.t - a.t);
          expect(close(s.derivative(b.t, 'right') - s.derivative(b.t, 'left'), jump, 4000)).toBe(true);
          const report = s.continuity()[i - 1];
          expect(report?.key).toBe(i);
          expect(close(report?.slopeJump ?? Number.NaN, jump, 4000)).toBe(true);
          expect(Math.abs(report?.valueJump ?? 1)).toBeLessThan(1e-9);
        }
      }),
    );
  });

  it('clamp holds the end values outside the keys', () => {
    fc.assert(
      fc.property(keySet, interpolation, fc.double({ min: 1e-6, max: 1e6, noNaN: true }), (keys, interp, d) => {
        const s = createSpline(keys, { interpolation: interp });
        expect(s.evaluate((keys[0] as Key).t - d)).toBe((keys[0] as Key).p);
        expect(s.evaluate((keys[keys.length - 1] as Key).t + d)).toBe((keys[keys.length - 1] as Key).p);
      }),
    );
  });

  it("extrapolate is continuous at the ends and follows the curve's own end slope", () => {
    fc.assert(
      fc.property(keySet, interpolation, fc.double({ min: 1e-3, max: 100, noNaN: true }), (keys, interp, d) => {
        const s = createSpline(keys, { interpolation: interp, extrapolation: 'extrapolate' });
        const first = keys[0] as Key;
        const last = keys[keys.length - 1] as Key;
        const startSlope = s.derivative(first.t);
        const endSlope = s.derivative(last.t);
        expect(s.lookup(first.t - d).slope).toBe(startSlope);
        expect(s.lookup(last.t + d).slope).toBe(endSlope);
        expect(close(s.evaluate(first.t - d), first.p - startSlope * d, 1e4)).toBe(true);
        expect(close(s.evaluate(last.t + d), last.p + endSlope * d, 1e4)).toBe(true);
        const eps = 1e-9;
        expect(Math.abs(s.evaluate(first.t - eps) - first.p)).toBeLessThanOrEqual(Math.abs(startSlope) * eps * 1.001 + 1e-12);
        expect(Math.abs(s.evaluate(last.t + eps) - last.p)).toBeLessThanOrEqual(Math.abs(endSlope) * eps * 1.001 + 1e-12);
      }),
    );
  });

  it('uniform and explicit forms of the same keys agree', () => {
    fc.assert(
      fc.property(
        fc.array(value, { minLength: 1, maxLength: 12 }),
        fc.double({ min: -10, max: 10, noNaN: true }),
        gap,
        interpolation,
        fc.double({ min: -0.5, max: 1.5, noNaN: true }),
        (values, t0, dt, interp, f) => {
          const uniform = createSpline({ values, start: t0, dt }, { interpolation: interp });
          const explicit = createSpline(values.map((p, i) => ({ t: t0 + i * dt, p })), { interpolation: interp });
          const t = t0 + f * (values.length - 1) * dt;
          expect(close(uniform.evaluate(t), explicit.evaluate(t), 1000)).toBe(true);
          expect(uniform.keys).toEqual(explicit.keys);
        },
      ),
    );
  });

  it('derivative matches a central difference inside segments', () => {
    fc.assert(
      fc.property(
        keySet,
        interpolation,
        fc.double({ min: 0.1, max: 0.9, noNaN: true }),
        fc.nat(),
        (keys, interp, f, pick) => {
          const s = createSpline(keys, { interpolation: interp });
          const i = pick % (keys.length - 1);
          const a = (keys[i] as Key).t;
          const b = (keys[i + 1] as Key).t;
          const t = a + f * (b - a);
          const h = (b - a) * 1e-5;
          const numeric = (s.evaluate(t + h) - s.evaluate(t - h)) / (2 * h);
          const second = (s.evaluate(t + h) - 2 * s.evaluate(t) + s.evaluate(t - h)) / (h * h);
          const scale = 200 / (b - a);
          expect(Math.abs(numeric - s.derivative(t))).toBeLessThan(1e-5 * Math.max(1, scale));
          expect(Math.abs(second - s.secondDerivative(t))).toBeLessThan(1e-1 * Math.max(1, scale * scale));
        },
      ),
    );
  });

  it('the exact trace agrees with the float trace on decimal keys', () => {
    const decimal = fc.integer({ min: -10000, max: 10000 }).map((n) => n / 100);
    fc.assert(
      fc.property(
        fc.uniqueArray(decimal, { minLength: 2, maxLength: 8 }),
        fc.array(decimal, { minLength: 8, maxLength: 8 }),
        decimal,
        interpolation,
        extrapolation,
        (times, values, t, interp, extra) => {
          const keys = [...times].sort((x, y) => x - y).map((tk, i) => ({ t: tk, p: values[i] as number }));
          const s = createSpline(keys, { interpolation: interp, extrapolation: extra });
          const exact = s.lookupExact(t);
          const float = s.lookup(t);
          expect(exact.segment).toBe(float.segment);
          expect(exact.region).toBe(float.region);
          expect(Math.abs(exact.u.toNumber() - float.u)).toBeLessThan(1e-12);
          expect(Math.abs(exact.p.toNumber() - float.p)).toBeLessThan(1e-9 * (1 + Math.abs(float.p)) * 1000);
        },
      ),
    );
  });

  it('uniform times typed as decimals land on the key in both traces', () => {
    fc.assert(
      fc.property(fc.integer({ min: 2, max: 40 }), fc.integer({ min: 1, max: 9 }), fc.nat(), (n, tenths, pick) => {
        const dt = tenths / 10;
        const values = Array.from({ length: n }, (_, i) => i * i);
        const s = createSpline({ values, dt });
        const i = pick % (n - 1);
        const t = Number((i * dt).toFixed(1));
        const float = s.lookup(t);
        expect(float.segment).toBe(i);
        expect(float.u).toBe(0);
        expect(s.lookupExact(t).segment).toBe(i);
        expect(s.evaluate(t)).toBe(i * i);
      }),
    );
  });
});

describe('time-scaled tangents', () => {
  it('are C1 in t on random uneven keys', () => {
    fc.assert(
      fc.property(keySet, (keys) => {
        const s = createSpline(keys, { tangents: 'time-scaled' });
        for (let i = 1; i < keys.length - 1; i++) {
          const t = (keys[i] as Key).t;
          expect(close(s.derivative(t, 'left'), s.derivative(t, 'right'), 4000)).toBe(true);
        }
        for (const join of s.continuity()) expect(['C1', 'C2']).toContain(join.order);
      }),
    );
  });

  it("equal the lecture's formula, ends included, when times are uniform", () => {
    fc.assert(
      fc.property(fc.array(value, { minLength: 2, maxLength: 12 }), fc.integer({ min: -5, max: 5 }), fc.integer({ min: 1, max: 5 }), (values, t0, dt) => {
        const lecture = createSpline({ values, start: t0, dt });
        const scaled = createSpline({ values, start: t0, dt }, { tangents: 'time-scaled' });
        for (let i = 0; i < lecture.segmentCount; i++) {
          const a = lecture.controls(i);
          const b = scaled.controls(i);
          a.forEach((x, k) => expect(close(x, b[k] as number, 100)).toBe(true));
          expect(lecture.lookupExact(t0 + (i + 0.5) * dt).controls.map(String)).toEqual(
            scaled.lookupExact(t0 + (i + 0.5) * dt).controls.map(String),
          );
        }
      }),
    );
  });
});
