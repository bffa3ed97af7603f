import type { Page } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
import { PRESETS } from '../../src/model/presets';
import { parseState, serializeState } from '../../src/model/parse';
import { splineOf } from '../../src/model/state';
import { seriousViolations } from '../support/axe';
import { TEXT_BOXES, horizontalOverflow, overlappingBoxes } from '../support/geometry';
import { closeBrowser, currentUrl, look, openPage, ready, url, type Session } from '../support/page';

afterAll(closeBrowser);

/** Attributes for a preset on an element that shows every panel. */
const attributes = (query: string) => ({ ...Object.fromEntries(new URLSearchParams(query)), controls: 'toolbar,steps,table', editable: '' });

describe('axe-core on the embed: zero serious or critical violations', () => {
  for (const colorScheme of ['light', 'dark'] as const) {
    it(`<spline-lookup> in a host page, every preset, ${colorScheme}`, async () => {
      const s = await openPage('fixtures/host.html', { colorScheme });
      try {
        await ready(s.page, '#a');
        for (const preset of PRESETS) {
          await s.page.evaluate((attrs) => {
            document.querySelector('#probe')?.remove();
            const el = document.createElement('spline-lookup');
            el.id = 'probe';
            for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
            document.querySelector('.column')!.append(el);
          }, attributes(serializeState(preset.state)));
          await ready(s.page, '#probe');
          const bad = await seriousViolations(s.page);
          expect(bad, `${preset.id}: ${JSON.stringify(bad)}`).toEqual([]);
        }
        expect(s.problems).toEqual([]);
      } finally {
        await s.close();
      }
    }, 120_000);

    it(`embed.html, every preset (plot and steps, and every panel), ${colorScheme}`, async () => {
      const s = await openPage('', { colorScheme });
      try {
        for (const preset of PRESETS) {
          for (const extra of ['', '&controls=toolbar,steps,table&editable']) {
            await s.page.goto(url(`embed.html?${serializeState(preset.state)}${extra}`));
            await ready(s.page, 'spline-lookup');
            const bad = await seriousViolations(s.page);
            expect(bad, `${preset.id}${extra}: ${JSON.stringify(bad)}`).toEqual([]);
          }
        }
        expect(s.problems).toEqual([]);
      } finally {
        await s.close();
      }
    }, 120_000);
  }
});

interface Focused {
  region: string;
  name: string;
  outline: string;
  stroke: string;
}

/** The focused element: which part of the page it is in, its accessible name, and how focus shows. */
const focused = (page: Page): Promise<Focused> =>
  page.evaluate(() => {
    const el = document.activeElement as HTMLElement | SVGElement | null;
    if (!el || el === document.body) return { region: 'body', name: '', outline: '', stroke: '' };
    const regions: [string, string][] = [
      ['.demo-actions', 'page'], ['.sl-skip', 'skip'], ['.sl-toolbar', 'toolbar'], ['.sl-views', 'views-menu'], ['.sl-plot-wrap', 'plot'], ['.sl-time', 't'],
      ['.sl-steps', 'steps'], ['.sl-table', 'table'], ['.sl-why', 'views'], ['.sl-keymap', 'keymap'],
    ];
    const region = regions.find(([sel]) => el.closest(sel))?.[1] ?? el.tagName.toLowerCase();
    const labelled = el.id ? document.querySelector(`label[for="${el.id}"]`)?.textContent : null;
    const wrapping = el.closest('label')?.textContent;
    const name = (el.getAttribute('aria-label') ?? labelled ?? wrapping ?? (el.textContent?.trim() || el.getAttribute('title')) ?? '').trim();
    const css = getComputedStyle(el);
    return {
      region,
      name: name.slice(0, 40),
      outline: css.outlineStyle === 'none' || parseFloat(css.outlineWidth) === 0 ? 'none' : `${css.outlineStyle} ${css.outlineWidth}`,
      stroke: css.stroke,
    };
  });

describe('keyboard', () => {
  it('tab order: page actions → options → keys on the plot → t → steps → key table; focus is always visible', async () => {
    const s = await openPage('index.html');
    try {
      await ready(s.page);
      const seen: Focused[] = [];
      // 50: issue 14's mode and handle columns add two stops per key row.
      for (let i = 0; i < 50; i++) {
        await s.page.keyboard.press('Tab');
        const f = await focused(s.page);
        if (f.region === 'body') break;
        seen.push(f);
      }
      const order = seen.map((f) => f.region).filter((r, i, all) => r !== all[i - 1]);
      // The extra-views toggles (issue 5), where present, come with the options, before the plot.
      if (order.includes('views-menu')) expect(order.indexOf('views-menu')).toBeLessThan(order.indexOf('plot'));
      expect(order.filter((r) => r !== 'views-menu')).toEqual(['page', 'skip', 'toolbar', 'plot', 't', 'steps', 'table']);
      const names = seen.map((f) => f.name);
      expect(names.slice(0, 6)).toEqual([expect.stringMatching(/^Preset/), '☾ Dark', 'Present', '⤓ SVG', '⤓ PNG', 'Share / embed']);
      expect(names).toEqual(expect.arrayContaining([
        expect.stringMatching(/^Interpolation/), expect.stringMatching(/^Outside the keys/), '↶ Undo', '↷ Redo', 'Keyboard shortcuts',
        expect.stringMatching(/^Key 0: t = 0, p = 0/), expect.stringMatching(/^Key 1: t = 2, p = 2/), expect.stringMatching(/^Key 2: t = 5, p = −4/),
        '▶ Play', 't', 't, typed exactly', 'Previous step', 'Next step', expect.stringMatching(/^The four steps/),
        'key 0 time', 'key 0 value', 'Remove key 0', 'key 2 value', '+ Add key',
      ]));
      // Keys come in key order, t's controls after them.
      const idx = (re: RegExp) => names.findIndex((n) => re.test(n));
      expect(idx(/^Key 0/)).toBeLessThan(idx(/^Key 1/));
      expect(idx(/^Key 2/)).toBeLessThan(idx(/^▶ Play/));
      // Visible focus: an outline on every HTML control, a dashed stroke on the SVG key handles.
      for (const f of seen) {
        if (f.region === 'plot') expect(f.stroke, f.name).not.toBe('none');
        else expect(f.outline, f.name).not.toBe('none');
      }
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });

  for (const [width, height] of [[390, 844], [1280, 720]] as const) {
    it(`every tab stop is a control or has a name of its own, every view on, at ${width}×${height}`, async () => {
      // Formulas overflowed their boxes by a pixel or two, which made them scrollers: tab stops with no name.
      const s = await openPage('index.html?keys=0:0,2:2,5:-4&interpolation=catmull-rom&t=3&step=4&views=derivative,derivative2,continuity,slope,casteljau,arm', { width, height });
      try {
        await ready(s.page);
        const unnamed: string[] = [];
        for (let i = 0; i < 80; i++) {
          await s.page.keyboard.press('Tab');
          const stop = await s.page.evaluate(() => {
            const el = document.activeElement;
            if (!el || el === document.body) return null;
            const control = ['BUTTON', 'INPUT', 'SELECT', 'TEXTAREA', 'A'].includes(el.tagName);
            return { control, label: el.getAttribute('aria-label') ?? '', what: `${el.tagName.toLowerCase()}.${el.getAttribute('class') ?? ''}` };
          });
          if (!stop) break;
          if (!stop.control && stop.label.trim() === '') unnamed.push(stop.what);
        }
        expect(unnamed).toEqual([]);
      } finally {
        await s.close();
      }
    });
  }

  /** The page's trace against the math module for the state in its URL. */
  async function traceMatchesMath(page: Page): Promise<{ p: number; want: number; t: number }> {
    const search = new URL(await currentUrl(page)).search;
    const { state, errors } = parseState((n) => new URLSearchParams(search).get(n));
    expect(errors).toEqual([]);
    const want = splineOf(state).lookup(state.t).p;
    const p = Number((await look(page)).trace.p);
    expect(p).toBeCloseTo(want, 12);
    return { p, want, t: state.t };
  }

  it('a key is selected with Tab and moved with the arrow keys (Shift: by 1); the trace follows exactly', async () => {
    const s = await openPage('index.html');
    try {
      const { page } = s;
      await ready(page);
      await page.locator('circle.sl-key-handle').nth(1).focus();
      const keys = async () => new URL(await currentUrl(page)).searchParams.get('keys');
      await page.keyboard.press('ArrowUp'); // p 2 → 2.1
      expect(await keys()).toBe('0:0,2:2.1,5:-4');
      // p(3) = 2.1 + (−4 − 2.1)/3
      expect((await traceMatchesMath(page)).p).toBeCloseTo(2.1 + (-4 - 2.1) / 3, 12);
      await page.keyboard.press('Shift+ArrowDown'); // 2.1 → 1.1
      expect(await keys()).toBe('0:0,2:1.1,5:-4');
      await page.keyboard.press('Shift+ArrowLeft'); // t 2 → 1
      expect(await keys()).toBe('0:0,1:1.1,5:-4');
      // t = 3 is now in segment 1 = [1, 5] with u = 1/2.
      expect((await look(page)).trace.u).toBe('0.5');
      expect((await traceMatchesMath(page)).p).toBeCloseTo(1.1 + (-4 - 1.1) / 2, 12);
      await page.keyboard.press('ArrowRight'); // 1 → 1.1
      expect(await keys()).toBe('0:0,1.1:1.1,5:-4');
      // A key never passes its neighbour: Shift+→ many times stops short of key 2.
      for (let i = 0; i < 6; i++) await page.keyboard.press('Shift+ArrowRight');
      const t1 = Number((await keys())!.split(',')[1]!.split(':')[0]);
      expect(t1).toBeLessThan(5);
      await traceMatchesMath(page);
      // The step did not change: the arrows moved the key.
      expect(await page.getAttribute('[aria-current="step"]', 'data-step')).toBe('1');
      // Escape releases the key; then ← / → step again.
      await page.keyboard.press('Escape');
      await page.focus('.sl-cards');
      await page.keyboard.press('ArrowRight');
      expect(await page.getAttribute('[aria-current="step"]', 'data-step')).toBe('2');
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });

  it('t moves with the arrow keys on the t slider, and with [ ] (Shift: by 1); ← / → step when no key is selected', async () => {
    const s = await openPage('index.html');
    try {
      const { page } = s;
      await ready(page);
      const t = async () => Number(new URL(await currentUrl(page)).searchParams.get('t'));
      await page.focus('input.sl-range');
      // The slider steps by 0.1 or finer (1/200 of the plotted range).
      const step = Number(await page.getAttribute('input.sl-range', 'step'));
      expect(step).toBeGreaterThan(0);
      expect(step).toBeLessThanOrEqual(0.1);
      await page.keyboard.press('ArrowRight');
      expect(await t()).toBeCloseTo(3 + step, 9);
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('ArrowLeft');
      expect(await t()).toBeCloseTo(3 - step, 9);
      await page.keyboard.press('Shift+BracketRight');
      await page.keyboard.press('Shift+BracketLeft');
      await traceMatchesMath(page);
      await page.focus('input[data-control="t"]');
      await page.fill('input[data-control="t"]', '2.9');
      await page.focus('.sl-cards');
      await page.keyboard.press(']');
      expect(await t()).toBe(3);
      await page.keyboard.press('Shift+BracketRight');
      expect(await t()).toBe(4);
      expect((await look(page)).trace.u).toBe(String(2 / 3));
      await page.keyboard.press('[');
      expect(await t()).toBe(3.9);
      await traceMatchesMath(page);
      // With nothing selected, ← / → step, also from the page body.
      await page.keyboard.press('ArrowRight');
      expect(await page.getAttribute('[aria-current="step"]', 'data-step')).toBe('2');
      await page.evaluate(() => (document.activeElement as HTMLElement).blur());
      await page.keyboard.press('ArrowRight');
      expect(await page.getAttribute('[aria-current="step"]', 'data-step')).toBe('3');
      await page.keyboard.press('ArrowLeft');
      expect(await page.getAttribute('[aria-current="step"]', 'data-step')).toBe('2');
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });

  it('? shows the keymap (from the page and inside the element), listing the keys; ? or Esc hides it', async () => {
    const s = await openPage('index.html');
    try {
      const { page } = s;
      await ready(page);
      await page.keyboard.press('?');
      const map = page.locator('.sl-keymap');
      expect(await map.isVisible()).toBe(true);
      const text = await map.innerText();
      for (const k of ['← / →', 'Arrow keys', 'Shift', '[ / ]', 'Space', 'Ctrl+Z', 'Esc', '?']) expect(text).toContain(k);
      await page.keyboard.press('Escape');
      expect(await map.isVisible()).toBe(false);
      await page.goto(url('fixtures/host.html'));
      await ready(page, '#a');
      await page.keyboard.press('Tab');
      await page.keyboard.press('?');
      expect(await page.locator('#a .sl-keymap').isVisible()).toBe(true);
      await page.keyboard.press('Escape');
      expect(await page.locator('#a .sl-keymap').isVisible()).toBe(false);
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});

describe('screen readers', () => {
  it('the aria-live="polite" region states each step as it is shown, in words', async () => {
    const s = await openPage('index.html');
    try {
      const { page } = s;
      await ready(page);
      const live = page.locator('.sl-figure [aria-live="polite"]');
      expect(await live.count()).toBe(1);
      const said: string[] = [];
      for (let step = 1; step <= 4; step++) {
        if (step > 1) await page.getByRole('button', { name: 'Next step' }).click();
        await expect.poll(() => live.textContent()).toMatch(new RegExp(`^Step ${step} of 4: `));
        said.push((await live.textContent())!);
      }
      expect(said).toEqual([
        'Step 1 of 4: t equals 3 lies in the interval from 2 to 5, which is segment 1.',
        'Step 2 of 4: u equals 3 minus 2 over 5 minus 2, which is one third.',
        'Step 3 of 4: for linear interpolation the control points of segment 1 are the values p 1 equals 2 and p 2 equals minus 4.',
        expect.stringMatching(/^Step 4 of 4: p equals 2 times two thirds plus minus 4 times one third, which is 0\.$/),
      ]);
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });

  it('the plot is an image with a text alternative naming the curve, its keys and the current point, kept up to date', async () => {
    const s = await openPage('index.html');
    try {
      const { page } = s;
      await ready(page);
      const alt = () =>
        page.evaluate(() => {
          const svg = document.querySelector('svg[data-plot="main"]')!;
          const ids = svg.getAttribute('aria-labelledby')!.split(' ');
          return { role: svg.getAttribute('role'), text: ids.map((id) => document.getElementById(id)!.textContent).join(' ') };
        });
      expect(await alt()).toEqual({
        role: 'img',
        text: 'Value p over time t Linear spline through the keys (0, 0), (2, 2), (5, −4), clamp outside them. The current point is t = 3, p = 0, in segment 1.',
      });
      await page.focus('.sl-cards');
      await page.keyboard.press('Shift+BracketRight');
      expect((await alt()).text).toContain('The current point is t = 4, p = −2, in segment 1.');
      await page.selectOption('select[data-control="interpolation"]', 'catmull-rom');
      expect((await alt()).text).toMatch(/^Value p over time t Catmull-Rom spline through the keys/);
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});

describe('colour is never the only signal; themes and motion preferences', () => {
  it('the curve, the outside regions, the t line and the current step differ by dash, marker or label too', async () => {
    const s = await openPage('index.html?keys=1:1,2:3,3:2,4:4&interpolation=catmull-rom&extrapolation=extrapolate&t=0&step=4');
    try {
      const { page } = s;
      await ready(page);
      const styles = await page.evaluate(() => {
        const dash = (sel: string) => {
          const el = document.querySelector(sel);
          return el ? getComputedStyle(el).strokeDasharray : null;
        };
        const cards = [...document.querySelectorAll<HTMLElement>('.sl-card')].map((c) => ({
          current: c.getAttribute('aria-current'),
          border: getComputedStyle(c).borderLeftWidth,
        }));
        return {
          curve: dash('path.sl-curve'),
          outside: dash('.sl-outside-line'),
          outsideLabels: [...document.querySelectorAll('.sl-outside-label')].map((t) => t.textContent),
          tline: dash('.sl-tline'),
          tLabel: document.querySelector('.sl-tline-label')?.textContent,
          interval: dash('[data-layer-step="1"] .sl-interval'),
          intervalLabel: document.querySelector('.sl-interval-label')?.textContent,
          polygon: dash('.sl-polygon'),
          point: document.querySelector('.sl-point')?.getAttribute('r'),
          ring: document.querySelector('.sl-result-ring')?.getAttribute('r'),
          resultLabel: document.querySelector('.sl-result-label')?.textContent,
          cards,
        };
      });
      // The curve is solid; outside the keys the line is dashed and labelled with its rule.
      expect(styles.curve).toBe('none');
      expect(styles.outside).not.toBe('none');
      expect(styles.outsideLabels).toContain('extrapolate');
      // The t line is dashed and labelled; the point is a marker with a ring and a label in step 4.
      expect(styles.tline).not.toBe('none');
      expect(styles.tLabel).toBe('t = 0');
      expect(Number(styles.point)).toBeGreaterThan(0);
      expect(Number(styles.ring)).toBeGreaterThan(Number(styles.point));
      expect(styles.resultLabel).toMatch(/^p\(0\) = /);
      // The interval of step 1 (here: before the keys) is dashed while not current, and labelled.
      expect(styles.interval).not.toBe('none');
      expect(styles.intervalLabel).toBe('before the keys: extrapolate');
      expect(styles.polygon).not.toBe('none');
      // The current step card: aria-current and a thicker border, not only another colour.
      const current = styles.cards.find((c) => c.current === 'step')!;
      const other = styles.cards.find((c) => c.current === null)!;
      expect(parseFloat(current.border)).toBeGreaterThan(parseFloat(other.border));
      // Clamp draws a different dash than extrapolate.
      await page.selectOption('select[data-control="extrapolation"]', 'clamp');
      const clamp = await page.evaluate(() => getComputedStyle(document.querySelector('.sl-outside-line')!).strokeDasharray);
      expect(clamp).not.toBe(styles.outside);
      expect(clamp).not.toBe('none');
      // Inside the keys, the current segment's interval is solid in step 1 and labelled with its number.
      await page.goto(url('index.html?step=1'));
      await ready(page);
      const inside = await page.evaluate(() => ({
        dash: getComputedStyle(document.querySelector('.is-current .sl-interval')!).strokeDasharray,
        label: document.querySelector('.sl-interval-label')!.textContent,
      }));
      expect(inside.dash).toBe('none');
      expect(inside.label).toMatch(/^segment 1/);
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });

  it('prefers-reduced-motion: Play jumps in a few steps instead of animating continuously', async () => {
    // Distinct u values seen in `ms` of Play: a few jumps with reduced motion, a stream without.
    const count = async (reducedMotion: 'reduce' | 'no-preference', ms: number) => {
      const s = await openPage('index.html', { reducedMotion });
      try {
        await ready(s.page);
        return await s.page.evaluate(async (ms) => {
          const seen = new Set<string>();
          const read = () => seen.add(document.querySelector('[data-trace="u"]')!.getAttribute('data-value')!);
          document.querySelector<HTMLButtonElement>('button[data-control="play"]')!.click();
          const end = performance.now() + ms;
          await new Promise<void>((done) => {
            const tick = () => {
              read();
              if (performance.now() < end) requestAnimationFrame(tick);
              else done();
            };
            requestAnimationFrame(tick);
          });
          return seen.size;
        }, ms);
      } finally {
        await s.close();
      }
    };
    const reduced = await count('reduce', 1500);
    // A longer window for the animation: on a loaded machine frames come slower.
    const animated = await count('no-preference', 3000);
    expect(reduced).toBeLessThanOrEqual(3);
    expect(animated).toBeGreaterThan(10);
  });

  it('prefers-color-scheme: dark gives a dark figure with light text, on the demo and in the element', async () => {
    for (const [path, host] of [['index.html', undefined], ['fixtures/host.html', '#a']] as const) {
      const s = await openPage(path, { colorScheme: 'dark' });
      try {
        await ready(s.page, host);
        const colours = await s.page.evaluate((h) => {
          const root = h ? document.querySelector(h)!.shadowRoot! : document;
          const fig = root.querySelector('.sl-figure')!;
          const css = getComputedStyle(fig);
          const lum = (c: string) => {
            const [r, g, b] = c.match(/\d+(\.\d+)?/g)!.map(Number) as [number, number, number];
            return (0.2126 * r + 0.7152 * g + 0.0722 * b) / 255;
          };
          return { bg: lum(css.backgroundColor), fg: lum(css.color) };
        }, host);
        expect(colours.bg, path).toBeLessThan(0.2);
        expect(colours.fg, path).toBeGreaterThan(0.8);
        expect(s.problems).toEqual([]);
      } finally {
        await s.close();
      }
    }
  });

  it('zoom to 200 % (a 1280×720 window is 640×360 CSS px at 2 device px each): no horizontal overflow, no overlapping text', async () => {
    const s: Session = await openPage('');
    const context = await s.browser.newContext({ viewport: { width: 640, height: 360 }, deviceScaleFactor: 2 });
    try {
      const page = await context.newPage();
      for (const q of ['', '?keys=0:0,1:3,4:1,6:2&interpolation=catmull-rom&extrapolation=extrapolate&t=2&step=3']) {
        await page.goto(url(`index.html${q}`));
        await ready(page);
        const r = await page.evaluate(() => {
          const wide = [...document.querySelectorAll<HTMLElement>('.sl-figure *:not(svg *), .demo-header *')]
            .filter((e) => e.getClientRects().length > 0 && e.getBoundingClientRect().right > document.documentElement.clientWidth + 1 && !e.closest('.sl-formula, .sl-keymap'))
            .map((e) => `${e.tagName}.${e.className}`);
          return { wide, font: parseFloat(getComputedStyle(document.querySelector('.sl-figure')!).fontSize) };
        });
        expect(await page.evaluate(horizontalOverflow), q).toBeLessThanOrEqual(0);
        expect(await page.evaluate(overlappingBoxes, TEXT_BOXES), q).toEqual([]);
        expect(r.wide, q).toEqual([]);
        expect(r.font).toBeGreaterThanOrEqual(16);
      }
    } finally {
      await context.close();
      await s.close();
    }
  });
});
