import { button, el } from './kit/dom';
import type { AppState } from '../model/state';
import { endsOf, OPTIONS, optionValues, type Ends, type Extrapolation, type Interpolation, type OptionName, type OptionValue, type Tangents } from '../spline';
import type { Action, Emit } from './action';

export interface ToolbarHandlers {
  /** The options. */
  emit: Emit;
  /** Undo, redo and the keymap. */
  act(action: Action): void;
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

/** The end conditions' menu labels; Catmull-Rom's default (no `ends`) is the lecture's open curve, value ''. */
const ENDS_LABELS: Readonly<Record<Ends | '', string>> = {
  '': 'Open (end key repeated)',
  closed: 'Closed loop (p₋₁ = pₙ₋₁)',
  natural: 'Natural (p″ = 0)',
  'not-a-knot': 'Not-a-knot',
  periodic: 'Periodic (pₙ = p₀)',
};

/** The end conditions of a scheme in menu order: its default first ('' where it has none). */
function endsMenu(state: AppState): [Ends | '', string][] {
  const { allowed, default: fallback } = endsOf(state.interpolation);
  const values: (Ends | '')[] = fallback === undefined ? ['', ...allowed] : [...allowed];
  return values.map((v) => [v, ENDS_LABELS[v]]);
}

/** Interpolation, out-of-range rule, tangents (Catmull-Rom only), undo/redo and the keymap. */
export function createToolbar(uid: string, h: ToolbarHandlers): Toolbar {
  const root = el('div', 'sl-toolbar');
  root.setAttribute('role', 'group');
  root.setAttribute('aria-label', 'Spline options');
  const interp = choice<Interpolation>(uid, 'interpolation', 'Interpolation', menu('interpolation'), (value) => h.emit({ kind: 'interpolation', value }));
  const extra = choice<Extrapolation>(uid, 'extrapolation', 'Outside the keys', menu('extrapolation'), (value) => h.emit({ kind: 'extrapolation', value }));
  const tang = choice<Tangents>(uid, 'tangents', 'Tangents', menu('tangents'), (value) => h.emit({ kind: 'tangents', value }));
  // A refused end condition (periodic without p_n = p_0) says why beside the menu, which goes back to the state's.
  const endsMessage = el('span', 'sl-field-message');
  endsMessage.id = `${uid}-ends-message`;
  endsMessage.dataset.problem = 'ends';
  let endsShown = '';
  const ends = choice<Ends | ''>(uid, 'ends', 'Ends', [], (value) => {
    const problem = h.emit({ kind: 'ends', value: value === '' ? undefined : value });
    endsMessage.textContent = problem ?? '';
    ends.select.setAttribute('aria-invalid', String(problem !== null));
    if (problem !== null) ends.select.value = endsShown;
  });
  ends.select.dataset.control = 'ends';
  ends.select.setAttribute('aria-describedby', endsMessage.id);
  let endsFor = '';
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
  root.append(interp.wrap, extra.wrap, tang.wrap, ends.wrap, endsMessage, history);

  function render(state: AppState, canUndo: boolean, canRedo: boolean): void {
    // A select's value setter searches its options even when nothing changes.
    for (const [c, v] of [[interp, state.interpolation], [extra, state.extrapolation], [tang, state.tangents]] as const) {
      if (c.select.value !== v) c.select.value = v;
    }
    tang.wrap.hidden = state.interpolation !== 'catmull-rom';
    const menuOfEnds = endsMenu(state);
    ends.wrap.hidden = menuOfEnds.length < 2;
    if (ends.wrap.hidden) endsMessage.textContent = '';
    if (endsFor !== state.interpolation) {
      endsFor = state.interpolation;
      ends.select.replaceChildren(...menuOfEnds.map(([value, shown]) => Object.assign(el('option', '', shown), { value })));
    }
    const endsValue = state.ends ?? endsOf(state.interpolation).default ?? '';
    if (ends.select.value !== endsValue) ends.select.value = endsValue;
    endsShown = endsValue;
    undo.setAttribute('aria-disabled', String(!canUndo));
    redo.setAttribute('aria-disabled', String(!canRedo));
  }

  return { root, render };
}
