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

/** Segments first..last of a spline with at least two keys, in place. */
export function fillPlainSegments(into: SegmentTable, table: KeyTable, rule: PlainRule, first: number, last: number): void {
  const { data: c, stride, offset } = into;
  const { values: p, times, start, dt } = table;
  const lastKey = table.count - 1;
  const timeScaled = rule === 'time-scaled';
  for (let i = first; i <= last; i++) {
    const r = stride * i;
    if (times) {
      c[r] = times[i] as number;
      c[r + 1] = times[i + 1] as number;
    }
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
    const before = p[i > 0 ? i - 1 : 0] as number;
    const after = p[i + 2 <= lastKey ? i + 2 : lastKey] as number;
    let leaving: number;
    let arriving: number;
    if (timeScaled) {
      // (h/3)·m, m = (p_{j+1} − p_{j−1})/(t_{j+1} − t_{j−1}) at j = i and i + 1.
      const h = timeAt(times, start, dt, i + 1) - timeAt(times, start, dt, i);
      const third = h / 3;
      const slopeOut = (b3 - before) / (extendedTimeAt(times, start, dt, lastKey, i + 1) - extendedTimeAt(times, start, dt, lastKey, i - 1));
      const slopeIn = (after - b0) / (extendedTimeAt(times, start, dt, lastKey, i + 2) - extendedTimeAt(times, start, dt, lastKey, i));
      leaving = third * slopeOut;
      arriving = third * slopeIn;
    } else {
      // The lecture's (p_{i+1} − p_{i−1})/6, as tangent/2 then /3.
      leaving = (b3 - before) / 2 / 3;
      arriving = (after - b0) / 2 / 3;
    }
    const b1 = b0 + leaving;
    const b2 = b3 - arriving;
    c[j] = b0;
    c[j + 1] = 3 * (b1 - b0);
    c[j + 2] = 3 * (b0 - 2 * b1 + b2);
    c[j + 3] = b3 - b0 + 3 * (b1 - b2);
  }
}
