/**
 * A tiny MathML Core builder. Chromium renders MathML natively, so formulas cost no bytes of
 * typesetting library and stay real, selectable, screen-reader-readable math.
 * It builds descriptions (vnode.ts), drawn with toNode or patch; text goes in as text nodes
 * only, never as markup.
 */
import { h, type VElement } from './vnode';

export const MATHML_NS = 'http://www.w3.org/1998/Math/MathML';

export type MathChild = VElement | string;

/** Bare strings among children become operators: '=', '+', '−', '(', ')'. */
const el = (tag: string, children: readonly MathChild[], attrs: Record<string, string> | null = null): VElement =>
  h(MATHML_NS, tag, attrs, children.map((c) => (typeof c === 'string' ? mo(c) : c)));
const leaf = (tag: string, text: string): VElement => h(MATHML_NS, tag, null, [text]);

export const mi = (name: string): VElement => leaf('mi', name);
export const mn = (value: string): VElement => leaf('mn', value);
export const mo = (op: string): VElement => leaf('mo', op);
export const mtext = (text: string): VElement => leaf('mtext', text);
export const mrow = (...children: MathChild[]): VElement => el('mrow', children);
export const mfrac = (num: MathChild, den: MathChild): VElement =>
  el('mfrac', [typeof num === 'string' ? mi(num) : num, typeof den === 'string' ? mi(den) : den]);
export const msub = (base: MathChild, sub: MathChild): VElement =>
  el('msub', [typeof base === 'string' ? mi(base) : base, typeof sub === 'string' ? mn(sub) : sub]);
export const msup = (base: MathChild, sup: MathChild): VElement =>
  el('msup', [typeof base === 'string' ? mi(base) : base, typeof sup === 'string' ? mn(sup) : sup]);
/** A symbol with an index: sub('t', 1) is t₁, sub('b', 0) is b₀. */
export const sub = (name: string, index: number): VElement => msub(mi(name), mn(String(index)));
/** Parenthesised group. */
export const paren = (...children: MathChild[]): VElement => mrow('(', ...children, ')');
export const space = (): VElement => el('mspace', [], { width: '0.5em' });

/**
 * A complete <math> element; `label` becomes its aria-label when a plainer reading helps. A row
 * that starts with + or − continues a sum from the row above: the operator is infix there (a
 * leading one would be read as a sign, with no space after it: "+0.0625").
 */
export const math = (children: readonly MathChild[], label?: string): VElement => {
  const [first, ...rest] = children;
  const continued = first === '+' || first === '−' ? [h(MATHML_NS, 'mo', { form: 'infix' }, [first]), ...rest] : children;
  return el('math', continued, label ? { 'aria-label': label } : null);
};
