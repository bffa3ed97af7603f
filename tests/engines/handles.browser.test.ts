import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type Engine, type EnginePage, launchEngine, selectedEngines } from '../support/engines/index.ts';
import { centre, click, currentUrl, focusIs, hooks, tabTo, tick, withFigurePage } from '../support/engines/figure.ts';
import { AXE_SOURCE, axeSerious } from '../support/axe.ts';

/*
 * Issue 14's handle drags in every engine, with a real pointer and real key presses.
 *
 * The worked example 0:0, 2:2, 5:−4 at t = 3 (segment 1, [2, 5], h = 3). Key 1's rule tangent
 * is d = (p₂ − p₀)/2 = −2 per unit of u, a slope of −2/3 in segment 1: b1 = 2 − 2/3 = 4/3, at
 * time 2 + 3/3 = 3. A handle at weight w with slope s has b1 = p₁ + s·w·h at time t₁ + w·h, so
 * a drag of b1 to the value p at its own time gives s = (p − 2)/(w·h) = p − 2 (w·h = 1); the
 * step 3 hook d⁺₁ is s·h = 3s. Slopes and weights land on the 0.01 grid.
 */

const DESKTOP = { width: 1280, height: 720 };
const PHONE = { width: 390, height: 844 };
const SCREENSHOTS = join(import.meta.dirname, '../screenshots/handles');
const WORKED = 'index.html?keys=0:0,2:2,5:-4&interpolation=catmull-rom&t=3&step=3';
const B1 = 'rect[data-handle="1out"]';

const controls = (h: Record<string, string>) => h.controls!.split(',').map(Number);
/** Key 1's fields in the address, e.g. "~aligned~in(-1.5)~out(-1.5)". */
const key1 = async (page: EnginePage) => (await currentUrl(page)).searchParams.get('keys')!.split(',')[1]!.replace(/^2:2/, '');
const handleArgs = (fields: string, side: 'in' | 'out') => new RegExp(`~${side}\\(([^)]*)\\)`).exec(fields)?.[1] ?? null;

/** Screen px per unit of value and of time, from the axes' ticks. */
async function scales(page: EnginePage): Promise<{ perP: number; perT: number }> {
  const [y0, y2] = [await tick(page, 'y', '0'), await tick(page, 'y', '2')];
  const [x2, x3] = [await tick(page, 'x', '2'), await tick(page, 'x', '3')];
  return { perP: (y0 - y2) / 2, perT: x3 - x2 };
}

/** Press on the square, move in a few steps (as a hand does), let go. */
async function dragBy(page: EnginePage, selector: string, dx: number, dy: number): Promise<void> {
  const from = centre(await page.rect(selector));
  await page.move(from.x, from.y);
  await page.down();
  await page.move(from.x + dx / 2, from.y + dy / 2, 3);
  await page.move(from.x + dx, from.y + dy, 3);
  await page.up();
}

const spoken = (page: EnginePage, words: string) =>
  page.waitFor(`the live line to say “${words}”`, (w) => document.querySelector('.sl-live')?.textContent?.includes(w) ?? false, words);

for (const name of selectedEngines()) {
  describe(`handle drags in ${name}`, () => {
    let engine: Engine;
    beforeAll(async () => {
      engine = await launchEngine(name);
    });
    afterAll(() => engine?.quit());

    const withDemo = (path: string, body: (page: EnginePage) => Promise<void>, viewport = DESKTOP) => withFigurePage(engine, path, viewport, body);
    const b1Is = (page: EnginePage, want: number, what: string) =>
      page.waitFor(what, (w) => Math.abs(Number(document.querySelector('[data-trace="controls"]')?.getAttribute('data-value')?.split(',')[1]) - w) < 1e-9, want);

    it('dragging b1 of an auto key up by 1.5 units makes the key aligned with slope (p − 2)/1 and the in side follows; Undo restores 4/3', () =>
      withDemo(WORKED, async (page) => {
        const { perP } = await scales(page);
        await dragBy(page, B1, 0, -1.5 * perP);
        // b1 from 4/3 to 4/3 + 1.5 = 17/6: s = 17/6 − 2 = 5/6 ≈ 0.83, within a pixel.
        const fields = await key1(page);
        expect(fields).toMatch(/^~aligned~in\([^)]*\)~out\([^)]*\)$/);
        const out = Number(handleArgs(fields, 'out'));
        expect(Number(handleArgs(fields, 'in'))).toBe(out);
        expect(Math.abs(out - 5 / 6)).toBeLessThan(1 / perP + 0.005);
        const h = await hooks(page);
        expect(controls(h)[1]).toBeCloseTo(2 + out, 12);
        expect(Number(h['tangent-out'])).toBeCloseTo(3 * out, 12);
        await spoken(page, 'Key 1 is aligned now (was auto)');
        await page.screenshot(join(SCREENSHOTS, `${name}-dragged-desktop.png`));
        await click(page, 'button[data-control="undo"]');
        await b1Is(page, 4 / 3, 'the undone drag: b1 = 4/3 again');
        expect((await currentUrl(page)).searchParams.get('keys')).toBe('0:0,2:2,5:-4');
      }));

    it('a Shift-drag breaks an aligned key: the out slope moves, the in slope stays −1', () =>
      withDemo(`${WORKED.replace('2:2', '2:2~aligned~out(-1)')}`, async (page) => {
        const { perP } = await scales(page);
        await page.keyDown('Shift');
        await dragBy(page, B1, 0, -1 * perP);
        await page.keyUp('Shift');
        const fields = await key1(page);
        expect(fields).toMatch(/^~broken~/);
        expect(Number(handleArgs(fields, 'in'))).toBe(-1);
        // b1 from 2 − 1 = 1 up by 1: s = 2 − 2 = 0.
        expect(Math.abs(Number(handleArgs(fields, 'out')))).toBeLessThan(1 / perP + 0.005);
        await spoken(page, 'Key 1 is broken now (was aligned)');
        await page.screenshot(join(SCREENSHOTS, `${name}-broken-desktop.png`));
      }));

    it('an Alt-drag one unit later sets the weight to (4 − 2)/3 ≈ 0.67, and step 2 then solves t(u) = 3', () =>
      withDemo(WORKED, async (page) => {
        const { perT } = await scales(page);
        await page.keyDown('Alt');
        await dragBy(page, B1, perT, 0);
        await page.keyUp('Alt');
        const out = handleArgs(await key1(page), 'out')!;
        const [slope, weight] = out.split('@').map(Number) as [number, number];
        expect(Math.abs(weight - 2 / 3)).toBeLessThan(1 / (3 * perT) + 0.005);
        // The value stays 4/3 at the new time 2 + 3w: s = (4/3 − 2)/(3w).
        expect(slope).toBeCloseTo((4 / 3 - 2) / (3 * weight), 1);
        await page.press('Home');
        await page.press('ArrowRight');
        await page.waitFor('step 2’s solve table', () => document.querySelector('[data-trace="solve"]') !== null, null);
        // t(u) = Bezier(2, 2 + 3w, 4, 5; u) = 3, solved here by bisection.
        const a = [2, 2 + 3 * weight, 4, 5];
        const t = (u: number) => (1 - u) ** 3 * a[0]! + 3 * (1 - u) ** 2 * u * a[1]! + 3 * (1 - u) * u * u * a[2]! + u ** 3 * a[3]!;
        let [lo, hi] = [0, 1];
        for (let k = 0; k < 60; k++) [lo, hi] = t((lo + hi) / 2) < 3 ? [(lo + hi) / 2, hi] : [lo, (lo + hi) / 2];
        expect(Number((await hooks(page)).u)).toBeCloseTo(lo, 9);
        await page.screenshot(join(SCREENSHOTS, `${name}-weighted-desktop.png`));
      }));

    it('the keyboard: ↑ on the focused b1 adds 0.1 to the slope (−2/3 → −0.57, b1 = 1.43), B breaks the key, Ctrl+Z undoes', () =>
      withDemo(WORKED, async (page) => {
        await tabTo(page, B1, 60);
        expect(await page.evaluate(() => document.querySelector('rect[data-handle="1out"]')!.getAttribute('aria-valuetext'), null)).toBe('slope −0.666667, weight a third, auto');
        await page.press('ArrowUp');
        await b1Is(page, 2 - 0.57, 'b1 = 2 − 0.57 after ↑');
        expect(await key1(page)).toBe('~aligned~in(-0.57)~out(-0.57)');
        await page.press('b');
        await page.waitFor('the key to be broken', () => document.documentElement.dataset.url === 'current' && location.search.includes('broken'), null);
        expect(await page.evaluate(focusIs, B1)).toBe(true);
        await page.press('Control+z');
        await page.press('Control+z');
        await b1Is(page, 4 / 3, 'both key presses undone');
      }));

    it('the key table’s slopes cell: a broken key shows “−1; 0.5”; typed “1; -2@0.25” gives b1 = 2 − 2·0.25·3 = 1/2; “1; x” is marked and named, and the last good text (“1”) stays applied', () =>
      withDemo(WORKED.replace('2:2', '2:2~broken~in(-1)~out(0.5)'), async (page) => {
        const slopes = 'input[data-key="1"][data-field="slopes"]';
        const value = () => page.evaluate((sel) => document.querySelector<HTMLInputElement>(sel)!.value, slopes);
        expect(await value()).toBe('−1; 0.5');
        await page.evaluate((sel) => document.querySelector(sel)!.scrollIntoView({ block: 'center' }), slopes);
        await click(page, slopes);
        await page.press('Control+a');
        await page.type('1; -2@0.25');
        await b1Is(page, 0.5, 'b1 = 1/2 from the typed out handle');
        expect(await key1(page)).toBe('~broken~in(1)~out(-2@0.25)');
        await page.press('Control+a');
        await page.type('1; x');
        await page.waitFor('the bad slopes to be marked', (sel) => document.querySelector(sel)?.getAttribute('aria-invalid') === 'true', slopes);
        const under = await page.evaluate((sel) => document.querySelector(sel)!.nextElementSibling!.textContent, slopes);
        expect(under).toMatch(/^key 1 handles: out slope/);
        expect(await value()).toBe('1; x');
        // The last good text typed on the way was “1”: one slope for both sides, b1 = 2 + 1·3/3 = 3.
        expect(controls(await hooks(page))[1]).toBe(3);
        expect(await key1(page)).toBe('~broken~in(1)~out(1)');
        await page.screenshot(join(SCREENSHOTS, `${name}-table-desktop.png`));
      }));

    it('axe-core finds no serious or critical violation on a dragged (aligned), a broken and a weighted key, at 1280×720 and 390×844', async () => {
      const states = { aligned: '2:2~aligned~in(0.83)~out(0.83)', broken: '2:2~broken~in(-1)~out(0.5)', weighted: '2:2~broken~in(-1)~out(0.5@0.6)' };
      for (const viewport of [DESKTOP, PHONE]) {
        for (const [what, fields] of Object.entries(states)) {
          await withDemo(WORKED.replace('2:2', fields), async (page) => {
            await page.screenshot(join(SCREENSHOTS, `${name}-${what}-${viewport.width}.png`));
            await page.addScript(AXE_SOURCE);
            const bad = await page.evaluate(axeSerious, null);
            expect(bad, `${what} at ${viewport.width}: ${JSON.stringify(bad, null, 1)}`).toEqual([]);
          }, viewport);
        }
      }
    });
  });
}
