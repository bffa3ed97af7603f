import { afterAll, describe, expect, it } from 'vitest';
import { derivationOverflow } from '../support/geometry';
import { closeBrowser, withDemo } from '../support/page';

afterAll(closeBrowser);

describe('the slope derivation fits its box', () => {
  for (const [width, height] of [[390, 844], [1280, 720]] as const) {
    it(`at ${width}×${height}, every line of the derivation is whole, nothing cut or scrolled away`, () =>
      withDemo('?views=slope', async ({ page }) => {
        await page.locator('.sl-derivation-line').first().waitFor();
        const lines = await page.evaluate(derivationOverflow);
        expect(lines.length).toBe(7);
        for (const l of lines) expect(l, `line ${l.line}`).toEqual({ line: l.line, out: 0, scroll: 0, listScroll: 0 });
      }, { width, height }));
  }
});
