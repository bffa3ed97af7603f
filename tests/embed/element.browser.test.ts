import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { alertsOf, closeBrowser, hooksOf, num, openPage, ready, screenshotPath, type Session } from '../support/page';
// For the HTMLElementTagNameMap entry: querySelector('spline-lookup') is typed as the element.
import type { SplineLookupElement } from '../../src/embed/define';

afterAll(closeBrowser);

describe('<spline-lookup> in a hostile host page, under the strict CSP', () => {
  let s: Session;
  beforeAll(async () => {
    s = await openPage('fixtures/host.html');
    await ready(s.page, ['#a', '#b']);
  });
  afterAll(() => s.close());

  it('each element shows its own worked example', async () => {
    const a = await hooksOf(s.page, '#a');
    expect(num(a.segment)).toBe(1);
    expect(num(a.u)).toBeCloseTo(1 / 3, 12);
    expect(num(a.p)).toBeCloseTo(0, 12);
    const b = await hooksOf(s.page, '#b');
    expect(num(b.segment)).toBe(0);
    expect(num(b.u)).toBe(0.25);
    expect(num(b.p)).toBe(2);
  });

  it('reports no CSP violation, console error or page error', () => {
    expect(s.problems).toEqual([]);
  });

  it('keeps the host CSS out and its own CSS in', async () => {
    const look = await s.page.evaluate(() => {
      const root = document.querySelector('#a')!.shadowRoot!;
      const svg = root.querySelector('svg')!;
      const box = svg.getBoundingClientRect();
      const text = root.querySelector<HTMLElement>('[data-trace]') ?? root.querySelector<HTMLElement>('.sl-embed')!;
      const css = getComputedStyle(text);
      return {
        svgDisplay: getComputedStyle(svg).display,
        width: box.width,
        height: box.height,
        fontSize: parseFloat(css.fontSize),
        color: css.color,
        sentinel: getComputedStyle(document.querySelector('#sentinel')!).color,
        sheets: root.adoptedStyleSheets.length,
        styleElements: root.querySelectorAll('style').length,
      };
    });
    expect(look.svgDisplay).not.toBe('none');
    expect(look.width).toBeGreaterThan(100);
    expect(look.height).toBeGreaterThan(50);
    expect(look.fontSize).toBeLessThan(30);
    expect(look.color).not.toBe('rgb(255, 0, 0)');
    // The figure's CSS does not leak out either: the host's own rule still wins on the host's text.
    expect(look.sentinel).toBe('rgb(255, 0, 0)');
    expect(look.sheets).toBeGreaterThan(0);
    expect(look.styleElements).toBe(0);
    await s.page.screenshot({ path: screenshotPath('embed-hostile-host'), fullPage: true });
  });

  it('fits a narrow column (280 px): no box of the figure reaches past it', async () => {
    const fit = await s.page.evaluate(() => {
      const host = document.querySelector('#b')!;
      const column = host.parentElement!.getBoundingClientRect();
      const root = host.shadowRoot!;
      const inner = root.querySelector('.sl-embed')!.getBoundingClientRect();
      // HTML boxes only: SVG text may overhang its plot a little, as it does in the demo.
      const over = [...root.querySelectorAll<HTMLElement>('.sl-embed *:not(svg *)')]
        .filter((e) => e.getClientRects().length > 0 && e.getBoundingClientRect().right > inner.right + 1)
        .map((e) => `${e.tagName}.${e.className}`);
      return { column: column.right, inner: inner.right, over };
    });
    expect(fit.inner).toBeLessThanOrEqual(fit.column + 0.5);
    expect(fit.over).toEqual([]);
  });

  it('uses no ids that could clash with the page or the other figure', async () => {
    const ids = await s.page.evaluate(() => {
      const all = (root: Document | ShadowRoot) => [...root.querySelectorAll('[id]')].map((n) => n.id);
      return { page: all(document), a: all(document.querySelector('#a')!.shadowRoot!) };
    });
    expect(ids.page.sort()).toEqual(['a', 'b', 'sentinel']);
    // Ids inside a shadow root are scoped to it; none may look like the host page's.
    expect(ids.a).not.toContain('sentinel');
  });
});

describe('<spline-lookup> attributes, properties and events', () => {
  let s: Session;
  beforeAll(async () => {
    s = await openPage('fixtures/host.html');
    await ready(s.page, ['#a', '#b']);
  });
  afterAll(() => s.close());

  it('updates live when an attribute changes, and fires spline-change with the new state', async () => {
    await s.page.evaluate(() => document.querySelector('#a')!.setAttribute('t', '4'));
    await s.page.waitForFunction(() => document.querySelector('#a')!.shadowRoot!.querySelector('[data-trace=u]')?.getAttribute('data-value')?.startsWith('0.66'));
    const a = await hooksOf(s.page, '#a');
    expect(num(a.u)).toBeCloseTo(2 / 3, 12);
    expect(num(a.p)).toBeCloseTo(-2, 12);
    const events = await s.page.evaluate(() => (window as unknown as { splineEvents: unknown[] }).splineEvents);
    expect(events).toEqual([
      {
        id: 'a',
        detail: {
          keys: [{ t: 0, p: 0 }, { t: 2, p: 2 }, { t: 5, p: -4 }],
          options: { interpolation: 'linear', extrapolation: 'clamp', tangents: 'uniform' },
          t: 4,
          step: 1,
          source: 'attribute',
        },
      },
    ]);
    // The other figure did not move.
    expect(num((await hooksOf(s.page, '#b')).u)).toBe(0.25);
  });

  it('coalesces several attribute changes into one update and one event', async () => {
    const result = await s.page.evaluate(async () => {
      const el = document.querySelector('#b')!;
      const w = window as unknown as { splineEvents: unknown[] };
      w.splineEvents.length = 0;
      // One update at the end of this task, announced by spline-change. The next task starts after
      // every microtask of this one, so a second update, were there one, would be in by then.
      const changed = new Promise((r) => el.addEventListener('spline-change', r, { once: true }));
      el.setAttribute('keys', '0:0,1:10,3:30');
      el.setAttribute('t', '2');
      await changed;
      await new Promise((r) => setTimeout(r, 0));
      return w.splineEvents;
    });
    expect(result).toHaveLength(1);
    const b = await hooksOf(s.page, '#b');
    expect(num(b.segment)).toBe(1);
    expect(num(b.u)).toBe(0.5);
    expect(num(b.p)).toBe(20);
  });

  it('has matching properties that reflect to attributes, and a read-only spline', async () => {
    const r = await s.page.evaluate(() => {
      const el = document.querySelector<SplineLookupElement>('#a')!;
      el.t = 3;
      el.interpolation = 'catmull-rom';
      const spline = el.spline;
      return {
        tAttr: el.getAttribute('t'),
        interpAttr: el.getAttribute('interpolation'),
        t: el.t,
        keys: el.keys,
        value: spline.evaluate(3),
        tag: customElements.get('spline-lookup') === el.constructor,
        readOnly: (() => {
          'use strict';
          try {
            (el as unknown as { spline: unknown }).spline = null;
            return false;
          } catch {
            return typeof el.spline.evaluate === 'function';
          }
        })(),
      };
    });
    expect(r.tAttr).toBe('3');
    expect(r.interpAttr).toBe('catmull-rom');
    expect(r.t).toBe(3);
    expect(r.keys).toBe('0:0,2:2,5:-4');
    expect(r.value).toBeCloseTo(10 / 27, 12);
    expect(r.tag).toBe(true);
    expect(r.readOnly).toBe(true);
    await s.page.waitForFunction(() => document.querySelector('#a')!.shadowRoot!.querySelector('[data-trace=p]')?.getAttribute('data-value')?.startsWith('0.37'));
    expect(num((await hooksOf(s.page, '#a')).p)).toBeCloseTo(10 / 27, 12);
    // Back to the worked example for the next test.
    await s.page.evaluate(() => {
      document.querySelector<SplineLookupElement>('#a')!.interpolation = 'linear';
    });
  });

  it('mode, exercise, level and count are properties too: set, they write the attribute and the figure follows; a bad value is shown in the figure', async () => {
    const root = (sel: string) => s.page.locator(`#ex ${sel}`);
    await s.page.evaluate(() => {
      const el = document.createElement('spline-lookup');
      el.id = 'ex';
      el.setAttribute('keys', '0:0,2:2,5:-4');
      el.setAttribute('interpolation', 'linear');
      el.setAttribute('t', '3');
      document.body.append(el);
    });
    await ready(s.page, '#ex');
    const read = () =>
      s.page.evaluate(() => {
        const el = document.querySelector<SplineLookupElement>('#ex')!;
        const attrs = Object.fromEntries(['mode', 'exercise', 'level', 'count'].map((n) => [n, el.getAttribute(n)]));
        return { mode: el.mode, exercise: el.exercise, level: el.level, count: el.count, attrs, errors: el.errors.map((e) => e.message) };
      });
    // Nothing set: the explore figure, no set.
    expect(await read()).toEqual({ mode: 'explore', exercise: null, level: null, count: null, attrs: { mode: null, exercise: null, level: null, count: null }, errors: [] });

    // The worked example as an exercise of its own: keys ⟨0, 0⟩ ⟨2, 2⟩ ⟨5, −4⟩, t = 3.
    await s.page.evaluate(() => {
      document.querySelector<SplineLookupElement>('#ex')!.mode = 'exercise';
    });
    await root('[data-exercise-statement]').waitFor();
    expect(await root('[data-exercise-statement]').textContent()).toBe('A linear spline through the keys ⟨0, 0⟩, ⟨2, 2⟩, ⟨5, −4⟩. Look up p at t = 3, step by step.');
    expect((await read()).attrs.mode).toBe('exercise');

    // A generated set: seed 7, level 1, two exercises (seed 7's first linear exercise asks t = 5.5).
    await s.page.evaluate(() => {
      const el = document.querySelector<SplineLookupElement>('#ex')!;
      el.exercise = 7;
      el.level = 1;
      el.count = 2;
    });
    await s.page.waitForFunction(() => document.querySelector('#ex')!.shadowRoot!.querySelector('[data-exercise-statement]')?.textContent?.startsWith('Exercise 1 of 2 (level 1)'));
    expect(await root('[data-exercise-statement]').textContent()).toContain('⟨2, 2⟩, ⟨5, 5⟩, ⟨7, −2⟩, ⟨9, 0⟩. Look up p at t = 5.5');
    expect(await read()).toEqual({ mode: 'exercise', exercise: 7, level: 1, count: 2, attrs: { mode: 'exercise', exercise: '7', level: '1', count: '2' }, errors: [] });

    // A bad level: written as given, reported in the figure's alert and by spline-error; the set falls back to level 1.
    const event = await s.page.evaluate(async () => {
      const el = document.querySelector<SplineLookupElement>('#ex')!;
      const rejected = new Promise<string[]>((r) => el.addEventListener('spline-error', (e) => r(e.detail.errors.map((x) => x.message)), { once: true }));
      el.level = 9;
      return rejected;
    });
    expect(event).toEqual(['level: 9 is not allowed; expected a whole number from 1 to 3 (the exercise level)']);
    expect(await alertsOf(s.page, '#ex')).toContain('level: 9 is not allowed');
    expect(await read()).toMatchObject({ level: 1, attrs: { level: '9' } });
    await s.page.evaluate(() => {
      document.querySelector<SplineLookupElement>('#ex')!.count = 0;
    });
    await s.page.waitForFunction(() => document.querySelector('#ex')!.shadowRoot!.querySelector('[role=alert]')?.textContent?.includes('count'));
    expect(await alertsOf(s.page, '#ex')).toMatch(/count: 0 is not allowed; expected a whole number from 1 to \d+ \(how many exercises\)/);

    // null removes: no seed, so the figure's own exercise again; then explore.
    await s.page.evaluate(() => {
      const el = document.querySelector<SplineLookupElement>('#ex')!;
      el.exercise = null;
      el.level = null;
      el.count = null;
    });
    await s.page.waitForFunction(() => document.querySelector('#ex')!.shadowRoot!.querySelector('[data-exercise-statement]')?.textContent?.startsWith('A linear spline'));
    expect(await read()).toEqual({ mode: 'exercise', exercise: null, level: null, count: null, attrs: { mode: 'exercise', exercise: null, level: null, count: null }, errors: [] });
    expect(await alertsOf(s.page, '#ex')).toBe('');
    await s.page.evaluate(() => {
      document.querySelector<SplineLookupElement>('#ex')!.mode = 'explore';
    });
    await s.page.waitForFunction(() => document.querySelector('#ex')!.shadowRoot!.querySelectorAll('[data-answer]').length === 0);
    expect(await root('.sl-card').count()).toBe(4);
    expect(await read()).toMatchObject({ mode: 'explore', attrs: { mode: 'explore' } });
    await s.page.evaluate(() => {
      document.querySelector('#ex')!.remove();
      localStorage.clear();
    });
    expect(s.problems).toEqual([]);
  });

  it('shows a bad attribute inside the element, keeps the last good figure and leaves the page alone', async () => {
    const before = await hooksOf(s.page, '#a');
    const bodyBefore = await s.page.evaluate(() => document.body.children.length);
    await s.page.evaluate(() => document.querySelector('#a')!.setAttribute('keys', '2:,5'));
    await s.page.waitForFunction(() => document.querySelector('#a')!.shadowRoot!.querySelector('[role=alert]')?.textContent?.includes('keys'));
    const message = await alertsOf(s.page, '#a');
    expect(message).toMatch(/keys/);
    expect(message).toMatch(/missing|expected/);
    expect(await hooksOf(s.page, '#a')).toEqual(before);

    await s.page.evaluate(() => document.querySelector('#a')!.setAttribute('interpolation', 'cubic'));
    await s.page.waitForFunction(() => document.querySelector('#a')!.shadowRoot!.querySelector('[role=alert]')?.textContent?.includes('interpolation'));
    expect(await alertsOf(s.page, '#a')).toMatch(/interpolation.*cubic/);
    expect(await hooksOf(s.page, '#a')).toEqual(before);
    expect(await alertsOf(s.page, '#b')).toBe('');

    const host = await s.page.evaluate(() => ({
      children: document.body.children.length,
      sentinel: document.querySelector('#sentinel')!.textContent,
      errors: document.querySelector<SplineLookupElement>('#a')!.errors.map((e) => e.param),
    }));
    expect(host).toEqual({ children: bodyBefore, sentinel: "The host page's own text stays as it is.", errors: ['keys', 'interpolation'] });

    // Fixing the attributes clears the message.
    await s.page.evaluate(() => {
      const el = document.querySelector('#a')!;
      el.setAttribute('keys', '0:0,2:2,5:-4');
      el.setAttribute('interpolation', 'linear');
    });
    await s.page.waitForFunction(() => !document.querySelector('#a')!.shadowRoot!.querySelector('[role=alert]')?.textContent?.trim());
    expect(s.problems).toEqual([]);
  });

  it('renders script-like attribute values as inert text', async () => {
    const r = await s.page.evaluate(async () => {
      const el = document.querySelector('#b')!;
      const rejected = new Promise((r) => el.addEventListener('spline-error', r, { once: true }));
      el.setAttribute('keys', '"><img src=x onerror="window.pwned=1"><script>window.pwned=2</script>');
      el.setAttribute('controls', 'java' + 'script:window.pwned=3');
      await rejected;
      const root = el.shadowRoot!;
      return {
        pwned: (window as unknown as { pwned?: number }).pwned ?? null,
        imgs: root.querySelectorAll('img, script').length,
        alert: [...root.querySelectorAll('[role=alert]')].map((n) => n.textContent).join(' '),
      };
    });
    expect(r.pwned).toBeNull();
    expect(r.imgs).toBe(0);
    expect(r.alert).toMatch(/keys/);
    expect(r.alert).toMatch(/controls/);
    expect(s.problems).toEqual([]);
  });
});

describe('<spline-lookup> keyboard', () => {
  it('acts on the focused figure only, writes the change back to the attributes and reports it', async () => {
    const s = await openPage('fixtures/host.html');
    try {
      await ready(s.page, ['#a', '#b']);
      const before = await hooksOf(s.page, '#b');
      // Tab from the page into the first figure.
      await s.page.keyboard.press('Tab');
      expect(await s.page.evaluate(() => document.activeElement?.id)).toBe('a');
      await s.page.keyboard.press('ArrowRight'); // next step
      await s.page.keyboard.press('ArrowRight');
      await s.page.keyboard.press(']'); // t + 0.1
      await s.page.waitForFunction(() => document.querySelector('#a')!.getAttribute('t') === '3.1');
      const a = await hooksOf(s.page, '#a');
      expect(num(a.u)).toBeCloseTo(1.1 / 3, 12);
      const attrs = await s.page.evaluate(() => ({
        a: [document.querySelector('#a')!.getAttribute('step'), document.querySelector('#a')!.getAttribute('t')],
        b: [document.querySelector('#b')!.getAttribute('step'), document.querySelector('#b')!.getAttribute('t')],
        current: document.querySelector('#a')!.shadowRoot!.querySelector('[aria-current=step]')?.getAttribute('data-step'),
      }));
      expect(attrs).toEqual({ a: ['3', '3.1'], b: [null, '1'], current: '3' });
      expect(await hooksOf(s.page, '#b')).toEqual(before);
      const events = await s.page.evaluate(() => (window as unknown as { splineEvents: { id: string; detail: { source: string; step: number; t: number } }[] }).splineEvents);
      expect(events.map((e) => [e.id, e.detail.source, e.detail.step, e.detail.t])).toEqual([
        ['a', 'user', 2, 3],
        ['a', 'user', 3, 3],
        ['a', 'user', 3, 3.1],
      ]);
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});
