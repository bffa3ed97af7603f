import type { Handle } from '../spline/core';
import { clampWeight, handleAtPoint, keyHandleState, setHandles, setHandleSlope, type Edited, type HandleSide } from './key-edits';
import { formatNumber } from './number';
import { parseHandle } from './key-fields-reader';
import { snap, type AppState } from './state';

/*
 * The handle intents (drag, arrow keys, B, the table's slopes cell) as key edits. Slopes and
 * weights land on a 0.01 grid: a pointer is no finer, and the URL stays short.
 */

const GRID = 0.01;
const gridWeight = (w: number) => clampWeight(snap(w, GRID));

export function dragHandle(
  state: AppState,
  { index, side, t, p, weighted, mode }: { index: number; side: HandleSide; t: number; p: number; weighted: boolean; mode: 'aligned' | 'broken' | null },
): Edited {
  const at = handleAtPoint(state, index, side, t, p, weighted);
  if (!at) return { state, problem: `key ${index} has no ${side} handle` };
  const weight = gridWeight(at.weight);
  // On the grid the weight may move a little: the slope is the pointer's through the handle's own time.
  const slope = weighted ? (at.slope * at.weight) / weight : at.slope;
  return setHandleSlope(state, index, side, snap(slope, GRID), { ...(weighted ? { weight } : {}), ...(mode ? { mode } : {}) });
}

export function nudgeHandle(state: AppState, { index, side, dSlope, dWeight }: { index: number; side: HandleSide; dSlope: number; dWeight: number }): Edited {
  const now = keyHandleState(state, index)[side];
  return setHandleSlope(state, index, side, snap(now.slope + dSlope, GRID), dWeight ? { weight: gridWeight(now.weight + dWeight) } : {});
}

/** "in; out", each a slope with an optional @weight; one part sets both sides. */
export function typeHandles(state: AppState, index: number, text: string): Edited {
  const parts = text.split(';').map((s) => s.trim());
  const where = `key ${index} handles`;
  if (parts.length > 2) return { state, problem: `${where}: "${text.trim()}" has ${parts.length} parts, expected "in; out" (slopes dp/dt, each with an optional @weight)` };
  const sides: Handle[] = [];
  for (const [k, part] of parts.entries()) {
    const name = parts.length === 1 ? 'slope' : k === 0 ? 'in' : 'out';
    const parsed = parseHandle(part);
    if (!parsed.ok) return { state, problem: `${where}: ${name} ${parsed.message}` };
    sides.push(parsed.value);
  }
  const edited = setHandles(state, index, { in: sides[0]!, out: sides[1] ?? sides[0]! });
  return edited.problem ? { state, problem: edited.problem.startsWith(`key ${index}`) ? edited.problem : `${where}: ${edited.problem}` } : edited;
}

/** A key's two handles as the slopes cell shows them: "in; out", a weight after @ where it is not a third. */
export function handlesText(state: AppState, index: number): string {
  const now = keyHandleState(state, index);
  const side = (h: { slope: number; weight: number }) => formatNumber(Number(h.slope.toPrecision(6))) + (h.weight === 1 / 3 ? '' : `@${formatNumber(h.weight)}`);
  return `${side(now.in)}; ${side(now.out)}`;
}
