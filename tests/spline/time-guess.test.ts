import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Key, createSpline } from '../../src/spline/index.ts';
import { MAX_KNOTS, SEGMENTS_PER_KNOT, evenGuessHits, guessHits, guessMode, guessOf, moveGuessKey, timeGuess } from '../../src/spline/time-guess.ts';

/** x(τ) by its definition: i + (τ − t_i)/(t_{i+1} − t_i) in the segment holding τ, found by a scan. */
function indexByDefinition(times: Float64Array, tau: number): number {
  let i = 0;
  while (i < times.length - 2 && (times[i + 1] as number) <= tau) i++;
  return i + (tau - (times[i] as number)) / ((times[i + 1] as number) - (times[i] as number));
}

/** The same x(τ), its segment found by bisection (for 10⁶ keys). */
function indexByDefinitionFast(times: Float64Array, tau: number): number {
  let lo = 0;
  let hi = times.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if ((times[mid] as number) <= tau) lo = mid;
    else hi = mid;
  }
  return lo + (tau - (times[lo] as number)) / ((times[lo + 1] as number) - (times[lo] as number));
}

function segmentByScan(times: Float64Array, t: number): number {
  let i = 0;
  while (i < times.length - 2 && (times[i + 1] as number) <= t) i++;
  return i;
}

/** n keys from gaps, times from 0. */
const fromGaps = (n: number, gap: (i: number) => number): Float64Array => {
  const times = new Float64Array(n);
  for (let i = 1; i < n; i++) times[i] = (times[i - 1] as number) + gap(i - 1);
  return times;
};
const clustered = (n: number) => fromGaps(n, (i) => (i < n / 4 || i >= (3 * n) / 4 ? 1.8 : 0.2));
const geometric = (n: number) => fromGaps(n, (i) => 10 ** (i / (n - 2)));

/** Keys whose gaps vary smoothly by up to 10× along the span, 100 … 600 of them. */
const smoothTimes = fc
  .record({ n: fc.integer({ min: 100, max: 600 }), spread: fc.double({ min: 1, max: 10, noNaN: true }), phase: fc.double({ min: 0, max: 6.28, noNaN: true }) })
  .map(({ n, spread, phase }) => fromGaps(n, (i) => 1 + ((spread - 1) / 2) * (1 + Math.sin(phase + (6 * i) / n))));

describe('time-guess: the model of the keys’ times that step 1 tries first', () => {
  it('by hand: keys 0, 1, 3 (one knot cell): the model is the even guess x = 2t/3, so t = 1.4 guesses segment 0 and t = 1.6 segment 1', () => {
    const times = Float64Array.of(0, 1, 3);
    const guess = timeGuess(times);
    expect(Array.from(guess.knots)).toEqual([0, 2, 2]);
    expect(guess.scale).toBe(1 / 3);
    expect(guessOf(guess, 1.4, 2)).toBe(0);
    expect(guessOf(guess, 1.6, 2)).toBe(1);
  });

  it('the end knots are x(τ_k) by its definition, τ_k = origin + k/scale; an inner one is moved towards the bend by 0.75 of the chord’s miss halfway, the smaller of its two cells’ (property)', () => {
    fc.assert(
      fc.property(smoothTimes, (times) => {
        const guess = timeGuess(times);
        const count = guess.knots.length - 2;
        expect(count).toBe(Math.min(MAX_KNOTS, Math.ceil((times.length - 1) / SEGMENTS_PER_KNOT)));
        const x = (k: number) => indexByDefinition(times, guess.origin + k / guess.scale);
        // The chord over cell [k, k + 1] against x halfway along it.
        const miss = (k: number) => x(k + 0.5) - (x(k) + x(k + 1)) / 2;
        expect(guess.knots[0]).toBe(0);
        for (let k = 1; k < count; k++) {
          const [before, after] = [miss(k - 1), miss(k)];
          const bend = before * after <= 0 ? 0 : Math.sign(before) * Math.min(Math.abs(before), Math.abs(after));
          expect(guess.knots[k]).toBeCloseTo(x(k) + 0.75 * bend, 8);
        }
        expect(guess.knots[count]).toBe(times.length - 1);
        expect(guess.knots[count + 1]).toBe(times.length - 1);
      }),
      { numRuns: 60 },
    );
  });

  it('by hand: 64 segments, the first 32 of length 1 and the rest of length 3: the one inner knot sits at the kink, where the cells bend opposite ways, and stays x(τ_1) = 40', () => {
    // Span 32 + 96 = 128, two cells of 64: τ_1 = 64 is 32 past the kink at t = 32, x = 32 + 32/3.
    // Cell 0: x(32) = 32 halfway, the chord (0 + 42.67)/2 = 21.33 below it; cell 1: x(96) = 53.33, the chord (42.67 + 64)/2 = 53.33: straight.
    const times = fromGaps(65, (i) => (i < 32 ? 1 : 3));
    const guess = timeGuess(times);
    expect(guess.knots.length).toBe(4);
    expect(guess.knots[1]).toBeCloseTo(32 + 32 / 3, 12);
  });

  it('geometric gaps growing 10× over 10⁶ keys (4096 knots, 244 segments a cell): the shifted knots name t’s segment for over 99 % of the span, chords through x(τ_k) for under 98.5 %', () => {
    const n = 1_000_000;
    const times = geometric(n);
    const guess = timeGuess(times);
    expect(guess.knots.length).toBe(MAX_KNOTS + 2);
    const onCurve = { ...guess, knots: Float64Array.from(guess.knots, (_, k) => (k > MAX_KNOTS ? n - 1 : indexByDefinitionFast(times, guess.origin + k / guess.scale))) };
    expect(guessHits(guess, times)).toBeGreaterThan(0.99);
    expect(guessHits(onCurve, times)).toBeLessThan(0.985);
  });

  it('clustered and geometric keys at 10³: the model is right for over 70 % of the span, the even guess is not, and step 1 tries the model', () => {
    for (const times of [clustered(1000), geometric(1000)]) {
      const guess = timeGuess(times);
      expect(guessHits(guess, times)).toBeGreaterThan(0.7);
      expect(guessMode(times, guess)).toBe('model');
    }
    // Near-even keys keep the even-spacing guess: two operations, no table.
    const nearEven = Float64Array.from({ length: 1000 }, (_, i) => (i === 0 || i === 999 ? i : i + 0.05 * Math.sin(i)));
    expect(guessMode(nearEven, timeGuess(nearEven))).toBe('even');
    // Gaps alternating 1 and 10: the model is right for about 0.59 of the span (and a neighbour for
    // the rest), and so is the even guess: of each pair's 11 units it names the short segment in the
    // first 5.5 and the long one after, right in 1 + 5.5 (13/22 = 0.59). The cheaper guess goes first.
    const alternating = fromGaps(1000, (i) => (i % 2 === 0 ? 1 : 10));
    expect(guessHits(timeGuess(alternating), alternating)).toBeCloseTo(0.59, 1);
    expect(evenGuessHits(alternating)).toBeCloseTo(13 / 22, 2);
    expect(guessMode(alternating, timeGuess(alternating))).toBe('even');
    // Gaps from 10⁻³ to 10³ in no order: no model of the density helps; the grid alone.
    const scattered = fromGaps(1000, (i) => 10 ** (3 * Math.sin(12.9898 * i)));
    expect(guessMode(scattered, timeGuess(scattered))).toBe('grid');
  });

  it('jitter of ±40 %: the even guess is right for under 80 % of the span, within a tenth of the model, and goes first', () => {
    // t_i = i + δ_i, δ_i = 0.4 sin(7i): ⌊t⌋ names t's segment unless t lies between i and t_i (δ_i > 0)
    // or between t_i and i (δ_i < 0), E|δ| = 0.8/π ≈ 0.25 of each unit: about 0.75 of the span.
    const jitter = Float64Array.from({ length: 1000 }, (_, i) => (i === 0 || i === 999 ? i : i + 0.4 * Math.sin(7 * i)));
    const guess = timeGuess(jitter);
    const even = evenGuessHits(jitter);
    expect(even).toBeLessThan(0.8);
    expect(even).toBeGreaterThan(0.7);
    expect(even).toBeGreaterThanOrEqual(guessHits(guess, jitter) - 0.1);
    expect(guessMode(jitter, guess)).toBe('even');
  });

  it(`at most MAX_KNOTS = ${MAX_KNOTS} knots, and the hit share is not fooled by samples between the same knots`, () => {
    // 32 · 4096 segments alternating 1 and 10: 4096 knots, as many as the hit share's samples. Samples at
    // one phase between knots all see the model at the same place in its pattern (0.94 measured so);
    // the model is right for about 0.59 of the span, as at 10³ keys.
    const n = SEGMENTS_PER_KNOT * MAX_KNOTS * 2 + 1;
    const alternating = fromGaps(n, (i) => (i % 2 === 0 ? 1 : 10));
    const guess = timeGuess(alternating);
    expect(guess.knots.length).toBe(MAX_KNOTS + 2);
    expect(guessHits(guess, alternating)).toBeCloseTo(0.59, 1);
  });

  it('a spline on model-first keys finds t_i ≤ t < t_{i+1} for random t, every key, the float below it and both ends (property)', () => {
    fc.assert(
      fc.property(smoothTimes, fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 20, maxLength: 20 }), (times, fractions) => {
        const keys: Key[] = Array.from(times, (t, i) => ({ t, p: Math.sin(3 * i) }));
        const spline = createSpline(keys);
        const end = times[times.length - 1] as number;
        const tries = [...fractions.map((f) => f * end), ...Array.from(times), ...Array.from(times, (t) => t - Math.abs(t) * 2 ** -52 - 5e-324)];
        for (const t of tries.filter((x) => x >= 0 && x <= end)) {
          const segment = segmentByScan(times, t);
          expect(spline.lookup(t).segment).toBe(segment);
          // evaluate (the hot path) agrees with the segment's own cubic.
          const a = times[segment] as number;
          const u = (t - a) / ((times[segment + 1] as number) - a);
          const [b0, b1, b2, b3] = spline.controls(segment) as [number, number, number, number];
          const s = 1 - u;
          expect(spline.evaluate(t)).toBeCloseTo(s * s * s * b0 + 3 * s * s * u * b1 + 3 * s * u * u * b2 + u * u * u * b3, 9);
        }
      }),
      { numRuns: 40 },
    );
  });

  it('withKey: the knots after moving an inner key are the knots of the moved keys built afresh (property)', () => {
    fc.assert(
      fc.property(smoothTimes, fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0.01, max: 0.99, noNaN: true }), (times, at, f) => {
        const k = 1 + Math.floor(at * (times.length - 3));
        const moved = times.slice();
        moved[k] = (times[k - 1] as number) + f * ((times[k + 1] as number) - (times[k - 1] as number));
        const updated = moveGuessKey(timeGuess(times), moved, k);
        const fresh = timeGuess(moved);
        expect(updated.origin).toBe(fresh.origin);
        expect(updated.scale).toBe(fresh.scale);
        fresh.knots.forEach((x, j) => expect(updated.knots[j]).toBeCloseTo(x, 9));
      }),
      { numRuns: 100 },
    );
  });
});
