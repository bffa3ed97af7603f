// npm run bench:ui — interaction and first-render timings of the demo in headless Chromium.
//
// Serves dist/ (built by `npm run build`) under the same strict CSP as the tests, opens the demo
// at n = 3 (the worked example), 100, 1,000 and 10,000 keys, and measures in the page with
// performance.now() around real synthetic input: pointerdown + mousedown on the interaction layer
// (d3-drag listens to mouse events), then ≥ 100 pointermove + mousemove pairs, each dispatched at the start
// of an animation frame (as Chromium delivers rAF-aligned input), so that
//   script = the synchronous handler (state update + render), and
//   frame  = dispatch → the end of that frame's rendering (style, layout, paint), read with a
//            message posted from the rAF callback, which runs after the frame is produced.
// First render: navigationStart → performance.mark('figure-ready') (set by main.ts after the
// first complete render), median over several loads.
//
// Usage: node bench/ui.mjs [--strict] [--moves=120] [--loads=15] [--n=3,100,1000,10000,0] (0: the course page) [--dist=DIR]
// --dist measures another build (e.g. an older commit's dist/, to compare two builds run after run).
// --strict exits with status 1 when a target is missed.

import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { cpus } from 'node:os';
import { extname, join, normalize, resolve } from 'node:path';
import { chromium } from 'playwright-core';

const args = process.argv.slice(2);
const strict = args.includes('--strict');
const opt = (name, fallback) => Number(args.find((a) => a.startsWith(`--${name}=`))?.split('=')[1] ?? fallback);
const MOVES = Math.max(100, opt('moves', 120));
// First render moves by ±50 % from load to load on a shared machine: 15 loads give a steady median.
const LOADS = Math.max(1, opt('loads', 15));
// --n=100,10000 runs only those sizes (of 3, 100, 1000, 10000).
const ONLY = args.find((a) => a.startsWith('--n='))?.slice(4).split(',').map(Number);
const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
const DIST = resolve(args.find((a) => a.startsWith('--dist='))?.slice(7) ?? resolve(import.meta.dirname, '../dist'));

const CSP = "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:";
const TYPES = { '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8', '.svg': 'image/svg+xml', '.png': 'image/png' };

function serve(root) {
  // A 10,000-key URL is ~100 KB: above Node's default 16 KB header limit.
  const server = createServer({ maxHeaderSize: 1 << 20 }, (req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    if (path === '/bench-course.html') {
      res.writeHead(200, { 'Content-Type': TYPES['.html'], 'Content-Security-Policy': CSP, 'Cache-Control': 'no-store' }).end(COURSE_PAGE);
      return;
    }
    let file = resolve(join(root, normalize(path).replace(/^([/\\])+/, '')));
    if (file.startsWith(root) && existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
    if (!file.startsWith(root) || !existsSync(file) || !statSync(file).isFile()) {
      res.writeHead(404).end('not found');
      return;
    }
    res.writeHead(200, { 'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream', 'Content-Security-Policy': CSP, 'Cache-Control': 'no-store' });
    createReadStream(file).pipe(res);
  });
  return new Promise((ok) => server.listen(0, '127.0.0.1', () => ok({ server, url: `http://127.0.0.1:${server.address().port}` })));
}

/** n keys at t = 0, 1, …, n − 1 with wavy values; n = 3 is the lecture's worked example (the default page). */
function query(n) {
  if (n === 3) return '';
  const keys = Array.from({ length: n }, (_, i) => `${i}:${(Math.round(30 * Math.sin(i * 0.7) + 10 * Math.sin(i * 0.13)) / 10)}`);
  return `?keys=${keys.join(',')}&interpolation=catmull-rom&t=${Math.floor(n / 2) + 0.5}`;
}

// first: whether the 150 ms first-render target applies. It does for the pages a course opens (the
// worked example, a 100-key figure, a course page of several embeds); a 1,000- or 10,000-key figure
// is a stress test whose first render is reported, bound by parsing and drawing that many keys
// from a 10–100 KB URL in code the JIT has not seen yet.
const CASES = [
  { n: 3, label: '3 (worked example)', drag: 4, first: true },
  { n: 100, label: '100', drag: 4, first: true },
  { n: 1000, label: '1,000', drag: 8, first: false },
  { n: 10000, label: '10,000', drag: 16, first: false },
];
/** A course page: six <spline-lookup> figures of the lecture's sizes, as public/example-course-page.html has one. */
const COURSE_FIGURES = [
  'keys="2:2,5:-4" t="3" interpolation="linear"',
  'keys="0:0,2:2,5:-4" t="3" interpolation="catmull-rom"',
  'values="1,3,2,4,3" t0="0" dt="1" t="1.5" interpolation="catmull-rom" step="4"',
  'keys="0:0,1:3,2.5:-1,4:2,5:0.5" t="2" interpolation="catmull-rom" tangents="time-scaled"',
  'keys="0:0,1:1,2:0,3:1,4:0,5:1,6:0,7:1" t="-1" extrapolation="extrapolate"',
  'keys="0:1,1:3,2:-1,3:2,4:0,5:2,6:1,7:3,8:0,9:1,10:2,11:0" t="5.5" interpolation="catmull-rom" step="3"',
];
const COURSE_PAGE = `<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>Course page</title>
<script type="module" src="/spline-lookup.js"></script></head><body><main>
${COURSE_FIGURES.map((a, k) => `<h2>Figure ${k + 1}</h2><p>Some course text.</p><spline-lookup ${a}></spline-lookup>`).join('\n')}
</main></body></html>`;
const T_TARGET = 2;
const FIRST_TARGET = 150;

/** Runs in the page: a gesture of `moves` mouse moves on `target`, one per animation frame. */
async function gesture({ kind, moves }) {
  const frame = () => new Promise((ok) => requestAnimationFrame(ok));
  const channel = new MessageChannel();
  const afterFrame = () => new Promise((ok) => {
    channel.port1.onmessage = () => ok(performance.now());
  });
  const plot = document.querySelector('svg.sl-interact');
  const box = plot.getBoundingClientRect();
  let target;
  let x0;
  let y0;
  if (kind === 't') {
    target = plot.querySelector('rect.sl-interact-bg');
    const r = target.getBoundingClientRect();
    x0 = r.left + r.width * 0.3;
    y0 = r.top + r.height * 0.5;
  } else {
    const handles = plot.querySelectorAll('circle.sl-key-handle');
    target = handles[Math.floor(handles.length / 2)];
    const r = target.getBoundingClientRect();
    x0 = r.left + r.width / 2;
    y0 = r.top + r.height / 2;
  }
  const opts = (x, y) => ({ bubbles: true, cancelable: true, composed: true, view: window, clientX: x, clientY: y, button: 0, buttons: 1, pointerId: 1, pointerType: 'mouse', isPrimary: true });
  // As Chromium delivers a mouse: the pointer event, then the compatibility mouse event (d3-drag listens to those).
  const send = (type, x, y) => {
    target.dispatchEvent(new PointerEvent(`pointer${type}`, opts(x, y)));
    target.dispatchEvent(new MouseEvent(`mouse${type}`, opts(x, y)));
  };
  await frame();
  send('down', x0, y0);
  await frame();
  const script = [];
  const whole = [];
  for (let i = 0; i < moves; i++) {
    // t sweeps 40 % of the plot's width; a key goes up and down by up to a quarter of the height, drifting in t a little.
    const x = kind === 't' ? x0 + (box.width * 0.4 * (i + 1)) / moves : x0 + 3 * Math.sin(i / 7);
    const y = kind === 't' ? y0 : y0 - box.height * 0.25 * Math.sin((Math.PI * (i + 1)) / 40);
    const done = await new Promise((ok) => {
      requestAnimationFrame(() => {
        const start = performance.now();
        send('move', x, y);
        script.push(performance.now() - start);
        afterFrame().then((end) => ok(end - start));
        channel.port2.postMessage(0);
      });
    });
    whole.push(done);
  }
  send('up', x0, y0);
  await frame();
  return { script, whole };
}

/** First render of a course page of six embeds: navigationStart → the last figure's 'spline-lookup-ready' mark. */
async function coursePage(browser, url) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
  const first = [];
  for (let i = 0; i < LOADS; i++) {
    await page.goto('about:blank');
    await page.goto(`${url}/bench-course.html`, { waitUntil: 'load' });
    first.push(await page.evaluate(async (count) => {
      const marks = () => performance.getEntriesByName('spline-lookup-ready');
      for (let k = 0; k < 500 && marks().length < count; k++) await new Promise((ok) => setTimeout(ok, 20));
      return marks().length === count ? Math.max(...marks().map((m) => m.startTime)) : NaN;
    }, COURSE_FIGURES.length));
  }
  const drawn = await page.evaluate(() => [...document.querySelectorAll('spline-lookup')].filter((e) => e.shadowRoot?.querySelector('path.sl-curve')).length);
  if (drawn !== COURSE_FIGURES.length || problems.length) throw new Error(`course page: ${drawn} figures drawn; ${problems.join('; ')}`);
  await context.close();
  const ms = median(first);
  const pass = ms <= FIRST_TARGET;
  return {
    n: `course page, ${COURSE_FIGURES.length} embeds`, tScript: null, tScriptP95: null, tFrame: null, tFrameP95: null, kScript: null, kScriptP95: null,
    kFrame: null, kFrameP95: null, first: ms, dragTarget: null, firstTarget: true, checks: [null, null, pass], pass,
  };
}

const median = (xs) => quantile(xs, 0.5);
function quantile(xs, q) {
  const s = [...xs].sort((a, b) => a - b);
  const at = (s.length - 1) * q;
  const lo = Math.floor(at);
  return s[lo] + (s[Math.min(lo + 1, s.length - 1)] - s[lo]) * (at - lo);
}

async function main() {
  if (!existsSync(join(DIST, 'index.html'))) throw new Error('dist/ is missing: run `npm run build` (npm run bench:ui does)');
  const { server, url } = await serve(DIST);
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'],
  });
  const rows = [];
  let failed = false;
  try {
    for (const c of CASES.filter((k) => !ONLY || ONLY.includes(k.n))) {
      // No service worker: every load comes from the server as the first visit does, and no precache
      // download runs under the timed gestures.
      const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, serviceWorkers: 'block' });
      const page = await context.newPage();
      const problems = [];
      page.on('pageerror', (e) => problems.push(e.message));
      page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
      const address = `${url}/index.html${query(c.n)}`;
      const first = [];
      for (let i = 0; i < LOADS; i++) {
        // From a blank tab, as a student opens the page: the previous load's page is torn down
        // before the timed navigation starts, not during it.
        await page.goto('about:blank');
        await page.goto(address, { waitUntil: 'load' });
        const ms = await page.evaluate(async () => {
          const wait = () => new Promise((ok) => setTimeout(ok, 20));
          for (let k = 0; k < 500 && performance.getEntriesByName('figure-ready').length === 0; k++) await wait();
          return performance.getEntriesByName('figure-ready')[0]?.startTime ?? NaN;
        });
        first.push(ms);
      }
      const handles = await page.locator('circle.sl-key-handle').count();
      // A handle per key up to KEY_NODE_LIMIT (200); past it, handles for the keys around t (the middle key).
      if (handles !== c.n && !(c.n > 200 && handles >= 1 && handles <= 3)) throw new Error(`n = ${c.n}: the page has ${handles} key handles`);
      const t = await page.evaluate(gesture, { kind: 't', moves: MOVES });
      const key = await page.evaluate(gesture, { kind: 'key', moves: MOVES });
      if (problems.length) throw new Error(`n = ${c.n}: errors in the page: ${problems.join('; ')}`);
      await context.close();
      const row = {
        n: c.label,
        tScript: median(t.script), tScriptP95: quantile(t.script, 0.95), tFrame: median(t.whole), tFrameP95: quantile(t.whole, 0.95),
        kScript: median(key.script), kScriptP95: quantile(key.script, 0.95), kFrame: median(key.whole), kFrameP95: quantile(key.whole, 0.95),
        first: median(first),
        dragTarget: c.drag,
      };
      row.checks = [row.tScript <= T_TARGET, row.kScript <= c.drag, c.first ? row.first <= FIRST_TARGET : null];
      row.firstTarget = c.first;
      row.pass = row.checks.every((ok) => ok !== false);
      failed ||= !row.pass;
      rows.push(row);
    }
    if (!ONLY || ONLY.includes(0)) rows.push(await coursePage(browser, url));
    failed ||= !rows.every((r) => r.pass);
  } finally {
    await browser.close();
    server.close();
  }
  const f = (v) => (v === null ? '—' : v.toFixed(2));
  const header = ['n keys', 't move median ms (script / frame)', 't move p95 ms (script / frame)', 'key drag median ms (script / frame)', 'key drag p95 ms (script / frame)', 'first render ms', 'target ms (t / drag / first)', 'pass (t / drag / first)'];
  const lines = rows.map((r) => [
    r.n, `${f(r.tScript)} / ${f(r.tFrame)}`, `${f(r.tScriptP95)} / ${f(r.tFrameP95)}`, `${f(r.kScript)} / ${f(r.kFrame)}`, `${f(r.kScriptP95)} / ${f(r.kFrameP95)}`,
    r.first.toFixed(0), `${r.tScript === null ? '—' : `≤ ${T_TARGET}`} / ${r.dragTarget === null ? '—' : `≤ ${r.dragTarget}`} / ${r.firstTarget ? `≤ ${FIRST_TARGET}` : 'reported'}`,
    r.checks.map((ok) => (ok === null ? '—' : ok ? 'pass' : 'FAIL')).join(' / '),
  ]);
  console.log(`bench:ui — ${cpus()[0]?.model ?? 'unknown CPU'}, ${browser.version ? `Chromium ${browser.version()}` : ''}, ${MOVES} moves per gesture, first render median of ${LOADS} loads`);
  console.log('script = synchronous handler and render; frame = dispatch to the end of that frame (style, layout, paint). Targets apply to script.');
  console.log(`| ${header.join(' | ')} |`);
  console.log(`|${header.map(() => '---').join('|')}|`);
  for (const l of lines) console.log(`| ${l.join(' | ')} |`);
  if (strict && failed) process.exit(1);
}

main().catch((e) => {
  // Playwright's messages quote the whole URL (100 KB at 10,000 keys): keep the report short.
  console.error(String(e?.stack ?? e).slice(0, 2000));
  process.exit(2);
});
