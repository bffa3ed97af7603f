import { describe, expect, it, vi } from 'vitest';
import { DEFAULT_STATE } from '../../src/model/state';
import { createController, type Drawing } from '../../src/view/controller';
import type { PlotModel } from '../../src/view/model';
import type { Redraw } from '../../src/view/redraw';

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

describe('a drag whose first move waits for the schemes', () => {
  it('its moves and its end apply in order once they load: one undo entry, the narration worded after, and the scales free again', async () => {
    vi.resetModules();
    let loaded = false;
    vi.doMock('../../src/spline/parts', async (actual) => ({ ...(await actual<typeof import('../../src/spline/parts')>()), schemesLoaded: () => loaded }));
    try {
      // A fresh module graph: the math and the handles' intents registered in it, as the setup files do.
      await import('../../src/spline/index.ts');
      await import('../../src/model/key-intents');
      const { createController } = await import('../../src/view/controller');
      const { parseState } = await import('../../src/model/parse');
      const start = parseState((name) => ({ keys: '0:0,2:2,5:-4', interpolation: 'catmull-rom', t: '3' } as Record<string, string>)[name] ?? null).state;
      const drawn: { redraw: Redraw; key1: unknown }[] = [];
      let finish = () => undefined as void;
      const busy: boolean[] = [];
      const win = { requestAnimationFrame: () => 0, cancelAnimationFrame: () => undefined, setTimeout: () => 0, clearTimeout: () => undefined } as unknown as Window;
      const controller = createController(
        start,
        { draw: (m, redraw) => drawn.push({ redraw, key1: m.state.keys.kind === 'explicit' ? m.state.keys.keys[1] : null }), drawSelection: () => undefined },
        {
          win,
          size: () => ({ width: 640, height: 400, scale: 1 }),
          loadSchemes: () => new Promise<void>((done) => (finish = () => ((loaded = true), done()))),
          schemesLoading: (loading) => busy.push(loading),
        },
      );
      controller.redraw();
      const said: string[] = [];
      controller.gesture(true);
      for (const p of [2.5, 3.5]) controller.emit({ kind: 'drag-handle', index: 1, side: 'out', t: 3, p, weighted: false, mode: 'aligned' });
      controller.gesture(false);
      controller.settled(() => said.push(JSON.stringify(controller.state.keys.kind === 'explicit' && controller.state.keys.keys[1])));
      // Nothing has applied while the schemes load; the figure is busy.
      expect(drawn).toHaveLength(1);
      expect(said).toEqual([]);
      expect(busy).toEqual([true]);
      finish();
      await new Promise((r) => setTimeout(r, 0));
      expect(busy).toEqual([true, false]);
      // The last move: b1 at (3, 3.5), slope (3.5 − 2)/1 = 1.5 on both sides, worded after it applied.
      const dragged = { t: 2, p: 2, handles: 'aligned', out: { slope: 1.5 }, in: { slope: 1.5 } };
      expect(said.map((s) => JSON.parse(s) as unknown)).toEqual([dragged]);
      // Two moves drawn with the scales held, then the end's full redraw.
      expect(drawn.map((d) => d.key1)).toEqual([{ t: 2, p: 2 }, { t: 2, p: 2, handles: 'aligned', out: { slope: 0.5 }, in: { slope: 0.5 } }, dragged, dragged]);
      expect(drawn[3]!.redraw.kind).toBe('all');
      controller.undo();
      expect(controller.state.keys.kind === 'explicit' && controller.state.keys.keys[1]).toEqual({ t: 2, p: 2 });
    } finally {
      vi.doUnmock('../../src/spline/parts');
      vi.resetModules();
    }
  });
});
