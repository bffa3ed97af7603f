/// <reference types="vite/client" />
import { OPTIONS, type Ends, type Extrapolation, type Interpolation, type Key, type OptionName, type Spline, type SplineOptions, type Step, type Tangents } from '../spline/core.ts';
import { EXERCISE_PARAMS, serializeState, type ExerciseParam, type Param } from '../model/parse.ts';
import { readExerciseParams, withinScope, type ExerciseSet } from '../model/exercise/params.ts';
import type { AnswerDetail, CompleteDetail } from '../model/exercise/events.ts';
import type { Problem } from '../model/problem.ts';
import { formatNumber } from '../model/number.ts';
import { DEFAULT_STATE, keysOf, splineInput, splineOf, statesEqual, type AppState } from '../model/state.ts';
import { mountFigure, type Figure, type Panel } from '../view/figure.ts';
import { loadLateCards, provideLateCards, provideLateRows } from '../view/steps/late.ts';
import { isMenu, loadedMenus, loadMenus, provideMenus } from '../view/late-menus.ts';
import { loadSchemes, provideSchemes } from '../view/schemes.ts';
import { SchemesNotLoaded, schemesLoaded } from '../spline/parts.ts';
import { stateSchemesNeed } from '../model/schemes.ts';
import { formatKeyFields, KeyFieldsNotLoaded } from '../model/key-fields.ts';
import { provideKeyTable } from '../view/late-table.ts';
import { provideKeymap } from '../view/late-keymap.ts';
import { elementSheets } from './element-css.ts';
import { provideHandleControls } from '../view/plot/late-handles.ts';
import { provideInteraction } from '../view/late-interact.ts';
import { provideEdits } from '../view/late-edits.ts';
import { parts, type Part } from './parts.ts';
import { loadFailure } from '../view/kit/part.ts';
import { attributesFor, LAYOUT_ATTRIBUTES, layoutsEqual, readLayout, readState, STATE_ATTRIBUTES, type Layout, type LayoutAttribute } from './attributes.ts';

/** The panels `controls` may name, in the order the figure shows them. */
export const PANELS = ['steps', 'table', 'toolbar', 'views'] as const satisfies readonly Panel[];
export type PanelName = (typeof PANELS)[number];
/** Without `controls`: the plot and the four step cards, which fit a text column. */
export const DEFAULT_PANELS: readonly PanelName[] = ['steps'];

/** What `spline-change` carries: enough to rebuild the spline with createSpline(keys, options). */
export interface SplineChangeDetail {
  readonly keys: readonly Key[];
  readonly options: Readonly<Required<SplineOptions>> & { readonly ends?: Ends };
  readonly t: number;
  readonly step: Step;
  /** 'user' for a drag, key press or table edit; 'attribute' for a changed attribute or property. */
  readonly source: 'user' | 'attribute';
}

/** What `spline-answer` carries (exercise mode): one checked or revealed field. */
export type SplineAnswerDetail = AnswerDetail;
/** What `spline-exercise-complete` carries (exercise mode): the set's score once every exercise is done. */
export type SplineExerciseCompleteDetail = CompleteDetail;

/** What `spline-error` carries: every attribute that was rejected, with a readable message. */
export interface SplineErrorDetail {
  readonly errors: readonly Problem[];
}

// What the figure shows beyond its first render: chunks beside this file, or bundled in the one-file
// build (parts.ts). Each is loaded the first time a state needs it; a failed load says so where the
// part would be, and the next change tries again.
provideLateRows(parts.lateRows);
// Steps 2–4's cards: their download starts now, beside the CSS's, so a figure on another step finds them at its first drawing.
provideLateCards(parts.lateCards);
loadLateCards().catch(() => undefined);
// The toolbar and the Views group (controls="toolbar,views"), with the tangent sliders only the toolbar shows.
provideMenus(withModule(parts.menus, (m) => m.provideTangentSliders(parts.tangentSliders)));
// The math's schemes beyond the lecture's (natural, B-spline, the other rules, cycles, keys' own fields).
provideSchemes(parts.schemes);
// The key table and the "?" list, built a task after the first drawing.
provideKeyTable(parts.keyTable);
provideKeymap(parts.keymap);
// The b1/b2 controls, the first time a state shows them (Catmull-Rom from step 3).
provideHandleControls(parts.handles);
// The keys' pointer and keyboard handles and the t line's drag, a task after the first drawing.
provideInteraction(parts.interact);
// The edits the handles, buttons and menus ask for, with them.
provideEdits(parts.edits);
const loadViews = loaderOf(parts.views);
type ExerciseModule = typeof import('../view/exercise/session.ts');
let exerciseModule: ExerciseModule | null = typeof parts.exercise === 'function' ? null : parts.exercise;
const loadExercise = loaderOf(parts.exercise);
// The reader of keys' own fields (keys="…,2:2~constant,…"), which registers itself as it loads; with the schemes, which check the fields.
const loadKeyFields = loaderOf(parts.keyFields);

/** What an element waits for before it draws a state that needs it. */
type Waited = 'exercise' | 'figure' | 'key fields';

function loaderOf<M>(part: Part<M>): () => Promise<M> {
  return typeof part === 'function' ? (part as () => Promise<M>) : () => Promise.resolve(part);
}

/** `part` with `use` run on its module as soon as that is here (at once, for a bundled part). */
function withModule<M>(part: Part<M>, use: (m: M) => void): Part<M> {
  const used = (m: M) => (use(m), m);
  return typeof part === 'function' ? () => (part as () => Promise<M>)().then(used) : used(part);
}

/** An element's layout attributes, read (its `controls`, `editable` and `height`). */
const layoutOf = (element: Element) => readLayout<PanelName>((n) => element.getAttribute(n), PANELS, DEFAULT_PANELS);

/** Thrown by the attributes' reader for keys with fields of their own before their reader and the schemes that check them are here. */
const needsKeyFieldsCode = (e: unknown): boolean => e instanceof KeyFieldsNotLoaded || e instanceof SchemesNotLoaded;

/**
 * Start the downloads these figures need before their first drawing, beside the CSS's: the menus,
 * for a figure that shows them (define.ts, with the page's <spline-lookup> elements). A figure
 * added later that shows them waits for them.
 */
export function loadPartsFor(elements: Iterable<Element>): void {
  for (const element of elements) {
    if (layoutOf(element).layout.panels.some(isMenu)) return void loadMenus().catch(() => undefined);
  }
}

/**
 * Figures mounted in this task, drawn together at its end: first every one's size is read (one
 * layout, with only their empty frames in the page), then every one is drawn. Drawn one by one,
 * each figure would read its size after the previous one's drawing, a full layout per figure
 * (six figures on a course page: 6 layouts, 87 ms of a 250 ms first render, measured).
 */
let toDraw: Figure[] | null = null;
function drawSoon(figure: Figure): void {
  if (!toDraw) {
    toDraw = [];
    queueMicrotask(() => {
      const figures = toDraw ?? [];
      toDraw = null;
      for (const f of figures) f.measure();
      for (const f of figures) f.resize();
      for (const _ of figures) performance.mark('spline-lookup-ready');
    });
  }
  toDraw.push(figure);
}

/**
 * <spline-lookup keys="0:0,2:2,5:-4" interpolation="linear" t="3">: the lecture figure as a
 * custom element. Attributes are the source of truth: they are parsed by the demo's own parser
 * into the demo's state, and a user change is written back to them.
 */
export class SplineLookupElement extends HTMLElement {
  static readonly observedAttributes: readonly string[] = [...STATE_ATTRIBUTES, ...LAYOUT_ATTRIBUTES, ...EXERCISE_PARAMS];

  static define(tag = 'spline-lookup', registry: CustomElementRegistry = customElements): typeof SplineLookupElement {
    if (!registry.get(tag)) registry.define(tag, this);
    return this;
  }

  #root: ShadowRoot;
  #container: HTMLDivElement;
  #figure: Figure | null = null;
  #state: AppState | null = null;
  #layout: Layout<PanelName> | null = null;
  #errors: readonly Problem[] = [];
  #pending = false;
  #writing = false;
  /** In exercise mode, what the exercise was mounted from (its set, state and height); null in explore mode. */
  #exercise: string | null = null;
  /** A part this element's next drawing needs is loading. */
  #loading = false;
  /** The parts that did not load, and why: the figure is drawn without them until the next attribute change, which tries again. */
  readonly #failed = new Map<Waited, string>();
  /** The figure wants the menus but was mounted without them (their chunk did not load): mounted again once they are here. */
  #withoutMenus = false;

  /** Its custom state :state(waiting) while lazy and away from the view, for the page's placeholder (where the engine has custom states). */
  #internals = this.attachInternals();

  constructor() {
    super();
    this.#root = this.attachShadow({ mode: 'open' });
    this.#root.adoptedStyleSheets = elementSheets();
    this.#container = document.createElement('div');
    this.#container.className = 'sl-embed';
    this.#container.setAttribute('part', 'figure');
    this.#root.append(this.#container);
  }

  /** loading="lazy": the figures waiting to come within a screen of the view, as a lazy image waits, or to be printed. */
  static #waiting = new Set<SplineLookupElement>();
  static {
    addEventListener('beforeprint', () => SplineLookupElement.#waiting.forEach((figure) => figure.#draw()));
  }
  #nearView?: IntersectionObserver;

  /** Sizing needs nothing here: the figure's own ResizeObserver follows its container's width. */
  connectedCallback(): void {
    this.#upgradeProperties();
    this.#drawOrWait();
  }

  /** Drawn now, or, loading="lazy", once it comes within a screen of the view. */
  #drawOrWait(): void {
    if (!layoutOf(this).layout.lazy) return this.#draw();
    // The sync an upgrade's attribute callbacks queued waits too.
    this.#pending = false;
    SplineLookupElement.#waiting.add(this);
    this.#internals.states?.add('waiting');
    this.#nearView ??= new IntersectionObserver((entries) => entries.at(-1)?.isIntersecting && this.#draw(), { rootMargin: '100%' });
    this.#nearView.observe(this);
  }

  #draw(): void {
    this.#stopWaiting();
    this.#sync('attribute');
  }

  #stopWaiting(): void {
    SplineLookupElement.#waiting.delete(this);
    this.#internals.states?.delete('waiting');
    this.#nearView?.disconnect();
  }

  /**
   * A property a page set before the element was defined (dist/spline-lookup.js defines it once its
   * CSS is in) is the element's own and hides the class's setter: set it again, through the setter.
   */
  #upgradeProperties(): void {
    for (const [name, d] of Object.entries(Object.getOwnPropertyDescriptors(SplineLookupElement.prototype))) {
      if (!d.set || !Object.hasOwn(this, name)) continue;
      const value: unknown = Reflect.get(this, name);
      Reflect.deleteProperty(this, name);
      Reflect.set(this, name, value);
    }
  }

  disconnectedCallback(): void {
    this.#stopWaiting();
    this.#figure?.destroy();
    this.#figure = null;
    this.#layout = null;
    this.#exercise = null;
  }

  attributeChangedCallback(_name: string, old: string | null, value: string | null): void {
    if (this.#writing || old === value || !this.isConnected) return;
    // A lazy figure reads its attributes when it is drawn; one made eager is drawn now.
    if (SplineLookupElement.#waiting.has(this)) return this.#drawOrWait();
    this.#failed.clear();
    // Coalesce: a script setting keys then t gets one update (and one event), not a transient error.
    if (this.#pending) return;
    this.#pending = true;
    queueMicrotask(() => this.#flush());
  }

  // ---- properties: getters give what the figure shows; setters write the attribute ----

  /** The spline the figure shows, for computing values in a course page's own script. */
  get spline(): Spline {
    return splineOf(this.#current());
  }
  /** The attributes rejected at the last update (empty when all are fine). */
  get errors(): readonly Problem[] {
    this.#flush();
    return this.#errors;
  }
  /** The shown keys as "t:p,…" (also for uniform keys), each with its own `~` fields, as `keys` takes them. Setting it replaces values/t0/dt. */
  get keys(): string {
    return keysOf(this.#current()).map((k) => `${formatNumber(k.t)}:${formatNumber(k.p)}${formatKeyFields(k)}`).join(',');
  }
  set keys(text: string) {
    for (const name of ['values', 't0', 'dt']) this.removeAttribute(name);
    this.setAttribute('keys', text);
  }
  /** The values of uniform keys as "p0,p1,…", or null when the keys have explicit times. */
  get values(): string | null {
    const k = this.#current().keys;
    return k.kind === 'uniform' ? k.values.map(formatNumber).join(',') : null;
  }
  set values(text: string | null) {
    this.removeAttribute('keys');
    this.#set('values', text);
  }
  get t0(): number | null {
    const k = this.#current().keys;
    return k.kind === 'uniform' ? k.start : null;
  }
  set t0(value: number | null) {
    this.#set('t0', value === null ? null : formatNumber(value));
  }
  get dt(): number | null {
    const k = this.#current().keys;
    return k.kind === 'uniform' ? k.dt : null;
  }
  set dt(value: number | null) {
    this.#set('dt', value === null ? null : formatNumber(value));
  }
  /** The options the figure shows; setting one sets its attribute (the accessors are made below). */
  declare interpolation: Interpolation;
  declare extrapolation: Extrapolation;
  declare tangents: Tangents;
  static {
    for (const name of Object.keys(OPTIONS) as OptionName[]) {
      Object.defineProperty(this.prototype, name, {
        configurable: true,
        get(this: SplineLookupElement) {
          return this.#current()[name];
        },
        set(this: SplineLookupElement, value: string) {
          this.setAttribute(name, value);
        },
      });
    }
  }
  /** The end condition (natural, Catmull-Rom), or null for the scheme's default. */
  get ends(): Ends | null {
    return this.#current().ends ?? null;
  }
  set ends(value: Ends | null) {
    this.#set('ends', value);
  }
  /** compare=: the schemes and rules drawn together, in order; [] when off. Set a list, or a comma string, or null to turn it off. */
  get compare(): readonly string[] {
    return this.#current().compare ?? [];
  }
  set compare(value: readonly string[] | string | null) {
    const list = value === null ? '' : typeof value === 'string' ? value : value.join(',');
    this.#set('compare', list === '' ? null : list);
  }
  get t(): number {
    return this.#current().t;
  }
  set t(value: number) {
    this.setAttribute('t', formatNumber(value));
  }
  get step(): Step {
    return this.#current().step;
  }
  set step(value: Step) {
    this.setAttribute('step', String(value));
  }
  get editable(): boolean {
    return this.hasAttribute('editable');
  }
  set editable(on: boolean) {
    this.toggleAttribute('editable', on);
  }
  /** The shown panels as a comma list ("" for the plot alone). */
  get controls(): string {
    return layoutOf(this).layout.panels.join(',');
  }
  set controls(list: string | null) {
    this.#set('controls', list);
  }
  get height(): number | null {
    return layoutOf(this).layout.height ?? null;
  }
  set height(px: number | null) {
    this.#set('height', px === null ? null : formatNumber(px));
  }

  /**
   * Exercise mode (issue 13). `mode` is what the element shows: explore or exercise (worksheet is
   * a page of its own, reported). `exercise`, `level` and `count` are the generated set's seed, level
   * and size, null without a seed (the exercise is then the figure's own state). A bad value set here
   * is reported in the figure, as a bad attribute is. Plain types here: the package's declarations
   * ship the math's and model/exercise's, not the parser's.
   */
  get mode(): 'explore' | 'exercise' {
    return this.#readExercise().mode === 'exercise' ? 'exercise' : 'explore';
  }
  set mode(value: string | null) {
    this.#set('mode', value);
  }
  get exercise(): number | null {
    return this.#readExercise().set?.seed ?? null;
  }
  set exercise(seed: number | null) {
    this.#set('exercise', seed === null ? null : formatNumber(seed));
  }
  get level(): number | null {
    return this.#readExercise().set?.level ?? null;
  }
  set level(value: number | null) {
    this.#set('level', value === null ? null : formatNumber(value));
  }
  get count(): number | null {
    return this.#readExercise().set?.count ?? null;
  }
  set count(value: number | null) {
    this.#set('count', value === null ? null : formatNumber(value));
  }

  // ---- internals ----

  /**
   * The mode and set the attributes ask for. Whether the state is one the exercises teach is the
   * exercise's code's to say (its chunk): until that is here, `mode` is the mode asked for.
   */
  #readExercise(state: AppState | null = this.#state) {
    const get = (n: string) => this.getAttribute(n);
    const page = readExerciseParams(get);
    return state && exerciseModule ? withinScope(page, get, state, exerciseModule.exerciseScopeProblem) : page;
  }

  #set(name: string, value: string | null): void {
    if (value === null) this.removeAttribute(name);
    else this.setAttribute(name, value);
  }

  #current(): AppState {
    this.#flush();
    if (this.#state) return this.#state;
    try {
      return readState((n) => this.getAttribute(n), null).state;
    } catch (e) {
      // Keys with their own fields, before the schemes that check them are here: the figure is not drawn yet either.
      if (needsKeyFieldsCode(e)) return DEFAULT_STATE;
      throw e;
    }
  }

  #flush(): void {
    if (!this.#pending) return;
    this.#pending = false;
    this.#sync('attribute');
  }

  /** Attributes → state and layout → figure; reports rejected attributes inside the figure. */
  #sync(source: 'attribute'): void {
    this.#pending = false;
    const get = (n: string) => this.getAttribute(n);
    const previous = this.#state;
    const failure = (part: Waited) => this.#failed.get(part) ?? null;
    const { layout, errors: layoutErrors } = layoutOf(this);
    let parsed: ReturnType<typeof readState>;
    try {
      parsed = readState(get, previous);
    } catch (e) {
      // A key's own fields (keys="…,2:2~constant,…"): their reader and the math's schemes, which check them, are loaded first.
      if (!needsKeyFieldsCode(e)) throw e;
      const why = failure('key fields');
      if (why === null) return this.#waitFor('key fields', () => Promise.all([loadKeyFields(), loadSchemes()]), null, layoutErrors);
      parsed = {
        state: previous ?? DEFAULT_STATE,
        errors: [{ param: 'keys', message: `keys: a key's own fields need code that could not be loaded (${why}); showing the ${previous ? 'last keys' : 'worked example'}, the next change tries again` }],
      };
    }
    const page = this.#readExercise(parsed.state);
    const errors: Problem<Param | LayoutAttribute | ExerciseParam>[] = [...parsed.errors, ...layoutErrors, ...page.errors];
    let state = parsed.state;
    if (page.mode === 'worksheet') errors.push({ param: 'mode', message: 'mode: worksheet is a page of its own (index.html?mode=worksheet&exercise=…), not a mode of the element; showing the figure' });
    const wantsMenus = layout.panels.some(isMenu);
    if (page.mode === 'exercise') {
      if (exerciseModule) {
        this.#syncExercise(exerciseModule, state, page.set, layout);
        this.#showErrors(errors);
        return;
      }
      const why = failure('exercise');
      if (why === null) {
        this.#waitFor('exercise', () => loadExercise().then((m) => void (exerciseModule = m)), state, errors);
        return;
      }
      // The figure explores the same state meanwhile, and says why it is not the exercise.
      errors.push({ param: 'mode', message: `mode: the exercise could not be loaded (${why}); showing the figure, the next change tries again` });
    }
    const mounting = !this.#figure || !this.#layout || this.#exercise !== null || !layoutsEqual(layout, this.#layout) || (this.#withoutMenus && loadedMenus());
    // A figure is built with what its first drawing shows: its menus, and the math of a scheme beyond the lecture's
    // (natural, B-spline, another rule, a cycle, compare=), both loaded at once. A figure already built loads a scheme itself.
    const menusMissing = wantsMenus && !loadedMenus();
    const need = mounting && !schemesLoaded() ? stateSchemesNeed(state) : null;
    if (menusMissing || need !== null) {
      const why = failure('figure');
      if (why === null) {
        this.#waitFor('figure', () => Promise.all([menusMissing && loadMenus(), need !== null && loadSchemes()]), need === null ? state : null, errors);
        return;
      }
      if (menusMissing) errors.push({ param: 'controls', message: `controls: the toolbar and the Views group could not be loaded (${why}); showing the figure without them, the next change tries again` });
      if (need !== null && !schemesLoaded()) {
        errors.push({ param: need.on, message: `${need.on}: the code for ${need.words} could not be loaded (${why}); showing the ${previous ? 'last state' : 'worked example'}, the next change tries again` });
        state = previous ?? DEFAULT_STATE;
      }
    }
    try {
      if (!mounting && this.#figure) {
        if (!previous || !statesEqual(state, previous)) this.#figure.setState(state);
      } else {
        this.#mount(state, layout);
        this.#withoutMenus = wantsMenus && !loadedMenus();
      }
      this.#state = state;
    } catch (error) {
      // The parser should have caught it; if not, keep the last good figure and say why.
      errors.push({ param: 'keys', message: `keys: ${error instanceof Error ? error.message : String(error)}` });
      if (previous && this.#figure) this.#figure.setState(previous);
    }
    this.#showErrors(errors);
    if (previous && this.#state && !statesEqual(this.#state, previous)) this.#emit(this.#state, source);
  }

  /**
   * A state whose drawing needs a chunk that is not here yet (the exercise's, the menus'; the schemes,
   * to read it, then `state` is null): the figure shown so far (if any) follows the state, busy,
   * until the chunk has loaded or failed; then the state is drawn (a failure said in the figure).
   */
  #waitFor(part: Waited, load: () => Promise<unknown>, state: AppState | null, errors: readonly Problem[]): void {
    if (state) {
      if (this.#figure && this.#state && !statesEqual(state, this.#state)) this.#figure.setState(state);
      this.#state = state;
    }
    this.#showErrors(errors);
    if (this.#loading) return;
    this.#loading = true;
    this.#container.setAttribute('aria-busy', 'true');
    const settled = (why: string | null) => {
      this.#loading = false;
      this.#container.removeAttribute('aria-busy');
      if (why !== null) this.#failed.set(part, why);
      if (this.isConnected) this.#sync('attribute');
    };
    load().then(
      () => settled(null),
      (e: unknown) => settled(loadFailure(e)),
    );
  }

  /** Exercise mode: the exercise is mounted again when its set, its state or the height changes (answers are kept per set). */
  #syncExercise({ mountExercise, browserStorage }: ExerciseModule, state: AppState, set: ExerciseSet | null, layout: Layout<PanelName>): void {
    const signature = JSON.stringify([set, set ? null : serializeState(state), layout.height ?? null]);
    this.#state = state;
    if (this.#figure && this.#exercise === signature) return;
    const old = this.#figure;
    const view = mountExercise(this.#container, {
      set,
      state,
      storage: browserStorage(window),
      height: layout.height,
      deferDraw: true,
      onAnswer: (detail) => this.dispatchEvent(new CustomEvent<SplineAnswerDetail>('spline-answer', { bubbles: true, composed: true, detail })),
      onComplete: (detail) => this.dispatchEvent(new CustomEvent<SplineExerciseCompleteDetail>('spline-exercise-complete', { bubbles: true, composed: true, detail })),
    });
    old?.destroy();
    drawSoon(view.figure);
    this.#figure = view.figure;
    this.#layout = layout;
    this.#exercise = signature;
  }

  #mount(state: AppState, layout: Layout<PanelName>): void {
    const old = this.#figure;
    const figure = mountFigure(this.#container, state, {
      panels: layout.panels,
      editable: layout.editable,
      height: layout.height,
      onChange: (next) => this.#userChange(next),
      deferDraw: true,
      loadViews,
    });
    old?.destroy();
    drawSoon(figure);
    this.#figure = figure;
    this.#layout = layout;
    this.#exercise = null;
  }

  #showErrors(errors: readonly Problem[]): void {
    const changed = errors.map((e) => e.message).join('\n') !== this.#errors.map((e) => e.message).join('\n');
    this.#errors = errors;
    this.#figure?.showErrors(errors);
    if (changed && errors.length > 0) {
      this.dispatchEvent(new CustomEvent<SplineErrorDetail>('spline-error', { bubbles: true, composed: true, detail: { errors } }));
    }
  }

  /** A drag, key press or table edit: write the new state back to the attributes, then tell the page. */
  #userChange(state: AppState): void {
    if (this.#state && statesEqual(state, this.#state)) return;
    this.#state = state;
    this.#writing = true;
    try {
      for (const [name, value] of attributesFor(state, (n) => this.hasAttribute(n))) {
        if (this.getAttribute(name) !== value) this.#set(name, value);
      }
    } finally {
      this.#writing = false;
    }
    this.#showErrors(layoutOf(this).errors);
    this.#emit(state, 'user');
  }

  #emit(state: AppState, source: SplineChangeDetail['source']): void {
    const { options } = splineInput(state);
    const detail: SplineChangeDetail = { keys: keysOf(state), options, t: state.t, step: state.step, source };
    this.dispatchEvent(new CustomEvent<SplineChangeDetail>('spline-change', { bubbles: true, composed: true, detail }));
  }
}
