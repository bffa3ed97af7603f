// npm run lighthouse — Lighthouse 12.2.3 on the three pages a student opens, as a host serves them.
//
// Builds dist/ (the site, then dist/spline-lookup.js; --no-build measures the dist/ already there,
// --dist=DIR another build), serves it gzip-encoded under the strict CSP, with a host's cache headers
// (hashed assets for a year, the rest revalidated), by the tests' own static server
// (tests/support/server.ts), and runs Lighthouse with its default mobile preset (simulated
// slow 4G, 4× CPU slowdown) in Debian's Chromium, --runs times per page (default 5), a fresh
// Chromium each run. Prints the median of each number per page.
//
// Lighthouse simulates the slow phone from the task times it observes on this machine, so TBT
// follows the machine's load (2 shared cores): --against=DIR measures a second build (e.g. an older
// commit's dist/) run for run alternated with this one, so both see the same load.
//
// Usage: node bench/lighthouse.mjs [--runs=5] [--no-build] [--dist=DIR] [--against=DIR] [--pages=demo,course,embed]
//                                  [--json=FILE] [--reports=DIR] [--strict]
// --reports writes each run's full Lighthouse report (JSON) there, to see what an audit found.
// Targets (issue 12): performance, accessibility, best practices and SEO 100; TBT ≤ 50 ms; CLS 0.
// --strict exits with status 1 when this build misses a target.

import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import * as chromeLauncher from 'chrome-launcher';
import lighthouse from 'lighthouse';
import { build, runnerImport } from 'vite';

const ROOT = resolve(import.meta.dirname, '..');
const args = process.argv.slice(2);
const flag = (name) => args.includes(`--${name}`);
const opt = (name) => args.find((a) => a.startsWith(`--${name}=`))?.slice(name.length + 3);
const RUNS = Math.max(1, Number(opt('runs') ?? 5));
const DIST = resolve(opt('dist') ?? resolve(ROOT, 'dist'));
const AGAINST = opt('against') && resolve(opt('against'));
const REPORTS = opt('reports');
if (REPORTS) mkdirSync(REPORTS, { recursive: true });
const CHROME = process.env.CHROME_PATH ?? process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

const PAGES = {
  demo: 'index.html',
  course: 'example-course-page.html',
  embed: 'embed.html',
};
const chosen = (opt('pages')?.split(',') ?? Object.keys(PAGES)).filter((p) => p in PAGES);

const CATEGORIES = ['performance', 'accessibility', 'best-practices', 'seo'];
const TARGET = { score: 100, tbt: 50, cls: 0 };

// The browser tests' flags (tests/support/chromium-flags.ts): this machine has no network.
const { module: flags } = await runnerImport(resolve(ROOT, 'tests/support/chromium-flags.ts'), { configFile: false, logLevel: 'warn' });
const CHROME_FLAGS = ['--headless=new', ...flags.CHROMIUM_FLAGS];

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};

async function measure(url, report) {
  const chrome = await chromeLauncher.launch({ chromePath: CHROME, chromeFlags: CHROME_FLAGS });
  try {
    const result = await lighthouse(url, { port: chrome.port, output: 'json', logLevel: 'error', onlyCategories: CATEGORIES });
    const lhr = result.lhr;
    if (lhr.runtimeError) throw new Error(`${url}: ${lhr.runtimeError.code} ${lhr.runtimeError.message}`);
    if (report) writeFileSync(report, result.report);
    const score = (c) => Math.round((lhr.categories[c]?.score ?? 0) * 100);
    const failing = Object.values(lhr.audits)
      .filter((a) => a.score !== null && a.score < 1 && a.scoreDisplayMode !== 'informative' && a.scoreDisplayMode !== 'manual')
      .map((a) => a.id);
    return {
      performance: score('performance'),
      accessibility: score('accessibility'),
      bestPractices: score('best-practices'),
      seo: score('seo'),
      tbt: lhr.audits['total-blocking-time'].numericValue,
      cls: lhr.audits['cumulative-layout-shift'].numericValue,
      fcp: lhr.audits['first-contentful-paint'].numericValue,
      lcp: lhr.audits['largest-contentful-paint'].numericValue,
      failing,
    };
  } finally {
    await chrome.kill();
  }
}

/** The medians of a page's runs, and which audits fell short in any of them. */
function summary(build, name, runs) {
  const pick = (k) => median(runs.map((r) => r[k]));
  return {
    build,
    page: `${name} (${PAGES[name]})`,
    performance: pick('performance'),
    accessibility: pick('accessibility'),
    bestPractices: pick('bestPractices'),
    seo: pick('seo'),
    tbt: pick('tbt'),
    cls: pick('cls'),
    fcp: pick('fcp'),
    lcp: pick('lcp'),
    tbtRuns: runs.map((r) => Math.round(r.tbt)),
    failing: [...new Set(runs.flatMap((r) => r.failing))],
  };
}

if (!flag('no-build') && !opt('dist')) {
  await build({ root: ROOT, logLevel: 'warn' });
  await build({ root: ROOT, configFile: resolve(ROOT, 'vite.embed.config.ts'), logLevel: 'warn' });
}

const { module: server } = await runnerImport(resolve(ROOT, 'tests/support/server.ts'), { configFile: false, logLevel: 'warn' });
const builds = [{ label: 'this', dir: DIST }, ...(AGAINST ? [{ label: 'against', dir: AGAINST }] : [])];
for (const b of builds) Object.assign(b, await server.startStaticServer([b.dir], 0, { gzip: true, hostCaching: true }));

const rows = [];
try {
  for (const name of chosen) {
    const runs = builds.map(() => []);
    for (let i = 0; i < RUNS; i++) {
      for (const [k, b] of builds.entries()) {
        const report = REPORTS && resolve(REPORTS, `${b.label}-${name}-${i + 1}.json`);
        runs[k].push(await measure(`${b.url}/${PAGES[name]}`, report));
      }
    }
    for (const [k, b] of builds.entries()) rows.push(summary(b.label, name, runs[k]));
  }
} finally {
  for (const b of builds) b.server.close();
}

const label = (r) => (AGAINST ? `${r.page}, ${r.build === 'this' ? DIST : AGAINST}` : r.page);
console.log(`Lighthouse 12.2.3, mobile preset, ${CHROME}; median of ${RUNS} run${RUNS > 1 ? 's' : ''} per page${AGAINST ? ' and build, the builds alternated run by run' : ''}; served gzip, with a host's cache headers, under the strict CSP`);
console.log('| page | performance | accessibility | best practices | SEO | TBT (ms) | CLS | FCP (ms) | LCP (ms) |');
console.log('| --- | --- | --- | --- | --- | --- | --- | --- | --- |');
for (const r of rows) {
  console.log(`| ${label(r)} | ${r.performance} | ${r.accessibility} | ${r.bestPractices} | ${r.seo} | ${Math.round(r.tbt)} | ${r.cls.toFixed(3)} | ${Math.round(r.fcp)} | ${Math.round(r.lcp)} |`);
}
for (const r of rows) {
  console.log(`${label(r)}: TBT per run ${r.tbtRuns.join(', ')} ms; audits below 1 in some run: ${r.failing.join(', ') || 'none'}`);
}
if (opt('json')) writeFileSync(opt('json'), JSON.stringify(rows, null, 2));

const missed = rows.filter(
  (r) =>
    r.build === 'this' &&
    (Math.min(r.performance, r.accessibility, r.bestPractices, r.seo) < TARGET.score || r.tbt > TARGET.tbt || r.cls > TARGET.cls),
);
if (missed.length) console.log(`missed a target (scores ${TARGET.score}, TBT ≤ ${TARGET.tbt} ms, CLS ${TARGET.cls}): ${missed.map((r) => r.page).join(', ')}`);
if (flag('strict') && missed.length) process.exitCode = 1;
