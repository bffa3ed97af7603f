import type { Page } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, currentUrl, hooksOf, hookValue, openDemo, openPage, ready, url, withDemo } from '../support/page';

afterAll(closeBrowser);

/*
 * Issue 12: the math's schemes beyond the lecture's (spline/schemes.ts) are a chunk of their own,
 * loaded when a state first needs one. The lecture's keys <0,0>, <2,2>, <5,−4> at t = 3: linear
 * p = 2·(2/3) + (−4)·(1/3) = 0; natural: 2m0 + m1 = 3, 3m0 + 10m1 + 2m2 = −3, m1 + 2m2 = −6 give
 * m = [8/5, −1/5, −29/10], so on [2, 5] b1 = 2 + (3/3)(−1/5) = 1.8, b2 = −4 − (3/3)(−29/10) = −1.1,
 * and at u = 1/3: p = (8/27)·2 + (4/9)·1.8 + (2/9)·(−1.1) + (1/27)·(−4) = 1.
 */
const schemesFetched = (page: Page) =>
  page.evaluate(() => performance.getEntriesByType('resource').some((e) => /\/assets\/schemes-[\w-]+\.js$/.test(e.name)));
const interpolation = (page: Page) => page.inputValue('select[data-control="interpolation"]');

describe('the schemes load with the state that needs them', () => {
  it('a first visit to the worked example does not fetch them; the menu’s natural does, then shows p(3) = 1; Undo is one step back to p = 0, Redo natural again', () =>
    withDemo('', async ({ page }) => {
      expect(await hookValue(page, 'p')).toBe('0');
      expect(await schemesFetched(page)).toBe(false);
      await page.selectOption('select[data-control="interpolation"]', 'natural');
      await ready(page);
      expect(await schemesFetched(page)).toBe(true);
      expect(await hookValue(page, 'p')).toBe('1');
      expect(await hookValue(page, 'controls')).toBe('2,1.8,-1.1,-4');
      expect(await currentUrl(page)).toContain('interpolation=natural');
      await page.click('[data-control="undo"]');
      expect(await hookValue(page, 'p')).toBe('0');
      expect(await interpolation(page)).toBe('linear');
      await page.click('[data-control="redo"]');
      expect(await hookValue(page, 'p')).toBe('1');
      expect(await page.locator('[role="alert"]').textContent()).toBe('');
    }));

  it('a URL that asks for a B-spline waits for them: the first render is the B-spline’s, the three keys drawn as its control polygon', () =>
    withDemo('?interpolation=b-spline&t=3', async ({ page }) => {
      expect(await schemesFetched(page)).toBe(true);
      expect(await interpolation(page)).toBe('b-spline');
      const vertices = await page.evaluate(() => document.querySelector('path.sl-de-boor')?.getAttribute('d')?.split(/[ML]/).filter(Boolean).length ?? 0);
      expect(vertices).toBe(3);
      expect(await page.locator('[role="alert"]').textContent()).toBe('');
    }));

  it('offline, without the cache, the menu’s natural says its code could not be loaded and keeps linear’s p = 0; back online, choosing it again applies it', async () => {
    const s = await openDemo('');
    try {
      await s.context.setOffline(true);
      await s.page.selectOption('select[data-control="interpolation"]', 'natural');
      await expect.poll(() => s.page.locator('[role="alert"]').textContent()).toContain('could not be loaded');
      await ready(s.page);
      expect(await hookValue(s.page, 'p')).toBe('0');
      expect(await interpolation(s.page)).toBe('linear');
      expect(await currentUrl(s.page)).not.toContain('interpolation=natural');
      // Nothing was recorded: Undo is still disabled, as on a fresh page.
      expect(await s.page.getAttribute('[data-control="undo"]', 'aria-disabled')).toBe('true');
      await s.context.setOffline(false);
      await s.page.selectOption('select[data-control="interpolation"]', 'natural');
      await ready(s.page);
      expect(await hookValue(s.page, 'p')).toBe('1');
      expect(await s.page.locator('[role="alert"]').textContent()).toBe('');
    } finally {
      await s.context.setOffline(false);
      await s.close();
    }
  });

  it('a URL asking for natural when the chunk cannot be fetched: the worked example (p = 0) and a message that says why', async () => {
    const s = await openPage('');
    try {
      await s.page.route(/\/assets\/schemes-[\w-]+\.js$/, (route) => route.abort());
      await s.page.goto(url('index.html?interpolation=natural&t=3'));
      await ready(s.page);
      expect(await hookValue(s.page, 'p')).toBe('0');
      expect(await interpolation(s.page)).toBe('linear');
      expect(await s.page.locator('[role="alert"]').textContent()).toContain('could not be loaded');
    } finally {
      await s.close();
    }
  });

  it('the element loads them from the folder beside spline-lookup.js when its attribute asks: natural shows p(3) = 1 on the lecture’s keys', async () => {
    const s = await openPage('fixtures/host.html');
    const scripts = () => s.page.evaluate(() => performance.getEntriesByType('resource').map((e) => new URL(e.name).pathname).filter((n) => n.endsWith('.js')));
    try {
      await ready(s.page, '#a');
      // The first render of the host's linear figures needs no scheme: nothing named schemes fetched yet.
      expect((await scripts()).filter((n) => n.includes('schemes'))).toEqual([]);
      await s.page.evaluate(() => document.querySelector('#a')!.setAttribute('interpolation', 'natural'));
      await expect.poll(async () => (await hooksOf(s.page, '#a')).controls).toBe('2,1.8,-1.1,-4');
      await ready(s.page, '#a');
      expect((await hooksOf(s.page, '#a')).p).toBe('1');
      // One chunk, from the folder beside the script.
      expect((await scripts()).filter((n) => n.includes('schemes'))).toEqual([expect.stringMatching(/^\/spline-lookup\/schemes-[\w-]{8}\.js$/)]);
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});
