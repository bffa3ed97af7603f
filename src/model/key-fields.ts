import type { Handle, Key, KeyFields } from '../spline/core';
import { hasOwnFields } from '../spline/key-modes';
import { formatNumber, type Parsed } from './number';

/*
 * A key's own fields in the `keys` syntax (`2:2~constant`, `~tcb(…)`, `~in(…)`): written here, read by
 * key-fields-reader.ts, which loads when a state or an edit first has them (its chunk registers it).
 */

/** What reads a key's fields: key-fields-reader.ts, once loaded. */
export interface KeyFieldsReader {
  parseKeyFields(parts: readonly string[]): Parsed<KeyFields>;
  keyFieldsProblem(keys: readonly Key[]): string | null;
}

let reader: KeyFieldsReader | null = null;

export function registerKeyFieldsReader(r: KeyFieldsReader): void {
  reader = r;
}

/** Thrown by parseKeys for keys with their own fields while their reader is still to come; the page loads it (with the schemes, which check them) and reads again. */
export class KeyFieldsNotLoaded extends Error {
  constructor() {
    super('the reader of keys’ own fields is not loaded yet');
    this.name = 'KeyFieldsNotLoaded';
  }
}

export function keyFieldsReader(): KeyFieldsReader {
  if (!reader) throw new KeyFieldsNotLoaded();
  return reader;
}

const handleText = (h: Handle) => formatNumber(h.slope) + (h.weight === undefined ? '' : `@${formatNumber(h.weight)}`);

/** A key's fields as `~` parts, in the order parseKeyFields reads them; '' for a key without. */
export function formatKeyFields(key: Key): string {
  if (!hasOwnFields(key)) return '';
  const parts: string[] = [];
  if (key.interpolation) parts.push(key.interpolation);
  if (key.tcb) parts.push(`tcb(${key.tcb.map(formatNumber).join(';')})`);
  if (key.handles) parts.push(key.handles);
  if (key.in) parts.push(`in(${handleText(key.in)})`);
  if (key.out) parts.push(`out(${handleText(key.out)})`);
  return parts.map((p) => `~${p}`).join('');
}

/** Key with one field set (undefined: removed), the others kept. */
export function withField<F extends keyof KeyFields>(key: Key, field: F, value: KeyFields[F] | undefined): Key {
  const next: Record<string, unknown> = { ...key };
  if (value === undefined) delete next[field];
  else next[field] = value;
  return next as unknown as Key;
}
