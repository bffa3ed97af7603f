import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Key, type Spline, bezier, createSpline } from '../../src/spline/index.ts';
import { type TimeGrid, bucketOf, moveKey, searchBucket, timeGrid } from '../../src/spline/segment-search.ts';
import { evenGuessHits, guessMode, timeGuess } from '../../src/spline/time-guess.ts';

/** first[b] by its definition: the last key (at most the last segment) whose bucket is before b, else 0. */
function firstByDefinition(grid: TimeGrid, times: Float64Array, b: number): number {
  let last = 0;
  for (let k = 0; k < Math.max(1, times.length - 1); k++) if (bucketOf(grid, times[k] as number) < b) last = k;
  return last;
}

function expectGridRight(grid: TimeGrid, times: Float64Array): void {
  for (let b = 0; b < grid.first.length; b++) expect(grid.first[b]).toBe(firstByDefinition(grid, times, b));
}

/** The segment step 1 must find, by a scan: t_i ≤ t < t_{i+1}, the last segment at the last key. */
function segmentByScan(keys: readonly Key[], t: number): number {
  let i = 0;
  while (i < keys.length - 2 && (keys[i + 1] as Key).t <= t) i++;
  return i;
}

/** Gaps of any spread: 10^−6 … 10^6, so neighbouring gaps differ by up to 10¹², as exponential spacing does. */
const gap = fc.double({ min: -6, max: 6, noNaN: true }).map((e) => 10 ** e);
const keySet = fc
  .record({
    start: fc.double({ min: -1000, max: 1000, noNaN: true }),
    gaps: fc.array(gap, { minLength: 1, maxLength: 40 }),
    values: fc.array(fc.double({ min: -100, max: 100, noNaN: true }), { minLength: 41, maxLength: 41 }),
  })
  .map(({ start, gaps, values }) => {
    const keys: Key[] = [{ t: start, p: values[0] as number }];
    gaps.forEach((g, i) => keys.push({ t: (keys[i] as Key).t + g, p: values[i + 1] as number }));
    return keys;
  })
  .filter((keys) => keys.every((k, i) => i === 0 || k.t > (keys[i - 1] as Key).t));
/** Near-even keyframe times, i ± 10 %: the even-spacing guess goes first for these (evenGuessHits ≥ 0.8). */
const nearEvenKeySet = fc
  .array(fc.tuple(fc.double({ min: -0.1, max: 0.1, noNaN: true }), fc.double({ min: -100, max: 100, noNaN: true })), { minLength: 2, maxLength: 40 })
  .map((pairs) => pairs.map(([jitter, p], i) => ({ t: i === 0 || i === pairs.length - 1 ? i : i + jitter, p })));
const options = fc.record({
  interpolation: fc.constantFrom('linear' as const, 'catmull-rom' as const),
  tangents: fc.constantFrom('uniform' as const, 'time-scaled' as const),
});

/** Step 1 and 4 checked against a scan: the segment holds t, and evaluate is that segment's Bezier at u. */
function expectFound(spline: Spline, keys: readonly Key[], t: number): void {
  const i = segmentByScan(keys, t);
  const lookup = spline.lookup(t);
  expect(lookup.segment).toBe(i);
  const t0 = (keys[i] as Key).t;
  const t1 = (keys[i + 1] as Key).t;
  expect(t0 <= t && (t < t1 || (i === keys.length - 2 && t === t1))).toBe(true);
  const expected = bezier(spline.controls(i), (t - t0) / (t1 - t0));
  const scale = 1 + spline.controls(i).reduce((m, b) => Math.max(m, Math.abs(b)), 0);
  expect(Math.abs(spline.evaluate(t) - expected)).toBeLessThanOrEqual(1e-9 * scale);
}

/** Times to try: random ones inside, every key, the float just below each key, and the two ends. */
function probeTimes(keys: readonly Key[], fractions: readonly number[]): number[] {
  const a = (keys[0] as Key).t;
  const b = (keys[keys.length - 1] as Key).t;
  const probes = fractions.map((f) => a + f * (b - a)).filter((t) => t >= a && t <= b);
  for (const k of keys) {
    probes.push(k.t);
    const below = k.t - Math.abs(k.t) * 2 ** -52 - Number.MIN_VALUE;
    if (below > a) probes.push(below);
  }
  return probes;
}

describe('step 1 for explicit times: the bucket grid', () => {
  it('by hand: keys at 0, 1, 1.5, 4 make 6 buckets of width 2/3 and first = 0, 0, 1, 2, 2, 2, 2, 2', () => {
    // Buckets ⌊1.5·t⌋: key 1 in bucket 1, key 2 (1.5) in bucket 2, key 3 (4) in bucket 6.
    const grid = timeGrid(Float64Array.of(0, 1, 1.5, 4));
    expect([grid.origin, grid.scale, grid.limit]).toEqual([0, 1.5, 4]);
    expect(Array.from(grid.first)).toEqual([0, 0, 1, 2, 2, 2, 2, 2]);
    // t = 1.2 is in bucket 1: first[1] = 0, first[2] = 1, so segment 0 or 1; t ≥ t_1 makes it 1.
    expect(searchBucket(Float64Array.of(0, 1, 1.5, 4), 1.2, 0, 1)).toBe(1);
    expect(searchBucket(Float64Array.of(0, 1, 1.5, 4), 0.9, 0, 1)).toBe(0);
  });

  it('by hand: key 1 of 0, 1, 3, 4 moved to 2.5 leaves bucket 1 for bucket 3, and buckets 2, 3 now start in segment 0', () => {
    const before = Float64Array.of(0, 1, 3, 4);
    const grid = timeGrid(before);
    // ⌊1.5·t⌋: keys in buckets 0, 1, 4, 6.
    expect(Array.from(grid.first)).toEqual([0, 0, 1, 1, 1, 2, 2, 2]);
    const after = Float64Array.of(0, 2.5, 3, 4); // key 1 now in bucket ⌊3.75⌋ = 3
    const moved = moveKey(grid, after, 1, 1);
    expect(Array.from(moved.first)).toEqual([0, 0, 0, 0, 1, 2, 2, 2]);
    expect(Array.from(grid.first)).toEqual([0, 0, 1, 1, 1, 2, 2, 2]); // the old spline's grid is untouched
    // The last key moved past the grid's end (4 → 5): a new grid over [0, 5], 6/5 buckets per unit.
    const rebuilt = moveKey(moved, Float64Array.of(0, 2.5, 3, 5), 3, 4);
    expect([rebuilt.origin, rebuilt.scale, rebuilt.limit]).toEqual([0, 1.2, 5]);
  });

  it('first[b] is the last key before bucket b for keys of any spread, at 2 buckets a segment and at 1 per 4 or per 32 (the even guess’s), and stays so after any moves (property)', () => {
    fc.assert(
      fc.property(keySet, fc.constantFrom(2, 1 / 4, 1 / 32), fc.array(fc.tuple(fc.nat(), fc.double({ min: -0.5, max: 1.5, noNaN: true })), { maxLength: 30 }), (keys, density, moves) => {
        const times = Float64Array.from(keys, (k) => k.t);
        let grid = timeGrid(times, density);
        expect(grid.first.length).toBe(Math.ceil(density * (times.length - 1)) + 2);
        expectGridRight(grid, times);
        for (const [n, f] of moves) {
          const k = n % times.length;
          // Inside the neighbours, or up to half a span outside for the end keys (which can leave the grid).
          const span = (times[times.length - 1] as number) - (times[0] as number);
          const lo = k > 0 ? (times[k - 1] as number) : (times[0] as number) - span;
          const hi = k < times.length - 1 ? (times[k + 1] as number) : (times[k] as number) + span;
          const t = k > 0 && k < times.length - 1 ? lo + Math.min(Math.max(f, 0.01), 0.99) * (hi - lo) : lo + f * (hi - lo) * 0.5;
          if (!(t > (k > 0 ? (times[k - 1] as number) : -Infinity) && t < (k < times.length - 1 ? (times[k + 1] as number) : Infinity))) continue;
          const was = times[k] as number;
          times[k] = t;
          grid = moveKey(grid, times, k, was);
          expect(grid.bucketsPerSegment).toBe(density);
          expectGridRight(grid, times);
        }
      }),
      { numRuns: 200 },
    );
  });

  it('the sparse grid (1 bucket per 32 segments) over 300 … 3,000 keys with runs of short and long gaps: first[b] is the last key before bucket b (property)', () => {
    // Runs of up to 200 gaps of one length, 10⁻³ … 10³: buckets empty, buckets of one key, and buckets
    // of hundreds, each after buckets of other counts, for the walk from the last bucket's count.
    const runs = fc.array(fc.tuple(fc.integer({ min: 1, max: 200 }), fc.double({ min: -3, max: 3, noNaN: true })), { minLength: 1, maxLength: 30 });
    fc.assert(
      fc.property(fc.integer({ min: 300, max: 3000 }), runs, (n, spec) => {
        const gaps: number[] = [];
        while (gaps.length < n - 1) for (const [length, e] of spec) for (let j = 0; j < length && gaps.length < n - 1; j++) gaps.push(10 ** e);
        const times = new Float64Array(n);
        for (let i = 1; i < n; i++) times[i] = (times[i - 1] as number) + (gaps[i - 1] as number);
        expectGridRight(timeGrid(times, 1 / 32), times);
      }),
      { numRuns: 40 },
    );
  });

  it('the segment found holds t (t_i ≤ t < t_{i+1}, the last one at the last key) for keys of any spread (property)', () => {
    fc.assert(
      fc.property(keySet, options, fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 20, maxLength: 20 }), (keys, opts, fractions) => {
        const spline = createSpline(keys, opts);
        for (const t of probeTimes(keys, fractions)) expectFound(spline, keys, t);
      }),
      { numRuns: 200 },
    );
  });

  it('a sorted sweep, then a jump back and a sweep again, finds the segment holding each t (the path that walks on from the last segment; property)', () => {
    fc.assert(
      fc.property(keySet, options, fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 20, maxLength: 60 }), (keys, opts, fractions) => {
        const spline = createSpline(keys, opts);
        // Every key, the float below each, and the random times, in time order: most steps stay in
        // the segment or move to the next, some skip several (a long gap's keys, a dense cluster).
        const sweep = probeTimes(keys, fractions).sort((a, b) => a - b);
        for (const t of sweep) expectFound(spline, keys, t);
        for (const t of sweep.slice(sweep.length >> 1)) expectFound(spline, keys, t);
        for (const t of sweep.reverse()) expectFound(spline, keys, t);
      }),
      { numRuns: 200 },
    );
  });

  it('by hand: the even-spacing guess is right for all of 0, 1, 2 and for 1.5 of the 2 time units of 0, 0.5, 2', () => {
    expect(evenGuessHits(Float64Array.of(0, 1, 2))).toBe(1);
    // Guess cells [0, 1) and [1, 2); segments [0, 0.5) and [0.5, 2) overlap them by 0.5 and 1.
    expect(evenGuessHits(Float64Array.of(0, 0.5, 2))).toBe(0.75);
  });

  it.each([
    ['keys of any spread (the grid first)', keySet],
    ['near-even keys (the guess first)', nearEvenKeySet],
  ])('after random withKey moves the segment found still holds t, ends included: %s (property)', (_name, keysArbitrary) => {
    const move = fc.tuple(fc.nat(), fc.double({ min: 0.01, max: 0.99, noNaN: true }), fc.double({ min: -100, max: 100, noNaN: true }));
    fc.assert(
      fc.property(keysArbitrary.filter((k) => k.length >= 2), options, fc.array(move, { minLength: 1, maxLength: 25 }), fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 20, maxLength: 20 }), (keys, opts, moves, fractions) => {
        let spline = createSpline(keys, opts);
        const now = keys.slice();
        for (const [n, f, p] of moves) {
          const i = n % now.length;
          const span = (now[now.length - 1] as Key).t - (now[0] as Key).t;
          // End keys move out as far as a whole span (past the grid) or in towards their neighbour.
          const lo = i > 0 ? (now[i - 1] as Key).t : (now[0] as Key).t - span;
          const hi = i < now.length - 1 ? (now[i + 1] as Key).t : (now[i] as Key).t + span;
          const t = lo + f * (hi - lo);
          if (!((i === 0 || t > (now[i - 1] as Key).t) && (i === now.length - 1 || t < (now[i + 1] as Key).t))) continue;
          now[i] = { t, p };
          spline = spline.withKey(i, now[i] as Key);
          for (const probe of probeTimes(now, fractions.slice(0, 5))) expectFound(spline, now, probe);
        }
        for (const probe of probeTimes(now, fractions)) expectFound(spline, now, probe);
      }),
      { numRuns: 100 },
    );
  });

  it('by hand: even keys with ten squeezed into one time unit keep the even guess first, and the sparse grid finds the t it misses by 4 segments', () => {
    // Keys at t = i, except keys 40 … 49 at 39.1 … 40.0: the even guess (⌊t⌋) is wrong on [39, 50), 11 % of the span.
    const keys: Key[] = Array.from({ length: 101 }, (_, i) => ({ t: i >= 40 && i <= 49 ? 39 + (i - 39) / 10 : i, p: i % 5 }));
    const times = Float64Array.from(keys, (k) => k.t);
    expect(guessMode(times, timeGuess(times))).toBe('even');
    const spline = createSpline(keys, { interpolation: 'linear' });
    // t = 45 lies in segment 49 ([40, 50)), four past the guess's 45: linear from p = 4 to p = 0.
    expect(spline.lookup(45)).toMatchObject({ segment: 49, u: 0.5 });
    expect(spline.evaluate(45)).toBe(2);
    for (const t of probeTimes(keys, Array.from({ length: 200 }, (_, k) => k / 200))) expectFound(spline, keys, t);
  });

  it('exponential spacing, 3,000 keys with gaps doubling every 75 keys: every key and the midpoints between them', () => {
    // Half the keys fall in the grid's first bucket, where step 1 is a binary search.
    const keys: Key[] = [];
    let t = 0;
    for (let i = 0; i < 3000; i++) {
      keys.push({ t, p: (i % 7) - 3 });
      t += 2 ** (i / 75);
    }
    const spline = createSpline(keys, { interpolation: 'linear' });
    for (let i = 0; i + 1 < keys.length; i++) {
      const a = keys[i] as Key;
      const b = keys[i + 1] as Key;
      expect(spline.lookup(a.t).segment).toBe(i);
      const mid = (a.t + b.t) / 2;
      expect(spline.lookup(mid).segment).toBe(i);
      // Linear, halfway: the mean of the two values.
      expect(spline.evaluate(mid)).toBeCloseTo((a.p + b.p) / 2, 9);
    }
    expect(spline.lookup((keys[2999] as Key).t)).toMatchObject({ segment: 2998, u: 1 });
  });
});
