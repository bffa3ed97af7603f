import { SplineError } from './errors.ts';
import { type KeyModes, hasOwnFields } from './key-modes.ts';
import type { Key, UniformKeys } from './types.ts';

/**
 * Validated keys in flat arrays: values always, times only when they are explicit
 * (uniform times follow from the index, as the lecture stores them: t_i = start + i·dt).
 */
export interface KeyTable {
  readonly count: number;
  readonly values: Float64Array;
  readonly times: Float64Array | null;
  /** The first key's time. */
  readonly start: number;
  readonly dt: number;
}

export function isUniformKeys(input: readonly Key[] | UniformKeys): input is UniformKeys {
  return !Array.isArray(input);
}

function checkValue(i: number, p: unknown): number {
  if (typeof p !== 'number' || !Number.isFinite(p)) {
    throw new SplineError(`key ${i}: value ${String(p)} is not a finite number`, i);
  }
  return p;
}

/** Key i's time, after checking the key is an object with a finite time. */
function checkTime(i: number, key: Key): number {
  if (key === null || typeof key !== 'object') {
    throw new SplineError(`key ${i}: expected an object { t, p }, got ${String(key)}`, i);
  }
  const t = key.t;
  if (typeof t !== 'number' || !Number.isFinite(t)) {
    throw new SplineError(`key ${i}: time ${String(t)} is not a finite number`, i);
  }
  return t;
}

function explicitTable(keys: readonly Key[]): CheckedKeys {
  const count = keys.length;
  const values = new Float64Array(count);
  const times = new Float64Array(count);
  let previous = -Infinity;
  let ownFields = false;
  // The checks inline, the messages in badKey: a call per key that returns a double boxes it
  // (two heap numbers per key, 2.3 MB of garbage for 10⁵ keys, and the scavenges it costs).
  for (let i = 0; i < count; i++) {
    const key = keys[i] as Key;
    if (key === null || typeof key !== 'object') badKey(keys, i, times);
    const t = key.t;
    const p = key.p;
    // x − x is 0 for a finite number, NaN for ±Infinity and NaN.
    if (typeof t !== 'number' || typeof p !== 'number' || t - t !== 0 || p - p !== 0 || !(t > previous)) badKey(keys, i, times);
    values[i] = p;
    times[i] = t;
    previous = t;
    // Here, on the key just read, rather than in a second pass over the keys: that pass took a
    // build of 10⁵ keys 0.3 ms of its 2.5.
    if (!ownFields && hasOwnFields(key)) ownFields = true;
  }
  return { table: { count, values, times, start: times[0] as number, dt: 0 }, ownFields };
}

/** Throws the SplineError for key i, the first key explicitTable's checks refused (keys before it are in times). */
function badKey(keys: readonly Key[], i: number, times: Float64Array): never {
  const key = keys[i] as Key;
  const t = checkTime(i, key);
  checkValue(i, key.p);
  throw new SplineError(`key ${i}: time ${t} is not after key ${i - 1} (time ${times[i - 1]})`, i);
}

function uniformTable(input: UniformKeys): KeyTable {
  const { values: given, start = 0, dt = 1 } = input;
  if (!Array.isArray(given)) throw new SplineError('values must be an array of numbers');
  if (typeof start !== 'number' || !Number.isFinite(start)) {
    throw new SplineError(`start must be a finite number, got ${String(start)}`);
  }
  if (typeof dt !== 'number' || !Number.isFinite(dt) || dt <= 0) {
    throw new SplineError(`dt must be a positive finite number, got ${String(dt)}`);
  }
  const count = given.length;
  const values = new Float64Array(count);
  for (let i = 0; i < count; i++) {
    const p = given[i];
    // Inline, as in explicitTable; checkValue only to throw.
    if (typeof p !== 'number' || p - p !== 0) checkValue(i, p);
    values[i] = p as number;
  }
  if (count > 1 && !Number.isFinite(start + (count - 1) * dt)) {
    throw new SplineError(`key ${count - 1}: time start + ${count - 1}·dt is not a finite number`, count - 1);
  }
  return { count, values, times: null, start, dt };
}

/** A key table, and whether some key has fields of its own (interpolation, tcb, handles: hasOwnFields). */
export interface CheckedKeys {
  readonly table: KeyTable;
  readonly ownFields: boolean;
}

export function checkedKeys(input: readonly Key[] | UniformKeys): CheckedKeys {
  if (input === null || typeof input !== 'object') {
    throw new SplineError('keys must be an array of { t, p } or { values, start, dt }');
  }
  const checked = isUniformKeys(input) ? { table: uniformTable(input), ownFields: false } : explicitTable(input);
  if (checked.table.count === 0) throw new SplineError('no keys: a spline needs at least one key');
  return checked;
}

export function keyTable(input: readonly Key[] | UniformKeys): KeyTable {
  return checkedKeys(input).table;
}

export function timeOf(table: KeyTable, i: number): number {
  return table.times ? (table.times[i] as number) : table.start + i * table.dt;
}

/** A copy of table with key `index` replaced, checked as keyTable checks it: finite, in time order. */
export function replaceKey(table: KeyTable, index: number, key: Key): KeyTable {
  if (!Number.isInteger(index) || index < 0 || index >= table.count) {
    throw new SplineError(`withKey: index ${String(index)} is not a key of this spline (0 to ${table.count - 1})`);
  }
  const t = checkTime(index, key);
  const values = table.values.slice();
  values[index] = checkValue(index, key.p);
  if (!table.times) {
    const at = timeOf(table, index);
    if (t !== at) throw new SplineError(`key ${index}: uniform keys keep their times: t must be ${at}, got ${t}`, index);
    return { ...table, values };
  }
  const times = table.times.slice();
  times[index] = t;
  const before = index > 0 ? (times[index - 1] as number) : -Infinity;
  const after = index < table.count - 1 ? (times[index + 1] as number) : Infinity;
  if (!(t > before)) throw new SplineError(`key ${index}: time ${t} is not after key ${index - 1} (time ${before})`, index);
  if (!(after > t)) throw new SplineError(`key ${index + 1}: time ${after} is not after key ${index} (time ${t})`, index + 1);
  return { ...table, values, times, start: times[0] as number };
}

/** The keys as frozen { t, p } objects, with their own fields where they have any, for Spline.keys. */
export function keyList(table: KeyTable, modes: KeyModes = null): readonly Key[] {
  const list: Key[] = [];
  for (let i = 0; i < table.count; i++) {
    // A key without fields is built without a spread: the common case, and the cheap one.
    const key = { t: timeOf(table, i), p: table.values[i] as number };
    const fields = modes?.[i]?.fields;
    list.push(Object.freeze(fields ? { ...fields, ...key } : key));
  }
  return Object.freeze(list);
}
