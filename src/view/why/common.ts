import { select, type Selection } from 'd3-selection';
import { formatDecimal } from '../format';
import { SVG_NS } from '../plot/layer';

/** One "why" view: a DOM root, redrawn whole from the model, or only what depends on t. */
export interface WhyView<M> {
  readonly root: HTMLElement;
  render(model: M): void;
  renderLookup(model: M): void;
}

export type Svg = Selection<SVGSVGElement, unknown, null, undefined>;

let svgs = 0;

/** An SVG figure with a title for screen readers; `plot` is its data-plot hook. */
export function makeSvg(parent: HTMLElement, plot: string, title: string): { svg: Svg; desc: Selection<SVGDescElement, unknown, null, undefined> } {
  const id = `sl-why-svg${++svgs}`;
  const el = document.createElementNS(SVG_NS, 'svg');
  parent.append(el);
  const svg = select(el)
    .attr('class', `sl-why-svg sl-why-${plot}`)
    .attr('data-plot', plot)
    .attr('role', 'img')
    .attr('xmlns', SVG_NS)
    .attr('aria-labelledby', `${id}-title ${id}-desc`);
  svg.append('title').attr('id', `${id}-title`).text(title);
  const desc = svg.append('desc').attr('id', `${id}-desc`);
  return { svg, desc };
}

/** A jump counts as none when it is rounding noise relative to the numbers around it. */
export function negligible(x: number, scale = 1): boolean {
  return Math.abs(x) <= 1e-9 * Math.max(1, Math.abs(scale));
}

/** A jump for the eye: 3 significant digits, "≈" when rounded, 0 for rounding noise. */
export function jumpText(x: number, scale = 1): string {
  if (negligible(x, scale)) return '0';
  const short = Number(x.toPrecision(3));
  return (short === x ? '' : '≈ ') + formatDecimal(short);
}

/** The hook value for a jump: the number itself, or 0 when it is rounding noise. */
export const jumpValue = (x: number, scale = 1): string => String(negligible(x, scale) ? 0 : x);

/** Rounded to 0.01 px, so paths stay short. */
export const r2 = (v: number): number => Math.round(v * 100) / 100;
