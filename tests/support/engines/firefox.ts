import { mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import puppeteer, { type KeyInput } from 'puppeteer-core';
import { url } from '../page.ts';
import { watchedProblems, watchProblems } from './problems.ts';
import { type Engine, type EnginePage, type InPage, type Viewport, chord, found, rectOf, requireProgram } from './index.ts';

export const FIREFOX = process.env.FIREFOX_PATH ?? '/usr/bin/firefox-esr';

/**
 * Debian's Firefox ESR through puppeteer-core over WebDriver BiDi, headless, with a fresh
 * profile. puppeteer-core downloads no browser; the executable path is always given.
 */
export async function launchFirefox(): Promise<Engine> {
  requireProgram(FIREFOX, 'Firefox ESR', 'firefox-esr');
  const profile = mkdtempSync(join(tmpdir(), 'spline-firefox-'));
  const browser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: FIREFOX,
    protocol: 'webDriverBiDi',
    headless: true,
    userDataDir: profile,
  });
  return {
    name: 'firefox',
    async open(path: string, viewport: Viewport): Promise<EnginePage> {
      const context = await browser.createBrowserContext();
      const page = await context.newPage();
      const problems: string[] = [];
      page.on('console', (m) => {
        if (m.type() === 'error') problems.push(`console: ${m.text()}`);
      });
      page.on('pageerror', (e) => problems.push(`pageerror: ${(e as Error).message ?? String(e)}`));
      await page.evaluateOnNewDocument(() => {
        document.addEventListener('securitypolicyviolation', (e) => {
          console.error(`CSP violation: ${e.violatedDirective} ${e.blockedURI}`);
        });
      });
      await page.evaluateOnNewDocument(watchProblems, { everything: false });
      await page.setViewport(viewport);
      const engine: EnginePage = {
        engine: 'firefox',
        goto: async (p) => {
          await page.goto(url(p));
        },
        evaluate: <A, R>(fn: InPage<A, R>, arg: A) => page.evaluate(fn as InPage<unknown, R>, arg as unknown) as Promise<R>,
        addScript: async (source) => {
          // A BiDi script.evaluate, which the page's CSP does not govern.
          await page.evaluate(source);
        },
        waitFor: async (what, fn, arg, timeout = 10_000) => {
          try {
            await page.waitForFunction(fn as InPage<unknown, unknown>, { timeout, polling: 25 }, arg as unknown);
          } catch (e) {
            throw new Error(`timed out after ${timeout} ms waiting for ${what}: ${(e as Error).message.split('\n')[0]}`);
          }
        },
        move: (x, y, steps = 1) => page.mouse.move(x, y, { steps }),
        down: () => page.mouse.down(),
        up: () => page.mouse.up(),
        keyDown: (key) => page.keyboard.down(key as KeyInput),
        keyUp: (key) => page.keyboard.up(key as KeyInput),
        press: async (key) => {
          const { modifiers, key: main } = chord(key);
          for (const m of modifiers) await page.keyboard.down(m as KeyInput);
          await page.keyboard.press((main === 'Space' ? ' ' : main) as KeyInput);
          for (const m of modifiers.reverse()) await page.keyboard.up(m as KeyInput);
        },
        type: (text) => page.keyboard.type(text),
        rect: async (selector, host) => found(await page.evaluate(rectOf, { selector, host: host ?? null }), selector, host),
        screenshot: async (file) => {
          mkdirSync(dirname(file), { recursive: true });
          await page.screenshot({ path: file as `${string}.png` });
        },
        problems: async () => [...problems, ...(await page.evaluate(watchedProblems, null))],
        close: () => context.close(),
      };
      await engine.goto(path);
      return engine;
    },
    async quit() {
      try {
        await browser.close();
      } finally {
        rmSync(profile, { recursive: true, force: true });
      }
    },
  };
}
