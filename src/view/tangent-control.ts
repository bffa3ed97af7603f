// A key's own T, C, B (key-tcb): applied by key-intents.ts, which comes with the sliders.
import '../model/key-intents';
import { keyAt, keyCount, snap, type AppState } from '../model/state';
import { ruleShape, TCB_PARTS, tangentRule, type Tcb } from '../model/tangents';
import { SHAPE_RANGE } from '../spline/core';
import type { Emit } from './action';
import { formatDecimal } from './format';
import { el } from './kit/dom';

export interface TangentSliders {
  readonly root: HTMLElement;
  render(state: AppState): void;
}

/** The "Acts on" menu lists single keys up to this many keys. */
const SCOPE_KEYS = 50;

/** The sliders' step: tenths, so a keyboard step lands on numbers a student can check by hand. */
const STEP = 0.1;

/**
 * The parameters of the tangent rule: a tension slider for cardinal, tension, continuity and bias
 * for Kochanek-Bartels, each a native range from −1 to 1 (arrows, Page Up/Down, Home/End). They
 * act on the spline's rule (every key), or, chosen in "Acts on", on one key's own tcb (cardinal's
 * tension c at one key is its tcb [c, 0, 0]: the same tangent). The plot's selection follows
 * focus (a key is let go when focus leaves it), so the menu names the key rather than reading
 * the selection. A pointer drag is one undo entry (`gesture`).
 */
export function createTangentSliders(uid: string, emit: Emit, gesture: (active: boolean) => void): TangentSliders {
  const root = el('div', 'sl-tangent-sliders');
  root.setAttribute('role', 'group');
  root.setAttribute('aria-label', 'Tangent rule parameters (all keys)');
  let state: AppState | null = null;
  const scopeWrap = el('label', 'sl-field sl-shape-scope');
  const scope = el('select', 'sl-select');
  scope.name = `${uid}-tangent-scope`;
  scope.dataset.control = 'tangent-scope';
  scopeWrap.append(el('span', '', 'Acts on'), scope);
  scope.addEventListener('change', () => state && render(state));
  let listed = -1;
  /** The key the sliders act on, or null for the rule. */
  const target = (): number | null => (scope.value === 'all' || scope.value === '' ? null : Number(scope.value));
  const sliders = TCB_PARTS.map((part, k) => {
    const wrap = el('label', 'sl-field sl-shape');
    const name = el('span', '', part[0]!.toUpperCase() + part.slice(1));
    const range = el('input', 'sl-shape-range');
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
      const key = target();
      const shape = [...shapeFor(state, key)] as [number, number, number];
      shape[k] = snap(Number(range.value), STEP);
      const rule = typeof state.tangents === 'string' ? state.tangents : state.tangents.rule;
      if (rule !== 'cardinal' && rule !== 'kochanek-bartels') return;
      if (key !== null) emit({ kind: 'key-tcb', index: key, tcb: shape as Tcb });
      else emit({ kind: 'tangents', value: tangentRule(rule, rule === 'cardinal' ? { tension: shape[0] } : { tcb: shape as Tcb }) });
    });
    range.addEventListener('pointerdown', () => gesture(true));
    range.addEventListener('change', () => gesture(false));
    range.addEventListener('pointerup', () => gesture(false));
    wrap.append(name, range, value);
    return { wrap, range, value };
  });
  root.append(scopeWrap, ...sliders.map((s) => s.wrap));

  /** "all keys", then each key (up to SCOPE_KEYS of them: past that nobody picks one from a menu). */
  function listKeys(count: number): void {
    if (count === listed) return;
    const was = scope.value;
    listed = count;
    const options = [['all', 'all keys'], ...Array.from({ length: count <= SCOPE_KEYS ? count : 0 }, (_, i) => [String(i), `key ${i} only`])];
    scope.replaceChildren(...options.map(([value, text]) => {
      const o = el('option', '', text);
      o.value = value!;
      return o;
    }));
    scope.value = options.some(([v]) => v === was) ? was : 'all';
  }

  function render(next: AppState): void {
    state = next;
    listKeys(keyCount(next));
    const ruled = next.interpolation === 'catmull-rom' ? ruleShape(next.tangents) : null;
    const shape = ruled ? shapeFor(next, target()) : null;
    // A key's own T, C, B shows all three sliders (its tangent is Kochanek-Bartels's).
    const cardinal = typeof next.tangents !== 'string' && next.tangents.rule === 'cardinal' && keyAt(next, target() ?? 0).tcb === undefined;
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

/** The T, C, B the sliders show: key i's own, else the rule's. */
function shapeFor(state: AppState, key: number | null): Tcb {
  const own = key === null ? undefined : keyAt(state, key).tcb;
  return own ?? ruleShape(state.tangents) ?? [0, 0, 0];
}
