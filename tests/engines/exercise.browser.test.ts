import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type Engine, type EnginePage, launchEngine, selectedEngines } from '../support/engines/index.ts';
import { focusIs, ready, tabTo, withFigurePage } from '../support/engines/figure.ts';
import { mistakeMarksInPage } from '../support/exercise.ts';

/*
 * A student works through the level 3 set of seed 7 by keyboard alone, in every engine (BROWSER
 * picks them): Tab to a field, type, Enter checks it. Every expected value below is worked by
 * hand from the keys the set shows (the statement on screen is read back to be sure it is the
 * set meant), never read from the page's own answers.
 *
 *   1 (t on the last key) keys ⟨1, 1⟩ ⟨2, −2⟩ ⟨3, −3⟩, t = 3: segment 1 (the last one), u = 1,
 *     b0 = −2, b1 = −2 + (−3 − 1)/6 = −8/3, b2 = −3 − (−3 − (−2))/6 = −17/6 (p3 is missing:
 *     p2 stands in), b3 = −3, p = b3 = −3.
 *   2 (time-scaled) keys ⟨0, 6⟩ ⟨1, −1⟩ ⟨4, 6⟩ ⟨10, −2⟩, t = 8: segment 2 = [4, 10], u = 4/6 = 2/3;
 *     u over the whole range would be 8/10 = 4/5 (u-whole-range). b0 = 6,
 *     b1 = 6 + (6/3)·(−2 − (−1))/(10 − 1) = 52/9, b2 = −2 − (6/3)·(−2 − 6)/(16 − 4) = −2/3 (the
 *     stand-in for key 4 lies one segment further out, at t = 16), b3 = −2,
 *     p = (1/27)·6 + 3·(2/3)(1/9)·(52/9) + 3·(4/9)(1/3)·(−2/3) + (8/27)·(−2) = 50/81.
 *   3 (end segment) keys ⟨2, 5⟩ ⟨3, 6⟩ ⟨4, 2⟩, t = 3.5: segment 1 (0 is segment-off-by-one), u = 1/2,
 *     b0 = 6, b1 = 6 + (2 − 5)/6 = 11/2, b2 = 2 − (2 − 6)/6 = 8/3; with 1/3 for 1/6 it would be
 *     2 + 4/3 = 10/3, and the reflected end rule (p3 = 2·2 − 6 = −2) gives 2 − (−2 − 6)/6 = 10/3
 *     too: both ids. b3 = 2. p = (6 + 3·11/2 + 3·8/3 + 2)/8 = 65/16; the straight line b0 + u(b3 − b0)
 *     gives 6 + (2 − 6)/2 = 4 (p-linear-for-cubic).
 */

const DESKTOP = { width: 1280, height: 720 };
const SET = 'index.html?mode=exercise&exercise=7&level=3&count=5';
/** Keys set for the other slips, and the lecture's keys before their start (worked at the tests). */
const BEFORE = 'index.html?mode=exercise&keys=0:0,2:2,5:-4&interpolation=linear&extrapolation=extrapolate&t=-1';
const SLIPS = 'index.html?mode=exercise&keys=0:0,1:6,3:12,4:0,6:6&interpolation=catmull-rom&tangents=uniform&t=1.5';

interface Shown {
  statement: string;
  feedback: Record<string, { verdict: string | null; mistake: string | null; text: string }>;
  score: Record<string, string | undefined>;
  live: string;
}

/** What the exercise shows: the statement, every field's feedback hooks, the score hooks, the live region. */
function shownOf(): Shown {
  const feedback: Shown['feedback'] = {};
  for (const n of document.querySelectorAll<HTMLElement>('[data-feedback]')) {
    feedback[n.dataset.feedback!] = { verdict: n.dataset.verdict ?? null, mistake: n.dataset.mistake ?? null, text: n.textContent ?? '' };
  }
  const score = document.querySelector<HTMLElement>('[data-score]')!;
  return {
    statement: document.querySelector('[data-exercise-statement]')?.textContent ?? '',
    feedback,
    score: { ...score.dataset },
    live: document.querySelector('.sl-live')?.textContent ?? '',
  };
}

for (const name of selectedEngines()) {
  describe(`an exercise set by keyboard in ${name}`, () => {
    let engine: Engine;
    beforeAll(async () => {
      engine = await launchEngine(name);
    });
    afterAll(() => engine?.quit());

    const shown = (page: EnginePage) => page.evaluate(shownOf, null);
    const verdictOf = async (page: EnginePage, field: string) => (await shown(page)).feedback[field];

    /** Type an answer into the focused field (emptying it first) and press Enter. */
    async function answer(page: EnginePage, field: string, text: string): Promise<void> {
      expect(await page.evaluate(focusIs, `[data-answer="${field}"]`), `focus on ${field}`).toBe(true);
      for (let k = 0; k < 12; k++) await page.press('Backspace');
      await page.type(text);
      await page.press('Enter');
    }

    async function waitVerdict(page: EnginePage, field: string, verdict: string): Promise<void> {
      await page.waitFor(`${field} to be ${verdict}`, ({ field, verdict }) => document.querySelector(`[data-feedback="${field}"]`)?.getAttribute('data-verdict') === verdict, { field, verdict });
    }

    /** Type a right answer; it must be graded so. */
    async function right(page: EnginePage, field: string, text: string): Promise<void> {
      await answer(page, field, text);
      await waitVerdict(page, field, 'correct');
    }

    /** Type a wrong answer; it must be incorrect with exactly these mistake ids (space separated, in the model's order). */
    async function wrong(page: EnginePage, field: string, text: string, mistake: string): Promise<void> {
      await answer(page, field, text);
      const seen = ({ field, mistake }: { field: string; mistake: string }) => {
        const n = document.querySelector(`[data-feedback="${field}"]`);
        return n?.getAttribute('data-verdict') === 'incorrect' && n.getAttribute('data-mistake') === mistake;
      };
      // Another wrong answer before this one leaves the verdict incorrect: wait for this one's ids; on a timeout say what is there.
      await page.waitFor(`${field} = ${text} to be ${mistake}`, seen, { field, mistake }, 3000).catch(() => undefined);
      const f = await verdictOf(page, field);
      expect({ given: text, verdict: f?.verdict, mistake: f?.mistake }).toEqual({ given: text, verdict: 'incorrect', mistake });
    }

    /** The set from its start, with nothing stored from an earlier run. */
    async function freshSet(): Promise<EnginePage> {
      const page = await engine.open(SET, DESKTOP);
      await ready(page);
      await page.evaluate(() => {
        localStorage.clear();
        return null;
      }, null);
      await page.goto(SET);
      await ready(page);
      return page;
    }

    /** `body` on the exercise at `path` (no seed: nothing stored), drawn; it must report no problem. */
    const withExercise = (path: string, body: (page: EnginePage) => Promise<void>) => withFigurePage(engine, path, DESKTOP, body);

    const marks = async (page: EnginePage) => (await page.evaluate(mistakeMarksInPage, null)).map((m) => `${m.kind}: ${m.label}`);

    it('right answers, diagnosed mistakes, hints and a reveal; a reload restores it all; Start over clears it', async () => {
      const page = await freshSet();
      try {
        expect((await shown(page)).statement).toContain('⟨1, 1⟩, ⟨2, −2⟩, ⟨3, −3⟩. Look up p at t = 3');

        // Exercise 1: every answer right first time; Enter moves focus to the next field.
        await tabTo(page, '[data-answer="segment"]');
        for (const [field, text] of [['segment', '1'], ['u', '1'], ['b0', '-2'], ['b1', '-8/3'], ['b2', '-17/6'], ['b3', '-3'], ['p', '-3']] as const) {
          await answer(page, field, text);
          await waitVerdict(page, field, 'correct');
        }
        expect((await shown(page)).score).toMatchObject({ firstTime: '1', afterHints: '0', revealed: '0', done: '1' });
        // Done: focus is on Next.
        expect(await page.evaluate(focusIs, '[data-exercise-nav="next"]')).toBe(true);
        await page.press('Enter');
        await page.waitFor('exercise 2', () => document.querySelector('[data-exercise-statement]')?.textContent?.includes('t = 8') ?? false, null);
        expect((await shown(page)).statement).toContain('⟨0, 6⟩, ⟨1, −1⟩, ⟨4, 6⟩, ⟨10, −2⟩');

        // Exercise 2: u over the whole range, named; two hints; then right; b1 shown ("Show me").
        await tabTo(page, '[data-answer="segment"]');
        await answer(page, 'segment', '2');
        await waitVerdict(page, 'segment', 'correct');
        await answer(page, 'u', '4/5');
        await waitVerdict(page, 'u', 'incorrect');
        expect((await verdictOf(page, 'u'))!.mistake).toBe('u-whole-range');
        // Focus stays on the wrong field, its text kept.
        expect(await page.evaluate(() => document.querySelector<HTMLInputElement>('[data-answer="u"]')!.value, null)).toBe('4/5');
        await page.press('Tab');
        expect(await page.evaluate(focusIs, '[data-hint="u"]')).toBe(true);
        await page.press('Enter');
        await page.press('Enter');
        await page.waitFor('the formula rung', () => document.querySelectorAll('.sl-ex-hint-text').length === 2, null);
        const hints = await page.evaluate(() => [...document.querySelectorAll('.sl-ex-hint-text')].map((n) => n.textContent ?? ''), null);
        // The formula with the numbers in, not the result.
        expect(hints[1]).toBe('u = (t − t₂)/(t₃ − t₂) = (8 − 4)/(10 − 4)');
        await page.press('Shift+Tab');
        await answer(page, 'u', '2/3');
        await waitVerdict(page, 'u', 'correct');
        await answer(page, 'b0', '6');
        await waitVerdict(page, 'b0', 'correct');
        await page.press('Tab'); // b1's hint button
        for (let k = 0; k < 3; k++) await page.press('Enter');
        await waitVerdict(page, 'b1', 'revealed');
        expect((await verdictOf(page, 'b1'))!.text).toContain('52/9');
        for (const [field, text] of [['b2', '-2/3'], ['b3', '-2'], ['p', '50/81']] as const) {
          await answer(page, field, text);
          await waitVerdict(page, field, 'correct');
        }
        expect((await shown(page)).score).toMatchObject({ firstTime: '1', afterHints: '0', revealed: '1', done: '2' });
        await page.press('Enter'); // Next
        await page.waitFor('exercise 3', () => document.querySelector('[data-exercise-statement]')?.textContent?.includes('t = 3.5') ?? false, null);

        // Exercise 3: a neighbouring segment; two rules that give the same wrong b2; the straight line for p.
        await tabTo(page, '[data-answer="segment"]');
        await answer(page, 'segment', '0');
        await waitVerdict(page, 'segment', 'incorrect');
        expect((await verdictOf(page, 'segment'))!.mistake).toBe('segment-off-by-one');
        await answer(page, 'segment', '1');
        await waitVerdict(page, 'segment', 'correct');
        await answer(page, 'u', '0.5');
        await waitVerdict(page, 'u', 'correct');
        await answer(page, 'b0', '6');
        await waitVerdict(page, 'b0', 'correct');
        await answer(page, 'b1', '11/2');
        await waitVerdict(page, 'b1', 'correct');
        await answer(page, 'b2', '10/3');
        await waitVerdict(page, 'b2', 'incorrect');
        expect((await verdictOf(page, 'b2'))!.mistake).toBe('controls-third controls-end-reflected');
        await answer(page, 'b2', '8/3');
        await waitVerdict(page, 'b2', 'correct');
        await answer(page, 'b3', '2');
        await waitVerdict(page, 'b3', 'correct');
        await answer(page, 'p', '4');
        await waitVerdict(page, 'p', 'incorrect');
        expect((await verdictOf(page, 'p'))!.mistake).toBe('p-linear-for-cubic');
        // The live region reads the verdict and the words for the mistake.
        await page.waitFor('the narration of the mistake', () => /straight line/.test(document.querySelector('.sl-live')?.textContent ?? ''), null);
        await answer(page, 'p', '65/16');
        await waitVerdict(page, 'p', 'correct');
        const before = await shown(page);
        expect(before.score).toMatchObject({ firstTime: '1', afterHints: '1', revealed: '1', done: '3' });

        // Reload: the same exercise, its answers and verdicts, and the score.
        await page.goto(SET);
        await ready(page);
        const after = await shown(page);
        expect(after.statement).toBe(before.statement);
        expect(after.feedback).toEqual(before.feedback);
        expect(after.score).toEqual(before.score);

        // Start over: every answer gone, exercise 1 again, nothing kept.
        await tabTo(page, '[data-exercise-nav="start-over"]', 60);
        await page.press('Enter');
        await page.waitFor('exercise 1 again', () => document.querySelector('[data-exercise-statement]')?.textContent?.startsWith('Exercise 1 of 5') ?? false, null);
        const fresh = await shown(page);
        expect(fresh.score).toMatchObject({ firstTime: '0', afterHints: '0', revealed: '0', done: '0' });
        expect(Object.values(fresh.feedback).every((f) => f.verdict === null)).toBe(true);
        expect(await page.evaluate(() => localStorage.getItem('spline-lookup:exercise:7:3'), null)).toBeNull();
        expect(await page.problems()).toEqual([]);
      } finally {
        await page.close();
      }
    });

    /*
     * Exercise 5 (t on a key): keys ⟨2, 2⟩ ⟨3, 6⟩ ⟨4, 5⟩ ⟨5, 0⟩, t = 4 = t₂: segment 2, the one that starts at the key;
     * segment 1 ends there (segment-ends-here). u = 0; 1 is both 1 − u (u-from-end) and u on segment 1,
     * (4 − 3)/(4 − 3) = 1 (u-wrong-segment): both ids. (t − t₂ = 0 is the right u, so no u-not-normalised.)
     *
     * Exercise 4 (extrapolate): keys ⟨1, 1⟩ ⟨2, 1⟩ ⟨3, 2⟩ ⟨4, 1⟩, t = 4.5, after the last key: segment 2, u held
     * at 1. Not held, (4.5 − 3)/(4 − 3) = 3/2, which is also t − t₂ = 3/2: both ids. b0 = 2,
     * b1 = 2 + (1 − 1)/6 = 2, b2 = 1 − (1 − 2)/6 = 7/6 (p₄ missing: p₃ stands in), b3 = 1; the end slope
     * 3(b3 − b2)/(t₃ − t₂) = 3·(−1/6) = −1/2, so p = 1 − (1/2)(4.5 − 4) = 3/4; clamp would give 1 (p-wrong-rule).
     */
    it('outside the keys: where t lies and the rule chosen from menus by keyboard, u held, the other rule named; t on a key', async () => {
      const page = await freshSet();
      try {
        await tabTo(page, '[data-exercise-nav="next"]');
        for (let k = 0; k < 3; k++) await page.press('Enter');
        await page.waitFor('exercise 4', () => document.querySelector('[data-exercise-statement]')?.textContent?.includes('t = 4.5') ?? false, null);
        expect((await shown(page)).statement).toContain('⟨1, 1⟩, ⟨2, 1⟩, ⟨3, 2⟩, ⟨4, 1⟩');
        await tabTo(page, '[data-answer="segment"]');
        await answer(page, 'segment', '2');
        await waitVerdict(page, 'segment', 'correct');
        // The menus: a letter picks the choice, Enter checks it.
        expect(await page.evaluate(focusIs, '[data-answer="region"]')).toBe(true);
        await page.type('a');
        await page.press('Enter');
        await waitVerdict(page, 'region', 'correct');
        expect(await page.evaluate(focusIs, '[data-answer="rule"]')).toBe(true);
        await page.type('e');
        await page.press('Enter');
        await waitVerdict(page, 'rule', 'correct');
        await answer(page, 'u', '3/2');
        await waitVerdict(page, 'u', 'incorrect');
        expect((await verdictOf(page, 'u'))!.mistake).toBe('u-not-normalised u-not-held');
        await answer(page, 'u', '1');
        await waitVerdict(page, 'u', 'correct');
        for (const [field, text] of [['b0', '2'], ['b1', '2'], ['b2', '7/6'], ['b3', '1']] as const) {
          await answer(page, field, text);
          await waitVerdict(page, field, 'correct');
        }
        await answer(page, 'p', '1');
        await waitVerdict(page, 'p', 'incorrect');
        expect((await verdictOf(page, 'p'))!.mistake).toBe('p-wrong-rule');
        await answer(page, 'p', '0.75');
        await waitVerdict(page, 'p', 'correct');
        expect((await shown(page)).score).toMatchObject({ firstTime: '0', afterHints: '1', revealed: '0', done: '1' });

        // Exercise 5 (t on a key, worked above): the segment that ends at the key; a u that two slips give.
        await page.press('Enter'); // Next
        await page.waitFor('exercise 5', () => document.querySelector('[data-exercise-statement]')?.textContent?.includes('t = 4,') ?? false, null);
        expect((await shown(page)).statement).toContain('⟨2, 2⟩, ⟨3, 6⟩, ⟨4, 5⟩, ⟨5, 0⟩. Look up p at t = 4');
        await tabTo(page, '[data-answer="segment"]');
        await wrong(page, 'segment', '1', 'segment-ends-here');
        expect(await page.evaluate(() => document.querySelector('text.sl-mistake-label')?.textContent ?? null, null)).toBe('your segment 1');
        await right(page, 'segment', '2');
        await wrong(page, 'u', '1', 'u-from-end u-wrong-segment');
        expect(await marks(page)).toEqual(['u: your u = 1']);
        await right(page, 'u', '0');
        expect(await marks(page)).toEqual([]);
        expect(await page.problems()).toEqual([]);
      } finally {
        await page.close();
      }
    });

    /*
     * Keys set for the slips on an interior Catmull-Rom segment (uniform tangents; uneven times, so the
     * time-scaled rule gives other control points): ⟨0, 0⟩ ⟨1, 6⟩ ⟨3, 12⟩ ⟨4, 0⟩ ⟨6, 6⟩, t = 1.5. No seed:
     * the exercise is the figure's own state. Segment 1 = [1, 3], u = (1.5 − 1)/2 = 1/4.
     *   u: 1 − u = 3/4 (u-from-end); on segment 0, (1.5 − 0)/(1 − 0) = 3/2, on segment 2, (1.5 − 3)/(4 − 3) = −3/2
     *     (u-wrong-segment). The others differ: t − t₁ = 1/2, and the whole range, 1.5/6 = 1/4, is right here.
     *   b0 = p₁ = 6; segment 2's b0 is p₂ = 12 (controls-wrong-segment).
     *   b1 = 6 + (12 − 0)/6 = 8. With 1/2 for 1/6: 6 + 12/2 = 12 (controls-half); the sign flipped: 6 − 2 = 4
     *     (controls-sign); time-scaled: 6 + ((3 − 1)/3)·(12 − 0)/(3 − 0) = 6 + 8/3 = 26/3 (controls-wrong-tangents);
     *     segment 0's b1, p₋₁ standing in as p₀: 0 + (6 − 0)/6 = 1 (controls-wrong-segment). With 1/3 it is 10.
     *   b2 = 12 − (0 − 6)/6 = 13. With 1/2: 12 + 6/2 = 15 (controls-half); the sign flipped: 12 − 1 = 11 (controls-sign).
     *   b3 = p₂ = 12.
     *   p at u = 1/4: weights 27/64, 27/64, 9/64, 1/64, so p = (27·6 + 27·8 + 9·13 + 12)/64 = 507/64; at 1 − u = 3/4
     *     the weights are reversed: (6 + 9·8 + 27·13 + 27·12)/64 = 753/64 (p-weights-swapped). The straight line
     *     gives 6 + (12 − 6)/4 = 15/2 (p-linear-for-cubic).
     * No two slips give the same number in one field here, so each answer has one id.
     */
    it('the other slips on keys set for them: u from the end or on a neighbour, half and sign and the other rule and segment for the controls, p with its weights swapped', () =>
      withExercise(SLIPS, async (page) => {
        expect((await shown(page)).statement).toContain('⟨0, 0⟩, ⟨1, 6⟩, ⟨3, 12⟩, ⟨4, 0⟩, ⟨6, 6⟩. Look up p at t = 1.5');
        await tabTo(page, '[data-answer="segment"]');
        await right(page, 'segment', '1');
        await wrong(page, 'u', '3/4', 'u-from-end');
        expect(await marks(page)).toEqual(['u: your u = 3/4']);
        await wrong(page, 'u', '3/2', 'u-wrong-segment');
        await wrong(page, 'u', '-3/2', 'u-wrong-segment');
        await right(page, 'u', '1/4');
        await wrong(page, 'b0', '12', 'controls-wrong-segment');
        expect(await marks(page)).toEqual(['control: your b₀']);
        await right(page, 'b0', '6');
        for (const [text, mistake] of [['12', 'controls-half'], ['4', 'controls-sign'], ['26/3', 'controls-wrong-tangents'], ['1', 'controls-wrong-segment']] as const) {
          await wrong(page, 'b1', text, mistake);
        }
        expect(await marks(page)).toEqual(['control: your b₁']);
        await right(page, 'b1', '8');
        await wrong(page, 'b2', '15', 'controls-half');
        await wrong(page, 'b2', '11', 'controls-sign');
        await right(page, 'b2', '13');
        await right(page, 'b3', '12');
        await wrong(page, 'p', '753/64', 'p-weights-swapped');
        expect(await marks(page)).toEqual(['p: your p']);
        await wrong(page, 'p', '7.5', 'p-linear-for-cubic');
        await right(page, 'p', '507/64');
        expect(await marks(page)).toEqual([]);
      }));

    /*
     * Before the keys, linear: the lecture's keys ⟨0, 0⟩ ⟨2, 2⟩ ⟨5, −4⟩, extrapolate, t = −1: segment 0, before the
     * keys, u held at 0. The formula not held, (−1 − 0)/(2 − 0) = −1/2, is u-not-held alone; t − t₀ = −1 is also u on
     * segment 1, (−1 − 2)/(5 − 2) = −1: u-not-normalised and u-wrong-segment both. (1 − u = 1, the whole range −1/5.)
     * b0 = p₀ = 0, b1 = p₁ = 2; segment 1's b0 would be p₁ = 2 (controls-wrong-segment).
     */
    it('before the keys, linear: u not held, two slips with one number, a neighbour’s control point', () =>
      withExercise(BEFORE, async (page) => {
        expect((await shown(page)).statement).toContain('⟨0, 0⟩, ⟨2, 2⟩, ⟨5, −4⟩. Look up p at t = −1');
        await tabTo(page, '[data-answer="segment"]');
        await right(page, 'segment', '0');
        expect(await page.evaluate(focusIs, '[data-answer="region"]')).toBe(true);
        await page.type('b');
        await page.press('Enter');
        await waitVerdict(page, 'region', 'correct');
        await page.type('e');
        await page.press('Enter');
        await waitVerdict(page, 'rule', 'correct');
        await wrong(page, 'u', '-1/2', 'u-not-held');
        await wrong(page, 'u', '-1', 'u-not-normalised u-wrong-segment');
        await right(page, 'u', '0');
        await wrong(page, 'b0', '2', 'controls-wrong-segment');
        expect(await marks(page)).toEqual(['control: your b₀']);
        await right(page, 'b0', '0');
        expect(await marks(page)).toEqual([]);
      }));
  });
}
