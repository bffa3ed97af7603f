import { el } from '../kit/dom';
import { loadFailure } from '../kit/part';
import type { View } from '../../model/state';
import type { Emit } from '../action';
import type { PlotModel } from '../model';
import type { WhyView } from './common';

/** The views' makers (views.ts), as the page supplies them: loaded on first use, or bundled. */
export type WhyMakers = typeof import('./views');


export interface WhyViews {
  /** Goes right under the main plot: the derivative plots share its x scale and margins. */
  readonly under: HTMLElement;
  /** The other views, full width below the plot and the steps. */
  readonly panel: HTMLElement;
  render(model: PlotModel): void;
  renderLookup(model: PlotModel): void;
}

/**
 * The "why" views of the lecture's second half (notes §1, §5–7); each shown when its name is in
 * state.views. The slope view emits the key or derivation line it is asked for.
 */
export function createWhyViews(uid: string, mainPlot: SVGSVGElement, emit: Emit, loadViews?: () => Promise<WhyMakers>, arrange?: (model: PlotModel) => void): WhyViews {
  const chooseSlope = (key: number, line: number) => emit({ kind: 'slope', key, line });
  const under = el('div', 'sl-why-under');
  const panel = el('div', 'sl-why-panel');
  // Each view is made the first time it is turned on: most pages show none, and a first render
  // should not pay for six hidden figures. Their code is asked for the first time one is on; until
  // it is there (the demo loads it as a chunk), their place is busy (aria-busy), then drawn from the latest model.
  interface Slot {
    /** A view of state.views, or 'compare', shown while compare= names schemes. */
    v: View | 'compare';
    make: (m: WhyMakers) => WhyView<PlotModel>;
    parent: HTMLElement;
    view: WhyView<PlotModel> | null;
  }
  const slots: Slot[] = [
    { v: 'derivative', make: (m) => m.createDerivativePlot(1), parent: under, view: null },
    { v: 'second-derivative', make: (m) => m.createDerivativePlot(2), parent: under, view: null },
    { v: 'continuity', make: (m) => m.createContinuityGallery(), parent: panel, view: null },
    { v: 'slope', make: (m) => m.createSlopeView(uid, chooseSlope), parent: panel, view: null },
    { v: 'casteljau', make: (m) => m.createCasteljauView(mainPlot), parent: panel, view: null },
    { v: 'arm', make: (m) => m.createArmView(), parent: panel, view: null },
    { v: 'matrix', make: (m) => m.createMatrixView(), parent: panel, view: null },
    { v: 'compare', make: (m) => m.createCompareView(mainPlot, arrange), parent: panel, view: null },
  ];
  under.hidden = true;
  panel.hidden = true;

  let makers: WhyMakers | null = null;
  let loading = false;
  let latest: PlotModel | null = null;
  const failed = el('p', 'sl-why-failed');
  failed.setAttribute('role', 'alert');

  function load(): void {
    if (loading || !loadViews) return;
    loading = true;
    for (const box of [under, panel]) box.setAttribute('aria-busy', 'true');
    loadViews()
      .then((m) => {
        makers = m;
        failed.remove();
        if (latest) each(latest, true);
      })
      .catch((e: unknown) => {
        loading = false;
        failed.textContent = `The views could not be loaded (${loadFailure(e)}); turn one off and on to try again.`;
        panel.hidden = false;
        panel.prepend(failed);
      })
      .finally(() => {
        for (const box of [under, panel]) box.removeAttribute('aria-busy');
      });
  }

  function viewOf(slot: Slot, m: WhyMakers): WhyView<PlotModel> {
    if (slot.view) return slot.view;
    const view = slot.make(m);
    view.root.hidden = true;
    // In the order of `slots`, whichever were made first.
    const after = slots.slice(slots.indexOf(slot) + 1).find((s) => s.view && s.parent === slot.parent);
    slot.parent.insertBefore(view.root, after?.view?.root ?? null);
    return (slot.view = view);
  }

  // The views that draw over the main plot: each clears its overlay when turned off, once, not on every t change.
  const overlays = new Map<View | 'compare', boolean>([['casteljau', false], ['compare', false]]);
  function each(model: PlotModel, full: boolean): void {
    latest = model;
    const on = (v: View | 'compare') => (v === 'compare' ? (model.state.compare ?? []).length > 0 : model.state.views.includes(v));
    // Containers first, so a view shown now measures its real width.
    under.hidden = !slots.some((s) => s.parent === under && on(s.v));
    panel.hidden = !slots.some((s) => s.parent === panel && on(s.v)) && !failed.isConnected;
    if (!makers) {
      if (loadViews && slots.some((s) => on(s.v))) load();
      return;
    }
    for (const slot of slots) {
      if (!on(slot.v) && !slot.view) continue;
      const view = viewOf(slot, makers);
      const shown = !view.root.hidden;
      view.root.hidden = !on(slot.v);
      if (on(slot.v) && (full || !shown)) view.render(model);
      else if (on(slot.v)) view.renderLookup(model);
    }
    for (const [v, drawn] of overlays) {
      if (!on(v) && drawn) slots.find((s) => s.v === v)?.view?.renderLookup(model);
      overlays.set(v, on(v));
    }
  }

  return { under, panel, render: (m) => each(m, true), renderLookup: (m) => each(m, false) };
}
