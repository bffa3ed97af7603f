import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
import { parseState } from '../../src/model/parse';
import { statesEqual } from '../../src/model/state';
import { closeBrowser, currentUrl, hookValue, openDemo, ready, tick, withDemo } from '../support/page';

afterAll(closeBrowser);

const current = (page: Page) => page.getAttribute('[aria-current="step"]', 'data-step');
const curveD = (page: Page) => page.getAttribute('svg[data-plot="main"] path.sl-curve', 'd');

describe('the demo page', () => {
  it('first load shows the worked example: segment 1, u = 1/3, p = 0', () =>
    withDemo('', async ({ page }) => {
      expect(await hookValue(page, 'segment')).toBe('1');
      expect(await hookValue(page, 't0')).toBe('2');
      expect(await hookValue(page, 't1')).toBe('5');
      expect(await hookValue(page, 'u')).toBe('0.3333333333333333');
      expect(await hookValue(page, 'p')).toBe('0');
      expect(await hookValue(page, 'controls')).toBe('2,-4');
      expect(await page.locator('[data-step="2"]').innerText()).toContain('1/3');
      expect(await page.locator('[data-step="2"] math mfrac').count()).toBeGreaterThan(0);
      expect(await current(page)).toBe('1');
      expect(await page.getAttribute('svg[data-plot="main"]', 'role')).toBe('img');
      await expect.poll(() => page.locator('[aria-live="polite"]').textContent()).toContain('Step 1 of 4');
      expect(await page.locator('[role="alert"]').textContent()).toBe('');
    }));

  it('a redraw that leaves the step’s words as they were says nothing: a resize does not talk over the live line', () =>
    withDemo('', async ({ page }) => {
      const live = page.locator('[aria-live="polite"]');
      await expect.poll(() => live.textContent()).toContain('Step 1 of 4');
      await page.evaluate(() => {
        const w = window as unknown as { liveChanges: number };
        w.liveChanges = 0;
        new MutationObserver(() => w.liveChanges++).observe(document.querySelector('[aria-live="polite"]')!, { childList: true, characterData: true, subtree: true });
      });
      const width = () => page.evaluate(() => document.querySelector('svg[data-plot="main"]')!.getBoundingClientRect().width);
      const before = await width();
      await page.setViewportSize({ width: 1100, height: 720 });
      await expect.poll(width).not.toBe(before);
      // The narration speaks 350 ms after the figure is still: twice that, and it has not.
      await page.waitForTimeout(700);
      expect(await page.evaluate(() => (window as unknown as { liveChanges: number }).liveChanges)).toBe(0);
    }));

  it('←/→, Home/End and the buttons move aria-current; the narration follows', () =>
    withDemo('', async ({ page }) => {
      await page.focus('.sl-cards');
      await page.keyboard.press('ArrowRight');
      expect(await current(page)).toBe('2');
      await expect.poll(() => page.locator('[aria-live="polite"]').textContent()).toBe(
        'Step 2 of 4: u equals 3 minus 2 over 5 minus 2, which is one third.',
      );
      await page.keyboard.press('ArrowRight');
      expect(await current(page)).toBe('3');
      await page.keyboard.press('ArrowLeft');
      expect(await current(page)).toBe('2');
      await page.keyboard.press('End');
      expect(await current(page)).toBe('4');
      await page.keyboard.press('Home');
      expect(await current(page)).toBe('1');
      await page.getByRole('button', { name: 'Next step' }).click();
      expect(await current(page)).toBe('2');
      expect(await currentUrl(page)).toContain('step=2');
    }));

  it('dragging t on the plot to 4 gives u = 2/3, p = −2; undo brings t = 3 back', () =>
    withDemo('', async ({ page }) => {
      const x3 = await tick(page, 'x', '3');
      const x4 = await tick(page, 'x', '4');
      const y = await tick(page, 'y', '0');
      await page.mouse.move(x3, y - 40);
      await page.mouse.down();
      await page.mouse.move((x3 + x4) / 2, y - 40, { steps: 4 });
      await page.mouse.move(x4, y - 40, { steps: 4 });
      await page.mouse.up();
      expect(await hookValue(page, 'u')).toBe(String(2 / 3));
      expect(await hookValue(page, 'p')).toBe('-2');
      expect(await currentUrl(page)).toContain('t=4');
      await page.keyboard.press('Control+z');
      expect(await hookValue(page, 'p')).toBe('0');
      await page.keyboard.press('Control+Shift+z');
      expect(await hookValue(page, 'p')).toBe('-2');
    }));

  it('dragging key 2 from ⟨5, −4⟩ up to p = −2 gives p(3) = 2/3', () =>
    withDemo('', async ({ page }) => {
      const handle = page.locator('circle.sl-key-handle').nth(2);
      const box = (await handle.boundingBox())!;
      const cx = box.x + box.width / 2;
      const cy = box.y + box.height / 2;
      const target = await tick(page, 'y', '−2');
      await page.mouse.move(cx, cy);
      await page.mouse.down();
      await page.mouse.move(cx, (cy + target) / 2, { steps: 4 });
      await page.mouse.move(cx, target, { steps: 4 });
      await page.mouse.up();
      expect(await hookValue(page, 'controls')).toBe('2,-2');
      expect(await hookValue(page, 'p')).toBe(String(2 / 3));
      expect(await currentUrl(page)).toContain('keys=0:0,2:2,5:-2');
      expect(await page.inputValue('input[data-key="2"][data-field="p"]')).toBe('−2');
    }));

  it('a t change redraws only the trace: axes, curve and keys are not touched', () =>
    withDemo('', async ({ page }) => {
      await page.evaluate(() => {
        const w = window as unknown as { mutations: number };
        w.mutations = 0;
        const observer = new MutationObserver((list) => (w.mutations += list.length));
        for (const sel of ['.sl-layer-axes', '.sl-layer-curve', '.sl-layer-keys', '.sl-layer-tangents', '.sl-layer-outside']) {
          observer.observe(document.querySelector(sel)!, { subtree: true, attributes: true, childList: true, characterData: true });
        }
      });
      await page.focus('.sl-cards');
      for (let i = 0; i < 5; i++) await page.keyboard.press(']');
      expect(await hookValue(page, 'u')).toBe('0.5'); // t = 3.5
      expect(await page.evaluate(() => (window as unknown as { mutations: number }).mutations)).toBe(0);
    }));

  it('a key moves with the arrow keys once selected with Tab', () =>
    withDemo('', async ({ page }) => {
      await page.locator('circle.sl-key-handle').nth(1).focus();
      await page.keyboard.press('Shift+ArrowDown'); // p 2 → 1
      await page.keyboard.press('ArrowRight'); // t 2 → 2.1
      expect(await currentUrl(page)).toContain('keys=0:0,2.1:1,5:-4');
      expect(await current(page)).toBe('1'); // arrows moved the key, not the step
    }));

  it('typing a key in the table updates the trace', () =>
    withDemo('', async ({ page }) => {
      await page.fill('input[data-key="2"][data-field="p"]', '−1');
      expect(await hookValue(page, 'controls')).toBe('2,-1');
      expect(await hookValue(page, 'p')).toBe('1');
    }));

  it('a table edit after t moved keeps t: t = 4, then p₁ = 2.5 gives p(4) = 2.5 + (−4 − 2.5)·(2/3) = −11/6', () =>
    withDemo('', async ({ page }) => {
      await page.fill('input[data-control="t"]', '4');
      await page.fill('input[data-key="1"][data-field="p"]', '2.5');
      expect(await page.inputValue('input[data-control="t"]')).toBe('4');
      expect(await hookValue(page, 'u')).toBe(String(2 / 3));
      expect(await hookValue(page, 'p')).toBe(String(-11 / 6));
      expect(await currentUrl(page)).toContain('t=4');
    }));

  it('a bad table entry keeps the text, says what is wrong, and the old curve stays drawn', () =>
    withDemo('', async ({ page }) => {
      const before = await curveD(page);
      const cell = 'input[data-key="1"][data-field="t"]';
      await page.fill(cell, '2x');
      expect(await page.inputValue(cell)).toBe('2x');
      expect(await page.getAttribute(cell, 'aria-invalid')).toBe('true');
      expect(await page.locator('[role="alert"]').textContent()).toContain('key 1');
      expect(await page.locator('td:has(input[data-key="1"][data-field="t"]) .sl-cell-error').textContent()).toContain('key 1');
      expect(await curveD(page)).toBe(before);
      expect(await hookValue(page, 'p')).toBe('0');
      await page.fill(cell, '6');
      expect(await page.inputValue(cell)).toBe('6');
      expect(await page.locator('[role="alert"]').textContent()).toContain('key 2');
      expect(await curveD(page)).toBe(before);
      await page.fill(cell, '2.5');
      expect(await page.getAttribute(cell, 'aria-invalid')).toBe('false');
      expect(await page.locator('[role="alert"]').textContent()).toBe('');
      expect(await curveD(page)).not.toBe(before);
    }));

  it('switching to Catmull-Rom shows the lecture’s control points 2, 4/3, −3, −4', () =>
    withDemo('', async ({ page }) => {
      await page.selectOption('select[data-control="interpolation"]', 'catmull-rom');
      expect(await hookValue(page, 'controls')).toBe(`2,${4 / 3},-3,-4`);
      expect(await hookValue(page, 'p')).toBe(String(10 / 27));
      expect(await page.locator('[data-step="3"]').innerText()).toContain('4/3');
      // One exact cubic per segment: two segments, two C commands.
      expect((await curveD(page))!.match(/C/g)).toHaveLength(2);
      expect(await currentUrl(page)).toContain('interpolation=catmull-rom');
    }));

  it('a URL round trip restores the state, and the URL written back parses to the same state', async () => {
    const query = '?keys=0:0,1:3,4:1&interpolation=catmull-rom&extrapolation=extrapolate&t=5&step=4';
    const names = ['segment', 't0', 't1', 'u', 'p', 'controls'];
    await withDemo(query, async ({ page }) => {
      const first = await Promise.all(names.map((n) => hookValue(page, n)));
      expect(first[0]).toBe('1');
      expect(await current(page)).toBe('4');
      await page.reload();
      await ready(page);
      expect(await Promise.all(names.map((n) => hookValue(page, n)))).toEqual(first);
      await page.focus('.sl-cards');
      await page.keyboard.press('Home');
      await page.keyboard.press('End');
      const written = new URL(await currentUrl(page)).searchParams;
      const original = new URLSearchParams(query);
      const a = parseState((k) => written.get(k));
      const b = parseState((k) => original.get(k));
      expect(a.errors).toEqual([]);
      expect(statesEqual(a.state, b.state)).toBe(true);
      await page.reload();
      await ready(page);
      expect(await Promise.all(names.map((n) => hookValue(page, n)))).toEqual(first);
    });
  });

  for (const [query, param] of [
    ['?keys=2:,5', 'keys'],
    ['?t=abc', 't'],
    ['?interpolation=cubic', 'interpolation'],
    ['?step=9&extrapolation=sideways', 'extrapolation'],
  ] as const) {
    it(`malformed ${query} shows an alert naming ${param} and still draws the plot`, () =>
      withDemo(query, async ({ page }) => {
        const alert = await page.locator('[role="alert"]').textContent();
        expect(alert).toContain(param);
        expect((await curveD(page))!.length).toBeGreaterThan(5);
        expect(await hookValue(page, 'segment')).not.toBeNull();
      }));
  }

  it('huge and tiny values and many keys still draw readable axes and finite numbers', async () => {
    const many = Array.from({ length: 2000 }, (_, i) => (i % 7) - 3).join(',');
    for (const query of ['?keys=0:1e300,1:-1e300,2:1e-300&t=0.5&step=4', '?keys=0:1e-300,1:2e-300&interpolation=catmull-rom', `?values=${many}&t=1000.5`]) {
      await withDemo(query, async ({ page }) => {
        expect(await page.locator('[role="alert"]').textContent()).toBe('');
        expect(await curveD(page)).not.toMatch(/NaN|Infinity/);
        const ticks = await page.locator('svg[data-plot="main"] g.sl-axis-y g.tick text').allTextContents();
        expect(ticks.length).toBeGreaterThan(1);
        expect(ticks.join(' ')).not.toMatch(/NaN|Infinity/);
        const p = Number(await hookValue(page, 'p'));
        expect(Number.isFinite(p)).toBe(true);
      });
    }
  });

  it('hostile text in the URL is shown as text, never run', () =>
    withDemo('?keys=%3Cimg%20src=x%20onerror=alert(1)%3E&t=%22%3E%3Cscript%3Ealert(2)%3C/script%3E', async ({ page }) => {
      expect(await page.locator('[role="alert"] img, [role="alert"] script').count()).toBe(0);
      expect(await page.locator('[role="alert"]').textContent()).toContain('<img');
    }));

  it('? shows the keymap; presets load; the theme toggles', () =>
    withDemo('', async ({ page }) => {
      await page.focus('.sl-cards');
      await page.keyboard.press('?');
      expect(await page.locator('.sl-keymap').isVisible()).toBe(true);
      await page.keyboard.press('Escape');
      expect(await page.locator('.sl-keymap').isVisible()).toBe(false);
      await page.selectOption('select[data-control="preset"]', 'angle');
      expect(await currentUrl(page)).toContain('views=arm');
      // The views' code comes when one is first on: the figure is busy until it is drawn.
      await ready(page);
      expect(await page.locator('.sl-arm').count()).toBe(1);
      await page.selectOption('select[data-control="preset"]', 'clamp-vs-extrapolate');
      expect(await page.locator('[data-step="1"]').innerText()).toContain('extrapolate');
      await page.click('button[data-control="theme"]');
      expect(await page.getAttribute('.sl-figure', 'data-theme')).toBe('dark');
    }));

  it('exports the plot as SVG with its colours inlined, and as PNG', () =>
    withDemo('', async ({ page }) => {
      const [svg] = await Promise.all([page.waitForEvent('download'), page.click('button[data-control="export-svg"]')]);
      const text = readFileSync((await svg.path())!, 'utf8');
      expect(text).toContain('<svg');
      expect(text).toMatch(/stroke="rgb\(0, 114, 178\)"/);
      expect(text).not.toContain('class=');
      const [png] = await Promise.all([page.waitForEvent('download'), page.click('button[data-control="export-png"]')]);
      const bytes = readFileSync((await png.path())!);
      expect(bytes.subarray(1, 4).toString()).toBe('PNG');
    }));

  it('Play sweeps t past both ends; with reduced motion it jumps', async () => {
    const s = await openDemo('', { reducedMotion: 'reduce' });
    try {
      const { page } = s;
      await page.click('button[data-control="play"]');
      // From t = 3 it jumps to the last key, then past it (clamped: p stays −4), then stops.
      await expect.poll(() => hookValue(page, 'p'), { timeout: 4000 }).toBe('-4');
      await expect.poll(() => page.getAttribute('button[data-control="play"]', 'aria-pressed'), { timeout: 4000 }).toBe('false');
      expect(Number(new URL(await currentUrl(page)).searchParams.get('t'))).toBeGreaterThan(5);
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});
