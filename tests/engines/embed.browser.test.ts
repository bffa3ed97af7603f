import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type Engine, type EnginePage, type Viewport, launchEngine, selectedEngines } from '../support/engines/index.ts';
import { click, currentStep, hooks, ready } from '../support/engines/figure.ts';

/*
 * The figure in other people's pages, in every engine: two <spline-lookup> elements in the
 * hostile host page (tests/fixtures/host.html, its CSS fighting everything, under the strict
 * CSP), and embed.html as an iframe page gets it.
 */

interface SplineEvent {
  id: string;
  detail: { keys: { t: number; p: number }[]; options: Record<string, string>; t: number; step: number; source: string };
}
const events = (page: EnginePage) => page.evaluate(() => (window as unknown as { splineEvents: SplineEvent[] }).splineEvents, null);
const attributes = (page: EnginePage, id: string) =>
  page.evaluate((id) => {
    const el = document.getElementById(id)!;
    return { t: el.getAttribute('t'), step: el.getAttribute('step') };
  }, id);

for (const name of selectedEngines()) {
  describe(`<spline-lookup> and embed.html in ${name}`, () => {
    let engine: Engine;
    beforeAll(async () => {
      engine = await launchEngine(name);
    });
    afterAll(() => engine?.quit());

    async function withPage(path: string, viewport: Viewport, body: (page: EnginePage) => Promise<void>): Promise<void> {
      const page = await engine.open(path, viewport);
      try {
        await body(page);
        expect(await page.problems()).toEqual([]);
      } finally {
        await page.close();
      }
    }

    it('two figures in the hostile host page: each its own example, an attribute update, spline-change from the page and from the keyboard', () =>
      withPage('fixtures/host.html', { width: 1280, height: 720 }, async (page) => {
        await ready(page, '#a');
        await ready(page, '#b');
        // #a is the worked example at t = 3: segment 1, u = 1/3, p = 0. #b is <0,0>, <4,8> at t = 1: u = 1/4, p = 2.
        let a = await hooks(page, '#a');
        expect([a.segment, Number(a.u), a.p]).toEqual(['1', 1 / 3, '0']);
        const b = await hooks(page, '#b');
        expect([b.segment, b.u, b.p]).toEqual(['0', '0.25', '2']);
        // The host's CSS stays out of the figures and theirs out of the host's text.
        expect(await page.evaluate(() => getComputedStyle(document.querySelector('#sentinel')!).color, null)).toBe('rgb(255, 0, 0)');

        // The page sets t = 4 on #a: u = (4 − 2)/(5 − 2) = 2/3, p = 2 + (−4 − 2)·2/3 = −2.
        await page.evaluate(() => document.querySelector('#a')!.setAttribute('t', '4'), null);
        await page.waitFor('#a to show t = 4', () => document.querySelector('#a')!.shadowRoot!.querySelector('[data-trace="u"]')?.getAttribute('data-value')?.startsWith('0.66'), null);
        a = await hooks(page, '#a');
        expect(Number(a.u)).toBeCloseTo(2 / 3, 12);
        expect(Number(a.p)).toBeCloseTo(-2, 12);
        expect(await events(page)).toEqual([
          {
            id: 'a',
            detail: {
              keys: [{ t: 0, p: 0 }, { t: 2, p: 2 }, { t: 5, p: -4 }],
              options: { interpolation: 'linear', extrapolation: 'clamp', tangents: 'uniform' },
              t: 4,
              step: 1,
              source: 'attribute',
            },
          },
        ]);

        // The keyboard, on the focused figure only: Tab into #a, → to step 2, ] for t + 0.1.
        await page.press('Tab');
        expect(await page.evaluate(() => document.activeElement?.id, null)).toBe('a');
        await page.press('ArrowRight');
        await page.press(']');
        await page.waitFor('#a to write t back', () => document.querySelector('#a')!.getAttribute('t') === '4.1', null);
        expect(await attributes(page, 'a')).toEqual({ t: '4.1', step: '2' });
        expect(await attributes(page, 'b')).toEqual({ t: '1', step: null });
        expect((await events(page)).slice(1).map((e) => [e.id, e.detail.source, e.detail.step, e.detail.t])).toEqual([
          ['a', 'user', 2, 4],
          ['a', 'user', 2, 4.1],
        ]);
        expect(await hooks(page, '#b')).toEqual(b);
      }));

    it('embed.html shows the state from its URL, fitted to a 640×560 iframe, and Next steps on', () =>
      withPage('embed.html?values=1,3,2&t0=0&dt=2&interpolation=linear&t=3&step=2', { width: 640, height: 560 }, async (page) => {
        await ready(page, 'spline-lookup');
        // Keys <0,1>, <2,3>, <4,2>: t = 3 lies in segment 1 = [2, 4], u = 1/2, p = 3 + (2 − 3)/2 = 5/2.
        const h = await hooks(page, 'spline-lookup');
        expect([h.segment, h.u, h.p]).toEqual(['1', '0.5', '2.5']);
        expect(await currentStep(page, 'spline-lookup')).toBe('2');
        // The fit settles a frame or two after the first drawing: wait for it, then measure.
        await page.waitFor(
          'the current card to end inside the viewport',
          () => document.querySelector('spline-lookup')!.shadowRoot!.querySelector('.sl-card[aria-current="step"]')!.getBoundingClientRect().bottom <= innerHeight,
          null,
        );
        const card = await page.rect('.sl-card[aria-current="step"]', 'spline-lookup');
        const plot = await page.rect('svg[data-plot="main"]', 'spline-lookup');
        for (const box of [card, plot]) {
          expect(box.y).toBeGreaterThanOrEqual(0);
          expect(box.y + box.height).toBeLessThanOrEqual(560);
          expect(box.x + box.width).toBeLessThanOrEqual(640);
        }
        await click(page, 'button[aria-label="Next step"]', 'spline-lookup');
        expect(await currentStep(page, 'spline-lookup')).toBe('3');
        expect(await page.evaluate(() => document.querySelector('spline-lookup')!.getAttribute('step'), null)).toBe('3');
      }));

    // The figure's first state and panels whose code comes as chunks (the schemes' math, the toolbar and the Views
    // group): it waits for both, then draws. Natural on the worked example: p(3) = 1 (tests/view/schemes-loading).
    it('embed.html with a natural spline, the toolbar and the Views group from its first drawing: p(3) = 1, the menu on natural', () =>
      withPage('embed.html?interpolation=natural&t=3&controls=steps,toolbar,views', { width: 1280, height: 720 }, async (page) => {
        await ready(page, 'spline-lookup');
        expect(Number((await hooks(page, 'spline-lookup')).p)).toBeCloseTo(1, 12);
        expect(await page.evaluate(() => {
          const root = document.querySelector('spline-lookup')!.shadowRoot!;
          return { menu: root.querySelector<HTMLSelectElement>('select[data-control="interpolation"]')?.value, views: root.querySelectorAll('.sl-views button[data-control^="view-"]').length, errors: root.querySelector('[role="alert"]')?.textContent ?? '' };
        }, null)).toEqual({ menu: 'natural', views: 7, errors: '' });
      }));

    // loading="lazy" (tests/fixtures/lazy.html): a figure 4,000 px down waits, its place held by the page's
    // :state(waiting) rule, and is drawn once scrolled within a screen of the view. <0,0>, <4,8> at t = 1: u = 1/4, p = 2.
    it('a loading="lazy" figure far down waits in :state(waiting) until it is scrolled near, then is drawn: p(1) = 2', () =>
      withPage('fixtures/lazy.html', { width: 1280, height: 720 }, async (page) => {
        await ready(page, '#near');
        const far = () =>
          page.evaluate(() => {
            const el = document.querySelector('#far')!;
            return { drawn: el.shadowRoot!.querySelector('svg') !== null, waiting: el.matches(':state(waiting)'), height: el.getBoundingClientRect().height };
          }, null);
        expect(await far()).toEqual({ drawn: false, waiting: true, height: 900 });
        // Its top 500 px below the viewport's bottom edge: within a screen, not yet in view.
        await page.evaluate(() => scrollTo(0, document.querySelector('#far')!.getBoundingClientRect().top + scrollY - innerHeight - 500), null);
        await ready(page, '#far');
        expect(await far()).toMatchObject({ drawn: true, waiting: false });
        const h = await hooks(page, '#far');
        expect([h.segment, h.u, h.p]).toEqual(['0', '0.25', '2']);
      }));
  });
}
