import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, openPage, ready, withDemo } from '../support/page';

/*
 * The figure's text in as few font families as it needs (issue 12's cold first layout): in a fresh
 * Chromium on Linux, every family a layout meets first is a synchronous lookup in the browser
 * process, and the first render waits for each one (BENCHMARKS.md, seventh stop).
 */
describe("the figure's fonts", () => {
  afterAll(closeBrowser);

  it("the plot's tick labels are in the figure's face, not the sans-serif d3-axis writes on its axes", async () => {
    await withDemo('', async ({ page }) => {
      const fonts = await page.evaluate(() => ({
        figure: getComputedStyle(document.querySelector('.sl-figure')!).fontFamily,
        ticks: [...document.querySelectorAll('svg[data-plot="main"] .sl-axis .tick text')].map((t) => getComputedStyle(t).fontFamily),
      }));
      expect(fonts.ticks.length).toBeGreaterThan(4);
      expect(new Set(fonts.ticks)).toEqual(new Set([fonts.figure]));
    });
  });

  it('the demo page and its figure name one font stack, so the page\'s first layout has looked up the figure\'s families', async () => {
    await withDemo('', async ({ page }) => {
      const [body, figure] = await page.evaluate(() => [document.body, document.querySelector('.sl-figure')!].map((e) => getComputedStyle(e).fontFamily));
      expect(figure).toBe(body);
    });
  });

  it("a <spline-lookup> element's own box and its figure name the same stack as the demo's", async () => {
    const s = await openPage('example-course-page.html');
    try {
      await ready(s.page, 'spline-lookup');
      const [embed, figure] = await s.page.evaluate(() => {
        const root = document.querySelector('spline-lookup')!.shadowRoot!;
        return [root.querySelector('.sl-embed')!, root.querySelector('.sl-figure')!].map((e) => getComputedStyle(e).fontFamily);
      });
      expect(embed).toBe(figure);
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});
