import '../view/figure.css';
import './demo.css';
import './share.css';
import { mountFigure } from '../view/figure';
import { loadLateCards, provideLateCards, provideLateRows } from '../view/steps/late';
import { provideKeyTable } from '../view/late-table';
import { provideKeymap } from '../view/late-keymap';
import { provideHandleControls } from '../view/plot/late-handles';
import { provideInteraction } from '../view/late-interact';
import { provideEdits } from '../view/late-edits';
import * as menus from '../view/menus';
import { provideMenus } from '../view/late-menus';
import { provideSchemes, withSchemes } from '../view/schemes';
import { requireStateSchemes } from '../model/schemes';
import { button as kitButton } from '../view/kit/dom';
import { loadFailure, nextTask } from '../view/kit/part';
import { EXERCISE_PARAMS } from '../model/exercise/param-names';
import { PRESETS } from '../model/presets';
import { shareButton } from './share-button';
import { DEFAULT_STATE, type AppState } from '../model/state';

/** The lecture demo: the figure with every panel, the state mirrored in the URL. */
const host = document.querySelector<HTMLElement>('#demo')!;
const actions = document.querySelector<HTMLElement>('.demo-actions')!;
const params = new URLSearchParams(location.search);
// The math's schemes beyond the lecture's come as a chunk, when a state first asks for one; the
// first render waits for it only when the URL does (?interpolation=natural, compare=b-spline, …).
provideSchemes(() => import('../spline/schemes'));
// Steps 2–4's cards and plot layers come as a chunk beside the first drawing (the worked example's first view is
// step 1's, linear); an address that names an exercise leaves them to the plot that asks (an exercise's cards are its own).
provideLateCards(() => import('../view/steps/late-cards'));
const lateCards = EXERCISE_PARAMS.some((name) => params.has(name)) ? null : loadLateCards();
// The address's reader and writer (model/parse.ts) are a chunk too: the worked example's bare address
// needs neither until a change is written to it.
// A key's own fields' reader comes with it (it registers itself as it loads).
const loadParse = () => Promise.all([import('../model/parse'), import('../model/key-fields-reader')]).then(([m]) => m);
let serialize: ((s: AppState) => string) | null = null;
/** The worked example, and why the address's wish could not be met, in words. */
const lectureBecause = (why: string) => ({ state: DEFAULT_STATE, errors: [{ param: 'address', message: `${why}; the figure shows the worked example. Reload to try again.` }] });
async function readAddress(): Promise<{ state: AppState; errors: readonly { param: string; message: string }[] }> {
  if ([...params.keys()].length === 0) return { state: DEFAULT_STATE, errors: [] };
  let parse: Awaited<ReturnType<typeof loadParse>>;
  try {
    parse = await loadParse();
  } catch (e) {
    return lectureBecause(`This address could not be read: its code could not be loaded (${loadFailure(e)})`);
  }
  serialize = parse.serializeState;
  return withSchemes(() => {
    const parsed = parse.parseState((name) => params.get(name));
    requireStateSchemes(parsed.state);
    return parsed;
  }).catch((e: unknown) =>
    // The chunk did not come (offline without the cache).
    lectureBecause(`This address asks for a scheme whose code could not be loaded (${loadFailure(e)})`),
  );
}
const { state, errors } = await readAddress();
// The mode and exercise set's reader comes with an address that names one (a chunk): a first visit explores.
const page = EXERCISE_PARAMS.some((name) => params.has(name))
  ? await import('../model/exercise/from-state')
    .then((m) => m.parseExerciseParams((name) => params.get(name), state))
    .catch((e: unknown) => ({ mode: 'explore' as const, set: null, errors: [{ param: 'mode', message: `mode: the exercise could not be loaded (${loadFailure(e)}); showing the figure. Reload to try again.` }] }))
  : { mode: 'explore' as const, set: null, errors: [] };
/** Exercise mode (issue 13): the figure asks each step before it shows it; nothing on the page edits it. */
const exercising = page.mode === 'exercise';
/** Worksheet mode: the exercises as a print layout, the answer key on a page of its own. */
const worksheet = page.mode === 'worksheet';

/**
 * <html data-url> says whether the address holds the state shown ("current") or a write of it
 * is still to come ("pending": a held pointer, a long URL's pause). Whoever copies the address
 * (a test opening it in a second page, a bookmarking script) waits for "current": a fixed wait
 * races the pause, which a loaded machine stretches.
 */
function markUrl(url: 'current' | 'pending'): void {
  document.documentElement.dataset.url = url;
}
markUrl('current');

/**
 * The URL follows every change, but history.replaceState is not free: a few ms for a short URL,
 * tens to hundreds of ms for the ~100 KB URL of 10,000 keys, and Chromium throttles it. So:
 * during a pointer gesture (a drag on the plot or the slider) it is written once, when the
 * pointer is released; a long URL is written when changes pause for URL_PAUSE ms; a short one
 * at once (a click, a key press, typing).
 */
const URL_PAUSE = 300;
const LONG_URL = 4096;
let pointers = 0;
let pending: AppState | null = null;
let urlTimer = 0;
function flushUrl(): void {
  window.clearTimeout(urlTimer);
  urlTimer = 0;
  // The first write from a bare address waits for the writer's chunk; a failed load leaves the write pending for the next change.
  if (pending && !serialize) {
    loadParse().then((m) => {
      serialize = m.serializeState;
      flushUrl();
    }, () => undefined);
    return;
  }
  if (pending && serialize) history.replaceState(null, '', `${location.pathname}?${serialize(pending)}`);
  pending = null;
  markUrl('current');
}
function syncUrl(s: AppState): void {
  pending = s;
  markUrl('pending');
  window.clearTimeout(urlTimer);
  urlTimer = 0;
  // A held pointer whose release the page never sees (it left the window) still gets its URL after a pause.
  const long = s.keys.kind === 'explicit' ? s.keys.keys.length * 8 > LONG_URL : s.keys.values.length * 4 > LONG_URL;
  if (pointers > 0) urlTimer = window.setTimeout(flushUrl, 3 * URL_PAUSE);
  else if (long) urlTimer = window.setTimeout(flushUrl, URL_PAUSE);
  else flushUrl();
}
window.addEventListener('pointerdown', () => pointers++, true);
for (const type of ['pointerup', 'pointercancel'] as const) {
  window.addEventListener(type, () => {
    pointers = Math.max(0, pointers - 1);
    if (pointers === 0 && pending) flushUrl();
  }, true);
}
document.addEventListener('visibilitychange', () => {
  if (document.visibilityState === 'hidden') flushUrl();
});

// Exercise and worksheet pages load their code when asked for (a chunk each): exploring, the first
// view, never waits for it.
const loadViews = () => import('../view/why/views');
// The toolbar and the Views group, which the demo always shows: in its first load.
provideMenus(menus);
// Likewise the step rows of the rules and schemes beyond the lecture's two, and the tangent sliders:
// loaded the first time a state needs them (their place aria-busy until then).
provideLateRows(() => import('../view/steps/late-rows'));
menus.provideTangentSliders(() => import('../view/tangent-control'));
// The key table, below the plot: its chunk comes while the plot is drawn, its rows a task after (aria-busy until then).
provideKeyTable(() => import('../view/table'));
// The "?" list likewise, hidden until asked for (a "?" before it is there opens it when it comes).
provideKeymap(() => import('../view/keymap'));
// The b1/b2 controls, which Catmull-Rom shows from step 3 on: loaded the first time a state shows them.
provideHandleControls(() => import('../view/plot/handle-drag'));
// The keys' pointer and keyboard handles and the t line's drag (with d3-drag): the first view is a drawing, they come a task after it.
provideInteraction(() => import('../view/interact'));
// The edits (what a key drag, a button or a menu asks of the state) come with them: a first view changes nothing.
provideEdits(() => import('../model/intent'));
// An address on another step draws its card at the first view, as step 1's is: it waits for them (a failed load: the card says why).
// So do Catmull-Rom's and a B-spline's, whose handles and control polygon on the plot come with them.
if (!worksheet && !exercising && (state.step !== 1 || state.interpolation === 'catmull-rom' || state.interpolation === 'b-spline')) await (lateCards ?? loadLateCards()).catch(() => undefined);
// The figure is built in a task of its own, not in the one that ran the page's code: two shorter
// tasks rather than one long one, and the page's own text painted first (Lighthouse's FCP and LCP
// 0.1 and 0.17 s sooner; BENCHMARKS.md, issue 12's tenth stop).
await nextTask(window);
const figures = worksheet
  ? (await import('../view/exercise/worksheet')).mountWorksheet(host, page.set, state)
  : exercising
    ? [await import('../view/exercise/session').then((m) => m.mountExercise(host, { set: page.set, state, storage: m.browserStorage(window) }).figure)]
    : [
        mountFigure(host, state, {
          panels: ['toolbar', 'views', 'steps', 'table'],
          editable: true,
          onChange: syncUrl,
          // A chunk of their own: a first visit does not download the six why views most pages never show.
          loadViews,
        }),
      ];
const figure = figures[0]!;
figure.showErrors([...errors, ...page.errors]);
// The figure is drawn (mountFigure renders synchronously; a long key table's later rows follow, aria-busy
// until then); npm run bench:ui reads this.
performance.mark('figure-ready');

const button = (text: string, title: string, on: () => void) => kitButton(text, title, on, '');

// Presets
const presetLabel = document.createElement('label');
presetLabel.textContent = 'Preset';
const presets = document.createElement('select');
presets.dataset.control = 'preset';
const placeholder = document.createElement('option');
placeholder.value = '';
placeholder.textContent = 'Choose…';
presets.append(placeholder);
for (const p of PRESETS) {
  const o = document.createElement('option');
  o.value = p.id;
  o.textContent = p.label;
  presets.append(o);
}
presets.addEventListener('change', () => {
  const preset = PRESETS.find((p) => p.id === presets.value);
  if (!preset) return;
  // One undoable change (the URL follows through onChange): Undo brings the lecturer's own keys back.
  figure.load(preset.state);
  figure.showErrors([]);
});
presetLabel.append(presets);

// Theme: follows prefers-color-scheme until the user picks one.
const dark = matchMedia('(prefers-color-scheme: dark)');
const themeButton = button('', 'Switch between light and dark', () => {
  const current = document.documentElement.dataset.theme ?? (dark.matches ? 'dark' : 'light');
  setTheme(current === 'dark' ? 'light' : 'dark');
});
themeButton.dataset.control = 'theme';
function setTheme(theme: 'light' | 'dark'): void {
  document.documentElement.dataset.theme = theme;
  for (const f of figures) f.root.dataset.theme = theme;
  labelTheme();
}
function labelTheme(): void {
  const current = document.documentElement.dataset.theme ?? (dark.matches ? 'dark' : 'light');
  themeButton.textContent = current === 'dark' ? '☀ Light' : '☾ Dark';
}
dark.addEventListener('change', labelTheme);
labelTheme();

// Present mode: fullscreen where allowed, the figure alone and bigger. The button says how to leave it.
const presenter = button('Present', 'Present mode: fullscreen, the plot and the steps only', () => present(!presenting()));
presenter.dataset.control = 'present';
const presenting = () => document.documentElement.classList.contains('presenting');
function present(on: boolean): void {
  document.documentElement.classList.toggle('presenting', on);
  // Its name says what it does next (so no aria-pressed beside it); the on-state shows in its colour too.
  presenter.dataset.on = String(on);
  const cross = document.createElement('span');
  cross.setAttribute('aria-hidden', 'true');
  cross.textContent = '✕ ';
  presenter.replaceChildren(...(on ? [cross, 'Exit Present'] : ['Present']));
  if (on && document.documentElement.requestFullscreen) document.documentElement.requestFullscreen().catch(() => undefined);
  if (!on && document.fullscreenElement) document.exitFullscreen().catch(() => undefined);
  figure.present(on);
}
document.addEventListener('fullscreenchange', () => {
  // Esc leaves fullscreen; Present mode goes with it.
  if (!document.fullscreenElement && presenting()) present(false);
});
// Where fullscreen was refused (an iframe, a browser that asks), Esc still leaves Present mode.
document.addEventListener('keydown', (e) => {
  if (e.key === 'Escape' && !e.defaultPrevented && presenting()) present(false);
});

// Export: its code comes with the first click (a chunk), as Share's does.
const exportFailed = (e: unknown) => figure.showErrors([{ param: 'export', message: `export: ${String(e)}` }]);
const exportSvg = button('⤓ SVG', 'Download the plot as SVG', () => {
  import('../view/export')
    .then(({ download, serializePlot }) => download(document, 'spline-lookup.svg', new Blob([serializePlot(figure.plot)], { type: 'image/svg+xml' })))
    .catch(exportFailed);
});
const exportPng = button('⤓ PNG', 'Download the plot as PNG', () => {
  import('../view/export')
    .then(({ download, plotToPng }) => plotToPng(figure.plot).then((blob) => download(document, 'spline-lookup.png', blob)))
    .catch(exportFailed);
});
exportSvg.dataset.control = 'export-svg';
exportPng.dataset.control = 'export-png';
// An exercise keeps its keys (no presets), and Share would hand out the answers (its test case).
if (worksheet) {
  const print = button('Print', 'Print the worksheet, the answer key on a page of its own', () => window.print());
  print.dataset.control = 'print';
  actions.append(themeButton, print);
  document.documentElement.classList.add('worksheet');
  document.querySelector('.demo-footer p')?.replaceChildren('Print this page: the exercises with room for the four steps, then the answer key on a page of its own.');
} else if (exercising) {
  actions.append(themeButton, exportSvg, exportPng);
  // The footer's help is for exploring (drag t, edit keys); say what this page is for instead.
  document.querySelector('.demo-footer p')?.replaceChildren(
    'Answer each step, then press Enter or Check; Hint gives a first hint, then the formula, then shows the answer. ' +
      'Answers stay in this browser until Start over.',
  );
} else {
  actions.append(presetLabel, themeButton, presenter, exportSvg, exportPng);
  // The dialog's code (and the test-case writer it uses) comes at the first click.
  const share = shareButton();
  actions.append(share);
  share.addEventListener(
    'click',
    () => {
      import('./share')
        .then(({ mountShareDialog }) => mountShareDialog(actions, () => figure.getState(), undefined, share).open())
        .catch((e: unknown) => figure.showErrors([{ param: 'share', message: `share: ${String(e)}` }]));
    },
    { once: true },
  );
}

// Keys pressed with nothing focused go to the figure (Ctrl+Z, ←/→, Space, ?).
document.addEventListener('keydown', (e) => {
  if (e.target === document.body || e.target === document.documentElement) figure.handleKey(e);
});

// Offline in the lecture hall: the demo, and only the demo, registers the service worker, after
// the first render and from a chunk of its own.
void import('./offline').then((m) => m.registerOffline());
