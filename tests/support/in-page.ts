/*
 * Functions that run inside a page, read the figure and return plain data. Each is whole in
 * itself (a browser gets its source, not its closure), so Playwright, puppeteer and WebDriver
 * can all send it: the Chromium-only helpers (page.ts) and the cross-engine ones share them.
 */

/**
 * The figure (in the document, or in `host`'s shadow root) is completely drawn: its curve has
 * a path, and neither it nor anything in it is aria-busy (a long key table builds its later rows a frame
 * after; a change waits for a scheme's code).
 */
export function figureDrawn(host: string | null): boolean {
  const figure = (host ? document.querySelector(host)?.shadowRoot : document)?.querySelector('.sl-figure');
  const drawn = Boolean(figure?.querySelector('svg[data-plot="main"] path.sl-curve')?.getAttribute('d'));
  // The figure itself is aria-busy while a change waits for a scheme's code (view/schemes.ts).
  return drawn && !figure!.matches('[aria-busy="true"]') && !figure!.querySelector('[aria-busy="true"]');
}

/** Every hook of a figure by name (the first of each name), as data-value strings. */
export function figureHooks(host: string | null): Record<string, string> {
  const root = host ? document.querySelector(host)?.shadowRoot : document;
  if (!root) throw new Error(`no shadow root on ${host}`);
  const out: Record<string, string> = {};
  for (const node of root.querySelectorAll<HTMLElement>('.sl-figure [data-trace]')) {
    const name = node.dataset.trace!;
    if (!(name in out)) out[name] = node.dataset.value ?? '';
  }
  return out;
}

/** The viewport position of an axis tick of the main plot (x: its centre left to right; y: top to bottom), or null. */
export function tickPosition({ axis, label, host }: { axis: 'x' | 'y'; label: string; host: string | null }): number | null {
  const root = host ? document.querySelector(host)?.shadowRoot : document;
  const ticks = [...(root?.querySelectorAll(`svg[data-plot="main"] g.sl-axis-${axis} g.tick`) ?? [])];
  const t = ticks.find((g) => g.textContent === label);
  if (!t) return null;
  const r = t.querySelector('line')!.getBoundingClientRect();
  return axis === 'x' ? r.left + r.width / 2 : r.top + r.height / 2;
}
