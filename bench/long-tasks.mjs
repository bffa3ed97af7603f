// node bench/long-tasks.mjs — the first render's long tasks in Chromium, the CPU slowed 4× (CDP).
//
// Lighthouse's TBT is simulated from the task times it sees and moves with this shared machine's load;
// this counts the tasks themselves: a fresh Chromium per run (cold fonts and caches, as a first
// visit), a 412×823 page, CPU throttled 4× from before the page's first byte, a
// PerformanceObserver('longtask') installed before any script, and the page read once every
// figure on it (in shadow roots and in iframes) is drawn and nothing in it is aria-busy, then 1.5 s
// later for what comes after a paint. Prints, per page and build, the median over the runs of the
// longest task, the number of long tasks, and their blocking time (the part of each above 50 ms,
// summed: TBT's definition, unsimulated). On a shared machine those wall times grow with the load
// (a task waits for a core), so the same is also computed from the trace's CPU time of each task on
// the pages' main threads (devtools.timeline RunTask, its thread time, times the rate): "CPU".
// The same trace counts the synchronous font lookups the pages' main threads waited on, and the wait.
//
// Usage: node bench/long-tasks.mjs [--runs=7] [--dist=DIR] [--against=DIR] [--pages=demo,course,embed] [--rate=4]
// --against alternates a second build (e.g. main's dist/) run by run with this one.

import { resolve } from 'node:path';
import { chromium } from 'playwright-core';
import { runnerImport } from 'vite';

const ROOT = resolve(import.meta.dirname, '..');
const args = process.argv.slice(2);
const opt = (name) => args.find((a) => a.startsWith(`--${name}=`))?.slice(name.length + 3);
const RUNS = Math.max(1, Number(opt('runs') ?? 7));
const RATE = Number(opt('rate') ?? 4);
const DIST = resolve(opt('dist') ?? resolve(ROOT, 'dist'));
const AGAINST = opt('against') && resolve(opt('against'));
const CHROME = process.env.CHROME_PATH ?? process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
const PAGES = { demo: 'index.html', course: 'example-course-page.html', embed: 'embed.html' };
const chosen = (opt('pages')?.split(',') ?? Object.keys(PAGES)).filter((p) => p in PAGES);

const { module: flags } = await runnerImport(resolve(ROOT, 'tests/support/chromium-flags.ts'), { configFile: false, logLevel: 'warn' });
const { module: server } = await runnerImport(resolve(ROOT, 'tests/support/server.ts'), { configFile: false, logLevel: 'warn' });

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};

/** In the page, before its scripts: every long task, kept on window. */
function observeLongTasks() {
  window.__longTasks = [];
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) window.__longTasks.push({ start: e.startTime, duration: e.duration });
  }).observe({ type: 'longtask', buffered: true });
}

/** In the page: every figure drawn (tests/support/in-page.ts figureDrawn, through shadow roots and iframes), nothing busy. */
function allDrawn() {
  const roots = (doc) => [doc, ...[...doc.querySelectorAll('spline-lookup')].map((e) => e.shadowRoot).filter(Boolean)];
  const docs = [document, ...[...document.querySelectorAll('iframe')].map((f) => f.contentDocument).filter(Boolean)];
  const figures = docs.flatMap(roots).flatMap((r) => [...r.querySelectorAll('.sl-figure')]);
  // A loading="lazy" figure away from the view waits (:state(waiting)): not drawn at load, by design.
  const hosts = docs.flatMap((d) => [...d.querySelectorAll('spline-lookup')]).filter((e) => !e.matches(':state(waiting)')).length;
  const frames = document.querySelectorAll('iframe').length;
  if (figures.length < hosts || docs.length < frames + 1 || (figures.length === 0 && hosts === 0)) return false;
  if (docs.some((d) => d.readyState !== 'complete')) return false;
  return figures.every((f) => f.querySelector('svg[data-plot="main"] path.sl-curve')?.getAttribute('d') && !f.matches('[aria-busy="true"]') && !f.querySelector('[aria-busy="true"]'));
}

/** The events on the pages' renderers' main threads (not the browser's own: its new-tab page is a "WebUI Top Renderer"). */
function onMainThreads(events) {
  const renderers = new Set(events.filter((e) => e.ph === 'M' && e.name === 'process_name' && e.args?.name === 'Renderer').map((e) => e.pid));
  const main = new Set(events.filter((e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain' && renderers.has(e.pid)).map((e) => `${e.pid}:${e.tid}`));
  return events.filter((e) => e.ph === 'X' && main.has(`${e.pid}:${e.tid}`));
}

/** The thread time (ms) of every task on a renderer's main thread, times RATE: what it would take on the slowed CPU, unshared. */
const mainThreadTasks = (main) => main.filter((e) => e.name === 'RunTask' && e.tdur !== undefined).map((e) => (e.tdur / 1000) * RATE);

/**
 * Chromium on Linux asks the browser process, synchronously, for each font family a layout meets
 * first, each size and style of a face (its render style), and each character its fonts lack: the
 * renderer waits (wall time, not its CPU), however fast the page's own code is. How many, and the wait.
 */
const FONT_LOOKUPS = ['FontDataManager::onMatchFamilyStyle', 'WebSandboxSupportLinux::GetWebFontRenderStyleForStrike', 'WebSandboxSupportLinux::GetFallbackFontForCharacter'];
function fontLookups(main) {
  const found = main.filter((e) => FONT_LOOKUPS.includes(e.name));
  return { count: found.length, ms: found.reduce((s, e) => s + e.dur / 1000, 0) };
}

async function run(url) {
  const browser = await chromium.launch({ executablePath: CHROME, args: flags.CHROMIUM_FLAGS });
  try {
    const context = await browser.newContext({ viewport: { width: 412, height: 823 }, deviceScaleFactor: 1 });
    const page = await context.newPage();
    await page.addInitScript(observeLongTasks);
    const cdp = await context.newCDPSession(page);
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: RATE });
    await browser.startTracing(page, { categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'fonts', '__metadata'] });
    await page.goto(url);
    await page.waitForFunction(allDrawn, null, { timeout: 60_000, polling: 50 });
    const drawnAt = await page.evaluate(() => performance.now());
    await page.waitForTimeout(1500);
    const tasks = await page.evaluate(() => window.__longTasks);
    const main = onMainThreads(JSON.parse((await browser.stopTracing()).toString()).traceEvents);
    const cpu = mainThreadTasks(main).filter((ms) => ms >= 50);
    const fonts = fontLookups(main);
    return {
      longest: Math.max(0, ...tasks.map((t) => t.duration)),
      count: tasks.length,
      blocking: tasks.reduce((s, t) => s + Math.max(0, t.duration - 50), 0),
      drawnAt,
      tasks: tasks.map((t) => Math.round(t.duration)),
      cpuLongest: Math.max(0, ...cpu),
      cpuBlocking: cpu.reduce((s, ms) => s + ms - 50, 0),
      cpuTasks: cpu.map(Math.round),
      fontLookups: fonts.count,
      fontWait: fonts.ms,
    };
  } finally {
    await browser.close();
  }
}

const builds = [{ label: DIST, dir: DIST }, ...(AGAINST ? [{ label: AGAINST, dir: AGAINST }] : [])];
for (const b of builds) Object.assign(b, await server.startStaticServer([b.dir], 0, { gzip: true, hostCaching: true }));
const rows = [];
try {
  for (const name of chosen) {
    const runs = builds.map(() => []);
    for (let i = 0; i < RUNS; i++) for (const [k, b] of builds.entries()) runs[k].push(await run(`${b.url}/${PAGES[name]}`));
    for (const [k, b] of builds.entries()) rows.push({ page: name, build: b.label, runs: runs[k] });
  }
} finally {
  for (const b of builds) b.server.close();
}

console.log(`Long tasks of the first render, Chromium ${CHROME}, CPU ${RATE}× (CDP), 412×823, fresh browser per run; median of ${RUNS}${AGAINST ? ', the builds alternated run by run' : ''}`);
console.log('| page | build | longest task (ms) | long tasks | blocking time (ms) | all drawn at (ms) | CPU: longest task (ms) | CPU: blocking time (ms) | sync font lookups | their wait (ms) |');
console.log('| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
for (const r of rows) {
  const m = (k) => Math.round(median(r.runs.map((x) => x[k])));
  console.log(`| ${r.page} | ${r.build} | ${m('longest')} | ${m('count')} | ${m('blocking')} | ${m('drawnAt')} | ${m('cpuLongest')} | ${m('cpuBlocking')} | ${m('fontLookups')} | ${m('fontWait')} |`);
}
for (const r of rows) console.log(`${r.page}, ${r.build}: long tasks per run ${r.runs.map((x) => `[${x.tasks.join(' ')}]`).join(' ')}; CPU ${r.runs.map((x) => `[${x.cpuTasks.join(' ')}]`).join(' ')}; sync font lookups ${r.runs.map((x) => x.fontLookups).join(' ')}`);
