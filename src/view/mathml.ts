/**
 * A tiny MathML Core builder. Chromium renders MathML natively, so formulas cost no bytes of
 * typesetting library and stay real, selectable, screen-reader-readable math.
 * Text goes in through textContent only, never as markup.
 */
export const MATHML_NS = 'http://www.w3.org/1998/Math/MathML';

export type MathChild = Element | string;

function append(el: Element, children: readonly MathChild[]): Element {
  for (const c of children) el.append(typeof c === 'string' ? mo(c) : c);
  return el;
}

export function mathEl(tag: string, text?: string): Element {
  const el = document.createElementNS(MATHML_NS, tag);
  if (text !== undefined) el.textContent = text;
  return el;
}

export const mi = (name: string): Element => mathEl('mi', name);
export const mn = (value: string): Element => mathEl('mn', value);
/** Bare strings among children become operators: '=', '+', '−', '(', ')'. */
export const mo = (op: string): Element => mathEl('mo', op);
export const mtext = (text: string): Element => mathEl('mtext', text);
export const mrow = (...children: MathChild[]): Element => append(mathEl('mrow'), children);
export const mfrac = (num: MathChild, den: MathChild): Element =>
  append(mathEl('mfrac'), [typeof num === 'string' ? mi(num) : num, typeof den === 'string' ? mi(den) : den]);
export const msub = (base: MathChild, sub: MathChild): Element =>
  append(mathEl('msub'), [typeof base === 'string' ? mi(base) : base, typeof sub === 'string' ? mn(sub) : sub]);
export const msup = (base: MathChild, sup: MathChild): Element =>
  append(mathEl('msup'), [typeof base === 'string' ? mi(base) : base, typeof sup === 'string' ? mn(sup) : sup]);
/** A symbol with an index: sub('t', 1) is t₁, sub('b', 0) is b₀. */
export const sub = (name: string, index: number): Element => msub(mi(name), mn(String(index)));
/** Parenthesised group. */
export const paren = (...children: MathChild[]): Element => mrow('(', ...children, ')');
export const space = (): Element => {
  const s = mathEl('mspace');
  s.setAttribute('width', '0.5em');
  return s;
};

/** A complete <math> element; `label` becomes its aria-label when a plainer reading helps. */
export function math(children: readonly MathChild[], label?: string): Element {
  const el = append(mathEl('math'), children);
  if (label) el.setAttribute('aria-label', label);
  return el;
}
