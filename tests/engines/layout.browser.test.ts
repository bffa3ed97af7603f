import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { serializeState } from '../../src/model/parse.ts';
import { presetById } from '../../src/model/presets.ts';
import { type Engine, launchEngine, selectedEngines } from '../support/engines/index.ts';
import { ready } from '../support/engines/figure.ts';
import { TEXT_BOXES, cardScrollbars, cardsCut, derivationOverflow, horizontalOverflow, overlappingBoxes } from '../support/geometry.ts';
import { WORKED_QUERY } from '../support/lecture.ts';
import { SCREENSHOTS } from '../support/page.ts';

/*
 * The demo on a projector (1280×720) and on a phone (390×844) in every engine: the same checks
 * as the Chromium screenshots and zoom test (tests/support/geometry.ts), and a screenshot of
 * each under tests/screenshots/engines/ to look at.
 */

const SIZES = [
  { name: 'desktop', width: 1280, height: 720 },
  { name: 'phone', width: 390, height: 844 },
] as const;

const STATES = [
  // As the demo opens: the worked example at step 1.
  { name: 'demo', query: '', allCardsFit: true },
  // The worked example with its longest formula (step 4) the current, full-size card.
  { name: 'worked-example-step-4', query: `?${WORKED_QUERY}&step=4`, allCardsFit: false },
  // The Catmull-Rom preset, at its step 3: four control points, each with its formula.
  { name: 'catmull-rom-step-3', query: `?${serializeState(presetById('catmull-rom-uniform')!.state)}`, allCardsFit: false },
] as const;

for (const name of selectedEngines()) {
  describe(`the demo's layout in ${name}`, () => {
    let engine: Engine;
    beforeAll(async () => {
      engine = await launchEngine(name);
    });
    afterAll(() => engine?.quit());

    for (const size of SIZES) {
      for (const state of STATES) {
        it(`${size.name} ${size.width}×${size.height}, ${state.name}: no sideways scrolling, no text over text, no scrollbar in a card`, async () => {
          const page = await engine.open(`index.html${state.query}`, size);
          try {
            await ready(page);
            const shot = (what: string) => page.screenshot(join(SCREENSHOTS, 'engines', `${name}-${size.name}-${state.name}${what}.png`));
            await shot('');
            if (size.name === 'phone') {
              // On a phone the cards are below the plot: a second picture of them, scrolled to.
              await page.evaluate(() => document.querySelector('.sl-steps')!.scrollIntoView(), null);
              await shot('-steps');
            }
            expect(await page.evaluate(horizontalOverflow, null)).toBeLessThanOrEqual(0);
            expect(await page.evaluate(overlappingBoxes, TEXT_BOXES)).toEqual([]);
            expect(await page.evaluate(cardScrollbars, null)).toEqual([]);
            if (size.name === 'desktop') {
              // Beside the plot, on the first screen: the plot and the current card whole; as the
              // demo opens, all four cards.
              const plot = await page.rect('svg[data-plot="main"]');
              const card = await page.rect('.sl-card[aria-current="step"]');
              expect(plot.y + plot.height).toBeLessThanOrEqual(size.height);
              expect(card.y + card.height).toBeLessThanOrEqual(size.height);
              if (state.allCardsFit) expect(await page.evaluate(cardsCut, null)).toEqual([]);
            }
            expect(await page.problems()).toEqual([]);
          } finally {
            await page.close();
          }
        });
      }
      // Each engine lays MathML out its own way: every line of the slope view's derivation whole.
      it(`${size.name} ${size.width}×${size.height}, views=slope: every line of the derivation whole, nothing cut or scrolled away`, async () => {
        const page = await engine.open('index.html?views=slope', size);
        try {
          await ready(page);
          await page.waitFor('the derivation', () => document.querySelectorAll('.sl-derivation-line').length === 7, null);
          const lines = await page.evaluate(derivationOverflow, null);
          expect(lines.length).toBe(7);
          for (const l of lines) expect(l, `line ${l.line}`).toEqual({ line: l.line, out: 0, scroll: 0, listScroll: 0 });
          expect(await page.problems()).toEqual([]);
        } finally {
          await page.close();
        }
      });
    }
  });
}
