import { searchBucket } from './segment-search.ts';

/*
 * Step 1's first try for explicit key times: the segment a coarse model of the keys' times gives.
 * The model is the key index as a function of time, x(t) (x(t_i) = i, linear between keys),
 * sampled at K + 1 evenly spaced knots τ_k = origin + k/scale and interpolated linearly between
 * them: guess(t) = ⌊x_k + f·(x_{k+1} − x_k)⌋ with k + f = (t − origin)·scale. Even spacing is the
 * case K = 1. Where the density changes, x bends and each chord lies to one side of it (below, for
 * gaps that grow): each inner knot is raised or lowered towards the curve (shiftedKnot). Clustered or geometric keys, whose density changes slowly, are modelled as well as
 * near-even ones by an even guess; the table is small (one Float64 per SEGMENTS_PER_KNOT segments),
 * so a right guess reads one segment record and nothing else from main memory. A wrong guess is
 * caught by the record's own times, and the bucket grid (segment-search.ts) answers instead.
 */
export interface TimeGuess {
  readonly origin: number;
  /** Knots per unit of time. */
  readonly scale: number;
  /** x at the knots (the inner ones shifted, shiftedKnot), K + 2 of them: the last one repeated, for a t that rounds onto knot K. */
  readonly knots: Float64Array;
}

export const SEGMENTS_PER_KNOT = 32;

/**
 * At most this many knots (32 KB), so the table stays in the first-level cache beside the records
 * random lookups read: at 10⁶ keys its 250 KB made every lookup wait on two loads from memory, not one.
 * A density that changes slowly is still modelled within a segment (x'' is small), and the rest
 * is the neighbours' and the grid's.
 */
export const MAX_KNOTS = 4096;

/**
 * What step 1 tries first: the segment an even spacing gives (near-even keyframe data, where it
 * is right for ≥ 80 % of the span and costs two operations), the model's (right for ≥ 50 %:
 * clustered, geometric, jittered keys at 10³ keys and more), or the grid alone.
 */
export type GuessMode = 'even' | 'model' | 'grid';

export function guessMode(times: Float64Array, guess: TimeGuess): GuessMode {
  const even = evenGuessHits(times);
  if (even >= 0.8) return 'even';
  const model = guessHits(guess, times);
  if (even >= 0.5 && even >= model - EVEN_MARGIN) return 'even';
  return model >= 0.5 ? 'model' : 'grid';
}

/**
 * The even guess goes first where it hits about as often as the model (jittered or alternating
 * keys, whose neighbours catch the rest): it saves the model's load of two knots per lookup, worth
 * more than a tenth of the lookups' neighbour branch (random lookups, jitter ±40 %, alternating
 * 1 and 10: 1.3–1.7× the floor reference, was 2.0–2.9× with the model first).
 */
const EVEN_MARGIN = 0.1;

/**
 * The first segment i ≥ from with t_{i+1} > τ (or the last segment): where a walk on from `from`
 * stops, walked to from segment `near` (the knots lie about 32 segments apart, and a walk from the
 * last knot's segment over every key took a build of 10⁵ keys 0.1 ms).
 */
function segmentFrom(times: Float64Array, tau: number, from: number, near: number): number {
  const last = times.length - 2;
  let i = Math.min(Math.max(near, from), last);
  if (i < last && (times[i + 1] as number) <= tau) {
    do i++;
    while (i < last && (times[i + 1] as number) <= tau);
    return i;
  }
  while (i > from && (times[i] as number) > tau) i--;
  return i;
}

/** x(τ), from segment `from` on (at or before τ's segment), looked for from segment `near`. */
function indexAt(times: Float64Array, tau: number, from: number, near = from): number {
  const i = segmentFrom(times, tau, from, near);
  const a = times[i] as number;
  const x = i + (tau - a) / ((times[i + 1] as number) - a);
  return Math.min(Math.max(x, i), i + 1);
}

/** The knots over times[0] … times[last] (at least two keys), in one walk: O(n). */
export function timeGuess(times: Float64Array): TimeGuess {
  const segments = times.length - 1;
  const origin = times[0] as number;
  const count = Math.min(MAX_KNOTS, Math.max(1, Math.ceil(segments / SEGMENTS_PER_KNOT)));
  let scale = count / ((times[segments] as number) - origin);
  // A span so short that the scale overflows: every t guesses segment 0.
  if (!Number.isFinite(scale)) scale = 0;
  const knots = new Float64Array(count + 2);
  let i = 0;
  // Each knot's segment is looked for as far on as the last knot's was: O(n) in all (a walk back is
  // at most the last advance), a few reads per knot for bounded spacing.
  let advance = 0;
  for (let k = 1; k < count && scale > 0; k++) {
    const x = indexAt(times, origin + k / scale, i, i + advance);
    knots[k] = x;
    const next = Math.min(x | 0, segments - 1);
    advance = next - i;
    i = next;
  }
  knots[count] = segments;
  knots[count + 1] = segments;
  if (count < 2) return { origin, scale, knots };
  // x halfway between each two knots, in a second walk of the same kind.
  const halves = new Float64Array(count);
  i = 0;
  advance = 0;
  for (let k = 0; k < count; k++) {
    const x = indexAt(times, origin + (k + 0.5) / scale, i, i + advance);
    halves[k] = x;
    const next = Math.min(x | 0, segments - 1);
    advance = next - i;
    i = next;
  }
  const shifted = knots.slice();
  for (let k = 1; k < count; k++) shifted[k] = shiftedKnot(knots[k - 1] as number, halves[k - 1] as number, knots[k] as number, halves[k] as number, knots[k + 1] as number, segments);
  return { origin, scale, knots: shifted };
}

/**
 * Inner knot k from x at knots k − 1, k, k + 1 and halfway between them. Where x bends, the chord
 * over a cell misses it by e(f) ≈ 4·m·f(1 − f), m the miss halfway, all to one side, so every
 * guess in the cell errs the same way. Moved by SHIFT·m, the chord crosses the curve and the share
 * of guesses off by a segment falls (geometric gaps at 10⁶ keys: 1.8 % → 0.7 %). m is the smaller
 * of the two cells' (the minmod of numerical schemes), and nothing where they bend opposite ways:
 * at a kink, e.g. clustered keys' edge, one cell bends and its straight neighbour stays exact.
 */
function shiftedKnot(xBefore: number, halfBefore: number, x: number, halfAfter: number, xAfter: number, segments: number): number {
  const before = halfBefore - (xBefore + x) / 2;
  const after = halfAfter - (x + xAfter) / 2;
  const m = before * after <= 0 ? 0 : Math.abs(before) < Math.abs(after) ? before : after;
  return Math.min(Math.max(x + SHIFT * m, 0), segments);
}

/**
 * Of the miss halfway: e(f) − SHIFT·m is then off by at most a quarter of m, and the guesses
 * off by a segment are the fewest near there (0.75 is e's median over the cell).
 */
const SHIFT = 0.75;

/** The guessed segment of t in [times[0], times[last]]: evaluate's arithmetic, for the tests and the hit count. */
export function guessOf(guess: TimeGuess, t: number, segments: number): number {
  const y = (t - guess.origin) * guess.scale;
  const k = y | 0;
  const x0 = guess.knots[k] as number;
  const i = (x0 + (y - k) * ((guess.knots[k + 1] as number) - x0)) | 0;
  return i < segments ? i : segments - 1;
}

/** How much of the span the model's guess gets right (hitShare). */
export function guessHits(guess: TimeGuess, times: Float64Array): number {
  return hitShare(times, guess);
}

/**
 * How much of the span the even-spacing guess ⌊(t − t_0)/h⌋, h = span/segments, gets right
 * (hitShare). Near-even keyframe data scores about 0.9; there the guess costs one read where
 * the model costs three.
 */
export function evenGuessHits(times: Float64Array): number {
  return times.length > 1 ? hitShare(times, null) : 0;
}

/**
 * The share of HIT_SAMPLES spread times (or 8 per segment, if fewer) whose segment a guess
 * names, each checked against the guessed segment's own times (t_g ≤ t < t_{g+1}, the last segment
 * closed): 4,096 guesses and two reads each. A walk over the times to each sample's segment took a
 * build of 10⁵ keys 0.15 ms per share, and measuring each segment's overlap with its cell a tenth of it.
 */
function hitShare(times: Float64Array, model: TimeGuess | null): number {
  const segments = times.length - 1;
  const origin = times[0] as number;
  const span = (times[segments] as number) - origin;
  // The even guess (model null) written here, not passed in as a function: a call through one of
  // two closures is not inlined, and boxed each sample's t (131 KB of garbage a build of jittered
  // keys, which brought the collector's next scavenge that much sooner).
  const scale = segments / span;
  const samples = Math.min(HIT_SAMPLES, 8 * segments);
  let hits = 0;
  for (let s = 0; s < samples; s++) {
    // One time in each of `samples` equal strata, at a phase that varies (s·φ mod 1): at a fixed
    // phase the samples would sit at the same place between the model's knots when their counts agree.
    // x − ⌊x⌋ is x % 1 exactly for x ≥ 0, without the call to fmod that % on doubles makes.
    const phase = s * GOLDEN;
    const t = origin + ((s + (phase - Math.floor(phase))) / samples) * span;
    const g = model === null ? Math.min(((t - origin) * scale) | 0, segments - 1) : guessOf(model, t, segments);
    if (g >= 0 && (times[g] as number) <= t && (g >= segments - 1 || (times[g + 1] as number) > t)) hits++;
  }
  return hits / samples;
}

const HIT_SAMPLES = 1 << 12;
const GOLDEN = 0.6180339887498949;

/**
 * The knots after key k (not an end key) moved, times holding its new time: x changes between
 * keys k − 1 and k + 1 only, so only the knots there and one more each way are recomputed, each
 * from five values of x found by binary search (O(log n)). A copy; an end key moved (which moves
 * the span) gives a new model.
 */
export function moveGuessKey(guess: TimeGuess, times: Float64Array, k: number): TimeGuess {
  const segments = times.length - 1;
  if (k === 0 || k === segments || guess.scale === 0) return timeGuess(times);
  const knots = guess.knots.slice();
  const count = knots.length - 2;
  // x changes on (t_{k−1}, t_{k+1}), which knots from … to and the halves from − 1 … to see; a knot's
  // shift reads the knots and halves beside it, so one more knot each way.
  const from = Math.max(1, Math.ceil(((times[k - 1] as number) - guess.origin) * guess.scale - 0.5));
  const to = Math.min(count - 1, Math.floor(((times[k + 1] as number) - guess.origin) * guess.scale + 0.5));
  const x = (tau: number): number => indexAt(times, tau, searchBucket(times, tau, 0, segments - 1));
  const at = (j: number): number => (j <= 0 ? 0 : j >= count ? segments : x(guess.origin + j / guess.scale));
  for (let j = Math.max(1, from - 1); j <= Math.min(count - 1, to + 1); j++) {
    const half = (h: number): number => x(guess.origin + (h + 0.5) / guess.scale);
    knots[j] = shiftedKnot(at(j - 1), half(j - 1), at(j), half(j), at(j + 1), segments);
  }
  return { ...guess, knots };
}
