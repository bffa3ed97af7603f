import type { View } from '../../app/state';
import type { PlotModel } from '../model';
import { createArmView } from './arm';
import { createCasteljauView } from './casteljau';
import { html, type WhyView } from './common';
import { createContinuityGallery } from './continuity';
import { createDerivativePlot } from './derivative';
import { createSlopeView } from './slope';

export interface WhyViews {
  /** Goes right under the main plot: the derivative plots share its x scale and margins. */
  readonly under: HTMLElement;
  /** The other views, full width below the plot and the steps. */
  readonly panel: HTMLElement;
  render(model: PlotModel): void;
  renderTrace(model: PlotModel): void;
}

/** The "why" views of the lecture's second half (notes §1, §5–7); each shown when its name is in state.views. */
export function createWhyViews(uid: string, mainPlot: SVGSVGElement): WhyViews {
  const under = html('div', 'sl-why-under');
  const panel = html('div', 'sl-why-panel');
  const views: [View, WhyView<PlotModel>, HTMLElement][] = [];
  const add = (v: View, view: WhyView<PlotModel>, parent: HTMLElement) => {
    view.root.hidden = true;
    parent.append(view.root);
    views.push([v, view, parent]);
  };
  add('derivative', createDerivativePlot(1), under);
  add('second-derivative', createDerivativePlot(2), under);
  add('continuity', createContinuityGallery(), panel);
  add('slope', createSlopeView(uid), panel);
  const casteljau = createCasteljauView(mainPlot);
  add('casteljau', casteljau, panel);
  add('arm', createArmView(), panel);
  let overlayDrawn = false;

  function each(model: PlotModel, full: boolean): void {
    // Containers first, so a view shown now measures its real width.
    under.hidden = !views.some(([v, , p]) => p === under && model.state.views.includes(v));
    panel.hidden = !views.some(([v, , p]) => p === panel && model.state.views.includes(v));
    for (const [v, view] of views) {
      const on = model.state.views.includes(v);
      const shown = !view.root.hidden;
      view.root.hidden = !on;
      if (on && (full || !shown)) view.render(model);
      else if (on) view.renderTrace(model);
    }
    // The overlay on the main plot clears itself when its view is turned off: once, not on every t change.
    const overlay = model.state.views.includes('casteljau');
    if (!overlay && overlayDrawn) casteljau.renderTrace(model);
    overlayDrawn = overlay;
  }

  return { under, panel, render: (m) => each(m, true), renderTrace: (m) => each(m, false) };
}
