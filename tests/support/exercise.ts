import type { InPage } from './engines/index.ts';

/*
 * Exercise mode as both browser test files read it (run in the page, any engine): the marks of a
 * diagnosed mistake on the plot, and the plot's scales as its axis ticks give them, so a test can
 * say where a value it worked by hand must be drawn.
 */

/** One mark of a diagnosed mistake: its kind (u, control, p), the centre of its tick or ring in page px, its label. */
export interface MistakeMark {
  kind: string;
  x: number;
  y: number;
  label: string;
}

/** Every mistake mark on the main plot, in drawing order. */
export const mistakeMarksInPage: InPage<null, MistakeMark[]> = () =>
  [...document.querySelectorAll('svg[data-plot="main"] g.sl-mistake-mark')].map((g) => {
    const shape = g.querySelector('circle.sl-mistake-point, line.sl-mistake-tick')!;
    const r = shape.getBoundingClientRect();
    const kind = [...g.classList].find((c) => c.startsWith('sl-mistake-') && c !== 'sl-mistake-mark')!.slice('sl-mistake-'.length);
    return { kind, x: r.left + r.width / 2, y: r.top + r.height / 2, label: g.querySelector('text')?.textContent ?? '' };
  });

/** A linear scale v ↦ px = at + per·v, fitted through an axis's first and last numbered ticks. */
export interface TickScale {
  at: number;
  per: number;
}

/** The main plot's t and p scales in page px, read off the drawn axes (Unicode minus read as minus). */
export const plotScalesInPage: InPage<null, { x: TickScale; y: TickScale }> = () => {
  const fit = (axis: 'x' | 'y'): TickScale => {
    const ticks = [...document.querySelectorAll(`svg[data-plot="main"] g.sl-axis-${axis} g.tick`)].map((g) => {
      const r = g.querySelector('line')!.getBoundingClientRect();
      return { v: Number((g.textContent ?? '').replace('\u2212', '-')), px: axis === 'x' ? r.left + r.width / 2 : r.top + r.height / 2 };
    });
    const a = ticks[0]!;
    const b = ticks[ticks.length - 1]!;
    const per = (b.px - a.px) / (b.v - a.v);
    return { at: a.px - per * a.v, per };
  };
  return { x: fit('x'), y: fit('y') };
};

export const pixelOf = (s: TickScale, v: number) => s.at + s.per * v;
