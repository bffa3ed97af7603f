/*
 * Layout checks that run inside a page (each function whole in itself, so any engine can be sent
 * it): a page a lecturer would put on a projector or a student opens on a phone has no sideways
 * scrolling, no text over other text, and no scrollbar squeezed into a step card.
 */

/** The boxes that hold the demo's text and controls: none may overlap another. */
export const TEXT_BOXES =
  '.demo-actions > *, .sl-toolbar .sl-field:not([hidden]), .sl-toolbar button, .sl-steps-head > *, .sl-card, .sl-time > *';

/** How much wider than the window the page is, in px: 0 or less means no sideways scrolling. */
export function horizontalOverflow(): number {
  return document.documentElement.scrollWidth - document.documentElement.clientWidth;
}

/**
 * Every pair of shown boxes among `selector` that overlap by more than 1 px each way, named. A box
 * is taken as far as it is seen: cut to the boxes it scrolls in (a card scrolled up out of its
 * list is not over the heading above the list).
 */
export function overlappingBoxes(selector: string): string[] {
  const seen = (e: HTMLElement) => {
    const r = e.getBoundingClientRect();
    let { left, top, right, bottom } = r;
    for (let a = e.parentElement; a && a !== document.body; a = a.parentElement) {
      const css = getComputedStyle(a);
      if (css.overflowX === 'visible' && css.overflowY === 'visible') continue;
      const c = a.getBoundingClientRect();
      left = Math.max(left, c.left);
      top = Math.max(top, c.top);
      right = Math.min(right, c.right);
      bottom = Math.min(bottom, c.bottom);
    }
    return { left, top, right, bottom };
  };
  const boxes = [...document.querySelectorAll<HTMLElement>(selector)]
    .filter((e) => e.getClientRects().length > 0)
    .map((e) => ({ name: `${e.tagName}.${e.className} ${e.textContent?.slice(0, 20)}`, r: seen(e) }))
    .filter((b) => b.r.right > b.r.left && b.r.bottom > b.r.top);
  const overlaps: string[] = [];
  for (let i = 0; i < boxes.length; i++) {
    for (let j = i + 1; j < boxes.length; j++) {
      const a = boxes[i]!;
      const b = boxes[j]!;
      if (a.r.left < b.r.right - 1 && b.r.left < a.r.right - 1 && a.r.top < b.r.bottom - 1 && b.r.top < a.r.bottom - 1) {
        overlaps.push(`${a.name} / ${b.name}`);
      }
    }
  }
  return overlaps;
}

/**
 * Scrollbars inside the step cards: a box in a card (or the card) that takes room for a
 * scrollbar, or that can scroll up and down. A formula too wide for a phone may scroll sideways
 * (that is why it is a scroll box), but nothing in a card is taller than its box.
 */
export function cardScrollbars(): string[] {
  const found: string[] = [];
  for (const card of document.querySelectorAll<HTMLElement>('.sl-card')) {
    for (const el of [card, ...card.querySelectorAll<HTMLElement>('*')]) {
      if (!(el instanceof HTMLElement) || el.getClientRects().length === 0) continue;
      const css = getComputedStyle(el);
      const scrolls = (overflow: string) => overflow === 'auto' || overflow === 'scroll';
      if (!scrolls(css.overflowX) && !scrolls(css.overflowY)) continue;
      const px = (v: string) => parseFloat(v) || 0;
      const name = `card ${card.dataset.step} ${el.tagName.toLowerCase()}.${el.className}`;
      const barWidth = el.offsetWidth - el.clientWidth - px(css.borderLeftWidth) - px(css.borderRightWidth);
      if (barWidth > 0.5) found.push(`${name}: a scrollbar ${barWidth} px wide`);
      if (scrolls(css.overflowY) && el.scrollHeight > el.clientHeight) found.push(`${name}: scrolls ${el.scrollHeight - el.clientHeight} px up and down`);
    }
  }
  return found;
}

/** The step cards that are not whole inside the window: cut by the bottom of the window or by the list they scroll in. */
export function cardsCut(): string[] {
  const list = document.querySelector<HTMLElement>('.sl-cards');
  if (!list) return ['no step cards'];
  const bottom = Math.min(innerHeight, list.getBoundingClientRect().bottom);
  return [...list.querySelectorAll<HTMLElement>('.sl-card')]
    .filter((card) => card.getBoundingClientRect().bottom > bottom + 0.5)
    .map((card) => `card ${card.dataset.step} ends at ${Math.round(card.getBoundingClientRect().bottom)} px, below ${Math.round(bottom)} px`);
}

/**
 * For every shown line of the slope view's derivation: how far its content sticks out of the
 * line's box, of the list's and of the slope panel's (which clips), in px. 0 everywhere means
 * nothing is cut.
 */
export function derivationOverflow(): { line: string | undefined; out: number; scroll: number; listScroll: number }[] {
  return [...document.querySelectorAll<HTMLElement>('.sl-derivation-line:not([hidden])')].map((line) => {
    const panel = line.closest<HTMLElement>('.sl-why-slope') ?? line;
    const list = line.closest<HTMLElement>('.sl-derivation-lines') ?? line;
    const right = Math.min(line.getBoundingClientRect().right, list.getBoundingClientRect().right, panel.getBoundingClientRect().right);
    const parts = [...line.querySelectorAll<Element>('math, .sl-words')];
    const out = Math.max(0, ...parts.map((p) => p.getBoundingClientRect().right - right));
    return { line: line.dataset.line, out: Math.round(out), scroll: line.scrollWidth - line.clientWidth, listScroll: list.scrollWidth - list.clientWidth };
  });
}
