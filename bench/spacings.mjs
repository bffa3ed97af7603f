// Key times for the benchmark, one spacing a function: n times from 0, strictly increasing.
// `random` is the job's seeded generator, so every run measures the same keys.

/** Gaps turned into times t_0 = 0, t_i = t_{i−1} + gap(i − 1). */
function fromGaps(n, gap) {
  const times = new Float64Array(n);
  for (let i = 1; i < n; i++) times[i] = times[i - 1] + gap(i - 1);
  return times;
}

export const spacings = {
  /** t_i = i: the uniform rows' times, and the grid the floor reference assumes. */
  even: (n) => fromGaps(n, () => 1),
  /** Near-even keyframe data: t_i = i ± 10 % jitter (the first and last key on the grid). */
  'near-even': (n, random) =>
    Float64Array.from({ length: n }, (_, i) => (i > 0 && i < n - 1 ? i + (random() - 0.5) * 0.2 : i)),
  /** Jitter near the 10× bound: t_i = i ± 40.5 %, so a gap lies in (0.19, 1.81), ratio < 9.6. */
  jitter: (n, random) =>
    Float64Array.from({ length: n }, (_, i) => (i > 0 && i < n - 1 ? i + (random() - 0.5) * 0.81 : i)),
  /** Half the segments in a tenth of the time, in the middle; a quarter on each side in 0.45 each. */
  clustered: (n) => {
    const segments = n - 1;
    const dense = Math.max(1, Math.floor(segments / 2));
    const before = Math.floor((segments - dense) / 2);
    const after = segments - dense - before;
    return fromGaps(n, (i) => (i < before ? 0.45 / before : i < before + dense ? 0.1 / dense : 0.45 / after));
  },
  /** Each gap a constant factor longer than the one before, the last 9.99 times the first. */
  geometric: (n) => fromGaps(n, (i) => 9.99 ** (n > 2 ? i / (n - 2) : 0)),
  /** Short, long, short, long: gaps 1 and 10. */
  alternating: (n) => fromGaps(n, (i) => (i % 2 === 0 ? 1 : 10)),
  /** Adversarial: each gap a constant factor longer, the last 2⁴⁰ ≈ 1.1·10¹² times the first. */
  exponential: (n) => fromGaps(n, (i) => 2 ** (n > 2 ? (40 * i) / (n - 2) : 0)),
};

/** Longest gap over shortest gap. */
export function spacingRatio(times) {
  let longest = 0;
  let shortest = Infinity;
  for (let i = 1; i < times.length; i++) {
    const gap = times[i] - times[i - 1];
    if (gap > longest) longest = gap;
    if (gap < shortest) shortest = gap;
  }
  return times.length > 1 ? longest / shortest : 1;
}

/**
 * The keys every benchmark job measures: n values in [−100, 100) at times of `spacing`, from a small
 * LCG so every run measures the same keys; `random` goes on from there for the job's queries.
 */
export function benchKeys(n, spacing) {
  let seed = 12345;
  const random = () => ((seed = (seed * 1103515245 + 12345) >>> 0) / 2 ** 32);
  const values = Float64Array.from({ length: n }, () => random() * 200 - 100);
  const keyTimes = spacings[spacing](n, random);
  return { random, values, keyTimes, start: keyTimes[0], end: keyTimes[n - 1] };
}
