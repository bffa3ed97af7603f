import type { Page, Request, Route } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, currentUrl, hookValue, openPage, ready, url } from '../support/page';

afterAll(closeBrowser);

/*
 * The key table, the "?" list, the keys' handles and the b1/b2 controls come after the first drawing, and the step rows
 * beyond the lecture's when first needed (issue 12: out of the first load,
 * and out of its long task). Their chunks are held here until the test lets them go, so what the
 * page does in between is certain rather than a race with the network.
 */

/** Hold the chunk whose name starts with `name` (e.g. 'table'); `release` lets it through, `fail` aborts it. */
async function hold(page: Page, name: string) {
  const held: Route[] = [];
  let verdict: 'continue' | 'abort' | null = null;
  let arrived!: () => void;
  const requested = new Promise<void>((ok) => (arrived = ok));
  // The chunk may come in two files (a small one that imports the other): what comes after the verdict gets it at once.
  await page.route(new RegExp(`/assets/${name}-[\\w-]{8}\\.js$`), (route) => {
    if (verdict === 'continue') return route.continue();
    if (verdict === 'abort') return route.abort('internetdisconnected');
    held.push(route);
    arrived();
  });
  const settle = async (how: 'continue' | 'abort') => {
    verdict = how;
    await Promise.all(held.splice(0).map((r) => (how === 'continue' ? r.continue() : r.abort('internetdisconnected'))));
  };
  return { requested, release: () => settle('continue'), fail: () => settle('abort') };
}

/**
 * `body` on a fresh page, with no address yet, so a test can hold a chunk before the demo asks for it.
 * The page must report no problem, unless the test makes one (a chunk that fails logs its 404 or abort).
 */
async function onFreshPage(body: (page: Page) => Promise<void>, { problemsExpected = false } = {}): Promise<void> {
  const s = await openPage('');
  try {
    await body(s.page);
    if (!problemsExpected) expect(s.problems).toEqual([]);
  } finally {
    await s.close();
  }
}

/** The paths of the scripts the demo's first visit (the worked example) asks for, once it is done. */
async function firstVisitScripts(page: Page, path = 'index.html'): Promise<string[]> {
  const scripts: string[] = [];
  const asked = (r: Request) => {
    if (r.resourceType() === 'script') scripts.push(new URL(r.url()).pathname);
  };
  page.on('request', asked);
  await page.goto(url(path));
  await ready(page);
  page.off('request', asked);
  return scripts;
}

/** The demo at `query`, opened with the chunk `name` held, once the page has asked for it. */
async function heldAt(page: Page, name: string, query = '') {
  const chunk = await hold(page, name);
  await page.goto(url(`index.html${query}`));
  await chunk.requested;
  return chunk;
}

/** The demo at `query` with the chunk `name` aborted, once the page says it is done; `release` lets the next request through. */
async function withoutChunk(page: Page, name: string, query = '') {
  const chunk = await heldAt(page, name, query);
  await chunk.fail();
  await ready(page);
  return chunk;
}

describe('parts built after the first drawing', () => {
  it('the first drawing is the plot and the current step\'s card; the other cards and the keys\' handles come a task later, the figure aria-busy until then', async () => {
    await onFreshPage(async (page) => {
      // What the page holds when the demo marks figure-ready, right after mounting the figure (src/demo/main.ts).
      await page.addInitScript(() => {
        const mark = performance.mark.bind(performance);
        performance.mark = (name: string, options?: PerformanceMarkOptions) => {
          if (name === 'figure-ready') {
            (window as unknown as { first: unknown }).first = {
              curve: Boolean(document.querySelector('svg[data-plot="main"] path.sl-curve')?.getAttribute('d')),
              filled: [...document.querySelectorAll('.sl-card')].map((c) => c.querySelector('.sl-card-result')!.textContent !== ''),
              handles: document.querySelectorAll('circle.sl-key-handle').length,
              busy: document.querySelector('.sl-main')!.getAttribute('aria-busy'),
            };
          }
          return mark(name, options);
        };
      });
      // The lecture's keys at t = 3 on step 2: segment 1 from t = 2 to 5, u = (3 − 2)/(5 − 2) = 1/3.
      await page.goto(url('index.html?step=2'));
      await ready(page);
      expect(await page.evaluate(() => (window as unknown as { first: unknown }).first)).toEqual({ curve: true, filled: [false, true, false, false], handles: 0, busy: 'true' });
      expect(Number(await hookValue(page, 'u'))).toBeCloseTo(1 / 3, 12);
      expect(await page.$$eval('.sl-card', (cs) => cs.map((c) => c.querySelector('.sl-card-result')!.textContent !== ''))).toEqual([true, true, true, true]);
      expect(await page.locator('circle.sl-key-handle').count()).toBe(3);
      expect(await page.locator('.sl-main').getAttribute('aria-busy')).toBeNull();
    });
  });

  it("the cards of steps 2–4: their chunk is asked for with the first view; a step gone to before it is in shows the waiting card, the step list aria-busy; then u = (3 − 2)/(5 − 2) = 1/3", async () => {
    await onFreshPage(async (page) => {
      const cards = await heldAt(page, 'late-cards');
      // Step 1's card is drawn without them: t = 3 lies in segment 1, [2, 5].
      await page.waitForSelector('.sl-main:not([aria-busy])');
      expect(await hookValue(page, 'segment')).toBe('1');
      expect(await page.getAttribute('.sl-cards', 'aria-busy')).toBe('true');
      await page.getByRole('button', { name: 'Next step' }).click();
      const card = page.locator('[data-step="2"]');
      await page.waitForSelector('[data-step="2"][aria-current="step"]');
      expect(await card.locator('.sl-formula').innerText()).toBe('…');
      expect(await card.locator('[data-trace="u"]').count()).toBe(0);
      expect(await page.getAttribute('.sl-cards', 'aria-busy')).toBe('true');
      // The plot's marks of steps 2–4 come with them: no u ruler yet, the plot busy; step 1's interval is drawn.
      const plot = 'svg[data-plot="main"]';
      expect(await page.locator(`${plot} .sl-ruler`).count()).toBe(0);
      expect(await page.locator(`${plot} .sl-interval`).count()).toBe(1);
      expect(await page.getAttribute(plot, 'aria-busy')).toBe('true');
      await cards.release();
      await ready(page);
      expect(await page.getAttribute('.sl-cards', 'aria-busy')).toBeNull();
      expect(await page.getAttribute(plot, 'aria-busy')).toBeNull();
      expect(await page.locator(`${plot} .sl-ruler-label`).textContent()).toBe('u = 1/3');
      expect(Number(await hookValue(page, 'u'))).toBeCloseTo(1 / 3, 12);
      // The card's words are spoken when they come, not only the waiting card's "Step 2 of 4.".
      await expect.poll(() => page.locator('[aria-live="polite"]').textContent()).toBe('Step 2 of 4: u equals 3 minus 2 over 5 minus 2, which is one third.');
      // Step 4: p = (2/3)·2 + (1/3)·(−4) = 0.
      expect(await hookValue(page, 'p')).toBe('0');
    });
  });

  it('an exercise page, whose cards are its own, does not ask for the cards of steps 2–4; exploring does', async () => {
    await onFreshPage(async (page) => {
      const exercise = await firstVisitScripts(page, 'index.html?mode=exercise&exercise=7&level=3&count=5');
      expect(exercise.some((p) => p.includes('/session-'))).toBe(true);
      expect(exercise.filter((p) => p.includes('late-cards'))).toEqual([]);
      expect((await firstVisitScripts(page)).filter((p) => p.includes('late-cards'))).toHaveLength(1);
    });
  });

  it('the edits come with the keys’ handles: while they are held the plot is busy, and a Next pressed meanwhile waits, the figure busy, then steps to 2 once they are in', async () => {
    await onFreshPage(async (page) => {
      const edits = await heldAt(page, 'intent');
      await page.waitForSelector('.sl-main:not([aria-busy])');
      // The plot's wrapper waits for its handles and their edits: no key can be dragged yet.
      expect(await page.locator('[aria-busy="true"] svg[data-plot="main"]').count()).toBe(1);
      expect(await page.locator('circle.sl-key-handle').count()).toBe(0);
      await page.click('button[aria-label="Next step"]');
      await page.waitForSelector('.sl-figure[aria-busy="true"]');
      expect(await page.getAttribute('[aria-current="step"]', 'data-step')).toBe('1');
      await edits.release();
      await ready(page);
      expect(await page.getAttribute('[aria-current="step"]', 'data-step')).toBe('2');
      // Step 2 of the worked example: u = (3 − 2)/(5 − 2) = 1/3.
      expect(Number(await hookValue(page, 'u'))).toBe(1 / 3);
      expect(await page.locator('circle.sl-key-handle').count()).toBe(3);
      expect(new URL(await currentUrl(page)).searchParams.get('step')).toBe('2');
    });
  });

  it('the address’s reader: a bare address never asks for it; the first change does, the address pending until it is in; an address with a query waits for it', async () => {
    await onFreshPage(async (page) => {
      expect((await firstVisitScripts(page)).filter((f) => f.includes('/parse-'))).toEqual([]);
      const parse = await hold(page, 'parse');
      await page.goto(url('index.html'));
      await ready(page);
      await page.click('button[aria-label="Next step"]');
      await parse.requested;
      expect(await page.getAttribute('html', 'data-url')).toBe('pending');
      expect(await page.evaluate(() => location.search)).toBe('');
      await parse.release();
      expect(new URL(await currentUrl(page)).searchParams.get('step')).toBe('2');
      // With a query: t = 4 in segment 1 = [2, 5], u = (4 − 2)/3 = 2/3, p = 2 + (2/3)(−4 − 2) = −2.
      await page.goto(url('index.html?t=4'));
      await ready(page);
      expect([Number(await hookValue(page, 'u')), await hookValue(page, 'p')]).toEqual([2 / 3, '-2']);
    });
  });

  it("Catmull-Rom's handles on the plot come with the cards of steps 2–4: chosen before they are in, the plot is busy with no handle; then b1 of segment 1 is at (2 + (5 − 2)/3, 2 + (−4 − 0)/6) = (3, 4/3)", async () => {
    await onFreshPage(async (page) => {
      const cards = await heldAt(page, 'late-cards');
      await page.waitForSelector('.sl-main:not([aria-busy])');
      const plot = 'svg[data-plot="main"]';
      await page.selectOption('select[name$="-interpolation"]', 'catmull-rom');
      await page.waitForSelector(`${plot}[aria-busy="true"]`);
      expect(await page.locator(`${plot} .sl-tangent, ${plot} .sl-tangent-current`).count()).toBe(0);
      await cards.release();
      await ready(page);
      expect(await page.getAttribute(plot, 'aria-busy')).toBeNull();
      // Keys ⟨0, 0⟩, ⟨2, 2⟩, ⟨5, −4⟩: segment 1 runs from t = 2 to 5, so b1 sits a third along, at t = 3, and
      // p = 2 + (−4 − 0)/6 = 4/3 (the lecture's b1 = p1 + (p2 − p0)/6). The square's centre is 6 px in from its corner.
      const centre = await page.evaluate((sel) => {
        const rect = document.querySelector(`${sel} .sl-tangent-current rect.sl-b1`)!;
        return [Number(rect.getAttribute('x')) + 6, Number(rect.getAttribute('y')) + 6];
      }, plot);
      const expected = await page.evaluate(({ sel }) => {
        // Where t = 3 and p = 4/3 fall on the plot: the ticks of t = 2 and 4, p = 0 and 2, read off the axes (d3-axis
        // puts each tick half a pixel past its value's place, for a crisp line).
        const ticks = (axis: string) =>
          new Map([...document.querySelectorAll(`${sel} .sl-axis-${axis} .tick`)].map((g) => [g.textContent!.replace('−', '-'), g.getAttribute('transform')!]));
        const at = (m: Map<string, string>, v: string, k: 0 | 1) => Number(/translate\(([-\d.]+),([-\d.]+)\)/.exec(m.get(v)!)![k + 1]) - 0.5;
        const tx = ticks('x');
        const py = ticks('y');
        return [(at(tx, '2', 0) + at(tx, '4', 0)) / 2, at(py, '0', 1) + (4 / 3 / 2) * (at(py, '2', 1) - at(py, '0', 1))];
      }, { sel: plot });
      expect(centre[0]).toBeCloseTo(expected[0]!, 1);
      expect(centre[1]).toBeCloseTo(expected[1]!, 1);
    });
  });

  it('the cards of steps 2–4 that could not be loaded say so in their place, the list not busy, step 1 right; the next change loads them', async () => {
    await onFreshPage(async (page) => {
      const cards = await withoutChunk(page, 'late-cards');
      expect(await hookValue(page, 'segment')).toBe('1');
      expect(await page.getAttribute('.sl-cards', 'aria-busy')).toBeNull();
      for (const step of [2, 3, 4]) expect(await page.locator(`[data-step="${step}"] .sl-formula`).innerText()).toMatch(/This step's rows could not be loaded \(.+\); the next change tries again\./);
      await cards.release();
      await page.locator('.sl-cards').focus();
      await page.keyboard.press(']');
      await ready(page);
      expect(await currentUrl(page)).toContain('t=3.1');
      // At t = 3.1: u = (3.1 − 2)/3 = 11/30, p = (19/30)·2 + (11/30)·(−4) = −6/30 = −0.2.
      expect(Number(await hookValue(page, 'u'))).toBeCloseTo(11 / 30, 12);
      expect(Number(await hookValue(page, 'p'))).toBeCloseTo(-0.2, 12);
      expect(await page.locator('.sl-cards').innerText()).not.toContain('could not be loaded');
    }, { problemsExpected: true });
  });

  it('the key table: its place is aria-busy (no fields) until its chunk is in; a value typed the moment it is there is kept', async () => {
    await onFreshPage(async (page) => {
      // The lecture's keys (0,0), (2,2), (5,−4) at t = 3, linear: segment 1, u = 1/3, p = 2·(2/3) − 4·(1/3) = 0.
      const table = await heldAt(page, 'table');
      await page.waitForSelector('.sl-card-result');
      expect(await page.getAttribute('.sl-table', 'aria-busy')).toBe('true');
      expect(await page.locator('.sl-table input').count()).toBe(0);
      expect(await hookValue(page, 'p')).toBe('0');
      await table.release();
      // Typed as soon as the field exists, before the page says it is ready.
      const field = page.locator('.sl-table input[data-field="p"][data-key="1"]');
      await field.waitFor();
      await field.fill('5');
      await ready(page);
      // p₁ = 5: p = 5·(2/3) − 4·(1/3) = 2.
      expect(await hookValue(page, 'p')).toBe('2');
      expect(await field.inputValue()).toBe('5');
      expect(await page.getAttribute('.sl-table', 'aria-busy')).toBeNull();
    });
  });

  it('the key table that could not be loaded says so in its place, not a blank, and is not busy', async () => {
    await onFreshPage(async (page) => {
      await withoutChunk(page, 'table');
      expect(await page.locator('.sl-table').innerText()).toMatch(/The key table could not be loaded \(.+\); the next change tries again\./);
      expect(await page.getAttribute('.sl-table', 'aria-busy')).toBeNull();
    }, { problemsExpected: true });
  });

  it('"?" pressed before the keyboard list is in opens it when it comes', async () => {
    await onFreshPage(async (page) => {
      const keymap = await heldAt(page, 'keymap');
      await page.waitForSelector('.sl-card-result');
      await page.keyboard.press('?');
      expect(await page.locator('.sl-keymap').isVisible()).toBe(false);
      await keymap.release();
      await ready(page);
      const map = page.locator('.sl-keymap');
      expect(await map.isVisible()).toBe(true);
      expect(await map.innerText()).toContain('show / hide this list');
      await page.keyboard.press('Escape');
      expect(await map.isVisible()).toBe(false);
    });
  });

  it("step 3's rows that could not be loaded: the card says so under its result line, the lookup is right, and the next change loads them", async () => {
    await onFreshPage(async (page) => {
      // Cardinal's rows (tangent-rows.ts) come in the late step rows' chunk; the schemes' chunk comes as usual.
      const rows = await heldAt(page, 'late-rows', '?keys=0:0,2:2,5:-4&interpolation=catmull-rom&tangents=cardinal&tension=0.5&t=3&step=3');
      await rows.fail();
      await ready(page);
      // By hand: tension ½ halves the lecture's offsets, b1 = 2 + ½·(−4 − 0)/6 = 5/3 and b2 = −4 − ½·(−4 − 2)/6 = −7/2
      // (p2 stands in for p3); at u = 1/3, p = (8·2 + 12·5/3 + 6·(−7/2) + 1·(−4))/27 = 11/27.
      expect(Number(await hookValue(page, 'p'))).toBeCloseTo(11 / 27, 12);
      const card = page.locator('[data-step="3"]');
      expect(await card.innerText()).toMatch(/This step's rows could not be loaded \(.+\); the next change tries again\./);
      expect(await card.locator('.sl-card-result').innerText()).toMatch(/control points 2, 5\/3, −3.5, −4/);
      expect(await page.getAttribute('.sl-cards', 'aria-busy')).toBeNull();
      await rows.release();
      await page.locator('.sl-cards').focus();
      await page.keyboard.press(']');
      await ready(page);
      expect(await currentUrl(page)).toContain('t=3.1');
      expect(await card.innerText()).not.toContain('could not be loaded');
      expect(await card.innerText()).toContain('tension');
    }, { problemsExpected: true });
  });

  it("a drag's sentence is not talked over by step rows that come after it: b1 dragged to an aligned key while its rows load, the live line keeps \"Key 1 is aligned now (was auto)\"", async () => {
    await onFreshPage(async (page) => {
      // A key's own handles make step 3's rows tangent-rows.ts's (late-rows), held here until the drag is done.
      const rows = await hold(page, 'late-rows');
      await page.goto(url('index.html?keys=0:0,2:2,5:-4&interpolation=catmull-rom&t=3&step=3'));
      await ready(page);
      const box = (await page.locator('rect[data-handle="1out"]').boundingBox())!;
      const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(x, y - 30, { steps: 3 });
      await page.mouse.move(x, y - 60, { steps: 3 });
      await page.mouse.up();
      await rows.requested;
      const live = page.locator('[aria-live="polite"]');
      await expect.poll(() => live.textContent()).toContain('Key 1 is aligned now (was auto)');
      await rows.release();
      await ready(page);
      // The rows are in (the card's words are its own again), and past the live line's pause (350 ms) the drag's sentence stands.
      expect(await page.locator('[data-step="3"] .sl-formula').first().innerText()).not.toBe('…');
      await page.waitForTimeout(500);
      expect(await live.textContent()).toContain('Key 1 is aligned now (was auto)');
    });
  });

  it('the b1/b2 controls: the linear first view never asks for their chunk; Catmull-Rom’s first view holds its layer aria-busy, with no square, until it is in; then b1 of segment 1 has slope (4/3 − 2)/(3/3) = −2/3', async () => {
    await onFreshPage(async (page) => {
      expect((await firstVisitScripts(page)).filter((f) => f.includes('/handle-drag-'))).toEqual([]);
      // The worked example under Catmull-Rom: b1 = p1 + (p2 − p0)/6 = 2 + (−4 − 0)/6 = 4/3, a third of h = 3 after key 1.
      const handles = await heldAt(page, 'handle-drag', '?interpolation=catmull-rom');
      await page.waitForSelector('.sl-card-result');
      expect(await page.getAttribute('.sl-b-handles', 'aria-busy')).toBe('true');
      expect(await page.locator('rect.sl-b-handle').count()).toBe(0);
      await handles.release();
      await ready(page);
      expect(await page.getAttribute('.sl-b-handles', 'aria-busy')).toBeNull();
      expect(Number(await page.getAttribute('rect.sl-b-handle[data-handle="1out"]', 'aria-valuenow'))).toBeCloseTo(-2 / 3, 5);
    });
  });

  it('the b1/b2 controls that could not be loaded say so in the figure’s alert, and are not busy; a state without them drops the message', async () => {
    await onFreshPage(async (page) => {
      await withoutChunk(page, 'handle-drag', '?interpolation=catmull-rom');
      expect(await page.locator('[role="alert"]').innerText()).toMatch(/The b₁ and b₂ handles could not be loaded \(.+\); the next change tries again\./);
      expect(await page.getAttribute('.sl-b-handles', 'aria-busy')).toBeNull();
      expect(await page.locator('rect.sl-b-handle').count()).toBe(0);
      // Linear shows no handles: the alert has nothing to say about them.
      await page.selectOption('select[data-control="interpolation"]', 'linear');
      await ready(page);
      expect(await page.locator('[role="alert"]').innerText()).not.toContain('b₁ and b₂');
    }, { problemsExpected: true });
  });

  it("the keys' handles: their chunk is asked for with the first view; until it is in, the plot's wrapper is aria-busy with no key handle, the cards filled; then key 1 nudged up by 0.1 gives p = (2/3)·2.1 − (1/3)·4 = 1/15", async () => {
    await onFreshPage(async (page) => {
      const interact = await heldAt(page, 'interact');
      // The other cards do not wait for the handles: step 4's p = 0 while the chunk is held.
      await page.waitForSelector('.sl-main:not([aria-busy])');
      expect(await hookValue(page, 'p')).toBe('0');
      expect(await page.getAttribute('.sl-plot-wrap', 'aria-busy')).toBe('true');
      expect(await page.locator('circle.sl-key-handle').count()).toBe(0);
      await interact.release();
      await ready(page);
      expect(await page.locator('circle.sl-key-handle').count()).toBe(3);
      await page.locator('circle.sl-key-handle').nth(1).focus();
      await page.keyboard.press('ArrowUp');
      await ready(page);
      expect(Number(await hookValue(page, 'p'))).toBeCloseTo(1 / 15, 12);
    });
  });

  it("the keys' handles that could not be loaded: the figure's alert says so, the figure is not busy and its numbers are right; the next change loads them", async () => {
    await onFreshPage(async (page) => {
      const interact = await withoutChunk(page, 'interact');
      expect(await page.locator('[role="alert"]').innerText()).toMatch(/The keys’ drag and keyboard handles could not be loaded \(.+\); the next change tries again\./);
      expect(await page.getAttribute('.sl-plot-wrap', 'aria-busy')).toBeNull();
      expect(await page.locator('circle.sl-key-handle').count()).toBe(0);
      expect(await hookValue(page, 'p')).toBe('0');
      await interact.release();
      await page.locator('.sl-cards').focus();
      await page.keyboard.press(']');
      await ready(page);
      expect(await currentUrl(page)).toContain('t=3.1');
      expect(await page.locator('circle.sl-key-handle').count()).toBe(3);
      expect(await page.locator('[role="alert"]').innerText()).not.toContain('could not be loaded');
    }, { problemsExpected: true });
  });

  it('an address with mode=exercise whose reader could not be loaded shows the figure and says why; the first visit never asks for it', async () => {
    await onFreshPage(async (page) => {
      expect((await firstVisitScripts(page)).filter((f) => f.includes('/params-'))).toEqual([]);
      await withoutChunk(page, 'params', '?mode=exercise');
      expect(await page.locator('[role="alert"]').innerText()).toMatch(/mode: the exercise could not be loaded \(.+\); showing the figure\. Reload to try again\./);
      // The worked example, explored: p = 0 at t = 3.
      expect(await hookValue(page, 'p')).toBe('0');
    }, { problemsExpected: true });
  });
});
