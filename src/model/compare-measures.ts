import type { Spline } from '../spline/core';
import type { CompareEntry } from './compare';

/*
 * compare='s measures at t, each from the entry's own spline (compare.ts makes them): p and its
 * derivatives, its continuity order, whether it passes through the keys, how many segments a key
 * moves, how far it overshoots. The compare view's (a chunk of the why views): a figure draws the
 * curves, the table comes with the view.
 */

export interface Overshoot {
  /** How far the curve leaves the range of a segment's two keys, at most (0: never). */
  readonly amount: number;
  /** Where: the time and value of the farthest point outside. */
  readonly t: number;
  readonly p: number;
}

/** Samples per segment for the overshoot: a cubic's extremum is found to about 1/64 of a segment. */
const OVERSHOOT_SAMPLES = 64;
/** Past this many key intervals the measures are not computed: the table says so. */
export const MEASURE_LIMIT = 200;

/** The largest distance by which the curve leaves [min(p_i, p_{i+1}), max(p_i, p_{i+1})] on some interval (sampled). */
export function overshoot(spline: Spline): Overshoot {
  const keys = spline.keys;
  let best: Overshoot = { amount: 0, t: keys[0]!.t, p: keys[0]!.p };
  for (let i = 0; i + 1 < keys.length; i++) {
    const a = keys[i]!;
    const b = keys[i + 1]!;
    const lo = Math.min(a.p, b.p);
    const hi = Math.max(a.p, b.p);
    for (let s = 1; s < OVERSHOOT_SAMPLES; s++) {
      const t = a.t + ((b.t - a.t) * s) / OVERSHOOT_SAMPLES;
      const p = spline.evaluate(t);
      const out = Math.max(lo - p, p - hi);
      if (out > best.amount) best = { amount: out, t, p };
    }
  }
  return best;
}

/** The lowest continuity order over the inner keys (C2 is the highest the report tells). */
export function continuityOrder(spline: Spline): 'C0' | 'C1' | 'C2' | 'none' {
  const ranks = ['none', 'C0', 'C1', 'C2'] as const;
  let lowest = 3;
  for (const join of spline.continuity()) {
    if (join.seam) continue;
    lowest = Math.min(lowest, ranks.indexOf(join.order));
  }
  return ranks[lowest]!;
}

/** Whether the curve passes through every key (to rounding). */
export function interpolatesKeys(spline: Spline): boolean {
  const scale = Math.max(1, ...spline.keys.map((k) => Math.abs(k.p)));
  return spline.keys.every((k) => Math.abs(spline.evaluate(k.t) - k.p) <= 1e-9 * scale);
}

/**
 * How many key intervals change when the middle key moves by 1 (a B-spline's pieces are counted on
 * the key intervals too, by sampling them): a local scheme moves a few, a global one all of them.
 */
export function segmentsMoved(spline: Spline): { moved: number; of: number } {
  const keys = spline.keys;
  const of = Math.max(0, keys.length - 1);
  if (keys.length < 2) return { moved: 0, of };
  const k = Math.floor(keys.length / 2);
  const moved = spline.withKey(k, { t: keys[k]!.t, p: keys[k]!.p + 1 });
  const scale = Math.max(1, ...keys.map((key) => Math.abs(key.p)));
  let count = 0;
  for (let i = 0; i + 1 < keys.length; i++) {
    const a = keys[i]!.t;
    const b = keys[i + 1]!.t;
    for (let s = 1; s < 16; s++) {
      const t = a + ((b - a) * s) / 16;
      if (Math.abs(moved.evaluate(t) - spline.evaluate(t)) > 1e-9 * scale) {
        count++;
        break;
      }
    }
  }
  return { moved: count, of };
}

export interface CompareRow {
  readonly entry: CompareEntry;
  readonly spline: Spline;
  readonly p: number;
  readonly dp: number;
  readonly d2p: number;
  /** Null past MEASURE_LIMIT keys. */
  readonly measures: {
    readonly order: 'C0' | 'C1' | 'C2' | 'none';
    readonly interpolates: boolean;
    readonly local: { moved: number; of: number };
    readonly overshoot: Overshoot;
  } | null;
}

/** The measures that do not depend on t, kept per spline (a t move must not redo them). */
const measured = new WeakMap<Spline, NonNullable<CompareRow['measures']>>();

/** One table row: the entry's values at t and its t-independent measures. */
export function compareRow(entry: CompareEntry, spline: Spline, t: number): CompareRow {
  let measures = measured.get(spline) ?? null;
  if (!measures && spline.keys.length <= MEASURE_LIMIT) {
    measures = { order: continuityOrder(spline), interpolates: interpolatesKeys(spline), local: segmentsMoved(spline), overshoot: overshoot(spline) };
    measured.set(spline, measures);
  }
  return { entry, spline, p: spline.evaluate(t), dp: spline.derivative(t), d2p: spline.secondDerivative(t), measures };
}
