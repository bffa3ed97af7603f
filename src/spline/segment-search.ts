/*
 * Step 1 of the lookup for explicit key times, when the even-spacing guess missed: the largest
 * i with times[i] <= t, for t in (times[0], times[last]). Try the guess's neighbour (jittered
 * keys), then the segment where the last lookup ended and the one after it (playback and
 * drawing sweep in order over uneven keys), then gallop outwards from the guess, so any
 * spacing costs O(log n).
 */
export function findSegment(times: Float64Array, t: number, guess: number, hint: number): number {
  const lastSegment = times.length - 2;
  if ((times[guess] as number) > t) {
    if (guess > 0 && (times[guess - 1] as number) <= t) return guess - 1;
  } else if (guess < lastSegment && t < (times[guess + 2] as number)) {
    return guess + 1;
  }
  if (hint >= 0 && hint < lastSegment && (times[hint + 1] as number) <= t && t < (times[hint + 2] as number)) {
    return hint + 1;
  }
  if ((times[hint] as number) <= t && t < (times[hint + 1] as number)) return hint;
  return gallop(times, t, guess);
}

function gallop(times: Float64Array, t: number, guess: number): number {
  const lastKey = times.length - 1;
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
