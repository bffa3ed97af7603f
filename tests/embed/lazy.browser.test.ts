import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { alertsOf, closeBrowser, hooksOf, num, openPage, ready, type Session } from '../support/page';
import type { SplineLookupElement } from '../../src/embed/define';

afterAll(closeBrowser);

/*
 * loading="lazy" (tests/fixtures/lazy.html, 1280×720): #near and #odd are at the top; #far,
 * #farther and #farthest each 4,000 px further down, each with the keys <0,0>, <4,8>, so p(t) = 2t.
 */
const waiting = (s: Session, id: string) =>
  s.page.evaluate((id) => {
    const el = document.getElementById(id)!;
    return { drawn: el.shadowRoot!.querySelector('svg') !== null, waiting: el.matches(':state(waiting)'), height: el.getBoundingClientRect().height };
  }, id);
const readyMarks = (s: Session) => s.page.evaluate(() => performance.getEntriesByName('spline-lookup-ready').length);
const eventsOf = (s: Session, id: string) => s.page.evaluate((id) => (window as unknown as { splineEvents: { id: string }[] }).splineEvents.filter((e) => e.id === id), id);

describe('<spline-lookup loading="lazy">', () => {
  let s: Session;
  beforeAll(async () => {
    s = await openPage('fixtures/lazy.html');
    await ready(s.page, ['#near', '#odd']);
  });
  afterAll(() => s.close());

  it('draws the figures in view at once, and names a loading that is neither eager nor lazy (drawn at once)', async () => {
    expect(num((await hooksOf(s.page, '#near')).p)).toBe(0);
    expect(num((await hooksOf(s.page, '#odd')).p)).toBe(2);
    expect(await alertsOf(s.page, '#odd')).toContain('loading: "soon" is not eager or lazy');
    expect(await alertsOf(s.page, '#near')).toBe('');
  });

  it('leaves a lazy figure far from the view undrawn, in :state(waiting), its place held by the page', async () => {
    expect(await waiting(s, 'far')).toEqual({ drawn: false, waiting: true, height: 900 });
    expect(await readyMarks(s)).toBe(2);
    // Its properties read its attributes meanwhile: p(3) = 6.
    expect(await s.page.evaluate(() => [document.querySelector<SplineLookupElement>('#far')!.t, document.querySelector<SplineLookupElement>('#far')!.spline.evaluate(3)])).toEqual([1, 6]);
  });

  it('takes an attribute change while it waits without drawing or an event, and draws it once scrolled near', async () => {
    await s.page.evaluate(() => document.querySelector('#far')!.setAttribute('t', '3'));
    expect((await waiting(s, 'far')).drawn).toBe(false);
    // Within a screen of the view, not yet in it: the top of #far 1,000 px below the viewport's bottom edge.
    await s.page.evaluate(() => window.scrollTo(0, document.querySelector('#far')!.getBoundingClientRect().top + scrollY - 720 - 500));
    await ready(s.page, '#far');
    const far = await hooksOf(s.page, '#far');
    // t = 3 on <0,0>, <4,8>: u = 3/4, p = 6.
    expect([num(far.segment), num(far.u), num(far.p)]).toEqual([0, 0.75, 6]);
    expect((await waiting(s, 'far')).waiting).toBe(false);
    expect(await readyMarks(s)).toBe(3);
    // The first drawing is not a change.
    expect(await eventsOf(s, 'far')).toEqual([]);
    expect((await waiting(s, 'farther')).drawn).toBe(false);
  });

  it('draws a waiting figure at once when its loading becomes eager', async () => {
    await s.page.evaluate(() => document.querySelector('#farther')!.setAttribute('loading', 'eager'));
    await ready(s.page, '#farther');
    expect(num((await hooksOf(s.page, '#farther')).p)).toBe(4);
    expect((await waiting(s, 'farthest')).drawn).toBe(false);
  });

  it('draws every waiting figure before the page is printed', async () => {
    await s.page.evaluate(() => dispatchEvent(new Event('beforeprint')));
    await ready(s.page, '#farthest');
    expect(num((await hooksOf(s.page, '#farthest')).p)).toBe(6);
    expect(await readyMarks(s)).toBe(5);
  });

  it('reports no CSP violation, console error or page error', () => {
    expect(s.problems).toEqual([]);
  });
});
