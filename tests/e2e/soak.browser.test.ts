import type { CDPSession, Page } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
import { parseState } from '../../src/model/parse';
import { keysOf, splineOf, type AppState } from '../../src/model/state';
import { closeBrowser, currentUrl, hooksOf, openPage, ready } from '../support/page';
import { prng } from '../support/prng';

afterAll(closeBrowser);

/**
 * Issue 7, "Under load": 5,000 random actions in Chromium (drag keys and t with real mouse
 * events, add and remove keys with the table's buttons, switch options, step, undo/redo,
 * resize), seeded so a failure can be replayed. After every action the trace the page shows
 * (the data-trace hooks) must equal the math module's lookup for the state in the page's URL,
 * computed here in Node; no page error may happen; and the JS heap after a forced GC may not
 * grow by more than 5 MB between action 500 and action 5000.
 */
const ACTIONS = Number(process.env.SOAK_ACTIONS ?? 5000);
const SEED = Number(process.env.SOAK_SEED ?? 20240607);
const HEAP_BOUND = 5 * 1024 * 1024;

interface Shown {
  search: string;
  trace: Record<string, string>;
}

/** The address (once it holds the state shown: <html data-url="current">) and the trace. */
const shown = async (page: Page): Promise<Shown> => ({ search: new URL(await currentUrl(page)).search, trace: await hooksOf(page) });

const close = (a: number, b: number) => a === b || Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(a), Math.abs(b));

/** The page's trace against createSpline(...).lookup(t) for the state its URL holds; '' when they agree. */
function mismatch({ search, trace }: Shown): { state: AppState; problem: string } {
  const params = new URLSearchParams(search);
  const { state, errors } = parseState((n) => params.get(n));
  if (errors.length > 0) return { state, problem: `the URL does not parse: ${errors.map((e) => e.message).join('; ')}` };
  const l = splineOf(state).lookup(state.t);
  const want: Record<string, number | number[]> = { segment: l.segment, t0: l.t0, t1: l.t1, u: l.u, p: l.p, controls: [...l.controls] };
  for (const [name, value] of Object.entries(want)) {
    const got = trace[name];
    if (got === undefined) return { state, problem: `no data-trace=${name}` };
    const gots = got.split(',').map(Number);
    const wants = Array.isArray(value) ? value : [value];
    if (gots.length !== wants.length || !gots.every((g, i) => close(g, wants[i]!))) {
      return { state, problem: `${name}: page ${got}, math ${wants.join(',')}` };
    }
  }
  return { state, problem: '' };
}

async function heap(cdp: CDPSession): Promise<number> {
  await cdp.send('HeapProfiler.collectGarbage');
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = await cdp.send('Runtime.getHeapUsage');
  return usedSize;
}

describe('soak', () => {
  it(`${ACTIONS} random actions: no page error, the trace always equals the math, the heap stays bounded`, async () => {
    const s = await openPage('index.html', { width: 1280, height: 800 });
    const { page } = s;
    const cdp = await page.context().newCDPSession(page);
    const random = prng(SEED);
    const pick = <T>(xs: readonly T[]): T => xs[Math.floor(random() * xs.length)]!;
    const between = (a: number, b: number) => a + random() * (b - a);
    const counts: Record<string, number> = {};
    const heaps: [number, number][] = [];
    const times: Record<string, number> = {};
    const started = Date.now();
    let viewport = { width: 1280, height: 800 };
    try {
      await ready(page);
      // The address's writer comes with the first change (a chunk, src/demo/main.ts): one change, and its write
      // waited for, so the batches below, which read location.search right after each change, read a written one.
      await page.click('button[aria-label="Next step"]');
      expect(new URL(await currentUrl(page)).searchParams.get('step')).toBe('2');

      /** Real mouse drag from (x, y) by (dx, dy) in a few steps. */
      async function drag(x: number, y: number, dx: number, dy: number, modifier?: 'Shift'): Promise<void> {
        if (modifier) await page.keyboard.down(modifier);
        await page.mouse.move(x, y);
        await page.mouse.down();
        await page.mouse.move(x + dx / 2, y + dy / 2);
        await page.mouse.move(x + dx, y + dy);
        await page.mouse.up();
        if (modifier) await page.keyboard.up(modifier);
      }

      /** Where the plot and its key handles are on screen (handles inside the viewport only). */
      const geometry = () =>
        page.evaluate(() => {
          const bg = document.querySelector('.sl-interact-bg')!.getBoundingClientRect();
          const handles = [...document.querySelectorAll('circle.sl-key-handle')].map((c) => {
            const r = c.getBoundingClientRect();
            return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
          });
          return { bg: { left: bg.left, top: bg.top, right: bg.right, bottom: bg.bottom }, handles, w: innerWidth, h: innerHeight };
        });

      const focusCards = () => page.evaluate(() => document.querySelector<HTMLElement>('.sl-cards')!.focus());

      /** Real input events, one round trip each: mouse drags, key presses, viewport resizes. */
      const real: Record<string, () => Promise<void>> = {
        async dragKey() {
          const g = await geometry();
          const visible = g.handles.filter((h) => h.x > 0 && h.y > 0 && h.x < g.w && h.y < g.h);
          if (visible.length === 0) return real.dragT!();
          const h = pick(visible);
          const dx = Math.max(g.bg.left + 2, Math.min(g.bg.right - 2, h.x + between(-80, 80))) - h.x;
          const dy = Math.max(g.bg.top + 2, Math.min(Math.min(g.bg.bottom, g.h) - 2, h.y + between(-80, 80))) - h.y;
          await drag(h.x, h.y, dx, dy, random() < 0.2 ? 'Shift' : undefined);
        },
        async dragT() {
          const g = await geometry();
          const bottom = Math.min(g.bg.bottom, g.h) - 2;
          if (bottom <= g.bg.top + 4) return;
          const x = between(g.bg.left + 2, g.bg.right - 2);
          const y = between(g.bg.top + 2, bottom);
          await drag(x, y, Math.max(g.bg.left + 1, Math.min(g.bg.right - 1, x + between(-150, 150))) - x, 0, random() < 0.2 ? 'Shift' : undefined);
        },
        async keys() {
          const where = pick(['cards', 'cards', 'handle', 'slider'] as const);
          if (where === 'cards') {
            await focusCards();
            await page.keyboard.press(pick(['ArrowLeft', 'ArrowRight', 'Home', 'End', '[', ']', 'Shift+BracketRight', 'Control+z', 'Control+Shift+z', 'Control+y']));
          } else if (where === 'slider') {
            await page.evaluate(() => document.querySelector<HTMLInputElement>('input.sl-range')!.focus());
            await page.keyboard.press(pick(['ArrowLeft', 'ArrowRight', 'PageUp', 'PageDown']));
          } else {
            const n = await page.evaluate((r) => {
              const handles = [...document.querySelectorAll<SVGElement>('circle.sl-key-handle')];
              handles[Math.floor(r * handles.length)]?.focus();
              return handles.length;
            }, random());
            if (n > 0) await page.keyboard.press(`${random() < 0.3 ? 'Shift+' : ''}${pick(['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown'])}`);
          }
        },
        async resize() {
          viewport = { width: Math.round(between(720, 1500)), height: Math.round(between(600, 950)) };
          await page.setViewportSize(viewport);
        },
      };

      /** Actions that need no real input event, run in the page in batches (each one still checked). */
      type Op = { kind: string; r: number; text: string; flag: boolean };
      const OPS: Record<string, () => Op> = {
        add: () => ({ kind: 'add', r: random(), text: '', flag: false }),
        remove: () => ({ kind: 'remove', r: random(), text: '', flag: false }),
        option: () => {
          const which = pick(['interpolation', 'extrapolation', 'tangents']);
          const values: Record<string, string[]> = { interpolation: ['linear', 'catmull-rom'], extrapolation: ['clamp', 'extrapolate'], tangents: ['uniform', 'time-scaled'] };
          return { kind: `select:${which}`, r: random(), text: pick(values[which]!), flag: false };
        },
        preset: () => ({ kind: 'select:preset', r: random(), text: pick(['worked-example', 'catmull-rom-uniform', 'angle', 'clamp-vs-extrapolate', 'uneven-times']), flag: false }),
        cell: () => ({ kind: 'cell', r: random(), text: pick(['0', '1.5', '\u22122', '3e-1', '7', '2:', 'abc', '', '1e300', '-0.25', '10']), flag: random() < 0.5 }),
        t: () => ({ kind: 't', r: random(), text: pick(['0', '2.5', '\u22121', '4.75', '1e6', 'x', '3']), flag: false }),
        key: () => ({ kind: 'key', r: random(), text: pick(['ArrowLeft', 'ArrowRight', 'ArrowRight', 'Home', 'End', '[', ']', 'z', 'z', 'Z', 'y']), flag: random() < 0.3 }),
        keyMove: () => ({ kind: 'keyMove', r: random(), text: pick(['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'Delete']), flag: random() < 0.3 }),
      };
      const runOps = (ops: Op[]) =>
        page.evaluate((ops) => {
          const out: { search: string; trace: Record<string, string> }[] = [];
          const keydown = (target: Element, key: string, shift: boolean, ctrl = false) =>
            target.dispatchEvent(new KeyboardEvent('keydown', { key, shiftKey: shift, ctrlKey: ctrl, bubbles: true, composed: true, cancelable: true }));
          for (const op of ops) {
            if (op.kind === 'add' || op.kind === 'remove') {
              const n = document.querySelectorAll('circle.sl-key-handle').length;
              const add = [...document.querySelectorAll<HTMLButtonElement>('.sl-table button')].find((b) => b.textContent === '+ Add key');
              const removes = [...document.querySelectorAll<HTMLButtonElement>('.sl-table button.sl-remove')];
              if (op.kind === 'add' && n < 24) add?.click();
              else removes[Math.floor(op.r * removes.length)]?.click();
            } else if (op.kind.startsWith('select:')) {
              const select = document.querySelector<HTMLSelectElement>(`select[data-control="${op.kind.slice(7)}"]`)!;
              select.value = op.text;
              select.dispatchEvent(new Event('change', { bubbles: true }));
            } else if (op.kind === 'cell' || op.kind === 't') {
              const inputs = op.kind === 't'
                ? [document.querySelector<HTMLInputElement>('input[data-control="t"]')!]
                : [...document.querySelectorAll<HTMLInputElement>(`input.sl-cell[data-field="${op.flag ? 't' : 'p'}"]:not([readonly])`)];
              const input = inputs[Math.floor(op.r * inputs.length)];
              if (input) {
                input.value = op.text;
                input.dispatchEvent(new Event('input', { bubbles: true }));
              }
            } else if (op.kind === 'key') {
              const cards = document.querySelector('.sl-cards')!;
              const ctrl = op.text === 'z' || op.text === 'Z' || op.text === 'y';
              keydown(cards, op.text, op.text === 'Z' || (op.flag && !ctrl), ctrl);
            } else if (op.kind === 'keyMove') {
              const handles = [...document.querySelectorAll<SVGElement>('circle.sl-key-handle')];
              const h = handles[Math.floor(op.r * handles.length)];
              if (h) keydown(h, op.text, op.flag);
            }
            const trace: Record<string, string> = {};
            for (const node of document.querySelectorAll<HTMLElement>('.sl-figure [data-trace]')) {
              const name = node.dataset.trace!;
              if (!(name in trace)) trace[name] = node.dataset.value ?? '';
            }
            out.push({ search: location.search, trace });
          }
          return out;
        }, ops);

      const weights: [string, number][] = [
        // real input events: about a third of the actions
        ['real:dragKey', 11], ['real:dragT', 9], ['real:keys', 12], ['real:resize', 2],
        // in the page, batched
        ['add', 9], ['remove', 7], ['option', 9], ['preset', 2], ['cell', 8], ['t', 3], ['key', 18], ['keyMove', 10],
      ];
      const total = weights.reduce((a, [, w]) => a + w, 0);
      const choose = () => {
        let r = random() * total;
        for (const [name, w] of weights) if ((r -= w) < 0) return name;
        return weights[0]![0];
      };

      const check = (i: number, name: string, now: Shown) => {
        const { state, problem } = mismatch(now);
        if (problem || s.problems.length > 0) {
          throw new Error(`action ${i} (${name}, seed ${SEED}): ${problem || s.problems.join('; ')}\nstate ${now.search} (${keysOf(state).length} keys)`);
        }
      };

      let i = 0;
      let nextHeap = Math.min(500, ACTIONS);
      while (i < ACTIONS) {
        const name = choose();
        const a0 = Date.now();
        if (name.startsWith('real:')) {
          i++;
          counts[name] = (counts[name] ?? 0) + 1;
          await real[name.slice(5)]!();
          check(i, name, await shown(page));
        } else {
          // A batch of up to 10 in-page actions, each followed by a snapshot of the trace.
          const ops: Op[] = [OPS[name]!()];
          const size = Math.min(ACTIONS - i, 1 + Math.floor(random() * 10));
          while (ops.length < size) {
            const other = choose();
            if (!other.startsWith('real:')) ops.push(OPS[other]!());
          }
          const results = await runOps(ops);
          results.forEach((now, k) => {
            i++;
            counts[ops[k]!.kind] = (counts[ops[k]!.kind] ?? 0) + 1;
            check(i, ops[k]!.kind, now);
          });
        }
        times[name] = (times[name] ?? 0) + Date.now() - a0;
        if (i >= nextHeap) {
          heaps.push([i, await heap(cdp)]);
          nextHeap = nextHeap === 500 ? 1000 : nextHeap + 1000;
          if (nextHeap > ACTIONS && heaps[heaps.length - 1]![0] < ACTIONS) nextHeap = ACTIONS;
        }
      }
      const elapsed = (Date.now() - started) / 1000;
      const at500 = heaps[0]![1];
      const last = heaps[heaps.length - 1]![1];
      console.log(
        `soak: ${ACTIONS} actions in ${elapsed.toFixed(1)} s; heap after GC ${heaps.map(([i, h]) => `${i}: ${(h / 1048576).toFixed(2)} MB`).join(', ')}; ` +
          `growth 500→${ACTIONS}: ${((last - at500) / 1048576).toFixed(2)} MB; actions ${JSON.stringify(counts)}; ms ${JSON.stringify(times)}`,
      );
      expect(last - at500).toBeLessThan(HEAP_BOUND);
      expect(s.problems).toEqual([]);
    } finally {
      await cdp.detach().catch(() => undefined);
      await s.close();
    }
  }, 900_000);
});
