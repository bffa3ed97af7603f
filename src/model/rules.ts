import type { Key } from '../spline/core';
import { formatNumber as f } from './number';

/** At most this many keys: enough for any lecture, small enough to draw and serialise at once. */
export const MAX_KEYS = 10000;
/** At most this many characters per parameter; checked before any splitting so huge inputs fail fast. */
export const MAX_INPUT_LENGTH = 200000;
/** Key times and t stay within ±MAX_TIME, where doubles still resolve well below 1 (ulp 0.125). */
export const MAX_TIME = 1e15;
/** t may go this many key spans beyond the first or last key. */
export const T_SPANS = 100;

/** Key i of uniform keys sits at start + i·dt, as the math module places it. */
export function uniformTimes(count: number, start: number, dt: number): number[] {
  return Array.from({ length: count }, (_, i) => start + i * dt);
}

/** Why these keys cannot make a spline, or null. Key indices are 0-based, as in the lecture. */
export function keysProblem(keys: readonly Key[]): string | null {
  if (keys.length === 0) return 'no keys given';
  if (keys.length > MAX_KEYS) return `${keys.length} keys is too many (the limit is ${MAX_KEYS})`;
  for (let i = 0; i < keys.length; i++) {
    const { t, p } = keys[i]!;
    if (!Number.isFinite(t) || !Number.isFinite(p)) return `key ${i}: time and value must be finite numbers`;
    if (Math.abs(t) > MAX_TIME) return `key ${i}: time ${f(t)} is beyond the limit ±${f(MAX_TIME)}`;
    if (i === 0) continue;
    const prev = keys[i - 1]!.t;
    if (t === prev) return `key ${i}: time ${f(t)} repeats key ${i - 1} (two keys at the same time)`;
    if (t < prev) return `key ${i}: time ${f(t)} is not after key ${i - 1} (time ${f(prev)})`;
  }
  return null;
}

/** Why uniform keys (values at t0 + i·dt) cannot make a spline, or null. */
export function uniformProblem(count: number, t0: number, dt: number): string | null {
  if (!(dt > 0) || !Number.isFinite(dt)) return `dt must be a positive number, not ${f(dt)}`;
  if (!Number.isFinite(t0) || Math.abs(t0) > MAX_TIME) return `t0 ${f(t0)} is beyond the limit ±${f(MAX_TIME)}`;
  if (count === 0) return 'no values given';
  if (count > MAX_KEYS) return `${count} values is too many (the limit is ${MAX_KEYS})`;
  const times = uniformTimes(count, t0, dt);
  const last = times[count - 1]!;
  if (Math.abs(last) > MAX_TIME) return `the last key time ${f(last)} is beyond the limit ±${f(MAX_TIME)}`;
  for (let i = 1; i < count; i++) {
    if (!(times[i]! > times[i - 1]!)) return `dt ${f(dt)} is too small next to t0 ${f(t0)}: key ${i} lands on key ${i - 1}`;
  }
  return null;
}

/** The times t may take for these keys: T_SPANS spans either side, within ±MAX_TIME. A single key counts as span 1. */
export function tRange(keys: readonly Key[]): { min: number; max: number } {
  const start = keys[0]?.t ?? 0;
  const end = keys[keys.length - 1]?.t ?? 0;
  const span = end > start ? end - start : 1;
  return { min: Math.max(start - T_SPANS * span, -MAX_TIME), max: Math.min(end + T_SPANS * span, MAX_TIME) };
}

/** Why t is not allowed for these keys, or null. */
export function tProblem(t: number, keys: readonly Key[]): string | null {
  if (!Number.isFinite(t)) return `${f(t)} is not a finite number`;
  if (Math.abs(t) > MAX_TIME) return `${f(t)} is too large (|t| must be at most ${f(MAX_TIME)})`;
  const { min, max } = tRange(keys);
  if (t < min) return `${f(t)} is too far before the first key (allowed from ${f(min)}, ${T_SPANS} key spans before it)`;
  if (t > max) return `${f(t)} is too far after the last key (allowed up to ${f(max)}, ${T_SPANS} key spans after it)`;
  return null;
}

export function clampT(t: number, keys: readonly Key[]): number {
  const { min, max } = tRange(keys);
  return Math.min(max, Math.max(min, t)) + 0;
}
