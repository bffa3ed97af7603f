import { Rational, type Key } from '../../spline/core';
import type { KeyDerivation } from '../../model/key-derivation';
import { formatText, mathNumber as N } from '../format';
import { math, mfrac, mi, mn, mo, mrow, msup, paren, sub, MATHML_NS, type MathChild } from '../mathml';
import { h, type VChild } from '../vnode';
import { subscript } from '../plot/step-layers';

/*
 * The slope view's seven lines (notes §6) at key i, for the figure's own rule: lines 1–3 are the
 * Bezier segment and its end slopes, the same for every rule; lines 4–7 are the rule's inputs,
 * the tangent it gives key i, then b1 of segment i and b2 of segment i − 1 from it. Pure: MathML
 * descriptions (vnode.ts) and words, drawn by slope.ts.
 */

export interface SlopeLine {
  readonly rows: VChild[];
  readonly spoken: string;
}

const oneMinusU = () => paren(mn('1'), '−', mi('u'));
const prime = (name: string) => msup(mi(name), mo('′'));
const BREAK_BEFORE = new Set(['=', '⇒', '+', '−']);

/**
 * MathML in browsers does not break lines, and a derivation line is wider than a phone. So each
 * line is cut before its top-level relations and signs into several <math> pieces that wrap
 * like words: p(u) = | (1 − u)³b₀ | + 3u(1 − u)²b₁ | + …
 */
function broken(children: readonly MathChild[]): VChild[] {
  const pieces: MathChild[][] = [[]];
  for (const c of children) {
    if (typeof c === 'string' && BREAK_BEFORE.has(c) && pieces.at(-1)!.length > 0) {
      // Alone at a piece's start the sign would be read as a prefix (−x) and lose its spacing.
      pieces.push([h(MATHML_NS, 'mo', { form: 'infix' }, [c])]);
    } else pieces.at(-1)!.push(c);
  }
  return pieces.map((piece) => math(piece));
}

const COMMON: readonly SlopeLine[] = [
  {
    rows: [
      ...broken([mi('p'), paren(mi('u')), '=', msup(oneMinusU(), mn('3')), sub('b', 0), '+', mn('3'), mi('u'), msup(oneMinusU(), mn('2')), sub('b', 1), '+',
        mn('3'), msup(mi('u'), mn('2')), oneMinusU(), sub('b', 2), '+', msup(mi('u'), mn('3')), sub('b', 3)]),
      'the cubic Bezier segment',
    ],
    spoken: 'The cubic Bezier segment in Bernstein form.',
  },
  {
    rows: [
      ...broken([prime('p'), paren(mi('u')), '=', mn('3'), msup(oneMinusU(), mn('2')), paren(sub('b', 1), '−', sub('b', 0)), '+', mn('6'), mi('u'), oneMinusU(),
        paren(sub('b', 2), '−', sub('b', 1)), '+', mn('3'), msup(mi('u'), mn('2')), paren(sub('b', 3), '−', sub('b', 2))]),
      'its derivative',
    ],
    spoken: 'Its derivative.',
  },
  {
    rows: [
      ...broken([prime('p'), paren(mn('0')), '=', mn('3'), paren(sub('b', 1), '−', sub('b', 0))]), ',',
      ...broken([prime('p'), paren(mn('1')), '=', mn('3'), paren(sub('b', 3), '−', sub('b', 2))]),
      'the first two control points set the slope at the start, the last two at the end',
    ],
    spoken: 'At the ends, p prime of 0 is 3 times b1 minus b0, and p prime of 1 is 3 times b3 minus b2.',
  },
];

const two = Rational.of(2n);
const one = Rational.of(1n);

/** What the rule's lines need: key i's neighbours as the rule reads them, and their numbers. */
interface At {
  d: KeyDerivation;
  i: number;
  P: (j: number) => MathChild;
  T: (j: number) => MathChild;
  pv: (j: number, wrap?: boolean) => MathChild;
  tv: (j: number, wrap?: boolean) => MathChild;
  p: (j: number) => Rational;
  t: (j: number) => Rational;
}

function atKey(keys: readonly Key[], d: KeyDerivation): At {
  const clamp = (j: number) => Math.min(Math.max(j, 0), d.last);
  return {
    d,
    i: d.key,
    P: (j) => sub('p', clamp(j)),
    T: (j) => sub('t', clamp(j)),
    p: (j) => Rational.from(keys[clamp(j)]!.p),
    t: (j) => Rational.from(keys[clamp(j)]!.t),
    pv: (j, wrap = false) => N(Rational.from(keys[clamp(j)]!.p), wrap),
    tv: (j, wrap = false) => N(Rational.from(keys[clamp(j)]!.t), wrap),
  };
}

const f = (k: number) => msup(sub('f', k), mo('′'));
const mSide = (i: number, sign: '⁺' | '⁻' | '') => mrow(sub('m', i), mn(sign));
const dSide = (i: number, sign: '⁺' | '⁻' | '') => mrow(sub('d', i), mn(sign));

/** Line 4 of the lecture's rules: the change over each side, f′_{i−1} = p_i − p_{i−1} and f′_i = p_{i+1} − p_i. */
function secantsLine(a: At, endNote: string): SlopeLine {
  const { d, i, P, pv } = a;
  return {
    rows: [
      ...broken([f(i - 1), '=', P(i), '−', P(d.before), '=', pv(i), '−', pv(d.before, true), '=', N(d.secantLeft)]), ',',
      ...broken([f(i), '=', P(d.after), '−', P(i), '=', pv(d.after), '−', pv(i, true), '=', N(d.secantRight)]),
      `the change over the segment on each side of key ${i}${endNote}`,
    ],
    spoken: `The secants: ${formatText(d.secantLeft)} before key ${i} and ${formatText(d.secantRight)} after it.`,
  };
}

/** Line 4 of the rules in time: the secants as slopes s = Δp/Δt on each side that has a segment. */
function timeSecantsLine(a: At, words: string): SlopeLine {
  const { d, i, P, T, pv, tv } = a;
  const s = (k: number) => sub('s', k);
  const parts: VChild[] = [];
  if (d.slopeLeft) parts.push(...broken([s(i - 1), '=', mfrac(mrow(P(i), '−', P(i - 1)), mrow(T(i), '−', T(i - 1))), '=', mfrac(mrow(pv(i), '−', pv(i - 1, true)), mrow(tv(i), '−', tv(i - 1, true))), '=', N(d.slopeLeft)]));
  if (d.slopeLeft && d.slopeRight) parts.push(',');
  if (d.slopeRight) parts.push(...broken([s(i), '=', mfrac(mrow(P(i + 1), '−', P(i)), mrow(T(i + 1), '−', T(i))), '=', mfrac(mrow(pv(i + 1), '−', pv(i, true)), mrow(tv(i + 1), '−', tv(i, true))), '=', N(d.slopeRight)]));
  const said = [d.slopeLeft && `${formatText(d.slopeLeft)} before key ${i}`, d.slopeRight && `${formatText(d.slopeRight)} after it`].filter(Boolean).join(' and ');
  return { rows: [...parts, words], spoken: `The secants as slopes in time: ${said}.` };
}

/** Lines 6 and 7 from a tangent per segment: b1 = p_i + d⁺/3, b2 = p_i − d⁻/3. */
function perSegmentControls(a: At, name: (sign: '⁺' | '⁻') => MathChild, sign: (leaving: boolean) => '⁺' | '⁻'): SlopeLine[] {
  return [true, false].map((leaving) => {
    const side = leaving ? a.d.out : a.d.in;
    if (!side) return missingControl(a, leaving);
    const b = sub('b', leaving ? 1 : 2);
    const op = leaving ? '+' : '−';
    return {
      rows: [
        ...broken([b, '=', a.P(a.i), op, mfrac(name(sign(leaving)), mn('3')), '=', a.pv(a.i), op, mfrac(N(side.d), mn('3')), '=', N(side.control)]),
        controlWords(a.i, leaving),
      ],
      spoken: `${leaving ? `b1 of segment ${a.i}` : `b2 of segment ${a.i - 1}`} is ${formatText(side.control)}.`,
    };
  });
}

/** Lines 6 and 7 from a slope in time: b1 = p_i + m⁺·(t_{i+1} − t_i)/3 (w·Δt with a weight), b2 likewise before the key. */
function timeControls(a: At, sign: (leaving: boolean) => '⁺' | '⁻' | ''): SlopeLine[] {
  return [true, false].map((leaving) => {
    const side = leaving ? a.d.out : a.d.in;
    if (!side) return missingControl(a, leaving);
    const { i, P, T, pv, tv } = a;
    const b = sub('b', leaving ? 1 : 2);
    const op = leaving ? '+' : '−';
    const span = leaving ? paren(T(i + 1), '−', T(i)) : paren(T(i), '−', T(i - 1));
    const spanValue = leaving ? paren(tv(i + 1), '−', tv(i, true)) : paren(tv(i), '−', tv(i - 1, true));
    const length = (x: MathChild): MathChild[] => (side.weight === null ? [mfrac(mrow(x), mn('3'))] : [N(side.weight), '·', x]);
    return {
      rows: [
        ...broken([b, '=', P(i), op, mSide(i, sign(leaving)), '·', ...length(span), '=', pv(i), op, N(side.slope, true), '·', ...length(spanValue), '=', N(side.control)]),
        controlWords(i, leaving) + (side.weight === null ? '' : ` (the handle's weight ${formatText(side.weight)} of the segment, not a third)`),
      ],
      spoken: `${leaving ? `b1 of segment ${i}` : `b2 of segment ${i - 1}`} is ${formatText(side.control)}.`,
    };
  });
}

const controlWords = (i: number, leaving: boolean) =>
  leaving ? `b1 of segment ${i}, a third of the slope after key ${i}` : `likewise b2 of segment ${i - 1}, a third of the slope before key ${i}`;

function missingControl(a: At, leaving: boolean): SlopeLine {
  const { i, d } = a;
  // A closed loop's seam: key 0 and key n are one point, and each holds one side of the handle pair.
  if (d.before !== i && d.after !== i) {
    if (leaving && i === d.last) return { rows: [`key ${i} closes the loop: segment 0 leaves the same point from key 0, so its b1 is found at key 0`], spoken: `Key ${i} closes the loop; segment 0's b1 is found at key 0.` };
    if (!leaving && i === 0) return { rows: [`key 0 opens the loop: segment ${d.last - 1} arrives at the same point as key ${d.last}, so its b2 is found at key ${d.last}`], spoken: `Key 0 opens the loop; segment ${d.last - 1}'s b2 is found at key ${d.last}.` };
  }
  if (leaving && i === d.last) return { rows: [`key ${i} is the last: no segment starts here, so there is no b1`], spoken: 'There is no b1 at the last key.' };
  if (!leaving && i === 0) return { rows: ['key 0 is the first: no segment ends here, so there is no b2'], spoken: 'There is no b2 at the first key.' };
  const s = leaving ? i : i - 1;
  return { rows: [`segment ${s} is not a cubic (its key holds or draws a line): it has no ${leaving ? 'b1' : 'b2'}`], spoken: `Segment ${s} has no ${leaving ? 'b1' : 'b2'}.` };
}

function endNoteOf(a: At): string {
  const { d, i } = a;
  if (i !== 0 && i !== d.last) return '';
  if (d.before !== i && d.after !== i) return ` (closed loop: the neighbour across the seam is key ${i === 0 ? d.before : d.after})`;
  return i === 0 ? ' (end rule: the missing p₋₁ is p₀ itself)' : ` (end rule: the missing p${d.last + 1} is p${d.last} itself)`;
}

/** The lecture's rule (notes §6), and cardinal: the average of the two secants, times (1 − c). */
function averageLines(a: At, tension: Rational | null): SlopeLine[] {
  const { d, i, P, pv } = a;
  const tangent = d.out?.d ?? d.in?.d ?? d.secantLeft.add(d.secantRight).div(two).mul(one.sub(tension ?? Rational.of(0n)));
  const c = tension ? [paren(mn('1'), '−', mi('c'))] : [];
  const cv = tension ? [paren(mn('1'), '−', N(tension, true))] : [];
  const average: SlopeLine = {
    rows: [
      ...broken([...(tension ? [dSide(i, '')] : []), ...(tension ? ['='] : []), mfrac(mrow(...c, paren(f(i - 1), '+', f(i))), mn('2')), '=', mfrac(mrow(...c, paren(P(d.after), '−', P(d.before))), mn('2')), '=',
        mfrac(mrow(...cv, paren(pv(d.after), '−', pv(d.before, true))), mn('2')), '=', N(tangent)]),
      tension ? `cardinal: the lecture’s average, times (1 − c) for tension c = ${formatText(tension)}` : 'one slope for both sides: their average',
    ],
    spoken: tension ? `With tension ${formatText(tension)}, the tangent at key ${i} is ${formatText(tangent)}.` : `Their average, the slope at key ${i}, is ${formatText(tangent)}.`,
  };
  if (tension) return [secantsLine(a, endNoteOf(a)), average, ...perSegmentControls(a, () => dSide(i, ''), () => '⁺')];
  // The lecture's own lines 6 and 7, b1 = p_i + (p_{i+1} − p_{i−1})/6, exactly as the notes write them.
  const sixth = (x: MathChild, y: MathChild) => mfrac(mrow(x, '−', y), mn('6'));
  const b1: SlopeLine = d.out
    ? {
        rows: [
          ...broken([mn('3'), paren(sub('b', 1), '−', P(i)), '=', mfrac(mrow(P(d.after), '−', P(d.before)), mn('2')), mo('⇒'), sub('b', 1), '=', P(i), '+',
            sixth(P(d.after), P(d.before)), '=', pv(i), '+', sixth(pv(d.after), pv(d.before, true)), '=', N(d.out.control)]),
          `b1 of segment ${i}, a third of the slope after key ${i}`,
        ],
        spoken: `b1 of segment ${i} is ${formatText(d.out.control)}.`,
      }
    : missingControl(a, true);
  const b2: SlopeLine = d.in
    ? {
        rows: [
          ...broken([sub('b', 2), '=', P(i), '−', sixth(P(d.after), P(d.before)), '=', pv(i), '−', sixth(pv(d.after), pv(d.before, true)), '=', N(d.in.control)]),
          `likewise b2 of segment ${i - 1}, a third of the slope before key ${i}`,
        ],
        spoken: `Likewise b2 of segment ${i - 1} is ${formatText(d.in.control)}.`,
      }
    : missingControl(a, false);
  return [secantsLine(a, endNoteOf(a)), average, b1, b2];
}

/** Kochanek-Bartels's weight (1 − T)(1 ± B)(1 ± C)/2 of one side's difference. */
function kbWeight([T, C, B]: readonly [Rational, Rational, Rational], b: 1 | -1, c: 1 | -1): Rational {
  const side = (x: Rational, s: 1 | -1) => (s === 1 ? one.add(x) : one.sub(x));
  return one.sub(T).mul(side(B, b)).mul(side(C, c)).div(two);
}

function kochanekBartelsLines(a: At, tcb: readonly [Rational, Rational, Rational], own: boolean): SlopeLine[] {
  const { d, i, P, pv } = a;
  const [T, C, B] = tcb;
  const tangent = (leaving: boolean): VChild[] => {
    // d⁺ weighs (1 + C) on the side before and (1 − C) after; d⁻ the other way round.
    const cBefore = leaving ? 1 : -1;
    const wa = kbWeight(tcb, 1, cBefore);
    const wb = kbWeight(tcb, -1, cBefore === 1 ? -1 : 1);
    const side = leaving ? d.out : d.in;
    const value = side?.d ?? wa.mul(d.secantLeft).add(wb.mul(d.secantRight));
    const pm = (x: 1 | -1) => (x === 1 ? '+' : '−');
    const factor = (b: 1 | -1, c: 1 | -1) => mfrac(mrow(paren(mn('1'), '−', mi('T')), paren(mn('1'), pm(b), mi('B')), paren(mn('1'), pm(c), mi('C'))), mn('2'));
    return broken([dSide(i, leaving ? '⁺' : '⁻'), '=', factor(1, cBefore), paren(P(i), '−', P(d.before)), '+', factor(-1, cBefore === 1 ? -1 : 1), paren(P(d.after), '−', P(i)),
      '=', N(wa), '·', paren(pv(i), '−', pv(d.before, true)), '+', N(wb), '·', paren(pv(d.after), '−', pv(i, true)), '=', N(value)]);
  };
  const dIn = d.in?.d;
  const dOut = d.out?.d;
  return [
    { ...secantsLine(a, endNoteOf(a)), rows: [...secantsLine(a, endNoteOf(a)).rows, `, with T = ${formatText(T)}, C = ${formatText(C)}, B = ${formatText(B)}${own ? ` (key ${i}’s own)` : ''}`] },
    {
      rows: [...tangent(false), ',', ...tangent(true), `Kochanek-Bartels: the tangent arriving at key ${i} (d⁻) and leaving it (d⁺), each a weighted sum of the two secants`],
      spoken: `Kochanek-Bartels with tension ${formatText(T)}, continuity ${formatText(C)}, bias ${formatText(B)}: arriving ${dIn ? formatText(dIn) : 'none'}, leaving ${dOut ? formatText(dOut) : 'none'}.`,
    },
    ...perSegmentControls(a, (s) => dSide(i, s), (leaving) => (leaving ? '⁺' : '⁻')),
  ];
}

/** One slope m for both sides (the rules in time), as line 5. */
function slopeLine(a: At, lhs: MathChild[], words: string): SlopeLine {
  const m = a.d.out?.slope ?? a.d.in?.slope ?? Rational.of(0n);
  return { rows: [...broken([mSide(a.i, ''), '=', ...lhs, '=', N(m)]), words], spoken: `The slope at key ${a.i} is ${formatText(m)}.` };
}

function monotoneLines(a: At, detail: Extract<KeyDerivation['detail'], { rule: 'monotone' }>): SlopeLine[] {
  const { d, i } = a;
  const s = (k: number) => sub('s', k);
  const abs = (x: Rational) => (x.sign() < 0 ? x.neg() : x);
  let five: SlopeLine;
  if (detail.case === 'two-keys') five = slopeLine(a, [s(0)], 'two keys: monotone gives the secant at both, a straight line');
  else if (detail.case === 'extremum') five = slopeLine(a, [mn('0')], `the secants change sign (or one is 0): key ${i} is an extremum, so its slope is 0`);
  else if (detail.case === 'end') {
    const j = i === 0 ? 0 : i - 1;
    const inner = i === 0 ? 1 : i - 1;
    five = slopeLine(a, [mfrac(mrow(mn('3'), s(j), '−', sub('m', inner)), mn('2')), '=', mfrac(mrow(mn('3'), '·', N(i === 0 ? d.slopeRight! : d.slopeLeft!, true), '−', N(detail.inner!, true)), mn('2'))],
      `end key (d3-shape's end rule): from the end segment's secant and the slope ${formatText(detail.inner!)} at key ${inner}`);
  } else {
    five = slopeLine(a, [mn('2'), '·', mi('sign'), paren(s(i)), '·', mi('min'), paren(N(abs(d.slopeLeft!)), ',', N(abs(d.slopeRight!)), ',', mfrac(N(abs(detail.q!)), mn('2')))],
      `Steffen: at most twice the smaller secant and the parabola's slope q = ${formatText(detail.q!)} through keys ${i - 1} to ${i + 1}, so no overshoot`);
  }
  return [timeSecantsLine(a, `the secants as slopes in time beside key ${i}`), five, ...timeControls(a, () => '')];
}

function autoClampedLines(a: At, detail: Extract<KeyDerivation['detail'], { rule: 'auto-clamped' }>): SlopeLine[] {
  const { i, P, T } = a;
  if (detail.case === 'extremum') {
    return [
      timeSecantsLine(a, i === 0 || i === a.d.last ? `key ${i} is an end key: its missing neighbour is itself, a flat side` : `the secants change sign (or one is 0): key ${i} is an extremum`),
      slopeLine(a, [mn('0')], 'auto clamped: flat at an extremum or an end, so the curve cannot pass the key'),
      ...timeControls(a, () => ''),
    ];
  }
  const chord = detail.chord!;
  const abs = (x: Rational) => (x.sign() < 0 ? x.neg() : x);
  return [
    timeSecantsLine(a, `the secants as slopes in time; the chord's slope (p${i + 1} − p${i - 1})/(t${i + 1} − t${i - 1}) = ${formatText(chord)}`),
    slopeLine(a, [mi('sign'), '·', mi('min'), paren(mfrac(mrow(P(i + 1), '−', P(i - 1)), mrow(T(i + 1), '−', T(i - 1))), ',', mn('3'), mo('|'), sub('s', i - 1), mo('|'), ',', mn('3'), mo('|'), sub('s', i), mo('|')),
      '=', mi('sign'), '·', mi('min'), paren(N(abs(chord)), ',', N(detail.limits[0]!), ',', N(detail.limits[1]!))],
      detail.case === 'limited'
        ? 'auto clamped: the chord is steeper than 3|s| on one side, so the slope is cut to it and the handle stops at the neighbour’s value'
        : 'auto clamped: the chord’s slope is within 3|s| on both sides, so it stays'),
    ...timeControls(a, () => ''),
  ];
}

function timeScaledLines(a: At, rise: Rational, run: Rational): SlopeLine[] {
  const { d, i, P, T, pv } = a;
  const end = i === 0 || i === d.last;
  return [
    {
      rows: [
        ...broken([P(d.after), '−', P(d.before), '=', pv(d.after), '−', pv(d.before, true), '=', N(rise)]), ',',
        ...broken([T(i + 1), '−', T(i - 1), '=', N(run)]),
        `the change and the time across key ${i}${end ? ' (end rule: the missing neighbour is the end key itself, one segment’s duration beyond it)' : ''}`,
      ],
      spoken: `Across key ${i} the value changes by ${formatText(rise)} in time ${formatText(run)}.`,
    },
    slopeLine(a, [mfrac(mrow(P(d.after), '−', P(d.before)), mrow(T(i + 1), '−', T(i - 1))), '=', mfrac(N(rise), N(run))], 'time-scaled: one slope in time for both sides'),
    ...timeControls(a, () => ''),
  ];
}

function handleLines(a: At, mode: 'aligned' | 'broken'): SlopeLine[] {
  const { d, i } = a;
  const parts: VChild[] = [];
  if (d.in) parts.push(...broken([mSide(i, '⁻'), '=', N(d.in.slope)]));
  if (d.in && d.out) parts.push(',');
  if (d.out) parts.push(...broken([mSide(i, '⁺'), '=', N(d.out.slope)]));
  const same = d.in && d.out ? d.in.slope.equals(d.out.slope) : true;
  return [
    timeSecantsLine(a, `the secants, for comparison: no rule reads them here`),
    {
      rows: [...parts, `the slope comes from key ${i}'s own ${mode} handle${d.in && d.out ? 's' : ''}, not from a rule` +
        (mode === 'aligned' || same ? ': one slope on both sides, so the key is C1' : ': the two sides differ, so the curve has a corner at the key')],
      spoken: `Key ${i}'s ${mode} handles give the slope${d.in ? ` ${formatText(d.in.slope)} arriving` : ''}${d.out ? ` ${formatText(d.out.slope)} leaving` : ''}.`,
    },
    ...timeControls(a, (leaving) => (leaving ? '⁺' : '⁻')),
  ];
}

const ENDS: Record<string, string> = {
  natural: 'p″ = 0 at both ends',
  'not-a-knot': 'not-a-knot ends',
  periodic: 'periodic ends',
};

function naturalLines(a: At, ends: string, traced: boolean): SlopeLine[] {
  const { i } = a;
  const m = a.d.out?.slope ?? a.d.in?.slope ?? Rational.of(0n);
  return [
    {
      rows: [`The slope is global: no formula at key ${i} alone gives it. Step 3's system A·m = r solves every key's slope ${subscript('m', 0)} … ${subscript('m', a.d.last)} at once (${ENDS[ends] ?? ends}), so that p″ agrees at every inner key${traced ? '; step 3’s card shows the system with its numbers' : ''}.`],
      spoken: `The natural spline's slope is global: step 3 solves one system for every key's slope.`,
    },
    { rows: [...broken([sub('m', i), '=', N(m)]), `the solved slope at key ${i}: moving any key changes it`], spoken: `The solved slope at key ${i} is ${formatText(m)}.` },
    ...timeControls(a, () => ''),
  ];
}

function bSplineLines(a: At, point: { t: Rational; p: Rational }): SlopeLine[] {
  const { d, i, P } = a;
  const end = i === 0 || i === d.last;
  const X = (j: number) => sub('P', Math.min(Math.max(j, 0), d.last));
  const slope = d.out?.slope ?? d.in?.slope ?? (i === 0 ? d.slopeRight! : d.slopeLeft!);
  const passes = point.p.equals(a.p(i)) && point.t.equals(a.t(i));
  const four: SlopeLine = end
    ? { rows: [`No tangent rule: key ${i} is an end de Boor point, tripled, so the curve starts${i === 0 ? '' : ', or ends,'} on it, (${formatText(point.t)}, ${formatText(point.p)}).`], spoken: `Key ${i} is an end key: the curve passes through it.` }
    : {
        rows: [
          ...broken([mfrac(mrow(X(i - 1), '+', mn('4'), X(i), '+', X(i + 1)), mn('6')), '=', paren(N(point.t), ',', N(point.p))]),
          `no tangent rule: the curve's point nearest key ${i}, where segments ${i} and ${i + 1} meet (the de Boor conversion's b0)${passes ? ', here on the key itself' : `: it does not pass through p${i} = ${formatText(a.p(i))}`}`,
        ],
        spoken: `The B-spline has no tangent rule; its point nearest key ${i} is at time ${formatText(point.t)}, value ${formatText(point.p)}${passes ? '' : ', not on the key'}.`,
      };
  const five: SlopeLine = {
    rows: [...broken([prime('p'), '=', mfrac(mrow(P(i + 1), '−', P(i - 1)), mrow(sub('t', Math.min(i + 1, d.last)), '−', sub('t', Math.max(i - 1, 0)))), '=', N(slope)]),
      end ? 'the slope of the straight end piece' : 'the slope there: b1 − b0 in p over b1 − b0 in t, both a sixth of the neighbours’ difference'],
    spoken: `The curve's slope there is ${formatText(slope)}.`,
  };
  const control = (leaving: boolean): SlopeLine => {
    const side = leaving ? d.out : d.in;
    if (!side) return { rows: [`an end key has no ${leaving ? 'b1' : 'b2'} beside it: the end piece is straight`], spoken: `No ${leaving ? 'b1' : 'b2'} at an end key.` };
    const near = leaving ? X(i + 1) : X(i - 1);
    return {
      rows: [...broken([sub('b', leaving ? 1 : 2), '=', mfrac(mrow(mn('2'), X(i), '+', near), mn('3')), '=', paren(N(side.controlTime), ',', N(side.control))]),
        `${leaving ? `b1 of the segment leaving the point` : `b2 of the segment arriving at it`}, in t and in p`],
      spoken: `${leaving ? 'b1' : 'b2'} is at time ${formatText(side.controlTime)}, value ${formatText(side.control)}.`,
    };
  };
  return [four, five, control(true), control(false)];
}

function linearLines(a: At): SlopeLine[] {
  const { d, i } = a;
  const jump = d.slopeLeft && d.slopeRight ? d.slopeRight.sub(d.slopeLeft) : null;
  return [
    timeSecantsLine(a, 'each linear segment’s slope is its secant'),
    { rows: [`no shared slope: the curve has a corner at key ${i}${jump ? `, its slope jumps by ${formatText(jump)}` : ''} (C0)`], spoken: `Linear segments share no slope at key ${i}.` },
    { rows: ['a linear segment has only b0 and b1, the keys themselves: no b1 a third along'], spoken: 'A linear segment has no handles.' },
    { rows: ['nor a b2 before the key'], spoken: 'Nor a b2.' },
  ];
}

/** The seven lines of the derivation at d's key, for its rule. */
export function slopeLines(keys: readonly Key[], d: KeyDerivation): SlopeLine[] {
  const a = atKey(keys, d);
  const x = d.detail;
  const own: SlopeLine[] = (() => {
    switch (x.rule) {
      case 'uniform': return averageLines(a, null);
      case 'cardinal': return averageLines(a, x.tension);
      case 'kochanek-bartels': return kochanekBartelsLines(a, x.tcb, x.own);
      case 'time-scaled': return timeScaledLines(a, x.rise, x.run);
      case 'monotone': return monotoneLines(a, x);
      case 'auto-clamped': return autoClampedLines(a, x);
      case 'flat': return [timeSecantsLine(a, 'the secants, for comparison: flat ignores them'), slopeLine(a, [mn('0')], 'flat: zero slope at every key'), ...timeControls(a, () => '')];
      case 'handles': return handleLines(a, x.mode);
      case 'natural': return naturalLines(a, x.ends, x.traced);
      case 'b-spline': return bSplineLines(a, x.point);
      case 'linear': return linearLines(a);
    }
  })();
  return [...COMMON, ...own];
}

/** The rule's name for the view's title and words. */
export function ruleTitle(d: KeyDerivation): string {
  const x = d.detail;
  switch (x.rule) {
    case 'uniform': return 'the lecture’s Catmull-Rom';
    case 'time-scaled': return 'time-scaled Catmull-Rom';
    case 'cardinal': return `cardinal, c = ${formatText(x.tension)}`;
    case 'kochanek-bartels': return `Kochanek-Bartels, T, C, B = ${x.tcb.map(formatText).join(', ')}${x.own ? ` (key ${d.key}’s own)` : ''}`;
    case 'monotone': return 'monotone (Steffen)';
    case 'auto-clamped': return 'auto clamped';
    case 'flat': return 'flat';
    case 'handles': return `key ${d.key}’s ${x.mode} handles`;
    case 'natural': return 'natural spline (global)';
    case 'b-spline': return 'B-spline (no tangent rule)';
    case 'linear': return 'linear (no tangent)';
  }
}

/** A number the view shows with a test hook (data-trace = name, data-value = value). */
export interface SlopeNumber {
  readonly name: string;
  readonly label: string;
  readonly value: Rational;
}

/** The numbers under the figure, each a hook: the secants, the tangents or slopes, b2 and b1 (the point, for a B-spline). */
export function slopeNumbers(d: KeyDerivation): SlopeNumber[] {
  const x = d.detail;
  const out: SlopeNumber[] = [];
  const push = (name: string, label: string, value: Rational | null | undefined) => {
    if (value) out.push({ name, label, value });
  };
  const perSegment = x.rule === 'uniform' || x.rule === 'cardinal' || x.rule === 'kochanek-bartels';
  if (x.rule === 'b-spline') {
    push('point-t', 'point nearest the key at t = ', x.point.t);
    push('point-p', ', p = ', x.point.p);
    push('slope', ', slope ', d.out?.slope ?? d.in?.slope ?? (d.key === 0 ? d.slopeRight : d.slopeLeft));
  } else if (perSegment) {
    push('secant-left', 'secants ', d.secantLeft);
    push('secant-right', ' and ', d.secantRight);
    const same = d.in && d.out ? d.in.d.equals(d.out.d) : true;
    if (same) push('tangent', ', tangent ', d.out?.d ?? d.in?.d);
    else {
      push('tangent-in', ', arriving d⁻ = ', d.in?.d);
      push('tangent-out', ', leaving d⁺ = ', d.out?.d);
    }
  } else {
    push('slope-left', 'secant slopes ', d.slopeLeft);
    push('slope-right', d.slopeLeft ? ' and ' : '', d.slopeRight);
    if (x.rule !== 'linear') {
      const same = d.in && d.out ? d.in.slope.equals(d.out.slope) : true;
      if (same) push('slope', ', slope ', d.out?.slope ?? d.in?.slope);
      else {
        push('slope-in', ', arriving slope ', d.in?.slope);
        push('slope-out', ', leaving slope ', d.out?.slope);
      }
    }
  }
  push('b2', `, b2 of segment ${d.key - 1} = `, d.in?.control);
  push('b1', `, b1 of segment ${d.key} = `, d.out?.control);
  return out;
}
