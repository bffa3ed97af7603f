import { floats } from './arithmetic.ts';
import { bernsteinWeights } from './bezier.ts';
import { checkKeyModes } from './combinations.ts';
import type { ContinuityJoin } from './continuity.ts';
import { type ControlRule, controlRule } from './control-rule.ts';
import { type CycleSpan, isCycle } from './cycles.ts';
import { checkEnds } from './ends.ts';
import { SplineError, requireFinite, requireSegment } from './errors.ts';
import { type ExactLookup, exactKeys, exactLookup } from './exact-lookup.ts';
import { type KeyModes, hasOwnFields, hasWeights } from './key-modes.ts';
import { type KeyTable, checkedKeys, isUniformKeys, keyList, replaceKey, timeOf } from './keys.ts';
import { resolveOptions } from './options.ts';
import { requireSchemes, schemes } from './parts.ts';
import { type EvaluateEach, eachOf, sampleEvenly, sampleTimes } from './sampling.ts';
import { Rational, rationals } from './rational.ts';
import { type TimeGrid, gridFor, moveKey, searchBucket } from './segment-search.ts';
import { type GuessMode, type TimeGuess, guessMode, moveGuessKey, timeGuess } from './time-guess.ts';
import { type SegmentTable, fillSegments, floatKeys, powerCoefficients, segmentsOfKey } from './segments.ts';
import type { SolveStep, SolvedU } from './solve-u.ts';
import type { CreateSplineOptions, Cycle, Key, Lookup, Region, ResolvedOptions, Side, UniformKeys } from './types.ts';

export interface Spline {
  readonly keys: readonly Key[];
  readonly options: ResolvedOptions;
  /** Set when the spline was built from values at uniform times. */
  readonly uniform: { readonly start: number; readonly dt: number } | null;
  /** max(1, keys − 1): a one-key spline has one flat segment. */
  readonly segmentCount: number;
  /** Time of the first and of the last key. */
  readonly start: number;
  readonly end: number;
  evaluate(t: number): number;
  /** dp/dt. Without a side, the segment step 1 picks; with one, the one-sided limit. */
  derivative(t: number, side?: Side): number;
  secondDerivative(t: number, side?: Side): number;
  lookup(t: number): Lookup;
  /** The same lookup in exact fractions, reading every input as the decimal it prints as. */
  lookupExact(t: number): ExactLookup;
  controls(segment: number): readonly number[];
  /**
   * A copy with key `index` set to `key` (the same count, still in time order; a uniform key
   * keeps its time): the segments that depend on that key are recomputed and the rest copied,
   * for dragging one key of a long spline. The key's own fields (interpolation, tcb, handles)
   * are the new key's: a key given as { t, p } has none. Throws SplineError as createSpline would.
   */
  withKey(index: number, key: Key): Spline;
  sample(times: ArrayLike<number>, out?: Float64Array): Float64Array;
  sampleRange(tStart: number, tEnd: number, count: number, out?: Float64Array): Float64Array;
  /** How the segments meet at each interior key. In the figure's math (core.ts), once the schemes are registered (the why views load them). */
  continuity(): ContinuityJoin[];
}

const NO_BUCKETS = new Int32Array(0);
const NO_KNOTS = new Float64Array(0);

/** How close (relative) q = (t − start)/dt must come to a whole number to count as on the key. */
const SNAP = 4.5e-16;

class KeyedSpline implements Spline {
  readonly options: ResolvedOptions;
  readonly uniform: { readonly start: number; readonly dt: number } | null;
  readonly segmentCount: number;
  readonly start: number;
  readonly end: number;
  private readonly table: KeyTable;
  /** Per segment: the power-form coefficients (see segments.ts), with the times if explicit. */
  private readonly coefficients: Float64Array;
  private readonly stride: number;
  private readonly offset: number;
  // The key table's fields again, one property load away on the hot path.
  private readonly times: Float64Array | null;
  private readonly dt: number;
  /** Explicit times: the bucket grid of step 1 (segment-search.ts), and its fields again. */
  private readonly grid: TimeGrid | null;
  private readonly gridOrigin: number;
  private readonly gridScale: number;
  private readonly gridFirst: Int32Array;
  /** Explicit times: the model of the keys' times that step 1 tries first (time-guess.ts), and its fields again. */
  private readonly guess: TimeGuess | null;
  private readonly guessOrigin: number;
  private readonly guessScale: number;
  private readonly guessKnots: Float64Array;
  /** What step 1 tries before the grid: nothing, the even spacing's segment, or the model's (see guessMode). */
  private readonly guessFirst: GuessMode;
  /** Segments per unit of time: turns t into the segment an even spacing would give. */
  private readonly evenScale: number;
  /** An upper bound of q·SNAP over the keys' range, for the uniform hot path's snap test. */
  private readonly snapU: number;
  private readonly startValue: number;
  private readonly endValue: number;
  private readonly startSlope: number;
  private readonly endSlope: number;
  private readonly extrapolates: boolean;
  /** Clamp outside the keys: evaluate answers t beyond them with the end values, without a call. */
  private readonly clamps: boolean;
  private keyList: readonly Key[] | null;
  /** Step 3's rule, in floats; its exact twin is made on the first lookupExact. */
  private readonly rule: ControlRule<number>;
  private exactRule: ControlRule<Rational> | null = null;
  /** Loop, ping-pong or cycle-offset outside the keys; null for clamp and extrapolate. */
  private readonly cycle: Cycle | null;
  private readonly span: CycleSpan<number>;
  /** u found by the last locate(), kept in a field so evaluate allocates nothing. */
  private u = 0;
  /** Explicit times, for sweeps (recordAt): the record the last lookup found, and whether lookups walk on from it. */
  private lastFound = 0;
  private walking = false;
  /** The keys' own modes (key-modes.ts), null when no key has any. */
  private readonly modes: KeyModes;
  /** Weighted handles: per segment 1 where time is a cubic of u, and its time control points; else null. */
  private readonly weighted: Uint8Array | null;
  private readonly timeControls: Float64Array | null;

  constructor(
    options: ResolvedOptions,
    rule: ControlRule<number>,
    table: KeyTable,
    segments: SegmentTable,
    grid: TimeGrid | null,
    guess: TimeGuess | null,
    guessFirst: GuessMode,
    keyList: readonly Key[] | null,
    modes: KeyModes,
  ) {
    this.options = options;
    this.rule = rule;
    this.modes = modes;
    this.weighted = segments.weighted ?? null;
    this.timeControls = segments.times ?? null;
    this.cycle = isCycle(options.extrapolation) && table.count > 1 ? options.extrapolation : null;
    this.table = table;
    this.uniform = table.times ? null : Object.freeze({ start: table.start, dt: table.dt });
    this.segmentCount = Math.max(1, table.count - 1);
    this.start = timeOf(table, 0);
    this.end = timeOf(table, table.count - 1);
    this.times = table.times;
    this.dt = table.dt;
    this.snapU = this.segmentCount * SNAP;
    this.grid = grid;
    this.gridOrigin = grid ? grid.origin : 0;
    this.gridScale = grid ? grid.scale : 0;
    this.gridFirst = grid ? grid.first : NO_BUCKETS;
    this.guess = guess;
    this.guessOrigin = guess ? guess.origin : 0;
    this.guessScale = guess ? guess.scale : 0;
    this.guessKnots = guess ? guess.knots : NO_KNOTS;
    this.guessFirst = guess !== null ? guessFirst : 'grid';
    this.evenScale = table.count > 1 ? (table.count - 1) / (this.end - this.start) : 0;
    this.coefficients = segments.data;
    this.stride = segments.stride;
    this.offset = segments.offset;
    this.keyList = keyList;
    this.startValue = table.values[0] as number;
    this.endValue = table.values[table.count - 1] as number;
    this.extrapolates = this.options.extrapolation === 'extrapolate';
    this.clamps = this.options.extrapolation === 'clamp';
    this.span = { start: this.start, end: this.end, startValue: this.startValue, endValue: this.endValue };
    // The curve's own slope at its ends, in time units: p'(0) = n(b1 − b0)/h and p'(1) = n(bn − bn−1)/h,
    // from the control points themselves. The power form's c1 + 2c2 + 3c3 cancels to nothing when
    // a neighbouring key is huge (b1 ~ 1e298 beside b2, b3 ~ 5), where these differences stay exact.
    this.startSlope = table.count > 1 ? this.endSlopeOf(0, 'start') : 0;
    this.endSlope = table.count > 1 ? this.endSlopeOf(this.segmentCount - 1, 'end') : 0;
  }

  withKey(index: number, key: Key): Spline {
    requireSchemes(this.options, [key]);
    const table = replaceKey(this.table, index, key);
    checkEnds(table, this.options);
    // A key's own fields are checked by the schemes (key-mode-check.ts), which requireSchemes made sure of.
    const modes = this.modes === null && !hasOwnFields(key) ? null : schemes().replaceMode(this.modes, index, key, table.count, table.times !== null);
    checkKeyModes(this.options, modes);
    const rule = controlRule(floats, floatKeys(table), this.options, modes);
    let segments: SegmentTable;
    if (hasWeights(modes) !== (this.weighted !== null)) {
      // The first weight, or the last one gone: the per-segment time records appear or go, built anew.
      segments = powerCoefficients(table, rule, hasWeights(modes));
    } else {
      // The other segments' records are the same numbers: copied, and only key index's own recomputed
      // (a natural spline's are all recomputed: its one solve gives every segment new slopes, O(n)).
      segments = {
        data: this.coefficients.slice(),
        stride: this.stride,
        offset: this.offset,
        weighted: this.weighted?.slice() ?? null,
        times: this.timeControls?.slice() ?? null,
      };
      const [first, last] = segmentsOfKey(index, table.count, this.options);
      fillSegments(segments, table, rule, first, last);
    }
    const guess = this.guess && table.times ? moveGuessKey(this.guess, table.times, index) : null;
    // One key moves two segments' share of the guess's hits: keep the choice unless the guess was rebuilt.
    const rebuilt = guess !== null && (guess.origin !== this.guess?.origin || guess.scale !== this.guess.scale);
    const guessFirst = rebuilt && table.times ? guessMode(table.times, guess) : this.guessFirst;
    let grid: TimeGrid | null = null;
    if (table.times) {
      grid = guessFirst === this.guessFirst && this.grid ? moveKey(this.grid, table.times, index, timeOf(this.table, index)) : gridFor(table.times, guessFirst);
    }
    let keyList: Key[] | null = null;
    if (this.keyList) {
      keyList = this.keyList.slice();
      keyList[index] = Object.freeze({ ...modes?.[index]?.fields, t: timeOf(table, index), p: table.values[index] as number });
      Object.freeze(keyList);
    }
    return new KeyedSpline(this.options, rule, table, segments, grid, guess, guessFirst, keyList, modes);
  }

  get keys(): readonly Key[] {
    this.keyList ??= keyList(this.table, this.modes);
    return this.keyList;
  }

  evaluate(t: number): number {
    // Inside the keys first: the hot path, one segment found and one Horner step, in methods V8
    // inlines here (a call per evaluation would double its cost). Each kind of times in its own
    // method: an inlined function's whole bytecode counts against V8's inlining budget, and with
    // both kinds here a sweep over explicit times lost recordAt's inlining (3.9 → 8.1 ns at 10⁶).
    if (t > this.start && t < this.end) {
      const times = this.times;
      if (times === null) return this.evenAt(t);
      // Weighted handles (explicit keys only): step 2 is a solve, off the hot path.
      if (this.weighted !== null) return this.evaluateSlow(t);
      const c = this.coefficients;
      const r = this.recordAt(t, times);
      // Record r is [t_i, c0, c1, c2, c3], and t_{i+1} the next one's first number (segments.ts).
      const a = c[r] as number;
      const u = (t - a) / ((c[r + 5] as number) - a);
      return (c[r + 1] as number) + u * ((c[r + 2] as number) + u * ((c[r + 3] as number) + u * (c[r + 4] as number)));
    }
    // The end keys themselves, which every sweep from start to end meets, and under clamp any t
    // beyond them (a sweep's last point an ulp past the end: start + k·(end − start)/(count − 1)),
    // answered here: a call that runs once in a loop makes V8 keep the caller's values in memory
    // around it for the whole loop (a sweep over 10³ uniform keys: 4.2 against 2.6 ns with the ends
    // nudged inside; over 10³ geometric keys, whose last point rounds past the end, 5.7 against 3.3).
    // Here t ≤ start, t ≥ end or NaN; t − t is 0 for a finite t (±∞ goes on to evaluateSlow's error).
    if (this.clamps && t - t === 0) return t <= this.start ? this.startValue : this.endValue;
    if (t === this.start) return this.startValue;
    if (t === this.end) return this.endValue;
    return this.evaluateSlow(t);
  }

  /** evaluate for even key times, start < t < end: the segment by a division. */
  private evenAt(t: number): number {
    const q = (t - this.start) / this.dt;
    // q ≥ 0 inside the keys and below 2³¹ for any spline that fits in memory: | 0 is ⌊q⌋, faster.
    const i = q | 0;
    const u = q - i;
    // Within rounding of a key (a t typed as a key time): locateInside snaps it onto the key.
    // snapU = segmentCount·SNAP ≥ q·SNAP, so this catches every such t with two comparisons.
    if (u <= this.snapU || u >= 1 - this.snapU || i >= this.segmentCount) return this.evaluateSlow(t);
    const c = this.coefficients;
    const j = 4 * i;
    return (c[j] as number) + u * ((c[j + 1] as number) + u * ((c[j + 2] as number) + u * (c[j + 3] as number)));
  }

  /**
   * Step 1 for explicit times, start < t < end: where segment(t)'s record starts in the table. Its
   * own method, small enough that V8 inlines it into evaluate and evaluate into the caller's loop.
   */
  private recordAt(t: number, times: Float64Array): number {
    const c = this.coefficients;
    let r: number;
    if (this.walking) {
      // A sorted sweep: t in the segment the last lookup found, or the next one (records of 5, whose
      // next's end is at r + 10; the table ends in a record [t_n, ∞, …], so the last segment has a next
      // that ends at ∞); the field is stored only on a step. Random
      // lookups load only the flag, which they seldom set (two finds in a row a segment apart): the
      // walk's own test first, with its loads of the walk's record, cost them 1–2 ns at 10³–10⁶ keys.
      r = this.lastFound;
      if (t >= (c[r] as number) && t < (c[r + 10] as number)) {
        if (t >= (c[r + 5] as number)) this.lastFound = r += 5;
        return r;
      }
      this.walking = false;
    }
    r = -1;
    if (this.guessFirst !== 'grid') {
      // The segment an even spacing or the model of the keys' times gives, or a neighbour (its
      // record beside it), else the grid.
      let i: number;
      if (this.guessFirst === 'even') {
        i = ((t - this.start) * this.evenScale) | 0;
      } else {
        const knots = this.guessKnots;
        const y = (t - this.guessOrigin) * this.guessScale;
        const k = y | 0;
        const x0 = knots[k] as number;
        i = (x0 + (y - k) * ((knots[k + 1] as number) - x0)) | 0;
      }
      if (i >= this.segmentCount) i = this.segmentCount - 1;
      r = 5 * i;
      if (t >= (c[r + 5] as number)) {
        r += 5;
        if (t >= (c[r + 5] as number)) r = -1;
      } else if ((c[r] as number) > t) {
        r -= 5;
        if ((c[r] as number) > t) r = -1;
      } else {
        // The guess itself: random lookups' usual case, done without reading the field.
        return (this.lastFound = r);
      }
    }
    if (r < 0) {
      // The segment at the start of t's bucket; the next record (beside it in memory) when a
      // key falls between the two, and a search of the bucket's keys when more than one does.
      const first = this.gridFirst;
      const bucket = ((t - this.gridOrigin) * this.gridScale) | 0;
      const i = first[bucket] as number;
      r = 5 * i;
      if (t >= (c[r + 5] as number)) {
        r += 5;
        if (t >= (c[r + 5] as number)) r = 5 * searchBucket(times, t, i + 2, first[bucket + 1] as number);
      }
    }
    // A walk starting: the search found the segment the last lookup found, or the next one.
    const found = this.lastFound;
    this.lastFound = r;
    if (r === found || r === found + 5) this.walking = true;
    return r;
  }

  /**
   * Off the hot path: within rounding of a uniform key, at or beyond the end keys, or not a finite
   * t at all. One call site for all of them: a sweep meets t = start first and a key time later,
   * and a second site seen only then would make V8 throw away and rebuild the optimised caller.
   */
  private evaluateSlow(t: number): number {
    if (t > this.start && t < this.end) return this.evaluateAt(this.locateInside(t), this.u);
    if (t - t !== 0) throw new SplineError(`t must be a finite number, got ${String(t)}`);
    if (this.cycle !== null && (t < this.start || t > this.end)) {
      const wrap = schemes().floatCycle(this.cycle, t, this.span);
      return this.evaluate(wrap.wrapped) + wrap.offset;
    }
    if (t <= this.start) {
      if (t === this.start) return this.startValue;
      return this.extrapolates ? this.startValue + this.startSlope * (t - this.start) : this.startValue;
    }
    if (t === this.end) return this.endValue;
    return this.extrapolates ? this.endValue + this.endSlope * (t - this.end) : this.endValue;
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
    if (this.cycle !== null && region !== 'inside') return schemes().cycledLookup(this.cycle, t, region, this.span, (w) => this.lookup(w));
    let segment = 0;
    let u = 0;
    let solve: readonly SolveStep[] | null = null;
    if (region === 'after') {
      segment = this.segmentCount - 1;
      u = 1;
    } else if (region === 'inside' && this.table.count > 1) {
      segment = this.locate(t);
      u = this.u;
      // The trace records the solve that evaluate does without a record (the same iterations, the same u).
      if (t > this.start && t < this.end && this.weighted?.[segment]) solve = this.solveTime(segment, t).steps;
    }
    const step3 = this.rule.step3(segment);
    const controls = step3.controls;
    const lookup: Lookup = {
      t,
      region,
      segment,
      t0: timeOf(this.table, segment),
      t1: timeOf(this.table, Math.min(segment + 1, this.table.count - 1)),
      u,
      controls,
      weights: bernsteinWeights(controls.length - 1, u),
      p: this.evaluate(t),
      mode: step3.mode,
    };
    if (region !== 'inside' && this.extrapolates) lookup.slope = region === 'before' ? this.startSlope : this.endSlope;
    if (step3.tangents) lookup.tangents = step3.tangents;
    if (step3.timeControls) lookup.timeControls = step3.timeControls;
    if (solve) lookup.solve = solve;
    return lookup;
  }

  lookupExact(t: number): ExactLookup {
    requireFinite('t', t);
    const region = this.regionOf(t);
    const keys = exactKeys(this.table);
    this.exactRule ??= controlRule(rationals, keys, this.options, this.modes);
    // A weighted segment's u solves a cubic, irrational in general: the exact lookup takes the float solve's u.
    const solveAt = (i: number, at: Rational): SolvedU | null => (this.weighted?.[i] ? this.solveTime(i, at.toNumber()) : null);
    if (this.cycle !== null && region !== 'inside') {
      const cycle = schemes().exactCycle(this.cycle, Rational.from(t), keys);
      const inner = exactLookup(this.table, this.options, cycle.wrapped, 'inside', null, this.exactRule, keys, solveAt);
      return { ...inner, t: Rational.from(t), region, p: inner.p.add(cycle.offset), cycle };
    }
    const segment =
      region === 'inside' && this.table.times && this.table.count > 1 ? this.locate(t) : null;
    return exactLookup(this.table, this.options, Rational.from(t), region, segment, this.exactRule, keys, solveAt);
  }

  /** Step 2 of weighted segment i: solve t(u) = t on its time control points. */
  private solveTime(i: number, t: number): SolvedU {
    const c = this.timeControls as Float64Array;
    return schemes().solveU([c[4 * i] as number, c[4 * i + 1] as number, c[4 * i + 2] as number, c[4 * i + 3] as number], t);
  }

  controls(segment: number): readonly number[] {
    requireSegment(segment, this.segmentCount);
    return this.rule.controls(segment);
  }

  sample(times: ArrayLike<number>, out: Float64Array = new Float64Array(times.length)): Float64Array {
    return sampleTimes(this.each, times, out);
  }

  sampleRange(tStart: number, tEnd: number, count: number, out: Float64Array = new Float64Array(count)): Float64Array {
    return sampleEvenly(this.each, tStart, tEnd, count, out);
  }

  /** The bulk calls' loop: explicit times walk on from the last segment in a local (walkEach); others evaluate each t. */
  private get each(): EvaluateEach {
    return this.times !== null && this.weighted === null ? (times, count, out) => this.walkEach(times, count, out) : eachOf(this);
  }

  /**
   * evaluate at each time with step 1 a walk: the segment found last, held in a local, or the
   * next (sorted times need no search and no field written per point). A t off those two
   * segments, or outside the keys, is evaluate's, and the walk goes on from the segment it found.
   * The same float operations as evaluate's hot path, so the same values bit for bit.
   */
  private walkEach(times: ArrayLike<number>, count: number, out: Float64Array): void {
    const c = this.coefficients;
    const start = this.start;
    const end = this.end;
    let r = this.lastFound;
    for (let k = 0; k < count; k++) {
      const t = times[k] as number;
      if (t > start && t < end && t >= (c[r] as number) && t < (c[r + 10] as number)) {
        if (t >= (c[r + 5] as number)) r += 5;
        const a = c[r] as number;
        const u = (t - a) / ((c[r + 5] as number) - a);
        out[k] = (c[r + 1] as number) + u * ((c[r + 2] as number) + u * ((c[r + 3] as number) + u * (c[r + 4] as number)));
      } else {
        out[k] = this.evaluate(t);
        r = this.lastFound;
      }
    }
  }

  continuity(): ContinuityJoin[] {
    const joins = schemes().continuityReport(
      (i) => this.coefficients.subarray(this.stride * i + this.offset, this.stride * i + this.offset + 4),
      (i) => this.duration(i),
      (i) => timeOf(this.table, i),
      this.table.count,
      (i) => (this.weighted?.[i] ? (this.timeControls as Float64Array).subarray(4 * i, 4 * i + 4) : null),
    );
    return this.cycle === null ? joins : joins.concat(schemes().cycleSeams(this, this.span, this.cycle, this.table.count - 1));
  }

  private regionOf(t: number): Region {
    return t < this.start ? 'before' : t > this.end ? 'after' : 'inside';
  }

  private duration(segment: number): number {
    const times = this.table.times;
    return times ? (times[segment + 1] as number) - (times[segment] as number) : this.table.dt;
  }

  private evaluateAt(i: number, u: number): number {
    const c = this.coefficients;
    const j = this.stride * i + this.offset;
    return (c[j] as number) + u * ((c[j + 1] as number) + u * ((c[j + 2] as number) + u * (c[j + 3] as number)));
  }

  /** Steps 1 and 2 for t in [start, end]: returns the segment and leaves u in this.u. */
  private locate(t: number): number {
    if (t < this.end) return t > this.start ? this.locateInside(t) : ((this.u = 0), 0);
    this.u = this.table.count > 1 ? 1 : 0;
    return this.segmentCount - 1;
  }

  /** Steps 1 and 2 for start < t < end. */
  private locateInside(t: number): number {
    const times = this.times;
    if (times !== null) {
      const i = this.recordAt(t, times) / 5;
      const a = times[i] as number;
      this.u = (t - a) / ((times[i + 1] as number) - a);
      if (this.weighted?.[i]) {
        const c = this.timeControls as Float64Array;
        this.u = schemes().solveUValue(c[4 * i] as number, c[4 * i + 1] as number, c[4 * i + 2] as number, c[4 * i + 3] as number, t);
      }
      return i;
    }
    const q = (t - this.start) / this.dt;
    let i = Math.floor(q);
    let u = q - i;
    // A t typed as a key's time (0.3 with dt = 0.1) can land an ulp short of it: put it on the
    // key, so the float lookup names the same segment as the exact one.
    if (1 - u <= q * SNAP) {
      i += 1;
      u = 0;
    } else if (u <= q * SNAP) {
      u = 0;
    }
    if (i >= this.segmentCount) {
      i = this.segmentCount - 1;
      u = 1;
    }
    this.u = u;
    return i;
  }

  private derivativeOfOrder(order: 1 | 2, t: number, side: Side | undefined): number {
    requireFinite('t', t);
    const before = side === 'left' ? t <= this.start : t < this.start;
    const after = side === 'right' ? t >= this.end : t > this.end;
    if (this.cycle !== null && (before || after)) {
      return schemes().cycledDerivative(this.cycle, order, t, this.span, side, (o, w, s) => this.derivativeOfOrder(o, w, s));
    }
    if (before || after) return this.extrapolates && order === 1 ? (before ? this.startSlope : this.endSlope) : 0;
    if (this.table.count === 1) return 0;
    let i = this.locate(t);
    let u = this.u;
    if (side === 'left' && u === 0 && i > 0) {
      i -= 1;
      u = 1;
    }
    // At the first and last key, the same end slopes extrapolation continues along.
    if (order === 1 && i === 0 && u === 0) return this.startSlope;
    if (order === 1 && i === this.segmentCount - 1 && u === 1) return this.endSlope;
    return this.segmentDerivative(order, i, u);
  }

  /** The slope of segment i at its start or end, in time units, from its end control points. */
  private endSlopeOf(i: number, end: 'start' | 'end'): number {
    const b = this.controls(i);
    const n = b.length - 1;
    // A constant segment holds its value: flat at both ends.
    if (n === 0) return 0;
    const rise = end === 'start' ? (b[1] as number) - (b[0] as number) : (b[n] as number) - (b[n - 1] as number);
    if (this.weighted?.[i]) {
      // dp/dt = (dp/du)/(dt/du) = 3(b1 − b0)/(3(a1 − a0)) at the start, likewise at the end.
      const a = (this.timeControls as Float64Array).subarray(4 * i, 4 * i + 4);
      const run = end === 'start' ? (a[1] as number) - (a[0] as number) : (a[3] as number) - (a[2] as number);
      return rise / run;
    }
    return (n * rise) / this.duration(i);
  }

  /** d/dt or d²/dt² of segment i at u: the power form differentiated, over the duration. */
  private segmentDerivative(order: 1 | 2, i: number, u: number): number {
    const c = this.coefficients;
    const j = this.stride * i + this.offset;
    if (this.weighted?.[i]) return this.weightedDerivative(order, i, u);
    const h = this.duration(i);
    if (order === 1) {
      return ((c[j + 1] as number) + u * (2 * (c[j + 2] as number) + 3 * u * (c[j + 3] as number))) / h;
    }
    return (2 * (c[j + 2] as number) + 6 * u * (c[j + 3] as number)) / (h * h);
  }

  /**
   * A weighted segment is (t(u), p(u)), both cubic: dp/dt = p'/t' and d²p/dt² = (p''t' − p't'')/t'³,
   * the chain rule with u as the parameter.
   */
  private weightedDerivative(order: 1 | 2, i: number, u: number): number {
    const c = this.coefficients;
    const j = this.stride * i + this.offset;
    const [c1, c2, c3] = [c[j + 1] as number, c[j + 2] as number, c[j + 3] as number];
    const [dt, ddt] = schemes().timeDerivatives((this.timeControls as Float64Array).subarray(4 * i, 4 * i + 4), u);
    const dp = c1 + u * (2 * c2 + 3 * u * c3);
    if (order === 1) return dp / dt;
    const ddp = 2 * c2 + 6 * u * c3;
    return (ddp * dt - dp * ddt) / (dt * dt * dt);
  }
}

/**
 * A keyframe spline through the given keys: explicit { t, p } pairs, or values at uniform
 * times. Throws SplineError naming the key when the keys are not usable.
 */
export function createSpline(keys: readonly Key[] | UniformKeys, options?: CreateSplineOptions): Spline {
  const resolved = resolveOptions(options);
  requireSchemes(resolved, keys);
  const { table, ownFields } = checkedKeys(keys);
  checkEnds(table, resolved);
  const modes = isUniformKeys(keys) || !ownFields ? null : schemes().keyModes(keys);
  checkKeyModes(resolved, modes);
  if (resolved.interpolation === 'b-spline') return schemes().createBSpline(table, resolved);
  const rule = controlRule(floats, floatKeys(table), resolved, modes);
  const segments = powerCoefficients(table, rule, hasWeights(modes));
  const guess = table.times && table.count > 1 ? timeGuess(table.times) : null;
  const guessFirst = guess !== null && table.times ? guessMode(table.times, guess) : 'grid';
  const grid = table.times ? gridFor(table.times, guessFirst) : null;
  return new KeyedSpline(resolved, rule, table, segments, grid, guess, guessFirst, null, modes);
}
