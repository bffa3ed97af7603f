import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, withDemo } from '../support/page';

afterAll(closeBrowser);

describe('what the figure says and how it tells things apart', () => {
  it('step 3 says which key stands in for the missing neighbour', () =>
    withDemo('?keys=0:0,2:2,5:-4&interpolation=catmull-rom&t=3&step=3', async ({ page }) => {
      // Segment 1 is the last: b2 = p2 − (p3 − p1)/6 needs p3, which keys 0..2 do not have.
      const card = await page.locator('[data-step="3"]').innerText();
      expect(card).toContain('p₃ does not exist; the end key p₂ stands in');
      await page.fill('input.sl-t-input', '1');
      await page.press('input.sl-t-input', 'Enter');
      // Segment 0 is the first: b1 = p0 + (p1 − p−1)/6 needs p−1.
      await expect.poll(() => page.locator('[data-step="3"]').innerText()).toContain('p₋₁ does not exist; the end key p₀ stands in');
    }));

  it('so do the other rules’ tangent rows: cardinal names the missing key and its stand-in', () =>
    withDemo('?keys=0:0,2:2,5:-4&interpolation=catmull-rom&tangents=cardinal&tension=0.5&t=3&step=3', async ({ page }) => {
      // Segment 1's d₂⁻ = (1 − c)(p₃ − p₁)/2 needs p₃; keys 0..2 end at p₂.
      const card = () => page.locator('[data-step="3"]').innerText();
      await expect.poll(card).toContain('p₃ does not exist; the end key p₂ stands in');
      await page.fill('input.sl-t-input', '1');
      await page.press('input.sl-t-input', 'Enter');
      await expect.poll(card).toContain('p₋₁ does not exist; the end key p₀ stands in');
    }));

  it('a negative offset is subtracted with the numbers in, as a student writes it: 2 − 1/3, not 2 + −1/3', () =>
    withDemo('?keys=0:0,2:2,5:-4&interpolation=catmull-rom&tangents=cardinal&tension=0.5&t=3&step=3', async ({ page }) => {
      // textContent: MathML's fractions lose their bar, so 1/3 reads "13".
      const rows = () => page.locator('[data-step="3"] math').evaluateAll((ms) => ms.map((m) => m.textContent));
      // Cardinal, c = ½: d₁⁺ = (1 − ½)(p₂ − p₀)/2 = −1, so b₁ = 2 + (−1)/3 = 2 − 1/3 = 5/3;
      // d₂⁻ = (1 − ½)(p₂ − p₁)/2 = −3/2 (p₂ stands in for p₃), so b₂ = −4 − (−1.5)/3 = −4 + 1.5/3 = −3.5.
      await expect.poll(rows).toContain('=2−13=53');
      expect(await rows()).toContain('=−4+1.53=−3.5');
      // Monotone, a slope in time units: m₂⁻ = −3, so b₂ = −4 − (−3)·(5 − 2)/3 = −4 + 3·(5 − 2)/3 = −1.
      await page.selectOption('select[data-control="tangents"]', 'monotone');
      await expect.poll(rows).toContain('=−4+3·(5−2)3=−1');
      for (const row of await rows()) expect(row).not.toMatch(/[+−]−/);
    }));

  it('the “Clamp vs extrapolate” preset shows both rules at t, on the plot and in step 4', () =>
    withDemo('', async ({ page }) => {
      await page.selectOption('select[data-control="preset"]', 'clamp-vs-extrapolate');
      // Keys ⟨1,1⟩ ⟨2,3⟩ ⟨3,2⟩ ⟨4,4⟩, t = 0, Catmull-Rom: b0 = 1, b1 = 1 + (3 − 1)/6 = 4/3, the end
      // slope m = 3(b1 − b0)/(2 − 1) = 1, so extrapolate gives 1 + 1·(0 − 1) = 0 and clamp holds p0 = 1.
      const other = page.locator('svg[data-plot="main"] text.sl-other-label');
      await expect.poll(() => other.textContent()).toBe('clamp gives 1');
      expect(await other.isVisible()).toBe(true);
      expect(await page.locator('svg[data-plot="main"] text.sl-result-label').textContent()).toBe('p(0) = 0');
      // textContent: MathML's innerText is in math italics (𝑝).
      const card = async () => (await page.locator('[data-step="4"]').textContent()) ?? '';
      expect(await card()).toMatch(/Clamp would hold\s*p\s*=\s*1\s*here/);
      // The other way round under clamp.
      await page.selectOption('select[data-control="extrapolation"]', 'clamp');
      await expect.poll(() => other.textContent()).toBe('extrapolate gives 0');
      expect(await page.locator('svg[data-plot="main"] text.sl-result-label').textContent()).toBe('p(0) = 1');
      await expect.poll(card).toMatch(/Extrapolate would give\s*p\s*=\s*0\s*here/);
      // Inside the keys there is one rule only: nothing beside it.
      await page.fill('input.sl-t-input', '2.5');
      await expect.poll(() => page.locator('svg[data-plot="main"] g.sl-other-rule').getAttribute('display')).toBe('none');
      expect(await card()).not.toContain('would');
    }));

  it('uniform keys’ times read as plain text, and say why they cannot be typed', () =>
    withDemo('?values=1,3,2&t0=0&dt=2&editable=1', async ({ page }) => {
      const cell = (field: string) => page.locator(`input[data-key="1"][data-field="${field}"]`);
      const style = (field: string) => cell(field).evaluate((e) => {
        const s = getComputedStyle(e);
        return { bg: s.backgroundColor, border: s.borderTopColor, readOnly: (e as HTMLInputElement).readOnly };
      });
      const t = await style('t');
      const p = await style('p');
      expect(t.readOnly).toBe(true);
      expect(p.readOnly).toBe(false);
      // No box: a transparent background and border, where the typed value has a visible one.
      expect(t.bg).toBe('rgba(0, 0, 0, 0)');
      expect(t.border).toBe('rgba(0, 0, 0, 0)');
      expect(p.border).not.toBe('rgba(0, 0, 0, 0)');
      expect(await cell('t').getAttribute('title')).toMatch(/uniform times/);
      expect(await page.locator('.sl-table-note').innerText()).toMatch(/read-only/);
    }));

  it('de Casteljau’s levels differ in shape as well as colour', () =>
    withDemo('?values=1,3,2,4,3&interpolation=catmull-rom&t=1.5&step=4&views=casteljau', async ({ page }) => {
      const looks = await page.evaluate(() => {
        const of = (sel: string) => {
          const e = document.querySelector(`svg[data-plot="main"] ${sel}`)!;
          const s = getComputedStyle(e);
          return { fill: s.fill, stroke: s.stroke, dash: s.strokeDasharray };
        };
        return {
          lines: [0, 1, 2].map((j) => of(`.sl-dc-line.is-level${j}`).dash),
          level1: of('.sl-dc-point.is-level1'),
          level2: of('.sl-dc-point.is-level2'),
        };
      });
      // Three different dash patterns for the three polygons.
      expect(new Set(looks.lines).size).toBe(3);
      // Level 1 is a ring (its fill is not its colour), level 2 a dot (filled with its colour).
      expect(looks.level1.fill).not.toBe(looks.level1.stroke);
      expect(looks.level2.fill).not.toBe(looks.level1.stroke);
      const bg = await page.evaluate(() => getComputedStyle(document.querySelector('.sl-figure')!).backgroundColor);
      expect(looks.level1.fill).toBe(bg);
      expect(looks.level2.fill).not.toBe(bg);
    }));

  it('the continuity card prints the lecture keys’ jumps as exact fractions', () =>
    withDemo('?views=continuity', async ({ page }) => {
      // Catmull-Rom on 0:0, 2:2, 5:−4. Segment 0 (h = 2): b = 0, 1/3, 8/3, 2; segment 1 (h = 3): b = 2, 4/3, −3, −4.
      // p′: 3(2 − 8/3)/2 = −1 on the left, 3(4/3 − 2)/3 = −2/3 on the right: jump 1/3.
      // p″: 6(2 − 16/3 + 1/3)/4 = −9/2 on the left, 6(−3 − 8/3 + 2)/9 = −22/9 on the right: jump 37/18.
      const join = await page.locator('[data-plot="continuity"] [data-kind="catmull-rom"] .sl-join[data-key="1"]').innerText();
      expect(join).toContain('Δp′ = 1/3');
      expect(join).toContain('Δp″ = 37/18');
      expect(join).not.toContain('≈');
    }));
});
