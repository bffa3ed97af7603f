import type { Page } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, currentUrl, hookValue, openDemo, openPage, ready, type Session } from '../support/page';

afterAll(closeBrowser);

/*
 * A t change patches the step cards and a drag redraws one chunk of the curve (issue 6). What is
 * drawn that way must be exactly what a fresh page draws for the same state: the URL holds the
 * whole state, so a second page opened at the first page's URL is the independent reference.
 */

const cards = (page: Page) => page.evaluate(() => document.querySelector('.sl-cards')!.innerHTML);
const curve = (page: Page) =>
  page.evaluate(() => [...document.querySelectorAll('svg[data-plot="main"] path.sl-curve')].map((p) => p.getAttribute('d')));
const dots = (page: Page) =>
  page.evaluate(() => [...document.querySelectorAll('svg[data-plot="main"] path.sl-key-dots')].map((p) => p.getAttribute('d')));

async function freshCopy(from: Session, check: (fresh: Session) => Promise<void>): Promise<void> {
  const address = await currentUrl(from.page);
  const fresh = await openPage(address.slice(address.indexOf('index.html')));
  try {
    await ready(fresh.page);
    await check(fresh);
    expect(fresh.problems).toEqual([]);
  } finally {
    await fresh.close();
  }
}

describe('what is drawn later is drawn', () => {
  it('a 100-key table, built in two parts (a first screen, then the rest), has all 100 rows, each with its key', async () => {
    const keys = Array.from({ length: 100 }, (_, i) => `${i}:${(i % 7) - 3}`).join(',');
    const s = await openDemo(`?keys=${keys}&interpolation=catmull-rom&t=50.5`);
    try {
      const { page } = s;
      await expect.poll(() => page.locator('.sl-table tbody tr').count()).toBe(100);
      // Key 99 is ⟨99, (99 mod 7) − 3 = 1 − 3 = −2⟩; its remove button and its fields name it.
      expect(await page.inputValue('input[data-key="99"][data-field="t"]')).toBe('99');
      expect(await page.inputValue('input[data-key="99"][data-field="p"]')).toBe('−2');
      expect(await page.getAttribute('button.sl-remove[data-key="99"]', 'aria-label')).toBe('Remove key 99');
      // Typing in a late row edits that key: p₉₉ = 2.5 moves the curve's last key.
      await page.fill('input[data-key="99"][data-field="p"]', '2.5');
      await expect.poll(() => page.url()).toContain('99:2.5');
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});

describe('what is redrawn in part equals a fresh drawing', () => {
  it('the step cards after t moves through segments, both ends and both rules equal a fresh page’s', async () => {
    const s = await openDemo('?keys=0:0,1:3,2.5:-1,4:2,5:0.5&interpolation=catmull-rom&t=0.5&step=4');
    try {
      const { page } = s;
      for (const [t, rule] of [['1.25', 'clamp'], ['2.2', 'clamp'], ['-1', 'clamp'], ['4.75', 'extrapolate'], ['7', 'extrapolate'], ['3', 'extrapolate']] as const) {
        await page.selectOption('select[data-control="extrapolation"]', rule);
        await page.fill('input[data-control="t"]', t);
        const patched = await cards(page);
        await freshCopy(s, async (fresh) => {
          expect(await cards(fresh.page)).toBe(patched);
        });
      }
      // The last value, t = 3 in segment 2: u = (3 − 2.5)/(4 − 2.5) = 1/3.
      expect(await hookValue(page, 'u')).toBe(String(1 / 3));
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });

  it('a t move inside one segment keeps the cards’ MathML nodes and rewrites only their numbers', async () => {
    const s = await openDemo('?keys=0:0,1:3,2.5:-1,4:2&interpolation=catmull-rom&t=1.5&step=4');
    try {
      const { page } = s;
      await page.evaluate(() => {
        const maths = document.querySelectorAll('.sl-card math');
        maths.forEach((m, k) => ((m as unknown as { mark: number }).mark = k));
      });
      await page.fill('input[data-control="t"]', '2');
      const kept = await page.evaluate(() =>
        [...document.querySelectorAll('.sl-card math')].filter((m, k) => (m as unknown as { mark?: number }).mark === k).length,
      );
      const total = await page.evaluate(() => document.querySelectorAll('.sl-card math').length);
      expect(total).toBeGreaterThan(5);
      expect(kept).toBe(total);
      // u = (2 − 1)/(2.5 − 1) = 2/3 now, typeset as a fraction in step 2.
      expect(await hookValue(page, 'u')).toBe(String(2 / 3));
      expect(await page.textContent('[data-step="2"] .sl-card-result')).toContain('u = 2/3');
    } finally {
      await s.close();
    }
  });

  it('1,000 keys: a nudged key redraws its chunk; the curve and dots equal a fresh page’s, one command per segment', async () => {
    const keys = Array.from({ length: 1000 }, (_, i) => `${i}:${Math.round(20 * Math.sin(i / 9)) / 10}`).join(',');
    const s = await openDemo(`?keys=${keys}&interpolation=catmull-rom&t=300.5`);
    try {
      const { page } = s;
      const before = await curve(page);
      // 999 segments in chunks of 128: 8 paths, each an M and its segments' C commands.
      expect(before).toHaveLength(8);
      expect(before.map((d) => (d!.match(/C/g) ?? []).length)).toEqual([128, 128, 128, 128, 128, 128, 128, 103]);
      // Key 300 is one of t's handles past the node limit: focus it and nudge it up twice.
      await page.focus('circle.sl-key-handle[aria-label^="Key 300:"]');
      await page.keyboard.press('ArrowUp');
      await page.keyboard.press('ArrowUp');
      const after = await curve(page);
      // Key 300 (value sin(300/9)·2 ≈ 1.9 → 2.1) touches segments 297 … 302, all in chunk 2.
      expect(after.map((d, k) => d === before[k])).toEqual([true, true, false, true, true, true, true, true]);
      const drawnDots = await dots(page);
      await freshCopy(s, async (fresh) => {
        expect(await curve(fresh.page)).toEqual(after);
        expect(await dots(fresh.page)).toEqual(drawnDots);
      });
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});
