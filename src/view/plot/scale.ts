import { tickIncrement, ticks } from 'd3-array';

/**
 * A linear map from a 2-number domain to a 2-number range: what the plots need of d3-scale's
 * scaleLinear (map, invert, ticks, nice, and what d3-axis reads), with the same arithmetic, so the
 * same pixels and ticks. d3-scale itself would bring d3-interpolate, d3-color and d3-format into
 * the page, a tenth of its JavaScript, for colour and format code the figure never runs.
 */
export interface LinearScale {
  (value: number): number;
  domain(): [number, number];
  range(): [number, number];
  invert(pixel: number): number;
  ticks(count?: number): number[];
  copy(): LinearScale;
}

/** d3's normalize then interpolateNumber: t = (x − a)/(b − a), then r0·(1 − t) + r1·t. */
function mapper(d0: number, d1: number, r0: number, r1: number): (x: number) => number {
  // Like d3's bimap: a descending domain is mapped as the ascending one onto the reversed range.
  if (d1 < d0) [d0, d1, r0, r1] = [d1, d0, r1, r0];
  const span = d1 - d0;
  if (!span) return () => (Number.isNaN(span) ? NaN : r0 * 0.5 + r1 * 0.5);
  return (x) => {
    const t = (x - d0) / span;
    return r0 * (1 - t) + r1 * t;
  };
}

export function linearScale(domain: readonly [number, number], range: readonly [number, number]): LinearScale {
  const [d0, d1] = domain;
  const [r0, r1] = range;
  const scale = mapper(d0, d1, r0, r1) as LinearScale;
  const back = mapper(r0, r1, d0, d1);
  scale.domain = () => [d0, d1];
  scale.range = () => [r0, r1];
  scale.invert = back;
  scale.ticks = (count = 10) => ticks(d0, d1, count);
  scale.copy = () => linearScale(domain, range);
  return scale;
}

/**
 * d3's linear nice(): the domain widened to round tick steps. As in d3, it is kept only when the
 * step settles within 10 rounds; otherwise the domain stays as it was.
 */
export function niceDomain([a, b]: readonly [number, number], count = 10): [number, number] {
  const reversed = b < a;
  let start = reversed ? b : a;
  let stop = reversed ? a : b;
  let previous: number | undefined;
  for (let round = 0; round < 10; round++) {
    const step = tickIncrement(start, stop, count);
    if (step === previous) return reversed ? [stop, start] : [start, stop];
    if (step > 0) {
      start = Math.floor(start / step) * step;
      stop = Math.ceil(stop / step) * step;
    } else if (step < 0) {
      start = Math.ceil(start * step) / step;
      stop = Math.floor(stop * step) / step;
    } else break;
    previous = step;
  }
  return [a, b];
}

/**
 * [lo, hi] widened by a fraction of its length (of 1 when it has none): by fraction·below under
 * lo and fraction·above over hi, so what is drawn at the ends keeps clear of the plot's edges.
 */
export function padDomain([lo, hi]: readonly [number, number], fraction: number, below = 1, above = 1): [number, number] {
  const pad = (hi > lo ? hi - lo : 1) * fraction;
  return [lo - pad * below, hi + pad * above];
}

/** The least and the greatest of values; one apart, around them, when they are all the same. */
export function valueExtent(values: readonly number[]): [number, number] {
  const lo = Math.min(...values);
  const hi = Math.max(...values);
  return hi > lo ? [lo, hi] : [lo - 1, hi + 1];
}
