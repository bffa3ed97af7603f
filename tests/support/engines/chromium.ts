import { mkdirSync } from 'node:fs';
import { dirname } from 'node:path';
import { CHROMIUM, closeBrowser, openPage, url } from '../page.ts';
import { watchedProblems, watchProblems } from './problems.ts';
import { type Engine, type EnginePage, type InPage, type Viewport, found, rectOf, requireProgram } from './index.ts';

/** Chromium through playwright-core, the same browser and launch as the Chromium-only tests (page.ts). */
export async function launchChromium(): Promise<Engine> {
  requireProgram(CHROMIUM, 'Chromium', 'chromium');
  return {
    name: 'chromium',
    async open(path: string, viewport: Viewport): Promise<EnginePage> {
      const session = await openPage('', viewport);
      const { page } = session;
      await page.addInitScript(watchProblems, { everything: false });
      const engine: EnginePage = {
        engine: 'chromium',
        goto: async (p) => {
          await page.goto(url(p));
        },
        evaluate: <A, R>(fn: InPage<A, R>, arg: A) => page.evaluate(fn as InPage<unknown, R>, arg as unknown),
        addScript: async (source) => {
          // Evaluated through the devtools protocol, so the page's CSP does not apply.
          await page.evaluate(source);
        },
        waitFor: async (what, fn, arg, timeout = 10_000) => {
          try {
            await page.waitForFunction(fn as InPage<unknown, unknown>, arg as unknown, { timeout, polling: 25 });
          } catch (e) {
            throw new Error(`timed out after ${timeout} ms waiting for ${what}: ${(e as Error).message.split('\n')[0]}`);
          }
        },
        move: (x, y, steps = 1) => page.mouse.move(x, y, { steps }),
        down: () => page.mouse.down(),
        up: () => page.mouse.up(),
        keyDown: (key) => page.keyboard.down(key),
        keyUp: (key) => page.keyboard.up(key),
        press: (key) => page.keyboard.press(key),
        type: (text) => page.keyboard.type(text),
        rect: async (selector, host) => found(await page.evaluate(rectOf, { selector, host: host ?? null }), selector, host),
        screenshot: async (file) => {
          mkdirSync(dirname(file), { recursive: true });
          await page.screenshot({ path: file });
        },
        problems: async () => [...session.problems, ...(await page.evaluate(watchedProblems, null))],
        close: () => session.close(),
      };
      await engine.goto(path);
      return engine;
    },
    quit: closeBrowser,
  };
}
