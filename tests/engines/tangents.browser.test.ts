import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type Engine, type EnginePage, launchEngine, selectedEngines } from '../support/engines/index.ts';
import { click, currentUrl, hooks, tabTo, withFigurePage } from '../support/engines/figure.ts';
import { AXE_SOURCE, axeSerious } from '../support/axe.ts';

/*
 * Issue 14's figure side in every engine: the Tangents menu, its tension and T/C/B sliders, step
 * 3's card and its hooks, a bad tension in the address, undo. Real keyboard and pointer input.
 *
 * Every number is the worked example's, 0:0, 2:2, 5:−4 at t = 3, worked by hand: segment 1 is
 * [2, 5], u = 1/3, Bernstein weights 8/27, 12/27, 6/27, 1/27, b0 = p1 = 2, b3 = p2 = −4, and the
 * missing p3 is the end key p2 (the lecture's end rule). So p = (16 + 12·b1 + 6·b2 − 4)/27.
 */

const DESKTOP = { width: 1280, height: 720 };
const PHONE = { width: 390, height: 844 };
const SCREENSHOTS = join(import.meta.dirname, '../screenshots/tangents');
const WORKED = 'index.html?keys=0:0,2:2,5:-4&interpolation=catmull-rom&t=3&step=3';
const menu = 'select[data-control="tangents"]';
const tension = 'input[data-control="tension"]';

const controls = (h: Record<string, string>) => h.controls!.split(',').map(Number);

for (const name of selectedEngines()) {
  describe(`the tangent rules in ${name}`, () => {
    let engine: Engine;
    beforeAll(async () => {
      engine = await launchEngine(name);
    });
    afterAll(() => engine?.quit());

    const withDemo = (path: string, body: (page: EnginePage) => Promise<void>, viewport = DESKTOP) => withFigurePage(engine, path, viewport, body);

    const shownTension = (page: EnginePage) => page.evaluate((sel) => document.querySelector<HTMLInputElement>(sel)?.value ?? null, tension);
    const waitForP = (page: EnginePage, p: number, what: string) =>
      page.waitFor(what, (want) => Math.abs(Number(document.querySelector('[data-trace="p"]')?.getAttribute('data-value')) - want) < 1e-12, p);

    it('the menu by keyboard: cardinal (tension 0) is the lecture’s 10/27; five → on the tension slider make it 0.5: b1 = 2 + (1 − 0.5)(−4 − 0)/6 = 5/3, b2 = −4 − (1 − 0.5)(−4 − 2)/6 = −7/2, p = 11/27', () =>
      withDemo(WORKED, async (page) => {
        await tabTo(page, menu);
        // uniform → time-scaled → cardinal, in menu order.
        await page.press('ArrowDown');
        await page.press('ArrowDown');
        // tension 0: b1 = 2 − 4/6 = 4/3, b2 = −4 + 1 = −3, p = (16 + 16 − 18 − 4)/27 = 10/27.
        await waitForP(page, 10 / 27, 'cardinal at tension 0');
        expect(await page.evaluate((sel) => document.querySelector<HTMLSelectElement>(sel)!.value, menu)).toBe('cardinal');
        await tabTo(page, tension);
        for (let k = 0; k < 5; k++) await page.press('ArrowRight');
        await waitForP(page, 11 / 27, 'tension 0.5');
        expect(await shownTension(page)).toBe('0.5');
        const h = await hooks(page);
        const [b0, b1, b2, b3] = controls(h);
        expect([b0, b3]).toEqual([2, -4]);
        expect(b1).toBeCloseTo(5 / 3, 12);
        expect(b2).toBeCloseTo(-7 / 2, 12);
        // d⁺1 = (1 − c)(p2 − p0)/2 = 0.5·(−4)/2 = −1; d⁻2 = (1 − c)(p3 − p1)/2 = 0.5·(−6)/2 = −3/2.
        expect(Number(h['tangent-out'])).toBe(-1);
        expect(Number(h['tangent-in'])).toBe(-1.5);
        const url = await currentUrl(page);
        expect([url.searchParams.get('tangents'), url.searchParams.get('tension')]).toEqual(['cardinal', '0.5']);
        await page.screenshot(join(SCREENSHOTS, `${name}-cardinal-desktop.png`));
      }));

    it('undo takes a slider step back: 0.5 → 0.6 (b1 = 2 − 0.4·4/6 = 26/15, b2 = −4 + 0.4 = −18/5, p = 56/135), then Undo gives 11/27 again', () =>
      withDemo(`${WORKED}&tangents=cardinal&tension=0.5`, async (page) => {
        await tabTo(page, tension);
        await page.press('ArrowRight');
        // p = (16 + 12·26/15 − 6·18/5 − 4)/27 = (12 + 20.8 − 21.6)/27 = 11.2/27 = 56/135.
        await waitForP(page, 56 / 135, 'tension 0.6');
        expect(await shownTension(page)).toBe('0.6');
        await click(page, 'button[data-control="undo"]');
        await waitForP(page, 11 / 27, 'the undone tension 0.5');
        expect(await shownTension(page)).toBe('0.5');
        expect((await currentUrl(page)).searchParams.get('tension')).toBe('0.5');
      }));

    it('Kochanek-Bartels T, C, B = 0.5, 0, −0.5 from the address: d⁺1 = (1/8)(2 − 0) + (3/8)(−4 − 2) = −2, d⁻2 = (1/8)(−4 − 2) = −3/4, p = 11/54; the bias slider by keyboard', () =>
      withDemo(`${WORKED}&tangents=kochanek-bartels&tcb=0.5,0,-0.5`, async (page) => {
        // (1 − T)(1 + B)(1 + C)/2 = 0.5·0.5·1/2 = 1/8, (1 − T)(1 − B)(1 − C)/2 = 0.5·1.5·1/2 = 3/8;
        // at the last key p3 = p2, so its second term is 0. b1 = 2 − 2/3 = 4/3, b2 = −4 + 1/4 = −15/4,
        // p = (16 + 16 − 22.5 − 4)/27 = 5.5/27 = 11/54.
        let h = await hooks(page);
        expect(Number(h['tangent-out'])).toBe(-2);
        expect(Number(h['tangent-in'])).toBe(-0.75);
        expect(Number(h.p)).toBeCloseTo(11 / 54, 12);
        const labels = await page.evaluate(
          () => [...document.querySelectorAll<HTMLInputElement>('.sl-tangent-sliders input[type="range"]')].filter((r) => r.closest('label')!.hidden === false).map((r) => r.closest('label')!.textContent),
          null,
        );
        expect(labels).toEqual(['Tension0.5', 'Continuity0', 'Bias−0.5']);
        await tabTo(page, 'input[data-control="bias"]');
        // Bias −0.5 → 0: coefficients 1/4 and 1/4; d⁺1 = (2 − 6)/4 = −1, d⁻2 = (1/4)(−6) = −3/2.
        for (let k = 0; k < 5; k++) await page.press('ArrowRight');
        await page.waitFor('bias 0', () => document.querySelector('[data-trace="tangent-out"]')?.getAttribute('data-value') === '-1', null);
        h = await hooks(page);
        expect(Number(h['tangent-in'])).toBe(-1.5);
        expect((await currentUrl(page)).searchParams.get('tcb')).toBe('0.5,0,0');
        await page.screenshot(join(SCREENSHOTS, `${name}-tcb-desktop.png`));
      }));

    it('the sliders on one key: “key 1 only”, tension 0.5 at key 1 alone: d⁺1 = (0.5/2)(2 − 0) + (0.5/2)(−4 − 2) = −1, b1 = 5/3; key 2 keeps the lecture’s d⁻2 = −3, b2 = −3; p = 14/27', () =>
      withDemo(`${WORKED}&tangents=kochanek-bartels`, async (page) => {
        await waitForP(page, 10 / 27, 'TCB 0, 0, 0: the lecture’s rule');
        await tabTo(page, 'select[data-control="tangent-scope"]');
        // all keys → key 0 only → key 1 only.
        await page.press('ArrowDown');
        await page.press('ArrowDown');
        await tabTo(page, tension);
        for (let k = 0; k < 5; k++) await page.press('ArrowRight');
        // p = (16 + 12·5/3 + 6·(−3) − 4)/27 = (16 + 20 − 18 − 4)/27 = 14/27.
        await waitForP(page, 14 / 27, 'key 1’s own tension 0.5');
        const h = await hooks(page);
        expect(Number(h['tangent-out'])).toBe(-1);
        expect(Number(h['tangent-in'])).toBe(-3);
        expect((await currentUrl(page)).searchParams.get('keys')).toBe('0:0,2:2~tcb(0.5;0;0),5:-4');
      }));

    it('monotone, auto-clamped and flat from the address, each p by hand', async () => {
      // Monotone: key 1 is an extremum (secants 1 and −2): m1 = 0; key 2, an end: (3·(−2) − 0)/2 = −3;
      // b1 = 2, b2 = −4 − (−3)·3/3 = −1, p = (16 + 24 − 6 − 4)/27 = 10/9.
      // Auto-clamped: 0 at the extremum and at the end key; flat: 0 everywhere. b1 = 2, b2 = −4, p = 12/27 = 4/9.
      for (const [rule, p, b2] of [['monotone', 10 / 9, -1], ['auto-clamped', 4 / 9, -4], ['flat', 4 / 9, -4]] as const) {
        await withDemo(`${WORKED}&tangents=${rule}`, async (page) => {
          const h = await hooks(page);
          expect(Number(h.p)).toBeCloseTo(p, 12);
          expect(controls(h)).toEqual([2, 2, b2, -4]);
          // No sliders for the rules without parameters.
          expect(await page.evaluate(() => document.querySelector<HTMLElement>('.sl-tangent-sliders')!.hidden, null)).toBe(true);
        });
      }
    });

    it('a tension out of range in the address: the parser’s message, and the figure at tension 0', () =>
      withDemo(`${WORKED}&tangents=cardinal&tension=3`, async (page) => {
        const alert = await page.evaluate(() => document.querySelector('.sl-figure [role="alert"]')?.textContent ?? '', null);
        expect(alert).toContain('tension: 3 is out of range (expected a number from −1 to 1)');
        expect(Number((await hooks(page)).p)).toBeCloseTo(10 / 27, 12);
      }));

    it('the key table’s mode column by keyboard: segment 1 constant holds p1 = 2 at t = 3; Undo gives the lecture’s 10/27 back; broken handles keep the curve', () =>
      withDemo(WORKED, async (page) => {
        const mode = 'select[data-key="1"][data-field="mode"]';
        await tabTo(page, mode, 80);
        // spline’s → constant.
        await page.press('ArrowDown');
        await waitForP(page, 2, 'the constant segment');
        expect(controls(await hooks(page))).toEqual([2]);
        expect((await currentUrl(page)).searchParams.get('keys')).toBe('0:0,2:2~constant,5:-4');
        await page.evaluate(() => document.querySelector('button[data-control="undo"]')!.scrollIntoView(), null);
        await click(page, 'button[data-control="undo"]');
        await waitForP(page, 10 / 27, 'the undone mode');
        // Broken handles take key 1's slopes as they are (−1 in, −2/3 out): b1 = 2 − (2/3)·3/3 = 4/3, p stays 10/27.
        await tabTo(page, 'select[data-key="1"][data-field="handles"]', 80);
        await page.press('ArrowDown');
        await page.press('ArrowDown');
        await page.waitFor('broken handles', () => new URL(location.href).searchParams.get('keys')?.includes('~broken') ?? false, null);
        const h = await hooks(page);
        expect(Number(h.p)).toBeCloseTo(10 / 27, 12);
        expect(controls(h)[1]).toBeCloseTo(4 / 3, 12);
        await page.evaluate(() => document.querySelector('.sl-table')!.scrollIntoView(), null);
        await page.screenshot(join(SCREENSHOTS, `${name}-table.png`));
      }));

    it('axe-core finds no serious or critical violation with the sliders shown, at 1280×720 and 390×844', async () => {
      for (const viewport of [DESKTOP, PHONE]) {
        await withDemo(`${WORKED}&tangents=kochanek-bartels&tcb=0.5,0,-0.5`, async (page) => {
          await page.screenshot(join(SCREENSHOTS, `${name}-tcb-${viewport.width}.png`));
          await page.evaluate(() => document.querySelector('li[data-step="3"]')!.scrollIntoView(), null);
          await page.screenshot(join(SCREENSHOTS, `${name}-tcb-${viewport.width}-card.png`));
          await page.addScript(AXE_SOURCE);
          const bad = await page.evaluate(axeSerious, null);
          expect(bad, `${viewport.width}: ${JSON.stringify(bad, null, 1)}`).toEqual([]);
        }, viewport);
      }
    });
  });
}
