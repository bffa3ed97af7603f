import { SplineError, requireFinite } from './errors.ts';

/** What the bulk calls need of a spline. */
export interface Evaluates {
  evaluate(t: number): number;
}

/** The value at times[k] into out[k] for k < count; out may be times itself. */
export type EvaluateEach = (times: ArrayLike<number>, count: number, out: Float64Array) => void;

/** A loop of evaluate: the bulk calls of a spline without a faster one. */
export function eachOf(spline: Evaluates): EvaluateEach {
  return (times, count, out) => {
    for (let k = 0; k < count; k++) out[k] = spline.evaluate(times[k] as number);
  };
}

export function sampleTimes(each: EvaluateEach, times: ArrayLike<number>, out: Float64Array): Float64Array {
  if (out.length < times.length) {
    throw new SplineError(`out has room for ${out.length} values, ${times.length} needed`);
  }
  each(times, times.length, out);
  return out;
}

/** count evenly spaced times from tStart to tEnd, both ends included (tEnd itself, not a rounded sum). */
export function sampleEvenly(each: EvaluateEach, tStart: number, tEnd: number, count: number, out: Float64Array): Float64Array {
  requireFinite('tStart', tStart);
  requireFinite('tEnd', tEnd);
  if (!Number.isInteger(count) || count < 1) {
    throw new SplineError(`count must be a positive integer, got ${String(count)}`);
  }
  if (out.length < count) throw new SplineError(`out has room for ${out.length} values, ${count} needed`);
  const step = count > 1 ? (tEnd - tStart) / (count - 1) : 0;
  // The times first, then their values over them: one loop of the spline's own for both calls.
  for (let k = 0; k < count - 1; k++) out[k] = tStart + k * step;
  out[count - 1] = count > 1 ? tEnd : tStart;
  each(out, count, out);
  return out;
}
