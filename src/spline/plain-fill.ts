import type { KeyTable } from './keys.ts';
import type { SegmentTable } from './segments.ts';

/*
 * The coefficient table of the lecture's rules (linear, and open Catmull-Rom with uniform or
 * time-scaled tangents, on keys without modes of their own) written straight from the key arrays:
 * the float operations of linearControls / catmullRomControls through `floats`, in the same order,
 * then fillSegments' power form, so every record is bit for bit the generic path's. What it leaves
 * out is the control-point array, the tangent and the closures per segment (a build of 10⁵ keys
 * spent a third of its time in those and in collecting them).
 */
export type PlainRule = 'linear' | 'uniform' | 'time-scaled';

/** Key j's time (timeOf, on the table's own fields). */
function timeAt(times: Float64Array | null, start: number, dt: number, j: number): number {
  return times ? (times[j] as number) : start + j * dt;
}

/** extendedTime: a missing neighbour lies one segment's duration beyond the end key. */
function extendedTimeAt(times: Float64Array | null, start: number, dt: number, last: number, j: number): number {
  if (j < 0) return 2 * timeAt(times, start, dt, 0) - timeAt(times, start, dt, 1);
  if (j > last) return 2 * timeAt(times, start, dt, last) - timeAt(times, start, dt, last - 1);
  return timeAt(times, start, dt, j);
}

/**
 * Key j's term of its two segments' inner control points: the lecture's (p_{j+1} − p_{j−1})/6, as
 * tangent/2 then /3, or the time-scaled slope (p_{j+1} − p_{j−1})/(t_{j+1} − t_{j−1}) that (h/3)·m scales.
 */
function keyTerm(p: Float64Array, times: Float64Array | null, start: number, dt: number, lastKey: number, timeScaled: boolean, j: number): number {
  const rise = (p[j + 1 <= lastKey ? j + 1 : lastKey] as number) - (p[j > 0 ? j - 1 : 0] as number);
  if (!timeScaled) return rise / 2 / 3;
  return rise / (extendedTimeAt(times, start, dt, lastKey, j + 1) - extendedTimeAt(times, start, dt, lastKey, j - 1));
}

/** Segments first..last of a spline with at least two keys, in place. */
export function fillPlainSegments(into: SegmentTable, table: KeyTable, rule: PlainRule, first: number, last: number): void {
  const { data: c, stride, offset } = into;
  const { values: p, times, start, dt } = table;
  const lastKey = table.count - 1;
  const timeScaled = rule === 'time-scaled';
  // Segment i's arriving term is key i + 1's, which is segment i + 1's leaving one: each key's is
  // computed once and carried (the same operations, so the same bits; a build of 10⁵ keys did every
  // division twice).
  let term = rule === 'linear' ? 0 : keyTerm(p, times, start, dt, lastKey, timeScaled, first);
  for (let i = first; i <= last; i++) {
    const r = stride * i;
    if (times) c[r] = times[i] as number;
    const j = r + offset;
    const b0 = p[i] as number;
    const b3 = p[i + 1] as number;
    if (rule === 'linear') {
      c[j] = b0;
      c[j + 1] = b3 - b0;
      c[j + 2] = 0;
      c[j + 3] = 0;
      continue;
    }
    const next = keyTerm(p, times, start, dt, lastKey, timeScaled, i + 1);
    let leaving = term;
    let arriving = next;
    if (timeScaled) {
      // (h/3)·m at j = i and i + 1.
      const third = (timeAt(times, start, dt, i + 1) - timeAt(times, start, dt, i)) / 3;
      leaving = third * term;
      arriving = third * next;
    }
    term = next;
    const b1 = b0 + leaving;
    const b2 = b3 - arriving;
    c[j] = b0;
    c[j + 1] = 3 * (b1 - b0);
    c[j + 2] = 3 * (b0 - 2 * b1 + b2);
    c[j + 3] = b3 - b0 + 3 * (b1 - b2);
  }
}
