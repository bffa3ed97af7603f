import { floats } from './arithmetic.ts';
import { bSplineSegment, bSplineSegmentCount, deBoorIndices } from './b-spline.ts';
import { bernsteinWeights } from './bezier.ts';
import { checkKeyModes } from './combinations.ts';
import { type ContinuityJoin, type JoinSide, joinOf } from './continuity.ts';
import { cycleSeams, cycledDerivative, cycledLookup, exactCycle, floatCycle } from './cycle-lookup.ts';
import { type CycleSpan, isCycle } from './cycles.ts';
import { requireFinite, requireSegment } from './errors.ts';
import { type ExactLookup, exactBernsteinWeights, exactKeys } from './exact-lookup.ts';
import { replaceMode } from './key-mode-check.ts';
import { type KeyTable, keyList, replaceKey, timeOf } from './keys.ts';
import { ONE, Rational, ZERO, rationals } from './rational.ts';
import { eachOf, sampleEvenly, sampleTimes } from './sampling.ts';
import { type TimeGrid, moveKey, searchBucket, timeGrid } from './segment-search.ts';
import { floatKeys } from './segments.ts';
import { solveU, solveUValue } from './solve-u.ts';
import type { Spline } from './spline.ts';
import type { Cycle, Key, Lookup, Region, ResolvedOptions, Side } from './types.ts';

/*
 * A uniform cubic B-spline over the keys (see b-spline.ts), as a Spline. Its segments are not the
 * key intervals: segment j runs from its b0 to its b3 in time, and step 2 solves t(u) = t with
 * solveU unless the segment's time is linear in u (four evenly spaced de Boor times).
 * Per segment, the record is [t at b0, t at b3, the four time Bezier points (for solveU), the value's
 * power form c0 … c3, the time's d1 … d3]. The power forms are M_B·g on the de Boor points g,
 *   c0 = (g0 + 4g1 + g2)/6, c1 = (Δ01 + Δ12)/2, c2 = (Δ12 − Δ01)/2, c3 = (Δ23 − 2Δ12 + Δ01)/6,
 * written in the differences Δ of neighbouring de Boor points: one rounding each, so that dp/dt and
 * d²p/dt² = (p″t′ − p′t″)/t′³ cancel where they should (at a join with a straight end piece).
 */
const STRIDE = 13;

/** Segment j's record, in place: no array or closure per piece (a build of 10⁵ keys spent half its time collecting them). */
function fillPiece(data: Float64Array, linear: Uint8Array, table: KeyTable, j: number): void {
  const last = table.count - 1;
  // deBoorIndices: keys j − 2 … j + 1, held at the end keys.
  const a = Math.min(Math.max(j - 2, 0), last);
  const b = Math.min(Math.max(j - 1, 0), last);
  const c = Math.min(Math.max(j, 0), last);
  const d = Math.min(Math.max(j + 1, 0), last);
  const ta = timeOf(table, a);
  const tb = timeOf(table, b);
  const tc = timeOf(table, c);
  const td = timeOf(table, d);
  const r = STRIDE * j;
  // deBoorToBezier in time, its float operations in its order.
  const a0 = (ta + 4 * tb + tc) / 6;
  const a3 = (tb + 4 * tc + td) / 6;
  data[r] = a0;
  data[r + 1] = a3;
  data[r + 2] = a0;
  data[r + 3] = (2 * tb + tc) / 3;
  data[r + 4] = (tb + 2 * tc) / 3;
  data[r + 5] = a3;
  const v = table.values;
  const pa = v[a] as number;
  const pb = v[b] as number;
  const pc = v[c] as number;
  const pd = v[d] as number;
  const g01 = gapOf(table, a, b);
  const g12 = gapOf(table, b, c);
  const g23 = gapOf(table, c, d);
  const d01 = pb - pa;
  const d12 = pc - pb;
  const d23 = pd - pc;
  data[r + 6] = (pa + 4 * pb + pc) / 6;
  data[r + 7] = (d01 + d12) / 2;
  data[r + 8] = (d12 - d01) / 2;
  data[r + 9] = (d23 - 2 * d12 + d01) / 6;
  data[r + 10] = (g01 + g12) / 2;
  data[r + 11] = (g12 - g01) / 2;
  data[r + 12] = (g23 - 2 * g12 + g01) / 6;
  const distinct = a < b && b < c && c < d;
  linear[j] = distinct && (table.times === null || (g01 === g12 && g12 === g23)) ? 1 : 0;
}

/** t_y − t_x, exactly 0 for the same key (an end key's repeats). */
function gapOf(table: KeyTable, x: number, y: number): number {
  return x === y ? 0 : table.times ? (table.times[y] as number) - (table.times[x] as number) : (y - x) * table.dt;
}

class BSpline implements Spline {
  readonly options: ResolvedOptions;
  readonly uniform: { readonly start: number; readonly dt: number } | null;
  readonly segmentCount: number;
  readonly start: number;
  readonly end: number;
  private readonly table: KeyTable;
  private readonly data: Float64Array;
  private readonly linear: Uint8Array;
  /** Step 1: the segments' start times (and the end), and the bucket grid over them (segment-search.ts). */
  private readonly starts: Float64Array;
  private readonly grid: TimeGrid;
  private readonly cycle: Cycle | null;
  private readonly span: CycleSpan<number>;
  private keyList: readonly Key[] | null = null;

  constructor(options: ResolvedOptions, table: KeyTable, data: Float64Array, linear: Uint8Array, starts: Float64Array, grid: TimeGrid) {
    this.options = options;
    this.table = table;
    this.data = data;
    this.linear = linear;
    this.starts = starts;
    this.grid = grid;
    this.uniform = table.times ? null : Object.freeze({ start: table.start, dt: table.dt });
    this.segmentCount = bSplineSegmentCount(table.count);
    this.start = timeOf(table, 0);
    this.end = timeOf(table, table.count - 1);
    this.cycle = isCycle(options.extrapolation) && table.count > 1 ? options.extrapolation : null;
    const startValue = table.values[0] as number;
    const endValue = table.values[table.count - 1] as number;
    this.span = { start: this.start, end: this.end, startValue, endValue };
  }

  get keys(): readonly Key[] {
    this.keyList ??= keyList(this.table);
    return this.keyList;
  }

  withKey(index: number, key: Key): Spline {
    const table = replaceKey(this.table, index, key);
    // Its keys carry no fields of their own: a key that does gets the SplineError createSpline gives.
    checkKeyModes(this.options, replaceMode(null, index, key, table.count, table.times !== null));
    const data = this.data.slice();
    const linear = this.linear.slice();
    const starts = this.starts.slice();
    let grid = this.grid;
    // Local: segment j reads keys j − 2 … j + 1, so key k moves segments k − 1 … k + 2 only, and
    // their start times one at a time in the grid.
    const first = table.count > 1 ? Math.max(0, index - 1) : 0;
    const last = table.count > 1 ? Math.min(this.segmentCount - 1, index + 2) : 0;
    for (let j = first; j <= last; j++) fillPiece(data, linear, table, j);
    const end = this.segmentCount;
    const moved = (j: number): number => (j === end ? timeOf(table, table.count - 1) : (data[STRIDE * j] as number));
    // One start at a time, in the direction they move, so the starts stay in order at every step.
    const later = timeOf(table, index) > timeOf(this.table, index);
    const order = Array.from({ length: Math.min(end, last + 1) - first + 1 }, (_, k) => first + k);
    for (const j of later ? order.reverse() : order) {
      const was = starts[j] as number;
      starts[j] = moved(j);
      if (starts[j] !== was) grid = moveKey(grid, starts, j, was);
    }
    return new BSpline(this.options, table, data, linear, starts, grid);
  }

  evaluate(t: number): number {
    if (t > this.start && t < this.end) {
      const j = this.segmentAt(t);
      const d = this.data;
      const r = STRIDE * j;
      const a0 = d[r + 2] as number;
      const a3 = d[r + 5] as number;
      const u = this.linear[j] === 1 ? (t - a0) / (a3 - a0) : solveUValue(a0, d[r + 3] as number, d[r + 4] as number, a3, t);
      return this.valueAt(j, u);
    }
    requireFinite('t', t);
    if (this.cycle !== null && (t < this.start || t > this.end)) {
      const wrap = floatCycle(this.cycle, t, this.span);
      return this.evaluate(wrap.wrapped) + wrap.offset;
    }
    const atStart = t <= this.start;
    const value = atStart ? this.span.startValue : this.span.endValue;
    if (this.options.extrapolation !== 'extrapolate' || t === this.start || t === this.end) return value;
    return value + this.endSlope(atStart) * (t - (atStart ? this.start : this.end));
  }

  derivative(t: number, side?: Side): number {
    return this.derivativeOfOrder(1, t, side);
  }

  secondDerivative(t: number, side?: Side): number {
    return this.derivativeOfOrder(2, t, side);
  }

  lookup(t: number): Lookup {
    requireFinite('t', t);
    const region = this.regionOf(t);
    if (this.cycle !== null && region !== 'inside') return cycledLookup(this.cycle, t, region, this.span, (w) => this.lookup(w));
    const j = region === 'before' || this.table.count === 1 ? 0 : region === 'after' ? this.segmentCount - 1 : this.segmentAt(t);
    const r = STRIDE * j;
    const timeControls = Array.from(this.data.subarray(r + 2, r + 6));
    const solved = region === 'inside' ? this.uOf(j, t) : { u: region === 'after' ? 1 : 0, steps: [] };
    const controls = this.controls(j);
    const lookup: Lookup = {
      t,
      region,
      segment: j,
      t0: this.data[r] as number,
      t1: this.data[r + 1] as number,
      u: solved.u,
      controls,
      weights: bernsteinWeights(3, solved.u),
      p: this.evaluate(t),
      mode: 'cubic',
      timeControls,
      solve: solved.steps,
      deBoor: deBoorIndices(j, this.table.count),
    };
    if (region !== 'inside' && this.options.extrapolation === 'extrapolate') lookup.slope = this.endSlope(region === 'before');
    return lookup;
  }

  /**
   * Exact de Boor and Bezier points in t and p. u is exact where time is linear in u; elsewhere it
   * is a root of a cubic, so it is solveU's double read as its decimal, and p is exact for that u.
   */
  lookupExact(t: number): ExactLookup {
    requireFinite('t', t);
    const region = this.regionOf(t);
    const keys = exactKeys(this.table);
    if (this.cycle !== null && region !== 'inside') {
      const cycle = exactCycle(this.cycle, Rational.from(t), keys);
      const inner = this.exactAt(cycle.wrapped.toNumber(), 'inside', keys, cycle.wrapped);
      return { ...inner, t: Rational.from(t), region, p: inner.p.add(cycle.offset), cycle };
    }
    return this.exactAt(t, region, keys, Rational.from(t));
  }

  controls(segment: number): readonly number[] {
    requireSegment(segment, this.segmentCount);
    return bSplineSegment(floats, floatKeys(this.table), segment).values;
  }

  sample(times: ArrayLike<number>, out: Float64Array = new Float64Array(times.length)): Float64Array {
    return sampleTimes(eachOf(this), times, out);
  }

  sampleRange(tStart: number, tEnd: number, count: number, out: Float64Array = new Float64Array(count)): Float64Array {
    return sampleEvenly(eachOf(this), tStart, tEnd, count, out);
  }

  /** The joins between segments (`key` numbers the join: segment key − 1 meets segment key), then any seams. */
  continuity(): ContinuityJoin[] {
    const joins: ContinuityJoin[] = [];
    const sideAt = (t: number, side: Side): JoinSide => ({
      value: this.valueAt(...this.place(t, side)),
      slope: this.derivative(t, side),
      curvature: this.secondDerivative(t, side),
    });
    for (let j = 1; j < this.segmentCount && this.table.count > 1; j++) {
      const t = this.data[STRIDE * j] as number;
      const left = sideAt(t, 'left');
      const right = sideAt(t, 'right');
      const curvatureScale = Math.max(this.curvatureTerms(j - 1, 1), this.curvatureTerms(j, 0));
      joins.push(joinOf(j, t, left, right, Math.max(Math.abs(left.value), Math.abs(right.value)), curvatureScale));
    }
    return this.cycle === null ? joins : joins.concat(cycleSeams(this, this.span, this.cycle, this.table.count - 1));
  }

  private exactAt(t: number, region: Region, keys: ReturnType<typeof exactKeys>, exactT: Rational): ExactLookup {
    const j = region === 'before' || this.table.count === 1 ? 0 : region === 'after' ? this.segmentCount - 1 : this.segmentAt(t);
    const { times, values } = bSplineSegment(rationals, keys, j);
    let u = region === 'after' ? ONE : ZERO;
    let steps: ExactLookup['solve'] = [];
    if (region === 'inside' && this.table.count > 1) {
      if (this.linear[j] === 1) u = exactT.sub(times[0]).div(times[3].sub(times[0]));
      else {
        const solved = this.uOf(j, t);
        steps = solved.steps;
        u = Rational.from(solved.u);
      }
    }
    const weights = exactBernsteinWeights(3, u);
    let p = ZERO;
    weights.forEach((w, k) => {
      p = p.add(w.mul(values[k] as Rational));
    });
    const lookup: ExactLookup = {
      t: exactT,
      region,
      segment: j,
      t0: times[0],
      t1: times[3],
      u,
      controls: values,
      weights,
      p,
      mode: 'cubic',
      timeControls: times,
      solve: steps,
    };
    if (region !== 'inside' && this.options.extrapolation === 'extrapolate') {
      const last = this.table.count - 1;
      const [a, b] = region === 'before' ? [0, Math.min(1, last)] : [Math.max(0, last - 1), last];
      const slope = a === b ? ZERO : keys.p(b).sub(keys.p(a)).div(keys.t(b).sub(keys.t(a)));
      lookup.slope = slope;
      lookup.p = p.add(slope.mul(exactT.sub(region === 'before' ? times[0] : times[3])));
    }
    return lookup;
  }

  private regionOf(t: number): Region {
    return t < this.start ? 'before' : t > this.end ? 'after' : 'inside';
  }

  /** Step 1 for start < t < end: the last segment starting at or before t, from the grid. */
  private segmentAt(t: number): number {
    const grid = this.grid;
    const starts = this.starts;
    const bucket = ((t - grid.origin) * grid.scale) | 0;
    const i = grid.first[bucket] as number;
    return t < (starts[i + 1] as number) ? i : searchBucket(starts, t, i + 1, grid.first[bucket + 1] as number);
  }

  /** Step 2: u in segment j with t(u) = t. */
  private uOf(j: number, t: number): { u: number; steps: ReturnType<typeof solveU>['steps'] } {
    const r = STRIDE * j;
    const d = this.data;
    const a0 = d[r + 2] as number;
    const a3 = d[r + 5] as number;
    if (this.linear[j] === 1) return { u: Math.min(1, Math.max(0, (t - a0) / (a3 - a0))), steps: [] };
    return solveU([a0, d[r + 3] as number, d[r + 4] as number, a3], t);
  }

  /** The segment and u of time t in [start, end]; with side 'left', a join belongs to the segment before. */
  private place(t: number, side?: Side): [number, number] {
    if (this.table.count === 1) return [0, 0];
    if (t <= this.start) return [0, 0];
    if (t >= this.end) return [this.segmentCount - 1, 1];
    const j = this.segmentAt(t);
    if (side === 'left' && j > 0 && (this.data[STRIDE * j] as number) === t) return [j - 1, 1];
    const d = this.data;
    const r = STRIDE * j;
    if (this.linear[j] === 1) return [j, this.uOf(j, t).u];
    return [j, solveUValue(d[r + 2] as number, d[r + 3] as number, d[r + 4] as number, d[r + 5] as number, t)];
  }

  private valueAt(j: number, u: number): number {
    const c = this.data;
    const r = STRIDE * j + 6;
    return (c[r] as number) + u * ((c[r + 1] as number) + u * ((c[r + 2] as number) + u * (c[r + 3] as number)));
  }

  /** dp/dt at the first or last key: the end pieces are straight, along P_0P_1 and P_{n−1}P_n. */
  private endSlope(atStart: boolean): number {
    const n = this.table.count - 1;
    if (n < 1) return 0;
    const [a, b] = atStart ? [0, 1] : [n - 1, n];
    return ((this.table.values[b] as number) - (this.table.values[a] as number)) / (timeOf(this.table, b) - timeOf(this.table, a));
  }

  private derivativeOfOrder(order: 1 | 2, t: number, side: Side | undefined): number {
    requireFinite('t', t);
    const before = side === 'left' ? t <= this.start : t < this.start;
    const after = side === 'right' ? t >= this.end : t > this.end;
    if (this.cycle !== null && (before || after)) {
      return cycledDerivative(this.cycle, order, t, this.span, side, (o, w, s) => this.derivativeOfOrder(o, w, s));
    }
    if (before || after) return this.options.extrapolation === 'extrapolate' && order === 1 ? this.endSlope(before) : 0;
    if (this.table.count === 1) return 0;
    const [j, u] = this.place(t, side);
    // The end pieces are straight lines whose time starts (or stops) with zero speed: their slope is the chord's.
    if (j === 0 || j === this.segmentCount - 1) return order === 1 ? this.endSlope(j === 0) : 0;
    const r = STRIDE * j;
    const d = this.data;
    const c1 = d[r + 7] as number;
    const c2 = d[r + 8] as number;
    const c3 = d[r + 9] as number;
    const e1 = d[r + 10] as number;
    const e2 = d[r + 11] as number;
    const e3 = d[r + 12] as number;
    const dp = c1 + u * (2 * c2 + 3 * u * c3);
    const dt = e1 + u * (2 * e2 + 3 * u * e3);
    if (order === 1) return dp / dt;
    const ddp = 2 * c2 + 6 * u * c3;
    const ddt = 2 * e2 + 6 * u * e3;
    return (ddp * dt - dp * ddt) / (dt * dt * dt);
  }

  /**
   * The size of the two terms whose difference is d²p/dt² = (p″t′ − p′t″)/t′³ on segment j at u,
   * |p″t′|/|t′|³ + |p′t″|/|t′|³: what its rounding scales with (0 on the straight end pieces).
   * Where the terms cancel, at a join with an end piece, a curvature of 1e-9 can be rounding.
   */
  private curvatureTerms(j: number, u: number): number {
    if (j === 0 || j === this.segmentCount - 1) return 0;
    const d = this.data;
    const r = STRIDE * j;
    const [c1, c2, c3, e1, e2, e3] = [7, 8, 9, 10, 11, 12].map((k) => d[r + k] as number) as [number, number, number, number, number, number];
    const dp = c1 + u * (2 * c2 + 3 * u * c3);
    const dt = e1 + u * (2 * e2 + 3 * u * e3);
    const ddp = 2 * c2 + 6 * u * c3;
    const ddt = 2 * e2 + 6 * u * e3;
    return (Math.abs(ddp * dt) + Math.abs(dp * ddt)) / Math.abs(dt * dt * dt);
  }
}

/** A B-spline over validated keys (createSpline's 'b-spline'). */
export function createBSpline(table: KeyTable, options: ResolvedOptions): Spline {
  const segments = bSplineSegmentCount(table.count);
  const data = new Float64Array(STRIDE * segments);
  const linear = new Uint8Array(segments);
  const starts = new Float64Array(segments + 1);
  for (let j = 0; j < segments; j++) {
    fillPiece(data, linear, table, j);
    starts[j] = data[STRIDE * j] as number;
  }
  starts[segments] = timeOf(table, table.count - 1);
  return new BSpline(options, table, data, linear, starts, timeGrid(starts));
}
