import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type Engine, type EnginePage, launchEngine, selectedEngines } from '../support/engines/index.ts';
import { hooks, ready } from '../support/engines/figure.ts';
import { AXE_SOURCE, axeSerious } from '../support/axe.ts';
import { SCREENSHOTS } from '../support/page.ts';

/*
 * Issue 15's schemes in the figure, in every engine (BROWSER picks them), with real input: the
 * natural spline, the B-spline, the cycles; each card and plot layer copes with each.
 */

const DESKTOP = { width: 1280, height: 720 };
const PHONE = { width: 390, height: 844 };

/** Every scheme and cycle on the same keys, t inside and outside them. */
const WALKS = [
  { name: 'natural', query: 'keys=0:0,2:2,5:-4&interpolation=natural&t=3' },
  { name: 'natural-not-a-knot', query: 'keys=0:0,1:2,3:1,4:3,6:0&interpolation=natural&ends=not-a-knot&t=3.5' },
  { name: 'natural-periodic', query: 'keys=0:0,1:2,3:1,4:0&interpolation=natural&ends=periodic&extrapolation=loop&t=5.5' },
  { name: 'b-spline', query: 'keys=0:0,1:3,3:1,4:4&interpolation=b-spline&t=1.5' },
  { name: 'catmull-rom-closed', query: 'keys=0:0,1:2,2:-1,3:0&interpolation=catmull-rom&ends=closed&extrapolation=loop&t=4.5' },
  { name: 'loop', query: 'keys=0:0,2:2,5:-4&interpolation=catmull-rom&extrapolation=loop&t=8' },
  { name: 'ping-pong', query: 'keys=0:0,2:2,5:-4&interpolation=linear&extrapolation=ping-pong&t=8' },
  { name: 'cycle-offset', query: 'keys=0:0,2:2,5:-4&interpolation=natural&extrapolation=cycle-offset&t=-2' },
] as const;

/** Text a card or a label must never show. */
function badText(): string[] {
  const text = document.body.innerText + [...document.querySelectorAll('svg text')].map((t) => t.textContent).join(' ');
  return ['NaN', 'undefined', 'Infinity', 'null'].filter((w) => text.includes(w));
}

for (const name of selectedEngines()) {
  describe(`issue 15's schemes in ${name}`, () => {
    let engine: Engine;
    beforeAll(async () => {
      engine = await launchEngine(name);
    });
    afterAll(() => engine?.quit());

    async function withDemo(query: string, size: { width: number; height: number }, body: (page: EnginePage) => Promise<void>): Promise<void> {
      const page = await engine.open(`index.html?${query}`, size);
      try {
        await ready(page);
        await body(page);
        expect(await page.problems()).toEqual([]);
      } finally {
        await page.close();
      }
    }

    for (const walk of WALKS) {
      for (const [sizeName, size] of [['desktop', DESKTOP], ['phone', PHONE]] as const) {
        it(`${walk.name} (${sizeName}): all four steps draw, with no NaN on a card or the plot`, () =>
          withDemo(walk.query, size, async (page) => {
            for (const step of [1, 2, 3, 4]) {
              await page.goto(`index.html?${walk.query}&step=${step}`);
              await ready(page);
              expect(await page.evaluate(badText, null)).toEqual([]);
              expect(Number((await hooks(page)).p)).not.toBeNaN();
              await page.screenshot(join(SCREENSHOTS, 'schemes', `${name}-${sizeName}-${walk.name}-step-${step}.png`));
            }
            await page.addScript(AXE_SOURCE);
            expect(await page.evaluate(axeSerious, null)).toEqual([]);
          }));
      }
    }
  });
}
