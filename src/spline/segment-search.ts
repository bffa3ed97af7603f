/*
 * Step 1 of the lookup for explicit key times: the largest i with times[i] <= t, for t in
 * [times[0], times[last]). Start from where the last lookup ended (playback and drawing sweep
 * in order), else from the guess an even spacing would give, galloping outwards so uneven
 * spacing still costs O(log n).
 */
export function findSegment(times: Float64Array, t: number, hint: number): number {
  const lastKey = times.length - 1;
  if (hint >= 0 && hint < lastKey && (times[hint] as number) <= t) {
    if (t < (times[hint + 1] as number)) return hint;
    if (hint + 2 <= lastKey && t < (times[hint + 2] as number)) return hint + 1;
  }
  const first = times[0] as number;
  let guess = Math.floor(((t - first) / ((times[lastKey] as number) - first)) * lastKey);
  if (!(guess >= 0)) guess = 0;
  if (guess > lastKey - 1) guess = lastKey - 1;

  // Invariant: times[lo] <= t < times[hi].
  let lo: number;
  let hi: number;
  let step = 1;
  if ((times[guess] as number) <= t) {
    lo = guess;
    hi = guess + 1;
    while ((times[hi] as number) <= t) {
      lo = hi;
      step *= 2;
      hi = Math.min(lo + step, lastKey);
    }
  } else {
    hi = guess;
    lo = guess - 1;
    while ((times[lo] as number) > t) {
      hi = lo;
      step *= 2;
      lo = Math.max(hi - step, 0);
    }
  }
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if ((times[mid] as number) <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

/**
 * Uniform times: q = (t − t0)/dt and segment = ⌊q⌋. A t typed as a key's time (0.3 with
 * dt = 0.1) can land an ulp short of it; nudge it onto the key so the float trace names the
 * same segment as the exact one.
 */
export function uniformPosition(t: number, t0: number, dt: number): number {
  const q = (t - t0) / dt;
  const nearest = Math.round(q);
  return Math.abs(q - nearest) <= Math.abs(nearest) * 4.5e-16 ? nearest : q;
}
