import { afterAll, describe, expect, it } from 'vitest';
import { alertsOf, closeBrowser, hooksOf, num, openPage, ready } from '../support/page';

afterAll(closeBrowser);

describe('embed.html, for pages that allow only iframes', () => {
  it('shows the state from its URL inside an iframe of another page, under the strict CSP', async () => {
    const s = await openPage('fixtures/iframe.html');
    try {
      const frame = s.page.frameLocator('#figure');
      await frame.locator('spline-lookup').waitFor({ state: 'attached' });
      const handle = await s.page.$('#figure');
      const content = (await handle!.contentFrame())!;
      await ready(content, 'spline-lookup');
      const trace = await hooksOf(content, 'spline-lookup');
      expect(num(trace.segment)).toBe(0);
      expect(num(trace.u)).toBe(0.25);
      expect(num(trace.p)).toBe(2);
      expect(await alertsOf(content, 'spline-lookup')).toBe('');
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });

  it('maps every URL parameter to the attribute of the same name, and reports a bad one inside the figure', async () => {
    const s = await openPage('embed.html?values=1,3,2&t0=0&dt=2&interpolation=linear&t=3&step=2&editable=0&controls=steps,bogus');
    try {
      await ready(s.page, 'spline-lookup');
      const attrs = await s.page.evaluate(() => {
        const el = document.querySelector('spline-lookup')!;
        return Object.fromEntries(el.getAttributeNames().map((n) => [n, el.getAttribute(n)]));
      });
      expect(attrs).toEqual({ values: '1,3,2', t0: '0', dt: '2', interpolation: 'linear', t: '3', step: '2', controls: 'steps,bogus' });
      const trace = await hooksOf(s.page, 'spline-lookup');
      // Keys <0,1>, <2,3>, <4,2>: t = 3 is in segment 1 with u = 1/2, p = 2.5.
      expect(num(trace.segment)).toBe(1);
      expect(num(trace.u)).toBe(0.5);
      expect(num(trace.p)).toBe(2.5);
      expect(await alertsOf(s.page, 'spline-lookup')).toMatch(/controls.*bogus/);
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});

describe('the example course page', () => {
  it('shows both figures, one element and one iframe, with no CSP violation', async () => {
    const s = await openPage('example-course-page.html', { width: 800 });
    try {
      await ready(s.page, 'spline-lookup');
      const a = await hooksOf(s.page, 'spline-lookup');
      expect(num(a.u)).toBeCloseTo(1 / 3, 12);
      expect(num(a.p)).toBeCloseTo(0, 12);
      // Its figure is loading=lazy, and the exercise below it: neither is drawn until the reader comes near.
      expect(await s.page.evaluate(() => document.querySelector('#exercise-7')!.shadowRoot!.querySelector('svg'))).toBeNull();
      await s.page.locator('iframe').scrollIntoViewIfNeeded();
      const frame = (await (await s.page.$('iframe'))!.contentFrame())!;
      await ready(frame, 'spline-lookup');
      const b = await hooksOf(frame, 'spline-lookup');
      expect(num(b.segment)).toBe(1);
      expect(num(b.p)).toBeCloseTo(10 / 27, 12);
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});
