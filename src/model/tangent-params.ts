import { SHAPE_RANGE, type ResolvedTangentRule } from '../spline/core';
import { formatNumber, parseNumber, type Parsed } from './number';
import { TCB_PARTS, type Tcb } from './tangents';

/*
 * The figure's tangent rule in the URL and the element's attributes: the rule's name in
 * `tangents`, and its parameters beside it, e.g. `tangents=cardinal&tension=0.5` or
 * `tangents=kochanek-bartels&tcb=0.5,0,-0.5` (tension, continuity, bias in that order).
 * A missing parameter is 0, the lecture's rule.
 */

const RANGE = `from ${formatNumber(SHAPE_RANGE.min)} to ${formatNumber(SHAPE_RANGE.max)}`.replace(/-/g, '−');

const fail = <T>(message: string): Parsed<T> => ({ ok: false, message });

function shapeNumber(text: string): Parsed<number> {
  const n = parseNumber(text.slice(0, 100));
  if (!n.ok) return fail(`${n.message}; expected a number ${RANGE}`);
  if (n.value < SHAPE_RANGE.min || n.value > SHAPE_RANGE.max) return fail(`${formatNumber(n.value)} is out of range (expected a number ${RANGE})`);
  return n;
}

/** A cardinal tension: 0 the lecture's rule, 1 flat tangents, −1 twice the lecture's. */
export function parseTension(text: string): Parsed<number> {
  return shapeNumber(text);
}

/** "0.5,0,-0.5" → [T, C, B], each from −1 to 1; every part is needed. */
export function parseTcb(text: string): Parsed<Tcb> {
  const parts = text.slice(0, 300).split(',');
  const expected = `expected tension,continuity,bias like 0.5,0,-0.5, each ${RANGE}`;
  if (parts.length > 3) return fail(`${parts.length} parts given; ${expected}`);
  const values: number[] = [];
  for (const [k, name] of TCB_PARTS.entries()) {
    const part = parts[k];
    if (part === undefined || part.trim() === '') return fail(`the ${name} (part ${k + 1} of 3) is missing; ${expected}`);
    const n = shapeNumber(part);
    if (!n.ok) return fail(`${name}: ${n.message}`);
    values.push(n.value);
  }
  return { ok: true, value: values as unknown as Tcb };
}

/** The rule as parameters: the name, and `tension` or `tcb` for the rules that have them. */
export function tangentParams(rule: ResolvedTangentRule): ['tangents' | 'tension' | 'tcb', string][] {
  const f = formatNumber;
  if (typeof rule === 'string') return [['tangents', rule]];
  if (rule.rule === 'cardinal') return [['tangents', rule.rule], ['tension', f(rule.tension)]];
  return [['tangents', rule.rule], ['tcb', [rule.tension, rule.continuity, rule.bias].map(f).join(',')]];
}
