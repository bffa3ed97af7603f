import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type Engine, type EnginePage, launchEngine, selectedEngines } from '../support/engines/index.ts';
import { click, currentUrl, ready, withFigurePage } from '../support/engines/figure.ts';
import { AXE_SOURCE, axeSerious } from '../support/axe.ts';
import { SCREENSHOTS } from '../support/page.ts';

/*
 * Issues 14 and 15 in the why-views, in every engine (BROWSER picks them), through real clicks
 * and keys: the slope view derives the figure's own rule, the continuity gallery names the
 * figure's scheme, and compare= is turned on, picked and undone from the Views group.
 */

const DESKTOP = { width: 1280, height: 720 };
const PHONE = { width: 390, height: 844 };

/** Every hook of the slope view by name, as data-value. */
function slopeHooks(): Record<string, string> {
  const out: Record<string, string> = {};
  for (const n of document.querySelectorAll<HTMLElement>('.sl-slope .sl-why-numbers [data-trace]')) out[n.dataset.trace!] = n.dataset.value!;
  const root = document.querySelector<HTMLElement>('.sl-slope');
  out.rule = root?.dataset.rule ?? '';
  out.title = root?.querySelector('.sl-why-title')?.textContent ?? '';
  out.shown = String(document.querySelectorAll('.sl-slope .sl-derivation-line:not([hidden])').length);
  return out;
}

const lineText = (n: number) => document.querySelector(`.sl-slope .sl-derivation-line[data-line="${n}"]`)?.textContent ?? '';

for (const name of selectedEngines()) {
  describe(`the why-views follow the rule and scheme in ${name}`, () => {
    let engine: Engine;
    beforeAll(async () => {
      engine = await launchEngine(name);
    });
    afterAll(() => engine?.quit());

    const withDemo = (query: string, size: { width: number; height: number }, body: (page: EnginePage) => Promise<void>) =>
      withFigurePage(engine, `index.html?${query}`, size, body);
    const axe = async (page: EnginePage) => {
      await page.addScript(AXE_SOURCE);
      expect(await page.evaluate(axeSerious, null)).toEqual([]);
    };
    const slopeDrawn = (page: EnginePage) => page.waitFor('the slope view', () => document.querySelectorAll('.sl-slope .sl-derivation-line').length === 7, null);

    it('slope view, Kochanek-Bartels C = 0.5 at key 1 of 0:0, 2:2, 5:−4: d⁻ = (0.5/2)·2 + (1.5/2)·(−6) = −4, d⁺ = (1.5/2)·2 + (0.5/2)·(−6) = 0', () =>
      withDemo('keys=0:0,2:2,5:-4&interpolation=catmull-rom&tangents=kochanek-bartels&tcb=0,0.5,0&views=slope', DESKTOP, async (page) => {
        await slopeDrawn(page);
        const h = await page.evaluate(slopeHooks, null);
        expect(h.rule).toBe('kochanek-bartels');
        expect(h.title).toContain('Kochanek-Bartels, T, C, B = 0, 0.5, 0');
        expect([h['secant-left'], h['secant-right'], h['tangent-in'], h['tangent-out']]).toEqual(['2', '-6', '-4', '0']);
        // b1 = 2 + 0/3 = 2, b2 = 2 − (−4)/3 = 10/3.
        expect(Number(h.b1)).toBe(2);
        expect(Number(h.b2)).toBeCloseTo(10 / 3, 15);
        // Previous, by pointer, three times: lines 1–4 shown, line 4 with the T, C, B.
        await page.evaluate(() => document.querySelector('.sl-slope')!.scrollIntoView(), null);
        for (let k = 0; k < 3; k++) await click(page, 'button[data-control="derivation-prev"]');
        await page.waitFor('four lines', () => document.querySelectorAll('.sl-slope .sl-derivation-line:not([hidden])').length === 4, null);
        expect(await page.evaluate(lineText, 4)).toContain('T = 0, C = 0.5, B = 0');
        expect((await currentUrl(page)).searchParams.get('slope-line')).toBe('4');
        await page.screenshot(join(SCREENSHOTS, 'why', `${name}-desktop-slope-kochanek-bartels.png`));
        await axe(page);
      }));

    it('slope view, natural: the slope is global, m₁ = −1/5 from the system, b1 = 2 + (3/3)(−1/5) = 9/5, b2 = 2 + (2/3)(1/5) = 32/15', () =>
      withDemo('keys=0:0,2:2,5:-4&interpolation=natural&views=slope', DESKTOP, async (page) => {
        await slopeDrawn(page);
        const h = await page.evaluate(slopeHooks, null);
        expect(h.rule).toBe('natural');
        expect([h.slope, h.b1]).toEqual(['-0.2', '1.8']);
        expect(Number(h.b2)).toBeCloseTo(32 / 15, 15);
        expect(await page.evaluate(lineText, 4)).toContain('The slope is global');
        // Key 0 by keyboard: focus the key menu and press ArrowUp: m₀ = 8/5, no b2.
        await page.evaluate(() => document.querySelector<HTMLSelectElement>('select[data-control="slope-key"]')!.focus(), null);
        await page.press('ArrowUp');
        await page.waitFor('key 0', () => document.querySelector('.sl-slope [data-trace="slope"]')?.getAttribute('data-value') === '1.6', null);
        expect((await page.evaluate(slopeHooks, null)).b2).toBeUndefined();
        await page.screenshot(join(SCREENSHOTS, 'why', `${name}-desktop-slope-natural.png`));
        await axe(page);
      }));

    it('slope view, B-spline: no tangent rule; the point nearest key 1 of 0:0, 1:3, 3:1, 4:4 is ((0 + 4 + 3)/6, (0 + 12 + 1)/6)', () =>
      withDemo('keys=0:0,1:3,3:1,4:4&interpolation=b-spline&views=slope', PHONE, async (page) => {
        await slopeDrawn(page);
        const h = await page.evaluate(slopeHooks, null);
        expect(h.rule).toBe('b-spline');
        expect(Number(h['point-t'])).toBeCloseTo(7 / 6, 15);
        expect(Number(h['point-p'])).toBeCloseTo(13 / 6, 15);
        // Slope (p₂ − p₀)/(t₂ − t₀) = (1 − 0)/(3 − 0).
        expect(Number(h.slope)).toBeCloseTo(1 / 3, 15);
        expect(await page.evaluate(lineText, 4)).toContain('it does not pass through p1 = 3');
        expect(await page.evaluate(() => document.querySelectorAll('.sl-slope circle.sl-slope-point').length, null)).toBe(1);
        await axe(page);
      }));

    it('continuity gallery, natural on 0:0, 2:2, 5:−4: the cubic panel says C2, and Δp″ at key 1 is 0 (−9/5 from both sides)', () =>
      withDemo('keys=0:0,2:2,5:-4&interpolation=natural&views=continuity', DESKTOP, async (page) => {
        await page.waitFor('the gallery', () => document.querySelector('.sl-gallery-panel[data-kind="natural"] [data-trace="curvature-jump"]'), null);
        const seen = await page.evaluate(() => {
          const p = document.querySelector<HTMLElement>('.sl-gallery-panel[data-kind="natural"]')!;
          return {
            title: p.querySelector('h4')!.textContent,
            order: p.dataset.order,
            jump: p.querySelector('[data-trace="curvature-jump"][data-key="1"]')!.getAttribute('data-value'),
            slopeJump: p.querySelector('[data-trace="slope-jump"][data-key="1"]')!.getAttribute('data-value'),
            words: p.querySelector('.sl-why-words')!.textContent,
            catmullRom: document.querySelectorAll('.sl-gallery-panel[data-kind="catmull-rom"]').length,
          };
        }, null);
        expect(seen).toMatchObject({ title: 'C2: natural spline', order: 'C2', jump: '0', slopeJump: '0', catmullRom: 0 });
        expect(seen.words).toContain('moving one key moves every segment');
        await axe(page);
      }));

    it('compare from the Views group: on with the summary’s five, b-spline unticked, Ctrl+Z brings it back, off again', () =>
      withDemo('keys=0:0,1:2,2:1,3:3&interpolation=catmull-rom&t=1.5', DESKTOP, async (page) => {
        await click(page, 'button[data-control="compare"]');
        await page.waitFor('compare on', () => document.querySelector('[data-trace="compare"]'), null);
        expect((await currentUrl(page)).searchParams.get('compare')).toBe('linear,catmull-rom,natural,b-spline,monotone');
        expect(await page.evaluate(() => document.querySelector('button[data-control="compare"]')!.getAttribute('aria-pressed'), null)).toBe('true');
        // The t control and the plot stay above the fold with the compare menu in the Views row.
        const plot = await page.rect('svg[data-plot="main"]');
        expect(plot.y + plot.height).toBeLessThanOrEqual(DESKTOP.height);
        await click(page, 'button[data-control="compare-pick"]');
        expect(await page.evaluate(() => document.querySelector('button[data-control="compare-pick"]')!.getAttribute('aria-expanded'), null)).toBe('true');
        await page.screenshot(join(SCREENSHOTS, 'why', `${name}-desktop-compare-picker.png`));
        await axe(page);
        await click(page, 'input[data-control="compare-b-spline"]');
        await page.waitFor('b-spline off', async () => !new URL(location.href).searchParams.get('compare')?.includes('b-spline'), null);
        expect((await currentUrl(page)).searchParams.get('compare')).toBe('linear,catmull-rom,natural,monotone');
        // Escape closes the picker and gives the focus back to its button.
        await page.press('Escape');
        expect(await page.evaluate(() => document.querySelector('button[data-control="compare-pick"]')!.getAttribute('aria-expanded'), null)).toBe('false');
        await page.press('Control+z');
        await page.waitFor('b-spline back', () => new URL(location.href).searchParams.get('compare') === 'linear,catmull-rom,natural,b-spline,monotone', null);
        expect(await page.evaluate(() => (document.querySelector<HTMLInputElement>('input[data-control="compare-b-spline"]')!).checked, null)).toBe(true);
        // A press outside the menu closes the picker too.
        await click(page, 'button[data-control="compare-pick"]');
        expect(await page.evaluate(() => document.querySelector('button[data-control="compare-pick"]')!.getAttribute('aria-expanded'), null)).toBe('true');
        await click(page, 'h1');
        expect(await page.evaluate(() => document.querySelector('button[data-control="compare-pick"]')!.getAttribute('aria-expanded'), null)).toBe('false');
        // Rows at t = 1.5: one per scheme in the table.
        expect(await page.evaluate(() => document.querySelectorAll('[data-trace="compare"] tbody tr').length, null)).toBe(5);
        await click(page, 'button[data-control="compare"]');
        await page.waitFor('compare off', () => !new URL(location.href).searchParams.has('compare'), null);
        expect(await page.evaluate(() => document.querySelectorAll('.sl-compare-curve').length, null)).toBe(0);
        expect((await currentUrl(page)).searchParams.get('t')).toBe('1.5');
      }));

    it('<spline-lookup>.compare: the property sets the attribute and reads the list back; the figure draws it', async () => {
      const page = await engine.open('fixtures/host.html', DESKTOP);
      try {
        await ready(page, '#a');
        const seen = await page.evaluate(() => {
          const el = document.querySelector('#a') as HTMLElement & { compare: unknown };
          const before = el.compare;
          el.compare = ['linear', 'natural'];
          return { before, attribute: el.getAttribute('compare'), after: el.compare };
        }, null);
        expect(seen).toEqual({ before: [], attribute: 'linear,natural', after: ['linear', 'natural'] });
        await page.waitFor('two compare curves', () => document.querySelector('#a')!.shadowRoot!.querySelectorAll('.sl-compare-curve').length === 2, null);
        const off = await page.evaluate(() => {
          const el = document.querySelector('#a') as HTMLElement & { compare: unknown };
          el.compare = null;
          return { attribute: el.getAttribute('compare'), list: el.compare };
        }, null);
        expect(off).toEqual({ attribute: null, list: [] });
        expect(await page.problems()).toEqual([]);
      } finally {
        await page.close();
      }
    });
  });
}
