import type { Frame, Page } from 'playwright-core';

/** The data-trace hooks inside one <spline-lookup>'s shadow root, as numbers where they are numbers. */
export async function hooksOf(page: Page | Frame, selector: string): Promise<Record<string, string>> {
  return page.evaluate((sel) => {
    const host = document.querySelector(sel);
    const root = host?.shadowRoot;
    if (!root) throw new Error(`no shadow root on ${sel}`);
    const out: Record<string, string> = {};
    for (const node of root.querySelectorAll<HTMLElement>('[data-trace]')) {
      const name = node.dataset.trace!;
      if (!(name in out)) out[name] = node.dataset.value ?? '';
    }
    return out;
  }, selector);
}

/** The text of the alerts inside the element (empty when there are none). */
export async function alertsOf(page: Page | Frame, selector: string): Promise<string> {
  return page.evaluate((sel) => {
    const root = document.querySelector(sel)?.shadowRoot;
    return [...(root?.querySelectorAll('[role=alert]') ?? [])].map((n) => n.textContent ?? '').join(' ').trim();
  }, selector);
}

export const num = (s: string | undefined): number => Number(s);
