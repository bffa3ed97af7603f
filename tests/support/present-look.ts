import type { InPage } from './engines/index.ts';

/** States Present mode is tried on: a linear step 2, Catmull-Rom's steps 3 and 4, and a crowded plot. */
export const PRESENT_CASES = [
  '?keys=2:2,5:-4&t=3&step=2',
  '?keys=0:0,2:2,5:-4,7:1,9:0&interpolation=catmull-rom&t=3&step=3',
  '?keys=0:0,2:2,5:-4,7:1,9:0&interpolation=catmull-rom&t=3&step=4',
  '?values=0,6,12,0,6&interpolation=catmull-rom&t=1.5&step=3',
];

/** The demo's page as Present mode is judged: what fits the window, how big the plot's text is, what a reader can press. */
export interface PresentLook {
  scroll: { width: number; height: number };
  window: { width: number; height: number };
  /** Bottom edges of what must be on screen: the plot, the t control, each step card. */
  bottoms: Record<string, number>;
  /** The cards' list scrolls inside (more content than room). */
  cardsScroll: boolean;
  plotHeight: number;
  /** The font size of the plot's tick labels and of "⟨t, p⟩" key labels on screen, px (the plot's scale applied). */
  tickText: number;
  keyText: number;
  /** Names of the controls a reader can see (buttons, selects, inputs). */
  controls: string[];
  presenting: boolean;
}

/** Run in the page, any engine. */
export const presentLook: InPage<null, PresentLook> = () => {
  const shown = (e: Element) => e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden';
  const rect = (sel: string) => document.querySelector(sel)!.getBoundingClientRect();
  const bottoms: Record<string, number> = { plot: rect('svg[data-plot="main"]').bottom, 't control': rect('.sl-time').bottom };
  document.querySelectorAll('.sl-card').forEach((c, k) => (bottoms[`card ${k + 1}`] = c.getBoundingClientRect().bottom));
  const list = document.querySelector('.sl-cards')!;
  const onScreen = (t: SVGTextElement) => {
    const m = t.getScreenCTM()!;
    return parseFloat(getComputedStyle(t).fontSize) * Math.hypot(m.a, m.b);
  };
  const name = (e: Element) =>
    e.getAttribute('aria-label') ?? (e.tagName === 'INPUT' ? `input ${(e as HTMLInputElement).type}` : (e.textContent ?? '').replace('✕', '').trim());
  return {
    scroll: { width: document.documentElement.scrollWidth, height: document.documentElement.scrollHeight },
    window: { width: innerWidth, height: innerHeight },
    bottoms,
    cardsScroll: list.scrollHeight > list.clientHeight + 1,
    plotHeight: rect('svg[data-plot="main"]').height,
    tickText: onScreen(document.querySelector<SVGTextElement>('.sl-axis .tick text')!),
    keyText: onScreen(document.querySelector<SVGTextElement>('.sl-key text')!),
    controls: [...document.querySelectorAll('button, select, input')].filter((e) => shown(e) && !e.classList.contains('sl-visually-hidden')).map(name),
    presenting: document.querySelector('.sl-figure')!.classList.contains('is-presenting'),
  };
};

/** What Present mode shows, by name: the steps, t, Play and the way out. */
export const PRESENT_CONTROLS = ['Exit Present', 'Previous step', 'Next step', '▶ Play', 'input range', 't, typed exactly'];
