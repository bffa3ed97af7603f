import { type ChildProcess, spawn } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { Builder, Key, Origin, type WebDriver } from 'selenium-webdriver';
import { url } from '../page.ts';
import { type Engine, type EnginePage, type InPage, type Viewport, chord, found, poll, rectOf, requireProgram, waypoints } from './index.ts';
import { watchedProblems, watchProblems } from './problems.ts';
import { type Display, killOnExit, startDisplay, stopProcess } from './xvfb.ts';

export const WEBKIT_DRIVER = '/usr/bin/WebKitWebDriver';
export const MINIBROWSER = '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';

/** Key names as Playwright writes them, in WebDriver's codes. */
const KEYS: Record<string, string> = {
  Control: Key.CONTROL,
  Shift: Key.SHIFT,
  Alt: Key.ALT,
  Meta: Key.META,
  ArrowLeft: Key.ARROW_LEFT,
  ArrowRight: Key.ARROW_RIGHT,
  ArrowUp: Key.ARROW_UP,
  ArrowDown: Key.ARROW_DOWN,
  Tab: Key.TAB,
  Enter: Key.ENTER,
  Escape: Key.ESCAPE,
  Backspace: Key.BACK_SPACE,
  Delete: Key.DELETE,
  Home: Key.HOME,
  End: Key.END,
  Space: ' ',
};
const keyCode = (name: string) => KEYS[name] ?? name;

function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const server = createServer();
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address() as { port: number };
      server.close(() => resolve(port));
    });
  });
}

/**
 * A GTK configuration that shrinks MiniBrowser's own toolbar to nothing: at its usual size the
 * window cannot be narrower than 447 px, and a phone is 390. Only the browser's widgets take
 * GTK's CSS; WebKit draws the page, its form controls and scrollbars itself.
 */
function compactGtkConfig(): string {
  const home = mkdtempSync(join(tmpdir(), 'spline-webkit-gtk-'));
  mkdirSync(join(home, 'gtk-3.0'));
  writeFileSync(join(home, 'gtk-3.0', 'gtk.css'), '* { min-width: 0; min-height: 0; margin: 0; padding: 0; border-width: 0; font-size: 1px; }\n');
  return home;
}

/** WebKitWebDriver on a free port, on `display`; resolves once it answers /status. */
async function startDriver(display: Display, gtkConfig: string): Promise<{ driver: ChildProcess; server: string }> {
  const port = await freePort();
  const driver = spawn(WEBKIT_DRIVER, [`--port=${port}`], {
    env: { ...process.env, DISPLAY: display.name, XDG_CONFIG_HOME: gtkConfig },
    stdio: ['ignore', 'ignore', 'pipe'],
  });
  killOnExit(driver);
  let stderr = '';
  driver.stderr!.on('data', (d: Buffer) => (stderr = (stderr + d.toString()).slice(-2000)));
  const server = `http://127.0.0.1:${port}`;
  await poll(
    `WebKitWebDriver on port ${port}`,
    async () => {
      if (driver.exitCode !== null) throw new Error(`WebKitWebDriver exited (${driver.exitCode}): ${stderr.trim()}`);
      return (await fetch(`${server}/status`)).ok;
    },
    20_000,
  );
  return { driver, server };
}

/** Run fn(arg) in the page through an async script, so a promise is awaited and an error comes back as one. */
async function run<A, R>(session: WebDriver, fn: InPage<A, R> | string, arg: A): Promise<R> {
  const body = typeof fn === 'string' ? fn : `return (${fn.toString()})(arg);`;
  const result = (await session.executeAsyncScript(
    `const arg = arguments[0]; const done = arguments[arguments.length - 1];
     Promise.resolve().then(() => (function (arg) { ${body} })(arg))
       .then((value) => done({ value: value === undefined ? null : value }), (e) => done({ error: e instanceof Error ? e.name + ': ' + e.message : String(e) }));`,
    arg,
  )) as { value?: R; error?: string };
  if (result.error !== undefined) throw new Error(`in the page: ${result.error}`);
  return result.value as R;
}

/**
 * WebKitGTK's MiniBrowser through WebKitWebDriver (classic WebDriver, selenium-webdriver), on a
 * virtual X display of its own. One session, one window: open() loads the next page into it.
 */
export async function launchWebKit(): Promise<Engine> {
  requireProgram(WEBKIT_DRIVER, 'WebKitWebDriver', 'webkit2gtk-driver xvfb');
  requireProgram(MINIBROWSER, 'MiniBrowser', 'webkit2gtk-driver xvfb');
  const display = await startDisplay();
  const gtkConfig = compactGtkConfig();
  let driver: ChildProcess | null = null;
  let session: WebDriver | null = null;
  const quit = async () => {
    try {
      await session?.quit();
    } finally {
      if (driver) await stopProcess(driver);
      await display.stop();
      rmSync(gtkConfig, { recursive: true, force: true });
    }
  };
  try {
    const started = await startDriver(display, gtkConfig);
    driver = started.driver;
    session = await new Builder()
      .usingServer(started.server)
      .withCapabilities({
        browserName: 'MiniBrowser',
        'webkitgtk:browserOptions': { binary: MINIBROWSER, args: ['--automation'] },
      })
      .build();
    await session.manage().setTimeouts({ script: 30_000, pageLoad: 30_000 });
  } catch (e) {
    await quit();
    throw e;
  }
  const s = session;

  const windowSize = () => run(s, () => ({ width: innerWidth, height: innerHeight, outerWidth, outerHeight }), null);

  /**
   * Resize the window until its inner size is `viewport`. The window has a title bar, and X
   * applies a new size some time after setRect returns, so the outer size to ask for is corrected
   * each time by the bar's size, read with the inner size in one script (both from the same
   * moment, however stale), until the inner size is right.
   */
  async function resize(viewport: Viewport): Promise<void> {
    let seen = await windowSize();
    await poll(`a ${viewport.width}×${viewport.height} viewport`, async () => {
      if (seen.width === viewport.width && seen.height === viewport.height) return true;
      const bar = { width: seen.outerWidth - seen.width, height: seen.outerHeight - seen.height };
      await s.manage().window().setRect({ x: 0, y: 0, width: viewport.width + bar.width, height: viewport.height + bar.height });
      await new Promise((r) => setTimeout(r, 50));
      seen = await windowSize();
      return seen.width === viewport.width && seen.height === viewport.height;
    }).catch((e: Error) => {
      throw new Error(`${e.message} (the last sizes read: inner ${seen.width}×${seen.height}, outer ${seen.outerWidth}×${seen.outerHeight})`);
    });
  }

  let pointer = { x: 0, y: 0 };
  const actions = () => s.actions({ async: true });
  return {
    name: 'webkit',
    async open(path: string, viewport: Viewport): Promise<EnginePage> {
      const engine: EnginePage = {
        engine: 'webkit',
        goto: async (p) => {
          await s.get(url(p));
          await run(s, watchProblems, { everything: true });
        },
        evaluate: (fn, arg) => run(s, fn, arg),
        addScript: async (source) => {
          await s.executeScript(source);
        },
        waitFor: (what, fn, arg, timeout = 10_000) => poll(what, () => run(s, fn, arg), timeout),
        move: async (x, y, steps = 1) => {
          let a = actions();
          for (const p of waypoints(pointer, { x, y }, steps)) a = a.move({ x: Math.round(p.x), y: Math.round(p.y), origin: Origin.VIEWPORT, duration: 0 });
          await a.perform();
          pointer = { x, y };
        },
        down: () => actions().press().perform(),
        up: () => actions().release().perform(),
        keyDown: (key) => actions().keyDown(keyCode(key)).perform(),
        keyUp: (key) => actions().keyUp(keyCode(key)).perform(),
        press: async (key) => {
          const { modifiers, key: main } = chord(key);
          let a = actions();
          for (const m of modifiers) a = a.keyDown(keyCode(m));
          a = a.keyDown(keyCode(main)).keyUp(keyCode(main));
          for (const m of [...modifiers].reverse()) a = a.keyUp(keyCode(m));
          await a.perform();
        },
        type: async (text) => {
          await actions().sendKeys(text).perform();
        },
        rect: async (selector, host) => found(await run(s, rectOf, { selector, host: host ?? null }), selector, host),
        screenshot: async (file) => {
          mkdirSync(dirname(file), { recursive: true });
          writeFileSync(file, await s.takeScreenshot(), 'base64');
        },
        problems: () => run(s, watchedProblems, null),
        close: async () => {
          await s.actions().clear();
          await s.get('about:blank');
        },
      };
      await s.get('about:blank');
      await resize(viewport);
      await engine.goto(path);
      return engine;
    },
    quit,
  };
}
