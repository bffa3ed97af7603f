import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, withDemo } from '../support/page';

afterAll(closeBrowser);

/**
 * For every derivation line: how far its content sticks out of the line's box, of the list's and
 * of the slope panel's (which clips), in px. 0 everywhere means nothing is cut.
 */
async function overflowOfLines(page: import('playwright-core').Page) {
  return page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.sl-derivation-line:not([hidden])')].map((line) => {
      const panel = line.closest<HTMLElement>('.sl-why-slope') ?? line;
      const list = line.closest<HTMLElement>('.sl-derivation-lines') ?? line;
      const right = Math.min(line.getBoundingClientRect().right, list.getBoundingClientRect().right, panel.getBoundingClientRect().right);
      const parts = [...line.querySelectorAll<Element>('math, .sl-words')];
      const out = Math.max(0, ...parts.map((p) => p.getBoundingClientRect().right - right));
      return {
        line: line.dataset.line,
        out: Math.round(out),
        scroll: line.scrollWidth - line.clientWidth,
        listScroll: list.scrollWidth - list.clientWidth,
      };
    }),
  );
}

describe('the slope derivation fits its box', () => {
  for (const [width, height] of [[390, 844], [1280, 720]] as const) {
    it(`at ${width}×${height}, every line of the derivation is whole, nothing cut or scrolled away`, () =>
      withDemo('?views=slope', async ({ page }) => {
        await page.locator('.sl-derivation-line').first().waitFor();
        const lines = await overflowOfLines(page);
        expect(lines.length).toBe(7);
        for (const l of lines) expect(l, `line ${l.line}`).toEqual({ line: l.line, out: 0, scroll: 0, listScroll: 0 });
      }, { width, height }));
  }
});
