import type { CDPSession, Page } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, hookValue, openDemo, tick, type Session } from '../support/page';

/*
 * A student on a phone drags with a finger: real touch events (CDP Input.dispatchTouchEvent, as
 * the touchscreen sends them) on a 390 × 844 touch viewport, against the worked example.
 */

afterAll(closeBrowser);

/** A finger put down at `from`, moved in steps to `to`, lifted. */
async function swipe(cdp: CDPSession, from: [number, number], to: [number, number], steps = 6): Promise<void> {
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: from[0], y: from[1] }] });
  for (let k = 1; k <= steps; k++) {
    const x = from[0] + ((to[0] - from[0]) * k) / steps;
    const y = from[1] + ((to[1] - from[1]) * k) / steps;
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y }] });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

async function phone(query = ''): Promise<Session & { cdp: CDPSession }> {
  const s = await openDemo(query, { width: 390, height: 844, touch: true });
  return { ...s, cdp: await s.context.newCDPSession(s.page) };
}

describe('touch on a phone', () => {
  it('a finger on key 2 ⟨5, −4⟩ moved up to p = −2 gives p(3) = 2 + (−2 − 2)/3 = 2/3; the page does not scroll', async () => {
    const s = await phone();
    try {
      const { page, cdp } = s;
      const box = (await page.locator('circle.sl-key-handle').nth(2).boundingBox())!;
      const from: [number, number] = [box.x + box.width / 2, box.y + box.height / 2];
      const target = await tick(page, 'y', '−2');
      const scrolled = await page.evaluate(() => window.scrollY);
      await swipe(cdp, from, [from[0], target]);
      expect(await hookValue(page, 'controls')).toBe('2,-2');
      expect(await hookValue(page, 'p')).toBe(String(2 / 3));
      expect(await page.evaluate(() => window.scrollY)).toBe(scrolled);
      await expect.poll(() => page.url()).toContain('keys=0:0,2:2,5:-2');
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });

  it('a finger on the plot moved from t = 3 to t = 4 gives u = (4 − 2)/(5 − 2) = 2/3, p = −2', async () => {
    const s = await phone();
    try {
      const { page, cdp } = s;
      const y = (await tick(page, 'y', '0')) - 30;
      // A phone's axis has ticks 0, 2, 4: t = 3 is halfway between 2 and 4.
      const x2 = await tick(page, 'x', '2');
      const x4 = await tick(page, 'x', '4');
      await swipe(cdp, [(x2 + x4) / 2, y], [x4, y]);
      expect(await hookValue(page, 'u')).toBe(String(2 / 3));
      expect(await hookValue(page, 'p')).toBe('-2');
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});

describe('the plot on a phone', () => {
  it('names b1 and b2 of the segment in use, not b0 and b3, which sit on keys already labelled; a desktop names all four', async () => {
    const query = '?keys=0:0,1:3,2.5:-1,4:2,5:0.5&interpolation=catmull-rom&t=2&step=3';
    const names = (page: Page) => page.$$eval('svg[data-plot="main"] g.sl-control text', (ts) => ts.map((t) => t.textContent));
    const s = await phone(query);
    try {
      expect(await names(s.page)).toEqual(['', 'b₁', 'b₂', '']);
      // The step 3 card still names all four.
      expect(await s.page.locator('[data-step="3"] .sl-formula math').count()).toBe(4);
    } finally {
      await s.close();
    }
    const desk = await openDemo(query);
    try {
      expect(await names(desk.page)).toEqual(['b₀', 'b₁', 'b₂', 'b₃']);
    } finally {
      await desk.close();
    }
  });
});
