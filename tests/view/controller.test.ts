import { describe, expect, it } from 'vitest';
import { DEFAULT_STATE } from '../../src/model/state';
import { createController, type Drawing } from '../../src/view/controller';
import type { PlotModel } from '../../src/view/model';

/** A controller whose drawings are recorded instead of drawn, in a window that never animates. */
function recorded() {
  const drawn: PlotModel[] = [];
  const drawing: Drawing = { draw: (model) => drawn.push(model), drawSelection: () => undefined };
  const win = { requestAnimationFrame: () => 0, cancelAnimationFrame: () => undefined, setTimeout: () => 0, clearTimeout: () => undefined } as unknown as Window;
  const controller = createController(DEFAULT_STATE, drawing, { win, size: () => ({ width: 640, height: 400, scale: 1 }) });
  return { controller, drawn };
}

describe('the controller builds each scene once', () => {
  it('the first drawing (a forced redraw of the initial state) draws the scene made at creation, not a second build', () => {
    const { controller, drawn } = recorded();
    const made = controller.scene;
    controller.redraw();
    expect(drawn).toHaveLength(1);
    expect(controller.scene).toBe(made);
    // The worked example's lookup, as the lecture computes it: segment 1, u = 1/3, p = 0.
    expect(drawn[0]!.lookup).toBe(made.lookup);
    expect(drawn[0]!.exact?.u.toString()).toBe('1/3');
    expect(drawn[0]!.lookup.p).toBe(0);
  });

  it('a new state still gets its own scene: t = 3 → 4 looks up u = 2/3', () => {
    const { controller, drawn } = recorded();
    controller.redraw();
    controller.emit({ kind: 'set-t', t: 4, place: 'grid' });
    expect(drawn).toHaveLength(2);
    expect(drawn[1]!.exact?.u.toString()).toBe('2/3');
    expect(drawn[1]!.lookup).not.toBe(drawn[0]!.lookup);
  });
});
