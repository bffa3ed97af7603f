import { el } from '../kit/dom';
import { controlTime, Rational, type Key, type KeySlope, type Spline } from '../../spline';
import { formatText, mathNumber as N } from '../format';
import { math, mfrac, mi, mn, mo, mrow, msup, paren, sub, MATHML_NS, type MathChild } from '../mathml';
import type { PlotModel } from '../model';
import { curvePath } from '../plot/curve';
import { hookElement } from '../steps/content';
import { h, toNode, type VChild } from '../vnode';
import { makeSvg, r2, type WhyView } from './common';
import { linearScale, padDomain, valueExtent } from '../plot/scale';
import { SLOPE_LINES, slopeOf } from '../../model/state';

const oneMinusU = () => paren(mn('1'), '−', mi('u'));
const prime = (name: string) => msup(mi(name), mo('′'));

/** The lines of notes §6 at key i, numbers substituted; each a row of MathML and words. */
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
const BREAK_BEFORE = new Set(['=', '⇒', '+', '−']);

function derivationLines(keys: readonly Key[], s: KeySlope): { rows: VChild[]; spoken: string }[] {
  const i = s.key;
  const last = keys.length - 1;
  const pv = (j: number) => Rational.from(keys[Math.min(Math.max(j, 0), last)]!.p);
  const P = (j: number) => sub('p', Math.min(Math.max(j, 0), last));
  const endNote = i === 0 ? ' (end rule: the missing p₋₁ is p₀ itself)' : i === last ? ` (end rule: the missing p${last + 1} is p${last} itself)` : '';
  const f = (k: number) => msup(sub('f', k), mo('′'));
  return [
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
    {
      rows: [
        ...broken([f(i - 1), '=', P(i), '−', P(i - 1), '=', N(pv(i)), '−', N(pv(i - 1), true), '=', N(s.secantLeft)]), ',',
        ...broken([f(i), '=', P(i + 1), '−', P(i), '=', N(pv(i + 1)), '−', N(pv(i), true), '=', N(s.secantRight)]),
        `the change over the segment on each side of key ${i}${endNote}`,
      ],
      spoken: `The secants: ${formatText(s.secantLeft)} before key ${i} and ${formatText(s.secantRight)} after it.`,
    },
    {
      rows: [
        ...broken([mfrac(mrow(f(i - 1), '+', f(i)), mn('2')), '=', mfrac(mrow(P(i + 1), '−', P(i - 1)), mn('2')), '=',
          mfrac(mrow(N(pv(i + 1)), '−', N(pv(i - 1), true)), mn('2')), '=', N(s.tangent)]),
        'one slope for both sides: their average',
      ],
      spoken: `Their average, the slope at key ${i}, is ${formatText(s.tangent)}.`,
    },
    {
      rows: s.b1
        ? [
            ...broken([mn('3'), paren(sub('b', 1), '−', P(i)), '=', mfrac(mrow(P(i + 1), '−', P(i - 1)), mn('2')), mo('⇒'), sub('b', 1), '=', P(i), '+',
              mfrac(mrow(P(i + 1), '−', P(i - 1)), mn('6')), '=', N(pv(i)), '+', mfrac(mrow(N(pv(i + 1)), '−', N(pv(i - 1), true)), mn('6')), '=', N(s.b1)]),
            `b1 of segment ${i}, a third of the slope after key ${i}`,
          ]
        : [`key ${i} is the last: no segment starts here, so there is no b1`],
      spoken: s.b1 ? `b1 of segment ${i} is ${formatText(s.b1)}.` : 'There is no b1 at the last key.',
    },
    {
      rows: s.b2
        ? [
            ...broken([sub('b', 2), '=', P(i), '−', mfrac(mrow(P(i + 1), '−', P(i - 1)), mn('6')), '=', N(pv(i)), '−',
              mfrac(mrow(N(pv(i + 1)), '−', N(pv(i - 1), true)), mn('6')), '=', N(s.b2)]),
            `likewise b2 of segment ${i - 1}, a third of the slope before key ${i}`,
          ]
        : ['key 0 is the first: no segment ends here, so there is no b2'],
      spoken: s.b2 ? `Likewise b2 of segment ${i - 1} is ${formatText(s.b2)}.` : 'There is no b2 at the first key.',
    },
  ];
}

export interface SlopeView extends WhyView<PlotModel> {
  /** The key the derivation is about (kept while the keys allow it). */
  readonly key: number;
}

/**
 * Notes §6 at a chosen key i: the two secants, their average as the tangent, b1 and b2 a third
 * along it, drawn on the lecture's (uniform-tangent) Catmull-Rom curve; and the derivation's
 * lines, stepped through with Previous/Next, every number exact.
 */
/**
 * `choose(key, line)` asks for another key or derivation line: the figure keeps them in its
 * state (the URL's slope-key and slope-line), and the next render shows them.
 */
export function createSlopeView(uid: string, choose: (key: number, line: number) => void): SlopeView {
  const root = el('section', 'sl-why sl-slope');
  const head = el('div', 'sl-why-head');
  const title = el('h3', 'sl-why-title', 'Why b1 and b2: the slope at key i');
  const label = el('label', 'sl-field');
  const select = el('select', 'sl-select');
  select.name = `${uid}-slope-key`;
  select.dataset.control = 'slope-key';
  label.append(el('span', '', 'Key'), select);
  head.append(title, label);
  const body = el('div', 'sl-slope-body');
  const figure = el('figure', 'sl-slope-figure');
  const { svg, desc } = makeSvg(figure, 'slope', 'The slope at a key: two secants and their average');
  const numbers = el('p', 'sl-why-numbers');
  figure.append(numbers);
  const steps = el('div', 'sl-derivation');
  const nav = el('div', 'sl-steps-nav');
  const prev = el('button', 'sl-button', '◀ Previous');
  const next = el('button', 'sl-button', 'Next ▶');
  prev.type = next.type = 'button';
  prev.dataset.control = 'derivation-prev';
  next.dataset.control = 'derivation-next';
  prev.setAttribute('aria-label', 'Previous line of the derivation');
  next.setAttribute('aria-label', 'Next line of the derivation');
  nav.append(prev, next);
  const list = el('ol', 'sl-derivation-lines');
  // Long MathML lines cannot wrap, so the list scrolls sideways in a narrow column; a scroll
  // region must be reachable from the keyboard.
  list.tabIndex = 0;
  list.setAttribute('aria-label', 'Derivation of the slope, line by line');
  steps.append(nav, list);
  body.append(figure, steps);
  root.append(head, body);

  let key = 1;
  let line = SLOPE_LINES;
  select.addEventListener('change', () => choose(Number(select.value), line));
  const go = (d: number) => {
    const to = Math.min(SLOPE_LINES, Math.max(1, line + d));
    if (to !== line) choose(key, to);
  };
  prev.addEventListener('click', () => go(-1));
  next.addEventListener('click', () => go(1));

  function render(model: PlotModel): void {
    ({ key, line } = slopeOf(model.state));
    const keys = model.spline.keys;
    const n = keys.length;
    if (n < 2) {
      numbers.replaceChildren('The slope needs at least two keys.');
      list.replaceChildren();
      return;
    }
    if (select.options.length !== n) {
      select.replaceChildren(
        ...keys.map((_, i) => {
          const o = document.createElement('option');
          o.value = String(i);
          o.textContent = `i = ${i}`;
          return o;
        }),
      );
    }
    select.value = String(key);
    const s = model.compare.slope;
    if (!s) {
      numbers.replaceChildren('These keys have no exact form for the derivation.');
      return;
    }
    drawFigure(s, model.compare.lecture);
    const v = (x: Rational) => String(x.toNumber());
    const items: (Node | string)[] = [
      `secants `, hookElement('secant-left', v(s.secantLeft), formatText(s.secantLeft)), ' and ', hookElement('secant-right', v(s.secantRight), formatText(s.secantRight)),
      ', tangent ', hookElement('tangent', v(s.tangent), formatText(s.tangent)), ' per segment',
    ];
    if (s.b2) items.push(`, b2 of segment ${key - 1} = `, hookElement('b2', v(s.b2), formatText(s.b2)));
    if (s.b1) items.push(`, b1 of segment ${key} = `, hookElement('b1', v(s.b1), formatText(s.b1)));
    numbers.replaceChildren(...items);
    const lines = derivationLines(keys, s);
    list.replaceChildren(
      ...lines.map((l, k) => {
        const li = el('li', 'sl-derivation-line');
        li.dataset.line = String(k + 1);
        li.hidden = k + 1 > line;
        if (k + 1 === line) li.setAttribute('aria-current', 'step');
        for (const item of l.rows) li.append(typeof item === 'string' ? el('span', 'sl-words', ` ${item}`) : toNode(item));
        return li;
      }),
    );
    prev.setAttribute('aria-disabled', String(line <= 1));
    next.setAttribute('aria-disabled', String(line >= SLOPE_LINES));
    desc.text(lines[line - 1]!.spoken);
  }

  /** Around key i: the lecture's curve, the secants, the neighbours' chord, the handles b2–p_i–b1. */
  function drawFigure(s: KeySlope, lecture: Spline): void {
    const keys = lecture.keys;
    const i = s.key;
    const last = keys.length - 1;
    const k = (j: number) => keys[Math.min(Math.max(j, 0), last)]!;
    const width = Math.max(280, Math.min(560, (body.clientWidth || 600) - (body.clientWidth > 900 ? body.clientWidth / 2 : 0) - 8));
    const height = Math.round(Math.min(340, width * 0.66));
    const m = { top: 24, right: 24, bottom: 24, left: 24 };
    const lo = k(i - 1).t;
    const hi = k(i + 1).t;
    const b1t = i < last ? controlTime(keys[i]!.t, keys[i + 1]!.t, 1, 3) : null;
    const b2t = i > 0 ? controlTime(keys[i - 1]!.t, keys[i]!.t, 2, 3) : null;
    const pts: [number, number][] = [
      [k(i - 1).t, k(i - 1).p], [keys[i]!.t, keys[i]!.p], [k(i + 1).t, k(i + 1).p],
      ...(s.b1 && b1t !== null ? [[b1t, s.b1.toNumber()] as [number, number]] : []),
      ...(s.b2 && b2t !== null ? [[b2t, s.b2.toNumber()] as [number, number]] : []),
    ];
    const x = linearScale(padDomain([lo, hi], 0.08), [m.left, width - m.right]);
    const y = linearScale(padDomain(valueExtent(pts.map((p) => p[1])), 0.15), [height - m.bottom, m.top]);
    svg.attr('width', width).attr('height', height).attr('viewBox', `0 0 ${width} ${height}`);
    svg.selectAll('clipPath').remove();
    svg.selectAll('path.sl-slope-curve').data([null]).join('path').attr('class', 'sl-slope-curve').attr('d', curvePath(lecture, { x, y }));
    const P = (t: number, p: number) => `${r2(x(t))},${r2(y(p))}`;
    const segs = [
      { cls: 'sl-secant is-left', on: i > 0, d: `M${P(k(i - 1).t, k(i - 1).p)}L${P(keys[i]!.t, keys[i]!.p)}` },
      { cls: 'sl-secant is-right', on: i < last, d: `M${P(keys[i]!.t, keys[i]!.p)}L${P(k(i + 1).t, k(i + 1).p)}` },
      { cls: 'sl-chord', on: i > 0 && i < last, d: `M${P(k(i - 1).t, k(i - 1).p)}L${P(k(i + 1).t, k(i + 1).p)}` },
      {
        cls: 'sl-slope-tangent',
        on: true,
        d: `M${b2t !== null && s.b2 ? P(b2t, s.b2.toNumber()) : P(keys[i]!.t, keys[i]!.p)}L${P(keys[i]!.t, keys[i]!.p)}L${b1t !== null && s.b1 ? P(b1t, s.b1.toNumber()) : P(keys[i]!.t, keys[i]!.p)}`,
      },
    ].filter((d) => d.on);
    svg.selectAll('path.sl-slope-line').data(segs).join('path').attr('class', (d) => `sl-slope-line ${d.cls}`).attr('d', (d) => d.d);
    const ctrls = [
      ...(s.b2 && b2t !== null ? [{ name: 'b2', t: b2t, p: s.b2.toNumber() }] : []),
      ...(s.b1 && b1t !== null ? [{ name: 'b1', t: b1t, p: s.b1.toNumber() }] : []),
    ];
    svg.selectAll('rect.sl-slope-ctrl').data(ctrls).join('rect').attr('class', 'sl-slope-ctrl')
      .attr('x', (c) => x(c.t) - 7).attr('y', (c) => y(c.p) - 7).attr('width', 14).attr('height', 14);
    const labels = [
      ...ctrls.map((c) => ({ text: c.name, t: c.t, p: c.p, dy: -14, cls: 'is-ctrl' })),
      ...[i - 1, i, i + 1].filter((j) => j >= 0 && j <= last).map((j) => ({ text: `p${j}`, t: keys[j]!.t, p: keys[j]!.p, dy: 26, cls: 'is-key' })),
    ];
    svg.selectAll('circle.sl-slope-key').data([i - 1, i, i + 1].filter((j) => j >= 0 && j <= last)).join('circle').attr('class', 'sl-slope-key')
      .attr('cx', (j) => x(keys[j]!.t)).attr('cy', (j) => y(keys[j]!.p)).attr('r', 7);
    const mid = (a: Key, b: Key) => [(a.t + b.t) / 2, (a.p + b.p) / 2] as const;
    if (i > 0) labels.push({ text: `${formatText(s.secantLeft)}`, t: mid(keys[i - 1]!, keys[i]!)[0], p: mid(keys[i - 1]!, keys[i]!)[1], dy: -12, cls: 'is-left' });
    if (i < last) labels.push({ text: `${formatText(s.secantRight)}`, t: mid(keys[i]!, keys[i + 1]!)[0], p: mid(keys[i]!, keys[i + 1]!)[1], dy: -12, cls: 'is-right' });
    svg.selectAll('text.sl-slope-label').data(labels).join('text').attr('class', (l) => `sl-slope-label ${l.cls}`)
      .attr('x', (l) => x(l.t)).attr('y', (l) => Math.min(height - 4, Math.max(16, y(l.p) + l.dy))).attr('text-anchor', 'middle').text((l) => l.text);
  }

  return {
    root,
    get key() {
      return key;
    },
    render,
    renderLookup: () => undefined,
  };
}
