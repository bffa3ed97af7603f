import type { Page } from 'playwright-core';

/** Page coordinates of an axis tick, read from the drawn axis (so tests follow the real scales). */
export async function tick(page: Page, axis: 'x' | 'y', label: string): Promise<number> {
  const pos = await page.evaluate(
    ({ axis, label }) => {
      const ticks = [...document.querySelectorAll(`svg[data-plot="main"] g.sl-axis-${axis} g.tick`)];
      const t = ticks.find((g) => g.textContent === label);
      if (!t) return null;
      const r = t.querySelector('line')!.getBoundingClientRect();
      return axis === 'x' ? r.left + r.width / 2 : r.top + r.height / 2;
    },
    { axis, label },
  );
  if (pos === null) throw new Error(`no ${axis} tick ${label}`);
  return pos;
}
