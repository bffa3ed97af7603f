import type { Frame } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, openPage, ready } from '../support/page';

afterAll(closeBrowser);

interface Box { top: number; bottom: number; left: number; right: number }

/** The plot's and the current card's boxes in the frame's own viewport, and that viewport. */
async function boxesIn(frame: Frame | import('playwright-core').Page) {
  return frame.evaluate(() => {
    const root = document.querySelector('spline-lookup')!.shadowRoot!;
    const box = (e: Element | null) => {
      if (!e) return null;
      const r = e.getBoundingClientRect();
      return { top: r.top, bottom: r.bottom, left: r.left, right: r.right };
    };
    return {
      plot: box(root.querySelector('svg.sl-plot')),
      card: box(root.querySelector('.sl-card[aria-current="step"]')),
      current: root.querySelector('.sl-card[aria-current="step"] .sl-card-num')?.textContent?.trim(),
      viewport: { top: 0, left: 0, bottom: innerHeight, right: innerWidth },
    };
  });
}

function expectInside(inner: Box | null, outer: Box): void {
  expect(inner).not.toBeNull();
  expect(inner!.top).toBeGreaterThanOrEqual(outer.top);
  expect(inner!.left).toBeGreaterThanOrEqual(outer.left);
  expect(inner!.bottom).toBeLessThanOrEqual(outer.bottom);
  expect(inner!.right).toBeLessThanOrEqual(outer.right);
}

describe('embed.html fitted to the height its iframe gets', () => {
  it('shows the plot and step 3 whole in the example course page at 1280×720', async () => {
    const s = await openPage('example-course-page.html', { width: 1280, height: 720 });
    try {
      const iframe = (await s.page.$('iframe.lecture-frame'))!;
      await iframe.scrollIntoViewIfNeeded();
      const frame = (await iframe.contentFrame())!;
      await ready(frame, 'spline-lookup');
      // The fit settles after the first drawing; poll the geometry, not a guessed delay.
      await expect.poll(async () => {
        const b = await boxesIn(frame);
        return b.card!.bottom <= b.viewport.bottom;
      }, { timeout: 5000 }).toBe(true);
      const b = await boxesIn(frame);
      expect(b.current).toBe('3');
      expectInside(b.plot, b.viewport);
      expectInside(b.card, b.viewport);
      // A plot still worth looking at, not squeezed to nothing.
      expect(b.plot!.bottom - b.plot!.top).toBeGreaterThanOrEqual(160);
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });

  it('shows the plot and step 3 whole in the share snippet’s 640×560 iframe', async () => {
    const s = await openPage('embed.html?keys=0:0,2:2,5:-4&interpolation=catmull-rom&t=3&step=3&controls=steps', { width: 640, height: 560 });
    try {
      await ready(s.page, 'spline-lookup');
      await expect.poll(async () => {
        const b = await boxesIn(s.page);
        return b.card!.bottom <= b.viewport.bottom;
      }, { timeout: 5000 }).toBe(true);
      const b = await boxesIn(s.page);
      expect(b.current).toBe('3');
      expectInside(b.plot, b.viewport);
      expectInside(b.card, b.viewport);
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});
