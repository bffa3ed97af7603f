import { formatNumber } from '../../model/number';
import { Rational, type KeyTangents, type SideTangent } from '../../spline/core';
import { formatText, magnitude, mathNumber as N, spokenNumber as say, toNumber, type Num } from '../format';
import { math, mfrac, mi, mn, mrow, paren, sub, type MathChild } from '../mathml';
import type { PlotModel, LookupNumbers } from '../model';
import { hookValues } from '../model';
import { subscript } from '../plot/step-layers';
import { dot, hook, type Row, type StepContent } from './content';
import { ownRule } from './late';

/*
 * Step 3 under issue 14's rules: where b1 and b2 come from when the tangent at a key is the
 * cardinal, Kochanek-Bartels, monotone, auto-clamped or flat rule's, a key's own tcb or its
 * handles, and a segment's own mode (constant: one control point). Every rule gives key i a
 * leaving tangent d⁺_i and key i + 1 an arriving one d⁻_{i+1}, in the segment's units (dp/du):
 * b1 = p_i + d⁺_i/3, b2 = p_{i+1} − d⁻_{i+1}/3. The rules in time units (slopes m = dp/dt) put the
 * handles a third of the segment's duration Δt along the slope: b1 = p_i + m⁺_i·Δt/3.
 */

type Tangents = readonly [KeyTangents<Num>, KeyTangents<Num>];

const minus = (a: MathChild, b: MathChild) => paren(a, '−', b);
/** (1 − T), (1 + B): a parameter beside 1, negatives in parentheses. */
const onePlus = (op: '+' | '−', x: number) => paren(mn('1'), op, N(x, true));

/** Which rule made key j's tangents, in words. */
function ruleWords(k: KeyTangents<Num>, model: PlotModel): string {
  const rule = model.spline.options.tangents;
  if (k.source === 'handles') return `key ${k.key}'s own ${k.handles} handles`;
  if (k.source === 'tcb') return `key ${k.key}'s own Kochanek-Bartels T, C, B = ${k.tcb!.map(formatText).join(', ')}`;
  if (typeof rule !== 'string') {
    if (rule.rule === 'cardinal') return `cardinal, tension c = ${formatText(rule.tension)}`;
    return `Kochanek-Bartels, T = ${formatText(rule.tension)}, C = ${formatText(rule.continuity)}, B = ${formatText(rule.bias)}`;
  }
  return { uniform: 'the lecture’s uniform rule', 'time-scaled': 'time-scaled Catmull-Rom', monotone: 'monotone (Steffen 1990)', 'auto-clamped': 'auto clamped', flat: 'flat' }[rule];
}

/** The T, C, B that made key j's tangents under Kochanek-Bartels (its own, or the spline's); null for another rule. */
function tcbOf(k: KeyTangents<Num>, model: PlotModel): [number, number, number] | null {
  if (k.source === 'tcb') return k.tcb!.map(toNumber) as [number, number, number];
  const rule = model.spline.options.tangents;
  if (k.source !== 'rule' || typeof rule === 'string') return null;
  return rule.rule === 'cardinal' ? null : [rule.tension, rule.continuity, rule.bias];
}

/** A decimal parameter as the exact decimal it was typed as (0.1 is 1/10, not the double's binary fraction). */
const exact = (x: number) => Rational.from(formatNumber(x));

/** Kochanek-Bartels's weight (1 − T)(1 ± B)(1 ± C)/2 of one segment's difference, exactly. */
function weight(T: number, B: number, C: number, b: '+' | '−', c: '+' | '−'): Rational {
  const one = Rational.from(1);
  const side = (op: '+' | '−', x: number) => (op === '+' ? one.add(exact(x)) : one.sub(exact(x)));
  return one.sub(exact(T)).mul(side(b, B)).mul(side(c, C)).div(Rational.from(2));
}

/** α⁺ = (1 − T)(1 + B)(1 + C)/2 = (1 − 0.5)(1 + (−0.5))(1 + 0)/2 = 1/8, and its three siblings. */
function weightRow(letter: 'α' | 'β', sign: string, b: '+' | '−', c: '+' | '−', T: number, B: number, C: number): Row {
  return [
    math([mrow(mi(letter), mn(sign)), '=', mfrac(mrow(paren(mn('1'), '−', mi('T')), paren(mn('1'), b, mi('B')), paren(mn('1'), c, mi('C'))), mn('2'))]),
    math(['=', mfrac(mrow(onePlus('−', T), onePlus(b, B), onePlus(c, C)), mn('2'))]),
    math(['=', N(weight(T, B, C, b, c))]),
  ];
}

/**
 * Key j's tangent on one side with its rule's formula and the numbers substituted, e.g.
 * d⁺₁ = ((1 − T)(1 + B)(1 + C)/2)(p₁ − p₀) + ((1 − T)(1 − B)(1 − C)/2)(p₂ − p₁) = … for TCB.
 */
function tangentRows(model: PlotModel, k: KeyTangents<Num>, side: SideTangent<Num>, leaving: boolean): Row[] {
  const keys = model.spline.keys;
  const last = keys.length - 1;
  const j = k.key;
  const at = (m: number) => Math.min(Math.max(m, 0), last);
  const p = (m: number) => sub('p', at(m));
  const pv = (m: number) => N(keys[at(m)]!.p, true);
  const name = mrow(sub('d', j), mn(leaving ? '⁺' : '⁻'));
  const tcb = tcbOf(k, model);
  const rule = model.spline.options.tangents;
  // As step 3's lecture rows say it: which neighbour is missing, and which key stands in.
  const end = j === 0 || j === last ? [`(end rule: ${subscript('p', j === 0 ? -1 : last + 1)} does not exist; the end key ${subscript('p', j)} stands in)`] : [];
  if (tcb) {
    const [T, C, B] = tcb;
    // d⁺ weighs (1 + C) on the segment before and (1 − C) after; d⁻ the other way round.
    const [c0, c1]: ['+' | '−', '+' | '−'] = leaving ? ['+', '−'] : ['−', '+'];
    const sign = leaving ? '⁺' : '⁻';
    const rows: Row[] = [
      weightRow('α', sign, '+', c0, T, B, C),
      weightRow('β', sign, '−', c1, T, B, C),
    ];
    const alpha = mrow(mi('α'), mn(sign));
    const beta = mrow(mi('β'), mn(sign));
    const [a, b] = [weight(T, B, C, '+', c0), weight(T, B, C, '−', c1)];
    rows.push([
      math([name, '=', alpha, minus(p(j), p(j - 1)), '+', beta, minus(p(j + 1), p(j))]),
      math(['=', N(a), dot, minus(pv(j), pv(j - 1))]),
      math(['+', N(b), dot, minus(pv(j + 1), pv(j))]),
      math(['=', N(side.d)]),
      ...end,
    ]);
    return rows;
  }
  if (k.source === 'rule' && typeof rule !== 'string' && rule.rule === 'cardinal') {
    const c = rule.tension;
    return [[
      math([name, '=', mfrac(mrow(paren(mn('1'), '−', mi('c')), minus(p(j + 1), p(j - 1))), mn('2'))]),
      math(['=', mfrac(mrow(onePlus('−', c), minus(pv(j + 1), pv(j - 1))), mn('2')), '=', N(side.d)]),
      ...end,
    ]];
  }
  // The rules in time units: the slope m, and d = m·Δt in the segment's units.
  const m = mrow(sub('m', j), mn(leaving ? '⁺' : '⁻'));
  const words = k.source === 'handles'
    ? `: key ${j}'s ${leaving ? 'out' : 'in'} handle${side.weight === null ? '' : `, weight ${formatText(side.weight)}`}`
    : slopeWords(rule, j, last);
  return [[math([m, '=', N(side.slope)]), words]];
}

function slopeWords(rule: PlotModel['spline']['options']['tangents'], j: number, last: number): string {
  const end = j === 0 || j === last;
  switch (rule) {
    case 'monotone':
      return end
        ? ' (monotone, end key: (3s − m)/2, s the end segment’s secant, m the slope at its inner key)'
        : ' (monotone: 0 at an extremum, else 2·sign(s)·min(|s₀|, |s₁|, |q|/2), s₀, s₁ the secants beside the key, q the parabola’s slope)';
    case 'auto-clamped':
      return ' (auto clamped: the time-scaled Catmull-Rom slope, 0 at an extremum or an end, at most 3|s| for the secant s on each side)';
    case 'flat':
      return ' (flat: zero slope at every key)';
    default:
      return ' (dp/dt from the rule)';
  }
}

/** b1 or b2 from its key's tangent: the offset d/3, or m·Δt/3 (m·w·Δt for a weighted handle). */
function controlRow(model: PlotModel, n: LookupNumbers, k: KeyTangents<Num>, side: SideTangent<Num>, leaving: boolean): Row {
  const i = model.lookup.segment;
  const b = sub('b', leaving ? 1 : 2);
  const p = sub('p', k.key);
  const value = n.controls[leaving ? 1 : 2]!;
  const inU = tcbOf(k, model) !== null || (k.source === 'rule' && typeof model.spline.options.tangents !== 'string');
  const dt = minus(sub('t', i + 1), sub('t', i));
  const dtValue = paren(N(model.lookup.t1, true), '−', N(model.lookup.t0, true));
  const sign = mn(leaving ? '⁺' : '⁻');
  const op = leaving ? '+' : '−';
  // With the numbers in, a negative offset is subtracted (2 − 1/3), as a student writes it, not added as a negative (2 + −1/3).
  const offset = inU ? side.d : side.slope;
  const negative = toNumber(offset) < 0;
  const numberOp = negative ? (leaving ? '−' : '+') : op;
  const size = N(magnitude(offset), !inU);
  const pValue = N(model.spline.keys[k.key]!.p);
  if (inU) {
    return [math([b, '=', p, op, mfrac(mrow(sub('d', k.key), sign), mn('3'))]), math(['=', pValue, numberOp, mfrac(size, mn('3')), '=', N(value)])];
  }
  const m = mrow(sub('m', k.key), sign);
  const length: MathChild[] = side.weight === null ? [mfrac(dt, mn('3'))] : [N(side.weight), dot, dt];
  const lengthValue: MathChild[] = side.weight === null ? [mfrac(dtValue, mn('3'))] : [N(side.weight), dot, dtValue];
  return [math([b, '=', p, op, m, dot, ...length]), math(['=', pValue, numberOp, size, dot, ...lengthValue, '=', N(value)])];
}

const THIRDS =
  'With both handles at thirds (no weight), the handles’ times are t_i + Δt/3 and t_i + 2Δt/3, so time along the segment is t(u) = t_i + u·Δt, linear in u: u = (t − t_i)/Δt is exact, and step 2 needs no solve.';

function constantStep(model: PlotModel, n: LookupNumbers): StepContent {
  const i = model.lookup.segment;
  const c = n.controls[0]!;
  return {
    rows: [[math([sub('b', 0), '=', sub('p', i), '=', N(c)])], [`constant: key ${i} holds its value until key ${i + 1}, one control point`]],
    result: ['control points ', hook('controls', hookValues(model).controls, formatText(c))],
    spoken: `Step 3 of 4: segment ${i} is constant: its one control point is p ${i}, equal to ${say(c)}.`,
  };
}

/**
 * Step 3 for the rules of issue 14, or null where the lecture's own card applies (uniform and
 * time-scaled Catmull-Rom without keys of their own, linear, one key).
 */
export function tangentRuleStep(model: PlotModel, n: LookupNumbers): StepContent | null {
  const tangents: Tangents | undefined = model.exact?.tangents ?? model.lookup.tangents;
  if (model.spline.keys.length < 2 || !ownRule(model, tangents)) return null;
  if (model.lookup.mode === 'constant') return constantStep(model, n);
  const [from, to] = tangents!;
  const out = from.out!;
  const arriving = to.in!;
  const i = model.lookup.segment;
  const c = n.controls;
  const v = hookValues(model);
  const rows: Row[] = [
    [`key ${from.key}: ${ruleWords(from, model)}` + (to.source === from.source && ruleWords(to, model) === ruleWords(from, model) ? '' : `; key ${to.key}: ${ruleWords(to, model)}`)],
    ...tangentRows(model, from, out, true),
    ...tangentRows(model, to, arriving, false),
    [math([sub('b', 0), '=', sub('p', i), '=', N(c[0]!)])],
    controlRow(model, n, from, out, true),
    controlRow(model, n, to, arriving, false),
    [math([sub('b', 3), '=', sub('p', i + 1), '=', N(c[3]!)])],
  ];
  if (from.source === 'handles' || to.source === 'handles') rows.push([THIRDS]);
  const d = (x: Num) => String(typeof x === 'number' ? x : x.toNumber());
  return {
    rows,
    result: [
      'control points ', hook('controls', v.controls, c.map(formatText).join(', ')),
      `; ${subscript('d', from.key)}⁺ = `, hook('tangent-out', d(out.d), formatText(out.d)),
      `, ${subscript('d', to.key)}⁻ = `, hook('tangent-in', d(arriving.d), formatText(arriving.d)),
    ],
    spoken: `Step 3 of 4: with ${ruleWords(from, model)}, the control points of segment ${i} are ${c.map((x, k) => `b ${k} equals ${say(x)}`).join(', ')}.`,
  };
}
