import { mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { type Browser, type BrowserContext, type Page, chromium } from 'playwright-core';
import { inject } from 'vitest';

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

/** One headless Debian Chromium per test file, with a fresh profile, as the machine notes prescribe. */
let shared: { browser: Browser; cleanup: () => Promise<void> } | null = null;

async function sharedBrowser(): Promise<Browser> {
  if (!shared) {
    const profile = mkdtempSync(join(tmpdir(), 'spline-chromium-'));
    const browser = await chromium.launch({
      executablePath: CHROMIUM,
      headless: true,
      args: [
        '--no-sandbox',
        '--disable-gpu',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
        '--no-first-run',
        '--disable-quic',
        // Playwright gives every launch a fresh temporary profile; it rejects --user-data-dir here.
      ],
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
export async function openPage(
  path: string,
  options: { width?: number; height?: number; colorScheme?: 'light' | 'dark'; reducedMotion?: 'reduce' | 'no-preference'; touch?: boolean } = {},
): Promise<Session> {
  const browser = await sharedBrowser();
  const context = await browser.newContext({
    viewport: { width: options.width ?? 1280, height: options.height ?? 720 },
    colorScheme: options.colorScheme ?? 'light',
    reducedMotion: options.reducedMotion ?? 'no-preference',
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
