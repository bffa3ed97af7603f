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

describe('a handle drag is one undo entry', () => {
  it('three drag moves of key 1’s b1 (Catmull-Rom), then one Undo, give the auto key back', async () => {
    const { parseState } = await import('../../src/model/parse');
    const start = parseState((name) => ({ keys: '0:0,2:2,5:-4', interpolation: 'catmull-rom', t: '3' } as Record<string, string>)[name] ?? null).state;
    const drawn: PlotModel[] = [];
    const win = { requestAnimationFrame: () => 0, cancelAnimationFrame: () => undefined, setTimeout: () => 0, clearTimeout: () => undefined } as unknown as Window;
    const controller = createController(start, { draw: (m) => drawn.push(m), drawSelection: () => undefined }, { win, size: () => ({ width: 640, height: 400, scale: 1 }) });
    controller.redraw();
    controller.gesture(true);
    for (const p of [2.5, 3, 3.5]) controller.emit({ kind: 'drag-handle', index: 1, side: 'out', t: 3, p, weighted: false, mode: 'aligned' });
    controller.gesture(false);
    // The last move: b1 at (3, 3.5), slope (3.5 − 2)/1 = 1.5 on both sides.
    expect(controller.state.keys.kind === 'explicit' && controller.state.keys.keys[1]).toEqual({ t: 2, p: 2, handles: 'aligned', out: { slope: 1.5 }, in: { slope: 1.5 } });
    controller.undo();
    expect(controller.state.keys.kind === 'explicit' && controller.state.keys.keys[1]).toEqual({ t: 2, p: 2 });
  });
});
