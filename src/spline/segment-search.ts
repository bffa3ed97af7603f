import type { GuessMode } from './time-guess.ts';

/*
 * Step 1 of the lookup for explicit key times: the segment i with t_i ≤ t < t_{i+1}.
 *
 * A grid of m equal buckets over [origin, limit] answers it in O(1) for bounded spacing. The
 * bucket of t is b(t) = ⌊(t − origin)·scale⌋, and first[b] is the last key whose bucket is
 * before b (0 if none). b is monotone in t, so every key before first[b] lies before any t of
 * bucket b, and no key after first[b + 1] lies at or before it: segment(t) is in
 * [first[b], first[b + 1]], one segment when no key falls inside the bucket. With
 * BUCKETS_PER_SEGMENT buckets per segment, a spacing whose longest gap is R times its shortest
 * puts at most about R/BUCKETS_PER_SEGMENT + 1 keys in a bucket; any spacing at all is a binary
 * search over one bucket's keys, O(log n).
 */
export interface TimeGrid {
  readonly origin: number;
  /** Buckets per unit of time. */
  readonly scale: number;
  /** The latest time the grid covers: a key moved past it (or before origin) needs a new grid. */
  readonly limit: number;
  /** first[b] for b = 0 … m + 1: b = m is where t = limit can round to, m + 1 its upper bound. */
  readonly first: Int32Array;
  /** m over the segments, as asked for: a grid rebuilt (moveKey) keeps it. */
  readonly bucketsPerSegment: number;
}

export const BUCKETS_PER_SEGMENT = 2;

/**
 * Where the even-spacing guess goes first (guessMode 'even'), the grid only answers the few t that
 * neither the guess nor a neighbour holds: one bucket per 32 segments serves those with a short
 * search, at a 64th of the full grid's building (a tenth of a build of 10⁵ keys).
 */
export const SPARSE_BUCKETS_PER_SEGMENT = 1 / 32;

export function bucketOf(grid: TimeGrid, t: number): number {
  return ((t - grid.origin) * grid.scale) | 0;
}

/** The grid over times[0] … times[last], built in a pass over the keys and one over the buckets: O(n + m). */
export function timeGrid(times: Float64Array, bucketsPerSegment = BUCKETS_PER_SEGMENT): TimeGrid {
  const segments = Math.max(1, times.length - 1);
  const origin = times[0] as number;
  const limit = times[times.length - 1] as number;
  const m = Math.ceil(bucketsPerSegment * segments);
  let scale = m / (limit - origin);
  // A span so short that the scale overflows: one bucket, searched (b·scale stays below 2³¹ otherwise).
  if (!Number.isFinite(scale)) scale = 0;
  const first = new Int32Array(m + 2);
  if (m < segments) sparseFirst(first, times, origin, scale, segments);
  else {
    // first[b] = max{k : bucket(t_k) < b}: key k marks the bucket after its own, then a running
    // maximum. Two passes without a data-dependent branch; the one pass that filled each key's
    // buckets in an inner loop took 3–8× as long (its trip count, 0–3 for bounded spacing, mispredicted).
    for (let k = 1; k < segments; k++) first[((((times[k] as number) - origin) * scale) | 0) + 1] = k;
    let run = 0;
    for (let b = 0; b < first.length; b++) {
      run = Math.max(run, first[b] as number);
      first[b] = run;
    }
  }
  return { origin, scale, limit, first, bucketsPerSegment };
}

/**
 * first[b] for fewer buckets than keys: keys 1 … k − 1 are the ones in buckets before b, so first[b]
 * is k − 1 for the first key k (≥ 1) at or after bucket b. It is looked for where the last bucket's
 * count of keys puts it, and walked to from there: a few reads per bucket of about 32 keys, where
 * the pass over every key took a build of 10⁵ keys 0.19 ms. Each walk back is at most the last
 * advance, so the whole stays O(n).
 */
function sparseFirst(first: Int32Array, times: Float64Array, origin: number, scale: number, segments: number): void {
  // Key `segments` (the last) stands for "none left".
  const before = (k: number, b: number): boolean => k < segments && ((((times[k] as number) - origin) * scale) | 0) < b;
  let k = 1;
  let advance = 0;
  for (let b = 0; b < first.length; b++) {
    let c = Math.min(segments, k + advance);
    if (before(c, b)) {
      do c++;
      while (before(c, b));
    } else {
      while (c > k && !before(c - 1, b)) c--;
    }
    advance = c - k;
    k = c;
    first[b] = k - 1;
  }
}

/** The grid step 1 falls back on after the first try guessMode chose: a sparse one behind the even guess. */
export function gridFor(times: Float64Array, mode: GuessMode): TimeGrid {
  return timeGrid(times, mode === 'even' ? SPARSE_BUCKETS_PER_SEGMENT : BUCKETS_PER_SEGMENT);
}

/**
 * The grid after key k moved from time `was` to times[k] (times already holds the new time, in
 * order): the buckets between its old and its new bucket change, nothing else. Returns a new
 * grid (the old one belongs to the spline withKey was called on), or a rebuilt one when the key
 * left the grid's span.
 */
export function moveKey(grid: TimeGrid, times: Float64Array, k: number, was: number): TimeGrid {
  const now = times[k] as number;
  if (now < grid.origin || now > grid.limit || grid.scale === 0) return timeGrid(times, grid.bucketsPerSegment);
  const first = grid.first.slice();
  const segments = Math.max(1, times.length - 1);
  const from = bucketOf(grid, was);
  const to = bucketOf(grid, now);
  // Moved earlier: key k is now the last key before buckets to+1 … from; later: key k − 1 is.
  if (to < from) first.fill(Math.min(k, segments - 1), to + 1, from + 1);
  else if (to > from) first.fill(Math.max(k - 1, 0), from + 1, to + 1);
  return { ...grid, first };
}

/**
 * The largest i in [lo, hi] with times[i] ≤ t, given times[lo] ≤ t < times[hi + 1]: a short walk
 * (a bucket of bounded spacing holds a few keys), then a binary search.
 */
export function searchBucket(times: Float64Array, t: number, lo: number, hi: number): number {
  for (let steps = 0; steps < 4; steps++) {
    if (lo >= hi || (times[lo + 1] as number) > t) return lo;
    lo++;
  }
  let above = hi + 1;
  while (above - lo > 1) {
    const mid = (lo + above) >>> 1;
    if ((times[mid] as number) <= t) lo = mid;
    else above = mid;
  }
  return lo;
}
