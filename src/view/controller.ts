import { History } from '../model/history';
import type { Intent } from '../model/intent';
import { buildScene, type Scene } from '../model/scene';
import { requireStateSchemes } from '../model/schemes';
import { SchemesNotLoaded } from '../spline/parts';
import { setStep, setT, snap, statesEqual, type AppState } from '../model/state';
import type { PlotMistake, PlotModel } from './model';
import { pauseGrid, type Player } from './play';
import { loadFailure } from './kit/part';
import { applyIntent, EditsNotLoaded, loadEdits } from './late-edits';
import { InteractionNotLoaded, loadedInteraction, loadInteraction } from './late-interact';
import type { Frame } from './plot/frame';
import { planRedraw, type Redraw, type Size } from './redraw';

/** What the toolbar and the t control show besides the state. */
export interface Status {
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  readonly playing: boolean;
}

/** How the controller's decisions reach the components. */
export interface Drawing {
  draw(model: PlotModel, redraw: Redraw, status: Status): void;
  /** Only the keys at `indices` were selected or let go (two nodes, not all n). */
  drawSelection(model: PlotModel, indices: readonly number[]): void;
}

export interface ControllerOptions {
  readonly win: Window;
  /** The plot's size, read only for a full redraw. */
  readonly size: () => Size;
  /** A change the user made (or play started or stopped): the URL or the element's attributes follow. */
  readonly onChange?: (state: AppState) => void;
  /** Exercise mode from the first drawing on: how many steps are answered (see PlotModel.answered). */
  readonly answered?: number;
  /** Loads the math's schemes (view/schemes.ts) when a change needs them; the change applies once they are in. */
  readonly loadSchemes?: () => Promise<void>;
  /** A change's code (the edits, the math's schemes) is loading (true), in (false), or could not be loaded (the reason): the figure is aria-busy meanwhile and says why. */
  readonly codeLoading?: (loading: boolean, failure?: string) => void;
}

export interface Controller {
  readonly state: AppState;
  readonly scene: Scene;
  /** The frame last drawn in; null before the first drawing. */
  readonly frame: Frame | null;
  readonly selected: number | null;
  /** Apply a user's intent; returns what is wrong with it when it was refused. */
  emit(intent: Intent): string | null;
  /** A pointer gesture starts or ends: everything in between is one undo entry. */
  gesture(active: boolean): void;
  /** run() once every change asked for so far has applied: at once, or after the schemes a change waits for. */
  settled(run: () => void): void;
  select(index: number | null): void;
  togglePlay(): void;
  undo(): void;
  redo(): void;
  /** A new starting point (an attribute change, the first state): no undo entry, a fresh history, all redrawn. */
  reset(state: AppState): void;
  /** A whole state the user chose (a preset): one undo entry, so Undo brings their own keys back. */
  load(state: AppState): void;
  /** Exercise mode: how many steps are answered, so only their answers are drawn (see PlotModel.answered); all redrawn. */
  setAnswered(steps: number, mistake?: PlotMistake): void;
  /** Redraw everything at the current size. */
  redraw(): void;
  stop(): void;
}

/** a and b differ in the step shown and in nothing else. */
const stepOnly = (a: AppState, b: AppState) => a.step !== b.step && statesEqual({ ...a, step: b.step }, b);

const newHistory = (state: AppState) => new History<AppState>(state, { equals: statesEqual });

/**
 * The one owner of a figure's state: only here are intents applied, undo entries made, the scene
 * built and the redraw decided. Components draw what it hands them and emit intents back.
 */
export function createController(initial: AppState, drawing: Drawing, options: ControllerOptions): Controller {
  let state = initial;
  let history = newHistory(initial);
  let scene: Scene = buildScene(initial);
  let selected: number | null = null;
  let frame: Frame | null = null;
  /** waiting: a gesture began and has changed nothing yet; recording: its first change made an undo entry. */
  let gesture: 'off' | 'waiting' | 'recording' = 'off';
  let keyDrag = false;
  /** The changes waiting, in order, for their code to load; null when none is loading. */
  let queued: (() => void)[] | null = null;
  /** Exercise mode's answered steps; undefined in explore mode. */
  let answered = options.answered;
  let mistake: PlotMistake | undefined;
  const plotModel = (): PlotModel =>
    answered === undefined ? { ...scene, frame: frame!, selected } : { ...scene, frame: frame!, selected, answered, ...(mistake ? { mistake } : {}) };

  const status = (): Status => ({ canUndo: history.canUndo, canRedo: history.canRedo, playing: player?.playing ?? false });

  function show(next: AppState, force = false, built: Scene | null = null): void {
    const prev = state;
    // A forced redraw of the state already shown (the first drawing, a resize) draws the scene it has:
    // rebuilding would only repeat the same lookups, exact one included.
    const nextScene = built ?? (next !== prev || !force ? buildScene(next, scene) : scene);
    state = next;
    scene = nextScene;
    const redraw = planRedraw({ prev, next, frame, scene, size: options.size, dragging: keyDrag, force });
    frame = redraw.frame;
    if (redraw.kind === 'all' && selected !== null && selected >= scene.spline.keys.length) selected = null;
    drawing.draw(plotModel(), redraw, status());
  }

  /**
   * A user-made change: recorded for undo (one entry per pointer gesture) and reported. Stepping
   * through the lookup is reading, not editing: it is reported (the URL keeps the step) but makes
   * no undo entry, so Ctrl+Z after Next undoes the key move before it.
   */
  function change(next: AppState, force = false): void {
    if (statesEqual(next, state)) return;
    const built = sceneBefore(next);
    const edit = !stepOnly(state, next);
    if (edit && gesture === 'recording') history.replace(next);
    else if (edit && !statesEqual(next, history.current)) {
      history.push(next);
      if (gesture === 'waiting') gesture = 'recording';
    }
    show(next, force, built);
    options.onChange?.(state);
  }

  /** next's scene, built before anything is recorded: a state whose schemes are still to load throws here, untouched. */
  function sceneBefore(next: AppState): Scene {
    requireStateSchemes(next);
    return buildScene(next, scene);
  }

  /**
   * run() now, or, when it needs code still to come first (the edits before the first change; the
   * math's schemes for a menu's natural, a typed key's tcb; the handles' code for Play), once that is loaded: then again, on the
   * state of that moment. Nothing is recorded before: a change that waited is one undo entry, and a
   * failed load keeps the last good state.
   */
  /** The loader of the code an error says is still to come (undefined if this figure has none for it); null for any other error. */
  const loaderFor = (e: unknown): (() => Promise<unknown>) | undefined | null =>
    e instanceof SchemesNotLoaded ? options.loadSchemes : e instanceof EditsNotLoaded ? loadEdits : e instanceof InteractionNotLoaded ? loadInteraction : null;

  function whenLoaded(run: () => void): void {
    // Behind a load every later change waits its turn: a fast drag's moves and its end apply in order, as one undo entry.
    if (queued) {
      queued.push(run);
      return;
    }
    try {
      run();
    } catch (e) {
      const load = loaderFor(e);
      if (!load) throw e;
      const waiting = [run];
      queued = waiting;
      options.codeLoading?.(true);
      load().then(
        () => {
          queued = null;
          options.codeLoading?.(false);
          waiting.forEach(whenLoaded);
        },
        (failure: unknown) => {
          queued = null;
          options.codeLoading?.(false, loadFailure(failure));
          // What needed the code is dropped (choosing again tries again); what did not (a gesture's end) still applies.
          for (const later of waiting) {
            try {
              later();
            } catch (e) {
              if (loaderFor(e) === null) throw e;
            }
          }
          // The menus show the state again, not the choice that could not be applied.
          show(state, true);
        },
      );
    }
  }

  /** Play's loop, made at the first press: its code comes with the keys' handles (late-interact.ts). */
  let player: Player | null = null;
  function playerNow(): Player {
    const code = loadedInteraction();
    if (!code) throw new InteractionNotLoaded();
    return (player ??= code.createPlayer(options.win, (t) => show(setT(state, t)), () => {
      // A paused t lands on the figure's time grid: 4.9, not 4.8620032 (whose exact lookup reads 379844/78125).
      const next = player?.playing ? state : setT(state, snap(state.t, pauseGrid(scene.spline, state.t)));
      // Start and stop count as changes (the URL follows); the frames in between do not.
      history.push(next);
      show(next);
      options.onChange?.(state);
    }));
  }

  function reselect(i: number | null): void {
    const was = selected;
    selected = i;
    if (!frame) return show(state, true);
    const indices = [was, i].filter((k): k is number => k !== null && k < scene.spline.keys.length);
    drawing.drawSelection(plotModel(), indices);
  }

  function travel(to: () => AppState): void {
    player?.stop();
    show(to());
    options.onChange?.(state);
  }

  return {
    get state() {
      return state;
    },
    get scene() {
      return scene;
    },
    get frame() {
      return frame;
    },
    get selected() {
      return selected;
    },
    emit(intent) {
      let problem: string | null = null;
      whenLoaded(() => {
        const applied = applyIntent(state, intent);
        problem = applied.problem;
        // Only a pointer drags a key; while it does, the scales stay put.
        if (intent.kind === 'move-key' || intent.kind === 'drag-handle') keyDrag = true;
        change(applied.state);
      });
      return problem;
    },
    gesture(active) {
      whenLoaded(() => {
        gesture = active ? 'waiting' : 'off';
        if (!active && keyDrag) {
          keyDrag = false;
          show(state, true);
        }
      });
    },
    settled: whenLoaded,
    select(i) {
      if (selected !== i) reselect(i);
    },
    togglePlay() {
      whenLoaded(() => {
        const p = playerNow();
        if (!p.playing) gesture = 'off';
        p.toggle(scene.spline, state.t);
      });
    },
    // The step shown stays: undo takes back an edit, not the lecturer's place in the lookup.
    undo: () => travel(() => setStep(history.undo(), state.step)),
    redo: () => travel(() => setStep(history.redo(), state.step)),
    reset(next) {
      player?.stop();
      whenLoaded(() => {
        const built = sceneBefore(next);
        history = newHistory(next);
        show(next, true, built);
      });
    },
    load(next) {
      player?.stop();
      gesture = 'off';
      whenLoaded(() => change(next, true));
    },
    redraw: () => show(state, true),
    setAnswered(steps, wrong) {
      answered = steps;
      mistake = wrong;
      show(state, true);
    },
    stop: () => player?.stop(),
  };
}
