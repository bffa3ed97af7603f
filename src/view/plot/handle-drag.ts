import type { D3DragEvent, drag as d3Drag } from 'd3-drag';
import { select, type Selection } from 'd3-selection';
import type { HandleMode, Spline } from '../../spline/core';
import { keyHandleState, type HandleSide } from '../../model/key-edits';
// The drags' and keys' intents: applied by key-intents.ts, which comes with the controls.
import '../../model/key-intents';
import type { AppState } from '../../model/state';
import type { Emit } from '../action';
import { formatDecimal } from '../format';
import { handleCommand } from '../handle-keys';
import type { PlotModel } from '../model';
import { handlesShown } from './handles-shown';
import { SVG_NS } from './layer';

/*
 * b1 and b2 as controls (issue 14): a drag or the arrow keys set a key's handle. Only the
 * handles a lecturer is looking at are controls: the current segment's b1 and b2 (the strong
 * squares, they follow t) and the selected key's two; at most four, whatever the key count.
 */

export interface HandleHandlers {
  emit: Emit;
  /** One drag, one undo entry. */
  gesture(active: boolean): void;
  /** A sentence for the aria-live line: what the drag or key press did to the key's handles, worded once it has applied. */
  say(words: () => string): void;
}

export interface HandleControls {
  render(model: PlotModel): void;
}

/** One draggable square: key `index`'s `side` handle, at <t, p> in plot units. */
interface Target {
  readonly index: number;
  readonly side: HandleSide;
  readonly segment: number;
  readonly t: number;
  readonly p: number;
}

type PointerDrag = D3DragEvent<SVGGElement, unknown, DragSubject | null>;
interface DragSubject {
  x: number;
  y: number;
  target: Target;
  /** The key's handles when the drag began: an auto key's drag aligns it; Shift toggles aligned and broken. */
  mode: 'aligned' | 'broken';
}

/** Half the hit square's side, px: 32 px, smaller than a key's 44 so the key stays the easier grab. */
const HIT = 16;

/** Key `index`'s `side` square in segment s, where s is cubic: b1 (out) or b2 (in), at its time (weighted or a third). */
function targetOf(model: PlotModel, index: number, side: HandleSide): Target | null {
  const keys = model.spline.keys;
  const segment = side === 'out' ? index : index - 1;
  if (segment < 0 || segment >= keys.length - 1) return null;
  const t0 = keys[segment]!.t;
  const t1 = keys[segment + 1]!.t;
  const lookup = model.spline.lookup((t0 + t1) / 2);
  if (lookup.mode !== 'cubic' || lookup.controls.length !== 4 || lookup.segment !== segment) return null;
  const k = side === 'out' ? 1 : 2;
  const t = lookup.timeControls?.[k] ?? (side === 'out' ? t0 + (t1 - t0) / 3 : t1 - (t1 - t0) / 3);
  return { index, side, segment, t, p: lookup.controls[k]! };
}

/** The squares that are controls now. */
export function handleTargets(model: PlotModel): Target[] {
  const { lookup, selected } = model;
  if (!handlesShown(model)) return [];
  const s = lookup.segment;
  const wanted: [number, HandleSide][] = [[s, 'out'], [s + 1, 'in']];
  if (selected !== null) wanted.push([selected, 'in'], [selected, 'out']);
  const seen = new Set<string>();
  const out: Target[] = [];
  for (const [i, side] of wanted) {
    const id = `${i}${side}`;
    if (seen.has(id)) continue;
    seen.add(id);
    const target = targetOf(model, i, side);
    if (target) out.push(target);
  }
  return out;
}

export function handleLabel(t: Target): string {
  const what = t.side === 'out' ? `b₁ of segment ${t.segment}, key ${t.index}’s out handle` : `b₂ of segment ${t.segment}, key ${t.index}’s in handle`;
  return `${what}. Up and down move it (Shift: more), Alt with left and right its weight, B breaks or aligns, A resets to auto.`;
}

const WEIGHT_TEXT = (w: number) => (w === 1 / 3 ? 'a third' : formatDecimal(w));

/** The handle's numbers, for aria-valuetext and the announcement: slope, weight, the key's mode. */
export function handleValueText(state: AppState, index: number, side: HandleSide, spline?: Spline): string {
  const h = keyHandleState(state, index, spline);
  return `slope ${formatDecimal(Number(h[side].slope.toPrecision(6)))}, weight ${WEIGHT_TEXT(h[side].weight)}, ${h.mode}`;
}

/** What a change did: the new numbers, and the mode when it changed (a dragged auto key is aligned now). */
export function handleChange(before: HandleMode, state: AppState, index: number, side: HandleSide, spline?: Spline): string {
  const h = keyHandleState(state, index, spline);
  const mode = h.mode === before ? '' : ` Key ${index} is ${h.mode} now (was ${before}).`;
  const follows = h.mode === 'aligned' ? ' The other side follows.' : h.mode === 'broken' ? ' The other side stays.' : '';
  return `Key ${index} ${side} handle: ${handleValueText(state, index, side, spline)}.${mode}${follows}`;
}

const toggled = (mode: 'aligned' | 'broken') => (mode === 'aligned' ? 'broken' : 'aligned');
const idOf = (t: Target) => `${t.index}${t.side}`;

/**
 * `drag` is d3-drag's, as the interaction layer (interact.ts) has it: its chunk, loaded first, holds
 * d3-drag, where an import of its own here would put d3-drag in a third chunk that the interaction
 * layer waits for, a round trip after its own.
 */
export function createHandleControls(
  layer: Selection<SVGGElement, unknown, null, undefined>,
  container: () => SVGSVGElement,
  handlers: HandleHandlers,
  drag: typeof d3Drag,
): HandleControls {
  let model: PlotModel | null = null;
  const targetOfEvent = (e: EventTarget | null): Target | null => {
    const node = (e as Element | null)?.closest?.('rect.sl-b-handle');
    return node ? (select(node).datum() as Target) : null;
  };
  const modeNow = (t: Target): HandleMode => (model ? keyHandleState(model.state, t.index, model.spline).mode : 'auto');

  layer
    .call(
      drag<SVGGElement, unknown, DragSubject | null>()
        .container(container)
        .filter((e: MouseEvent) => !e.ctrlKey && !e.button && targetOfEvent(e.target) !== null)
        .subject((e: PointerDrag) => {
          const target = targetOfEvent((e.sourceEvent as Event | undefined)?.target ?? null);
          if (!target || !model) return null;
          const mode = modeNow(target);
          return { x: model.frame.x(target.t), y: model.frame.y(target.p), target, mode: mode === 'auto' ? 'aligned' : mode };
        })
        .on('start', (e: PointerDrag) => {
          handlers.gesture(true);
          if (e.subject) before = modeNow(e.subject.target);
        })
        .on('drag', (e: PointerDrag) => {
          if (!model || !e.subject) return;
          const source = e.sourceEvent as MouseEvent | undefined;
          const { target, mode } = e.subject;
          handlers.emit({
            kind: 'drag-handle', index: target.index, side: target.side,
            t: model.frame.x.invert(e.x), p: model.frame.y.invert(e.y),
            weighted: source?.altKey === true, mode: source?.shiftKey ? toggled(mode) : mode,
          });
        })
        .on('end', (e: PointerDrag) => {
          handlers.gesture(false);
          const subject = e.subject;
          if (subject) handlers.say(() => (model ? handleChange(before, model.state, subject.target.index, subject.target.side, model.spline) : ''));
        }),
    )
    .on('keydown', (e: KeyboardEvent) => {
      const target = targetOfEvent(e.target);
      if (!target || !model) return;
      const intent = handleCommand(e, target.index, target.side);
      if (!intent) return;
      e.preventDefault();
      e.stopPropagation();
      const was = modeNow(target);
      const problem = handlers.emit(intent);
      handlers.say(() => problem ?? (model ? handleChange(was, model.state, target.index, target.side, model.spline) : ''));
    });
  let before: HandleMode = 'auto';

  /** What was drawn from: a t move inside the same segment, with the same keys, draws nothing. */
  let drawn: { spline: PlotModel['spline']; frame: PlotModel['frame']; selected: number | null; segment: number } | null = null;

  function render(next: PlotModel): void {
    model = next;
    const from = { spline: next.spline, frame: next.frame, selected: next.selected, segment: next.lookup.segment };
    if (drawn && Object.entries(from).every(([k, v]) => drawn![k as keyof typeof from] === v)) return;
    drawn = from;
    const { x, y } = next.frame;
    const numbers = (d: Target) => keyHandleState(next.state, d.index, next.spline)[d.side];
    layer
      .selectAll<SVGRectElement, Target>('rect.sl-b-handle')
      .data(handleTargets(next), idOf)
      .join((enter) =>
        enter.append(() => document.createElementNS(SVG_NS, 'rect') as SVGRectElement)
          .attr('class', 'sl-b-handle')
          .attr('width', 2 * HIT)
          .attr('height', 2 * HIT)
          .attr('tabindex', 0)
          .attr('role', 'slider')
          .attr('aria-orientation', 'vertical'),
      )
      .attr('x', (d) => x(d.t) - HIT)
      .attr('y', (d) => y(d.p) - HIT)
      .attr('data-handle', idOf)
      .attr('aria-label', handleLabel)
      .attr('aria-valuenow', (d) => Number(numbers(d).slope.toPrecision(6)))
      .attr('aria-valuetext', (d) => handleValueText(next.state, d.index, d.side, next.spline));
  }

  return { render };
}
