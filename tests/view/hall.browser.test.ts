import type { Page } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, currentUrl, withDemo } from '../support/page';

afterAll(closeBrowser);

/** Issue "In front of a hall", items 2 and 4: what play, presets and stepping did to the cards and the undo history. */

const tField = 'input[data-control="t"]';
const undoButton = (page: Page) => page.getByRole('button', { name: /Undo/ });
const keyValue = (page: Page, i: number) => page.inputValue(`input[aria-label="key ${i} value"]`);

describe('pausing Play', () => {
  it('lands t on the 0.1 grid, and no card shows a fraction too long to read', () =>
    withDemo('', async ({ page }) => {
      await page.keyboard.press('Space');
      await page.waitForTimeout(700);
      await page.keyboard.press('Space');
      const t = Number((await page.inputValue(tField)).replace('−', '-'));
      // On the grid: ten times t is a whole number (4.9, not 4.8620032).
      expect(Math.abs(t * 10 - Math.round(t * 10))).toBeLessThan(1e-9);
      expect(new URL(await currentUrl(page)).searchParams.get('t')).toBe(String(t));
      // Fractions on the cards have denominators of at most three digits, numerators of at most six.
      const fractions = await page.$$eval('.sl-figure math mfrac', (all) =>
        all
          .filter((f) => f.children[0]?.localName === 'mn' && f.children[1]?.localName === 'mn')
          .map((f) => [f.children[0]!.textContent ?? '', f.children[1]!.textContent ?? ''] as const),
      );
      expect(fractions.length).toBeGreaterThan(0);
      for (const [num, den] of fractions) {
        expect(den.length, `${num}/${den}`).toBeLessThanOrEqual(3);
        expect(num.length, `${num}/${den}`).toBeLessThanOrEqual(6);
      }
    }));

  it('the t field shows a long typed t whole', () =>
    withDemo('', async ({ page }) => {
      await page.fill(tField, '4.86200321');
      const { scroll, client } = await page.$eval(tField, (n) => ({ scroll: n.scrollWidth, client: n.clientWidth }));
      expect(scroll).toBeLessThanOrEqual(client);
    }));
});

describe('presets and steps in the undo history', () => {
  it('a preset is one undoable change: Undo brings the edited key 1 back', () =>
    withDemo('', async ({ page }) => {
      await page.fill('input[aria-label="key 1 value"]', '3');
      await page.keyboard.press('Tab');
      expect(await keyValue(page, 1)).toBe('3');
      await page.selectOption('select[data-control="preset"]', 'angle');
      expect(await undoButton(page).isEnabled()).toBe(true);
      await page.locator('body').click({ position: { x: 2, y: 2 } });
      await page.keyboard.press('Control+z');
      expect(await keyValue(page, 1)).toBe('3');
      expect(new URL(await currentUrl(page)).searchParams.get('keys')).toContain('2:3');
    }));

  it('stepping is not an edit: Ctrl+Z after Next undoes the key move, and the step stays', () =>
    withDemo('', async ({ page }) => {
      const before = await keyValue(page, 1);
      await page.fill('input[aria-label="key 1 value"]', '3');
      await page.keyboard.press('Tab');
      await page.getByRole('button', { name: 'Next step' }).click();
      expect(await page.getAttribute('[aria-current="step"]', 'data-step')).toBe('2');
      await page.locator('body').click({ position: { x: 2, y: 2 } });
      await page.keyboard.press('Control+z');
      expect(await keyValue(page, 1)).toBe(before);
      expect(await page.getAttribute('[aria-current="step"]', 'data-step')).toBe('2');
      expect(await undoButton(page).isEnabled()).toBe(false);
    }));
});
