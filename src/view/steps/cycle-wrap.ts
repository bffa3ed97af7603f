import { Rational, type CycleWrap } from '../../spline/core';
import { formatText, mathNumber as N, spokenNumber as say, type Num } from '../format';
import { math, mfrac, mi, mn, mo, mrow, paren, sub } from '../mathml';
import { hookValues, type PlotModel } from '../model';
import { hook, type Row, type StepContent } from './content';

/*
 * Step 1 under a cycle: with T = t_n − t_0 and k = ⌊(t − t_0)/T⌋, t wraps to
 *   t′ = t_0 + (t − t_0 − k·T)            (loop, cycle-offset, ping-pong's even k),
 *   t′ = t_n − (t − t_0 − k·T)            (ping-pong's odd k: played backwards),
 * and the other three steps run at t′; cycle-offset adds k·(p_n − p_0) to step 4's value.
 */

/** The wrap in exact fractions where the lookup has them, else floats. */
function wrapNumbers(model: Pick<PlotModel, 'lookup' | 'exact' | 'spline'>): { wrap: CycleWrap<Num>; t0: Num; tn: Num; period: Num; since: Num } | null {
  const { lookup, exact, spline } = model;
  if (exact?.cycle) {
    const t0 = Rational.from(spline.start);
    const tn = Rational.from(spline.end);
    return { wrap: exact.cycle, t0, tn, period: tn.sub(t0), since: exact.t.sub(t0) };
  }
  if (!lookup.cycle) return null;
  return { wrap: lookup.cycle, t0: spline.start, tn: spline.end, period: spline.end - spline.start, since: lookup.t - spline.start };
}

const RULE_WORDS: Record<CycleWrap<Num>['rule'], string> = {
  loop: 'loop: the keys repeat',
  'ping-pong': 'ping-pong: forwards, then backwards',
  'cycle-offset': 'cycle with offset: the keys repeat, each cycle shifted by pₙ − p₀',
};

/** The step 1 card when t is outside the keys under a cycle: k, the wrapped time, then the interval it lies in. */
export function cycleStep(model: PlotModel, n: { t: Num; t0: Num; t1: Num }): StepContent | null {
  const w = wrapNumbers(model);
  if (!w) return null;
  const { wrap, t0, tn, period, since } = w;
  const last = model.spline.keys.length - 1;
  const i = model.lookup.segment;
  const minus = (...xs: Parameters<typeof mrow>) => mrow(...xs);
  const kT = wrap.k < 0 ? paren(mn(String(wrap.k))) : mn(String(wrap.k));
  const remainder = paren(mi('t'), '−', sub('t', 0), '−', mi('k'), mo('·'), mi('T'));
  const remainderNumbers = paren(N(n.t), '−', N(t0, true), '−', kT, mo('·'), N(period, true));
  const rows: Row[] = [
    [RULE_WORDS[wrap.rule]],
    // Each formula in pieces that wrap on a narrow card: symbols, then numbers.
    [math([mi('T'), '=', minus(sub('t', last), '−', sub('t', 0))]), math(['=', minus(N(tn), '−', N(t0, true)), '=', N(period)])],
    [
      math([mi('k'), '=', mrow('⌊', mfrac(minus(mi('t'), '−', sub('t', 0)), mi('T')), '⌋')]),
      math(['=', mrow('⌊', mfrac(N(since), N(period)), '⌋'), '=', mn(String(wrap.k))]),
    ],
    [
      math([mi('t′'), '=', wrap.backward ? sub('t', last) : sub('t', 0), wrap.backward ? '−' : '+', remainder]),
      math(['=', wrap.backward ? N(tn) : N(t0), wrap.backward ? '−' : '+', remainderNumbers]),
      math(['=', N(wrap.wrapped)]),
      wrap.backward ? ' (k is odd: this cycle plays backwards)' : '',
    ],
    [math([mi('t′'), '=', N(wrap.wrapped)]), ' lies in ', math([mrow('[', sub('t', i), ',', sub('t', i + 1), ']'), '=', mrow('[', N(n.t0), ',', N(n.t1), ']')]), '; steps 2–4 run at t′'],
  ];
  if (wrap.rule === 'cycle-offset') {
    rows.push([math([mi('k'), mo('·'), paren(sub('p', last), '−', sub('p', 0)), '=', N(wrap.offset)]), ' is added in step 4']);
  }
  return {
    rows,
    result: [
      'cycle k = ', hook('cycle-k', String(wrap.k), String(wrap.k)),
      ', t′ = ', hook('wrapped', String(typeof wrap.wrapped === 'number' ? wrap.wrapped : wrap.wrapped.toNumber()), formatText(wrap.wrapped)),
      ', segment ', hook('segment', hookValues(model).segment, String(i)),
      ' on [', hook('t0', hookValues(model).t0, formatText(n.t0)), ', ', hook('t1', hookValues(model).t1, formatText(n.t1)), ']',
    ],
    spoken: `Step 1 of 4: t equals ${say(n.t)} is in cycle ${wrap.k} of the ${wrap.rule}; it wraps to ${say(wrap.wrapped)}, in segment ${i} from ${say(n.t0)} to ${say(n.t1)}.`,
  };
}
