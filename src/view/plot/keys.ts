import { selectAll, type BaseType, type Selection } from 'd3-selection';
import type { Key } from '../../spline/core';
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

/** Dots per path: a drag rewrites the path of the moved key only, not all n dots (see CHUNK in curve.ts). */
const DOT_CHUNK = 512;

function dotsPath(list: readonly Key[], c: number, X: (v: number) => number, Y: (v: number) => number): string {
  const end = Math.min(list.length, (c + 1) * DOT_CHUNK);
  const parts: string[] = [];
  for (let i = c * DOT_CHUNK; i < end; i++) parts.push(dot(list[i]!, X, Y));
  return parts.join('');
}

/** The frame the dots were last drawn in, so a drag can redraw only the moved keys' paths. */
const drawnDots = new WeakMap<Element, PlotModel['frame']>();

/** The keys as points labelled ⟨t_i, p_i⟩. */
export const keys: Layer = (g, model) => {
  const list = model.spline.keys;
  const many = list.length > KEY_NODE_LIMIT;
  const { selected, frame } = model;
  const items = many
    ? selected !== null && selected < list.length ? [{ k: list[selected]!, i: selected }] : []
    : list.map((k, i) => ({ k, i }));
  const X = linearMap(frame.x);
  const Y = linearMap(frame.y);
  const chunks = many ? Array.from({ length: Math.ceil(list.length / DOT_CHUNK) }, (_, c) => c) : [];
  g.selectAll<SVGPathElement, number>('path.sl-key-dots')
    .data(chunks)
    .join((enter) => enter.insert('path', 'g').attr('class', 'sl-key-dots'))
    .attr('d', (c) => dotsPath(list, c, X, Y));
  drawnDots.set(g.node()!, frame);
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
    // Many keys: the paths holding the moved keys' dots, and the selected node.
    const paths = g.node()!.querySelectorAll<SVGPathElement>('path.sl-key-dots');
    if (drawnDots.get(g.node()!) !== model.frame || paths.length !== Math.ceil(list.length / DOT_CHUNK)) return keys(g, model);
    const X = linearMap(model.frame.x);
    const Y = linearMap(model.frame.y);
    for (const c of new Set(indices.filter((i) => i >= 0 && i < list.length).map((i) => Math.floor(i / DOT_CHUNK)))) {
      paths[c]!.setAttribute('d', dotsPath(list, c, X, Y));
    }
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
