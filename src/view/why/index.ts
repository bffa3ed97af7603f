import { el } from '../kit/dom';
import { loadFailure } from '../kit/part';
import type { View } from '../../model/state';
import type { Emit } from '../action';
import type { PlotModel } from '../model';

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

/** Where a view goes: right under the main plot (the derivative plots share its x scale), or the panel below (frame.ts). */
export const UNDER_PLOT: readonly View[] = ['derivative', 'second-derivative'];

/**
 * The "why" views of the lecture's second half (notes §1, §5–7); each shown when its name is in
 * state.views. The slope view emits the key or derivation line it is asked for. Most pages show
 * none: the views and their frame (frame.ts) are asked for the first time one is on; until they are
 * there (the demo loads them as a chunk), their place is busy (aria-busy), then drawn from the latest model.
 */
export function createWhyViews(uid: string, mainPlot: SVGSVGElement, emit: Emit, loadViews?: () => Promise<WhyMakers>, arrange?: (model: PlotModel) => void): WhyViews {
  const under = el('div', 'sl-why-under');
  const panel = el('div', 'sl-why-panel');
  under.hidden = true;
  panel.hidden = true;

  let frame: ReturnType<WhyMakers['createWhyFrame']> | null = null;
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
        frame = m.createWhyFrame({ uid, mainPlot, emit, under, panel, arrange });
        failed.remove();
        if (latest) frame.render(latest, true);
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

  function each(model: PlotModel, full: boolean): void {
    latest = model;
    if (frame) return frame.render(model, full);
    const { views, compare } = model.state;
    // The places of the views that are on, shown (busy) while their code loads; the panel keeps a load's failure.
    under.hidden = !views.some((v) => UNDER_PLOT.includes(v));
    panel.hidden = !views.some((v) => !UNDER_PLOT.includes(v)) && !(compare ?? []).length && !failed.isConnected;
    if (views.length > 0 || (compare ?? []).length > 0) load();
  }

  return { under, panel, render: (m) => each(m, true), renderLookup: (m) => each(m, false) };
}
