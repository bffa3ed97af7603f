import { mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { type Browser, type BrowserContext, type Frame, type Page, chromium } from 'playwright-core';
import { expect, inject } from 'vitest';
import { CHROMIUM_FLAGS } from './chromium-flags';
import { figureDrawn, figureHooks, tickPosition } from './in-page.ts';

/*
 * The built pages in Chromium, as the browser tests open and read them. A test waits for what
 * the page itself signals (a drawn figure with nothing aria-busy in it, <html data-url="current">)
 * or polls the condition it needs; it never sleeps for a guessed time.
 */

export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
export const SCREENSHOTS = resolve(import.meta.dirname, '../screenshots');

export interface Session {
  browser: Browser;
  context: BrowserContext;
  page: Page;
  /** Console errors, page errors and CSP violations seen so far. */
  problems: string[];
  close(): Promise<void>;
}

export interface PageOptions {
  width?: number;
  height?: number;
  colorScheme?: 'light' | 'dark';
  reducedMotion?: 'reduce' | 'no-preference';
  touch?: boolean;
  /**
   * Let the demo register its service worker (the offline tests). Off by default: a test's fresh
   * context would install it and download the precache beside every first visit, for nothing the
   * test reads.
   */
  serviceWorkers?: boolean;
}

/** One headless Debian Chromium per test file, with a fresh profile, as the machine notes prescribe. */
let shared: { browser: Browser; cleanup: () => Promise<void> } | null = null;

async function sharedBrowser(): Promise<Browser> {
  if (!shared) {
    const profile = mkdtempSync(join(tmpdir(), 'spline-chromium-'));
    const browser = await chromium.launch({
      executablePath: CHROMIUM,
      headless: true,
      // Playwright gives every launch a fresh temporary profile; it rejects --user-data-dir here.
      args: [...CHROMIUM_FLAGS],
    });
    shared = {
      browser,
      cleanup: async () => {
        await browser.close();
        rmSync(profile, { recursive: true, force: true });
      },
    };
  }
  return shared.browser;
}

export async function closeBrowser(): Promise<void> {
  if (shared) await shared.cleanup();
  shared = null;
}

/** The URL of a built page, e.g. url('index.html?keys=0:0,1:1'). */
export function url(path = ''): string {
  return `${inject('baseURL')}/${path.replace(/^\//, '')}`;
}

/**
 * A new page in a fresh context. Every console error, uncaught exception and CSP violation
 * is collected in `problems`, so a test can assert there were none.
 */
export async function openPage(path: string, options: PageOptions = {}): Promise<Session> {
  const browser = await sharedBrowser();
  const context = await browser.newContext({
    viewport: { width: options.width ?? 1280, height: options.height ?? 720 },
    colorScheme: options.colorScheme ?? 'light',
    reducedMotion: options.reducedMotion ?? 'no-preference',
    serviceWorkers: options.serviceWorkers ? 'allow' : 'block',
    // A phone: touch events, a mobile viewport.
    ...(options.touch ? { hasTouch: true, isMobile: true, deviceScaleFactor: 2 } : {}),
  });
  const page = await context.newPage();
  const problems: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => {
      console.error(`CSP violation: ${e.violatedDirective} ${e.blockedURI}`);
    });
  });
  if (path) await page.goto(url(path));
  return { browser, context, page, problems, close: () => context.close() };
}

export function screenshotPath(name: string): string {
  mkdirSync(SCREENSHOTS, { recursive: true });
  return join(SCREENSHOTS, `${name}.png`);
}

/** A selector for a <spline-lookup> (its shadow root is searched), or undefined for the demo page's document. */
export type Where = string | undefined;

/** The figure (in the document, or in each host's shadow root) is completely drawn (see figureDrawn). */
export async function ready(page: Page | Frame, hosts: Where | string[] = undefined, options: { timeout?: number } = {}): Promise<void> {
  for (const host of Array.isArray(hosts) ? hosts : [hosts]) {
    await page.waitForFunction(figureDrawn, host ?? null, options);
  }
}

/** The demo at `query` (e.g. '?t=4'), its figure drawn. */
export async function openDemo(query = '', options: PageOptions = {}): Promise<Session> {
  const s = await openPage(`index.html${query}`, options);
  await ready(s.page);
  return s;
}

/** `body` on the demo at `query`; the page must report no problem; the page is closed after. */
export async function withDemo(query: string, body: (s: Session) => Promise<void>, options: PageOptions = {}): Promise<void> {
  const s = await openDemo(query, options);
  try {
    await body(s);
    expect(s.problems).toEqual([]);
  } finally {
    await s.close();
  }
}

/**
 * The demo's address once it holds the state shown. A long URL is written only after a pause
 * (and a drag's at the release); the page says when by <html data-url="current">. Read from the
 * page itself: Playwright's page.url() follows the writes through devtools events, a little late.
 */
export async function currentUrl(page: Page): Promise<string> {
  await page.waitForSelector('html[data-url="current"]', { state: 'attached' });
  return page.evaluate(() => location.href);
}

/** The test hook `name` (data-trace), narrowed by `extra`, e.g. hookSelector('slope-jump', '[data-key="1"]'). */
export const hookSelector = (name: string, extra = '') => `[data-trace="${name}"]${extra}`;

/** The first hook `name` in the demo: its value as a plain decimal (data-value). */
export const hookValue = (page: Page, name: string) => page.getAttribute(hookSelector(name), 'data-value');

/** The value of the hook at `selector`, as a number. */
export const hookNumber = async (page: Page, selector: string) => Number(await page.getAttribute(selector, 'data-value'));

/** Every hook of a figure by name (the first of each name), as data-value strings. */
export async function hooksOf(page: Page | Frame, host?: Where): Promise<Record<string, string>> {
  return page.evaluate(figureHooks, host ?? null);
}

/** A hook's data-value as the number it is. */
export const num = (s: string | undefined): number => Number(s);

/** The text of the alerts inside the element (empty when there are none). */
export async function alertsOf(page: Page | Frame, selector: string): Promise<string> {
  return page.evaluate((sel) => {
    const root = document.querySelector(sel)?.shadowRoot;
    return [...(root?.querySelectorAll('[role=alert]') ?? [])].map((n) => n.textContent ?? '').join(' ').trim();
  }, selector);
}

export interface FigureLook {
  alert: string;
  d: string | null;
  trace: Record<string, string>;
  /** Attribute values and text (outside the error messages, which may quote the input) with NaN or Infinity. */
  nonFinite: string[];
  yTicks: string[];
  xTicks: string[];
}

/** What the figure shows: alert text, curve path, hooks, and any NaN/Infinity on screen. */
export async function look(page: Page | Frame, host?: Where): Promise<FigureLook> {
  const shown = await page.evaluate((h) => {
    const root = h ? document.querySelector(h)!.shadowRoot! : document;
    const fig = root.querySelector('.sl-figure')!;
    const quoting = (n: Node) => (n instanceof Element ? n : n.parentElement)?.closest('.sl-alert, .sl-cell-error') != null;
    const nonFinite: string[] = [];
    const walker = document.createTreeWalker(fig, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      if (/NaN|Infinity/.test(n.textContent ?? '') && !quoting(n)) nonFinite.push(`text: ${n.textContent!.slice(0, 80)}`);
    }
    for (const el of [fig, ...fig.querySelectorAll('*')]) {
      if (quoting(el)) continue;
      for (const a of el.attributes) {
        if (/NaN|Infinity/.test(a.value)) nonFinite.push(`${el.tagName}[${a.name}]=${a.value.slice(0, 80)}`);
      }
    }
    const ticks = (axis: string) =>
      [...fig.querySelectorAll(`svg[data-plot="main"] g.sl-axis-${axis} g.tick text`)].map((t) => t.textContent ?? '');
    return {
      alert: [...fig.querySelectorAll('[role=alert]')].map((n) => n.textContent ?? '').join(' ').trim(),
      d: fig.querySelector('svg[data-plot="main"] path.sl-curve')?.getAttribute('d') ?? null,
      nonFinite,
      yTicks: ticks('y'),
      xTicks: ticks('x'),
    };
  }, host);
  return { ...shown, trace: await hooksOf(page, host) };
}

/** Tick labels a person can read: at least two, all different, each a plain number. */
export function readableTicks(ticks: string[]): boolean {
  const number = /^\u2212?\d+(\.\d+)?(×10⁻?[⁰¹²³⁴⁵⁶⁷⁸⁹]+)?$/;
  return ticks.length >= 2 && new Set(ticks).size === ticks.length && ticks.every((t) => number.test(t));
}

/** Page coordinates of an axis tick, read from the drawn axis (so tests follow the real scales). */
export async function tick(page: Page, axis: 'x' | 'y', label: string): Promise<number> {
  const pos = await page.evaluate(tickPosition, { axis, label, host: null });
  if (pos === null) throw new Error(`no ${axis} tick ${label}`);
  return pos;
}
