import type { ResolvedTangentRule, TangentRuleName } from '../spline/core';

/*
 * The figure's tangent rule: a name, or a rule with its parameters (cardinal's tension,
 * Kochanek-Bartels's tension, continuity and bias); a missing parameter is 0, the lecture's rule.
 * In the URL and the attributes it is written as tangent-params.ts says.
 */

/** Kochanek-Bartels's three parameters, in the order `tcb` lists them. */
export const TCB_PARTS = ['tension', 'continuity', 'bias'] as const;
export type Tcb = readonly [number, number, number];

/** The rule a menu's name stands for, with the parameters given (or kept from `previous`, else 0). */
export function tangentRule(name: TangentRuleName, given: { tension?: number; tcb?: Tcb } = {}, previous?: ResolvedTangentRule): ResolvedTangentRule {
  const was = previous === undefined ? null : ruleShape(previous);
  if (name === 'cardinal') return Object.freeze({ rule: name, tension: given.tension ?? was?.[0] ?? 0 });
  if (name === 'kochanek-bartels') {
    const [tension, continuity, bias] = given.tcb ?? was ?? [0, 0, 0];
    return Object.freeze({ rule: name, tension, continuity, bias });
  }
  return name;
}

/** A rule's [T, C, B] (cardinal: [tension, 0, 0]); null for the rules without parameters. */
export function ruleShape(rule: ResolvedTangentRule): Tcb | null {
  if (typeof rule === 'string') return null;
  return rule.rule === 'cardinal' ? [rule.tension, 0, 0] : [rule.tension, rule.continuity, rule.bias];
}
