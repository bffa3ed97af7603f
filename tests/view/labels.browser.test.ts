import { readFileSync } from 'node:fs';
import { afterAll, describe, expect, it } from 'vitest';
import { PRESETS } from '../../src/model/presets';
import { closeBrowser, openPage, ready, url, withDemo, type Session } from '../support/page';
import { collisions, plotBoxes as boxes } from '../support/plot-boxes';

/*
 * Labels on the plot never cover each other or a marker (key dot, control point, the current
 * point, the faint handle squares, de Casteljau's points, the dashed lines outside the keys), over the presets, the lecture's bad
 * cases, all four steps, both interpolations and four viewports. Boxes come from the browser's
 * own layout (getBoundingClientRect; the squares from their path), not from the placement code.
 */

/** The presets (chosen in the demo's menu), and the reports that no preset shows. */
const CASES = [
  ...PRESETS.map((p) => ({ preset: p.id })),
  { query: 'index.html?values=0,6,12,0,6&t=1.5' },
  { query: 'index.html?keys=0:0,2:2,5:-4&t=3&views=casteljau' },
];
const VIEWPORTS = [[1024, 768], [1280, 720], [1920, 1080], [390, 844]] as const;

describe('labels on the plot', () => {
  afterAll(closeBrowser);

  for (const [width, height] of VIEWPORTS) {
    it(`cover no label and no marker at ${width}×${height}, every preset, step and interpolation`, async () => {
      const s: Session = await openPage('index.html', { width, height });
      await ready(s.page);
      const found: string[] = [];
      try {
        for (const c of CASES) {
          if ('preset' in c) await s.page.selectOption('select[data-control="preset"]', c.preset);
          else await s.page.goto(url(c.query));
          await ready(s.page);
          for (const interpolation of ['linear', 'catmull-rom']) {
            await s.page.selectOption('select[data-control="interpolation"]', interpolation);
            await s.page.waitForFunction((cubic) => document.querySelector('svg[data-plot="main"]')!.classList.contains('is-cubic') === cubic, interpolation !== 'linear');
            // The arrow keys walk the steps when no control has the focus.
            await s.page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
            for (let step = 1; step <= 4; step++) {
              await s.page.keyboard.press(step === 1 ? 'Home' : 'ArrowRight');
              await s.page.waitForFunction((n) => document.querySelector(`[data-layer-step="${n}"].is-current`), step);
              for (const hit of collisions(await boxes(s.page))) found.push(`${"query" in c ? c.query : c.preset} ${interpolation} step ${step}: ${hit}`);
            }
          }
        }
        expect(found).toEqual([]);
        expect(s.problems).toEqual([]);
      } finally {
        await s.close();
      }
    }, 60_000);
  }
  it('the exported SVG carries the placed positions: the worked example under Catmull-Rom, step 4', () =>
    withDemo('?keys=0:0,2:2,5:-4&interpolation=catmull-rom&t=3&step=4', async ({ page }) => {
      // (text, x, y) of every non-empty label, live and in the file, in document order.
      const live = await page.$$eval('svg[data-plot="main"] text', (ts) =>
        ts.filter((t) => t.textContent).map((t) => [t.textContent, t.getAttribute('x'), t.getAttribute('y')].join(' ')));
      const [download] = await Promise.all([page.waitForEvent('download'), page.click('button[data-control="export-svg"]')]);
      const file = readFileSync((await download.path())!, 'utf8');
      const exported = [...file.matchAll(/<text([^>]*)>([^<]+)<\/text>/g)].map(([, attrs, content]) => {
        const attr = (name: string) => new RegExp(`\\s${name}="([^"]*)"`).exec(attrs!)?.[1] ?? null;
        return [content!.replace(/&lt;/g, '<').replace(/&amp;/g, '&'), attr('x'), attr('y')].join(' ');
      });
      expect(exported).toEqual(live);
      // The report: b₁ was under "p(3) = 10/27"; on the page now their boxes are apart.
      const [b1, result] = await Promise.all(['.sl-control text >> text="b₁"', 'text.sl-result-label'].map((sel) => page.locator(sel).boundingBox()));
      const apart = b1!.x + b1!.width <= result!.x || result!.x + result!.width <= b1!.x || b1!.y + b1!.height <= result!.y || result!.y + result!.height <= b1!.y;
      expect(apart).toBe(true);
    }));

  it('the faint squares of the other segments have a legend under Catmull-Rom, none under linear', async () => {
    await withDemo('?values=0,6,12,0,6&interpolation=catmull-rom&t=1.5&step=3', async ({ page }) => {
      expect(await page.locator('svg[data-plot="main"] .sl-legend').textContent()).toBe('other segments’ b₁, b₂');
      expect(await page.locator('svg[data-plot="main"] .sl-legend').isVisible()).toBe(true);
      // The plot is one image to a screen reader: its description says it too.
      expect(await page.locator('svg[data-plot="main"] desc').textContent()).toContain('Faint squares: other segments’ b₁, b₂.');
    });
    await withDemo('?values=0,6,12,0,6&interpolation=linear&t=1.5&step=3', async ({ page }) => {
      expect(await page.locator('svg[data-plot="main"] .sl-legend').count()).toBe(0);
      expect(await page.locator('svg[data-plot="main"] desc').textContent()).not.toContain('Faint squares');
    });
  });
});
