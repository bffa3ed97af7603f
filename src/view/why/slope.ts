import { el } from '../kit/dom';
import { Rational, type Key, type Spline } from '../../spline/core';
import { keyDerivation, type KeyDerivation } from '../../model/key-derivation';
import { formatText } from '../format';
import type { PlotModel } from '../model';
import { curvePath } from '../plot/curve';
import { hookElement } from '../steps/content';
import { toNode } from '../vnode';
import { makeSvg, r2, type WhyView } from './common';
import { linearScale, padDomain, valueExtent } from '../plot/scale';
import { SLOPE_LINES, slopeOf } from '../../model/state';
import { ruleTitle, slopeLines, slopeNumbers } from './slope-lines';

export interface SlopeView extends WhyView<PlotModel> {
  /** The key the derivation is about (kept while the keys allow it). */
  readonly key: number;
}

/**
 * Notes §6 at a chosen key i under the figure's own rule or scheme (slope-lines.ts): the secants,
 * the tangent the rule gives the key, b1 and b2 from it, drawn on the figure's curve; and the
 * derivation's lines, stepped through with Previous/Next, every number exact. The lecture's
 * uniform rule is the default: two secants, their average, b1 and b2 a third along it.
 *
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
    // The model's builder, run here so its code loads with the why views, not on a first visit.
    const d = keyDerivation(model.compare.cubic, key);
    if (!d) {
      numbers.replaceChildren('These keys have no exact form for the derivation.');
      list.replaceChildren();
      return;
    }
    root.dataset.rule = d.detail.rule;
    title.textContent = d.detail.rule === 'uniform' ? 'Why b1 and b2: the slope at key i' : `Why b1 and b2: the slope at key i, ${ruleTitle(d)}`;
    drawFigure(d, model.compare.cubic);
    const items: (Node | string)[] = [];
    for (const x of slopeNumbers(d)) {
      items.push(x.label, hookElement(x.name, String(x.value.toNumber()), formatText(x.value)));
      if (x.name === 'tangent') items.push(' per segment');
    }
    numbers.replaceChildren(...items);
    const lines = slopeLines(keys, d);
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

  /**
   * Around key i: the figure's curve, the secants, the neighbours' chord, the handles b2–key–b1 at
   * their own times (a B-spline: its point beside the key, the keys as its control polygon).
   */
  function drawFigure(d: KeyDerivation, spline: Spline): void {
    const keys = spline.keys;
    const i = d.key;
    const last = keys.length - 1;
    // A closed loop has no first or last key: across the seam the neighbour is key `before` (`after`),
    // one period earlier (later), as the derivation says. An open end stands in for itself.
    const period = keys[last]!.t - keys[0]!.t;
    const across = d.before !== i && d.after !== i && (i === 0 || i === last);
    const k = (j: number): Key & { index: number } => {
      if (j < 0) return across ? { t: keys[d.before]!.t - period, p: keys[d.before]!.p, index: d.before } : { ...keys[0]!, index: 0 };
      if (j > last) return across ? { t: keys[d.after]!.t + period, p: keys[d.after]!.p, index: d.after } : { ...keys[last]!, index: last };
      return { ...keys[j]!, index: j };
    };
    const hasLeft = i > 0 || across;
    const hasRight = i < last || across;
    const width = Math.max(280, Math.min(560, (body.clientWidth || 600) - (body.clientWidth > 900 ? body.clientWidth / 2 : 0) - 8));
    const height = Math.round(Math.min(340, width * 0.66));
    const m = { top: 24, right: 24, bottom: 24, left: 24 };
    const lo = k(i - 1).t;
    const hi = k(i + 1).t;
    const rule = d.detail.rule;
    const at = rule === 'b-spline' ? { t: d.detail.point.t.toNumber(), p: d.detail.point.p.toNumber() } : { t: keys[i]!.t, p: keys[i]!.p };
    const ctrls = [
      ...(d.in ? [{ name: 'b2', t: d.in.controlTime.toNumber(), p: d.in.control.toNumber() }] : []),
      ...(d.out ? [{ name: 'b1', t: d.out.controlTime.toNumber(), p: d.out.control.toNumber() }] : []),
    ];
    const pts: [number, number][] = [[k(i - 1).t, k(i - 1).p], [keys[i]!.t, keys[i]!.p], [k(i + 1).t, k(i + 1).p], [at.t, at.p], ...ctrls.map((c) => [c.t, c.p] as [number, number])];
    const x = linearScale(padDomain([lo, hi], 0.08), [m.left, width - m.right]);
    const y = linearScale(padDomain(valueExtent(pts.map((p) => p[1])), 0.15), [height - m.bottom, m.top]);
    svg.attr('width', width).attr('height', height).attr('viewBox', `0 0 ${width} ${height}`);
    svg.selectAll('clipPath').remove();
    // Across the seam the curve goes on: the loop drawn again a period earlier and later.
    const shifts = across ? [-period, 0, period] : [0];
    svg.selectAll('path.sl-slope-curve').data(shifts).join('path').attr('class', 'sl-slope-curve')
      .attr('d', (shift) => curvePath(spline, { x: shift === 0 ? x : linearScale(padDomain([lo - shift, hi - shift], 0.08), [m.left, width - m.right]), y }));
    const P = (t: number, p: number) => `${r2(x(t))},${r2(y(p))}`;
    const chordRules = ['uniform', 'cardinal', 'time-scaled', 'auto-clamped', 'b-spline'];
    const b2 = ctrls.find((c) => c.name === 'b2');
    const b1 = ctrls.find((c) => c.name === 'b1');
    const segs = [
      { cls: 'sl-secant is-left', on: hasLeft, d: `M${P(k(i - 1).t, k(i - 1).p)}L${P(keys[i]!.t, keys[i]!.p)}` },
      { cls: 'sl-secant is-right', on: hasRight, d: `M${P(keys[i]!.t, keys[i]!.p)}L${P(k(i + 1).t, k(i + 1).p)}` },
      { cls: 'sl-chord', on: hasLeft && hasRight && chordRules.includes(rule), d: `M${P(k(i - 1).t, k(i - 1).p)}L${P(k(i + 1).t, k(i + 1).p)}` },
      { cls: 'sl-slope-tangent', on: ctrls.length > 0, d: `M${b2 ? P(b2.t, b2.p) : P(at.t, at.p)}L${P(at.t, at.p)}L${b1 ? P(b1.t, b1.p) : P(at.t, at.p)}` },
    ].filter((s) => s.on);
    svg.selectAll('path.sl-slope-line').data(segs).join('path').attr('class', (s) => `sl-slope-line ${s.cls}`).attr('d', (s) => s.d);
    svg.selectAll('rect.sl-slope-ctrl').data(ctrls).join('rect').attr('class', 'sl-slope-ctrl')
      .attr('x', (c) => x(c.t) - 7).attr('y', (c) => y(c.p) - 7).attr('width', 14).attr('height', 14);
    const near = [...(hasLeft ? [k(i - 1)] : []), k(i), ...(hasRight ? [k(i + 1)] : [])];
    const labels = [
      ...ctrls.map((c) => ({ text: c.name, t: c.t, p: c.p, dy: -14, cls: 'is-ctrl' })),
      ...near.map((n) => ({ text: `p${n.index}`, t: n.t, p: n.p, dy: 26, cls: 'is-key' })),
    ];
    svg.selectAll('circle.sl-slope-key').data(near).join('circle').attr('class', 'sl-slope-key')
      .attr('cx', (n) => x(n.t)).attr('cy', (n) => y(n.p)).attr('r', 7);
    // The B-spline's point beside the key: where the curve really is.
    svg.selectAll('circle.sl-slope-point').data(rule === 'b-spline' && (at.t !== keys[i]!.t || at.p !== keys[i]!.p) ? [at] : []).join('circle')
      .attr('class', 'sl-slope-point').attr('cx', (a) => x(a.t)).attr('cy', (a) => y(a.p)).attr('r', 5);
    const perSegment = rule === 'uniform' || rule === 'cardinal' || rule === 'kochanek-bartels';
    const mid = (a: Key, b: Key) => [(a.t + b.t) / 2, (a.p + b.p) / 2] as const;
    // Across the seam the time slope is the secant over the wrapped segment's duration (the derivation has none).
    const seamSlope = (left: boolean) => {
      const segment = left ? Rational.from(keys[last]!.t).sub(Rational.from(keys[d.before]!.t)) : Rational.from(keys[d.after]!.t).sub(Rational.from(keys[0]!.t));
      return (left ? d.secantLeft : d.secantRight).div(segment);
    };
    const secantText = (left: boolean) => {
      const v = perSegment ? (left ? d.secantLeft : d.secantRight) : (left ? d.slopeLeft : d.slopeRight) ?? (across ? seamSlope(left) : null);
      return v ? formatText(v) : '';
    };
    if (hasLeft) labels.push({ text: secantText(true), t: mid(k(i - 1), k(i))[0], p: mid(k(i - 1), k(i))[1], dy: -12, cls: 'is-left' });
    if (hasRight) labels.push({ text: secantText(false), t: mid(k(i), k(i + 1))[0], p: mid(k(i), k(i + 1))[1], dy: -12, cls: 'is-right' });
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
