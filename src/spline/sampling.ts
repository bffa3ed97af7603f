import { SplineError, requireFinite } from './errors.ts';

/** What the bulk calls need of a spline. */
export interface Evaluates {
  evaluate(t: number): number;
}

export function sampleTimes(spline: Evaluates, times: ArrayLike<number>, out: Float64Array): Float64Array {
  if (out.length < times.length) {
    throw new SplineError(`out has room for ${out.length} values, ${times.length} needed`);
  }
  for (let k = 0; k < times.length; k++) out[k] = spline.evaluate(times[k] as number);
  return out;
}

/** count evenly spaced times from tStart to tEnd, both ends included (tEnd itself, not a rounded sum). */
export function sampleEvenly(spline: Evaluates, tStart: number, tEnd: number, count: number, out: Float64Array): Float64Array {
  requireFinite('tStart', tStart);
  requireFinite('tEnd', tEnd);
  if (!Number.isInteger(count) || count < 1) {
    throw new SplineError(`count must be a positive integer, got ${String(count)}`);
  }
  if (out.length < count) throw new SplineError(`out has room for ${out.length} values, ${count} needed`);
  const step = count > 1 ? (tEnd - tStart) / (count - 1) : 0;
  for (let k = 0; k < count - 1; k++) out[k] = spline.evaluate(tStart + k * step);
  out[count - 1] = spline.evaluate(count > 1 ? tEnd : tStart);
  return out;
}
