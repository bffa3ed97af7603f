import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { serializeState } from '../../src/model/parse.ts';
import { PRESETS } from '../../src/model/presets.ts';
import { type Engine, type EnginePage, launchEngine, selectedEngines } from '../support/engines/index.ts';
import { click, ready } from '../support/engines/figure.ts';
import { collisions, plotBoxesInPage } from '../support/plot-boxes.ts';
import { PRESENT_CASES, PRESENT_CONTROLS, presentLook } from '../support/present-look.ts';

/*
 * Issue 17's geometry in every engine: no label on the plot covers another label or a marker
 * (the Chromium test, tests/view/labels, walks more viewports through the menus), and Present
 * mode fits the window with bigger text (tests/view/present). Boxes are the engine's own layout.
 */

const INTERPOLATIONS = ['linear', 'catmull-rom'] as const;
/** The presets at both interpolations, and the reports that no preset shows. */
const CASES = [
  ...PRESETS.flatMap((p) => INTERPOLATIONS.map((interpolation) => ({ name: `${p.id} ${interpolation}`, query: serializeState({ ...p.state, interpolation, step: 1 }) }))),
  { name: 'report: values 0,6,12,0,6', query: 'values=0,6,12,0,6&interpolation=catmull-rom&t=1.5' },
  { name: 'report: de Casteljau', query: 'keys=0:0,2:2,5:-4&interpolation=catmull-rom&t=3&views=casteljau' },
];
const SIZES = [
  { width: 1280, height: 720 },
  { width: 390, height: 844 },
] as const;

const stepShown = (n: number) => document.querySelector(`[data-layer-step="${n}"].is-current`) !== null;

async function presentOn(page: EnginePage, on: boolean): Promise<void> {
  await page.waitFor(`Present mode ${on ? 'on' : 'off'}`, (o) => document.querySelector('.sl-figure')!.classList.contains('is-presenting') === o, on);
  await ready(page);
  // The cards are fitted a frame after the drawing.
  await page.evaluate(() => new Promise<null>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(null)))), null);
}

for (const name of selectedEngines()) {
  describe(`the plot's labels and Present mode in ${name}`, () => {
    let engine: Engine;
    beforeAll(async () => {
      engine = await launchEngine(name);
    });
    afterAll(() => engine?.quit());

    for (const size of SIZES) {
      it(`at ${size.width}×${size.height}, no label covers a label or a marker: every preset, both interpolations, steps 1–4 by keyboard`, async () => {
        const found: string[] = [];
        for (const c of CASES) {
          const page = await engine.open(`index.html?${c.query}`, size);
          try {
            await ready(page);
            for (let step = 1; step <= 4; step++) {
              if (step > 1) await page.press('ArrowRight');
              await page.waitFor(`step ${step}`, stepShown, step);
              for (const hit of collisions(await page.evaluate(plotBoxesInPage, null))) found.push(`${c.name}, step ${step}: ${hit}`);
            }
            expect(await page.problems(), c.name).toEqual([]);
          } finally {
            await page.close();
          }
        }
        expect(found).toEqual([]);
      }, 240_000);
    }

    for (const [width, height, grow] of [[1280, 720, 1.15], [1920, 1080, 1.6]] as const) {
      it(`Present mode at ${width}×${height} (a real click): fits the window, text ≥ ${grow}× bigger, no label covered; Esc leaves it`, async () => {
        const found: string[] = [];
        for (const query of PRESENT_CASES) {
          const page = await engine.open(`index.html${query}`, { width, height });
          try {
            await ready(page);
            const before = await page.evaluate(presentLook, null);
            await click(page, 'button[data-control="present"]');
            await presentOn(page, true);
            const l = await page.evaluate(presentLook, null);
            // Fullscreen, where the engine grants it, is a window of another size: judged by its own.
            expect(l.scroll, query).toEqual(l.window);
            for (const [what, bottom] of Object.entries(l.bottoms)) expect(bottom, `${query}: ${what} ends below the window`).toBeLessThanOrEqual(l.window.height);
            expect(l.cardsScroll, `${query}: the step cards scroll`).toBe(false);
            expect(l.plotHeight, query).toBeGreaterThanOrEqual(0.75 * l.window.height);
            // The plot grows to the window, min(width/1100, height/620): at least `grow` in a window of
            // the size asked for, and in a fullscreen one of another size (Firefox's headless screen
            // is 1366×768), what that size gives.
            const kept = l.window.width === width && l.window.height === height;
            const scale = kept ? grow : 0.99 * Math.min(l.window.width / 1100, l.window.height / 620);
            expect(l.tickText / before.tickText, `${query}: tick labels`).toBeGreaterThanOrEqual(scale);
            expect(l.keyText / before.keyText, `${query}: key labels`).toBeGreaterThanOrEqual(scale);
            expect(l.controls.sort(), query).toEqual([...PRESENT_CONTROLS].sort());
            for (const hit of collisions(await page.evaluate(plotBoxesInPage, null))) found.push(`${query}: ${hit}`);
            await page.press('Escape');
            await presentOn(page, false);
            expect((await page.evaluate(presentLook, null)).controls).toContain('Present');
            expect(await page.problems(), query).toEqual([]);
          } finally {
            await page.close();
          }
        }
        expect(found).toEqual([]);
      }, 240_000);
    }
  });
}
