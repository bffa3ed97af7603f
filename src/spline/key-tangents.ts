import type { Arithmetic } from './arithmetic.ts';
import { type KeyAccess, catmullRomTangent } from './catmull-rom.ts';
import { type TangentUnit, handleOffset } from './handle-offset.ts';
import type { HandleMode, KeyModes } from './key-modes.ts';
import { schemes } from './parts.ts';
import { type ResolvedTangentRule, type TangentRuleName, ruleName } from './tangent-rules.ts';

/** One side of a key, as step 3 uses it. */
export interface SideTangent<T> {
  /** dp/du in the segment on this side: d⁻ (arriving, the segment before) or d⁺ (leaving, the one after). */
  readonly d: T;
  /** The same tangent as a slope in time, dp/dt = d/h. */
  readonly slope: T;
  /** The handle's time offset as a fraction of the segment's duration; null for the default, a third. */
  readonly weight: T | null;
  /** How far the handle's value is from the key: b1 − p_i leaving, p_{i+1} − b2 arriving. */
  readonly offset: T;
}

/** A key's two tangents and where they come from. */
export interface KeyTangents<T> {
  readonly key: number;
  /** The spline's rule, which computed the tangents unless the key has its own. */
  readonly rule: TangentRuleName;
  /** 'rule': from the spline's rule; 'tcb': Kochanek-Bartels with the key's own tcb; 'handles': the key's explicit slopes. */
  readonly source: 'rule' | 'tcb' | 'handles';
  readonly handles: HandleMode;
  /** The key's own [T, C, B] when source is 'tcb'. */
  readonly tcb: readonly [T, T, T] | null;
  /** d⁻: arriving at the key, in the segment before it (null at the first key). */
  readonly in: SideTangent<T> | null;
  /** d⁺: leaving the key, in the segment after it (null at the last key). */
  readonly out: SideTangent<T> | null;
}

interface RawTangent<T> {
  value: T;
  unit: TangentUnit;
  weight: T | null;
}

function ruleTangents<T>(A: Arithmetic<T>, keys: KeyAccess<T>, rule: ResolvedTangentRule, j: number, closed: boolean): [T, T, TangentUnit] {
  if (keys.count === 1) return [A.int(0), A.int(0), 't'];
  if (rule === 'uniform') {
    const d = catmullRomTangent(A, keys, j, 'uniform', closed);
    return [d, d, 'u'];
  }
  if (rule === 'time-scaled') {
    const m = catmullRomTangent(A, keys, j, 'time-scaled', closed);
    return [m, m, 't'];
  }
  // The other rules are among the schemes (rule-tangents.ts), registered before such a spline is built.
  return schemes().ruleTangents(A, keys, rule, j);
}

/** Key j's raw tangents: [in, out] in their units, with the handles' weights, and their source. */
function rawTangents<T>(
  A: Arithmetic<T>,
  keys: KeyAccess<T>,
  modes: KeyModes,
  rule: ResolvedTangentRule,
  j: number,
  closed: boolean,
): { in: RawTangent<T>; out: RawTangent<T>; source: KeyTangents<T>['source']; tcb: readonly [T, T, T] | null } {
  const mode = modes?.[j] ?? null;
  if (mode?.tcb) {
    const tcb = [A.num(mode.tcb[0]), A.num(mode.tcb[1]), A.num(mode.tcb[2])] as const;
    const [dIn, dOut] = schemes().kochanekBartelsTangents(A, keys, j, tcb);
    return { in: { value: dIn, unit: 'u', weight: null }, out: { value: dOut, unit: 'u', weight: null }, source: 'tcb', tcb };
  }
  const ruled = mode?.in && mode.out ? null : ruleTangents(A, keys, rule, j, closed);
  const side = (handle: { slope: number; weight?: number } | null, k: 0 | 1): RawTangent<T> => {
    if (handle) return { value: A.num(handle.slope), unit: 't', weight: handle.weight === undefined ? null : A.num(handle.weight) };
    const [dIn, dOut, unit] = ruled!;
    return { value: k === 0 ? dIn : dOut, unit, weight: null };
  };
  const source = mode && mode.handles !== 'auto' ? 'handles' : 'rule';
  return { in: side(mode?.in ?? null, 0), out: side(mode?.out ?? null, 1), source, tcb: null };
}

function sideTangent<T>(A: Arithmetic<T>, raw: RawTangent<T>, h: T): SideTangent<T> {
  const d = raw.unit === 'u' ? raw.value : A.mul(raw.value, h);
  const slope = raw.unit === 'u' ? A.div(raw.value, h) : raw.value;
  return { d, slope, weight: raw.weight, offset: handleOffset(A, raw.value, raw.unit, h, raw.weight) };
}

/**
 * Key j's tangents on the sides that have a segment (both, unless j is an end key). `closed`
 * (Catmull-Rom's ends: 'closed') wraps the neighbours of the lecture's two rules across the seam;
 * the other rules are not offered with it (combinations.ts).
 */
export function keyTangents<T>(
  A: Arithmetic<T>,
  keys: KeyAccess<T>,
  modes: KeyModes,
  rule: ResolvedTangentRule,
  j: number,
  closed = false,
): KeyTangents<T> {
  const raw = rawTangents(A, keys, modes, rule, j, closed);
  const last = keys.count - 1;
  return {
    key: j,
    rule: ruleName(rule),
    source: raw.source,
    handles: modes?.[j]?.handles ?? 'auto',
    tcb: raw.tcb,
    in: j > 0 ? sideTangent(A, raw.in, A.sub(keys.t(j), keys.t(j - 1))) : null,
    out: j < last ? sideTangent(A, raw.out, A.sub(keys.t(j + 1), keys.t(j))) : null,
  };
}
