import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { MAX_INPUT_LENGTH, MAX_KEYS } from '../../src/model/parse';
import { WORKED_PARAMS } from '../support/lecture';
import { closeBrowser, currentUrl, look, openPage, readableTicks, ready, type Session } from '../support/page';

afterAll(closeBrowser);

/**
 * Issue 7, "Bad input": one parser serves the URL (demo), the element's attributes and the key
 * table. For each bad input the message names the parameter or key and what was expected, and
 * the figure keeps drawing the last good spline.
 */
interface Case {
  name: string;
  /** Parameters to set; null removes the attribute (and leaves it out of the URL). */
  params: Record<string, string | null>;
  /** The parameter the message must name; undefined: the input is accepted. */
  param?: string;
  message?: RegExp;
  /** Where the URL's fallback differs from the worked example: the parameters whose curve must be shown. */
  same?: Record<string, string | null>;
}

const CASES: Case[] = [
  { name: '"2:" (value missing)', params: { keys: '0:0,2:,5:-4' }, param: 'keys', message: /key 1 \("2:"\): the value after ":" is missing/ },
  { name: '":3" (time missing)', params: { keys: ':3,5:1' }, param: 'keys', message: /key 0 \(":3"\): the time before ":" is missing/ },
  { name: '"1e" (no exponent)', params: { keys: '0:0,1e:2' }, param: 'keys', message: /key 1 \("1e:2"\): time "1e" is not a number \(the exponent after "e" is missing\)/ },
  { name: '"0x10" (hex)', params: { keys: '0:0x10,1:1' }, param: 'keys', message: /key 0 .*"0x10" is not a number \(only decimal notation/ },
  { name: '"1,2,3" where pairs are expected', params: { keys: '1,2,3' }, param: 'keys', message: /key 0 \("1"\): expected time:value like 2:-4/ },
  { name: 'two commas in a row', params: { keys: '0:0,,2:2' }, param: 'keys', message: /key 1 is empty \(two commas in a row\?\)/ },
  { name: 'a comma at the start', params: { keys: ',0:0,2:2' }, param: 'keys', message: /key 0 is empty \(a comma at the start\?\)/ },
  { name: 'a comma at the end', params: { keys: '0:0,2:2,' }, param: 'keys', message: /key 2 is empty \(a comma at the end\?\)/ },
  { name: 'a decimal comma inside a pair', params: { keys: '0:0,2:2,5:-4,5' }, param: 'keys', message: /key 3 \("5"\): expected time:value/ },
  { name: 'two colons in a pair', params: { keys: '0:0,1:2:3' }, param: 'keys', message: /key 1 \("1:2:3"\): expected one ":"/ },
  { name: 'NaN', params: { keys: '0:NaN,1:1' }, param: 'keys', message: /key 0 .*value "NaN" is not a number \(only finite numbers are allowed\)/ },
  { name: 'Infinity', params: { keys: 'Infinity:1,2:2' }, param: 'keys', message: /key 0 .*time "Infinity" is not a number \(only finite numbers/ },
  { name: 'a value beyond double range', params: { keys: '0:0,1:1e400' }, param: 'keys', message: /key 1 .*"1e400" is too large/ },
  { name: 'empty keys', params: { keys: '' }, param: 'keys', message: /keys: no keys given/ },
  { name: 'unsorted times', params: { keys: '0:0,4:1,1:2' }, param: 'keys', message: /keys: key 2: time 1 is not after key 1 \(time 4\)/ },
  { name: 'duplicate times', params: { keys: '0:0,2:1,2:3' }, param: 'keys', message: /keys: key 2: time 2 repeats key 1/ },
  { name: 'a key time beyond ±1e15', params: { keys: '0:0,1e16:1' }, param: 'keys', message: /key 1: time 10000000000000000 is beyond the limit ±1000000000000000/ },
  { name: 'empty values', params: { keys: null, values: ' ' }, param: 'values', message: /values: no values given/ },
  { name: 'a bad value', params: { keys: null, values: '1,x,3' }, param: 'values', message: /values: value 1: "x" is not a number \(expected a decimal/ },
  // In a URL there is no earlier state: the values are kept with the default t0 = 0, dt = 1.
  // An element keeps its last good keys instead (readState).
  { name: 'dt = 0', params: { keys: null, values: '1,2,3', dt: '0' }, param: 'dt', message: /dt: 0 must be greater than 0/, same: { keys: null, values: '1,2,3' } },
  { name: 'dt < 0', params: { keys: null, values: '1,2,3', dt: '-1' }, param: 'dt', message: /dt: -1 must be greater than 0/, same: { keys: null, values: '1,2,3' } },
  { name: 't0 = NaN', params: { keys: null, values: '1,2,3', t0: 'NaN' }, param: 't0', message: /t0: "NaN" is not a number/, same: { keys: null, values: '1,2,3' } },
  { name: 'unknown interpolation', params: { interpolation: 'cubic' }, param: 'interpolation', message: /interpolation: "cubic" is not one of linear, catmull-rom/ },
  { name: 'unknown extrapolation', params: { extrapolation: 'mirror' }, param: 'extrapolation', message: /extrapolation: "mirror" is not one of clamp, extrapolate/ },
  { name: 'unknown tangents', params: { tangents: 'smooth' }, param: 'tangents', message: /tangents: "smooth" is not one of uniform, time-scaled/ },
  { name: 'step 5', params: { step: '5' }, param: 'step', message: /step: 5 is out of range \(expected 1, 2, 3 or 4\)/ },
  { name: 'step "two"', params: { step: 'two' }, param: 'step', message: /step: .*expected 1, 2, 3 or 4/ },
  { name: 'step 1.5', params: { step: '1.5' }, param: 'step', message: /step: 1.5 is not a whole number/ },
  { name: 't far after the keys', params: { t: '1e9' }, param: 't', message: /t: 1000000000 is too far after the last key \(allowed up to 505/ },
  { name: 't far before the keys', params: { t: '-501' }, param: 't', message: /t: -501 is too far before the first key \(allowed from -500/ },
  { name: 't beyond 1e15', params: { t: '1e16' }, param: 't', message: /t: 10000000000000000 is too large \(\|t\| must be at most 1000000000000000\)/ },
  { name: 't = NaN', params: { t: 'NaN' }, param: 't', message: /t: "NaN" is not a number \(only finite numbers/ },
  { name: 't = Infinity', params: { t: 'Infinity' }, param: 't', message: /t: "Infinity" is not a number \(only finite numbers/ },
  { name: 'unknown view', params: { views: 'zoom' }, param: 'views', message: /views: unknown view "zoom"/ },
  // Accepted: stray spaces and the Unicode minus of typeset notes.
  { name: 'stray spaces (accepted)', params: { keys: ' 0 : 0 ,  2:2 , 5 : -4 ', t: ' 3 ' } },
  { name: 'Unicode minus −4 (accepted)', params: { keys: '0:0,2:2,5:\u22124' } },
];

/** The worked example the cases start from: its curve must stay drawn. */
const GOOD: Record<string, string> = WORKED_PARAMS;

function query(params: Record<string, string | null>): string {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries({ ...GOOD, ...params })) if (v !== null) q.set(k, v);
  return q.toString();
}

describe('bad input in the demo URL', () => {
  let s: Session;
  let good: Awaited<ReturnType<typeof look>>;
  beforeAll(async () => {
    s = await openPage(`index.html?${query({})}`);
    await ready(s.page);
    good = await look(s.page);
  });
  afterAll(() => s.close());

  for (const c of CASES) {
    it(`${c.name}: ${c.param ? `the message names ${c.param}` : 'no message'}, the worked example's curve stays drawn`, async () => {
      await s.page.goto(s.page.url().split('?')[0]! + '?' + query(c.params));
      await ready(s.page);
      const now = await look(s.page);
      if (c.param) {
        expect(now.alert).toContain(`${c.param}:`);
        expect(now.alert).toMatch(c.message!);
      } else expect(now.alert).toBe('');
      // A bad parameter falls back to the last good (here: the default) value, so the curve is unchanged.
      let expected = good.d;
      if (c.same) {
        await s.page.goto(s.page.url().split('?')[0]! + '?' + query(c.same));
        await ready(s.page);
        expected = (await look(s.page)).d;
        expect(expected).not.toBe(good.d);
      }
      expect(now.d).toBe(expected);
      expect(now.nonFinite).toEqual([]);
      expect(readableTicks(now.yTicks)).toBe(true);
      expect(s.problems).toEqual([]);
    });
  }

  it('one key is accepted and drawn as a constant (the math supports it); no NaN on screen', async () => {
    await s.page.goto(s.page.url().split('?')[0]! + '?keys=2:1.5&t=3');
    await ready(s.page);
    const now = await look(s.page);
    expect(now.alert).toBe('');
    expect(now.trace.p).toBe('1.5');
    expect(now.nonFinite).toEqual([]);
    expect(readableTicks(now.yTicks)).toBe(true);
    expect(s.problems).toEqual([]);
  });

  it('values 1e300 and 1e-300: no NaN or Infinity anywhere on screen, readable axes', async () => {
    for (const q of ['keys=0:1e300,1:-1e300,2:1e-300&t=0.5&step=4', 'keys=0:1e-300,1:2e-300,3:-1e-300&interpolation=catmull-rom&step=3&t=2',
      'values=1e300,-1e300,1e300&interpolation=catmull-rom&extrapolation=extrapolate&t=-1&step=4', 'keys=0:0,1e-300:1,1:0&t=5e-301']) {
      await s.page.goto(s.page.url().split('?')[0]! + '?' + q);
      await ready(s.page);
      const now = await look(s.page);
      expect(now.alert, q).toBe('');
      expect(now.nonFinite, q).toEqual([]);
      expect(readableTicks(now.yTicks), `${q}: ${now.yTicks.join(' ')}`).toBe(true);
      expect(readableTicks(now.xTicks), `${q}: ${now.xTicks.join(' ')}`).toBe(true);
      expect(Number.isFinite(Number(now.trace.p)), q).toBe(true);
    }
    expect(s.problems).toEqual([]);
  });

  it(`${MAX_KEYS + 1} keys in the URL are refused with a message naming the limit ${MAX_KEYS}`, async () => {
    const keys = Array.from({ length: MAX_KEYS + 1 }, (_, i) => `${i}:${i % 5}`).join(',');
    const started = Date.now();
    await s.page.goto(s.page.url().split('?')[0]! + `?keys=${keys}`);
    await ready(s.page);
    const now = await look(s.page);
    expect(now.alert).toBe(`keys: more than ${MAX_KEYS} keys (the limit is ${MAX_KEYS})`);
    expect(now.d).toBe(good.d);
    expect(Date.now() - started).toBeLessThan(10_000);
    expect(s.problems).toEqual([]);
  });

  it('a 250 kB URL (just over the input limit) is refused quickly, the figure drawn within a few seconds', async () => {
    let keys = '';
    for (let i = 0; keys.length < 250_000; i++) keys += `${i}:${i % 7},`;
    keys += '0:0';
    await s.page.goto(s.page.url().split('?')[0]! + `?keys=${keys}`);
    await ready(s.page);
    const load = await s.page.evaluate(() => (performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming).loadEventEnd);
    const now = await look(s.page);
    expect(now.alert).toBe(`keys: the text is ${keys.length} characters long (the limit is ${MAX_INPUT_LENGTH})`);
    expect(now.d).toBe(good.d);
    expect(load).toBeLessThan(5000);
  });

  it('the longest URL Chromium takes (~2 MB, ~150,000 keys) is refused by the length limit, and the tab stays responsive', async () => {
    // Chromium refuses URLs over 2 MB (10^6 keys is ~13 MB), so this is as many keys as a URL can carry.
    let keys = '';
    for (let i = 0; keys.length < 1_900_000; i++) keys += `${i}:${i % 7},`;
    keys += '0:0';
    const started = Date.now();
    await s.page.goto(s.page.url().split('?')[0]! + `?keys=${keys}`, { timeout: 120_000 });
    await ready(s.page, undefined, { timeout: 60_000 });
    const loaded = Date.now() - started;
    // Not timed: with a 2 MB address Chromium itself takes seconds before any script of ours runs
    // (the page's own files are requested ~8 s in on a busy 2-core machine). The 250 kB case below is timed.
    const now = await look(s.page);
    expect(now.alert).toBe(`keys: the text is ${keys.length} characters long (the limit is ${MAX_INPUT_LENGTH})`);
    expect(now.d).toBe(good.d);
    // The tab is not frozen: a click is handled within a second, and a timer fires on time.
    const r = await s.page.evaluate(async () => {
      const start = performance.now();
      document.querySelector<HTMLButtonElement>('button[aria-label="Next step"]')!.click();
      const step = document.querySelector('[aria-current="step"]')!.getAttribute('data-step');
      const click = performance.now() - start;
      const t = performance.now();
      await new Promise((ok) => setTimeout(ok, 0));
      return { step, click, timer: performance.now() - t };
    });
    expect(r.step).toBe('2');
    expect(r.click).toBeLessThan(1000);
    expect(r.timer).toBeLessThan(1000);
    // Round trips through the devtools protocol carry the 2 MB address, so they are not timed here.
    const t0 = Date.now();
    await s.page.evaluate(() => 1);
    expect(Date.now() - t0).toBeLessThan(5000);
    // Most of the load is Chromium and the devtools protocol moving the 2 MB address around.
    expect(loaded).toBeLessThan(170_000);
    expect(s.problems).toEqual([]);
  }, 240_000);
});

/** Set attributes on a fresh editable element showing the worked example; report what it shows before and after. */
async function attributeCase(page: Page, params: Record<string, string | null>) {
  await page.evaluate((good) => {
    document.querySelector('#probe')?.remove();
    const el = document.createElement('spline-lookup');
    el.id = 'probe';
    for (const [k, v] of Object.entries(good)) el.setAttribute(k, v);
    el.setAttribute('controls', 'toolbar,steps,table');
    el.setAttribute('editable', '');
    document.body.append(el);
  }, GOOD);
  await ready(page, '#probe');
  const before = await page.evaluate(async (params) => {
    const el = document.querySelector('#probe')!;
    const d = el.shadowRoot!.querySelector('path.sl-curve')?.getAttribute('d');
    for (const [k, v] of Object.entries(params)) {
      if (v === null) el.removeAttribute(k);
      else el.setAttribute(k, v);
    }
    // The element takes the changes at the end of this task (a microtask).
    await new Promise((r) => setTimeout(r, 0));
    return d;
  }, params);
  await ready(page, '#probe');
  const after = await look(page, '#probe');
  const errors = await page.evaluate(() => (document.querySelector('#probe') as unknown as { errors: { param: string }[] }).errors.map((e) => e.param));
  return { before, after, errors };
}

describe('bad input in <spline-lookup> attributes', () => {
  let s: Session;
  beforeAll(async () => {
    s = await openPage('fixtures/host.html');
    await ready(s.page, '#a');
  });
  afterAll(() => s.close());

  it('every case: the message names the attribute and what was expected; the last good curve stays drawn', async () => {
    for (const c of CASES) {
      const { before, after, errors } = await attributeCase(s.page, c.params);
      expect(before, c.name).toMatch(/^M/);
      if (c.param) {
        expect(after.alert, c.name).toContain(`${c.param}:`);
        expect(after.alert, c.name).toMatch(c.message!);
        expect(errors, c.name).toContain(c.param);
      } else {
        expect(after.alert, c.name).toBe('');
      }
      expect(after.d, c.name).toBe(before);
      expect(after.nonFinite, c.name).toEqual([]);
    }
    expect(s.problems).toEqual([]);
  });

  it('a bad attribute after a good change keeps the changed curve, not the default one', async () => {
    const r = await s.page.evaluate(async () => {
      const el = document.querySelector('#probe')!;
      const next = (event: string) => new Promise((r) => el.addEventListener(event, r, { once: true }));
      const changed = next('spline-change');
      el.setAttribute('keys', '0:1,1:3,2:-2');
      await changed;
      const good = el.shadowRoot!.querySelector('path.sl-curve')!.getAttribute('d');
      const rejected = next('spline-error');
      el.setAttribute('keys', '0:1,1:3,2:');
      await rejected;
      return { good, bad: el.shadowRoot!.querySelector('path.sl-curve')!.getAttribute('d'), keys: (el as unknown as { keys: string }).keys };
    });
    expect(r.bad).toBe(r.good);
    expect(r.keys).toBe('0:1,1:3,2:-2');
  });

  it('values 1e300 and 1e-300: no NaN or Infinity on screen, readable axes', async () => {
    for (const keys of ['0:1e300,1:-1e300,2:1e-300', '0:1e-300,1:2e-300,3:-1e-300']) {
      for (const interpolation of ['linear', 'catmull-rom']) {
        const { after } = await attributeCase(s.page, { keys, interpolation, t: '0.5', step: '4' });
        expect(after.alert).toBe('');
        expect(after.nonFinite).toEqual([]);
        expect(readableTicks(after.yTicks), after.yTicks.join(' ')).toBe(true);
      }
    }
  });

  it(`10^6 keys in an attribute: refused with the limit in the message, quickly, and the page stays responsive`, async () => {
    await attributeCase(s.page, {});
    const r = await s.page.evaluate(async () => {
      const parts: string[] = [];
      for (let i = 0; i < 1e6; i++) parts.push(`${i}:${i % 7}`);
      const keys = parts.join(',');
      const el = document.querySelector('#probe')!;
      const before = el.shadowRoot!.querySelector('path.sl-curve')!.getAttribute('d');
      const start = performance.now();
      el.setAttribute('keys', keys);
      const errors = (el as unknown as { errors: { message: string }[] }).errors.map((e) => e.message);
      const elapsed = performance.now() - start;
      return { length: keys.length, errors, elapsed, same: el.shadowRoot!.querySelector('path.sl-curve')!.getAttribute('d') === before };
    });
    expect(r.errors).toEqual([`keys: the text is ${r.length} characters long (the limit is ${MAX_INPUT_LENGTH})`]);
    expect(r.same).toBe(true);
    expect(r.elapsed).toBeLessThan(1000);
    expect((await look(s.page, '#probe')).alert).toContain(`the limit is ${MAX_INPUT_LENGTH}`);
    // A click and an evaluate round trip complete within a second.
    const t0 = Date.now();
    const step = await s.page.evaluate(() => {
      const root = document.querySelector('#probe')!.shadowRoot!;
      root.querySelector<HTMLButtonElement>('button[aria-label="Next step"]')!.click();
      return root.querySelector('[aria-current="step"]')!.getAttribute('data-step');
    });
    expect(Date.now() - t0).toBeLessThan(1000);
    expect(step).toBe('2');
  });

  it(`${MAX_KEYS + 1} keys within the length limit: refused, naming the key limit`, async () => {
    const keys = Array.from({ length: MAX_KEYS + 1 }, (_, i) => `${i}:0`).join(',');
    const { after, before } = await attributeCase(s.page, { keys });
    expect(after.alert).toBe(`keys: more than ${MAX_KEYS} keys (the limit is ${MAX_KEYS})`);
    expect(after.d).toBe(before);
  });

  it('a 1 MB string in every attribute: each refused or reported, quickly, and the figure keeps working', async () => {
    await attributeCase(s.page, {});
    // The megabyte is made in the page: sending it over the devtools protocol would be what is timed.
    const run = (names: string[]) =>
      s.page.evaluate((names) => {
        const mb = 'x'.repeat(1 << 20);
        const el = document.querySelector('#probe')!;
        const before = el.shadowRoot!.querySelector('path.sl-curve')!.getAttribute('d');
        const start = performance.now();
        for (const n of names) el.setAttribute(n, mb);
        const errors = (el as unknown as { errors: { param: string }[] }).errors.map((e) => e.param);
        return { before, errors, elapsed: performance.now() - start };
      }, names);
    const layout = await run(['controls', 'height']);
    expect(layout.errors).toEqual(['controls', 'height']);
    expect(layout.elapsed).toBeLessThan(1000);
    expect((await look(s.page, '#probe')).alert.length).toBeLessThan(1000);
    await attributeCase(s.page, {});
    const names = ['keys', 'interpolation', 'extrapolation', 'tangents', 't', 'step', 'views'];
    const r = await run(names);
    expect(r.errors).toEqual(names);
    expect(r.elapsed).toBeLessThan(1000);
    await s.page.evaluate(() => new Promise((ok) => requestAnimationFrame(ok)));
    const after = await look(s.page, '#probe');
    expect(after.alert).toContain(`keys: the text is ${1 << 20} characters long (the limit is ${MAX_INPUT_LENGTH})`);
    // Messages quote a short piece of the input, never the whole megabyte.
    expect(after.alert.length).toBeLessThan(3000);
    expect(after.d).toBe(r.before);
    expect(s.problems).toEqual([]);
  });
});

describe('bad input in the key table', () => {
  let s: Session;
  beforeAll(async () => {
    s = await openPage('index.html');
    await ready(s.page);
  });
  afterAll(() => s.close());

  const cell = (key: number, field: 't' | 'p') => `input[data-key="${key}"][data-field="${field}"]`;
  const TABLE: [string, 't' | 'p', string, RegExp][] = [
    ['2:', 't', '2:', /key 1: time "2:" is not a number \(expected a decimal like 2.5 or -4\)/],
    [':3', 'p', ':3', /key 1: value ":3" is not a number/],
    ['1e', 't', '1e', /key 1: time "1e" is not a number \(the exponent after "e" is missing\)/],
    ['0x10', 'p', '0x10', /key 1: value "0x10" is not a number \(only decimal notation/],
    ['1,2,3', 't', '1,2,3', /key 1: time "1,2,3" is not a number/],
    ['a decimal comma 2,5', 'p', '2,5', /key 1: value "2,5" is not a number/],
    ['NaN', 'p', 'NaN', /key 1: value "NaN" is not a number \(only finite numbers are allowed\)/],
    ['Infinity', 't', 'Infinity', /key 1: time "Infinity" is not a number \(only finite numbers are allowed\)/],
    ['an empty cell', 'p', '', /key 1: value a number is missing/],
    ['a time after the next key (unsorted)', 't', '6', /key 2: time 5 is not after key 1 \(time 6\)/],
    ['a time equal to key 0 (duplicate)', 't', '0', /key 1: time 0 repeats key 0/],
    ['a time beyond ±1e15', 't', '1e16', /key 1: time 10000000000000000 is beyond the limit/],
    ['1e400', 'p', '1e400', /key 1: value "1e400" is too large/],
    ['script-like text', 'p', '<img src=x onerror="window.__xss=1">', /key 1: value "<img src=x onerror=.*" is not a number/],
  ];

  for (const [name, field, text, message] of TABLE) {
    it(`${name}: the text stays in the field, marked aria-invalid, with a message naming the key; the curve stays`, async () => {
      const { page } = s;
      const before = await look(page);
      await page.fill(cell(1, field), text);
      expect(await page.inputValue(cell(1, field))).toBe(text);
      expect(await page.getAttribute(cell(1, field), 'aria-invalid')).toBe('true');
      const now = await look(page);
      expect(now.alert).toMatch(message);
      expect(await page.locator(`td:has(${cell(1, field)}) .sl-cell-error`).textContent()).toMatch(message);
      expect(now.d).toBe(before.d);
      expect(now.trace).toEqual(before.trace);
      // Another, valid edit elsewhere redraws the figure but never overwrites the bad text.
      await page.fill(cell(0, 'p'), '0.5');
      expect(await page.inputValue(cell(1, field))).toBe(text);
      expect(await page.getAttribute(cell(1, field), 'aria-invalid')).toBe('true');
      await page.fill(cell(0, 'p'), '0');
      // Fixing it applies it and clears the mark.
      const fixed = field === 't' ? '2.5' : '\u22121';
      await page.fill(cell(1, field), fixed);
      expect(await page.getAttribute(cell(1, field), 'aria-invalid')).toBe('false');
      const after = await look(page);
      expect(after.alert).toBe('');
      expect(after.d).not.toBe(before.d);
      expect(await page.evaluate(() => location.href)).toContain(field === 't' ? 'keys=0:0,2.5:2,5:-4' : 'keys=0:0,2:-1,5:-4');
      // Back to the worked example for the next case.
      await page.fill(cell(1, field), '2');
      expect((await look(page)).d).toBe(before.d);
      expect(await page.evaluate(() => (window as unknown as { __xss?: number }).__xss)).toBeUndefined();
      expect(s.problems).toEqual([]);
    });
  }

  it('stray spaces and the Unicode minus are accepted', async () => {
    await s.page.fill(cell(2, 'p'), '  \u22122  ');
    expect(await s.page.getAttribute(cell(2, 'p'), 'aria-invalid')).toBe('false');
    expect(new URL(await currentUrl(s.page)).search).toContain('keys=0:0,2:2,5:-2');
    await s.page.fill(cell(2, 'p'), '-4');
    expect(new URL(await currentUrl(s.page)).search).toContain('keys=0:0,2:2,5:-4');
  });

  it('1e300 and 1e-300 typed in: no NaN or Infinity on screen, readable axes', async () => {
    await s.page.fill(cell(0, 'p'), '1e300');
    await s.page.fill(cell(1, 'p'), '-1e300');
    await s.page.fill(cell(2, 'p'), '1e-300');
    let now = await look(s.page);
    expect(now.alert).toBe('');
    expect(now.nonFinite).toEqual([]);
    expect(readableTicks(now.yTicks), now.yTicks.join(' ')).toBe(true);
    await s.page.selectOption('select[data-control="interpolation"]', 'catmull-rom');
    await s.page.fill(cell(0, 'p'), '1e-300');
    await s.page.fill(cell(1, 'p'), '2e-300');
    now = await look(s.page);
    expect(now.nonFinite).toEqual([]);
    expect(readableTicks(now.yTicks), now.yTicks.join(' ')).toBe(true);
    expect(s.problems).toEqual([]);
  });

  it('the t field: bad text stays and is marked; the trace keeps the last good t', async () => {
    await s.page.goto(s.page.url().split('?')[0]!);
    await ready(s.page);
    const before = await look(s.page);
    const t = 'input[data-control="t"]';
    for (const text of ['1e', '0x10', 'NaN', '3,5']) {
      await s.page.fill(t, text);
      expect(await s.page.inputValue(t)).toBe(text);
      expect(await s.page.getAttribute(t, 'aria-invalid')).toBe('true');
      expect((await look(s.page)).trace).toEqual(before.trace);
    }
    await s.page.fill(t, '\u22121');
    expect(await s.page.getAttribute(t, 'aria-invalid')).toBe('false');
    expect((await look(s.page)).trace.segment).toBe('0');
  });

  it('the t field: a number too far from the keys stays as typed with a message, not clamped', async () => {
    await s.page.goto(s.page.url().split('?')[0]!);
    await ready(s.page);
    const before = await look(s.page);
    const t = 'input[data-control="t"]';
    // Keys 0..5 span 5, so t may go 100 spans beyond them: up to 505.
    await s.page.fill(t, '1e9');
    expect(await s.page.getAttribute(t, 'aria-invalid')).toBe('true');
    expect(await s.page.locator('.sl-time .sl-cell-error').textContent()).toBe(
      't: 1000000000 is too far after the last key (allowed up to 505, 100 key spans after it)',
    );
    // Leaving the field, and a re-render from a step change, keep the text.
    await s.page.click('[data-step="3"]');
    expect(await s.page.inputValue(t)).toBe('1e9');
    expect((await look(s.page)).trace).toEqual(before.trace);
    await s.page.fill(t, '4');
    expect(await s.page.getAttribute(t, 'aria-invalid')).toBe('false');
    expect(await s.page.locator('.sl-time .sl-cell-error').textContent()).toBe('');
    // Keys <2,2>, <5,−4> at t = 4: u = 2/3, p = 2·(1/3) − 4·(2/3) = −2.
    expect((await look(s.page)).trace.p).toBe('-2');
  });
});

describe('the key table keeps bad text while keys come and go', () => {
  let s: Session;
  beforeAll(async () => {
    s = await openPage('index.html?keys=0:0,1:1,2:4,3:9&interpolation=linear&t=0.5');
    await ready(s.page);
  });
  afterAll(() => s.close());

  const cell = (key: number, field: 't' | 'p') => `input[data-key="${key}"][data-field="${field}"]`;

  it('a draft below an added key moves down a row, and back up when a key above it is removed', async () => {
    const { page } = s;
    await page.fill(cell(3, 'p'), '9x');
    expect(await page.getAttribute(cell(3, 'p'), 'aria-invalid')).toBe('true');
    // t = 0.5 lies in segment 0, so the new key goes at its midpoint, t = 0.5: row 1.
    await page.click('.sl-table button:has-text("Add key")');
    expect(await page.inputValue(cell(1, 't'))).toBe('0.5');
    expect(await page.inputValue(cell(4, 'p'))).toBe('9x');
    expect(await page.getAttribute(cell(4, 'p'), 'aria-invalid')).toBe('true');
    expect(await page.locator(`td:has(${cell(4, 'p')}) .sl-cell-error`).textContent()).toMatch(/^key 4: value "9x" is not a number/);
    // Removing key 0 moves every row up by one.
    await page.click('button[aria-label="Remove key 0"]');
    expect(await page.inputValue(cell(3, 'p'))).toBe('9x');
    expect(await page.getAttribute(cell(3, 'p'), 'aria-invalid')).toBe('true');
    // Fixing it applies it: keys now 0.5:0.5, 1:1, 2:4, 3:8.
    await page.fill(cell(3, 'p'), '8');
    expect(await page.getAttribute(cell(3, 'p'), 'aria-invalid')).toBe('false');
    expect(new URL(await currentUrl(page)).searchParams.get('keys')).toBe('0.5:0.5,1:1,2:4,3:8');
    expect(s.problems).toEqual([]);
  });

  it('a draft on a removed key goes with it', async () => {
    const { page } = s;
    await page.fill(cell(2, 't'), 'oops');
    await page.click('button[aria-label="Remove key 2"]');
    expect(await page.locator('input[aria-invalid="true"]').count()).toBe(0);
    expect(new URL(await currentUrl(page)).searchParams.get('keys')).toBe('0.5:0.5,1:1,3:8');
  });
});
