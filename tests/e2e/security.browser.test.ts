import type { Browser, BrowserContext, Frame, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { PARAMS, serializeState } from '../../src/model/parse';
import { DEFAULT_STATE } from '../../src/model/state';
import { WORKED_QUERY } from '../support/lecture';
import { closeBrowser, hookValue, openPage, ready, url } from '../support/page';
import { STRICT_CSP } from '../support/server';

afterAll(closeBrowser);

/**
 * Issue 7, "Security". Each payload would set window.__xss (or open a dialog) if it ever ran.
 * The pages are tested twice: under the strict CSP the tests serve, and with CSP bypassed, so
 * the test shows the figure itself never runs them (not only that the policy would block them).
 * What makes "it never ran" sure is audit(): no element or attribute that could run script exists
 * anywhere. No test waits a while for a payload that might still run: page.goto returns after the
 * load event, which waits for every image and frame in the page, shadow roots included.
 */
const PAYLOADS = [
  '<img src=x onerror="window.__xss=1;alert(1)">',
  // eslint-disable-next-line no-script-url -- the payload under test
  'javascript:window.__xss=1;alert(1)',
  '"><script>window.__xss=1;alert(1)</script>',
  '<svg onload="window.__xss=1;alert(1)">',
  "'><img src=x onerror=window.__xss=1>",
  '<iframe srcdoc="<script>parent.__xss=1</script>"></iframe>',
  '0:0,2:2,5:-4<img src=x onerror="window.__xss=1">',
];
const LAYOUT = ['editable', 'controls', 'height'];

interface Bare {
  context: BrowserContext;
  page: Page;
  dialogs: string[];
  problems: string[];
}

let browser: Browser;
beforeAll(async () => {
  const s = await openPage('');
  browser = s.browser;
  await s.close();
});

/** A page with the XSS detector installed; bypassCSP turns the served policy off. */
async function open(bypassCSP: boolean): Promise<Bare> {
  const context = await browser.newContext({ bypassCSP, viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  const dialogs: string[] = [];
  const problems: string[] = [];
  page.on('dialog', (d) => {
    dialogs.push(d.message());
    void d.dismiss();
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console: ${m.text()}`);
  });
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => console.error(`CSP violation: ${e.violatedDirective} ${e.blockedURI}`));
  });
  return { context, page, dialogs, problems };
}

/** Elements that could run script, anywhere in the document and its shadow roots; and whether __xss was set. */
function audit(page: Page | Frame) {
  return page.evaluate(() => {
    const found: string[] = [];
    const visit = (root: Document | ShadowRoot) => {
      for (const el of root.querySelectorAll('*')) {
        const tag = el.tagName.toLowerCase();
        if (['img', 'iframe', 'object', 'embed', 'foreignobject'].includes(tag)) found.push(tag);
        if (tag === 'script' && !(el as HTMLScriptElement).src) found.push('inline script');
        for (const a of el.attributes) {
          if (/^on/i.test(a.name)) found.push(`${tag}[${a.name}]`);
          if (/^\s*javascript:/i.test(a.value) && /^(href|src|xlink:href|action|formaction)$/i.test(a.name)) found.push(`${tag}[${a.name}=javascript:]`);
        }
        if (el.shadowRoot) visit(el.shadowRoot);
      }
    };
    visit(document);
    const alerts: string[] = [];
    const collect = (root: Document | ShadowRoot) => {
      for (const a of root.querySelectorAll('[role=alert]')) alerts.push(a.textContent ?? '');
      for (const el of root.querySelectorAll('*')) if (el.shadowRoot) collect(el.shadowRoot);
    };
    collect(document);
    return { xss: (window as unknown as { __xss?: unknown }).__xss, found, alerts: alerts.join(' ') };
  });
}

for (const bypassCSP of [false, true]) {
  const mode = bypassCSP ? 'with CSP bypassed' : 'under the strict CSP';
  describe(`XSS payloads are inert, ${mode}`, () => {
    let b: Bare;
    beforeAll(async () => {
      b = await open(bypassCSP);
    });
    afterAll(() => b.context.close());

    it('in every URL parameter of the demo', async () => {
      for (const payload of PAYLOADS) {
        for (const group of [PARAMS.filter((p) => !['values', 't0', 'dt'].includes(p)), ['values', 't0', 'dt', 'step']]) {
          const q = new URLSearchParams(group.map((p) => [p, payload]));
          await b.page.goto(url(`index.html?${q}`));
          await ready(b.page);
          const r = await audit(b.page);
          expect(r.xss, payload).toBeUndefined();
          expect(r.found, payload).toEqual([]);
          // The payload appears only as text in the messages (quoted, cut short).
          expect(r.alerts).toContain(group[0] === 'keys' ? 'keys:' : 'values:');
          expect(r.alerts).toContain(payload.slice(0, 12).replace(/"/g, '\\"').slice(0, 10));
        }
      }
      expect(b.dialogs).toEqual([]);
      expect(b.problems).toEqual([]);
    });

    it('in every attribute of <spline-lookup> (state and layout attributes)', async () => {
      await b.page.goto(url('fixtures/host.html'));
      await ready(b.page, '#a');
      for (const payload of PAYLOADS) {
        const names = [...PARAMS, ...LAYOUT];
        await b.page.evaluate(
          ({ names, payload }) => {
            document.querySelector('#probe')?.remove();
            const el = document.createElement('spline-lookup');
            el.id = 'probe';
            for (const n of names) el.setAttribute(n, payload);
            document.body.append(el);
          },
          { names, payload },
        );
        await ready(b.page, '#probe');
        // And as changes to a live element, one attribute at a time: each set in a task of its own,
        // since the element takes all the changes of one task as one update.
        await b.page.evaluate(
          async ({ names, payload }) => {
            const live = document.querySelector('#a')!;
            for (const n of names) {
              live.setAttribute(n, payload);
              await new Promise((r) => setTimeout(r, 0));
            }
          },
          { names, payload },
        );
        await ready(b.page, '#a');
        const r = await audit(b.page);
        expect(r.xss, payload).toBeUndefined();
        expect(r.found, payload).toEqual([]);
        expect(r.alerts).toContain('keys:');
      }
      expect(b.dialogs).toEqual([]);
      expect(b.problems).toEqual([]);
    });

    it('in every URL parameter of embed.html', async () => {
      for (const payload of PAYLOADS) {
        const q = new URLSearchParams([...PARAMS, ...LAYOUT].map((p) => [p, payload]));
        await b.page.goto(url(`embed.html?${q}`));
        await ready(b.page, 'spline-lookup');
        const r = await audit(b.page);
        expect(r.xss, payload).toBeUndefined();
        expect(r.found, payload).toEqual([]);
        expect(r.alerts).toContain('keys:');
      }
      expect(b.dialogs).toEqual([]);
      expect(b.problems).toEqual([]);
    });

    it('typed into the key table and the t field', async () => {
      await b.page.goto(url('index.html'));
      await ready(b.page);
      for (const payload of PAYLOADS) {
        for (const sel of ['input[data-key="1"][data-field="t"]', 'input[data-key="2"][data-field="p"]', 'input[data-control="t"]']) {
          await b.page.fill(sel, payload);
          expect(await b.page.inputValue(sel)).toBe(payload);
        }
        const r = await audit(b.page);
        expect(r.xss, payload).toBeUndefined();
        expect(r.found, payload).toEqual([]);
        expect(r.alerts).toContain('key 1');
      }
      expect(b.dialogs).toEqual([]);
      expect(b.problems).toEqual([]);
    });

    it('through the share dialog: the snippets are text, and the element snippet is one script and one element', async () => {
      const q = new URLSearchParams(PARAMS.map((p) => [p, PAYLOADS[0]!]));
      await b.page.goto(url(`index.html?${q}#"><img src=x onerror="window.__xss=1">`));
      await ready(b.page);
      await b.page.getByRole('button', { name: 'Share / embed' }).click();
      // The dialog's code comes at the first click.
      await b.page.locator('dialog.sl-share[open]').waitFor();
      const fields = await b.page.evaluate(() => [...document.querySelectorAll<HTMLInputElement | HTMLTextAreaElement>('.sl-share-field')].map((f) => f.value));
      expect(fields).toHaveLength(4);
      const [link, element, frame, testCase] = fields as [string, string, string, string];
      // The test case is code for a student's file: the parsed state's numbers, exact.
      expect(testCase).toMatch(/^it\("keys 0:0, 2:2, 5:-4, linear, clamp: p\(3\) = 0"/);
      // The state in the snippets is the parsed one: numbers and names only, never the payload.
      for (const f of fields) {
        expect(f).not.toMatch(/<img|onerror|<svg|javascript:/i);
      }
      expect(new URL(link).search).toBe(`?${serializeState(DEFAULT_STATE)}`);
      const parsed = await b.page.evaluate((html) => {
        // An inert document: nothing in it runs or loads.
        const doc = document.implementation.createHTMLDocument('');
        const template = doc.createElement('template');
        template.innerHTML = html; // eslint-disable-line no-restricted-syntax -- parsing the snippet in an inert template, to inspect it
        const els = [...template.content.querySelectorAll('*')];
        return els.map((e) => ({ tag: e.tagName.toLowerCase(), attrs: Object.fromEntries([...e.attributes].map((a) => [a.name, a.value])) }));
      }, element + '\n' + frame);
      expect(parsed.map((p) => p.tag)).toEqual(['script', 'spline-lookup', 'iframe']);
      for (const p of parsed) expect(Object.keys(p.attrs).filter((n) => /^on|^style$/i.test(n))).toEqual([]);
      expect(parsed[1]!.attrs).toEqual(Object.fromEntries(new URLSearchParams(serializeState(DEFAULT_STATE))));
      const r = await audit(b.page);
      expect(r.xss).toBeUndefined();
      expect(r.found).toEqual([]);
      expect(b.dialogs).toEqual([]);
      expect(b.problems).toEqual([]);
    });
  });
}

describe('the pages run under the strict CSP with zero violations', () => {
  it('the test server sends the policy on every page, and a violation would be caught', async () => {
    const s = await openPage('index.html');
    try {
      for (const path of ['index.html', 'embed.html', 'fixtures/host.html', 'example-course-page.html', 'spline-lookup.js']) {
        const res = await s.page.request.get(url(path));
        expect(res.headers()['content-security-policy'], path).toBe(STRICT_CSP);
      }
      await ready(s.page);
      expect(s.problems).toEqual([]);
      // The detector works: an inline style attribute and an inline script are blocked and reported.
      await s.page.evaluate(() => {
        const script = document.createElement('script');
        script.textContent = 'window.__xss = 1';
        document.body.append(script);
        const div = document.createElement('div');
        div.setAttribute('style', 'color: red'); // eslint-disable-line no-restricted-syntax -- provoking a violation on purpose
        document.body.append(div);
      });
      await expect.poll(() => s.problems.filter((p) => p.includes('CSP violation')).length).toBeGreaterThanOrEqual(2);
      expect(await s.page.evaluate(() => (window as unknown as { __xss?: number }).__xss)).toBeUndefined();
    } finally {
      await s.close();
    }
  });

  it('the demo (index.html), used: drag, keys, keymap, table, presets, theme, share, play', async () => {
    const s = await openPage('index.html');
    try {
      const { page } = s;
      await ready(page);
      const box = (await page.locator('circle.sl-key-handle').nth(1).boundingBox())!;
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await page.mouse.down();
      await page.mouse.move(box.x + 30, box.y - 30, { steps: 3 });
      await page.mouse.up();
      await page.focus('.sl-cards');
      for (const k of ['ArrowRight', 'ArrowRight', ']', '?', 'Escape', 'Control+z']) await page.keyboard.press(k);
      await page.fill('input[data-key="2"][data-field="p"]', '2x');
      await page.fill('input[data-key="2"][data-field="p"]', '-3');
      await page.click('button:text("+ Add key")');
      await page.selectOption('select[data-control="interpolation"]', 'catmull-rom');
      for (const id of ['angle', 'uneven-times', 'clamp-vs-extrapolate', 'catmull-rom-uniform']) await page.selectOption('select[data-control="preset"]', id);
      await page.click('button[data-control="theme"]');
      await page.getByRole('button', { name: 'Share / embed' }).click();
      await page.locator('dialog.sl-share[open]').waitFor();
      await page.keyboard.press('Escape');
      const u = await hookValue(page, 'u');
      await page.click('button[data-control="play"]');
      // Playing until t has moved (u with it), then stopped.
      await page.waitForFunction((before) => document.querySelector('[data-trace="u"]')!.getAttribute('data-value') !== before, u);
      await page.click('button[data-control="play"]');
      await page.setViewportSize({ width: 420, height: 800 });
      // Until the figure has redrawn for the narrow window.
      await page.waitForFunction(() => Number(document.querySelector('svg[data-plot="main"]')!.getAttribute('width')) <= 420);
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });

  it('embed.html, used: every panel, keys and a table edit', async () => {
    const s = await openPage(`embed.html?${WORKED_QUERY}&editable&controls=toolbar,steps,table&views=arm,derivative`);
    try {
      const { page } = s;
      await ready(page, 'spline-lookup');
      await page.keyboard.press('Tab');
      for (const k of ['ArrowRight', ']', '?', 'Escape']) await page.keyboard.press(k);
      await page.locator('spline-lookup input[data-key="1"][data-field="p"]').fill('3');
      await page.locator('spline-lookup select[data-control="interpolation"]').selectOption('catmull-rom');
      expect(await page.evaluate(() => document.querySelector('spline-lookup')!.getAttribute('interpolation'))).toBe('catmull-rom');
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });

  it('the element in a host page, and the example course page (element + iframe)', async () => {
    const s = await openPage('fixtures/host.html');
    try {
      await ready(s.page, '#a');
      await s.page.evaluate(() => {
        const a = document.querySelector('#a')!;
        a.setAttribute('editable', '');
        a.setAttribute('controls', 'toolbar,steps,table');
        a.setAttribute('views', 'arm,slope');
      });
      await ready(s.page, '#a');
      await s.page.locator('#a select[data-control="extrapolation"]').selectOption('extrapolate');
      await s.page.goto(url('example-course-page.html'));
      await ready(s.page, 'spline-lookup');
      // The iframe's figure and the exercise are loading="lazy": drawn as the reader scrolls to them.
      await s.page.locator('iframe').scrollIntoViewIfNeeded();
      const frame = (await (await s.page.$('iframe'))!.contentFrame())!;
      await ready(frame, 'spline-lookup');
      await s.page.locator('#exercise-7').scrollIntoViewIfNeeded();
      await ready(s.page, '#exercise-7');
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});
