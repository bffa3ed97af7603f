import { existsSync } from 'node:fs';

/*
 * One way to drive a page in Chromium, Firefox and WebKit, for the tests that run in all three
 * (tests/engines/). Input is real: pointer and keyboard events go through each engine's
 * automation protocol, not through the page's own functions. Coordinates are CSS pixels from the
 * top left of the viewport, as getBoundingClientRect() gives them.
 */

export const ENGINE_NAMES = ['chromium', 'firefox', 'webkit'] as const;
export type EngineName = (typeof ENGINE_NAMES)[number];

export interface Viewport {
  width: number;
  height: number;
}

export interface Rect {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** A function run in the page: it gets one JSON value and returns one (or a promise of one). */
export type InPage<A, R> = (arg: A) => R | Promise<R>;

export interface EnginePage {
  readonly engine: EngineName;
  /** Load a built page, e.g. 'index.html?t=4', in this tab. */
  goto(path: string): Promise<void>;
  /** Run `fn(arg)` in the page; it must not use anything from outside its own body. */
  evaluate<A, R>(fn: InPage<A, R>, arg: A): Promise<R>;
  /** Run a script's source in the page, whatever the page's CSP (e.g. axe-core). */
  addScript(source: string): Promise<void>;
  /** Poll `fn(arg)` until it is truthy; after `timeout` ms fail, naming `what`. */
  waitFor<A>(what: string, fn: InPage<A, unknown>, arg: A, timeout?: number): Promise<void>;
  /** Move the mouse to (x, y) in `steps` moves from where it is. */
  move(x: number, y: number, steps?: number): Promise<void>;
  down(): Promise<void>;
  up(): Promise<void>;
  /** Hold a modifier ('Shift', 'Alt') down across the moves that follow, until keyUp: a Shift-drag. */
  keyDown(key: string): Promise<void>;
  keyUp(key: string): Promise<void>;
  /** A key or a chord as Playwright writes them: 'ArrowRight', 'Tab', 'Shift+ArrowDown', 'Control+Shift+z'. */
  press(key: string): Promise<void>;
  /** Type text, a key press per character, into whatever has focus. */
  type(text: string): Promise<void>;
  /** The border box of the first element matching `selector` (inside `host`'s shadow root, if given). */
  rect(selector: string, host?: string): Promise<Rect>;
  screenshot(path: string): Promise<void>;
  /** Console errors, page errors and CSP violations seen so far (what the engine lets us see). */
  problems(): Promise<string[]>;
  close(): Promise<void>;
}

export interface Engine {
  readonly name: EngineName;
  /** A fresh tab at `viewport`, showing `path`. One at a time: close it before opening the next. */
  open(path: string, viewport: Viewport): Promise<EnginePage>;
  /** End the browser and every process started for it. */
  quit(): Promise<void>;
}

/**
 * The engines to run the cross-engine tests in: BROWSER=chromium|firefox|webkit, or a comma
 * list of them; all three when it is unset.
 */
export function selectedEngines(env = process.env.BROWSER): EngineName[] {
  if (!env?.trim()) return [...ENGINE_NAMES];
  const names = env.split(',').map((n) => n.trim().toLowerCase()).filter(Boolean);
  const unknown = names.filter((n) => !(ENGINE_NAMES as readonly string[]).includes(n));
  if (unknown.length) throw new Error(`BROWSER: ${unknown.join(', ')} is not one of ${ENGINE_NAMES.join(', ')}`);
  return [...new Set(names)] as EngineName[];
}

/** Fail, naming the install command, when an engine's program is not on this machine. */
export function requireProgram(path: string, what: string, aptPackages: string): void {
  if (!existsSync(path)) {
    throw new Error(`${what} is missing (${path}): install it with \`apt-get install -y ${aptPackages}\` (as root)`);
  }
}

export async function launchEngine(name: EngineName): Promise<Engine> {
  switch (name) {
    case 'chromium':
      return (await import('./chromium.ts')).launchChromium();
    case 'firefox':
      return (await import('./firefox.ts')).launchFirefox();
    case 'webkit':
      return (await import('./webkit.ts')).launchWebKit();
  }
}

/** Poll `check` until it is truthy, for engines without a wait of their own. */
export async function poll(what: string, check: () => Promise<unknown>, timeout = 10_000): Promise<void> {
  const until = Date.now() + timeout;
  let last: unknown = null;
  for (;;) {
    try {
      if (await check()) return;
      last = null;
    } catch (e) {
      last = e;
    }
    if (Date.now() > until) {
      throw new Error(`timed out after ${timeout} ms waiting for ${what}${last instanceof Error ? ` (last error: ${last.message})` : ''}`);
    }
    await new Promise((r) => setTimeout(r, 25));
  }
}

/** 'Control+Shift+z' as its modifiers and its key. */
export function chord(key: string): { modifiers: string[]; key: string } {
  // '+' alone, or a chord ending in '+', is the plus key.
  const parts = key === '+' ? ['+'] : key.endsWith('++') ? [...key.slice(0, -2).split('+'), '+'] : key.split('+');
  return { modifiers: parts.slice(0, -1), key: parts[parts.length - 1]! };
}

/** The points a move of `steps` passes through from `from` to `to`, the last one `to`. */
export function waypoints(from: { x: number; y: number }, to: { x: number; y: number }, steps: number): { x: number; y: number }[] {
  const n = Math.max(1, Math.round(steps));
  return Array.from({ length: n }, (_, i) => ({ x: from.x + ((to.x - from.x) * (i + 1)) / n, y: from.y + ((to.y - from.y) * (i + 1)) / n }));
}

/** The in-page body of rect(): the element's border box, or null when there is none. */
export const rectOf: InPage<{ selector: string; host: string | null }, Rect | null> = ({ selector, host }) => {
  const root = host ? document.querySelector(host)?.shadowRoot : document;
  const el = root?.querySelector(selector);
  if (!el) return null;
  const r = el.getBoundingClientRect();
  return { x: r.x, y: r.y, width: r.width, height: r.height };
};

export function found(rect: Rect | null, selector: string, host?: string): Rect {
  if (!rect) throw new Error(`no element ${selector}${host ? ` in ${host}` : ''}`);
  return rect;
}
