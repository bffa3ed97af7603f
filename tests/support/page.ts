import type { Frame, Page } from 'playwright-core';

/**
 * Helpers for the issue 7 browser tests. `host` is a selector for a <spline-lookup> (its
 * shadow root is searched), or undefined for the demo page's document.
 */
export type Where = string | undefined;

export const ready = (page: Page | Frame, host?: Where) =>
  page.waitForFunction((h) => {
    const root = h ? document.querySelector(h)?.shadowRoot : document;
    return Boolean(root?.querySelector('svg[data-plot="main"] path.sl-curve')?.getAttribute('d'));
  }, host);

export interface FigureLook {
  alert: string;
  d: string | null;
  trace: Record<string, string>;
  /** Attribute values and text (outside the error messages, which may quote the input) with NaN or Infinity. */
  nonFinite: string[];
  yTicks: string[];
  xTicks: string[];
}

/** What the figure shows: alert text, curve path, trace hooks, and any NaN/Infinity on screen. */
export function look(page: Page | Frame, host?: Where): Promise<FigureLook> {
  return page.evaluate((h) => {
    const root = h ? document.querySelector(h)!.shadowRoot! : document;
    const fig = root.querySelector('.sl-figure')!;
    const quoting = (n: Node) => (n instanceof Element ? n : n.parentElement)?.closest('.sl-alert, .sl-cell-error') != null;
    const nonFinite: string[] = [];
    const walker = document.createTreeWalker(fig, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      if (/NaN|Infinity/.test(n.textContent ?? '') && !quoting(n)) nonFinite.push(`text: ${n.textContent!.slice(0, 80)}`);
    }
    for (const el of [fig, ...fig.querySelectorAll('*')]) {
      if (quoting(el)) continue;
      for (const a of el.attributes) {
        if (/NaN|Infinity/.test(a.value)) nonFinite.push(`${el.tagName}[${a.name}]=${a.value.slice(0, 80)}`);
      }
    }
    const trace: Record<string, string> = {};
    for (const node of fig.querySelectorAll<HTMLElement>('[data-trace]')) {
      const name = node.dataset.trace!;
      if (!(name in trace)) trace[name] = node.dataset.value ?? '';
    }
    const ticks = (axis: string) =>
      [...fig.querySelectorAll(`svg[data-plot="main"] g.sl-axis-${axis} g.tick text`)].map((t) => t.textContent ?? '');
    return {
      alert: [...fig.querySelectorAll('[role=alert]')].map((n) => n.textContent ?? '').join(' ').trim(),
      d: fig.querySelector('svg[data-plot="main"] path.sl-curve')?.getAttribute('d') ?? null,
      trace,
      nonFinite,
      yTicks: ticks('y'),
      xTicks: ticks('x'),
    };
  }, host);
}

/** Tick labels a person can read: at least two, all different, each a plain number. */
export function readableTicks(ticks: string[]): boolean {
  const number = /^\u2212?\d+(\.\d+)?(×10\^\u2212?-?\d+)?$/;
  return ticks.length >= 2 && new Set(ticks).size === ticks.length && ticks.every((t) => number.test(t));
}

/** A small seeded PRNG (mulberry32), so a failing soak run can be replayed. */
export function prng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
