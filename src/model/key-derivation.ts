import { Rational, type Ends, type ExactLookup, type KeyTangents, type Spline } from '../spline/core';

/*
 * The slope view's derivation at key i under the figure's own rule (issues 14, 15): the inputs
 * of the rule (secants, parameters), the tangents it gives key i, and the control points b2 of
 * segment i − 1 and b1 of segment i that follow. The rule's inputs are worked here from the keys,
 * the way the page writes them; the tangents and control points are the spline's own (its exact
 * lookup in the segments beside the key), so the numbers shown are the curve drawn. Everything
 * is exact, each key read as the decimal it prints as.
 */

export type DerivationRule =
  | 'uniform' | 'time-scaled' | 'cardinal' | 'kochanek-bartels' | 'monotone' | 'auto-clamped' | 'flat'
  | 'handles' | 'natural' | 'b-spline' | 'linear';

/** One side of key i: the tangent in that segment's units (d = dp/du), as a slope in time, and the control point it makes. */
export interface DerivationSide {
  readonly d: Rational;
  readonly slope: Rational;
  /** The handle's time offset as a fraction of the segment (null: the default third). */
  readonly weight: Rational | null;
  /** b2 of segment i − 1 (arriving) or b1 of segment i (leaving), and its time. */
  readonly control: Rational;
  readonly controlTime: Rational;
}

export type RuleDetail =
  | { readonly rule: 'uniform' | 'flat' | 'linear' }
  | { readonly rule: 'time-scaled'; readonly rise: Rational; readonly run: Rational }
  | { readonly rule: 'cardinal'; readonly tension: Rational }
  | { readonly rule: 'kochanek-bartels'; readonly tcb: readonly [Rational, Rational, Rational]; readonly own: boolean }
  | { readonly rule: 'monotone'; readonly case: 'two-keys' | 'extremum' | 'interior' | 'end'; readonly q: Rational | null; readonly inner: Rational | null }
  | { readonly rule: 'auto-clamped'; readonly case: 'extremum' | 'chord' | 'limited'; readonly chord: Rational | null; readonly limits: readonly Rational[] }
  | { readonly rule: 'handles'; readonly mode: 'aligned' | 'broken' }
  | { readonly rule: 'natural'; readonly ends: Ends; readonly traced: boolean }
  | { readonly rule: 'b-spline'; readonly point: { readonly t: Rational; readonly p: Rational } };

export interface KeyDerivation {
  readonly key: number;
  readonly last: number;
  readonly detail: RuleDetail;
  /** The keys standing before and after key i: the end key itself at an end, wrapped under ends: 'closed'. */
  readonly before: number;
  readonly after: number;
  /** p_i − p_before and p_after − p_i: the change over each side (0 at an end). */
  readonly secantLeft: Rational;
  readonly secantRight: Rational;
  /** The same as slopes in time (the secant over the segment's duration); null at an end. */
  readonly slopeLeft: Rational | null;
  readonly slopeRight: Rational | null;
  /** Arriving at key i (segment i − 1) and leaving it (segment i); null where there is no cubic segment. */
  readonly in: DerivationSide | null;
  readonly out: DerivationSide | null;
}

const two = Rational.of(2n);
const three = Rational.of(3n);
const abs = (x: Rational) => (x.sign() < 0 ? x.neg() : x);

/** The exact lookup in the middle of segment s, or null when it is not a cubic segment or has no exact form. */
function segmentAt(spline: Spline, s: number): ExactLookup | null {
  const keys = spline.keys;
  if (s < 0 || s >= keys.length - 1) return null;
  try {
    const l = spline.lookupExact((keys[s]!.t + keys[s + 1]!.t) / 2);
    return l.segment === s && l.controls.length === 4 ? l : null;
  } catch {
    return null;
  }
}

/** Key i's side from a segment's lookup: its tangent from the trace (or from the control point, 3(b1 − b0)) and the control point. */
function sideOf(l: ExactLookup | null, leaving: boolean, fromTrace: KeyTangents<Rational> | undefined): DerivationSide | null {
  if (!l) return null;
  const h = l.t1.sub(l.t0);
  const traced = leaving ? fromTrace?.out : fromTrace?.in;
  const control = l.controls[leaving ? 1 : 2]!;
  const offset = leaving ? control.sub(l.controls[0]!) : l.controls[3]!.sub(control);
  const weight = traced?.weight ?? null;
  const d = traced?.d ?? offset.mul(three);
  const slope = traced?.slope ?? d.div(h);
  const share = weight ?? Rational.of(1n, 3n);
  const controlTime = leaving ? l.t0.add(h.mul(share)) : l.t1.sub(h.mul(share));
  return { d, slope, weight, control, controlTime };
}

function ruleDetail(spline: Spline, i: number, k: KeyTangents<Rational> | undefined, before: number, after: number): RuleDetail {
  const o = spline.options;
  const keys = spline.keys;
  const p = (j: number) => Rational.from(keys[j]!.p);
  const t = (j: number) => Rational.from(keys[j]!.t);
  if (o.interpolation === 'linear') return { rule: 'linear' };
  if (o.interpolation === 'natural') return { rule: 'natural', ends: o.ends ?? 'natural', traced: keys.length <= 8 };
  if (k?.source === 'handles') return { rule: 'handles', mode: k.handles === 'broken' ? 'broken' : 'aligned' };
  if (k?.source === 'tcb') return { rule: 'kochanek-bartels', tcb: k.tcb!, own: true };
  const rule = o.tangents;
  if (typeof rule !== 'string') {
    const x = (v: number) => Rational.from(String(v));
    if (rule.rule === 'cardinal') return { rule: 'cardinal', tension: x(rule.tension) };
    return { rule: 'kochanek-bartels', tcb: [x(rule.tension), x(rule.continuity), x(rule.bias)], own: false };
  }
  const last = keys.length - 1;
  const secant = (a: number, b: number) => p(b).sub(p(a)).div(t(b).sub(t(a)));
  switch (rule) {
    case 'uniform':
    case 'flat':
      return { rule };
    case 'time-scaled': {
      // A missing neighbour lies one segment's duration beyond the end key (catmull-rom.ts); closed wraps a period.
      const period = t(last).sub(t(0));
      const closed = o.ends === 'closed';
      const tb = i === 0 ? (closed ? t(before).sub(period) : two.mul(t(0)).sub(t(1))) : t(before);
      const ta = i === last ? (closed ? t(after).add(period) : two.mul(t(last)).sub(t(last - 1))) : t(after);
      return { rule, rise: p(after).sub(p(before)), run: ta.sub(tb) };
    }
    case 'monotone': {
      if (last === 1) return { rule, case: 'two-keys', q: null, inner: null };
      const interior = (j: number) => {
        const s0 = secant(j - 1, j);
        const s1 = secant(j, j + 1);
        const h0 = t(j).sub(t(j - 1));
        const h1 = t(j + 1).sub(t(j));
        return { s0, s1, q: s0.mul(h1).add(s1.mul(h0)).div(h0.add(h1)) };
      };
      if (i === 0 || i === last) {
        const j = i === 0 ? 1 : last - 1;
        const { s0, s1, q } = interior(j);
        const inner = s0.sign() * s1.sign() <= 0 ? Rational.of(0n) : [abs(s1), abs(q).div(two)].reduce((m, v) => (v.compare(m) < 0 ? v : m), abs(s0)).mul(Rational.of(BigInt(2 * s0.sign())));
        return { rule, case: 'end', q: null, inner };
      }
      const { s0, s1, q } = interior(i);
      return { rule, case: s0.sign() * s1.sign() <= 0 ? 'extremum' : 'interior', q, inner: null };
    }
    case 'auto-clamped': {
      const left = p(i).sub(p(before));
      const right = p(after).sub(p(i));
      if (left.sign() * right.sign() <= 0) return { rule, case: 'extremum', chord: null, limits: [] };
      const chord = p(i + 1).sub(p(i - 1)).div(t(i + 1).sub(t(i - 1)));
      const limits = [three.mul(abs(secant(i - 1, i))), three.mul(abs(secant(i, i + 1)))];
      return { rule, case: limits.some((b) => b.compare(abs(chord)) < 0) ? 'limited' : 'chord', chord, limits };
    }
  }
}

/** The B-spline at key i: the curve's point on the key's join, (P_{i−1} + 4P_i + P_{i+1})/6, the end key itself at an end. */
function bSplineDerivation(spline: Spline, i: number, base: Omit<KeyDerivation, 'detail' | 'in' | 'out'>): KeyDerivation {
  const keys = spline.keys;
  const last = keys.length - 1;
  const at = (j: number) => Math.min(Math.max(j, 0), last);
  const P = (j: number) => ({ t: Rational.from(keys[at(j)]!.t), p: Rational.from(keys[at(j)]!.p) });
  const [a, b, c] = [P(i - 1), P(i), P(i + 1)];
  const end = i === 0 || i === last;
  const six = Rational.of(6n);
  const point = end ? b : { t: a.t.add(b.t.mul(Rational.of(4n))).add(c.t).div(six), p: a.p.add(b.p.mul(Rational.of(4n))).add(c.p).div(six) };
  // b1 of the segment leaving the point is (2P_i + P_{i+1})/3 and b2 of the one arriving (P_{i−1} + 2P_i)/3, in t and in p;
  // the slope at the point is their chord's, (p_{i+1} − p_{i−1})/(t_{i+1} − t_{i−1}) (an end: the end secant).
  const third = (x: { t: Rational; p: Rational }, y: { t: Rational; p: Rational }) => ({ t: two.mul(x.t).add(y.t).div(three), p: two.mul(x.p).add(y.p).div(three) });
  const slope = c.p.sub(a.p).div(c.t.sub(a.t));
  const side = (q: { t: Rational; p: Rational }, leaving: boolean): DerivationSide => {
    const h = leaving ? q.t.sub(point.t).mul(three) : point.t.sub(q.t).mul(three);
    return { d: slope.mul(h), slope, weight: null, control: q.p, controlTime: q.t };
  };
  // An end key is tripled: the curve starts (ends) on it with a straight piece, and has no handle there.
  return { ...base, detail: { rule: 'b-spline', point }, in: end ? null : side(third(b, a), false), out: end ? null : side(third(b, c), true) };
}

/** Key i's derivation under the spline's own rule or scheme; null with fewer than two keys or no exact form. */
export function keyDerivation(spline: Spline, i: number): KeyDerivation | null {
  const keys = spline.keys;
  const last = keys.length - 1;
  if (last < 1 || i < 0 || i > last) return null;
  const closed = spline.options.ends === 'closed';
  const before = i > 0 ? i - 1 : closed ? last - 1 : 0;
  const after = i < last ? i + 1 : closed ? 1 : last;
  try {
    const p = (j: number) => Rational.from(keys[j]!.p);
    const t = (j: number) => Rational.from(keys[j]!.t);
    const secantLeft = p(i).sub(p(before));
    const secantRight = p(after).sub(p(i));
    const base = {
      key: i,
      last,
      before,
      after,
      secantLeft,
      secantRight,
      slopeLeft: i > 0 ? secantLeft.div(t(i).sub(t(i - 1))) : null,
      slopeRight: i < last ? secantRight.div(t(i + 1).sub(t(i))) : null,
    };
    if (spline.options.interpolation === 'b-spline') return bSplineDerivation(spline, i, base);
    const leaving = segmentAt(spline, i);
    const arriving = segmentAt(spline, i - 1);
    const k = leaving?.tangents?.[0] ?? arriving?.tangents?.[1];
    const linear = spline.options.interpolation === 'linear';
    return {
      ...base,
      detail: ruleDetail(spline, i, k, before, after),
      in: linear ? null : sideOf(arriving, false, arriving?.tangents?.[1]),
      out: linear ? null : sideOf(leaving, true, leaving?.tangents?.[0]),
    };
  } catch {
    return null;
  }
}
