import { el } from './kit/dom';
import { createAlert, createNarration } from './announce';
import { History } from '../model/history';
import {
  addKey, moveKey, nextStep, prevStep, removeKey, setExtrapolation, setInterpolation, setSlope, setStep, setT, setTangents,
  sameSplineInput, snap, statesEqual, toggleView, type AppState,
} from '../model/state';
import type { Spline } from '../spline';
import { createInteraction } from './interact';
import { figureKeydown, keyNudge } from './keyboard';
import { createKeymapView } from './keymap';
import { createLayout } from './layout';
import { buildScene, type Scene } from '../model/scene';
import type { PlotModel } from './model';
import { createPlayer } from './play';
import { fitsFrame, makeFrame, type Frame } from './plot/frame';
import { createPlot } from './plot/plot';
import { createStepsPanel } from './steps/panel';
import { createKeyTable } from './table';
import { createTimeControl } from './time-control';
import { createToolbar } from './toolbar';
import { createWhyViews } from './why';
import { createViewsMenu } from './why/views-menu';

export type Panel = 'steps' | 'table' | 'toolbar' | 'views';

export interface FigureOptions {
  panels: readonly Panel[];
  editable: boolean;
  height?: number;
  onChange?: (state: AppState) => void;
  /**
   * Build the figure but draw it only at resize(): a page mounting several figures measures
   * them all (measure()) and then draws them all, one layout instead of one per figure.
   */
  deferDraw?: boolean;
}

export interface Figure {
  readonly root: HTMLElement;
  /** The main plot, for export. */
  readonly plot: SVGSVGElement;
  getState(): AppState;
  setState(state: AppState): void;
  showErrors(errors: readonly { param: string; message: string }[]): void;
  /** Redraw at the current size (after a layout change, or the first draw of a deferred figure). */
  resize(): void;
  /** Read the plot's size now (a layout read, no writes), for the next resize() to draw at. */
  measure(): void;
  destroy(): void;
  undo(): void;
  redo(): void;
  /** Let a host page route a keydown that happened outside the figure (e.g. on body). */
  handleKey(event: KeyboardEvent): boolean;
}

let figures = 0;

/** The keys and t lie inside the frame's time range (it may be wider than a fresh frame's). */
function insideFrame(frame: Frame, spline: Spline, t: number): boolean {
  const [lo, hi] = frame.x.domain() as [number, number];
  return lo <= Math.min(spline.start, t) && Math.max(spline.end, t) <= hi;
}

/** Same size and scales: what was drawn in one is where it would be drawn in the other. */
function sameFrame(a: Frame, b: Frame): boolean {
  const same = (u: number[], v: number[]) => u.length === v.length && u.every((x, i) => x === v[i]);
  return a.width === b.width && a.height === b.height && same(a.x.domain(), b.x.domain()) && same(a.y.domain(), b.y.domain());
}

/** Mount the lecture figure (plot, step panel, key table, controls) into container. */
export function mountFigure(container: HTMLElement, initial: AppState, options: FigureOptions): Figure {
  const uid = `sl-fig${++figures}`;
  const has = (p: Panel) => options.panels.includes(p);
  const win = container.ownerDocument.defaultView ?? window;
  const root = el('div', 'sl-figure');
  const alert = createAlert();
  const narration = createNarration(win);
  const main = el('div', 'sl-main');
  const plotCol = el('div', 'sl-plot-col');
  const plotWrap = el('div', 'sl-plot-wrap');
  plotCol.append(plotWrap);
  main.append(plotCol);

  let state = initial;
  let history = new History<AppState>(initial, { equals: statesEqual });
  let scene: Scene = buildScene(initial);
  let spline: Spline = scene.spline;
  let selected: number | null = null;
  let frame: Frame | null = null;
  let gesture: 'off' | 'waiting' | 'recording' = 'off';
  let keyDrag = false;

  /** A user-made change: recorded for undo (one entry per pointer gesture) and reported. */
  function change(next: AppState): void {
    if (statesEqual(next, state)) return;
    if (gesture === 'recording') history.replace(next);
    else if (!statesEqual(next, history.current)) {
      history.push(next);
      if (gesture === 'waiting') gesture = 'recording';
    }
    show(next);
    options.onChange?.(state);
  }

  const plot = createPlot(plotWrap, uid);
  // The why views (issue 5): derivatives right under the plot, the rest below the steps.
  const why = createWhyViews(uid, plot.svg, (key, line) => change(setSlope(state, key, line)));
  plotCol.append(why.under);
  const interaction = createInteraction(
    plotWrap,
    {
      gesture(active) {
        gesture = active ? 'waiting' : 'off';
        if (!active && keyDrag) {
          keyDrag = false;
          show(state, true);
        }
      },
      setT: (t, free) => change(setT(state, free ? Number(t.toPrecision(6)) : snap(t, 0.1))),
      moveKey(i, t, p, free) {
        keyDrag = true;
        const f = (v: number) => (free ? Number(v.toPrecision(6)) : snap(v, 0.1));
        change(moveKey(state, i, f(t), f(p)));
      },
      select(i) {
        if (selected !== i) reselect(i);
      },
      keyKeydown(i, e) {
        const nudge = keyNudge(e);
        const key = spline.keys[i];
        if (nudge && key) {
          change(moveKey(state, i, snap(key.t + nudge[0], 0.1), snap(key.p + nudge[1], 0.1)));
        } else if ((e.key === 'Delete' || e.key === 'Backspace') && spline.keys.length > 1) {
          selected = null;
          change(removeKey(state, i));
        } else if (e.key === 'Escape') {
          (e.target as SVGElement | null)?.blur();
          deselect();
        } else return;
        e.preventDefault();
        e.stopPropagation();
      },
    },
    options.editable,
  );

  const player = createPlayer(win, (t) => show(setT(state, t)), () => {
    // Start and stop count as changes (the URL follows); the frames in between do not.
    history.push(state);
    show(state);
    options.onChange?.(state);
  });
  const steps = has('steps')
    ? createStepsPanel(uid, { step: (d) => change(d > 0 ? nextStep(state) : prevStep(state)), goto: (s) => change(setStep(state, s)) })
    : null;
  const time = createTimeControl(uid, { setT: (t) => change(setT(state, t)), play: () => togglePlay() });
  plotCol.append(time.root);
  if (steps) main.append(steps.root);
  const toolbar = has('toolbar')
    ? createToolbar(uid, {
        interpolation: (v) => change(setInterpolation(state, v)),
        extrapolation: (v) => change(setExtrapolation(state, v)),
        tangents: (v) => change(setTangents(state, v)),
        undo: () => undo(),
        redo: () => redo(),
        help: () => keymap.toggle(),
      })
    : null;
  const table = has('table')
    ? createKeyTable(uid, options.editable, {
        change: (s) => change(s),
        add: () => change(addKey(state)),
        remove: (i) => change(removeKey(state, i)),
        invalid: (messages) => alert.show('table', messages),
      })
    : null;
  const viewsMenu = has('views') ? createViewsMenu((v) => change(toggleView(state, v))) : null;
  const keymap = createKeymapView(uid);
  root.append(alert.root);
  if (toolbar) root.append(toolbar.root);
  if (viewsMenu) root.append(viewsMenu.root);
  root.append(main, why.panel);
  if (table) root.append(table.root);
  root.append(keymap.root, narration.root);
  // The layout answers to the figure's own width (a text column, a phone, a hall screen).
  const frameElement = document.createElement('div');
  frameElement.className = 'sl-figure-frame';
  frameElement.append(root);
  container.append(frameElement);
  const layout = createLayout({
    win, plotCol, plotWrap, steps, height: options.height, toolbar: has('toolbar'),
    drawn: () => frame,
    resized: () => show(state, true),
  });

  function togglePlay(): void {
    if (!player.playing) gesture = 'off';
    player.toggle(spline, state.t);
  }

  function deselect(): void {
    if (keymap.open) keymap.toggle(false);
    if (selected !== null) reselect(null);
  }

  /** Only the keys whose selection changed are redrawn (two nodes, not all n). */
  function reselect(i: number | null): void {
    const was = selected;
    selected = i;
    if (!frame) return show(state, true);
    const model: PlotModel = { ...scene, frame, selected };
    const indices = [was, i].filter((k): k is number => k !== null && k < spline.keys.length);
    plot.renderSelection(model, indices);
    interaction.renderKeys(model, indices);
  }

  /**
   * Redraw for `next`: everything when the frame or the key count changes; when some keys moved
   * in place (a drag, a nudge) and the scales stay, only those keys, their segments' handles,
   * their table rows and the curve path; else (t, step) only the lookup layers. No layout is read here
   * except the plot's size on a full redraw.
   */
  function show(next: AppState, forceFull = false): void {
    const prev = state;
    state = next;
    let full = forceFull || frame === null || prev.views !== next.views;
    scene = buildScene(next, scene);
    spline = scene.spline;
    const moved = full || sameSplineInput(prev, next) ? null : scene.moved;
    if (!sameSplineInput(prev, next) && moved === null) full = true;
    if (full && selected !== null && selected >= spline.keys.length) selected = null;
    // The size only changes with the layout (the ResizeObserver and window resize redraw fully).
    const { width, height } = full || !frame ? layout.size() : frame;
    // While a key is dragged the scales stay put as long as the keys and t are inside them.
    const fits = frame && (keyDrag && !full ? insideFrame(frame, spline, next.t) : fitsFrame(frame, spline, next.t));
    if (!frame || frame.width !== width || frame.height !== height || !fits || (full && !keyDrag)) {
      frame = makeFrame(width, height, spline, next.t);
      full = true;
    } else if (moved && !keyDrag) {
      // A nudge or a typed value: the scales follow the keys, as on a full redraw, unless they come out the same.
      const fresh = makeFrame(width, height, spline, next.t);
      if (!sameFrame(fresh, frame)) {
        frame = fresh;
        full = true;
      }
    }
    const model: PlotModel = { ...scene, frame, selected };
    if (!full && moved) {
      plot.renderKeys(model, moved);
      interaction.renderKeys(model, moved);
      table?.renderRows(next, moved);
      why.render(model);
    } else if (full) {
      plot.render(model);
      interaction.render(model);
      table?.render(next);
      why.render(model);
    } else {
      plot.renderLookup(model);
      interaction.renderLookup(model);
      // The slope view's key or line (a click in it) redraws the views; t and the step only their traces.
      if (prev.slope !== next.slope) why.render(model);
      else why.renderLookup(model);
    }
    root.dataset.currentStep = String(next.step);
    time.render(next.t, spline, player.playing);
    toolbar?.render(next, history.canUndo, history.canRedo);
    viewsMenu?.render(next);
    const spoken = steps?.update(model);
    if (steps && full) layout.scheduleFit();
    if (spoken !== undefined) narration.say(spoken);
  }

  function undo(): void {
    player.stop();
    show(history.undo());
    options.onChange?.(state);
  }
  function redo(): void {
    player.stop();
    show(history.redo());
    options.onChange?.(state);
  }

  function handleKey(e: KeyboardEvent): boolean {
    const used = figureKeydown(e, {
      step: (d) => change(d > 0 ? nextStep(state) : prevStep(state)),
      goto: (s) => change(setStep(state, s)),
      play: togglePlay,
      nudgeT: (d) => change(setT(state, snap(state.t + d, 0.1))),
      undo,
      redo,
      help: () => keymap.toggle(),
      escape: () => {
        const active = (root.getRootNode() as Document | ShadowRoot).activeElement as HTMLElement | null;
        if (selected !== null && active && root.contains(active)) active.blur();
        deselect();
      },
    });
    if (used) e.preventDefault();
    return used;
  }
  root.addEventListener('keydown', (e) => handleKey(e));

  if (!options.deferDraw) show(state, true);

  return {
    root,
    plot: plot.svg,
    getState: () => state,
    setState(next) {
      player.stop();
      // A new starting point (preset, attribute change): no undo entry, a fresh history.
      history = new History<AppState>(next, { equals: statesEqual });
      show(next, true);
    },
    showErrors: (errors) => alert.show('page', errors.map((e) => e.message)),
    resize: () => show(state, true),
    measure: () => layout.measure(),
    destroy() {
      player.stop();
      layout.destroy();
      narration.destroy();
      frameElement.remove();
    },
    undo,
    redo,
    handleKey,
  };
}
