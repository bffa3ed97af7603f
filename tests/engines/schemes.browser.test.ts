import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type Engine, type EnginePage, launchEngine, selectedEngines } from '../support/engines/index.ts';
import { centre, currentUrl, drag, hooks, ready, tick, withFigurePage } from '../support/engines/figure.ts';
import { createSpline, type Key } from '../../src/spline/index.ts';
import { AXE_SOURCE, axeSerious } from '../support/axe.ts';
import { SCREENSHOTS } from '../support/page.ts';

/*
 * Issue 15's schemes in the figure, in every engine (BROWSER picks them), with real input: the
 * natural spline, the B-spline, the cycles; each card and plot layer copes with each.
 */

const DESKTOP = { width: 1280, height: 720 };
const PHONE = { width: 390, height: 844 };

/** Every scheme and cycle on the same keys, t inside and outside them. */
const WALKS = [
  { name: 'natural', query: 'keys=0:0,2:2,5:-4&interpolation=natural&t=3&views=derivative,second-derivative,continuity,casteljau,matrix' },
  { name: 'natural-not-a-knot', query: 'keys=0:0,1:2,3:1,4:3,6:0&interpolation=natural&ends=not-a-knot&t=3.5' },
  { name: 'natural-periodic', query: 'keys=0:0,1:2,3:1,4:0&interpolation=natural&ends=periodic&extrapolation=loop&t=5.5' },
  { name: 'b-spline', query: 'keys=0:0,1:3,3:1,4:4&interpolation=b-spline&t=1.5&views=derivative,second-derivative,continuity,casteljau,matrix' },
  { name: 'catmull-rom-closed', query: 'keys=0:0,1:2,2:-1,3:0&interpolation=catmull-rom&ends=closed&extrapolation=loop&t=4.5' },
  { name: 'loop', query: 'keys=0:0,2:2,5:-4&interpolation=catmull-rom&extrapolation=loop&t=8' },
  { name: 'ping-pong', query: 'keys=0:0,2:2,5:-4&interpolation=linear&extrapolation=ping-pong&t=8' },
  { name: 'cycle-offset', query: 'keys=0:0,2:2,5:-4&interpolation=natural&extrapolation=cycle-offset&t=-2&views=derivative,continuity,matrix' },
] as const;

/** Text a card or a label must never show. */
function badText(): string[] {
  const text = document.body.innerText + [...document.querySelectorAll('svg text')].map((t) => t.textContent).join(' ');
  return ['NaN', 'undefined', 'Infinity', 'null'].filter((w) => text.includes(w));
}

for (const name of selectedEngines()) {
  describe(`issue 15's schemes in ${name}`, () => {
    let engine: Engine;
    beforeAll(async () => {
      engine = await launchEngine(name);
    });
    afterAll(() => engine?.quit());

    const withDemo = (query: string, size: { width: number; height: number }, body: (page: EnginePage) => Promise<void>) =>
      withFigurePage(engine, `index.html?${query}`, size, body);

    it('natural, the lecture’s keys at step 3: the system A·m = r, its slopes and b0…b3 as worked by hand, p(3) = 1', () =>
      withDemo('keys=0:0,2:2,5:-4&interpolation=natural&t=3&step=3', DESKTOP, async (page) => {
        // h = 2, 3; δ = 1, −2. Natural end rows 2m₀ + m₁ = 3δ₀ and m₁ + 2m₂ = 3δ₁; the inner row
        // h₁m₀ + 2(h₀ + h₁)m₁ + h₀m₂ = 3(h₁δ₀ + h₀δ₁) is 3m₀ + 10m₁ + 2m₂ = −3.
        const system = await page.evaluate(() => {
          const table = document.querySelector<HTMLElement>('[data-step="3"] [data-trace="system"]');
          return table ? { matrix: JSON.parse(table.dataset.systemMatrix!) as number[][], rhs: JSON.parse(table.dataset.systemRhs!) as number[] } : null;
        }, null);
        expect(system).toEqual({ matrix: [[2, 1, 0], [3, 10, 2], [0, 1, 2]], rhs: [3, -3, -6] });
        const h = await hooks(page);
        // m₀ = 8/5 from 2m₀ + m₁ = 3 and the rest; m₁ = 3 − 16/5 = −1/5; m₂ = (−6 + 1/5)/2 = −29/10.
        expect(h.slopes!.split(',').map(Number)).toEqual([8 / 5, -1 / 5, -29 / 10]);
        // Segment 1 = [2, 5], h = 3: b1 = 2 + (3/3)(−1/5) = 9/5, b2 = −4 − (3/3)(−29/10) = −11/10.
        expect(h.controls).toBe('2,1.8,-1.1,-4');
        // u = 1/3: (8/27)·2 + (4/9)·(9/5) + (2/9)·(−11/10) + (1/27)·(−4) = 4/9 + 5/9 = 1.
        expect(Number(h.p)).toBe(1);
      }));

    it('b-spline on uneven keys: step 2 solves t(u) = t, its table ends on the u an independent bisection finds', () =>
      withDemo('keys=0:0,1:3,3:1,4:4&interpolation=b-spline&t=1.5&step=2', DESKTOP, async (page) => {
        // Segment 2's de Boor times 0, 1, 3, 4 give time's Bezier points 7/6, 5/3, 7/3, 17/6 (the
        // (1,4,1)/6, (2,1)/3, (1,2)/3, (1,4,1)/6 rule), not evenly spaced: t(u) is a cubic.
        const a = [7 / 6, 5 / 3, 7 / 3, 17 / 6];
        const tOf = (u: number) => (1 - u) ** 3 * a[0]! + 3 * u * (1 - u) ** 2 * a[1]! + 3 * u * u * (1 - u) * a[2]! + u ** 3 * a[3]!;
        let lo = 0;
        let hi = 1;
        for (let k = 0; k < 60; k++) [lo, hi] = tOf((lo + hi) / 2) < 1.5 ? [(lo + hi) / 2, hi] : [lo, (lo + hi) / 2];
        const rows = await page.evaluate(() => [...document.querySelectorAll<HTMLElement>('[data-step="2"] [data-solve-step]')].map((r) => ({ u: Number(r.dataset.u), residual: Number(r.dataset.residual) })), null);
        // The linear guess first: (1.5 − 7/6)/(17/6 − 7/6) = 1/5.
        expect(rows[0]!.u).toBeCloseTo(0.2, 15);
        expect(rows.length).toBeGreaterThan(2);
        expect(Math.abs(rows.at(-1)!.residual)).toBeLessThan(1e-9);
        const h = await hooks(page);
        expect(Number(h.u)).toBeCloseTo(lo, 10);
        // The plot's u ruler mark sits under the t line (t(u) = 1.5), not at a + (b − a)·u.
        const [mark, line] = await page.evaluate(() => [document.querySelector('.sl-ruler-mark')!.getBoundingClientRect(), document.querySelector('.sl-tline')!.getBoundingClientRect()].map((r) => r.x + r.width / 2), null);
        expect(Math.abs(mark! - line!)).toBeLessThan(1.5);
      }));

    it('b-spline: the keys are drawn as a control polygon and the plot says the curve misses the inner keys', () =>
      withDemo('keys=0:0,1:3,3:1,4:4&interpolation=b-spline&t=1.5&step=3', DESKTOP, async (page) => {
        const seen = await page.evaluate(() => ({
          polygon: document.querySelector('path.sl-de-boor')?.getAttribute('d')?.split(/[ML]/).filter(Boolean).length ?? 0,
          note: document.querySelector('[data-note="b-spline"]')?.textContent ?? '',
          card: document.querySelector('[data-step="3"]')?.textContent ?? '',
        }), null);
        expect(seen.polygon).toBe(4);
        expect(seen.note).toContain('does not pass through the inner keys');
        // b0 = (p₀ + 4p₁ + p₂)/6 = (0 + 12 + 1)/6 = 13/6, not key 1's 3.
        expect(seen.card).toContain('b₀ = 13/6 is not p₁ = 3');
      }));

    it('loop: step 1 shows the wrap with its numbers and the other steps run at the wrapped time', () =>
      withDemo('keys=0:0,2:2,5:-4&interpolation=catmull-rom&extrapolation=loop&t=8&step=1', DESKTOP, async (page) => {
        // T = 5 − 0 = 5, k = ⌊(8 − 0)/5⌋ = 1, t′ = 0 + (8 − 0 − 1·5) = 3: segment 1 = [2, 5], u = 1/3.
        const h = await hooks(page);
        expect([h['cycle-k'], h.wrapped, h.segment, h.t0, h.t1]).toEqual(['1', '3', '1', '2', '5']);
        expect(Number(h.u)).toBe(1 / 3);
        // The lecture's Catmull-Rom on segment 1: b1 = 2 + (−4 − 0)/6 = 4/3, b2 = −4 − (−4 − 2)/6 = −3;
        // p = (8/27)·2 + (4/9)·(4/3) + (2/9)·(−3) + (1/27)·(−4) = 10/27.
        expect(Number(h.p)).toBeCloseTo(10 / 27, 15);
        const card = await page.evaluate(() => document.querySelector('[data-step="1"]')!.textContent!, null);
        expect(card).toContain('loop');
      }));

    it('natural: dragging key 2 shades every segment and says how far the farthest one moved', () =>
      withDemo('keys=0:0,1:2,2:1,3:3,4:0,5:1&interpolation=natural&t=0.5', DESKTOP, async (page) => {
        const key = centre(await page.rect('circle.sl-key-handle:nth-of-type(3)'));
        await drag(page, key, { x: key.x, y: await tick(page, 'y', '2') });
        const address = await currentUrl(page);
        const keys: Key[] = address.searchParams.get('keys')!.split(',').map((pair) => {
          const [t, p] = pair.split(':').map(Number);
          return { t: t!, p: p! };
        });
        expect(keys.map((k) => k.t)).toEqual([0, 1, 2, 3, 4, 5]);
        expect(keys[2]!.p).toBeGreaterThan(1.5);
        const shown = await page.evaluate(() => {
          const g = document.querySelector<SVGGElement>('.sl-layer-changed')!;
          return { segments: g.dataset.changedSegments ?? g.getAttribute('data-changed-segments'), by: Number(g.getAttribute('data-farthest-move')), rects: g.querySelectorAll('rect.sl-changed').length, note: g.textContent };
        }, null);
        // A natural spline is global: all five segments move, even segment 4, two keys away.
        expect(shown.segments).toBe('0,1,2,3,4');
        expect(shown.rects).toBe(5);
        // How far segment 4 moved, from the math module in Node: the old and new splines at 17 times.
        const before = createSpline([0, 2, 1, 3, 0, 1].map((p, t) => ({ t, p })), { interpolation: 'natural' });
        const after = createSpline(keys, { interpolation: 'natural' });
        const by = Math.max(...Array.from({ length: 17 }, (_, s) => Math.abs(after.evaluate(4 + s / 16) - before.evaluate(4 + s / 16))));
        expect(by).toBeGreaterThan(0.01);
        expect(shown.by).toBeCloseTo(by, 12);
        expect(shown.note).toContain('the farthest (segment 4)');
      }));

    it('views=matrix: the hooks hold M and g, M·g gives the segment’s power form, whose value at u is p', () =>
      withDemo('keys=0:1,1:3,2:2,3:4,4:3&interpolation=catmull-rom&t=1.5&views=matrix', DESKTOP, async (page) => {
        await page.waitFor('the matrix view', () => Boolean(document.querySelector('.sl-matrix-view[data-basis-matrix]')), null);
        const read = () => {
          const view = document.querySelector<HTMLElement>('.sl-matrix-view')!;
          return { m: JSON.parse(view.dataset.basisMatrix!) as number[], g: JSON.parse(view.dataset.geometry!) as number[], basis: JSON.parse(view.dataset.basisValues!) as number[] };
        };
        const { m, g, basis } = await page.evaluate(read, null);
        // The textbook Catmull-Rom matrix, typed in: ½·[[0,2,0,0],[−1,0,1,0],[2,−5,4,−1],[−1,3,−3,1]].
        expect(m).toEqual([0, 1, 0, 0, -0.5, 0, 0.5, 0, 1, -2.5, 2, -0.5, -0.5, 1.5, -1.5, 0.5]);
        // Segment 1 reads its neighbours p₀ … p₃.
        expect(g).toEqual([1, 3, 2, 4]);
        const c = [0, 1, 2, 3].map((r) => [0, 1, 2, 3].reduce((s, k) => s + m[4 * r + k]! * g[k]!, 0));
        const h = await hooks(page);
        const u = Number(h.u);
        expect(u).toBe(0.5);
        // c₀ + c₁u + c₂u² + c₃u³ at u = ½ is the Bezier of step 3's control points there, and p.
        const b = h.controls!.split(',').map(Number);
        const bezier = (1 - u) ** 3 * b[0]! + 3 * u * (1 - u) ** 2 * b[1]! + 3 * u * u * (1 - u) * b[2]! + u ** 3 * b[3]!;
        expect(c[0]! + c[1]! * u + c[2]! * u * u + c[3]! * u ** 3).toBeCloseTo(bezier, 12);
        expect(bezier).toBeCloseTo(Number(h.p), 12);
        // b = C·g is step 3's control points: b1 = 3 + (2 − 1)/6 = 19/6, b2 = 2 − (4 − 3)/6 = 11/6.
        expect(b).toEqual([3, 19 / 6, 11 / 6, 2]);
        // The basis functions at u weigh g to p, and sum to 1.
        expect(basis.reduce((s, w, k) => s + w * g[k]!, 0)).toBeCloseTo(Number(h.p), 12);
        expect(basis.reduce((s, w) => s + w, 0)).toBeCloseTo(1, 12);
        await page.addScript(AXE_SOURCE);
        expect(await page.evaluate(axeSerious, null)).toEqual([]);
        await page.evaluate(() => {
          document.querySelector('.sl-matrix-view')!.scrollIntoView();
          return null;
        }, null);
        await page.screenshot(join(SCREENSHOTS, 'schemes', `${name}-desktop-matrix-view.png`));
      }));

    it('compare (the summary slide): a curve and a legend entry per scheme, and the table at t worked by hand', () =>
      withDemo('keys=0:0,1:2,2:1,3:3,4:0,5:1&interpolation=catmull-rom&t=1.5&compare=linear,catmull-rom,natural,b-spline,monotone', DESKTOP, async (page) => {
        await page.waitFor('the compare table', () => document.querySelectorAll('[data-trace="compare"] tbody tr').length === 5, null);
        const seen = await page.evaluate(() => ({
          curves: [...document.querySelectorAll<SVGPathElement>('.sl-compare-curve')].map((p) => ({ entry: p.dataset.entry, dash: p.getAttribute('stroke-dasharray') })),
          legend: [...document.querySelectorAll<HTMLElement>('.sl-compare-item')].map((li) => li.textContent!.trim()),
          rows: Object.fromEntries([...document.querySelectorAll<HTMLElement>('[data-trace="compare"] tbody tr')].map((tr) => [tr.dataset.entry!, Object.fromEntries([...tr.querySelectorAll<HTMLElement>('td')].map((td) => [td.dataset.field!, td.dataset.value!]))])),
        }), null);
        expect(seen.curves.map((c) => c.entry)).toEqual(['linear', 'catmull-rom', 'natural', 'b-spline', 'monotone']);
        // Five different dash patterns (the first solid), so the curves differ without colour.
        expect(new Set(seen.curves.map((c) => c.dash)).size).toBe(5);
        expect(seen.legend).toEqual(['Linear', 'Catmull-Rom (lecture)', 'Natural (C2)', 'B-spline', 'Monotone']);
        // Linear on [1, 2] from 2 to 1: p(1.5) = 1.5, dp/dt = −1, d²p/dt² = 0; C0; through the keys; key 3 moves 2 of 5.
        expect(seen.rows.linear).toEqual({ p: '1.5', dp: '-1', d2p: '0', order: 'C0', interpolates: 'true', local: '2', overshoot: '0' });
        // The lecture's Catmull-Rom on segment 1 (keys 0, 2, 1, 3): b1 = 2 + (1 − 0)/6 = 13/6,
        // b2 = 1 − (3 − 2)/6 = 5/6; at u = ½, p = (2 + 3·13/6 + 3·5/6 + 1)/8 = 12/8 = 1.5.
        expect(Number(seen.rows['catmull-rom']!.p)).toBeCloseTo(1.5, 12);
        expect([seen.rows['catmull-rom']!.order, seen.rows.natural!.order, seen.rows['b-spline']!.order]).toEqual(['C1', 'C2', 'C2']);
        expect([seen.rows.natural!.local, seen.rows['catmull-rom']!.local]).toEqual(['5', '4']);
        expect(seen.rows['b-spline']!.interpolates).toBe('false');
        await page.addScript(AXE_SOURCE);
        expect(await page.evaluate(axeSerious, null)).toEqual([]);
        await page.screenshot(join(SCREENSHOTS, 'schemes', `${name}-desktop-summary-slide.png`));
      }));

    it('the overshoot lab: Catmull-Rom’s overshoot of about 20/27 is marked on the plot, monotone and auto-clamped have none', () =>
      withDemo('keys=0:0,1:0,2:10,3:10&interpolation=catmull-rom&t=0.75&compare=catmull-rom,monotone,auto-clamped', DESKTOP, async (page) => {
        await page.waitFor('the compare table', () => document.querySelectorAll('[data-trace="compare"] tbody tr').length === 3, null);
        const marks = await page.evaluate(() => [...document.querySelectorAll<SVGGElement>('.sl-overshoot')].map((g) => ({ entry: g.dataset.entry, amount: Number(g.dataset.overshoot), text: g.textContent })), null);
        // Segment 0: b = 0, 0, −10/6, 0, so p(u) = −5u²(1 − u), least −20/27 at u = 2/3 (sampled: within 1e-3).
        expect(marks.map((m) => m.entry)).toEqual(['catmull-rom']);
        expect(marks[0]!.amount).toBeCloseTo(20 / 27, 3);
        expect(marks[0]!.text).toContain('overshoot 0.74');
        // Its label was placed after the plot's own: it covers none of them.
        const covered = await page.evaluate(() => {
          const svg = document.querySelector('svg[data-plot="main"]')!;
          const label = svg.querySelector('.sl-overshoot text')!.getBoundingClientRect();
          return [...svg.querySelectorAll('text')].filter((t) => !t.closest('.sl-overshoot') && t.textContent && t.getClientRects().length > 0)
            .filter((t) => {
              const r = t.getBoundingClientRect();
              return Math.min(r.right, label.right) - Math.max(r.left, label.left) > 1 && Math.min(r.bottom, label.bottom) - Math.max(r.top, label.top) > 1;
            }).map((t) => t.textContent);
        }, null);
        expect(covered).toEqual([]);
        const overshoots = await page.evaluate(() => [...document.querySelectorAll<HTMLElement>('[data-trace="compare"] td[data-field="overshoot"]')].map((td) => Number(td.dataset.value)), null);
        expect(overshoots.slice(1)).toEqual([0, 0]);
        await page.screenshot(join(SCREENSHOTS, 'schemes', `${name}-desktop-overshoot-lab.png`));
      }));

    for (const walk of WALKS) {
      for (const [sizeName, size] of [['desktop', DESKTOP], ['phone', PHONE]] as const) {
        it(`${walk.name} (${sizeName}): all four steps draw, with no NaN on a card or the plot`, () =>
          withDemo(walk.query, size, async (page) => {
            for (const step of [1, 2, 3, 4]) {
              await page.goto(`index.html?${walk.query}&step=${step}`);
              await ready(page);
              expect(await page.evaluate(badText, null)).toEqual([]);
              expect(Number((await hooks(page)).p)).not.toBeNaN();
              await page.screenshot(join(SCREENSHOTS, 'schemes', `${name}-${sizeName}-${walk.name}-step-${step}.png`));
            }
            await page.addScript(AXE_SOURCE);
            expect(await page.evaluate(axeSerious, null)).toEqual([]);
          }));
      }
    }
  });
}
