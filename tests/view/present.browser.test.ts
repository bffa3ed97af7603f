import type { Page } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, openDemo, ready, url } from '../support/page';
import { collisions, plotBoxes } from '../support/plot-boxes';
import { PRESENT_CASES as CASES, PRESENT_CONTROLS, type PresentLook, presentLook } from '../support/present-look';

/*
 * Present mode in front of a hall (issue 17, item 6): the plot and its labels grow with the
 * screen, the toolbars give way to the steps, t, Play and Exit, and everything fits the window
 * without scrolling, at 1280×720 and 1920×1080. All read from the page's own layout.
 */


const look = (page: Page): Promise<PresentLook> => page.evaluate(presentLook, null);

async function present(page: Page, on: boolean): Promise<void> {
  await page.click('button[data-control="present"]');
  await page.waitForFunction((o) => document.querySelector('.sl-figure')!.classList.contains('is-presenting') === o, on);
  await ready(page);
  // The cards are fitted a frame after the drawing.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

describe('Present mode', () => {
  afterAll(closeBrowser);

  for (const [width, height, grow] of [[1280, 720, 1.15], [1920, 1080, 1.6]] as const) {
    it(`at ${width}×${height} fits the window, draws the plot's text ≥ ${grow}× bigger, and shows only steps, t, Play and Exit`, async () => {
      const s = await openDemo(CASES[0], { width, height });
      try {
        const before = await look(s.page);
        await present(s.page, true);
        for (const query of CASES) {
          await s.page.goto(url(`index.html${query}`));
          await ready(s.page);
          await present(s.page, true);
          const l = await look(s.page);
          expect(l.scroll, query).toEqual(l.window);
          for (const [what, bottom] of Object.entries(l.bottoms)) expect(bottom, `${query}: ${what} ends below the window`).toBeLessThanOrEqual(height);
          expect(l.cardsScroll, `${query}: the step cards scroll`).toBe(false);
          expect(l.plotHeight, query).toBeGreaterThanOrEqual(0.75 * height);
          expect(l.tickText / before.tickText, `${query}: tick labels`).toBeGreaterThanOrEqual(grow);
          expect(l.keyText / before.keyText, `${query}: key labels`).toBeGreaterThanOrEqual(grow);
          expect(l.controls.sort(), query).toEqual([...PRESENT_CONTROLS].sort());
          expect(collisions(await plotBoxes(s.page)), query).toEqual([]);
        }
        // Exit brings the toolbars and the usual plot back.
        await present(s.page, false);
        const after = await look(s.page);
        expect(after.controls).toContain('Present');
        expect(after.controls).toContain('↶ Undo');
        expect(after.plotHeight).toBeLessThanOrEqual(520);
        expect(after.tickText).toBeCloseTo(before.tickText, 0);
        expect(s.problems).toEqual([]);
      } finally {
        await s.close();
      }
    }, 60_000);
  }

  it('the button shows that Present mode is on: it says Exit and changes colour', async () => {
    const s = await openDemo('', { width: 1280, height: 720 });
    try {
      const button = s.page.locator('button[data-control="present"]');
      const off = await button.evaluate((b) => getComputedStyle(b).backgroundColor);
      await present(s.page, true);
      expect(await button.textContent()).toBe('✕ Exit Present');
      // The ✕ is decoration: the name is the words.
      expect(await button.evaluate((b) => b.querySelector('[aria-hidden="true"]')?.textContent)).toBe('✕ ');
      expect(await button.evaluate((b) => getComputedStyle(b).backgroundColor)).not.toBe(off);
      await present(s.page, false);
      expect(await button.textContent()).toBe('Present');
    } finally {
      await s.close();
    }
  });
});
