import { button, el } from './kit/dom';
import type { AppState } from '../model/state';
import { tangentRule } from '../model/tangents';
import { endsOf, OPTIONS, optionValues, type Ends, type Extrapolation, type Interpolation, type OptionName, type OptionValue, type TangentRuleName } from '../spline/core';
import { createTangentSliders } from './tangent-sliders';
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

/** The end conditions' menu labels; Catmull-Rom's default (no `ends`) is the lecture's open curve, value ''. */
const ENDS_LABELS: Readonly<Record<Ends | '', string>> = {
  '': 'Open',
  closed: 'Closed loop',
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
  // A refused option (the options no longer go together, periodic ends without p_n = p_0) says why
  // beside the menus; the menu goes back to the state's on the next render.
  const message = el('span', 'sl-field-message');
  message.id = `${uid}-options-message`;
  message.dataset.problem = 'options';
  const report = (select: HTMLSelectElement, problem: string | null) => {
    message.textContent = problem ?? '';
    for (const c of [interp, extra, tang, ends]) c.select.setAttribute('aria-invalid', String(problem !== null && c.select === select));
    // The state did not change, so no render comes: the menus show the state's values again now.
    if (problem !== null && shown) showValues(shown);
  };
  const interp = choice<Interpolation>(uid, 'interpolation', 'Interpolation', menu('interpolation'), (value) => report(interp.select, h.emit({ kind: 'interpolation', value })));
  const extra = choice<Extrapolation>(uid, 'extrapolation', 'Outside the keys', menu('extrapolation'), (value) => report(extra.select, h.emit({ kind: 'extrapolation', value })));
  let shown: AppState | null = null;
  // A rule with parameters keeps those it had (Kochanek-Bartels's tension becomes cardinal's), else 0.
  const tang = choice<TangentRuleName>(uid, 'tangents', 'Tangents', menu('tangents'), (name) =>
    report(tang.select, h.emit({ kind: 'tangents', value: tangentRule(name, {}, shown?.tangents) })));
  const sliders = createTangentSliders(uid, h.emit, h.gesture);
  const ends = choice<Ends | ''>(uid, 'ends', 'Ends', [], (value) => {
    report(ends.select, h.emit({ kind: 'ends', value: value === '' ? undefined : value }));
  });
  ends.select.dataset.control = 'ends';
  for (const c of [interp, extra, tang, ends]) c.select.setAttribute('aria-describedby', message.id);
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
  root.append(interp.wrap, extra.wrap, tang.wrap, ends.wrap, message, sliders.root, history);

  function showValues(state: AppState): void {
    // A select's value setter searches its options even when nothing changes.
    const rule = typeof state.tangents === 'string' ? state.tangents : state.tangents.rule;
    for (const [c, v] of [[interp, state.interpolation], [extra, state.extrapolation], [tang, rule]] as const) {
      if (c.select.value !== v) c.select.value = v;
    }
    const endsValue = state.ends ?? endsOf(state.interpolation).default ?? '';
    if (ends.select.value !== endsValue) ends.select.value = endsValue;
  }

  function render(state: AppState, canUndo: boolean, canRedo: boolean): void {
    shown = state;
    tang.wrap.hidden = state.interpolation !== 'catmull-rom';
    sliders.render(state);
    const menuOfEnds = endsMenu(state);
    ends.wrap.hidden = menuOfEnds.length < 2;
    if (endsFor !== state.interpolation) {
      endsFor = state.interpolation;
      ends.select.replaceChildren(...menuOfEnds.map(([value, label]) => Object.assign(el('option', '', label), { value })));
    }
    showValues(state);
    undo.setAttribute('aria-disabled', String(!canUndo));
    redo.setAttribute('aria-disabled', String(!canRedo));
  }

  return { root, render };
}
