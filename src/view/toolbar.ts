import { button } from './kit/dom';
import type { AppState } from '../model/state';
import { OPTIONS, optionValues, type Extrapolation, type Interpolation, type OptionName, type OptionValue, type Tangents } from '../spline';

export interface ToolbarHandlers {
  interpolation(v: Interpolation): void;
  extrapolation(v: Extrapolation): void;
  tangents(v: Tangents): void;
  undo(): void;
  redo(): void;
  help(): void;
}

export interface Toolbar {
  readonly root: HTMLElement;
  render(state: AppState, canUndo: boolean, canRedo: boolean): void;
}

function choice<T extends string>(uid: string, name: string, label: string, options: [T, string][], on: (v: T) => void) {
  const wrap = document.createElement('label');
  wrap.className = 'sl-field';
  const text = document.createElement('span');
  text.textContent = label;
  const select = document.createElement('select');
  select.className = 'sl-select';
  select.name = `${uid}-${name}`;
  for (const [value, shown] of options) {
    const o = document.createElement('option');
    o.value = value;
    o.textContent = shown;
    select.append(o);
  }
  select.addEventListener('change', () => on(select.value as T));
  wrap.append(text, select);
  return { wrap, select };
}

/** An option's values and labels, in menu order. */
const menu = <K extends OptionName>(name: K): [OptionValue<K>, string][] =>
  optionValues(name).map((v) => [v, OPTIONS[name].labels[v]]);

/** Interpolation, out-of-range rule, tangents (Catmull-Rom only), undo/redo and the keymap. */
export function createToolbar(uid: string, h: ToolbarHandlers): Toolbar {
  const root = document.createElement('div');
  root.className = 'sl-toolbar';
  root.setAttribute('role', 'group');
  root.setAttribute('aria-label', 'Spline options');
  const interp = choice<Interpolation>(uid, 'interpolation', 'Interpolation', menu('interpolation'), h.interpolation);
  const extra = choice<Extrapolation>(uid, 'extrapolation', 'Outside the keys', menu('extrapolation'), h.extrapolation);
  const tang = choice<Tangents>(uid, 'tangents', 'Tangents', menu('tangents'), h.tangents);
  const undo = button('↶ Undo', 'Undo (Ctrl+Z)', h.undo);
  const redo = button('↷ Redo', 'Redo (Ctrl+Shift+Z or Ctrl+Y)', h.redo);
  const help = button('?', 'Keyboard shortcuts (?)', h.help);
  interp.select.dataset.control = 'interpolation';
  extra.select.dataset.control = 'extrapolation';
  tang.select.dataset.control = 'tangents';
  undo.dataset.control = 'undo';
  redo.dataset.control = 'redo';
  const history = document.createElement('div');
  history.className = 'sl-toolbar-buttons';
  history.append(undo, redo, help);
  root.append(interp.wrap, extra.wrap, tang.wrap, history);

  function render(state: AppState, canUndo: boolean, canRedo: boolean): void {
    // A select's value setter searches its options even when nothing changes.
    for (const [c, v] of [[interp, state.interpolation], [extra, state.extrapolation], [tang, state.tangents]] as const) {
      if (c.select.value !== v) c.select.value = v;
    }
    tang.wrap.hidden = state.interpolation !== 'catmull-rom';
    undo.setAttribute('aria-disabled', String(!canUndo));
    redo.setAttribute('aria-disabled', String(!canRedo));
  }

  return { root, render };
}
