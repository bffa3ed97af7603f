import { el } from '../kit/dom';
import { VIEWS, type AppState, type View } from '../../model/state';
import type { CompareEntry } from '../../model/compare';
import { createCompareMenu } from './compare-menu';

/** What each view's toggle says. */
export const VIEW_LABELS: Record<View, string> = {
  derivative: 'dp/dt',
  'second-derivative': 'd²p/dt²',
  continuity: 'Continuity',
  slope: 'Slope at a key',
  casteljau: 'de Casteljau',
  arm: 'Angle arm',
  matrix: 'Matrix form',
};

/**
 * What each toggle is called for a screen reader: the view in words, then the label as shown
 * (so a voice user can say what they see). The ✓ of a pressed toggle is left out: aria-pressed says it.
 */
export const VIEW_NAMES: Record<View, string> = {
  derivative: 'Derivative plot, dp/dt',
  'second-derivative': 'Second derivative plot, d²p/dt²',
  continuity: 'Continuity gallery',
  slope: 'Slope at a key, derivation',
  casteljau: 'de Casteljau construction',
  arm: 'Angle arm',
  matrix: 'Matrix form, p(u) = [1 u u² u³]·M·g',
};

export interface ViewsMenu {
  readonly root: HTMLElement;
  render(state: AppState): void;
}

/** The "Views" group: one toggle button (aria-pressed) per optional view, then compare= (compare-menu.ts). */
export function createViewsMenu(toggle: (view: View) => void, compare?: (entries: readonly CompareEntry[]) => void): ViewsMenu {
  const root = el('div', 'sl-views');
  root.setAttribute('role', 'group');
  const label = el('span', 'sl-views-label', 'Views');
  label.id = '';
  root.setAttribute('aria-label', 'Views');
  root.append(label);
  const buttons = VIEWS.map((v) => {
    const b = el('button', 'sl-button sl-toggle', VIEW_LABELS[v]);
    b.type = 'button';
    b.dataset.control = `view-${v}`;
    b.setAttribute('aria-label', VIEW_NAMES[v]);
    b.addEventListener('click', () => toggle(v));
    root.append(b);
    return { v, b };
  });
  const comparing = compare ? createCompareMenu(compare) : null;
  if (comparing) root.append(comparing.root);
  return {
    root,
    render(state) {
      for (const { v, b } of buttons) b.setAttribute('aria-pressed', String(state.views.includes(v)));
      comparing?.render(state);
    },
  };
}
