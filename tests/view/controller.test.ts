import { describe, expect, it, vi } from 'vitest';
import { DEFAULT_STATE } from '../../src/model/state';
import { createController, type Drawing } from '../../src/view/controller';
import type { PlotModel } from '../../src/view/model';
import type { Redraw } from '../../src/view/redraw';

/** A window that never animates. */
const win = { requestAnimationFrame: () => 0, cancelAnimationFrame: () => undefined, setTimeout: () => 0, clearTimeout: () => undefined } as unknown as Window;

/** A controller whose drawings are recorded instead of drawn, in that window. */
function recorded() {
  const drawn: PlotModel[] = [];
  const drawing: Drawing = { draw: (model) => drawn.push(model), drawSelection: () => undefined };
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
      (await import('../../src/view/late-edits')).provideEdits(await import('../../src/model/intent'));
      const { createController } = await import('../../src/view/controller');
      const { parseState } = await import('../../src/model/parse');
      const start = parseState((name) => ({ keys: '0:0,2:2,5:-4', interpolation: 'catmull-rom', t: '3' } as Record<string, string>)[name] ?? null).state;
      const drawn: { redraw: Redraw; key1: unknown }[] = [];
      let finish = () => undefined as void;
      const busy: boolean[] = [];
          const controller = createController(
        start,
        { draw: (m, redraw) => drawn.push({ redraw, key1: m.state.keys.kind === 'explicit' ? m.state.keys.keys[1] : null }), drawSelection: () => undefined },
        {
          win,
          size: () => ({ width: 640, height: 400, scale: 1 }),
          loadSchemes: () => new Promise<void>((done) => (finish = () => ((loaded = true), done()))),
          codeLoading: (loading) => busy.push(loading),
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

describe('changes made before the edits have loaded', () => {
  it('wait for them, busy, and apply in order once they are in: Next, then t = 4, give step 2 at u = 2/3', async () => {
    vi.resetModules();
    try {
      const { provideEdits } = await import('../../src/view/late-edits');
      const intent = await import('../../src/model/intent');
      let arrive = () => undefined as void;
      provideEdits(() => new Promise<typeof intent>((done) => (arrive = () => done(intent))));
      const { createController } = await import('../../src/view/controller');
      const { DEFAULT_STATE: start } = await import('../../src/model/state');
      const drawn: PlotModel[] = [];
      const busy: boolean[] = [];
          const controller = createController(start, { draw: (m) => drawn.push(m), drawSelection: () => undefined }, {
        win,
        size: () => ({ width: 640, height: 400, scale: 1 }),
        codeLoading: (loading) => busy.push(loading),
      });
      controller.redraw();
      expect(controller.emit({ kind: 'step', by: 1 })).toBeNull();
      controller.emit({ kind: 'set-t', t: 4, place: 'grid' });
      // Nothing applied yet: the worked example's step 1 at t = 3, one drawing, the figure busy.
      expect(drawn).toHaveLength(1);
      expect([controller.state.step, controller.state.t]).toEqual([1, 3]);
      expect(busy).toEqual([true]);
      arrive();
      await new Promise((r) => setTimeout(r, 0));
      expect(busy).toEqual([true, false]);
      // Keys <2,2>, <5,−4> at t = 4: u = (4 − 2)/(5 − 2) = 2/3, p = 2 + (2/3)(−6) = −2.
      expect([controller.state.step, controller.state.t]).toEqual([2, 4]);
      expect(drawn.at(-1)!.exact?.u.toString()).toBe('2/3');
      expect(drawn.at(-1)!.exact?.p.toString()).toBe('-2');
      // The step is reading, not editing: only the t change is an undo entry.
      controller.undo();
      expect([controller.state.step, controller.state.t]).toEqual([2, 3]);
    } finally {
      vi.resetModules();
    }
  });

  it('a failed load keeps the state and says why; the next change tries again', async () => {
    vi.resetModules();
    try {
      const { provideEdits } = await import('../../src/view/late-edits');
      const intent = await import('../../src/model/intent');
      let tries = 0;
      provideEdits(() => (++tries === 1 ? Promise.reject(new Error('offline')) : Promise.resolve(intent)));
      const { createController } = await import('../../src/view/controller');
      const { DEFAULT_STATE: start } = await import('../../src/model/state');
      const loading: [boolean, string | undefined][] = [];
          const controller = createController(start, { draw: () => undefined, drawSelection: () => undefined }, {
        win,
        size: () => ({ width: 640, height: 400, scale: 1 }),
        codeLoading: (busy, failure) => loading.push([busy, failure]),
      });
      controller.redraw();
      controller.emit({ kind: 'set-t', t: 4, place: 'grid' });
      await new Promise((r) => setTimeout(r, 0));
      expect(loading).toEqual([[true, undefined], [false, 'offline']]);
      expect(controller.state.t).toBe(3);
      controller.emit({ kind: 'set-t', t: 4.5, place: 'grid' });
      await new Promise((r) => setTimeout(r, 0));
      expect(tries).toBe(2);
      expect(controller.state.t).toBe(4.5);
    } finally {
      vi.resetModules();
    }
  });
});
