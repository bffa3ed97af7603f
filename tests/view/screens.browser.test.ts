import { afterAll, describe, expect, it } from 'vitest';
import { TEXT_BOXES, cardScrollbars, horizontalOverflow, overlappingBoxes } from '../support/geometry';
import { closeBrowser, openPage, ready, screenshotPath } from '../support/page';

afterAll(closeBrowser);

const SIZES = [
  { name: 'desktop', width: 1280, height: 720 },
  { name: 'phone', width: 390, height: 844 },
] as const;

describe('screenshots a lecturer would accept', () => {
  for (const size of SIZES) {
    for (const colorScheme of ['light', 'dark'] as const) {
      it(`${size.name} ${colorScheme}: the plot and the current step fit, nothing clipped`, async () => {
        const s = await openPage('index.html', { width: size.width, height: size.height, colorScheme });
        try {
          const { page } = s;
          await ready(page);
          await page.screenshot({ path: screenshotPath(`demo-${size.name}-${colorScheme}`) });
          await page.goto(page.url().split('?')[0] + '?keys=0:0,1:3,4:1,6:2&interpolation=catmull-rom&extrapolation=extrapolate&t=2&step=3');
          await ready(page);
          await page.screenshot({ path: screenshotPath(`demo-${size.name}-${colorScheme}-catmull-rom`) });
          expect(await page.evaluate(horizontalOverflow)).toBeLessThanOrEqual(0);
          expect(await page.evaluate(overlappingBoxes, TEXT_BOXES)).toEqual([]);
          expect(await page.evaluate(cardScrollbars)).toEqual([]);
          if (size.name === 'desktop') {
            // Plot and the current step card are both inside the first screen.
            const plot = await page.locator('svg[data-plot="main"]').boundingBox();
            const card = await page.locator('[aria-current="step"]').boundingBox();
            expect(plot!.y + plot!.height).toBeLessThanOrEqual(size.height);
            expect(card!.y + card!.height).toBeLessThanOrEqual(size.height);
          }
          if (size.name === 'desktop' && colorScheme === 'light') {
            await page.fill('input[data-key="1"][data-field="t"]', '2,5');
            await page.focus('.sl-cards');
            await page.keyboard.press('?');
            await page.screenshot({ path: screenshotPath('demo-desktop-light-full'), fullPage: true });
          }
          expect(s.problems).toEqual([]);
        } finally {
          await s.close();
        }
      });
    }
  }
});
