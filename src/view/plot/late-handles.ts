import type { drag as d3Drag } from 'd3-drag';
import type { Selection } from 'd3-selection';
import { latePart, useAfterPaint } from '../kit/part';
import type { PlotModel } from '../model';
import type { HandleControls, HandleHandlers } from './handle-drag';
import { handlesShown } from './handles-shown';

type Handles = typeof import('./handle-drag');

const handles = latePart<Handles>('b1/b2 controls', 'provideHandleControls');

/** Where the b1/b2 controls' code comes from (see provideLateRows): a chunk (the demo) or the module, bundled (the element). */
export const provideHandleControls = (from: Handles | (() => Promise<Handles>)) => handles.provide(from);

export interface LateHandleHandlers extends HandleHandlers {
  /** Why the controls are not there (their code could not be loaded); none once they are. */
  problems(messages: readonly string[]): void;
}

/**
 * The b1/b2 controls (handle-drag.ts), out of the first load: a figure shows them only for
 * Catmull-Rom from step 3 on. The first state that shows them loads their code, and they are built
 * a task after the paint, their layer aria-busy until then (the README's signals). A square that
 * is not there yet takes no press or key, so none is lost; a failed load says so in the figure's
 * alert, and the next change that shows them tries again.
 */
export function createLateHandleControls(
  layer: Selection<SVGGElement, unknown, null, undefined>,
  container: () => SVGSVGElement,
  handlers: LateHandleHandlers,
  drag: typeof d3Drag,
): HandleControls {
  const node = layer.node()!;
  let real: HandleControls | null = null;
  let latest: PlotModel | null = null;
  let waiting = false;
  let failed = false;
  const forgetFailure = () => {
    if (failed) handlers.problems([]);
    failed = false;
  };

  function build(m: Handles): void {
    waiting = false;
    forgetFailure();
    real = m.createHandleControls(layer, container, handlers, drag);
    if (latest) real.render(latest);
  }

  function later(): void {
    if (waiting) return;
    waiting = true;
    useAfterPaint(handles, node, build, (why) => {
      waiting = false;
      failed = true;
      handlers.problems([`The b₁ and b₂ handles could not be loaded (${why}); the next change tries again.`]);
    });
  }

  return {
    render(model) {
      if (real) return real.render(model);
      latest = model;
      // A state without them needs no word about controls that did not come.
      if (!handlesShown(model)) return forgetFailure();
      if (handles.module) build(handles.module);
      else later();
    },
  };
}
