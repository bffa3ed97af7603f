import { drag, type D3DragEvent } from 'd3-drag';
import { select, selectAll, type BaseType, type Selection } from 'd3-selection';
import type { Key } from '../spline/core';
import type { Emit } from './action';
import { formatDecimal } from './format';
import type { PlotModel } from './model';
import { KEY_NODE_LIMIT } from './plot/keys';
import { SVG_NS } from './plot/layer';
import { sizeSvg } from './plot/frame';
import { createLateHandleControls } from './plot/late-handles';

// What a key press on a key's handle asks for, with the handles.
export { keyCommand } from './key-handle-keys';
// A natural spline's drag shading: only a drag or a nudge of a key, which these handles make, shades.
export { changedLayer, segmentChange } from './plot/changed';
// Play, the other way t moves besides the slider: its loop comes with the t line's drag.
export { createPlayer } from './player';

/** What the interaction layer tells the figure; the controller owns state, history and the selection. */
export interface InteractHandlers {
  /** The t line and keys dragged. */
  emit: Emit;
  /** A pointer gesture starts or ends: one undo entry per gesture. */
  gesture(active: boolean): void;
  select(index: number | null): void;
  /** A key press on key i's handle, for the keyboard's reading. */
  keydown(index: number, event: KeyboardEvent): void;
  /** A sentence for the aria-live line (what a handle drag or key press did), worded once the change has applied. */
  say(words: () => string): void;
  /** Why the b1/b2 controls are not there (their code could not be loaded); none once they are. */
  problems(messages: readonly string[]): void;
}

export interface Interaction {
  readonly svg: SVGSVGElement;
  render(model: PlotModel): void;
  renderLookup(model: PlotModel): void;
  /** Only the handles of the keys at `indices` (same key count): a drag or a selection change. */
  renderKeys(model: PlotModel, indices: readonly number[]): void;
  focusKey(index: number): void;
}

type PointerDrag = D3DragEvent<SVGElement, unknown, unknown>;
interface Item {
  k: Key;
  i: number;
}
/** Alt or Shift frees a drag from the 0.1 grid. */
const placement = (e: PointerDrag): 'grid' | 'free' => {
  const s = e.sourceEvent as MouseEvent | undefined;
  return s && (s.altKey || s.shiftKey) ? 'free' : 'grid';
};

/**
 * A transparent SVG over the plot that takes all pointer and keyboard input: the plot stays a
 * pure drawing (role="img", exportable as it is), and the handles here are real focusable
 * controls. Key handles have a 44 px hit area for touch.
 */
export function createInteraction(container: HTMLElement, handlers: InteractHandlers, editable: boolean, movableT = true): Interaction {
  const el = document.createElementNS(SVG_NS, 'svg');
  el.setAttribute('class', 'sl-interact');
  container.append(el);
  const svg = select(el);
  const background = svg.append('rect').attr('class', 'sl-interact-bg');
  const tHandle = svg.append('rect').attr('class', 'sl-t-handle').attr('width', 36);
  // b1 and b2 under the keys: where a short handle overlaps its key, the key is grabbed.
  const handleLayer = svg.append('g').attr('class', 'sl-b-handles');
  const keyLayer = svg.append('g').attr('class', 'sl-key-handles');
  const bHandles = editable ? createLateHandleControls(handleLayer, () => el, handlers, drag) : null;
  let model: PlotModel | null = null;

  const setT = (e: PointerDrag) => {
    if (model) handlers.emit({ kind: 'set-t', t: model.frame.x.invert(e.x), place: placement(e) });
  };
  const tDrag = drag<SVGRectElement, unknown>()
    .container(() => el)
    .on('start', (e: PointerDrag) => {
      handlers.gesture(true);
      setT(e);
    })
    .on('drag', setT)
    .on('end', () => handlers.gesture(false));
  // In exercise mode t is the question: it stays where it is.
  if (movableT) {
    background.call(tDrag);
    tHandle.call(tDrag);
  } else tHandle.attr('display', 'none');

  function render(next: PlotModel): void {
    model = next;
    const { width, height, margin } = next.frame;
    sizeSvg(svg.node()!, next.frame);
    background.attr('x', margin.left).attr('y', margin.top)
      .attr('width', Math.max(0, width - margin.left - margin.right))
      .attr('height', Math.max(0, height - margin.top - margin.bottom));
    joinKeys(next);
    renderLookup(next);
  }

  /**
   * Up to KEY_NODE_LIMIT keys, a handle per key. Past it (keys closer together than a finger,
   * and 10,000 tab stops help nobody), handles only for the keys of the segment t is in and the
   * selected key: they follow t, so any key can be reached by moving t to it.
   */
  function shownKeys(next: PlotModel): Item[] {
    const list = next.spline.keys;
    if (!editable) return [];
    if (list.length <= KEY_NODE_LIMIT) return list.map((k, i) => ({ k, i }));
    const at = [...new Set([next.lookup.segment, next.lookup.segment + 1, next.selected])]
      .filter((i): i is number => i !== null && i >= 0 && i < list.length)
      .sort((a, b) => a - b);
    return at.map((i) => ({ k: list[i]!, i }));
  }

  /** Handles that left the screen, kept for the next ones past KEY_NODE_LIMIT (made once, with their listeners). */
  const spare: SVGCircleElement[] = [];
  /** The key handle an event happened on, and its item. */
  const itemOf = (target: EventTarget | null): Item | null => {
    const handle = (target as Element | null)?.closest?.('circle.sl-key-handle');
    return handle ? (select(handle).datum() as Item) : null;
  };

  /**
   * The handles' listeners sit on their layer, once, not on every handle: a first render of 100
   * keys adds no listeners, and a handle is a bare circle (made by makeHandle, reused by joinKeys).
   */
  keyLayer
    .call(
      drag<SVGGElement, unknown, { x: number; y: number; item: Item } | null>()
        .container(() => el)
        .filter((e: MouseEvent) => !e.ctrlKey && !e.button && itemOf(e.target) !== null)
        .subject((e: PointerDrag) => {
          const item = itemOf((e.sourceEvent as Event | undefined)?.target ?? null);
          return item && model ? { x: model.frame.x(item.k.t), y: model.frame.y(item.k.p), item } : null;
        })
        .on('start', (e) => {
          handlers.gesture(true);
          if (e.subject) handlers.select(e.subject.item.i);
        })
        .on('drag', (e) => {
          if (!model || !e.subject) return;
          const { x, y } = model.frame;
          handlers.emit({ kind: 'move-key', index: e.subject.item.i, t: x.invert(e.x), p: y.invert(e.y), place: placement(e as unknown as PointerDrag) });
        })
        .on('end', () => handlers.gesture(false)),
    )
    .on('keydown', (e: KeyboardEvent) => {
      const item = itemOf(e.target);
      if (item) handlers.keydown(item.i, e);
    });

  // On the HTML container, not on an SVG element: Chromium makes an SVG element with a focus
  // listener focusable itself, which would put the layer in the tab order.
  container.addEventListener('focusin', (e) => {
    const item = itemOf(e.target);
    if (item) handlers.select(item.i);
  });
  // Selection follows focus: a key tabbed past is let go, so no second ring stays beside the focus ring.
  container.addEventListener('focusout', (e) => {
    // Tabbing on to the selected key's b1 or b2 keeps it: they are its handles.
    const toHandle = (e.relatedTarget as Element | null)?.closest?.('rect.sl-b-handle');
    if (itemOf(e.target) && !itemOf(e.relatedTarget) && !toHandle) handlers.select(null);
  });

  function makeHandle(): SVGCircleElement {
    return select(document.createElementNS(SVG_NS, 'circle') as SVGCircleElement)
      .attr('class', 'sl-key-handle')
      .attr('r', 22)
      .attr('tabindex', 0)
      .attr('role', 'button')
      .node()!;
  }

  /** What joinKeys last drew: past the limit a t change inside the same segment draws nothing. */
  let drawn: { items: Item[]; frame: PlotModel['frame']; selected: number | null } | null = null;
  const sameAsDrawn = (items: Item[], next: PlotModel) =>
    drawn !== null && drawn.frame === next.frame && drawn.selected === next.selected && drawn.items.length === items.length &&
    drawn.items.every((d, k) => d.i === items[k]!.i && d.k === items[k]!.k);

  function joinKeys(next: PlotModel): void {
    const items = shownKeys(next);
    drawn = { items, frame: next.frame, selected: next.selected };
    const handles = keyLayer
      .selectAll<SVGCircleElement, Item>('circle.sl-key-handle')
      .data(items, (d) => d.i)
      .join(
        (enter) => enter.append(() => spare.pop() ?? makeHandle()),
        (update) => update,
        (exit) => exit.each(function keep() {
          if (spare.length < 4) spare.push(this);
        }).remove(),
      );
    paint(handles, next);
  }

  function paint<P extends BaseType, PD>(handles: Selection<SVGCircleElement, Item, P, PD>, next: PlotModel): void {
    const { x, y } = next.frame;
    handles
      .attr('cx', (d) => x(d.k.t))
      .attr('cy', (d) => y(d.k.p))
      .attr('aria-label', (d) => `Key ${d.i}: t = ${formatDecimal(d.k.t)}, p = ${formatDecimal(d.k.p)}. Arrow keys move it, Shift for bigger steps.`)
      .classed('is-selected', (d) => d.i === next.selected);
  }

  function renderKeys(next: PlotModel, indices: readonly number[]): void {
    const nodes = keyLayer.node()!.children;
    const list = next.spline.keys;
    model = next;
    if (list.length > KEY_NODE_LIMIT) {
      joinKeys(next);
      return renderLookup(next);
    }
    if (nodes.length !== (editable ? list.length : 0)) return render(next);
    const at = indices.filter((i) => i >= 0 && i < nodes.length);
    paint(selectAll<SVGCircleElement, Item>(at.map((i) => nodes[i] as SVGCircleElement)).data(at.map((i) => ({ k: list[i]!, i }))), next);
    renderLookup(next);
  }

  function renderLookup(next: PlotModel): void {
    model = next;
    const { x, margin, height } = next.frame;
    tHandle.attr('x', x(next.lookup.t) - 18).attr('y', margin.top).attr('height', Math.max(0, height - margin.top - margin.bottom));
    bHandles?.render(next);
    // Past the limit the handles follow t: at most three, so O(1).
    if (next.spline.keys.length > KEY_NODE_LIMIT && !sameAsDrawn(shownKeys(next), next)) joinKeys(next);
  }

  function focusKey(index: number): void {
    const node = keyLayer.selectAll<SVGCircleElement, Item>('circle.sl-key-handle').filter((d) => d.i === index).node();
    node?.focus();
  }

  return { svg: el, render, renderLookup, renderKeys, focusKey };
}
