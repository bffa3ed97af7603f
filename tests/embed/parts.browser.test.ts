import { cpSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import type { Server } from 'node:http';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { alertsOf, closeBrowser, hooksOf, num, openPage, ready, type Session } from '../support/page';
import { startStaticServer } from '../support/server';
import type { SplineLookupElement } from '../../src/embed/define';

/**
 * The two embeds as a course author copies them (issue 12): dist/spline-lookup.js with its folder
 * of chunks, in a folder of a course site; the same without the folder (a copy that forgot it, or
 * a lost network); dist/spline-lookup.single.js alone. Each is served by a server of its own over
 * just those files, under the strict CSP.
 */
const DIST = resolve(import.meta.dirname, '../../dist');
let site: string;
let server: Server;
let base: string;

const WORKED = 'keys="0:0,2:2,5:-4" interpolation="linear" t="3" controls="steps,toolbar,views"';
const page = (script: string, after = '', figure = WORKED) => `<!doctype html>
<html lang="en">
  <head>
    <meta charset="utf-8" />
    <link rel="icon" href="data:," />
    <title>Week 3: keyframes</title>
    <script type="module" src="./${script}"></script>${after && `\n    <script type="module" src="./${after}"></script>`}
  </head>
  <body>
    <p>The lecture's worked example:</p>
    <spline-lookup id="a" ${figure}></spline-lookup>
  </body>
</html>
`;

beforeAll(async () => {
  site = mkdtempSync(join(tmpdir(), 'spline-course-'));
  const week = join(site, 'course/week-3');
  mkdirSync(join(week, 'spline-lookup'), { recursive: true });
  cpSync(join(DIST, 'spline-lookup.js'), join(week, 'spline-lookup.js'));
  cpSync(join(DIST, 'spline-lookup'), join(week, 'spline-lookup'), { recursive: true });
  writeFileSync(join(week, 'figures.html'), page('spline-lookup.js'));
  // A course script that runs before the element is defined (its CSS still loading) and sets a property.
  writeFileSync(join(week, 'early.js'), `const el = document.querySelector('#a'); el.dataset.definedEarly = String(Boolean(customElements.get('spline-lookup'))); el.t = 4;\n`);
  writeFileSync(join(week, 'early.html'), page('spline-lookup.js', 'early.js'));
  // Key 1 holds its value over segment 1 (its own field, ~constant).
  writeFileSync(join(week, 'own-fields.html'), page('spline-lookup.js', '', 'keys="0:0,2:2~constant,5:-4" interpolation="linear" t="3"'));
  // A natural spline from the first render, with the toolbar: both come from the folder before it is drawn.
  const natural = 'keys="0:0,2:2,5:-4" interpolation="natural" t="3" controls="toolbar,steps"';
  writeFileSync(join(week, 'natural.html'), page('spline-lookup.js', '', natural));
  mkdirSync(join(site, 'no-folder'));
  cpSync(join(DIST, 'spline-lookup.js'), join(site, 'no-folder/spline-lookup.js'));
  writeFileSync(join(site, 'no-folder/figures.html'), page('spline-lookup.js'));
  writeFileSync(join(site, 'no-folder/natural.html'), page('spline-lookup.js', '', natural));
  mkdirSync(join(site, 'one-file'));
  cpSync(join(DIST, 'spline-lookup.single.js'), join(site, 'one-file/spline-lookup.single.js'));
  writeFileSync(join(site, 'one-file/figures.html'), page('spline-lookup.single.js'));
  ({ server, url: base } = await startStaticServer([site]));
});

afterAll(async () => {
  await closeBrowser();
  await new Promise((ok) => server.close(ok));
  rmSync(site, { recursive: true, force: true });
});

/** The page at `path`, with the path of every script and every other file it has requested so far, and its console warnings. */
async function course(path: string): Promise<Session & { scripts: string[]; fetched: string[]; warnings: string[] }> {
  const s = await openPage('');
  const scripts: string[] = [];
  const fetched: string[] = [];
  const warnings: string[] = [];
  s.page.on('request', (r) => {
    if (r.resourceType() === 'script') scripts.push(new URL(r.url()).pathname);
    else if (r.resourceType() === 'fetch') fetched.push(new URL(r.url()).pathname);
  });
  s.page.on('console', (m) => {
    if (m.type() === 'warning') warnings.push(m.text());
  });
  await s.page.goto(`${base}/${path}`);
  await ready(s.page, '#a');
  return { ...s, scripts, fetched, warnings };
}

/** The page at `path` (course()), given to `body`, and closed after it, whatever it found. */
async function onCourse(path: string, body: (s: Awaited<ReturnType<typeof course>>) => Promise<void>): Promise<void> {
  const s = await course(path);
  try {
    await body(s);
  } finally {
    await s.close();
  }
}

/**
 * Three rules of the element's CSS, as the figure computes them: the element's frame
 * (spline-lookup.css: 14 px, where the page's default is 16), a card that is not the current
 * step's (figure.css: a 6 px left border, where an unstyled <li> has none), and the visually hidden
 * "Step 1: " of a card's heading (figure.css: 1 px wide, where unstyled it is as wide as its text).
 */
const styled = (p: Page) =>
  p.evaluate(() => {
    const root = document.querySelector('#a')!.shadowRoot!;
    return {
      frame: getComputedStyle(root.querySelector('.sl-embed')!).fontSize,
      card: getComputedStyle(root.querySelector('.sl-card[data-step="2"]')!).borderLeftWidth,
      hidden: Math.round(root.querySelector('.sl-card-head .sl-visually-hidden')!.getBoundingClientRect().width),
    };
  });
const STYLED = { frame: '14px', card: '6px', hidden: 1 };
/** A chunk of the course folder's copy, by its name (its hash is the build's). */
const chunk = (name: string) => new RegExp(`^/course/week-3/spline-lookup/${name}-[\\w-]{8}\\.js$`);

const set = (p: Page, attributes: Record<string, string | null>) =>
  p.evaluate((attrs) => {
    const el = document.querySelector<SplineLookupElement>('#a')!;
    for (const [name, value] of Object.entries(attrs)) {
      if (value === null) el.removeAttribute(name);
      else el.setAttribute(name, value);
    }
  }, attributes);
const shadowText = (p: Page) => p.evaluate(() => document.querySelector('#a')!.shadowRoot!.textContent ?? '');
const statement = '[data-exercise-statement]';

/**
 * Each part the first render leaves out, asked for by an attribute, with the lecture's numbers:
 * cardinal tension 0.5 on the worked example (step 3's rule rows, the tension slider):
 * b1 = 2 + (1 − 0.5)(−4 − 0)/6 = 5/3, b2 = −4 − (1 − 0.5)(−4 − 2)/6 = −7/2, p(3) = 11/27; the
 * derivative view on segment 1 of the linear spline: (−4 − 2)/(5 − 2) = −2; the exercise.
 */
async function everyPart(p: Page): Promise<void> {
  await set(p, { interpolation: 'catmull-rom', tangents: 'cardinal', tension: '0.5' });
  await p.waitForFunction(() => document.querySelector('#a')!.shadowRoot!.querySelector('input[data-control="tension"]'));
  await ready(p, '#a');
  expect(num((await hooksOf(p, '#a')).p)).toBeCloseTo(11 / 27, 12);
  expect(await p.evaluate(() => document.querySelector('#a')!.shadowRoot!.querySelector<HTMLInputElement>('input[data-control="tension"]')!.value)).toBe('0.5');

  await set(p, { interpolation: 'linear', tangents: null, tension: null, views: 'derivative' });
  await p.waitForFunction(() => document.querySelector('#a')!.shadowRoot!.querySelector('[data-trace="dpdt"]'));
  await ready(p, '#a');
  expect(num((await hooksOf(p, '#a')).dpdt)).toBeCloseTo(-2, 12);

  await set(p, { views: null, mode: 'exercise' });
  await p.locator(`#a ${statement}`).waitFor();
  expect(await p.locator(`#a ${statement}`).textContent()).toBe('A linear spline through the keys ⟨0, 0⟩, ⟨2, 2⟩, ⟨5, −4⟩. Look up p at t = 3, step by step.');
}

describe('dist/spline-lookup.js with its folder, copied into a folder of a course site', () => {
  it('loads no chunk for the first render, then each part from the folder beside it when a state first needs it', async () => {
    await onCourse('course/week-3/figures.html', async (s) => {
      expect(num((await hooksOf(s.page, '#a')).p)).toBeCloseTo(0, 12);
      // The first render is the entry's and, for a figure that shows them (controls="…,toolbar,views"), the menus':
      // they and the cards of steps 2–4 are asked for beside its CSS (a figure on step 1 draws without the cards);
      // a task after it the hidden "?" list and the keys' handles come, with the edits they emit.
      expect(s.scripts).toEqual([
        '/course/week-3/spline-lookup.js',
        expect.stringMatching(chunk('late-cards')),
        expect.stringMatching(chunk('menus')),
        expect.stringMatching(chunk('keymap')),
        expect.stringMatching(chunk('interact')),
        expect.stringMatching(chunk('intent')),
      ]);
      // Its CSS is the one file beside it, fetched from the script's folder, not the page's.
      expect(s.fetched).toEqual([expect.stringMatching(/^\/course\/week-3\/spline-lookup\/spline-lookup-[\w-]{8}\.css$/)]);
      expect(await styled(s.page)).toEqual(STYLED);
      expect(s.warnings).toEqual([]);
      await everyPart(s.page);
      // key-intents comes with the tangent sliders: a key's own T, C, B, which only they set, and the reader of a key's own fields, which it checks.
      expect(s.scripts.slice(6).sort()).toEqual([
        expect.stringMatching(chunk('key-fields-reader')),
        expect.stringMatching(chunk('key-intents')),
        expect.stringMatching(chunk('late-rows')),
        expect.stringMatching(chunk('matrix')),
        expect.stringMatching(chunk('schemes')),
        expect.stringMatching(chunk('session')),
        expect.stringMatching(chunk('tangent-control')),
        expect.stringMatching(chunk('views')),
      ]);
      expect(s.problems).toEqual([]);
    });
  });
});

describe('dist/spline-lookup.js whose first state needs the schemes beyond the lecture’s', () => {
  // Natural on the worked example: M0 = M2 = 0 and M1 = −4 from 2·(2 + 3)·M1 = 6·(−6/3 − 2/2) = −18·… (notes), so p(3) = 1,
  // the value tests/view/schemes-loading checks in the demo.
  it('waits for them (and the toolbar) and draws the natural spline at once: p(3) = 1', async () => {
    await onCourse('course/week-3/natural.html', async (s) => {
      expect(num((await hooksOf(s.page, '#a')).p)).toBeCloseTo(1, 12);
      expect(await s.page.locator('#a select[data-control="interpolation"]').inputValue()).toBe('natural');
      expect(await s.page.evaluate(() => document.querySelector<SplineLookupElement>('#a')!.errors.length)).toBe(0);
      for (const name of ['menus', 'schemes']) expect(s.scripts, name).toContainEqual(expect.stringMatching(chunk(name)));
      expect(s.problems).toEqual([]);
    });
  });

  it('without the folder, shows the worked example and says the natural spline’s code could not be loaded', async () => {
    await onCourse('no-folder/natural.html', async (s) => {
      // p's mark on the plot comes with the cards of steps 2–4, in the folder too: the plot's description says it.
      expect(await s.page.locator('#a svg[data-plot="main"] desc').textContent()).toMatch(/^Linear spline through the keys \(0, 0\), \(2, 2\), \(5, −4\), clamp outside them\. The current point is t = 3, p = 0, in segment 1\./);
      expect(await alertsOf(s.page, '#a')).toMatch(/interpolation: the code for interpolation 'natural' could not be loaded \(.+\); showing the worked example, the next change tries again/);
      expect(s.problems.filter((m) => !/Failed to load resource: .*404/.test(m))).toEqual([]);
    });
  });
});

describe('dist/spline-lookup.js with keys that have fields of their own', () => {
  it('draws them once their reader and the schemes that check them are in: key 1 ~constant holds p = 2 over segment 1, so p(3) = 2', async () => {
    await onCourse('course/week-3/own-fields.html', async (s) => {
      const hooks = await hooksOf(s.page, '#a');
      expect([num(hooks.segment), num(hooks.p)]).toEqual([1, 2]);
      // The keys property reads them back as the attribute writes them.
      expect(await s.page.evaluate(() => document.querySelector<SplineLookupElement>('#a')!.keys)).toBe('0:0,2:2~constant,5:-4');
      expect(await s.page.evaluate(() => document.querySelector<SplineLookupElement>('#a')!.errors.length)).toBe(0);
      for (const name of ['key-fields-load', 'key-fields-reader', 'schemes']) expect(s.scripts, name).toContainEqual(expect.stringMatching(chunk(name)));
      // No toolbar or Views group asked for: their code never loads.
      expect(s.scripts.filter((f) => f.includes('/menus-'))).toEqual([]);
      expect(s.problems).toEqual([]);
    });
  });
});

describe('dist/spline-lookup.js, defined once its CSS is in', () => {
  it('takes a property a course script set before it was defined', async () => {
    await onCourse('course/week-3/early.html', async (s) => {
      // Linear on segment 1 at t = 4: u = (4 − 2)/3 = 2/3, p = 2 + (2/3)(−4 − 2) = −2.
      expect(await s.page.getAttribute('#a', 'data-defined-early')).toBe('false');
      expect(await s.page.getAttribute('#a', 't')).toBe('4');
      expect(num((await hooksOf(s.page, '#a')).p)).toBeCloseTo(-2, 12);
      expect(await s.page.evaluate(() => Object.hasOwn(document.querySelector('#a')!, 't'))).toBe(false);
      expect(s.problems).toEqual([]);
    });
  });
});

describe('dist/spline-lookup.js without its folder (not copied, or the network lost)', () => {
  it('draws the first render; a part that does not load says so in the figure, which keeps its state and numbers', async () => {
    await onCourse('no-folder/figures.html', async (s) => {
      // Step 1's card is in the entry: t = 3 lies in segment 1, [2, 5].
      const first = await hooksOf(s.page, '#a');
      expect([num(first.segment), num(first.t0), num(first.t1)]).toEqual([1, 2, 5]);
      // Without its CSS the figure is drawn unstyled, works, and the console says why.
      const unstyled = await styled(s.page);
      expect([unstyled.frame, unstyled.card]).toEqual(['16px', '0px']);
      expect(unstyled.hidden).toBeGreaterThan(20);
      expect(s.warnings).toEqual([expect.stringMatching(/^<spline-lookup>: its styles \(http:.+\/no-folder\/spline-lookup\/spline-lookup-[\w-]{8}\.css\) could not be loaded \(HTTP 404\); the figures work, unstyled$/)]);
      // The keys' drag handles are in the folder too: the figure says so, and draws no handle.
      await ready(s.page, '#a');
      expect(await alertsOf(s.page, '#a')).toMatch(/The keys’ drag and keyboard handles could not be loaded \(.+\); the next change tries again\./);
      expect(await s.page.locator('#a circle.sl-key-handle').count()).toBe(0);
      // So are the menus its controls ask for: it is drawn without them, and says so.
      expect(await alertsOf(s.page, '#a')).toMatch(/controls: the toolbar and the Views group could not be loaded \(.+\); showing the figure without them, the next change tries again/);
      expect(await s.page.locator('#a .sl-toolbar, #a .sl-views').count()).toBe(0);
      // The cards of steps 2–4 are in the folder too: each says so where its rows would be.
      for (const step of [2, 3, 4]) expect(await s.page.locator(`#a [data-step="${step}"] .sl-formula`).innerText()).toMatch(/This step's rows could not be loaded \(.+\); the next change tries again\./);
      // The lookup is the entry's: on step 4, p = (2/3)·2 + (1/3)·(−4) = 0, as the plot's description says. The
      // plot's marks of steps 2–4 come with their cards: the plot is drawn without them, and is not busy.
      const lookupP = async () => Number((await s.page.locator('#a svg[data-plot="main"] desc').textContent())?.match(/, p = (−?[\d.]+),/)?.[1]?.replace('−', '-'));
      await set(s.page, { step: '4' });
      await ready(s.page, '#a');
      expect(await lookupP()).toBe(0);
      expect(await s.page.locator('#a svg[data-plot="main"] .sl-interval').count()).toBe(1);
      expect(await s.page.locator('#a .sl-result-label').count()).toBe(0);
      // Cardinal's math is in the folder: the change says it could not be applied and the figure keeps linear's p = 0.
      await set(s.page, { interpolation: 'catmull-rom', tangents: 'cardinal', tension: '0.5' });
      await s.page.waitForFunction(() => /The choice could not be applied: its code could not be loaded/.test(document.querySelector('#a')!.shadowRoot!.textContent ?? ''));
      await ready(s.page, '#a');
      expect(await lookupP()).toBe(0);
      // Catmull-Rom with the lecture's tangents is in the entry: it applies: b = 2, 4/3, −3, −4 at u = 1/3 give p = (8·2 + 12·(4/3) + 6·(−3) + 1·(−4))/27 = 10/27.
      await set(s.page, { tangents: null, tension: null });
      await expect.poll(lookupP).toBeCloseTo(10 / 27, 4);

      // A key's own fields are read and checked by code in the folder: the figure says so and keeps its keys.
      await set(s.page, { keys: '0:0,2:2~constant,5:-4' });
      await s.page.waitForFunction(() => /keys: a key's own fields need code that could not be loaded \(.+\); showing the last keys, the next change tries again/.test(document.querySelector('#a')!.shadowRoot!.textContent ?? ''));
      await ready(s.page, '#a');
      expect(await lookupP()).toBeCloseTo(10 / 27, 4);
      await set(s.page, { keys: '0:0,2:2,5:-4' });
      await s.page.waitForFunction(() => !/a key's own fields need code/.test(document.querySelector('#a')!.shadowRoot!.textContent ?? ''));

      const error = s.page.evaluate(
        () => new Promise<string[]>((ok) => document.querySelector<SplineLookupElement>('#a')!.addEventListener('spline-error', (e) => ok(e.detail.errors.map((x) => x.message)), { once: true })),
      );
      await set(s.page, { interpolation: 'linear', tangents: null, tension: null, mode: 'exercise' });
      expect(await error).toEqual([expect.stringMatching(/^mode: the exercise could not be loaded \(.+\); showing the figure, the next change tries again$/)]);
      expect(await alertsOf(s.page, '#a')).toContain('mode: the exercise could not be loaded');
      // The figure shows the state it was given, explored: the worked example at t = 3.
      await ready(s.page, '#a');
      expect(num((await hooksOf(s.page, '#a')).segment)).toBe(1);
      expect(await lookupP()).toBe(0);
      expect(await s.page.evaluate(() => {
        const el = document.querySelector<SplineLookupElement>('#a')!;
        return { mode: el.mode, keys: el.keys, interpolation: el.interpolation, t: el.t };
      })).toEqual({ mode: 'exercise', keys: '0:0,2:2,5:-4', interpolation: 'linear', t: 3 });
      expect(await s.page.locator(`#a ${statement}`).count()).toBe(0);
      expect(await shadowText(s.page)).not.toMatch(/NaN|undefined/);
      // The edits are in the folder too: Previous says its change could not be applied, and the figure stays on step 4.
      await s.page.locator('#a button[aria-label="Previous step"]').click();
      await s.page.waitForFunction(() => /The choice could not be applied: its code could not be loaded/.test(document.querySelector('#a')!.shadowRoot!.textContent ?? ''));
      await ready(s.page, '#a');
      expect(await s.page.evaluate(() => document.querySelector<SplineLookupElement>('#a')!.step)).toBe(4);
      expect(await lookupP()).toBe(0);
      // What went wrong is the missing files, said by the browser, and nothing else: no uncaught error.
      expect(s.problems.filter((m) => !/Failed to load resource: .*404/.test(m))).toEqual([]);
      expect(s.scripts.filter((f) => f.startsWith('/no-folder/spline-lookup/')).length).toBeGreaterThanOrEqual(3);

      // The folder copied in (the network back): the next change loads the exercise.
      cpSync(join(DIST, 'spline-lookup'), join(site, 'no-folder/spline-lookup'), { recursive: true });
      await set(s.page, { t: '4' });
      await s.page.locator(`#a ${statement}`).waitFor();
      expect(await s.page.locator(`#a ${statement}`).textContent()).toBe('A linear spline through the keys ⟨0, 0⟩, ⟨2, 2⟩, ⟨5, −4⟩. Look up p at t = 4, step by step.');
      expect(await alertsOf(s.page, '#a')).toBe('');
      // Exploring again, the figure has the menus it was drawn without.
      await set(s.page, { mode: null });
      await s.page.locator('#a .sl-toolbar').waitFor();
      await ready(s.page, '#a');
      expect(await s.page.locator('#a .sl-views').count()).toBe(1);
      expect(await alertsOf(s.page, '#a')).toBe('');
    });
  });
});

describe('dist/spline-lookup.single.js alone in a folder', () => {
  it('needs no other file: every part is inside it', async () => {
    await onCourse('one-file/figures.html', async (s) => {
      expect(num((await hooksOf(s.page, '#a')).p)).toBeCloseTo(0, 12);
      // Its CSS is inside it too.
      expect(await styled(s.page)).toEqual(STYLED);
      await everyPart(s.page);
      expect(s.scripts).toEqual(['/one-file/spline-lookup.single.js']);
      expect(s.fetched).toEqual([]);
      expect(s.problems).toEqual([]);
    });
  });
});
