import { snap, type AppState } from '../model/state';
import { ruleShape, TCB_PARTS, tangentRule, type Tcb } from '../model/tangents';
import { SHAPE_RANGE } from '../spline';
import type { Emit } from './action';
import { formatDecimal } from './format';
import { el } from './kit/dom';

export interface TangentSliders {
  readonly root: HTMLElement;
  render(state: AppState): void;
}

/** The sliders' step: tenths, so a keyboard step lands on numbers a student can check by hand. */
const STEP = 0.1;

/**
 * The parameters of the tangent rule: a tension slider for cardinal, tension, continuity and bias
 * for Kochanek-Bartels, each a native range from −1 to 1 (arrows, Page Up/Down, Home/End). They
 * act on the spline's rule, i.e. on every key. A pointer drag is one undo entry (`gesture`).
 */
export function createTangentSliders(uid: string, emit: Emit, gesture: (active: boolean) => void): TangentSliders {
  const root = el('div', 'sl-tangent-sliders');
  root.setAttribute('role', 'group');
  root.setAttribute('aria-label', 'Tangent rule parameters (all keys)');
  let state: AppState | null = null;
  const sliders = TCB_PARTS.map((part, k) => {
    const wrap = el('label', 'sl-field sl-shape');
    const name = el('span', '', part[0]!.toUpperCase() + part.slice(1));
    const range = el('input', 'sl-range sl-shape-range');
    range.type = 'range';
    range.id = `${uid}-${part}`;
    range.min = String(SHAPE_RANGE.min);
    range.max = String(SHAPE_RANGE.max);
    range.step = String(STEP);
    range.dataset.control = part;
    const value = el('output', 'sl-shape-value');
    value.htmlFor.add(range.id);
    range.addEventListener('input', () => {
      if (!state) return;
      const shape = [...(ruleShape(state.tangents) ?? [0, 0, 0])] as [number, number, number];
      shape[k] = snap(Number(range.value), STEP);
      const rule = typeof state.tangents === 'string' ? state.tangents : state.tangents.rule;
      if (rule !== 'cardinal' && rule !== 'kochanek-bartels') return;
      emit({ kind: 'tangents', value: tangentRule(rule, rule === 'cardinal' ? { tension: shape[0] } : { tcb: shape as Tcb }) });
    });
    range.addEventListener('pointerdown', () => gesture(true));
    range.addEventListener('change', () => gesture(false));
    range.addEventListener('pointerup', () => gesture(false));
    wrap.append(name, range, value);
    return { wrap, range, value };
  });
  root.append(...sliders.map((s) => s.wrap));

  function render(next: AppState): void {
    state = next;
    const shape = next.interpolation === 'catmull-rom' ? ruleShape(next.tangents) : null;
    const cardinal = typeof next.tangents !== 'string' && next.tangents.rule === 'cardinal';
    root.hidden = shape === null;
    sliders.forEach((s, k) => {
      s.wrap.hidden = shape === null || (cardinal && k > 0);
      const v = shape?.[k] ?? 0;
      if (s.range.value !== String(v)) s.range.value = String(v);
      s.value.textContent = formatDecimal(v);
      s.range.setAttribute('aria-valuetext', formatDecimal(v));
    });
  }

  return { root, render };
}
