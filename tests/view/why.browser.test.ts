import type { Page } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, currentUrl, hookNumber, hookSelector, openPage, ready, screenshotPath, withDemo } from '../support/page';
import { horizontalOverflow } from '../support/geometry';

afterAll(closeBrowser);

const pathD = (page: Page, selector: string) => page.getAttribute(selector, 'd');

describe('derivative plot', () => {
  it('linear keys 0:0, 2:2, 5:−4: dp/dt steps at key 1 by −2 − 1 = −3, and follows t and the keys', () =>
    withDemo('?views=derivative', async ({ page }) => {
      const d = (await pathD(page, 'svg[data-plot="derivative"] path.sl-d-line'))!;
      // Two flat pieces, each one straight L: slope 1 on [0, 2], (−4 − 2)/3 = −2 on [2, 5].
      expect(d.match(/L/g)?.length).toBe(2);
      expect(await hookNumber(page, hookSelector('slope-jump', '[data-key="1"]'))).toBe(-3);
      // The jump drawn as an open ring (left limit 1) and a closed dot (the value at the key, −2).
      expect(await page.locator('svg[data-plot="derivative"] circle.sl-d-open').count()).toBe(1);
      expect(await page.locator('svg[data-plot="derivative"] circle.sl-d-closed').count()).toBe(1);
      expect(await page.locator('[data-plot="derivative"] + figcaption, .sl-derivative-1 figcaption').first().innerText()).toContain('dp/dt jumps by −3 at t = 2');
      // t = 3 is on the second piece: dp/dt = −2; typed t = 1 is on the first: 1.
      expect(await hookNumber(page, hookSelector('dpdt'))).toBe(-2);
      await page.fill('input[data-control="t"]', '1');
      await expect.poll(() => hookNumber(page, hookSelector('dpdt'))).toBe(1);
      // Key 2 to p = −1: slopes 1 and (−1 − 2)/3 = −1, jump −2.
      await page.fill('input[data-key="2"][data-field="p"]', '-1');
      await expect.poll(() => hookNumber(page, hookSelector('slope-jump', '[data-key="1"]'))).toBe(-2);
    }));

  it('the same x scale as the main plot: key 1 at t = 2 sits under the main plot’s tick 2', () =>
    withDemo('?views=derivative', async ({ page }) => {
      const xOf = (svg: string) =>
        page.evaluate((svg) => {
          const tick = [...document.querySelectorAll(`svg[data-plot="${svg}"] g.sl-axis-x g.tick`)].find((g) => g.textContent === '2')!;
          return tick.querySelector('line')!.getBoundingClientRect().left;
        }, svg);
      expect(Math.abs((await xOf('main')) - (await xOf('derivative')))).toBeLessThan(0.5);
    }));

  it('uneven times under the lecture’s tangents jump; time-scaled tangents make dp/dt continuous', () =>
    withDemo('?keys=0:0,1:2,4:3,5:0&interpolation=catmull-rom&t=2.5&views=derivative', async ({ page }) => {
      // Key 1: slope per segment (3 − 0)/2 = 3/2 → 3/2 in t on the left (h = 1), 1/2 on the right (h = 3): −1.
      // Key 2: (0 − 2)/2 = −1 → −1/3 on the left (h = 3), −1 on the right (h = 1): −2/3.
      expect(await hookNumber(page, hookSelector('slope-jump', '[data-key="1"]'))).toBeCloseTo(-1, 12);
      expect(await hookNumber(page, hookSelector('slope-jump', '[data-key="2"]'))).toBeCloseTo(-2 / 3, 12);
      const caption = page.locator('.sl-derivative-1 figcaption');
      expect(await caption.innerText()).toContain('dp/dt jumps by −1 at t = 1, by −2/3 at t = 4');
      // One exact quadratic Bezier per segment.
      expect((await pathD(page, 'svg[data-plot="derivative"] path.sl-d-line'))!.match(/Q/g)?.length).toBe(3);
      await page.selectOption('select[data-control="tangents"]', 'time-scaled');
      await expect.poll(() => caption.innerText()).toContain('dp/dt is continuous at every key');
      expect(Math.abs(await hookNumber(page, hookSelector('slope-jump', '[data-key="1"]')))).toBeLessThan(1e-12);
      expect(Math.abs(await hookNumber(page, hookSelector('slope-jump', '[data-key="2"]')))).toBeLessThan(1e-12);
      expect(await currentUrl(page)).toContain('tangents=time-scaled');
    }));

  it('the preset makes the point in one click, and d²p/dt² can be turned on beside it', () =>
    withDemo('', async ({ page }) => {
      await page.selectOption('select[data-control="preset"]', 'uneven-times');
      await page.waitForSelector('svg[data-plot="derivative"] path.sl-d-line');
      expect(await hookNumber(page, hookSelector('slope-jump', '[data-key="1"]'))).toBeCloseTo(-1, 12);
      await page.click('button[data-control="view-second-derivative"]');
      expect(await page.getAttribute('button[data-control="view-second-derivative"]', 'aria-pressed')).toBe('true');
      expect(await currentUrl(page)).toContain('views=derivative,second-derivative');
      expect(await pathD(page, 'svg[data-plot="second-derivative"] path.sl-d-line')).toMatch(/^M.*L/);
      // Segment 0 = [0, 0 + 2/6, 2 − 3/6, 2] = [0, 1/3, 3/2, 2] (h = 1): p'' at u = 1 is 6(2 − 3 + 1/3) = −4.
      // Segment 1 = [2, 2 + 3/6, 3 + 2/6, 3] = [2, 5/2, 10/3, 3] (h = 3): p'' at u = 0 is 6(10/3 − 5 + 2)/9 = 2/9.
      // Jump 2/9 − (−4) = 38/9.
      expect(await hookNumber(page, hookSelector('curvature-jump', '[data-key="1"]'))).toBeCloseTo(38 / 9, 12);
      await page.screenshot({ path: screenshotPath('why-desktop-uneven') });
      await page.locator('.sl-why-under').screenshot({ path: screenshotPath('why-desktop-derivatives') });
    }));
});

describe('continuity gallery', () => {
  it('the lecture keys three ways: hold jumps by 2, linear by slope −3, Catmull-Rom by slope 1/3', () =>
    withDemo('?views=continuity', async ({ page }) => {
      const panel = (kind: string) => `[data-plot="continuity"] [data-kind="${kind}"]`;
      for (const kind of ['hold', 'linear', 'catmull-rom']) {
        expect((await pathD(page, `${panel(kind)} path.sl-gallery-curve`))!.length).toBeGreaterThan(10);
      }
      // Hold: p = 0 on [0, 2), then 2: the value jumps by 2 − 0 = 2.
      expect(await hookNumber(page, `${panel('hold')} ${hookSelector('value-jump', '[data-key="1"]')}`)).toBe(2);
      // Linear: meets (0), slope −2 − 1 = −3.
      expect(await hookNumber(page, `${panel('linear')} ${hookSelector('value-jump', '[data-key="1"]')}`)).toBe(0);
      expect(await hookNumber(page, `${panel('linear')} ${hookSelector('slope-jump', '[data-key="1"]')}`)).toBe(-3);
      // Catmull-Rom, lecture tangents, times 0, 2, 5: slope −2 per segment, −2/2 = −1 left, −2/3 right: jump 1/3.
      expect(await hookNumber(page, `${panel('catmull-rom')} ${hookSelector('slope-jump', '[data-key="1"]')}`)).toBeCloseTo(1 / 3, 12);
      expect(await page.locator(panel('catmull-rom')).innerText()).toContain('C1 in u, not in t');
      expect(await page.locator(panel('hold')).innerText()).toContain('Each segment its own polynomial');
      await page.selectOption('select[data-control="interpolation"]', 'catmull-rom');
      await page.selectOption('select[data-control="tangents"]', 'time-scaled');
      await expect.poll(() => hookNumber(page, `${panel('catmull-rom')} ${hookSelector('slope-jump', '[data-key="1"]')}`)).toBe(0);
      expect(await page.locator(panel('catmull-rom')).innerText()).toContain('C1: Catmull-Rom');
      await page.locator('[data-plot="continuity"]').screenshot({ path: screenshotPath('why-desktop-continuity') });
    }));

  it('follows the keys: key 1 typed as p = 5 makes the hold jump 5', () =>
    withDemo('?views=continuity', async ({ page }) => {
      await page.fill('input[data-key="1"][data-field="p"]', '5');
      await expect.poll(() => hookNumber(page, `[data-kind="hold"] ${hookSelector('value-jump', '[data-key="1"]')}`)).toBe(5);
      // Linear: slopes 5/2 and (−4 − 5)/3 = −3: jump −11/2.
      expect(await hookNumber(page, `[data-kind="linear"] ${hookSelector('slope-jump', '[data-key="1"]')}`)).toBe(-5.5);
    }));
});

describe('the slope derivation', () => {
  it('at key 1 of 0:0, 2:2, 5:−4: secants 2 and −6, tangent −2, b1 = 4/3, b2 = 8/3', () =>
    withDemo('?views=slope', async ({ page }) => {
      expect(await hookNumber(page, hookSelector('secant-left'))).toBe(2);
      expect(await hookNumber(page, hookSelector('secant-right'))).toBe(-6);
      expect(await hookNumber(page, hookSelector('tangent'))).toBe(-2);
      // b1 = 2 + (−4 − 0)/6 = 4/3; b2 = 2 − (−4 − 0)/6 = 8/3.
      expect(await hookNumber(page, hookSelector('b1'))).toBeCloseTo(4 / 3, 15);
      expect(await page.locator(hookSelector('b1')).innerText()).toBe('4/3');
      expect(await page.locator(hookSelector('b2')).innerText()).toBe('8/3');
      expect(await page.locator('svg[data-plot="slope"] path.sl-secant').count()).toBe(2);
      // The derivation: all seven lines shown, the last current; Previous steps back.
      const lines = page.locator('.sl-derivation-line:not([hidden])');
      expect(await lines.count()).toBe(7);
      expect(await page.locator('.sl-derivation-line[aria-current="step"]').getAttribute('data-line')).toBe('7');
      await page.click('button[data-control="derivation-prev"]');
      await page.click('button[data-control="derivation-prev"]');
      expect(await lines.count()).toBe(5);
      expect(await page.locator('.sl-derivation-line[data-line="5"]').textContent()).toMatch(/=−2 one slope/);
      // Key 0 (end rule): secants 0 and 2, tangent 1, b1 = 0 + 2/6 = 1/3, no b2.
      await page.selectOption('select[data-control="slope-key"]', '0');
      expect(await hookNumber(page, hookSelector('tangent'))).toBe(1);
      expect(await page.locator(hookSelector('b1')).innerText()).toBe('1/3');
      expect(await page.locator(hookSelector('b2')).count()).toBe(0);
      await page.click('button[data-control="derivation-next"]');
      await page.click('button[data-control="derivation-next"]');
      await page.selectOption('select[data-control="slope-key"]', '1');
      await page.locator('[data-plot="slope"]').screenshot({ path: screenshotPath('why-desktop-slope') });
    }));

  it('the chosen key and line are in the URL: slope-key=2&slope-line=3 opens there, and clicks write it back', () =>
    withDemo('?views=slope&slope-key=2&slope-line=3', async ({ page }) => {
      // Key 2 is the last of 0:0, 2:2, 5:−4: secants −4 − 2 = −6 and (end rule) 0, tangent −3.
      expect(await page.inputValue('select[data-control="slope-key"]')).toBe('2');
      expect(await hookNumber(page, hookSelector('secant-left'))).toBe(-6);
      expect(await hookNumber(page, hookSelector('tangent'))).toBe(-3);
      expect(await page.locator('.sl-derivation-line:not([hidden])').count()).toBe(3);
      expect(await page.locator('.sl-derivation-line[aria-current="step"]').getAttribute('data-line')).toBe('3');
      await page.click('button[data-control="derivation-next"]');
      await expect.poll(() => page.url()).toContain('slope-key=2&slope-line=4');
      expect(await page.locator('.sl-derivation-line:not([hidden])').count()).toBe(4);
      await page.selectOption('select[data-control="slope-key"]', '0');
      await expect.poll(() => page.url()).toContain('slope-key=0&slope-line=4');
      expect(await hookNumber(page, hookSelector('tangent'))).toBe(1);
      // Undo goes back to key 2; the defaults (key 1, all lines) leave the URL.
      await page.keyboard.press('Control+z');
      await expect.poll(() => page.inputValue('select[data-control="slope-key"]')).toBe('2');
      await page.selectOption('select[data-control="slope-key"]', '1');
      for (let k = 0; k < 3; k++) await page.click('button[data-control="derivation-next"]');
      await expect.poll(() => page.url()).not.toContain('slope-');
      expect(await page.locator('.sl-derivation-line:not([hidden])').count()).toBe(7);
    }));

  it('a closed loop has no end key: at key 0 the figure draws the neighbour across the seam, key 3, a period earlier', () =>
    withDemo('?keys=0:0,2:2,5:-4,7:1,9:0&interpolation=catmull-rom&ends=closed&views=slope&slope-key=0', async ({ page }) => {
      // Secants p0 − p3 = 0 − 1 = −1 and p1 − p0 = 2; tangent (2 − 1)/2 = 1/2; b1 = 0 + 1/6.
      expect(await hookNumber(page, hookSelector('secant-left'))).toBe(-1);
      expect(await hookNumber(page, hookSelector('tangent'))).toBe(0.5);
      expect(await page.locator(hookSelector('b1')).innerText()).toBe('1/6');
      const slope = page.locator('svg[data-plot="slope"]');
      // Three keys, named p3, p0, p1 left to right: key 3 (t = 7) stands at 7 − 9 = −2, left of key 0.
      const keys = await slope.locator('circle.sl-slope-key').evaluateAll((cs) => cs.map((c) => Number(c.getAttribute('cx'))));
      expect(keys).toHaveLength(3);
      expect([...keys].sort((a, b) => a - b)).toEqual(keys);
      const names = await slope.locator('text.sl-slope-label.is-key').allTextContents();
      expect(names).toEqual(['p3', 'p0', 'p1']);
      // Both secants and the chord p3 → p1; the curve goes on across the seam (drawn a period earlier and later).
      expect(await slope.locator('path.sl-secant').count()).toBe(2);
      expect(await slope.locator('path.sl-chord').count()).toBe(1);
      expect(await slope.locator('path.sl-slope-curve').count()).toBe(3);
      expect(await page.locator('.sl-derivation-line[data-line="7"]').textContent()).toContain('key 0 opens the loop');
    }));

  it('follows the keys: p2 = −10 gives tangent (−10 − 0)/2 = −5 and b1 = 2 − 10/6 = 1/3', () =>
    withDemo('?views=slope', async ({ page }) => {
      await page.fill('input[data-key="2"][data-field="p"]', '-10');
      await expect.poll(() => hookNumber(page, hookSelector('tangent'))).toBe(-5);
      expect(await page.locator(hookSelector('b1')).innerText()).toBe('1/3');
    }));
});

describe('inside step 4: de Casteljau and the Bernstein weights', () => {
  it('keys 1, 3, 2, 4, 3 at t = 1.5: u = 1/2, weights 1/8, 3/8, 3/8, 1/8, the numbers step 4 prints', () =>
    withDemo('?values=1,3,2,4,3&interpolation=catmull-rom&t=1.5&step=4&views=casteljau', async ({ page }) => {
      const weights = async () => Promise.all([0, 1, 2, 3].map((k) => hookNumber(page, hookSelector('weight', `[data-index="${k}"]`))));
      expect(await weights()).toEqual([1 / 8, 3 / 8, 3 / 8, 1 / 8]);
      const card = await page.locator('[data-step="4"]').innerText();
      for (const k of [0, 1, 2, 3]) expect(card).toContain(await page.locator(hookSelector('weight', `[data-index="${k}"]`)).innerText());
      // Levels 1, 2, 3 of the construction: 3 + 2 + 1 points; the last is p itself.
      expect(await page.locator('svg[data-plot="main"] [data-trace="casteljau-point"]').count()).toBe(6);
      const p = await hookNumber(page, hookSelector('p'));
      expect(await hookNumber(page, '[data-trace="casteljau-point"][data-level="3"]')).toBeCloseTo(p, 12);
      // Segment 1 = [3, 19/6, 11/6, 2] at u = 1/2, level 1: (3 + 19/6)/2 = 37/12.
      expect(await hookNumber(page, '[data-trace="casteljau-point"][data-level="1"][data-index="0"]')).toBeCloseTo(37 / 12, 12);
      expect(await page.locator('svg[data-plot="casteljau"] path.sl-basis-curve').count()).toBe(4);
      // t = 1.25: u = 1/4, weights (3/4)³ = 27/64, 3·(1/4)(3/4)² = 27/64, 3·(1/4)²(3/4) = 9/64, 1/64.
      await page.fill('input[data-control="t"]', '1.25');
      await expect.poll(weights).toEqual([27 / 64, 27 / 64, 9 / 64, 1 / 64]);
      expect(await page.locator(hookSelector('weight', '[data-index="2"]')).innerText()).toBe('9/64');
      await page.screenshot({ path: screenshotPath('why-desktop-casteljau-plot') });
      await page.locator('[data-plot="casteljau"]').screenshot({ path: screenshotPath('why-desktop-basis') });
    }));

  it('linear is the degree-1 case: weights 1 − u and u (2/3 and 1/3 at t = 3)', () =>
    withDemo('?views=casteljau', async ({ page }) => {
      expect(await hookNumber(page, hookSelector('weight', '[data-index="0"]'))).toBeCloseTo(2 / 3, 15);
      expect(await hookNumber(page, hookSelector('weight', '[data-index="1"]'))).toBeCloseTo(1 / 3, 15);
      expect(await page.locator('svg[data-plot="casteljau"] path.sl-basis-curve').count()).toBe(2);
    }));
});

describe('angle over time', () => {
  it('two arms at the same t: linear 135°, Catmull-Rom 136.5625° at t = 2.5; both turn as t moves', () =>
    withDemo('?keys=0:0,1:45,2:90,3:180,4:200&interpolation=catmull-rom&t=2.5&views=arm', async ({ page }) => {
      // Linear: halfway from 90 to 180 = 135. Catmull-Rom segment 2 = [90, 90 + (180 − 45)/6, 180 − (200 − 90)/6, 180]
      // = [90, 112.5, 161.67, 180]; at u = 1/2: (90 + 3·112.5 + 3·161.67 + 180)/8 = 1092.5/8 = 136.5625.
      expect(await hookNumber(page, hookSelector('angle-linear'))).toBe(135);
      expect(await hookNumber(page, hookSelector('angle-catmull-rom'))).toBeCloseTo(136.5625, 12);
      const hand = () => page.getAttribute('svg[data-plot="arm"] .sl-arm-hand.is-linear', 'x2');
      const before = await hand();
      await page.fill('input[data-control="t"]', '3.5');
      // Linear: halfway from 180 to 200 = 190.
      await expect.poll(() => hookNumber(page, hookSelector('angle-linear'))).toBe(190);
      expect(await hand()).not.toBe(before);
      await page.locator('[data-plot="arm"]').screenshot({ path: screenshotPath('why-desktop-arm') });
    }));

  it('playing t turns the arms', () =>
    withDemo('?keys=0:0,1:45,2:90,3:180,4:200&t=0&views=arm', async ({ page }) => {
      const first = await hookNumber(page, hookSelector('angle-linear'));
      await page.click('button[data-control="play"]');
      await expect.poll(() => hookNumber(page, hookSelector('angle-linear')), { timeout: 4000 }).not.toBe(first);
    }));
});

describe('the views in the URL, the embed and on a phone', () => {
  it('toggles write views= in the URL', () =>
    withDemo('', async ({ page }) => {
      await page.click('button[data-control="view-continuity"]');
      await page.click('button[data-control="view-derivative"]');
      expect(await currentUrl(page)).toContain('views=derivative,continuity');
      // The views' code is a chunk of its own: their place is aria-busy until it has loaded.
      await ready(page);
      expect(await page.locator('[data-plot="continuity"]').isVisible()).toBe(true);
      await page.click('button[data-control="view-continuity"]');
      expect(await page.locator('[data-plot="continuity"]').isVisible()).toBe(false);
    }));

  it('<spline-lookup views="derivative,slope" controls="views">: the views draw in the shadow root', async () => {
    const s = await openPage('fixtures/host.html');
    try {
      await s.page.waitForFunction(() => customElements.get('spline-lookup') !== undefined);
      await s.page.evaluate(() => {
        const el = document.createElement('spline-lookup');
        el.setAttribute('keys', '0:0,2:2,5:-4');
        el.setAttribute('interpolation', 'linear');
        el.setAttribute('views', 'derivative,slope');
        el.setAttribute('controls', 'views');
        document.body.append(el);
      });
      const host = s.page.locator('spline-lookup').last();
      await host.locator('svg[data-plot="derivative"] path.sl-d-line').waitFor();
      expect(await host.locator('[data-trace="slope-jump"][data-key="1"]').getAttribute('data-value')).toBe('-3');
      expect(await host.locator('[data-trace="b1"]').innerText()).toBe('4/3');
      await host.locator('button[data-control="view-continuity"]').click();
      await expect.poll(() => host.getAttribute('views')).toBe('derivative,continuity,slope');
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });

  it('390 px phone: every view fits the width', () =>
    withDemo(
      '?keys=0:0,1:2,4:3,5:0&interpolation=catmull-rom&t=2.5&views=derivative,continuity,slope,casteljau,arm',
      async ({ page }) => {
        expect(await page.evaluate(horizontalOverflow)).toBeLessThanOrEqual(0);
        for (const plot of ['derivative', 'continuity', 'slope', 'casteljau', 'arm']) {
          const box = (await page.locator(`[data-plot="${plot}"]`).first().boundingBox())!;
          expect(box.x).toBeGreaterThanOrEqual(0);
          expect(box.x + box.width).toBeLessThanOrEqual(390);
        }
        await page.screenshot({ path: screenshotPath('why-phone-full'), fullPage: true });
        for (const [name, selector] of [['derivative', '.sl-why-under'], ['continuity', '.sl-continuity'], ['slope', '.sl-slope'], ['casteljau', '.sl-casteljau-view'], ['arm', '.sl-arm-view']]) {
          await page.locator(selector!).screenshot({ path: screenshotPath(`why-phone-${name}`) });
        }
      },
      { width: 390, height: 844 },
    ));
});
