import type { Page } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
import { seriousViolations } from '../support/axe';
import { closeBrowser, openPage, ready, screenshotPath, withDemo, type Session } from '../support/page';
import { mistakeMarksInPage, pixelOf, plotScalesInPage } from '../support/exercise';
import { collisions, plotBoxes } from '../support/plot-boxes';

afterAll(closeBrowser);

/** The level 3 set of seed 7, as the demo's query. */
const SET3 = '?mode=exercise&exercise=7&level=3&count=5';
/** Keys set for the slips on an interior Catmull-Rom segment (worked below and in tests/engines/exercise.browser.test.ts). */
const SLIPS = '?mode=exercise&keys=0:0,1:6,3:12,4:0,6:6&interpolation=catmull-rom&tangents=uniform&t=1.5';

/*
 * Exercise mode in Chromium: nothing gives an answer away before it is answered, axe, the
 * element's events, bad or stored input. The answers are worked by hand from the keys:
 *
 * Level 3, seed 7, exercise 2 (time-scaled): keys ⟨0, 6⟩ ⟨1, −1⟩ ⟨4, 6⟩ ⟨10, −2⟩, t = 8: segment 2,
 *   u = (8 − 4)/(10 − 4) = 2/3, b0 = 6, b1 = 6 + 2·(−2 + 1)/9 = 52/9, b2 = −2 − 2·(−8/12) = −2/3,
 *   b3 = −2, p = 6/27 + 104/81 − 8/27 − 16/27 = 50/81 (see tests/engines/exercise.browser.test.ts).
 * Level 1, seed 7, exercise 1 (linear): keys ⟨2, 2⟩ ⟨5, 5⟩ ⟨7, −2⟩ ⟨9, 0⟩, t = 5.5: segment 1 = [5, 7]
 *   (0 is segment-off-by-one), u = 0.5/2 = 1/4, b0 = 5, b1 = −2, p = 5·3/4 − 2·1/4 = 13/4.
 */


/** An exact answer as [numerator, denominator]. */
type Fraction = readonly [number, number];

/** The ways an answer is usually written: the fraction (either minus) and its decimals. */
function formsOf([n, d]: Fraction): string[] {
  const v = n / d;
  const decimals = [String(v), v.toFixed(2), v.toFixed(3), v.toFixed(4), v.toPrecision(3), v.toPrecision(4)];
  const out = [`${n}/${d}`, ...decimals];
  return [...new Set([...out, ...out.map((s) => s.replace('-', '−'))])];
}

/** A form as a whole number in a text: not inside a longer number (2/3 inside 12/3 or 0.667 inside 10.667). */
const token = (form: string) => new RegExp(`(?<![\\d.])${form.replace(/[.*+?^${}()|[\]\\/]/g, '\\$&')}(?![\\d])`);

/** In the page: every text, attribute value and form value, shadow roots included; the URL; the live region. */
function everythingShown(): { dom: string[]; url: string; live: string[] } {
  const dom: string[] = [];
  const live: string[] = [];
  const walk = (root: Document | ShadowRoot) => {
    for (const el of root.querySelectorAll('*')) {
      for (const a of el.attributes) dom.push(a.value);
      for (const n of el.childNodes) if (n.nodeType === Node.TEXT_NODE) dom.push(n.textContent ?? '');
      if (el instanceof HTMLInputElement || el instanceof HTMLSelectElement) dom.push(el.value);
      if (el.matches('[aria-live]')) live.push(el.textContent ?? '');
      if (el.shadowRoot) walk(el.shadowRoot);
    }
  };
  walk(document);
  return { dom, url: location.href, live };
}

/** Fail naming the field and where its answer was found. */
async function expectHidden(page: Page, answers: Record<string, Fraction>): Promise<void> {
  const shown = await page.evaluate(everythingShown);
  for (const [field, answer] of Object.entries(answers)) {
    for (const form of formsOf(answer)) {
      const re = token(form);
      const hit = shown.dom.find((s) => re.test(s));
      expect(hit, `${field}'s answer ${form} in the DOM`).toBeUndefined();
      expect(re.test(shown.url), `${field}'s answer ${form} in the URL`).toBe(false);
      expect(shown.live.some((s) => re.test(s)), `${field}'s answer ${form} in the live region`).toBe(false);
    }
  }
}

/** What the plot draws of the lookup: the step layers' marks and the point on the curve, once the plot is not busy (their code may be coming). */
async function plotMarks(page: Page, host?: string) {
  await page.waitForFunction((h) => {
    const root = h ? document.querySelector(h)?.shadowRoot : document;
    const svg = root?.querySelector('svg[data-plot="main"]');
    return svg && !svg.matches('[aria-busy="true"]');
  }, host ?? null);
  return page.evaluate((h) => {
    const root = h ? document.querySelector(h)!.shadowRoot! : document;
    const svg = root.querySelector('svg[data-plot="main"]')!;
    const visible = (sel: string) => [...svg.querySelectorAll(sel)].filter((n) => n.closest('[display="none"]') === null && getComputedStyle(n).display !== 'none').length;
    return {
      interval: visible('.sl-interval'),
      ruler: visible('.sl-ruler'),
      controls: visible('.sl-control'),
      handles: visible('.sl-tangent path, .sl-tangent-current path'),
      point: visible('.sl-point'),
      result: visible('.sl-result-ring'),
      desc: svg.querySelector('desc')?.textContent ?? '',
    };
  }, host ?? null);
}

async function check(page: Page, field: string, text: string, verdict = 'correct'): Promise<void> {
  await page.fill(`[data-answer="${field}"]`, text);
  await page.press(`[data-answer="${field}"]`, 'Enter');
  await page.waitForSelector(`[data-feedback="${field}"][data-verdict="${verdict}"]`, { state: 'attached' });
}

describe('exercise mode: nothing gives an answer away', () => {
  it('for each unanswered field, its answer is in no text, attribute, URL or live region, and the plot draws only answered steps', () =>
    withDemo(SET3, async ({ page }) => {
      await page.evaluate(() => localStorage.clear());
      await page.reload();
      await ready(page);
      await page.click('[data-exercise-nav="next"]');
      await page.waitForFunction(() => document.querySelector('[data-exercise-statement]')?.textContent?.includes('t = 8'));
      // Integers (the segment, b0 = p2, b3 = p3) are numbers the question itself shows; the scan takes the others.
      const all = { u: [2, 3], b1: [52, 9], b2: [-2, 3], p: [50, 81] } as const;
      const none = { interval: 0, ruler: 0, controls: 0, handles: 0, point: 0, result: 0 };
      await expectHidden(page, all);
      expect(await plotMarks(page)).toMatchObject(none);
      expect((await plotMarks(page)).desc).not.toMatch(/segment \d|p = /);

      await check(page, 'segment', '2');
      await expectHidden(page, all);
      expect(await plotMarks(page)).toMatchObject({ ...none, interval: 1 });
      expect((await plotMarks(page)).desc).toContain('segment 2');

      await check(page, 'u', '2/3');
      const { u: _u, ...afterU } = all;
      await expectHidden(page, afterU);
      expect(await plotMarks(page)).toMatchObject({ ...none, interval: 1, ruler: 1 });

      await check(page, 'b0', '6');
      await check(page, 'b1', '52/9');
      await expectHidden(page, { b2: all.b2, p: all.p });
      // Step 3 is not answered until all four are: no control point, no handle yet.
      expect(await plotMarks(page)).toMatchObject({ ...none, interval: 1, ruler: 1 });

      await check(page, 'b2', '-2/3');
      await check(page, 'b3', '-2');
      await expectHidden(page, { p: all.p });
      const step3 = await plotMarks(page);
      expect(step3.controls).toBe(4);
      expect(step3.point).toBe(0);

      await check(page, 'p', '50/81');
      // The scan can fail: once answered, the answers are there to find (the feedback, the plot's labels).
      const shown = await page.evaluate(everythingShown);
      for (const form of ['2/3', '52/9', '-2/3', '50/81']) expect(shown.dom.some((t) => token(form).test(t)), form).toBe(true);
      const step4 = await plotMarks(page);
      expect(step4.point).toBe(1);
      expect(step4.result).toBe(1);
      expect(step4.desc).toContain('p = 0.617');
    }));

  it('inside <spline-lookup mode="exercise"> on the course page: its shadow root holds no answer either', async () => {
    const s = await openPage('example-course-page.html');
    try {
      // loading="lazy": drawn once the reader scrolls near it.
      await s.page.locator('#exercise-7').scrollIntoViewIfNeeded();
      await ready(s.page, '#exercise-7');
      expect(await s.page.locator('#exercise-7 [data-exercise-statement]').textContent()).toContain('⟨2, 2⟩, ⟨5, 5⟩, ⟨7, −2⟩, ⟨9, 0⟩. Look up p at t = 5.5');
      await expectHidden(s.page, { u: [1, 4], p: [13, 4] });
      expect(await plotMarks(s.page, '#exercise-7')).toMatchObject({ interval: 0, ruler: 0, controls: 0, point: 0 });
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});

describe('embed.html?mode=exercise: the state’s own exercise, for pages that allow only iframes', () => {
  // The lecture's worked example: keys ⟨0, 0⟩ ⟨2, 2⟩ ⟨5, −4⟩, linear, t = 3: segment 1, u = (3 − 2)/(5 − 2) = 1/3,
  // b0 = 2, b1 = −4, p = 2·(2/3) − 4·(1/3) = 0.
  it('asks the worked example without a seed, hides u until step 1 is right, and keeps nothing (no set to keep)', async () => {
    const s = await openPage('embed.html?mode=exercise&keys=0:0,2:2,5:-4&interpolation=linear&t=3');
    try {
      await ready(s.page, 'spline-lookup');
      const figure = s.page.locator('spline-lookup');
      expect(await figure.locator('[data-exercise-statement]').textContent()).toBe('A linear spline through the keys ⟨0, 0⟩, ⟨2, 2⟩, ⟨5, −4⟩. Look up p at t = 3, step by step.');
      expect(await figure.locator('[data-exercise-nav="next"]').count()).toBe(0);
      await expectHidden(s.page, { u: [1, 3] });
      await figure.locator('[data-answer="segment"]').fill('1');
      await figure.locator('[data-answer="segment"]').press('Enter');
      await figure.locator('[data-feedback="segment"][data-verdict="correct"]').waitFor({ state: 'attached' });
      await expectHidden(s.page, { u: [1, 3] });
      expect(await s.page.evaluate(() => localStorage.length)).toBe(0);
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});

describe('exercise mode: a diagnosed mistake on the plot', () => {
  // Level 3, seed 7, exercise 5 (t on a key): keys ⟨2, 2⟩ ⟨3, 6⟩ ⟨4, 5⟩ ⟨5, 0⟩, t = 4 = t₂: segment 2, the one that
  // starts at the key; 1, which ends there, is segment-ends-here.
  it('a wrong segment is outlined as the student’s own, from t = 3 to t = 4, and not the right one', () =>
    withDemo(SET3, async ({ page }) => {
      await page.evaluate(() => localStorage.clear());
      await page.reload();
      await ready(page);
      for (let k = 0; k < 4; k++) await page.click('[data-exercise-nav="next"]');
      expect(await page.textContent('[data-exercise-statement]')).toContain('⟨2, 2⟩, ⟨3, 6⟩, ⟨4, 5⟩, ⟨5, 0⟩. Look up p at t = 4');
      await check(page, 'segment', '1', 'incorrect');
      expect(await page.getAttribute('[data-feedback="segment"]', 'data-mistake')).toBe('segment-ends-here');
      const at = await page.evaluate(() => {
        const tick = (label: string) => {
          const g = [...document.querySelectorAll('svg[data-plot="main"] g.sl-axis-x g.tick')].find((n) => n.textContent === label)!;
          const r = g.querySelector('line')!.getBoundingClientRect();
          return r.left + r.width / 2;
        };
        const r = document.querySelector('rect.sl-mistake-segment')!.getBoundingClientRect();
        return { left: r.left, right: r.right, t3: tick('3'), t4: tick('4'), label: document.querySelector('text.sl-mistake-label')?.textContent };
      });
      // Within the 3 px stroke, whether the box counts it or not.
      expect(Math.abs(at.left - at.t3)).toBeLessThan(2);
      expect(Math.abs(at.right - at.t4)).toBeLessThan(2);
      expect(at.label).toBe('your segment 1');
      expect(await page.locator('.sl-interval').count()).toBe(0);
      await check(page, 'segment', '2');
      expect(await page.locator('rect.sl-mistake-segment').count()).toBe(0);
    }));
  /*
   * Keys chosen for the slips (the same as tests/engines/exercise.browser.test.ts, worked there):
   * ⟨0, 0⟩ ⟨1, 6⟩ ⟨3, 12⟩ ⟨4, 0⟩ ⟨6, 6⟩, Catmull-Rom, uniform tangents, t = 1.5: segment 1 = [1, 3],
   * u = 1/4; b0 = 6, b1 = 6 + 12/6 = 8, b2 = 12 − (0 − 6)/6 = 13, b3 = 12, p = 507/64.
   * The student's u = 3/4 (u-from-end) lies at t = 1 + (3/4)·2 = 2.5; their b1 = 12 (controls-half) at
   * t = 1 + 2/3 = 5/3 and their b2 = 11 (controls-sign) at t = 1 + 4/3 = 7/3; their p = 753/64
   * (p-weights-swapped) on the t line at t = 1.5.
   */
  it('a wrong u is ticked at its place on the segment, wrong control points and p drawn hollow where the student put them, labelled clear of the rest', () =>
    withDemo(SLIPS, async ({ page }) => {
      const marks = () => page.evaluate(mistakeMarksInPage, null);
      const near = (a: number, b: number, what: string) => expect(Math.abs(a - b), `${what}: ${a} vs ${b}`).toBeLessThan(1.5);
      const clear = async () => {
        const bad = collisions(await plotBoxes(page)).filter((c) => c.includes('your'));
        expect(bad).toEqual([]);
      };
      await check(page, 'segment', '1');
      await check(page, 'u', '3/4', 'incorrect');
      const { x, y } = await page.evaluate(plotScalesInPage, null);
      const [u] = await marks();
      expect(u).toMatchObject({ kind: 'u', label: 'your u = 3/4' });
      near(u!.x, pixelOf(x, 2.5), 'the tick at t = 2.5');
      await clear();
      // The student's u on the plot; the right one, 1/4, nowhere, nor anything of step 2's or later.
      await expectHidden(page, { u: [1, 4], p: [507, 64] });
      expect(await plotMarks(page)).toMatchObject({ ruler: 0, controls: 0, point: 0 });
      await page.screenshot({ path: screenshotPath('exercise-mistake-u-1280') });

      await check(page, 'u', '1/4');
      expect(await marks()).toEqual([]);
      await check(page, 'b0', '6');
      // Both wrong at once, checked with the step's button: both drawn.
      await page.fill('[data-answer="b1"]', '12');
      await page.fill('[data-answer="b2"]', '11');
      await page.click('[data-check="3"]');
      await page.waitForSelector('[data-feedback="b2"][data-mistake="controls-sign"]', { state: 'attached' });
      expect(await page.getAttribute('[data-feedback="b1"]', 'data-mistake')).toBe('controls-half');
      const [b1, b2] = await marks();
      expect(b1).toMatchObject({ kind: 'control', label: 'your b₁' });
      near(b1!.x, pixelOf(x, 5 / 3), 'b₁ at t = 5/3');
      near(b1!.y, pixelOf(y, 12), 'b₁ at p = 12');
      expect(b2).toMatchObject({ kind: 'control', label: 'your b₂' });
      near(b2!.x, pixelOf(x, 7 / 3), 'b₂ at t = 7/3');
      near(b2!.y, pixelOf(y, 11), 'b₂ at p = 11');
      await clear();
      await expectHidden(page, { p: [507, 64] });
      expect(await plotMarks(page)).toMatchObject({ controls: 0, point: 0 });
      await page.screenshot({ path: screenshotPath('exercise-mistake-controls-1280') });

      // b1 right: its mark goes, b2's stays while b2 is still wrong.
      await check(page, 'b1', '8');
      expect((await marks()).map((m) => m.label)).toEqual(['your b₂']);
      await check(page, 'b2', '13');
      await check(page, 'b3', '12');
      expect(await marks()).toEqual([]);
      await check(page, 'p', '753/64', 'incorrect');
      expect(await page.getAttribute('[data-feedback="p"]', 'data-mistake')).toBe('p-weights-swapped');
      const [p] = await marks();
      expect(p).toMatchObject({ kind: 'p', label: 'your p' });
      // The scales again: the plot's p range may have grown to take in the control points now drawn.
      const now = await page.evaluate(plotScalesInPage, null);
      near(p!.x, pixelOf(now.x, 1.5), 'p on the t line');
      near(p!.y, pixelOf(now.y, 753 / 64), 'p at 753/64');
      await clear();
      await expectHidden(page, { p: [507, 64] });
      expect((await plotMarks(page)).point).toBe(0);
      await check(page, 'p', '507/64');
      expect(await marks()).toEqual([]);
    }));

  it('on a phone (390×844) the marks and their labels stay inside the plot and clear of the other labels', () =>
    withDemo(SLIPS, async ({ page }) => {
      await check(page, 'segment', '1');
      await check(page, 'u', '-3/2', 'incorrect');
      // u on segment 2, (1.5 − 3)/(4 − 3): t = 1 + (−3/2)·2 = −2 is off the plot, so the tick is pinned to its left edge.
      expect(await page.getAttribute('[data-feedback="u"]', 'data-mistake')).toBe('u-wrong-segment');
      const [u] = await page.evaluate(mistakeMarksInPage, null);
      expect(u!.label).toBe('◂ your u = −3/2');
      const plot = (await page.locator('svg[data-plot="main"]').boundingBox())!;
      expect(u!.x).toBeGreaterThan(plot.x);
      expect(u!.x).toBeLessThan(plot.x + plot.width);
      expect(collisions(await plotBoxes(page)).filter((c) => c.includes('your'))).toEqual([]);
      await page.screenshot({ path: screenshotPath('exercise-mistake-u-390') });
    }, { width: 390, height: 844, touch: true }));
});

describe('exercise mode: the page around the answers', () => {
  for (const colorScheme of ['light', 'dark'] as const) {
    it(`axe finds no serious or critical violation, ${colorScheme}, with every kind of feedback shown`, () =>
      withDemo(SET3, async ({ page }) => {
        await page.evaluate(() => localStorage.clear());
        await page.reload();
        await ready(page);
        await check(page, 'segment', '1');
        await check(page, 'u', 'x', 'invalid');
        await check(page, 'u', '0.9', 'incorrect');
        await page.click('[data-hint="u"]');
        await page.click('[data-hint="u"]');
        await check(page, 'u', '1');
        await check(page, 'b0', '-2');
        await check(page, 'b1', '-2.7', 'close');
        // A diagnosed mistake left on the plot: b2 = −3 − (−3 − (−2))/6 = −17/6 (p₃ stands in for the missing
        // key); with 1/2 for 1/6 it is −3 + 1/2 = −5/2 (controls-half alone: 1/3 and the reflected end give −8/3).
        await check(page, 'b2', '-5/2', 'incorrect');
        expect(await page.getAttribute('[data-feedback="b2"]', 'data-mistake')).toBe('controls-half');
        expect(await page.locator('g.sl-mistake-control').count()).toBe(1);
        const bad = await seriousViolations(page);
        expect(bad, JSON.stringify(bad, null, 1)).toEqual([]);
        await page.screenshot({ path: screenshotPath(`exercise-1280-${colorScheme}`) });
      }, { colorScheme }));
  }

  it('on a phone (390×844) the cards come under the plot, inputs at least 44 px tall', () =>
    withDemo(SET3, async ({ page }) => {
      await page.evaluate(() => localStorage.clear());
      await page.reload();
      await ready(page);
      await check(page, 'segment', '1');
      const plot = await page.locator('svg[data-plot="main"]').boundingBox();
      const input = await page.locator('[data-answer="u"]').boundingBox();
      expect(input!.y).toBeGreaterThan(plot!.y + plot!.height - 1);
      expect(input!.height).toBeGreaterThanOrEqual(44);
      expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
      await page.screenshot({ path: screenshotPath('exercise-390'), fullPage: true });
    }, { width: 390, height: 844, touch: true }));

  it('an invalid answer keeps its text and shows the parser’s message; a bad mode or level is reported, not thrown', () =>
    withDemo(`?mode=exercise&exercise=7&level=9`, async ({ page }) => {
      // level 9 is refused and level 1 used: seed 7's first linear exercise, t = 5.5.
      expect(await page.textContent('.sl-alert')).toContain('level: 9 is not allowed; expected a whole number from 1 to 3 (the exercise level)');
      expect(await page.textContent('[data-exercise-statement]')).toContain('Look up p at t = 5.5');
      await check(page, 'segment', '1/0', 'invalid');
      expect(await page.inputValue('[data-answer="segment"]')).toBe('1/0');
      expect(await page.textContent('[data-feedback="segment"]')).toContain('"1/0" divides by 0');
    }));

  it('mode=quiz is reported and the explore figure shown', () =>
    withDemo('?mode=quiz', async ({ page }) => {
      expect(await page.textContent('.sl-alert')).toContain('mode: "quiz" is not one of explore, exercise, worksheet');
      expect(await page.locator('[data-answer]').count()).toBe(0);
      expect(await page.locator('.sl-card').count()).toBe(4);
    }));

  it('stored progress that is not JSON, or of another version, is set aside with a note, never an error', async () => {
    for (const [stored, why] of [['{not json', 'could not be read'], [JSON.stringify({ version: 0 }), 'from version 0']] as const) {
      const s = await openPage('index.html?mode=exercise&exercise=7&level=3');
      try {
        await ready(s.page);
        await s.page.evaluate((v) => localStorage.setItem('spline-lookup:exercise:7:3', v), stored);
        await s.page.reload();
        await ready(s.page);
        expect(await s.page.textContent('[data-exercise-note]')).toContain(why);
        expect(await s.page.textContent('[data-score]')).toContain('0 of 5 done');
        expect(s.problems).toEqual([]);
      } finally {
        await s.close();
      }
    }
  });
});

describe('<spline-lookup mode="exercise"> tells the course page', () => {
  let s: Session;
  afterAll(() => s?.close());

  it('spline-answer for each check, spline-exercise-complete once the set is done, and the course page’s running score', async () => {
    s = await openPage('example-course-page.html');
    await s.page.evaluate(() => localStorage.clear());
    await s.page.evaluate(() => {
      const w = window as unknown as { answers: unknown[]; complete: unknown[] };
      w.answers = [];
      w.complete = [];
      const el = document.createElement('spline-lookup');
      el.id = 'one';
      for (const [k, v] of Object.entries({ mode: 'exercise', exercise: '7', level: '1', count: '1' })) el.setAttribute(k, v);
      el.addEventListener('spline-answer', (e) => w.answers.push((e as CustomEvent).detail));
      el.addEventListener('spline-exercise-complete', (e) => w.complete.push((e as CustomEvent).detail));
      document.body.append(el);
    });
    await ready(s.page, '#one');
    const one = s.page.locator('#one');
    const type = async (field: string, text: string) => {
      await one.locator(`[data-answer="${field}"]`).fill(text);
      await one.locator(`[data-answer="${field}"]`).press('Enter');
    };
    await type('segment', '0');
    await type('segment', '1');
    await type('u', '2/8');
    await type('b0', '5');
    await type('b1', '-2');
    await type('p', '3.25');
    const events = await s.page.evaluate(() => {
      const w = window as unknown as { answers: unknown[]; complete: unknown[] };
      return { answers: w.answers, complete: w.complete };
    });
    expect(events.answers[0]).toEqual({ exercise: 0, step: 1, field: 'segment', given: '0', verdict: 'incorrect', mistake: ['segment-off-by-one'], attempt: 1 });
    expect(events.answers[1]).toEqual({ exercise: 0, step: 1, field: 'segment', given: '1', verdict: 'correct', mistake: [], attempt: 2 });
    expect(events.answers[5]).toEqual({ exercise: 0, step: 4, field: 'p', given: '3.25', verdict: 'correct', mistake: [], attempt: 1 });
    // A wrong answer first: after hints, not first time.
    expect(events.complete).toEqual([{ seed: 7, level: 1, score: 1, total: 1, breakdown: { firstTime: 0, afterHints: 1, revealed: 0 } }]);

    // The course page's own figure and its few lines of script.
    const figure = s.page.locator('#exercise-7');
    await figure.locator('[data-answer="segment"]').fill('1');
    await figure.locator('[data-answer="segment"]').press('Enter');
    await s.page.waitForFunction(() => document.querySelector('[data-course-score]')?.textContent?.startsWith('Checked 1 answers, 1 right'));
    expect(s.problems).toEqual([]);
  });
});

describe('mode=worksheet: a print layout with the answer key on a page of its own', () => {
  /*
   * Level 2, seed 7, exercise 1 (interior): keys ⟨1, 6⟩ ⟨2, 3⟩ ⟨3, 3⟩ ⟨4, −2⟩ ⟨5, −3⟩, t = 3.5: segment 2, u = 1/2,
   * b0 = 3, b1 = 3 + (−2 − 3)/6 = 13/6, b2 = −2 − (−3 − 3)/6 = −1, b3 = −2,
   * p = (3 + 3·13/6 + 3·(−1) − 2)/8 = 9/16.
   */
  const pages = (pdf: Buffer) => (pdf.toString('latin1').match(/\/Type\s*\/Page(?![s\w])/g) ?? []).length;

  it('prints (A4 and Letter) the exercises, then the key starting on a new page; the key holds the exact answers, the exercises none', () =>
    withDemo('?mode=worksheet&exercise=7&level=2&count=3', async ({ page }) => {
      await ready(page);
      expect(await page.locator('[data-worksheet-exercise]').count()).toBe(3);
      expect(await page.textContent('[data-worksheet-exercise="1"]')).toContain('⟨1, 6⟩, ⟨2, 3⟩, ⟨3, 3⟩, ⟨4, −2⟩, ⟨5, −3⟩. Look up p at t = 3.5');
      const key = (await page.textContent('[data-answer-key]')) ?? '';
      for (const line of ['segment 2', 'u = 1/2', 'b₁ = 13/6', 'b₂ = −1', 'p = 9/16']) expect(key).toContain(line);
      const exercisesText = await page.evaluate(() => {
        const out: string[] = [];
        for (const s of document.querySelectorAll('[data-worksheet-exercise]')) {
          out.push(s.textContent ?? '');
          for (const el of s.querySelectorAll('*')) for (const a of el.attributes) out.push(a.value);
        }
        return out;
      });
      for (const form of [...formsOf([13, 6]), ...formsOf([9, 16])]) {
        expect(exercisesText.some((t) => token(form).test(t)), `${form} outside the key`).toBe(false);
      }
      // The page's CSP refuses a style tag; the CSSOM is allowed.
      const show = (selectors: string, display: string) =>
        page.evaluate(([sel, d]) => document.querySelectorAll<HTMLElement>(sel!).forEach((n) => n.style.setProperty('display', d!, 'important')), [selectors, display]);
      /** Pages of the whole sheet, of the exercises alone and of the key alone; `before` runs after each reload. */
      const counts = async (format: 'A4' | 'Letter', before: () => Promise<void>) => {
        await before();
        const all = pages(await page.pdf({ format }));
        await show('[data-answer-key]', 'none');
        const exercisesOnly = pages(await page.pdf({ format }));
        await show('[data-answer-key]', 'block');
        await show('.sl-ws-exercise, .demo-header', 'none');
        const keyOnly = pages(await page.pdf({ format }));
        await page.reload();
        await ready(page);
        return { all, exercisesOnly, keyOnly };
      };
      for (const format of ['A4', 'Letter'] as const) {
        // As printed, and cut short (the exercises without plots and boxes, the key with its first exercise only):
        // then both fit on one page, and share it unless the key is made to start a page of its own. As
        // printed, the exercises nearly fill their last page, so a key without its page break would
        // move on to the next page anyway and the count alone could not tell (tried: it passed so).
        const cut = () => show('.sl-ws-plot, .sl-ws-boxes, .sl-ws-key-exercise ~ .sl-ws-key-exercise', 'none');
        for (const [how, before] of [['as printed', async () => {}], ['cut short', cut]] as const) {
          const { all, exercisesOnly, keyOnly } = await counts(format, before);
          // The key begins on a page of its own: its pages and the exercises' add up, none shared.
          expect(exercisesOnly, `${format} ${how}`).toBeGreaterThanOrEqual(1);
          expect(keyOnly, `${format} ${how}`).toBeGreaterThanOrEqual(1);
          expect(all, `${format} ${how}: ${exercisesOnly} + ${keyOnly}`).toBe(exercisesOnly + keyOnly);
        }
      }
    }));
});
