import { figureDrawn, figureHooks, tickPosition } from '../in-page.ts';
import { expect } from 'vitest';
import type { Engine, EnginePage, Rect, Viewport } from './index.ts';

/*
 * The figure as the cross-engine tests read and drive it: by its hooks (data-trace/data-value),
 * with real clicks, drags and key presses.
 */

/**
 * The page has loaded and rendered a frame since (so its resize observers have run), and the
 * figure in the document (or in `host`'s shadow root) is completely drawn. The frame matters in
 * WebKit, which may run the page's module before its stylesheet applies: the first drawing is
 * then at the unstyled width, and the figure's resize observer redraws it before the first paint.
 */
export async function ready(page: EnginePage, host?: string): Promise<void> {
  await page.waitFor('the page to load', () => document.readyState === 'complete', null, 20_000);
  await page.evaluate(() => new Promise<null>((done) => requestAnimationFrame(() => requestAnimationFrame(() => done(null)))), null);
  await page.waitFor(`the figure${host ? ` in ${host}` : ''} to be drawn`, figureDrawn, host ?? null, 20_000);
}

/** `body` on the page at `path`, once its figure is drawn; the page must report no problem (a console error, a CSP violation). */
export async function withFigurePage(engine: Engine, path: string, viewport: Viewport, body: (page: EnginePage) => Promise<void>): Promise<void> {
  const page = await engine.open(path, viewport);
  try {
    await ready(page);
    await body(page);
    expect(await page.problems()).toEqual([]);
  } finally {
    await page.close();
  }
}

/** Every hook of the figure by name, as data-value strings. */
export const hooks = (page: EnginePage, host?: string) => page.evaluate(figureHooks, host ?? null);

export const centre = (r: Rect) => ({ x: r.x + r.width / 2, y: r.y + r.height / 2 });

/** A real click at the centre of the element. */
export async function click(page: EnginePage, selector: string, host?: string): Promise<void> {
  const { x, y } = centre(await page.rect(selector, host));
  await page.move(x, y);
  await page.down();
  await page.up();
}

/** Press the mouse at `from`, move to `to` in two legs of a few moves each (as a hand does), let go. */
export async function drag(page: EnginePage, from: { x: number; y: number }, to: { x: number; y: number }): Promise<void> {
  await page.move(from.x, from.y);
  await page.down();
  await page.move((from.x + to.x) / 2, (from.y + to.y) / 2, 4);
  await page.move(to.x, to.y, 4);
  await page.up();
}

/** The viewport position of the main plot's tick `label` on `axis`. */
export async function tick(page: EnginePage, axis: 'x' | 'y', label: string, host?: string): Promise<number> {
  const at = await page.evaluate(tickPosition, { axis, label, host: host ?? null });
  if (at === null) throw new Error(`no ${axis} tick ${label}`);
  return at;
}

/** Whether focus (looked for through shadow roots) is on an element matching `selector`. */
export function focusIs(selector: string): boolean {
  let el: Element | null = document.activeElement;
  while (el?.shadowRoot?.activeElement) el = el.shadowRoot.activeElement;
  return el?.matches(selector) ?? false;
}

/** Press Tab until focus is on `selector` (at most `limit` presses); how many it took. */
export async function tabTo(page: EnginePage, selector: string, limit = 40): Promise<number> {
  for (let presses = 0; presses <= limit; presses++) {
    if (await page.evaluate(focusIs, selector)) return presses;
    await page.press('Tab');
  }
  throw new Error(`${limit} presses of Tab did not reach ${selector}`);
}

/** The step the cards mark as current. */
export const currentStep = (page: EnginePage, host?: string) =>
  page.evaluate(
    ({ host }) => (host ? document.querySelector(host)?.shadowRoot : document)?.querySelector('[aria-current="step"]')?.getAttribute('data-step') ?? null,
    { host: host ?? null },
  );

/** The demo's address once it holds the state shown (<html data-url="current">). */
export async function currentUrl(page: EnginePage): Promise<URL> {
  await page.waitFor('the address to hold the state shown', () => document.documentElement.dataset.url === 'current', null);
  return new URL(await page.evaluate(() => location.href, null));
}
