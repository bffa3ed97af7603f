import type { View } from '../../model/state';
import type { Emit } from '../action';
import type { PlotModel } from '../model';
import type { WhyView } from './common';
import { createArmView } from './arm';
import { createCasteljauView } from './casteljau';
import { createCompareView } from './compare';
import { createContinuityGallery } from './continuity';
import { createDerivativePlot } from './derivative';
import { createMatrixView } from './matrix';
import { createSlopeView } from './slope';
import { UNDER_PLOT } from './index';

/** What the frame asks of the page around it (index.ts): the two places, and what the views emit. */
export interface FrameParts {
  readonly uid: string;
  readonly mainPlot: SVGSVGElement;
  readonly emit: Emit;
  readonly under: HTMLElement;
  readonly panel: HTMLElement;
  readonly arrange?: (model: PlotModel) => void;
}

/**
 * The views' frame, loaded with them (views.ts) the first time one is on: each view is made the
 * first time it is turned on (a first render should not pay for six hidden figures), shown while
 * its name is in state.views (compare: while compare= names schemes), hidden, not destroyed, when off.
 */
export function createWhyFrame({ uid, mainPlot, emit, under, panel, arrange }: FrameParts): { render(model: PlotModel, full: boolean): void } {
  const chooseSlope = (key: number, line: number) => emit({ kind: 'slope', key, line });
  interface Slot {
    /** A view of state.views, or 'compare', shown while compare= names schemes. */
    v: View | 'compare';
    make: () => WhyView<PlotModel>;
    view: WhyView<PlotModel> | null;
  }
  const slots: Slot[] = [
    { v: 'derivative', make: () => createDerivativePlot(1), view: null },
    { v: 'second-derivative', make: () => createDerivativePlot(2), view: null },
    { v: 'continuity', make: () => createContinuityGallery(), view: null },
    { v: 'slope', make: () => createSlopeView(uid, chooseSlope), view: null },
    { v: 'casteljau', make: () => createCasteljauView(mainPlot), view: null },
    { v: 'arm', make: () => createArmView(), view: null },
    { v: 'matrix', make: () => createMatrixView(), view: null },
    { v: 'compare', make: () => createCompareView(mainPlot, arrange), view: null },
  ];
  const parentOf = (slot: Slot) => (slot.v !== 'compare' && UNDER_PLOT.includes(slot.v) ? under : panel);

  function viewOf(slot: Slot): WhyView<PlotModel> {
    if (slot.view) return slot.view;
    const view = slot.make();
    view.root.hidden = true;
    // In the order of `slots`, whichever were made first.
    const after = slots.slice(slots.indexOf(slot) + 1).find((s) => s.view && parentOf(s) === parentOf(slot));
    parentOf(slot).insertBefore(view.root, after?.view?.root ?? null);
    return (slot.view = view);
  }

  // The views that draw over the main plot: each clears its overlay when turned off, once, not on every t change.
  const overlays = new Map<View | 'compare', boolean>([['casteljau', false], ['compare', false]]);
  function render(model: PlotModel, full: boolean): void {
    const on = (v: View | 'compare') => (v === 'compare' ? (model.state.compare ?? []).length > 0 : model.state.views.includes(v));
    // Containers first, so a view shown now measures its real width.
    under.hidden = !slots.some((s) => parentOf(s) === under && on(s.v));
    panel.hidden = !slots.some((s) => parentOf(s) === panel && on(s.v));
    for (const slot of slots) {
      if (!on(slot.v) && !slot.view) continue;
      const view = viewOf(slot);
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
  return { render };
}
