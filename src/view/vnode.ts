/**
 * Element descriptions for content that is rebuilt on every t change (the step cards): plain
 * objects, cheap to make, turned into DOM once and then patched. On this kind of machine a DOM
 * element costs about 2 µs to create and insert, and the four cards hold ~220 of them, while a t
 * change alters a few numbers: comparing descriptions in JavaScript and writing only what differs
 * keeps a t move well inside its 2 ms.
 */
export interface VElement {
  readonly ns: string | null;
  readonly tag: string;
  readonly attrs: Readonly<Record<string, string>> | null;
  readonly children: readonly VNode[];
  /** The DOM element, once this description is drawn. */
  node?: Element;
}

export interface VText {
  readonly text: string;
  node?: Text;
}

export type VNode = VElement | VText;

/** What builders pass around: a description, or a string for a text node. */
export type VChild = VElement | string;

const vtext = (c: VNode | string): VNode => (typeof c === 'string' ? { text: c } : c);

const isText = (v: VNode): v is VText => 'text' in v;

/*
 * A description remembers its DOM node, so it can stand in one place only. A builder that writes
 * the same one twice (a t₁ in both halves of a fraction) gets a copy in the second place; else
 * the patcher would update only one of the two.
 */
const placed = new WeakSet<VNode>();
function copyOf(v: VNode): VNode {
  const c: VNode = isText(v) ? { text: v.text } : { ns: v.ns, tag: v.tag, attrs: v.attrs, children: v.children.map(copyOf) };
  placed.add(c);
  return c;
}
function own(child: VNode | string): VNode {
  const v = vtext(child);
  if (placed.has(v)) return copyOf(v);
  placed.add(v);
  return v;
}

export function h(ns: string | null, tag: string, attrs: Record<string, string> | null, children: readonly (VNode | string)[] = []): VElement {
  return { ns, tag, attrs, children: children.map(own) };
}

/** A new DOM node for v (and its children), remembered in v.node. */
export function toNode(v: VNode | string, doc: Document = document): Node {
  const d = vtext(v);
  if (isText(d)) return (d.node = doc.createTextNode(d.text));
  const el = d.ns ? doc.createElementNS(d.ns, d.tag) : doc.createElement(d.tag);
  if (d.attrs) for (const name in d.attrs) el.setAttribute(name, d.attrs[name]!);
  for (const c of d.children) el.appendChild(toNode(c, doc));
  return (d.node = el);
}

function sameAttrs(a: VElement['attrs'], b: VElement['attrs']): boolean {
  if (a === b) return true;
  const ka = a ? Object.keys(a) : [];
  const kb = b ? Object.keys(b) : [];
  return ka.length === kb.length && ka.every((k) => a![k] === b?.[k]);
}

function writeAttrs(el: Element, from: VElement['attrs'], to: VElement['attrs']): void {
  if (from) for (const name in from) if (!to || !(name in to)) el.removeAttribute(name);
  if (to) for (const name in to) if (from?.[name] !== to[name]) el.setAttribute(name, to[name]!);
}

/**
 * Make parent's children, drawn from `prev` (or empty when prev is null), show `next`. Where a
 * node keeps its tag it is kept, and only changed text and attributes are written; the rest is
 * created. Returns the normalised `next`, to pass as `prev` next time.
 */
export function patch(parent: Node, prev: readonly VNode[] | null, next: readonly (VNode | string)[]): VNode[] {
  const doc = parent.ownerDocument ?? document;
  const out = next.map(vtext);
  if (prev === null) {
    while (parent.firstChild) parent.removeChild(parent.firstChild);
    for (const n of out) parent.appendChild(toNode(n, doc));
    return out;
  }
  out.forEach((n, k) => {
    const p = prev[k];
    if (p === n) return;
    if (!p?.node) {
      parent.appendChild(toNode(n, doc));
    } else if (isText(p) && isText(n)) {
      n.node = p.node;
      if (p.text !== n.text) p.node.data = n.text;
    } else if (!isText(p) && !isText(n) && p.tag === n.tag && p.ns === n.ns) {
      n.node = p.node;
      if (!sameAttrs(p.attrs, n.attrs)) writeAttrs(p.node, p.attrs, n.attrs);
      patch(p.node, p.children, n.children);
    } else {
      parent.replaceChild(toNode(n, doc), p.node);
    }
  });
  for (let k = out.length; k < prev.length; k++) {
    const node = prev[k]!.node;
    if (node) parent.removeChild(node);
  }
  return out;
}
