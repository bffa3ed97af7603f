import type { KeyAccess } from './catmull-rom.ts';
import type { ControlRule } from './control-rule.ts';
import { type KeyTable, timeOf } from './keys.ts';
import { schemes } from './parts.ts';
import { fillPlainSegments } from './plain-fill.ts';
import type { ResolvedOptions } from './types.ts';

export function floatKeys(table: KeyTable): KeyAccess<number> {
  return { count: table.count, p: (i) => table.values[i] as number, t: (i) => timeOf(table, i) };
}

/*
 * Each segment in power form p(u) = c0 + u(c1 + u(c2 + u·c3)), for Horner evaluation:
 *   c0 = b0, c1 = 3(b1 − b0), c2 = 3(b0 − 2b1 + b2), c3 = b3 − b0 + 3(b1 − b2).
 * Linear is the degree-1 case: c1 = b1 − b0, c2 = c3 = 0; constant (a held key) the degree-0 one.
 * Explicit times are packed beside the coefficients, [t_i, c0, c1, c2, c3] per segment, t_{i+1}
 * the next record's first number (the last segment's is an end record, [t_n, ∞, ∞, ∞, ∞, ∞]), so a
 * lookup that lands in the guessed segment reads 48 bytes of one array, not two arrays. Five
 * numbers, not six with t_{i+1} in each: random lookups over 10⁶ geometric keys read a sixth less
 * memory (1.8–2.0× the floor reference, was 2.0–2.1).
 */
export interface SegmentTable {
  readonly data: Float64Array;
  /** Numbers per segment (4, or 5 with the times packed in). */
  readonly stride: number;
  /** Where c0 sits in a segment's record. */
  readonly offset: number;
  /**
   * When some handle is weighted: per segment, 1 if its time is a cubic of u, and then its time
   * control points a0..a3 (4 per segment). Null when t is linear in u everywhere.
   */
  readonly weighted?: Uint8Array | null;
  readonly times?: Float64Array | null;
}

/** Numbers after the last explicit record: t_n, then ∞ where the sweep test reads the next record's end (r + 10). */
const END_RECORD = 6;

/** The table of every segment from step 3's rule; `weighted` when some handle is (hasWeights). */
export function powerCoefficients(table: KeyTable, rule: ControlRule<number>, weighted = false): SegmentTable {
  const segments = Math.max(1, table.count - 1);
  const stride = table.times ? 5 : 4;
  const data = new Float64Array(stride * segments + (table.times ? END_RECORD : 0));
  // Explicit times end in a record [t_n, ∞, ∞, ∞, ∞, ∞]: the last segment's end, and its next's (∞), for step 1's sweep test.
  if (table.times) data.fill(Infinity, stride * segments);
  const out = {
    data,
    stride,
    offset: table.times ? 1 : 0,
    weighted: weighted ? new Uint8Array(segments) : null,
    times: weighted ? new Float64Array(4 * segments) : null,
  };
  fillSegments(out, table, rule, 0, segments - 1);
  return out;
}

/** (Re)compute the records of segments first..last in place, from step 3's rule over the keys in table. */
export function fillSegments(into: SegmentTable, table: KeyTable, rule: ControlRule<number>, first: number, last: number): void {
  // The end record's t_n: the last key's time, which a moved last key changes.
  if (table.times) into.data[into.stride * Math.max(1, table.count - 1)] = table.times[table.count - 1] as number;
  if (rule.plain !== null && !into.weighted) return fillPlainSegments(into, table, rule.plain, first, last);
  if (rule.floatSlopes && !into.weighted) return schemes().fillNaturalSegments(into, table, rule.floatSlopes, first, last);
  const { data: c, stride, offset } = into;
  const times = table.times;
  for (let i = first; i <= last; i++) {
    let b: number[];
    if (into.weighted && into.times) {
      const step3 = rule.step3(i);
      b = step3.controls;
      into.weighted[i] = step3.timeControls ? 1 : 0;
      if (step3.timeControls) into.times.set(step3.timeControls, 4 * i);
    } else {
      b = rule.controls(i);
    }
    const r = stride * i;
    if (times) c[r] = times[i] as number;
    const j = r + offset;
    const b0 = b[0] as number;
    if (b.length < 4) {
      // A constant segment (one control point) or a linear one; zeros above, where withKey's copy held a cubic's.
      c[j] = b0;
      c[j + 1] = b.length === 2 ? (b[1] as number) - b0 : 0;
      c[j + 2] = 0;
      c[j + 3] = 0;
    } else {
      const b1 = b[1] as number;
      const b2 = b[2] as number;
      const b3 = b[3] as number;
      c[j] = b0;
      c[j + 1] = 3 * (b1 - b0);
      c[j + 2] = 3 * (b0 - 2 * b1 + b2);
      c[j + 3] = b3 - b0 + 3 * (b1 - b2);
    }
  }
}

/**
 * The segments whose records depend on key k: a Catmull-Rom segment i reads keys i − 1 … i + 2
 * (and its times, which explicit records also hold), a linear one keys i and i + 1. Every other
 * tangent rule reads no further: a key's tangent depends on the keys next to it (monotone's end
 * slope at key 0 on keys 0 … 2, still within reach of segment 0 = k − 2 for k = 2), and a key's
 * own mode, tcb and handles on segments k − 1 and k only. A closed Catmull-Rom also reads across
 * the seam (and its period t_n − t_0), so a key next to an end moves every segment; so does any
 * key of a natural spline, whose slopes come from one solve.
 */
export function segmentsOfKey(k: number, count: number, options?: ResolvedOptions): [number, number] {
  const segments = Math.max(1, count - 1);
  const global = options?.interpolation === 'natural' || (options?.ends === 'closed' && (k <= 1 || k >= count - 2));
  if (global) return [0, segments - 1];
  return [Math.max(0, k - 2), Math.min(segments - 1, k + 1)];
}
