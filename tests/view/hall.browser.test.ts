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

describe('names a screen reader hears (item 5)', () => {
  it('the arm says each arm by name; toggles and the shortcuts button are named in words', () =>
    withDemo('?views=arm,derivative', async ({ page }) => {
      // The worked example at t = 3: linear p = 0; Catmull-Rom p = 10/27 = 0.37037… ≈ 0.3704.
      expect(await page.textContent('svg[data-plot="arm"] desc')).toBe('At t = 3: Linear: 0 degrees; Catmull-Rom: 0.3704 degrees.');
      const derivative = page.getByRole('button', { name: 'Derivative plot, dp/dt', exact: true });
      expect(await derivative.getAttribute('aria-pressed')).toBe('true');
      expect(await page.getByRole('button', { name: 'Second derivative plot, d²p/dt²', exact: true }).getAttribute('aria-pressed')).toBe('false');
      expect(await page.getByRole('button', { name: 'Keyboard shortcuts', exact: true }).count()).toBe(1);
    }));

  it('the continuity image is named as its heading says', () =>
    withDemo('?views=continuity', async ({ page }) => {
      // Keys at t = 0, 2, 5 are uneven, so the lecture's tangents are C1 in u only.
      const figure = page.locator('.sl-gallery-title', { hasText: 'Catmull-Rom' }).locator('..');
      expect(await figure.locator('h4').textContent()).toBe('Catmull-Rom: C1 in u, not in t');
      expect(await figure.locator('svg > title').textContent()).toBe('Catmull-Rom: C1 in u, not in t');
    }));
});

describe('the arm dials (item 8)', () => {
  it('label 0°, 90°, 180° and 270° where those angles are, clear of the names and values', () =>
    withDemo('?views=arm', async ({ page }) => {
      const dials = await page.$$eval('svg[data-plot="arm"] g.sl-dial', (all) =>
        all.map((g) => {
          const box = (e: Element) => e.getBoundingClientRect();
          const hub = box(g.querySelector('.sl-arm-hub')!);
          const ticks = [...g.querySelectorAll('.sl-arm-tick')].map((t) => ({ text: t.textContent, ...box(t).toJSON() }));
          const texts = [...g.querySelectorAll('.sl-arm-name, .sl-arm-label')].map((t) => box(t).toJSON());
          return { cx: hub.x + hub.width / 2, cy: hub.y + hub.height / 2, ticks, texts };
        }),
      );
      expect(dials).toHaveLength(2);
      type Box = { left: number; right: number; top: number; bottom: number };
      const overlap = (a: Box, b: Box) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
      for (const d of dials) {
        const at = (text: string) => d.ticks.find((t) => t.text === text)!;
        expect(d.ticks.map((t) => t.text)).toEqual(['0°', '90°', '180°', '270°']);
        // Counter-clockwise from the right: 0° right of the hub, 90° above, 180° left, 270° below.
        expect(at('0°').left).toBeGreaterThan(d.cx);
        expect(at('90°').bottom).toBeLessThan(d.cy);
        expect(at('180°').right).toBeLessThan(d.cx);
        expect(at('270°').top).toBeGreaterThan(d.cy);
        for (const t of d.ticks) {
          expect(t.height).toBeGreaterThanOrEqual(12);
          for (const other of d.texts) expect(overlap(t, other), `${t.text} covers a name or value`).toBe(false);
        }
      }
    }));
});

describe('keyboard details (item 9)', () => {
  const activeName = (page: Page) => page.evaluate(() => document.activeElement?.getAttribute('aria-label') ?? document.activeElement?.tagName ?? '');
  const selectedHandles = (page: Page) => page.locator('circle.sl-key-handle.is-selected').count();

  it('Esc on a key releases it and leaves focus on it; → then steps', () =>
    withDemo('', async ({ page }) => {
      await page.focus('circle.sl-key-handle >> nth=1');
      expect(await selectedHandles(page)).toBe(1);
      await page.keyboard.press('Escape');
      expect(await activeName(page)).toMatch(/^Key 1:/);
      expect(await selectedHandles(page)).toBe(0);
      await page.keyboard.press('ArrowRight');
      expect(await page.getAttribute('[aria-current="step"]', 'data-step')).toBe('2');
      expect(new URL(await currentUrl(page)).searchParams.get('keys')).toBe('0:0,2:2,5:-4');
    }));

  it('closing the shortcuts list sends focus back to the button that opened it', () =>
    withDemo('', async ({ page }) => {
      await page.getByRole('button', { name: 'Keyboard shortcuts', exact: true }).focus();
      await page.keyboard.press('Enter');
      expect(await page.locator('.sl-keymap').isVisible()).toBe(true);
      await page.keyboard.press('Escape');
      expect(await page.locator('.sl-keymap').isVisible()).toBe(false);
      expect(await activeName(page)).toBe('Keyboard shortcuts');
    }));

  it('a key tabbed past is let go: one ring, the focus ring', () =>
    withDemo('', async ({ page }) => {
      await page.focus('circle.sl-key-handle >> nth=2');
      await page.keyboard.press('Tab');
      expect(await activeName(page)).not.toMatch(/^Key/);
      expect(await selectedHandles(page)).toBe(0);
      expect(await page.locator('svg[data-plot="main"] .sl-key.is-selected').count()).toBe(0);
    }));

  it('the first Tab stop in the figure skips to the keys, visible when focused', () =>
    withDemo('', async ({ page }) => {
      let presses = 0;
      while (presses < 12 && !(await page.evaluate(() => document.activeElement?.classList.contains('sl-skip')))) {
        await page.keyboard.press('Tab');
        presses++;
      }
      // The page's six actions (preset, theme, present, SVG, PNG, share), then the skip link.
      expect(presses).toBe(7);
      const box = (await page.locator('.sl-skip').boundingBox())!;
      expect(box.width).toBeGreaterThan(40);
      expect(box.height).toBeGreaterThan(20);
      await page.keyboard.press('Enter');
      expect(await activeName(page)).toMatch(/^Key 0:/);
    }));
});

describe('the step list at 1280×720', () => {
  /** Where each card is against the list it scrolls in: whole, out of view, or cut at the list's top or bottom. */
  const cardsSeen = (page: Page) =>
    page.evaluate(() => {
      const list = document.querySelector('.sl-cards')!.getBoundingClientRect();
      return [...document.querySelectorAll<HTMLElement>('.sl-card')].map((card) => {
        const r = card.getBoundingClientRect();
        if (r.bottom <= list.top + 0.5 || r.top >= list.bottom - 0.5) return 'out';
        if (r.top < list.top - 0.5) return 'cut at the top';
        return r.bottom > list.bottom + 0.5 ? 'cut at the bottom' : 'whole';
      });
    });

  it('scrolls the current card in whole and starts at a card’s top: no card is cut across its heading', () =>
    withDemo('?keys=0:0,2:2,5:-4&interpolation=catmull-rom&t=3&step=1', async ({ page }) => {
      // Catmull-Rom's step 3 card is the tallest: the four cards do not fit in 720 px, so the list scrolls.
      const current = (step: number) => expect.poll(async () => (await cardsSeen(page))[step - 1]).toBe('whole');
      const noneCutAtTheTop = async () => expect(await cardsSeen(page)).not.toContain('cut at the top');
      await current(1);
      await noneCutAtTheTop();
      await page.click('button:has-text("Next")');
      await page.click('button:has-text("Next")');
      await current(3);
      // The least scroll that shows card 3 whole cuts card 1 across its middle; the list starts at card 2 instead.
      expect((await cardsSeen(page)).slice(0, 3)).toEqual(['out', 'whole', 'whole']);
      await page.click('button:has-text("Next")');
      // Card 4 ends the list: scrolled to its end, the card above may be cut, as card 4 is at step 1.
      await current(4);
      await page.click('button:has-text("Previous")');
      await page.click('button:has-text("Previous")');
      await page.click('button:has-text("Previous")');
      await current(1);
      await noneCutAtTheTop();
    }, { width: 1280, height: 720 }));
});
