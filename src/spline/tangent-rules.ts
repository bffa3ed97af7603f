import { SplineError, shown } from './errors.ts';
import type { Tangents } from './types.ts';

/*
 * Where b1 and b2 come from (step 3). Every rule gives each key an incoming and an outgoing
 * tangent; the segment from key i to key i + 1 then has b1 = p_i + d⁺_i/3 and b2 = p_{i+1} − d⁻_{i+1}/3,
 * with d in the segment's own units (dp/du). The rules that think in time units (dp/dt) put the
 * handles a third of the segment's duration h along that slope: b1 = p_i + (h/3)·m⁺_i, the same
 * thing, since d = m·h.
 */

/** The rules that take no parameter. */
export type PlainTangentRule = Tangents | 'monotone' | 'auto-clamped' | 'flat';

/** Cardinal: the lecture's tangent times (1 − tension); tension in [−1, 1]. */
export interface CardinalRule {
  readonly rule: 'cardinal';
  readonly tension: number;
}

/** Kochanek-Bartels (1984): tension, continuity and bias, each in [−1, 1]. */
export interface KochanekBartelsRule {
  readonly rule: 'kochanek-bartels';
  readonly tension: number;
  readonly continuity: number;
  readonly bias: number;
}

/** What `tangents` accepts: a rule's name, or an object for the rules with parameters (`{ rule: name }` also names a plain one). */
export type TangentRule = PlainTangentRule | CardinalRule | KochanekBartelsRule | { readonly rule: PlainTangentRule };

/** The rule as the spline keeps it: a plain rule's name, or a frozen object with every parameter. */
export type ResolvedTangentRule = PlainTangentRule | CardinalRule | KochanekBartelsRule;

export type TangentRuleName = PlainTangentRule | 'cardinal' | 'kochanek-bartels';

const PLAIN: readonly PlainTangentRule[] = ['uniform', 'time-scaled', 'monotone', 'auto-clamped', 'flat'];

/** Tension, continuity and bias: 1 flattens the tangent (or one side of it), −1 doubles it; beyond, the curve loops. */
export const SHAPE_RANGE = { min: -1, max: 1 } as const;

const EXPECTED =
  `${PLAIN.map((r) => `'${r}'`).join(', ')}, { rule: 'cardinal', tension } or ` +
  `{ rule: 'kochanek-bartels', tension, continuity, bias }`;

export function ruleName(rule: ResolvedTangentRule): TangentRuleName {
  return typeof rule === 'string' ? rule : rule.rule;
}


/** A tension, continuity or bias: a finite number in [−1, 1], or a SplineError that says where and the range. */
export function shapeParameter(where: string, name: string, value: unknown, key?: number): number {
  if (value === undefined) {
    throw new SplineError(`${where}: ${name} is missing (tension, continuity and bias are all needed, each from −1 to 1)`, key);
  }
  if (typeof value !== 'number' || !Number.isFinite(value) || value < SHAPE_RANGE.min || value > SHAPE_RANGE.max) {
    throw new SplineError(`${where}: ${name} must be a number from −1 to 1, got ${shown(value)}`, key);
  }
  return value;
}

/** The `tangents` option checked and normalised, or a SplineError listing the rules. */
export function resolveTangents(value: unknown): ResolvedTangentRule {
  if (typeof value === 'string' && (PLAIN as readonly string[]).includes(value)) return value as PlainTangentRule;
  if (value === null || typeof value !== 'object' || Array.isArray(value)) {
    throw new SplineError(`tangents must be ${EXPECTED}, got ${shown(value)}`);
  }
  const rule: unknown = (value as { rule?: unknown }).rule;
  const fields = value as Record<string, unknown>;
  if (rule === 'cardinal') {
    return Object.freeze({ rule, tension: shapeParameter('tangents cardinal', 'tension', fields.tension) });
  }
  if (rule === 'kochanek-bartels') {
    const where = 'tangents kochanek-bartels';
    return Object.freeze({
      rule,
      tension: shapeParameter(where, 'tension', fields.tension),
      continuity: shapeParameter(where, 'continuity', fields.continuity),
      bias: shapeParameter(where, 'bias', fields.bias),
    });
  }
  if (typeof rule === 'string' && (PLAIN as readonly string[]).includes(rule)) return rule as PlainTangentRule;
  throw new SplineError(`tangents: unknown rule ${shown(rule)}: the rules are ${EXPECTED}`);
}
