import type { Ends, Extrapolation, HandleMode, Interpolation, KeyInterpolation, ResolvedTangentRule } from '../spline/core';
import type { CompareEntry } from './compare';
import type { Edited, HandleSide } from './key-edits';
import type { Tcb } from './tangents';
import { parseNumber } from './number';
import { tProblem } from './rules';
import { buildProblem, endKeys, endsProblem, joinsEnds, keyAt, keyCount, setEnds, setSlope, setStep, setT, snap, type AppState, type View } from './state';
import { addKey, editKey, moveKey, nextStep, prevStep, removeKey, setCompare, setExtrapolation, setInterpolation, setTangents, toggleView } from './state-changes';

/**
 * Where a pointed-at or slid-to number lands: on the lecture's 0.1 grid; free (6 significant
 * digits: a pointer is no finer than that, and the URL stays short); or exactly as given.
 */
export type Placement = 'grid' | 'free' | 'exact';

/** Everything a user can ask of the figure's state, in the words of the control that asks. */
export type Intent =
  /** The t line dragged (grid or free), the slider moved (grid, or exact on a fine slider), play. */
  | { readonly kind: 'set-t'; readonly t: number; readonly place: Placement }
  /** Text typed in the t field: applied only when it is a number t may take. */
  | { readonly kind: 'type-t'; readonly text: string }
  /** [ and ]: t by ±0.1 or ±1, onto the grid. */
  | { readonly kind: 'nudge-t'; readonly by: number }
  /** A key dragged on the plot to <t, p>. */
  | { readonly kind: 'move-key'; readonly index: number; readonly t: number; readonly p: number; readonly place: Exclude<Placement, 'exact'> }
  /** Arrow keys on a selected key: by dt in time and dp in value, onto the grid. */
  | { readonly kind: 'nudge-key'; readonly index: number; readonly dt: number; readonly dp: number }
  | { readonly kind: 'add-key' }
  | { readonly kind: 'remove-key'; readonly index: number }
  /** A key-table cell typed: time ('t') or value ('p') of key i, as text. */
  | { readonly kind: 'edit-key'; readonly index: number; readonly field: 't' | 'p'; readonly text: string }
  | { readonly kind: 'step'; readonly by: -1 | 1 }
  | { readonly kind: 'goto-step'; readonly step: number }
  | { readonly kind: 'interpolation'; readonly value: Interpolation }
  | { readonly kind: 'extrapolation'; readonly value: Extrapolation }
  /** A rule from the menu, or a tension/TCB slider moved (the rule with its new parameters). */
  | { readonly kind: 'tangents'; readonly value: ResolvedTangentRule }
  /** The key table's mode column: the segment starting at key i (null: the spline's own interpolation). */
  | { readonly kind: 'key-interpolation'; readonly index: number; readonly mode: KeyInterpolation | null }
  /** The key table's handles column. */
  | { readonly kind: 'key-handles'; readonly index: number; readonly mode: HandleMode }
  /**
   * Key i's handle (b2 of the segment before it: 'in'; b1 of the one after: 'out') dragged to
   * <t, p>: Alt (weighted) moves its time too; mode is the key's for this drag (Shift toggles it), null its own.
   */
  | { readonly kind: 'drag-handle'; readonly index: number; readonly side: HandleSide; readonly t: number; readonly p: number; readonly weighted: boolean; readonly mode: 'aligned' | 'broken' | null }
  /** Arrow keys on a focused handle: its slope by dSlope (dp/dt), its weight by dWeight. */
  | { readonly kind: 'nudge-handle'; readonly index: number; readonly side: HandleSide; readonly dSlope: number; readonly dWeight: number }
  /** B on a focused handle: break an aligned key's handles, align a broken key's. */
  | { readonly kind: 'toggle-handles'; readonly index: number }
  /** The key table's slopes cell: "in; out" slopes, each with an optional @weight. */
  | { readonly kind: 'type-handles'; readonly index: number; readonly text: string }
  /** Key i's own T, C, B (null: the spline's rule). */
  | { readonly kind: 'key-tcb'; readonly index: number; readonly tcb: Tcb | null }
  /** The end condition menu: undefined is the scheme's default (natural ends; Catmull-Rom open). */
  | { readonly kind: 'ends'; readonly value: Ends | undefined }
  | { readonly kind: 'toggle-view'; readonly view: View }
  /** compare=: the schemes drawn together (none: comparing off). */
  | { readonly kind: 'compare'; readonly entries: readonly CompareEntry[] }
  /** The slope view's key i and how many of its derivation lines show. */
  | { readonly kind: 'slope'; readonly key: number; readonly line: number };

/** The intents that edit one key's own mode, handles or T, C, B (key-intents.ts applies them). */
export type KeyIntent = Extract<Intent, { readonly kind: 'key-interpolation' | 'key-handles' | 'key-tcb' | 'drag-handle' | 'nudge-handle' | 'toggle-handles' | 'type-handles' }>;

/**
 * Who applies the key intents: key-intents.ts, registered by the modules that emit them (the key
 * table, the b1/b2 controls, the tangent sliders), which all load after the first view; so their
 * edits (key-edits.ts, handle-intents.ts) come with them, out of the first load.
 */
let keyIntents: ((state: AppState, intent: KeyIntent) => Edited) | null = null;
export function registerKeyIntents(apply: (state: AppState, intent: KeyIntent) => Edited): void {
  keyIntents = apply;
}

/** The new state, and what is wrong with the request when it was refused (the state is then unchanged). */
export interface Applied {
  readonly state: AppState;
  readonly problem: string | null;
}

export function place(x: number, how: Placement): number {
  if (how === 'grid') return snap(x, 0.1);
  return how === 'free' ? Number(x.toPrecision(6)) : x;
}

const ok = (state: AppState): Applied => ({ state, problem: null });

/** Typed t is not clamped: text out of range stays in its field with the message, as a bad table cell does. */
function typeT(state: AppState, text: string): Applied {
  const typed = parseNumber(text);
  const problem = typed.ok ? tProblem(typed.value, endKeys(state)) : typed.message;
  return typed.ok && problem === null ? ok(setT(state, typed.value)) : { state, problem: `t: ${problem}` };
}

function nudgeKey(state: AppState, i: number, dt: number, dp: number): AppState {
  if (!(Number.isInteger(i) && i >= 0 && i < keyCount(state))) return state;
  const key = keyAt(state, i);
  return moveKey(state, i, snap(key.t + dt, 0.1), snap(key.p + dp, 0.1));
}

/**
 * Under periodic or closed ends the first and last keys are one point of the loop (p_n = p_0):
 * moving the value of one moves the other's, so a drag never breaks the loop.
 */
function keepLoopJoined(state: AppState, index: number): AppState {
  const last = keyCount(state) - 1;
  if (!joinsEnds(state) || last < 1 || (index !== 0 && index !== last)) return state;
  const other = index === 0 ? last : 0;
  const p = keyAt(state, index).p;
  return keyAt(state, other).p === p ? state : moveKey(state, other, keyAt(state, other).t, p);
}

function setEndsChecked(state: AppState, ends: Ends | undefined): Applied {
  const next = setEnds(state, ends);
  const problem = endsProblem(next);
  return problem === null ? ok(next) : { state, problem: `ends: ${problem.replace(/^ends: /, '')}` };
}

/**
 * An option or a key's mode changed: refused, in the math's words, when the options no longer go
 * together (a rule other than the lecture's two, or a key's own tcb, with closed ends).
 */
function builds(state: AppState, next: AppState | Applied): Applied {
  const applied = 'problem' in next ? next : ok(next);
  if (applied.problem !== null || applied.state === state) return applied;
  const problem = buildProblem(applied.state);
  return problem === null ? applied : { state, problem };
}

/** The intent applied to state, by the pure updates of state.ts; O(1) in the key count for t and step. */
export function applyIntent(state: AppState, intent: Intent): Applied {
  switch (intent.kind) {
    case 'set-t':
      return ok(setT(state, place(intent.t, intent.place)));
    case 'type-t':
      return typeT(state, intent.text);
    case 'nudge-t':
      return ok(setT(state, snap(state.t + intent.by, 0.1)));
    case 'move-key':
      return ok(keepLoopJoined(moveKey(state, intent.index, place(intent.t, intent.place), place(intent.p, intent.place)), intent.index));
    case 'nudge-key':
      return ok(keepLoopJoined(nudgeKey(state, intent.index, intent.dt, intent.dp), intent.index));
    case 'add-key':
      return ok(addKey(state));
    case 'remove-key':
      return ok(removeKey(state, intent.index));
    case 'edit-key': {
      const { state: next, error } = editKey(state, intent.index, intent.field, intent.text);
      return { state: error === null ? keepLoopJoined(next, intent.index) : next, problem: error };
    }
    case 'step':
      return ok(intent.by > 0 ? nextStep(state) : prevStep(state));
    case 'goto-step':
      return ok(setStep(state, intent.step));
    case 'interpolation':
      return builds(state, setInterpolation(state, intent.value));
    case 'extrapolation':
      return builds(state, setExtrapolation(state, intent.value));
    case 'tangents':
      return builds(state, setTangents(state, intent.value));
    case 'key-interpolation':
    case 'key-handles':
    case 'drag-handle':
    case 'nudge-handle':
    case 'toggle-handles':
    case 'type-handles':
    case 'key-tcb':
      return keyIntents ? builds(state, keyIntents(state, intent)) : { state, problem: `${intent.kind}: the key edits are not loaded (key-intents.ts)` };
    case 'ends':
      return setEndsChecked(state, intent.value);
    case 'toggle-view':
      return ok(toggleView(state, intent.view));
    case 'compare':
      return ok(setCompare(state, intent.entries));
    case 'slope':
      return ok(setSlope(state, intent.key, intent.line));
  }
}
