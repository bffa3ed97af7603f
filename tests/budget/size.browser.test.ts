import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';

/**
 * Page weight (issues 6 and 12): the demo's JavaScript and the embed (its entry and chunks, and the
 * one-file build) in gzip (level 9), math typesetting included, and the embed shipped fully minified.
 * Runs in the browser project, whose global setup has just built dist/ (the site, then the embed).
 */
const DIST = resolve(import.meta.dirname, '../../dist');
// Held against growth at today's sizes; issue 12's 45 KB (first load and embed) is met (eleventh stop, below). Lazy why
// views and Share brought the first load from 52.1 to 43.1 KB; then the math of issues 14 and 15
// (every tangent rule and per-key mode, natural splines, B-splines, cycles, matrices: +8.5 KB,
// which the figure's menus do not offer yet) and the exercise page's figure side (+4.6 KB) came
// in: 56.2 KB first, 78.2 KB with every chunk, 72.3 KB for the one-file embed. The way back: the
// figure loading a scheme's or rule's code when it is chosen, and the exercise cards with their page.
// Issue 13's marks of every diagnosed mistake on the plot (u, control points, p) and the element's
// mode/exercise/level/count properties: measured +0.1 KB first load (the label placer's part; the
// layers come with the exercise's chunk), +1.0 KB with every chunk (78.2 → 79.15 KB) and +1.0 KB
// for the embed (72.3 → 73.28 KB); the budgets below rose by that.
// Issue 14's figure side (fig14) then measured +5.1 KB first (61.3), +5.0 all (83.2), +5.0 embed
// (77.3): every rule in the parser and the toolbar with its sliders, step 3's rule rows
// (tangent-rows.ts, the largest part), the key table's mode and handle columns, per-key modes in
// the keys syntax and their edits. Budgets at those sizes rounded up to 0.1 KB. The way back: step
// 3's rule rows and the key-mode edits as a chunk loaded when a rule other than the lecture's two
// (or a key's own mode) is first shown.
// Issue 15's figure side (fig15) then measured 63.2 KB first (+7.0: the step rows of natural's
// system, the de Boor conversion, the cycle wrap and the solve table, the drag shading, the control
// polygon, the ends menu, compare= in the parser and scene), 88.3 KB with every chunk (+10.1: the
// matrix and compare views in the lazy chunk) and 82.1 KB embed: the budgets are those sizes. The
// way back is the same: the step rows of natural, B-spline and cycles loaded with their scheme.
// Each branch measured its own growth against the same base; merged, the three measured 69.5 KB
// first load, 95.5 KB with every chunk and 89.2 KB embed (the tangent rules' and the schemes' step
// rows, the sliders, the ends menu and compare= all load first): the budgets are those sizes.
// Then the merge's own fixes (the options checked together, the exercises' scope check in the
// parser, the overshoot labels' placement, the card patcher's copies) measured 70.1 KB first load
// and 90.0 KB embed, 96.7 KB with every chunk.
// Issue 14's handle drags (s4-handles) measured +2.7 KB first load (72.71), +2.6 with every chunk
// (99.32) and +2.8 embed (92.85, with the cards' infix + and −): the b1/b2 controls
// (plot/handle-drag.ts, handle-keys.ts), the handle edits and intents in the model, the table's
// slopes field, seven keymap lines. A dynamic
// import of the controls cut the first load but split the one-file embed (interact.ts is shared),
// so they load first; the way back is a loader passed in as the why-views' is.
// Issue 12 (s4-size): the step rows of the rules and schemes beyond the lecture's two (tangent,
// natural, B-spline, cycle, solve: steps/late.ts), the tangent sliders, the export and the service
// worker's registration load when first needed, the exercise set limits left the generator, and
// the first load is one chunk rather than ten (vite.config.ts), and why/index.ts no longer keeps
// why/common.ts in it by a type import: measured 60.71 KB first load, 96.16 KB with every chunk
// (-0.6 KB: one chunk compresses better than ten, less the small lazy chunks' own headers and the
// code that loads and waits for them, and says so when a load fails); the one-file embed, which
// bundles all of it, 90.94 KB (+0.9: that same loading code). Budgets: those, rounded up to 0.1 KB.
// The 45 KB targets are still open: the math's rules and schemes loaded with their state is next.
// s4-why (the why-views follow every rule and scheme; compare in the Views group) measured 70.6 KB
// first load (+0.5: the compare toggle and its picker, which a first visit shows, and the scene's
// `cubic`), 97.2 KB embed (+7.1: the slope derivation for eleven rules and schemes, the gallery's
// and the derivative plot's words, all bundled in the element) and 103.4 KB with every chunk (+6.7:
// the same code in the lazy why-views chunk).
// All three merged, and the merge's fixes (the B-spline's piece label, Compare's picker closing on a
// press outside; `npx vitest run tests/budget` after `npm run build`): 65.2 KB first load, 107.0 KB
// with every chunk, 101.8 KB embed (each just above the printed tenth). Budgets: 0.2 KB above.
// Issue 12's 45 KB targets are open: the math's rules and schemes by a registry, and the embed's
// lazy parts as files beside it, are the way there.
// Issue 12 (s5-embed): dist/spline-lookup.js loads the parts most figures never show (the why views,
// the late step rows, the tangent sliders, the exercise: src/embed/parts.ts) as chunks from
// dist/spline-lookup/ beside it, and dist/spline-lookup.single.js bundles them, for a page that can
// hold one file only. Measured: 69.30 KB entry (what the first render loads: no chunk), 105.33 KB with
// every chunk (the chunks 36.03 KB), 102.67 KB the one file (+0.8 KB over the one file before it:
// the element's wait for the exercise's chunk, and the parts' module objects). Budgets: those,
// rounded up to 0.1 KB. The 45 KB target for the entry is open: it is the core the demo loads first
// (65 KB), with the element and the figure's CSS.
// Issue 12 (s5-registry): the math's schemes beyond the lecture's (natural, B-spline, the other tangent
// rules, the keys' own fields and weights, the cycles: spline/schemes.ts) register when a state first
// needs them, as a chunk; the matrix forms come with the views and the schemes, compare's measures with
// its view. Measured 58.84 KB first load (65.2 before, same command; the demo's message for a chunk
// that did not come at its first render included), 109.77 KB with every chunk (+2.8: the chunks' own
// headers and imports, and the loading code) and 103.64 KB embed (+1.8: it bundles the schemes as
// before, plus the registry and the code that waits for it). Budgets: those, rounded up.
// Both merged (s5-embed's parts list gives the element the schemes as a chunk too; `npm run build &&
// npx vitest run tests/budget`): 58.97 KB demo first load, 109.34 KB with every chunk; 62.81 KB
// spline-lookup.js, 108.27 KB with its chunks; 104.91 KB the one file; 65.29 KB embed.html's first load.
// Issue 16's fourth stop (s5-perf16: step 1's walk for sorted lookups, sample's and sampleRange's
// walk, the sparse grid behind the even guess): +0.3 KB on each, measured 65.6 / 107.3 / 102.2 KB
// against 65.3 / 107.0 / 101.9 for the same build with its base's src/spline. Budgets 0.1 KB above.
// Merged with the above (same command): 59.29 / 109.68 KB demo, 63.12 / 108.58 KB spline-lookup.js,
// 105.22 KB the one file, 65.61 KB embed.html's first load; budgets those, rounded up.
// s5-lazyview: the key table (table.ts) and the "?" list (keymap.ts) out of the first load, built a
// task after the first paint: 62.92 KB first load (65.26 before, the same build), 108.67 KB with every
// chunk (+1.6: two chunks and their small re-export files, and the stand-ins that wait for them) and
// 102.55 KB embed (+0.7: the stand-ins and the loader, all bundled). Budgets at those sizes, rounded up.
// Merged with the above (same command; the element's table and "?" list chunks in parts.ts): 56.92 /
// 111.16 KB demo, 60.73 / 110.02 KB spline-lookup.js, 105.91 KB the one file, 63.27 KB embed.html.
// Issue 16's fifth stop (s6-perf16: the end keys in evaluate, the walk behind a flag, the even guess
// for jitter, capped knots, the carried tangent term, the fields noted in the key table's pass) measured
// against its base's build, gzip -9: the app chunk +188 B (first load 56.89 → 57.08 KB, embed.html
// 63.26 → 63.44), spline-lookup.js +168 B (60.66 → 60.82), the one file +128 B (105.86 → 105.99).
// Budgets those, rounded up to 0.1 KB.
// s6-tbt: the first render in two tasks (figure.ts, steps/panel.ts) and dist/spline-lookup.js's CSS as
// a file beside it: 57.04 KB demo first load (+0.12), 111.22 KB with every chunk (+0.06), 55.77 KB spline-lookup.js (−4.96: the CSS out,
// 5.10 KB on its own, the code that fetches it and defines the element after it in), 105.01 KB with
// its chunks, 106.16 KB the one file (+0.25) and 63.57 KB embed.html (+0.30: the first view's split and
// the properties set before the element was defined). Budgets: those, rounded up to 0.1 KB.
// Both merged (`npm run build && npx vitest run tests/budget`): 57.22 / 111.38 KB demo, 55.93 / 105.19
// KB spline-lookup.js (its CSS 5.10), 106.32 KB the one file, 63.74 KB embed.html; budgets those, rounded up.
// s6-first (issue 12; `npm run build && npx vitest run tests/budget`, main at faac024 measured 56.88 /
// 111.13 demo, 60.68 spline-lookup.js, 105.85 the one file, 63.23 embed.html): Vite's preload helper
// gone (-0.9 first load: modulePreload's polyfill off keeps it, vitejs/vite#13952, and the lazy chunks
// import only the first-load chunk), the b1/b2 controls loaded the first time a state shows them
// (-0.9), the mode and exercise set's reader with an address that names one (-0.5), and a key's own
// edits with the table, the handles or the sliders, their only emitters (-1.2): 53.42 / 112.27 KB demo
// (+1.1 with every chunk: four more chunks' headers and imports, and the code that waits for them),
// 58.69 / 111.46 KB spline-lookup.js, 106.61 KB the one file (+0.8: it bundles the parts and the
// loaders beside them), 60.87 KB embed.html. Compare's picker as a chunk measured no gain (54.56 →
// 54.59: its entries and labels stay for the parser and the scene) and was left in. Budgets: those, rounded up.
// All three merged (same command): 53.70 / 112.53 KB demo, 53.93 / 106.72 KB spline-lookup.js (its CSS
// beside it 5.10), 107.05 KB the one file, 61.31 KB embed.html; budgets those, rounded up.
// s6-build16 (issue 16: construction's grid and guess found from the last knot's and bucket's place, not
// in passes over every key; same command): 53.87 / 112.75 KB demo (the app chunk +173 B), 54.08 / 106.87 KB
// spline-lookup.js, 107.22 KB the one file, 61.49 KB embed.html; budgets those, rounded up.
// s7-size (issue 12; same command, main at 5e3fc59 measured 53.84 / 112.73 demo, 54.06 / 106.85
// spline-lookup.js, 107.19 the one file, 61.46 embed.html): the keys' pointer and keyboard handles and
// the t line's drag (interact.ts with d3-drag and d3-dispatch: view/late-interact.ts) loaded while the
// first view is drawn, built a task after its paint as before: 51.37 / 113.60 KB demo (+0.9 with every
// chunk: the chunk's header and imports, the stand-in and its message), 51.56 / 107.48 KB
// spline-lookup.js, 107.48 KB the one file (+0.3: the stand-in, bundled), 59.00 KB embed.html. Budgets:
// those, rounded up to 0.1 KB. The 45 KB targets are still open (see BENCHMARKS.md, seventh stop).
// The labels kept off the dashed lines outside the keys (s7, same command, before s7-size): 54.00 / 112.92
// KB demo, 54.21 / 107.00 KB spline-lookup.js, 107.38 KB the one file, 61.62 KB embed.html (+0.16 each).
// Both merged, with s7-perf16's inline clamp in evaluate (same command): 51.59 / 113.79 KB demo, 51.77 /
// 107.90 KB spline-lookup.js, 107.74 KB the one file, 59.22 KB embed.html; budgets those, rounded up.
// s8-size (issue 12; same command, main at 2a05c9c measured 51.65 / 113.88 demo, 51.85 / 107.98 spline-lookup.js,
// 107.79 the one file, 59.25 embed.html, each over its budget by the font stack's bytes): the cards of steps 2–4
// (compute-u.ts, control-points.ts, interpolate.ts: steps/late-cards.ts) as a chunk loaded beside the first view,
// which fills step 1's card alone: 50.10 / 114.60 KB demo (+0.7 with every chunk: the chunk's header and imports),
// 50.26 / 108.53 KB spline-lookup.js, 107.74 KB the one file, 57.68 KB embed.html. Budgets: those, rounded up.
// Then the why views' frame (which view goes where, made when first on: why/frame.ts) with the views' chunk, the
// first load keeping their two places and the load: 49.83 / 114.77 KB demo, 49.99 / 108.73 KB spline-lookup.js,
// 107.97 KB the one file (+0.2: the frame's own module), 57.41 KB embed.html. Budgets: those, rounded up.
// Then d3-array's bisectors, which the plot never calls (treeshake: bisector pure, property reads without side
// effects, in vite.config.ts and vite.embed.config.ts): 49.55 / 114.52 KB demo, 49.73 / 108.45 KB spline-lookup.js,
// 107.69 KB the one file, 57.14 KB embed.html. Budgets: those, rounded up. The 45 KB targets are still open.
// Merged into main with evaluate's kinds of times in their own methods (same command): 49.57 / 114.53 KB
// demo, 49.74 / 108.46 KB spline-lookup.js, 107.69 KB the one file, 57.15 KB embed.html: within those budgets.
// The step's words spoken when a late card's load fills it (s8): the one file 107.72 KB, its budget 107.8.
// The plot's layers of steps 2–4 and Catmull-Rom's handles (late-step-layers.ts, tangent-layers.ts) with the
// cards of steps 2–4 (ninth stop, same command): 48.67 / 115.08 KB demo, 48.84 / 109.27 KB spline-lookup.js
// (−0.90 first, +0.55 and +0.81 with every chunk: the chunk's imports, the plot's loader), 108.24 KB the one
// file (+0.52: the split modules and the loader, all bundled), 56.22 KB embed.html. Budgets: those, rounded up.
// Then the explicit records of five numbers (issue 16, same command): 48.68 / 115.11 KB demo, 48.85 / 109.28 KB
// spline-lookup.js, 108.27 KB the one file, 56.24 KB embed.html; the demo's budget with every chunk 115.2.
// The figure's note of a sentence said after the step's words (70ae30a): the demo's first load 49,874 B and the one
// file 110,902 B, a few bytes over; budgets 48.8 and 108.4.
// The edits (model/intent.ts with the state's changes, state-changes.ts) as a chunk that comes with the keys'
// handles, and the demo's address reader and writer (parse.ts, with tangent-params.ts and key-fields.ts) as a
// chunk that a bare address never waits for (tenth stop, same command): 45,351 B = 44.29 KB demo first load
// (−4.42), 117.52 KB with every chunk (+2.41: the new chunks' own imports and headers, the shared modules'
// facades, the loaders); 47.72 / 110.07 KB spline-lookup.js (−1.14 first, +0.79 all), 108.59 KB the one file
// (+0.29: the stand-ins, bundled), 56.10 KB embed.html. The demo's first load is under issue 12's 45 KB, its
// budget now; the others are those sizes rounded up. spline-lookup.js's 45 KB is still open: its first render
// reads its attributes, so it needs the reader the demo now leaves out.
// Eleventh stop (same command): what a default figure (the plot and the steps) never runs left the first load. The
// toolbar and the Views group (view/menus.ts: the element loads them beside its CSS when a figure's `controls` names
// them), a key handle's keys, a natural spline's drag shading and Play's loop (with the handles, interact.ts), the
// reader of keys' own fields (key-fields-reader.ts, with the schemes that check them), the exercises' scope check
// (with the exercise), a B-spline's control polygon (with the cards of steps 2–4), and the scene's slope, which
// nothing read. 43.48 KB demo first load (−0.81), 118.64 KB with every chunk (+1.12: the chunks' imports); 45,897 B =
// 44.82 KB spline-lookup.js (−2.90), 111.95 KB with its chunks (+1.88), 109.58 KB the one file (+0.99: the loaders
// and waits, bundled, and the element's waits for the schemes its first state or a key's own fields need, which were a
// blank figure), 54.99 KB embed.html. The element's budget is now issue 12's 45 KB; the others are those sizes rounded up.
// Twelfth stop (same command): spline.continuity()'s report moved to the schemes' chunk (only the why views and compare
// read it, and they load with the schemes), and the element's loading="lazy" (its observer, its custom state, its
// draw before printing). 43.00 KB demo first load (−0.48), 118.63 KB with every chunk; 44.64 KB spline-lookup.js
// (−0.18: −0.42 the report, +0.24 loading), 112.26 KB with its chunks (+0.31), 109.91 KB the one file (+0.33: loading),
// 54.76 KB embed.html. Then V8's compile hint, a first line on each file a page's first render runs
// (scripts/compile-hint.ts): about 30 B each; the demo's budget with every chunk 118.8. Then the schemes' need
// naming its option or the keys rather than the element reading them off its words: 118.83 KB and 112.32 KB with
// every chunk, budgets 118.9 and 112.4.
const DEMO_FIRST_BUDGET = 45 * 1024;
const DEMO_ALL_BUDGET = 118.9 * 1024;
const EMBED_BUDGET = 45 * 1024;
const EMBED_ALL_BUDGET = 112.4 * 1024;
const EMBED_CSS_BUDGET = 5.2 * 1024;
const EMBED_SINGLE_BUDGET = 110.0 * 1024;
// embed.html's module is the element too: with its parts as chunks, its first load fell from 108.88 KB
// (every part, and the rolldown runtime that wrapped them) to 71.66 KB: held there.
const EMBED_PAGE_FIRST_BUDGET = 55.0 * 1024;

/** Words only the cards of steps 2–4 hold (compute-u.ts, control-points.ts, interpolate.ts): they load beside the first view. */
const STEP_2_TO_4_WORDS = ['u is held at the start', 'stands in)', 'Clamp would hold'];

const gzip = (file: string) => gzipSync(readFileSync(file), { level: 9 }).length;
const kb = (bytes: number) => `${(bytes / 1024).toFixed(1)} KB`;

/** The relative .js paths a built module imports, statically or dynamically. */
function importsOf(file: string, dynamic: boolean): string[] {
  const code = readFileSync(file, 'utf8');
  // A minifier may write a dynamic import's path as a template literal.
  const pattern = dynamic ? /\bimport\s*\(\s*["'`](\.{1,2}\/[^"'`]+\.js)["'`]/g : /(?:\bfrom\s*|\bimport\s*)["'](\.{1,2}\/[^"']+\.js)["']/g;
  return [...code.matchAll(pattern)].map((m) => m[1]!);
}

/**
 * The .js files a page loads: its module scripts and modulepreloads and their static imports
 * (`first`), then what those import dynamically and everything that imports in turn (`later`).
 */
function scriptsOf(html: string): { first: string[]; later: string[] } {
  const page = readFileSync(html, 'utf8');
  const scripts = [...page.matchAll(/<script\b[^>]*\bsrc="([^"]+)"/g), ...page.matchAll(/<link\b[^>]*\brel="modulepreload"[^>]*\bhref="([^"]+)"/g)];
  return loadsOf(scripts.map((m) => resolve(dirname(html), m[1]!)).filter((f) => f.endsWith('.js')));
}

/** What `entries` load first (they and their static imports) and later (dynamic imports, and what those import). */
function loadsOf(entries: string[]): { first: string[]; later: string[] } {
  const found = new Set<string>();
  const first: string[] = [];
  const later: string[] = [];
  const add = (file: string, into: string[]) => {
    if (!found.has(file)) {
      found.add(file);
      into.push(file);
    }
  };
  const from = (file: string, dynamic: boolean) => importsOf(file, dynamic).map((ref) => resolve(dirname(file), ref));
  for (const file of entries) add(file, first);
  for (let k = 0; k < first.length; k++) for (const ref of from(first[k]!, false)) add(ref, first);
  for (const file of first) for (const ref of from(file, true)) add(ref, later);
  for (let k = 0; k < later.length; k++) for (const ref of [...from(later[k]!, false), ...from(later[k]!, true)]) add(ref, later);
  return { first, later };
}

describe('size budgets (gzip -9)', () => {
  it(`the demo's first load (index.html's scripts and their static imports) is at most ${kb(DEMO_FIRST_BUDGET)}, and with every chunk it may load later at most ${kb(DEMO_ALL_BUDGET)}`, () => {
    const { first, later } = scriptsOf(join(DIST, 'index.html'));
    expect(first.length).toBeGreaterThan(0);
    // The why views and the Share dialog are loaded when asked for.
    expect(later.length).toBeGreaterThanOrEqual(2);
    const sized = (files: string[]) => files.map((f) => ({ file: f.slice(DIST.length + 1), gzip: gzip(f) }));
    const sum = (files: { gzip: number }[]) => files.reduce((s, f) => s + f.gzip, 0);
    const [a, b] = [sized(first), sized(later)];
    const list = (files: typeof a) => files.map((s) => `${s.file} ${kb(s.gzip)}`).join(', ');
    console.log(`demo JS, first load: ${list(a)}; ${kb(sum(a))} gzip (budget ${kb(DEMO_FIRST_BUDGET)}); later: ${list(b)}; all ${kb(sum(a) + sum(b))} (budget ${kb(DEMO_ALL_BUDGET)})`);
    // What loads later is not in the first load: the why views, the late step rows, the cards of steps 2–4, the tangent
    // sliders, the key table, the "?" list, the keys' handles (with d3-drag), the edits (intent.ts, with the keys' changes), the b1/b2 controls, a key's own edits (which only those emit), the
    // exercise parameters' reader, Share, the export, the service worker's registration and the math's schemes
    // beyond the lecture's each have a chunk of their own.
    const name = (f: string) => f.slice(DIST.length + 1).replace(/^assets\//, '').replace(/-[\w-]{8}\.js$/, '');
    const firstNames = a.map((f) => name(join(DIST, f.file)));
    for (const lazy of ['views', 'late-rows', 'late-cards', 'tangent-control', 'table', 'keymap', 'interact', 'intent', 'handle-drag', 'key-intents', 'params', 'share', 'export', 'offline', 'schemes']) {
      expect(b.map((f) => name(join(DIST, f.file))), lazy).toContain(lazy);
      expect(firstNames, lazy).not.toContain(lazy);
    }
    // Their code, not only a file's name: words only table.ts, keymap.ts, handle-drag.ts, handle-intents.ts, state-changes.ts,
    // exercise/from-state.ts, interact.ts and the cards of steps 2–4 hold are not in the first load (nor d3-drag's).
    const firstCode = first.map((f) => readFileSync(f, 'utf8')).join('\n');
    for (const words of ['Keys table (scrolls sideways', 'show / hide this list', 'Alt with left and right its weight', 'expected "in; out" (slopes', 'is for exploring', 'Shift for bigger steps', 'touch-action', 'uniform key times follow from t0 and dt', ...STEP_2_TO_4_WORDS]) expect(firstCode, words).not.toContain(words);
    // Nor Vite's preload helper (it asks whether the browser knows modulepreload): a lazy chunk's import is the import alone.
    expect(firstCode, 'the preload helper').not.toMatch(/relList/);
    expect(sum(a)).toBeLessThanOrEqual(DEMO_FIRST_BUDGET);
    expect(sum(a) + sum(b)).toBeLessThanOrEqual(DEMO_ALL_BUDGET);
  });

  it(`embed.html's first load is at most ${kb(EMBED_PAGE_FIRST_BUDGET)}: the element's parts load when first needed`, () => {
    const { first } = scriptsOf(join(DIST, 'embed.html'));
    const size = first.reduce((sum, f) => sum + gzip(f), 0);
    console.log(`embed.html JS, first load: ${first.map((f) => `${f.slice(DIST.length + 1)} ${kb(gzip(f))}`).join(', ')}; ${kb(size)} (budget ${kb(EMBED_PAGE_FIRST_BUDGET)})`);
    const name = (f: string) => f.slice(DIST.length + 1).replace(/^assets\//, '').replace(/-[\w-]{8}\.js$/, '');
    for (const lazy of ['views', 'late-rows', 'late-cards', 'tangent-control', 'session', 'schemes', 'table', 'keymap', 'interact', 'intent', 'handle-drag']) expect(first.map(name), lazy).not.toContain(lazy);
    expect(size).toBeLessThanOrEqual(EMBED_PAGE_FIRST_BUDGET);
  });

  const EMBED = join(DIST, 'spline-lookup.js');
  const CHUNKS = join(DIST, 'spline-lookup');
  const SINGLE = join(DIST, 'spline-lookup.single.js');

  it(`dist/spline-lookup.js is at most ${kb(EMBED_BUDGET)}, and with every chunk it may load from dist/spline-lookup/ at most ${kb(EMBED_ALL_BUDGET)}`, () => {
    const { first, later } = loadsOf([EMBED]);
    const sizes = later.map((f) => `${f.slice(CHUNKS.length + 1)} ${kb(gzip(f))}`).join(', ');
    const all = [...first, ...later].reduce((sum, f) => sum + gzip(f), 0);
    console.log(`dist/spline-lookup.js: ${kb(gzip(EMBED))} gzip (budget ${kb(EMBED_BUDGET)}); later: ${sizes}; all ${kb(all)} (budget ${kb(EMBED_ALL_BUDGET)})`);
    expect(first).toEqual([EMBED]);
    for (const words of STEP_2_TO_4_WORDS) expect(readFileSync(EMBED, 'utf8'), words).not.toContain(words);
    expect(gzip(EMBED)).toBeLessThanOrEqual(EMBED_BUDGET);
    expect(all).toBeLessThanOrEqual(EMBED_ALL_BUDGET);
  });

  it('dist/spline-lookup.js statically imports nothing (its first render needs no chunk); it and its chunks import only files in dist/spline-lookup/, and the entry, that exist', () => {
    expect(importsOf(EMBED, false)).toEqual([]);
    const chunks = readdirSync(CHUNKS).filter((f) => f.endsWith('.js')).map((f) => join(CHUNKS, f));
    const dynamic = importsOf(EMBED, true).map((ref) => resolve(DIST, ref));
    // Each part of parts.ts is a chunk of its own, loaded when first needed.
    const name = (f: string) => f.slice(CHUNKS.length + 1).replace(/-[\w-]{8}\.js$/, '');
    expect(dynamic.map(name).sort()).toEqual(['handle-drag', 'intent', 'interact', 'key-fields-load', 'keymap', 'late-cards', 'late-rows', 'menus', 'schemes', 'session', 'table', 'tangent-control', 'views']);
    for (const file of [EMBED, ...chunks]) {
      for (const ref of [...importsOf(file, false), ...importsOf(file, true)]) {
        const target = resolve(dirname(file), ref);
        expect(target === EMBED || dirname(target) === CHUNKS, `${file}: ${ref}`).toBe(true);
        expect(existsSync(target), `${file}: ${ref}`).toBe(true);
      }
    }
    // Every chunk in the folder is one the entry can reach: none is left over from another build.
    expect(loadsOf([EMBED]).later.sort()).toEqual(chunks.sort());
  });

  it(`dist/spline-lookup.js fetches its CSS, at most ${kb(EMBED_CSS_BUDGET)}, from the one .css file in dist/spline-lookup/, named by its hash; the one-file build has the CSS inside`, () => {
    const code = readFileSync(EMBED, 'utf8');
    const css = readdirSync(CHUNKS).filter((f) => f.endsWith('.css'));
    expect(css).toEqual([expect.stringMatching(/^spline-lookup-[\w-]{8}\.css$/)]);
    const [file] = css as [string];
    // The entry names the file relative to itself (new URL(…, import.meta.url)), and nothing else of the CSS.
    expect(code.match(/["'`][^"'`]*\.css["'`]/g)?.map((q) => q.slice(1, -1))).toEqual([`./spline-lookup/${file}`]);
    const sheet = readFileSync(join(CHUNKS, file), 'utf8');
    // The figure's rules and the element's frame, minified; none of them in the script.
    for (const rule of ['.sl-figure .sl-card{', ':host{min-width:0', '.sl-embed{all:initial']) {
      expect(sheet, rule).toContain(rule);
      expect(code, rule).not.toContain(rule);
      expect(readFileSync(SINGLE, 'utf8'), rule).toContain(rule);
    }
    expect(sheet.split('\n').length).toBeLessThan(5);
    const size = gzip(join(CHUNKS, file));
    console.log(`dist/spline-lookup/${file}: ${kb(size)} gzip (budget ${kb(EMBED_CSS_BUDGET)}); with the entry, the first render's ${kb(size + gzip(EMBED))}`);
    expect(size).toBeLessThanOrEqual(EMBED_CSS_BUDGET);
  });

  it(`dist/spline-lookup.single.js is at most ${kb(EMBED_SINGLE_BUDGET)}`, () => {
    const size = gzip(SINGLE);
    console.log(`dist/spline-lookup.single.js: ${kb(size)} gzip (budget ${kb(EMBED_SINGLE_BUDGET)})`);
    expect(size).toBeLessThanOrEqual(EMBED_SINGLE_BUDGET);
  });

  it('dist/spline-lookup.single.js is one file: it imports nothing beside it', () => {
    const code = readFileSync(SINGLE, 'utf8');
    // A static or dynamic import of a path (its messages say "from `…`" in words, never a path).
    expect(code.match(/(?:\bfrom|\bimport)\s*\(?\s*["'`](?:\.{0,2}\/|[a-z]+:)[^"'`]*["'`]/g) ?? []).toEqual([]);
  });

  it("the files a first render runs begin with V8's compile hint (scripts/compile-hint.ts), and only they", () => {
    const hinted = (file: string) => readFileSync(file, 'utf8').startsWith('//# allFunctionsCalledOnLoad\n');
    const rel = (files: string[]) => files.map((f) => f.slice(DIST.length + 1)).sort();
    // A chunk in one page's first load may come later in the other's (the address reader: embed.html's first, the demo's later).
    const first = new Set(['index.html', 'embed.html'].flatMap((page) => scriptsOf(join(DIST, page)).first));
    const assets = readdirSync(join(DIST, 'assets')).filter((f) => f.endsWith('.js')).map((f) => join(DIST, 'assets', f));
    expect(rel(assets.filter(hinted))).toEqual(rel([...first]));
    expect([hinted(EMBED), hinted(SINGLE)]).toEqual([true, true]);
    expect(rel(readdirSync(CHUNKS).map((f) => join(CHUNKS, f)).filter((f) => f.endsWith('.js') && hinted(f)))).toEqual([]);
  });

  it('the embed files are fully minified: no source comments, no indented lines, a handful of lines', () => {
    for (const file of [EMBED, SINGLE, ...readdirSync(CHUNKS).map((f) => join(CHUNKS, f))]) {
      const code = readFileSync(file, 'utf8');
      // Vite's library mode keeps whitespace and `// src/...` region comments in ES output unless told otherwise.
      expect(code, file).not.toMatch(/^\s*\/\/\s*(src|node_modules)\//m);
      expect(code, file).not.toMatch(/\/\*\*/);
      expect(code.match(/^[ \t]+\S/gm) ?? [], file).toEqual([]);
      // What newlines remain are inside template literals (joined messages): a few, not one per statement.
      expect(code.split('\n').length, file).toBeLessThan(20);
    }
  });
});
