import { History } from '../app/history';
import {
  addKey, moveKey, nextStep, prevStep, removeKey, setExtrapolation, setInterpolation, setStep, setT, setTangents,
  snap, splineOf, statesEqual, type AppState,
} from '../app/state';
import type { Spline } from '../spline';
import { createInteraction } from './interact';
import { figureKeydown, keyNudge } from './keyboard';
import { createKeymapView } from './keymap';
import { traceOf, type PlotModel } from './model';
import { createPlayer } from './play';
import { fitsFrame, makeFrame, type Frame } from './plot/frame';
import { createPlot } from './plot/plot';
import { createStepsPanel } from './steps/panel';
import { createKeyTable } from './table';
import { createTimeControl } from './time-control';
import { createToolbar } from './toolbar';

export type Panel = 'steps' | 'table' | 'toolbar';

export interface FigureOptions {
  panels: readonly Panel[];
  editable: boolean;
  height?: number;
  onChange?: (state: AppState) => void;
}

export interface Figure {
  readonly root: HTMLElement;
  /** The main plot, for export. */
  readonly plot: SVGSVGElement;
  getState(): AppState;
  setState(state: AppState): void;
  showErrors(errors: readonly { param: string; message: string }[]): void;
  resize(): void;
  destroy(): void;
  undo(): void;
  redo(): void;
  /** Let a host page route a keydown that happened outside the figure (e.g. on body). */
  handleKey(event: KeyboardEvent): boolean;
}

let figures = 0;

const sameSpline = (a: AppState, b: AppState) =>
  a.keys === b.keys && a.interpolation === b.interpolation && a.extrapolation === b.extrapolation && a.tangents === b.tangents;

function el<K extends keyof HTMLElementTagNameMap>(tag: K, cls: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  e.className = cls;
  return e;
}

/** Mount the lecture figure (plot, step panel, key table, controls) into container. */
export function mountFigure(container: HTMLElement, initial: AppState, options: FigureOptions): Figure {
  const uid = `sl-fig${++figures}`;
  const has = (p: Panel) => options.panels.includes(p);
  const win = container.ownerDocument.defaultView ?? window;
  const root = el('div', 'sl-figure');
  const alert = el('div', 'sl-alert');
  alert.setAttribute('role', 'alert');
  const live = el('div', 'sl-visually-hidden sl-live');
  live.setAttribute('aria-live', 'polite');
  const main = el('div', 'sl-main');
  const plotCol = el('div', 'sl-plot-col');
  const plotWrap = el('div', 'sl-plot-wrap');
  plotCol.append(plotWrap);
  main.append(plotCol);

  let state = initial;
  let history = new History<AppState>(initial, { equals: statesEqual });
  let spline: Spline = splineOf(initial);
  let selected: number | null = null;
  let frame: Frame | null = null;
  let gesture: 'off' | 'waiting' | 'recording' = 'off';
  let keyDrag = false;
  let externalErrors: string[] = [];
  let tableErrors: string[] = [];
  let liveTimer = 0;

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
        if (selected !== i) {
          selected = i;
          show(state, true);
        }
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
          (e.currentTarget as SVGElement | null)?.blur();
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
        invalid(messages) {
          tableErrors = messages;
          renderAlert();
        },
      })
    : null;
  const keymap = createKeymapView(uid);
  root.append(alert);
  if (toolbar) root.append(toolbar.root);
  root.append(main);
  if (table) root.append(table.root);
  root.append(keymap.root, live);
  container.append(root);

  function togglePlay(): void {
    if (!player.playing) gesture = 'off';
    player.toggle(spline, state.t);
  }

  function deselect(): void {
    if (keymap.open) keymap.toggle(false);
    if (selected !== null) {
      selected = null;
      show(state, true);
    }
  }

  function renderAlert(): void {
    const all = [...externalErrors, ...tableErrors];
    alert.replaceChildren(
      ...all.map((m) => {
        const p = document.createElement('p');
        p.textContent = m;
        return p;
      }),
    );
  }

  function size(): { width: number; height: number } {
    const width = Math.max(240, Math.floor(plotWrap.clientWidth || 640));
    const fit = Math.max(240, win.innerHeight - (has('toolbar') ? 300 : 170));
    const height = options.height ?? Math.round(width < 560 ? Math.min(width * 0.9, 420) : Math.min(width * 0.62, 520, fit));
    return { width, height };
  }

  /** Redraw for `next`: everything when the spline or the frame changes, else only the trace. */
  function show(next: AppState, forceFull = false): void {
    const prev = state;
    state = next;
    let full = forceFull || frame === null || prev.views !== next.views;
    if (!sameSpline(prev, next)) {
      try {
        spline = splineOf(next);
      } catch {
        // keep the last good spline drawn
      }
      full = true;
    }
    if (full && selected !== null && selected >= spline.keys.length) selected = null;
    const { width, height } = size();
    if (!frame || frame.width !== width || frame.height !== height || !fitsFrame(frame, spline, next.t) || (full && !keyDrag)) {
      frame = makeFrame(width, height, spline, next.t);
      full = true;
    }
    const model: PlotModel = { state: next, spline, ...traceOf(spline, next.t), frame, selected };
    if (full) {
      plot.render(model);
      interaction.render(model);
      table?.render(next);
    } else {
      plot.renderTrace(model);
      interaction.renderTrace(model);
    }
    root.dataset.currentStep = String(next.step);
    time.render(next.t, spline, player.playing);
    toolbar?.render(next, history.canUndo, history.canRedo);
    const spoken = steps?.update(model);
    if (steps && full) fitSteps();
    if (spoken !== undefined) {
      win.clearTimeout(liveTimer);
      liveTimer = win.setTimeout(() => (live.textContent = spoken), 350);
    }
  }

  /** Beside the plot the cards get the plot column's height or the rest of the window, whichever is more. */
  function fitSteps(): void {
    if (!steps) return;
    const beside = steps.root.offsetLeft > plotCol.offsetLeft + 10;
    if (!beside) return steps.fit(null);
    const list = steps.root.querySelector<HTMLElement>('.sl-cards');
    if (!list) return;
    const head = list.offsetTop - steps.root.offsetTop;
    const top = list.getBoundingClientRect().top + win.scrollY;
    steps.fit(Math.max(plotCol.offsetHeight - head, win.innerHeight - top - 12, 240));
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

  const observer = new ResizeObserver(() => {
    if (frame && Math.floor(plotWrap.clientWidth) !== frame.width) show(state, true);
  });
  observer.observe(plotWrap);
  show(state, true);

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
    showErrors(errors) {
      externalErrors = errors.map((e) => e.message);
      renderAlert();
    },
    resize: () => show(state, true),
    destroy() {
      player.stop();
      observer.disconnect();
      win.clearTimeout(liveTimer);
      root.remove();
    },
    undo,
    redo,
    handleKey,
  };
}
