import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { PRESETS } from '../../src/model/presets.ts';
import { createSpline, type Key } from '../../src/spline/index.ts';
import { type Engine, type EnginePage, launchEngine, poll, selectedEngines } from '../support/engines/index.ts';
import { centre, click, currentStep, currentUrl, drag, hooks, ready, tabTo, tick, withFigurePage } from '../support/engines/figure.ts';
import { AXE_SOURCE, axeSerious } from '../support/axe.ts';
import { WORKED_QUERY } from '../support/lecture.ts';

/*
 * A lecturer's and a student's journeys through the demo, in every engine (BROWSER picks them),
 * with real pointer and keyboard input. The numbers are the lecture's, worked by hand; after a
 * drag they are also checked against the math module's own lookup, run here in Node.
 */

const DESKTOP = { width: 1280, height: 720 };

/** The keys and t the address holds, as the math module takes them. */
function stateOf(address: URL): { keys: Key[]; t: number } {
  const keys = address.searchParams.get('keys')!.split(',').map((pair) => {
    const [t, p] = pair.split(':').map(Number);
    return { t: t!, p: p! };
  });
  return { keys, t: Number(address.searchParams.get('t') ?? 3) };
}

/** The hooks of step 1 to 4 must be the lookup of `keys` at `t`, as createSpline computes it in Node. */
function expectLookup(shown: Record<string, string>, keys: Key[], t: number): void {
  const lookup = createSpline(keys, { interpolation: 'linear', extrapolation: 'clamp' }).lookup(t);
  expect(Number(shown.segment)).toBe(lookup.segment);
  expect(Number(shown.t0)).toBe(lookup.t0);
  expect(Number(shown.t1)).toBe(lookup.t1);
  expect(Number(shown.u)).toBeCloseTo(lookup.u, 12);
  expect(shown.controls!.split(',').map(Number)).toEqual([...lookup.controls]);
  expect(Number(shown.p)).toBeCloseTo(lookup.p, 12);
}

const tField = 'input[data-control="t"]';

/**
 * In the page: keep each file the page offers (the Blob behind its object URL) instead of
 * downloading it, so a test can read the export in any engine without a download folder.
 */
function keepDownloads(): null {
  const w = window as unknown as { kept: { name: string; blob: Blob }[] };
  w.kept = [];
  const blobs = new Map<string, Blob>();
  const create = URL.createObjectURL.bind(URL);
  URL.createObjectURL = (blob: Blob | MediaSource) => {
    const address = create(blob);
    if (blob instanceof Blob) blobs.set(address, blob);
    return address;
  };
  document.addEventListener(
    'click',
    (e) => {
      const a = e.target;
      if (!(a instanceof HTMLAnchorElement) || !a.download) return;
      e.preventDefault();
      const blob = blobs.get(a.href);
      if (blob) w.kept.push({ name: a.download, blob });
    },
    true,
  );
  return null;
}

const cell = (key: number, field: 't' | 'p') => `input[data-key="${key}"][data-field="${field}"]`;

for (const name of selectedEngines()) {
  describe(`the demo in ${name}`, () => {
    let engine: Engine;
    beforeAll(async () => {
      engine = await launchEngine(name);
    });
    afterAll(() => engine?.quit());

    /** `body` on the demo at `path`; the page must report no problem. */
    const withDemo = (path: string, body: (page: EnginePage) => Promise<void>) => withFigurePage(engine, path, DESKTOP, body);

    it('reports what goes wrong in the page: a console error, a CSP violation, an error event (so the checks below can fail)', async () => {
      const page = await engine.open('index.html', DESKTOP);
      try {
        await ready(page);
        await page.evaluate(() => {
          console.error('probe: console');
          // Another origin, which img-src 'self' refuses.
          const img = document.createElement('img');
          img.src = 'http://127.0.0.2/probe.png';
          document.body.append(img);
          dispatchEvent(new ErrorEvent('error', { message: 'probe: event' }));
          return null;
        }, null);
        // Protocol events arrive on their own schedule: poll until all three are in.
        const expected = [/console: probe: console/, /CSP violation: img-src/, /error: probe: event/];
        await poll('a console error, a CSP violation and an error event', async () => {
          const problems = (await page.problems()).join('\n');
          return expected.every((e) => e.test(problems));
        });
      } finally {
        await page.close();
      }
    });

    it('opens on the worked example: t = 3 in segment 1 = [2, 5], u = 1/3, control points 2, −4, p = 0', () =>
      withDemo('index.html', async (page) => {
        const h = await hooks(page);
        expect(h.segment).toBe('1');
        expect(h.t0).toBe('2');
        expect(h.t1).toBe('5');
        expect(Number(h.u)).toBe(1 / 3);
        expect(h.controls).toBe('2,-4');
        expect(h.p).toBe('0');
        expect(await currentStep(page)).toBe('1');
      }));

    it('steps through all four steps with the buttons, then with ← and →', () =>
      withDemo('index.html', async (page) => {
        const seen = [await currentStep(page)];
        for (let k = 0; k < 3; k++) {
          await click(page, 'button[aria-label="Next step"]');
          seen.push(await currentStep(page));
        }
        await click(page, 'button[aria-label="Previous step"]');
        seen.push(await currentStep(page));
        expect(seen).toEqual(['1', '2', '3', '4', '3']);
        // A click on a card's text (not its heading) focuses the list, where ← and → step.
        await click(page, '[data-step="1"] .sl-card-result');
        const keys: string[] = [];
        for (const key of ['ArrowLeft', 'ArrowLeft', 'ArrowLeft', 'ArrowRight', 'ArrowRight', 'ArrowRight']) {
          await page.press(key);
          keys.push((await currentStep(page))!);
        }
        expect(keys).toEqual(['2', '1', '1', '2', '3', '4']);
        expect((await currentUrl(page)).searchParams.get('step')).toBe('4');
      }));

    it('dragging t from 3 to 4, then key 2 from ⟨5, −4⟩ up to p = −2: u = 2/3, p = 2 + (−2 − 2)·2/3 = −2/3, as createSpline says', () =>
      withDemo('index.html', async (page) => {
        const y0 = await tick(page, 'y', '0');
        await drag(page, { x: await tick(page, 'x', '3'), y: y0 - 40 }, { x: await tick(page, 'x', '4'), y: y0 - 40 });
        let shown = await hooks(page);
        expect(Number(shown.u)).toBeCloseTo(2 / 3, 12);
        expect(Number(shown.p)).toBeCloseTo(-2, 12);
        let state = stateOf(await currentUrl(page));
        expect(state.t).toBe(4);
        expectLookup(shown, state.keys, state.t);

        const handle = centre(await page.rect('circle.sl-key-handle:nth-of-type(3)'));
        await drag(page, handle, { x: handle.x, y: await tick(page, 'y', '−2') });
        shown = await hooks(page);
        expect(shown.controls).toBe('2,-2');
        expect(Number(shown.p)).toBeCloseTo(-2 / 3, 12);
        state = stateOf(await currentUrl(page));
        expect(state.keys).toEqual([{ t: 0, p: 0 }, { t: 2, p: 2 }, { t: 5, p: -2 }]);
        expectLookup(shown, state.keys, state.t);
      }));

    it('a key tabbed to moves with the arrow keys: key 1 to ⟨2.1, 1⟩ gives u = 0.9/2.9 = 9/29, p = 1 − 5·9/29 = −16/29', () =>
      withDemo('index.html', async (page) => {
        await tabTo(page, '.sl-skip');
        await page.press('Enter'); // "Skip to the plot's keys": key 0
        await page.press('Tab'); // key 1
        await page.press('Shift+ArrowDown'); // p 2 → 1
        await page.press('ArrowRight'); // t 2 → 2.1
        const state = stateOf(await currentUrl(page));
        expect(state.keys).toEqual([{ t: 0, p: 0 }, { t: 2.1, p: 1 }, { t: 5, p: -4 }]);
        const shown = await hooks(page);
        expect(Number(shown.u)).toBeCloseTo(9 / 29, 12);
        expect(Number(shown.p)).toBeCloseTo(-16 / 29, 12);
        expectLookup(shown, state.keys, state.t);
        expect(await currentStep(page)).toBe('1'); // the arrows moved the key, not the step
      }));

    it('a bad entry in the key table keeps the text as typed, names the key, and changes nothing until fixed', () =>
      withDemo('index.html', async (page) => {
        // The table is below the fold: Tab reaches the cell and scrolls it into view.
        await tabTo(page, cell(1, 't'), 60);
        await page.press('End');
        await page.type('x');
        await page.waitFor('the bad entry to be marked', (sel) => document.querySelector(sel)?.getAttribute('aria-invalid') === 'true', cell(1, 't'));
        const shown = await page.evaluate(
          (sel) => ({
            text: document.querySelector<HTMLInputElement>(sel)!.value,
            alert: document.querySelector('.sl-figure [role="alert"]')?.textContent ?? '',
            under: document.querySelector(sel)!.closest('td')!.querySelector('.sl-cell-error')?.textContent ?? '',
          }),
          cell(1, 't'),
        );
        expect(shown.text).toBe('2x');
        expect(shown.alert).toContain('key 1');
        expect(shown.under).toContain('key 1');
        expect((await hooks(page)).p).toBe('0');
        await page.press('Backspace');
        await page.waitFor('the entry to be good again', (sel) => document.querySelector(sel)?.getAttribute('aria-invalid') === 'false', cell(1, 't'));
        expect(await page.evaluate(() => document.querySelector('.sl-figure [role="alert"]')?.textContent ?? '', null)).toBe('');
      }));

    it('the Catmull-Rom preset: values 1, 3, 2, 4, 3, t = 1.5, step 3: b = 3, 19/6, 11/6, 2 and p = 5/2', () =>
      withDemo('index.html', async (page) => {
        const preset = PRESETS.find((p) => p.id === 'catmull-rom-uniform')!;
        await tabTo(page, 'select[data-control="preset"]');
        // The menu lists a prompt, then the presets in order: two down is the second preset.
        expect(PRESETS.indexOf(preset)).toBe(1);
        await page.press('ArrowDown');
        await page.press('ArrowDown');
        await page.waitFor('the preset to load', () => document.querySelector('[data-trace="segment"]')?.getAttribute('data-value') === '1' && location.search.includes('catmull-rom'), null);
        const shown = await hooks(page);
        expect(Number(shown.u)).toBe(0.5);
        const [b0, b1, b2, b3] = shown.controls!.split(',').map(Number);
        expect(b0).toBe(3);
        expect(b1).toBeCloseTo(19 / 6, 12);
        expect(b2).toBeCloseTo(11 / 6, 12);
        expect(b3).toBe(2);
        expect(Number(shown.p)).toBeCloseTo(5 / 2, 12);
        expect(await currentStep(page)).toBe('3');
      }));

    it('undo and redo: Ctrl+Z takes back a t drag, Ctrl+Shift+Z and the Redo button bring it again', () =>
      withDemo(`index.html?${WORKED_QUERY}`, async (page) => {
        const y0 = await tick(page, 'y', '0');
        await drag(page, { x: await tick(page, 'x', '3'), y: y0 - 40 }, { x: await tick(page, 'x', '4'), y: y0 - 40 });
        expect(Number((await hooks(page)).p)).toBeCloseTo(-2, 12);
        await page.press('Control+z');
        expect((await hooks(page)).p).toBe('0');
        await page.press('Control+Shift+z');
        expect(Number((await hooks(page)).p)).toBeCloseTo(-2, 12);
        await click(page, 'button[data-control="undo"]');
        expect((await hooks(page)).p).toBe('0');
        await click(page, 'button[data-control="redo"]');
        expect(Number((await hooks(page)).p)).toBeCloseTo(-2, 12);
        expect(await page.evaluate((sel) => document.querySelector<HTMLInputElement>(sel)!.value, tField)).toBe('4');
      }));

    it('the SVG button exports the plot with its colours inlined and no class names', () =>
      withDemo('index.html', async (page) => {
        await page.evaluate(keepDownloads, null);
        await click(page, 'button[data-control="export-svg"]');
        await page.waitFor('the SVG file', () => (window as unknown as { kept: unknown[] }).kept.length > 0, null);
        const file = await page.evaluate(async () => {
          const { name, blob } = (window as unknown as { kept: { name: string; blob: Blob }[] }).kept[0]!;
          return { name, type: blob.type, text: await blob.text() };
        }, null);
        expect(file.name).toBe('spline-lookup.svg');
        expect(file.type).toBe('image/svg+xml');
        expect(file.text).toContain('<svg');
        // The curve's colour, #0072b2, written into the file rather than left to a stylesheet.
        expect(file.text).toMatch(/stroke="rgb\(0, 114, 178\)"/);
        expect(file.text).not.toContain('class=');
      }));

    it('axe-core finds no serious or critical violation on the worked example or the Catmull-Rom preset', async () => {
      for (const preset of ['', '?keys=0:0,1:3,4:1,6:2&interpolation=catmull-rom&extrapolation=extrapolate&t=2&step=3']) {
        await withDemo(`index.html${preset}`, async (page) => {
          await page.addScript(AXE_SOURCE);
          const bad = await page.evaluate(axeSerious, null);
          expect(bad, JSON.stringify(bad, null, 1)).toEqual([]);
        });
      }
    });
  });
}
