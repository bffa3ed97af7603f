import { createSpline, SplineError, type Handle, type HandleMode, type Key, type KeyFields, type KeyInterpolation } from '../spline/core';
import { hasOwnFields } from '../spline/key-modes';
import { parseNumber, quote, type Parsed } from './number';
import { parseTcb } from './tangent-params';
import { registerKeyFieldsReader } from './key-fields';

/*
 * A key's own fields in the `keys` syntax: `t:p` then `~`-separated parts, e.g.
 *   2:2~constant            the segment starting at key 1 holds its value (also ~linear, ~cubic)
 *   2:2~tcb(0.5;0;-0.5)     key 1's own Kochanek-Bartels tension;continuity;bias
 *   2:2~broken~in(1)~out(-2@0.25)   handles: auto / aligned / broken, slopes dp/dt, @ a weight
 * `;` and `@` stay readable in the address; `,` and `:` already separate keys and t from p.
 */

const MODES: readonly KeyInterpolation[] = ['constant', 'linear', 'cubic'];
const HANDLES: readonly HandleMode[] = ['auto', 'aligned', 'broken'];
const EXPECTED = 'constant, linear, cubic, auto, aligned, broken, tcb(T;C;B), in(slope), out(slope@weight)';

type Mutable = { -readonly [K in keyof KeyFields]: KeyFields[K] };
const fail = <T>(message: string): Parsed<T> => ({ ok: false, message });

export function parseHandle(text: string): Parsed<Handle> {
  const [slopeText, weightText, extra] = text.split('@');
  if (extra !== undefined) return fail(`${quote(text)} has more than one "@" (slope@weight)`);
  const slope = parseNumber(slopeText ?? '');
  if (!slope.ok) return fail(`slope ${slope.message}`);
  if (weightText === undefined) return { ok: true, value: { slope: slope.value } };
  const weight = parseNumber(weightText);
  if (!weight.ok) return fail(`weight ${weight.message}`);
  return { ok: true, value: { slope: slope.value, weight: weight.value } };
}

/** The parts after a key's `t:p`, as the key's fields; the math checks how they go together. */
export function parseKeyFields(parts: readonly string[]): Parsed<KeyFields> {
  const fields: Mutable = {};
  for (const raw of parts) {
    const part = raw.trim().toLowerCase();
    const call = /^(tcb|in|out)\((.*)\)$/.exec(part);
    if ((MODES as readonly string[]).includes(part)) fields.interpolation = part as KeyInterpolation;
    else if ((HANDLES as readonly string[]).includes(part)) fields.handles = part as HandleMode;
    else if (call?.[1] === 'tcb') {
      const tcb = parseTcb(call[2]!.replace(/;/g, ','));
      if (!tcb.ok) return fail(`tcb ${tcb.message.replace(/,/g, ';')}`);
      fields.tcb = tcb.value;
    } else if (call) {
      const handle = parseHandle(call[2]!);
      if (!handle.ok) return fail(`${call[1]} ${handle.message}`);
      fields[call[1] as 'in' | 'out'] = handle.value;
    } else return fail(`${quote(raw.trim())} is not a key mode (expected ${EXPECTED})`);
  }
  return { ok: true, value: fields };
}

/** Why keys with modes cannot make a spline (the math's own message: a weight out of (0, 1), aligned slopes that differ, …), or null. */
export function keyFieldsProblem(keys: readonly Key[]): string | null {
  if (!keys.some(hasOwnFields)) return null;
  try {
    createSpline(keys as Key[], { interpolation: 'catmull-rom' });
    return null;
  } catch (e) {
    if (e instanceof SplineError) return e.message;
    throw e;
  }
}

// Read by parse.ts once this is loaded (key-fields.ts): a first view's keys have no fields of their own.
registerKeyFieldsReader({ parseKeyFields, keyFieldsProblem });
