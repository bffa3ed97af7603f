import type { AppState } from '../model/state';
import type { Problem } from '../model/problem';
import type { Action, Emit } from './action';
import { createAlert, createNarration } from './announce';
import { createController, type Status } from './controller';
import { figureCommand, type Command } from './keyboard';
import { button, el } from './kit/dom';
import { afterPaint } from './kit/part';
import { createLayout } from './layout';
import type { PlotMistake, PlotModel } from './model';
import { createPlot, type MistakeLayers } from './plot/plot';
import { loadSchemes } from './schemes';
import type { Redraw } from './redraw';
import { createStepsPanel } from './steps/panel';
import { createLateKeymap } from './late-keymap';
import { createLateTable } from './late-table';
import { createLateInteraction, loadedInteraction } from './late-interact';
import { createTimeControl } from './time-control';
import { createWhyViews, type WhyMakers } from './why';
import { loadedMenus } from './late-menus';

export type Panel = 'steps' | 'table' | 'toolbar' | 'views';

export interface FigureOptions {
  /** The panels beside the plot and the t control; the toolbar and the Views group only once their code is loaded (late-menus.ts). */
  panels: readonly Panel[];
  editable: boolean;
  /**
   * Exercise mode: the figure shows the question only (keys, curve, t), not editable (no key or t
   * drags, no figure keys, no t control); `aside` (the exercise's cards) goes where the steps go,
   * and setAnswered says how many steps' answers the plot may draw.
   */
  exercise?: { aside: HTMLElement; marks?: MistakeLayers };
  height?: number;
  onChange?: (state: AppState) => void;
  /**
   * Build the figure but draw it only at resize(): a page mounting several figures measures
   * them all (measure()) and then draws them all, one layout instead of one per figure.
   */
  deferDraw?: boolean;
  /**
   * Where the why views' code comes from: a chunk loaded when one is first on (the demo), or
   * bundled (the element's one file). Without it the figure shows no why views (an exercise).
   */
  loadViews?: () => Promise<WhyMakers>;
}

export interface Figure {
  readonly root: HTMLElement;
  /** The main plot, for export. */
  readonly plot: SVGSVGElement;
  getState(): AppState;
  /** A new starting point (attributes, the first state): the undo history starts afresh. */
  setState(state: AppState): void;
  /** A state the user chose (a preset): one undoable change, reported to onChange. */
  load(state: AppState): void;
  showErrors(errors: readonly Problem[]): void;
  /** Redraw at the current size (after a layout change, or the first draw of a deferred figure). */
  resize(): void;
  /**
   * Present mode: the plot, the t control and the four steps only, everything drawn bigger with
   * the window (the plot's text too) and fitted to it without scrolling.
   */
  present(on: boolean): void;
  /** Read the plot's size now (a layout read, no writes), for the next resize() to draw at. */
  measure(): void;
  destroy(): void;
  undo(): void;
  redo(): void;
  /** Let a host page route a keydown that happened outside the figure (e.g. on body). */
  handleKey(event: KeyboardEvent): boolean;
  /** Read a sentence out in the figure's aria-live narration (an exercise's verdict or hint). */
  say(text: string): void;
  /** Exercise mode: the plot draws the answers of the first `steps` steps only (0–4), and a diagnosed mistake if given. */
  setAnswered(steps: number, mistake?: PlotMistake): void;
}

let figures = 0;

/**
 * Mount the lecture figure (plot, step panel, key table, controls) into container: the
 * components, wired so that what they emit goes to the controller and what it decides to draw
 * comes back to them.
 */
export function mountFigure(container: HTMLElement, initial: AppState, options: FigureOptions): Figure {
  const uid = `sl-fig${++figures}`;
  const exercise = options.exercise ?? null;
  const has = (p: Panel) => !exercise && options.panels.includes(p);
  const editable = options.editable && !exercise;
  const win = container.ownerDocument.defaultView ?? window;
  // First, before any DOM is made: a state the math rejects throws here and leaves the page as it was.
  const controller = createController(initial, { draw, drawSelection }, {
    win,
    size: () => layout.size(),
    onChange: options.onChange,
    answered: exercise ? 0 : undefined,
    loadSchemes,
    codeLoading(loading, failure) {
      // The whole figure waits for the change (its code loading: the edits, a scheme's); tests and screen readers read it as busy.
      if (loading) root.setAttribute('aria-busy', 'true');
      else root.removeAttribute('aria-busy');
      alert.show('schemes', failure === undefined ? [] : [`The choice could not be applied: its code could not be loaded (${failure}); the figure shows the last state, and choosing again tries again.`]);
    },
  });
  const emit: Emit = (intent) => controller.emit(intent);

  const root = el('div', 'sl-figure');
  // Seventeen Tabs lie between the page and the first key; this is the first stop, shown only when focused.
  const skip = editable ? button('Skip to the plot’s keys', '', () => interaction.focusKey(controller.selected ?? 0), 'sl-button sl-skip sl-visually-hidden') : null;
  const alert = createAlert();
  const narration = createNarration(win);
  /** The current step's narration as last said, and whether another sentence (a drag's, an exercise's) came after it. */
  let stepWords = '';
  let saidSince = false;
  const say = (text: string): void => {
    saidSince = true;
    narration.say(text);
  };
  const main = el('div', 'sl-main');
  const plotCol = el('div', 'sl-plot-col');
  const plotWrap = el('div', 'sl-plot-wrap');
  plotCol.append(plotWrap);
  main.append(plotCol);
  const plot = createPlot(plotWrap, uid, exercise?.marks);
  // The why views (issue 5): derivatives right under the plot, the rest below the steps.
  // The views draw other schemes beside the figure's (compare, the lecture's Catmull-Rom): they come with the schemes.
  const loadViews = options.loadViews;
  const why = createWhyViews(uid, plot.svg, emit, loadViews && (() => Promise.all([loadViews(), loadSchemes()]).then(([m]) => m)), (m) => plot.arrange(m));
  plotCol.append(why.under);
  const interaction = createLateInteraction(
    plotWrap,
    { emit, gesture: (active) => controller.gesture(active), select: (i) => controller.select(i), keydown: keyHandleKeydown, say: (words) => controller.settled(() => say(words())), problems: (messages) => alert.show('handles', messages) },
    editable,
    !exercise,
    (messages) => alert.show('interaction', messages),
  );
  const steps = has('steps') ? createStepsPanel(uid, emit, sayArrived) : null;
  const time = createTimeControl(uid, { emit, act });
  if (!exercise) plotCol.append(time.root);
  if (steps) main.append(steps.root);
  if (exercise) main.append(exercise.aside);
  // The menus' code is here if the page loaded it first (late-menus.ts); without it, the figure has none.
  const menus = loadedMenus();
  const toolbar = has('toolbar') && menus ? menus.createToolbar(uid, { emit, act, gesture: (active) => controller.gesture(active) }) : null;
  const table = has('table')
    ? createLateTable(uid, editable, { emit, problems: (messages) => alert.show('table', messages) })
    : null;
  const viewsMenu = has('views') && menus ? menus.createViewsMenu((view) => emit({ kind: 'toggle-view', view }), (entries) => emit({ kind: 'compare', entries })) : null;
  const keymap = createLateKeymap(uid);
  if (skip) root.append(skip);
  root.append(alert.root);
  if (toolbar) root.append(toolbar.root);
  if (viewsMenu) root.append(viewsMenu.root);
  root.append(main, why.panel);
  if (table) root.append(table.root);
  root.append(keymap.root, narration.root);
  // The layout answers to the figure's own width (a text column, a phone, a hall screen).
  const frameElement = el('div', 'sl-figure-frame');
  frameElement.append(root);
  container.append(frameElement);
  let presenting = false;
  const layout = createLayout({
    win, root, plotCol, plotWrap, belowPlot: time.root, steps, height: options.height, toolbar: toolbar !== null,
    presenting: () => presenting,
    drawn: () => controller.frame,
    resized: () => controller.redraw(),
  });

  /**
   * The first drawing is what the first view shows: the plot, the t control and the current step's
   * card. The rest (the other cards, the keys' pointer and keyboard handles) comes in a task after
   * that is painted, so the first render is two shorter tasks, not one long one (issue 12's TBT);
   * `main` is aria-busy until then (the README's "a figure is complete when nothing in it is
   * aria-busy"). The handles' code and the edits load meanwhile (late-interact.ts), the plot's wrapper busy until they are in.
   */
  let firstView = true;
  let latest: PlotModel | null = null;
  let destroyed = false;
  main.setAttribute('aria-busy', 'true');
  function completeView(): void {
    if (destroyed) return;
    firstView = false;
    if (latest) interaction.render(latest);
    steps?.complete();
    main.removeAttribute('aria-busy');
  }

  function draw(model: PlotModel, redraw: Redraw, status: Status): void {
    const { state } = model;
    if (firstView && !latest) {
      afterPaint(win, completeView);
      // Their own place busy until they are in: their chunk may come after the other cards.
      interaction.build(plotWrap, () => latest && interaction.render(latest));
    }
    latest = model;
    if (firstView) {
      // Only what the first view shows; completeView() draws the rest from the latest model.
      if (redraw.kind === 'keys') plot.renderKeys(model, redraw.moved);
      else if (redraw.kind === 'all') plot.render(model);
      else plot.renderLookup(model);
      table?.render(state);
      why.render(model);
    } else if (redraw.kind === 'keys') {
      plot.renderKeys(model, redraw.moved);
      interaction.renderKeys(model, redraw.moved);
      table?.renderRows(state, redraw.moved);
      why.render(model);
    } else if (redraw.kind === 'all') {
      plot.render(model);
      interaction.render(model);
      table?.render(state);
      why.render(model);
    } else {
      plot.renderLookup(model);
      interaction.renderLookup(model);
      if (redraw.whyViews === 'all') why.render(model);
      else why.renderLookup(model);
    }
    if (!exercise) root.dataset.currentStep = String(state.step);
    time.render(state.t, model.spline, status.playing);
    toolbar?.render(state, status.canUndo, status.canRedo);
    viewsMenu?.render(state);
    const spoken = steps?.update(model);
    if (steps && redraw.kind === 'all') layout.scheduleFit();
    if (spoken !== undefined) sayStep(spoken);
  }

  /** The current step's words, when they changed: a redraw that leaves them as they were (a resize) would talk over what a drag or an exercise just said. */
  function sayStep(words: string): void {
    if (words === stepWords) return;
    stepWords = words;
    saidSince = false;
    narration.say(words);
  }

  /**
   * A card's words when its code came after it was shown: said unless another sentence came since
   * the step's words (a drag's "Key 1 is aligned now"), which they would talk over within the live
   * line's pause. They are the step's words from then on either way.
   */
  function sayArrived(words: string): void {
    if (saidSince) stepWords = words;
    else sayStep(words);
  }

  function drawSelection(model: PlotModel, indices: readonly number[]): void {
    latest = model;
    plot.renderSelection(model, indices);
    if (!firstView) interaction.renderKeys(model, indices);
  }

  function deselect(): void {
    if (keymap.open) keymap.toggle(false);
    controller.select(null);
  }

  /** What the figure itself does: history, the keymap, play, and letting go of the selected key. */
  function act(action: Action): void {
    switch (action) {
      case 'undo':
        return controller.undo();
      case 'redo':
        return controller.redo();
      case 'play':
        return controller.togglePlay();
      case 'help':
        return keymap.toggle();
      // Focus stays where it is (a released key keeps focus, with arrows stepping again), never falling to <body>.
      case 'escape':
        return deselect();
      case 'release':
        return deselect();
    }
  }

  function run(command: Command): void {
    if ('action' in command) return act(command.action);
    if (command.release) controller.select(null);
    controller.emit(command.intent);
  }

  function handleKey(e: KeyboardEvent): boolean {
    // In exercise mode the keys type answers: no figure command moves t or the step.
    if (exercise) return false;
    const command = figureCommand(e);
    if (!command) return false;
    // With nothing to let go of, Esc is the page's (the demo leaves Present mode with it).
    if ('action' in command && command.action === 'escape' && controller.selected === null && !keymap.open) return false;
    run(command);
    e.preventDefault();
    return true;
  }
  root.addEventListener('keydown', (e) => handleKey(e));

  /** A key's own keys come first; what they leave goes on to the figure's. */
  function keyHandleKeydown(i: number, e: KeyboardEvent): void {
    // A released key (Esc) is only focused: its keys are the figure's until Enter takes it again.
    if (controller.selected !== i) {
      if (e.key === 'Enter') {
        controller.select(i);
        e.preventDefault();
      }
      return;
    }
    const command = loadedInteraction()?.keyCommand(e, i, controller.scene.spline.keys.length);
    if (!command) return;
    run(command);
    e.preventDefault();
    e.stopPropagation();
  }

  if (!options.deferDraw) controller.redraw();

  return {
    root,
    plot: plot.svg,
    getState: () => controller.state,
    setState: (next) => controller.reset(next),
    load: (next) => controller.load(next),
    showErrors: (errors) => alert.show('page', errors.map((e) => e.message)),
    resize: () => controller.redraw(),
    present(on) {
      presenting = on;
      root.classList.toggle('is-presenting', on);
      if (!on) root.style.removeProperty('--sl-present-scale');
      controller.redraw();
    },
    measure: () => layout.measure(),
    destroy() {
      destroyed = true;
      controller.stop();
      layout.destroy();
      narration.destroy();
      frameElement.remove();
    },
    undo: () => controller.undo(),
    redo: () => controller.redo(),
    handleKey,
    say,
    setAnswered: (n, mistake) => controller.setAnswered(n, mistake),
  };
}
