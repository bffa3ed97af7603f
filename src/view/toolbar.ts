import { button, el } from './kit/dom';
import type { AppState } from '../model/state';
import { tangentRule } from '../model/tangents';
import { OPTIONS, optionValues, type Extrapolation, type Interpolation, type OptionName, type OptionValue, type TangentRuleName } from '../spline';
import { createTangentSliders } from './tangent-control';
import type { Action, Emit } from './action';

export interface ToolbarHandlers {
  /** The options. */
  emit: Emit;
  /** Undo, redo and the keymap. */
  act(action: Action): void;
  /** A slider's pointer drag begins or ends: one undo entry. */
  gesture(active: boolean): void;
}

export interface Toolbar {
  readonly root: HTMLElement;
  render(state: AppState, canUndo: boolean, canRedo: boolean): void;
}

function choice<T extends string>(uid: string, name: string, label: string, options: [T, string][], on: (v: T) => void) {
  const wrap = el('label', 'sl-field');
  const select = el('select', 'sl-select');
  select.name = `${uid}-${name}`;
  for (const [value, shown] of options) {
    const o = el('option', '', shown);
    o.value = value;
    select.append(o);
  }
  select.addEventListener('change', () => on(select.value as T));
  wrap.append(el('span', '', label), select);
  return { wrap, select };
}

/** An option's values and labels, in menu order. */
const menu = <K extends OptionName>(name: K): [OptionValue<K>, string][] =>
  optionValues(name).map((v) => [v, OPTIONS[name].labels[v]]);

/** Interpolation, out-of-range rule, tangents (Catmull-Rom only), undo/redo and the keymap. */
export function createToolbar(uid: string, h: ToolbarHandlers): Toolbar {
  const root = el('div', 'sl-toolbar');
  root.setAttribute('role', 'group');
  root.setAttribute('aria-label', 'Spline options');
  const interp = choice<Interpolation>(uid, 'interpolation', 'Interpolation', menu('interpolation'), (value) => h.emit({ kind: 'interpolation', value }));
  const extra = choice<Extrapolation>(uid, 'extrapolation', 'Outside the keys', menu('extrapolation'), (value) => h.emit({ kind: 'extrapolation', value }));
  let shown: AppState | null = null;
  // A rule with parameters keeps those it had (Kochanek-Bartels's tension becomes cardinal's), else 0.
  const tang = choice<TangentRuleName>(uid, 'tangents', 'Tangents', menu('tangents'), (name) =>
    h.emit({ kind: 'tangents', value: tangentRule(name, {}, shown?.tangents) }));
  const sliders = createTangentSliders(uid, h.emit, h.gesture);
  const undo = button('↶ Undo', 'Undo (Ctrl+Z)', () => h.act('undo'));
  const redo = button('↷ Redo', 'Redo (Ctrl+Shift+Z or Ctrl+Y)', () => h.act('redo'));
  const help = button('?', 'Keyboard shortcuts (?)', () => h.act('help'));
  help.setAttribute('aria-label', 'Keyboard shortcuts');
  interp.select.dataset.control = 'interpolation';
  extra.select.dataset.control = 'extrapolation';
  tang.select.dataset.control = 'tangents';
  undo.dataset.control = 'undo';
  redo.dataset.control = 'redo';
  const history = el('div', 'sl-toolbar-buttons');
  history.append(undo, redo, help);
  root.append(interp.wrap, extra.wrap, tang.wrap, sliders.root, history);

  function render(state: AppState, canUndo: boolean, canRedo: boolean): void {
    // A select's value setter searches its options even when nothing changes.
    shown = state;
    const rule = typeof state.tangents === 'string' ? state.tangents : state.tangents.rule;
    for (const [c, v] of [[interp, state.interpolation], [extra, state.extrapolation], [tang, rule]] as const) {
      if (c.select.value !== v) c.select.value = v;
    }
    tang.wrap.hidden = state.interpolation !== 'catmull-rom';
    sliders.render(state);
    undo.setAttribute('aria-disabled', String(!canUndo));
    redo.setAttribute('aria-disabled', String(!canRedo));
  }

  return { root, render };
}
