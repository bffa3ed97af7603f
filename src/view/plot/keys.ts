import { selectAll, type BaseType, type Selection } from 'd3-selection';
import type { Key } from '../../spline';
import { formatDecimal } from '../format';
import type { PlotModel } from '../model';
import { linearMap } from './curve';
import type { Group, Layer } from './layer';

/** Labels above a key that is higher than its neighbours on average, below otherwise. */
function above(keys: readonly Key[], i: number): boolean {
  const k = keys[i]!;
  const prev = keys[i - 1]?.p ?? keys[i + 1]?.p ?? k.p;
  const next = keys[i + 1]?.p ?? prev;
  return k.p >= (prev + next) / 2;
}

/** Past this many keys only the selected key is labelled: labels would overlap. */
const LABEL_LIMIT = 14;

interface Item {
  k: Key;
  i: number;
}

/** Position, class and label of key nodes, from the model. */
function paint<P extends BaseType, PD>(node: Selection<SVGGElement, Item, P, PD>, { spline, frame, selected }: PlotModel): void {
  const { x, y, width, margin } = frame;
  const list = spline.keys;
  const labelled = list.length <= LABEL_LIMIT;
  node
    .attr('class', (d) => (d.i === selected ? 'sl-key is-selected' : 'sl-key'))
    .attr('transform', (d) => `translate(${x(d.k.t)},${y(d.k.p)})`);
  node
    .select('text')
    .attr('text-anchor', (d) => {
      const px = x(d.k.t);
      return px < margin.left + 60 ? 'start' : px > width - margin.right - 60 ? 'end' : 'middle';
    })
    .attr('x', (d) => {
      const px = x(d.k.t);
      return px < margin.left + 60 ? -6 : px > width - margin.right - 60 ? 6 : 0;
    })
    .attr('y', (d) => {
      const up = above(list, d.i);
      const py = y(d.k.p);
      // Keep labels inside the plot near its top and bottom edges.
      if (up && py < margin.top + 36) return 34;
      if (!up && py > frame.height - margin.bottom - 40) return -18;
      return up ? -18 : 34;
    })
    .text((d) => (labelled || d.i === selected ? `⟨${formatDecimal(d.k.t)}, ${formatDecimal(d.k.p)}⟩` : ''));
}

/**
 * Past this many keys they are drawn as one path of dots (a round-capped zero-length stroke per
 * key) and only the selected key is its own labelled node: 10,000 nodes of circle + text cost
 * ~100 ms of style, layout and paint per frame, and keys closer than a dot apart are a band anyway.
 */
export const KEY_NODE_LIMIT = 200;

const r = (v: number) => Math.round(v * 10) / 10;

const dot = (k: Key, X: (v: number) => number, Y: (v: number) => number) => `M${r(X(k.t))},${r(Y(k.p))}h0`;

/** What the dots path last drew, so a drag rewrites only the moved keys' commands. */
const drawnDots = new WeakMap<Element, { frame: PlotModel['frame']; parts: string[] }>();

/** All keys as dots: one `M x,y h0` per key, O(n) characters. */
function drawDots(path: SVGPathElement, { spline, frame }: PlotModel): void {
  const keys = spline.keys;
  const X = linearMap(frame.x);
  const Y = linearMap(frame.y);
  const parts = new Array<string>(keys.length);
  for (let i = 0; i < keys.length; i++) parts[i] = dot(keys[i]!, X, Y);
  path.setAttribute('d', parts.join(''));
  drawnDots.set(path, { frame, parts });
}

/** The keys as points labelled ⟨t_i, p_i⟩. */
export const keys: Layer = (g, model) => {
  const list = model.spline.keys;
  const many = list.length > KEY_NODE_LIMIT;
  const { selected } = model;
  const items = many
    ? selected !== null && selected < list.length ? [{ k: list[selected]!, i: selected }] : []
    : list.map((k, i) => ({ k, i }));
  g.selectAll<SVGPathElement, null>('path.sl-key-dots')
    .data(many ? [null] : [])
    .join((enter) => enter.insert('path', ':first-child').attr('class', 'sl-key-dots'))
    .each(function () {
      drawDots(this, model);
    });
  selectedNode(g, model, items);
};

function selectedNode(g: Group, model: PlotModel, items: Item[]): void {
  const node = g
    .selectAll<SVGGElement, Item>('g.sl-key')
    .data(items, (d) => d.i)
    .join((enter) => {
      const e = enter.append('g');
      e.append('circle').attr('r', 8);
      e.append('text');
      return e;
    });
  paint(node, model);
}

/**
 * Only the keys at `indices` (and their neighbours, whose label side depends on them), when the
 * key count is what the layer last drew: O(changed), for a drag or a selection change.
 */
export function updateKeys(g: Group, model: PlotModel, indices: readonly number[]): void {
  const list = model.spline.keys;
  const nodes = g.node()!.children;
  if (list.length > KEY_NODE_LIMIT) {
    // Many keys: the moved keys' dots (the path string is joined again, O(n) characters) and the selected node.
    const path = g.select<SVGPathElement>('path.sl-key-dots').node();
    const last = path ? drawnDots.get(path) : undefined;
    if (!path || !last || last.frame !== model.frame || last.parts.length !== list.length) return keys(g, model);
    const X = linearMap(model.frame.x);
    const Y = linearMap(model.frame.y);
    for (const i of indices) if (i >= 0 && i < list.length) last.parts[i] = dot(list[i]!, X, Y);
    path.setAttribute('d', last.parts.join(''));
    const { selected } = model;
    return selectedNode(g, model, selected !== null && selected < list.length ? [{ k: list[selected]!, i: selected }] : []);
  }
  if (nodes.length !== list.length) return keys(g, model);
  const touched = new Set<number>();
  for (const i of indices) for (let j = i - 1; j <= i + 1; j++) if (j >= 0 && j < list.length) touched.add(j);
  const at = [...touched];
  const node = selectAll<SVGGElement, Item>(at.map((j) => nodes[j] as SVGGElement)).data(at.map((j) => ({ k: list[j]!, i: j })));
  paint(node, model);
}
