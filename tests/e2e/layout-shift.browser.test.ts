import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, openPage, ready, url } from '../support/page';

afterAll(closeBrowser);

/*
 * No layout shift at start-up (issue 12: Lighthouse's CLS 0.062 on the demo, 0.088 on the course
 * page). On a slow network the page paints before its scripts run, then the figure appears; the
 * test makes that order certain by holding every script until the page has painted, and sums the
 * layout-shift entries of the whole load.
 */
const PAGES = [
  { name: 'the demo', path: 'index.html', host: undefined },
  { name: 'the course page', path: 'example-course-page.html', host: 'spline-lookup' },
];
const SCREENS = [
  { width: 412, height: 823 },
  { width: 1280, height: 720 },
];

describe('the figure appears without moving what the page painted before it', () => {
  for (const { name, path, host } of PAGES) {
    for (const screen of SCREENS) {
      it(`${name} at ${screen.width}×${screen.height}: scripts held until the first paint, cumulative layout shift 0`, async () => {
        const s = await openPage('', screen);
        try {
          const { page } = s;
          await page.addInitScript(() => {
            const w = window as unknown as { shifts: number[]; shiftObserver: PerformanceObserver };
            w.shifts = [];
            const keep = (list: PerformanceEntry[]) => {
              for (const e of list as (PerformanceEntry & { value: number; hadRecentInput: boolean })[]) if (!e.hadRecentInput) w.shifts.push(e.value);
            };
            w.shiftObserver = new PerformanceObserver((list) => keep(list.getEntries()));
            w.shiftObserver.observe({ type: 'layout-shift', buffered: true });
          });
          let release!: () => void;
          const painted = new Promise<void>((ok) => (release = ok));
          await page.route(/\.js(\?.*)?$/, async (route) => {
            await painted;
            await route.continue();
          });
          const loaded = page.goto(url(path));
          await page.waitForFunction(() => performance.getEntriesByType('paint').some((e) => e.name === 'first-contentful-paint'));
          release();
          await loaded;
          await ready(page, host);
          // Two frames after the figure is complete: every shift of its first drawings has been measured.
          const total = await page.evaluate(async () => {
            await new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok)));
            const w = window as unknown as { shifts: number[]; shiftObserver: PerformanceObserver };
            for (const e of w.shiftObserver.takeRecords() as (PerformanceEntry & { value: number; hadRecentInput: boolean })[]) if (!e.hadRecentInput) w.shifts.push(e.value);
            return w.shifts.reduce((a, b) => a + b, 0);
          });
          expect(total).toBe(0);
          expect(s.problems).toEqual([]);
        } finally {
          await s.close();
        }
      });
    }
  }
});
