import type { Page } from 'playwright-core';
import type { InPage } from './engines/index.ts';

/*
 * The main plot's text labels and markers as the browser laid them out (a text's SVG bbox, a
 * marker's client rect, the faint squares from their path, all on screen), not as the placement
 * code meant them, and the pairs that cover each other.
 */

export interface Box { x0: number; y0: number; x1: number; y1: number; what: string }

export interface PlotBoxes { labels: Box[]; markers: Box[] }

/** What the page shows in the main plot: label boxes and marker boxes, in page pixels (run in the page, any engine). */
export const plotBoxesInPage: InPage<null, PlotBoxes> = () => {
  const svg = document.querySelector('svg[data-plot="main"]')!;
  // Up to the plot: WebKit gives a text in a display: none group (a crowded-out legend) client rects.
  const shown = (e: Element) => {
    for (let n: Element | null = e; n && n !== svg; n = n.parentElement) if (getComputedStyle(n).display === 'none') return false;
    return e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden';
  };
  const clientBox = (e: Element, what: string) => {
    const r = e.getBoundingClientRect();
    return { x0: r.left, y0: r.top, x1: r.right, y1: r.bottom, what };
  };
  // A text's own box (its glyph cells, SVG's bbox) on screen: Firefox's client rect of a text is
  // a line box half an em taller than what is painted, and would report touching lines as covering.
  const textBox = (t: SVGTextElement, what: string) => {
    const b = t.getBBox();
    const m = t.getScreenCTM()!;
    const corners = [[b.x, b.y], [b.x + b.width, b.y], [b.x, b.y + b.height], [b.x + b.width, b.y + b.height]].map(([x, y]) => new DOMPoint(x, y).matrixTransform(m));
    const xs = corners.map((c) => c.x);
    const ys = corners.map((c) => c.y);
    return { x0: Math.min(...xs), y0: Math.min(...ys), x1: Math.max(...xs), y1: Math.max(...ys), what };
  };
  const labels = [...svg.querySelectorAll('text')]
    .filter((t) => (t.textContent ?? '').trim() !== '' && shown(t) && !t.closest('.sl-axis'))
    .map((t) => textBox(t, `"${t.textContent}"`));
  const markers = [...svg.querySelectorAll('.sl-key circle, .sl-control circle, circle.sl-point, circle.sl-dc-point, circle.sl-mistake-point')]
    .filter(shown)
    .map((c) => clientBox(c, `${c.parentElement?.getAttribute('class') ?? ''} ${c.getAttribute('class') ?? 'circle'}`));
  // The faint squares are one path of `M x,y h12v12h-12z` pieces: each square's box, via the plot's screen matrix.
  const m = (svg as SVGSVGElement).getScreenCTM()!;
  for (const p of svg.querySelectorAll('.sl-tangent path.sl-ctrl')) {
    if (!shown(p)) continue;
    for (const [, x, y] of (p.getAttribute('d') ?? '').matchAll(/M(-?[\d.]+),(-?[\d.]+)h12/g)) {
      // Plot units to page px: Present mode draws the plot `m.a` times bigger.
      const X = Number(x) * m.a + m.e;
      const Y = Number(y) * m.d + m.f;
      markers.push({ x0: X, y0: Y, x1: X + 12 * m.a, y1: Y + 12 * m.d, what: 'faint square' });
    }
  }
  // The straight dashed lines outside the keys (clamp, extrapolate; a cycle's repeated curve is not one):
  // a label on one reads as "p₂ = = =". Points every 4 px along the path, as the browser measures it.
  for (const p of svg.querySelectorAll<SVGPathElement>('g.sl-outside path.sl-outside-line')) {
    if (!shown(p) || !/^M[^A-Za-z]*L[^A-Za-z]*$/.test(p.getAttribute('d') ?? '')) continue;
    const ctm = p.getScreenCTM()!;
    const length = p.getTotalLength();
    for (let s = 0; s <= length; s += 4) {
      const q = new DOMPoint(p.getPointAtLength(s).x, p.getPointAtLength(s).y).matrixTransform(ctm);
      markers.push({ x0: q.x - 2, y0: q.y - 2, x1: q.x + 2, y1: q.y + 2, what: 'the line outside the keys' });
    }
  }
  return { labels, markers };
};

export const plotBoxes = (page: Page): Promise<PlotBoxes> => page.evaluate(plotBoxesInPage, null);

/** Overlap of two boxes, each shrunk by 1 px (antialiased edges touching is not covering). */
const covers = (a: Box, b: Box) => Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0) > 2 && Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0) > 2;

export function collisions({ labels, markers }: PlotBoxes): string[] {
  const out: string[] = [];
  labels.forEach((a, i) => {
    for (const b of labels.slice(i + 1)) if (covers(a, b)) out.push(`${a.what} × ${b.what}`);
    for (const b of markers) if (covers(a, b)) out.push(`${a.what} × ${b.what}`);
  });
  return out;
}

